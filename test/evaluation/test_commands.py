import argparse
import subprocess
import sys

import pytest

from ros_jackal_ext.evaluation import commands

ONE_PATH = ("world: race\npaths:\n  - {name: a, start: [2.0, -8.5, 0.0], "
            "goal: [8.5, -8.5], optimal_distance: 6.5}\n")
"""A path file of one short race-world task: the commands' tests drive it."""


def run(argv):
    parser = argparse.ArgumentParser()
    commands.add_parser(parser.add_subparsers())
    args = parser.parse_args(argv)
    return args.func(args)


def test_score_command_prints_breakdown(capsys):
    assert run(["score", "--preset", "thesis", "--distance", "24.5", "--time", "45",
                "--collisions", "1", "--optimal", "10", "--reached", "yes"]) == 0
    out = capsys.readouterr().out
    # P_d = 4.5/20*33 = 7.425, P_t = 5/40*33 = 4.125, P_c = 11
    assert "score: 77.45" in out
    assert "P_d: 7.42" in out
    assert "failure: none" in out


def test_score_command_rejects_bad_reached():
    from ros_jackal_ext.errors import ConfigError

    with pytest.raises(ConfigError, match="score: --reached: expected yes or no"):
        run(["score", "--distance", "1", "--time", "1", "--collisions", "0", "--optimal", "1",
             "--reached", "maybe"])


def test_evaluate_analyze_compare_commands(tmp_path, tiny_policy, capsys):
    paths = tmp_path / "paths.yaml"
    paths.write_text(ONE_PATH)
    assert run(["evaluate", "--model", str(tiny_policy), "--paths", str(paths), "--preset",
                "movebase", "--record-bags", str(tmp_path / "bags"), "--out",
                str(tmp_path / "live")]) == 0
    assert run(["analyze", str(tmp_path / "bags" / "a-run0.bag"), "--paths", str(paths),
                "--preset", "movebase", "--out", str(tmp_path / "bags_out")]) == 0
    assert run(["compare", str(tmp_path / "live"), str(tmp_path / "bags_out"), "--labels",
                "live", "bag"]) == 0
    assert "live: time / dist / coll / metric" in (tmp_path / "live" / "compare.md").read_text()
    assert "1 runs ->" in capsys.readouterr().out


def test_evaluate_steps_at_the_policy_files_period(tmp_path, random_policy):
    """A 10 Hz actor is evaluated at 10 Hz: its bag's odometry comes every 0.1 s of sim time."""
    import numpy as np

    from ros_jackal_ext.bags.reader import read_bag

    actor = random_policy(seed=1, hidden=16, time_step=0.1)
    paths = tmp_path / "paths.yaml"
    paths.write_text(ONE_PATH)
    assert run(["evaluate", "--model", str(actor), "--paths", str(paths), "--preset", "movebase",
                "--record-bags", str(tmp_path / "bags"), "--out", str(tmp_path / "out")]) == 0
    times = read_bag(tmp_path / "bags" / "a-run0.bag").times
    assert len(times) > 3
    np.testing.assert_allclose(np.diff(times), 0.1, atol=1e-6)


def test_evaluate_rejects_zero_runs(tmp_path):
    from ros_jackal_ext.errors import ConfigError

    with pytest.raises(ConfigError, match="evaluate: --runs: expected an integer >= 1"):
        run(["evaluate", "--model", "m", "--paths", "p", "--runs", "0", "--out", str(tmp_path)])


def test_evaluate_refuses_to_overwrite_bags(tmp_path, tiny_policy):
    from ros_jackal_ext.errors import ConfigError

    paths = tmp_path / "paths.yaml"
    paths.write_text(ONE_PATH)
    (tmp_path / "bags").mkdir()
    (tmp_path / "bags" / "a-run0.bag").write_bytes(b"")
    with pytest.raises(ConfigError, match=r"a-run0.bag: --record-bags: refusing to overwrite"):
        run(["evaluate", "--model", str(tiny_policy), "--paths", str(paths), "--record-bags",
             str(tmp_path / "bags"), "--out", str(tmp_path / "out")])


def test_evaluate_refuses_a_used_out_and_force_replaces_only_a_result(tmp_path, tiny_policy):
    from ros_jackal_ext.errors import ConfigError

    paths = tmp_path / "paths.yaml"
    paths.write_text(ONE_PATH)
    out = tmp_path / "live"
    argv = ["evaluate", "--model", str(tiny_policy), "--paths", str(paths), "--out", str(out)]
    assert run(argv) == 0
    (out / "stale.png").write_bytes(b"an old figure")
    with pytest.raises(ConfigError, match=r"live: --out: expected a new or empty folder, got one "
                                          r"holding an earlier result; .* --force"):
        run(argv)
    assert run([*argv, "--force"]) == 0
    assert not (out / "stale.png").exists()  # replaced, not mixed
    assert (out / "results.csv").is_file()
    other = tmp_path / "notes"
    other.mkdir()
    (other / "thesis.tex").write_text("mine")
    for extra in ([], ["--force"]):  # a folder that is no result of ours is never deleted
        with pytest.raises(ConfigError, match=r"notes: --(out|force): expected"):
            run([*argv[:-1], str(other), *extra])
    assert (other / "thesis.tex").read_text() == "mine"


