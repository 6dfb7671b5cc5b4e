import math

import gymnasium as gym
import numpy as np
import pytest

import ros_jackal_ext  # noqa: F401  (registers the ids)
from ros_jackal_ext.envs.backends import SimBackend
from ros_jackal_ext.envs.motion_control import MotionControlContinuousLaser
from ros_jackal_ext.errors import ConfigError, TaskSamplingError
from ros_jackal_ext.sim.geometry import Pose2D

ENV_ID = "ros_jackal_ext/MotionControlContinuousLaser-v0"
FORWARD = np.array([2.0, 0.0], dtype=np.float32)
STOP = np.array([0.0, 0.0], dtype=np.float32)


def _fixed(world: str, init=(0.0, 0.0, 0.0), goal=(2.0, 0.0, 0.0), **kw):
    return MotionControlContinuousLaser(world_name=world, task="fixed", init_position=init,
                                        goal_position=goal, **kw)


# -- observation layout and scaling -----------------------------------------------------------

def test_observation_layout_and_scaling(wall_world):
    env = _fixed(wall_world, init=(0.0, 0.0, math.pi / 2), goal=(0.0, 4.0, 0.0))
    obs, _ = env.reset(seed=0)
    assert obs.shape == (724,)
    assert obs.dtype == np.float32
    scan = env.backend.simulator.scan()
    expected = (np.minimum(scan, 5.0) - 2.5) / 5.0 * 2.0  # upstream's formula
    np.testing.assert_allclose(obs[:720], expected, atol=1e-6)
    assert obs[:720].max() == 1.0  # rear beams miss: clipped to laser_clip -> 1
    assert obs[:720].min() > -1.0
    # goal 4 m straight ahead (robot faces +y): robot frame (4, 0) -> (4/5 - 1, 0/5 - 1)
    np.testing.assert_allclose(obs[720:722], [4 / 5 - 1, -1.0], atol=1e-6)
    # reset carries action (0, 0): v in [-1, 2] -> (0 - 0.5) / 1.5
    np.testing.assert_allclose(obs[722:], [-1 / 3, 0.0], atol=1e-7)


def test_wall_beam_reads_its_scaled_distance(wall_world):
    env = _fixed(wall_world)
    obs, _ = env.reset(seed=0)
    # the wall face is at x = 3, the laser 0.12 m ahead of base_link: 2.88 m on the centre beam
    centre = obs[359:361].mean()
    assert centre == pytest.approx((2.88 - 2.5) / 5 * 2, abs=1e-4)


def test_goal_behind_and_left_in_robot_frame(wall_world):
    env = _fixed(wall_world, init=(0.0, 0.0, 0.0), goal=(-3.0, 2.0, 0.0))
    obs, _ = env.reset(seed=0)
    np.testing.assert_allclose(obs[720:722], [-3 / 5 - 1, 2 / 5 - 1], atol=1e-6)


@pytest.mark.parametrize(("action", "normalised"), [
    ((2.0, 3.14), (1.0, 1.0)), ((-1.0, -3.14), (-1.0, -1.0)), ((0.5, 0.0), (0.0, 0.0)),
    ((9.0, -9.0), (1.0, -1.0)),  # outside the box: clipped before it is applied and reported
])
def test_last_action_is_normalised_to_the_unit_box(wall_world, action, normalised):
    env = _fixed(wall_world, init=(-5.0, 0.0, 0.0), goal=(-5.0, 0.0, 0.0), max_step=5)
    env.reset(seed=0)
    obs, *_ = env.step(np.array(action, dtype=np.float32))
    np.testing.assert_allclose(obs[722:], normalised, atol=1e-6)


def test_spaces():
    env = MotionControlContinuousLaser(world_name="world_0")
    np.testing.assert_array_equal(env.action_space.low, np.float32([-1.0, -3.14]))
    np.testing.assert_array_equal(env.action_space.high, np.float32([2.0, 3.14]))
    space = env.observation_space
    assert space.shape == (724,)
    assert space.dtype == np.float32
    assert np.all(space.low[:720] == -1)
    assert np.all(space.high[:720] == 1)
    assert np.all(np.isinf(space.low[720:722]))
    assert np.all(np.isinf(space.high[720:722]))
    assert np.all(space.low[722:] == -1)
    assert np.all(space.high[722:] == 1)


def test_every_emitted_observation_is_in_the_space(sixteen_worlds):
    env = MotionControlContinuousLaser(worlds=sixteen_worlds, max_step=60)
    env.action_space.seed(0)
    count = 0
    for episode in range(40):
        obs, _ = env.reset(seed=episode)
        assert env.observation_space.contains(obs)
        done = False
        while not done:
            # bias half the episodes forward so some drive far, others hit things
            action = env.action_space.sample()
            if episode % 2:
                action[0] = abs(action[0])
            obs, _, terminated, truncated, _ = env.step(action)
            assert env.observation_space.contains(obs), obs[720:]
            done = terminated or truncated
            count += 1
    assert count > 500


