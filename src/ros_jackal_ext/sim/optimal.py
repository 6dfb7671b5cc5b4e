"""Optimal distance: the shortest collision-free path for the Jackal in the known world geometry.

Method (exact up to a bounded polygonisation error): the robot is modelled by the disk that
circumscribes its footprint (radius hypot(0.254, 0.215) = 0.333 m about base_link). Any pose of
the rectangular footprint lies inside that disk, and the Jackal turns in place, so a path along
which the disk stays clear is drivable: rotate at each vertex, then drive straight. The shortest
such path is the shortest path of a point among the obstacles grown by the radius (their Minkowski
sum with the disk), which runs along straight segments between the start, the goal and convex
vertices of the grown obstacles: the visibility graph (Lozano-Perez and Wesley 1979; de Berg et
al., *Computational Geometry*, ch. 15). We

1. grow every box and cylinder with ``shapely`` ``buffer`` by ``r / cos(pi / (4 q))`` so that the
   polygon (``q`` segments per quarter circle) contains the true rounded offset, then union them;
2. take the convex vertices of every ring of the union as graph nodes;
3. keep an edge between two nodes when it is tangent to the obstacle at both ends (the
   neighbours of each end vertex lie on one side of the line: only such edges can be on a
   shortest path, the *reduced* visibility graph) and the segment does not cross the interior
   of the union (an ``STRtree`` query against the union shrunk by 1 um, so edges may run along
   boundaries);
4. run Dijkstra (``scipy.sparse.csgraph.dijkstra``) from the start to the goal.

With q = 4 the grown polygons exceed the true offset by at most 2% of r (7 mm), so the length is
an upper bound on the disk optimum, tight to about a centimetre per corner. The disk is
conservative for the rectangle: the true rectangle optimum (a path in (x, y, yaw)) lies between the
length computed with the inscribed half-width (0.215 m, a lower bound, since the footprint always
covers that disk) and this one. ``clearance=INSCRIBED_RADIUS`` gives the lower bound.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import shapely
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra
from shapely.geometry import Point, Polygon
from shapely.geometry.polygon import orient

from ros_jackal_ext.errors import TaskSamplingError
from ros_jackal_ext.sim.geometry import World
from ros_jackal_ext.sim.kinematics import JackalConfig

__all__ = ["CIRCUMSCRIBED_RADIUS", "INSCRIBED_RADIUS", "OptimalPath", "VisibilityGraph",
           "grown_obstacles", "optimal_path"]

CIRCUMSCRIBED_RADIUS = JackalConfig().radius
"""0.333 m: bounding circle of the 0.508 x 0.430 m footprint (default clearance)."""
INSCRIBED_RADIUS = JackalConfig().half_width
"""0.215 m: half the footprint width; paths for this disk give a lower bound."""

_SHRINK = 1e-6  # m; edges along a grown obstacle's boundary stay visible


@dataclass(frozen=True)
class OptimalPath:
    """A shortest path: its length (m) and its vertices, start first, shape (N, 2)."""

    length: float
    points: np.ndarray


def grown_obstacles(world: World, clearance: float, quad_segs: int = 4) -> shapely.Geometry:
    """Union of the world's obstacle cross-sections grown by ``clearance`` (circumscribing)."""
    grow = clearance / math.cos(math.pi / (4 * quad_segs))
    shapes: list[shapely.Geometry] = [Polygon(b.corners()) for b in world.boxes]
    shapes += [Point(c.x, c.y).buffer(c.radius, quad_segs=quad_segs) for c in world.cylinders]
    if not shapes:
        return shapely.GeometryCollection()
    grown = [s.buffer(grow, quad_segs=quad_segs) if grow > 0 else s for s in shapes]
    return shapely.unary_union(grown)


