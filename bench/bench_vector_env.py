"""Vector env throughput: the native vector env against SyncVectorEnv and the single env.

Robot-steps per second (one robot-step = one robot's action applied for 0.2 s, scanned and
scored) of ``gym.make_vec(..., vectorization_mode="vector_entry_point")`` at N robots, of
``SyncVectorEnv`` over N single envs and of one single env alone, in the 16 training worlds
(randomized task, seeded uniform random actions, autoresets included), static and with moving
obstacles, after every env has visited every world (each parses a world on first use). The
LiDAR share is the time of one batched scan of all N robots (``cast_many`` to the vector env's
reach, timed on its own at the robots' poses after the run) times the steps, over the run's
time.
Issue 28's goal: at N = 64 on 2 cores, >= 5x SyncVectorEnv and >= 3x the single env.

    .venv/bin/python bench/bench_vector_env.py [--sizes 1 16 64 256] [--moving 8]
        [--seconds 2.0]
"""

from __future__ import annotations

import argparse
import os
import platform
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import gymnasium as gym
import numba
import numpy as np

import ros_jackal_ext  # noqa: F401  (registers the envs)
from ros_jackal_ext.envs.vector import MotionControlContinuousLaserVector
from ros_jackal_ext.sim.lidar import cast_many

ENV_ID = "ros_jackal_ext/MotionControlContinuousLaser-v0"
WORLDS = [f"world_{i}" for i in range(16)]


def machine() -> list[str]:
    """nproc, CPU model, SIMD flags and load: the lines printed above the table."""
    info = Path("/proc/cpuinfo").read_text(encoding="utf-8") if Path("/proc/cpuinfo").exists() \
        else ""
    model = next((line.split(":", 1)[1].strip() for line in info.splitlines()
                  if line.startswith("model name")), platform.processor() or platform.machine())
    flags = next((line.split(":", 1)[1].split() for line in info.splitlines()
                  if line.startswith("flags")), [])
    simd = [f for f in ("avx2", "avx512f", "avx512bw", "avx512vl", "amx_tile") if f in flags]
    return [f"- nproc: {os.cpu_count()}",
            f"- CPU: {model}",
            f"- SIMD flags: {', '.join(simd) or 'none of avx2/avx512'}",
            f"- numba {numba.__version__}, {numba.get_num_threads()} threads",
            f"- load average before: {' '.join(f'{x:.2f}' for x in os.getloadavg())}"]


def warm(env: Any, worlds: list[str]) -> None:
    """Visit every world once, then reset with seed 0: each env parses a world on first use."""
    for world in worlds:
        env.reset(options={"world": world})
    env.reset(seed=0)


def timed(step: Callable[[], object], seconds: float, min_steps: int = 10) -> tuple[float, int]:
    """(seconds, steps) of calling ``step`` for at least ``seconds`` and ``min_steps`` calls."""
    for _ in range(3):  # warm-up: JIT, first resets, world caches
        step()
    steps, start = 0, time.perf_counter()
    while steps < min_steps or time.perf_counter() - start < seconds:
        step()
        steps += 1
    return time.perf_counter() - start, steps


def random_actions(space: Any, seed: int) -> Callable[[], np.ndarray]:
    """Seeded uniform actions over ``space`` (a Box, batched or not)."""
    rng = np.random.default_rng(seed)
    return lambda: rng.uniform(space.low, space.high).astype(np.float32)


def vector_rate(n: int, kwargs: dict[str, Any], seconds: float) -> tuple[float, float]:
    """Robot-steps/s of the native vector env at ``n`` robots, and the LiDAR's share of it."""
    env = gym.make_vec(ENV_ID, num_envs=n, vectorization_mode="vector_entry_point", **kwargs)
    warm(env, kwargs["worlds"])
    draw = random_actions(env.action_space, 1)
    elapsed, steps = timed(lambda: env.step(draw()), seconds)
    vec = env.unwrapped
    assert isinstance(vec, MotionControlContinuousLaserVector)
    lidar_seconds = _scan_seconds(vec)
    env.close()
    return n * steps / elapsed, min(1.0, lidar_seconds * steps / elapsed)


def _scan_seconds(vec: MotionControlContinuousLaserVector) -> float:
    """Mean time of one batched scan of every robot at its current pose."""
    batch = vec._batch
    lists, lidar = batch._lists, batch.lidar
    active = np.ones(vec.num_envs, dtype=np.bool_)

    def scan() -> None:
        cast_many(lists["states"], active, lidar.mount_x, lidar.mount_y, lidar.angle_min,
                  lidar.angle_increment, lidar.range_min, batch.reach, lists["seen_boxes"],
                  lists["seen_cylinders"], batch._beam_cos, batch._beam_sin, batch._ranges,
                  batch.scans)

    elapsed, steps = timed(scan, 0.5)
    return elapsed / steps


def sync_rate(n: int, kwargs: dict[str, Any], seconds: float) -> float:
    """Robot-steps/s of SyncVectorEnv over ``n`` single envs."""
    env = gym.vector.SyncVectorEnv([lambda: gym.make(ENV_ID, **kwargs) for _ in range(n)])
    warm(env, kwargs["worlds"])
    draw = random_actions(env.action_space, 1)
    elapsed, steps = timed(lambda: env.step(draw()), seconds)
    env.close()
    return n * steps / elapsed


def single_rate(kwargs: dict[str, Any], seconds: float) -> float:
    """Steps/s of one single env, resetting when an episode ends."""
    env = gym.make(ENV_ID, **kwargs)
    warm(env, kwargs["worlds"])
    draw = random_actions(env.action_space, 1)

    def step() -> None:
        _, _, terminated, truncated, _ = env.step(draw())
        if terminated or truncated:
            env.reset()

    elapsed, steps = timed(step, seconds, min_steps=200)
    env.close()
    return steps / elapsed


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[1, 16, 64, 256])
    parser.add_argument("--moving", type=int, default=8, help="moving obstacles of the "
                        "dynamic rows (0 skips them)")
    parser.add_argument("--seconds", type=float, default=2.0, help="timed seconds per cell")
    args = parser.parse_args()
    print("\n".join(machine()), flush=True)
    settings: list[tuple[str, dict[str, Any]]] = [("static", {"worlds": WORLDS})]
    if args.moving:
        settings.append((f"{args.moving} moving", {"worlds": WORLDS,
                                                   "dynamic_obstacles": args.moving}))
    rows = []
    for label, kwargs in settings:
        single = single_rate(kwargs, args.seconds)
        for n in args.sizes:
            vector, lidar = vector_rate(n, kwargs, args.seconds)
            sync = sync_rate(n, kwargs, args.seconds)
            rows.append(f"| {label} | {n} | {vector:,.0f} | {sync:,.0f} | {single:,.0f} | "
                        f"{vector / sync:.1f}x | {vector / single:.1f}x | {lidar:.0%} |")
            print(rows[-1], flush=True)
    print(f"- load average after: {' '.join(f'{x:.2f}' for x in os.getloadavg())}\n")
    print("| obstacles | N | vector env (robot-steps/s) | SyncVectorEnv (robot-steps/s) "
          "| single env (steps/s) | vector / sync | vector / single | LiDAR share |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    print("\n".join(rows))


if __name__ == "__main__":
    main()
