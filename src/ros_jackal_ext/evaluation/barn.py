"""The BARN Challenge protocol (``ros_jackal_ext barn``): the challenge's own worlds and score.

The protocol is the challenge's ``run.py`` and ``report_test.py`` (Daffan/the-barn-challenge):

* start (-2.25, 3) facing +y (yaw 1.57), goal (-2.25, 13);
* the clock starts when the robot is 0.1 m from its start (``run.py`` waits for it to move);
  between two 0.2 s control samples the crossing is interpolated linearly (``run.py`` polls
  at 100 Hz there), so a policy is not charged for the step in which it starts;
* the run ends at the first sample that is collided (status ``collided``), 100 s or more after
  the clock's start (``timeout``) or within 1 m of the goal (``succeeded``), in that order of
  precedence, as ``run.py``'s loop and status test; a robot that never moves 0.1 m times out
  100 s after the reset (``run.py`` would wait forever);
* optimal length: the world's reference path (``path_files/path_<i>.npy``, grid cells, column 0
  -> x) in metres, x = c * 0.15 - 0.075 - 4.5, y = r * 0.15 + 0.075 + 5, with the start
  prepended and the goal appended; t_opt = length / 2 m/s;
* metric = success * t_opt / clip(t, 2 t_opt, 8 t_opt) (``score.barn_metric``, lower clip 2);
* report: the means over all runs of time (a timeout counts 100 s), metric, success, collision
  and timeout, printed as ``report_test.py`` prints them, from the 4-decimal values it reads.

A run is driven by the evaluation runner (``runner.run_path``) with the env's success radius at
1 m and :class:`ProtocolClock` as its extra stop rule; the outcome is then read from the run's
samples by the same clock (:func:`barn_outcome`), so stopping and scoring cannot disagree.

Every finished run is appended to ``OUT/runs.jsonl`` (samples, return, last plan; JSON floats
round-trip exactly), so ``--resume`` continues an interrupted sweep and rebuilds the same
records. When every requested run is in, the standard result directory is written by
``results.write_result_dir`` (BARN's columns through its ``extra``), then ``summary.json``.

``--suite dynabarn`` is run.py's branch for world_idx 300-359 (DynaBARN, moving cylinders that
Gazebo model plugins animate; ``--plugins DIR``, ``sim.sdf.load_world(plugins=)``): start
(11, 0, yaw 3.14), goal (-20, 0) relative to it, i.e. (-9, 0), the same clock, 1 m and 100 s.
Its optimal length is the 20 m straight line: run.py's ``GOAL_POSITION[0] - INIT_POSITION[0]``
is -31 m (a relative x minus an absolute one), with which ``np.clip(t, -31, -124)`` is always
-124 and every success scores 0.125. The cylinders move from the run's reset (sim time 0, the
phase Gazebo has when the world loads; docs/evaluation.md "DynaBARN" says why), through the
simulator's own world actors, so their motion follows the run's sim clock. The journal records
the plugins by content; the figures draw the walls (``OUT/worlds/world_<i>.world``, what
``compare`` redraws) and each cylinder's track.
"""

from __future__ import annotations

import contextlib
import hashlib
import io
import json
import math
import os
import re
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, replace
from functools import partial
from pathlib import Path
from typing import Any

import numpy as np

from ros_jackal_ext.atomic import atomic_write_text
from ros_jackal_ext.bags.recorder import BagRecorder
from ros_jackal_ext.config import from_dict
from ros_jackal_ext.envs.backends import Transition
from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.evaluation.cli_help import SUITES
from ros_jackal_ext.evaluation.path_sets import PathSet, TestPath, format_paths
from ros_jackal_ext.evaluation.results import FIGURE_RUNS, write_result_dir
from ros_jackal_ext.evaluation.runner import (
    CLOCK_START_S,
    bag_name,
    driver_backend,
    make_eval_env,
    run_path,
)
from ros_jackal_ext.evaluation.score import (
    BARN_CLIP_LATER,
    RunRecord,
    RunSamples,
    ScoreConfig,
    barn_metric,
    measure,
    preset,
)
from ros_jackal_ext.evaluation.statistics import wilson_interval
from ros_jackal_ext.evaluation.sweep import check_jobs, run_jobs
from ros_jackal_ext.files import NotRegularFileError, read_regular_bytes
from ros_jackal_ext.navigation.dwa import Driver, driver_sha256, load_driver
from ros_jackal_ext.navigation.stack import NavigationStack, planner_mode
from ros_jackal_ext.sim.sdf import load_world, save_world

__all__ = ["BARN_COLUMNS", "BARN_GOAL", "BARN_START", "DYNABARN_GOAL", "DYNABARN_LENGTH_M",
           "DYNABARN_START", "JOURNAL", "ROW_PRESET", "SUITES", "SUMMARY_KEYS", "BarnEntry",
           "BarnOutcome", "BarnSettings", "BarnWorld", "ProtocolClock", "barn_columns",
           "barn_markdown", "barn_outcome", "barn_score", "barn_summary", "grid_to_metres",
           "load_barn_worlds", "optimal_length", "parse_ids", "plugins_sha256", "reference_path",
           "report_line", "run_barn", "start_pose", "suite_plugins"]

