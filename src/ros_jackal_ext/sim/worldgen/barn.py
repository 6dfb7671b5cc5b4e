"""BARN-style static worlds for the non-extended baseline (after Perille et al.'s BARN method).

A 30 x 30 grid of 0.15 m cells (x in [-4.5, 0], y in [5, 9.5]) is filled at random, smoothed by a
few cellular-automaton steps, and every occupied cell becomes an r = 0.075 m, 1 m tall static
cylinder at the cell centre. A start pocket (back wall at y = 0.075, side walls up to y = 5) keeps
the robot from driving around the field, as in ros_jackal's worlds. A world is kept only if the
Jackal's circumscribed circle can get from the start (-2, 3) to the goal (-2, 13) through the field.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from ros_jackal_ext.sim.geometry import Bounds, Cylinder, Pose2D, World
from ros_jackal_ext.sim.worldgen.raster import connected

__all__ = ["BARN_GOAL", "BARN_START", "BarnSpec", "barn_world", "check_region"]

CELL = 0.15  # m
GRID = 30  # cells per side
FIELD_ORIGIN = (-4.5, 5.0)  # m, lower-left corner of the obstacle field
BARN_START = Pose2D(-2.0, 3.0, 1.57)
BARN_GOAL = (-2.0, 13.0)
RADIUS, LENGTH = 0.075, 1.0


@dataclass(frozen=True)
class BarnSpec:
    """Cellular-automaton settings; ranges are sampled per world."""

    fill: tuple[float, float] = (0.28, 0.42)
    """Initial share of occupied cells; after smoothing ~110 field cylinders remain on average
    (ros_jackal's BARN world_0..9: 93-143, mean 116)."""
    smooth_iterations: tuple[int, int] = (1, 3)
    birth: int = 5
    """A free cell becomes occupied with at least this many occupied of its 8 neighbours."""
    survive: int = 3
    """An occupied cell stays occupied with at least this many occupied neighbours."""


def check_region() -> Bounds:
    """The area a BARN path must stay in: the pocket, the field and the run-out to the goal."""
    return Bounds(-4.5, 0.0, 0.0, 13.5)


def _grid(rng: np.random.Generator, spec: BarnSpec) -> np.ndarray:
    grid = rng.random((GRID, GRID)) < rng.uniform(*spec.fill)
    kernel = np.ones((3, 3), dtype=int)
    kernel[1, 1] = 0
    for _ in range(int(rng.integers(spec.smooth_iterations[0], spec.smooth_iterations[1] + 1))):
        nbrs = ndimage.convolve(grid.astype(int), kernel, mode="constant")
        grid = np.where(grid, nbrs >= spec.survive, nbrs >= spec.birth)
    return grid


def _pocket() -> list[tuple[float, float]]:
    back = [(-0.075 - CELL * k, 0.075) for k in range(GRID)]
    sides = [(x, 0.075 + CELL * k) for k in range(1, 33) for x in (-4.425, -0.075)]
    return back + sides


def barn_world(index: int, seed: int = 0, spec: BarnSpec | None = None,
               max_tries: int = 200) -> World:
    """Generate ``barn/world_<index>``: the first CA field (seeded) that the robot can cross."""
    spec = spec or BarnSpec()
    rng = np.random.default_rng([seed, 1000 + index])
    for _ in range(max_tries):
        rows, cols = np.nonzero(_grid(rng, spec))
        field: list[tuple[float, float]] = [
            (FIELD_ORIGIN[0] + CELL * (c + 0.5), FIELD_ORIGIN[1] + CELL * (r + 0.5))
            for r, c in zip(rows, cols, strict=True)]
        cylinders = tuple(Cylinder(f"unit_cylinder_{i}", x, y, RADIUS, LENGTH, z=LENGTH / 2,
                                   name="link::collision")
                          for i, (x, y) in enumerate(_pocket() + field))
        world = World(f"world_{index}", cylinders=cylinders)
        if connected(world, check_region(), BARN_START[:2], BARN_GOAL):
            return world
    msg = f"barn world {index}: no crossable field in {max_tries} tries"
    raise RuntimeError(msg)
