import numpy as np
import pytest

from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.evaluation.path_sets import TestPath
from ros_jackal_ext.evaluation.results import read_csv, result_row, summary, write_csv
from ros_jackal_ext.evaluation.score import RunSamples, collision_starts, measure, preset


def test_collision_events_are_rising_edges_or_gaps():
    times = np.array([0.0, 0.2, 0.4, 0.6, 0.8, 1.0, 2.0, 2.2])
    hit = np.array([0, 1, 1, 0, 1, 1, 1, 0], dtype=bool)
    # 0.2 -> event, 0.4 same, 0.8 new (after a free sample), 1.0 same, 2.0 new (1 s gap)
    np.testing.assert_array_equal(collision_starts(times, hit, gap_s=0.5), [1, 4, 6])


def test_measure_cuts_at_arrival():
    times = np.arange(6) * 0.2
    poses = np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0], [2.9, 0, 0], [2, 0, 0.0]])
    m = measure(RunSamples(times, poses, np.zeros(6, bool), (3.0, 0.0)), success_radius=0.5)
    assert (m.reached, m.steps, m.distance, m.time_s) == (True, 3, 3.0, pytest.approx(0.6))
    with pytest.raises(ConfigError, match="RunSamples: shapes"):
        RunSamples(times, poses[:, :2], np.zeros(6, bool), (0.0, 0.0))


def test_summary_reproduces_table_4_8_from_table_4_6():
    # Table 4.6 (without MoveBase): time, distance, collisions, metric
    t46 = [(11.168, 19.7273, 0, 100), (32.313, 49.4413, 0, 87.99), (12.501, 15.4900, 0, 100),
           (21.520, 30.3458, 4, 0), (7.521, 13.8702, 0, 100), (4.349, 8.3963, 0, 100),
           (8.596, 15.5965, 0, 100), (8.524, 16.6024, 0, 100), (9.607, 15.9270, 0, 100),
           (24.174, 30.0191, 0, 100)]
    rows = [{"time_s": str(t), "distance_m": str(d), "collisions": str(c), "score": str(s),
             "spl": "0", "barn_metric_2x": "0", "success": "yes"} for t, d, c, s in t46]
    s = summary(rows)
    assert s["time_s"] == pytest.approx((14.03, 8.94), abs=0.005)
    assert s["distance_m"] == pytest.approx((21.54, 11.97), abs=0.005)
    assert s["collisions"] == pytest.approx((0.40, 1.26), abs=0.005)
    assert s["score"][0] == pytest.approx(88.80, abs=0.005)  # its SD (31.25) is not reproducible


def test_row_round_trips_through_csv(tmp_path):
    path = TestPath("p", (0, 0, 0), (10, 0), 10.0, "race")
    times = np.arange(3) * 5.0
    poses = np.array([[0, 0, 0], [5, 0, 0], [9.8, 0, 0.0]])
    m = measure(RunSamples(times, poses, np.array([False, True, False]), (10.0, 0.0)), 0.5)
    row = result_row(path, 0, m, preset("thesis"), 1.5)
    assert (row["score"], row["collisions"], row["reached"], row["spl"]) == (
        "89.00", "1", "yes", "1.0000")
    assert row["barn_metric_2x"] == "0.0000"  # BARN: a contact fails the run
    write_csv(tmp_path / "r.csv", [row])
    assert read_csv(tmp_path / "r.csv") == [row]
