"""One navigation stack for every host: ``evaluate``, ``barn``, ``robustness`` and the nav node.

What scores is what ships: the evaluation runner and the ROS node hand the same object what a
robot has each control period (the newest scan, the pose it believes in, the time since the
goal was set) and send the ``(v, w)`` it returns. It holds, with their state:

* the **driver** (:func:`~.dwa.load_driver`: a learned policy, ``NAME+dwa``, ``dwa``), fed the
  observation of ``envs.observation.build_observation`` with the env's config, stacked over
  ``sizes.stack_frame`` periods as the env's ``StackFrame`` stacks it;
* optionally the **mapless planner** (:class:`~.planner.GlobalPlanner`): with
  ``--planner global`` the driver sees the planner's local goal instead of the final goal
  (Experiment 2);
* optionally the **recovery** (``--planner recovery``, :class:`RecoveryConfig`): the driver
  steers on the final goal while the planner maps every scan; once the robot has made no
  progress for ``window_s``, DWA on the planner's local goal (the classical pair, move_base's
  idea of a recovery behaviour) drives for the rest of the run.

The command is clipped to the env's action box exactly as ``env.step`` clips it, and the last
command (what the observation carries) is the stack's own previous output: on a robot that is
what was sent, in the runner what the env applied. The measured twist is not an input: the
policies were trained on the commanded one.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np

from ros_jackal_ext.config import from_dict, spec
from ros_jackal_ext.envs.env_config import EnvConfig
from ros_jackal_ext.envs.observation import build_observation
from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.navigation.dwa import Driver, DwaConfig, DwaPolicy
from ros_jackal_ext.navigation.planner import GlobalPlanner, PlannerConfig
from ros_jackal_ext.sim.geometry import Pose2D

__all__ = ["DRIVER", "PLANNER_MODES", "RECOVERY", "NavigationStack", "Progress",
           "RecoveryConfig", "planner_mode"]


@dataclass(frozen=True)
class RecoveryConfig:
    """When the classical pair takes the robot over from its driver (``--planner recovery``).

    Progress is a new least distance to the goal: one at least ``progress_m`` below every
    distance before it. A robot without progress for ``window_s`` is stuck (a dead end or a gap
    its shield will not pass, where it would wait out the 100 s), and the classical pair
    drives it for the rest of the run. A run that makes progress never notices the rule.
    """

    window_s: float = spec(5.0, doc="sim seconds without progress that count as stuck",
                           low=0.0, low_open=True)
    progress_m: float = spec(0.5, doc="how much nearer the goal than ever before is progress (m)",
                             low=0.0, low_open=True)


PLANNER_MODES = ("none", "global", "recovery")
"""``--planner`` values: no planner, the planner's local goal throughout (Experiment 2), or the
planner with DWA as the recovery of a stuck driver (:class:`RecoveryConfig`)."""


def planner_mode(name: str, lookahead: float | None, where: str
                 ) -> tuple[PlannerConfig | None, RecoveryConfig | None]:
    """The planner and recovery rule a ``--planner`` / ``--lookahead`` pair asks for.

    Raises:
        ConfigError: an unknown mode, or a lookahead without a planner (named, at ``where``).
    """
    if name not in PLANNER_MODES:
        msg = f"expected one of {', '.join(PLANNER_MODES)}, got {name!r}"
        raise ConfigError(msg, where=where, field="--planner")
    if name == "none":
        if lookahead is not None:
            msg = f"expected --planner global or recovery with a lookahead, got --planner {name}"
            raise ConfigError(msg, where=where, field="--lookahead")
        return None, None
    planner = (PlannerConfig() if lookahead is None
               else from_dict(PlannerConfig, {"lookahead": lookahead}, where=where))
    return planner, RecoveryConfig() if name == "recovery" else None


class Progress:
    """How long the robot has gone without coming ``step_m`` nearer the goal than ever before."""

    def __init__(self, step_m: float) -> None:
        self.step_m = step_m
        self._best = math.inf  # the least distance to the goal so far (m)
        self._since = 0.0  # when it was reached (s)

    def reset(self) -> None:
        """Forget the run: the next distance is the first best."""
        self._best, self._since = math.inf, 0.0

    def update(self, distance: float, time: float) -> float:
        """Fold in the distance to the goal at ``time``; seconds since the last progress."""
        if distance <= self._best - self.step_m or math.isinf(self._best):
            self._best, self._since = distance, time
        return time - self._since


RECOVERY_REVERSE_V = 0.5
"""Fastest reverse of the recovery's DWA (m/s)."""
REMEMBER_M = 2.0
"""Radius of the map's obstacles the recovery's arcs must clear (m): a 1.2 s arc at 1.5 m/s."""
DRIVER, RECOVERY = "driver", "recovery"
"""The values of :attr:`NavigationStack.mode`: who drives now."""