BARN_START = (-2.25, 3.0, 1.57)
"""run.py's INIT_POSITION: x (m), y (m), yaw (rad)."""
BARN_GOAL = (-2.25, 13.0)
"""run.py's goal: (0, 10) relative to the start."""
DYNABARN_START = (11.0, 0.0, 3.14)
"""run.py's INIT_POSITION for world_idx >= 300: outside the field, facing -x."""
DYNABARN_GOAL = (-9.0, 0.0)
"""run.py's GOAL_POSITION (-20, 0), relative to the start."""
DYNABARN_LENGTH_M = 20.0
"""The straight line from start to goal (run.py's own -31 m is a sign error: module docstring)."""
CLOCK_START_M = 0.1
SUCCESS_RADIUS_M = 1.0
TIME_LIMIT_S = 100.0
OPTIMAL_SPEED = 2.0
JITTER_M = 0.05
JITTER_RAD = 0.05
CELL_M = 0.15
"""Grid cell: twice the cylinder radius (0.075 m)."""
X_SHIFT = -0.075 - 4.5
Y_SHIFT = 0.075 + 5.0
JOURNAL = "runs.jsonl"
_EPS = 1e-9

_WORLD_RE = re.compile(r"world_(\d+)\.world")


# -- geometry of the reference path --------------------------------------------------------------

def grid_to_metres(cells: np.ndarray) -> np.ndarray:
    """Reference-path cells [N, 2] (column 0 -> x, column 1 -> y) to metres, as run.py."""
    c = np.asarray(cells, dtype=np.float64)
    return np.column_stack([c[:, 0] * CELL_M + X_SHIFT, c[:, 1] * CELL_M + Y_SHIFT])


def reference_path(cells: np.ndarray) -> np.ndarray:
    """The path the optimal length is measured on: start, the cells in metres, goal."""
    return np.vstack([BARN_START[:2], grid_to_metres(cells), BARN_GOAL])


def optimal_length(cells: np.ndarray) -> float:
    """Polyline length (m) of :func:`reference_path`."""
    points = reference_path(cells)
    return float(np.hypot(*np.diff(points, axis=0).T).sum())


# -- the worlds -----------------------------------------------------------------------------------

@dataclass(frozen=True)
class BarnWorld:
    """One checked world of a BARN folder: its files, reference path, optimal length, protocol."""

    idx: int
    world: Path
    path_file: Path | None
    """The reference path's file; None for DynaBARN, which has none."""
    reference: np.ndarray
    """Start, reference path (m), goal: [N + 2, 2] (DynaBARN: start and goal)."""
    length: float
    """Optimal path length (m)."""
    start: tuple[float, float, float] = BARN_START
    """The protocol's start, before any jitter."""
    goal: tuple[float, float] = BARN_GOAL
    plugins: Path | None = None
    """DynaBARN: the folder of the plugins that move its cylinders."""

    @property
    def name(self) -> str:
        """The row and figure name, ``world_<i>``."""
        return f"world_{self.idx}"


MAX_ID = 9999
"""Largest world id ``--ids`` takes: BARN has 300 worlds, DynaBARN 60; a range to 999999999 would
build a billion-element set before any file is looked at."""


def parse_ids(text: str) -> tuple[int, ...]:
    """``--ids``: comma-separated inclusive ranges and single ids, e.g. ``0-49,60,70-79``.

    Sorted, without repeats (an id listed twice would be run twice and weigh double).

    Raises:
        ConfigError: empty, non-numeric, negative or reversed parts (field ``--ids``).
    """
    ids: set[int] = set()
    for part in text.split(","):
        item = part.strip()
        match = re.fullmatch(r"([0-9]+)(?:\s*-\s*([0-9]+))?", item, flags=re.ASCII)
        if match is None:
            msg = (f"expected comma-separated ids and inclusive ranges such as 0-49,60, "
                   f"got {item!r} in {text!r}")
            raise ConfigError(msg, where="barn", field="--ids")
        low = int(match.group(1))
        high = int(match.group(2)) if match.group(2) is not None else low
        if high < low:
            msg = f"expected a range low-high with low <= high, got {item!r}"
            raise ConfigError(msg, where="barn", field="--ids")
        if high > MAX_ID:
            msg = f"expected ids in [0, {MAX_ID}], got {item!r}"
            raise ConfigError(msg, where="barn", field="--ids")
        ids.update(range(low, high + 1))
    return tuple(sorted(ids))


MAX_PATH_FILE_BYTES = 1 << 20
"""A BARN path file holds a few hundred cells (kilobytes); a megabyte is not one of them."""
MAX_CELL = 1000
"""Largest |grid cell| index of a path: BARN's grids are 30 x 30 cells."""


def read_path_cells(path_file: Path, idx: int) -> np.ndarray:
    """World ``idx``'s reference path, grid cells [N > 0, 2] of finite real numbers.

    Read as bytes first (regular files only, at most :data:`MAX_PATH_FILE_BYTES`), so that a
    FIFO, a huge header or a pickled object is an error naming the file, never a hang or code.

    Raises:
        ConfigError: missing, not a regular file, too big, not a .npy array, or cells that are
            not finite real numbers within :data:`MAX_CELL`.
    """
    try:
        data = read_regular_bytes(path_file, limit=MAX_PATH_FILE_BYTES)
        cells: np.ndarray = np.asarray(np.load(io.BytesIO(data), allow_pickle=False))
    except FileNotFoundError as err:
        msg = f"expected the reference path of world {idx}, got no such file"
        raise ConfigError(msg, where=path_file, field="--worlds") from err
    except NotRegularFileError as err:
        raise ConfigError(str(err).removeprefix(f"{path_file}: "), where=path_file) from err
    except (OSError, ValueError, EOFError) as err:
        msg = f"expected a .npy array of grid cells ({str(err).splitlines()[0][:200]})"
        raise ConfigError(msg, where=path_file) from err
    real = np.issubdtype(cells.dtype, np.integer) or np.issubdtype(cells.dtype, np.floating)
    if cells.ndim != 2 or cells.shape[1] != 2 or len(cells) == 0 or not real:
        msg = f"expected grid cells [N > 0, 2] of real numbers, got {cells.dtype} {cells.shape}"
        raise ConfigError(msg, where=path_file, field="shape")
    bad = ~np.isfinite(cells) | (np.abs(cells) > MAX_CELL)
    if bad.any():
        row = int(np.flatnonzero(bad.any(axis=1))[0])
        msg = f"expected finite cells within +-{MAX_CELL}, got {cells[row].tolist()} in row {row}"
        raise ConfigError(msg, where=path_file, field="cells")
    return cells


