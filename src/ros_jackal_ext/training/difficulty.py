"""How hard a world's randomized tasks are for a mapless policy: the detour each task needs.

The policy sees only a LiDAR scan clipped at ``laser_clip`` (5 m) and the goal's direction. A
goal behind a long wall makes it drive away from the goal first, which the progress reward
(eq. 4.1) punishes. The ratio of the shortest drivable path (the evaluation's visibility graph,
obstacles grown by the robot's circumscribed radius) to the straight line measures that detour
per task. Clutter is the other difficulty: a dense cylinder field needs almost no detour but many
tight passes, so the share of a 1 m band around the shortest path covered by obstacles is measured
too. Reading per-world training success against both explains which worlds hold a run back.

It lives with training because its inputs do: a run config's worlds and task settings, and the
run's TensorBoard log. It uses the simulator's visibility graph (``sim.optimal``, which
evaluation's optimal distances come from too), so training imports nothing from evaluation.
``ros_jackal_ext difficulty`` (training/commands.py) prints and plots what it measures.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # the backend before pyplot is imported
import matplotlib.pyplot as plt
import numpy as np
import shapely

from ros_jackal_ext.atomic import atomic_savefig
from ros_jackal_ext.envs.env_config import EnvConfig
from ros_jackal_ext.envs.tasks import RandomTask
from ros_jackal_ext.sim.geometry import World
from ros_jackal_ext.sim.optimal import VisibilityGraph, grown_obstacles

__all__ = ["WorldDifficulty", "plot_difficulty", "world_difficulty"]

DETOUR_THRESHOLD = 1.05
"""A task counts as blocked when its shortest path is 5 % longer than the straight line (grazing a
grown obstacle adds far less; going round a wall adds far more)."""

BAND = 1.0
"""Half-width (m) of the band around the shortest path whose obstacle cover is the clutter."""


@dataclass(frozen=True)
class WorldDifficulty:
    """Detour statistics of ``tasks`` sampled tasks in one world."""

    world: str
    tasks: int
    detour_mean: float
    """Mean of shortest drivable path / straight-line distance (1.0: every goal in sight)."""
    detour_p90: float
    """90th percentile of the same ratio."""
    blocked: float
    """Fraction of tasks whose shortest path is DETOUR_THRESHOLD times the straight line or more."""
    clutter: float
    """Mean share of the band (BAND either side) around the shortest path covered by obstacles."""


def world_difficulty(world: World, config: EnvConfig, tasks: int, seed: int) -> WorldDifficulty:
    """Sample ``tasks`` start-goal pairs with the env's own sampler and measure their detours.

    The sampler is the env's (same distance range, clearance and path check), so the numbers
    describe exactly the tasks training draws from this world.
    """
    sampler = RandomTask(world, min_distance=config.task_min_distance,
                         max_distance=config.task_max_distance, clearance=config.task_clearance,
                         path_radius=config.task_path_radius, max_tries=config.task_max_tries)
    graph = VisibilityGraph(world)
    obstacles = grown_obstacles(world, 0.0)
    rng = np.random.default_rng(seed)
    ratios, clutter = np.empty(tasks), np.empty(tasks)
    for k in range(tasks):
        start, goal = sampler.sample(rng)
        line = float(np.hypot(goal.x - start.x, goal.y - start.y))
        path = graph.shortest_path((start.x, start.y), (goal.x, goal.y))
        ratios[k] = path.length / line
        band = shapely.LineString(path.points).buffer(BAND)
        clutter[k] = band.intersection(obstacles).area / band.area
    return WorldDifficulty(world.name, tasks, float(ratios.mean()),
                           float(np.quantile(ratios, 0.9)),
                           float(np.mean(ratios >= DETOUR_THRESHOLD)), float(clutter.mean()))


def plot_difficulty(rows: Sequence[WorldDifficulty], success: Mapping[str, float],
                    output: str | Path) -> Path:
    """Per-world training success against the detour (left) and the clutter (right)."""
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), sharey=True, constrained_layout=True)
    shown = [r for r in rows if r.world in success]
    y = [success[r.world] for r in shown]
    panels = ((axes[0], [r.detour_mean for r in shown],
               "mean detour: shortest drivable path / straight line"),
              (axes[1], [r.clutter for r in shown],
               f"clutter: obstacle share of a {BAND:g} m band around the path"))
    for ax, x, label in panels:
        ax.scatter(x, y, color="tab:blue")
        for r, xi, yi in zip(shown, x, y, strict=True):
            ax.annotate(r.world.removeprefix("world_"), (xi, yi), textcoords="offset points",
                        xytext=(4, 3), fontsize=8)  # world_3 -> "3": the cluster stays legible
        ax.set_xlabel(label)
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("training success (last logs of each world)")
    fig.suptitle("Per-world success against task difficulty (dots: world number)")
    axes[0].set_ylim(-0.02, 1.05)
    out = Path(output)
    atomic_savefig(fig, out, format="png", dpi=120)
    plt.close(fig)
    return out
