"""``ros_jackal_ext world {info,render,generate,list}``: inspect, draw and regenerate worlds.

WORLD is a name from worlds/ (``world_3``, ``barn/world_7``, ``race``) or a path to a .world file.
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path
from typing import Any

from ros_jackal_ext.errors import WorldError

__all__ = ["add_parser", "world_info"]


def add_parser(subparsers: Any) -> None:
    """Register ``world`` and its sub-subcommands on the top-level CLI."""
    parser = subparsers.add_parser("world", help="inspect, draw and regenerate worlds",
                                   description=__doc__)
    sub = parser.add_subparsers(dest="world_command", required=True, metavar="ACTION")
    info = sub.add_parser("info", help="print obstacle counts, bounds and free area as JSON")
    info.add_argument("world", metavar="WORLD")
    info.set_defaults(func=_info)
    render = sub.add_parser("render", help="draw a world (optionally robot and scan) to a PNG; "
                                           "several worlds make a contact sheet")
    render.add_argument("world", metavar="WORLD", nargs="+")
    render.add_argument("-o", "--output", type=Path, required=True, metavar="FILE.png")
    render.add_argument("--pose", type=float, nargs=3, metavar=("X", "Y", "YAW"),
                        help="robot pose (m, m, rad)")
    render.add_argument("--scan", action="store_true",
                        help="draw the simulated LiDAR scan at --pose")
    render.add_argument("--seed", type=int, default=0, help="simulator seed (LiDAR noise)")
    render.add_argument("--columns", type=int, default=4, help="contact sheet columns")
    render.set_defaults(func=_render)
    generate = sub.add_parser("generate", help="regenerate worlds/ from the seeded generators")
    generate.add_argument("--out", type=Path, default=None, metavar="DIR")
    generate.add_argument("--seed", type=int, default=0)
    generate.set_defaults(func=_generate)
    listing = sub.add_parser("list", help="list the world names in worlds/")
    listing.set_defaults(func=_list)


def _load(world: str) -> Any:
    from ros_jackal_ext.paths import resolve_world
    from ros_jackal_ext.sim.sdf import load_world

    return load_world(resolve_world(world))


def world_info(world: Any) -> dict[str, Any]:
    """Counts by type and static flag, bounds, and the free area (shapely union).

    Circles become 1024-gons, so the area is exact up to a relative 1e-5 per cylinder.
    """
    from shapely.geometry import Point, Polygon, box
    from shapely.ops import unary_union

    b = world.bounds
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
    }


def _info(args: argparse.Namespace) -> int:
    print(json.dumps(world_info(_load(args.world)), indent=2))
    return 0


def _render(args: argparse.Namespace) -> int:
    from ros_jackal_ext.sim.geometry import Pose2D
    from ros_jackal_ext.sim.render import ScanView, render_sheet, render_world

    if len(args.world) > 1:
        if args.pose or args.scan:
            msg = f"expected one WORLD with --pose/--scan, got {len(args.world)}"
            raise WorldError(msg, where="world render", field="WORLD")
        render_sheet([_load(name) for name in args.world], args.output, columns=args.columns)
        print(args.output)
        return 0
    world = _load(args.world[0])
    pose = Pose2D(*args.pose) if args.pose else None
    scan = None
    if args.scan:
        if pose is None:
            msg = "expected --pose X Y YAW with --scan, got no pose"
            raise WorldError(msg, where="world render", field="--scan")
        from ros_jackal_ext.sim.simulator import Simulator

        sim = Simulator(world, seed=args.seed)
        sim.set_pose(pose)
        scan = ScanView.from_lidar(sim.scan(), sim.lidar)
    title = world.name if pose is None else (
        f"{world.name}  pose ({pose.x:.2f}, {pose.y:.2f}, {math.degrees(pose.yaw):.0f} deg)")
    # The world's <actor>s at their first waypoint, their trajectories dotted (sim/dynamic.py).
    import numpy as np

    from ros_jackal_ext.sim.dynamic import ObstacleState

    starts = [(a, a.start_pose()) for a in world.actors]
    actors = [ObstacleState(a.name, p.x, p.y, p.yaw, 0.0, 0.0, True, a.shape, a.radius,
                            a.size_x, a.size_y) for a, p in starts]
    tracks = {a.name: np.array([w[1:3] for w in a.waypoints]) for a in world.actors}
    render_world(world, args.output, pose=pose, scan=scan, title=title, dynamic=actors,
                 tracks=tracks)
    print(args.output)
    return 0


def _generate(args: argparse.Namespace) -> int:
    from ros_jackal_ext.sim.worldgen.generate import generate_all, print_reports

    print_reports(generate_all(args.out, args.seed))
    return 0


def _list(args: argparse.Namespace) -> int:
    from ros_jackal_ext.paths import world_names

    for name in world_names():
        print(name)
    return 0
