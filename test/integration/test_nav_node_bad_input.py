"""The nav node given what it cannot use: it says why in one line and keeps serving.

A ``~policy`` that does not exist and a ``~planner`` that does not exist leave the node up,
aborting every goal with the reason; a scan full of NaN and inf drives the planner and the
recovery's DWA without a non-finite command. The test is the robot (wall time, FakeRobot).
"""

from __future__ import annotations

import math
import threading

import numpy as np
import pytest
import rospy
from fake_robot import FakeRobot
from geometry_msgs.msg import Twist
from rosutil import stop, wait_until

from ros_jackal_ext.ros import conversions as conv
from ros_jackal_ext.sim.geometry import Pose2D

actionlib = pytest.importorskip("actionlib")
move_base_msgs = pytest.importorskip("move_base_msgs.msg")
from actionlib_msgs.msg import GoalStatus  # noqa: E402  (after the skip)

pytestmark = pytest.mark.ros


def _client():
    client = actionlib.SimpleActionClient("/move_base", move_base_msgs.MoveBaseAction)
    assert client.wait_for_server(rospy.Duration(60.0))
    return client


def _goal(x: float, y: float) -> object:
    goal = move_base_msgs.MoveBaseGoal()
    goal.target_pose.header.frame_id = "odom"
    goal.target_pose.pose = conv.pose_msg(Pose2D(x, y, 0.0))
    return goal


@pytest.mark.parametrize(("args", "reason"), [
    ({"model": "no_such_model"}, "expected a shipped model name"),
    ({"model": "dwa", "planner": "astar"},
     "--planner: expected one of none, global, recovery, got 'astar'"),
])
def test_a_bad_model_or_planner_aborts_every_goal_with_the_reason(launch, args, reason):
    proc = launch("nav.launch", use_sim_time="false", **args)
    try:
        client = _client()
        for _ in range(2):  # the node keeps serving
            client.send_goal(_goal(1.0, 0.0))
            assert client.wait_for_result(rospy.Duration(10.0))
            assert client.get_state() == GoalStatus.ABORTED
            assert reason in client.get_goal_status_text()
        assert proc.poll() is None
    finally:
        stop(proc)


def test_nan_and_inf_ranges_drive_the_recovery_with_finite_commands(launch):
    rng = np.random.default_rng(4)
    ranges = rng.uniform(0.4, 8.0, 720).astype(np.float32)
    pick = rng.permutation(720)
    ranges[pick[:60]], ranges[pick[60:120]], ranges[pick[120:140]] = np.inf, np.nan, -np.inf
    commands: list[Twist] = []
    rospy.Subscriber("/cmd_vel", Twist, commands.append)
    # the robot never moves: after the 5 s window the recovery's DWA drives on the planner's
    # local goal, mapped and planned from the broken scan
    proc = launch("nav.launch", model="dwa", planner="recovery", use_sim_time="false")
    try:
        client = _client()
        with FakeRobot(ranges, Pose2D(0.0, 0.0, 0.0), 0.1):
            client.send_goal(_goal(6.0, 2.0))
            assert wait_until(lambda: len(commands) >= 40, 60.0)  # past the 5 s window
            threading.Event().wait(0.5)
            assert client.get_state() == GoalStatus.ACTIVE, client.get_goal_status_text()
            client.cancel_goal()
            assert client.wait_for_result(rospy.Duration(10.0))
        assert client.get_state() == GoalStatus.PREEMPTED
        assert all(math.isfinite(c.linear.x) and math.isfinite(c.angular.z) for c in commands)
        assert proc.poll() is None
    finally:
        stop(proc)
