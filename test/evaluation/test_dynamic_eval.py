"""Evaluation with moving obstacles: seeded path files, the collision split, bags and analyze."""

from __future__ import annotations

import csv
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

from ros_jackal_ext.bags.reader import read_bag
from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.evaluation.evaluate import EvalSettings, analyze_bags, evaluate
from ros_jackal_ext.evaluation.path_sets import format_paths, load_paths

ROS_ENV = {**os.environ, "PATH": "/usr/bin:" + os.environ.get("PATH", "")}
PATHS = """world: race  # default world
dynamic_obstacles: {count: 25, radius: [0.3, 0.5], speed: [0.8, 1.2], motion: bounce}
paths:
  - {name: p4, start: [5.0, -8.5, 1.571], goal: [5.0, -5.3], optimal_distance: 18.227,
     seed: 11}
  - {name: p5, start: [5.0, -8.5, 1.571], goal: [5.0, -5.3], optimal_distance: 18.227,
     seed: 12, dynamic_obstacles: {count: 30, radius: 0.5, speed: 1.5, motion: random_walk}}
"""


@pytest.fixture(scope="module")
def recorded(tmp_path_factory, tiny_policy):
    root = tmp_path_factory.mktemp("dyn")
    paths = root / "paths.yaml"
    paths.write_text(PATHS)
    records = evaluate(EvalSettings(tiny_policy, paths, root / "live", runs=2,
                                    record_bags=root / "bags"))
    return root, paths, records


def test_path_files_carry_dynamic_obstacles_and_seeds(tmp_path: Path):
    file = tmp_path / "p.yaml"
    file.write_text(PATHS)
    loaded = load_paths(file)
    p4, p5 = loaded.paths
    assert p4.dynamic_obstacles is not None
    assert p4.dynamic_obstacles.count == (25, 25)
    assert p5.dynamic_obstacles is not None
    assert p5.dynamic_obstacles.motion == ("random_walk",)
    assert (p4.seed, p5.seed) == (11, 12)
    again = tmp_path / "again.yaml"
    again.write_text(format_paths(loaded))
    back = load_paths(again)  # format_paths writes what load_paths reads (numbers rounded)
    assert back.dynamic_obstacles == loaded.dynamic_obstacles
    assert [(p.dynamic_obstacles, p.seed) for p in back.paths] == \
        [(p.dynamic_obstacles, p.seed) for p in loaded.paths]


def test_bad_dynamic_obstacles_in_a_path_file_name_the_file_and_key(tmp_path: Path):
    file = tmp_path / "bad.yaml"
    file.write_text(PATHS.replace("speed: 1.5", "speed: -1.5"))
    with pytest.raises(ConfigError, match=rf"{file}: paths\[1\].dynamic_obstacles.speed: "):
        load_paths(file)


def test_results_split_the_collisions_and_runs_are_seeded(recorded, tmp_path, tiny_policy):
    root, paths, records = recorded
    rows = list(csv.DictReader((root / "live" / "results.csv").open()))
    assert len(rows) == 4
    for row in rows:
        assert int(row["collisions_static"]) + int(row["collisions_dynamic"]) == \
            int(row["collisions"])
    assert sum(int(r["collisions_dynamic"]) for r in rows) > 0  # fast crowds do hit it
    markdown = (root / "live" / "results.md").read_text()
    assert "| Average Collisions, moving obstacles | " in markdown
    for r in records:  # every moving obstacle has a track (figures), and it moved
        assert r.tracks
        assert all(np.ptp(xy, axis=0).max() > 0.1 for xy in r.tracks.values())
    again = evaluate(EvalSettings(tiny_policy, paths, tmp_path / "again", runs=2))
    for a, b in zip(records, again, strict=True):
        assert np.array_equal(a.samples.poses, b.samples.poses)


def test_bags_hold_the_model_states_and_analyze_equals_the_live_run(recorded, tmp_path):
    root, paths, _ = recorded
    bag = root / "bags" / "p4-run0.bag"
    info = subprocess.run(["/usr/bin/rosbag", "info", str(bag)], env=ROS_ENV, check=True,
                          capture_output=True, text=True).stdout
    assert any("/gazebo/model_states" in line and "gazebo_msgs/ModelStates" in line
               for line in info.splitlines())
    run = read_bag(bag)
    assert run.tracks is not None
    assert len(run.tracks) == 25
    assert run.dynamic is not None
    assert run.dynamic.shape == run.collided.shape
    bags = sorted((root / "bags").glob("*.bag"))
    analyze_bags(bags, tmp_path / "an", paths_file=paths)
    live = list(csv.DictReader((root / "live" / "results.csv").open()))
    back = list(csv.DictReader((tmp_path / "an" / "results.csv").open()))
    for row in live + back:
        row.pop("return")
    assert live == back
    assert (tmp_path / "an" / "p4.png").is_file()


def test_the_md5sum_of_model_states_is_gazebos(recorded):
    """gazebo_msgs/ModelStates (gazebo_ros_pkgs noetic): 48c080191eb15c41858319b4d8a609c2."""
    root, _, _ = recorded
    script = ("import sys, rosbag\n"
              "b = rosbag.Bag(sys.argv[1])\n"
              "for c in b._connections.values():\n"
              "    if c.topic == '/gazebo/model_states': print(c.md5sum)\n")
    out = subprocess.run(["/usr/bin/python3", "-c", script, str(root / "bags" / "p4-run0.bag")],
                         env=ROS_ENV, check=True, capture_output=True, text=True).stdout.split()
    assert out == ["48c080191eb15c41858319b4d8a609c2"]
