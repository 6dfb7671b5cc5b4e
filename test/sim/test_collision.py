import math

import numpy as np
import pytest
from shapely.geometry import Point, Polygon

from ros_jackal_ext.sim.collision import (
    compile_world,
    footprint_corners,
    footprint_gap,
    footprint_separation,
    rect_circle_separation,
    rect_rect_separation,
)
from ros_jackal_ext.sim.geometry import Box, Cylinder, Pose2D, World

HL, HW = 0.254, 0.215


def _footprint(pose: Pose2D) -> Polygon:
    return Polygon(footprint_corners(pose, HL, HW))


def test_footprint_corners_are_counter_clockwise_about_base_link():
    corners = footprint_corners(Pose2D(1.0, 2.0, math.pi / 2), HL, HW)
    np.testing.assert_allclose(corners, [[1.215, 1.746], [1.215, 2.254], [0.785, 2.254],
                                         [0.785, 1.746]], atol=1e-12)
    assert Polygon(corners).exterior.is_ccw


def test_compile_world_flattens_shapes():
    world = World("w", boxes=(Box("b", 1.0, 2.0, math.pi / 2, 2.0, 1.0),),
                  cylinders=(Cylinder("c", -1.0, 0.5, 0.3),))
    compiled = compile_world(world)
    np.testing.assert_allclose(compiled.boxes, [[1.0, 2.0, 0.0, 1.0, 1.0, 0.5]], atol=1e-15)
    np.testing.assert_allclose(compiled.box_radii, [math.hypot(1.0, 0.5)])
    np.testing.assert_allclose(compiled.cylinders, [[-1.0, 0.5, 0.3]])
    empty = compile_world(World("empty"))
    assert empty.boxes.shape == (0, 6)
    assert empty.cylinders.shape == (0, 3)
    assert footprint_separation(empty, Pose2D(0, 0, 0), HL, HW) == math.inf


def test_separations_match_shapely_distances():
    rng = np.random.default_rng(3)
    for _ in range(400):
        pose = Pose2D(*rng.uniform(-1, 1, 2), rng.uniform(-math.pi, math.pi))
        foot = _footprint(pose)
        c, s = math.cos(pose.yaw), math.sin(pose.yaw)
        box = Box("b", *rng.uniform(-1.2, 1.2, 2), rng.uniform(-math.pi, math.pi),
                  *rng.uniform(0.05, 1.0, 2))
        sat = rect_rect_separation(pose.x, pose.y, c, s, HL, HW, box.x, box.y, math.cos(box.yaw),
                                   math.sin(box.yaw), 0.5 * box.size_x, 0.5 * box.size_y, math.inf)
        poly = Polygon(box.corners())
        if foot.intersects(poly):
            assert sat <= 1e-12
        else:  # with an infinite skin the exact distance is returned
            assert sat == pytest.approx(foot.distance(poly), abs=1e-12)
        cx, cy, r = *rng.uniform(-1.2, 1.2, 2), rng.uniform(0.05, 0.6)
        sep = rect_circle_separation(pose.x, pose.y, c, s, HL, HW, cx, cy, r)
        dist = foot.distance(Point(cx, cy))
        if dist > 0:
            assert sep == pytest.approx(dist - r, abs=1e-12)
        else:  # centre inside: depth is to the nearest edge, plus the radius
            assert sep == pytest.approx(-foot.exterior.distance(Point(cx, cy)) - r, abs=1e-12)


def test_sat_gap_above_skin_is_a_lower_bound():
    # Corner to corner: SAT separation 0.1 underestimates the true gap 0.1 * sqrt(2).
    args = (0.0, 0.0, 1.0, 0.0, 0.5, 0.5, 1.1, 1.1, 1.0, 0.0, 0.5, 0.5)
    assert rect_rect_separation(*args, 0.01) == pytest.approx(0.1)
    assert rect_rect_separation(*args, 1.0) == pytest.approx(0.1 * math.sqrt(2))


def test_footprint_separation_over_a_world():
    world = World("w", boxes=(Box("wall", 1.0, 0.0, 0.0, 0.2, 2.0),),
                  cylinders=(Cylinder("c", 0.0, -1.0, 0.25),))
    compiled = compile_world(world)
    # Wall face at x = 0.9, footprint front at 0.254; cylinder top at y = -0.75, side at -0.215.
    assert footprint_separation(compiled, Pose2D(0.0, 0.0, 0.0), HL, HW,
                                skin=1.0) == pytest.approx(0.535 - 0.0)
    assert footprint_separation(compiled, Pose2D(0.7, 0.0, 0.0), HL, HW) < 0


def test_footprint_gap_matches_shapely_over_poses_and_points():
    rng = np.random.default_rng(5)
    points = rng.uniform(-1.5, 1.5, (40, 2))
    x, y = rng.uniform(-0.5, 0.5, (2, 3, 4))  # a [3, 4] grid of poses
    yaw = rng.uniform(-math.pi, math.pi, (3, 4))
    gap = footprint_gap(points, x, y, yaw, HL, HW)
    assert gap.shape == (3, 4)
    for i, j in np.ndindex(3, 4):
        foot = _footprint(Pose2D(x[i, j], y[i, j], yaw[i, j]))
        expected = min(foot.distance(Point(*p)) for p in points)  # 0 inside, as shapely
        assert gap[i, j] == pytest.approx(expected, abs=1e-12)
    assert footprint_gap(points[:1] * 0.0, np.zeros(()), np.zeros(()), np.zeros(()), HL,
                         HW) == 0.0  # base_link itself is inside
    none = footprint_gap(np.empty((0, 2)), x, y, yaw, HL, HW)
    assert none.shape == (3, 4)
    assert np.isinf(none).all()
