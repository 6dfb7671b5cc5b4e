"""Simulator throughput: our numba core vs IR-SIM, on the project's 16 worlds.

One step = kinematics sub-steps + exact collision handling + one 720-beam, 270 deg, 30 m scan,
single process, after the JIT warm-up. Commands are a seeded random walk over the env's action
box (v in [-1, 2] m/s, w in [-3.14, 3.14] rad/s, 0.2 s control step); a step that touches an
obstacle teleports the robot to the next of a seeded list of free start poses, as an episode
reset would. IR-SIM drives the same world (boxes -> polygons, cylinders -> circles), footprint,
LiDAR, commands and starts through its own YAML world; as a cross-check, the table also gives the
largest difference between its scan and ours at the first start pose (IR-SIM draws circles as
polygons, so a few mm is expected there; boxes agree to float32 rounding).

    .venv/bin/python bench/bench_sim.py [--steps N] [--irsim-steps M] [--dynamic K]
        [--worlds W ...] [--plugins DIR] [--json out.json]

The dynamic figure (issue 15) runs the same commands and starts with K moving obstacles
(default 20) drawn as the env draws them (``envs.dynamic_obstacles``: cylinders of radius
0.2-0.4 m at 0.2-1.0 m/s, ``bounce``, seeded per world) beside the world's static ones; the
goal is >= 20,000 steps/s in the 16 x 16 m worlds. ``--dynamic 0`` skips it.

``--plugins DIR`` loads worlds whose models a plugin moves (DynaBARN: ``--worlds
DYNABARN/world_0.world --plugins DYNABARN/plugins --irsim-steps 0 --dynamic 0``); their moving
cylinders are then in the "ours" figure, which is the goal's (>= 20,000 steps/s) there too.
"""

from __future__ import annotations

import argparse
import json
import logging
import math
import platform
import tempfile
import time
import warnings
from pathlib import Path

import numpy as np
import yaml

from ros_jackal_ext.atomic import atomic_write_text
from ros_jackal_ext.paths import resolve_world
from ros_jackal_ext.sim.geometry import Pose2D, World
from ros_jackal_ext.sim.kinematics import JackalConfig
from ros_jackal_ext.sim.lidar import LidarConfig
from ros_jackal_ext.sim.sdf import load_world
from ros_jackal_ext.sim.simulator import Simulator

DT = 0.2  # s, the env's control step
N_STARTS = 64


def commands(rng: np.random.Generator, n: int) -> np.ndarray:
    """A random walk over the action box, (n, 2): v m/s, w rad/s."""
    steps = rng.normal(0.0, [0.3, 0.8], (n, 2))
    cmd = np.empty((n, 2))
    v, w = 0.5, 0.0
    for i in range(n):
        v = float(np.clip(v + steps[i, 0], -1.0, 2.0))
        w = float(np.clip(w + steps[i, 1], -3.14, 3.14))
        cmd[i] = v, w
    return cmd


def free_starts(sim: Simulator, rng: np.random.Generator, n: int) -> list[Pose2D]:
    """Poses at least 0.3 m from every obstacle, inside the world's bounds."""
    b = sim.world.bounds
    starts: list[Pose2D] = []
    while len(starts) < n:
        sim.set_pose(Pose2D(rng.uniform(b.x_min, b.x_max), rng.uniform(b.y_min, b.y_max),
                            rng.uniform(-math.pi, math.pi)))
        if sim.separation() > 0.3:
            starts.append(sim.pose)
    return starts


def run_ours(sim: Simulator, cmds: np.ndarray, starts: list[Pose2D]) -> tuple[float, int]:
    """Steps per second and number of resets."""
    sim.set_pose(starts[0])
    resets = 0
    t0 = time.perf_counter()
    for v, w in cmds:
        if sim.step(v, w, DT).collided:
            resets += 1
            sim.set_pose(starts[resets % len(starts)])
        sim.scan()
    return len(cmds) / (time.perf_counter() - t0), resets


def run_dynamic(sim: Simulator, cmds: np.ndarray, starts: list[Pose2D], count: int,
                seed: int) -> float:
    """Steps per second of ``run_ours`` with ``count`` moving obstacles (NaN when 0).

    The obstacles keep 1 m from the first start (as the env keeps them out of the start's
    clearance); later starts may meet them, which the resets handle like static contacts.
    """
    if count <= 0:
        return math.nan
    from ros_jackal_ext.envs.dynamic_obstacles import draw_obstacles, parse_dynamic_obstacles

    spec = parse_dynamic_obstacles({"count": count, "radius": [0.2, 0.4], "speed": [0.2, 1.0],
                                    "motion": "bounce"})
    assert spec is not None
    obstacles = draw_obstacles(spec, sim.world, starts[0], starts[0],
                               np.random.default_rng([seed, 15]), keep_out=1.0,
                               horizon=len(cmds) * DT)
    sim.set_dynamic_obstacles(obstacles)
    try:
        run_ours(sim, cmds[:50], starts)  # JIT warm-up of the dynamic kernels
        rate, _ = run_ours(sim, cmds, starts)
    finally:
        sim.set_dynamic_obstacles(())
    return rate


