"""Held-out 16 x 16 m test worlds (worlds/heldout/): never named by a training config.

Same enclosure and obstacle types as the 16 training worlds (custom.py), drawn from a generator
seed no training world uses (:data:`HELDOUT_SEED`), in two kinds:

* two layout styles the training worlds do not have: **office** (rooms off a central corridor,
  one door each, a desk in some rooms) and **warehouse** (rows of shelving, pallets against the
  outer walls, building columns at aisle ends);
* four training styles (clutter belt, small maze, forest patches, scattered boxes) redrawn with
  the held-out seed: the same kind of scene, new obstacle positions.

Every world passes the training worlds' task check (generate.MIN_CLEAR_FRACTION and
MIN_PAIR_FRACTION for 8-11 m tasks with 1.7 m clearance) before it is written.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ros_jackal_ext.sim.geometry import World
from ros_jackal_ext.sim.worldgen.builder import SceneBuilder
from ros_jackal_ext.sim.worldgen.custom import HALF, LAYOUTS

__all__ = ["HELDOUT_LAYOUTS", "HELDOUT_SEED", "NEW_STYLES", "heldout_world"]

HELDOUT_SEED = 20261215
"""Generator seed of the held-out worlds; the training worlds use seed 0 (generate_all)."""
NEW_STYLES = ("office rooms off a corridor", "warehouse shelving aisles")
Layout = Callable[[SceneBuilder, np.random.Generator], None]


def _office(b: SceneBuilder, rng: np.random.Generator) -> None:
    """A corridor along x with rooms above and below; each room opens by one 1.2 m door."""
    corridor = float(rng.uniform(0.9, 1.2))  # half-width of the free corridor (m)
    wall = corridor + 0.5  # wall centre lines (1 m thick boxes)
    three = int(rng.integers(2))  # one side has three rooms, the other two
    for side in (1, -1):
        rooms = 3 if (side == 1) == bool(three) else 2
        edges = np.linspace(-HALF, HALF, rooms + 1)
        for k in range(1, rooms):  # walls between rooms, from the corridor wall to the ring
            b.wall(edges[k], side * wall, edges[k], side * HALF)
        pieces = []  # the corridor wall, with one door per room
        cursor = -HALF
        for k in range(rooms):
            lo, hi = edges[k] + 1.2, edges[k + 1] - 1.2
            door = float(rng.uniform(lo, hi))
            pieces.append((cursor, door - 0.6))  # a wall's boxes fill exactly its segment
            cursor = door + 0.6
        pieces.append((cursor, HALF))
        for x0, x1 in pieces:
            if x1 - x0 > 0.2:
                b.wall(x0, side * wall, x1, side * wall)
        for k in range(rooms):  # a desk in some rooms, against the back wall
            if rng.random() < 0.5 and rooms == 2:
                x = float(rng.uniform(edges[k] + 1.5, edges[k + 1] - 1.5))
                b.box(x, side * (HALF - 0.5))
                b.cylinder(x + float(rng.choice((-1.0, 1.0))) * 1.1, side * (HALF - 0.6), "C2")


def _warehouse(b: SceneBuilder, rng: np.random.Generator) -> None:
    """Shelving rows along y, pallets against the outer walls, building columns in the aisles."""
    rows = int(rng.integers(3, 5))  # 3 or 4 shelving rows, 2.2-3 m aisles between them
    xs = np.linspace(-HALF, HALF, rows + 2)[1:-1] + rng.uniform(-0.3, 0.3, size=rows)
    top = float(rng.uniform(1.8, 2.6))  # shelves span y in [-top, top]: cross aisles stay open
    for x in xs:
        if rng.random() < 0.5:  # a 1.2 m gap through the row
            gap = float(rng.uniform(-top + 1.5, top - 1.5))
            b.wall(float(x), -top, float(x), gap - 0.6)
            b.wall(float(x), gap + 0.6, float(x), top)
        else:
            b.wall(float(x), -top, float(x), top)
    for side in (1, -1):  # pallets (unit boxes) against the walls, in stacks of one or two
        for x in rng.choice(np.arange(-6.5, 7.0, 1.0), size=int(rng.integers(3, 6)),
                            replace=False):
            b.box(float(x), side * (HALF - 0.5))
            if rng.random() < 0.4:
                b.box(float(x) + 1.0, side * (HALF - 0.5))
    aisles = (xs[:-1] + xs[1:]) / 2  # a column at an end of some aisles
    for x in aisles:
        if rng.random() < 0.5:
            b.cylinder(float(x), float(rng.choice((-1.0, 1.0))) * (top + 0.3), "C3")


_TRAINING_STYLES = ("clutter belt", "small maze", "cylinder forest patches", "scattered boxes")


def _training_layout(style: str) -> Layout:
    return dict(LAYOUTS)[style]


HELDOUT_LAYOUTS: tuple[tuple[str, Layout], ...] = (
    (NEW_STYLES[0], _office), (NEW_STYLES[1], _warehouse),
    (NEW_STYLES[0], _office), (NEW_STYLES[1], _warehouse),
    (NEW_STYLES[0], _office), (NEW_STYLES[1], _warehouse),
    *((style, _training_layout(style)) for style in _TRAINING_STYLES),
)
"""heldout_k of worlds/heldout/ is built by layout k (six in new styles, four training styles)."""


def heldout_world(index: int, seed: int = HELDOUT_SEED) -> World:
    """Build ``heldout/heldout_<index>`` deterministically from ``seed`` and the index.

    The name differs from every training world's (``world_<k>``), so a config, a log tag or a
    result row naming one can never be mistaken for the other.
    """
    b = SceneBuilder(f"heldout_{index}")
    b.ring(HALF, "C5")
    HELDOUT_LAYOUTS[index][1](b, np.random.default_rng([seed, index]))
    return b.world()
