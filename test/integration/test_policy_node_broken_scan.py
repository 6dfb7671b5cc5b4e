"""The policy node given a real driver's scan (+inf and NaN for no echo, -inf) commands what the
actor gives for the mapped observation (+inf/NaN -> laser_clip, -inf -> 0): no NaN reaches it.

The test itself is the robot (wall time, as on a Jackal); the actor is a random network that reads
every beam, so a NaN anywhere in its input would come out as a NaN command.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import rospy
from fake_robot import FakeRobot
from geometry_msgs.msg import Twist
from rosutil import wait_until
from std_msgs.msg import String

from ros_jackal_ext.envs.env_config import EnvConfig
from ros_jackal_ext.envs.observation import build_observation
from ros_jackal_ext.rl_algos.serialize import load_policy
from ros_jackal_ext.sim.geometry import Pose2D

pytestmark = pytest.mark.ros


def test_policy_node_maps_inf_and_nan_before_the_network(launch, tiny_policy):
    rng = np.random.default_rng(16)
    ranges = rng.uniform(0.3, 8.0, 720).astype(np.float32)
    pick = rng.permutation(720)
    ranges[pick[:40]] = np.inf
    ranges[pick[40:80]] = np.nan
    ranges[pick[80:100]] = -np.inf
    pose, goal = Pose2D(1.0, -0.5, 0.4), Pose2D(6.0, 2.0, 0.0)
    statuses: list[str] = []
    commands: list[Twist] = []
    rospy.Subscriber("/policy_node/status", String, lambda m: statuses.append(m.data))
    rospy.Subscriber("/cmd_vel", Twist, commands.append)
    launch("policy.launch", model=tiny_policy, use_sim_time="false")
    assert wait_until(lambda: statuses[:1] == ["idle"], 60.0), statuses
    with FakeRobot(ranges, pose, 0.1) as robot:  # a 10 Hz source of the same broken scan
        robot.send_goal(goal)
        assert wait_until(lambda: "navigating" in statuses and len(commands) >= 3, 30.0), \
            statuses
    sent = [(c.linear.x, c.angular.z) for c in commands]
    assert all(math.isfinite(v) and math.isfinite(w) for v, w in sent)
    # The first command after a goal carries the last action (0, 0).
    policy = load_policy(tiny_policy)
    config = EnvConfig()
    obs = build_observation(config, ranges, pose, goal.x - pose.x, goal.y - pose.y, 0.0, 0.0)
    assert np.isfinite(obs).all()
    mapped = np.where(np.isnan(ranges) | (ranges == np.inf), config.laser_clip,
                      np.where(ranges == -np.inf, 0.0, ranges)).astype(np.float32)
    np.testing.assert_array_equal(
        obs, build_observation(config, mapped, pose, goal.x - pose.x, goal.y - pose.y, 0, 0))
    expected = np.clip(policy(obs), [config.min_v, config.min_w], [config.max_v, config.max_w])
    assert sent[0] == pytest.approx(tuple(float(a) for a in expected), abs=1e-5)
