"""A dynamic-window local planner (Fox, Burgard & Thrun 1997) that drives wherever a policy does.

The BARN Challenge's baseline is move_base's DWA local planner; ours is the same idea, reading
only what a learned policy reads: the 724-value observation (the scan clipped at ``laser_clip``,
the goal in the robot frame, the last command; ``envs/observation.py``). So ``--model dwa`` works
in ``evaluate``, ``barn`` and ``robustness``, alone (the goal is the final goal) or under
``--planner global`` (the goal is the mapless planner's local goal: navfn + DWA, as move_base).

Every control step it samples (v, w) pairs in the window the acceleration limits allow from the
last command, rolls each out as a constant-twist arc over ``horizon_s``, and measures the exact
distance from the footprint rectangle at every rolled-out pose to every scan return. Pairs whose
footprint comes within ``margin`` of a return are inadmissible; the rest are scored by progress
towards the goal, final heading error, clearance and speed (DWA's objective, with progress in
place of the heading-only term). With no admissible pair it turns in place towards the goal, or
backs off slowly when even that would touch.

The drivers a ``--model`` names (:func:`load_driver`): ``dwa`` is this planner, ``NAME+dwa`` the
learned policy NAME behind its admissibility check (:class:`ShieldedPolicy`), anything else a
learned policy file. Each is a :class:`Driver`: what the navigation stack (``stack.py``) drives
with.
"""

from __future__ import annotations

import hashlib
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol

import numpy as np

from ros_jackal_ext.config import spec
from ros_jackal_ext.envs.observation import GOAL_SCALE, NUM_BEAMS
from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.files import require_regular_file
from ros_jackal_ext.paths import resolve_model
from ros_jackal_ext.rl_algos.nets import NetSizes
from ros_jackal_ext.rl_algos.serialize import Policy, load_policy
from ros_jackal_ext.sim.collision import footprint_gap
from ros_jackal_ext.sim.kinematics import JackalConfig
from ros_jackal_ext.sim.lidar import LidarConfig

__all__ = ["DWA_NAME", "SHIELD_SUFFIX", "Driver", "DwaConfig", "DwaPolicy", "ShieldedPolicy",
           "driver_sha256", "load_driver"]


class Driver(Protocol):
    """What drives: ``driver(obs) -> (v, w)``, a learned :class:`Policy` or one of this module's.

    ``sizes.stack_frame`` is how many observations it reads (oldest first), ``time_step`` the
    period (s) it acts at.
    """

    sizes: NetSizes
    time_step: float

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        """The twist (v m/s, w rad/s) for one observation (stacked if ``stack_frame`` > 1)."""
        ...


DWA_NAME = "dwa"
"""The reserved model name that means this planner (``--model dwa``)."""
SHIELD_SUFFIX = "+dwa"
"""``--model NAME+dwa``: the learned policy NAME behind DWA's admissibility check."""


@dataclass(frozen=True)
class DwaConfig:
    """Window, rollout and objective; limits default to the env's action box (thesis config)."""

    min_v: float = spec(-1.0, doc="least linear command of the env's box (m/s)")
    max_v: float = spec(2.0, doc="greatest linear command (m/s)")
    min_w: float = spec(-3.14, doc="least angular command (rad/s)")
    max_w: float = spec(3.14, doc="greatest angular command (rad/s)")
    laser_clip: float = spec(5.0, doc="the env's laser_clip: ranges at it are no return (m)",
                             low=0.0, low_open=True)
    control_period: float = spec(0.2, doc="seconds between commands (the env's time_step)",
                                 low=0.0, low_open=True)
    horizon_s: float = spec(1.2, doc="rollout length of each candidate (s)", low=0.0,
                            low_open=True)
    rollout_dt: float = spec(0.1, doc="spacing of the rolled-out poses (s)", low=0.0,
                             low_open=True)
    v_samples: int = spec(9, doc="linear velocities sampled in the window", low=2)
    w_samples: int = spec(21, doc="angular velocities sampled in the window", low=2)
    margin: float = spec(0.08, doc="least footprint-to-return distance of an admissible arc (m)",
                         low=0.0)
    progress_weight: float = spec(1.0, doc="reward per metre of progress towards the goal")
    heading_weight: float = spec(0.3, doc="cost per radian of final heading error")
    clearance_weight: float = spec(0.6, doc="reward for clearance, saturating at clearance_cap")
    clearance_cap: float = spec(0.5, doc="clearance beyond this earns nothing more (m)", low=0.0,
                                low_open=True)
    speed_weight: float = spec(0.2, doc="reward per m/s of forward speed")
    reverse_v: float = spec(0.0, doc="fastest reverse the window reaches (m/s); 0: none",
                            low=0.0)
    """min_v is the env's action box, which the observation's last command is scaled by."""
    standstill: bool = spec(True, doc="standing still (v 0, |w| < min_turn) may be chosen")
    """False: only when no pair that moves is admissible. A DWA boxed in where every forward
    arc comes too near scores standing still best and, seeing nothing new, stands for good
    (a local minimum); made to move, it turns or backs out (with ``reverse_v``)."""
    min_turn: float = spec(0.3, doc="slowest turn in place that counts as moving (rad/s)",
                           low=0.0)


