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

The navigation stack (``stack.py``) drives with it: its local goal in place of the final one
(``--planner global``), or as the map of the recovery (``--planner recovery``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.ndimage import distance_transform_edt
from scipy.signal import savgol_filter
from skimage.graph import MCP_Geometric

from ros_jackal_ext.config import spec
from ros_jackal_ext.sim.geometry import Pose2D
from ros_jackal_ext.sim.kinematics import JackalConfig
from ros_jackal_ext.sim.lidar import LidarConfig, sensor_pose

__all__ = ["FREE", "OCCUPIED", "UNKNOWN", "GlobalPlanner", "PlannerConfig"]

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
        rc: np.ndarray = ij[..., ::-1]
        return rc

    def cell_centres(self, rc: np.ndarray) -> np.ndarray:
        """World (x, y) of cell centres for (..., 2) (row, col) indices."""
        xy: np.ndarray = self.origin + (np.asarray(rc)[..., ::-1] + 0.5) * self.config.resolution
        return xy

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
