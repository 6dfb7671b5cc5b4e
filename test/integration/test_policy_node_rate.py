"""The policy node acts at the rate its actor was trained at: 1 / the file's time_step.

A 10 Hz actor (time_step 0.1 s) launched with policy.launch's default rate must command every
0.1 s, not at the 5 Hz of the actors before the field. The test is the robot (wall time).
"""

from __future__ import annotations

import threading

import numpy as np
import pytest
import rospy
import torch
from geometry_msgs.msg import PoseStamped, Twist
from nav_msgs.msg import Odometry
from rosutil import wait_until
from sensor_msgs.msg import LaserScan
from std_msgs.msg import String

from ros_jackal_ext.rl_algos import save_policy
from ros_jackal_ext.rl_algos.nets import Actor, NetSizes
from ros_jackal_ext.ros import conversions as conv
from ros_jackal_ext.sim.geometry import Pose2D
from ros_jackal_ext.sim.lidar import LidarConfig

pytestmark = pytest.mark.ros


def test_policy_node_runs_at_the_policy_files_rate(launch, tmp_path):
    torch.manual_seed(0)
    actor_file = tmp_path / "ten_hz.safetensors"
    save_policy(actor_file, Actor(NetSizes(hidden=16)), [-1.0, -3.14], [2.0, 3.14], 0.1)
    statuses: list[str] = []
    stamps: list[float] = []
    rospy.Subscriber("/policy_node/status", String, lambda m: statuses.append(m.data))
    rospy.Subscriber("/cmd_vel", Twist, lambda _m: stamps.append(rospy.get_time()))
    launch("policy.launch", model=actor_file, use_sim_time="false")
    assert wait_until(lambda: statuses[:1] == ["idle"], 60.0), statuses
    scan_pub = rospy.Publisher("/front/scan", LaserScan, queue_size=1)
    odom_pub = rospy.Publisher("/odometry/filtered", Odometry, queue_size=1)
    goal_pub = rospy.Publisher("/move_base_simple/goal", PoseStamped, queue_size=1, latch=True)
    stop = threading.Event()
    ranges = np.full(720, 4.0, dtype=np.float32)

    def robot() -> None:  # a 40 Hz source of a scan and a fixed pose, faster than the node
        while not stop.wait(0.025):
            odom_pub.publish(conv.odometry_message(Pose2D(0.0, 0.0, 0.0), (0.0, 0.0), 0.0))
            scan_pub.publish(conv.scan_message(ranges, LidarConfig(), 0.0, 0.025))
    assert wait_until(lambda: scan_pub.get_num_connections() > 0
                      and odom_pub.get_num_connections() > 0, 30.0)
    thread = threading.Thread(target=robot, daemon=True)
    thread.start()
    try:
        threading.Event().wait(0.5)
        message = PoseStamped()
        message.header.frame_id = "odom"
        message.pose = conv.pose_msg(Pose2D(50.0, 0.0, 0.0))  # far: it navigates throughout
        goal_pub.publish(message)
        assert wait_until(lambda: len(stamps) >= 21, 30.0), statuses
    finally:
        stop.set()
        thread.join(timeout=5.0)
    assert statuses[-1] == "navigating"
    # rospy.Timer keeps its period on average: 20 intervals span about 2 s at 10 Hz, 4 s at 5 Hz
    assert np.median(np.diff(stamps[1:21])) == pytest.approx(0.1, abs=0.03)
    goal_pub.unregister()  # a latched goal would reach the next module's policy node
    scan_pub.unregister()
    odom_pub.unregister()