def load_barn_worlds(directory: Path, ids: Sequence[int] | None,
                     plugins: Path | None = None) -> list[BarnWorld]:
    """Check and load ``world_<i>.world`` and ``path_files/path_<i>.npy`` of every id.

    ``ids`` None: every ``world_<i>.world`` in ``directory``. ``plugins``: the worlds are
    DynaBARN's, without path files, each loaded with the plugins that move its cylinders.
    Everything is checked before the first run, so a sweep does not stop at world 73 for a file
    that was never there (or a plugin: a missing one is named with its world and model).

    Raises:
        ConfigError: no such folder, an id without its world or path file, an unreadable or
            malformed path file (named).
        WorldError: a world that does not load (raised by ``sim.sdf.load_world``, naming it).
    """
    folder = Path(directory)
    if not folder.is_dir():
        msg = ("expected a folder holding world_<i>.world and path_files/path_<i>.npy"
               if plugins is None else "expected a folder holding world_<i>.world")
        raise ConfigError(msg, where=folder, field="--worlds")
    if plugins is not None and not plugins.is_dir():
        msg = "expected the folder of the plugins the worlds name (easylibobs_<k>.so)"
        raise ConfigError(msg, where=plugins, field="--plugins")
    present = sorted(int(m.group(1)) for f in folder.iterdir()
                     if (m := _WORLD_RE.fullmatch(f.name)) is not None)
    if ids is None:
        if not present:
            msg = "expected world_<i>.world files, got none"
            raise ConfigError(msg, where=folder, field="--worlds")
        ids = present
    worlds = []
    for idx in ids:
        world = folder / f"world_{idx}.world"
        if not world.is_file():
            span = f"{present[0]}-{present[-1]} ({len(present)} worlds)" if present else "none"
            msg = f"expected id {idx} in the folder (ids there: {span}), got no such file"
            raise ConfigError(msg, where=world, field="--ids")
        worlds.append(_static_world(world, idx) if plugins is None
                      else _dynabarn_world(world, idx, plugins))
    return worlds


def _static_world(world: Path, idx: int) -> BarnWorld:
    """A BARN world with its reference path, both checked (a failing world is named here)."""
    path_file = world.parent / "path_files" / f"path_{idx}.npy"
    cells = read_path_cells(path_file, idx)
    load_world(world)  # a world that fails to load fails here, named, before any run
    return BarnWorld(idx, world.resolve(), path_file.resolve(), reference_path(cells),
                     optimal_length(cells))


def _dynabarn_world(world: Path, idx: int, plugins: Path) -> BarnWorld:
    """A DynaBARN world, loaded with its plugins (a missing one fails here, named)."""
    load_world(world, plugins=plugins)
    line = np.array([DYNABARN_START[:2], DYNABARN_GOAL], dtype=np.float64)
    return BarnWorld(idx, world.resolve(), None, line, DYNABARN_LENGTH_M, DYNABARN_START,
                     DYNABARN_GOAL, plugins.resolve())


_PLUGIN_RE = re.compile(rb"<plugin\b[^>]*?\bfilename\s*=\s*['\"]([^'\"]+)['\"]")


def plugins_sha256(plugins: Path, worlds: Sequence[Path]) -> str:
    """SHA-256 over the plugin files the worlds name: each name and its content's SHA-256.

    What a resumable DynaBARN sweep records: the trajectories exist only in these files, so a
    plugin rebuilt or replaced between two runs would give a resumed sweep two benchmarks.
    Read after :func:`load_barn_worlds`, which has checked every model's plugin.
    """
    names = sorted({m.decode() for w in worlds for m in _PLUGIN_RE.findall(w.read_bytes())})
    digest = hashlib.sha256()
    for name in names:
        content = hashlib.sha256((plugins / name).read_bytes()).digest()
        digest.update(name.encode() + b"\0" + content)
    return digest.hexdigest()


def start_pose(seed: int, idx: int, run: int, runs: int,
               base: tuple[float, float, float] = BARN_START) -> tuple[float, float, float]:
    """The start of run ``run`` of world ``idx``: ``base``, jittered only when ``runs`` > 1.

    The jitter (uniform, +-0.05 m in x and y, +-0.05 rad) is drawn from (seed, world, run), so a
    resumed sweep and any subset of ids give every run the start it had in the full sweep.
    """
    x, y, yaw = base
    if runs <= 1:
        return x, y, yaw
    rng = np.random.default_rng([seed, idx, run])
    dx, dy = rng.uniform(-JITTER_M, JITTER_M, 2)
    dyaw = rng.uniform(-JITTER_RAD, JITTER_RAD)
    return x + float(dx), y + float(dy), yaw + float(dyaw)


# -- the protocol's clock and outcome -------------------------------------------------------------

@dataclass(frozen=True)
class BarnOutcome:
    """One run under the protocol."""

    status: str
    """``succeeded``, ``collided`` or ``timeout``."""
    time: float
    """s from the clock's start to the end (a timeout: 100)."""
    metric: float
    optimal_time: float
    clock_start: float | None
    """Sim time (s) at which the robot was 0.1 m from its start; None if it never was."""

    @property
    def success(self) -> bool:
        """Reached the goal before any collision and inside the time limit."""
        return self.status == "succeeded"


