"""Trajectory figures like thesis Figs. 4.2-4.6: world, optimal path, driven runs, collisions, plan.

Each run is a :class:`RunTrace`. :func:`plot_path` draws one test path with all its runs (one PNG
per path); :func:`plot_comparison` draws a grid with one panel per path and the runs of several
result sets in different colours (``compare``); :func:`plot_tracks` draws the dynamic test sets'
obstacle tracks (``dynamic-sets --figure``). matplotlib's Agg backend, nothing shown.
"""

from __future__ import annotations

import textwrap
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import NamedTuple

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from ros_jackal_ext.atomic import atomic_savefig
from ros_jackal_ext.envs.dynamic_obstacles import draw_obstacles, parse_dynamic_obstacles
from ros_jackal_ext.envs.env_config import EnvConfig
from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.evaluation.path_sets import TestPath, load_paths
from ros_jackal_ext.paths import configs_dir, resolve_world
from ros_jackal_ext.sim.geometry import Pose2D, World
from ros_jackal_ext.sim.render import draw_dynamic, draw_world, render_world
from ros_jackal_ext.sim.sdf import load_world
from ros_jackal_ext.sim.simulator import Simulator

__all__ = ["RunTrace", "plot_comparison", "plot_path", "plot_path_set", "plot_tracks"]

_COLORS = ("tab:red", "tab:blue", "tab:purple", "tab:orange", "tab:brown")


class RunTrace(NamedTuple):
    """What a figure shows of one run: (x, y) arrays in metres."""

    trajectory: np.ndarray  # [N, 2]
    collisions: np.ndarray  # [K, 2]
    plan: np.ndarray  # [M, 2], empty without the planner
    score: float


def _draw(ax: Axes, world: World, path: TestPath, optimal: np.ndarray,
          runs: Mapping[str, Sequence[RunTrace]], *, score_in_legend: bool = True) -> None:
    draw_world(ax, world, margin=1.0, show_bounds=False)
    ax.plot(*optimal.T, color="tab:green", lw=1.5, ls="--", label="optimal path", zorder=3)
    for color, (label, traces) in zip(_COLORS, runs.items(), strict=False):
        for k, trace in enumerate(traces):
            first = k == 0
            if len(trace.plan):
                ax.plot(*trace.plan.T, color=color, lw=0.8, ls=":", alpha=0.9, zorder=3,
                        label=f"{label} last plan" if first else None)
            ax.plot(*trace.trajectory.T, color=color, lw=1.4, alpha=0.85, zorder=4,
                    label=f"{label} ({trace.score:.1f}%)" if first and len(traces) == 1
                    and score_in_legend else (label if first else None))
            if len(trace.collisions):
                ax.scatter(trace.collisions[:, 0], trace.collisions[:, 1], marker="x", s=60,
                           color="black", zorder=6,
                           label="collision" if first and color == _COLORS[0] else None)
    ax.scatter(path.start[0], path.start[1], marker="o", s=50, color="tab:green", zorder=5,
               label="start")
    ax.scatter(*path.goal, marker="*", s=140, color="gold", edgecolor="black", zorder=5,
               label="goal")
    shown = [optimal, np.array([path.start[:2], path.goal])]
    shown += [t.trajectory for traces in runs.values() for t in traces if len(t.trajectory)]
    _include(ax, np.vstack(shown))
    title = f"{path.name}: {path.description}" if path.description else path.name
    ax.set_title(textwrap.fill(title, 55), fontsize=9)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")


def plot_path(out: str | Path, world: World, path: TestPath, optimal: np.ndarray,
              traces: Sequence[RunTrace], label: str = "run",
              tracks: Mapping[str, np.ndarray] | None = None) -> None:
    """One PNG: a test path's world, optimal path and every run of it.

    ``tracks``: moving obstacle name -> its (x, y) over a run, drawn dotted (issue 15).
    """
    fig, ax = plt.subplots(figsize=(9.0, 7.5))
    if tracks:
        draw_dynamic(ax, (), dict(tracks))
    _draw(ax, world, path, optimal, {label: traces})
    # outside the axes: inside, it covered whatever lay in its corner (BARN's goal star)
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0, fontsize=7)
    fig.tight_layout()
    _save(fig, out)


