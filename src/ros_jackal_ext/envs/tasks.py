"""Start/goal tasks: the world's fixed pair (non-extended) or a fresh random pair per episode.

The randomized task is the thesis's §3.1.1 ("extended") with upstream's gaps closed: clearance is
the exact distance to every obstacle surface, walls included, computed from the world geometry
(upstream used hand-made 1 m zone tables, measured to a zone's corner, and ignored the walls);
randomness comes only from the ``np.random.Generator`` the env hands in (upstream used Python's
unseeded ``random``); and a pair must be joined by a collision-free path.

Per world, a :class:`RandomTask` builds once (and caches) a clearance raster: the exact distance
from each cell centre to the nearest obstacle surface, capped just above the clearance it needs.
Sampling then draws a batch of candidate cells whose centre could hold a valid point (clearance is
1-Lipschitz, so a point with clearance ``c`` lies in a cell whose centre has at least
``c - cell_diagonal/2``), a uniform point inside each, and keeps the first pair in draw order that
passes the exact checks (run only where the raster cannot decide: cells whose centre has at least
``c + cell_diagonal/2`` are clear throughout). Drawing cells uniformly and points uniformly inside
them makes the accepted points exactly uniform over the valid region, as upstream's rejection
sampling is.

Path existence: the footprint's inscribed disk (radius = half the width, 0.215 m) must be able to
travel from start to goal. Cells whose centre has clearance >= radius + cell/2 are free; any point
on the segment between two 4-adjacent free centres is within cell/2 of one, so a 4-connected chain
of free cells is a collision-free route for the disk. This is conservative by one cell (gaps
narrower than 2 * (0.215 + 0.025) m are treated as closed) and necessary, not sufficient, for the
0.508 m rectangle, which can always turn in place at the 1.7 m-clear start and goal.
"""

from __future__ import annotations

import functools
import math

import numpy as np
from scipy import ndimage

from ros_jackal_ext.errors import TaskSamplingError
from ros_jackal_ext.sim.collision import compile_world
from ros_jackal_ext.sim.geometry import Pose2D, World

__all__ = ["ClearanceRaster", "RandomTask", "clearance_raster", "fixed_task", "surface_distance"]

BATCH = 64
"""Candidate pairs drawn per vectorised try; in the 16 worlds about 1 pair in 6 passes, so one
batch almost always suffices and a reset costs one round of numpy calls."""


def fixed_task(init_position: tuple[float, float, float],
               goal_position: tuple[float, float, float]) -> tuple[Pose2D, Pose2D]:
    """ros_jackal's task: start ``init_position``, goal ``init + goal_position`` (x, y)."""
    x, y, yaw = init_position
    gx, gy, gyaw = goal_position
    return Pose2D(x, y, yaw), Pose2D(x + gx, y + gy, gyaw)


def surface_distance(xs: np.ndarray, ys: np.ndarray, boxes: np.ndarray,
                     cylinders: np.ndarray) -> np.ndarray:
    """Exact distance (m) from each point to the nearest obstacle surface; 0 inside an obstacle.

    ``boxes`` and ``cylinders`` are ``CompiledWorld`` rows; ``inf`` if there are none.
    Shapes: xs, ys (N,) -> (N,).
    """
    best = np.full(xs.shape, np.inf)
    if len(boxes):
        b = boxes
        dx = xs[:, None] - b[None, :, 0]  # [N, boxes]
        dy = ys[:, None] - b[None, :, 1]
        lx = np.maximum(np.abs(dx * b[:, 2] + dy * b[:, 3]) - b[:, 4], 0.0)
        ly = np.maximum(np.abs(dy * b[:, 2] - dx * b[:, 3]) - b[:, 5], 0.0)
        best = np.minimum(best, np.hypot(lx, ly).min(axis=1))
    if len(cylinders):
        q = cylinders
        centre = np.hypot(xs[:, None] - q[None, :, 0], ys[:, None] - q[None, :, 1])
        best = np.minimum(best, np.maximum(centre - q[:, 2], 0.0).min(axis=1))
    return best


