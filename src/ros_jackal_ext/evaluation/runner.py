"""Evaluation runs as in thesis chapter 4: a policy drives every test path, runs are measured.

Observations come from ``envs.observation.build_observation``, as in training; the runner only
changes what the env is asked:

* ``max_collision`` is effectively unbounded and ``max_step`` covers the preset's time limit, so
  an episode continues after collisions, counting them, until the runner's own stop rules:
  goal reached, distance past ``max_distance x optimal``, more than ``max_collisions``
  collisions, or the time limit (the thesis's failure conditions, section 4.2.5).
* The backend is wrapped in a :class:`Tap` that remembers the last transition and command, the
  raw material for the bag and the planner (the env's observation clips the scan at 5 m).
* With ``planner="global"`` a :class:`LocalGoal` wrapper replaces the goal entries of each
  observation by the planner's local goal, rebuilt with the same observation function and the
  env's config, before any frame stacking; the policy never sees the final goal (Experiment 2).
* With ``planner="recovery"`` a :class:`Recovery` wrapper lets the driver steer on the final
  goal while the planner maps every scan; once the robot is stuck (``RecoveryConfig``), DWA on
  the planner's local goal, the classical pair, drives for the rest of the run.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any, SupportsFloat

import gymnasium as gym
import numpy as np

from ros_jackal_ext.envs.backends import Backend, Transition, make_backend
from ros_jackal_ext.envs.env_config import EnvConfig
from ros_jackal_ext.envs.observation import build_observation
from ros_jackal_ext.evaluation.path_sets import TestPath
from ros_jackal_ext.evaluation.planner import (
    DwaConfig,
    DwaPolicy,
    GlobalPlanner,
    PlannerConfig,
    RecoveryConfig,
)
from ros_jackal_ext.evaluation.score import RunRecord, RunSamples, ScoreConfig, measure
from ros_jackal_ext.sim.dynamic import ObstacleState
from ros_jackal_ext.sim.geometry import Pose2D, World
from ros_jackal_ext.sim.scenario import Scenario

if TYPE_CHECKING:  # rosbags loads only when bags are recorded
    from ros_jackal_ext.bags.recorder import BagRecorder

__all__ = ["CLOCK_START_S", "LocalGoal", "Recovery", "Tap", "bag_name", "driver_backend",
           "make_eval_env", "run_path"]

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


class LocalGoal(gym.ObservationWrapper[np.ndarray, np.ndarray, np.ndarray]):
    """Feed the mapless planner's local goal to the policy in place of the final goal.

    Args:
        env: the evaluation env (not yet frame-stacked).
        tap: the Tap the env drives, whose last transition the planner reads.
        env_config: the env's config, which sets the observation's scaling.
        config: the planner's settings.
    """

    def __init__(self, env: gym.Env[np.ndarray, np.ndarray], tap: Tap, env_config: EnvConfig,
                 config: PlannerConfig | None = None) -> None:
        super().__init__(env)
        self.tap = tap
        self.env_config = env_config
        self.config = config or PlannerConfig()
        self.planner: GlobalPlanner | None = None

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None
              ) -> tuple[np.ndarray, dict[str, Any]]:
        """Reset the env and start a fresh planner towards this episode's goal."""
        obs, info = self.env.reset(seed=seed, options=options)
        goal = info["goal"]
        self.planner = GlobalPlanner((goal.x, goal.y), info["pose"], self.config)
        return self.observation(obs), info

    def observation(self, observation: np.ndarray) -> np.ndarray:
        """Rebuild the observation with the planner's local goal in place of the final goal."""
        assert self.planner is not None, "observation() before reset()"
        return _planned_observation(self.tap, self.env_config, self.planner)


RECOVERY_REVERSE_V = 0.5
"""Fastest reverse of the recovery's DWA (m/s)."""
REMEMBER_M = 2.0
"""Radius of the map's obstacles the recovery's arcs must clear (m): a 1.2 s arc at 1.5 m/s."""


