"""Random test paths drawn like the training tasks: ``ros_jackal_ext paths sample``.

Start and goal come from the env's own sampler (:class:`~ros_jackal_ext.envs.tasks.RandomTask`:
``min``-``max`` m apart, both ``clearance`` m from every obstacle surface, joined by a path for
the footprint's inscribed disk), so a held-out task differs from a training task only in its
world and its seed. Each pair is kept only if the evaluation's robot disk (r = 0.333 m, as
race.yaml) can reach the goal, and its optimal distance is stored as race.yaml stores it.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from shapely.geometry import Point

from ros_jackal_ext.errors import ConfigError, TaskSamplingError
from ros_jackal_ext.evaluation.optimal import (
    CIRCUMSCRIBED_RADIUS,
    VisibilityGraph,
    grown_obstacles,
)
from ros_jackal_ext.evaluation.paths import PathSet, TestPath

__all__ = ["SampleSpec", "sample_paths"]


@dataclass(frozen=True)
class SampleSpec:
    """How ``paths sample`` draws tasks (defaults: the thesis's training task)."""

    count: int = 10
    """Tasks per world."""
    min_distance: float = 8.0
    """Least |start - goal| (m), the env's task_min_distance."""
    max_distance: float = 11.0
    """Greatest |start - goal| (m), the env's task_max_distance."""
    clearance: float = 1.7
    """Least distance (m) from start and goal to every obstacle surface (task_clearance)."""
    seed: int = 0
    """World k of the list draws from ``numpy.random.default_rng([seed, k])``."""
    path_radius: float = 0.215
    """Disk the env's sampler requires along a start-goal path (task_path_radius)."""
    robot_radius: float = CIRCUMSCRIBED_RADIUS
    """Disk of the optimal distance (m); pairs it cannot drive are redrawn."""
    max_tries: int = 100_000
    """Candidate pairs per draw (task_max_tries)."""
    max_redraws: int = 50
    """Redraws per task when the robot disk cannot reach the goal (or a point is outside)."""
    inside_hull: bool = False
    """Keep start and goal inside the convex hull of the obstacles: a world that is not
    enclosed (race) has sampling-area corners outside its track."""


def sample_paths(worlds: Sequence[str], spec: SampleSpec, *, name_prefix: str = "") -> PathSet:
    """``spec.count`` tasks in each world, named ``<prefix><world file stem>_<k>`` (k from 1).

    Raises:
        ConfigError: a bad count or distance range.
        TaskSamplingError: a world admits no such task (the env sampler's message), or the robot
            disk cannot reach the goal of ``max_redraws`` pairs in a row.
    """
    from ros_jackal_ext.envs.tasks import RandomTask
    from ros_jackal_ext.paths import resolve_world
    from ros_jackal_ext.sim.sdf import load_world

    if spec.count < 1:
        msg = f"expected an integer >= 1, got {spec.count}"
        raise ConfigError(msg, where="paths sample", field="--count")
    if not 0 < spec.min_distance <= spec.max_distance:
        msg = f"expected 0 < --min <= --max, got {spec.min_distance:g} and {spec.max_distance:g}"
        raise ConfigError(msg, where="paths sample", field="--min")
    out: list[TestPath] = []
    stems = [Path(w).name.removesuffix(".world") for w in worlds]  # heldout/heldout_3 -> heldout_3
    labels = stems if len(set(stems)) == len(stems) else [
        str(w).removesuffix(".world").replace("/", "_") for w in worlds]
    for index, name in enumerate(worlds):
        world = load_world(resolve_world(name))
        sampler = RandomTask(world, min_distance=spec.min_distance,
                             max_distance=spec.max_distance, clearance=spec.clearance,
                             path_radius=spec.path_radius, max_tries=spec.max_tries)
        graph = VisibilityGraph(world, spec.robot_radius)
        hull = grown_obstacles(world, 0.0).convex_hull if spec.inside_hull else None
        rng = np.random.default_rng([spec.seed, index])
        label = labels[index]
        for k in range(spec.count):
            for _ in range(spec.max_redraws):
                start_pose, goal_pose = sampler.sample(rng)
                # the file keeps 3 decimals: compute the optimal distance for what it stores
                start = (round(start_pose.x, 3), round(start_pose.y, 3), round(start_pose.yaw, 3))
                goal = (round(goal_pose.x, 3), round(goal_pose.y, 3))
                ends = (Point(start[:2]), Point(goal))
                if hull is not None and not all(hull.contains(q) for q in ends):
                    continue
                try:
                    length = graph.shortest_path((start[0], start[1]), goal).length
                except TaskSamplingError:  # the 0.333 m disk cannot pass where 0.215 m can
                    continue
                break
            else:
                msg = (f"expected a task the {spec.robot_radius:.3f} m robot disk can drive, got "
                       f"none in {spec.max_redraws} draws")
                raise TaskSamplingError(msg, where=name, field="task")
            out.append(TestPath(
                f"{name_prefix}{label}_{k + 1}", start, goal,
                round(length, 3), name,
                f"random task: {spec.min_distance:g}-{spec.max_distance:g} m apart, "
                f"{spec.clearance:g} m clearance"))
    default = worlds[0] if len(set(worlds)) == 1 else ""
    return PathSet(tuple(out), default, spec.robot_radius)