class ProtocolClock:
    """run.py's loop over a run's samples: starts the clock, says when and how the run ended.

    Fed every sample in order (:meth:`add`); as the runner's ``until`` stop rule it is called
    with each transition, and :func:`barn_outcome` feeds it a finished run's samples.
    """

    def __init__(self, goal: tuple[float, float] = BARN_GOAL) -> None:
        self.goal = goal
        self.start: tuple[float, float] | None = None
        self.t_reset = 0.0
        self.clock_start: float | None = None
        self.status: str | None = None
        self._last: tuple[float, float] = (0.0, 0.0)  # (time, moved) of the previous sample
        self.end_time = 0.0

    def add(self, t: float, x: float, y: float, collided: bool) -> str | None:
        """Take one sample; the run's status once it has ended, else None."""
        if self.status is not None:
            return self.status
        if self.start is None:  # the reset's sample: where the clock's 0.1 m is measured from
            self.start, self.t_reset, self._last = (x, y), t, (t, 0.0)
            return None
        moved = math.hypot(x - self.start[0], y - self.start[1])
        if self.clock_start is None and moved >= CLOCK_START_M:
            t0, m0 = self._last
            self.clock_start = t0 + (CLOCK_START_M - m0) / (moved - m0) * (t - t0)
        self._last = (t, moved)
        since = None if self.clock_start is None else t - self.clock_start
        if collided:
            self.status = "collided"
        elif since is not None and since >= TIME_LIMIT_S - _EPS:
            self.status = "timeout"
        elif since is not None and math.hypot(x - self.goal[0],
                                              y - self.goal[1]) <= SUCCESS_RADIUS_M:
            self.status = "succeeded"
        elif since is None and t - self.t_reset >= TIME_LIMIT_S - _EPS:
            self.status = "timeout"  # never started moving
        if self.status is not None:
            self.end_time = t
        return self.status

    def __call__(self, transition: Transition) -> bool:
        """The runner's stop rule: True once the protocol has ended the run."""
        pose = transition.pose
        return self.add(transition.time, pose.x, pose.y, bool(transition.collided)) is not None


def barn_outcome(times: np.ndarray, poses: np.ndarray, collided: np.ndarray,
                 length: float, goal: tuple[float, float] = BARN_GOAL) -> BarnOutcome:
    """The protocol's verdict on one run's samples (a run cut short without one: timeout).

    ``length`` is the world's optimal length (m).
    """
    clock = ProtocolClock(goal)
    status = None
    for t, (x, y, _), hit in zip(times, poses, collided, strict=True):
        status = clock.add(float(t), float(x), float(y), bool(hit))
        if status is not None:
            break
    if status is None:  # the backend ended the run first: nothing reached in time
        status = "timeout"
    if status == "timeout":
        time = TIME_LIMIT_S
    elif clock.clock_start is None:
        time = 0.0
    else:
        time = round(clock.end_time - clock.clock_start, 9)
    metric = barn_metric(success=status == "succeeded", time_s=time, optimal_distance=length,
                         lower_clip=BARN_CLIP_LATER, optimal_speed=OPTIMAL_SPEED)
    return BarnOutcome(status, time, metric, length / OPTIMAL_SPEED, clock.clock_start)


def barn_columns(idx: int, outcome: BarnOutcome) -> dict[str, str]:
    """The run's BARN columns of results.csv (``success`` replaces the thesis score's)."""
    flag = {True: "yes", False: "no"}
    return {"success": flag[outcome.success], "world_idx": str(idx), "status": outcome.status,
            "collided": flag[outcome.status == "collided"],
            "timeout": flag[outcome.status == "timeout"], "time": f"{outcome.time:.4f}",
            "metric": f"{outcome.metric:.4f}", "optimal_time": f"{outcome.optimal_time:.4f}"}


BARN_COLUMNS = ("world_idx", "status", "collided", "timeout", "time", "metric", "optimal_time")
"""Columns after results.COLUMNS in a BARN results.csv."""
SUMMARY_KEYS = ("avg_time", "avg_metric", "avg_success", "avg_collision", "avg_timeout",
                "success_ci95", "runs")


def barn_summary(rows: Sequence[dict[str, str]]) -> dict[str, Any]:
    """summary.json: report_test.py's five averages over all runs, the Wilson 95 % CI, runs.

    Averaged from the 4-decimal columns, as report_test.py reads run.py's file.
    """
    n = len(rows)
    wins = sum(r["success"] == "yes" for r in rows)
    low, high = wilson_interval(wins, n)
    return {"avg_time": float(np.mean([float(r["time"]) for r in rows])),
            "avg_metric": float(np.mean([float(r["metric"]) for r in rows])),
            "avg_success": wins / n,
            "avg_collision": float(np.mean([r["collided"] == "yes" for r in rows])),
            "avg_timeout": float(np.mean([r["timeout"] == "yes" for r in rows])),
            "success_ci95": [low, high], "runs": n}


def report_line(summary: dict[str, Any]) -> str:
    """The summary as report_test.py prints it."""
    return (f"Avg Time: {summary['avg_time']:.4f}, Avg Metric: {summary['avg_metric']:.4f}, "
            f"Avg Success: {summary['avg_success']:.4f}, "
            f"Avg Collision: {summary['avg_collision']:.4f}, "
            f"Avg Timeout: {summary['avg_timeout']:.4f}")


_HEADINGS = {"BARN": "BARN Challenge protocol", "DynaBARN": "DynaBARN protocol"}
_NOTES = {"BARN": "", "DynaBARN": (
    "t_opt is the 20 m straight line from (11, 0) to (-9, 0) over 2 m/s: run.py's own path "
    "length, GOAL_POSITION[0] - INIT_POSITION[0] = -31 m, is a sign error (with it every "
    "success would score 0.125). The cylinders move from the reset (sim time 0).\n\n")}


