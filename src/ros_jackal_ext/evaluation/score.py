"""The 0-100 navigation score of thesis section 4.2.5 (eqs. 4.3-4.7), the BARN metric and SPL.

Thesis score::

    Score = 100 - (P_d + P_t + P_c)                                              (4.3, 4.4)
    P_d = min(cap, max(0, (d - a*d_opt) / (b*d_opt - a*d_opt)) * cap)            (4.5)
    P_t = min(cap, max(0, (t - t_ref) / (t_max - t_ref)) * cap)                  (4.6)
    P_c = min(cap, collisions * 11)                                              (4.7)

and the score is 0 when the goal is not reached, ``d > b*d_opt``, ``collisions > 3`` or
``t > t_max``. Eq. 4.6 divides by 40 s, which is ``t_max - t_ref`` for the thesis preset (80 - 40);
the same reading gives the movebase preset's 50 s (100 - 50). Both presets reproduce every row of
Tables 4.4, 4.6 and 4.7 for which the tables give enough numbers (see test/evaluation/test_score.py;
Path 2's optimal distance, 12.08 m, follows from Table 4.6 and then predicts Tables 4.4 and 4.7).

The BARN metric (Daffan/the-barn-challenge ``run.py``) is
``success * t_opt / clip(t, k*t_opt, 8*t_opt)`` with ``t_opt = d_opt / 2 m/s``; its lower clip ``k``
is 4 in the ICRA 2022 harness and 2 in later editions, so callers must name it. BARN counts any
collision as a failure. SPL (Anderson et al. 2018) is ``success * d_opt / max(d, d_opt)``.

Per-run metrics from a sampled trajectory: the one definition shared by live runs and bags.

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

from ros_jackal_ext.config import spec
from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.evaluation.path_sets import TestPath

__all__ = ["BARN_CLIP_ICRA2022", "BARN_CLIP_LATER", "PRESETS", "RunMetrics", "RunRecord",
           "RunSamples", "ScoreBreakdown", "ScoreConfig", "barn_metric", "collision_starts",
           "measure", "navigation_score", "preset", "spl"]

BARN_CLIP_ICRA2022 = 4.0
"""Lower clip of the BARN metric in Daffan/nav-competition-icra2022 (max score 0.25)."""
BARN_CLIP_LATER = 2.0
"""Lower clip in Daffan/the-barn-challenge since 2024-02 (max score 0.5)."""


@dataclass(frozen=True)
class ScoreConfig:
    """Thresholds of the navigation score; defaults are the thesis preset (section 4.2.5)."""

    distance_threshold: float = spec(2.0, doc="P_d starts past this multiple of d_opt", low=1.0)
    """Thesis: 'exceeds twice the optimal path length'; section 4.3 raises it to 3."""
    max_distance: float = spec(4.0, doc="score 0 past this multiple of d_opt", low=1.0)
    """Thesis: max_allowed_distance = 4 x optimal; section 4.3: 6 x."""
    reference_time_s: float = spec(40.0, doc="P_t starts after this time (s)", low=0.0)
    """Thesis: 40 s, 'half of the maximum allowed navigation time'; section 4.3: 50 s."""
    max_time_s: float = spec(80.0, doc="score 0 after this time (s)", low=0.0, low_open=True)
    """Thesis: 80 s; section 4.3: 100 s."""
    penalty_cap: float = spec(33.0, doc="cap of each of P_d, P_t, P_c (points)", low=0.0)
    collision_penalty: float = spec(11.0, doc="points per collision (eq. 4.7)", low=0.0)
    max_collisions: int = spec(3, doc="score 0 above this many collisions", low=0)

    def __post_init__(self) -> None:
        if self.max_distance <= self.distance_threshold:
            msg = (f"expected max_distance > distance_threshold ({self.distance_threshold:g}), "
                   f"got {self.max_distance:g}")
            raise ConfigError(msg, where="ScoreConfig", field="max_distance")
        if self.max_time_s <= self.reference_time_s:
            msg = (f"expected max_time_s > reference_time_s ({self.reference_time_s:g}), "
                   f"got {self.max_time_s:g}")
            raise ConfigError(msg, where="ScoreConfig", field="max_time_s")


PRESETS: dict[str, ScoreConfig] = {
    "thesis": ScoreConfig(),
    "movebase": ScoreConfig(distance_threshold=3.0, max_distance=6.0, reference_time_s=50.0,
                            max_time_s=100.0),
}


def preset(name: str) -> ScoreConfig:
    """The named score preset (``thesis`` or ``movebase``).

    Raises:
        ConfigError: unknown name.
    """
    try:
        return PRESETS[name]
    except KeyError as err:
        msg = f"expected one of {sorted(PRESETS)}, got {name!r}"
        raise ConfigError(msg, where="score", field="preset") from err


@dataclass(frozen=True)
class ScoreBreakdown:
    """The score and why: its three penalties and the failure reason, if any."""

    score: float
    distance_penalty: float
    time_penalty: float
    collision_penalty: float
    failure: str
    """Empty on success, else 'distance limit', 'collision cap', 'time limit' (checked in that
    order) or 'goal not reached'."""

    @property
    def success(self) -> bool:
        """No failure reason: the run scored as a success."""
        return not self.failure


def navigation_score(*, distance: float, time_s: float, collisions: int, optimal_distance: float,
                     reached: bool, config: ScoreConfig | None = None) -> ScoreBreakdown:
    """Thesis eqs. 4.3-4.7 for one run.

    Args:
        distance: path length driven (m).
        time_s: navigation time (s).
        collisions: contact events during the run.
        optimal_distance: shortest collision-free path length (m), > 0.
        reached: whether the goal was reached.
        config: thresholds (default: the thesis preset).

    Raises:
        ConfigError: a negative distance, time or count, or a non-positive optimal distance.
    """
    cfg = config or ScoreConfig()
    for name, value in (("distance", distance), ("time_s", time_s), ("collisions", collisions)):
        if value < 0:
            msg = f"expected a value >= 0, got {value!r}"
            raise ConfigError(msg, where="score", field=name)
    if optimal_distance <= 0:
        msg = f"expected a value > 0, got {optimal_distance!r}"
        raise ConfigError(msg, where="score", field="optimal_distance")
    cap = cfg.penalty_cap
    low, high = cfg.distance_threshold * optimal_distance, cfg.max_distance * optimal_distance
    p_d = min(cap, max(0.0, (distance - low) / (high - low)) * cap)
    p_t = min(cap, max(0.0, (time_s - cfg.reference_time_s)
                       / (cfg.max_time_s - cfg.reference_time_s)) * cap)
    p_c = min(cap, collisions * cfg.collision_penalty)
    failure = ""  # a limit that was broken names the cause, even if the goal was not reached
    if distance > high:
        failure = "distance limit"
    elif collisions > cfg.max_collisions:
        failure = "collision cap"
    elif time_s > cfg.max_time_s or (not reached and time_s >= cfg.max_time_s):
        failure = "time limit"  # a run stopped at the limit timed out (Table 4.5, Path 2)
    elif not reached:
        failure = "goal not reached"
    score = 0.0 if failure else max(0.0, 100.0 - (p_d + p_t + p_c))
    return ScoreBreakdown(score, p_d, p_t, p_c, failure)


def barn_metric(*, success: bool, time_s: float, optimal_distance: float, lower_clip: float,
                upper_clip: float = 8.0, optimal_speed: float = 2.0) -> float:
    """The BARN Challenge navigation metric; ``lower_clip`` is BARN_CLIP_ICRA2022 or _LATER.

    ``success`` must already exclude collisions (BARN ends a run at the first contact).
    """
    if not success:
        return 0.0
    optimal_time = optimal_distance / optimal_speed
    clipped = min(max(time_s, lower_clip * optimal_time), upper_clip * optimal_time)
    return optimal_time / clipped


def spl(*, success: bool, distance: float, optimal_distance: float) -> float:
    """Success weighted by (normalised inverse) path length, Anderson et al. 2018."""
    if not success:
        return 0.0
    return optimal_distance / max(distance, optimal_distance)


# --- metrics -----------------------------------------------------------------------------------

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
