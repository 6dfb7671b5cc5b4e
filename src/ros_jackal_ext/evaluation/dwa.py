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
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ros_jackal_ext.config import spec
from ros_jackal_ext.envs.observation import GOAL_SCALE, NUM_BEAMS
from ros_jackal_ext.rl_algos.nets import NetSizes
from ros_jackal_ext.rl_algos.serialize import Policy, load_policy
from ros_jackal_ext.sim.kinematics import JackalConfig
from ros_jackal_ext.sim.lidar import LidarConfig

__all__ = ["DWA_NAME", "DwaConfig", "DwaPolicy", "load_driver"]

DWA_NAME = "dwa"
"""The reserved model name that means this planner (``--model dwa``)."""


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
        lidar = lidar or LidarConfig()
        angles = lidar.angles()
        self._beam = np.stack([np.cos(angles), np.sin(angles)], axis=1)  # [beams, 2]
        self._mount = np.array([lidar.mount_x, lidar.mount_y])
        cfg = self.config
        steps = max(1, round(cfg.horizon_s / cfg.rollout_dt))
        self._times = cfg.rollout_dt * np.arange(1, steps + 1)  # [T]

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        """The chosen twist for one observation (724 values)."""
        cfg = self.config
        obs = np.asarray(obs, dtype=np.float64).reshape(-1)
        ranges = (obs[:NUM_BEAMS] + 1.0) * 0.5 * cfg.laser_clip
        hits = ranges < cfg.laser_clip - 1e-3
        points = self._mount + ranges[hits, None] * self._beam[hits]  # [P, 2], base frame
        goal = GOAL_SCALE * (obs[NUM_BEAMS:NUM_BEAMS + 2] + 1.0)
        v0 = cfg.min_v + (obs[NUM_BEAMS + 2] + 1.0) * 0.5 * (cfg.max_v - cfg.min_v)
        w0 = cfg.min_w + (obs[NUM_BEAMS + 3] + 1.0) * 0.5 * (cfg.max_w - cfg.min_w)
        dv, dw = self.robot.max_accel_v * cfg.control_period, \
            self.robot.max_accel_w * cfg.control_period
        v = np.linspace(max(0.0, v0 - dv), max(0.0, min(cfg.max_v, v0 + dv)), cfg.v_samples)
        w = np.linspace(max(cfg.min_w, w0 - dw), min(cfg.max_w, w0 + dw), cfg.w_samples)
        vv, ww = (a.reshape(-1) for a in np.meshgrid(v, w, indexing="ij"))  # [M]
        x, y, yaw = _arcs(vv, ww, self._times)  # [M, T]
        clearance = self._clearance(points, x, y, yaw)  # [M]
        ok = clearance > cfg.margin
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
        if not len(points):
            return np.full(x.shape[0], np.inf)
        dx = points[None, None, :, 0] - x[..., None]  # [M, T, P]
        dy = points[None, None, :, 1] - y[..., None]
        c, s = np.cos(yaw)[..., None], np.sin(yaw)[..., None]
        along = np.abs(c * dx + s * dy) - self.robot.half_length
        across = np.abs(c * dy - s * dx) - self.robot.half_width
        gap = np.hypot(np.maximum(along, 0.0), np.maximum(across, 0.0))
        gap = np.where((along < 0.0) & (across < 0.0), 0.0, gap)
        near: np.ndarray = gap.min(axis=(1, 2))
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


def load_driver(model: str | Path) -> DwaPolicy | Policy:
    """``dwa`` -> a :class:`DwaPolicy`; anything else -> the learned policy file it names."""
    if str(model) == DWA_NAME:
        return DwaPolicy()
    return load_policy(model)
