"""``robustness`` and ``evaluate --perturb`` end to end, with a goal-seeking and a random actor.

The goal-seeking actor (test/integration/goto_policy.py: it steers by the goal vector only)
reaches an open-space goal when the robot is perfect, ignores the scan, and believes its
odometry, so a large odometry drift must cost it successes while LiDAR dropout must not.
"""

from __future__ import annotations

import csv
import importlib.util
import json
import math
import re
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from ros_jackal_ext.cli import main
from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.evaluation.robustness import COLUMNS, parse_levels
from ros_jackal_ext.evaluation.statistics import wilson_interval

_GOTO = Path(__file__).resolve().parents[1] / "integration" / "goto_policy.py"


@pytest.fixture(scope="module")
def goto_policy(tmp_path_factory):
    spec = importlib.util.spec_from_file_location("goto_policy", _GOTO)
    assert spec is not None
    assert spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.write_goto_policy(tmp_path_factory.mktemp("goto") / "goto.safetensors")


@pytest.fixture
def open_paths(tmp_path):
    """Two 6.5 m straight tasks along the Race World's open bottom lane."""
    path = tmp_path / "paths.yaml"
    path.write_text("world: race\npaths:\n"
                    "  - {name: a, start: [2.0, -8.5, 0.0], goal: [8.5, -8.5], "
                    "optimal_distance: 6.5}\n"
                    "  - {name: b, start: [8.5, -8.5, 3.14159], goal: [2.0, -8.5], "
                    "optimal_distance: 6.5}\n")
    return path


def _csv(path: Path) -> list[dict[str, str]]:
    with path.open(newline="") as handle:
        return list(csv.DictReader(handle))


def test_robustness_sweep_end_to_end(tmp_path, open_paths, goto_policy, tiny_policy, capsys):
    out = tmp_path / "rob"
    assert main(["robustness", "--model", str(goto_policy), "--model", str(tiny_policy),
                 "--paths", str(open_paths), "--levels", "lidar.dropout=0.5",
                 "odometry.drift_xy=0.3", "--presets", "realistic", "--runs", "3",
                 "--out", str(out)]) == 0
    streams = capsys.readouterr()
    assert "cells ->" in streams.out
    assert "[12/12" in streams.err  # one progress line per cell
    rows = _csv(out / "robustness.csv")
    assert tuple(rows[0]) == COLUMNS
    cells = {(r["model"], r["parameter"], r["level"]): r for r in rows}
    assert len(cells) == len(rows) == 12  # 2 models x (2 sweeps x 2 levels + none, realistic)
    for r in rows:
        runs, success = int(r["runs"]), float(r["success"])
        assert runs == 6  # 2 paths x 3 runs
        lo, hi = wilson_interval(round(success * runs), runs)
        assert (float(r["ci_lo"]), float(r["ci_hi"])) == pytest.approx((lo, hi), abs=1e-4)
    goto = {k[1:]: v for k, v in cells.items() if k[0] == "goto"}
    # The perfect level is one set of runs, shared by every sweep and the presets' "none".
    clean = {goto[(p, lvl)]["score_mean"] for p, lvl in
             (("lidar.dropout", "0"), ("odometry.drift_xy", "0"), ("preset", "none"))}
    assert len(clean) == 1
    assert float(goto[("lidar.dropout", "0")]["success"]) == 1.0
    assert float(goto[("lidar.dropout", "0.5")]["success"]) == 1.0  # it never looks at the scan
    assert float(goto[("odometry.drift_xy", "0.3")]["success"]) < 1.0  # it trusts its odometry
    assert all(float(v["success"]) == 0.0 for k, v in cells.items() if k[0] == "actor")
    # Every run is in runs.csv, labelled; the presets get full result directories.
    runs = _csv(out / "runs.csv")
    assert len(runs) == 12 * 6
    assert {"model", "parameter", "level", "path", "score", "success"} <= set(runs[0])
    assert (out / "preset_realistic" / "goto" / "results.csv").is_file()
    meta = json.loads((out / "preset_realistic" / "goto" / "meta.json").read_text())
    assert meta["perturb"] == "realistic"
    text = (out / "robustness.md").read_text()
    assert "## odometry.drift_xy" in text
    assert "| odometry.drift_xy | 0.3 |" in text  # where goto breaks
    assert "| goto | 100.0 % | " in text  # success kept under the presets
    # The random actor against goto: wholly below at the clean level, overlapping where goto
    # fails too (6 runs: 0 of 6 and 0 of 6 overlap).
    assert "| lidar.dropout | 0 | below (0 vs 100 %) |" in text
    assert "| odometry.drift_xy | 0.3 | " in text.split("## Against goto")[1]
    with Image.open(out / "robustness.png") as image:
        assert image.size[0] > 800
        assert image.size[1] > 300


