"""The real-time sim node through roslaunch: topics, TF, Gazebo's services, the command timeout."""

from __future__ import annotations

import math
import os
import subprocess
import threading

import numpy as np
import pytest
import rospy
import tf2_ros
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from rosutil import wait_for_service, wait_until
from sensor_msgs.msg import LaserScan
from std_srvs.srv import Empty

from ros_jackal_ext.ros import conversions as conv
from ros_jackal_ext.ros import msgs
from ros_jackal_ext.sim.geometry import Pose2D
from ros_jackal_ext.sim.lidar import LidarConfig
from ros_jackal_ext.sim.simulator import Simulator

pytestmark = pytest.mark.ros


@pytest.fixture(scope="module")
def node(launch):
    launch("sim.launch", world="world_3", x=0.0, y=3.0, yaw=0.0)
    wait_for_service("/gazebo/get_model_state")
    return "/sim_node"


def collect(topic: str, kind: type, count: int, timeout: float = 20.0) -> list:
    got: list = []
    done = threading.Event()

    def store(msg):
        if len(got) < count:
            got.append(msg)
        if len(got) >= count:
            done.set()
    sub = rospy.Subscriber(topic, kind, store, queue_size=100)
    assert done.wait(timeout), f"{topic}: {len(got)} of {count} messages"
    sub.unregister()
    return got


def model_pose() -> tuple[Pose2D, float, float]:
    get = rospy.ServiceProxy("/gazebo/get_model_state", msgs.GetModelState)
    answer = get("jackal", "world")
    assert answer.success
    return conv.pose2d_from_msg(answer.pose), answer.twist.linear.x, answer.header.stamp.to_sec()


def test_topic_types(node):
    topics = dict(rospy.get_published_topics())
    assert topics["/front/scan"] == "sensor_msgs/LaserScan"
    assert topics["/odometry/filtered"] == "nav_msgs/Odometry"
    assert topics["/tf"] == "tf2_msgs/TFMessage"
    assert topics["/tf_static"] == "tf2_msgs/TFMessage"
    assert topics["/collision"] == "std_msgs/Bool"
    assert topics["/clock"] == "rosgraph_msgs/Clock"
    assert rospy.get_param("/use_sim_time") is True


def test_scan_is_truthful_and_50_hz_in_sim_time(node):
    scans = collect("/front/scan", LaserScan, 20)
    lidar = LidarConfig()
    scan = scans[-1]
    assert scan.header.frame_id == "front_laser"
    assert len(scan.ranges) == 720
    assert scan.angle_min == pytest.approx(lidar.angle_min, abs=1e-6)
    assert scan.angle_max == pytest.approx(lidar.angle_max, abs=1e-6)
    assert scan.angle_min + 719 * scan.angle_increment == pytest.approx(scan.angle_max, abs=1e-5)
    assert (scan.range_min, scan.range_max) == pytest.approx((0.1, 30.0))
    stamps = np.array([conv.stamp_ns(s.header.stamp) for s in scans])
    assert set(np.diff(stamps)) == {20_000_000}  # every tick, 0.02 s apart on /clock
    # The ranges are the simulator's at the true pose (odom starts at the spawn, not the world's
    # origin: test_sim_node_odom.py).
    odom = collect("/odometry/filtered", Odometry, 1)[0]
    sim = Simulator.from_file("world_3")
    sim.set_pose(model_pose()[0])
    assert odom.twist.twist.linear.x == 0.0
    np.testing.assert_allclose(collect("/front/scan", LaserScan, 1)[0].ranges, sim.scan(),
                               atol=1e-5)