class DwaPolicy:
    """``policy(obs) -> (v m/s, w rad/s)``, the interface of a loaded learned policy.

    Args:
        config: window, rollout and objective settings.
        robot: the footprint and acceleration limits that bound the window.
        lidar: the beam angles and mount of the scan in the observation.
    """

    sizes = NetSizes()
    """The observation it reads: one 724-value frame (what callers size the env's stack by)."""

    def __init__(self, config: DwaConfig | None = None, robot: JackalConfig | None = None,
                 lidar: LidarConfig | None = None) -> None:
        self.config = config or DwaConfig()
        self.robot = robot or JackalConfig()
        self._lidar = lidar or LidarConfig()
        cfg = self.config
        self.time_step = cfg.control_period
        """Seconds between commands: the period callers step their env by (as a Policy's)."""
        steps = max(1, round(cfg.horizon_s / cfg.rollout_dt))
        self._times = cfg.rollout_dt * np.arange(1, steps + 1)  # [T]

    def decode(self, obs: np.ndarray) -> tuple[np.ndarray, np.ndarray, float, float]:
        """Scan returns [P, 2] (base frame), goal (x, y) and last (v, w) of the newest frame."""
        cfg = self.config
        obs = np.asarray(obs, dtype=np.float64).reshape(-1)[-(NUM_BEAMS + 4):]
        ranges = (obs[:NUM_BEAMS] + 1.0) * 0.5 * cfg.laser_clip
        points = self._lidar.base_points(ranges, cfg.laser_clip - 1e-3)
        goal = GOAL_SCALE * (obs[NUM_BEAMS:NUM_BEAMS + 2] + 1.0)
        v0 = cfg.min_v + (obs[NUM_BEAMS + 2] + 1.0) * 0.5 * (cfg.max_v - cfg.min_v)
        w0 = cfg.min_w + (obs[NUM_BEAMS + 3] + 1.0) * 0.5 * (cfg.max_w - cfg.min_w)
        return points, goal, float(v0), float(w0)

    def clearance(self, obs: np.ndarray, v: float, w: float, horizon_s: float) -> float:
        """Least footprint-to-return distance of the arc (v, w) held for ``horizon_s``."""
        points, _, _, _ = self.decode(obs)
        times = self._times[self._times <= horizon_s + 1e-9]
        x, y, yaw = _arcs(np.array([v]), np.array([w]), times)
        return float(self._clearance(points, x, y, yaw)[0])

    def __call__(self, obs: np.ndarray, remembered: np.ndarray | None = None) -> np.ndarray:
        """The chosen twist for one observation (724 values).

        ``remembered``: more obstacle points (K, 2) in the base frame that every arc must
        clear as it clears the scan's (a map's memory of what the scan no longer shows).
        """
        cfg = self.config
        points, goal, v0, w0 = self.decode(obs)
        if remembered is not None:
            points = np.concatenate([points, remembered])
        dv, dw = self.robot.max_accel_v * cfg.control_period, \
            self.robot.max_accel_w * cfg.control_period
        floor = max(cfg.min_v, -cfg.reverse_v)
        v = np.linspace(max(floor, v0 - dv), max(floor, min(cfg.max_v, v0 + dv)), cfg.v_samples)
        if v[0] < 0.0 < v[-1]:  # a window that reaches back keeps stopping among its choices
            v = np.union1d(v, [0.0])
        w = np.linspace(max(cfg.min_w, w0 - dw), min(cfg.max_w, w0 + dw), cfg.w_samples)
        vv, ww = (a.reshape(-1) for a in np.meshgrid(v, w, indexing="ij"))  # [M]
        x, y, yaw = _arcs(vv, ww, self._times)  # [M, T]
        clearance = self._clearance(points, x, y, yaw)  # [M]
        ok = clearance > cfg.margin
        if not cfg.standstill:  # move if any pair that moves is admissible
            moving = ok & ((np.abs(vv) > 1e-6) | (np.abs(ww) >= cfg.min_turn))
            ok = moving if moving.any() else ok
        if not ok.any():
            return self._recover(points, goal)
        dist0 = math.hypot(*goal)
        progress = dist0 - np.hypot(goal[0] - x[:, -1], goal[1] - y[:, -1])
        bearing = np.arctan2(goal[1] - y[:, -1], goal[0] - x[:, -1]) - yaw[:, -1]
        heading = np.abs(np.arctan2(np.sin(bearing), np.cos(bearing)))
        score = (cfg.progress_weight * progress - cfg.heading_weight * heading
                 + cfg.clearance_weight * np.minimum(clearance, cfg.clearance_cap)
                 / cfg.clearance_cap + cfg.speed_weight * vv)
        best = int(np.argmax(np.where(ok, score, -np.inf)))
        return np.array([vv[best], ww[best]], dtype=np.float32)

    def _clearance(self, points: np.ndarray, x: np.ndarray, y: np.ndarray,
                   yaw: np.ndarray) -> np.ndarray:
        """Least distance from the footprint at any rolled-out pose to any return, per arc."""
        gap = footprint_gap(points, x, y, yaw, self.robot.half_length, self.robot.half_width)
        near: np.ndarray = gap.min(axis=1)  # [M, T] -> [M]
        return near

    def _recover(self, points: np.ndarray, goal: np.ndarray) -> np.ndarray:
        """No admissible arc: turn in place towards the goal if that is free, else back off."""
        cfg = self.config
        turn = math.copysign(min(cfg.max_w, 1.5), math.atan2(goal[1], goal[0]) or 1.0)
        x, y, yaw = _arcs(np.zeros(1), np.array([turn]), self._times[:4])
        if self._clearance(points, x, y, yaw)[0] > 0.5 * cfg.margin:
            return np.array([0.0, turn], dtype=np.float32)
        return np.array([max(cfg.min_v, -0.3), 0.0], dtype=np.float32)