def barn_markdown(rows: Sequence[dict[str, str]], summary: dict[str, Any],
                  suite: str = "BARN") -> str:
    """results.md's BARN part: the five averages with the CI, and one line per world.

    ``suite``: ``BARN`` or ``DynaBARN`` (its heading, and the note on its path length).
    """
    low, high = summary["success_ci95"]
    lines = [f"## {_HEADINGS[suite]} (run.py / report_test.py)", "",
             "Times here run from the robot's first motion to the goal, as run.py's clock does; "
             "the thesis tables above count from the reset.", "",
             *([_NOTES[suite].rstrip("\n"), ""] if _NOTES[suite] else []),
             "| Avg Time (s) | Avg Metric | Avg Success (95 % CI) | Avg Collision | Avg Timeout "
             "| Runs |", "|---:|---:|---:|---:|---:|---:|",
             f"| {summary['avg_time']:.4f} | {summary['avg_metric']:.4f} | "
             f"{summary['avg_success']:.4f} ({low:.2f}-{high:.2f}) | "
             f"{summary['avg_collision']:.4f} | {summary['avg_timeout']:.4f} | "
             f"{summary['runs']} |", "",
             "### Per world", "",
             "| World | Runs | Success | Collided | Timeout | Time (s) | Metric | t_opt (s) |",
             "|---|---:|---:|---:|---:|---:|---:|---:|"]
    for idx in dict.fromkeys(r["world_idx"] for r in rows):
        own = [r for r in rows if r["world_idx"] == idx]
        lines.append(
            f"| world_{idx} | {len(own)} | {np.mean([r['success'] == 'yes' for r in own]):.2f} "
            f"| {np.mean([r['collided'] == 'yes' for r in own]):.2f} "
            f"| {np.mean([r['timeout'] == 'yes' for r in own]):.2f} "
            f"| {np.mean([float(r['time']) for r in own]):.2f} "
            f"| {np.mean([float(r['metric']) for r in own]):.4f} | {own[0]['optimal_time']} |")
    return "\n".join(lines) + "\n"


# -- the sweep ------------------------------------------------------------------------------------

@dataclass(frozen=True)
class BarnSettings:
    """What ``ros_jackal_ext barn`` was asked for."""

    model: str
    worlds: Path
    out: Path
    ids: str | None = None
    """``--ids`` as given; None: every world in the folder."""
    runs: int = 1
    seed: int = 0
    planner: str = "none"
    record_bags: Path | None = None
    resume: bool = False
    backend: str = "sim"
    label: str = ""
    lookahead: float | None = None
    """Local goal distance along the plan (m; None: PlannerConfig's 1 m); with a planner."""
    suite: str = "static"
    """One of :data:`SUITES`."""
    plugins: Path | None = None
    """``--plugins``: DynaBARN's plugin folder (only with that suite)."""
    jobs: int = 1
    """``--jobs``: worker processes the runs are spread over (results do not depend on it)."""


def suite_plugins(settings: BarnSettings) -> Path | None:
    """The plugin folder the suite loads its worlds with: DynaBARN's, None for the static one.

    Raises:
        ConfigError: an unknown suite, DynaBARN without ``--plugins``, ``--plugins`` with the
            static suite.
    """
    if settings.suite not in SUITES:
        msg = f"expected one of {', '.join(SUITES)}, got {settings.suite!r}"
        raise ConfigError(msg, where="barn", field="--suite")
    if settings.suite == "static":
        if settings.plugins is not None:
            msg = "expected no --plugins with the static suite (its worlds have none)"
            raise ConfigError(msg, where="barn", field="--plugins")
        return None
    if settings.plugins is None:
        msg = "expected --plugins DIR, the folder of the easylibobs_<k>.so the worlds name"
        raise ConfigError(msg, where="barn", field="--plugins")
    return Path(settings.plugins)


def _journal_header(settings: BarnSettings, worlds: Sequence[BarnWorld]) -> dict[str, Any]:
    """What a resumed sweep must match: everything that changes a run's result.

    The model is recorded by content (``model_sha256``), not only by path: a file overwritten
    between two runs of a sweep would otherwise give a resumed sweep of two models. DynaBARN
    adds its suite and plugins (folder and :func:`plugins_sha256`); a static header is as it was.
    """
    plugins = worlds[0].plugins if worlds else None
    suite = {} if plugins is None else {
        "suite": settings.suite, "plugins": str(plugins),
        "plugins_sha256": plugins_sha256(plugins, [w.world for w in worlds])}
    return {"barn": 1, "model": str(settings.model),
            "model_sha256": driver_sha256(settings.model),
            "worlds": str(settings.worlds.resolve()),
            "ids": [w.idx for w in worlds], "runs": settings.runs, "seed": settings.seed,
            "planner": settings.planner, "backend": settings.backend,
            **({} if settings.lookahead is None else {"lookahead": settings.lookahead}), **suite}


ENTRY_LISTS = ("start", "times", "poses", "collided", "plan")
"""Keys of a journal entry that hold lists (with ``world_idx``, ``run`` and ``return``)."""