def test_analyze_scores_bags_under_their_recorded_preset_and_compare_refuses_mixed(
        tmp_path, tiny_policy, capsys):
    import csv
    import json

    from ros_jackal_ext.bags.reader import read_bag
    from ros_jackal_ext.errors import ConfigError

    paths = tmp_path / "paths.yaml"
    paths.write_text(ONE_PATH)
    assert run(["evaluate", "--model", str(tiny_policy), "--paths", str(paths), "--preset",
                "movebase", "--record-bags", str(tmp_path / "bags"), "--out",
                str(tmp_path / "live")]) == 0
    bag = tmp_path / "bags" / "a-run0.bag"
    assert read_bag(bag).meta == {"preset": "movebase", "model": str(tiny_policy),
                                  "planner": "none"}
    assert run(["analyze", str(bag), "--paths", str(paths), "--out", str(tmp_path / "auto")]) == 0
    auto = json.loads((tmp_path / "auto" / "meta.json").read_text())
    assert auto["preset"] == "movebase"  # as recorded, not the thesis default
    live_rows, auto_rows = (list(csv.DictReader((tmp_path / d / "results.csv").open()))
                            for d in ("live", "auto"))
    assert [r["score"] for r in auto_rows] == [r["score"] for r in live_rows]
    capsys.readouterr()
    assert run(["analyze", str(bag), "--paths", str(paths), "--preset", "thesis", "--out",
                str(tmp_path / "thesis")]) == 0
    assert "recorded under preset 'movebase', scored under --preset 'thesis'" in \
        capsys.readouterr().out
    with pytest.raises(ConfigError, match=r"compare: dirs: expected result directories scored "
                                          r"under one preset"):
        run(["compare", str(tmp_path / "live"), str(tmp_path / "thesis")])


@pytest.mark.parametrize("name", ["../../x", "..", "sub/extended", "extended.yaml"])
def test_model_check_reads_only_cards_inside_models(name):
    from ros_jackal_ext.errors import ConfigError

    with pytest.raises(ConfigError, match=r"models: name: expected a bare model name"):
        run(["model", "check", name])


@pytest.mark.parametrize(("option", "value"), [("--count", "1000000000"), ("--seed", "-1"),
                                               ("--clearance", "-5"), ("--max", "3")])
def test_paths_sample_refuses_values_outside_their_range(tmp_path, option, value):
    from ros_jackal_ext.errors import ConfigError

    argv = {"--world": "world_0", "--count": "3", "--min": "4", "--max": "6", "--seed": "0",
            "--clearance": "1.0", option: value}
    flat = [x for k, v in argv.items() for x in (k, v)]
    with pytest.raises(ConfigError, match=rf"paths sample: {option}: expected a value"):
        run(["paths", "sample", *flat, "-o", str(tmp_path / "p.yaml")])
    assert not (tmp_path / "p.yaml").exists()


def test_model_list_aligns_long_names_and_names_the_built_in_drivers(capsys):
    import re

    assert run(["model", "list"]) == 0
    lines = capsys.readouterr().out.splitlines()
    starts = {re.match(r"\S+\s+", line).end() for line in lines}  # one column, any name length
    assert len(starts) == 1
    assert any(line.startswith("dwa ") for line in lines)
    assert any(line.startswith("NAME+dwa ") for line in lines)


@pytest.mark.parametrize("command", ["evaluate", "barn", "robustness"])
def test_model_and_backend_help_say_what_they_take(command, capsys):
    from ros_jackal_ext.cli import main

    with pytest.raises(SystemExit):
        main([command, "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert "NAME+dwa" in text
    assert "dwa (the classical DWA)" in text
    assert "that this command starts" in text


def test_evaluate_shows_train_s_progress_bar_on_a_terminal(tmp_path, tiny_policy, capsys,
                                                            monkeypatch):
    import sys

    paths = tmp_path / "paths.yaml"
    paths.write_text(ONE_PATH)
    monkeypatch.setattr(sys.stderr, "isatty", lambda: True)
    assert run(["evaluate", "--model", str(tiny_policy), "--paths", str(paths), "--runs", "2",
                "--out", str(tmp_path / "out")]) == 0
    err = capsys.readouterr().err
    assert "evaluate: 100%" in err
    assert "2/2" in err


_LIGHT = """
import sys
from ros_jackal_ext.cli import main
code = main(sys.argv[1:])
print(code, sorted(m for m in ("torch", "numba", "matplotlib") if m in sys.modules))
"""


@pytest.mark.parametrize(("argv", "where"), [
    (["evaluate", "--model", "extended_fast", "--paths", "{tmp}/none.yaml", "--out", "{tmp}/o"],
     "{tmp}/none.yaml: file not found"),
    (["robustness", "--model", "extended_fast", "--paths", "{tmp}/none.yaml", "--out",
      "{tmp}/o"], "{tmp}/none.yaml: file not found"),
    (["barn", "--model", "barn", "--worlds", "{tmp}/none", "--out", "{tmp}/o"],
     "{tmp}/none: --worlds: no such file or folder"),
])
def test_a_missing_input_is_refused_before_the_heavy_imports(argv, where, tmp_path):
    """Issue 26: a missing --paths took 3-10 s (torch, numba) to be reported."""
    argv = [a.format(tmp=tmp_path) for a in argv]
    done = subprocess.run([sys.executable, "-c", _LIGHT, *argv], capture_output=True,
                          text=True, timeout=120)
    assert done.stdout.split() == ["2", "[]"]
    assert where.format(tmp=tmp_path) in done.stderr
    assert not (tmp_path / "o").exists()
