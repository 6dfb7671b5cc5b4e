"""``ros_jackal_ext barn``: the BARN Challenge protocol (run.py / report_test.py) on BARN folders.

Small BARN-layout folders (``world_<i>.world`` + ``path_files/path_<i>.npy``) are written here;
one ``shared`` test runs two of the challenge's own worlds.
"""

import json
import math
import os
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from ros_jackal_ext.cli import main
from ros_jackal_ext.envs.backends import SimBackend
from ros_jackal_ext.errors import ConfigError, RosJackalExtError
from ros_jackal_ext.evaluation.barn import (
    BARN_COLUMNS,
    BARN_GOAL,
    BARN_START,
    JOURNAL,
    SUMMARY_KEYS,
    BarnEntry,
    BarnSettings,
    ProtocolClock,
    _journal_header,
    _read_journal,
    _write_lines,
    barn_outcome,
    barn_score,
    grid_to_metres,
    load_barn_worlds,
    optimal_length,
    parse_ids,
    reference_path,
    run_barn,
)
from ros_jackal_ext.evaluation.path_sets import TestPath
from ros_jackal_ext.evaluation.results import COLUMNS, compare, read_result_dir
from ros_jackal_ext.evaluation.runner import make_eval_env, run_path
from ros_jackal_ext.navigation.stack import NavigationStack
from ros_jackal_ext.rl_algos.nets import NetSizes
from ros_jackal_ext.sim.geometry import Bounds, Box, Cylinder, World
from ros_jackal_ext.sim.sdf import load_world, save_world

BARN_CHALLENGE = Path(__file__).resolve().parents[3] / "shared/reference_worlds/barn_challenge"
"""The challenge's worlds 0-99 in ../shared (validation inputs, never copied here)."""
CELLS = np.array([[15, 0], [15, 30]])
"""A straight reference path up x = -2.325 m through the field (y 5.075 -> 9.575 m)."""


def barn_folder(root, ids=(0, 1), cylinders_at=((-1.0, 7.0), (-3.5, 6.0))):
    """A BARN-layout folder: side walls like BARN's (x = -4.5 and 0), a few cylinders."""
    root.mkdir(parents=True, exist_ok=True)
    (root / "path_files").mkdir(exist_ok=True)
    for i in ids:
        walls = (Box("wall_l", -4.6, 5.0, 0.0, 0.2, 10.0), Box("wall_r", 0.1, 5.0, 0.0, 0.2, 10.0),
                 Box("wall_b", -2.25, -0.1, 0.0, 4.9, 0.2))
        cyl = tuple(Cylinder(f"c{k}", x + 0.1 * i, y, 0.075)
                    for k, (x, y) in enumerate(cylinders_at))
        save_world(World(f"world_{i}", walls, cyl, Bounds(-4.5, 0.0, 0.0, 9.6)),
                   root / f"world_{i}.world")
        np.save(root / "path_files" / f"path_{i}.npy", CELLS + np.array([i, 0]))
    return root


# -- the reference path --------------------------------------------------------------------------

def test_grid_cells_convert_to_metres_as_run_py():
    xy = grid_to_metres(np.array([[0, 0], [30, 29], [15, 10]]))
    assert xy == pytest.approx(np.array([[-4.575, 5.075], [-0.075, 9.425], [-2.325, 6.575]]))


def test_optimal_length_prepends_the_start_and_appends_the_goal():
    points = reference_path(CELLS)
    assert points[0] == pytest.approx(BARN_START[:2])
    assert points[-1] == pytest.approx(BARN_GOAL)
    by_hand = math.hypot(0.075, 2.075) + 4.5 + math.hypot(0.075, 3.425)
    assert optimal_length(CELLS) == pytest.approx(by_hand, abs=1e-12)


def test_a_folder_gives_each_world_its_own_reference_length(tmp_path):
    worlds = load_barn_worlds(barn_folder(tmp_path / "b", ids=(0, 3)), None)
    assert [w.idx for w in worlds] == [0, 3]
    shifted = math.hypot(0.075 - 0.45, 2.075) + 4.5 + math.hypot(0.075 - 0.45, 3.425)
    assert worlds[1].length == pytest.approx(shifted)


# -- the protocol: clock, termination, metric ------------------------------------------------------

def outcome(times, ys, collided=None, length=10.0, x=-2.25):
    """A run straight up x = -2.25 (samples at the given times and y)."""
    poses = np.array([[x, y, 1.57] for y in ys])
    hits = np.zeros(len(times), bool) if collided is None else np.array(collided)
    return barn_outcome(np.array(times, float), poses, hits, length)


