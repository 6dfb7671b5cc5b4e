"""What ``world info`` prints: a world's counts, bounds and free area, and its moving obstacles.

:func:`moving_at` places the moving obstacles (``World.actors``) where the simulator has them
some seconds after the start; ``world render`` draws them there too.
"""

from __future__ import annotations

import math
from typing import Any

from shapely.geometry import Point, Polygon, box
from shapely.ops import unary_union

from ros_jackal_ext.errors import WorldError
from ros_jackal_ext.sim.geometry import ObstacleState, Pose2D, World
from ros_jackal_ext.sim.simulator import Simulator

__all__ = ["moving_at", "world_info"]


def moving_at(world: World, time: float) -> list[ObstacleState]:
    """The world's moving obstacles (``ObstacleState``) ``time`` seconds after the start.

    The simulator itself moves them there (one step of ``time`` with the robot parked far
    outside the world, so no obstacle is held back by the spawn rule).

    Raises:
        WorldError: a negative or non-finite time.
    """
    if not (math.isfinite(time) and time >= 0.0):
        msg = f"expected a finite time >= 0 s, got {time!r}"
        raise WorldError(msg, where="world", field="--time")
    if not world.actors:
        return []
    sim = Simulator(world)
    b = world.bounds or world.obstacle_bounds()  # never None after __post_init__
    sim.set_pose(Pose2D(b.x_max + 1000.0, b.y_max + 1000.0, 0.0))
    if time > 0.0:
        sim.step(0.0, 0.0, time)
    return sim.dynamic_states()


def world_info(world: World, time: float = 0.0) -> dict[str, Any]:
    """Counts, bounds, free area, and the moving obstacles' positions at sim time ``time``.

    Counts are by type and static flag; the free area is a shapely union; the moving obstacles
    are ``World.actors``, placed by :func:`moving_at`. Circles become 1024-gons, so the area
    is exact up to a relative 1e-5 per cylinder.
    """
    b = world.bounds or world.obstacle_bounds()  # never None after __post_init__
    shapes = [Polygon(s.corners()) for s in world.boxes]
    shapes += [Point(c.x, c.y).buffer(c.radius, quad_segs=256) for c in world.cylinders
               if c.radius > 0]
    region = box(b.x_min, b.y_min, b.x_max, b.y_max)
    free = region.difference(unary_union(shapes)).area if shapes else region.area
    every = world.shapes
    return {
        "name": world.name,
        "obstacles": world.num_obstacles,
        "counts": {
            "box": len(world.boxes),
            "cylinder": len(world.cylinders),
            "static": sum(1 for s in every if s.static),
            "dynamic": sum(1 for s in every if not s.static),
        },
        "bounds": {"x_min": b.x_min, "y_min": b.y_min, "x_max": b.x_max, "y_max": b.y_max},
        "free_area": free,
        "source": str(world.source) if world.source is not None else None,
        "time": time,
        "moving": [{"name": s.name, "shape": s.shape, "radius": s.radius, "x": s.x, "y": s.y,
                    "present": s.present} for s in moving_at(world, time)],
    }
