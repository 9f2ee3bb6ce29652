"""No-fly areas: where a UAV may not fly, and the shortest way around them.

Buildings, tree lines and power-line corridors (the NO_FLY layer of issue 10) are grown by the
clearance with mitred corners, so every edge of a grown area is exactly ``clearance`` from
what it guards and a path along it keeps the clearance. A leg between two points flies straight
when that line does not enter a grown area; otherwise it flies the shortest path of a
visibility graph whose nodes are the corners of the grown areas near the leg. Every edge of a
returned path is checked against every grown area (an STR-tree finds the few near it), so a
path never enters one, whatever areas the search looked at.
"""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np
import shapely
from shapely.geometry import LineString, Point, Polygon
from shapely.geometry.base import BaseGeometry

from .errors import InfeasibleError

XY = tuple[float, float]

#: Metres: a path may run along a grown area's edge; it must not go deeper in than this.
EDGE_TOL = 1e-3
#: Metres: the visibility graph's corners stand this far out from the grown areas, on an outline
#: simplified within half of it (fewer nodes; never inside an area).
NODE_SLACK = 0.2


@dataclass(frozen=True)
class Leg:
    """A transit leg: its polyline (from ``a`` to ``b``) and length (m)."""

    path: tuple[XY, ...]
    length: float

    @property
    def detour(self) -> bool:
        return len(self.path) > 2


