"""``ros_jackal_ext barn --suite dynabarn``: run.py's DynaBARN branch on DynaBARN's real worlds.

The ``shared`` tests read ../shared/reference_worlds/dynabarn (worlds 0-2 and their plugins,
never copied here) and run one world once each; the rest need no world at all.
"""

import json
import math
import os
import shutil
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from ros_jackal_ext.cli import main
from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.evaluation import barn, results
from ros_jackal_ext.evaluation.barn import (
    BARN_COLUMNS,
    DYNABARN_GOAL,
    DYNABARN_LENGTH_M,
    DYNABARN_START,
    JOURNAL,
    BarnSettings,
    barn_outcome,
    load_barn_worlds,
    run_barn,
)
from ros_jackal_ext.sim.geometry import Box, World
from ros_jackal_ext.sim.sdf import load_world, save_world

DYNABARN = Path(__file__).resolve().parents[3] / "shared/reference_worlds/dynabarn"
"""DynaBARN worlds 0-2 and their 23 plugins in ../shared (validation inputs)."""
PLUGINS = DYNABARN / "plugins"
RESULT_FILES = ("results.csv", "summary.json", "results.md", "meta.json", "paths.yaml",
                "trajectories.npz", "world_0.png", "worlds/world_0.world", JOURNAL)


def settings(out: Path, worlds: Path = DYNABARN, plugins: Path = PLUGINS, model: str = "dwa",
             **kwargs: Any) -> BarnSettings:
    """One run of world 0 under the DynaBARN suite."""
    return BarnSettings(model, worlds, out, ids="0", suite="dynabarn", plugins=plugins,
                        **kwargs)


def copy_world_0(root: Path) -> tuple[Path, Path]:
    """World 0 and the plugins it names, in a folder of the test's own."""
    worlds = root / "worlds"
    worlds.mkdir(parents=True)
    shutil.copy(DYNABARN / "world_0.world", worlds)
    plugins = Path(shutil.copytree(PLUGINS, root / "plugins"))
    return worlds, plugins


def test_the_protocol_is_run_py_s_dynabarn_branch():
    assert DYNABARN_START == (11.0, 0.0, 3.14)  # INIT_POSITION for world_idx >= 300
    assert DYNABARN_GOAL == (11.0 - 20.0, 0.0)  # GOAL_POSITION (-20, 0) relative to it
    assert math.dist(DYNABARN_START[:2], DYNABARN_GOAL) == DYNABARN_LENGTH_M
    # the clock starts at 0.2 s, when the robot has moved 0.1 m; 30 s later it is at end_x
    times = np.array([0.0, 0.2, 30.2, 100.2])
    verdicts = []
    for end_x in (-8.0, -7.9):  # 1 m of (-9, 0), and just outside
        poses = np.array([[11.0, 0.0, 3.14], [10.9, 0.0, 3.14], [end_x, 0.0, 3.14],
                          [end_x, 0.0, 3.14]])
        outcome = barn_outcome(times, poses, np.zeros(4, bool), DYNABARN_LENGTH_M,
                               DYNABARN_GOAL)
        verdicts.append((outcome.status, outcome.time, round(outcome.metric, 6)))
        assert outcome.optimal_time == 10.0  # 20 m at 2 m/s
    # t_opt / clip(t, 2 t_opt, 8 t_opt) = 10 / 30; the 100 s limit
    assert verdicts == [("succeeded", 30.0, round(1 / 3, 6)), ("timeout", 100.0, 0.0)]


@pytest.mark.shared
def test_worlds_carry_the_protocol_and_their_moving_cylinders():
    (world,) = load_barn_worlds(DYNABARN, [0], PLUGINS)
    assert (world.start, world.goal, world.length, world.path_file) == (
        DYNABARN_START, DYNABARN_GOAL, 20.0, None)
    np.testing.assert_array_equal(world.reference, [DYNABARN_START[:2], DYNABARN_GOAL])
    assert len(load_world(world.world, plugins=PLUGINS).actors) == 11


@pytest.mark.shared
def test_dwa_on_world_0_writes_a_complete_result_directory(tmp_path, monkeypatch):
    drawn: list[dict[str, np.ndarray] | None] = []
    real_plot = results.plot_path

    def plot_path(*args, tracks=None, **kwargs):
        drawn.append(tracks)
        real_plot(*args, tracks=tracks, **kwargs)

    monkeypatch.setattr(results, "plot_path", plot_path)
    out = tmp_path / "out"
    summary = run_barn(settings(out), log=lambda _: None)
    assert summary["runs"] == 1
    for name in RESULT_FILES:
        assert (out / name).is_file(), name
    header = json.loads((out / JOURNAL).read_text().splitlines()[0])
    assert (header["suite"], header["plugins"]) == ("dynabarn", str(PLUGINS.resolve()))
    assert len(header["plugins_sha256"]) == 64
    (row,) = _rows(out)
    assert set(BARN_COLUMNS) | {"collisions_dynamic"} <= set(row)
    assert row["optimal_time"] == "10.0000"
    meta = json.loads((out / "meta.json").read_text())
    assert (meta["protocol"], meta["plugins"]) == ("dynabarn", str(PLUGINS.resolve()))
    assert "DynaBARN protocol" in (out / "results.md").read_text()
    (tracks,) = drawn
    assert tracks is not None
    assert len(tracks) == 11  # every cylinder's track is in the figure
    assert all(np.ptp(xy, axis=0).max() > 0.1 for xy in tracks.values())  # and they moved
    walls = load_world(out / "worlds/world_0.world")  # what compare redraws: the walls
    assert (len(walls.boxes), len(walls.cylinders), walls.actors) == (3, 0, ())


