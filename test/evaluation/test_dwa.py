"""The DWA baseline and the DWA shield: window, objective and veto on hand-made scans, and
closed-loop driving."""

import math

import numpy as np
import pytest
import torch

from ros_jackal_ext.envs.backends import SimBackend
from ros_jackal_ext.envs.env_config import EnvConfig
from ros_jackal_ext.envs.observation import build_observation
from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.evaluation.path_sets import load_paths
from ros_jackal_ext.evaluation.runner import make_eval_env, run_path
from ros_jackal_ext.evaluation.score import ScoreConfig
from ros_jackal_ext.navigation.dwa import DwaPolicy, ShieldedPolicy, load_driver
from ros_jackal_ext.navigation.planner import PlannerConfig
from ros_jackal_ext.navigation.stack import NavigationStack
from ros_jackal_ext.rl_algos.nets import Actor, NetSizes
from ros_jackal_ext.rl_algos.serialize import Policy, load_policy, save_policy
from ros_jackal_ext.sim.geometry import Box, Pose2D, World
from ros_jackal_ext.sim.simulator import Simulator

CONFIG = EnvConfig()


def _obs(world: World, pose: Pose2D, goal: tuple[float, float], v: float = 0.0,
         w: float = 0.0) -> tuple[np.ndarray, Simulator]:
    sim = Simulator(world)
    sim.set_pose(pose)
    obs = build_observation(CONFIG, sim.scan(), pose, goal[0] - pose.x, goal[1] - pose.y, v, w)
    return obs, sim


def test_open_space_drives_straight_at_the_goal_at_full_speed():
    obs, _ = _obs(World("empty"), Pose2D(0.0, 0.0, 0.0), (6.0, 0.0))
    v, w = DwaPolicy()(obs)
    assert v == pytest.approx(CONFIG.max_v)
    assert abs(w) < 0.35  # the w grid's nearest sample to 0


@pytest.mark.parametrize("side", [1.0, -1.0])
def test_turns_towards_a_goal_beside_it(side):
    obs, _ = _obs(World("empty"), Pose2D(0.0, 0.0, 0.0), (0.5, 4.0 * side))
    _, w = DwaPolicy()(obs)
    assert w * side > 1.0


def test_never_commands_into_a_wall_ahead():
    wall = World("wall", boxes=(Box("wall", 1.2, 0.0, 0.0, 0.2, 6.0),))
    pose = Pose2D(0.0, 0.0, 0.0)
    obs, sim = _obs(wall, pose, (4.0, 0.0), v=1.5)
    v, w = DwaPolicy()(obs)
    for _ in range(6):  # the chosen twist held for 1.2 s does not touch (checked by the sim)
        assert not sim.step(float(v), float(w), 0.2).collided


def test_drives_a_barn_world_to_its_goal_without_a_contact():
    path = next(p for p in load_paths("barn_test").paths if p.name == "barn_20")
    score = ScoreConfig()
    env, tap = make_eval_env(SimBackend(), score)
    stack = NavigationStack(DwaPolicy(), env.config, PlannerConfig())
    record = run_path(env, tap, stack, path, 0, score, seed=0, success_radius=0.5)
    assert record.metrics.reached
    assert record.metrics.collisions == 0
    assert record.metrics.time_s < 20.0  # it drives at speed, not at a crawl


def test_load_driver_maps_the_reserved_name_and_loads_files_otherwise(tiny_policy):
    assert isinstance(load_driver("dwa"), DwaPolicy)
    policy = load_driver(tiny_policy)
    assert isinstance(policy, Policy)
    assert DwaPolicy.sizes.stack_frame == 1
    assert DwaPolicy.sizes.flat_obs_dim == 724
    assert math.isfinite(float(DwaPolicy()(np.zeros(724, dtype=np.float32))[0]))


