"""What test_sdf.py checks on ../shared's reference worlds, on small worlds this project writes.

A clone without ../shared runs these (the reference-world tests are deselected there, see
test/conftest.py), so importing real Gazebo worlds stays covered everywhere: a Gazebo-saved world
with a <state> block, counts, composed link poses, visuals and the ground plane ignored, and mesh
models rejected by name. The files live in test/data/worlds/ and say what they hold.
"""

import math
from collections import Counter
from pathlib import Path

import pytest

from ros_jackal_ext.errors import WorldError
from ros_jackal_ext.sim.geometry import World
from ros_jackal_ext.sim.sdf import load_world, save_world

DATA = Path(__file__).resolve().parents[1] / "data" / "worlds"


@pytest.fixture(scope="module")
def saved() -> World:
    return load_world(DATA / "gazebo_saved.world")


def test_counts_ignore_ground_plane_light_and_visuals(saved):
    assert saved.name == "gazebo_saved"
    assert saved.num_obstacles == 7  # 1 box + 2 cylinders + 4 boundary links; no double count
    assert len(saved.boxes) == 5
    assert Counter(round(c.radius, 3) for c in saved.cylinders) == Counter({0.295: 1, 0.484: 1})
    assert all(c.static for c in saved.cylinders)
    (box,) = [b for b in saved.boxes if b.model == "unit_box_0_clone"]
    assert not box.static  # a unit_box clone carries no <static>


def test_state_pose_and_scale_win_over_model_definition(saved):
    (box,) = [b for b in saved.boxes if b.model == "unit_box_0_clone"]
    assert box.yaw == pytest.approx(0.766535)  # <model> says 0.000189, <state> says 0.766535
    assert box.size_x == pytest.approx(0.053398 * 1.62898)  # <state>'s <scale> applies
    assert (box.size_y, box.z) == (1.0, 0.5)
    cylinders = {c.model: (c.x, c.y) for c in saved.cylinders}
    assert cylinders["unit_cylinder_0"] == pytest.approx((2.5, -1.5))  # <model> says (0, 0)


def test_link_poses_compose_with_the_model_pose(saved):
    walls = {b.name.split("::")[0]: b for b in saved.boxes if b.model == "boundary"}
    # the model is turned a quarter turn: the north link (0, 5) lands at (-5, 0)
    assert (walls["north"].x, walls["north"].y) == pytest.approx((-5.0, 0.0), abs=1e-12)
    assert (walls["east"].x, walls["east"].y) == pytest.approx((0.0, 5.0), abs=1e-12)
    assert math.remainder(walls["north"].yaw - math.pi / 2, 2 * math.pi) == pytest.approx(0.0)
    assert math.remainder(walls["east"].yaw - math.pi, 2 * math.pi) == pytest.approx(0.0)
    b = saved.bounds
    assert b is not None
    assert (b.x_min, b.x_max) == pytest.approx((-5.1, 5.1))


def test_round_trip_keeps_a_saved_world(saved, tmp_path):
    save_world(saved, tmp_path / "again.world")
    again = load_world(tmp_path / "again.world")
    assert again.num_obstacles == saved.num_obstacles
    for s, t in zip(saved.shapes, again.shapes, strict=True):
        assert (s.model, s.name, s.static) == (t.model, t.name, t.static)
        assert (s.x, s.y, s.z) == pytest.approx((t.x, t.y, t.z), abs=1e-9)


def test_mesh_models_are_rejected_by_name():
    path = DATA / "mesh_models.world"
    with pytest.raises(WorldError, match=r"mesh_models\.world: model: .*drc_practice_blue_cylinder "
                                         r"\(mesh geometry\), drc_practice_orange_jersey_barrier"):
        load_world(path)
    with pytest.warns(UserWarning, match="skipping 2 models"):
        world = load_world(path, skip_unsupported=True)
    assert [b.model for b in world.boxes] == ["crate"]


def test_simulator_loads_a_gazebo_saved_world():
    from ros_jackal_ext.sim.geometry import Pose2D
    from ros_jackal_ext.sim.simulator import Simulator

    sim = Simulator.from_file(DATA / "gazebo_saved.world")
    assert len(sim.compiled_world.cylinders) == len(sim.world.cylinders) == 2
    assert len(sim.compiled_world.boxes) == 5
    sim.set_pose(Pose2D(0.0, 0.0, 0.0))
    assert float(sim.scan().max()) < sim.lidar.range_max  # walls all round: every beam hits
    assert float(sim.scan().min()) < 5.0
