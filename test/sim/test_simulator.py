import math
from pathlib import Path

import numpy as np
import pytest
from shapely.geometry import Point, Polygon

from ros_jackal_ext.errors import SimulatorError
from ros_jackal_ext.sim.collision import footprint_corners
from ros_jackal_ext.sim.geometry import Box, Cylinder, Pose2D, World
from ros_jackal_ext.sim.kinematics import JackalConfig, integrate
from ros_jackal_ext.sim.lidar import LidarConfig
from ros_jackal_ext.sim.simulator import Simulator, StepInfo

HL, HW = 0.254, 0.215
REFERENCE_WORLD = (Path(__file__).resolve().parents[3]
                   / "shared/reference_worlds/extended/world_3.world")


def wall_world(thickness: float = 0.15, x: float = 2.0) -> World:
    return World("wall", boxes=(Box("wall", x, 0.0, 0.0, thickness, 4.0),))


def assert_no_overlap(sim: Simulator) -> None:
    """Independent check with shapely: boxes by area, cylinders by exact point distance."""
    foot = Polygon(footprint_corners(sim.pose, HL, HW))
    for box in sim.world.boxes:
        assert foot.intersection(Polygon(box.corners())).area <= 1e-9, (sim.pose, box)
    for cyl in sim.world.cylinders:
        assert foot.distance(Point(cyl.x, cyl.y)) >= cyl.radius - 1e-9, (sim.pose, cyl)


def test_driving_into_a_wall_stops_at_the_contact():
    sim = Simulator(wall_world())
    infos = [sim.step(2.0, 0.0, 0.2) for _ in range(10)]
    front = sim.pose.x + HL
    assert front == pytest.approx(2.0 - 0.075, abs=1e-6)
    assert front <= 2.0 - 0.075 + 1e-12
    assert_no_overlap(sim)
    assert sim.velocity == (0.0, 0.0)
    assert sim.in_contact
    assert any(i.collided for i in infos)
    assert not infos[0].collided


@pytest.mark.parametrize("obstacle", [Box("thin", 1.5, 0.0, 0.0, 0.15, 0.15),
                                      Cylinder("post", 1.5, 0.0, 0.075)])
@pytest.mark.parametrize("yaw", [0.0, 0.3])
def test_no_tunnelling_at_full_speed(obstacle, yaw):
    world = World("t", boxes=(obstacle,) if isinstance(obstacle, Box) else (),
                  cylinders=(obstacle,) if isinstance(obstacle, Cylinder) else ())
    sim = Simulator(world)
    start = Pose2D(1.5 - 1.0 * math.cos(yaw), -1.0 * math.sin(yaw), yaw)
    sim.set_pose(start)
    hit = False
    for _ in range(10):  # 2 m/s, 0.2 s control steps: 0.4 m per step
        hit |= sim.step(2.0, 0.0, 0.2).collided
        assert_no_overlap(sim)
    assert hit
    assert sim.collision_count == 1
    # Still in front of the obstacle: projected onto the heading, it never got past it.
    along = (sim.pose.x - start.x) * math.cos(yaw) + (sim.pose.y - start.y) * math.sin(yaw)
    assert along < 1.0


def test_contacts_are_counted_as_events():
    sim = Simulator(wall_world())
    sim.set_pose(Pose2D(1.0, 0.0, 0.0))
    events = [sim.step(1.0, 0.0) for _ in range(15)]  # touch after ~0.7 m, then keep pushing
    assert sum(e.new_contacts for e in events) == 1
    assert sum(e.collided for e in events) >= 10
    assert sim.collision_count == 1
    for _ in range(3):
        info = sim.step(-1.0, 0.0)
    assert info == StepInfo(collided=False, new_contacts=0)
    assert not sim.in_contact
    assert sim.pose.x < 2.0 - 0.075 - HL - 0.3
    for _ in range(10):
        sim.step(1.0, 0.0)
    assert sim.collision_count == 2
    sim.set_pose(Pose2D(0.0, 0.0, 0.0))
    assert sim.collision_count == 0


def test_can_turn_away_but_not_into_an_obstacle():
    # A post touching the footprint's left side near the front corner.
    r = 0.1
    world = World("p", cylinders=(Cylinder("post", 0.2, HW + r, r),))
    for w_cmd, should_turn in ((-2.0, True), (2.0, False)):
        sim = Simulator(world)
        sim.set_pose(Pose2D(0.0, 0.0, 0.0))
        assert sim.in_contact
        sim.step(0.0, w_cmd, 0.2)
        assert_no_overlap(sim)
        assert (abs(sim.pose.yaw) > 0.2) == should_turn


def test_teleport_into_an_obstacle_is_flagged_and_can_be_escaped():
    sim = Simulator(wall_world(thickness=0.2, x=0.3))  # wall face at 0.2 m, footprint front 0.254
    sim.set_pose(Pose2D(0.0, 0.0, 0.0))
    assert sim.in_contact
    assert sim.collision_count == 0
    depth = sim.separation()
    assert depth == pytest.approx(-0.054)
    sim.step(1.0, 0.0)  # deeper: refused
    assert sim.separation() >= depth
    assert sim.pose.x <= 1e-12
    for _ in range(3):
        sim.step(-1.0, 0.0)
    assert not sim.in_contact
    assert_no_overlap(sim)