class ClearanceRaster:
    """Capped exact clearance at the centres of a regular grid over ``world.bounds``."""

    def __init__(self, world: World, resolution: float, cap: float):
        bounds = world.bounds
        assert bounds is not None  # World.__post_init__ always sets it
        self.resolution = resolution
        self.x0, self.y0 = bounds.x_min, bounds.y_min
        self.shape = (max(1, math.ceil(bounds.height / resolution)),
                      max(1, math.ceil(bounds.width / resolution)))  # [rows = y, cols = x]
        self.clearance = np.full(self.shape, cap, dtype=np.float64)
        xs = self.x0 + resolution * (np.arange(self.shape[1]) + 0.5)
        ys = self.y0 + resolution * (np.arange(self.shape[0]) + 0.5)
        compiled = compile_world(world)
        # Each shape can only lower cells within (its bounding radius + cap) of its centre.
        no_boxes, no_cylinders = compiled.boxes[:0], compiled.cylinders[:0]
        shapes = [(row, math.hypot(row[4], row[5]), row[None], no_cylinders)
                  for row in compiled.boxes]
        shapes += [(row, row[2], no_boxes, row[None]) for row in compiled.cylinders]
        for row, radius, boxes, cylinders in shapes:
            reach = radius + cap
            cols = slice(*np.searchsorted(xs, [row[0] - reach, row[0] + reach]))
            lines = slice(*np.searchsorted(ys, [row[1] - reach, row[1] + reach]))
            gx, gy = np.meshgrid(xs[cols], ys[lines])
            dist = surface_distance(gx.ravel(), gy.ravel(), boxes, cylinders).reshape(gx.shape)
            np.minimum(self.clearance[lines, cols], dist, out=self.clearance[lines, cols])

    def cell_of(self, xs: np.ndarray, ys: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(row, col) of the cells holding the points (clipped to the grid)."""
        # np.minimum/np.maximum: np.clip's Python wrapper costs as much as the arithmetic here
        cols = np.minimum(np.maximum(((xs - self.x0) / self.resolution).astype(np.int64), 0),
                          self.shape[1] - 1)
        rows = np.minimum(np.maximum(((ys - self.y0) / self.resolution).astype(np.int64), 0),
                          self.shape[0] - 1)
        return rows, cols


@functools.lru_cache(maxsize=64)
def clearance_raster(world: World, resolution: float, cap: float) -> ClearanceRaster:
    """Cached :class:`ClearanceRaster` (one per world and setting, shared by every env)."""
    return ClearanceRaster(world, resolution, cap)


class RandomTask:
    """Thesis §3.1.1 sampler for one world: uniform valid start/goal pairs, headings in [-pi, pi).

    Args:
        world: the world (its ``bounds`` is the sampling area).
        min_distance, max_distance: allowed |start - goal| (m), inclusive.
        clearance: least distance from start and goal to every obstacle surface (m).
        path_radius: radius of the disk that must fit along a start-goal path (m).
        max_tries: candidate pairs to draw before giving up.
        resolution: raster cell size (m).

    Raises:
        TaskSamplingError: (at construction) no point of the world has the clearance, or no two
            valid points are ``min_distance`` apart.
    """

    def __init__(self, world: World, *, min_distance: float, max_distance: float,
                 clearance: float, path_radius: float, max_tries: int,
                 resolution: float = 0.05):
        self.world = world
        self.min_distance, self.max_distance = min_distance, max_distance
        self.clearance, self.max_tries = clearance, max_tries
        compiled = compile_world(world)
        self._obstacles = (compiled.boxes, compiled.cylinders)
        half_diagonal = resolution * math.sqrt(0.5)
        raster = clearance_raster(world, resolution, max(clearance, path_radius) + resolution)
        self._raster = raster
        cand_rows, cand_cols = np.nonzero(raster.clearance >= clearance - half_diagonal)
        self._cand_x = raster.x0 + resolution * cand_cols  # lower-left corners
        self._cand_y = raster.y0 + resolution * cand_rows
        # Every point of these cells is clear; only the others need the exact check.
        self._cand_sure = raster.clearance[cand_rows, cand_cols] >= clearance + half_diagonal
        self._labels, _ = ndimage.label(raster.clearance >= path_radius + 0.5 * resolution)
        if len(cand_rows) == 0:
            msg = f"no point is >= {clearance:g} m from every obstacle surface"
            raise self._error(msg)
        spread = math.hypot(np.ptp(self._cand_x), np.ptp(self._cand_y)) + 2 * resolution
        if spread < min_distance:
            msg = (
                f"the points >= {clearance:g} m from every obstacle lie within "
                f"{spread:.2f} m of each other, so none is {min_distance:g} m apart"
            )
            raise self._error(msg)

    def sample(self, rng: np.random.Generator) -> tuple[Pose2D, Pose2D]:
        """Draw (start, goal) from ``rng``; the goal's yaw is drawn too but only reported.

        Raises:
            TaskSamplingError: no valid pair among ``max_tries`` candidates.
        """
        res = self._raster.resolution
        for _ in range(max(1, math.ceil(self.max_tries / BATCH))):
            cells = rng.integers(len(self._cand_x), size=2 * BATCH)
            xs = self._cand_x[cells] + res * rng.random(2 * BATCH)
            ys = self._cand_y[cells] + res * rng.random(2 * BATCH)
            yaws = rng.uniform(-math.pi, math.pi, size=2 * BATCH)
            label = self._labels[self._raster.cell_of(xs, ys)]
            dist = np.hypot(xs[:BATCH] - xs[BATCH:], ys[:BATCH] - ys[BATCH:])
            ok = ((dist >= self.min_distance) & (dist <= self.max_distance)
                  & (label[:BATCH] == label[BATCH:]))
            clear = self._cand_sure[cells]
            hits = np.flatnonzero(ok)
            if len(hits) and clear[hits[0]] and clear[hits[0] + BATCH]:
                hits = hits[:1]  # the first candidate is clear throughout: no exact check
            else:
                unsure = np.flatnonzero(~clear & np.concatenate([ok, ok]))
                clear[unsure] = surface_distance(xs[unsure], ys[unsure],
                                                 *self._obstacles) >= self.clearance
                ok &= clear[:BATCH] & clear[BATCH:]
                hits = np.flatnonzero(ok)
            if len(hits):
                i, j = int(hits[0]), int(hits[0]) + BATCH
                return (Pose2D(float(xs[i]), float(ys[i]), float(yaws[i])),
                        Pose2D(float(xs[j]), float(ys[j]), float(yaws[j])))
        msg = f"no pair among {self.max_tries} candidates satisfies all constraints"
        raise self._error(msg)

    def _error(self, why: str) -> TaskSamplingError:
        msg = (f"expected a start/goal pair with {self.min_distance:g} m <= |start - goal| <= "
               f"{self.max_distance:g} m, both >= {self.clearance:g} m from every obstacle surface "
               f"(walls included) and joined by a collision-free path, got none: {why}. A small "
               "world such as BARN (4.5 x 4.5 m) needs its own task_min_distance, "
               "task_max_distance and task_clearance")
        return TaskSamplingError(msg, where=self.world.source or self.world.name, field="task")