@dataclass(frozen=True)
class BarnEntry:
    """One finished run as a line of ``OUT/runs.jsonl``: what ``--resume`` rebuilds it from.

    The fields hold the JSON values as written (lists of floats and booleans, ``return`` as the
    number it was), so an entry read back writes the same bytes (:meth:`to_json`, in the same key
    order); :meth:`record` turns it into the runner's arrays. ``dynamic`` and ``tracks`` are
    there (not None) for runs with moving obstacles only.
    """

    world_idx: int
    run: int
    start: list[float]
    """The run's start pose (x, y, yaw): the protocol's, or a jittered one."""
    times: list[float]
    poses: list[list[float]]
    collided: list[bool]
    episode_return: float | None
    """The env's return (the JSON key ``return``; a read entry always has a number)."""
    plan: list[list[float]]
    """The last global plan, [N, 2] (empty without a planner)."""
    dynamic: list[bool] | None = None
    """Per sample: the latest contact was with a moving obstacle."""
    tracks: dict[str, list[list[float]]] | None = None
    """Each moving obstacle's positions while present."""

    @property
    def key(self) -> tuple[int, int]:
        """(world_idx, run): which run of the sweep this is."""
        return self.world_idx, self.run

    @classmethod
    def from_record(cls, idx: int, run: int, start: tuple[float, float, float],
                    record: RunRecord) -> BarnEntry:
        """A finished run of world ``idx``; with moving obstacles also contact kinds, tracks."""
        s = record.samples
        moving = s.dynamic is not None
        return cls(idx, run, list(start), s.times.tolist(), s.poses.tolist(),
                   [bool(c) for c in s.collided], record.episode_return,
                   np.asarray(record.plan).tolist(),
                   [bool(d) for d in s.dynamic] if s.dynamic is not None else None,
                   {name: xy.tolist() for name, xy in record.tracks.items()} if moving else None)

    def to_json(self) -> dict[str, Any]:
        """The journal line's object (``json.dumps`` of it is the line)."""
        data: dict[str, Any] = {"world_idx": self.world_idx, "run": self.run,
                                "start": self.start, "times": self.times, "poses": self.poses,
                                "collided": self.collided, "return": self.episode_return,
                                "plan": self.plan}
        if self.dynamic is not None:
            data["dynamic"] = self.dynamic
        if self.tracks is not None:
            data["tracks"] = self.tracks
        return data

    @classmethod
    def from_json(cls, data: Any, where: str | Path | None = None) -> BarnEntry:
        """A journal line's object back, checked.

        Raises:
            ConfigError: not a run (not an object, a missing key, a wrong type, too few
                samples); its ``message`` says why, ``where`` names the line.
        """
        problem = _entry_problem(data)
        if problem is not None:
            raise ConfigError(problem, where=where)
        return cls(data["world_idx"], data["run"], data["start"], data["times"], data["poses"],
                   data["collided"], data["return"], data["plan"], data.get("dynamic"),
                   data.get("tracks"))

    def record(self, world: BarnWorld) -> tuple[RunRecord, BarnOutcome]:
        """The runner's record of this run in ``world`` (measured again) and its outcome."""
        samples = RunSamples(np.asarray(self.times, dtype=np.float64),
                             np.asarray(self.poses, dtype=np.float64).reshape(-1, 3),
                             np.asarray(self.collided, dtype=bool), world.goal,
                             None if self.dynamic is None else np.asarray(self.dynamic, dtype=bool))
        plan = np.asarray(self.plan, dtype=np.float64).reshape(-1, 2)
        tracks = {str(name): np.asarray(xy, dtype=np.float64).reshape(-1, 2)
                  for name, xy in (self.tracks or {}).items()}
        record = RunRecord(_test_path(world), self.run, samples,
                           measure(samples, SUCCESS_RADIUS_M), self.episode_return, plan, tracks)
        return record, barn_outcome(samples.times, samples.poses, samples.collided,
                                    world.length, world.goal)


def _entry_problem(entry: Any) -> str | None:
    """Why a journal line cannot be a run (so it is redone), or None if it can."""
    if not isinstance(entry, dict):
        return f"expected a JSON object, got {type(entry).__name__}"
    missing = [k for k in ("world_idx", "run", "return", *ENTRY_LISTS) if k not in entry]
    if missing:
        return f"expected the keys {missing}, got none"
    if not all(isinstance(entry[k], int) and not isinstance(entry[k], bool)
               for k in ("world_idx", "run")):
        return "expected integer world_idx and run"
    if not all(isinstance(entry[k], list) for k in ENTRY_LISTS):
        return f"expected lists for {list(ENTRY_LISTS)}"
    if not isinstance(entry["return"], int | float) or isinstance(entry["return"], bool):
        return "expected a number for return"
    n = len(entry["times"])
    if n < 1 or len(entry["poses"]) != n or len(entry["collided"]) != n:
        return f"expected as many poses and contacts as times (>= 1), got {n} times"
    dynamic = entry.get("dynamic", [False] * n)
    if not isinstance(dynamic, list) or len(dynamic) != n:
        return "expected as many contact kinds (dynamic) as times"
    if not isinstance(entry.get("tracks", {}), dict):
        return "expected a mapping for tracks"
    return None


def _read_journal(file: Path, warn: Callable[[str], None]
                  ) -> tuple[dict[str, Any], list[BarnEntry]]:
    """Header and run entries.

    A torn last line (an interrupted append) is dropped, and so is any line that is no run
    (bad JSON, a missing key, a wrong type, too few samples), with a warning naming the file and
    line: its run is done again, instead of failing every resume the same way.
    """
    lines = file.read_text(encoding="utf-8").split("\n")
    complete, torn = lines[:-1], lines[-1]  # a complete file ends with "\n"
    entries: list[Any] = []
    for k, line in enumerate(complete):
        try:
            entries.append(json.loads(line))
        except json.JSONDecodeError as err:
            if k == 0:
                msg = f"expected a BARN sweep journal header on line 1, got bad JSON ({err})"
                raise ConfigError(msg, where=file) from err
            warn(f"{file}: line {k + 1}: dropped (bad JSON: {err}); its run is done again")
    if torn.strip():
        with contextlib.suppress(json.JSONDecodeError):  # complete but unterminated: keep it
            entries.append(json.loads(torn))
    if not entries or not isinstance(entries[0], dict) or entries[0].get("barn") != 1:
        msg = "expected a BARN sweep journal (header line first), got none"
        raise ConfigError(msg, where=file)
    runs = []
    for k, entry in enumerate(entries[1:], start=2):
        try:
            runs.append(BarnEntry.from_json(entry, where=f"{file}: entry {k}"))
        except ConfigError as err:
            warn(f"{file}: entry {k}: dropped ({err.message}); its run is done again")
    return entries[0], runs


