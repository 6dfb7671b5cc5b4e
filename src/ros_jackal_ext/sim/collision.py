"""Exact footprint collisions: the Jackal's oriented rectangle against boxes and cylinders.

A :class:`World` is compiled once into flat float64 arrays (:class:`CompiledWorld`) that the
numba kernels here, in :mod:`~ros_jackal_ext.sim.lidar` and in the simulator loop share.
Separation is signed: positive is a gap, negative a penetration depth. Rectangle pairs use the
separating-axis test (exact sign; exact Euclidean distance whenever it is below the contact
skin, which is all the simulator needs); rectangle-circle pairs use the exact closest point.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from ros_jackal_ext.sim.geometry import Pose2D, World

__all__ = ["CompiledWorld", "compile_world", "footprint_corners", "footprint_gap",
           "footprint_separation"]

BOX_FIELDS = 6
"""Columns of CompiledWorld.boxes: cx, cy, cos(yaw), sin(yaw), half_x, half_y."""
CYL_FIELDS = 3
"""Columns of CompiledWorld.cylinders: cx, cy, radius."""


@dataclass(frozen=True, eq=False)
class CompiledWorld:
    """A world as contiguous arrays for the numba kernels (built once per world)."""

    world: World
    boxes: np.ndarray
    """float64 (n_boxes, 6): cx, cy, cos(yaw), sin(yaw), half_x, half_y."""
    box_radii: np.ndarray
    """float64 (n_boxes,): bounding-circle radius of each box (broad phase)."""
    cylinders: np.ndarray
    """float64 (n_cylinders, 3): cx, cy, radius."""


def compile_world(world: World) -> CompiledWorld:
    """Flatten a world's obstacles into the arrays the kernels read."""
    boxes = np.array([[b.x, b.y, math.cos(b.yaw), math.sin(b.yaw), 0.5 * b.size_x, 0.5 * b.size_y]
                      for b in world.boxes], dtype=np.float64).reshape(-1, BOX_FIELDS)
    cylinders = np.array([[c.x, c.y, c.radius] for c in world.cylinders],
                         dtype=np.float64).reshape(-1, CYL_FIELDS)
    radii = np.hypot(boxes[:, 4], boxes[:, 5])
    for array in (boxes, cylinders, radii):
        array.setflags(write=False)
    return CompiledWorld(world, np.ascontiguousarray(boxes), np.ascontiguousarray(radii),
                         np.ascontiguousarray(cylinders))


def footprint_corners(pose: Pose2D, half_length: float, half_width: float) -> np.ndarray:
    """The footprint's four corners (4, 2), counter-clockwise, in the world frame."""
    c, s = math.cos(pose.yaw), math.sin(pose.yaw)
    local = np.array([[-half_length, -half_width], [half_length, -half_width],
                      [half_length, half_width], [-half_length, half_width]])
    corners: np.ndarray = local @ np.array([[c, s], [-s, c]]) + np.array([pose.x, pose.y])
    return corners


def footprint_gap(points: np.ndarray, x: np.ndarray, y: np.ndarray, yaw: np.ndarray,
                  half_length: float, half_width: float) -> np.ndarray:
    """Least distance from the footprint at each pose to any of ``points`` (m; 0 inside it).

    ``points`` [P, 2] and the poses (``x``, ``y``, ``yaw``, any one shape S) share one frame
    (the base frame of the scan that saw the points, for the DWA and the env's safety margin);
    the result has shape S, ``inf`` everywhere without points. Vectorised numpy: the callers
    hand it many poses or many points at once, where a numba loop gains nothing.
    """
    if not len(points):
        return np.full(np.shape(x), np.inf)
    dx = points[:, 0] - np.asarray(x)[..., None]  # [*S, P]
    dy = points[:, 1] - np.asarray(y)[..., None]
    c, s = np.cos(yaw)[..., None], np.sin(yaw)[..., None]
    along = np.abs(c * dx + s * dy) - half_length
    across = np.abs(c * dy - s * dx) - half_width
    gap = np.hypot(np.maximum(along, 0.0), np.maximum(across, 0.0))
    gap = np.where((along < 0.0) & (across < 0.0), 0.0, gap)
    nearest: np.ndarray = gap.min(axis=-1)
    return nearest


def footprint_separation(compiled: CompiledWorld, pose: Pose2D, half_length: float,
                         half_width: float, skin: float = 1e-4) -> float:
    """Smallest signed separation between the footprint at ``pose`` and any obstacle (m).

    Exact when below ``skin`` (and always exact in sign); ``inf`` in an empty world.
    """
    n_boxes, n_cyls = len(compiled.boxes), len(compiled.cylinders)
    return min_separation(pose.x, pose.y, math.cos(pose.yaw), math.sin(pose.yaw), half_length,
                          half_width, compiled.boxes, compiled.cylinders,
                          np.arange(n_boxes), n_boxes, np.arange(n_cyls), n_cyls, skin)


