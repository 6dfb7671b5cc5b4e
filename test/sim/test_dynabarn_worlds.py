"""DynaBARN worlds as Gazebo loads and moves them (sim/sdf.py, sim/dynamic.py ``keyframes``).

The worlds and plugins are the shared reference copies (../shared/reference_worlds/dynabarn);
the motion is checked against keyframes, loops and an independent transcription of Gazebo
classic's interpolation (Animation::GetKeyFramesAtTime + ignition::math::Spline).
"""

from __future__ import annotations

import bisect
import math
import shutil
from pathlib import Path

import numpy as np
import pytest

from ros_jackal_ext.errors import WorldError
from ros_jackal_ext.sim.dynamic import keyframe_position
from ros_jackal_ext.sim.geometry import DynamicObstacle, Pose2D, World
from ros_jackal_ext.sim.lidar import sensor_pose
from ros_jackal_ext.sim.sdf import load_world
from ros_jackal_ext.sim.simulator import Simulator

DYNABARN = Path(__file__).resolve().parents[3] / "shared" / "reference_worlds" / "dynabarn"
PLUGINS = DYNABARN / "plugins"
pytestmark = pytest.mark.skipif(not PLUGINS.is_dir(),
                                reason=f"no DynaBARN reference worlds at {DYNABARN}")
MOVING = {0: 11, 1: 6, 2: 7}  # cylinders per shared world (its <plugin> models)


def _world(i: int) -> World:
    return load_world(DYNABARN / f"world_{i}.world", plugins=PLUGINS)


def test_the_shared_worlds_load_with_their_walls_and_moving_cylinders() -> None:
    for i, count in MOVING.items():
        world = _world(i)
        assert sorted(b.model for b in world.boxes) == ["back_wall", "bottom_wall", "top_wall"]
        assert not world.cylinders  # every cylinder moves: none is left standing at its <pose>
        assert len(world.actors) == count
        for ob in world.actors:
            assert ob.name.startswith("easylibobs_")
            assert (ob.motion, ob.shape, ob.radius, ob.loop) == ("keyframes", "cylinder", 0.5,
                                                                 True)
            assert ob.waypoints[-1][0] == ob.length


def _gazebo_reference(ob: DynamicObstacle, t: float) -> tuple[float, float]:
    """Gazebo classic's pose at sim time t, transcribed step by step from its sources."""
    times = [w[0] for w in ob.waypoints]
    p = np.array([(w[1], w[2], 0.0) for w in ob.waypoints])
    n = len(p)
    # ignition::math::Spline::RecalcTangents, tension 0; closed: Vector3 == (1e-3 per axis)
    closed = bool(np.all(np.abs(p[0] - p[-1]) <= 1e-3))
    m = np.empty_like(p)
    for i in range(n):
        if i == 0:
            m[i] = 0.5 * (p[1] - (p[n - 2] if closed else p[0]))
        elif i == n - 1:
            m[i] = m[0] if closed else 0.5 * (p[i] - p[i - 1])
        else:
            m[i] = 0.5 * (p[i + 1] - p[i - 1])
    time = math.fmod(t, ob.length)  # Animation::SetTime with loop
    if time < 0:
        time += ob.length
    k = bisect.bisect_left(times, time)  # Animation::GetKeyFramesAtTime: std::lower_bound
    if k == n:
        t2, k = ob.length + times[0], n - 1
    else:
        t2 = times[k]
        if k > 0 and time < times[k]:
            k -= 1
    t1 = times[k]
    frac = 0.0 if abs(t1 - t2) <= 1e-6 else (time - t1) / (t2 - t1)
    if abs(frac) <= 1e-6 or k + 1 == n:  # GetInterpolatedKeyFrame; Spline "duff request"
        return float(p[k, 0]), float(p[k, 1])
    if abs(frac - 1.0) <= 1e-6:
        return float(p[k + 1, 0]), float(p[k + 1, 1])
    powers = np.array([frac ** 3, frac ** 2, frac, 1.0])  # Spline::Interpolate's Hermite matrix
    hermite = np.array([[2, -2, 1, 1], [-3, 3, -2, -1], [0, 0, 1, 0], [1, 0, 0, 0]], float)
    point = powers @ hermite @ np.stack([p[k], p[k + 1], m[k], m[k + 1]])
    return float(point[0]), float(point[1])


