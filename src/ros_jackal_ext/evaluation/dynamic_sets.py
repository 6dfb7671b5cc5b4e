"""The dynamic test sets of issue 15, fixed before any dynamic model is trained.

``ros_jackal_ext dynamic-sets`` writes (``--check`` compares instead):

* ``worlds/dynamic/corridor.world``: a DynaBARN-like corridor, 24 x 8 m inside walls of 0.2 m
  boxes, no static obstacle inside (the crossing cylinders are the test);
* ``configs/paths/dynamic_corridor.yaml``: 50 tasks from one end to the other, start
  (-10, y, 0) and goal (10, y) with y drawn in [-2, 2] m (20 m apart), and 10 cylinders of
  radius 0.2-0.4 m at 0.3-1.0 m/s, ``bounce`` (they cross the corridor, reflecting off its walls
  and ends), each task's draw pinned by its ``seed``;
* ``configs/paths/dynamic_heldout.yaml``: the 100 held-out tasks of
  ``configs/paths/heldout_worlds.yaml`` (worlds/heldout/) with 8 cylinders of radius 0.2-0.4 m at
  0.2-1.0 m/s, ``bounce``, seeded likewise.

Neither set may be named by a training config (test/sim/test_heldout_worlds.py); the training
distribution of ``configs/td3_dynamic.yaml`` covers these parameters without being them.
"""

from __future__ import annotations

import argparse
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.evaluation.optimal import VisibilityGraph
from ros_jackal_ext.evaluation.paths import PathSet, TestPath, format_paths, load_paths
from ros_jackal_ext.paths import configs_dir, package_root
from ros_jackal_ext.sim.geometry import Bounds, Box, Pose2D, World

__all__ = ["CORRIDOR_SEED", "CORRIDOR_SPEC", "HELDOUT_DYNAMIC_SEED", "HELDOUT_SPEC",
           "add_parser", "corridor_paths", "corridor_world", "dynamic_set_files",
           "heldout_dynamic_paths", "plot_tracks"]

CORRIDOR_LENGTH_M, CORRIDOR_WIDTH_M, WALL_M = 24.0, 8.0, 0.2
CORRIDOR_SPEC: dict[str, Any] = {"count": 10, "radius": [0.2, 0.4], "speed": [0.3, 1.0],
                                 "motion": "bounce"}
"""Issue 15's corridor set: 10 cylinders, r 0.2-0.4 m, 0.3-1.0 m/s, bounce."""
HELDOUT_SPEC: dict[str, Any] = {"count": 8, "radius": [0.2, 0.4], "speed": [0.2, 1.0],
                                "motion": "bounce"}
"""Issue 15's held-out set: 8 cylinders, r 0.2-0.4 m, 0.2-1.0 m/s, bounce."""
CORRIDOR_SEED = 151_000
"""Task k of the corridor set has seed CORRIDOR_SEED + k (its y and its obstacles)."""
HELDOUT_DYNAMIC_SEED = 152_000
"""Task k of the dynamic held-out set has seed HELDOUT_DYNAMIC_SEED + k."""
CORRIDOR_TASKS = 50


def corridor_world() -> World:
    """The 24 x 8 m corridor: four walls (their inner faces at x = +-12, y = +-4), nothing else."""
    hx, hy, t = CORRIDOR_LENGTH_M / 2, CORRIDOR_WIDTH_M / 2, WALL_M
    walls = (Box("wall_north", 0.0, hy + t / 2, 0.0, 2 * hx + 2 * t, t, 1.0),
             Box("wall_south", 0.0, -hy - t / 2, 0.0, 2 * hx + 2 * t, t, 1.0),
             Box("wall_east", hx + t / 2, 0.0, 0.0, t, 2 * hy, 1.0),
             Box("wall_west", -hx - t / 2, 0.0, 0.0, t, 2 * hy, 1.0))
    return World("corridor", boxes=walls, bounds=Bounds(-hx - t, -hy - t, hx + t, hy + t))


def corridor_paths(world: str = "dynamic/corridor") -> PathSet:
    """The 50 corridor tasks (module docstring)."""
    graph = VisibilityGraph(corridor_world())
    tasks = []
    for k in range(1, CORRIDOR_TASKS + 1):
        seed = CORRIDOR_SEED + k
        y = round(float(np.random.default_rng(seed).uniform(-2.0, 2.0)), 3)
        start, goal = (-10.0, y, 0.0), (10.0, y)
        length = graph.shortest_path(start[:2], goal).length
        tasks.append(TestPath(f"corridor_{k}", start, goal, round(length, 3), world,
                              "20 m down the corridor through 10 crossing cylinders",
                              None, seed))
    return PathSet(tuple(tasks), world, description=(
        "Dynamic corridor (issue 15): 24 x 8 m, 20 m end to end, 10 crossing cylinders "
        "(r 0.2-0.4 m, 0.3-1.0 m/s, bounce) drawn per task seed; never used in training"),
        dynamic_obstacles=CORRIDOR_SPEC)


def heldout_dynamic_paths() -> PathSet:
    """The 100 held-out tasks with 8 moving cylinders each (module docstring)."""
    static = load_paths(configs_dir() / "paths" / "heldout_worlds.yaml")
    tasks = tuple(replace(p, name=f"dynamic_{p.name}", seed=HELDOUT_DYNAMIC_SEED + k,
                          description="held-out task with 8 moving cylinders")
                  for k, p in enumerate(static.paths, start=1))
    return PathSet(tasks, "", static.clearance, description=(
        "Dynamic held-out tasks (issue 15): the 100 tasks of heldout_worlds.yaml with 8 moving "
        "cylinders (r 0.2-0.4 m, 0.2-1.0 m/s, bounce) drawn per task seed; never used in "
        "training"), dynamic_obstacles=HELDOUT_SPEC)


