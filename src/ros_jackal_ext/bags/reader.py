"""Read one run back from a ROS 1 bag (ours, ``rosbag record`` of the sim node, Gazebo's).

From the bag: the goal (last ``/move_base_simple/goal`` before the robot starts, or given), the
odometry samples (``/odometry/filtered``), the ``/collision`` flags and the plan
(``/move_base/NavfnROS/plan``, when present). Samples before the goal was sent are dropped. Every
topic is timed by its bag record time, one clock for all of them (sim time when recorded with
``use_sim_time``, as ours are). Each odometry sample is collided when a ``true`` ``/collision``
arrived since the previous sample (Gazebo publishes only ``true``, at its contact rate; our
recorder and sim node publish the flag with every state).

With moving obstacles (issue 15) the bag also holds ``/gazebo/model_states`` (the obstacles'
tracks: every model but the robot, at each message) and ``/collision_dynamic`` (whether the
latest contact was with a moving obstacle; each sample takes the latest value at or before it).

Frames: the odometry, the goal and the plan are in ``odom``, which on a Jackal in Gazebo (and our
sim node) starts where the robot started, not at the world's origin (docs/deploy.md, "Frames").
When ``/gazebo/model_states`` lists the robot, its world pose nearest in time to the first sample
places ``odom`` in the world (a shift: odom's axes are the world's), so the run, its goal and the
obstacles' tracks share one frame; our evaluation recorder writes odom on the world, a zero shift.
Without that topic the run stays in ``odom``.

The result is plain arrays (:class:`BagRun`): what a run *is* (samples), not what it scored.
Measuring it is the evaluation's job (``evaluation.score.measure``), the same code a live run
goes through, so this package needs nothing above ``sim/``.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np
from rosbags.highlevel import AnyReader

from ros_jackal_ext import ros_names
from ros_jackal_ext.bags.recorder import ROBOT_MODEL, typestore
from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.files import require_regular_file

__all__ = ["BagRun", "read_bag"]


class BagRun(NamedTuple):
    """One run's samples as a bag holds them; shapes: times [N], poses [N, 3], collided [N]."""

    times: np.ndarray
    """Seconds since the first sample (float64)."""
    poses: np.ndarray
    """(x, y, yaw) of each odometry sample, world frame when the bag places odom (module
    docstring), else odom (m, rad)."""
    collided: np.ndarray
    """A ``true`` /collision arrived since the previous sample (bool)."""
    goal: tuple[float, float]
    """The goal (x, y), in the frame of ``poses`` (m)."""
    plan: np.ndarray
    """The last plan published, (M, 2) in the frame of ``poses``; empty without a planner."""
    dynamic: np.ndarray | None = None
    """Per sample: the latest contact was with a moving obstacle (bool); None: the bag has no
    /gazebo/model_states (a run without moving obstacles)."""
    tracks: dict[str, np.ndarray] | None = None
    """Model name -> its (x, y) in every /gazebo/model_states message that lists it, [K, 2];
    the robot (``jackal``) left out. None without that topic."""
    meta: dict[str, Any] | None = None
    """How the run was made (``preset``, ``model``, ``planner``), from /ros_jackal_ext/run_meta;
    None for bags recorded without it (Gazebo, older bags)."""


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
    kinds: list[tuple[int, bool]] = []
    tracks: dict[str, list[tuple[float, float]]] | None = None
    robot: list[tuple[int, float, float]] = []  # the robot's world (x, y) in model_states
    meta: dict[str, Any] | None = None
    wanted = {ros_names.GOAL, ros_names.ODOM, ros_names.COLLISION, ros_names.PLAN,
              ros_names.MODEL_STATES, ros_names.COLLISION_DYNAMIC, ros_names.RUN_META}
    try:
        with AnyReader([file], default_typestore=typestore()) as reader:
            connections = [c for c in reader.connections if c.topic in wanted]
            for conn, t, raw in reader.messages(connections=connections):
                msg: Any = reader.deserialize(raw, conn.msgtype)  # a typestore class
                if conn.topic == ros_names.ODOM:
                    p = msg.pose.pose
                    odom.append((t, p.position.x, p.position.y, _yaw(p.orientation)))
                elif conn.topic == ros_names.COLLISION:
                    if msg.data:
                        hits.append(t)
                elif conn.topic == ros_names.GOAL:
                    goals.append((t, (msg.pose.position.x, msg.pose.position.y)))
                elif conn.topic == ros_names.MODEL_STATES:
                    tracks = {} if tracks is None else tracks
                    for name, pose in zip(msg.name, msg.pose, strict=True):
                        if name == ROBOT_MODEL:
                            robot.append((t, pose.position.x, pose.position.y))
                        else:
                            tracks.setdefault(name, []).append((pose.position.x,
                                                                pose.position.y))
                elif conn.topic == ros_names.COLLISION_DYNAMIC:
                    kinds.append((t, bool(msg.data)))
                elif conn.topic == ros_names.RUN_META:
                    meta = _run_meta(msg.data, file)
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
            raise ConfigError(problem, where=file, field=ros_names.GOAL)
        start_ns, goal = goals[-1] if not odom else _goal_before_motion(goals, odom)
    samples = np.array([s for s in odom if s[0] >= start_ns], dtype=np.float64).reshape(-1, 4)
    if not len(samples):
        problem = "expected odometry messages after the goal, got none"
        raise ConfigError(problem, where=file, field=ros_names.ODOM)
    stamps = np.array([s[0] for s in odom if s[0] >= start_ns], dtype=np.int64)
    collided = _collided(stamps, np.array(hits, dtype=np.int64))
    times = (stamps - stamps[0]) * 1e-9
    dynamic = None if tracks is None else _latest(stamps, kinds)
    if not np.isfinite(samples).all():
        bad = int(np.flatnonzero(~np.isfinite(samples).all(axis=1))[0])
        problem = (f"expected finite poses, got {samples[bad, 1:].tolist()} in odometry message "
                   f"{bad} (stamp {int(samples[bad, 0])} ns)")
        raise ConfigError(problem, where=file, field=ros_names.ODOM)
    if not all(np.isfinite(g) for g in goal):
        problem = f"expected a finite goal, got {list(goal)}"
        raise ConfigError(problem, where=file, field=ros_names.GOAL)
    poses = samples[:, 1:4]
    shift = _odom_origin(int(stamps[0]), poses[0], robot)
    poses[:, :2] += shift
    return BagRun(times, poses, collided, (float(goal[0] + shift[0]), float(goal[1] + shift[1])),
                  plan + shift, dynamic, None if tracks is None else
                  {name: np.array(xy, dtype=np.float64) for name, xy in tracks.items()}, meta)


