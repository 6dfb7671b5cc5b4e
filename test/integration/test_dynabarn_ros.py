"""A DynaBARN world over real ROS: the sim node loads it with ``~plugins`` (issue 29, item 5).

The plugin-animated cylinders of a shared DynaBARN world move on /gazebo/model_states as in the
in-process simulator, and the ROS backend's episodes equal the in-process ones.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest
from rosutil import REPO, wait_for_service

from ros_jackal_ext.envs.backends import SimBackend
from ros_jackal_ext.ros.ros_backend import RosBackend
from ros_jackal_ext.sim.geometry import Pose2D

pytestmark = [pytest.mark.ros, pytest.mark.shared]

SHARED = Path(os.environ.get("ROS_JACKAL_EXT_SHARED") or REPO.parent / "shared")
DYNABARN = SHARED / "reference_worlds" / "dynabarn"
WORLD = DYNABARN / "world_0.world"
START = Pose2D(11.0, 0.0, 3.14)  # the challenge's DynaBARN start


@pytest.fixture(scope="module")
def backend(launch):
    launch("sim.launch", world=str(WORLD), realtime="false", lockstep_period=0.2,
           plugins=str(DYNABARN / "plugins"))
    wait_for_service("/gazebo/unpause_physics")
    backend = RosBackend(mode="connect", plugins=str(DYNABARN / "plugins"))
    backend.load_world(str(WORLD))
    yield backend
    backend.close()


def test_the_plugin_cylinders_move_on_model_states_as_in_process(backend) -> None:
    sim = SimBackend(plugins=DYNABARN / "plugins")
    world = sim.load_world(str(WORLD))
    assert len(world.actors) >= 11  # the README: 11-23 moving cylinders per world
    rng = np.random.default_rng(3)
    ros_t, sim_t = backend.reset(START), sim.reset(START)
    np.testing.assert_array_equal(ros_t.scan, sim_t.scan)
    moved = 0.0
    first = {s.name: (s.x, s.y) for s in sim.dynamic_states()}
    for _ in range(25):
        v, w = rng.uniform([0.0, -1.0], [1.0, 1.0])
        ros_t, sim_t = backend.step(v, w, 0.2), sim.step(v, w, 0.2)
        np.testing.assert_array_equal(ros_t.scan, sim_t.scan)
        assert (ros_t.pose.x, ros_t.pose.y) == (sim_t.pose.x, sim_t.pose.y)
        assert ros_t.collision_count == sim_t.collision_count
        ours = {s.name: s for s in backend.dynamic_states()}
        theirs = sim.dynamic_states()
        assert set(ours) == {s.name for s in theirs if s.present}
        for s in theirs:
            assert (ours[s.name].x, ours[s.name].y) == pytest.approx((s.x, s.y), abs=1e-9)
            moved = max(moved, float(np.hypot(s.x - first[s.name][0], s.y - first[s.name][1])))
    assert moved > 0.5  # five seconds of the animations: the cylinders did move