def irsim_yaml(world: World, robot: JackalConfig, lidar: LidarConfig, start: Pose2D) -> dict:
    b = world.bounds
    obstacles = [{"shape": {"name": "polygon", "vertices": [list(p) for p in box.corners()]},
                  "state": [0.0, 0.0, 0.0]} for box in world.boxes]
    obstacles += [{"shape": {"name": "circle", "radius": c.radius}, "state": [c.x, c.y, 0.0]}
                  for c in world.cylinders]
    return {
        "world": {"height": b.height + 2, "width": b.width + 2, "step_time": DT,
                  "sample_time": DT, "offset": [b.x_min - 1, b.y_min - 1],
                  "collision_mode": "stop", "control_mode": "auto"},
        "robot": [{
            "kinematics": {"name": "diff"},
            "shape": {"name": "rectangle", "length": robot.length, "width": robot.width},
            "state": list(start), "goal": [start.x, start.y, 0.0],
            "vel_min": [-robot.max_v, -robot.max_w], "vel_max": [robot.max_v, robot.max_w],
            "sensors": [{"name": "lidar2d", "range_min": lidar.range_min,
                         "range_max": lidar.range_max,
                         "angle_range": lidar.angle_max - lidar.angle_min,
                         "number": lidar.num_beams, "noise": False,
                         "offset": [lidar.mount_x, lidar.mount_y, 0.0]}],
        }],
        "obstacle": obstacles,
    }


def run_irsim(sim: Simulator, cmds: np.ndarray, starts: list[Pose2D], tmp: Path
              ) -> tuple[float, float]:
    """IR-SIM steps per second, and the largest scan difference from ours at the first start."""
    import irsim

    path = tmp / f"{sim.world.name}.yaml"
    path.write_text(yaml.safe_dump(irsim_yaml(sim.world, sim.robot, sim.lidar, starts[0])))
    env = irsim.make(str(path), display=False, headless=True, log_level="ERROR")
    resets = 0
    env.robot.set_state(np.array([[starts[0].x], [starts[0].y], [starts[0].yaw]]))
    env.step(np.array([[0.0], [0.0]]))  # warm-up; the robot stays put
    sim.set_pose(Pose2D(*(float(v) for v in env.robot.state.ravel()[:3])))
    scan_diff = float(np.max(np.abs(np.asarray(env.get_lidar_scan()["ranges"]) - sim.scan())))
    t0 = time.perf_counter()
    for v, w in cmds:
        env.step(np.array([[v], [w]]))
        if env.robot.collision:
            resets += 1
            s = starts[resets % len(starts)]
            env.robot.set_state(np.array([[s.x], [s.y], [s.yaw]]))
        env.get_lidar_scan()
    rate = len(cmds) / (time.perf_counter() - t0)
    env.end(0)
    return rate, scan_diff


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=5000, help="timed steps per world (ours)")
    parser.add_argument("--irsim-steps", type=int, default=40, help="timed steps per world "
                        "(IR-SIM, 0 to skip)")
    parser.add_argument("--worlds", nargs="*", default=[f"world_{i}" for i in range(16)],
                        help="world names in worlds/ or .world paths")
    parser.add_argument("--dynamic", type=int, default=20, help="moving obstacles of the "
                        "dynamic figure (0 to skip)")
    parser.add_argument("--plugins", type=Path, metavar="DIR",
                        help="folder of the model plugins the worlds name (DynaBARN)")
    parser.add_argument("--json", type=Path, help="also write the figures here")
    args = parser.parse_args()
    logging.disable(logging.WARNING)
    warnings.filterwarnings("ignore")

    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for index, name in enumerate(args.worlds):
            world = load_world(resolve_world(name), plugins=args.plugins)
            rng = np.random.default_rng(index)
            sim = Simulator(world, seed=index)
            starts = free_starts(sim, rng, N_STARTS)
            cmds = commands(rng, args.steps)
            run_ours(sim, cmds[:50], starts)  # JIT warm-up (cached after the first world)
            ours, resets = run_ours(sim, cmds, starts)
            peer, scan_diff = (run_irsim(sim, cmds[:args.irsim_steps], starts, Path(tmp))
                               if args.irsim_steps else (math.nan, math.nan))
            dynamic = run_dynamic(sim, cmds, starts, args.dynamic, index)
            rows.append({"world": name, "boxes": len(world.boxes),
                         "cylinders": len(world.cylinders), "ours_steps_per_s": ours,
                         "resets": resets, "irsim_steps_per_s": peer, "ratio": ours / peer,
                         "max_scan_difference_m": scan_diff,
                         "dynamic_obstacles": args.dynamic,
                         "ours_dynamic_steps_per_s": dynamic})
            print(f"{name}: {ours:,.0f} steps/s, IR-SIM {peer:,.1f} steps/s, "
                  f"{args.dynamic} moving obstacles {dynamic:,.0f} steps/s", flush=True)

    print(f"\nSimulator steps/s ({platform.processor() or platform.machine()}, 1 process, "
          f"{args.steps} steps/world, IR-SIM {args.irsim_steps} steps/world)\n")
    print("| world | boxes | cylinders | ours (steps/s) | IR-SIM (steps/s) | ratio "
          f"| max scan diff (m) | ours, {args.dynamic} moving (steps/s) |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    for r in rows:
        print(f"| {r['world']} | {r['boxes']} | {r['cylinders']} | {r['ours_steps_per_s']:,.0f} "
              f"| {r['irsim_steps_per_s']:,.1f} | {r['ratio']:,.0f}x "
              f"| {r['max_scan_difference_m']:.2g} | {r['ours_dynamic_steps_per_s']:,.0f} |")
    ours_mean = float(np.mean([r["ours_steps_per_s"] for r in rows]))
    peer_mean = float(np.mean([r["irsim_steps_per_s"] for r in rows]))
    dyn_mean = float(np.mean([r["ours_dynamic_steps_per_s"] for r in rows]))
    print(f"| **mean** | | | **{ours_mean:,.0f}** | **{peer_mean:,.1f}** | "
          f"**{ours_mean / peer_mean:,.0f}x** | | **{dyn_mean:,.0f}** |")
    if args.json:
        atomic_write_text(args.json, json.dumps({"dt": DT, "steps": args.steps,
                                                 "irsim_steps": args.irsim_steps,
                                                 "worlds": rows}, indent=2))


if __name__ == "__main__":
    main()
