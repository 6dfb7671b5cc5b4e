"""``analyze`` on a bag that ``rosbag record`` took from the sim node (as one would from Gazebo)."""

from __future__ import annotations

import csv
import subprocess
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "integration"))
from rosutil import DEVEL_SETUP, free_port, ros_env, start, stop, wait_until

from ros_jackal_ext.evaluation.evaluate import analyze_bags

pytestmark = pytest.mark.ros
TOPICS = "/odometry/filtered /collision /front/scan /tf /cmd_vel /move_base_simple/goal"
GOAL = ("{header: {frame_id: odom}, pose: {position: {x: -0.5, y: -0.2}, "
        "orientation: {w: 1.0}}}")


def run(command: str, uri: str, timeout: float) -> None:
    subprocess.run(["bash", "-c", f"source {DEVEL_SETUP} && {command}"], env=ros_env(uri),
                   check=True, timeout=timeout, capture_output=True)


def test_analyze_reads_rosbag_record_of_the_sim_node(tmp_path):
    if not DEVEL_SETUP.is_file():
        pytest.skip("catkin workspace not built (run ./setup.sh)")
    uri = f"http://localhost:{free_port()}"
    core = subprocess.Popen(["roscore", "-p", uri.rsplit(":", 1)[1]], env=ros_env(uri),
                            start_new_session=True, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    procs = [core]
    try:
        import rosgraph

        assert wait_until(lambda: rosgraph.is_master_online(uri), 30.0)
        procs.append(start("roslaunch ros_jackal_ext sim.launch world:=race x:=-5.0 y:=-1.25",
                           uri))
        run("rostopic echo -n 1 /odometry/filtered", uri, 90)  # the node is up and publishing
        bag = tmp_path / "recorded.bag"
        recorder = start(f"rosbag record -O {bag} {TOPICS}", uri)
        procs.append(recorder)
        assert wait_until(lambda: Path(f"{bag}.active").exists(), 30.0)
        run(f"rostopic pub -1 /move_base_simple/goal geometry_msgs/PoseStamped '{GOAL}'", uri, 30)
        # drive forward along the corridor for a while (wall time; the sim runs at 1x). Slowly
        # and for long: on a loaded machine rostopic may take seconds to start publishing, and
        # 12 s at 0.2 m/s still stays inside the 3 m the corridor leaves clear.
        run("timeout 12 rostopic pub -r 10 /cmd_vel geometry_msgs/Twist "
            "'{linear: {x: 0.2}}' || true", uri, 40)
        stop(recorder)
        procs.remove(recorder)
        assert bag.is_file()
    finally:
        for proc in reversed(procs):
            stop(proc)
    rows = analyze_bags([bag], tmp_path / "out", paths_file=None, world="race")
    (row,) = rows
    assert row["collisions"] == "0"
    assert row["reached"] == "no"
    assert 0.3 < float(row["distance_m"]) < 3.0  # driven at 0.2 m/s for a few seconds
    assert float(row["time_s"]) > 0.5
    listed = list(csv.DictReader((tmp_path / "out" / "results.csv").open()))
    assert listed[0]["path"] == "recorded"
    assert (tmp_path / "out" / "recorded.png").is_file()
    assert (tmp_path / "out" / "paths.yaml").stat().st_size > 0
