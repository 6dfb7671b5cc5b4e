import pytest
import shapely

from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.evaluation.path_sets import format_paths, load_paths, optimal_paths
from ros_jackal_ext.paths import resolve_world
from ros_jackal_ext.sim.optimal import grown_obstacles
from ros_jackal_ext.sim.sdf import load_world


def check_stored_optimal(name, subset=None):
    paths = load_paths(name)
    if subset is not None:
        paths = type(paths)(paths.paths[:subset], paths.world, paths.clearance)
    for stored, fresh in zip(paths.paths, optimal_paths(paths), strict=True):
        assert fresh.length == pytest.approx(stored.optimal_distance, abs=2e-3), stored.name


def test_race_paths_optimal_distances_still_match():
    check_stored_optimal("race")


def test_race_paths_cover_the_thesis_cases():
    paths = load_paths("race").paths
    assert len(paths) == 10
    world = load_world(resolve_world("race"))
    surfaces = grown_obstacles(world, 0.0)
    for p in paths:
        assert surfaces.distance(shapely.Point(p.start[:2])) > 0.8, p.name
        assert surfaces.distance(shapely.Point(p.goal)) > 0.8, p.name
    detour = {p.name: p.optimal_distance / shapely.Point(p.start[:2]).distance(
        shapely.Point(p.goal)) for p in paths}
    assert detour["path_4"] > 5  # goal behind a continuous wall: 3.2 m away, 18 m to drive
    assert sum(d < 1.01 for d in detour.values()) >= 4  # short direct routes
    assert sorted(p.optimal_distance for p in paths)[-3] > 15  # long routes


def test_training_and_barn_paths_head_match():
    check_stored_optimal("training_worlds", subset=2)
    check_stored_optimal("barn_test", subset=2)


@pytest.mark.slow
def test_training_and_barn_paths_all_match():
    check_stored_optimal("training_worlds")
    check_stored_optimal("barn_test")


def test_unknown_key_suggests_the_nearest(tmp_path):
    bad = tmp_path / "p.yaml"
    bad.write_text("world: race\npaths:\n  - name: a\n    start: [0, 0, 0]\n    gaol: [1, 1]\n"
                   "    optimal_distance: 1.4\n")
    with pytest.raises(ConfigError, match=r"paths\[0\]\.gaol: unknown key \(did you mean 'goal'"):
        load_paths(bad)


def test_missing_world_and_duplicates_are_named(tmp_path):
    f = tmp_path / "p.yaml"
    f.write_text("paths:\n  - {name: a, start: [0, 0, 0], goal: [1, 1], optimal_distance: 1.4}\n")
    with pytest.raises(ConfigError, match=r"paths\[0\]\.world: expected a world"):
        load_paths(f)
    f.write_text("world: race\npaths:\n"
                 "  - {name: a, start: [0, 0, 0], goal: [1, 1], optimal_distance: 1.4}\n"
                 "  - {name: a, start: [0, 0, 0], goal: [1, 1], optimal_distance: 1.4}\n")
    with pytest.raises(ConfigError, match=r"paths\[1\]\.name: expected unique names"):
        load_paths(f)


def test_format_round_trips(tmp_path):
    paths = load_paths("race")
    out = tmp_path / "race.yaml"
    out.write_text(format_paths(paths, "header"))
    assert load_paths(out) == paths
    assert "# m, sim.optimal" in out.read_text()
