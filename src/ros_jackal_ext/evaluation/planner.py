"""A mapless global planner: Experiment 2's MoveBase/NavfnROS stand-in (Debian has no move_base).

As in the thesis (section 4.3: "MoveBase was used without a map ... default NavfnROS"), it knows
only what the LiDAR has shown it:

* **Rolling occupancy grid** in the odometry frame, 0.05 m cells (the upstream costmaps'
  resolution). Each scan clears the cells along every beam up to ``raytrace_range`` and marks the
  end cell of every beam that hit something within ``obstacle_range`` (costmap_2d's obstacle
  layer; upstream ``obstacle_range: 2.5``, ``raytrace_range: 3.0``). The window follows the robot:
  when it strays ``recenter_fraction`` of the half-size from the centre, the grid shifts by whole
  cells and the uncovered band becomes unknown.
* **Inflation**: cells within the footprint's inscribed radius (0.215 m) plus upstream's
  ``footprint_padding`` (0.1 m) of a marked cell are lethal, and the cost decays as
  ``exp(-10 (d - r))`` out to ``inflation_radius`` (costmap_2d's inflation layer,
  ``cost_scaling_factor: 10``).
* **Navfn-style search**: Dijkstra (scikit-image ``MCP_Geometric``, 8-connected, edge cost =
  length x mean cell cost) from the robot to the goal, unknown cells counted as free (navfn's
  ``allow_unknown: true``), replanned every ``replan_period_s`` and whenever a new obstacle
  blocks the current plan. A goal outside the window is projected onto its edge.
* **Local goal**: the plan is smoothed with a Savitzky-Golay filter (window 19, order 3, as
  upstream ``envs/move_base.py``) and the first point at least ``lookahead`` (1 m) from the
  robot is handed to the policy instead of the final goal; the last point if none is that far.

``plan`` is an (N, 2) array in the odometry frame; a ROS adapter publishes it as nav_msgs/Path.

``--planner recovery`` keeps the planner out of the driver's way until the driver is stuck
(:class:`RecoveryConfig`); then DWA on its local goal drives (``runner.Recovery``).

A dynamic-window local planner (Fox, Burgard & Thrun 1997) that drives wherever a policy does.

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
from scipy.ndimage import distance_transform_edt
from scipy.signal import savgol_filter
from skimage.graph import MCP_Geometric

from ros_jackal_ext.config import from_dict, spec
from ros_jackal_ext.envs.observation import GOAL_SCALE, NUM_BEAMS
from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.rl_algos.nets import NetSizes
from ros_jackal_ext.rl_algos.serialize import Policy, load_policy
from ros_jackal_ext.sim.collision import footprint_gap
from ros_jackal_ext.sim.geometry import Pose2D
from ros_jackal_ext.sim.kinematics import JackalConfig
from ros_jackal_ext.sim.lidar import LidarConfig, sensor_pose

__all__ = ["DWA_NAME", "FREE", "OCCUPIED", "PLANNER_MODES", "SHIELD_SUFFIX", "UNKNOWN",
           "DwaConfig", "DwaPolicy", "GlobalPlanner", "PlannerConfig", "RecoveryConfig",
           "ShieldedPolicy", "load_driver", "planner_mode"]

UNKNOWN, FREE, OCCUPIED = -1, 0, 1


@dataclass(frozen=True)
class PlannerConfig:
    """Grid, inflation and search settings; defaults follow ros_jackal's move_base configs."""

    resolution: float = spec(0.05, doc="cell size (m); upstream costmaps", low=0.005, high=1.0)
    size: float = spec(24.0, doc="side of the rolling window (m)", low=2.0)
    obstacle_range: float = spec(2.5, doc="mark hits nearer than this (m)", low=0.0)
    raytrace_range: float = spec(3.0, doc="clear free space up to this (m)", low=0.0)
    inscribed_radius: float = spec(JackalConfig().half_width, doc="footprint half width (m)",
                                   low=0.0)
    """0.215 m: the simulated Jackal's half width (``JackalConfig``, the footprint's one home)."""
    footprint_padding: float = spec(0.1, doc="added to the footprint (m); upstream padding",
                                    low=0.0)
    inflation_radius: float = spec(0.65, doc="cost decays to neutral at this distance (m)",
                                   low=0.0)
    cost_scaling: float = spec(10.0, doc="exp decay rate of the inflation cost (1/m)", low=0.0)
    inflation_weight: float = spec(4.0, doc="extra cost just outside the lethal radius", low=0.0)
    replan_period_s: float = spec(0.5, doc="replan at least this often (sim s)", low=0.0,
                                  low_open=True)
    lookahead: float = spec(1.0, doc="local goal distance along the plan (m); upstream los",
                            low=0.0)
    recenter_fraction: float = spec(0.5, doc="shift the window past this share of half-size",
                                    low=0.0, high=1.0, low_open=True)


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


