"""Dynamic obstacles in the simulator core, each checked against an independent computation.

The motions are recomputed here from their definitions (np.interp for waypoints, the unfolded
triangle wave for a bounce between bounds), the LiDAR by a brute-force ray cast in numpy (ray
against every box edge segment and every circle), the contacts with shapely distances.
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
from shapely.geometry import Point
from shapely.geometry import Polygon as ShapelyPolygon

from ros_jackal_ext.errors import ConfigError, SimulatorError
from ros_jackal_ext.sim.collision import footprint_corners
from ros_jackal_ext.sim.dynamic import RANDOM_WALK_HOLD_S
from ros_jackal_ext.sim.geometry import (
    Bounds,
    Box,
    Cylinder,
    DynamicObstacle,
    ObstacleState,
    Pose2D,
    World,
)
from ros_jackal_ext.sim.lidar import LidarConfig, sensor_pose
from ros_jackal_ext.sim.scenario import Scenario
from ros_jackal_ext.sim.simulator import Simulator

HL, HW = 0.254, 0.215
BIG = Bounds(-10.0, -10.0, 10.0, 10.0)


def empty(bounds: Bounds = BIG, **shapes: tuple[Box, ...] | tuple[Cylinder, ...]) -> World:
    return World("empty", bounds=bounds, **shapes)  # type: ignore[arg-type]


def state(sim: Simulator, name: str) -> ObstacleState:
    return next(s for s in sim.dynamic_states() if s.name == name)


# -- motions ---------------------------------------------------------------------------------

def _interp(wps: list[tuple[float, float, float, float]], t: float, loop: bool, delay: float
            ) -> tuple[float, float]:
    times = np.array([w[0] for w in wps])
    local = t - delay
    if loop and local > times[-1]:
        local = times[0] + (local - times[0]) % (times[-1] - times[0])
    return (float(np.interp(local, times, [w[1] for w in wps])),
            float(np.interp(local, times, [w[2] for w in wps])))


@pytest.mark.parametrize(("loop", "delay"), [(True, 0.0), (False, 0.0), (True, 1.3),
                                             (False, 0.7)])
def test_waypoint_motion_is_linear_in_time_between_waypoints(loop, delay):
    wps = [(0.0, 5.0, 5.0, 0.0), (2.0, 7.0, 5.0, 0.0), (3.5, 7.0, 8.0, 0.0),
           (5.0, 5.0, 5.0, 0.0)]
    ob = DynamicObstacle("walker", radius=0.3, motion="waypoints", waypoints=tuple(wps),
                         loop=loop, delay_start=delay)
    sim = Simulator(empty(), seed=0)
    sim.set_dynamic_obstacles([ob])
    sim.set_pose(Pose2D(-5.0, -5.0, 0.0))
    t = 0.0
    for k in range(80):
        dt = 0.2 if k % 3 else 0.13  # uneven steps: sub-steps of different lengths
        sim.step(0.0, 0.0, dt)
        t += dt
        s = state(sim, "walker")
        ex, ey = _interp(wps, t, loop, delay)
        assert (s.x, s.y) == pytest.approx((ex, ey), abs=1e-9), t
        assert s.present


def test_a_teleport_restarts_the_trajectory_clock():
    ob = DynamicObstacle("w", motion="waypoints",
                         waypoints=((0.0, 0.0, 5.0, 0.0), (1.0, 1.0, 5.0, 0.0)), loop=False)
    sim = Simulator(empty())
    sim.set_dynamic_obstacles([ob])
    for _ in range(3):
        sim.step(0.0, 0.0, 0.2)
    assert state(sim, "w").x == pytest.approx(0.6)
    sim.set_pose(Pose2D(-3.0, 0.0, 0.0))
    assert state(sim, "w").x == pytest.approx(0.0)
    sim.step(0.0, 0.0, 0.2)
    assert state(sim, "w").x == pytest.approx(0.2)


def _triangle(x0: float, v: float, t: float, lo: float, hi: float) -> float:
    """Unfolded position of a point bouncing between lo and hi (an independent formula)."""
    length = hi - lo
    m = (x0 - lo + v * t) % (2.0 * length)
    return lo + (m if m <= length else 2.0 * length - m)


def test_bounce_reflects_off_the_world_bounds_like_a_triangle_wave():
    bounds = Bounds(-3.0, -2.0, 3.0, 2.0)
    ob = DynamicObstacle("b", radius=0.25, motion="bounce", x=0.4, y=-0.3, speed=1.7,
                         heading=0.6)
    sim = Simulator(empty(bounds))
    sim.set_dynamic_obstacles([ob])
    sim.set_pose(Pose2D(50.0, 50.0, 0.0))  # out of the way
    vx, vy = 1.7 * math.cos(0.6), 1.7 * math.sin(0.6)
    for k in range(1, 101):
        sim.step(0.0, 0.0, 0.2)
        s = state(sim, "b")
        t = 0.2 * k
        assert s.x == pytest.approx(_triangle(0.4, vx, t, -2.75, 2.75), abs=1e-9)
        assert s.y == pytest.approx(_triangle(-0.3, vy, t, -1.75, 1.75), abs=1e-9)
        assert math.hypot(s.vx, s.vy) == pytest.approx(1.7)


@pytest.mark.parametrize("motion", ["bounce", "random_walk"])
def test_moving_obstacles_never_enter_static_ones_and_keep_their_speed(motion):
    static = World("pillars", cylinders=tuple(
        Cylinder(f"c{i}", x, y, 0.4) for i, (x, y) in enumerate(
            [(0.0, 0.0), (2.0, 1.0), (-2.0, -1.5), (1.0, -2.5)])),
        boxes=(Box("wall", 0.0, 3.5, 0.3, 6.0, 0.3), Box("post", -2.5, 2.0, 0.0, 0.5, 0.5)),
        bounds=Bounds(-4.0, -4.0, 4.0, 4.0))
    obs = [DynamicObstacle(f"d{i}", radius=0.3, motion=motion, x=x, y=y, speed=1.0 + 0.3 * i,
                           heading=h, turn_rate=2.0, seed=i)
           for i, (x, y, h) in enumerate([(1.0, 1.5, 2.0), (-1.2, 1.0, -0.5),
                                          (2.5, -1.0, 3.0), (-3.0, -3.0, 0.8)])]
    sim = Simulator(static)
    sim.set_dynamic_obstacles(obs)
    sim.set_pose(Pose2D(30.0, 30.0, 0.0))
    shapes = [Point(c.x, c.y).buffer(c.radius, 256) for c in static.cylinders]
    shapes += [ShapelyPolygon(b.corners()) for b in static.boxes]
    bounced = 0
    for _ in range(300):
        before = sim.dynamic_states()
        sim.step(0.0, 0.0, 0.2)
        for b, s, ob in zip(before, sim.dynamic_states(), obs, strict=True):
            gap = min(sh.distance(Point(s.x, s.y)) for sh in shapes) - ob.radius
            assert gap >= -1e-3, (s, gap)  # the shapely circles are polygons (<1e-4 m short)
            assert math.hypot(s.vx, s.vy) == pytest.approx(ob.speed)
            assert -4.0 + ob.radius - 1e-9 <= s.x <= 4.0 - ob.radius + 1e-9
            assert -4.0 + ob.radius - 1e-9 <= s.y <= 4.0 - ob.radius + 1e-9
            bounced += (b.vx * s.vx + b.vy * s.vy) < 0.9 * ob.speed ** 2
    assert bounced > 20  # they did meet the pillars and walls


def test_random_walk_turns_within_its_limit_and_holds_each_rate():
    turn = 1.5
    ob = DynamicObstacle("rw", radius=0.2, motion="random_walk", x=0.0, y=0.0, speed=0.5,
                         heading=0.0, turn_rate=turn, seed=7)
    sim = Simulator(empty(Bounds(-100.0, -100.0, 100.0, 100.0)))
    sim.set_dynamic_obstacles([ob])
    sim.set_pose(Pose2D(90.0, 90.0, 0.0))
    headings = []
    for _ in range(100):
        sim.step(0.0, 0.0, 0.1)
        s = state(sim, "rw")
        headings.append(math.atan2(s.vy, s.vx))
    rates = np.diff(np.unwrap(headings)) / 0.1
    assert np.all(np.abs(rates) <= turn + 1e-9)
    assert np.ptp(rates) > 0.5  # it does turn, at different rates
    # the rate holds for RANDOM_WALK_HOLD_S: few distinct rates in 10 s
    distinct = len(np.unique(np.round(rates, 6)))
    assert distinct <= 2 * round(10.0 / RANDOM_WALK_HOLD_S) + 1


def test_same_seed_same_motion_other_seed_other_motion():
    def track(seed: int) -> np.ndarray:
        ob = DynamicObstacle("rw", motion="random_walk", speed=0.8, turn_rate=2.0, seed=seed)
        sim = Simulator(empty())
        sim.set_dynamic_obstacles([ob])
        sim.set_pose(Pose2D(8.0, 8.0, 0.0))
        out = []
        for _ in range(50):
            sim.step(0.3, 0.2, 0.2)
            s = state(sim, "rw")
            out.append((s.x, s.y, *sim.pose))
        return np.array(out)

    assert np.array_equal(track(3), track(3))
    assert not np.allclose(track(3), track(4))


# -- LiDAR -----------------------------------------------------------------------------------

def _brute_scan(pose: Pose2D, lidar: LidarConfig, boxes: list[np.ndarray],
                circles: list[tuple[float, float, float]]) -> np.ndarray:
    """Every beam against every box edge and every circle (no culling, no slab test)."""
    s = sensor_pose(pose, lidar)
    angles = s.yaw + lidar.angles()
    d = np.stack([np.cos(angles), np.sin(angles)], axis=1)
    best = np.full(len(angles), np.inf)
    o = np.array([s.x, s.y])
    for corners in boxes:
        for k in range(4):
            a, b = corners[k], corners[(k + 1) % 4]
            e = b - a
            denom = d[:, 0] * (-e[1]) - d[:, 1] * (-e[0])
            with np.errstate(divide="ignore", invalid="ignore"):
                rhs = a - o
                t = (rhs[0] * (-e[1]) - rhs[1] * (-e[0])) / denom
                u = (d[:, 0] * rhs[1] - d[:, 1] * rhs[0]) / denom
            ok = (np.abs(denom) > 1e-15) & (t >= 0) & (u >= 0) & (u <= 1)
            best = np.where(ok & (t < best), t, best)
    for cx, cy, r in circles:
        f = np.array([cx, cy]) - o
        bq = d @ f
        disc = bq * bq - (f @ f - r * r)
        root = np.sqrt(np.maximum(disc, 0.0))
        t = np.where(bq - root >= 0, bq - root, np.inf)
        best = np.where((disc >= 0) & (t < best), t, best)
    return np.clip(best, lidar.range_min, lidar.range_max)


@pytest.mark.slow  # over 9 s on 2 cores: the slow tier
def test_the_lidar_sees_moving_obstacles_where_they_are_at_several_times():
    static = World("s", boxes=(Box("wall", 4.0, 0.0, 0.2, 0.3, 6.0),),
                   cylinders=(Cylinder("p", -2.0, 2.0, 0.3),), bounds=Bounds(-6, -6, 6, 6))
    wps = ((0.0, 2.0, -2.0, 0.0), (4.0, 2.0, 2.0, 1.2), (8.0, -1.0, 0.5, 2.4))
    walker = DynamicObstacle("walker", shape="box", size_x=0.6, size_y=0.3, motion="waypoints",
                             waypoints=wps, loop=True)
    roller = DynamicObstacle("roller", radius=0.35, motion="bounce", x=-1.0, y=-3.0,
                             speed=0.9, heading=1.1)
    sim = Simulator(static)
    sim.set_dynamic_obstacles([walker, roller])
    sim.set_pose(Pose2D(0.0, 0.0, 0.3))
    lidar = sim.lidar
    checked = 0
    for k in range(1, 61):
        sim.step(0.0, 0.4, 0.2)
        if k % 6:
            continue
        t = 0.2 * k
        wx, wy = _interp([(w[0], w[1], w[2], w[3]) for w in wps], t, True, 0.0)
        times = [w[0] for w in wps]
        local = t % 8.0
        yaw = float(np.interp(local, times, [w[3] for w in wps]))
        walker_box = Box("w", wx, wy, yaw, 0.6, 0.3)
        rs = state(sim, "roller")
        rx = _triangle(-1.0, 0.9 * math.cos(1.1), t, -5.65, 5.65)
        ry = _triangle(-3.0, 0.9 * math.sin(1.1), t, -5.65, 5.65)
        assert (rs.x, rs.y) == pytest.approx((rx, ry), abs=1e-9)
        boxes = [np.array(b.corners()) for b in (*static.boxes, walker_box)]
        circles = [(c.x, c.y, c.radius) for c in static.cylinders] + [(rx, ry, 0.35)]
        expected = _brute_scan(sim.pose, lidar, boxes, circles)
        got = sim.scan()
        assert np.allclose(got, expected, atol=1e-5), np.abs(got - expected).max()
        checked += 1
    assert checked == 10


def test_an_absent_obstacle_is_invisible_and_intangible():
    ob = DynamicObstacle("ghost", radius=0.5, motion="waypoints",
                         waypoints=((0.0, 1.5, 0.0, 0.0),), windows=((1.0, 2.0),))
    sim = Simulator(empty())
    sim.set_dynamic_obstacles([ob])
    sim.set_pose(Pose2D(0.0, 0.0, 0.0))
    front = len(sim.scan()) // 2
    assert sim.scan()[front] == pytest.approx(sim.lidar.range_max)
    seen = []
    for _ in range(15):
        sim.step(0.0, 0.0, 0.2)
        seen.append(float(sim.scan()[front]))
    # present during [1, 2): the beam ahead hits the circle at 1.5 - 0.5 - 0.12 (mount)
    assert seen[4] == pytest.approx(1.5 - 0.5 - 0.12, abs=1e-4)  # beam 360 is 3 mrad off
    assert seen[8] == pytest.approx(1.5 - 0.5 - 0.12, abs=1e-4)
    assert seen[3] == seen[10] == pytest.approx(sim.lidar.range_max)


# -- contacts --------------------------------------------------------------------------------

def _gap(pose: Pose2D, x: float, y: float, r: float) -> float:
    foot = ShapelyPolygon(footprint_corners(pose, HL, HW))
    return float(foot.distance(Point(x, y))) - r if not foot.contains(Point(x, y)) else -r


def test_an_obstacle_driving_into_the_robot_is_one_dynamic_contact_at_the_right_step():
    wps = ((0.0, 3.0, 0.0, 0.0), (6.0, -3.0, 0.0, 0.0))
    ob = DynamicObstacle("ram", radius=0.3, motion="waypoints", waypoints=wps, loop=False)
    sim = Simulator(empty())
    sim.set_dynamic_obstacles([ob])
    sim.set_pose(Pose2D(0.0, 0.0, 0.0))
    first_touch = None
    for k in range(40):  # the brute-force contact step: first sub-step with the gap <= skin
        for j in range(1, 21):
            t = 0.2 * k + 0.01 * j
            if first_touch is None and _gap(Pose2D(0, 0, 0), 3.0 - t, 0.0, 0.3) <= 1e-4:
                first_touch = k
    infos = [sim.step(0.0, 0.0, 0.2) for _ in range(40)]
    collided = [i.collided for i in infos]
    assert collided.index(True) == first_touch
    assert sum(i.new_contacts for i in infos) == 1  # it passes through: one event
    assert sim.collision_count == 1
    assert sim.dynamic_collision_count == 1
    assert sim.last_contact_dynamic
    assert not collided[-1]  # gone past


def test_a_robot_driving_into_a_moving_obstacle_stops_at_it_and_never_overlaps():
    ob = DynamicObstacle("slow", radius=0.3, motion="waypoints",
                         waypoints=((0.0, 2.0, 0.0, 0.0), (20.0, 2.0, 4.0, 0.0)), loop=False)
    sim = Simulator(empty())
    sim.set_dynamic_obstacles([ob])
    sim.set_pose(Pose2D(0.0, 0.0, 0.0))
    hit = False
    for _ in range(10):
        info = sim.step(1.5, 0.0, 0.2)
        s = state(sim, "slow")
        assert _gap(sim.pose, s.x, s.y, 0.3) >= -1e-6
        hit |= info.collided
    assert hit
    assert sim.last_contact_dynamic


def test_a_static_contact_is_not_a_dynamic_one():
    static = World("wall", boxes=(Box("wall", 2.0, 0.0, 0.0, 0.15, 4.0),),
                   bounds=Bounds(-5, -5, 5, 5))
    far = DynamicObstacle("far", radius=0.3, motion="bounce", x=-4.0, y=-4.0, speed=0.3)
    sim = Simulator(static)
    sim.set_dynamic_obstacles([far])
    sim.set_pose(Pose2D(0.0, 0.0, 0.0))
    for _ in range(10):
        sim.step(2.0, 0.0, 0.2)
    assert sim.collision_count == 1
    assert not sim.last_contact_dynamic
    assert sim.dynamic_collision_count == 0


def test_an_obstacle_never_appears_on_the_robot():
    ob = DynamicObstacle("drop", radius=0.4, motion="waypoints",
                         waypoints=((0.0, 0.0, 0.0, 0.0),), windows=((0.0, 100.0),))
    sim = Simulator(empty())
    sim.set_dynamic_obstacles([ob])
    sim.set_pose(Pose2D(0.0, 0.0, 0.0))  # right on it: it waits
    assert not state(sim, "drop").present
    assert not sim.in_contact
    for _ in range(5):
        assert not sim.step(0.0, 0.0, 0.2).collided
    assert not state(sim, "drop").present
    for _ in range(10):  # drive away: it appears once the footprint is clear
        sim.step(1.0, 0.0, 0.2)
    assert state(sim, "drop").present
    assert sim.collision_count == 0


def test_moving_an_obstacle_and_unknown_names():
    ob = DynamicObstacle("b", radius=0.3, motion="bounce", x=3.0, y=0.0, speed=0.5,
                         heading=math.pi / 2)
    sim = Simulator(empty())
    sim.set_dynamic_obstacles([ob])
    sim.move_dynamic_obstacle("b", Pose2D(-4.0, 1.0, 0.0))
    s = state(sim, "b")
    assert (s.x, s.y) == (-4.0, 1.0)
    assert s.vy == pytest.approx(0.5)  # its motion goes on from there
    with pytest.raises(ConfigError, match="nope"):
        sim.move_dynamic_obstacle("nope", Pose2D(0.0, 0.0, 0.0))
    with pytest.raises(SimulatorError, match="none"):
        Simulator(empty()).move_dynamic_obstacle("b", Pose2D(0.0, 0.0, 0.0))


def test_no_dynamic_obstacles_is_the_static_simulator_bit_for_bit():
    world = World("s", boxes=(Box("wall", 2.0, 0.0, 0.3, 0.2, 3.0),),
                  cylinders=(Cylinder("c", -1.0, 1.5, 0.4),))
    plain, emptied = Simulator(world), Simulator(world)
    emptied.set_dynamic_obstacles([DynamicObstacle("x", motion="bounce", speed=1.0)])
    emptied.set_dynamic_obstacles([])
    for sim in (plain, emptied):
        sim.set_pose(Pose2D(0.0, 0.0, 0.1))
    rng = np.random.default_rng(0)
    for v, w in rng.uniform([-1, -3], [2, 3], (60, 2)):
        a, b = plain.step(v, w), emptied.step(v, w)
        assert a == b
        assert plain.pose == emptied.pose
        assert np.array_equal(plain.scan(), emptied.scan())
    assert emptied.dynamic_states() == []


# -- values ----------------------------------------------------------------------------------

def test_scenario_json_round_trip_is_exact():
    obs = (DynamicObstacle("a", radius=0.2345678901234, motion="random_walk", x=1 / 3,
                           y=-2 / 7, speed=0.1 + 0.2, heading=-3.0, turn_rate=1.0,
                           windows=((0.5, 1.25), (3.0, 1e9)), seed=2**61 + 5),
           DynamicObstacle("b", shape="box", size_x=0.7, size_y=0.2, motion="waypoints",
                           waypoints=((0.0, 1.0, 2.0, 0.1), (2.5, 3.0, 2.0, -3.1)), loop=False,
                           delay_start=0.4))
    scenario = Scenario(dynamic_obstacles=obs)
    assert Scenario.from_json(scenario.to_json()) == scenario
    assert Scenario.from_json("") == Scenario()
    assert Scenario().empty
    assert not scenario.empty


@pytest.mark.parametrize(("kwargs", "field"), [
    ({"motion": "waypoints"}, "waypoints"),
    ({"motion": "waypoints", "waypoints": ((0.0, 0, 0, 0), (0.0, 1, 0, 0))}, "waypoints[1].time"),
    ({"speed": -1.0}, "speed"),
    ({"radius": 0.0}, "radius"),
    ({"shape": "sphere"}, "shape"),
    ({"windows": ((2.0, 1.0),)}, "windows[0]"),
])
def test_bad_obstacles_are_errors_naming_the_field(kwargs, field):
    with pytest.raises(ConfigError, match=rf"DynamicObstacle\[x\]: {re.escape(field)}:"):
        DynamicObstacle("x", **kwargs)


def test_duplicate_names_are_an_error():
    with pytest.raises(ConfigError, match="twice"):
        Simulator(empty()).set_dynamic_obstacles([DynamicObstacle("a"), DynamicObstacle("a")])


def test_a_teleported_obstacle_still_bounces_off_the_static_shapes_near_its_new_place():
    static = World("p", cylinders=(Cylinder("p", 3.0, 3.0, 0.5),), bounds=BIG)
    ob = DynamicObstacle("b", radius=0.3, motion="bounce", x=-5.0, y=-5.0, speed=1.0,
                         heading=math.pi / 4)
    sim = Simulator(static)
    sim.set_dynamic_obstacles([ob])
    sim.set_pose(Pose2D(8.0, -8.0, 0.0))
    sim.step(0.0, 0.0, 0.2)  # far from the pillar: a large unchecked clearance
    sim.move_dynamic_obstacle("b", Pose2D(2.0, 2.0, 0.0))  # 0.61 m from it, heading at it
    for _ in range(10):
        sim.step(0.0, 0.0, 0.2)
        s = state(sim, "b")
        assert math.hypot(s.x - 3.0, s.y - 3.0) >= 0.8 - 1e-9
    assert state(sim, "b").vx < 0  # it bounced back
