import math

import numpy as np
import pytest
import shapely
from shapely import affinity
from shapely.geometry import Point, Polygon

from ros_jackal_ext.errors import ConfigError, WorldError
from ros_jackal_ext.paths import resolve_world
from ros_jackal_ext.sim.collision import compile_world
from ros_jackal_ext.sim.geometry import Box, Cylinder, Pose2D, World
from ros_jackal_ext.sim.lidar import LidarConfig, cast_scan, sensor_pose
from ros_jackal_ext.sim.sdf import load_world
from ros_jackal_ext.sim.simulator import Simulator

LIDAR = LidarConfig()
MOUNT = 0.12
ANGLES = -2.35619 + np.arange(720) * (2 * 2.35619 / 719)  # Gazebo's spacing, written out


def scan_at(world: World, pose: Pose2D, lidar: LidarConfig = LIDAR) -> np.ndarray:
    return cast_scan(compile_world(world), pose, lidar)


def test_config_matches_gazebo_ray_sensor():
    assert LIDAR.num_beams == 720
    assert LIDAR.angle_increment == pytest.approx(2 * 2.35619 / 719, abs=1e-15)
    np.testing.assert_allclose(LIDAR.angles(), ANGLES, atol=1e-12)
    assert (LIDAR.range_min, LIDAR.range_max, LIDAR.frame_id) == (0.1, 30.0, "front_laser")


@pytest.mark.parametrize(("field", "kwargs"), [("angle_max", {"angle_min": 1.0, "angle_max": 0.0}),
                                               ("range_max", {"range_min": 5.0, "range_max": 2.0})])
def test_config_rejects_inverted_ranges(field, kwargs):
    with pytest.raises(ConfigError, match=f"LidarConfig: {field}: expected"):
        LidarConfig(**kwargs)


def test_open_space_reads_range_max_everywhere():
    ranges = scan_at(World("empty"), Pose2D(1.0, 2.0, 0.3))
    assert ranges.shape == (720,)
    assert np.all(ranges == 30.0)


@pytest.mark.parametrize("yaw", [0.0, math.pi / 2, -2.5])
def test_facing_a_box_face_includes_the_mount_offset(yaw):
    # A wall whose near face is 3 m ahead of base_link, perpendicular to the heading.
    c, s = math.cos(yaw), math.sin(yaw)
    wall = Box("w", 3.5 * c, 3.5 * s, yaw, 1.0, 20.0)
    ranges = scan_at(World("w", boxes=(wall,)), Pose2D(0.0, 0.0, yaw))
    expected = (3.0 - MOUNT) / np.cos(ANGLES)
    ahead = np.abs(ANGLES) < 1.2
    np.testing.assert_allclose(ranges[ahead], expected[ahead], rtol=0, atol=1e-9)
    # The middle two beams straddle 0 rad by half an increment.
    assert ranges[359] == pytest.approx((3.0 - MOUNT) / math.cos(ANGLES[359]), abs=1e-12)
    assert np.all(ranges[np.abs(ANGLES) > math.pi / 2 + 0.1] == 30.0)


def test_rotated_box_corner_distance():
    # A box rotated 45 deg, its corner pointing at the sensor along beam 0 rad (+x).
    half_diag = 0.5 * math.sqrt(2.0)
    box = Box("b", 2.0 + half_diag, 0.0, math.pi / 4, 1.0, 1.0)
    sensor_x = 2.0 - 1.5  # robot at x = 0.38 puts the sensor at 0.5
    ranges = scan_at(World("b", boxes=(box,)), Pose2D(sensor_x - MOUNT, 0.0, 0.0))
    for i in (359, 360):  # +-half an increment off the corner: the 45 deg faces
        a = abs(ANGLES[i])
        # ray y = tan(a) x from the sensor meets the face y = (x - 2) (or its mirror).
        expected = 1.5 / (math.cos(a) - math.sin(a))
        assert ranges[i] == pytest.approx(expected, abs=1e-9)


