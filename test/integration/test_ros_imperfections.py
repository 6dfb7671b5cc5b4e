"""Imperfections over ROS: the sim node publishes the noisy scan and the drifting odometry, and the
ROS backend gives the in-process transitions and episodes with noise on, for the same seed."""

from __future__ import annotations

import gymnasium
import numpy as np
import pytest
import rospy
from rosutil import wait_for_service

from ros_jackal_ext.envs.backends import SimBackend
from ros_jackal_ext.ros import conversions as conv
from ros_jackal_ext.ros import msgs
from ros_jackal_ext.ros.ros_backend import RosBackend
from ros_jackal_ext.sim.geometry import Pose2D
from ros_jackal_ext.sim.randomization import parse_randomization
from ros_jackal_ext.sim.scenario import Scenario

pytestmark = pytest.mark.ros
ENV_ID = "ros_jackal_ext/MotionControlContinuousLaser-v0"
HARSH_NAN = {"preset": "harsh", "lidar": {"dropout": 0.1, "dropout_nan": 0.5}}
"""Every model on at once: NaN and +inf dropouts, latency, lag, jitter, a held scan, drift."""


@pytest.fixture(scope="module")
def backend(launch):
    launch("sim.launch", world="world_3", realtime="false", lockstep_period=0.2)
    wait_for_service("/gazebo/unpause_physics")
    backend = RosBackend(mode="connect")
    backend.load_world("world_3")
    yield backend
    backend.close()


def _scenario(seed: int) -> Scenario:
    imp = parse_randomization(HARSH_NAN).draw(np.random.default_rng(seed))
    assert imp.odometry_drifts
    assert imp.timing.jitter > 0.0
    return Scenario(imperfections=imp)


def test_transitions_match_in_process_with_every_imperfection_on(backend):
    sim = SimBackend()
    sim.load_world("world_3")
    rng = np.random.default_rng(7)
    saw_nan = saw_inf = False
    for seed, start in ((1, Pose2D(0.0, 3.0, 0.3)), (2, Pose2D(-1.0, 3.0, -2.0))):
        scenario = _scenario(seed)
        ros_t, sim_t = backend.reset(start, scenario), sim.reset(start, scenario)
        for _ in range(40):
            np.testing.assert_array_equal(ros_t.scan, sim_t.scan)  # NaN where NaN
            saw_nan |= bool(np.isnan(sim_t.scan).any())
            saw_inf |= bool(np.isinf(sim_t.scan).any())
            assert ros_t.pose[:2] == sim_t.pose[:2]
            assert ros_t.pose.yaw == pytest.approx(sim_t.pose.yaw, abs=1e-12)
            assert ros_t.odometry is not None
            assert sim_t.odometry is not None
            # The belief crosses odom (shifted to the spawn and back): the last bits of x, y.
            assert ros_t.odometry[:2] == pytest.approx(sim_t.odometry[:2], abs=1e-12)
            assert ros_t.odometry.yaw == pytest.approx(sim_t.odometry.yaw, abs=1e-12)
            assert (ros_t.collided, ros_t.collision_count) == (sim_t.collided,
                                                               sim_t.collision_count)
            assert ros_t.time == pytest.approx(sim_t.time, abs=1e-6)
            v, w = rng.uniform(-1.0, 2.0), rng.uniform(-3.14, 3.14)
            ros_t, sim_t = backend.step(v, w, 0.2), sim.step(v, w, 0.2)
        # The jitter shows in the node's stamps: not every period lasted 0.2 s.
        assert abs(ros_t.time - 40 * 0.2) > 1e-4
    assert saw_nan
    assert saw_inf


def test_published_odometry_drifts_while_model_state_stays_true(backend):
    start = Pose2D(0.0, 3.0, 0.0)
    backend.reset(start, _scenario(3))
    for _ in range(25):
        last = backend.step(1.0, 0.0, 0.2)
    get = rospy.ServiceProxy("/gazebo/get_model_state", msgs.GetModelState)
    truth = conv.pose2d_from_msg(get("jackal", "world").pose)
    assert truth[:2] == last.pose[:2]
    assert last.odometry is not None
    gap = np.hypot(last.odometry.x - truth.x, last.odometry.y - truth.y)
    assert gap > 1e-3
    # A teleport without imperfections restores the perfect robot: odometry is the truth again.
    clean = backend.reset(start)
    assert clean.odometry is None
    assert clean.pose[:2] == start[:2]
    assert np.isfinite(clean.scan).all()


def test_env_episode_with_randomization_is_the_in_process_episode(backend):
    kwargs = {"world_name": "world_3", "max_step": 80, "max_collision": 100,
              "domain_randomization": HARSH_NAN}
    ros_env = gymnasium.make(ENV_ID, backend=backend, **kwargs)
    sim_env = gymnasium.make(ENV_ID, **kwargs)
    for seed in (5, 6):
        ros_obs, ros_info = ros_env.reset(seed=seed)
        sim_obs, sim_info = sim_env.reset(seed=seed)
        assert ros_env.unwrapped.imperfections == sim_env.unwrapped.imperfections
        actions = np.random.default_rng(seed)
        done = False
        while not done:
            assert np.isfinite(ros_obs).all()
            np.testing.assert_allclose(ros_obs, sim_obs, atol=1e-6)
            assert ros_info["pose"][:2] == sim_info["pose"][:2]
            action = actions.uniform(ros_env.action_space.low, ros_env.action_space.high)
            ros_obs, ros_r, ros_term, ros_trunc, ros_info = ros_env.step(action)
            sim_obs, sim_r, sim_term, sim_trunc, sim_info = sim_env.step(action)
            assert ros_r == pytest.approx(sim_r, abs=1e-9)
            assert (ros_term, ros_trunc) == (sim_term, sim_trunc)
            done = ros_term or ros_trunc
    ros_env.close()
    sim_env.close()