def _write_lines(file: Path, header: dict[str, Any], entries: Sequence[BarnEntry]) -> None:
    atomic_write_text(file, "".join(json.dumps(e) + "\n"
                                    for e in [header, *(e.to_json() for e in entries)]))


def _append(file: Path, entry: BarnEntry) -> None:
    """Append one run, flushed and fsynced: what --resume trusts after a crash."""
    with file.open("a", encoding="utf-8") as handle:
        handle.write(json.dumps(entry.to_json()) + "\n")
        handle.flush()
        os.fsync(handle.fileno())


def _open_journal(settings: BarnSettings, worlds: Sequence[BarnWorld],
                  warn: Callable[[str], None]
                  ) -> tuple[Path, dict[tuple[int, int], BarnEntry]]:
    """Start or continue OUT/runs.jsonl; returns it and the runs already in it.

    Raises:
        ConfigError: OUT holds a sweep but no --resume, or --resume with other settings.
    """
    out = Path(settings.out)
    file = out / JOURNAL
    header = _journal_header(settings, worlds)
    if file.exists():
        if not settings.resume:
            msg = (f"expected a new result directory or --resume, got one holding a BARN "
                   f"sweep ({file})")
            raise ConfigError(msg, where=out, field="--out")
        old, entries = _read_journal(file, warn)
        if old != header:
            diff = {k: old.get(k) for k in header if old.get(k) != header[k]}
            msg = (f"expected the interrupted sweep's settings, got other ones: it had "
                   f"{json.dumps(diff)}")
            raise ConfigError(msg, where=file, field="--resume")
        wanted = {(w.idx, run) for w in worlds for run in range(settings.runs)}
        done: dict[tuple[int, int], BarnEntry] = {}
        for entry in entries:
            if entry.key in wanted:
                done.setdefault(entry.key, entry)
        _write_lines(file, old, list(done.values()))  # drops a torn line before appending
        return file, done
    try:
        out.mkdir(parents=True, exist_ok=True)
        _write_lines(file, header, [])
    except OSError as err:  # OUT is a file, lies under a file, or cannot be written
        msg = f"expected a folder that can be created and written, got {err.strerror or err}"
        raise ConfigError(msg, where=out, field="--out") from err
    (out / "summary.json").unlink(missing_ok=True)  # a new sweep has no summary until done
    return file, {}


def _test_path(world: BarnWorld, start: tuple[float, float, float] | None = None,
               description: str = "") -> TestPath:
    """The runner's path: the world's start (or ``start``, a jittered one) and goal."""
    return TestPath(world.name, world.start if start is None else start, world.goal,
                    world.length, str(world.world), description)


ROW_PRESET = "movebase"
"""The preset of the usual score columns: its time limit is BARN's 100 s."""


def barn_score() -> ScoreConfig:
    """The runner's limits, which never end a run before the protocol does.

    A collision ends it (max_collisions 0, as BARN), the step cap lies past 100 s after a slow
    start, distance is unbounded. Only the runner sees this; rows are scored with ROW_PRESET.
    """
    fields = asdict(preset(ROW_PRESET))
    fields["max_time_s"] = 2 * TIME_LIMIT_S + 1.0
    fields["max_collisions"] = 0
    fields["max_distance"] = 1e9
    return from_dict(ScoreConfig, fields, where="barn")


class _BarnDriver:
    """What drives a sweep's runs in one process: backend, env and stack, built once."""

    def __init__(self, settings: BarnSettings, policy: Driver | None = None) -> None:
        self.settings = settings
        policy = load_driver(settings.model) if policy is None else policy
        planner, recovery = planner_mode(settings.planner, settings.lookahead, "barn")
        # DynaBARN: the plugins move the worlds' cylinders, as actors, in either backend
        self.backend = driver_backend(settings.backend, policy.time_step, suite_plugins(settings))
        self.score = barn_score()
        self.env, self.tap = make_eval_env(self.backend, self.score, policy.time_step,
                                           success_radius=SUCCESS_RADIUS_M)
        self.stack = NavigationStack(policy, self.env.config, planner, recovery)

    def run(self, job: tuple[BarnWorld, int]) -> BarnEntry:
        """Run ``run`` of world ``w`` (its jittered start, its seed), bag and all."""
        w, run = job
        settings = self.settings
        start = start_pose(settings.seed, w.idx, run, settings.runs, w.start)
        recorder = None
        if settings.record_bags is not None:
            recorder = BagRecorder(bag_name(settings.record_bags, _test_path(w), run),
                                   meta={"preset": ROW_PRESET, "model": str(settings.model),
                                         "planner": settings.planner})
            recorder.open()
        try:
            record = run_path(self.env, self.tap, self.stack, _test_path(w, start), run,
                              self.score, seed=settings.seed + run,
                              success_radius=SUCCESS_RADIUS_M, recorder=recorder,
                              clock_s=CLOCK_START_S, until=ProtocolClock(w.goal))
        finally:
            if recorder is not None:
                recorder.close()
        return BarnEntry.from_record(w.idx, run, start, record)

    def close(self) -> None:
        """Close the env and the backend."""
        self.env.close()
        self.backend.close()


