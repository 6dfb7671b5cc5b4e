"""Recompute a run's metrics from its bag alone (ours, ``rosbag record`` of the sim node, Gazebo).

From the bag: the goal (last ``/move_base_simple/goal`` before the robot starts, or given), the
odometry samples (``/odometry/filtered``), the ``/collision`` flags and the plan
(``/move_base/NavfnROS/plan``, when present). Samples before the goal was sent are dropped. Every
topic is timed by its bag record time, one clock for all of them (sim time when recorded with
``use_sim_time``, as ours are). Each odometry sample is collided when a ``true`` ``/collision``
arrived since the previous sample (Gazebo publishes only ``true``, at its contact rate; our
recorder and sim node publish the flag with every state). The resulting :class:`Episode` goes
through the same :func:`~ros_jackal_ext.evaluation.metrics.measure` as a live run.
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from rosbags.highlevel import AnyReader

from ros_jackal_ext.atomic import atomic_write_text
from ros_jackal_ext.bags.recorder import TOPICS, typestore
from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.evaluation.metrics import Episode, measure
from ros_jackal_ext.evaluation.report import Row
from ros_jackal_ext.files import require_regular_file

__all__ = ["BagRun", "analyze_bags", "read_bag"]


@dataclass(frozen=True)
class BagRun:
    """What a bag holds about one run."""

    episode: Episode
    plan: np.ndarray
    """The last plan published, (N, 2) in the odom frame; empty without a planner."""
    start_yaw: float


def read_bag(path: str | Path, goal: tuple[float, float] | None = None) -> BagRun:
    """Read one run from a ROS 1 bag.

    Args:
        path: the bag.
        goal: the goal (x, y, odom frame) if the bag has no goal topic.

    Raises:
        ConfigError: unreadable bag, no odometry, or no goal in the bag and none given.
    """
    file = require_regular_file(path)  # a FIFO would block the bag reader for good
    goals: list[tuple[int, tuple[float, float]]] = []
    odom: list[tuple[int, float, float, float]] = []
    hits: list[int] = []
    plan = np.zeros((0, 2))
    wanted = {TOPICS[k][0] for k in ("goal", "odom", "collision", "plan")}
    try:
        with AnyReader([file], default_typestore=typestore()) as reader:
            connections = [c for c in reader.connections if c.topic in wanted]
            for conn, t, raw in reader.messages(connections=connections):
                msg = reader.deserialize(raw, conn.msgtype)
                if conn.topic == TOPICS["odom"][0]:
                    p = msg.pose.pose
                    odom.append((t, p.position.x, p.position.y, _yaw(p.orientation)))
                elif conn.topic == TOPICS["collision"][0]:
                    if msg.data:
                        hits.append(t)
                elif conn.topic == TOPICS["goal"][0]:
                    goals.append((t, (msg.pose.position.x, msg.pose.position.y)))
                else:
                    plan = np.array([(q.pose.position.x, q.pose.position.y) for q in msg.poses])
    except Exception as err:  # rosbags raises several unrelated types for a bad file
        if isinstance(err, ConfigError):
            raise
        problem = f"expected a readable ROS 1 bag ({err})"
        raise ConfigError(problem, where=file) from err
    start_ns = 0
    if goal is None:
        if not goals:
            problem = "expected a goal message (or --goal X Y), got none"
            raise ConfigError(problem, where=file, field=TOPICS["goal"][0])
        start_ns, goal = goals[-1] if not odom else _goal_before_motion(goals, odom)
    samples = np.array([s for s in odom if s[0] >= start_ns], dtype=np.float64).reshape(-1, 4)
    if not len(samples):
        problem = "expected odometry messages after the goal, got none"
        raise ConfigError(problem, where=file, field=TOPICS["odom"][0])
    stamps = np.array([s[0] for s in odom if s[0] >= start_ns], dtype=np.int64)
    collided = _collided(stamps, np.array(hits, dtype=np.int64))
    times = (stamps - stamps[0]) * 1e-9
    episode = Episode(times, samples[:, 1:4], collided, (float(goal[0]), float(goal[1])))
    return BagRun(episode, plan, float(samples[0, 3]))


def _goal_before_motion(goals: list[tuple[int, tuple[float, float]]],
                        odom: list[tuple[int, float, float, float]]
                        ) -> tuple[int, tuple[float, float]]:
    """The last goal sent no later than the first odometry sample, else the first goal."""
    first = odom[0][0]
    before = [g for g in goals if g[0] <= first]
    return before[-1] if before else goals[0]


def _collided(stamps: np.ndarray, hits: np.ndarray) -> np.ndarray:
    """Per sample: a ``true`` arrived in (previous sample, this sample]; [first, first] for 0."""
    if not hits.size:
        return np.zeros(len(stamps), dtype=bool)
    hits = np.sort(hits)
    upto = np.searchsorted(hits, stamps, side="right")  # hits <= this stamp
    before = np.concatenate([[np.searchsorted(hits, stamps[0], side="left")], upto[:-1]])
    return upto > before


def _yaw(q: object) -> float:
    x, y, z, w = (float(getattr(q, k)) for k in ("x", "y", "z", "w"))
    return math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


def analyze_bags(bags: Sequence[str | Path], out: str | Path, *, paths_file: str | Path | None,
                 preset_name: str = "thesis", world: str | None = None,
                 goal: tuple[float, float] | None = None, success_radius: float = 0.5) -> list[Row]:
    """Measure bags and write the same result directory as ``evaluate``.

    A bag named ``<path>-run<k>.bag`` (as ``evaluate --record-bags`` names them) takes its world
    and optimal distance from ``paths_file``. Other bags need ``world``: the path is then the
    bag's name, its start the first odometry pose, and its optimal distance is computed
    (evaluation.optimal) and written to ``DIR/paths.yaml`` beside the results.

    Raises:
        ConfigError: a bag not in ``paths_file``, neither ``paths_file`` nor ``world``, or a bag
            that cannot be read.
    """
    from ros_jackal_ext.evaluation.optimal import VisibilityGraph
    from ros_jackal_ext.evaluation.outputs import write_results
    from ros_jackal_ext.evaluation.paths import PathSet, TestPath, format_paths, load_paths
    from ros_jackal_ext.evaluation.plots import RunTrace
    from ros_jackal_ext.evaluation.report import result_row
    from ros_jackal_ext.evaluation.score import preset
    from ros_jackal_ext.paths import resolve_world
    from ros_jackal_ext.sim.sdf import load_world

    if paths_file is None and world is None:
        msg = "expected --paths FILE or --world NAME, got neither"
        raise ConfigError(msg, where="analyze", field="--paths")
    score = preset(preset_name)
    known = {p.name: p for p in load_paths(paths_file).paths} if paths_file else {}
    graph = VisibilityGraph(load_world(resolve_world(world))) if world else None
    rows: list[Row] = []
    traces: dict[str, list[RunTrace]] = {}
    used: dict[str, TestPath] = {}
    for bag in bags:
        match = re.fullmatch(r"(.+)-run(\d+)", Path(bag).name.removesuffix(".bag"))
        name, run = (match.group(1), int(match.group(2))) if match else (Path(bag).stem, 0)
        data = read_bag(bag, goal)
        if name in known:
            path = known[name]
        elif graph is not None:
            x, y, yaw = (float(v) for v in data.episode.poses[0])
            best = graph.shortest_path((x, y), data.episode.goal)
            path = TestPath(name, (x, y, yaw), data.episode.goal, best.length, str(world))
        else:
            msg = f"expected a path named {name!r} in {paths_file}, got none"
            raise ConfigError(msg, where=bag, field="name")
        used[name] = path
        metrics = measure(data.episode, success_radius)
        row = result_row(path, run, metrics, score, None)
        rows.append(row)
        traces.setdefault(name, []).append(RunTrace(metrics.trajectory, metrics.collision_points,
                                                    data.plan, float(row["score"])))
    path_set = PathSet(tuple(used.values()), "")
    listing = Path(paths_file).resolve() if paths_file else Path(out).resolve() / "paths.yaml"
    if not paths_file:
        Path(out).mkdir(parents=True, exist_ok=True)
        atomic_write_text(listing, format_paths(path_set, "Paths measured from bags by analyze."))
    meta = {"paths": str(listing), "preset": preset_name, "source": "bags",
            "bags": len(rows), "label": "bags"}
    write_results(out, rows, traces, path_set, meta, f"Analysis of {len(rows)} bag(s)")
    return rows
