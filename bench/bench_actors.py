"""Env steps per second collected by N actors while the learner trains (``ros_jackal_ext train``).

Runs the real ``train`` command (learner + actor processes on this machine) for a short run in a
temporary directory and samples the learner's progress.json. Reports

* collection rate during pre-collect (actors only, the learner just ingests),
* collection rate over the whole run (actors and learner share the CPUs), and updates/s,
* the time to the end of the run, and the learner's share of the wall-clock.

Usage::

    .venv/bin/python bench/bench_actors.py [--config configs/td3_extended.yaml] [--actors 6]
                                           [--max-steps 20480] [--modes async lockstep]

Both collection modes (``actors.lockstep`` false and true) run one after the other by default,
and the last line is their ratio.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", type=Path, default=Path("configs/td3_extended.yaml"))
    parser.add_argument("--actors", type=int, default=6)
    parser.add_argument("--max-steps", type=int, default=20480)
    parser.add_argument("--modes", nargs="+", choices=("async", "lockstep"),
                        default=["async", "lockstep"],
                        help="collection modes to run one after the other (actors.lockstep)")
    args = parser.parse_args()
    print(f"config {args.config}, {args.actors} actors, {os.cpu_count()} CPUs")
    rates = {}
    for mode in args.modes:
        print(f"## {mode}")
        rate = _bench(args.config, args.actors, args.max_steps, lockstep=mode == "lockstep")
        if rate is None:
            return 1
        rates[mode] = rate
    if len(rates) == 2:
        print(f"lockstep / async env steps/s over the whole run: "
              f"{rates['lockstep'] / rates['async']:.2f}")
    return 0


def _bench(config: Path, actors: int, max_steps: int, *, lockstep: bool) -> float | None:
    """Run ``train`` once; print its phases; return whole-run env steps/s (None: it failed)."""
    with tempfile.TemporaryDirectory(prefix="bench_actors_") as tmp:
        data = yaml.safe_load(config.read_text())
        data.setdefault("actors", {})["lockstep"] = lockstep
        run_config = Path(tmp) / config.name
        run_config.write_text(yaml.safe_dump(data))
        logdir, buffer = Path(tmp) / "logs", Path(tmp) / "buffer"
        cmd = [sys.executable, "-m", "ros_jackal_ext.cli", "train", "--config", str(run_config),
               "--actors", str(actors), "--buffer", str(buffer), "--logdir", str(logdir),
               "--max-steps", str(max_steps)]
        start = time.monotonic()
        proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                env={**os.environ, "PYTHONUNBUFFERED": "1"})
        samples: list[tuple[float, dict]] = []
        while proc.poll() is None:
            try:
                progress = json.loads((logdir / "progress.json").read_text())
                if not samples or progress != samples[-1][1]:
                    samples.append((time.monotonic() - start, progress))
            except (FileNotFoundError, ValueError):
                pass
            time.sleep(0.5)
        total_s = time.monotonic() - start
        progress = json.loads((logdir / "progress.json").read_text())
        samples.append((total_s, progress))
    if proc.returncode != 0:
        print(f"train exited with {proc.returncode}", file=sys.stderr)
        return None
    first = next(t for t, p in samples if p["env_steps"] > 0)
    pre = [(t, p) for t, p in samples if p["updates"] == 0 and p["env_steps"] > 0]
    trained = [(t, p) for t, p in samples if p["updates"] > 0]
    print(f"{progress['env_steps']} env steps, {progress['updates']} updates, "
          f"{progress['episodes']} episodes")
    print(f"until the learner first added episodes: {first:.1f} s (lockstep: a whole round)")
    if len(pre) >= 2:
        (t0, p0), (t1, p1) = pre[0], pre[-1]
        print(f"pre-collect (actors only): {(p1['env_steps'] - p0['env_steps']) / (t1 - t0):.0f}"
              " env steps/s")
    if len(trained) >= 2:
        (t0, p0), (t1, p1) = trained[0], trained[-1]
        steps_s = (p1["env_steps"] - p0["env_steps"]) / (t1 - t0)
        updates_s = (p1["updates"] - p0["updates"]) / (t1 - t0)
        print(f"while training: {steps_s:.0f} env steps/s and {updates_s:.1f} updates/s")
    rate = progress["env_steps"] / total_s
    print(f"whole run: {rate:.0f} env steps/s over the wall time {total_s:.1f} s "
          "(start-up included)")
    return rate


if __name__ == "__main__":
    sys.exit(main())
