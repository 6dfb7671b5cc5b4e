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
``ros_jackal_ext difficulty`` is registered here (:func:`add_parser`).
"""

from __future__ import annotations

import argparse
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ros_jackal_ext.atomic import atomic_savefig
from ros_jackal_ext.envs.env_config import EnvConfig
from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.sim.geometry import World

__all__ = ["WorldDifficulty", "add_parser", "plot_difficulty", "world_difficulty"]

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
    # heavy (scipy, numba, shapely): imported when measuring, so the CLI's --help stays fast
    import shapely

    from ros_jackal_ext.envs.tasks import RandomTask
    from ros_jackal_ext.sim.optimal import VisibilityGraph, grown_obstacles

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
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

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


def add_parser(subparsers: Any) -> None:
    """Register ``difficulty``."""
    p = subparsers.add_parser("difficulty", help="detour of each world's randomized tasks, "
                                                 "optionally against training success")
    p.add_argument("worlds", nargs="*", help="worlds (default: the --config's env.worlds)")
    p.add_argument("--config", type=Path, default=None,
                   help="run config whose env.kwargs define the task (default: env defaults)")
    p.add_argument("--tasks", type=int, default=200, help="tasks sampled per world (default 200)")
    p.add_argument("--seed", type=int, default=0, help="sampling seed (default 0)")
    p.add_argument("--logdir", type=Path, default=None,
                   help="training log: add each world's success (mean of its last 5 logs)")
    p.add_argument("-o", "--output", type=Path, default=None,
                   help="PNG of success against detour (needs --logdir)")
    p.set_defaults(func=_difficulty)


def _difficulty(args: argparse.Namespace) -> int:
    from ros_jackal_ext.envs.env_config import env_config
    from ros_jackal_ext.paths import resolve_world
    from ros_jackal_ext.sim.sdf import load_world
    from ros_jackal_ext.training.config import load_run_config
    from ros_jackal_ext.training.curves import load_scalars
    from ros_jackal_ext.training.tensorboard import world_tag

    if args.tasks < 1:
        msg = f"expected an integer >= 1, got {args.tasks}"
        raise ConfigError(msg, where="difficulty", field="--tasks")
    if args.output is not None and args.logdir is None:
        msg = "expected --logdir with --output (the figure plots training success)"
        raise ConfigError(msg, where="difficulty", field="--output")
    run = load_run_config(args.config) if args.config else None
    worlds = list(args.worlds) or (list(run.env.worlds) if run else [])
    if not worlds:
        msg = "expected WORLD arguments or a --config with env.worlds, got neither"
        raise ConfigError(msg, where="difficulty", field="worlds")
    kwargs = {k: v for k, v in (run.env.kwargs if run else {}).items() if k.startswith("task_")}
    config = env_config(kwargs, where=str(args.config or "difficulty"))
    tags = {name: f"{world_tag(name)}/Success" for name in worlds}
    logged = load_scalars(args.logdir, list(tags.values())) if args.logdir else {}
    rows, success = [], {}
    print(f"{'world':<16}{'detour mean':>12}{'detour p90':>12}{'blocked':>9}{'clutter':>9}"
          + (f"{'success':>9}" if args.logdir else ""))
    for name in worlds:
        world = load_world(resolve_world(name))
        row = world_difficulty(world, config, args.tasks, args.seed)
        rows.append(row)
        line = (f"{row.world:<16}{row.detour_mean:>12.3f}{row.detour_p90:>12.3f}"
                f"{row.blocked:>9.2f}{row.clutter:>9.3f}")
        if args.logdir:
            success[row.world] = float(logged[tags[name]][1][-5:].mean())
            line += f"{success[row.world]:>9.2f}"
        print(line)
    if args.output is not None:
        print(f"-> {plot_difficulty(rows, success, args.output)}")
    return 0