def test_cylinder_tangent_and_centre_beams():
    r, d = 0.5, 4.0
    yaw = 0.7
    sensor = Pose2D(1.0, -1.0, yaw)
    robot = Pose2D(sensor.x - MOUNT * math.cos(yaw), sensor.y - MOUNT * math.sin(yaw), yaw)
    # Put the centre exactly on beam 100's direction, at distance d from the sensor.
    bearing = yaw + ANGLES[100]
    cyl = Cylinder("c", sensor.x + d * math.cos(bearing), sensor.y + d * math.sin(bearing), r)
    ranges = scan_at(World("c", cylinders=(cyl,)), robot)
    assert ranges[100] == pytest.approx(d - r, abs=1e-9)
    half = math.asin(r / d)  # beams inside the tangent cone hit, outside miss
    offsets = ANGLES - ANGLES[100]
    inside = np.abs(offsets) < half - 1e-6
    outside = np.abs(offsets) > half + 1e-6
    assert np.all(ranges[outside] == 30.0)
    perp = d * np.sin(offsets[inside])
    expected = d * np.cos(offsets[inside]) - np.sqrt(r * r - perp ** 2)
    np.testing.assert_allclose(ranges[inside], expected, atol=1e-9)


def test_obstacle_behind_the_sensor_wraps_around_the_blind_sector():
    # A cylinder straddling the +-pi seam, inside the 270 deg field of view only at its edges.
    cyl = Cylinder("c", -3.0 + MOUNT, 0.0, 2.9)
    ranges = scan_at(World("c", cylinders=(cyl,)), Pose2D(0.0, 0.0, 0.0))
    for i in (0, 719):
        a = ANGLES[i]
        perp = 3.0 * math.sin(math.pi - abs(a))
        expected = 3.0 * math.cos(math.pi - abs(a)) - math.sqrt(2.9 ** 2 - perp ** 2)
        assert ranges[i] == pytest.approx(expected, abs=1e-9)
    assert ranges[360] == 30.0


def test_near_hits_read_range_min_and_far_ones_range_max():
    # Sensor inside a thin wall after a teleport: the wall's far side is 0.01 m away.
    wall = Box("w", 0.12, 0.0, 0.0, 0.02, 5.0)
    ranges = scan_at(World("w", boxes=(wall,)), Pose2D(0.0, 0.0, 0.0))
    assert ranges[360] == 0.1
    far = Box("far", 40.5, 0.0, 0.0, 1.0, 10.0)
    assert np.all(scan_at(World("f", boxes=(far,)), Pose2D(0.0, 0.0, 0.0)) == 30.0)
    assert np.all(np.isfinite(ranges))


def test_noise_is_seeded_and_leaves_misses_alone():
    world = World("w", boxes=(Box("w", 3.0, 0.0, 0.0, 0.2, 4.0),))
    lidar = LidarConfig(noise_std=0.01)
    scans = []
    for _ in range(2):
        sim = Simulator(world, lidar=lidar, seed=7)
        scans.append(sim.scan())
    assert np.array_equal(scans[0], scans[1])
    clean = scan_at(world, Pose2D(0.0, 0.0, 0.0))
    miss = clean == 30.0
    assert np.all(scans[0][miss] == 30.0)
    err = scans[0][~miss] - clean[~miss]
    assert 0.005 < np.std(err) < 0.015
    assert scans[0].dtype == np.float32


# --- independent brute-force reference: shapely line intersections ------------------------------

CIRCLE_SEGMENTS = 32  # per quarter circle


def _obstacle_outlines(world: World) -> tuple[np.ndarray, np.ndarray]:
    """The obstacles with circles as inscribed and as circumscribed polygons."""
    boxes = [Polygon(b.corners()) for b in world.boxes]
    inner = [Point(c.x, c.y).buffer(c.radius, quad_segs=CIRCLE_SEGMENTS) for c in world.cylinders]
    grow = 1.0 / math.cos(math.pi / (4 * CIRCLE_SEGMENTS))
    outer = [affinity.scale(p, grow, grow, origin=(c.x, c.y))
             for p, c in zip(inner, world.cylinders, strict=True)]
    return np.array(boxes + inner), np.array(boxes + outer)