# -- reward terms and termination paths --------------------------------------------------------

def test_progress_term_is_metres_closer_times_goal_reward(wall_world):
    env = _fixed(wall_world, goal=(2.0, 0.0, 0.0), goal_reward=2.5, slack_reward=-0.1,
                 success_radius=0.1)
    env.reset(seed=0)
    last = 2.0
    for action in (FORWARD, np.float32([-1.0, 0.0]), STOP):
        _, reward, terminated, truncated, info = env.step(action)
        dx, dy = info["goal_position"]
        dist = math.hypot(dx, dy)
        assert reward == pytest.approx(-0.1 + 2.5 * (last - dist), rel=1e-12, abs=1e-12)
        assert not terminated
        assert not truncated
        last = dist
    assert info["distance_traveled"] > 0.3


def test_collision_ends_the_episode_with_collision_and_failure_terms(wall_world):
    env = _fixed(wall_world, init=(2.6, 0.0, 0.0), goal=(2.4, 0.0, 0.0), collision_reward=-3.0,
                 failure_reward=-7.0, goal_reward=1.0)
    env.reset(seed=0)
    _, reward, terminated, truncated, info = env.step(FORWARD)
    progress = 2.4 - math.hypot(*info["goal_position"])
    assert info["collided"]
    assert info["collision"] == 1
    assert not info["success"]
    assert terminated
    assert not truncated
    assert reward == pytest.approx(progress - 3.0 - 7.0)


def test_clearance_term_charges_the_nearest_return_inside_its_distance(wall_world):
    # The robot faces the wall (face at x = 3) and stops; the laser is 0.12 m ahead of base_link.
    kw = {"init": (2.6, 0.0, 0.0), "goal": (2.6, 1.0, 0.0), "goal_reward": 0.0}
    plain, charged = _fixed(wall_world, **kw), _fixed(wall_world, **kw, clearance_reward=-2.0,
                                                       clearance_distance=0.4)
    for env in (plain, charged):
        env.reset(seed=0)
    _, base, *_ = plain.step(STOP)
    _, reward, terminated, *_ = charged.step(STOP)
    nearest = 3.0 - 2.6 - 0.12
    assert not terminated
    assert base == 0.0
    assert reward == pytest.approx(-2.0 * (1 - nearest / 0.4), abs=1e-4)
    far = _fixed(wall_world, init=(0.0, 0.0, 0.0), goal=(0.0, 1.0, 0.0), goal_reward=0.0,
                 clearance_reward=-2.0, clearance_distance=0.4)
    far.reset(seed=0)
    assert far.step(STOP)[1] == 0.0


def test_safety_margin_ends_the_episode_as_a_contact_before_one(wall_world):
    # Facing the wall (face at x = 3) from 2.6: the front edge (0.254 m ahead) is 0.146 m off.
    kw = {"init": (2.6, 0.0, 0.0), "goal": (2.6, 1.0, 0.0), "goal_reward": 0.0,
          "collision_reward": -3.0}
    plain = _fixed(wall_world, **kw)
    plain.reset(seed=0)
    _, base, terminated, _, info = plain.step(STOP)
    assert (base, terminated) == (0.0, False)
    assert "margin_breach" not in info  # off by default: the info is what it always was
    inside = _fixed(wall_world, **kw, safety_margin=0.15)
    inside.reset(seed=0)
    _, reward, terminated, truncated, info = inside.step(STOP)
    assert terminated
    assert not truncated
    assert info["margin_breach"]
    assert not info["collided"]
    assert reward == pytest.approx(-3.0)
    outside = _fixed(wall_world, **kw, safety_margin=0.14)
    outside.reset(seed=0)
    _, reward, terminated, _, info = outside.step(STOP)
    assert (reward, terminated, info["margin_breach"]) == (0.0, False, False)
    with pytest.raises(ConfigError, match="safety_margin"):
        _fixed(wall_world, **kw, safety_margin=-0.1)