def test_robustness_is_reproducible(tmp_path, open_paths, goto_policy):
    argv = ["robustness", "--model", str(goto_policy), "--paths", str(open_paths), "--levels",
            "actuation.latency=3", "--presets", "--quick"]
    assert main([*argv, "--out", str(tmp_path / "a")]) == 0
    assert main([*argv, "--out", str(tmp_path / "b")]) == 0
    a, b = ((tmp_path / d / "robustness.csv").read_text() for d in ("a", "b"))
    assert a == b
    assert len(_csv(tmp_path / "a" / "robustness.csv")) == 2  # perfect + the largest level


def test_levels_option():
    assert parse_levels(["lidar.dropout=0.1,0.5"]) == {"lidar.dropout": (0.1, 0.5)}
    assert parse_levels(["actuation.latency"], quick=True) == {"actuation.latency": (4,)}
    assert len(parse_levels([])) == 13
    with pytest.raises(ConfigError, match=r"robustness: --levels: expected one of lidar"):
        parse_levels(["lidar.dropot=0.1"])
    with pytest.raises(ConfigError, match=r"--levels: expected KEY=V1,V2,... with numbers"):
        parse_levels(["lidar.dropout=much"])


@pytest.mark.parametrize(("argv", "pattern"), [
    (["--levels", "lidar.dropout=1.5"], r"robustness --levels lidar.dropout: lidar.dropout: "
     r"expected a value in \[0, 1\]"),
    (["--levels", "actuation.latency=0.5"], r"actuation.latency: expected a whole number"),
    (["--presets", "loud"], r"robustness: --presets: expected presets among none, mild, "
     r"realistic, harsh"),
])
def test_robustness_bad_input_is_named(tmp_path, open_paths, tiny_policy, argv, pattern,
                                       capsys):
    code = main(["robustness", "--model", str(tiny_policy), "--paths", str(open_paths),
                 *argv, "--out", str(tmp_path / "x")])
    assert code == 2
    assert re.search(pattern, capsys.readouterr().err)


def test_evaluate_perturb_preset_and_overrides(tmp_path, open_paths, goto_policy):
    clean, noisy = tmp_path / "clean", tmp_path / "noisy"
    assert main(["evaluate", "--model", str(goto_policy), "--paths", str(open_paths),
                 "--runs", "2", "--out", str(clean)]) == 0
    assert main(["evaluate", "--model", str(goto_policy), "--paths", str(open_paths),
                 "--runs", "2", "--perturb", "realistic", "odometry.drift_xy=0.3",
                 "--out", str(noisy)]) == 0
    meta = json.loads((noisy / "meta.json").read_text())
    assert meta["perturb"] == "realistic odometry.drift_xy=0.3"
    a, b = _csv(clean / "results.csv"), _csv(noisy / "results.csv")
    assert [r["time_s"] for r in a] != [r["time_s"] for r in b]
    assert all(r["success"] == "yes" for r in a)
    times = np.array([float(r["time_s"]) for r in b])
    assert np.isfinite(times).all()
    assert not math.isnan(float(b[0]["score"]))


