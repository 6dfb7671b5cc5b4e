"""``sim.launch real_time_factor:=N``: /clock runs N times the wall; a bad N is one error line."""

from __future__ import annotations

import subprocess
import threading
import time

import pytest
import rospy
from rosutil import DEVEL_SETUP, free_port, ros_env, wait_for_service

from ros_jackal_ext.ros import msgs

pytestmark = pytest.mark.ros


def sim_seconds() -> float:
    get = rospy.ServiceProxy("/gazebo/get_model_state", msgs.GetModelState)
    return get("jackal", "world").header.stamp.to_sec()


@pytest.mark.parametrize("factor", ["0", "-2", "nan", "1001"])
def test_a_bad_factor_is_one_error_line(ros_master, factor):
    """On a private master (roslaunch -p): the node must not take the session's name."""
    port = free_port()
    done = subprocess.run(
        ["bash", "-c", f"source {DEVEL_SETUP} && exec roslaunch -p {port} ros_jackal_ext "
         f"sim.launch real_time_factor:={factor}"], env=ros_env(f"http://localhost:{port}"),
        capture_output=True, text=True, timeout=120, check=False, start_new_session=True)
    errors = [line for line in (done.stdout + done.stderr).splitlines()
              if "real_time_factor" in line and "expected" in line]
    assert len(errors) == 1, done.stdout[-2000:]
    assert "real_time_factor: expected a " in errors[0]
    assert "float in (0, 1000]" in errors[0]


def test_factor_10_runs_the_clock_about_ten_times_the_wall(launch):
    launch("sim.launch", world="world_3", real_time_factor=10)
    wait_for_service("/gazebo/get_model_state")
    sim0, wall0 = sim_seconds(), time.monotonic()
    threading.Event().wait(3.0)
    ratio = (sim_seconds() - sim0) / (time.monotonic() - wall0)
    # Loose on purpose: a loaded machine may not keep 10x; 1x would be far below 5.
    assert 5.0 <= ratio <= 11.0
