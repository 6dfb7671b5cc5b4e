"""The real-time sim node with ~domain_randomization: a rehearsal robot publishes noisy scans."""

from __future__ import annotations

import threading

import numpy as np
import pytest
import rospy
from rosutil import wait_for_service
from std_srvs.srv import Empty

from ros_jackal_ext.ros import conversions as conv
from ros_jackal_ext.sim.geometry import Pose2D
from ros_jackal_ext.sim.lidar import cast_scan
from ros_jackal_ext.sim.simulator import Simulator

pytestmark = pytest.mark.ros


def _scans(count: int) -> np.ndarray:
    got: list[np.ndarray] = []
    done = threading.Event()

    def store(msg):
        if len(got) < count:
            got.append(np.asarray(msg.ranges, dtype=np.float32))
        if len(got) >= count:
            done.set()
    sub = rospy.Subscriber("/front/scan", conv.NumpyLaserScan, store, queue_size=100)
    assert done.wait(30.0), f"{len(got)} of {count} scans"
    sub.unregister()
    return np.stack(got)


def test_rehearsal_imperfections_reach_the_published_scan(launch):
    launch("sim.launch", world="world_3", x=0.0, y=3.0, yaw=0.0,
           domain_randomization="lidar.dropout=0.3", randomization_seed=4)
    wait_for_service("/gazebo/reset_world")
    scans = _scans(40)
    assert np.isinf(scans).mean() == pytest.approx(0.3, abs=0.02)  # 28,800 beams
    # The kept beams are the exact cast: dropout is the only imperfection asked for.
    sim = Simulator.from_file("world_3")
    exact = cast_scan(sim.compiled_world, Pose2D(0.0, 3.0, 0.0), sim.lidar)
    kept = np.isfinite(scans)
    np.testing.assert_array_equal(scans[kept], np.broadcast_to(exact.astype(np.float32),
                                                               scans.shape)[kept])
    rospy.ServiceProxy("/gazebo/reset_world", Empty)()  # a new draw, the same dropout rate
    assert np.isinf(_scans(20)).mean() == pytest.approx(0.3, abs=0.03)
