"""Moving obstacles over real ROS: model_states, actors, scenarios, markers, set_model_state.

A lock-step sim node (roslaunch on the session's roscore) runs a world with one ``<actor>``; the
ROS backend's episodes, with a scenario of moving obstacles, must equal the in-process ones.
"""

from __future__ import annotations

import threading

import numpy as np
import pytest
import rospy
from rosutil import wait_for_service
from visualization_msgs.msg import Marker, MarkerArray

from ros_jackal_ext.envs.backends import SimBackend
from ros_jackal_ext.ros import conversions as conv
from ros_jackal_ext.ros import msgs
from ros_jackal_ext.ros.ros_backend import RosBackend
from ros_jackal_ext.sim.geometry import Box, DynamicObstacle, Pose2D, World
from ros_jackal_ext.sim.scenario import Scenario
from ros_jackal_ext.sim.sdf import save_world

pytestmark = pytest.mark.ros

ACTOR = DynamicObstacle("walker", radius=0.3, height=1.5, motion="waypoints",
                        waypoints=((0.0, 2.0, -3.0, 0.0), (6.0, 2.0, 3.0, 0.0)), loop=True)
SCENARIO = Scenario(dynamic_obstacles=(
    DynamicObstacle("ball_a", radius=0.35, motion="bounce", x=1.5, y=1.0, speed=1.2,
                    heading=2.5),
    DynamicObstacle("ball_b", radius=0.25, motion="random_walk", x=-2.0, y=-2.0, speed=0.8,
                    heading=0.3, turn_rate=1.5, seed=9),
    DynamicObstacle("crate", shape="box", size_x=0.6, size_y=0.4, motion="waypoints",
                    waypoints=((0.0, 0.0, 3.0, 0.0), (2.0, 0.8, 3.0, 1.0)), loop=False,
                    windows=((1.0, 100.0),)),
))


@pytest.fixture(scope="module")
def world_file(tmp_path_factory):
    walls = (Box("n", 0.0, 4.1, 0.0, 8.4, 0.2), Box("s", 0.0, -4.1, 0.0, 8.4, 0.2),
             Box("e", 4.1, 0.0, 0.0, 0.2, 8.4), Box("w", -4.1, 0.0, 0.0, 0.2, 8.4))
    path = tmp_path_factory.mktemp("dynworld") / "moving.world"
    save_world(World("moving", boxes=walls, actors=(ACTOR,)), path)
    return path


@pytest.fixture(scope="module")
def backend(launch, world_file):
    launch("sim.launch", world=str(world_file), realtime="false", lockstep_period=0.2)
    wait_for_service("/gazebo/unpause_physics")
    backend = RosBackend(mode="connect")
    backend.load_world(str(world_file))
    yield backend
    backend.close()


def _latest(topic: str, kind: type, trigger, timeout: float = 10.0):
    got: list = []
    done = threading.Event()

    def store(msg):
        got.append(msg)
        done.set()
    sub = rospy.Subscriber(topic, kind, store, queue_size=10)
    try:
        for _ in range(50):  # until the subscription is connected and a message came
            trigger()
            if done.wait(0.2):
                break
        assert done.wait(timeout), topic
    finally:
        sub.unregister()
    return got[-1]


def test_model_states_is_gazebos_type(backend):
    topics = dict(rospy.get_published_topics())
    assert topics["/gazebo/model_states"].endswith("/ModelStates")
    assert topics["/collision_dynamic"] == "std_msgs/Bool"
    assert msgs.ModelStates._md5sum == "48c080191eb15c41858319b4d8a609c2"  # gazebo_msgs'


