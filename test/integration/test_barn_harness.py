"""The BARN Challenge's harness against our stack: jackal_helper's launches, run.py's protocol.

``barn_harness.py`` (beside this file) is our own client doing what the challenge's ``run.py``
does, through ``barn_challenge/jackal_helper``'s ``gazebo_launch.launch`` (the sim node) and
``move_base_DWA.launch`` (nav_node, barn+dwa with the recovery). Its success and metric must be
those of ``ros_jackal_ext barn --model barn+dwa --planner recovery`` on the same worlds.

Asserted: jackal_helper is where run.py looks, each run at real_time_factor 10 finishes with a
run.py status scored by run.py's formulas, and agrees with barn's: the paced sim holds the clock
for nav_node's ~45 ms of wall compute per period (docs/barn_challenge.md, "Agreement").
"""

from __future__ import annotations

import csv
import json
import math
import os
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any

import pytest
from barn_harness import GOAL, HELPER, nav_metric, optimal_time
from rosutil import DEVEL_SETUP, REPO, ros_env

SHARED = Path(os.environ.get("ROS_JACKAL_EXT_SHARED") or REPO.parent / "shared")
WORLDS = SHARED / "reference_worlds" / "barn_challenge"
IDS = (0, 18, 42)
"""Three worlds of the ten in docs/barn_challenge.md's comparison."""
SEED = 0


def _includes(launch_file: Path) -> dict[str, dict[str, str]]:
    """Each included file's name -> the args it is given."""
    root = ET.parse(launch_file).getroot()
    return {Path(inc.attrib["file"]).name: {a.attrib["name"]: a.attrib["value"]
                                             for a in inc.findall("arg")}
            for inc in root.iter("include")}


def _args(launch_file: Path) -> dict[str, str | None]:
    """The launch file's declared args -> their defaults."""
    return {a.attrib["name"]: a.attrib.get("default")
            for a in ET.parse(launch_file).getroot().findall("arg")}


def test_jackal_helper_is_where_run_py_looks_and_includes_our_launches() -> None:
    rospkg = pytest.importorskip("rospkg")
    found = Path(rospkg.RosPack([str(HELPER.parent)]).get_path("jackal_helper"))
    assert found == HELPER
    gazebo = found / "launch" / "gazebo_launch.launch"  # run.py: base_path/launch/...
    nav = found / ".." / "jackal_helper" / "launch" / "move_base_DWA.launch"  # base_path/../...
    declared = _args(gazebo)
    assert {"world_name", "gui"} <= declared.keys()  # what run.py passes
    sim = _includes(gazebo)["sim.launch"]
    passed = {name: declared[value.removeprefix("$(arg ").removesuffix(")")]
              for name, value in sim.items()}
    assert (passed["x"], passed["y"], passed["yaw"], passed["real_time_factor"]) == (
        "-2.25", "3", "1.57", "10")
    assert sim["world_name"] == "$(arg world_name)"
    assert (_args(nav)["model"], _args(nav)["planner"]) == ("barn+dwa", "recovery")
    assert set(_includes(nav)) == {"nav.launch"}


@pytest.fixture(scope="module")
def worlds() -> Path:
    if not WORLDS.is_dir():
        pytest.skip(f"no BARN Challenge worlds at {WORLDS} (../shared/reference_worlds)")
    return WORLDS


@pytest.fixture(scope="module")
def barn(worlds: Path, tmp_path_factory: pytest.TempPathFactory) -> dict[int, dict[str, str]]:
    """``ros_jackal_ext barn --model barn+dwa --planner recovery`` on IDS: results.csv rows."""
    out = tmp_path_factory.mktemp("barn") / "out"
    cli = Path(sys.executable).with_name("ros_jackal_ext")
    subprocess.run([str(cli), "barn", "--model", "barn+dwa", "--planner", "recovery",
                    "--worlds", str(worlds), "--ids", ",".join(map(str, IDS)),
                    "--seed", str(SEED), "--out", str(out)],
                   check=True, timeout=600, capture_output=True)
    with (out / "results.csv").open() as file:
        return {int(row["world_idx"]): row for row in csv.DictReader(file)}


def _harness(idx: int, worlds: Path, uri: str, rtf: float) -> dict[str, Any]:
    """One run of barn_harness.py in its own process (its own rospy, on sim time, as run.py)."""
    script = Path(__file__).with_name("barn_harness.py")
    done = subprocess.run(
        ["bash", "-c", f"source {DEVEL_SETUP} && exec {sys.executable} {script} "
                       f"--worlds {worlds} --world_idx {idx} --real-time-factor {rtf}"],
        env=ros_env(uri), capture_output=True, text=True, timeout=300, check=False)
    assert done.returncode == 0, done.stderr[-3000:]
    result: dict[str, Any] = json.loads(done.stdout.strip().splitlines()[-1])
    return result


def _assert_agree(run: dict[str, Any], row: dict[str, str]) -> None:
    assert run["success"] == (row["success"] == "yes"), (run, row["status"], row["time"])
    assert abs(run["metric"] - float(row["metric"])) <= 0.05, (run, row["metric"])
    assert abs(run["metric_4x"] - float(row["barn_metric_4x"])) <= 0.05, (run, row["time"])


@pytest.fixture(scope="module")
def harness(worlds: Path, ros_master: str) -> dict[int, dict[str, Any]]:
    """One harness run per world of IDS at real_time_factor 10, jackal_helper's default."""
    return {idx: _harness(idx, worlds, ros_master, 10.0) for idx in IDS}


@pytest.mark.ros
@pytest.mark.slow
@pytest.mark.shared
@pytest.mark.parametrize("idx", IDS)
def test_the_harness_finishes_every_run_and_scores_it_as_run_py(
        idx: int, harness: dict[int, dict[str, Any]], worlds: Path) -> None:
    run = harness[idx]
    assert run["status"] in {"succeeded", "collided", "timeout"}
    assert run["wall_s"] > run["startup_s"] > 0.0
    t_opt = optimal_time(worlds / "path_files" / f"path_{idx}.npy")
    for key, lower in (("metric", 2.0), ("metric_4x", 4.0)):
        assert run[key] == nav_metric(run["success"], run["time"], t_opt, lower)
    if run["success"]:  # the goal (0, 10) in odom was the world point (-2.25, 13)
        assert math.dist(run["final"], GOAL) <= 1.0


@pytest.mark.ros
@pytest.mark.slow
@pytest.mark.shared
@pytest.mark.parametrize("idx", IDS)
def test_the_harness_gives_barns_outcome(idx: int, harness: dict[int, dict[str, Any]],
                                         barn: dict[int, dict[str, str]]) -> None:
    _assert_agree(harness[idx], barn[idx])