class GlobalPlanner:
    """Online grid + Dijkstra planner; call :meth:`update` once per control step.

    Args:
        goal: final goal (x, y) in the odometry frame (m).
        start: the robot's first pose; the window is centred on it.
        config: planner settings.
        lidar: the scan geometry (beam angles, mount, range_max).
    """

    def __init__(self, goal: tuple[float, float], start: Pose2D,
                 config: PlannerConfig | None = None, lidar: LidarConfig | None = None) -> None:
        self.config = config or PlannerConfig()
        self.lidar = lidar or LidarConfig()
        self.goal = (float(goal[0]), float(goal[1]))
        n = round(self.config.size / self.config.resolution)
        self.grid = np.full((n, n), UNKNOWN, dtype=np.int8)  # [row = y, col = x]
        self.origin = np.array([start.x, start.y]) - 0.5 * n * self.config.resolution
        self.plan = np.zeros((0, 2))
        self._last_plan_time = -math.inf
        self._angles = self.lidar.angles()

    # -- grid ---------------------------------------------------------------------------------
    def cell(self, xy: np.ndarray) -> np.ndarray:
        """Integer (row, col) of world points (..., 2), unclipped."""
        ij = np.floor((np.asarray(xy) - self.origin) / self.config.resolution).astype(np.int64)
        return ij[..., ::-1]

    def cell_centres(self, rc: np.ndarray) -> np.ndarray:
        """World (x, y) of cell centres for (..., 2) (row, col) indices."""
        return self.origin + (np.asarray(rc)[..., ::-1] + 0.5) * self.config.resolution

    def occupied_near(self, pose: Pose2D, radius: float) -> np.ndarray:
        """Marked cells within ``radius`` of ``pose``, as (K, 2) points in its base frame.

        The map remembers what the scan has stopped showing: what lies behind the robot,
        outside the LiDAR's 270 degrees, where a robot backing out would go.
        """
        n = self.grid.shape[0]
        lo = np.clip(self.cell(np.array([pose.x - radius, pose.y - radius])), 0, n)
        hi = np.clip(self.cell(np.array([pose.x + radius, pose.y + radius])) + 1, 0, n)
        rows, cols = np.nonzero(self.grid[lo[0]:hi[0], lo[1]:hi[1]] == OCCUPIED)
        xy = self.cell_centres(np.stack([rows + lo[0], cols + lo[1]], axis=1))
        dx, dy = xy[:, 0] - pose.x, xy[:, 1] - pose.y
        c, s = math.cos(pose.yaw), math.sin(pose.yaw)
        local = np.stack([c * dx + s * dy, c * dy - s * dx], axis=1)
        near: np.ndarray = local[np.hypot(local[:, 0], local[:, 1]) <= radius]
        return near

    def integrate_scan(self, pose: Pose2D, scan: np.ndarray) -> None:
        """Raytrace free space and mark hits of one scan taken at ``pose``."""
        self._recenter(pose)
        cfg, n = self.config, self.grid.shape[0]
        sensor = sensor_pose(pose, self.lidar)
        ranges = np.asarray(scan, dtype=np.float64)
        bearings = sensor.yaw + self._angles
        dirs = np.stack([np.cos(bearings), np.sin(bearings)], axis=1)  # [beams, 2]
        clear_to = np.minimum(ranges, cfg.raytrace_range) - cfg.resolution
        steps = np.arange(0.0, cfg.raytrace_range, 0.5 * cfg.resolution)  # [samples]
        pts = (np.array([sensor.x, sensor.y]) + steps[None, :, None] * dirs[:, None, :])
        keep = steps[None, :] < clear_to[:, None]  # [beams, samples]
        self._set(self.cell(pts[keep]), FREE, n)
        hit = (ranges < cfg.obstacle_range) & (ranges < self.lidar.range_max - 1e-6)
        ends = np.array([sensor.x, sensor.y]) + ranges[hit, None] * dirs[hit]
        new = self._set(self.cell(ends), OCCUPIED, n)
        if self.plan.size and self._blocks_plan(ends[new]):
            self._last_plan_time = -math.inf  # a new obstacle on the plan: replan now

    def _set(self, rc: np.ndarray, value: int, n: int) -> np.ndarray:
        """Set the cells inside the window; True for each cell whose value changed."""
        inside = np.all((rc >= 0) & (rc < n), axis=1)
        changed = np.zeros(len(rc), dtype=bool)
        rows, cols = rc[inside, 0], rc[inside, 1]
        changed[inside] = self.grid[rows, cols] != value
        self.grid[rows, cols] = value
        return changed

    def _recenter(self, pose: Pose2D) -> None:
        half = 0.5 * self.config.size
        centre = self.origin + half
        offset = np.array([pose.x, pose.y]) - centre
        if np.max(np.abs(offset)) <= self.config.recenter_fraction * half:
            return
        shift = np.round(offset / self.config.resolution).astype(np.int64)  # cells, (x, y)
        self.grid = _shifted(self.grid, int(shift[1]), int(shift[0]))
        self.origin = self.origin + shift * self.config.resolution

    def costs(self) -> np.ndarray:
        """Traversal cost per cell: 1 neutral, growing near obstacles, inf if lethal."""
        cfg = self.config
        occupied = self.grid == OCCUPIED
        if not occupied.any():
            return np.ones(self.grid.shape)
        lethal = cfg.inscribed_radius + cfg.footprint_padding
        dist = distance_transform_edt(~occupied) * cfg.resolution
        decay = np.exp(-cfg.cost_scaling * (dist - lethal))
        cost: np.ndarray = 1.0 + cfg.inflation_weight * decay
        cost[dist > cfg.inflation_radius] = 1.0
        cost[dist <= lethal] = np.inf
        return cost

    # -- planning -----------------------------------------------------------------------------
    def update(self, pose: Pose2D, scan: np.ndarray, time_s: float) -> tuple[float, float]:
        """Fold in a scan, replan if due, and return the local goal (x, y) for the policy."""
        self.integrate_scan(pose, scan)
        if time_s - self._last_plan_time >= self.config.replan_period_s:
            self.replan(pose)
            self._last_plan_time = time_s
        return self.local_goal(pose)

    def replan(self, pose: Pose2D) -> np.ndarray:
        """Dijkstra from the robot's cell to the goal's (projected into the window)."""
        n = self.grid.shape[0]
        start = np.clip(self.cell(np.array([pose.x, pose.y])), 0, n - 1)
        goal = np.clip(self.cell(np.array(self.goal)), 0, n - 1)
        cost = self.costs()
        cost[tuple(start)] = cost[tuple(goal)] = 1.0  # navfn plans from/to inscribed cells too
        mcp = MCP_Geometric(cost, fully_connected=True)
        cumulative, _ = mcp.find_costs([tuple(start)], [tuple(goal)], find_all_ends=True)
        if not np.isfinite(cumulative[tuple(goal)]):
            self.plan = np.zeros((0, 2))  # enclosed: keep heading for the goal itself
            return self.plan
        path = self.cell_centres(np.array(mcp.traceback(tuple(goal)), dtype=np.int64))
        if len(path) > 19:
            path = savgol_filter(path, 19, 3, axis=0)
        path[0] = (pose.x, pose.y)
        self.plan = path
        return path

    def local_goal(self, pose: Pose2D) -> tuple[float, float]:
        """First plan point at least ``lookahead`` from the robot; the last one, or the goal."""
        if not self.plan.size:
            return self.goal
        dist = np.hypot(self.plan[:, 0] - pose.x, self.plan[:, 1] - pose.y)
        far = np.flatnonzero(dist >= self.config.lookahead)
        point = self.plan[far[0]] if far.size else self.plan[-1]
        return float(point[0]), float(point[1])

    def _blocks_plan(self, hits: np.ndarray) -> bool:
        """True if a newly marked hit makes a point of the plan lethal."""
        if not len(hits):
            return False
        cfg = self.config
        reach = cfg.inscribed_radius + cfg.footprint_padding + cfg.resolution
        gaps = self.plan[:, None, :] - hits[None, :, :]  # [plan, hits, 2]
        return bool((np.einsum("phk,phk->ph", gaps, gaps) < reach * reach).any())


def _shifted(grid: np.ndarray, rows: int, cols: int) -> np.ndarray:
    """``grid`` moved by (rows, cols) cells toward the origin; uncovered cells are unknown."""
    n_r, n_c = grid.shape
    out = np.full_like(grid, UNKNOWN)
    src_r = slice(max(rows, 0), n_r + min(rows, 0))
    dst_r = slice(max(-rows, 0), n_r - max(rows, 0))
    src_c = slice(max(cols, 0), n_c + min(cols, 0))
    dst_c = slice(max(-cols, 0), n_c - max(cols, 0))
    out[dst_r, dst_c] = grid[src_r, src_c]
    return out


# --- dwa ---------------------------------------------------------------------------------------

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
