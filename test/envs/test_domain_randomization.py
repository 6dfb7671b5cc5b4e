"""The env's ``domain_randomization``: off by default, reproducible from the reset seed, applied."""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
import pytest

import ros_jackal_ext  # noqa: F401  (registers the ids)
from ros_jackal_ext.errors import ConfigError

ENV_ID = "ros_jackal_ext/MotionControlContinuousLaser-v0"


def _episode(env: gym.Env, seed: int, steps: int = 60) -> list[np.ndarray]:
    obs, info = env.reset(seed=seed)
    out = [obs, np.array(info["pose"])]
    actions = np.random.default_rng(seed)
    for _ in range(steps):
        obs, reward, term, trunc, info = env.step(
            actions.uniform(env.action_space.low, env.action_space.high))
        out += [obs, np.array(info["pose"]), np.array([reward, info["time"]])]
        if term or trunc:
            break
    return out


def _equal(a: list[np.ndarray], b: list[np.ndarray]) -> bool:
    return len(a) == len(b) and all(np.array_equal(x, y, equal_nan=True)
                                    for x, y in zip(a, b, strict=True))


@pytest.mark.parametrize("off", [None, "none", {}, {"preset": "none"}])
def test_absent_or_none_is_todays_env_bit_for_bit(off):
    kwargs = {"world_name": "world_3", "max_collision": 100}
    plain = gym.make(ENV_ID, **kwargs)
    dr = gym.make(ENV_ID, domain_randomization=off, **kwargs)
    for seed in (0, 1):
        assert _equal(_episode(plain, seed), _episode(dr, seed))
    assert dr.unwrapped.imperfections is None


def test_realistic_is_reproducible_from_the_reset_seed_and_differs_per_seed():
    kwargs = {"world_name": "world_3", "max_collision": 100, "domain_randomization": "realistic"}
    a, b, plain = (gym.make(ENV_ID, **kwargs), gym.make(ENV_ID, **kwargs),
                   gym.make(ENV_ID, world_name="world_3", max_collision=100))
    first = _episode(a, 4)
    _episode(a, 9)  # whatever ran before
    assert _equal(_episode(a, 4), first)
    assert _equal(_episode(b, 4), first)
    assert a.unwrapped.imperfections is not None
    assert not _equal(_episode(plain, 4), first)
    draws = set()
    for seed in range(5):
        a.reset(seed=seed)
        draws.add(a.unwrapped.imperfections)
    assert len(draws) == 5
    # The task draw is the env's own: the same start and goal with and without imperfections.
    _, info = a.reset(seed=3)
    _, clean = plain.reset(seed=3)
    assert (info["start"], info["goal"]) == (clean["start"], clean["goal"])


def test_noisy_scans_never_put_nan_or_inf_into_the_observation():
    env = gym.make(ENV_ID, world_name="world_3", max_collision=100,
                   domain_randomization={"lidar": {"dropout": 0.3, "dropout_nan": 0.5,
                                                   "spurious": 0.05, "noise_std": 0.1}})
    backend = env.unwrapped.backend
    saw_nan = saw_inf = False
    for seed in range(3):
        for obs in _episode(env, seed, 40)[::3]:
            assert np.isfinite(obs).all()
        scan = backend.simulator.scan()
        saw_nan |= bool(np.isnan(scan).any())
        saw_inf |= bool(np.isinf(scan).any())
    assert saw_nan  # the scans really held them
    assert saw_inf


def test_goal_vector_comes_from_the_drifting_odometry_reward_from_the_truth():
    kwargs = {"world_name": "world_3", "max_collision": 100, "task": "fixed",
              "init_position": (0.0, 3.0, 0.0), "goal_position": (6.0, 0.0, 0.0)}
    drift = gym.make(ENV_ID, domain_randomization={"odometry": {"drift_xy": 0.3}}, **kwargs)
    plain = gym.make(ENV_ID, **kwargs)
    drift.reset(seed=2)
    plain.reset(seed=2)
    straight = np.array([1.0, 0.0], dtype=np.float32)
    for _ in range(10):
        obs_d, r_d, *_, info_d = drift.step(straight)
        obs_p, r_p, *_, info_p = plain.step(straight)
    assert info_d["pose"] == info_p["pose"]  # the true motion is the same
    assert r_d == r_p  # reward from the ground truth
    np.testing.assert_array_equal(obs_d[:720], obs_p[:720])
    odom = drift.unwrapped.backend.simulator.odometry
    assert math.hypot(odom.x - info_d["pose"].x, odom.y - info_d["pose"].y) > 0.05
    goal = info_d["goal"]
    c, s = math.cos(odom.yaw), math.sin(odom.yaw)
    dx, dy = goal.x - odom.x, goal.y - odom.y
    np.testing.assert_allclose(obs_d[720:722], [(c * dx + s * dy) / 5 - 1,
                                                (c * dy - s * dx) / 5 - 1], atol=1e-6)
    assert not np.allclose(obs_d[720:722], obs_p[720:722], atol=1e-3)


def test_jittered_periods_show_in_the_reported_time():
    env = gym.make(ENV_ID, world_name="world_3", max_collision=100,
                   domain_randomization={"timing": {"jitter": 0.1}})
    env.reset(seed=0)
    times = [env.step(np.zeros(2, dtype=np.float32))[4]["time"] for _ in range(50)]
    periods = np.diff([0.0, *times])
    assert periods.min() >= 0.18 - 1e-12
    assert periods.max() <= 0.22 + 1e-12
    assert periods.std() > 0.005


@pytest.mark.parametrize(("value", "pattern"), [
    ("realistc", r"domain_randomization: expected a preset, one of none, mild, realistic, harsh"),
    ({"lidar": {"dropout": 2.0}}, r"domain_randomization: lidar.dropout: expected a value in "
     r"\[0, 1\]"),
    ({"lidar": {"noise_std": -1.0}}, r"domain_randomization: lidar.noise_std"),
    ({"actuation": {"latency": 0.5}}, r"actuation.latency: expected a whole number"),
    ({"wheels": {"slip": 0.1}}, r"domain_randomization: wheels: unknown imperfection"),
])
def test_bad_randomization_is_an_error_naming_the_key(value, pattern):
    with pytest.raises(ConfigError, match=pattern):
        gym.make(ENV_ID, domain_randomization=value)