def _run_meta(text: str, file: Path) -> dict[str, Any]:
    """The run's metadata message, a JSON object (else an error naming the bag and topic)."""
    try:
        data = json.loads(text)
    except json.JSONDecodeError as err:
        problem = f"expected a JSON object, got {text[:80]!r}"
        raise ConfigError(problem, where=file, field=ros_names.RUN_META) from err
    if not isinstance(data, dict):
        problem = f"expected a JSON object, got {type(data).__name__}"
        raise ConfigError(problem, where=file, field=ros_names.RUN_META)
    return data


def _odom_origin(stamp: int, first: np.ndarray, robot: list[tuple[int, float, float]]
                 ) -> np.ndarray:
    """Where odom's origin lies in the world; zero without the robot in model_states.

    The robot's model_states position nearest in time to the first sample, less that sample's
    odometry (odom's axes are the world's, so a shift is all there is).
    """
    if not robot:
        return np.zeros(2)
    _, x, y = min(robot, key=lambda r: abs(r[0] - stamp))
    return np.array([x - first[0], y - first[1]])


def _latest(stamps: np.ndarray, values: list[tuple[int, bool]]) -> np.ndarray:
    """Per sample stamp: the latest value stamped at or before it (False before any)."""
    if not values:
        return np.zeros(len(stamps), dtype=bool)
    values.sort(key=lambda v: v[0])
    times = np.array([v[0] for v in values], dtype=np.int64)
    flags = np.array([v[1] for v in values], dtype=bool)
    k = np.searchsorted(times, stamps, side="right") - 1
    return np.where(k >= 0, flags[np.maximum(k, 0)], False)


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
    return np.asarray(upto > before)


def _yaw(q: object) -> float:
    x, y, z, w = (float(getattr(q, k)) for k in ("x", "y", "z", "w"))
    return math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))
