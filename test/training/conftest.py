"""Shared pieces of the training tests: a tiny open world, a tiny run config, synthetic episodes."""

from __future__ import annotations

import os
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from ros_jackal_ext.sim.geometry import Box, World
from ros_jackal_ext.sim.sdf import save_world
from ros_jackal_ext.training.config import RunConfig, run_config_from_dict
from ros_jackal_ext.training.episode_file import CollectedEpisode

OBS_DIM = 724


def open_arena(half: float = 4.0) -> World:
    """A square room with four 0.2 m walls and nothing else: the easiest world there is."""
    walls = (
        Box("walls", 0.0, half, 0.0, 2 * half, 0.2, name="north"),
        Box("walls", 0.0, -half, 0.0, 2 * half, 0.2, name="south"),
        Box("walls", half, 0.0, 0.0, 0.2, 2 * half, name="east"),
        Box("walls", -half, 0.0, 0.0, 0.2, 2 * half, name="west"),
    )
    return World(name="open_arena", boxes=walls)


@pytest.fixture(scope="session")
def arena_world(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("worlds") / "open_arena.world"
    save_world(open_arena(), path)
    return path


def run_config_dict(world: Path, **sections: dict[str, Any]) -> dict[str, Any]:
    """A small, fast run config in ``world`` (short goals, tiny networks); sections override."""
    data: dict[str, Any] = {
        "env": {"worlds": [str(world)], "seed": 3,
                "kwargs": {"task": "randomized", "task_min_distance": 1.5,
                           "task_max_distance": 3.0, "task_clearance": 0.5, "max_step": 50}},
        "td3": {"hidden": 32, "buffer_size": 50_000, "bf16": False, "seed": 3},
        "training": {"max_steps": 2000, "pre_collect": 200, "collect_per_step": 200,
                     "update_per_step": 20, "log_interval": 1, "checkpoint_interval": 2,
                     "torch_threads": 1, "poll_interval_s": 0.01},
        "actors": {"num_actors": 2, "max_pending": 10, "poll_interval_s": 0.02},
    }
    for name, values in sections.items():
        data[name] = {**data[name], **values}
    return data


def make_config(world: Path, **sections: dict[str, Any]) -> RunConfig:
    return run_config_from_dict(run_config_dict(world, **sections), where="test")


def synthetic_episode(actor_id: int, seq: int, run_id: str, length: int = 12,
                      stack: int = 1) -> CollectedEpisode:
    """An episode whose rewards encode (actor, seq, t) uniquely: replay contents are checkable."""
    rng = np.random.default_rng([actor_id, seq])
    rewards = (actor_id * 100_000 + seq * 100 + np.arange(length)).astype(np.float32)
    return CollectedEpisode(
        observations=rng.uniform(-1, 1, (length + 1, stack, OBS_DIM)).astype(np.float32),
        actions=rng.uniform(-1, 1, (length, 2)).astype(np.float32), rewards=rewards,
        terminated=seq % 2 == 0, truncated=seq % 2 == 1, actor_id=actor_id, seq=seq,
        run_id=run_id, world="open_arena.world", policy_version=1, seed=seq,
        info={"success": float(seq % 3 == 0), "collision": float(seq % 3 == 1), "time": 2.4,
              "length": float(length), "return": float(rewards.sum()), "distance": 1.0})


def cli(*args: str, **kwargs: Any) -> subprocess.Popen[bytes]:
    """Start ``ros_jackal_ext <args>`` as a real child process."""
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    return subprocess.Popen([sys.executable, "-m", "ros_jackal_ext.cli", *args], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, **kwargs)


def wait_for(condition: Callable[[], bool], timeout_s: float, what: str) -> None:
    import time

    deadline = time.monotonic() + timeout_s
    while not condition():
        if time.monotonic() > deadline:
            pytest.fail(f"timed out after {timeout_s} s waiting for {what}")
        time.sleep(0.05)


def read_progress(logdir: Path) -> dict[str, Any]:
    """The learner's progress.json, or zero counters before its first write (or mid-rename)."""
    import json

    from ros_jackal_ext.training.learner import progress_path

    try:
        data: dict[str, Any] = json.loads(progress_path(logdir).read_text())
    except (FileNotFoundError, ValueError):
        return {"env_steps": 0, "updates": 0}
    return data
