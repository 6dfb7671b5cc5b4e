"""SDF ``<actor>`` scripts: the round trip, motion in the simulator, and malformed actors."""

from __future__ import annotations

import math
import re
from pathlib import Path

import pytest

from ros_jackal_ext.errors import WorldError
from ros_jackal_ext.sim.geometry import Box, DynamicObstacle, Pose2D, World
from ros_jackal_ext.sim.sdf import load_world, save_world, world_to_sdf
from ros_jackal_ext.sim.simulator import Simulator

ACTORS = (
    DynamicObstacle("walker", radius=0.25, height=1.2, motion="waypoints",
                    waypoints=((0.0, 1.0, 2.0, 0.5), (3.25, -1.0, 2.0, 1.0),
                               (5.0, -1.0, -2.5, -2.0)), loop=False, delay_start=0.5),
    DynamicObstacle("crate", shape="box", size_x=0.4, size_y=0.3, height=0.8,
                    motion="waypoints", waypoints=((0.0, 3.0, 0.0, 0.0), (2.0, 3.0, 1.0, 0.0)),
                    loop=True),
)


def test_actor_round_trip(tmp_path: Path):
    world = World("t", boxes=(Box("wall", 1.0, 5.0, 0.3, 0.2, 3.0),), actors=ACTORS)
    path = tmp_path / "t.world"
    save_world(world, path)
    back = load_world(path)
    assert len(back.actors) == 2
    for got, want in zip(back.actors, ACTORS, strict=True):
        assert (got.name, got.shape, got.motion, got.loop) == (want.name, want.shape,
                                                                 want.motion, want.loop)
        assert got.delay_start == want.delay_start
        assert (got.radius, got.size_x, got.size_y, got.height) == pytest.approx(
            (want.radius, want.size_x, want.size_y, want.height))
        assert len(got.waypoints) == len(want.waypoints)
        for a, b in zip(got.waypoints, want.waypoints, strict=True):
            assert a == pytest.approx(b, abs=1e-12)
    assert world_to_sdf(back) == world_to_sdf(world)  # a fixed point after one trip
    assert back.boxes[0].x == 1.0  # the static part is untouched


def test_a_world_file_actor_moves_in_the_simulator(tmp_path: Path):
    path = tmp_path / "a.world"
    save_world(World("a", boxes=(Box("wall", 0.0, 8.0, 0.0, 4.0, 0.2),), actors=ACTORS), path)
    sim = Simulator.from_file(path)
    sim.set_pose(Pose2D(-6.0, -6.0, 0.0))
    for _ in range(10):  # t = 2 s: the walker is 1.5 s into its first leg
        sim.step(0.0, 0.0, 0.2)
    walker = next(s for s in sim.dynamic_states() if s.name == "walker")
    assert walker.x == pytest.approx(1.0 - 2.0 * 1.5 / 3.25)
    assert walker.y == pytest.approx(2.0)
    assert walker.yaw == pytest.approx(0.5 + 0.5 * 1.5 / 3.25)
    sim.step(0.0, 0.0, 0.2)
    crate = next(s for s in sim.dynamic_states() if s.name == "crate")
    assert (crate.x, crate.y) == pytest.approx((3.0, 0.1))  # t = 2.2 s: looped (period 2 s)


_ACTOR = """<?xml version="1.0"?>
<sdf version="1.6"><world name="default">
  <actor name="bad">
    <link name="link">
      <collision name="collision"><geometry>{geometry}</geometry></collision>
    </link>
    {script}
  </actor>
</world></sdf>
"""
_CYL = "<cylinder><radius>0.3</radius><length>1</length></cylinder>"
_WP = "<waypoint><time>{t}</time><pose>{x} 0 0.5 0 0 0</pose></waypoint>"


def _script(times: list[float] | None, trajectories: int = 1) -> str:
    if times is None:
        return ""
    points = "".join(_WP.format(t=t, x=i) for i, t in enumerate(times))
    traj = f'<trajectory id="0" type="walk">{points}</trajectory>' * trajectories
    return f"<script><loop>true</loop>{traj}</script>"


@pytest.mark.parametrize(("geometry", "script", "field", "what"), [
    (_CYL, _script(None), "actor[bad]/script", "no <script>"),
    (_CYL, "<script><loop>1</loop></script>", "actor[bad]/script/trajectory",
     "expected one <trajectory>, got 0"),
    (_CYL, _script([0.0, 1.0], trajectories=2), "actor[bad]/script/trajectory",
     "expected one <trajectory>, got 2"),
    (_CYL, _script([]), "actor[bad]/script/trajectory/waypoint", "at least one"),
    (_CYL, _script([0.0, 2.0, 2.0]), "actor[bad]/script/trajectory/waypoint[2]/time",
     "increasing times"),
    (_CYL, _script([0.0, 2.0, 1.0]), "actor[bad]/script/trajectory/waypoint[2]/time",
     "increasing times"),
    ("<sphere><radius>0.3</radius></sphere>", _script([0.0, 1.0]), "model",
     "actor[bad] (expected one box or cylinder collision, got sphere)"),
    ("<mesh><uri>model://person/meshes/walk.dae</uri></mesh>", _script([0.0, 1.0]), "model",
     "got mesh"),
])
def test_malformed_actors_are_errors_naming_file_and_field(tmp_path: Path, geometry, script,
                                                           field, what):
    path = tmp_path / "bad.world"
    path.write_text(_ACTOR.format(geometry=geometry, script=script))
    with pytest.raises(WorldError, match=re.escape(what)) as err:
        load_world(path)
    assert str(err.value).startswith(f"{path}: {field}: ")


def test_skip_unsupported_drops_a_mesh_actor_with_a_warning(tmp_path: Path):
    path = tmp_path / "mesh.world"
    path.write_text(_ACTOR.format(geometry="<mesh><uri>x.dae</uri></mesh>",
                                  script=_script([0.0, 1.0])))
    with pytest.warns(UserWarning, match=r"actor\[bad\]"):
        world = load_world(path, skip_unsupported=True)
    assert world.actors == ()


def test_a_collision_off_the_actors_origin_is_an_error(tmp_path: Path):
    path = tmp_path / "off.world"
    path.write_text(_ACTOR.format(geometry=_CYL, script=_script([0.0, 1.0])).replace(
        '<collision name="collision">', '<collision name="collision"><pose>0.5 0 0 0 0 0</pose>'))
    with pytest.raises(WorldError, match=r"actor\[bad\]/link\[link\]/collision/pose"):
        load_world(path)


def test_motions_an_sdf_script_cannot_express_are_refused():
    bounce = DynamicObstacle("b", motion="bounce", speed=1.0)
    with pytest.raises(WorldError, match=r"actor\[b\]/motion"):
        world_to_sdf(World("w", actors=(bounce,)))
    windowed = DynamicObstacle("w", motion="waypoints", waypoints=((0.0, 0.0, 0.0, 0.0),),
                               windows=((0.0, 1.0),))
    with pytest.raises(WorldError, match=r"actor\[w\]/windows"):
        world_to_sdf(World("w", actors=(windowed,)))


def test_loop_and_delay_defaults_are_gazebos(tmp_path: Path):
    path = tmp_path / "d.world"
    path.write_text(_ACTOR.format(geometry=_CYL, script=_script([0.0, 1.0]).replace(
        "<loop>true</loop>", "")))
    (actor,) = load_world(path).actors
    assert actor.loop is True
    assert actor.delay_start == 0.0
    assert math.isclose(actor.radius, 0.3)