def _rows(out: Path) -> list[dict[str, str]]:
    import csv

    with (out / "results.csv").open(encoding="utf-8") as handle:
        return list(csv.DictReader(handle))


@pytest.mark.shared
def test_a_moving_cylinder_that_meets_a_still_robot_ends_the_run_as_a_collision(
        tmp_path, monkeypatch, still_policy):
    cylinder = load_world(DYNABARN / "world_0.world", plugins=PLUGINS).actors[0]
    t, x, y, _ = next(k for k in cylinder.waypoints if k[0] >= 3.0)  # a keyframe it passes
    monkeypatch.setattr(barn, "DYNABARN_START", (x, y, 0.0))  # the robot waits on its track
    out = tmp_path / "out"
    summary = run_barn(settings(out, model=str(still_policy)), log=lambda _: None)
    assert summary["avg_collision"] == 1.0
    (row,) = _rows(out)
    assert (row["status"], row["collisions_dynamic"], row["time"]) == ("collided", "1", "0.0000")
    entry = json.loads((out / JOURNAL).read_text().splitlines()[1])
    assert t - 2.0 < entry["times"][-1] <= t  # the cylinder reached it on its way there
    assert entry["dynamic"][-1]


@pytest.mark.shared
def test_a_missing_plugin_fails_before_out_is_written(tmp_path, capsys):
    worlds, plugins = copy_world_0(tmp_path)
    (plugins / "easylibobs_110.so").unlink()
    out = tmp_path / "out"
    code = main(["barn", "--suite", "dynabarn", "--model", "dwa", "--worlds", str(worlds),
                 "--plugins", str(plugins), "--out", str(out)])
    err = capsys.readouterr().err
    assert code != 0
    assert err.count("\n") == 1
    assert "world_0.world" in err
    assert "easylibobs_110" in err
    assert "Traceback" not in err
    assert not out.exists()


@pytest.mark.shared
def test_resume_refuses_other_plugins(tmp_path):
    worlds, plugins = copy_world_0(tmp_path)
    out = tmp_path / "out"
    run_barn(settings(out, worlds, plugins), log=lambda _: None)
    used = sorted(load_world(worlds / "world_0.world", plugins=plugins).actors,
                  key=lambda a: a.name)
    first, other = plugins / f"{used[0].name}.so", plugins / f"{used[1].name}.so"
    shutil.copy(other, first)  # a valid plugin, another trajectory, the same name
    with pytest.raises(ConfigError, match="plugins_sha256"):
        run_barn(settings(out, worlds, plugins, resume=True), log=lambda _: None)
    moved = tmp_path / "moved"
    shutil.copytree(PLUGINS, moved)
    with pytest.raises(ConfigError, match="--resume"):
        run_barn(settings(out, worlds, moved, resume=True), log=lambda _: None)


@pytest.mark.parametrize(("kwargs", "field"), [
    ({"suite": "dynabarn"}, "--plugins"),
    ({"plugins": Path("p")}, "--plugins"),
    ({"suite": "moving"}, "--suite"),
])
def test_suite_options_that_do_not_fit_are_refused_before_out(tmp_path, kwargs, field):
    out = tmp_path / "out"
    with pytest.raises(ConfigError, match=field):
        run_barn(BarnSettings("dwa", tmp_path, out, **kwargs))
    assert not out.exists()


def test_the_static_suite_journal_is_as_it_was(tmp_path):
    folder = tmp_path / "b"
    (folder / "path_files").mkdir(parents=True)
    save_world(World("world_0", (Box("wall", -4.6, 5.0, 0.0, 0.2, 10.0),)),
               folder / "world_0.world")
    np.save(folder / "path_files" / "path_0.npy", np.array([[15, 0], [15, 30]]))
    out = tmp_path / "out"
    run_barn(BarnSettings("dwa", folder, out), log=lambda _: None)
    header = json.loads((out / JOURNAL).read_text().splitlines()[0])
    assert set(header) == {"barn", "model", "model_sha256", "worlds", "ids", "runs", "seed",
                           "planner", "backend"}
    entry = json.loads((out / JOURNAL).read_text().splitlines()[1])
    assert "tracks" not in entry
    assert "dynamic" not in entry
    meta = json.loads((out / "meta.json").read_text())
    assert meta["protocol"] == "barn"
    assert "plugins" not in meta
    assert not (out / "worlds").exists()


@pytest.mark.ros
@pytest.mark.shared
def test_the_ros_backend_gives_the_in_process_results(tmp_path, monkeypatch):
    """``--backend ros``: a launched lock-step sim node with ``~plugins`` moves the cylinders."""
    from ros_jackal_ext.paths import package_root

    if not (package_root() / "catkin_ws/devel/setup.bash").is_file():
        pytest.skip("catkin workspace not built (run ./setup.sh)")
    monkeypatch.setenv("PATH", "/usr/bin:" + os.environ["PATH"])
    for backend in ("sim", "ros"):
        run_barn(settings(tmp_path / backend, backend=backend), log=lambda _: None)
    sim, ros = ((tmp_path / b / "results.csv").read_text() for b in ("sim", "ros"))
    assert sim.replace(str(tmp_path / "sim"), "OUT") == ros.replace(str(tmp_path / "ros"), "OUT")
    (row,) = _rows(tmp_path / "ros")
    assert float(row["time"]) > 1.0  # it drove among the moving cylinders, not a stub