@pytest.mark.parametrize(("t", "metric"), [
    (7.0, 5.0 / 10.0),   # faster than 2 t_opt: clipped to 2 t_opt, the 0.5 ceiling
    (10.0, 0.5), (20.0, 0.25),
    (50.0, 5.0 / 40.0),  # slower than 8 t_opt: clipped to 8 t_opt
])
def test_metric_clips_the_time_at_2_and_8_optimal_times(t, metric):
    # t_opt = 10 m / 2 m/s = 5 s; the clock starts at 1 s (0.1 m moved), the goal reached at 1 + t
    out = outcome([0.0, 1.0, 1.0 + t], [3.0, 3.1, 12.5])
    assert out.status == "succeeded"
    assert out.time == pytest.approx(t)
    assert out.metric == pytest.approx(metric)
    assert out.optimal_time == 5.0


def test_clock_start_is_interpolated_between_samples():
    out = outcome([0.0, 1.0, 2.0, 30.0], [3.0, 3.05, 3.15, 12.1])
    assert out.clock_start == pytest.approx(1.5)
    assert out.time == pytest.approx(28.5)


def test_success_needs_1_m_of_the_goal():
    assert outcome([0.0, 1.0, 20.0], [3.0, 3.1, 11.95]).status == "timeout"  # 1.05 m: not yet
    assert outcome([0.0, 1.0, 20.0], [3.0, 3.1, 12.0]).status == "succeeded"  # 1.0 m


def test_collision_ends_the_run_and_wins_over_the_goal():
    out = outcome([0.0, 1.0, 5.0, 9.0], [3.0, 3.1, 6.0, 12.5], [False, False, True, False])
    assert (out.status, out.time, out.metric) == ("collided", pytest.approx(4.0), 0.0)
    assert outcome([0.0, 1.0, 9.0], [3.0, 3.1, 12.5], [False, False, True]).status == "collided"


def test_timeout_100_s_after_the_clock_start_counts_100_s():
    out = outcome([0.0, 2.0, 101.0, 102.1], [3.0, 3.1, 8.0, 12.5])
    assert (out.status, out.time, out.metric) == ("timeout", 100.0, 0.0)
    # the goal at 99.9 s is still a success
    assert outcome([0.0, 2.0, 101.9], [3.0, 3.1, 12.5]).status == "succeeded"


def test_a_robot_that_never_moves_times_out_100_s_after_the_reset():
    out = outcome([0.0, 50.0, 100.0], [3.0, 3.05, 3.05])
    assert (out.status, out.time, out.clock_start) == ("timeout", 100.0, None)


class _Straight:
    """A driver that always commands (v, 0)."""

    sizes, time_step = NetSizes(), 0.2

    def __init__(self, v: float) -> None:
        self.v = v

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        return np.array([self.v, 0.0], np.float32)


def test_live_runs_stop_where_the_protocol_ends_them(tmp_path):
    """Through the real runner: a standing robot at 100 s, a slow straight drive at 1 m."""
    (world,) = load_barn_worlds(barn_folder(tmp_path / "b", ids=(0,), cylinders_at=()), None)
    env, tap = make_eval_env(SimBackend(), barn_score(), success_radius=1.0)
    path = TestPath(world.name, BARN_START, BARN_GOAL, world.length, str(world.world))
    ends = {}
    for name, v in (("stand", 0.0), ("drive", 0.5)):
        stack = NavigationStack(_Straight(v), env.config)
        record = run_path(env, tap, stack, path, 0, barn_score(), seed=0, success_radius=1.0,
                          until=ProtocolClock())
        s = record.samples
        ends[name] = (barn_outcome(s.times, s.poses, s.collided, world.length), s)
    env.close()
    stand, s = ends["stand"]
    assert stand.status == "timeout"
    assert s.times[-1] == pytest.approx(100.0)  # not the step cap (201 s)
    drive, s = ends["drive"]
    assert drive.status == "succeeded"
    assert math.dist(s.poses[-1, :2], BARN_GOAL) <= 1.0 < math.dist(s.poses[-2, :2], BARN_GOAL)
    assert drive.time == pytest.approx(s.times[-1] - drive.clock_start)
    assert 17.5 < drive.time < 18.5  # 9 m at 0.5 m/s after a 0.1 m start
    assert drive.metric == pytest.approx(drive.optimal_time / drive.time)  # inside the clips


# -- --ids and input checks ------------------------------------------------------------------------