def _full_ahead_policy() -> Policy:
    """A real actor whose output is tanh(bias) whatever it sees: v = max_v, w = 0."""
    actor = Actor(NetSizes(hidden=16))
    with torch.no_grad():
        actor.out.weight.zero_()
        actor.out.bias.copy_(torch.tensor([20.0, 0.0]))
    return Policy(actor, np.array([CONFIG.min_v, CONFIG.min_w], dtype=np.float32),
                  np.array([CONFIG.max_v, CONFIG.max_w], dtype=np.float32))


def test_shield_passes_safe_commands_and_replaces_colliding_ones():
    shield = ShieldedPolicy(_full_ahead_policy())
    open_obs, _ = _obs(World("empty"), Pose2D(0.0, 0.0, 0.0), (6.0, 0.0))
    np.testing.assert_allclose(shield(open_obs), [CONFIG.max_v, 0.0], atol=1e-5)
    assert shield.vetoes == 0
    wall = World("wall", boxes=(Box("wall", 1.2, 0.0, 0.0, 0.2, 6.0),))
    obs, sim = _obs(wall, Pose2D(0.0, 0.0, 0.0), (4.0, 0.0), v=1.5)
    v, w = shield(obs)  # full ahead would touch the wall within 0.6 s
    assert shield.vetoes == 1
    np.testing.assert_allclose([v, w], DwaPolicy()(obs))
    for _ in range(3):
        assert not sim.step(float(v), float(w), 0.2).collided


def test_load_driver_puts_a_named_policy_behind_the_shield(tmp_path):
    path = tmp_path / "ahead.safetensors"
    policy = _full_ahead_policy()
    save_policy(path, policy.actor, policy.action_low, policy.action_high, 0.1)
    shield = load_driver(f"{path}+dwa")
    assert isinstance(shield, ShieldedPolicy)
    assert shield.sizes == policy.sizes
    # a 10 Hz policy: the shield's window is what the robot can reach in its 0.1 s
    assert shield.time_step == shield.dwa.config.control_period == 0.1
    assert DwaPolicy().time_step == 0.2
    with pytest.raises(ConfigError, match=r"dwa\.control_period: expected the policy's period"):
        ShieldedPolicy(load_policy(path), DwaPolicy())


def _boxed_in() -> tuple[np.ndarray, Simulator]:
    """Facing a wall 0.1 m from the bumper: no forward arc and no turn in place clears 8 cm."""
    wall = World("wall", boxes=(Box("wall", 0.254 + 0.1 + 0.1, 0.0, 0.0, 0.2, 4.0),))
    return _obs(wall, Pose2D(0.0, 0.0, 0.0), (4.0, 0.0))


def test_boxed_in_it_stands_still_unless_told_to_move_and_then_backs_out():
    from ros_jackal_ext.navigation.dwa import DwaConfig

    obs, sim = _boxed_in()
    v, w = DwaPolicy()(obs)
    assert v == 0.0
    assert abs(w) < DwaConfig().min_turn  # the local minimum: standing still scores best
    moving = DwaPolicy(DwaConfig(reverse_v=0.5, standstill=False))
    v, w = moving(obs)
    assert -0.5 <= v < 0.0
    for _ in range(6):  # the reverse arc held 1.2 s does not touch
        assert not sim.step(float(v), float(w), 0.2).collided


def test_remembered_points_bound_the_arcs_as_the_scan_does():
    from ros_jackal_ext.navigation.dwa import DwaConfig

    obs, _ = _boxed_in()
    moving = DwaPolicy(DwaConfig(reverse_v=0.5, standstill=False))
    # a wall 0.35 m behind, outside the LiDAR's 270 degrees: only the map knows it
    behind = np.stack([np.full(81, -0.254 - 0.1), np.linspace(-2.0, 2.0, 81)], axis=1)
    v, w = moving(obs, behind)
    assert (v, w) == (0.0, 0.0)  # nothing that moves is admissible now: it stands
    assert moving(obs)[0] < 0.0  # without the memory it backs into the wall