class Recovery(gym.Wrapper[np.ndarray, np.ndarray, np.ndarray, np.ndarray]):
    """Hand a stuck robot to the classical pair: DWA on the mapless planner's local goal.

    The driver's commands pass through untouched and it sees the env's own observation (the
    final goal), while the planner folds in every scan, so the map is ready when it is needed.
    Once the robot has been ``window_s`` without progress (``RecoveryConfig``), every command is
    DWA's, aimed at the planner's local goal, for the rest of the run: move_base's idea of a
    recovery behaviour, with the pair that needs a map as the recovery of one that has a scan.

    Args:
        env: the evaluation env (not yet frame-stacked).
        tap: the Tap the env drives, whose last transition the planner reads.
        env_config: the env's config, which sets the observation's scaling.
        time_step: the env's seconds per action (DWA's window is one period's reach).
        planner: the planner's settings.
        rule: when the robot counts as stuck.
    """

    def __init__(self, env: gym.Env[np.ndarray, np.ndarray], tap: Tap, env_config: EnvConfig,
                 time_step: float, planner: PlannerConfig | None = None,
                 rule: RecoveryConfig | None = None) -> None:
        super().__init__(env)
        self.tap = tap
        self.env_config = env_config
        self.config = planner or PlannerConfig()
        self.rule = rule or RecoveryConfig()
        # It must not stand still where the driver did, and may back out of where it stands,
        # slowly (as move_base's recoveries do).
        self.dwa = DwaPolicy(DwaConfig(control_period=time_step, reverse_v=RECOVERY_REVERSE_V,
                                       standstill=False))
        self.planner: GlobalPlanner | None = None
        self.recovering = False
        """True from the step the robot was found stuck to the end of the run."""
        self._best = (math.inf, 0.0)  # (least distance to the goal, sim time it was reached)
        self._planned = np.zeros(0, dtype=np.float32)  # DWA's observation, once recovering
        self._pose = Pose2D(0.0, 0.0, 0.0)  # the robot's belief at the last transition

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None
              ) -> tuple[np.ndarray, dict[str, Any]]:
        """Reset the env, start a fresh planner and give the driver the wheel."""
        obs, info = self.env.reset(seed=seed, options=options)
        goal = info["goal"]
        self.planner = GlobalPlanner((goal.x, goal.y), info["pose"], self.config)
        self.recovering = False
        self._best = (math.inf, 0.0)
        self._watch()
        return obs, info

    def step(self, action: np.ndarray) -> tuple[np.ndarray, SupportsFloat, bool, bool,
                                                dict[str, Any]]:
        """Send the driver's command, or DWA's once the robot has been found stuck."""
        assert self.planner is not None, "step() before reset()"
        if self.recovering:  # arcs clear the map's obstacles too: backing out is blind
            action = self.dwa(self._planned, self.planner.occupied_near(self._pose, REMEMBER_M))
        result = self.env.step(action)
        self._watch()
        return result

    def _watch(self) -> None:
        """Apply the stuck rule to the newest pose and map its scan (planning once stuck)."""
        last, planner = self.tap.last, self.planner
        assert last is not None, "step() before reset()"
        assert planner is not None, "step() before reset()"
        pose = self._pose = last.believed
        distance = math.hypot(planner.goal[0] - pose.x, planner.goal[1] - pose.y)
        if distance <= self._best[0] - self.rule.progress_m or math.isinf(self._best[0]):
            self._best = (distance, last.time)
        elif last.time - self._best[1] >= self.rule.window_s:
            self.recovering = True
        if self.recovering:  # DWA's observation: the scan folded in, replanned when due
            self._planned = _planned_observation(self.tap, self.env_config, planner)
        else:
            planner.integrate_scan(pose, last.scan)


def _planned_observation(tap: Tap, env_config: EnvConfig, planner: GlobalPlanner) -> np.ndarray:
    """The observation of the tap's last transition with the planner's local goal as its goal."""
    last = tap.last
    assert last is not None, "observation before reset()"
    pose = last.believed  # odometry when it drifts (domain randomization), as the env's
    local = planner.update(pose, last.scan, last.time)
    return build_observation(env_config, last.scan, pose, local[0] - pose.x,
                             local[1] - pose.y, *tap.command)


def driver_backend(name: str, time_step: float) -> Backend:
    """The ``--backend`` for a driver that acts every ``time_step`` s.

    A sim node the ROS backend launches runs lock-step periods of the driver's own length; the
    in-process simulator steps by whatever the env asks.
    """
    return make_backend(name, {"lockstep_period": time_step} if name == "ros" else None)