def test_ids_take_ranges_and_singles():
    assert parse_ids("0-2,5, 7-8") == (0, 1, 2, 5, 7, 8)
    assert parse_ids("3,1-3") == (1, 2, 3)  # sorted, once each


@pytest.mark.parametrize("text", ["", "a", "5-3", "1,,2", "-1", "2-", "1.5", "\u0661",
                                  "0-999999999", "10000"])
def test_bad_ids_are_errors_naming_the_option(text):
    with pytest.raises(ConfigError, match="--ids"):
        parse_ids(text)


def test_bad_ids_on_the_command_line_are_one_line(tmp_path, tiny_policy, capsys):
    folder = barn_folder(tmp_path / "b")
    code = main(["barn", "--model", str(tiny_policy), "--worlds", str(folder), "--ids", "4-2",
                 "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err
    assert code == 2
    assert err.count("\n") == 1
    assert "--ids" in err
    assert "Traceback" not in err


@pytest.mark.parametrize(("option", "value"), [("--planner", "astar"), ("--lookahead", "2")])
def test_bad_planner_options_on_the_command_line_are_one_line(tmp_path, tiny_policy, capsys,
                                                              option, value):
    folder = barn_folder(tmp_path / "b")
    code = main(["barn", "--model", str(tiny_policy), "--worlds", str(folder), option, value,
                 "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err
    assert code == 2
    assert err.count("\n") == 1
    assert option in err
    assert "Traceback" not in err
    assert not (tmp_path / "out").exists()


@pytest.mark.slow  # over 9 s on 2 cores: the slow tier
def test_a_recovery_sweep_records_its_planner_and_resumes_only_with_it(tmp_path):
    folder = barn_folder(tmp_path / "b")
    out = tmp_path / "out"
    summary = run_barn(BarnSettings("dwa", folder, out, planner="recovery", lookahead=2.0),
                       log=lambda _: None)
    assert summary["runs"] == 2
    meta = json.loads((out / "meta.json").read_text())
    assert (meta["planner"], meta["lookahead"], meta["label"]) == ("recovery", 2.0,
                                                                  "dwa + recovery")
    default = tmp_path / "default"  # the lookahead a run used, never None
    run_barn(BarnSettings("dwa", folder, default, planner="global", ids="0"), log=lambda _: None)
    assert json.loads((default / "meta.json").read_text())["lookahead"] == 1.0
    assert "run.py's clock" in (default / "results.md").read_text()
    header = json.loads((out / JOURNAL).read_text().splitlines()[0])
    assert (header["planner"], header["lookahead"]) == ("recovery", 2.0)
    for planner, lookahead in (("global", 2.0), ("recovery", None)):
        with pytest.raises(ConfigError, match="--resume"):
            run_barn(BarnSettings("dwa", folder, out, planner=planner, lookahead=lookahead,
                                  resume=True))


def test_missing_path_file_is_named_before_any_run(tmp_path, tiny_policy):
    folder = barn_folder(tmp_path / "b")
    (folder / "path_files" / "path_1.npy").unlink()
    with pytest.raises(ConfigError, match=r"path_1\.npy"):
        run_barn(BarnSettings(str(tiny_policy), folder, tmp_path / "out"))
    assert not (tmp_path / "out").exists()


def test_an_id_outside_the_folder_is_named(tmp_path, tiny_policy):
    folder = barn_folder(tmp_path / "b")
    with pytest.raises(ConfigError, match=r"world_7\.world.*--ids.*0-1"):
        run_barn(BarnSettings(str(tiny_policy), folder, tmp_path / "out", ids="0,7"))
    assert not (tmp_path / "out").exists()


def test_a_world_that_fails_to_load_is_named(tmp_path, tiny_policy):
    folder = barn_folder(tmp_path / "b")
    (folder / "world_1.world").write_text("<sdf><world>")
    with pytest.raises(RosJackalExtError, match=r"world_1\.world"):
        run_barn(BarnSettings(str(tiny_policy), folder, tmp_path / "out"))
    assert not (tmp_path / "out").exists()


def test_a_malformed_path_file_is_named(tmp_path, tiny_policy):
    folder = barn_folder(tmp_path / "b")
    np.save(folder / "path_files" / "path_0.npy", np.zeros(3))
    with pytest.raises(ConfigError, match=r"path_0\.npy.*\[N > 0, 2\]"):
        run_barn(BarnSettings(str(tiny_policy), folder, tmp_path / "out"))


def _huge_header(path):
    path.write_bytes(b"\x93NUMPY\x01\x00\x76\x00{'descr': '<f8', 'fortran_order': False, "
                     b"'shape': (1000000000000, 2), }" + b" " * 40 + b"\n")


@pytest.mark.timeout(60)
@pytest.mark.parametrize(("write", "expected"), [
    (lambda p: p.write_bytes(b""), "expected a .npy array"),
    (_huge_header, "expected a .npy array"),
    (lambda p: np.save(p, np.array([[1.0, 2.0], [np.nan, 3.0]])), r"row 1"),
    (lambda p: np.save(p, np.array([[1.0, np.inf]])), r"row 0"),
    (lambda p: np.save(p, np.array([[1e12, 2.0]])), r"within \+-1000"),
    (lambda p: np.save(p, np.array([[1 + 2j, 2.0]])), r"real numbers, got complex128"),
    (lambda p: np.save(p, np.array([[{}, 1]], dtype=object), allow_pickle=True),
     "expected a .npy array"),
    (lambda p: os.mkfifo(p), "expected a regular file, got a FIFO"),
])
def test_a_bad_path_file_is_one_error_naming_it(tmp_path, tiny_policy, write, expected):
    folder = barn_folder(tmp_path / "b")
    path = folder / "path_files" / "path_0.npy"
    path.unlink()
    write(path)
    with pytest.raises(ConfigError, match=rf"path_0\.npy: .*{expected}"):
        run_barn(BarnSettings(str(tiny_policy), folder, tmp_path / "out"))
    assert not (tmp_path / "out").exists()  # nothing written before the inputs are checked


@pytest.mark.parametrize("make", ["file", "under_file"])
def test_an_out_that_cannot_be_a_folder_is_one_error(tmp_path, tiny_policy, make):
    folder = barn_folder(tmp_path / "b")
    (tmp_path / "taken").write_text("x")
    out = tmp_path / "taken" if make == "file" else tmp_path / "taken" / "sub"
    with pytest.raises(ConfigError, match=r"--out: expected a folder that can be created"):
        run_barn(BarnSettings(str(tiny_policy), folder, out))


# -- the sweep -----------------------------------------------------------------------------------

def journal_runs(out):
    return [json.loads(line) for line in (out / JOURNAL).read_text().splitlines()[1:]]


def test_one_run_sweep_is_deterministic_and_unjittered(tmp_path, tiny_policy):
    folder = barn_folder(tmp_path / "b")
    for k in range(2):
        run_barn(BarnSettings(str(tiny_policy), folder, tmp_path / f"out{k}"), log=lambda _: None)
    a, b = ((tmp_path / f"out{k}" / "results.csv").read_bytes() for k in range(2))
    assert a == b
    for entry in journal_runs(tmp_path / "out0"):
        assert entry["start"] == list(BARN_START)
        assert entry["poses"][0] == pytest.approx(list(BARN_START))


def test_three_runs_jitter_the_start_within_bounds(tmp_path, tiny_policy):
    folder = barn_folder(tmp_path / "b", ids=(0,))
    run_barn(BarnSettings(str(tiny_policy), folder, tmp_path / "out", runs=3, seed=4),
             log=lambda _: None)
    starts = np.array([e["start"] for e in journal_runs(tmp_path / "out")])
    delta = starts - np.array(BARN_START)
    assert np.all(np.abs(delta) <= 0.05)
    assert np.all(delta != 0.0)
    assert len({tuple(s) for s in starts}) == 3
    firsts = np.array([e["poses"][0] for e in journal_runs(tmp_path / "out")])
    assert firsts == pytest.approx(starts)  # each run really started there
    rows = read_result_dir(tmp_path / "out").rows
    assert [r["run"] for r in rows] == ["0", "1", "2"]
    again = tmp_path / "again"  # the same seed draws the same starts
    run_barn(BarnSettings(str(tiny_policy), folder, again, runs=3, seed=4), log=lambda _: None)
    assert np.array([e["start"] for e in journal_runs(again)]) == pytest.approx(starts)


class SweepKilledError(Exception):
    """Stands for a kill between two runs."""


def test_resume_continues_without_duplicates_and_summary_only_when_complete(tmp_path,
                                                                            tiny_policy):
    folder = barn_folder(tmp_path / "b", ids=(0, 1, 2))
    out = tmp_path / "out"

    def stop_after_first(line):
        raise SweepKilledError(line)

    with pytest.raises(SweepKilledError):
        run_barn(BarnSettings(str(tiny_policy), folder, out), log=stop_after_first)
    assert [e["world_idx"] for e in journal_runs(out)] == [0]
    assert not (out / "summary.json").exists()
    assert not (out / "results.csv").exists()
    with (out / JOURNAL).open("a") as handle:  # a torn append, as a kill mid-write leaves
        handle.write('{"world_idx": 1, "run": 0, "tim')
    with pytest.raises(ConfigError, match="--resume"):  # settings must match
        run_barn(BarnSettings(str(tiny_policy), folder, out, seed=1, resume=True))
    with pytest.raises(ConfigError, match="--out"):  # no silent restart over a sweep
        run_barn(BarnSettings(str(tiny_policy), folder, out))
    lines = []
    summary = run_barn(BarnSettings(str(tiny_policy), folder, out, resume=True), log=lines.append)
    assert lines[0].startswith("resuming: 1 runs")
    assert len(lines) == 3  # worlds 1 and 2 only
    assert [(e["world_idx"], e["run"]) for e in journal_runs(out)] == [(0, 0), (1, 0), (2, 0)]
    assert json.loads((out / "summary.json").read_text()) == summary
    assert summary["runs"] == 3
    fresh = tmp_path / "fresh"
    run_barn(BarnSettings(str(tiny_policy), folder, fresh), log=lambda _: None)
    assert (out / "results.csv").read_bytes() == (fresh / "results.csv").read_bytes()


def test_resume_refuses_a_model_file_overwritten_between_runs(tmp_path, random_policy):
    folder = barn_folder(tmp_path / "b", ids=(0, 1))
    model, out = tmp_path / "model.safetensors", tmp_path / "out"
    model.write_bytes(random_policy(seed=1).read_bytes())

    def stop_after_first(line):
        raise SweepKilledError(line)

    with pytest.raises(SweepKilledError):
        run_barn(BarnSettings(str(model), folder, out), log=stop_after_first)
    model.write_bytes(random_policy(seed=2).read_bytes())  # same path, other weights
    with pytest.raises(ConfigError, match=r"runs.jsonl: --resume: .*model_sha256"):
        run_barn(BarnSettings(str(model), folder, out, resume=True))
    model.write_bytes(random_policy(seed=1).read_bytes())  # the original content resumes
    summary = run_barn(BarnSettings(str(model), folder, out, resume=True), log=lambda _: None)
    assert summary["runs"] == 2


@pytest.mark.parametrize("bad", ["[1, 2]", '{"world_idx": 1, "run": 0}', "{not json",
                                 '{"world_idx": "1", "run": 0, "start": [], "times": [], '
                                 '"poses": [], "collided": [], "return": 0, "plan": []}'])
def test_a_journal_line_that_is_no_run_is_dropped_with_a_warning_and_redone(tmp_path,
                                                                             tiny_policy, bad):
    folder = barn_folder(tmp_path / "b", ids=(0, 1))
    out = tmp_path / "out"

    def stop_after_first(line):
        raise SweepKilledError(line)

    with pytest.raises(SweepKilledError):
        run_barn(BarnSettings(str(tiny_policy), folder, out), log=stop_after_first)
    with (out / JOURNAL).open("a") as handle:
        handle.write(bad + "\n")
    lines = []
    summary = run_barn(BarnSettings(str(tiny_policy), folder, out, resume=True),
                       log=lines.append)
    assert any(line.startswith(f"{out / JOURNAL}: ") and "dropped" in line for line in lines)
    assert summary["runs"] == 2
    assert [(e["world_idx"], e["run"]) for e in journal_runs(out)] == [(0, 0), (1, 0)]


HEAD_JOURNAL = Path(__file__).parent / "data" / "barn_journal_head.jsonl"
"""A journal the untyped-dict writer wrote (dwa, two worlds x two jittered runs, and one
DynaBARN run with contact kinds and tracks), before the entries were BarnEntry."""


def test_a_journal_written_before_the_typed_entries_reads_and_rewrites_byte_for_byte(tmp_path):
    warnings = []
    header, entries = _read_journal(HEAD_JOURNAL, warnings.append)
    assert not warnings
    assert [e.key for e in entries] == [(0, 0), (0, 1), (1, 0), (1, 1), (0, 0)]
    assert entries[-1].dynamic is not None
    assert entries[-1].tracks
    assert all(e.dynamic is None and e.tracks is None for e in entries[:-1])
    copy = tmp_path / JOURNAL
    _write_lines(copy, header, entries)
    assert copy.read_bytes() == HEAD_JOURNAL.read_bytes()
    for entry in entries:  # and each entry alone, through its JSON object
        assert BarnEntry.from_json(json.loads(json.dumps(entry.to_json()))) == entry


@pytest.mark.parametrize(("data", "problem"), [
    ([1, 2], "expected a JSON object, got list"),
    ({"world_idx": 1, "run": 0}, "expected the keys"),
    ({"world_idx": True, "run": 0, "start": [], "times": [], "poses": [], "collided": [],
      "return": 0, "plan": []}, "expected integer world_idx and run"),
    ({"world_idx": 1, "run": 0, "start": [], "times": [], "poses": [], "collided": [],
      "return": 0, "plan": []}, r"expected as many poses and contacts as times \(>= 1\)"),
    ({"world_idx": 1, "run": 0, "start": [], "times": [0.0], "poses": [[0, 0, 0]],
      "collided": [False], "return": None, "plan": []}, "expected a number for return"),
])
def test_an_entry_that_is_no_run_is_one_error_naming_its_line(data, problem):
    with pytest.raises(ConfigError, match=rf"^runs.jsonl: entry 3: {problem}"):
        BarnEntry.from_json(data, where="runs.jsonl: entry 3")


def test_resume_of_a_journal_written_before_the_typed_entries(tmp_path, tiny_policy):
    """World 0's run from the old writer's journal is kept as it was; world 1 is run."""
    folder = barn_folder(tmp_path / "b", ids=(0, 1))
    out = tmp_path / "out"
    settings = BarnSettings("dwa", folder, out, runs=2, seed=3, resume=True)
    old_lines = HEAD_JOURNAL.read_text().splitlines(keepends=True)[1:3]  # world 0, runs 0 and 1
    header = _journal_header(settings, load_barn_worlds(folder, None))
    out.mkdir()
    (out / JOURNAL).write_text(json.dumps(header) + "\n" + "".join(old_lines))
    lines = []
    summary = run_barn(settings, log=lines.append)
    assert lines[0].startswith("resuming: 2 runs")
    assert summary["runs"] == 4
    kept = (out / JOURNAL).read_text().splitlines(keepends=True)
    assert kept[1:3] == old_lines
    assert [(e["world_idx"], e["run"]) for e in journal_runs(out)] == [(0, 0), (0, 1),
                                                                        (1, 0), (1, 1)]


def _sorted_journal(out):
    header, *runs = (out / JOURNAL).read_text().splitlines()
    return header, sorted(runs, key=lambda line: (json.loads(line)["world_idx"],
                                                  json.loads(line)["run"]))


def _same_results(out, reference):
    for file in ("results.csv", "summary.json"):
        assert (out / file).read_bytes() == (reference / file).read_bytes(), file
    assert _sorted_journal(out) == _sorted_journal(reference)


def test_jobs_2_writes_what_jobs_1_writes_and_records_one_bag_per_run(tmp_path, tiny_policy):
    """--jobs 2: the same results.csv, summary.json and journal entries as --jobs 1 (only the
    journal's order may differ); each worker records the bags of its own runs."""
    folder = barn_folder(tmp_path / "b", ids=(0, 1))
    for name, jobs in (("one", 1), ("two", 2)):
        run_barn(BarnSettings(str(tiny_policy), folder, tmp_path / name, runs=2, seed=5,
                              jobs=jobs, record_bags=tmp_path / f"bags_{name}"),
                 log=lambda _: None)
    _same_results(tmp_path / "two", tmp_path / "one")
    assert sorted(f.name for f in (tmp_path / "bags_two").iterdir()) == [
        f"world_{i}-run{k}.bag" for i in (0, 1) for k in (0, 1)]


@pytest.mark.slow  # three sweeps, two with two workers each: 10-16 s on 2 cores
def test_a_killed_jobs_2_sweep_resumes_to_what_jobs_1_writes(tmp_path, tiny_policy):
    folder = barn_folder(tmp_path / "b", ids=(0, 1, 2))
    settings = BarnSettings(str(tiny_policy), folder, tmp_path / "killed", runs=2, seed=5, jobs=2)
    run_barn(replace(settings, out=tmp_path / "one", jobs=1), log=lambda _: None)
    seen = []

    def kill_after_two(line):
        seen.append(line)
        if len(seen) == 2:
            raise SweepKilledError(line)

    with pytest.raises(SweepKilledError):
        run_barn(settings, log=kill_after_two)
    assert len(journal_runs(tmp_path / "killed")) == 2
    assert not (tmp_path / "killed" / "results.csv").exists()
    lines = []
    run_barn(replace(settings, resume=True), log=lines.append)
    assert lines[0] == f"resuming: 2 runs in {tmp_path / 'killed' / JOURNAL}, 4 to go"
    assert len(lines) == 5
    _same_results(tmp_path / "killed", tmp_path / "one")


@pytest.mark.parametrize(("extra", "expected"), [
    (["--jobs", "0"], "--jobs: expected an integer >= 1, got 0"),
    (["--jobs", "2", "--backend", "ros"], "--jobs: expected 1 with --backend ros"),
])
def test_bad_jobs_on_the_command_line_are_one_line(tmp_path, tiny_policy, capsys, extra,
                                                   expected):
    folder = barn_folder(tmp_path / "b")
    code = main(["barn", "--model", str(tiny_policy), "--worlds", str(folder), *extra,
                 "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err
    assert code == 2
    assert err.count("\n") == 1
    assert expected in err
    assert not (tmp_path / "out").exists()


def test_result_directory_columns_summary_and_compare(tmp_path, tiny_policy, capsys):
    folder = barn_folder(tmp_path / "b")
    out = tmp_path / "out"
    code = main(["barn", "--model", str(tiny_policy), "--worlds", str(folder), "--out", str(out)])
    printed = capsys.readouterr().out
    assert code == 0
    summary = json.loads((out / "summary.json").read_text())
    assert tuple(summary) == SUMMARY_KEYS
    header = (out / "results.csv").read_text().splitlines()[0].split(",")
    assert header == [*COLUMNS, *BARN_COLUMNS]
    rows = read_result_dir(out).rows  # the standard reader takes it
    assert [r["world_idx"] for r in rows] == ["0", "1"]
    n = len(rows)
    assert summary["runs"] == n
    assert summary["avg_time"] == pytest.approx(np.mean([float(r["time"]) for r in rows]))
    assert summary["avg_metric"] == pytest.approx(np.mean([float(r["metric"]) for r in rows]))
    for key, col in (("avg_success", "success"), ("avg_collision", "collided"),
                     ("avg_timeout", "timeout")):
        assert summary[key] == pytest.approx(np.mean([r[col] == "yes" for r in rows]))
    assert sum(r[c] == "yes" for r in rows for c in ("success", "collided", "timeout")) == n
    low, high = summary["success_ci95"]
    assert 0.0 <= low <= summary["avg_success"] <= high <= 1.0
    assert (f"Avg Time: {summary['avg_time']:.4f}, Avg Metric: {summary['avg_metric']:.4f}, "
            f"Avg Success: {summary['avg_success']:.4f}") in printed
    md = (out / "results.md").read_text()
    assert "## BARN Challenge protocol" in md
    assert "| world_1 | 1 |" in md
    assert (out / "world_0.png").stat().st_size > 10_000
    assert (out / "world_1.png").is_file()
    compare([out, out], ["a", "b"], tmp_path / "cmp")
    assert "world_0" in (tmp_path / "cmp" / "compare.md").read_text()


# -- the challenge's own worlds -------------------------------------------------------------

@pytest.mark.shared
def test_two_challenge_worlds_end_to_end(tmp_path, tiny_policy):
    folder = BARN_CHALLENGE
    worlds = load_barn_worlds(folder, (0, 50))
    for w in worlds:  # the conversion puts the reference path between the cylinders
        world = load_world(w.world)
        centres = np.array([(c.x, c.y) for c in world.cylinders])
        gaps = np.hypot(*(w.reference[1:-1, None, :] - centres[None]).transpose(2, 0, 1))
        assert gaps.min() > 0.3
        assert 10.0 < w.length < 20.0  # 10 m straight, plus the detours of the path
    summary = run_barn(BarnSettings(str(tiny_policy), folder, tmp_path / "out", ids="0,50"),
                       log=lambda _: None)
    assert summary["runs"] == 2
    rows = read_result_dir(tmp_path / "out").rows
    assert [r["world_idx"] for r in rows] == ["0", "50"]
    assert [r["optimal_time"] for r in rows] == [f"{w.length / 2:.4f}" for w in worlds]
    assert (tmp_path / "out" / "world_50.png").is_file()


@pytest.fixture(scope="module")
def ten_hz_policy(random_policy):
    """A random actor (seeded) whose file says it was trained at 0.1 s per action."""
    return random_policy(seed=3, time_step=0.1)


@pytest.mark.parametrize("period", [0.1, 0.2])
def test_runs_step_at_the_policy_files_period(tmp_path, tiny_policy, ten_hz_policy, period):
    folder = barn_folder(tmp_path / "b", ids=(0,))
    model = ten_hz_policy if period == 0.1 else tiny_policy
    run_barn(BarnSettings(str(model), folder, tmp_path / "out"), log=lambda _: None)
    (entry,) = journal_runs(tmp_path / "out")
    assert len(entry["times"]) > 3
    np.testing.assert_allclose(np.diff(entry["times"]), period, atol=1e-9)


@pytest.mark.ros
@pytest.mark.parametrize(("period", "planner"), [(0.2, "global"), (0.1, "global"),
                                                 (0.2, "recovery")])
def test_ros_backend_gives_the_in_process_results(tmp_path, tiny_policy, ten_hz_policy,
                                                  still_policy, monkeypatch, period, planner):
    """``--backend ros`` (a private roscore + lock-step sim node) runs the same protocol.

    A 10 Hz policy needs the launched node to run 0.1 s lock-step periods. Its twice as many
    steps through the messages' float conversions may move a printed digit, so it is compared
    to 1e-3; at 5 Hz the files are identical. The recovery reads the same transitions the
    planner does, so it too cannot tell the backends apart: a policy that stands still is
    taken over after 5 s and driven to the goal either way.
    """
    from ros_jackal_ext.paths import package_root

    if not (package_root() / "catkin_ws/devel/setup.bash").is_file():
        pytest.skip("catkin workspace not built (run ./setup.sh)")
    monkeypatch.setenv("PATH", "/usr/bin:" + os.environ["PATH"])
    folder = barn_folder(tmp_path / "b", ids=(0,))
    model = {0.1: ten_hz_policy, 0.2: tiny_policy}[period]
    if planner == "recovery":
        model = still_policy
    for backend in ("sim", "ros"):
        run_barn(BarnSettings(str(model), folder, tmp_path / backend, planner=planner,
                              backend=backend), log=lambda _: None)
    sim, ros = ((tmp_path / b / "results.csv").read_text() for b in ("sim", "ros"))
    if period == 0.2:
        assert sim == ros
    (sim_row,), (ros_row,) = (read_result_dir(tmp_path / b).rows for b in ("sim", "ros"))
    assert ros_row.keys() == sim_row.keys()
    for key, value in sim_row.items():
        try:
            assert float(ros_row[key]) == pytest.approx(float(value), abs=1e-3), key
        except ValueError:
            assert ros_row[key] == value, key
    (entry,) = journal_runs(tmp_path / "ros")
    np.testing.assert_allclose(np.diff(entry["times"]), period, atol=1e-6)
    if planner == "recovery":
        assert sim_row["status"] == "succeeded"
        assert len(entry["plan"]) > 2  # the planner took over


@pytest.mark.shared
@pytest.mark.ros
@pytest.mark.slow  # three challenge worlds twice, once through a roscore and the sim node
def test_the_shipped_hybrid_over_ros_gives_the_in_process_outcomes(tmp_path, monkeypatch):
    """Issue 27: what scores is what ships; ``barn+dwa --planner recovery`` on three BARN
    worlds gives the same per-world outcomes in process and through ROS (worlds 63, 66 and 99:
    66 and 99 are the recovery's)."""
    from ros_jackal_ext.paths import package_root

    if not (package_root() / "catkin_ws/devel/setup.bash").is_file():
        pytest.skip("catkin workspace not built (run ./setup.sh)")
    monkeypatch.setenv("PATH", "/usr/bin:" + os.environ["PATH"])
    for backend in ("sim", "ros"):
        run_barn(BarnSettings("barn+dwa", BARN_CHALLENGE, tmp_path / backend, ids="63,66,99",
                              planner="recovery", backend=backend), log=lambda _: None)
    sim, ros = (read_result_dir(tmp_path / b).rows for b in ("sim", "ros"))
    assert [r["world_idx"] for r in ros] == ["63", "66", "99"]
    for sim_row, ros_row in zip(sim, ros, strict=True):
        assert (ros_row["success"], ros_row["collided"], ros_row["timeout"]) == \
            (sim_row["success"], sim_row["collided"], sim_row["timeout"]), sim_row["world_idx"]
        # the messages' float conversions may move a recovery's decision by a step (0.2 s),
        # a metric by about 0.002 (0.2502 in process, 0.2525 over ROS on one of five worlds)
        assert float(ros_row["metric"]) == pytest.approx(float(sim_row["metric"]), abs=0.01)