def _arcs(v: np.ndarray, w: np.ndarray, t: np.ndarray) -> tuple[np.ndarray, ...]:
    """Poses (x, y, yaw) [M, T] of constant-twist arcs from the origin at times ``t``."""
    yaw = w[:, None] * t[None, :]
    straight = np.abs(w) < 1e-6
    safe_w = np.where(straight, 1.0, w)[:, None]
    x = np.where(straight[:, None], v[:, None] * t, v[:, None] * np.sin(yaw) / safe_w)
    y = np.where(straight[:, None], 0.0, v[:, None] * (1.0 - np.cos(yaw)) / safe_w)
    return x, y, yaw


class ShieldedPolicy:
    """A learned policy whose commands must pass DWA's admissibility check (a safety shield).

    Each step the policy's twist, held for ``horizon_s``, must keep the footprint ``margin``
    from every scan return; if it does not, DWA's own choice is sent instead. The policy drives
    whenever it is safe by that check, so speed and route stay the policy's.

    Args:
        policy: the learned policy (a loaded policy file).
        dwa: the planner that checks and replaces its commands.
        horizon_s: how long the policy's twist is checked for (s).
    """

    def __init__(self, policy: Policy, dwa: DwaPolicy | None = None,
                 horizon_s: float = 0.6) -> None:
        self.policy = policy
        # DWA's window is what it can reach in one period: the policy's, which drives.
        self.dwa = dwa or DwaPolicy(DwaConfig(control_period=policy.time_step))
        if abs(self.dwa.time_step - policy.time_step) > 1e-9:
            msg = f"expected the policy's period {policy.time_step} s, got {self.dwa.time_step}"
            raise ConfigError(msg, where="ShieldedPolicy", field="dwa.control_period")
        self.sizes = policy.sizes
        self.time_step = policy.time_step
        self.horizon_s = horizon_s
        self.vetoes = 0
        """Steps whose command the shield replaced (since construction)."""

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        """The policy's twist if admissible, else DWA's."""
        action = np.asarray(self.policy(obs), dtype=np.float32)
        v, w = float(action[0]), float(action[1])
        if self.dwa.clearance(obs, v, w, self.horizon_s) > self.dwa.config.margin:
            return action
        self.vetoes += 1
        return self.dwa(obs)


def load_driver(model: str | Path) -> DwaPolicy | Policy | ShieldedPolicy:
    """The driver a ``--model`` value names.

    ``dwa`` is a :class:`DwaPolicy`, ``NAME+dwa`` NAME's policy behind the DWA shield, and
    anything else the learned policy file it names.
    """
    name = str(model)
    if name == DWA_NAME:
        return DwaPolicy()
    if name.endswith(SHIELD_SUFFIX):
        return ShieldedPolicy(load_policy(name.removesuffix(SHIELD_SUFFIX)))
    return load_policy(model)


def driver_sha256(model: str | Path) -> str | None:
    """SHA-256 of the weights a ``--model`` value drives with; None for ``dwa`` (no weights).

    What a resumable sweep records: a path names a file whose content can change between two
    runs, so only the content says whether a resumed sweep still evaluates the same model.
    """
    name = str(model)
    if name == DWA_NAME:
        return None
    file = require_regular_file(resolve_model(name.removesuffix(SHIELD_SUFFIX)))
    return hashlib.sha256(file.read_bytes()).hexdigest()
