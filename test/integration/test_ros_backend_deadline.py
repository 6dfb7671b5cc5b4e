"""A hung sim node (SIGSTOP) makes the ROS backend raise within its deadline, never hang."""

from __future__ import annotations

import os
import signal
import time

import pytest
from rosutil import descendants, service_pid, wait_for_service, wait_until

from ros_jackal_ext.errors import SimulatorError
from ros_jackal_ext.ros.ros_backend import RosBackend
from ros_jackal_ext.sim.geometry import Pose2D

pytestmark = pytest.mark.ros


@pytest.mark.timeout(180)
def test_a_stopped_sim_node_is_a_simulator_error_within_the_deadline(launch) -> None:
    proc = launch("sim.launch", world="world_3", realtime="false", lockstep_period=0.2)
    wait_for_service("/gazebo/unpause_physics")
    # The master may still name an earlier module's node for a moment: stop the one that serves.
    assert wait_until(lambda: service_pid("/gazebo/unpause_physics") in descendants(proc.pid),
                      30.0), "the launched sim node never became /gazebo/unpause_physics' provider"
    backend = RosBackend(mode="connect", timeout_s=2.0)
    stopped = [proc.pid, *descendants(proc.pid)]
    try:
        backend.load_world("world_3")
        backend.reset(Pose2D(0.0, 3.0, 0.0))
        backend.step(0.5, 0.0, 0.2)  # healthy first
        for pid in stopped:
            os.kill(pid, signal.SIGSTOP)
        started = time.monotonic()
        with pytest.raises(SimulatorError, match=r"/gazebo/unpause_physics: expected an answer "
                                                 r"within 2 s, got none"):
            backend.step(0.5, 0.0, 0.2)
        assert time.monotonic() - started < 4.0
        started = time.monotonic()
        with pytest.raises(SimulatorError, match="/gazebo/pause_physics: expected an answer"):
            backend.reset(Pose2D(0.0, 3.0, 0.0))
        assert time.monotonic() - started < 4.0
    finally:
        for pid in stopped:
            os.kill(pid, signal.SIGCONT)
        backend.close()
