"""ROS-free checks of the sim node's odom convention and its checks of what clients send."""

from __future__ import annotations

import math

import pytest
from geometry_msgs.msg import Pose, Quaternion, Twist

from ros_jackal_ext.errors import RosJackalExtError
from ros_jackal_ext.ros import conversions as conv
from ros_jackal_ext.sim.geometry import Pose2D


def test_barn_goal_in_odom_after_the_teleport_is_the_worlds_goal():
    """the-barn-challenge: spawn (0, 0, 0), teleport to (-2.25, 3, 1.57), goal (0, 10) in odom."""
    frame = conv.OdomFrame()
    frame.start(Pose2D(0.0, 0.0, 0.0))
    start = Pose2D(-2.25, 3.0, 1.57)
    frame.teleport(Pose2D(0.0, 0.0, 0.0), start)
    assert frame.to_odom(start) == (0.0, 0.0, 1.57)  # the wheels did not move; the IMU turned
    assert frame.to_world(Pose2D(0.0, 10.0, 0.0))[:2] == pytest.approx((-2.25, 13.0))
    # a client that teleported reads the same frame off the odometry it then sees
    assert conv.OdomFrame.seen_at(start, frame.to_odom(start)) == frame


def test_odometry_goes_on_from_where_it_was_across_teleports():
    frame = conv.OdomFrame()
    frame.start(Pose2D(1.0, 2.0, 0.5))  # odom starts where the robot starts
    assert frame.to_odom(Pose2D(1.0, 2.0, 0.5)) == (0.0, 0.0, 0.5)
    driven = Pose2D(3.0, 2.5, 0.1)
    frame.teleport(driven, Pose2D(-4.0, 7.0, 2.0))
    assert frame.to_odom(Pose2D(-4.0, 7.0, 2.0))[:2] == pytest.approx((2.0, 0.5))


@pytest.mark.parametrize(("pose", "field"), [
    (Pose2D(1e300, 1e300, 0.0), "pose.position.x"),
    (Pose2D(0.0, math.nan, 0.0), "pose.position.y"),
    (Pose2D(10_000.5, 0.0, 0.0), "pose.position.x"),
])
def test_requested_poses_must_be_finite_and_within_10_km(pose, field):
    with pytest.raises(RosJackalExtError, match=rf"SetModelState: {field}: expected a finite"):
        conv.requested_pose(conv.pose_msg(pose), where="SetModelState")


@pytest.mark.parametrize("q", [(0.0, 0.0, 0.0, 0.0), (0.0, 0.0, 1.0, 1.0),
                               (0.0, 0.0, math.nan, 1.0), (0.0, 0.0, 0.0, math.inf)])
def test_requested_orientations_must_be_rotations(q):
    pose = Pose()
    pose.orientation = Quaternion(*q)
    with pytest.raises(RosJackalExtError, match=r"pose.orientation: expected a unit quaternion"):
        conv.requested_pose(pose, where="SetModelState")


def test_a_nearly_unit_quaternion_is_normalised_and_a_unit_one_keeps_its_bits():
    pose = Pose()
    pose.orientation = Quaternion(0.0, 0.0, 0.707, 0.707)  # hand-typed, |q| = 0.99985
    assert conv.requested_pose(pose, "t").yaw == pytest.approx(math.pi / 2, abs=1e-12)
    exact = conv.pose_msg(Pose2D(1.5, -2.0, 0.3))
    assert conv.requested_pose(exact, "t") == conv.pose2d_from_msg(exact)


def test_a_twist_is_finite_only_when_every_component_is():
    assert conv.twist_is_finite(conv.twist_msg(1.0, -2.0))
    for axis in ("linear", "angular"):
        for component in "xyz":
            for bad in (math.nan, math.inf, -math.inf):
                msg = Twist()
                setattr(getattr(msg, axis), component, bad)
                assert not conv.twist_is_finite(msg)
