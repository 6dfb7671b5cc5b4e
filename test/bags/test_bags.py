import csv
import os
import subprocess

import numpy as np
import pytest
from rosbags.rosbag1 import Writer

from ros_jackal_ext.bags.reader import read_bag
from ros_jackal_ext.bags.recorder import BagRecorder, typestore
from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.evaluation.evaluate import EvalSettings, analyze_bags, evaluate
from ros_jackal_ext.evaluation.score import RunSamples, measure
from ros_jackal_ext.sim.geometry import Pose2D

ROS_ENV = {**os.environ, "PATH": "/usr/bin:" + os.environ.get("PATH", "")}
PATHS = """world: race  # default world
paths:
  - {name: p4, start: [5.0, -8.5, 1.571], goal: [5.0, -5.3], optimal_distance: 18.227}
"""


@pytest.fixture(scope="module")
def recorded(tmp_path_factory, tiny_policy):
    """A live evaluation with the planner that recorded its bags."""
    root = tmp_path_factory.mktemp("bags")
    paths = root / "paths.yaml"
    paths.write_text(PATHS)
    evaluate(EvalSettings(tiny_policy, paths, root / "live", planner="global", runs=2,
                          record_bags=root / "bags"))
    return root, paths


def test_bags_pass_rosbag_info_and_check(recorded):
    root, _ = recorded
    bag = root / "bags" / "p4-run0.bag"
    info = subprocess.run(["/usr/bin/rosbag", "info", str(bag)], env=ROS_ENV, check=True,
                          capture_output=True, text=True).stdout
    for topic, kind in [("/front/scan", "sensor_msgs/LaserScan"),
                        ("/odometry/filtered", "nav_msgs/Odometry"),
                        ("/cmd_vel", "geometry_msgs/Twist"), ("/collision", "std_msgs/Bool"),
                        ("/tf", "tf2_msgs/TFMessage"),
                        ("/move_base_simple/goal", "geometry_msgs/PoseStamped"),
                        ("/move_base/NavfnROS/plan", "nav_msgs/Path")]:
        assert any(topic in line and kind in line for line in info.splitlines()), topic
    check = subprocess.run(["/usr/bin/rosbag", "check", str(bag)], env=ROS_ENV, check=True,
                           capture_output=True, text=True).stdout
    assert "does not need any migrations" in check


def test_bags_open_with_python3_rosbag(recorded):
    root, _ = recorded
    script = (
        "import sys, rosbag\n"
        "b = rosbag.Bag(sys.argv[1])\n"
        "scan = next(m for _, m, _ in b.read_messages(topics=['/front/scan']))\n"
        "odom = next(m for _, m, _ in b.read_messages(topics=['/odometry/filtered']))\n"
        "print(len(scan.ranges), scan.header.frame_id, round(scan.angle_min, 5),\n"
        "      round(scan.angle_max, 5), scan.range_max, odom.header.frame_id,\n"
        "      odom.child_frame_id, odom.header.stamp.to_sec())\n")
    out = subprocess.run(["/usr/bin/python3", "-c", script, str(root / "bags" / "p4-run0.bag")],
                         env=ROS_ENV, check=True, capture_output=True, text=True).stdout.split()
    assert out[:7] == ["720", "front_laser", "-2.35619", "2.35619", "30.0", "odom", "base_link"]
    assert float(out[7]) > 0  # sim-time stamps, never 0


def test_analyze_equals_the_live_run(recorded, tmp_path):
    root, paths = recorded
    bags = sorted((root / "bags").glob("*.bag"))
    assert [b.name for b in bags] == ["p4-run0.bag", "p4-run1.bag"]
    analyze_bags(bags, tmp_path / "an", paths_file=paths)
    live = list(csv.DictReader((root / "live" / "results.csv").open()))
    again = list(csv.DictReader((tmp_path / "an" / "results.csv").open()))
    for row in live + again:
        row.pop("return")  # a bag holds no rewards
    assert live == again
    assert (tmp_path / "an" / "p4.png").is_file()


