"""End to end: `ros_jackal_ext train` with configs/td3_extended_fast.yaml learns the thesis task.

The run is the shipped fast config on its real task (the 16 worlds, randomized 8-11 m goals, the
0.5 m success radius), cut to a fixed step budget and run with 2 actors in lockstep, so it is the
same run on every try: a change in its result means a change in code, never process timing.
There is no time assertion (speed is measured in bench/ and BENCHMARKS.md). The random baseline
is measured here, in the same env with the same episode seeds as the actors' first episodes.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml
from conftest import cli

from ros_jackal_ext.config import load_yaml
from ros_jackal_ext.paths import configs_dir
from ros_jackal_ext.training.actor import episode_seed, make_env, world_for_episode
from ros_jackal_ext.training.config import run_config_from_dict
from ros_jackal_ext.training.curves import load_scalar

STEPS = 60_000
"""Env steps of the run: on an AMD EPYC (AVX2) its 300-episode window ended at 0.47 success,
while a random policy stays below 0.05; the assertion asks for random + 0.25 (the CPU kind moves the
numbers a little, never by that margin). 80k steps cost CI another 1.5 minutes."""


def _random_success(config_data: dict, episodes: int) -> float:
    config = run_config_from_dict(config_data, where="test")
    env = make_env(config)
    env.action_space.seed(0)
    successes = 0
    for i in range(episodes):
        actor, seq = i % 2, i // 2
        env.reset(seed=episode_seed(config.env.seed, actor, seq),
                  options={"world": world_for_episode(config.env.worlds, config.env.seed,
                                                      actor, seq)})
        done, info = False, {}
        while not done:
            _, _, terminated, truncated, info = env.step(env.action_space.sample())
            done = terminated or truncated
        successes += bool(info["success"])
    env.close()
    return successes / episodes


@pytest.mark.slow
def test_fast_config_beats_a_random_policy(tmp_path: Path) -> None:
    data = load_yaml(configs_dir() / "td3_extended_fast.yaml")
    data["training"]["max_steps"] = STEPS
    data["training"]["checkpoint_interval"] = 1000
    data["actors"]["lockstep"] = True
    config_path = tmp_path / "fast.yaml"
    config_path.write_text(yaml.safe_dump(data))
    random_rate = _random_success(data, 100)

    train = cli("train", "--config", str(config_path), "--actors", "2",
                "--buffer", str(tmp_path / "buffer"), "--logdir", str(tmp_path / "logs"))
    out, _ = train.communicate(timeout=900)
    assert train.returncode == 0, out.decode()[-3000:]

    progress = json.loads((tmp_path / "logs" / "progress.json").read_text())
    assert progress["phase"] == "finished"
    assert progress["env_steps"] >= STEPS
    learned = float(progress["success"])  # the last 300 episodes, at the stop
    _, curve = load_scalar(tmp_path / "logs", "train/Success")  # TensorBoard shows the rise
    assert curve[-1] > curve[0] + 0.2
    assert random_rate < 0.05
    assert learned > random_rate + 0.25, f"random {random_rate:.2f}, trained {learned:.2f}"
