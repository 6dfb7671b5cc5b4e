"""The native vector env (envs/vector.py) against gymnasium's SyncVectorEnv over single envs."""

from __future__ import annotations

import itertools
import math
from typing import Any

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.vector import AutoresetMode, SyncVectorEnv, VectorEnv

import ros_jackal_ext  # noqa: F401  (registers the envs)
from ros_jackal_ext.envs.env_config import env_config
from ros_jackal_ext.envs.observation import scale_scans
from ros_jackal_ext.envs.reward import Reward
from ros_jackal_ext.envs.vector import MotionControlContinuousLaserVector
from ros_jackal_ext.errors import ConfigError, SimulatorError
from ros_jackal_ext.sim.geometry import Pose2D
from ros_jackal_ext.sim.lidar import LidarConfig
from ros_jackal_ext.sim.simulator import Simulator, SimulatorBatch

ENV_ID = "ros_jackal_ext/MotionControlContinuousLaser-v0"
# Short episodes over four worlds: many resets, world switches, successes and collisions.
EASY: dict[str, Any] = {"worlds": ["world_0", "world_3", "world_7", "world_12"],
                        "max_step": 60, "task_min_distance": 2.0, "task_max_distance": 4.0}


def _make_vec(num_envs: int, **kwargs: Any) -> VectorEnv:
    env = gym.make_vec(ENV_ID, num_envs=num_envs, vectorization_mode="vector_entry_point",
                       **kwargs)
    assert isinstance(env, VectorEnv)
    return env


def _assert_infos_equal(ours: dict[str, Any], theirs: dict[str, Any], where: str) -> None:
    assert list(ours) == list(theirs), where  # the same keys, in the same order
    for key, value in theirs.items():
        if isinstance(value, dict):
            _assert_infos_equal(ours[key], value, f"{where}[{key}]")
            continue
        assert ours[key].dtype == value.dtype, f"{where}[{key}]"
        assert np.array_equal(ours[key], value), f"{where}[{key}]"


def _compare_with_sync(kwargs: dict[str, Any], num_envs: int, steps: int) -> tuple[int, int]:
    """Step the vector env and SyncVectorEnv alike; every output must be equal bit for bit.

    Returns:
        (episode ends, successes) over the run.
    """
    ours = _make_vec(num_envs, **kwargs)
    theirs = SyncVectorEnv([lambda: gym.make(ENV_ID, **kwargs) for _ in range(num_envs)])
    assert theirs.metadata["autoreset_mode"] == ours.metadata["autoreset_mode"]
    obs, info = ours.reset(seed=7)
    ref_obs, ref_info = theirs.reset(seed=7)
    assert np.array_equal(obs, ref_obs)
    _assert_infos_equal(info, ref_info, "reset")
    rng = np.random.default_rng(3)
    space = ours.action_space
    assert isinstance(space, gym.spaces.Box)
    low, high = space.low, space.high
    ends = successes = 0
    for step in range(steps):
        # 10 % beyond the box each side: the clipping is part of what must match
        span = high - low
        actions = rng.uniform(low - 0.1 * span, high + 0.1 * span).astype(np.float32)
        got = ours.step(actions)
        want = theirs.step(actions)
        for name, a, b in zip(("obs", "reward", "terminated", "truncated"), got[:4], want[:4],
                              strict=True):
            assert a.dtype == b.dtype, f"step {step}: {name}"
            assert np.array_equal(a, b), f"step {step}: {name}"
        _assert_infos_equal(got[4], want[4], f"step {step}")
        ends += int(np.sum(got[2] | got[3]))
        successes += int(np.sum(got[4].get("success", np.zeros(1, bool)) & got[2]))
    ours.close()
    theirs.close()
    return ends, successes


@pytest.mark.slow  # over 9 s on 2 cores: the slow tier
@pytest.mark.parametrize("extra", [{}, {"dynamic_obstacles": 4}], ids=["static", "dynamic"])
def test_matches_sync_vector_env_step_for_step(extra: dict[str, Any]) -> None:
    """2,000 steps of 6 robots: obs, rewards, flags and infos equal SyncVectorEnv's bit for bit."""
    ends, successes = _compare_with_sync({**EASY, **extra}, num_envs=6, steps=2000)
    assert ends > 100  # many autoresets were compared
    assert successes > 0


