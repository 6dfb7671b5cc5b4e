"""Learner updates/s: ros_jackal_ext TD3 vs Stable-Baselines3 TD3, same sizes, same machine.

Both sides run the thesis network (actor 724 -> 512x4 -> 2, twin critics of 4x512 hidden layers),
batch 128, actor update every 2nd step, and sample from a pre-filled replay buffer inside the
timed loop (SB3's ``model.train(gradient_steps=N, batch_size=128)`` does). A last row runs the
network and batch of configs/td3_extended_fast.yaml, as ``td3.bf16: auto`` resolves it, and an
``auto`` row shows what the default picks for the thesis network on this machine (its start-up
measurement is not timed). Every table names the CPU and whether it has native bf16: emulated
bf16 ran the thesis update 24x slower than fp32 (issue 25). Rounds are interleaved so load from
other processes hits every variant alike; the table reports the median round. Usage::

    .venv/bin/python bench/bench_learner.py [--updates 300] [--rounds 3] [--threads 2]
    .venv/bin/python bench/bench_learner.py --device cuda --batch 128 1024   # on a GPU
"""

from __future__ import annotations

import argparse
import dataclasses
import statistics
import time
from collections.abc import Callable
from pathlib import Path

import gymnasium as gym
import numpy as np
import torch
from stable_baselines3 import TD3 as SB3TD3
from stable_baselines3.common.logger import Logger

from ros_jackal_ext.rl_algos import TD3, ReplayBuffer, TD3Config
from ros_jackal_ext.rl_algos.precision import device_name, native_bf16
from ros_jackal_ext.training.config import load_run_config

OBS_DIM, ACTION_DIM, BATCH, ROWS = 724, 2, 128, 20_000
FAST_CONFIG = Path(__file__).resolve().parents[1] / "configs" / "td3_extended_fast.yaml"


def fill_ours(rng: np.random.Generator) -> ReplayBuffer:
    buf = ReplayBuffer(ROWS, (1, OBS_DIM), ACTION_DIM, gamma=0.99, n_step=4)
    while buf.size < ROWS - 100:
        steps = int(rng.integers(10, 60))
        buf.add_episode(rng.random((steps + 1, 1, OBS_DIM), dtype=np.float32),
                        rng.uniform(-1, 1, (steps, ACTION_DIM)), rng.normal(size=steps),
                        terminated=bool(rng.integers(2)), truncated=True)
    return buf


def sb3_model(rng: np.random.Generator, batch: int, device: str) -> SB3TD3:
    space = gym.spaces.Box(0.0, 1.0, (OBS_DIM,), np.float32)
    action_space = gym.spaces.Box(-1.0, 1.0, (ACTION_DIM,), np.float32)

    class Dummy(gym.Env):  # only its spaces are used; train() never steps it
        def __init__(self) -> None:
            self.observation_space, self.action_space = space, action_space

    model = SB3TD3("MlpPolicy", Dummy(), buffer_size=ROWS, batch_size=batch, learning_starts=0,
                   learning_rate=2e-5, tau=0.005, gamma=0.99, policy_delay=2,
                   target_policy_noise=0.2, target_noise_clip=0.5, device=device, seed=0,
                   policy_kwargs={"net_arch": [512] * 4})
    model.set_logger(Logger(folder=None, output_formats=[]))
    rb = model.replay_buffer
    rb.observations[:] = rng.random(rb.observations.shape, dtype=np.float32)
    rb.next_observations[:] = rng.random(rb.next_observations.shape, dtype=np.float32)
    rb.actions[:] = rng.uniform(-1, 1, rb.actions.shape)
    rb.rewards[:] = rng.normal(size=rb.rewards.shape)
    rb.dones[:] = rng.random(rb.dones.shape) < 0.03
    rb.full = True
    return model


def variants(rng: np.random.Generator, batch: int, device: str
             ) -> dict[str, tuple[Callable[[int], None], int]]:
    """name -> (run n updates, samples per update)."""
    buf = fill_ours(rng)
    ours = {bf16: TD3(TD3Config(bf16=bf16, batch_size=batch, device=device))
            for bf16 in (False, True, "auto")}
    fast_cfg = load_run_config(FAST_CONFIG).td3
    fast = TD3(dataclasses.replace(fast_cfg, device=device))

    def run_ours(td3: TD3) -> Callable[[int], None]:
        size = td3.config.batch_size

        def run(n: int) -> None:
            for i in range(n):
                td3.update(buf.sample(size, rng), log=i % 100 == 0)
        return run

    model = sb3_model(rng, batch, device)
    fast_name = (f"ours, td3_extended_fast.yaml network (hidden {fast_cfg.hidden}, "
                 f"laser_pool {fast_cfg.laser_pool}, batch {fast_cfg.batch_size})")
    return {"SB3 TD3 (fp32)": (lambda n: model.train(gradient_steps=n, batch_size=batch), batch),
            "ours, fp32": (run_ours(ours[False]), batch),
            "ours, bf16 autocast": (run_ours(ours[True]), batch),
            f"ours, auto (the default: picked {ours['auto'].precision.name})":
                (run_ours(ours["auto"]), batch),
            f"{fast_name}, auto: {fast.precision.name}": (run_ours(fast), fast_cfg.batch_size)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--updates", type=int, default=300, help="updates per variant per round")
    parser.add_argument("--rounds", type=int, default=3, help="interleaved rounds")
    parser.add_argument("--threads", type=int, default=2, help="torch.set_num_threads")
    parser.add_argument("--device", choices=("cpu", "cuda"), default="cpu",
                        help="where every learner runs (SB3 included)")
    parser.add_argument("--batch", type=int, nargs="+", default=[BATCH],
                        help="thesis-network batch sizes to measure, one table each")
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    for batch in args.batch:
        table(args, batch)


def table(args: argparse.Namespace, batch: int) -> None:
    """One markdown table: every variant at this batch size, interleaved rounds, median."""
    runs = variants(np.random.default_rng(0), batch, args.device)
    for run, _ in runs.values():  # warm-up: allocator, oneDNN kernels, Adam state
        run(10)
    rates: dict[str, list[float]] = {name: [] for name in runs}
    for _ in range(args.rounds):
        for name, (run, _) in runs.items():
            if args.device == "cuda":
                torch.cuda.synchronize()
            start = time.perf_counter()
            run(args.updates)
            if args.device == "cuda":
                torch.cuda.synchronize()
            rates[name].append(args.updates / (time.perf_counter() - start))
    base = statistics.median(rates["SB3 TD3 (fp32)"])
    device = torch.device(args.device)
    bf16 = "native bf16" if native_bf16(device) else "no native bf16 (emulated)"
    print(f"torch {torch.__version__}, {args.device}: {device_name(device)}, {bf16}, "
          f"{args.threads} threads, thesis batch {batch}, {args.updates} updates x "
          f"{args.rounds} rounds (median)\n")
    print("| learner | updates/s | samples/s | vs SB3 |")
    print("|---|---:|---:|---:|")
    for name, values in rates.items():
        rate = statistics.median(values)
        samples = runs[name][1]
        print(f"| {name} | {rate:.1f} | {rate * samples:,.0f} | {rate / base:.2f}x |")
    print()


if __name__ == "__main__":
    main()