def make_eval_env(backend: Backend, score: ScoreConfig, planner: PlannerConfig | None,
                  stack_frame: int, time_step: float = 0.2, *,
                  success_radius: float | None = None,
                  domain_randomization: dict[str, Any] | str | None = None,
                  recovery: RecoveryConfig | None = None
                  ) -> tuple[gym.Env[np.ndarray, np.ndarray], Tap]:
    """The env for evaluation: no collision cap, a step cap at the preset's time limit.

    With a ``planner`` config the policy sees the mapless planner's local goal (Experiment 2);
    with a ``recovery`` rule as well, it sees the final goal until the rule finds the robot
    stuck, and then DWA on the planner's local goal drives (:class:`Recovery`).
    ``success_radius`` (m) is where the env ends a run at the goal (None: EnvConfig's 0.5 m;
    the BARN protocol uses 1 m). ``domain_randomization`` (the env's kwarg: a preset or a dict)
    perturbs the runs (``evaluate --perturb``); None keeps the perfect simulator.
    """
    from ros_jackal_ext.envs.motion_control import MotionControlContinuousLaser
    from ros_jackal_ext.envs.wrappers import StackFrame

    tap = Tap(backend)
    max_step = math.ceil(score.max_time_s / time_step - 1e-9)
    radius: dict[str, Any] = {} if success_radius is None else {"success_radius": success_radius}
    if domain_randomization is not None:
        radius["domain_randomization"] = domain_randomization
    base = MotionControlContinuousLaser(backend=tap, max_collision=2**31 - 1, max_step=max_step,
                                        time_step=time_step, task="fixed", **radius)
    env: gym.Env[np.ndarray, np.ndarray] = base
    if recovery is not None:
        env = Recovery(env, tap, base.config, time_step, planner, recovery)
    elif planner is not None:
        env = LocalGoal(env, tap, base.config, planner)
    if stack_frame > 1:
        env = StackFrame(env, stack_frame)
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


def run_path(env: gym.Env[np.ndarray, np.ndarray], tap: Tap, policy: Callable[[np.ndarray],
             np.ndarray], path: TestPath, run: int, score: ScoreConfig, *, seed: int,
             success_radius: float, recorder: BagRecorder | None = None,
             clock_s: float = CLOCK_START_S,
             until: Callable[[Transition], bool] | None = None
             ) -> RunRecord:
    """Drive one path once and measure it (see module docstring for the stop rules).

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
    obs, _ = env.reset(seed=seed, options=options)
    log = _StateLog(recorder, clock_s, tap)
    if recorder is not None:
        recorder.goal(clock_s, *path.goal)
    assert tap.last is not None
    log.add(tap.last)
    if until is not None:
        until(tap.last)
    plan_of = _plan_source(env)
    recorded_plan: np.ndarray | None = None
    total, distance, collisions = 0.0, 0.0, 0
    max_distance = score.max_distance * path.optimal_distance
    while True:
        plan = plan_of()
        if recorder is not None and plan is not None and len(plan) and plan is not recorded_plan:
            recorder.plan(clock_s + log.times[-1], plan)  # once per replan, like navfn
            recorded_plan = plan
        obs, reward, terminated, truncated, info = env.step(policy(obs))
        if recorder is not None:  # what the env sent (clipped to the action box), when it did
            recorder.command(clock_s + log.times[-1], *tap.command)
        total += float(reward)
        last = log.poses[-1]
        was_collided = log.collided[-1]
        log.add(tap.last)
        distance += math.hypot(tap.last.pose.x - last.x, tap.last.pose.y - last.y)
        collisions += int(tap.last.collided and not was_collided)
        if (info["success"] or truncated or terminated or distance > max_distance
                or collisions > score.max_collisions or (until is not None and until(tap.last))):
            break
    samples = log.samples(path.goal)
    plan = plan_of()
    return RunRecord(path, run, samples, measure(samples, success_radius), total,
                     np.zeros((0, 2)) if plan is None else plan,
                     {name: np.array(xy) for name, xy in log.tracks.items()})


def _plan_source(env: gym.Env[np.ndarray, np.ndarray]) -> Callable[[], np.ndarray | None]:
    layer: Any = env
    while isinstance(layer, gym.Wrapper):
        if isinstance(layer, LocalGoal | Recovery):
            wrapper = layer
            return lambda: None if wrapper.planner is None else wrapper.planner.plan
        layer = layer.env
    return lambda: None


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

