import math
import warnings
from collections import Counter
from pathlib import Path

import pytest

from ros_jackal_ext.errors import WorldError
from ros_jackal_ext.sim.geometry import Box, Cylinder, World
from ros_jackal_ext.sim.sdf import load_world, save_world, world_to_sdf

REFERENCE = Path(__file__).resolve().parents[3] / "shared" / "reference_worlds"  # ../shared
# Tests reading REFERENCE carry the `shared` marker (deselected without ../shared, see
# test/conftest.py); test_sdf_fixtures.py covers the same behaviours on worlds in test/data/.

# extended_notes.md section 3: model totals including the 64-segment boundary
EXTENDED_TOTALS = [120, 97, 84, 132, 133, 146, 126, 107, 118, 102, 104, 117, 96, 123, 107, 108, 76]


def _radii(world: World) -> Counter[float]:
    return Counter(round(c.radius, 3) for c in world.cylinders)


@pytest.mark.shared
@pytest.mark.parametrize(("index", "total"), list(enumerate(EXTENDED_TOTALS)))
def test_extended_world_counts(index: int, total: int) -> None:
    world = load_world(REFERENCE / "extended" / f"world_{index}.world")
    assert world.num_obstacles == total
    assert world.name == f"world_{index}"


@pytest.mark.shared
def test_extended_world_3_composition() -> None:
    world = load_world(REFERENCE / "extended" / "world_3.world")
    assert _radii(world) == Counter({0.295: 67, 0.484: 1})
    assert len(world.boxes) == 64
    assert all(c.static for c in world.cylinders)
    assert not any(b.static for b in world.boxes)  # unit_box clones carry no <static>
    b = world.bounds
    assert b is not None
    assert b.x_min == pytest.approx(-8.24, abs=0.05)
    assert b.x_max == pytest.approx(8.24, abs=0.05)


@pytest.mark.shared
def test_extended_world_4_and_9_composition() -> None:
    assert _radii(load_world(REFERENCE / "extended" / "world_4.world")) == Counter(
        {0.484: 47, 0.295: 22})
    world_9 = load_world(REFERENCE / "extended" / "world_9.world")
    assert _radii(world_9) == Counter({0.5: 34})
    assert len(world_9.boxes) == 64 + 4


@pytest.mark.shared
def test_state_pose_and_scale_win_over_model_definition() -> None:
    world = load_world(REFERENCE / "extended" / "world_14.world")
    (box,) = [b for b in world.boxes if b.model == "unit_box_0_clone_4_clone_6_clone"]
    assert box.yaw == pytest.approx(0.766535)  # <model> says 0.000189, <state> says 0.766535
    assert box.size_x == pytest.approx(0.053398 * 1.62898)
    assert (box.size_y, box.z) == (1.0, 0.5)


@pytest.mark.shared
def test_world_16_degenerate_cylinder() -> None:
    world = load_world(REFERENCE / "extended" / "world_16.world")
    assert _radii(world)[0.484] == 75
    (tiny,) = [c for c in world.cylinders if c.radius < 1e-6]
    assert tiny.model == "unit_cylinder_153_clone"
    assert tiny.x == pytest.approx(-2.53306)


@pytest.mark.shared
@pytest.mark.parametrize("index", range(10))
def test_barn_worlds_are_not_double_counted(index: int) -> None:
    world = load_world(REFERENCE / "barn" / f"world_{index}.world")
    assert not world.boxes
    assert {c.radius for c in world.cylinders} == {0.075}
    assert len({(c.x, c.y) for c in world.cylinders}) == world.num_obstacles
    if index == 0:
        assert world.num_obstacles == 209


@pytest.mark.shared
def test_race_world_is_rejected_with_model_names() -> None:
    path = REFERENCE / "race" / "jackal_race.world"
    with pytest.raises(WorldError, match=r"jackal_race\.world: model: .*drc_practice_blue_cylinder "
                                         r"\(mesh geometry\)"):
        load_world(path)
    with pytest.warns(UserWarning, match="skipping 16 models"):
        world = load_world(path, skip_unsupported=True)
    assert world.num_obstacles == 0


