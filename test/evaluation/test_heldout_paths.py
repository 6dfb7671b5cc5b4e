"""Held-out and thesis-shaped path files: counts, clearance, optimal distances, the sampler."""

import math

import pytest
import shapely

from ros_jackal_ext.evaluation.path_sets import SampleSpec, load_paths, optimal_paths, sample_paths
from ros_jackal_ext.paths import resolve_world
from ros_jackal_ext.sim.optimal import CIRCUMSCRIBED_RADIUS, grown_obstacles
from ros_jackal_ext.sim.sdf import load_world


def _surface_distances(paths):
    out = []
    surfaces = {}
    for p in paths.paths:
        if p.world not in surfaces:
            surfaces[p.world] = grown_obstacles(load_world(resolve_world(p.world)), 0.0)
        s = surfaces[p.world]
        out.append((s.distance(shapely.Point(p.start[:2])), s.distance(shapely.Point(p.goal))))
    return out


@pytest.mark.parametrize(("name", "count", "clearance", "worlds"), [
    ("heldout_worlds", 100, 1.7, 10), ("heldout_race", 50, 1.0, 1)])
def test_heldout_sets_are_random_tasks_with_their_clearance(name, count, clearance, worlds):
    paths = load_paths(name)
    assert len(paths.paths) >= count
    assert len({p.world for p in paths.paths}) == worlds
    assert all(p.world.startswith("heldout/") for p in paths.paths) == (name == "heldout_worlds")
    for p, (ds, dg) in zip(paths.paths, _surface_distances(paths), strict=True):
        assert 8.0 - 1e-3 <= math.dist(p.start[:2], p.goal) <= 11.0 + 1e-3, p.name
        assert min(ds, dg) >= clearance - 2e-3, p.name  # 3-decimal rounding of the file
    assert paths.clearance == pytest.approx(CIRCUMSCRIBED_RADIUS, abs=1e-3)


@pytest.mark.slow  # over 9 s on 2 cores: the slow tier
def test_heldout_optimal_distances_still_match():
    for name in ("heldout_worlds", "heldout_race"):
        paths = load_paths(name)
        head = type(paths)(paths.paths[::9], paths.world, paths.clearance)  # every 9th task
        for stored, fresh in zip(head.paths, optimal_paths(head), strict=True):
            assert fresh.length == pytest.approx(stored.optimal_distance, abs=2e-3), stored.name


def test_sample_paths_reuses_the_env_sampler_deterministically():
    spec = SampleSpec(count=3, clearance=1.7, seed=5)
    a = sample_paths(["world_2"], spec)
    assert a == sample_paths(["world_2"], spec)
    assert a != sample_paths(["world_2"], SampleSpec(count=3, clearance=1.7, seed=6))
    assert [p.name for p in a.paths] == ["world_2_1", "world_2_2", "world_2_3"]
    for p, fresh in zip(a.paths, optimal_paths(a), strict=True):
        assert fresh.length == pytest.approx(p.optimal_distance, abs=1e-3)
        assert p.optimal_distance >= math.dist(p.start[:2], p.goal) - 1e-6


def test_sample_paths_names_the_world_that_cannot_hold_the_task():
    from ros_jackal_ext.errors import TaskSamplingError

    with pytest.raises(TaskSamplingError,
                       match=r"race.world: task: expected a start/goal pair.*>= 4 m from every"):
        sample_paths(["race"], SampleSpec(count=1, clearance=4.0))


def test_paths_sample_command_writes_a_loadable_file(tmp_path):
    from ros_jackal_ext.cli import main

    out = tmp_path / "s.yaml"
    assert main(["paths", "sample", "--world", "race", "--count", "2", "--min", "8", "--max",
                 "11", "--clearance", "1.0", "--seed", "3", "--inside-hull", "-o", str(out)]) == 0
    text = out.read_text()
    assert "--inside-hull" in text.splitlines()[2] or "--inside-hull" in text
    paths = load_paths(out)
    assert [p.name for p in paths.paths] == ["race_1", "race_2"]
    assert paths.world == "race"


THESIS = {"path_1": 14.29, "path_2": 12.08, "path_3": 10.78, "path_4": 9.85, "path_5": 10.81,
          "path_6": 6.16, "path_7": 11.42, "path_8": 12.37, "path_9": 10.59, "path_10": 14.53}
TABLE_4_6 = {"path_1": 19.7273, "path_3": 15.4900, "path_5": 13.8702, "path_6": 8.3963,
             "path_7": 15.5965, "path_8": 16.6024, "path_9": 15.9270, "path_10": 30.0191}


def test_race_thesis_paths_follow_the_thesis_tables():
    from ros_jackal_ext.evaluation.score import navigation_score, preset

    paths = {p.name: p for p in load_paths("race_thesis").paths}
    assert set(paths) == set(THESIS)
    fresh = optimal_paths(load_paths("race_thesis"))
    for p, f in zip(load_paths("race_thesis").paths, fresh, strict=True):
        assert f.length == pytest.approx(p.optimal_distance, abs=2e-3), p.name
        assert p.optimal_distance == pytest.approx(THESIS[p.name], abs=0.01), p.name
    # Table 4.6 (movebase preset) scores 100 on every path but 2 and 4 with our optimal distances
    movebase = preset("movebase")
    for name, driven in TABLE_4_6.items():
        assert driven / 2 - 0.5 <= paths[name].optimal_distance <= driven, name
        b = navigation_score(distance=driven, time_s=30.0, collisions=0,
                             optimal_distance=paths[name].optimal_distance, reached=True,
                             config=movebase)
        assert b.score == 100.0, name
    # and reproduces Table 4.6 path 2 (87.99), Table 4.4 path 10 (98.33, thesis preset)
    b2 = navigation_score(distance=49.4413, time_s=32.313, collisions=0,
                          optimal_distance=paths["path_2"].optimal_distance, reached=True,
                          config=movebase)
    assert b2.score == pytest.approx(87.99, abs=0.05)
    b10 = navigation_score(distance=30.54, time_s=23.33, collisions=0,
                           optimal_distance=paths["path_10"].optimal_distance, reached=True,
                           config=preset("thesis"))
    assert b10.score == pytest.approx(98.33, abs=0.05)
    # path 4: a goal a few metres straight ahead, behind a wall
    p4 = paths["path_4"]
    world = load_world(resolve_world("race"))
    assert math.dist(p4.start[:2], p4.goal) < 3.5
    assert shapely.LineString([p4.start[:2], p4.goal]).intersects(grown_obstacles(world, 0.0))
    assert 6 * p4.optimal_distance == pytest.approx(59.09, abs=0.05)  # Table 4.7's limit