def test_the_motion_passes_every_keyframe_and_loops_at_the_length() -> None:
    for i in MOVING:
        for ob in _world(i).actors:
            for t, x, y, _ in ob.waypoints[:-1]:
                assert keyframe_position(ob, t) == (x, y)
            _, x0, y0, _ = ob.waypoints[0]
            assert keyframe_position(ob, ob.length) == (x0, y0)  # t = length is t = 0 again
            for t in np.linspace(0.0, ob.length, 37)[1:-1]:
                here = keyframe_position(ob, t)
                for k in (1, 2, 7):  # the same place every period
                    assert keyframe_position(ob, t + k * ob.length) == pytest.approx(here,
                                                                                   abs=1e-9)


def test_the_motion_is_gazebos_spline() -> None:
    rng = np.random.default_rng(29)
    for i in MOVING:
        for ob in _world(i).actors:
            for t in rng.uniform(0.0, 3.0 * ob.length, 200):
                assert keyframe_position(ob, t) == pytest.approx(_gazebo_reference(ob, t),
                                                                 abs=1e-9)


def test_closed_and_short_animations_follow_gazebo_too() -> None:
    # a closed loop (first == last keyframe: wrapped tangents), keyframes that end before the
    # length (it holds the last one) and start after 0 (it holds the first one)
    closed = DynamicObstacle("c", motion="keyframes", length=12.0, waypoints=(
        (0.0, 0.0, 0.0, 0.0), (3.0, 4.0, 0.0, 0.0), (6.0, 4.0, 4.0, 0.0),
        (12.0, 0.0, 0.0, 0.0)))
    short = DynamicObstacle("s", motion="keyframes", length=10.0, waypoints=(
        (1.0, 1.0, 1.0, 0.0), (4.0, 3.0, 2.0, 0.0), (6.0, 5.0, -1.0, 0.0)))
    for ob in (closed, short):
        for t in np.linspace(0.0, 2.0 * ob.length, 301):
            assert keyframe_position(ob, t) == pytest.approx(_gazebo_reference(ob, t), abs=1e-9)
    assert keyframe_position(short, 0.5) == (1.0, 1.0)
    assert keyframe_position(short, 8.0) == (5.0, -1.0)
    once = DynamicObstacle("o", motion="keyframes", length=10.0, loop=False,
                           waypoints=short.waypoints)
    assert keyframe_position(once, 25.0) == (5.0, -1.0)  # SetTime clamps to the length


def test_the_simulator_moves_them_and_sees_them() -> None:
    world = _world(0)
    sim = Simulator(world)
    sim.set_pose(Pose2D(11.0, 0.0, math.pi))  # DynaBARN's start
    by_name = {ob.name: ob for ob in world.actors}
    for _ in range(40):  # 8 s
        sim.step(0.0, 0.0)
    for state in sim.dynamic_states():
        ob = by_name[state.name]
        assert (state.x, state.y) == pytest.approx(keyframe_position(ob, sim.time), abs=1e-9)
        assert state.present
    # stand the robot where one cylinder will be at t = 10 s, clear of it at t = 0
    ob = world.actors[0]
    x, y = keyframe_position(ob, 10.0)
    assert math.dist((x, y), keyframe_position(ob, 0.0)) > 2.0
    sim.set_pose(Pose2D(x, y, 0.0))
    hit = [sim.step(0.0, 0.0).collided for _ in range(60)]
    assert any(hit)
    assert sim.last_contact_dynamic
    # the LiDAR sees a moving cylinder as a cylinder: the beam nearest its centre meets its
    # circle (or something nearer)
    sim.set_pose(Pose2D(11.0, 0.0, math.pi))
    lidar = sim.lidar
    ranges = sim.scan()
    ox, oy, yaw = sensor_pose(sim.pose, lidar)
    seen = 0
    for state in sim.dynamic_states():
        bearing = math.remainder(math.atan2(state.y - oy, state.x - ox) - yaw, 2 * math.pi)
        beam = round((bearing - lidar.angle_min) / lidar.angle_increment)
        if not 0 <= beam < lidar.num_beams:
            continue
        angle = yaw + lidar.angle_min + beam * lidar.angle_increment
        along = (state.x - ox) * math.cos(angle) + (state.y - oy) * math.sin(angle)
        across = -(state.x - ox) * math.sin(angle) + (state.y - oy) * math.cos(angle)
        circle = along - math.sqrt(0.25 - across * across)
        assert ranges[beam] <= circle + 1e-4
        seen += ranges[beam] == pytest.approx(circle, abs=1e-4)
    assert seen >= 3