@pytest.mark.parametrize("extra", [
    # the clearance term and the safety margin beyond laser_clip: the scans see as far
    {"laser_clip": 1.0, "clearance_reward": -0.5, "clearance_distance": 3.0},
    {"laser_clip": 0.3, "safety_margin": 0.2, "success_radius": 1.0},
    # imperfections: every robot steps through its own env
    {"domain_randomization": "mild"},
], ids=["clearance", "safety_margin", "randomized"])
def test_matches_sync_vector_env_with_other_terms(extra: dict[str, Any]) -> None:
    ends, _ = _compare_with_sync({**EASY, **extra}, num_envs=4, steps=150)
    assert ends > 5


def test_reward_batch_is_the_scalar_reward_elementwise() -> None:
    """Every combination of the terms, with signed zeros and ranges around the distance."""
    reward = Reward(slack=-0.0, goal=1.0, collision=-1.0, success=20.0, failure=-10.0,
                    clearance=-0.5, clearance_distance=0.3)
    cases = list(itertools.product([0.0, -0.0, 0.25, -1e-17], [False, True], [False, True],
                                   [False, True], [-0.1, -0.0, 0.0, 0.1, 0.3, math.inf]))
    progress, collided, success, ended, nearest = (np.array(column) for column in zip(*cases,
                                                                                     strict=True))
    got = reward.batch(progress, collided, success, ended, nearest)
    want = np.array([reward(*case) for case in cases])
    assert got.dtype == np.float64
    assert np.array_equal(np.signbit(got), np.signbit(want))
    assert np.array_equal(got, want)


def test_batch_scans_are_the_laser_clipped_at_its_reach() -> None:
    """reach clips the scans; clip writes them scaled as the observation scales them."""
    sim = Simulator.from_file("world_3")
    sim.set_pose(Pose2D(0.0, 5.0, 0.3))
    obs = np.full((2, 724), 7.0, dtype=np.float32)
    batch = SimulatorBatch(2, sim.lidar, reach=2.0, clip=1.5, scaled=obs)
    batch.bind(1, sim)
    before = sim.pose
    batch.step(np.array([0.0, 0.5]), np.array([0.0, 0.2]), 0.2, np.array([False, True]))
    assert batch.poses[1].tolist() == list(sim.pose) != list(before)
    scan = sim.scan()
    assert np.array_equal(batch.scans[1], np.minimum(scan, np.float32(2.0)))
    want = np.full(724, 7.0, dtype=np.float32)
    scale_scans(env_config({"laser_clip": 1.5}), scan, want)
    assert np.array_equal(obs[1], want)
    assert np.all(obs[0] == 7.0)  # an inactive robot's row is left alone


def test_the_serial_and_the_parallel_kernel_step_alike() -> None:
    """The batch picks either kernel by its recent times: both must give the same results."""
    outputs = []
    for mode in (0, 1):
        sims = [Simulator.from_file(world) for world in ("world_3", "world_7", "world_3")]
        for k, sim in enumerate(sims):
            sim.set_pose(Pose2D(-1.0 + k, 4.0, 0.5 * k))
        batch = SimulatorBatch(3, sims[0].lidar, reach=5.1, clip=5.0)
        batch._choose = lambda mode=mode: mode  # type: ignore[method-assign]
        for k, sim in enumerate(sims):
            batch.bind(k, sim)
        rows = []
        for step in range(40):
            batch.step(np.array([2.0, 1.5, -1.0]), np.array([0.5 * (step % 3), -1.0, 3.0]), 0.2,
                       np.array([True, step % 2 == 0, True]))
            rows.append((batch.poses.copy(), batch.scans.copy(), batch.scaled.copy(),
                         batch.collided.copy(), batch.new_contacts.copy()))
        outputs.append((rows, [sim.collision_count for sim in sims]))
    (ours, counts), (theirs, their_counts) = outputs
    assert counts == their_counts
    assert sum(counts) > 0  # contacts were compared too
    for a, b in zip(ours, theirs, strict=True):
        for x, y in zip(a, b, strict=True):
            assert np.array_equal(x, y)