def test_max_collision_counts_contact_events_not_steps(wall_world):
    env = _fixed(wall_world, init=(2.6, 0.0, 0.0), goal=(2.4, 0.0, 0.0), max_collision=2,
                 collision_reward=-3.0, failure_reward=-7.0)
    env.reset(seed=0)
    _, reward, terminated, _, info = env.step(FORWARD)
    assert info["collided"]
    assert info["collision"] == 1
    assert not terminated
    assert reward == pytest.approx(2.4 - math.hypot(*info["goal_position"]) - 3.0)
    last = math.hypot(*info["goal_position"])
    _, reward, terminated, _, info = env.step(FORWARD)  # still pressed: same event
    assert info["collision"] == 1
    assert not terminated
    assert reward == pytest.approx(last - math.hypot(*info["goal_position"])
                                   - (3.0 if info["collided"] else 0.0))
    for _ in range(2):
        _, _, terminated, _, info = env.step(np.float32([-1.0, 0.0]))  # back off
    assert not info["collided"]
    assert not terminated
    for _ in range(3):
        _, _, terminated, truncated, info = env.step(FORWARD)
        if terminated:
            break
    assert terminated
    assert not truncated
    assert info["collision"] == 2


def test_success_ends_the_episode_with_the_success_term_and_no_failure(wall_world):
    env = _fixed(wall_world, goal=(0.8, 0.0, 0.0), success_radius=0.5, failure_reward=-7.0,
                 slack_reward=-0.1)
    env.reset(seed=0)
    _, reward, terminated, truncated, info = env.step(FORWARD)
    dist = math.hypot(*info["goal_position"])
    assert dist < 0.5
    assert info["success"]
    assert terminated
    assert not truncated
    assert reward == pytest.approx(-0.1 + (0.8 - dist) + 20.0)


def test_max_step_truncates_and_never_terminates(wall_world):
    env = _fixed(wall_world, init=(-5.0, 0.0, 0.0), goal=(-5.0, 4.0, 0.0), max_step=3,
                 failure_reward=-7.0)
    env.reset(seed=0)
    rewards, flags = [], []
    for _ in range(3):
        _, reward, terminated, truncated, _ = env.step(STOP)
        rewards.append(reward)
        flags.append((terminated, truncated))
    assert flags == [(False, False), (False, False), (False, True)]
    assert rewards == [0.0, 0.0, -7.0]


def test_success_on_the_last_step_is_terminated_not_truncated(wall_world):
    env = _fixed(wall_world, goal=(0.8, 0.0, 0.0), max_step=1, failure_reward=-7.0)
    env.reset(seed=0)
    _, reward, terminated, truncated, info = env.step(FORWARD)
    assert info["success"]
    assert terminated
    assert not truncated
    assert reward > 19


def test_info_keys_and_meanings(wall_world):
    env = _fixed(wall_world, init=(0.0, 1.0, 0.0), goal=(1.5, 0.5, 0.3))
    _, info = env.reset(seed=0)
    assert info == {"collision": 0, "collided": False, "time": 0.0, "success": False,
                    "goal_position": (1.5, 0.5), "world": "wall.world", "distance_traveled": 0.0,
                    "start": Pose2D(0.0, 1.0, 0.0), "goal": Pose2D(1.5, 1.5, 0.3),
                    "pose": Pose2D(0.0, 1.0, 0.0)}
    for _ in range(2):
        _, _, _, _, info = env.step(np.float32([1.0, 0.0]))
    pose = info["pose"]
    assert info["time"] == pytest.approx(0.4)
    assert info["goal_position"] == pytest.approx((1.5 - pose.x, 1.5 - pose.y))
    assert info["distance_traveled"] == pytest.approx(pose.x, rel=1e-9)  # straight along +x


# -- seeding, registration, check_env ----------------------------------------------------------

def _episode(env, seed, steps=60):
    rng = np.random.default_rng(123)
    obs, info = env.reset(seed=seed)
    out = [(obs, info)]
    for _ in range(steps):
        result = env.step(rng.uniform([-1, -3.14], [2, 3.14]).astype(np.float32))
        out.append(result)
        if result[2] or result[3]:
            obs, info = env.reset()
            out.append((obs, info))
    return out


def _same(a, b) -> bool:
    for x, y in zip(a, b, strict=True):
        for u, v in zip(x, y, strict=True):
            if isinstance(u, np.ndarray):
                if u.tobytes() != v.tobytes():
                    return False
            elif u != v:
                return False
    return True


def test_same_seed_and_actions_reproduce_the_episode_bit_for_bit(sixteen_worlds):
    first = _episode(MotionControlContinuousLaser(worlds=sixteen_worlds), seed=11)
    env = MotionControlContinuousLaser(worlds=sixteen_worlds)
    _episode(env, seed=3)  # history must not matter
    assert _same(first, _episode(env, seed=11))
    assert not _same(first, _episode(env, seed=12))


def test_lidar_noise_is_reproducible_from_the_reset_seed(sixteen_worlds):
    from ros_jackal_ext.sim.lidar import LidarConfig

    def make():
        backend = SimBackend(lidar=LidarConfig(noise_std=0.01))
        return MotionControlContinuousLaser(worlds=sixteen_worlds, backend=backend)

    env = make()
    first = _episode(env, seed=5, steps=10)
    assert _same(first, _episode(make(), seed=5, steps=10))
    assert _same(first, _episode(env, seed=5, steps=10))