def test_odometry_and_clock_rates(node):
    odoms = collect("/odometry/filtered", Odometry, 10)
    assert set(np.diff([conv.stamp_ns(o.header.stamp) for o in odoms])) == {20_000_000}
    assert (odoms[0].header.frame_id, odoms[0].child_frame_id) == ("odom", "base_link")
    # /clock through rostopic, another process: this one's rospy may already hold a /clock
    # subscription of its own (use_sim_time), registered with an earlier test's master.
    echo = subprocess.run(["rostopic", "echo", "-n", "10", "-p", "/clock"], capture_output=True,
                          text=True, timeout=60, check=True, env={**os.environ,
                          "PATH": f"/usr/bin:{os.environ['PATH']}"})
    clocks = [int(line.split(",")[1]) for line in echo.stdout.splitlines()[1:]]
    assert len(clocks) == 10
    assert set(np.diff(clocks)) == {20_000_000}


def test_tf_tree(node):
    buffer = tf2_ros.Buffer()
    listener = tf2_ros.TransformListener(buffer)
    assert wait_until(lambda: buffer.can_transform("odom", "front_laser", rospy.Time(0)), 20.0)
    laser = buffer.lookup_transform("base_link", "front_laser", rospy.Time(0)).transform
    assert (laser.translation.x, laser.translation.y) == pytest.approx((0.12, 0.0))
    pose, _, _ = model_pose()
    world = buffer.lookup_transform("world", "front_laser", rospy.Time(0)).transform
    assert world.translation.x == pytest.approx(pose.x + 0.12 * math.cos(pose.yaw), abs=1e-6)
    assert world.translation.y == pytest.approx(pose.y + 0.12 * math.sin(pose.yaw), abs=1e-6)
    frames = buffer.all_frames_as_string()
    assert all(f"Frame {name}" in frames for name in ("base_link", "front_laser", "world"))
    del listener


def test_services_teleport_reset_and_pause(node):
    set_state = rospy.ServiceProxy("/gazebo/set_model_state", msgs.SetModelState)
    target = Pose2D(0.5, 3.5, 1.0)
    answer = set_state(msgs.ModelState("jackal", conv.pose_msg(target), Twist(), "world"))
    assert answer.success
    pose, v, _ = model_pose()
    assert (pose.x, pose.y, pose.yaw, v) == pytest.approx((*target, 0.0))
    assert not set_state(msgs.ModelState("husky", conv.pose_msg(target), Twist(), "")).success
    assert not rospy.ServiceProxy("/gazebo/get_model_state", msgs.GetModelState)(
        "husky", "").success
    rospy.ServiceProxy("/gazebo/reset_world", Empty)()
    pose, _, t_reset = model_pose()
    assert tuple(pose) == pytest.approx((0.0, 3.0, 0.0))  # the spawn pose of the launch args
    rospy.ServiceProxy("/gazebo/pause_physics", Empty)()
    _, _, t1 = model_pose()
    threading.Event().wait(0.3)  # 15 ticks of wall time pass ...
    _, _, t2 = model_pose()
    assert t2 == t1 >= t_reset  # ... but no sim time, and the clock never went back
    rospy.ServiceProxy("/gazebo/unpause_physics", Empty)()
    assert wait_until(lambda: model_pose()[2] > t2, 10.0)


def test_stale_command_is_dropped_after_cmd_timeout(node):
    """One 1 m/s command: the robot accelerates (20 m/s^2), holds it for 0.25 s, then brakes."""
    rospy.ServiceProxy("/gazebo/reset_world", Empty)()
    start, _, _ = model_pose()
    pub = rospy.Publisher("/jackal_velocity_controller/cmd_vel", Twist, queue_size=1)
    assert wait_until(lambda: pub.get_num_connections() > 0, 10.0)
    pub.publish(conv.twist_msg(1.0, 0.0))
    assert wait_until(lambda: model_pose()[1] > 0.5, 10.0)  # it moves ...
    assert wait_until(lambda: model_pose()[1] == 0.0, 10.0)  # ... and stops by itself
    end, _, _ = model_pose()
    # 0.05 s ramp up + 0.20 s at 1 m/s + 0.05 s ramp down = 0.25 m, whatever the wall timing.
    assert end.x - start.x == pytest.approx(0.25, abs=1e-6)
    assert end.y == pytest.approx(start.y, abs=1e-9)
    pub.unregister()