def run_barn(settings: BarnSettings, log: Callable[[str], None] = print) -> dict[str, Any]:
    """Run the sweep (resuming if asked) and write OUT; returns summary.json's content.

    With ``settings.jobs`` > 1 the runs are spread over that many worker processes
    (:mod:`~ros_jackal_ext.evaluation.sweep`): the journal takes them as they finish, the
    result files are the same as with one.

    Raises:
        ConfigError: bad ids, files, settings or a mismatching --resume (named), before any run.
    """
    if settings.runs < 1:
        msg = f"expected an integer >= 1, got {settings.runs}"
        raise ConfigError(msg, where="barn", field="--runs")
    check_jobs(settings.jobs, settings.backend, "barn")
    planner_mode(settings.planner, settings.lookahead, "barn")
    plugins = suite_plugins(settings)
    ids = parse_ids(settings.ids) if settings.ids is not None else None
    worlds = load_barn_worlds(settings.worlds, ids, plugins)
    policy = load_driver(settings.model)  # a bad model fails before OUT is touched
    journal, done = _open_journal(settings, worlds, log)
    todo = [(w, run) for w in worlds for run in range(settings.runs) if (w.idx, run) not in done]
    if settings.record_bags is not None:  # fail before driving, not after the first worlds
        for w, run in todo:
            bag = bag_name(settings.record_bags, _test_path(w), run)
            for file in (bag, bag.with_name(bag.name + ".active")):
                if file.exists() and settings.resume:
                    file.unlink()  # the interrupted run's own bag: it is recorded again
                elif file.exists():
                    msg = "refusing to overwrite an existing bag; choose another directory"
                    raise ConfigError(msg, where=file, field="--record-bags")
    if done:
        log(f"resuming: {len(done)} runs in {journal}, {len(todo)} to go")
    make: Callable[[], _BarnDriver] = (partial(_BarnDriver, settings) if settings.jobs > 1
                                       else partial(_BarnDriver, settings, policy))
    with contextlib.closing(run_jobs(todo, make, settings.jobs)) as results:  # a kill stops it
        for (w, run), entry in results:
            _append(journal, entry)
            done[(w.idx, run)] = entry
            outcome = entry.record(w)[1]
            log(f"{w.name} run {run}: {outcome.status}, time {outcome.time:.2f} s, "
                f"metric {outcome.metric:.4f}")
    return _write(settings, worlds, done)


def _write(settings: BarnSettings, worlds: Sequence[BarnWorld],
           done: dict[tuple[int, int], BarnEntry]) -> dict[str, Any]:
    """Every run is in: the standard result directory, then summary.json (last, atomically)."""
    planner, _ = planner_mode(settings.planner, settings.lookahead, "barn")
    out = Path(settings.out)
    suite = "BARN" if settings.suite == "static" else "DynaBARN"
    if settings.suite == "dynabarn":
        worlds = [_walls_copy(w, out) for w in worlds]

    records, extra, described = [], [], []
    for w in worlds:
        outcomes = []
        for run in range(settings.runs):
            record, outcome = done[(w.idx, run)].record(w)
            records.append(record)
            extra.append(barn_columns(w.idx, outcome))
            outcomes.append(outcome)
        wins = sum(o.success for o in outcomes)
        verdict = (f"{outcomes[0].status}, {outcomes[0].time:.1f} s, metric "
                   f"{outcomes[0].metric:.3f}" if len(outcomes) == 1 else
                   f"{wins}/{len(outcomes)} succeeded, mean metric "
                   f"{np.mean([o.metric for o in outcomes]):.3f}"
                   + (f"; the {FIGURE_RUNS} worst runs shown" if len(outcomes) > FIGURE_RUNS
                      else ""))
        described.append(_test_path(w, description=(
            f"{suite} t_opt {w.length / OPTIMAL_SPEED:.2f} s; {verdict}")))
    listing = out / "paths.yaml"  # compare redraws the worlds from it
    path_set = PathSet(tuple(_test_path(w) for w in worlds), "")
    atomic_write_text(listing, format_paths(path_set, f"{suite} worlds of this sweep (barn)."))
    name = Path(settings.model).name.removesuffix(".safetensors")
    label = settings.label or (name if settings.planner == "none" else
                               f"{name} + {settings.planner}")
    meta = {"paths": str(listing.resolve()), "model": str(settings.model),
            "worlds": str(settings.worlds.resolve()), "ids": settings.ids or "all",
            "runs": settings.runs, "seed": settings.seed, "planner": settings.planner,
            **({} if planner is None else {"lookahead": planner.lookahead}),
            "backend": settings.backend,
            "protocol": "barn" if settings.suite == "static" else settings.suite,
            **({} if settings.plugins is None else {"plugins": str(settings.plugins.resolve())}),
            "preset": ROW_PRESET, "label": label, "source": "live"}
    rows = [dict(r) for r in write_result_dir(
        records, out, paths=PathSet(tuple(described), ""), score=preset(ROW_PRESET), meta=meta,
        title=f"{_HEADINGS[suite]}: {Path(settings.model).name} on {len(worlds)} worlds",
        extra=extra, figure_order="metric", optimal={w.name: w.reference for w in worlds},
        notes=barn_markdown(extra, barn_summary(extra), suite))]
    summary = barn_summary(rows)
    atomic_write_text(out / "summary.json", json.dumps(summary, indent=2) + "\n")
    return summary


def _walls_copy(world: BarnWorld, out: Path) -> BarnWorld:
    """``world`` as the result writer draws it: DynaBARN's walls, ``OUT/worlds/world_<i>.world``.

    The writer (and ``compare``, from paths.yaml) loads each path's world without plugins, which
    a DynaBARN world refuses; its cylinders are drawn as the runs' tracks instead.
    """
    walls = out / "worlds" / world.world.name
    walls.parent.mkdir(exist_ok=True)
    save_world(replace(load_world(world.world, plugins=world.plugins), actors=()), walls)
    return replace(world, world=walls.resolve())
