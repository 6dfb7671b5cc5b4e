"""End to end: `ros_jackal_ext train` (learner + 2 actor processes) must beat a random policy.

The world is an open field (four thin posts 30 m apart), the goals 1.5-3 m away, so the LiDAR
mostly reads its clip range and the task is steering to the goal. The random baseline is
measured here, in the same env with the same episode seeds as the actors' first episodes.
Upstream's thesis settings (gamma 0.99, lr 1e-5, 512-wide networks) need millions of steps; the
test uses small networks, gamma 0.9 and larger learning rates to learn in a few minutes.
Collection is lockstep (actors.lockstep), so the run is the same on every try: a flaky pass
or fail from process timing is impossible, and a change in the result means a change in code.
"""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml
from conftest import cli, run_config_dict

from ros_jackal_ext.sim.geometry import Cylinder, World
from ros_jackal_ext.sim.sdf import save_world
from ros_jackal_ext.training.actor import episode_seed, make_env
from ros_jackal_ext.training.config import run_config_from_dict
from ros_jackal_ext.training.curves import load_scalar

STEPS = 50_000


def _field(path: Path) -> Path:
    half = 15.0
    posts = tuple(Cylinder(f"post_{i}", x, y, 0.1) for i, (x, y) in
                  enumerate([(-half, -half), (half, -half), (half, half), (-half, half)]))
    save_world(World(name="open_field", cylinders=posts), path)
    return path


def _random_success(config_data: dict, episodes: int) -> float:
    config = run_config_from_dict(config_data, where="test")
    env = make_env(config)
    env.action_space.seed(0)
    successes = 0
    for i in range(episodes):
        env.reset(seed=episode_seed(config.env.seed, i % 2, i // 2),
                  options={"world": config.env.worlds[0]})
        done, info = False, {}
        while not done:
            _, _, terminated, truncated, info = env.step(env.action_space.sample())
            done = terminated or truncated
        successes += bool(info["success"])
    env.close()
    return successes / episodes


@pytest.mark.slow
def test_training_beats_a_random_policy(tmp_path: Path) -> None:
    world = _field(tmp_path / "open_field.world")
    data = run_config_dict(world, td3={"hidden": 64, "gamma": 0.9, "n_step": 4,
                                       "actor_lr": 3e-5, "critic_lr": 1e-4},
                           training={"max_steps": STEPS, "pre_collect": 1000,
                                     "collect_per_step": 500, "update_per_step": 500,
                                     "checkpoint_interval": 1000, "stats_window": 100},
                           actors={"lockstep": True})
    config_path = tmp_path / "learn.yaml"
    config_path.write_text(yaml.safe_dump(data))
    random_rate = _random_success(data, 200)

    train = cli("train", "--config", str(config_path), "--actors", "2",
                "--buffer", str(tmp_path / "buffer"), "--logdir", str(tmp_path / "logs"))
    out, _ = train.communicate(timeout=600)
    assert train.returncode == 0, out.decode()[-3000:]

    steps, success = load_scalar(tmp_path / "logs", "train/Success")
    assert steps[-1] >= STEPS
    learned = float(success[-1])  # the last 100 episodes
    assert random_rate < 0.3
    assert learned > random_rate + 0.3, f"random {random_rate:.2f}, trained {learned:.2f}"