class NoFlyAreas:
    """The grown no-fly areas of a farm, in the local frame, and paths around them.

    Parameters
    ----------
    areas : the no-fly polygons (m, local frame).
    clearance : metres kept from every area (CLEARANCE).
    """

    def __init__(self, areas: Sequence[BaseGeometry], clearance: float) -> None:
        self.clearance = float(clearance)
        self.areas: tuple[BaseGeometry, ...] = tuple(a for a in areas if a is not None and not a.is_empty)
        self._build()

    def __getstate__(self) -> dict:  # workers rebuild the trees (and start with an empty cache)
        return {"clearance": self.clearance, "areas": self.areas}

    def __setstate__(self, state: dict) -> None:
        self.clearance, self.areas = state["clearance"], state["areas"]
        self._build()

    def _build(self) -> None:
        grown = [a.buffer(self.clearance, join_style="mitre", mitre_limit=2.0) for a in self.areas]
        merged = shapely.union_all(grown) if grown else Polygon()
        self.parts: list[Polygon] = [p for p in getattr(merged, "geoms", [merged]) if not p.is_empty]
        # the inside, a millimetre in: a path may touch an edge (that is the clearance) but not cross it
        self._inner = [p.buffer(-EDGE_TOL, join_style="mitre") for p in self.parts]
        self._tree = shapely.STRtree(self._inner) if self.parts else None
        self._part_tree = shapely.STRtree(self.parts) if self.parts else None
        self._cache: dict[tuple[XY, XY], Leg] = {}
        self._corners: dict[int, list[XY]] = {}

    @property
    def empty(self) -> bool:
        return not self.parts

    @property
    def union(self) -> BaseGeometry:
        """All grown areas as one geometry (for subtracting from fields and filtering stops)."""
        return shapely.union_all(self.parts) if self.parts else Polygon()

    def contains(self, p: XY) -> bool:
        """Whether ``p`` is inside a grown area (closer to a no-fly area than the clearance)."""
        if self._tree is None:
            return False
        return len(self._tree.query(Point(p), predicate="intersects")) > 0

    def contains_many(self, xy: np.ndarray) -> np.ndarray:
        """(n,) bool: which points lie inside a grown area."""
        out = np.zeros(len(xy), dtype=bool)
        if self._tree is not None and len(xy):
            hit = self._tree.query(shapely.points(np.asarray(xy, dtype=float)), predicate="intersects")[0]
            out[hit] = True
        return out

    def blocked_pairs(self, frm: np.ndarray, to: np.ndarray) -> list[tuple[int, int]]:
        """The pairs (i, j) whose straight line ``frm[i]`` → ``to[j]`` enters a grown area (one bulk query)."""
        if self._tree is None or not len(frm) or not len(to):
            return []
        n, m = len(frm), len(to)
        a = np.repeat(np.asarray(frm, dtype=float), m, axis=0)
        b = np.tile(np.asarray(to, dtype=float), (n, 1))
        moving = np.any(a != b, axis=1)
        idx = np.flatnonzero(moving)
        if not len(idx):
            return []
        lines = shapely.linestrings(np.stack([a[idx], b[idx]], axis=1))
        hit = self._tree.query(lines, predicate="intersects")[0]
        return [(int(k // m), int(k % m)) for k in np.unique(idx[hit])]

    def blocks(self, a: XY, b: XY) -> bool:
        """Whether the straight line a-b enters a grown area."""
        if self._tree is None or a == b:
            return False
        return len(self._tree.query(LineString([a, b]), predicate="intersects")) > 0

    def leg(self, a: XY, b: XY) -> Leg:
        """The shortest path from ``a`` to ``b`` that keeps the clearance (straight when it can).

        Raises
        ------
        InfeasibleError : an end lies inside a grown area, or the areas close every way.
        """
        a = (float(a[0]), float(a[1]))
        b = (float(b[0]), float(b[1]))
        if not self.blocks(a, b):
            return Leg((a, b), math.dist(a, b))
        key = (a, b)
        if key not in self._cache:
            self._cache[key] = self._detour(a, b)
        return self._cache[key]

    # -- the search ------------------------------------------------------------------
    def _detour(self, a: XY, b: XY) -> Leg:
        for p in (a, b):
            if self.contains(p):
                raise InfeasibleError.coded(
                    "NO_FLY_POINT", "the point ({x:.1f}, {y:.1f}) of the local frame is within CLEARANCE ({c:g} m) of "
                    "a NO_FLY area: no UAV may take off, spray or turn there.", x=p[0], y=p[1], c=self.clearance)
        assert self._part_tree is not None
        near = set(int(i) for i in self._part_tree.query(LineString([a, b]), predicate="intersects"))
        while True:
            path = self._shortest(a, b, sorted(near))
            if path is not None:
                grown = near | self._parts_near(path)
                if grown == near:
                    return Leg(tuple(path), float(sum(math.dist(p, q) for p, q in zip(path, path[1:]))))
                near = grown
                continue
            wider = self._parts_in_box(a, b, scale=2.0 + len(near) / 4.0)
            if wider <= near:
                raise InfeasibleError.coded(
                    "NO_FLY_CLOSED", "no way from ({ax:.1f}, {ay:.1f}) to ({bx:.1f}, {by:.1f}) in the local frame "
                    "keeps CLEARANCE ({c:g} m) from the NO_FLY areas: they close every way between.", ax=a[0],
                    ay=a[1], bx=b[0], by=b[1], c=self.clearance)
            near |= wider

    def _parts_near(self, path: Sequence[XY]) -> set[int]:
        assert self._part_tree is not None
        return set(int(i) for i in self._part_tree.query(LineString(path).convex_hull, predicate="intersects"))

    def _parts_in_box(self, a: XY, b: XY, scale: float) -> set[int]:
        assert self._part_tree is not None
        cx, cy = (a[0] + b[0]) / 2, (a[1] + b[1]) / 2
        r = scale * max(math.dist(a, b), 1.0) / 2
        box = shapely.box(cx - r, cy - r, cx + r, cy + r)
        return set(int(i) for i in self._part_tree.query(box, predicate="intersects"))

    def _corners_of(self, i: int) -> list[XY]:
        """The nodes a shortest path may turn at round grown area ``i``: the convex corners of the area
        grown by :data:`NODE_SLACK` and simplified within it (a wood's outline of hundreds of vertices
        becomes a few dozen; the simplified outline stays outside the area, so its corners are free
        air). A shortest path round polygons bends only at convex corners."""
        if i not in self._corners:
            poly = self.parts[i].buffer(NODE_SLACK, join_style="mitre", mitre_limit=2.0).simplify(
                NODE_SLACK / 2, preserve_topology=True)
            out: list[XY] = []
            for ring in getattr(poly, "geoms", [poly]):
                for k, r in enumerate((ring.exterior, *ring.interiors)):
                    xy = np.asarray(r.coords)[:-1]
                    if len(xy) < 3:
                        continue
                    prev, nxt = np.roll(xy, 1, axis=0), np.roll(xy, -1, axis=0)
                    cross = (xy[:, 0] - prev[:, 0]) * (nxt[:, 1] - xy[:, 1]) - (xy[:, 1] - prev[:, 1]) * (
                        nxt[:, 0] - xy[:, 0])
                    # exterior rings come counter-clockwise from shapely's buffer: convex corners turn left;
                    # a hole's ring is clockwise, and the corners that bulge into the hole turn right
                    ccw = shapely.LinearRing(r.coords).is_ccw
                    keep = cross > 0 if ccw else cross < 0
                    if k > 0:  # a hole: the corners that poke into it
                        keep = ~keep
                    out.extend((float(x), float(y)) for x, y in xy[keep])
            self._corners[i] = out
        return self._corners[i]

    def _shortest(self, a: XY, b: XY, parts: Sequence[int]) -> list[XY] | None:
        """Dijkstra over the visibility graph of ``a``, ``b`` and the corners of ``parts``."""
        corners: list[XY] = []
        for i in parts:
            corners.extend(self._corners_of(i))
        nodes = [a, b] + list(dict.fromkeys(corners))
        n = len(nodes)
        xy = np.asarray(nodes, dtype=float)
        dist = np.full(n, math.inf)
        prev = np.full(n, -1, dtype=int)
        dist[0] = 0.0
        done = np.zeros(n, dtype=bool)
        heap = [(0.0, 0)]
        while heap:
            d, u = heapq.heappop(heap)
            if done[u]:
                continue
            done[u] = True
            if u == 1:
                break
            cand = np.flatnonzero(~done)
            # nearest first, so that the target is settled early
            for v in cand[np.argsort(np.hypot(*(xy[cand] - xy[u]).T))]:
                nd = d + math.dist(nodes[u], nodes[v])
                if nd >= dist[v] - 1e-12 or self.blocks(nodes[u], nodes[v]):
                    continue
                dist[v], prev[v] = nd, u
                heapq.heappush(heap, (nd, int(v)))
        if not math.isfinite(dist[1]):
            return None
        path = [1]
        while path[-1] != 0:
            path.append(int(prev[path[-1]]))
        return [nodes[i] for i in reversed(path)]


__all__ = ["EDGE_TOL", "Leg", "NoFlyAreas"]
