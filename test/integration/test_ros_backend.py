"""The env over ROS against a lock-step sim node: exact timing and the in-process episode."""

from __future__ import annotations

import threading

import gymnasium
import numpy as np
import pytest
import rospy
from nav_msgs.msg import Odometry
from rosutil import wait_for_service, wait_until
from std_srvs.srv import Empty

from ros_jackal_ext.envs.backends import SimBackend
from ros_jackal_ext.errors import ConfigError, SimulatorError
from ros_jackal_ext.ros import conversions as conv
from ros_jackal_ext.ros import msgs
from ros_jackal_ext.ros.ros_backend import RosBackend
from ros_jackal_ext.sim.geometry import Pose2D

pytestmark = pytest.mark.ros
ENV_ID = "ros_jackal_ext/MotionControlContinuousLaser-v0"


@pytest.fixture(scope="module")
def lockstep_node(launch):
    launch("sim.launch", world="world_3", realtime="false", lockstep_period=0.2)
    wait_for_service("/gazebo/unpause_physics")


@pytest.fixture(scope="module")
def backend(lockstep_node):
    backend = RosBackend(mode="connect")
    yield backend
    backend.close()


def test_lockstep_advances_exactly_one_time_step(backend):
    backend.load_world("world_3")
    first = backend.reset(Pose2D(0.0, 3.0, 0.0))
    assert first.time == 0.0
    assert not first.collided
    assert first.collision_count == 0
    times = [backend.step(0.5, 0.1, 0.2).time for _ in range(25)]
    np.testing.assert_allclose(np.diff([0.0, *times]), 0.2, atol=1e-9)
    # The node paused itself after each period: sim time stands still between steps.
    get_state = rospy.ServiceProxy("/gazebo/get_model_state", msgs.GetModelState)
    stamp = get_state("jackal", "world").header.stamp
    threading.Event().wait(0.3)
    assert get_state("jackal", "world").header.stamp == stamp


def test_backend_transitions_match_in_process(backend):
    sim = SimBackend()
    rng = np.random.default_rng(3)
    for start in (Pose2D(0.0, 3.0, 0.3), Pose2D(-1.0, 3.0, -2.0)):
        ros_t, sim_t = backend.reset(start), (sim.load_world("world_3"), sim.reset(start))[1]
        for _ in range(60):
            np.testing.assert_array_equal(ros_t.scan, sim_t.scan)
            assert ros_t.pose[:2] == sim_t.pose[:2]
            assert ros_t.pose.yaw == pytest.approx(sim_t.pose.yaw, abs=1e-12)
            assert (ros_t.collided, ros_t.collision_count) == (sim_t.collided,
                                                               sim_t.collision_count)
            assert ros_t.time == pytest.approx(sim_t.time, abs=1e-6)
            v, w = rng.uniform(-1.0, 2.0), rng.uniform(-3.14, 3.14)
            ros_t, sim_t = backend.step(v, w, 0.2), sim.step(v, w, 0.2)


def test_env_episode_is_the_in_process_episode(backend):
    kwargs = {"world_name": "world_3", "max_step": 150}
    ros_env = gymnasium.make(ENV_ID, backend=backend, **kwargs)
    sim_env = gymnasium.make(ENV_ID, **kwargs)
    for seed in (1, 2):
        ros_obs, ros_info = ros_env.reset(seed=seed)
        sim_obs, sim_info = sim_env.reset(seed=seed)
        actions = np.random.default_rng(seed)
        steps, done = 0, False
        while not done:
            np.testing.assert_allclose(ros_obs, sim_obs, atol=1e-6)
            assert ros_info["collision"] == sim_info["collision"]
            assert ros_info["pose"][:2] == sim_info["pose"][:2]
            action = actions.uniform(ros_env.action_space.low, ros_env.action_space.high)
            ros_obs, ros_r, ros_term, ros_trunc, ros_info = ros_env.step(action)
            sim_obs, sim_r, sim_term, sim_trunc, sim_info = sim_env.step(action)
            assert ros_r == pytest.approx(sim_r, abs=1e-9)
            assert (ros_term, ros_trunc, ros_info["success"]) == (sim_term, sim_trunc,
                                                                sim_info["success"])
            done, steps = ros_term or ros_trunc, steps + 1
        assert steps > 1
    ros_env.close()  # the backend belongs to the fixture: the env must not close it
    sim_env.close()


def test_world_switch_through_load_world(backend):
    world = backend.load_world("world_5")
    assert rospy.get_param("/sim_node/world_path").endswith("world_5.world")
    sim = SimBackend()
    assert sim.load_world("world_5") == world
    start = Pose2D(0.0, 0.0, 0.0)
    np.testing.assert_array_equal(backend.reset(start).scan, sim.reset(start).scan)
    backend.load_world("world_3")


def test_time_step_must_match_the_lockstep_period(backend):
    backend.reset(Pose2D(0.0, 3.0, 0.0))
    with pytest.raises(SimulatorError, match=r"time_step: expected the lock-step sim node's "
                       r"~lockstep_period \(0.2 s\), got 0.1"):
        backend.step(0.0, 0.0, 0.1)


def test_bad_options_are_config_errors():
    with pytest.raises(ConfigError, match=r"ros_options: pose_sorce: unknown key \(did you mean "
                       r"'pose_source'\?\)"):
        RosBackend(pose_sorce="odometry")


def test_lockstep_period_without_a_fresh_command_times_it_out(backend):
    """No /cmd_vel before an unpause: after ~cmd_wait the old command holds until it is 0.25 s
    old (0.05 s into the period), then the robot brakes under the acceleration limits."""
    start = Pose2D(0.0, 3.0, 0.0)
    backend.load_world("world_3")
    stamp = backend.reset(start).time
    backend.step(1.0, 0.0, 0.2)
    odoms: list = []
    got = threading.Event()

    def store(msg):
        odoms.append(msg)
        got.set()
    sub = rospy.Subscriber("/odometry/filtered", Odometry, store)
    assert wait_until(lambda: sub.get_num_connections() > 0, 10.0)
    rospy.ServiceProxy("/gazebo/unpause_physics", Empty)()
    assert got.wait(20.0)
    sub.unregister()
    sim = SimBackend()
    sim.load_world("world_3")
    sim.reset(start)
    sim.step(1.0, 0.0, 0.2)
    sim.step(1.0, 0.0, 0.05)
    expected = sim.step(0.0, 0.0, 0.15)
    # the period's end (the node paused itself): the true pose, odom starting elsewhere
    get_state = rospy.ServiceProxy("/gazebo/get_model_state", msgs.GetModelState)
    pose = conv.pose2d_from_msg(get_state("jackal", "world").pose)
    # The 0.05 s window is cmd_time + 0.25 - now on the node's clock: exact up to rounding.
    assert pose[:2] == pytest.approx(expected.pose[:2], abs=1e-9)
    assert odoms[0].twist.twist.linear.x == sim.simulator.velocity[0] == pytest.approx(0.0)
    assert stamp == 0.0