class VisibilityGraph:
    """The reduced visibility graph of one world; answers many start-goal queries."""

    def __init__(self, world: World, clearance: float = CIRCUMSCRIBED_RADIUS,
                 quad_segs: int = 4) -> None:
        self.world = world
        self.clearance = clearance
        self.obstacles = grown_obstacles(world, clearance, quad_segs)
        parts = list(getattr(self.obstacles, "geoms", [self.obstacles]))
        parts = [p for p in parts if isinstance(p, Polygon) and not p.is_empty]
        self._blockers = [p.buffer(-_SHRINK, quad_segs=1) for p in parts]
        self._tree = shapely.STRtree(self._blockers)
        self.nodes, self._prev, self._next = _convex_vertices(parts)  # [n, 2] each
        n = len(self.nodes)
        i, j = np.triu_indices(n, k=1)
        d = self.nodes[j] - self.nodes[i]
        keep = self._tangent(i, d) & self._tangent(j, -d)
        i, j = i[keep], j[keep]
        visible = self._visible(self.nodes[i], self.nodes[j])
        self._pairs = (i[visible], j[visible])

    def _tangent(self, k: np.ndarray, d: np.ndarray) -> np.ndarray:
        """True where direction d leaves node k without cutting its obstacle's corner."""
        v = self.nodes[k]
        a, b = self._prev[k] - v, self._next[k] - v
        s1 = d[:, 0] * a[:, 1] - d[:, 1] * a[:, 0]
        s2 = d[:, 0] * b[:, 1] - d[:, 1] * b[:, 0]
        visible: np.ndarray = s1 * s2 >= -1e-12
        return visible

    def _visible(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """For each segment a[k]-b[k], True if it does not enter an obstacle's interior."""
        ok = np.ones(len(a), dtype=bool)
        if len(a) == 0 or not self._blockers:
            return ok
        lines = shapely.linestrings(np.stack([a, b], axis=1))
        hits = self._tree.query(lines, predicate="intersects")
        ok[np.unique(hits[0])] = False
        return ok

    def is_free(self, x: float, y: float) -> bool:
        """True if the disk of ``clearance`` at (x, y) touches no obstacle."""
        return not any(b.covers(Point(x, y)) for b in self._blockers)

    def shortest_path(self, start: tuple[float, float], goal: tuple[float, float]) -> OptimalPath:
        """Shortest path from start to goal (x, y in metres).

        Raises:
            TaskSamplingError: start or goal is inside a grown obstacle, or no path exists.
        """
        for name, (x, y) in (("start", start), ("goal", goal)):
            if not self.is_free(x, y):
                msg = (f"expected a point with {self.clearance:.3f} m clearance from obstacles, "
                       f"got ({x:.3f}, {y:.3f})")
                raise TaskSamplingError(msg, where=self.world.name, field=name)
        n = len(self.nodes)
        ends = np.array([start, goal], dtype=float)  # nodes n (start) and n + 1 (goal)
        rows, cols = [self._pairs[0]], [self._pairs[1]]
        for k in range(2):
            tangent = np.flatnonzero(self._tangent(np.arange(n), ends[k] - self.nodes))
            vis = self._visible(np.repeat(ends[k:k + 1], len(tangent), axis=0),
                                self.nodes[tangent])
            rows.append(np.full(int(vis.sum()), n + k))
            cols.append(tangent[vis])
        if self._visible(ends[:1], ends[1:])[0]:
            rows.append(np.array([n]))
            cols.append(np.array([n + 1]))
        points = np.vstack([self.nodes, ends]) if n else ends
        r, c = np.concatenate(rows), np.concatenate(cols)
        weights = np.linalg.norm(points[r] - points[c], axis=1) + 1e-12  # 0 would drop the edge
        graph = csr_matrix((weights, (r, c)), shape=(n + 2, n + 2))
        dist, pred = dijkstra(graph, directed=False, indices=n, return_predecessors=True)
        if not np.isfinite(dist[n + 1]):
            msg = f"expected a collision-free path to the goal, found none from {start}"
            raise TaskSamplingError(msg, where=self.world.name, field="goal")
        order = [n + 1]
        while order[-1] != n:
            order.append(int(pred[order[-1]]))
        path = points[order[::-1]]
        return OptimalPath(float(np.linalg.norm(np.diff(path, axis=0), axis=1).sum()), path)


def optimal_path(world: World, start: tuple[float, float], goal: tuple[float, float],
                 clearance: float = CIRCUMSCRIBED_RADIUS) -> OptimalPath:
    """One-off shortest path (build a VisibilityGraph yourself for many queries in one world)."""
    return VisibilityGraph(world, clearance).shortest_path(start, goal)


def _convex_vertices(polygons: list[Polygon]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Convex obstacle vertices, with their previous and next ring neighbours.

    Only vertices where the obstacle is convex can lie on a shortest path.
    """
    out: list[np.ndarray] = []
    prevs: list[np.ndarray] = []
    nexts: list[np.ndarray] = []
    for poly in polygons:
        poly = orient(poly, sign=1.0)  # obstacle interior on the left of every ring
        for ring in (poly.exterior, *poly.interiors):
            pts = np.asarray(ring.coords)[:-1]
            prev, nxt = np.roll(pts, 1, axis=0), np.roll(pts, -1, axis=0)
            d1, d2 = pts - prev, nxt - pts
            cross = d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]
            convex = cross > 1e-12
            out.append(pts[convex])
            prevs.append(prev[convex])
            nexts.append(nxt[convex])
    if not out:
        return np.zeros((0, 2)), np.zeros((0, 2)), np.zeros((0, 2))
    return np.vstack(out), np.vstack(prevs), np.vstack(nexts)
