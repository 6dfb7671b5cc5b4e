import math

import numpy as np
import pytest

from ros_jackal_ext.navigation.planner import OCCUPIED, GlobalPlanner, PlannerConfig
from ros_jackal_ext.sim.geometry import Box, Pose2D, World
from ros_jackal_ext.sim.simulator import Simulator


def steer(pose, target):
    """A plain pursuit controller: turn to the target, drive when roughly facing it."""
    err = math.atan2(target[1] - pose.y, target[0] - pose.x) - pose.yaw
    err = (err + math.pi) % (2 * math.pi) - math.pi
    return (0.8 if abs(err) < 0.6 else 0.0), 3.0 * err


def clearance_to_box(points, box):
    """Distance from each point to an axis-aligned box (yaw 0)."""
    dx = np.maximum(np.abs(points[:, 0] - box.x) - box.size_x / 2, 0)
    dy = np.maximum(np.abs(points[:, 1] - box.y) - box.size_y / 2, 0)
    return np.hypot(dx, dy)


def test_drives_around_a_long_wall_it_discovers():
    wall = Box("wall", 1.5, -0.5, 0.0, 0.2, 9.0)  # spans y in [-5, 4], 2.5 m range sees +-2
    sim = Simulator(World("wall", boxes=(wall,)), seed=0)
    start, goal = Pose2D(0.0, 0.0, 0.0), (4.0, 0.0)
    sim.set_pose(start)
    planner = GlobalPlanner(goal, start)
    ys = []
    for _ in range(400):
        local = planner.update(sim.pose, sim.scan(), sim.time)
        sim.step(*steer(sim.pose, local), dt=0.2)
        ys.append(sim.pose.y)
        if math.hypot(sim.pose.x - goal[0], sim.pose.y - goal[1]) < 0.5:
            break
    assert math.hypot(sim.pose.x - goal[0], sim.pose.y - goal[1]) < 0.5
    assert sim.collision_count == 0
    # it went round one end of the wall, having mapped the wall up to that end
    assert max(ys) > 4.3 or min(ys) < -5.3
    marked = planner.cell_centres(np.argwhere(planner.grid == OCCUPIED))
    on_wall = marked[clearance_to_box(marked, wall) < 0.1]
    assert on_wall[:, 1].max() > 3.5 or on_wall[:, 1].min() < -4.5


def test_plan_is_a_straight_line_in_free_space_and_local_goal_is_1m_ahead():
    start = Pose2D(0.0, 0.0, 0.0)
    planner = GlobalPlanner((6.0, 0.0), start)
    sim = Simulator(World("empty"), seed=0)
    sim.set_pose(start)
    local = planner.update(start, sim.scan(), 0.0)
    assert planner.plan.shape[1] == 2
    np.testing.assert_allclose(planner.plan[:, 1], 0.0, atol=0.05)
    assert planner.plan[-1] == pytest.approx([6.0, 0.0], abs=0.05)
    assert math.hypot(*local) == pytest.approx(1.0, abs=0.05)


def test_replans_at_once_when_a_new_obstacle_blocks_the_plan():
    start = Pose2D(0.0, 0.0, 0.0)
    planner = GlobalPlanner((6.0, 0.0), start, PlannerConfig(replan_period_s=100.0))
    empty = Simulator(World("empty"), seed=0)
    empty.set_pose(start)
    planner.update(start, empty.scan(), 0.0)
    straight = planner.plan.copy()
    box = Box("box", 2.0, 0.0, 0.0, 0.4, 1.0)
    blocked = Simulator(World("box", boxes=(box,)), seed=0)
    blocked.set_pose(start)
    planner.update(start, blocked.scan(), 0.2)  # long before the next periodic replan
    assert not np.array_equal(planner.plan, straight)
    assert clearance_to_box(planner.plan, box).min() > 0.3


def test_window_rolls_with_the_robot_and_keeps_what_it_saw():
    start = Pose2D(0.0, 0.0, 0.0)
    cfg = PlannerConfig(size=6.0)
    sim = Simulator(World("box", boxes=(Box("b", 1.0, 0.0, 0.0, 0.2, 0.2),)), seed=0)
    sim.set_pose(start)
    planner = GlobalPlanner((20.0, 0.0), start, cfg)
    planner.integrate_scan(start, sim.scan())
    planner.integrate_scan(Pose2D(2.0, 0.0, 0.0), np.full(720, 30.0))  # moved 2 m > 1.5 m
    assert planner.origin[0] == pytest.approx(-1.0)
    box_cell = planner.cell(np.array([0.91, 0.0]))
    assert planner.grid[tuple(box_cell)] == OCCUPIED


def test_occupied_near_gives_remembered_hits_in_the_base_frame():
    # seen from the start, then the robot turns its back on the box: the map still has it
    box = Box("b", 1.0, 0.0, 0.0, 0.2, 0.2)
    sim = Simulator(World("box", boxes=(box,)), seed=0)
    start = Pose2D(0.0, 0.0, 0.0)
    sim.set_pose(start)
    planner = GlobalPlanner((20.0, 0.0), start)
    planner.integrate_scan(start, sim.scan())
    facing_away = Pose2D(0.0, 0.0, math.pi)
    points = planner.occupied_near(facing_away, 2.0)
    assert len(points) > 3
    # the box's near face (x = 0.9 in the world) lies 0.9 m behind the turned robot
    np.testing.assert_allclose(points[:, 0], -0.9, atol=0.05)
    assert np.abs(points[:, 1]).max() <= 0.1 + 0.05
    assert len(planner.occupied_near(facing_away, 0.5)) == 0  # outside the radius