@pytest.mark.parametrize(("perturb", "pattern"), [
    (["realistc"], r"evaluate --perturb: expected a preset, one of none, mild, realistic, "
     r"harsh, got 'realistc'"),
    (["lidar.dropout=1.5"], r"evaluate --perturb: lidar.dropout: expected a value in \[0, 1\]"),
    (["lidar.noise_std=-0.1"], r"evaluate --perturb: lidar.noise_std: expected a value in"),
    (["actuation.latency=0.5"], r"evaluate --perturb: actuation.latency: expected a whole "
     r"number of control steps"),
    (["lidar.nosie=0.1"], r"evaluate --perturb: lidar.nosie: unknown imperfection"),
    (["realistic", "loud"], r"evaluate --perturb: expected KEY=VALUE"),
])
def test_evaluate_perturb_bad_input(tmp_path, open_paths, tiny_policy, perturb, pattern,
                                    capsys):
    code = main(["evaluate", "--model", str(tiny_policy), "--paths", str(open_paths),
                 "--perturb", *perturb, "--out", str(tmp_path / "x")])
    assert code == 2
    assert re.search(pattern, capsys.readouterr().err)
    assert not (tmp_path / "x").exists()  # refused before any run


def test_the_planner_and_its_local_goal_use_the_drifting_odometry():
    """With drift the mapless planner plans from where the robot believes it is (as on a robot)."""
    from ros_jackal_ext.envs.backends import SimBackend
    from ros_jackal_ext.evaluation.runner import make_eval_env
    from ros_jackal_ext.evaluation.score import ScoreConfig
    from ros_jackal_ext.navigation.dwa import DwaPolicy
    from ros_jackal_ext.navigation.planner import PlannerConfig
    from ros_jackal_ext.navigation.stack import NavigationStack

    env, tap = make_eval_env(SimBackend(), ScoreConfig(),
                             domain_randomization={"odometry": {"drift_xy": 0.3}})
    stack = NavigationStack(DwaPolicy(), env.config, PlannerConfig())
    try:
        env.reset(seed=1, options={"world": "race", "start": (2.0, -8.5, 0.0),
                                   "goal": (8.5, -8.5, 0.0)})
        stack.reset(tap.last.pose, (8.5, -8.5))
        stack.observe(tap.last.scan, tap.last.believed, tap.last.time)
        replans = 0
        for _ in range(30):
            before = stack.plan().copy()
            env.step(np.array([0.8, 0.0], dtype=np.float32))
            last = tap.last
            stack.observe(last.scan, last.believed, last.time)
            plan = stack.plan()
            if plan.shape != before.shape or not np.array_equal(plan, before):
                replans += 1
                assert tuple(plan[0]) == (last.odometry.x, last.odometry.y)
                assert math.hypot(plan[0][0] - last.pose.x, plan[0][1] - last.pose.y) > 1e-3
        assert replans >= 2
    finally:
        env.close()


@pytest.mark.slow  # two sweeps of 8 cells, figures and all: 24 s on 2 cores
def test_robustness_jobs_2_writes_what_jobs_1_writes(tmp_path, open_paths, goto_policy,
                                                     tiny_policy, capsys):
    """--jobs 2: every file as --jobs 1, the progress lines in the same cell order."""
    progress = {}
    for jobs in ("1", "2"):
        assert main(["robustness", "--model", str(goto_policy), "--model", str(tiny_policy),
                     "--paths", str(open_paths), "--levels", "lidar.dropout=0.5",
                     "--presets", "realistic", "--runs", "2", "--jobs", jobs,
                     "--out", str(tmp_path / jobs)]) == 0
        progress[jobs] = [re.sub(r" \d+ s\]", " s]", line)
                          for line in capsys.readouterr().err.splitlines()]
    assert progress["2"] == progress["1"]
    assert len(progress["1"]) == 8  # 2 models x (dropout 0, 0.5, preset none, realistic)
    for name in ("robustness.csv", "runs.csv", "robustness.md",
                 "preset_realistic/goto/results.csv"):
        assert (tmp_path / "2" / name).read_bytes() == (tmp_path / "1" / name).read_bytes()