def test_the_malformation_is_repaired_and_nothing_else(tmp_path: Path) -> None:
    text = (DYNABARN / "world_0.world").read_text()
    assert "<pose frame=>" in text  # the files' own malformation
    bad = tmp_path / "unquoted.world"
    bad.write_text(text.replace("<pose frame=>", "<pose frame=x>", 1))
    with pytest.raises(WorldError, match="well-formed"):
        load_world(bad, plugins=PLUGINS)
    bad.write_text(text.replace("<pose frame=>", "<pose frame>", 1))
    with pytest.raises(WorldError, match="well-formed"):
        load_world(bad, plugins=PLUGINS)
    entity = text.replace("<?xml version=\"1.0\" ?>",
                          "<?xml version=\"1.0\" ?><!DOCTYPE sdf [<!ENTITY x \"1\">]>", 1)
    assert entity != text
    bad.write_text(entity)
    with pytest.raises(WorldError, match="refused for safety"):
        load_world(bad, plugins=PLUGINS)


def _copy(tmp_path: Path) -> tuple[Path, Path]:
    """world_0 beside a copy of its plugin folder (tests break the copy, not the reference)."""
    plugins = tmp_path / "plugins"
    shutil.copytree(PLUGINS, plugins)
    world = tmp_path / "world_0.world"
    shutil.copyfile(DYNABARN / "world_0.world", world)
    return world, plugins


@pytest.mark.parametrize(("case", "expected"), [
    ("missing", "expected an existing Gazebo plugin file"),
    ("not_elf", "expected an ELF shared object"),
    ("truncated", "truncated"),
    ("foreign", r"expected one gazebo::<class>::Load"),
])
def test_a_bad_plugin_is_one_line_naming_world_model_and_file(tmp_path: Path, case: str,
                                                              expected: str) -> None:
    world, plugins = _copy(tmp_path)
    plugin = plugins / "easylibobs_60.so"
    data = plugin.read_bytes()
    plugin.unlink()
    if case == "not_elf":
        plugin.write_text("#!/bin/sh\n")
    elif case == "truncated":
        plugin.write_bytes(data[: len(data) // 2])
    elif case == "foreign":  # a plugin class without Load: not a keyframe animation
        plugin.write_bytes(data.replace(b"6obs_604LoadE", b"6obs_604LxadE"))
    with pytest.raises(WorldError, match=expected) as err:
        load_world(world, plugins=plugins)
    message = str(err.value)
    assert message.startswith(f"{world}: model[easylibobs_60]: plugin {plugin}: ")
    assert "\n" not in message


def test_without_the_plugins_the_moving_models_are_unsupported(tmp_path: Path) -> None:
    with pytest.raises(WorldError, match=r"easylibobs_60 \(moved by plugin easylibobs_60\.so\).*"
                                         r"need the plugins' folder: plugins=DIR, --plugins DIR"):
        load_world(DYNABARN / "world_0.world")
    world, _ = _copy(tmp_path)
    world.write_text(world.read_text().replace(
        "filename='easylibobs_60.so'", "filename='../easylibobs_60.so'"))
    with pytest.raises(WorldError, match=r"model\[easylibobs_60\]/plugin: .*no folders"):
        load_world(world, plugins=PLUGINS)
