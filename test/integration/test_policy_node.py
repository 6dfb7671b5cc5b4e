"""bringup.launch: the policy node drives the real-time sim to a 2D Nav Goal through its actor."""

from __future__ import annotations

import math
import threading

import pytest
import rospy
from geometry_msgs.msg import PoseStamped
from goto_policy import write_goto_policy
from rosutil import wait_for_service, wait_until
from std_msgs.msg import String
from visualization_msgs.msg import Marker

from ros_jackal_ext.ros import conversions as conv
from ros_jackal_ext.ros import msgs
from ros_jackal_ext.sim.geometry import Pose2D

pytestmark = pytest.mark.ros


@pytest.fixture(scope="module")
def nodes(launch, tmp_path_factory):
    policy = write_goto_policy(tmp_path_factory.mktemp("policy") / "goto.safetensors")
    # bringup.launch = sim.launch (real time) + policy.launch (+ RViz, off on a headless CI)
    launch("bringup.launch", world="world_3", x=0.0, y=3.0, yaw=0.0, model=policy, rviz="false")
    wait_for_service("/gazebo/get_model_state")
    statuses: list[str] = []
    rospy.Subscriber("/policy_node/status", String, lambda m: statuses.append(m.data))
    assert wait_until(lambda: statuses == ["idle"], 60.0), statuses
    return statuses


def test_policy_node_reaches_a_goal_and_stops(nodes):
    statuses = nodes
    markers: list[Marker] = []
    rospy.Subscriber("/policy_node/goal_marker", Marker, markers.append)
    goal_pub = rospy.Publisher("/move_base_simple/goal", PoseStamped, queue_size=1, latch=True)
    goal = PoseStamped()
    goal.header.frame_id = "odom"
    # behind-left of the start, in the open: the world's (-1.5, 4.2), odom starting at the spawn
    goal.pose = conv.pose_msg(Pose2D(-1.5, 1.2, 0.0))
    goal_pub.publish(goal)
    assert wait_until(lambda: "reached" in statuses, 60.0), statuses
    assert statuses[:3] == ["idle", "navigating", "reached"]
    assert markers
    assert markers[-1].pose.position.y == pytest.approx(1.2)
    get = rospy.ServiceProxy("/gazebo/get_model_state", msgs.GetModelState)
    # The node stopped the robot: it comes to rest (accel limits) within the success radius.
    assert wait_until(lambda: get("jackal", "").twist.linear.x == 0.0, 10.0)
    state = get("jackal", "")
    assert math.hypot(state.pose.position.x + 1.5, state.pose.position.y - 4.2) < 0.6
    threading.Event().wait(0.5)
    assert get("jackal", "").pose.position.x == state.pose.position.x  # no more commands
    goal_pub.unregister()  # a latched goal would reach the next module's policy node