def _assert_same(a: World, b: World) -> None:
    assert a.name == b.name
    assert len(a.boxes) == len(b.boxes)
    assert len(a.cylinders) == len(b.cylinders)
    for s, t in zip(a.shapes, b.shapes, strict=True):
        assert type(s) is type(t)
        assert (s.model, s.name, s.static) == (t.model, t.name, t.static)
        fields = ("x", "y", "z", "size_x", "size_y", "size_z") if isinstance(s, Box) else (
            "x", "y", "z", "radius", "length")
        for f in fields:
            assert getattr(s, f) == pytest.approx(getattr(t, f), abs=1e-9), f
        if isinstance(s, Box):
            assert isinstance(t, Box)
            assert math.remainder(s.yaw - t.yaw, 2 * math.pi) == pytest.approx(0, abs=1e-9)


@pytest.mark.parametrize("rel", ["extended/world_14.world", "extended/world_9.world",
                                 "barn/world_3.world"])
@pytest.mark.shared
def test_round_trip_reference(rel: str, tmp_path: Path) -> None:
    world = load_world(REFERENCE / rel)
    out = tmp_path / f"{world.name}.world"
    save_world(world, out)
    _assert_same(world, load_world(out))


def test_round_trip_multi_shape_model(tmp_path: Path) -> None:
    world = World("mixed", boxes=(
        Box("wall", 1.0, 2.0, 0.3, 2.0, 0.5, name="a::c1"),
        Box("wall", 3.0, -1.0, -2.9, 1.0, 1.0, size_z=0.4, z=0.2, name="b::c2"),
        Box("loose", -4.0, 0.0, 3.1, 1.0, 1.0, static=False, name="link::collision"),
    ), cylinders=(Cylinder("wall", -1.0, 5.0, 0.3, 2.19, z=1.095, name="a::pillar"),))
    text = world_to_sdf(world)
    assert text.count("<model name=") == 3  # ground_plane + wall + loose
    assert "<real_time_update_rate>1000</real_time_update_rate>" in text
    save_world(world, tmp_path / "mixed.world")
    _assert_same(world, load_world(tmp_path / "mixed.world"))


def test_malformed_files_name_the_problem(tmp_path: Path) -> None:
    with pytest.raises(WorldError, match="no such file"):
        load_world(tmp_path / "missing.world")
    bad = tmp_path / "bad.world"
    bad.write_text("<sdf><world><model name='m'><link name='l'><collision name='c'><geometry>"
                   "<box><size>1 x 1</size></box></geometry></collision></link></model>"
                   "</world></sdf>")
    with pytest.raises(WorldError,
                       match=r"bad\.world: model\[m\]/l::c/box/size: expected 3 numbers"):
        load_world(bad)
    bad.write_text("<sdf><world><include><uri>model://pine_tree</uri></include></world></sdf>")
    with pytest.raises(WorldError, match="pine_tree"):
        load_world(bad)
    bad.write_text("<sdf><world>")
    with pytest.raises(WorldError, match="well-formed"):
        load_world(bad)


def test_relative_to_is_refused(tmp_path: Path) -> None:
    path = tmp_path / "rel.world"
    path.write_text("<sdf><world><model name='m'><pose relative_to='other'>1 0 0 0 0 0</pose>"
                    "</model></world></sdf>")
    with pytest.raises(WorldError, match="relative_to"):
        load_world(path)


def test_link_pose_composes_with_model_pose(tmp_path: Path) -> None:
    path = tmp_path / "pose.world"
    path.write_text(
        "<sdf><world><model name='m'><pose>1 2 0 0 0 1.5707963267948966</pose>"
        "<link name='l'><pose>1 0 0 0 0 0</pose><collision name='c'><pose>0 0 0.5 0 0 0.25</pose>"
        "<geometry><box><size>2 1 1</size></box></geometry></collision></link></model>"
        "</world></sdf>")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        (box,) = load_world(path).boxes
    assert (box.x, box.y, box.z) == pytest.approx((1.0, 3.0, 0.5))
    assert box.yaw == pytest.approx(math.pi / 2 + 0.25)