def test_recorder_refuses_to_overwrite_and_renames_on_close(tmp_path):
    path = tmp_path / "r.bag"
    with BagRecorder(path) as bag:
        assert (tmp_path / "r.bag.active").is_file()
        assert not path.exists()
        bag.goal(1.0, 2.0, 0.0)
        bag.state(1.0, Pose2D(0, 0, 0), (0.0, 0.0), np.full(720, 30.0), False)
    assert path.is_file()
    assert not (tmp_path / "r.bag.active").exists()
    with pytest.raises(FileExistsError, match="refusing to overwrite"):
        BagRecorder(path).open()


def _gazebo_style_bag(path, nan_at=None):
    """What `rosbag record` of Gazebo gives: 50 Hz odometry, /collision only `true` at 1 kHz.

    ``nan_at``: the odometry message whose x is NaN (a broken localisation), if any.
    """
    store = typestore()
    t = store.types
    with Writer(path) as writer:
        odom = writer.add_connection("/odometry/filtered", "nav_msgs/msg/Odometry",
                                     typestore=store)
        coll = writer.add_connection("/collision", "std_msgs/msg/Bool", typestore=store)
        for k in range(301):  # 6 s, x = 1 m/s * time
            ns = 10_000_000_000 + k * 20_000_000
            header = t["std_msgs/msg/Header"](k, t["builtin_interfaces/msg/Time"](
                ns // 10**9, ns % 10**9), "odom")
            x = float("nan") if k == nan_at else k * 0.02
            pose = t["geometry_msgs/msg/Pose"](t["geometry_msgs/msg/Point"](x, 0.0, 0.0),
                                               t["geometry_msgs/msg/Quaternion"](0, 0, 0, 1))
            twist = t["geometry_msgs/msg/Twist"](t["geometry_msgs/msg/Vector3"](1, 0, 0),
                                                 t["geometry_msgs/msg/Vector3"](0, 0, 0))
            msg = t["nav_msgs/msg/Odometry"](
                header, "base_link", t["geometry_msgs/msg/PoseWithCovariance"](pose, np.zeros(36)),
                t["geometry_msgs/msg/TwistWithCovariance"](twist, np.zeros(36)))
            writer.write(odom, ns, store.serialize_ros1(msg, "nav_msgs/msg/Odometry"))
        true = store.serialize_ros1(t["std_msgs/msg/Bool"](True), "std_msgs/msg/Bool")
        for start_s, length_s in ((1.0, 0.3), (2.0, 0.1)):  # two contacts
            for ms in range(int(length_s * 1000)):
                writer.write(coll, 10_000_000_000 + int((start_s * 1000 + ms) * 1e6), true)


def test_reads_a_gazebo_style_recording(tmp_path):
    bag = tmp_path / "gazebo.bag"
    _gazebo_style_bag(bag)
    with pytest.raises(ConfigError, match="expected a goal message"):
        read_bag(bag)
    run = read_bag(bag, goal=(5.0, 0.0))
    assert run.poses.shape == (301, 3)
    assert run.times[0] == 0.0
    m = measure(RunSamples(run.times, run.poses, run.collided, run.goal), success_radius=0.5)
    assert m.collisions == 2
    assert m.reached
    assert m.time_s == pytest.approx(4.52)  # first sample within 0.5 m: x = 4.52
    assert m.distance == pytest.approx(4.52)


def test_a_nan_pose_is_an_error_naming_the_bag_and_the_message(tmp_path):
    bag = tmp_path / "nan.bag"
    _gazebo_style_bag(bag, nan_at=7)
    with pytest.raises(ConfigError, match=r"nan.bag: /odometry/filtered: expected finite poses, "
                                          r"got \[nan, 0.0, 0.0\] in odometry message 7"):
        read_bag(bag, goal=(5.0, 0.0))
    _gazebo_style_bag(tmp_path / "ok.bag")
    with pytest.raises(ConfigError, match=r"ok.bag: /move_base_simple/goal: expected a finite"):
        read_bag(tmp_path / "ok.bag", goal=(float("inf"), 0.0))


def test_unreadable_bag_is_named(tmp_path):
    junk = tmp_path / "junk.bag"
    junk.write_bytes(b"not a bag")
    with pytest.raises(ConfigError, match=r"junk.bag: expected a readable ROS 1 bag"):
        read_bag(junk, goal=(0.0, 0.0))
