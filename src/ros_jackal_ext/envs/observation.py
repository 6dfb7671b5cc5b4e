"""The policy's 724-value observation, built in one place from a scan, a pose, a goal and a command.

The env (every step), the evaluation's local-goal wrapper (the planner's goal in place of the
final one) and the deployed policy node all call :func:`build_observation`, so a policy sees at
deployment exactly the scaling it was trained on. It needs only the env's
:class:`~.env_config.EnvConfig`, not an env or a backend.

| index    | value                                                   | range     |
|----------|---------------------------------------------------------|-----------|
| 0..719   | ranges clipped at laser_clip, ``2 r / laser_clip - 1``  | [-1, 1]   |
| 720, 721 | goal in the robot frame (x fwd, y left), ``g / 5 - 1``  | unbounded |
| 722, 723 | last action, ``(a - bias) / scale`` of the action box   | [-1, 1]   |
"""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np

from ros_jackal_ext.envs.env_config import EnvConfig
from ros_jackal_ext.sim.geometry import Pose2D

__all__ = ["GOAL_SCALE", "NUM_BEAMS", "OBS_SIZE", "build_observation", "fill_goal_action",
           "fill_goal_actions", "observation_space", "scale_scans"]

NUM_BEAMS = 720
OBS_SIZE = NUM_BEAMS + 2 + 2
GOAL_SCALE = 5.0
"""Upstream's ``goal / 5 - 1`` scaling of the robot-frame goal ("roughly (-1, 1)")."""


def observation_space() -> gym.spaces.Box:
    """``Box((724,), float32)``: [-1, 1] but the goal entries, which are unbounded.

    The robot may drive arbitrarily far from the goal (upstream declared [0, 5] for everything,
    which its own values break).
    """
    low = np.full(OBS_SIZE, -1.0, dtype=np.float32)
    high = np.full(OBS_SIZE, 1.0, dtype=np.float32)
    low[NUM_BEAMS:NUM_BEAMS + 2], high[NUM_BEAMS:NUM_BEAMS + 2] = -np.inf, np.inf
    return gym.spaces.Box(low, high, dtype=np.float32)


def build_observation(config: EnvConfig, scan: np.ndarray, pose: Pose2D, dx: float, dy: float,
                      v: float, w: float) -> np.ndarray:
    """The observation for a scan, a pose, the world-frame goal offset and the last command.

    Args:
        config: the env's config (laser_clip and the action box set the scaling).
        scan: (720,) ranges in metres; NaN and +inf (a ROS driver's "no return") read as
            laser_clip, -inf as 0.
        pose: the robot's pose, world frame.
        dx: goal x minus robot x, world frame (m).
        dy: goal y minus robot y, world frame (m).
        v: the last linear command (m/s).
        w: the last angular command (rad/s).

    Returns:
        float32 (724,), laid out as the module docstring's table.
    """
    obs = np.empty(OBS_SIZE, dtype=np.float32)
    scale_scans(config, scan, obs)
    fill_goal_action(config, obs, pose, dx, dy, v, w)
    return obs


def scale_scans(config: EnvConfig, scans: np.ndarray, out: np.ndarray) -> None:
    """Write the beam entries of observations: ``out[..., :720]`` from ``scans`` [..., 720].

    Elementwise, so the vector env scales all its robots' scans in one call and each row is
    what :func:`build_observation` gives for that scan.
    """
    beams = out[..., :NUM_BEAMS]
    # fmin, not minimum: NaN and +inf (a driver's "no return") read as laser_clip; then -inf
    # (and any negative range) reads as 0, so no NaN or inf ever reaches the network.
    np.fmin(scans, config.laser_clip, out=beams)
    np.maximum(beams, 0.0, out=beams)
    beams *= 2.0 / config.laser_clip
    beams -= 1.0


def fill_goal_action(config: EnvConfig, obs: np.ndarray, pose: Pose2D, dx: float, dy: float,
                     v: float, w: float) -> None:
    """Write the goal and last-action entries (720..723) of one observation (module table)."""
    c, s = math.cos(pose.yaw), math.sin(pose.yaw)
    obs[NUM_BEAMS] = (c * dx + s * dy) / GOAL_SCALE - 1.0
    obs[NUM_BEAMS + 1] = (c * dy - s * dx) / GOAL_SCALE - 1.0
    v_bias, v_scale = 0.5 * (config.max_v + config.min_v), 0.5 * (config.max_v - config.min_v)
    w_bias, w_scale = 0.5 * (config.max_w + config.min_w), 0.5 * (config.max_w - config.min_w)
    obs[NUM_BEAMS + 2] = (v - v_bias) / v_scale
    obs[NUM_BEAMS + 3] = (w - w_bias) / w_scale


def fill_goal_actions(config: EnvConfig, obs: np.ndarray, rows: np.ndarray | slice,
                      yaw: np.ndarray, dx: np.ndarray, dy: np.ndarray, v: np.ndarray,
                      w: np.ndarray) -> None:
    """:func:`fill_goal_action` of the observations ``obs[rows]`` at once (the vector env).

    ``yaw``, ``dx``, ``dy``, ``v`` and ``w`` are float64, one entry per row. Bit for bit the
    single robot's: the same float64 operations in the same order (cos and sin from ``math``,
    as there), then each value rounded to float32 once.
    """
    yaws = yaw.tolist()
    c = np.fromiter(map(math.cos, yaws), dtype=np.float64, count=len(yaws))
    s = np.fromiter(map(math.sin, yaws), dtype=np.float64, count=len(yaws))
    v_bias, v_scale = 0.5 * (config.max_v + config.min_v), 0.5 * (config.max_v - config.min_v)
    w_bias, w_scale = 0.5 * (config.max_w + config.min_w), 0.5 * (config.max_w - config.min_w)
    obs[rows, NUM_BEAMS] = (c * dx + s * dy) / GOAL_SCALE - 1.0
    obs[rows, NUM_BEAMS + 1] = (c * dy - s * dx) / GOAL_SCALE - 1.0
    obs[rows, NUM_BEAMS + 2] = (v - v_bias) / v_scale
    obs[rows, NUM_BEAMS + 3] = (w - w_bias) / w_scale
