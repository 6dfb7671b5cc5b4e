"""The policy node acts at the rate its actor was trained at: 1 / the file's time_step.

A 10 Hz actor (time_step 0.1 s) launched with policy.launch's default rate must command every
0.1 s, not at the 5 Hz of the actors before the field. The test is the robot (wall time).
"""

from __future__ import annotations

import time

import numpy as np
import pytest
import rospy
from fake_robot import FakeRobot
from geometry_msgs.msg import Twist
from rosutil import wait_until
from std_msgs.msg import String

from ros_jackal_ext.sim.geometry import Pose2D

pytestmark = pytest.mark.ros


def test_policy_node_runs_at_the_policy_files_rate(launch, random_policy):
    actor_file = random_policy(hidden=16, time_step=0.1)
    statuses: list[str] = []
    stamps: list[float] = []
    rospy.Subscriber("/policy_node/status", String, lambda m: statuses.append(m.data))
    # receipt on the wall clock: the node runs on wall time, while this process's rospy clock may
    # be sim time (an earlier module's launch set /use_sim_time before this process started)
    rospy.Subscriber("/cmd_vel", Twist, lambda _m: stamps.append(time.monotonic()))
    launch("policy.launch", model=actor_file, use_sim_time="false")
    assert wait_until(lambda: statuses[:1] == ["idle"], 60.0), statuses
    # a 40 Hz source of a scan and a fixed pose, faster than the node; a far goal keeps it going
    with FakeRobot(np.full(720, 4.0, dtype=np.float32), Pose2D(0.0, 0.0, 0.0), 0.025) as robot:
        robot.send_goal(Pose2D(50.0, 0.0, 0.0))
        assert wait_until(lambda: len(stamps) >= 21, 30.0), statuses
    assert statuses[-1] == "navigating"
    # rospy.Timer keeps its period on average: 20 intervals span about 2 s at 10 Hz, 4 s at 5 Hz
    assert np.median(np.diff(stamps[1:21])) == pytest.approx(0.1, abs=0.03)
