"""Test-path files (configs/paths/*.yaml): start-goal pairs with their optimal distances.

A file reads as a scene description::

    world: race                   # default world of every path (name in worlds/ or a path)
    clearance: 0.333              # m, disk radius the optimal distances were computed for
    paths:
      - name: path_1
        description: short direct route along the central corridor
        start: [-5.0, -1.25, 0.23]  # x m, y m, yaw rad
        goal: [-0.5, -0.2]          # x m, y m
        optimal_distance: 4.621     # m, evaluation.optimal (visibility graph)

Unknown keys are errors that suggest the nearest valid key (difflib, via ``config.from_dict``).

Moving obstacles (issue 15): a path's ``dynamic_obstacles`` (or the file's, for every path
without its own) is the env's keyword (envs/dynamic_obstacles.py: a count or a mapping of
ranges); a path's ``seed`` pins their draw, so the test set is the same for every model (the
runner draws from ``[seed, run seed]``)::

    dynamic_obstacles: {count: 8, radius: [0.2, 0.4], speed: [0.2, 1.0], motion: bounce}
    paths:
      - name: task_1
        seed: 1001                 # draw of this task's moving obstacles
:func:`format_paths` writes the same layout, so generated files keep the unit comments.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ros_jackal_ext.config import from_dict, load_yaml, spec
from ros_jackal_ext.envs.dynamic_obstacles import DynamicObstaclesSpec, parse_dynamic_obstacles
from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.evaluation.optimal import CIRCUMSCRIBED_RADIUS, OptimalPath, VisibilityGraph
from ros_jackal_ext.paths import configs_dir, resolve_world

__all__ = ["PathSet", "TestPath", "format_paths", "load_paths", "optimal_paths"]


@dataclass(frozen=True)
class TestPath:
    """One evaluation task: drive from ``start`` to ``goal`` in ``world``."""

    __test__ = False  # not a pytest class, despite the name

    name: str = spec(doc="unique label, e.g. path_4")
    start: tuple[float, float, float] = spec(doc="start pose: x (m), y (m), yaw (rad)")
    goal: tuple[float, float] = spec(doc="goal position: x (m), y (m)")
    optimal_distance: float = spec(doc="shortest collision-free path length (m)", low=0.0,
                                   low_open=True)
    world: str = spec("", doc="world name or path; default: the file's world")
    description: str = spec("", doc="what the path tests")
    dynamic_obstacles: int | dict[str, Any] | DynamicObstaclesSpec | None = spec(  # noqa: RUF009
        None, doc="moving obstacles (the env's dynamic_obstacles); default: the file's")
    seed: int | None = spec(None, doc="seed of the moving obstacles' draw (with the run's)")


@dataclass(frozen=True)
class PathSet:
    """A loaded path file."""

    paths: tuple[TestPath, ...] = spec(doc="the start-goal pairs")
    world: str = spec("", doc="default world of every path")
    clearance: float = spec(CIRCUMSCRIBED_RADIUS, doc="robot disk radius of optimal_distance (m)",
                            low=0.0)
    description: str = spec("", doc="what the file is for")
    dynamic_obstacles: int | dict[str, Any] | DynamicObstaclesSpec | None = spec(  # noqa: RUF009
        None, doc="moving obstacles of every path without its own (the env's keyword)")


def load_paths(path: str | Path) -> PathSet:
    """Read and validate a path file; a bare name resolves in configs/paths/.

    Raises:
        ConfigError: missing file, unknown key, bad or non-finite value, no paths, a duplicate
            name, or no world.
    """
    file = Path(path)
    if not file.is_file() and (configs_dir() / "paths" / f"{path}.yaml").is_file():
        file = configs_dir() / "paths" / f"{path}.yaml"
    loaded = from_dict(PathSet, load_yaml(file), where=file)  # NaN/inf: from_dict refuses
    if not loaded.paths:  # evaluating nothing would "succeed" with empty results
        msg = "expected at least one path, got an empty list"
        raise ConfigError(msg, where=file, field="paths")
    fixed = []
    for i, p in enumerate(loaded.paths):
        world = p.world or loaded.world
        if not world:
            msg = "expected a world (here or at the top level), got none"
            raise ConfigError(msg, where=file, field=f"paths[{i}].world")
        raw = p.dynamic_obstacles if p.dynamic_obstacles is not None else \
            loaded.dynamic_obstacles
        key = (f"paths[{i}].dynamic_obstacles" if p.dynamic_obstacles is not None
               else "dynamic_obstacles")
        dynamic = parse_dynamic_obstacles(raw, where=str(file), key=key)  # errors name the key
        fixed.append(TestPath(p.name, p.start, p.goal, p.optimal_distance, world,
                              p.description, dynamic, p.seed))
    names = [p.name for p in fixed]
    for i, name in enumerate(names):
        if name in names[:i]:
            msg = f"expected unique names, got {name!r} twice"
            raise ConfigError(msg, where=file, field=f"paths[{i}].name")
    file_dynamic = parse_dynamic_obstacles(loaded.dynamic_obstacles, where=str(file))
    return PathSet(tuple(fixed), loaded.world, loaded.clearance, loaded.description,
                   file_dynamic)


def format_paths(paths: PathSet, header: str = "") -> str:
    """YAML text of ``paths`` with a unit comment on every number (see module docstring)."""
    lines = [f"# {line}".rstrip() for line in header.strip().splitlines()]
    if paths.description:
        lines.append(f"description: {json.dumps(paths.description)}")
    if paths.world:
        lines.append(f"world: {paths.world}  # default world of every path")
    lines.append(f"clearance: {paths.clearance:.3f}  # m, robot disk radius of optimal_distance")
    file_dynamic = parse_dynamic_obstacles(paths.dynamic_obstacles, where="format_paths")
    if file_dynamic is not None:
        lines.append(f"dynamic_obstacles: {_flow(file_dynamic.to_value())}  # m, m/s, 1/s")
    lines.append("paths:")
    for p in paths.paths:
        start = ", ".join(f"{v:.3f}" for v in p.start)
        goal = ", ".join(f"{v:.3f}" for v in p.goal)
        lines.append(f"  - name: {p.name}")
        if p.world and p.world != paths.world:
            lines.append(f"    world: {p.world}")
        if p.description:
            lines.append(f"    description: {json.dumps(p.description)}")
        dynamic = parse_dynamic_obstacles(p.dynamic_obstacles, where="format_paths")
        if dynamic is not None and dynamic != file_dynamic:
            lines.append(f"    dynamic_obstacles: {_flow(dynamic.to_value())}")
        if p.seed is not None:
            lines.append(f"    seed: {p.seed}  # draw of the moving obstacles")
        lines += [f"    start: [{start}]  # x m, y m, yaw rad",
                  f"    goal: [{goal}]  # x m, y m",
                  f"    optimal_distance: {p.optimal_distance:.3f}  # m, evaluation.optimal"]
    return "\n".join(lines) + "\n"


def _flow(value: dict[str, Any]) -> str:
    """A one-line YAML flow mapping (JSON is YAML; the motion names need no quotes)."""
    return json.dumps(value).replace('"', "")


def optimal_paths(paths: PathSet) -> list[OptimalPath]:
    """Recompute every path's optimal path in its world (one visibility graph per world)."""
    from ros_jackal_ext.sim.sdf import load_world

    graphs: dict[str, VisibilityGraph] = {}
    out = []
    for p in paths.paths:
        graph = graphs.get(p.world)
        if graph is None:
            graph = VisibilityGraph(load_world(resolve_world(p.world)), paths.clearance)
            graphs[p.world] = graph
        out.append(graph.shortest_path((p.start[0], p.start[1]), p.goal))
    return out
