"""``analyze``: rows in the path file's order (like ``evaluate``), not the bags' name order."""

import csv

import numpy as np
import pytest

from ros_jackal_ext.bags.recorder import BagRecorder
from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.evaluation.evaluate import analyze_bags
from ros_jackal_ext.sim.geometry import Pose2D

PATHS = """world: race
paths:
  - {name: path_2, start: [2.0, -8.5, 0.0], goal: [3.0, -8.5], optimal_distance: 1.0}
  - {name: path_10, start: [-5.0, -1.25, 0.0], goal: [-4.0, -1.25], optimal_distance: 1.0}
"""


def _bag(path, start):
    """A short straight run from ``start`` (x, y) towards +x, 1 m/s for 1.2 s."""
    with BagRecorder(path) as bag:
        bag.goal(1.0, start[0] + 1.0, start[1])
        for k in range(7):
            pose = Pose2D(start[0] + 0.2 * k, start[1], 0.0)
            bag.state(1.0 + 0.2 * k, pose, (1.0, 0.0), np.full(720, 30.0), False)


@pytest.fixture(scope="module")
def bags(tmp_path_factory):
    root = tmp_path_factory.mktemp("order")
    for name, start in (("path_10-run0", (-5.0, -1.25)), ("path_2-run1", (2.0, -8.5)),
                        ("path_2-run0", (2.0, -8.5))):
        _bag(root / f"{name}.bag", start)
    (root / "paths.yaml").write_text(PATHS)
    return root


def _order(directory):
    with (directory / "results.csv").open() as handle:
        return [(r["path"], r["run"]) for r in csv.DictReader(handle)]


def test_rows_follow_the_paths_file_then_the_run(bags, tmp_path):
    by_name = sorted(bags.glob("*.bag"))  # path_10-run0, path_2-run0, path_2-run1
    analyze_bags(by_name, tmp_path / "out", paths_file=bags / "paths.yaml")
    assert _order(tmp_path / "out") == [("path_2", "0"), ("path_2", "1"), ("path_10", "0")]


def test_without_a_paths_file_names_sort_by_their_numbers(bags, tmp_path):
    analyze_bags(sorted(bags.glob("*.bag")), tmp_path / "out", paths_file=None, world="race")
    assert _order(tmp_path / "out") == [("path_2", "0"), ("path_2", "1"), ("path_10", "0")]
    listed = (tmp_path / "out" / "paths.yaml").read_text()
    assert listed.index("path_2") < listed.index("path_10")


def test_a_bag_of_an_unknown_path_is_named(bags, tmp_path):
    stray = tmp_path / "elsewhere-run0.bag"
    _bag(stray, (2.0, -8.5))
    with pytest.raises(ConfigError, match=r"elsewhere-run0\.bag: name: expected a path named"):
        analyze_bags([stray], tmp_path / "out", paths_file=bags / "paths.yaml")
