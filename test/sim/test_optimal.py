import math

import numpy as np
import pytest

from ros_jackal_ext.errors import TaskSamplingError
from ros_jackal_ext.sim.geometry import Box, Cylinder, World
from ros_jackal_ext.sim.optimal import (
    CIRCUMSCRIBED_RADIUS,
    INSCRIBED_RADIUS,
    VisibilityGraph,
    optimal_path,
)


def around_two_corners(start_x, a, b, c):
    """Length from (-start_x, 0) to (start_x, 0) over corners (-a, b), (a, b), clearance c.

    Tangent from the start to the corner circle, arc over the corner, straight across, mirrored.
    """
    d = math.hypot(start_x - a, b)
    theta = math.atan2(b, start_x - a) + math.asin(c / d)
    return 2 * (math.sqrt(d * d - c * c) + c * theta) + 2 * a


def test_empty_world_is_a_straight_line():
    path = optimal_path(World("empty"), (-3.0, 1.0), (4.0, 5.0))
    assert path.length == pytest.approx(math.hypot(7, 4))
    np.testing.assert_allclose(path.points, [[-3, 1], [4, 5]])


def test_detour_around_the_end_of_one_wall():
    wall = World("wall", boxes=(Box("wall", 0.0, 0.0, 0.0, 0.2, 10.0),))
    c = CIRCUMSCRIBED_RADIUS
    path = optimal_path(wall, (-3.0, 0.0), (3.0, 0.0))
    expected = around_two_corners(3.0, 0.1, 5.0, c)
    assert path.length == pytest.approx(expected, abs=0.01)
    assert path.length >= expected - 1e-9  # grown polygons circumscribe the true offset
    assert path.points[:, 1].max() == pytest.approx(5.0 + c, abs=0.01)


def test_box_between_start_and_goal():
    box = World("box", boxes=(Box("box", 0.0, 0.0, 0.0, 2.0, 2.0),))
    for c in (0.0, INSCRIBED_RADIUS, CIRCUMSCRIBED_RADIUS):
        path = optimal_path(box, (-4.0, 0.0), (4.0, 0.0), clearance=c)
        assert path.length == pytest.approx(around_two_corners(4.0, 1.0, 1.0, c), abs=0.01)


def test_gap_narrower_than_the_robot_is_closed():
    # two walls leave a 0.5 m gap: open for a point, closed for the 0.333 m disk
    walls = World("gap", boxes=(Box("a", 0.0, 2.75, 0.0, 0.2, 5.0),
                                Box("b", 0.0, -2.75, 0.0, 0.2, 5.0)))
    assert optimal_path(walls, (-2, 0), (2, 0), clearance=0.0).length == pytest.approx(4.0)
    assert optimal_path(walls, (-2, 0), (2, 0)).length > 10.0


def test_start_inside_an_obstacle_is_named():
    world = World("cyl", cylinders=(Cylinder("c", 0.0, 0.0, 0.5),))
    with pytest.raises(TaskSamplingError, match=r"cyl: start: expected a point with 0.333 m"):
        optimal_path(world, (0.6, 0.0), (5.0, 0.0))


def test_graph_answers_many_queries_consistently():
    world = World("cyl", cylinders=(Cylinder("c", 0.0, 0.0, 0.5),))
    graph = VisibilityGraph(world)
    ab = graph.shortest_path((-3, 0), (3, 0)).length
    ba = graph.shortest_path((3, 0), (-3, 0)).length
    assert ab == pytest.approx(ba)
    # around a circle of radius R = 0.5 + c: tangents plus the arc between them
    r = 0.5 + CIRCUMSCRIBED_RADIUS
    t = math.sqrt(9 - r * r)
    arc = r * (math.pi - 2 * math.acos(r / 3))
    assert ab == pytest.approx(2 * t + arc, abs=0.01)