@pytest.mark.parametrize(("kwargs", "field"), [
    ({"reach": 0.05}, "reach"),
    ({"clip": 0.0}, "clip"),
    ({"clip": float("nan")}, "clip"),
    ({"scaled": np.zeros((2, 724))}, "scaled"),  # float64
    ({"scaled": np.zeros((3, 724), dtype=np.float32)}, "scaled"),
    ({"scaled": np.zeros((2, 100), dtype=np.float32)}, "scaled"),
    ({"scaled": np.zeros((2, 1448), dtype=np.float32)[:, ::2]}, "scaled"),  # not contiguous
])
def test_bad_batch_arguments_are_one_line_naming_them(kwargs: dict[str, Any],
                                                      field: str) -> None:
    with pytest.raises(ConfigError) as err:
        SimulatorBatch(2, LidarConfig(), **kwargs)
    assert err.value.field == field
    assert "\n" not in str(err.value)


def test_a_non_finite_action_is_one_line_and_moves_no_robot() -> None:
    env = MotionControlContinuousLaserVector(2, **EASY)
    env.reset(seed=0)
    poses = env._batch.poses.copy()
    with pytest.raises(SimulatorError) as err:
        env.step(np.array([[0.5, 0.0], [np.nan, 0.0]], dtype=np.float32))
    assert "\n" not in str(err.value)
    assert "v_cmd" in str(err.value)
    assert np.array_equal(env._batch.poses, poses)


def test_spaces_and_metadata() -> None:
    env = _make_vec(3, **EASY)
    single = gym.make(ENV_ID, **EASY)
    assert isinstance(env.unwrapped, MotionControlContinuousLaserVector)
    assert env.num_envs == 3
    assert env.single_observation_space == single.observation_space
    assert env.single_action_space == single.action_space
    assert env.observation_space.shape == (3, 724)
    assert env.action_space.shape == (3, 2)
    assert env.observation_space.dtype == env.action_space.dtype == np.float32
    assert env.metadata["autoreset_mode"] is AutoresetMode.NEXT_STEP
    obs, _ = env.reset(seed=0)
    assert obs.dtype == np.float32
    assert obs in env.observation_space
    obs, reward, terminated, truncated, _ = env.step(env.action_space.sample())
    assert obs in env.observation_space
    assert reward.shape == terminated.shape == truncated.shape == (3,)
    assert reward.dtype == np.float64
    assert terminated.dtype == truncated.dtype == np.bool_
    env.close()


def test_reset_seeds_like_sync() -> None:
    """A list of seeds, and an int s (robot i gets s + i), reproduce the same first obs."""
    env = MotionControlContinuousLaserVector(2, **EASY)
    by_int, _ = env.reset(seed=5)
    by_list, _ = env.reset(seed=[5, 6])
    assert np.array_equal(by_int, by_list)
    with pytest.raises(ConfigError, match="seed"):
        env.reset(seed=[1])


@pytest.mark.parametrize(("kwargs", "field"), [
    ({"num_envs": 0}, "num_envs"),
    ({"num_envs": -3}, "num_envs"),
    ({"num_envs": 2, "speed_limit": 3}, "speed_limit"),
    ({"num_envs": 2, "worlds": ["world_0", "no_such_world"]}, "worlds"),
    ({"num_envs": 2, "world_name": "no_such_world"}, "world_name"),
    ({"num_envs": 2, "backend": "ros"}, "backend"),
    ({"num_envs": 2, "render_mode": "rgb_array"}, "render_mode"),
])
def test_bad_input_is_one_line_naming_the_argument(kwargs: dict[str, Any], field: str) -> None:
    num_envs = kwargs.pop("num_envs")
    with pytest.raises(ConfigError) as err:
        _make_vec(num_envs, **kwargs)
    assert err.value.field == field
    assert "\n" not in str(err.value)
    assert field in str(err.value)


def test_bad_action_shape() -> None:
    env = _make_vec(2, **EASY)
    env.reset(seed=0)
    with pytest.raises(ConfigError, match="actions"):
        env.step(np.zeros((3, 2), dtype=np.float32))
