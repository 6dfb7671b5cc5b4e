"""Top-down pictures of a world: obstacles, robot footprint and heading, LiDAR scan, path, goal.

``render_world`` makes a matplotlib Figure (Agg) for PNGs people look at. ``FrameRenderer`` makes
video frames: it draws the obstacles once into a background image, then stamps the moving parts
into a copy with scikit-image, so a frame costs a few milliseconds instead of a full redraw.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Sequence
from pathlib import Path
from typing import NamedTuple

import matplotlib as mpl

mpl.use("Agg")  # the backend before pyplot is imported
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.patches import Circle, Polygon
from skimage.draw import disk, line, polygon

from ros_jackal_ext.atomic import atomic_savefig
from ros_jackal_ext.sim.collision import footprint_corners
from ros_jackal_ext.sim.geometry import Bounds, ObstacleState, Pose2D, World
from ros_jackal_ext.sim.kinematics import JackalConfig
from ros_jackal_ext.sim.lidar import LidarConfig

__all__ = ["FrameRenderer", "ScanView", "draw_world", "render_rgb", "render_sheet",
           "render_world", "scan_points"]

_BOX_COLOR, _CYL_COLOR, _DYN_COLOR = "#6b6b6b", "#3b6fb6", "#c98a2b"


class ScanView(NamedTuple):
    """What is needed to place a scan in the world: ranges and beam angles (LaserScan names)."""

    ranges: np.ndarray
    angle_min: float
    angle_increment: float
    range_max: float = math.inf
    mount: tuple[float, float] = (0.0, 0.0)
    """Laser position in the robot frame (x forward, y left), metres."""

    @classmethod
    def from_lidar(cls, ranges: np.ndarray, lidar: LidarConfig) -> ScanView:
        """Pair a scan with the LidarConfig that produced it."""
        return cls(np.asarray(ranges), lidar.angle_min, lidar.angle_increment, lidar.range_max,
                   (lidar.mount_x, lidar.mount_y))


def _margin_bounds(world: World, margin: float) -> Bounds:
    b = world.bounds
    assert b is not None
    return Bounds(b.x_min - margin, b.y_min - margin, b.x_max + margin, b.y_max + margin)


def draw_world(ax: Axes, world: World, *, margin: float = 0.5, show_bounds: bool = True) -> None:
    """Draw the obstacles (boxes as rotated rectangles, cylinders as circles) on ``ax``."""
    for box in world.boxes:
        ax.add_patch(Polygon(box.corners(), closed=True, linewidth=0,
                             facecolor=_BOX_COLOR if box.static else _DYN_COLOR))
    for cyl in world.cylinders:
        ax.add_patch(Circle((cyl.x, cyl.y), cyl.radius, linewidth=0,
                            facecolor=_CYL_COLOR if cyl.static else _DYN_COLOR))
    b = world.bounds
    assert b is not None
    if show_bounds:
        ax.add_patch(Polygon([(b.x_min, b.y_min), (b.x_max, b.y_min), (b.x_max, b.y_max),
                              (b.x_min, b.y_max)], closed=True, fill=False, linestyle=":",
                             edgecolor="0.6", linewidth=0.8))
    view = _margin_bounds(world, margin)
    ax.set_xlim(view.x_min, view.x_max)
    ax.set_ylim(view.y_min, view.y_max)
    ax.set_aspect("equal")


def _robot_corners(pose: Pose2D, footprint: tuple[float, float] | None) -> np.ndarray:
    """(4, 2) corners of the robot's rectangle at ``pose``: the simulator's own footprint.

    ``footprint`` is (length, width) in metres; None is the simulated Jackal's
    (``JackalConfig``), so a picture shows exactly the rectangle that collides.
    """
    if footprint is None:
        robot = JackalConfig()
        return footprint_corners(pose, robot.half_length, robot.half_width)
    return footprint_corners(pose, 0.5 * footprint[0], 0.5 * footprint[1])


def scan_points(pose: Pose2D, scan: ScanView) -> tuple[np.ndarray, np.ndarray]:
    """World (x, y) of the laser origin and of every beam end point, shape (N, 2)."""
    c, s = math.cos(pose.yaw), math.sin(pose.yaw)
    ox = pose.x + c * scan.mount[0] - s * scan.mount[1]
    oy = pose.y + s * scan.mount[0] + c * scan.mount[1]
    ranges = np.asarray(scan.ranges, dtype=float)
    angles = pose.yaw + scan.angle_min + scan.angle_increment * np.arange(ranges.size)
    ends = np.stack([ox + ranges * np.cos(angles), oy + ranges * np.sin(angles)], axis=1)
    return np.array([ox, oy]), ends


def render_world(world: World, path: str | Path | None = None, *, pose: Pose2D | None = None,
                 footprint: tuple[float, float] | None = None, scan: ScanView | None = None,
                 trajectory: Sequence[tuple[float, float]] | np.ndarray | None = None,
                 goal: tuple[float, float] | None = None,
                 start: tuple[float, float] | None = None, title: str | None = None,
                 ax: Axes | None = None, dynamic: Sequence[ObstacleState] | None = None,
                 tracks: dict[str, np.ndarray] | None = None) -> Figure:
    """Draw a world with optional robot, scan, trajectory, start and goal; save it if ``path``.

    ``dynamic``: moving obstacles now (present ones filled, velocity over 1 s as an arrow);
    ``tracks``: name -> (N, 2) positions of each moving obstacle over time (dotted lines).
    """
    if ax is None:
        fig, ax = plt.subplots(figsize=(6, 6), dpi=120)
    else:
        fig = ax.figure  # type: ignore[assignment]
    draw_world(ax, world)
    draw_dynamic(ax, dynamic or (), tracks or {})
    if trajectory is not None and len(trajectory):
        xy = np.asarray(trajectory, dtype=float)
        ax.plot(xy[:, 0], xy[:, 1], color="tab:green", linewidth=1.2, label="trajectory")
    if scan is not None and pose is not None:
        origin, ends = scan_points(pose, scan)
        hits = np.asarray(scan.ranges) < scan.range_max
        for end in ends[:: max(len(ends) // 90, 1)]:
            ax.plot([origin[0], end[0]], [origin[1], end[1]], color="tab:red", alpha=0.15,
                    linewidth=0.5)
        ax.scatter(ends[hits, 0], ends[hits, 1], s=2, color="tab:red", label="scan hits")
    if start is not None:
        ax.plot(*start, marker="o", color="tab:blue", markersize=7, label="start")
    if goal is not None:
        ax.plot(*goal, marker="*", color="gold", markeredgecolor="k", markersize=14,
                label="goal")
    if pose is not None:
        ax.add_patch(Polygon(_robot_corners(pose, footprint), closed=True,
                             facecolor="tab:orange", edgecolor="k", linewidth=0.8))
        ax.arrow(pose.x, pose.y, 0.5 * math.cos(pose.yaw), 0.5 * math.sin(pose.yaw),
                 width=0.03, color="k", length_includes_head=True)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(title if title is not None else world.name)
    if path is not None:
        atomic_savefig(fig, path, bbox_inches="tight")
    return fig


DYNAMIC_RGB = (150, 60, 200)
"""Fill of a moving obstacle in frames and figures."""


def obstacle_outline(ob: ObstacleState, points: int = 24) -> np.ndarray:
    """The cross-section of a dynamic obstacle as a polygon (points, 2)."""
    if ob.shape == "box":
        c, s = math.cos(ob.yaw), math.sin(ob.yaw)
        hx, hy = 0.5 * ob.size_x, 0.5 * ob.size_y
        return np.array([(ob.x + c * px - s * py, ob.y + s * px + c * py)
                         for px, py in ((-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy))])
    a = np.linspace(0.0, 2.0 * math.pi, points, endpoint=False)
    return np.stack([ob.x + ob.radius * np.cos(a), ob.y + ob.radius * np.sin(a)], axis=1)


def draw_dynamic(ax: Axes, dynamic: Sequence[ObstacleState],
                 tracks: dict[str, np.ndarray]) -> None:
    """Moving obstacles on matplotlib axes: tracks dotted, present ones with velocity arrows."""
    color = tuple(v / 255 for v in DYNAMIC_RGB)
    for k, xy in enumerate(tracks.values()):
        xy = np.asarray(xy, dtype=float)
        if len(xy):
            ax.plot(xy[:, 0], xy[:, 1], linestyle=":", linewidth=1.0, color=color,
                    label="obstacle tracks" if k == 0 else None)
            ax.plot(*xy[0], marker=".", color=color, markersize=4)
    for ob in dynamic:
        ax.add_patch(Polygon(obstacle_outline(ob), closed=True, facecolor=color,
                             alpha=1.0 if ob.present else 0.25, edgecolor="k", linewidth=0.5))
        if ob.present and math.hypot(ob.vx, ob.vy) > 1e-6:
            ax.arrow(ob.x, ob.y, ob.vx, ob.vy, width=0.03, color="indigo",
                     length_includes_head=True)


class FrameRenderer:
    """Fast RGB frames of one world: a cached background plus stamped robot, scan and goal."""

    def __init__(self, world: World, size: tuple[int, int] = (480, 480), margin: float = 0.5):
        self.world = world
        self.height, self.width = size
        view = _margin_bounds(world, margin)
        self._scale = min(self.width / view.width, self.height / view.height)  # px per metre
        # centre the world in the frame when its aspect ratio differs from the frame's
        self._origin = (view.x_min - (self.width / self._scale - view.width) / 2,
                        view.y_min - (self.height / self._scale - view.height) / 2)
        self.background = self._draw_background()

    def _draw_background(self) -> np.ndarray:
        dpi = 100
        fig = Figure(figsize=(self.width / dpi, self.height / dpi), dpi=dpi)
        FigureCanvasAgg(fig)  # a bare Figure has no pixel buffer until a canvas is attached
        ax = fig.add_axes((0, 0, 1, 1))
        ax.set_axis_off()
        draw_world(ax, self.world)
        # match draw_world's view to the pixel mapping used by to_pixels
        ax.set_xlim(self._origin[0], self._origin[0] + self.width / self._scale)
        ax.set_ylim(self._origin[1], self._origin[1] + self.height / self._scale)
        ax.set_aspect("auto")
        fig.canvas.draw()
        rgba = np.asarray(fig.canvas.buffer_rgba())  # type: ignore[attr-defined]
        return np.ascontiguousarray(rgba[..., :3])

    def to_pixels(self, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """World (x, y) -> (row, col) pixel coordinates, floats."""
        xy = np.atleast_2d(xy)
        cols = (xy[:, 0] - self._origin[0]) * self._scale
        rows = self.height - (xy[:, 1] - self._origin[1]) * self._scale
        return rows, cols

    def frame(self, pose: Pose2D | None = None, *, scan: ScanView | None = None,
              goal: tuple[float, float] | None = None,
              trajectory: np.ndarray | None = None,
              footprint: tuple[float, float] | None = None,
              dynamic: Sequence[ObstacleState] | None = None) -> np.ndarray:
        """One uint8 (H, W, 3) frame."""
        img = self.background.copy()
        shape = img.shape[:2]
        for ob in dynamic or ():
            if not ob.present:
                continue
            r, c = self.to_pixels(obstacle_outline(ob))
            rr, cc = polygon(r, c, shape=shape)
            img[rr, cc] = DYNAMIC_RGB
            tip = np.array([[ob.x, ob.y], [ob.x + ob.vx, ob.y + ob.vy]])
            (r0, r1), (c0, c1) = self.to_pixels(tip)
            self._line(img, r0, c0, r1, c1, (60, 0, 90))
        if trajectory is not None and len(trajectory) > 1:
            r, c = self.to_pixels(np.asarray(trajectory, dtype=float))
            for i in range(len(r) - 1):
                self._line(img, r[i], c[i], r[i + 1], c[i + 1], (40, 160, 40))
        if scan is not None and pose is not None:
            _, ends = scan_points(pose, scan)
            r, c = self.to_pixels(ends[np.asarray(scan.ranges) < scan.range_max])
            for dr, dc in ((0, 0), (0, 1), (1, 0), (1, 1)):  # 2 x 2 px dots stay visible
                rr, cc = r.astype(int) + dr, c.astype(int) + dc
                ok = (rr >= 0) & (rr < shape[0]) & (cc >= 0) & (cc < shape[1])
                img[rr[ok], cc[ok]] = (220, 30, 30)
        if goal is not None:
            r, c = self.to_pixels(np.array(goal, dtype=float))
            rr, cc = disk((r[0], c[0]), max(3.0, 0.2 * self._scale), shape=shape)
            img[rr, cc] = (240, 190, 0)
        if pose is not None:
            r, c = self.to_pixels(_robot_corners(pose, footprint))
            rr, cc = polygon(r, c, shape=shape)
            img[rr, cc] = (240, 130, 20)
            tip = np.array([pose.x + 0.4 * math.cos(pose.yaw), pose.y + 0.4 * math.sin(pose.yaw)])
            (r0, r1), (c0, c1) = self.to_pixels(np.array([[pose.x, pose.y], tip]))
            self._line(img, r0, c0, r1, c1, (0, 0, 0))
        return img

    @staticmethod
    def _line(img: np.ndarray, r0: float, c0: float, r1: float, c1: float,
              color: tuple[int, int, int]) -> None:
        rr, cc = line(int(r0), int(c0), int(r1), int(c1))
        ok = (rr >= 0) & (rr < img.shape[0]) & (cc >= 0) & (cc < img.shape[1])
        img[rr[ok], cc[ok]] = color


@functools.lru_cache(maxsize=4)
def _renderer(world: World, size: tuple[int, int]) -> FrameRenderer:
    return FrameRenderer(world, size)


def render_rgb(world: World, pose: Pose2D | None = None, *, scan: ScanView | None = None,
               goal: tuple[float, float] | None = None, trajectory: np.ndarray | None = None,
               size: tuple[int, int] = (480, 480),
               dynamic: Sequence[ObstacleState] | None = None) -> np.ndarray:
    """A uint8 (H, W, 3) frame; the world's background is cached across calls.

    ``dynamic``: moving obstacles (present ones drawn in purple, with their velocity over 1 s as
    an arrow).
    """
    return _renderer(world, size).frame(pose, scan=scan, goal=goal, trajectory=trajectory,
                                        dynamic=dynamic)


def render_sheet(worlds: Sequence[World], path: str | Path | None = None, *, columns: int = 4,
                 titles: Sequence[str] | None = None, cell_inches: float = 3.2) -> Figure:
    """A contact sheet: one small top-down view per world, ``columns`` per row."""
    rows = math.ceil(len(worlds) / columns)
    fig, axes = plt.subplots(rows, columns, figsize=(cell_inches * columns, cell_inches * rows),
                             dpi=110, squeeze=False)
    for k, ax in enumerate(axes.ravel()):
        if k >= len(worlds):
            ax.set_axis_off()
            continue
        draw_world(ax, worlds[k], show_bounds=False)
        ax.set_title(titles[k] if titles else worlds[k].name, fontsize=9)
        ax.tick_params(labelsize=6)
    fig.tight_layout()
    if path is not None:
        atomic_savefig(fig, path)
    return fig