@pytest.mark.parametrize("env_id", [ENV_ID, "motion_control_continuous_laser-v0"])
def test_registered_ids_make_the_env(env_id):
    env = gym.make(env_id, world_name="world_2", max_step=7)
    assert isinstance(env.unwrapped, MotionControlContinuousLaser)
    assert env.unwrapped.config.max_step == 7
    assert env.spec is not None
    assert env.spec.max_episode_steps is None  # the env truncates


def test_unknown_or_bad_keyword_is_an_error_naming_it():
    with pytest.raises(ConfigError, match=r"wrold_name: unknown key \(did you mean 'world_name'"):
        MotionControlContinuousLaser(wrold_name="world_0")
    with pytest.raises(ConfigError, match="task: expected one of"):
        MotionControlContinuousLaser(task="random")
    with pytest.raises(ConfigError, match=r"max_v: expected a value > min_v"):
        MotionControlContinuousLaser(min_v=1.0, max_v=0.5)
    with pytest.raises(ConfigError, match="backend: expected 'sim' or 'ros'"):
        MotionControlContinuousLaser(backend="gazebo")
    with pytest.raises(ConfigError, match="reset: pose: unknown key"):
        MotionControlContinuousLaser().reset(options={"pose": (0, 0, 0)})


def test_reset_options_pin_world_start_and_goal():
    env = MotionControlContinuousLaser(worlds=["world_0", "world_1"])
    _, info = env.reset(seed=0, options={"world": "world_4", "start": (0.5, 0.5, 0.0),
                                          "goal": (3.0, 0.5, 0.0)})
    assert info["world"] == "world_4.world"
    assert info["start"] == Pose2D(0.5, 0.5, 0.0)
    assert info["pose"] == Pose2D(0.5, 0.5, 0.0)
    assert info["goal_position"] == (2.5, 0.0)


ALLOWED_WARNINGS = (
    # v in [-1, 2] m/s is ros_jackal's action space; learners rescale from [-1, 1] themselves.
    "recommend using a symmetric and normalized space",
    # the robot-frame goal is unbounded (the robot can drive arbitrarily far from it)
    "observation space minimum value is -infinity",
    "observation space maximum value is infinity",
)


@pytest.mark.parametrize("env_id", [ENV_ID, "motion_control_continuous_laser-v0"])
def test_check_env_passes_with_only_the_named_warnings(env_id, recwarn):
    from gymnasium.utils.env_checker import check_env

    env = gym.make(env_id, worlds=["world_0", "world_9"])
    check_env(env.unwrapped)
    unexpected = [str(w.message) for w in recwarn
                  if not any(text in str(w.message) for text in ALLOWED_WARNINGS)]
    assert not unexpected


def test_render_rgb_array_draws_a_frame(sixteen_worlds):
    env = MotionControlContinuousLaser(world_name="world_3", render_mode="rgb_array")
    env.reset(seed=1)
    first = env.render()
    for _ in range(5):
        env.step(np.float32([1.0, 0.5]))
    frame = env.render()
    assert frame.dtype == np.uint8
    assert frame.shape == (480, 480, 3)
    assert not np.array_equal(first, frame)  # the robot moved and the trajectory grew
    assert MotionControlContinuousLaser(world_name="world_3").render() is None


def test_an_infeasible_world_fails_at_reset_naming_world_and_constraint():
    env = MotionControlContinuousLaser(world_name="barn/world_0", task_max_tries=1000)
    with pytest.raises(TaskSamplingError, match=r"barn/world_0\.world: task: .*8 m <= \|start - "
                       r"goal\| <= 11 m.*BARN.*task_min_distance"):
        env.reset(seed=0)
    # the same world with its own, smaller task is fine
    small = MotionControlContinuousLaser(world_name="barn/world_0", task_min_distance=2.0,
                                         task_max_distance=4.0, task_clearance=0.3)
    _, info = small.reset(seed=0)
    assert 2.0 <= math.dist(info["start"][:2], info["goal"][:2]) <= 4.0


def test_a_backend_must_follow_the_protocol():
    with pytest.raises(ConfigError, match="backend: expected 'sim', 'ros' or a Backend, got 3"):
        MotionControlContinuousLaser(backend=3)


def test_pinned_start_and_goal_skip_the_random_draw():
    # barn/world_0 admits no 8-11 m random task; a pinned episode needs none
    env = MotionControlContinuousLaser(world_name="barn/world_0")
    _, info = env.reset(seed=0, options={"start": (-2.0, 3.0, 1.57), "goal": (-2.0, 13.0, 0.0)})
    assert info["goal_position"] == (0.0, 10.0)
