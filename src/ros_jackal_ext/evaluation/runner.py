"""Evaluation runs as in thesis chapter 4: a policy drives every test path, runs are measured.

Observations come from ``envs.observation.build_observation``, as in training; the runner only
changes what the env is asked:

* ``max_collision`` is effectively unbounded and ``max_step`` covers the preset's time limit, so
  an episode continues after collisions, counting them, until the runner's own stop rules:
  goal reached, distance past ``max_distance x optimal``, more than ``max_collisions``
  collisions, or the time limit (the thesis's failure conditions, section 4.2.5).
* The backend is wrapped in a :class:`Tap` that remembers the last transition and command, the
  raw material for the bag and the navigation stack (the env's observation clips the scan at
  5 m).
* What drives is a :class:`~ros_jackal_ext.navigation.stack.NavigationStack` (driver, optional
  mapless planner and recovery), the object the ROS nav node runs: every period it is handed
  the tap's newest scan, believed pose and time and its command is what the env steps by. The
  env's own observation goes unused; the stack builds the same one with the same function.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from ros_jackal_ext.envs.backends import Backend, SimBackend, Transition, make_backend
from ros_jackal_ext.envs.motion_control import MotionControlContinuousLaser
from ros_jackal_ext.evaluation.path_sets import TestPath
from ros_jackal_ext.evaluation.score import RunRecord, RunSamples, ScoreConfig, measure
from ros_jackal_ext.navigation.stack import NavigationStack
from ros_jackal_ext.sim.geometry import ObstacleState, Pose2D, World
from ros_jackal_ext.sim.scenario import Scenario

if TYPE_CHECKING:  # rosbags loads only when bags are recorded
    from ros_jackal_ext.bags.recorder import BagRecorder

__all__ = ["CLOCK_START_S", "Tap", "bag_name", "driver_backend", "make_eval_env", "run_path"]

CLOCK_START_S = 1.0
"""First bag stamp (s): ROS reads time 0 as 'no stamp'."""


class Tap:
    """A Backend that forwards to another and remembers the last transition and command."""

    def __init__(self, inner: Backend) -> None:
        self.inner = inner
        self.last: Transition | None = None
        self.command = (0.0, 0.0)
        self.scenario: Scenario | None = None
        """The last reset's scenario (its dynamic obstacles, for the bag and the figures)."""

    def load_world(self, world: str) -> World:
        """Forward to the inner backend."""
        return self.inner.load_world(world)

    def reset(self, start: Pose2D, scenario: Scenario | None = None) -> Transition:
        """Forward, remembering the first transition and a zero command."""
        self.command = (0.0, 0.0)
        self.scenario = scenario
        self.last = (self.inner.reset(start) if scenario is None
                     else self.inner.reset(start, scenario))
        return self.last

    def step(self, v: float, w: float, dt: float) -> Transition:
        """Forward, remembering the command and the transition it gave."""
        self.command = (v, w)
        self.last = self.inner.step(v, w, dt)
        return self.last

    def dynamic_states(self) -> list[ObstacleState]:
        """The inner backend's dynamic obstacles now ([] if it does not report them)."""
        states = getattr(self.inner, "dynamic_states", None)
        return [] if states is None else list(states())

    def close(self) -> None:
        """Close the inner backend."""
        self.inner.close()


def driver_backend(name: str, time_step: float, plugins: Path | None = None) -> Backend:
    """The ``--backend`` for a driver that acts every ``time_step`` s.

    A sim node the ROS backend launches runs lock-step periods of the driver's own length; the
    in-process simulator steps by whatever the env asks. ``plugins``: the folder of the model
    plugins the worlds name (DynaBARN's), for either backend.
    """
    if name == "ros":
        options: dict[str, Any] = {"lockstep_period": time_step}
        if plugins is not None:
            options["plugins"] = str(plugins)
        return make_backend(name, options)
    if name == "sim" and plugins is not None:
        return SimBackend(plugins=plugins)
    return make_backend(name)


def make_eval_env(backend: Backend, score: ScoreConfig, time_step: float = 0.2, *,
                  success_radius: float | None = None,
                  domain_randomization: dict[str, Any] | str | None = None
                  ) -> tuple[MotionControlContinuousLaser, Tap]:
    """The env for evaluation: no collision cap, a step cap at the preset's time limit.

    ``time_step`` is the driver's period. ``success_radius`` (m) is where the env ends a run at
    the goal (None: EnvConfig's 0.5 m; the BARN protocol uses 1 m). ``domain_randomization``
    (the env's kwarg: a preset or a dict) perturbs the runs (``evaluate --perturb``); None keeps
    the perfect simulator. The stack that drives it is built on its ``config``.
    """
    tap = Tap(backend)
    max_step = math.ceil(score.max_time_s / time_step - 1e-9)
    radius: dict[str, Any] = {} if success_radius is None else {"success_radius": success_radius}
    if domain_randomization is not None:
        radius["domain_randomization"] = domain_randomization
    env = MotionControlContinuousLaser(backend=tap, max_collision=2**31 - 1, max_step=max_step,
                                       time_step=time_step, task="fixed", **radius)
    return env, tap


