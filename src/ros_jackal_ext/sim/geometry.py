"""World geometry value types: planar poses, boxes, cylinders and the world that holds them.

Units and frames follow REP 103: metres, radians, x forward, y left, yaw counter-clockwise about z,
all in the world (Gazebo ``world`` / ROS ``odom``) frame. Obstacles are extruded 2-D shapes: the
LiDAR plane and the Jackal footprint only ever see their cross-section, but the height and the
z of the centre are kept so that an SDF export reproduces the Gazebo model.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, NamedTuple

if TYPE_CHECKING:  # dynamic.py imports this module; the field only needs the type
    from ros_jackal_ext.sim.dynamic import DynamicObstacle

__all__ = ["Bounds", "Box", "Cylinder", "Pose2D", "Shape", "World", "wrap_angle"]


def wrap_angle(angle: float) -> float:
    """Wrap an angle to [-pi, pi)."""
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


class Pose2D(NamedTuple):
    """A planar pose: position in metres, yaw in radians (REP 103)."""

    x: float
    y: float
    yaw: float = 0.0


@dataclass(frozen=True)
class Box:
    """A box obstacle: centre (x, y, z), yaw about z, full edge lengths."""

    model: str
    """Gazebo model name (several shapes may share one model)."""
    x: float
    y: float
    yaw: float
    size_x: float
    size_y: float
    size_z: float = 1.0
    z: float = 0.5
    """Height of the box centre above the ground plane."""
    static: bool = True
    name: str = ""
    """Link/collision name inside the model, ``link::collision``."""

    @property
    def radius(self) -> float:
        """Radius of the bounding circle of the cross-section (broad-phase culling)."""
        return 0.5 * math.hypot(self.size_x, self.size_y)

    def corners(self) -> list[tuple[float, float]]:
        """The four cross-section corners, counter-clockwise."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        hx, hy = 0.5 * self.size_x, 0.5 * self.size_y
        return [(self.x + c * px - s * py, self.y + s * px + c * py)
                for px, py in ((-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy))]


@dataclass(frozen=True)
class Cylinder:
    """A vertical cylinder obstacle: centre (x, y, z), radius and length (height)."""

    model: str
    x: float
    y: float
    radius: float
    length: float = 1.0
    z: float = 0.5
    static: bool = True
    name: str = ""


Shape = Box | Cylinder


@dataclass(frozen=True)
class Bounds:
    """Axis-aligned rectangle in metres (x_min, y_min) - (x_max, y_max)."""

    x_min: float
    y_min: float
    x_max: float
    y_max: float

    @property
    def width(self) -> float:
        """Extent along x (m)."""
        return self.x_max - self.x_min

    @property
    def height(self) -> float:
        """Extent along y (m)."""
        return self.y_max - self.y_min

    def contains(self, x: float, y: float) -> bool:
        """Whether (x, y) lies inside or on the edge."""
        return self.x_min <= x <= self.x_max and self.y_min <= y <= self.y_max


@dataclass(frozen=True)
class World:
    """A static world: its obstacles, bounds, and where it came from.

    ``bounds`` is the region the simulator and renderer care about: by default the bounding box of
    all obstacles. Worlds whose obstacles do not enclose the robot (BARN-style fields) still have
    bounds; nothing stops the robot from leaving them, as in Gazebo.
    """

    name: str
    boxes: tuple[Box, ...] = ()
    cylinders: tuple[Cylinder, ...] = ()
    bounds: Bounds | None = None
    source: Path | None = field(default=None, compare=False)
    actors: tuple[DynamicObstacle, ...] = ()
    """Moving obstacles of the file (SDF ``<actor>``, sim/dynamic.py); not in the bounds."""

    def __post_init__(self) -> None:
        if self.bounds is None:
            object.__setattr__(self, "bounds", self.obstacle_bounds())

    @property
    def shapes(self) -> tuple[Shape, ...]:
        """Every obstacle, boxes first."""
        return (*self.boxes, *self.cylinders)

    @property
    def num_obstacles(self) -> int:
        """Total number of collision shapes."""
        return len(self.boxes) + len(self.cylinders)

    def obstacle_bounds(self) -> Bounds:
        """Bounding box of every obstacle's cross-section (a 1x1 m box at the origin if empty)."""
        xs: list[float] = []
        ys: list[float] = []
        for box in self.boxes:
            for cx, cy in box.corners():
                xs.append(cx)
                ys.append(cy)
        for cyl in self.cylinders:
            xs += [cyl.x - cyl.radius, cyl.x + cyl.radius]
            ys += [cyl.y - cyl.radius, cyl.y + cyl.radius]
        if not xs:
            return Bounds(-0.5, -0.5, 0.5, 0.5)
        return Bounds(min(xs), min(ys), max(xs), max(ys))