_HEADER = """Written by: ros_jackal_ext dynamic-sets (src/ros_jackal_ext/evaluation/dynamic_sets.py)
{what}
Each task's moving obstacles are drawn from [seed, run seed] (evaluate --seed 0: run k draws
[seed, k]); dynamic_obstacles is the env's keyword (envs/dynamic_obstacles.py)."""


def dynamic_set_files() -> dict[Path, str]:
    """Repository-relative path -> text of every file ``dynamic-sets`` writes."""
    from ros_jackal_ext.sim.sdf import world_to_sdf

    return {
        Path("worlds/dynamic/corridor.world"): world_to_sdf(corridor_world()),
        Path("configs/paths/dynamic_corridor.yaml"): format_paths(corridor_paths(), _HEADER.format(
            what="50 corridor tasks, start (-10, y) -> goal (10, y), y in [-2, 2] m per seed.")),
        Path("configs/paths/dynamic_heldout.yaml"): format_paths(
            heldout_dynamic_paths(), _HEADER.format(
                what="The 100 held-out tasks of heldout_worlds.yaml, 8 moving cylinders each.")),
    }


def plot_tracks(out: str | Path, seconds: float = 20.0) -> None:
    """docs/images/dynamic_tracks.png: the first task of each set and its obstacles' tracks.

    The robot stands at the start; each obstacle is drawn where it is after ``seconds`` (with its
    velocity arrow) and its track since the reset dotted, as the first run ([seed, 0]) draws it.
    """
    import matplotlib.pyplot as plt

    from ros_jackal_ext.atomic import atomic_savefig
    from ros_jackal_ext.envs.dynamic_obstacles import draw_obstacles, parse_dynamic_obstacles
    from ros_jackal_ext.envs.env_config import EnvConfig
    from ros_jackal_ext.paths import resolve_world
    from ros_jackal_ext.sim.render import render_world
    from ros_jackal_ext.sim.sdf import load_world
    from ros_jackal_ext.sim.simulator import Simulator

    tasks = [load_paths(configs_dir() / "paths" / f"{name}.yaml").paths[0]
             for name in ("dynamic_corridor", "dynamic_heldout")]
    fig, axes = plt.subplots(1, 2, figsize=(14, 5.2), dpi=110,
                             gridspec_kw={"width_ratios": [2.1, 1.2]})
    for ax, task in zip(axes, tasks, strict=True):
        world = load_world(resolve_world(task.world))
        start, goal = Pose2D(*task.start), Pose2D(*task.goal, 0.0)
        spec = parse_dynamic_obstacles(task.dynamic_obstacles)
        if spec is None or task.seed is None:
            msg = "expected a seeded task with moving obstacles, got none"
            raise ConfigError(msg, where=task.name, field="dynamic_obstacles")
        obstacles = draw_obstacles(spec, world, start, goal, np.random.default_rng([task.seed, 0]),
                                   keep_out=EnvConfig().task_clearance, horizon=seconds)
        sim = Simulator(world)
        sim.set_dynamic_obstacles(obstacles)
        sim.set_pose(start)
        tracks: dict[str, list[tuple[float, float]]] = {o.name: [] for o in obstacles}
        for _ in range(round(seconds / 0.2)):
            for state in sim.dynamic_states():
                tracks[state.name].append((state.x, state.y))
            sim.step(0.0, 0.0, 0.2)
        render_world(world, pose=start, start=task.start[:2], goal=task.goal, ax=ax,
                     dynamic=sim.dynamic_states(),
                     tracks={k: np.array(v) for k, v in tracks.items()},
                     title=f"{task.name}: {len(obstacles)} moving cylinders, {seconds:g} s")
        ax.legend(loc="upper right", fontsize=7, framealpha=0.85)
        ax.title.set_fontsize(10)
    fig.suptitle("Dynamic test sets (issue 15): first task of each, robot standing at the start; "
                 "obstacles where they are after the tracks (dotted), velocity arrows over 1 s",
                 fontsize=10)
    fig.tight_layout()
    atomic_savefig(fig, out, bbox_inches="tight")
    plt.close(fig)


def add_parser(subparsers: Any) -> None:
    """Register ``dynamic-sets``."""
    p = subparsers.add_parser("dynamic-sets", help="write (or --check) the dynamic test sets: "
                              "worlds/dynamic/corridor.world and configs/paths/dynamic_*.yaml")
    p.add_argument("--root", type=Path, default=None,
                   help="repository root to write under (default: this package's)")
    p.add_argument("--check", action="store_true",
                   help="compare the files with the generator instead of writing them")
    p.add_argument("--figure", type=Path, default=None, metavar="PNG",
                   help="also draw the first task of each set with its obstacles' tracks "
                        "(docs/images/dynamic_tracks.png)")
    p.set_defaults(func=_run)


def _run(args: argparse.Namespace) -> int:
    from ros_jackal_ext.atomic import atomic_write_text

    root = args.root if args.root is not None else package_root()
    stale = []
    for rel, text in dynamic_set_files().items():
        path = root / rel
        if args.check:
            if not path.is_file() or path.read_text(encoding="utf-8") != text:
                stale.append(str(rel))
            continue
        path.parent.mkdir(parents=True, exist_ok=True)
        atomic_write_text(path, text)
        print(f"wrote {path}")
    if stale:
        msg = f"expected the generator's files, got stale ones: {', '.join(stale)}"
        raise ConfigError(msg, where="dynamic-sets --check", field="files")
    if args.figure is not None:
        plot_tracks(args.figure)
        print(f"wrote {args.figure}")
    return 0