class _StateLog:
    """Samples of one run, optionally mirrored into a bag as they happen."""

    def __init__(self, recorder: BagRecorder | None, clock_s: float, tap: Tap) -> None:
        self.recorder, self.clock_s, self.tap = recorder, clock_s, tap
        self.times: list[float] = []
        self.poses: list[Pose2D] = []
        self.collided: list[bool] = []
        self.dynamic: list[bool] = []  # the latest contact was with a moving obstacle
        self.tracks: dict[str, list[tuple[float, float]]] = {}
        self.moving = False  # the run has moving obstacles (set at its first sample)

    def add(self, tr: Transition) -> None:
        prev = self.poses[-1] if self.poses else tr.pose
        dt = tr.time - self.times[-1] if self.times else 0.0
        states = self.tap.dynamic_states()
        if not self.times:
            self.moving = bool(states)
        self.times.append(tr.time)
        self.poses.append(tr.pose)
        self.collided.append(bool(tr.collided))
        self.dynamic.append(bool(tr.dynamic_collision))
        for state in states:  # where each was while present (a bag lists only those)
            if state.present:
                self.tracks.setdefault(state.name, []).append((state.x, state.y))
        if self.recorder is not None:
            twist = _body_twist(prev, tr.pose, dt)
            self.recorder.state(self.clock_s + tr.time, tr.pose, twist, tr.scan, tr.collided)
            if self.moving:
                self.recorder.model_states(self.clock_s + tr.time, tr.pose, twist, states,
                                           tr.dynamic_collision)

    def samples(self, goal: tuple[float, float]) -> RunSamples:
        return RunSamples(np.array(self.times), np.array(self.poses, dtype=np.float64),
                          np.array(self.collided), goal,
                          np.array(self.dynamic) if self.moving else None)


def run_path(env: MotionControlContinuousLaser, tap: Tap, stack: NavigationStack,
             path: TestPath, run: int, score: ScoreConfig, *, seed: int, success_radius: float,
             recorder: BagRecorder | None = None, clock_s: float = CLOCK_START_S,
             until: Callable[[Transition], bool] | None = None) -> RunRecord:
    """Drive one path once with ``stack`` and measure it (module docstring: the stop rules).

    ``recorder`` is an open :class:`~ros_jackal_ext.bags.recorder.BagRecorder` or None;
    ``clock_s`` the sim time its stamps start at. ``until`` is one more stop rule, shown every
    transition from the reset's on (a protocol whose clock starts mid-run, as BARN's does).
    """
    options: dict[str, Any] = {"world": path.world, "start": path.start,
                               "goal": (*path.goal, 0.0)}
    if path.dynamic_obstacles is not None:  # a seeded task draws the same obstacles every time
        options["dynamic_obstacles"] = path.dynamic_obstacles
        if path.seed is not None:
            options["dynamic_seed"] = [path.seed, seed]
    env.reset(seed=seed, options=options)
    log = _StateLog(recorder, clock_s, tap)
    if recorder is not None:
        recorder.goal(clock_s, *path.goal)
    last = tap.last
    assert last is not None
    stack.reset(last.pose, path.goal)
    log.add(last)
    if until is not None:
        until(last)
    recorded_plan: np.ndarray | None = None
    total, distance, collisions = 0.0, 0.0, 0
    max_distance = score.max_distance * path.optimal_distance
    while True:
        command = stack.command(last.scan, last.believed, last.time)
        plan = stack.plan()
        if recorder is not None and plan is not None and len(plan) and plan is not recorded_plan:
            recorder.plan(clock_s + log.times[-1], plan)  # once per replan, like navfn
            recorded_plan = plan
        _, reward, terminated, truncated, info = env.step(np.array(command))
        if recorder is not None:  # what the env sent, when it did
            recorder.command(clock_s + log.times[-1], *tap.command)
        total += float(reward)
        previous, was_collided = log.poses[-1], log.collided[-1]
        last = tap.last
        assert last is not None
        log.add(last)
        distance += math.hypot(last.pose.x - previous.x, last.pose.y - previous.y)
        collisions += int(last.collided and not was_collided)
        if (info["success"] or truncated or terminated or distance > max_distance
                or collisions > score.max_collisions or (until is not None and until(last))):
            break
    stack.observe(last.scan, last.believed, last.time)  # the final map and plan include it
    samples = log.samples(path.goal)
    plan = stack.plan()
    return RunRecord(path, run, samples, measure(samples, success_radius), total,
                     np.zeros((0, 2)) if plan is None else plan,
                     {name: np.array(xy) for name, xy in log.tracks.items()})


def _body_twist(prev: Pose2D, pose: Pose2D, dt: float) -> tuple[float, float]:
    """(v, w) in base_link from two poses dt apart: the twist odometry reports."""
    if dt <= 0.0:
        return 0.0, 0.0
    c, s = math.cos(prev.yaw), math.sin(prev.yaw)
    forward = c * (pose.x - prev.x) + s * (pose.y - prev.y)
    turn = (pose.yaw - prev.yaw + math.pi) % (2.0 * math.pi) - math.pi
    return forward / dt, turn / dt


def bag_name(directory: Path, path: TestPath, run: int) -> Path:
    """Where run ``run`` of ``path`` is recorded: ``<dir>/<path>-run<k>.bag``."""
    return directory / f"{path.name}-run{run}.bag"