class NavigationStack:
    """Driver, optional mapless planner and optional recovery: percepts in, ``(v, w)`` out.

    Call :meth:`reset` once per goal, then :meth:`command` once per control period with the
    newest percept; :meth:`observe` folds a percept in without deciding (the last one of a run,
    so the planner's final map and plan include it).

    Args:
        driver: what drives (:func:`~.dwa.load_driver`).
        env: the env's config: the observation's scaling and the action box the command is
            clipped to (None: the defaults, as the policies were trained).
        planner: the mapless planner's settings; None: the driver sees the final goal.
        recovery: with a planner, the rule that hands a stuck robot to DWA on the planner's
            local goal; None: the driver sees the planner's local goal throughout.

    Raises:
        ConfigError: a recovery without a planner.
    """

    def __init__(self, driver: Driver, env: EnvConfig | None = None,
                 planner: PlannerConfig | None = None, recovery: RecoveryConfig | None = None
                 ) -> None:
        if recovery is not None and planner is None:
            msg = "expected a planner config with a recovery rule (the recovery drives on it)"
            raise ConfigError(msg, where="NavigationStack", field="planner")
        self.driver = driver
        self.env = env or EnvConfig()
        self.planner_config = planner
        self.recovery = recovery
        self.progress = Progress((recovery or RecoveryConfig()).progress_m)
        # The recovery must not stand still where the driver did, and may back out of where it
        # stands, slowly (as move_base's recoveries do); its window is the driver's period.
        self._dwa = DwaPolicy(DwaConfig(control_period=driver.time_step,
                                        reverse_v=RECOVERY_REVERSE_V, standstill=False))
        self._frames: deque[np.ndarray] = deque(maxlen=driver.sizes.stack_frame)
        self._goal: tuple[float, float] | None = None
        self._planner: GlobalPlanner | None = None
        self._recovering = False
        self._stalled_s = 0.0
        self._last = (0.0, 0.0)
        self._reads = np.zeros(0, dtype=np.float32)  # what the component that drives reads now

    @property
    def goal(self) -> tuple[float, float] | None:
        """The goal (x, y) of the last reset, in the frame of the poses (None before one)."""
        return self._goal

    @property
    def mode(self) -> str:
        """``"driver"``, or ``"recovery"`` from the period the robot was found stuck on."""
        return RECOVERY if self._recovering else DRIVER

    @property
    def stalled_s(self) -> float:
        """Seconds, at the newest percept, since the robot last made progress.

        Progress is RecoveryConfig's ``progress_m`` (the default rule's without a recovery).
        """
        return self._stalled_s

    def reset(self, start: Pose2D, goal: tuple[float, float]) -> None:
        """A new goal: a fresh planner window centred on ``start``, the driver at the wheel."""
        self._goal = (float(goal[0]), float(goal[1]))
        cfg = self.planner_config
        self._planner = None if cfg is None else GlobalPlanner(self._goal, start, cfg)
        self._recovering = False
        self.progress.reset()
        self._stalled_s = 0.0
        self._frames.clear()
        self._last = (0.0, 0.0)

    def plan(self) -> np.ndarray | None:
        """The planner's plan, (N, 2) in the poses' frame, possibly empty; None: no planner.

        The same array object until the planner replans (hosts publish it once per replan).
        """
        return None if self._planner is None else self._planner.plan

    def observe(self, scan: np.ndarray, pose: Pose2D, time: float) -> None:
        """Fold in a percept: the progress rule, the planner's map (and plan), the observation.

        Args:
            scan: (720,) ranges (m); NaN and inf read as build_observation reads them.
            pose: the pose the robot believes in (odometry), in the goal's frame.
            time: seconds since the goal was set (the planner's and the rule's clock).
        """
        goal, planner = self._goal, self._planner
        assert goal is not None, "observe() before reset()"
        self._stalled_s = self.progress.update(math.hypot(goal[0] - pose.x, goal[1] - pose.y),
                                               time)
        if self.recovery is not None and self._stalled_s >= self.recovery.window_s:
            self._recovering = True
        if self._recovering:  # DWA's observation: the scan folded in, replanned when due
            assert planner is not None
            self._reads = self._observation(scan, pose, planner.update(pose, scan, time))
            return
        target = goal
        if planner is not None and self.recovery is None:
            target = planner.update(pose, scan, time)
        elif planner is not None:  # the recovery's map is ready when it is needed
            planner.integrate_scan(pose, scan)
        if not self._frames:  # the first percept fills every slot, as StackFrame's reset
            self._frames.extend([self._observation(scan, pose, target)]
                                * self.driver.sizes.stack_frame)
        else:
            self._frames.append(self._observation(scan, pose, target))
        self._reads = self._frames[0] if len(self._frames) == 1 else np.stack(self._frames)

    def command(self, scan: np.ndarray, pose: Pose2D, time: float) -> tuple[float, float]:
        """:meth:`observe` the percept and return the command (v m/s, w rad/s) to send now."""
        self.observe(scan, pose, time)
        if self._recovering:  # arcs clear the map's obstacles too: backing out is blind
            assert self._planner is not None
            action = self._dwa(self._reads, self._planner.occupied_near(pose, REMEMBER_M))
        else:
            action = self.driver(self._reads)
        env = self.env  # as env.step clips, so the env applies exactly this command
        v = min(max(float(action[0]), env.min_v), env.max_v)
        w = min(max(float(action[1]), env.min_w), env.max_w)
        self._last = (v, w)
        return v, w

    def _observation(self, scan: np.ndarray, pose: Pose2D, target: tuple[float, float]
                     ) -> np.ndarray:
        """The 724 values for a percept with ``target`` as the goal and the last command."""
        return build_observation(self.env, scan, pose, target[0] - pose.x, target[1] - pose.y,
                                 *self._last)
