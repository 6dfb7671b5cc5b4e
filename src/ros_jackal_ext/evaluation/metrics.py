"""Per-run metrics from a sampled trajectory: the one definition shared by live runs and bags.

A run is the sequence of control-step samples (time, pose, collided). The live runner and the bag
reader both build :class:`RunSamples` and call :func:`measure`, so a bag's numbers equal the
run's that recorded it by construction, and a bag from ``rosbag record`` is measured the same way.

* **distance**: the polyline length of the sampled positions (odometry), m.
* **time**: last sample time minus the first, s.
* **collisions**: contact *events*: a sample with ``collided`` true that follows a sample without
  it, or follows the previous ``collided`` sample by more than ``collision_gap_s``. The gap rule
  lets the same code read Gazebo's ``collision_publisher``, which publishes only ``true`` (at the
  contact rate) and never ``false``. Staying pressed against a wall is one event, as in the
  simulator; a release and re-touch inside one 0.2 s control step is not resolved (the
  simulator's own ``collision_count``, which sees sub-steps, may be higher in that rare case).
* **reached**: some sample lies within ``success_radius`` of the goal; the run ends at the first.
* **collisions_dynamic**: the collision events whose first sample says the contact was with a
  moving obstacle (``RunSamples.dynamic``, from the simulator's contact kind); the rest are
  static. Runs without moving obstacles carry no such samples (None).

A :class:`RunRecord` is one finished run, live or read from a bag: what the result directory
(:mod:`~.results`) is written from.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.evaluation.paths import TestPath

__all__ = ["RunMetrics", "RunRecord", "RunSamples", "collision_starts", "measure"]

COLLISION_GAP_S = 0.5
"""s; longer than a control step (0.2 s), far longer than Gazebo's contact-message period."""


@dataclass(frozen=True)
class RunSamples:
    """One run's samples, first at the start pose. Shapes: times [N], poses [N, 3], collided [N].

    (Not training's ``Episode``: that one holds observations, actions and rewards for the learner;
    this one only where the robot was and when it touched something.)
    """

    times: np.ndarray
    poses: np.ndarray
    collided: np.ndarray
    goal: tuple[float, float]
    dynamic: np.ndarray | None = None
    """[N] bool: the latest contact at each sample was with a moving obstacle; None: a run
    without moving obstacles."""

    def __post_init__(self) -> None:
        n = len(self.times)
        if n == 0 or self.poses.shape != (n, 3) or self.collided.shape != (n,):
            msg = (f"expected times [N>0], poses [N, 3], collided [N], got {self.times.shape}, "
                   f"{self.poses.shape}, {self.collided.shape}")
            raise ConfigError(msg, where="RunSamples", field="shapes")
        if self.dynamic is not None and self.dynamic.shape != (n,):
            msg = f"expected dynamic [N={n}], got {self.dynamic.shape}"
            raise ConfigError(msg, where="RunSamples", field="dynamic")


@dataclass(frozen=True)
class RunMetrics:
    """What :func:`measure` reports for one run."""

    time_s: float
    distance: float
    collisions: int
    reached: bool
    steps: int
    """Control steps taken (samples after the first)."""
    collision_points: np.ndarray
    """(x, y) where each collision event began, [collisions, 2]."""
    trajectory: np.ndarray
    """(x, y) of the measured samples, [steps + 1, 2]."""
    collisions_dynamic: int | None = None
    """Of ``collisions``, those with a moving obstacle (None: a run without them)."""


@dataclass(frozen=True)
class RunRecord:
    """One finished run: the path it drove, its samples, metrics, return and last plan."""

    path: TestPath
    run: int
    samples: RunSamples
    metrics: RunMetrics
    episode_return: float | None
    """The sum of rewards; None for a run read from a bag (a bag holds no rewards)."""
    plan: np.ndarray
    """The planner's last plan, (M, 2); empty without a planner."""
    tracks: dict[str, np.ndarray] = field(default_factory=dict)
    """Moving obstacle name -> its (x, y) at every sample, [N, 2] (figures); empty if none."""


def collision_starts(times: np.ndarray, collided: np.ndarray,
                     gap_s: float = COLLISION_GAP_S) -> np.ndarray:
    """Indices of samples where a collision event begins (see module docstring)."""
    hits = np.flatnonzero(collided)
    if hits.size == 0:
        return hits
    prev_hit = np.concatenate([[False], collided[:-1]])[hits]
    gap = np.concatenate([[np.inf], np.diff(times[hits])])
    return hits[~prev_hit | (gap > gap_s)]


def measure(samples: RunSamples, success_radius: float,
            collision_gap_s: float = COLLISION_GAP_S) -> RunMetrics:
    """Metrics of one run, cut at the first sample within ``success_radius`` of the goal."""
    xy = samples.poses[:, :2]
    to_goal = np.hypot(xy[:, 0] - samples.goal[0], xy[:, 1] - samples.goal[1])
    inside = np.flatnonzero(to_goal < success_radius)
    end = int(inside[0]) + 1 if inside.size else len(xy)
    xy, times, collided = xy[:end], samples.times[:end], samples.collided[:end]
    starts = collision_starts(times, collided, collision_gap_s)
    distance = float(np.hypot(*np.diff(xy, axis=0).T).sum()) if end > 1 else 0.0
    # nanoseconds, as bag stamps: 400 steps of 0.2 s sum to 80.0000000000006 in floats
    time_s = round(float(times[-1] - times[0]), 9)
    dynamic = (None if samples.dynamic is None
               else int(np.count_nonzero(samples.dynamic[:end][starts])))
    return RunMetrics(time_s=time_s, distance=distance,
                      collisions=len(starts), reached=bool(inside.size), steps=end - 1,
                      collision_points=xy[starts], trajectory=xy, collisions_dynamic=dynamic)
