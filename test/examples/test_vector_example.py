"""examples/ppo_vector.py learns: its final success beats a random policy's on the same task."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import pytest

import ros_jackal_ext  # noqa: F401  (registers the envs)

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "ppo_vector.py"
EASY: dict[str, Any] = {"world_name": "world_0", "task_min_distance": 1.0, "task_max_distance": 2.0,
                        "max_step": 60}  # the example's task


def _random_success(steps: int = 1000, num_envs: int = 16) -> float:
    """Share of episodes a uniform random policy ends at the goal."""
    env = gym.make_vec("ros_jackal_ext/MotionControlContinuousLaser-v0", num_envs=num_envs,
                       vectorization_mode="vector_entry_point", **EASY)
    env.reset(seed=1)
    env.action_space.seed(1)
    outcomes: list[float] = []
    for _ in range(steps):
        _, _, terminated, truncated, info = env.step(env.action_space.sample())
        outcomes += [float(info["success"][i]) for i in np.flatnonzero(terminated | truncated)]
    env.close()
    return float(np.mean(outcomes))


@pytest.mark.slow
def test_ppo_example_beats_random() -> None:
    done = subprocess.run([sys.executable, str(EXAMPLE), "--total-steps", "40000", "--seed", "1"],
                          capture_output=True, text=True, check=True, timeout=3600)
    last = done.stdout.strip().splitlines()[-1]
    assert last.startswith("final success rate: "), done.stdout[-2000:]
    learned = float(last.rsplit(" ", 1)[1])
    baseline = _random_success()
    assert learned > baseline, f"PPO {learned:.3f} vs random {baseline:.3f}"