@njit(cache=True)
def _point_rect_distance(px: float, py: float, cx: float, cy: float, c: float, s: float,
                         hx: float, hy: float) -> float:
    dx, dy = px - cx, py - cy
    lx = abs(dx * c + dy * s) - hx
    ly = abs(-dx * s + dy * c) - hy
    return math.hypot(max(lx, 0.0), max(ly, 0.0))


@njit(cache=True)
def _rect_distance(ax: float, ay: float, ac: float, as_: float, ahx: float, ahy: float,
                   bx: float, by: float, bc: float, bs: float, bhx: float, bhy: float) -> float:
    # Two disjoint convex polygons are closest at a vertex of one of them.
    best = math.inf
    for sx in (-1.0, 1.0):
        for sy in (-1.0, 1.0):
            px = ax + ac * sx * ahx - as_ * sy * ahy
            py = ay + as_ * sx * ahx + ac * sy * ahy
            best = min(best, _point_rect_distance(px, py, bx, by, bc, bs, bhx, bhy))
            qx = bx + bc * sx * bhx - bs * sy * bhy
            qy = by + bs * sx * bhx + bc * sy * bhy
            best = min(best, _point_rect_distance(qx, qy, ax, ay, ac, as_, ahx, ahy))
    return best


@njit(cache=True)
def rect_rect_separation(ax: float, ay: float, ac: float, as_: float, ahx: float, ahy: float,
                         bx: float, by: float, bc: float, bs: float, bhx: float, bhy: float,
                         skin: float) -> float:
    """Signed separation of two oriented rectangles (exact when below ``skin``)."""
    dx, dy = bx - ax, by - ay
    best = -math.inf
    for k in range(4):
        if k == 0:
            ux, uy = ac, as_
        elif k == 1:
            ux, uy = -as_, ac
        elif k == 2:
            ux, uy = bc, bs
        else:
            ux, uy = -bs, bc
        ra = ahx * abs(ac * ux + as_ * uy) + ahy * abs(-as_ * ux + ac * uy)
        rb = bhx * abs(bc * ux + bs * uy) + bhy * abs(-bs * ux + bc * uy)
        best = max(best, abs(dx * ux + dy * uy) - ra - rb)
    if 0.0 <= best <= skin:  # SAT under-estimates corner-to-corner gaps; get the true distance
        return _rect_distance(ax, ay, ac, as_, ahx, ahy, bx, by, bc, bs, bhx, bhy)
    return best


@njit(cache=True)
def rect_circle_separation(ax: float, ay: float, ac: float, as_: float, ahx: float, ahy: float,
                           cx: float, cy: float, r: float) -> float:
    """Signed separation of an oriented rectangle and a circle (exact)."""
    dx, dy = cx - ax, cy - ay
    px = abs(dx * ac + dy * as_)
    py = abs(-dx * as_ + dy * ac)
    if px <= ahx and py <= ahy:  # centre inside the rectangle
        return -min(ahx - px, ahy - py) - r
    return math.hypot(max(px - ahx, 0.0), max(py - ahy, 0.0)) - r


@njit(cache=True)
def min_separation(x: float, y: float, c: float, s: float, hx: float, hy: float,
                   boxes: np.ndarray, cylinders: np.ndarray, box_ids: np.ndarray, n_boxes: int,
                   cyl_ids: np.ndarray, n_cyls: int, skin: float) -> float:
    """Smallest signed separation of the footprint against the listed obstacles."""
    best = math.inf
    for k in range(n_boxes):
        b = boxes[box_ids[k]]
        best = min(best, rect_rect_separation(x, y, c, s, hx, hy, b[0], b[1], b[2], b[3], b[4],
                                              b[5], skin))
    for k in range(n_cyls):
        q = cylinders[cyl_ids[k]]
        best = min(best, rect_circle_separation(x, y, c, s, hx, hy, q[0], q[1], q[2]))
    return best


@njit(cache=True)
def near_obstacles(x: float, y: float, reach: float, boxes: np.ndarray, box_radii: np.ndarray,
                   cylinders: np.ndarray, box_ids: np.ndarray, cyl_ids: np.ndarray
                   ) -> tuple[int, int]:
    """Broad phase: the obstacles whose bounding circle comes within ``reach`` of (x, y).

    Their indices go into ``box_ids``/``cyl_ids``; returns how many of each.
    """
    n_boxes = 0
    for i in range(boxes.shape[0]):
        lim = reach + box_radii[i]
        dx, dy = boxes[i, 0] - x, boxes[i, 1] - y
        if dx * dx + dy * dy <= lim * lim:
            box_ids[n_boxes] = i
            n_boxes += 1
    n_cyls = 0
    for i in range(cylinders.shape[0]):
        lim = reach + cylinders[i, 2]
        dx, dy = cylinders[i, 0] - x, cylinders[i, 1] - y
        if dx * dx + dy * dy <= lim * lim:
            cyl_ids[n_cyls] = i
            n_cyls += 1
    return n_boxes, n_cyls