def _reference_ranges(obstacles: np.ndarray, pose: Pose2D) -> np.ndarray:
    """Nearest intersection of each beam segment with any obstacle outline (brute force)."""
    sx, sy = pose.x + MOUNT * math.cos(pose.yaw), pose.y + MOUNT * math.sin(pose.yaw)
    ends = np.stack([sx + 30.0 * np.cos(pose.yaw + ANGLES), sy + 30.0 * np.sin(pose.yaw + ANGLES)],
                    axis=1)
    starts = np.broadcast_to([sx, sy], ends.shape)
    lines = shapely.linestrings(np.stack([starts, ends], axis=1))
    beam, shape = shapely.STRtree(obstacles).query(lines, predicate="intersects")
    hits = shapely.intersection(lines[beam], shapely.boundary(obstacles[shape]))
    dist = shapely.distance(Point(sx, sy), hits)
    ranges = np.full(len(ANGLES), 30.0)
    np.minimum.at(ranges, beam[~np.isnan(dist)], dist[~np.isnan(dist)])
    return ranges


def _free_poses(world: World, obstacles: np.ndarray, rng: np.random.Generator,
                count: int) -> list[Pose2D]:
    b = world.bounds
    poses: list[Pose2D] = []
    while len(poses) < count:
        pose = Pose2D(rng.uniform(b.x_min, b.x_max), rng.uniform(b.y_min, b.y_max),
                      rng.uniform(-math.pi, math.pi))
        c, s = math.cos(pose.yaw), math.sin(pose.yaw)
        foot = Polygon([(pose.x + c * px - s * py, pose.y + s * px + c * py)
                        for px, py in ((-0.3, -0.25), (0.3, -0.25), (0.3, 0.25), (-0.3, 0.25))])
        if not shapely.intersects(foot, obstacles).any():
            poses.append(pose)
    return poses


def _project_world(index: int) -> World:
    try:
        return load_world(resolve_world(f"world_{index}"))
    except WorldError as err:
        pytest.skip(f"worlds/world_{index}.world is missing (generated by sim/worldgen): {err}")


@pytest.mark.parametrize("index", range(16))
def test_matches_shapely_reference_in_project_worlds(index):
    world = _project_world(index)
    inner, outer = _obstacle_outlines(world)
    compiled = compile_world(world)
    rng = np.random.default_rng(1000 + index)
    for pose in _free_poses(world, outer, rng, count=3):
        ours = cast_scan(compiled, pose, LIDAR)
        far, near = _reference_ranges(inner, pose), _reference_ranges(outer, pose)
        # Inscribed polygons are hit no earlier, circumscribed ones no later, than the circles.
        assert np.all(ours >= near - 1e-9)
        assert np.all(ours <= far + 1e-9)
        if not world.cylinders:
            np.testing.assert_allclose(ours, far, atol=1e-9)
        agree = np.abs(ours - far) < 1e-3
        assert agree.mean() > 0.97


def test_sensor_pose_is_ahead_of_base_link():
    s = sensor_pose(Pose2D(1.0, 2.0, math.pi / 2), LIDAR)
    assert (s.x, s.y, s.yaw) == pytest.approx((1.0, 2.12, math.pi / 2))


def test_base_points_are_the_near_returns_in_the_base_frame():
    ranges = np.full(LIDAR.num_beams, LIDAR.range_max)
    ranges[[0, 359, 500, 719]] = [0.5, 1.0, np.inf, 2.0]
    ranges[600] = np.nan
    points = LIDAR.base_points(ranges, below=1.5)
    angles = LIDAR.angles()
    expected = [(LIDAR.mount_x + r * math.cos(a), LIDAR.mount_y + r * math.sin(a))
                for r, a in ((0.5, angles[0]), (1.0, angles[359]))]
    np.testing.assert_allclose(points, expected, atol=1e-12)
    assert LIDAR.base_points(ranges, below=0.5).shape == (0, 2)  # strictly nearer
