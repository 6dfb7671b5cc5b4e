"""CLI subcommands of the sim area: ``world {info,render,generate,list}``.

Registered from cli.py's COMMAND_MODULES. Each handler imports the module it drives inside
itself, so that ``--help`` and light commands such as ``world list`` start without loading numba,
shapely or matplotlib.
"""

from __future__ import annotations

import argparse
import json
import math
import re
from pathlib import Path
from typing import Any

from ros_jackal_ext.errors import WorldError
from ros_jackal_ext.paths import resolve_world, world_names
from ros_jackal_ext.sim.geometry import Pose2D, World

__all__ = ["add_parser"]

WORLD_DESCRIPTION = """\
``ros_jackal_ext world {info,render,generate,list}``: inspect, draw and regenerate worlds.

WORLD is a name from worlds/ (``world_3``, ``barn/world_7``, ``race``) or a path to a .world file.
``--plugins DIR`` reads the model plugins a world names (DynaBARN's ``easylibobs_<k>.so``, whose
models move); ``--time T`` shows the moving obstacles where the simulator has them T seconds
after the start.
"""
"""``world --help``'s description."""


def add_parser(subparsers: Any) -> None:
    """Register ``world`` and its sub-subcommands on the top-level CLI."""
    parser = subparsers.add_parser("world", help="inspect, draw and regenerate worlds",
                                   description=WORLD_DESCRIPTION.replace("``", "'"))
    sub = parser.add_subparsers(dest="world_command", required=True, metavar="ACTION")
    info = sub.add_parser("info", help="print obstacle counts, bounds, free area and the moving "
                                       "obstacles' positions as JSON")
    info.add_argument("world", metavar="WORLD")
    _moving_options(info)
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
    _moving_options(render)
    render.set_defaults(func=_render)
    generate = sub.add_parser("generate", help="regenerate worlds/ from the seeded generators")
    generate.add_argument("--out", type=Path, default=None, metavar="DIR")
    generate.add_argument("--seed", type=int, default=0)
    generate.set_defaults(func=_generate)
    listing = sub.add_parser("list", help="the worlds in worlds/, one line per folder")
    listing.add_argument("--names", action="store_true",
                         help="every name on its own line, for scripts")
    listing.set_defaults(func=_list)


def _moving_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--plugins", type=Path, metavar="DIR",
                        help="folder of the model plugins the world names (DynaBARN)")
    parser.add_argument("--time", type=float, default=0.0, metavar="T",
                        help="sim time (s) at which to show the moving obstacles (default 0)")


def _load(world: str, plugins: Path | None = None) -> World:
    """A world by name or path, with the plugins that move its models."""
    from ros_jackal_ext.sim.sdf import load_world

    return load_world(resolve_world(world), plugins=plugins)


def _info(args: argparse.Namespace) -> int:
    from ros_jackal_ext.sim.world_info import world_info

    print(json.dumps(world_info(_load(args.world, args.plugins), args.time), indent=2))
    return 0


def _render(args: argparse.Namespace) -> int:
    import numpy as np

    from ros_jackal_ext.sim.dynamic import keyframe_position
    from ros_jackal_ext.sim.render import ScanView, render_sheet, render_world
    from ros_jackal_ext.sim.simulator import Simulator
    from ros_jackal_ext.sim.world_info import moving_at

    if len(args.world) > 1:
        if args.pose or args.scan:
            msg = f"expected one WORLD with --pose/--scan, got {len(args.world)}"
            raise WorldError(msg, where="world render", field="WORLD")
        render_sheet([_load(name, args.plugins) for name in args.world], args.output,
                     columns=args.columns)
        print(args.output)
        return 0
    world = _load(args.world[0], args.plugins)
    pose = Pose2D(*args.pose) if args.pose else None
    scan = None
    if args.scan:
        if pose is None:
            msg = "expected --pose X Y YAW with --scan, got no pose"
            raise WorldError(msg, where="world render", field="--scan")
        sim = Simulator(world, seed=args.seed)
        sim.set_pose(pose)
        scan = ScanView.from_lidar(sim.scan(), sim.lidar)
    title = world.name if pose is None else (
        f"{world.name}  pose ({pose.x:.2f}, {pose.y:.2f}, {math.degrees(pose.yaw):.0f} deg)")
    if world.actors:
        title += f"  t = {args.time:g} s"
    # The world's moving obstacles at --time with their velocity, their trajectories dotted
    # (a waypoint tour's points; a keyframe animation sampled over one length, sim/dynamic.py).
    actors = moving_at(world, args.time)
    tracks = {a.name: np.array([keyframe_position(a, t) for t in
                                np.linspace(0.0, a.length, 400, endpoint=False)])
              if a.motion == "keyframes" else np.array([w[1:3] for w in a.waypoints])
              for a in world.actors}
    render_world(world, args.output, pose=pose, scan=scan, title=title, dynamic=actors,
                 tracks=tracks)
    print(args.output)
    return 0


def _generate(args: argparse.Namespace) -> int:
    from ros_jackal_ext.sim.worldgen.generate import generate_all, print_reports

    print_reports(generate_all(args.out, args.seed))
    return 0


def _list(args: argparse.Namespace) -> int:
    names = world_names()
    if args.names:
        for name in names:
            print(name)
        return 0
    groups: dict[str, list[str]] = {}
    for name in names:
        folder, _, stem = name.rpartition("/")
        groups.setdefault(folder, []).append(stem)
    for folder, stems in groups.items():
        print(f"{folder + '/' if folder else 'worlds/'} ({len(stems)}): {_ranges(stems)}")
    return 0


def _ranges(stems: list[str]) -> str:
    """``world_0 world_1 world_2 race`` -> ``world_0-2, race``: runs of numbered names folded."""
    parts: list[str] = []
    run: list[tuple[str, int]] = []

    def close() -> None:
        if run:
            prefix, first, last = run[0][0], run[0][1], run[-1][1]
            parts.append(f"{prefix}{first}" if first == last else f"{prefix}{first}-{last}")
            run.clear()

    for stem in stems:
        match = re.fullmatch(r"(.*?_)(\d+)", stem)
        if match and run and match.group(1) == run[-1][0] and int(match.group(2)) == run[-1][1] + 1:
            run.append((match.group(1), int(match.group(2))))
            continue
        close()
        if match:
            run.append((match.group(1), int(match.group(2))))
        else:
            parts.append(stem)
    close()
    return ", ".join(parts)