def test_episodes_with_moving_obstacles_equal_the_in_process_ones(backend, world_file):
    sim = SimBackend()
    sim.load_world(str(world_file))
    rng = np.random.default_rng(4)
    dynamic_contacts = 0
    for start in (Pose2D(-3.0, 0.0, 0.0), Pose2D(0.0, -3.0, 1.57)):
        ros_t, sim_t = backend.reset(start, SCENARIO), sim.reset(start, SCENARIO)
        np.testing.assert_array_equal(ros_t.scan, sim_t.scan)
        for _ in range(40):
            v, w = rng.uniform([-0.5, -2.0], [1.5, 2.0])
            ros_t, sim_t = backend.step(v, w, 0.2), sim.step(v, w, 0.2)
            np.testing.assert_array_equal(ros_t.scan, sim_t.scan)
            assert (ros_t.pose.x, ros_t.pose.y) == (sim_t.pose.x, sim_t.pose.y)
            assert ros_t.collision_count == sim_t.collision_count
            assert ros_t.dynamic_collision == sim_t.dynamic_collision
            assert ros_t.dynamic_collision_count == sim_t.dynamic_collision_count
            dynamic_contacts = max(dynamic_contacts, ros_t.dynamic_collision_count)
            ros_states = {s.name: s for s in backend.dynamic_states()}
            for s in sim.dynamic_states():
                r = ros_states[s.name]
                assert r.present == s.present
                if s.present:  # model_states lists the present ones, at float64 precision
                    assert (r.x, r.y) == pytest.approx((s.x, s.y), abs=1e-9)
                    assert (r.vx, r.vy) == pytest.approx((s.vx, s.vy), abs=1e-9)
        assert set(ros_states) == {"walker", "ball_a", "ball_b", "crate"}
    assert dynamic_contacts > 0  # the first episode is hit by moving obstacles
    # without a scenario only the world's actor is left
    backend.reset(Pose2D(-3.0, 0.0, 0.0))
    backend.step(0.0, 0.0, 0.2)
    assert {s.name for s in backend.dynamic_states()} == {"walker"}


def test_the_actor_follows_its_trajectory_on_model_states(backend):
    backend.reset(Pose2D(-3.0, 0.0, 0.0))
    for k in range(1, 13):
        backend.step(0.0, 0.0, 0.2)
        walker = next(s for s in backend.dynamic_states() if s.name == "walker")
        assert (walker.x, walker.y) == pytest.approx((2.0, -3.0 + 0.2 * k), abs=1e-9)
    msg = backend._latest.models  # the raw /gazebo/model_states the backend received
    assert msg.name[0] == "jackal"
    k = list(msg.name).index("walker")
    assert msg.pose[k].position.z == pytest.approx(0.75)  # the centre: half its height
    assert msg.twist[k].linear.y == pytest.approx(1.0)  # world frame, 6 m in 6 s


def test_set_model_state_moves_an_obstacle(backend):
    backend.reset(Pose2D(-3.0, 0.0, 0.0), SCENARIO)
    move = rospy.ServiceProxy("/gazebo/set_model_state", msgs.SetModelState)
    state = msgs.ModelState("ball_a", conv.pose_msg(Pose2D(-1.0, 3.0, 0.0)), conv.twist_msg(
        0.0, 0.0), "world")
    assert move(state).success
    backend.step(0.0, 0.0, 0.2)
    ball = next(s for s in backend.dynamic_states() if s.name == "ball_a")
    assert abs(ball.x + 1.0) <= 1.2 * 0.2 + 1e-9  # moved there, then on at 1.2 m/s
    assert abs(ball.y - 3.0) <= 1.2 * 0.2 + 1e-9
    unknown = msgs.ModelState("nobody", conv.pose_msg(Pose2D(0.0, 0.0, 0.0)),
                              conv.twist_msg(0.0, 0.0), "world")
    assert not move(unknown).success


def test_dynamic_markers_show_the_present_obstacles(backend):
    backend.reset(Pose2D(-3.0, 0.0, 0.0), SCENARIO)
    markers = _latest("/sim_node/dynamic_markers", MarkerArray,
                      lambda: backend.step(0.0, 0.0, 0.2))
    bodies = [m for m in markers.markers if m.ns == "dynamic_obstacles"]
    arrows = [m for m in markers.markers if m.ns == "dynamic_velocity"]
    present = [s for s in backend.dynamic_states() if s.present]
    assert len(bodies) == len(arrows) == len(present)
    assert {m.type for m in bodies} == ({Marker.CYLINDER, Marker.CUBE} if any(
        s.shape == "box" for s in present) else {Marker.CYLINDER})
