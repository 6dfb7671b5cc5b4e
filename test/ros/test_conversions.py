"""ROS-free checks of the adapters: stamps, yaw and scans."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ros_jackal_ext.ros import conversions as conv
from ros_jackal_ext.sim.geometry import Pose2D
from ros_jackal_ext.sim.lidar import LidarConfig


def test_stamps_round_to_the_nearest_nanosecond():
    assert (conv.stamp(0.4).secs, conv.stamp(0.4).nsecs) == (0, 400_000_000)
    t = sum([0.2] * 7)  # 1.4000000000000001
    assert conv.stamp_ns(conv.stamp(t)) == 1_400_000_000
    assert conv.stamp_ns(conv.stamp(12.345678901)) == 12_345_678_901


@pytest.mark.parametrize("yaw", [0.0, 0.3, -2.0, 3.1, -math.pi])
def test_yaw_survives_a_quaternion_to_rounding(yaw):
    pose = conv.pose2d_from_msg(conv.pose_msg(Pose2D(1.5, -2.25, yaw)))
    assert pose[:2] == (1.5, -2.25)
    assert math.remainder(pose.yaw - yaw, 2 * math.pi) == pytest.approx(0.0, abs=1e-12)


def test_scan_message_carries_exact_float32_ranges_and_geometry():
    lidar = LidarConfig()
    ranges = np.random.default_rng(0).uniform(0.1, 30.0, 720).astype(np.float32)
    msg = conv.scan_message(ranges, lidar, 1.0, 0.2)
    np.testing.assert_array_equal(np.asarray(msg.ranges, dtype=np.float32), ranges)
    assert (msg.header.frame_id, msg.range_min, msg.range_max) == ("front_laser", 0.1, 30.0)
    assert msg.angle_min + 719 * msg.angle_increment == pytest.approx(msg.angle_max)