def plot_path_set(out: str | Path, world: World, paths: Sequence[TestPath],
                  optimal: Mapping[str, np.ndarray]) -> None:
    """One PNG like thesis Fig. 4.1: every start-goal pair of one world and its optimal path."""
    fig, ax = plt.subplots(figsize=(8, 8))
    draw_world(ax, world, margin=1.0, show_bounds=False)
    cmap = plt.get_cmap("tab10")
    for k, path in enumerate(paths):
        color = cmap(k % 10)
        ax.plot(*optimal[path.name].T, color=color, lw=1.3, ls="--", alpha=0.8)
        ax.scatter(*path.start[:2], marker="o", s=40, color=color, edgecolor="black", zorder=5)
        ax.scatter(*path.goal, marker="*", s=130, color=color, edgecolor="black", zorder=5)
        ax.annotate(f"{k + 1}", path.start[:2], textcoords="offset points", xytext=(4, 4),
                    fontsize=9, weight="bold")
        ax.annotate(f"{k + 1}", path.goal, textcoords="offset points", xytext=(4, 4),
                    fontsize=9, weight="bold", color="dimgray")
    ax.set_title(f"{world.name}: start (circle) and goal (star) of each path, optimal paths dashed",
                 fontsize=9)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    fig.tight_layout()
    _save(fig, out)


def plot_comparison(out: str | Path, worlds: Mapping[str, World], paths: Sequence[TestPath],
                    optimal: Mapping[str, np.ndarray],
                    runs: Mapping[str, Mapping[str, Sequence[RunTrace]]]) -> None:
    """One PNG, a panel per path, the runs of each labelled result set in its own colour.

    ``runs[label][path name]`` lists that set's runs of the path.
    """
    cols = min(len(paths), 4)
    rows = -(-len(paths) // cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4.6 * cols, 4.6 * rows), squeeze=False)
    for ax, path in zip(axes.flat, paths, strict=False):
        sets = {label: by_path.get(path.name, ()) for label, by_path in runs.items()}
        # one figure legend serves every panel, so each panel states its own metrics
        _draw(ax, worlds[path.world], path, optimal[path.name], sets, score_in_legend=False)
        metrics = [f"{label}: {np.mean([t.score for t in traces]):.0f} %"
                   for label, traces in sets.items() if traces]
        ax.text(0.02, 0.98, "\n".join(metrics), transform=ax.transAxes, va="top", fontsize=7,
                bbox={"boxstyle": "round", "facecolor": "white", "alpha": 0.85}, zorder=7)
    for ax in list(axes.flat)[len(paths):]:
        ax.axis("off")
    handles, names = axes.flat[0].get_legend_handles_labels()
    fig.legend(handles, names, loc="lower center", ncol=min(len(names), 6), fontsize=8)
    fig.tight_layout(rect=(0, 0.04, 1, 1))
    _save(fig, out)


def plot_tracks(out: str | Path, seconds: float = 20.0) -> None:
    """docs/images/dynamic_tracks.png: the first task of each set and its obstacles' tracks.

    The robot stands at the start; each obstacle is drawn where it is after ``seconds`` (with its
    velocity arrow) and its track since the reset dotted, as the first run ([seed, 0]) draws it.
    """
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


def _include(ax: Axes, points: np.ndarray, margin: float = 1.0) -> None:
    """Widen the view (set by draw_world to the world) to show ``points`` too (BARN's goal)."""
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    lo, hi = points.min(axis=0) - margin, points.max(axis=0) + margin
    ax.set_xlim(min(x0, lo[0]), max(x1, hi[0]))
    ax.set_ylim(min(y0, lo[1]), max(y1, hi[1]))


def _save(fig: Figure, out: str | Path) -> None:
    atomic_savefig(fig, out, format="png", dpi=110)
    plt.close(fig)