def clutter_world(rng: np.random.Generator) -> World:
    boxes = tuple(Box(f"b{i}", *rng.uniform(-2.5, 2.5, 2), rng.uniform(-math.pi, math.pi),
                      *rng.uniform(0.1, 1.2, 2)) for i in range(10))
    walls = (Box("n", 0, 3.1, 0, 6.4, 0.2), Box("s", 0, -3.1, 0, 6.4, 0.2),
             Box("e", 3.1, 0, 0, 0.2, 6.4), Box("w", -3.1, 0, 0, 0.2, 6.4))
    cyls = tuple(Cylinder(f"c{i}", *rng.uniform(-2.5, 2.5, 2), rng.uniform(0.075, 0.5))
                 for i in range(10))
    return World("clutter", boxes=boxes + walls, cylinders=cyls)


def test_random_driving_never_penetrates():
    rng = np.random.default_rng(11)
    sim = Simulator(clutter_world(rng), seed=0)
    sim.set_pose(_free_pose(sim, rng))
    contacts = 0
    for k in range(300):
        info = sim.step(rng.uniform(-1.0, 2.0), rng.uniform(-3.14, 3.14), 0.2)
        contacts += info.new_contacts
        assert_no_overlap(sim)
        if k % 50 == 49:
            sim.set_pose(_free_pose(sim, rng))
    assert contacts > 5  # the test drove into things


def _free_pose(sim: Simulator, rng: np.random.Generator) -> Pose2D:
    while True:
        sim.set_pose(Pose2D(*rng.uniform(-2.8, 2.8, 2), rng.uniform(-math.pi, math.pi)))
        if sim.separation() > 0.05:
            return sim.pose


def test_seeded_runs_are_bit_identical():
    world = clutter_world(np.random.default_rng(12))
    runs = []
    for _ in range(2):
        sim = Simulator(world, lidar=LidarConfig(noise_std=0.01), seed=42)
        sim.set_pose(Pose2D(0.0, 0.0, 0.5))
        cmd_rng = np.random.default_rng(5)
        poses, scans = [], []
        for _ in range(100):
            sim.step(*cmd_rng.uniform([-1.0, -3.14], [2.0, 3.14]))
            poses.append((*sim.pose, *sim.velocity, sim.time, sim.collision_count))
            scans.append(sim.scan())
        runs.append((np.array(poses), np.array(scans)))
    assert np.array_equal(runs[0][0], runs[1][0])
    assert np.array_equal(runs[0][1], runs[1][1])
    assert runs[0][0][:, 6].max() > 0  # it did bump into things


def test_reseeding_restarts_the_noise():
    sim = Simulator(wall_world(), lidar=LidarConfig(noise_std=0.01), seed=1)
    first = sim.scan()
    assert not np.array_equal(first, sim.scan())
    sim.seed(1)
    assert np.array_equal(first, sim.scan())


@pytest.mark.shared  # deselected without ../shared; test_sdf_fixtures.py covers Gazebo worlds
def test_from_file_loads_a_gazebo_world():
    sim = Simulator.from_file(REFERENCE_WORLD)
    assert len(sim.compiled_world.cylinders) == len(sim.world.cylinders) > 0


def test_free_space_motion_follows_the_kinematics():
    # Far from the lone obstacle, the collision-aware loop must not change the motion.
    sim = Simulator(World("far", cylinders=(Cylinder("c", 50.0, 50.0, 0.5),)))
    pose, vel = Pose2D(0.0, 0.0, 0.0), (0.0, 0.0)
    for cmd in ((2.0, 4.0), (-1.0, -3.0), (0.5, 0.0), (3.0, 9.0)):
        sim.step(*cmd, 0.2)
        pose, vel = integrate(pose, vel, cmd, 0.2, JackalConfig())
        assert sim.pose == pytest.approx(pose, abs=1e-12)
        assert sim.velocity == pytest.approx(vel, abs=1e-12)
    assert sim.velocity == (2.0, 4.0)  # clipped to the limits


def test_time_never_rewinds():
    sim = Simulator(World("empty"))
    for _ in range(5):
        sim.step(1.0, 0.0, 0.2)
    assert sim.time == pytest.approx(1.0)
    sim.set_pose(Pose2D(0.0, 0.0, 0.0))
    assert sim.time == pytest.approx(1.0)
    assert sim.velocity == (0.0, 0.0)
    sim.step(0.0, 0.0, 0.05)
    assert sim.time == pytest.approx(1.05)


@pytest.mark.parametrize(("args", "field"), [((math.nan, 0.0, 0.2), "v_cmd, w_cmd"),
                                             ((1.0, 0.0, 0.0), "dt"), ((1.0, 0.0, -1.0), "dt")])
def test_bad_step_input_is_rejected(args, field):
    sim = Simulator(World("empty"))
    with pytest.raises(SimulatorError, match=f"Simulator.step: {field}: expected"):
        sim.step(*args)
    with pytest.raises(SimulatorError, match=r"Simulator.set_pose: pose: expected finite"):
        sim.set_pose(Pose2D(math.inf, 0.0, 0.0))


def test_scan_sees_the_world_from_the_current_pose():
    sim = Simulator(wall_world(thickness=0.2, x=3.1))
    scan = sim.scan()
    assert scan.dtype == np.float32
    assert scan.shape == (720,)
    assert scan[360] == pytest.approx(3.0 - 0.12, abs=1e-4)
    sim.step(1.0, 0.0, 0.5)
    assert sim.scan()[360] < scan[360]
