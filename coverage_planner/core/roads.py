"""The road graph the car drives on: built from line geometry, snapped to, routed on.

How it works, the paper's deviations and the measured figures: ``docs/roads.md``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Iterable, Sequence

import numpy as np
import shapely
from scipy.sparse import coo_matrix, csr_matrix
from scipy.sparse.csgraph import connected_components, dijkstra
from scipy.spatial import cKDTree
from shapely.geometry import LineString, MultiLineString
from shapely.geometry.base import BaseGeometry

from .errors import GeometryError, RoadError, coded, feature_label
from .model import RATIO_TOL, Point
from .progress import Progress, check_canceled

#: OSM ``highway`` classes a car (a pick-up with a trailer) may drive.
DRIVABLE_HIGHWAYS: frozenset[str] = frozenset({
    "motorway", "motorway_link", "trunk", "trunk_link",
    "primary", "primary_link", "secondary", "secondary_link",
    "tertiary", "tertiary_link", "unclassified", "residential",
    "living_street", "service", "track", "road",
})

#: Classes driven but never parked on: nobody launches UAVs from a motorway.
NO_PARKING_HIGHWAYS: frozenset[str] = frozenset({"motorway", "motorway_link", "trunk", "trunk_link"})

#: Default node spacing along long straight pieces (m): the car may stop every 25 m.
MAX_SPACING = 25.0

#: Vertices closer than this (m) are one node.
MERGE_TOLERANCE = 0.01


@dataclass(frozen=True)
class RoadStats:
    """What went into the graph and what came out (figures for the log and the report)."""

    lines_in: int
    lines_drivable: int
    excluded: dict[str, int]  # highway class (or "(none)") -> lines left out
    untagged_drivable: bool  # lines without a class were taken as roads
    length_m: float  # drivable length after cleaning
    nodes: int
    edges: int  # undirected
    parking_nodes: int
    components: int
    largest_share: float  # share of the length in the largest component
    duplicates_removed: int
    zero_length_removed: int
    densified_nodes: int
    crossings_added: int


@dataclass(frozen=True)
class RoadPath:
    """A shortest path: its length (m), node ids and coordinates along the roads."""

    length: float
    nodes: tuple[int, ...]
    coords: tuple[Point, ...]


@dataclass(frozen=True, eq=False)
class RoadGraph:
    """An undirected road graph in the local metric frame.

    Attributes
    ----------
    xy : (n, 2) node coordinates, m.
    matrix : (n, n) symmetric CSR matrix of edge lengths, m.
    parking : (n,) bool, the car may stop at the node.
    component : (n,) int, connected component label of each node.
    component_length : (c,) total edge length of each component, m.
    stats : :class:`RoadStats`.
    """

    xy: np.ndarray
    matrix: csr_matrix
    parking: np.ndarray
    component: np.ndarray
    component_length: np.ndarray
    stats: RoadStats
    _trees: dict = field(default_factory=dict, repr=False)

    @property
    def n_nodes(self) -> int:
        return int(self.xy.shape[0])

    @property
    def largest_component(self) -> int:
        return int(np.argmax(self.component_length))

    def point(self, node: int) -> Point:
        return (float(self.xy[node, 0]), float(self.xy[node, 1]))

    # ------------------------------------------------------------------ snapping

    def _tree(self, parking_only: bool, component: int | None) -> tuple[cKDTree | None, np.ndarray]:
        key = (parking_only, component)
        if key not in self._trees:
            mask = np.ones(self.n_nodes, dtype=bool)
            if parking_only:
                mask &= self.parking
            if component is not None:
                mask &= self.component == component
            idx = np.flatnonzero(mask)
            self._trees[key] = (cKDTree(self.xy[idx]) if idx.size else None, idx)
        return self._trees[key]

    def snap(
        self,
        points: Sequence[Point] | np.ndarray,
        *,
        parking_only: bool = False,
        component: int | None = None,
    ) -> tuple[np.ndarray, np.ndarray]:
        """Nearest node of every point and its distance (m).

        ``parking_only`` limits the answer to nodes the car may stop at, ``component`` to
        one connected piece. Where no node qualifies, node -1 and distance inf.
        """
        pts = np.asarray(points, dtype=float).reshape(-1, 2)
        tree, idx = self._tree(parking_only, component)
        if tree is None:
            return np.full(len(pts), -1, dtype=np.int64), np.full(len(pts), np.inf)
        d, i = tree.query(pts)
        return idx[np.asarray(i, dtype=np.int64)], np.asarray(d, dtype=float)

    def nodes_within(
        self,
        point: Point,
        radius: float,
        *,
        parking_only: bool = False,
        component: int | None = None,
    ) -> np.ndarray:
        """Node ids within ``radius`` of ``point``, ascending."""
        tree, idx = self._tree(parking_only, component)
        if tree is None:
            return np.zeros(0, dtype=np.int64)
        hit = tree.query_ball_point(np.asarray(point, dtype=float), radius)
        return np.sort(idx[np.asarray(hit, dtype=np.int64)])

    # ------------------------------------------------------------------ routing

    def dijkstra(
        self, sources: Sequence[int] | int, *, limit: float = np.inf
    ) -> tuple[np.ndarray, np.ndarray]:
        """Road distances (m) and predecessors from each source to every node.

        Returns ``(dist, pred)`` of shape (len(sources), n); unreachable nodes (or beyond
        ``limit``) have inf and predecessor -9999 (scipy's convention).
        """
        src = np.atleast_1d(np.asarray(sources, dtype=np.int64))
        dist, pred = dijkstra(self.matrix, directed=True, indices=src, return_predecessors=True, limit=limit)
        return np.atleast_2d(dist), np.atleast_2d(pred)

    def path_nodes(self, pred_row: np.ndarray, source: int, target: int) -> list[int]:
        """Node sequence source..target from one row of predecessors ([] if unreachable)."""
        return path_from_predecessors(pred_row, source, target)

    def path(self, source: int, target: int) -> RoadPath:
        """The shortest road path between two nodes; :class:`RoadError` if there is none."""
        dist, pred = self.dijkstra([source])
        d = float(dist[0, target])
        if not math.isfinite(d):
            raise RoadError.coded(
                "ROAD_NO_PATH", "No road joins node {a} at ({ax:.0f}, {ay:.0f}) and node {b} at ({bx:.0f}, {by:.0f}): "
                "they are on separate pieces of the road network.", a=source, ax=self.xy[source, 0],
                ay=self.xy[source, 1], b=target, bx=self.xy[target, 0], by=self.xy[target, 1])
        nodes = self.path_nodes(pred[0], source, target)
        return RoadPath(d, tuple(nodes), self.coords_of(nodes))

    def coords_of(self, nodes: Sequence[int]) -> tuple[Point, ...]:
        return tuple((float(x), float(y)) for x, y in self.xy[np.asarray(nodes, dtype=np.int64)])

    def edges(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Undirected edges as arrays (u, v, length) with u < v."""
        m = self.matrix.tocoo()
        keep = m.row < m.col
        return m.row[keep], m.col[keep], m.data[keep]


def path_from_predecessors(pred_row: np.ndarray, source: int, target: int) -> list[int]:
    """Walk scipy's predecessor row back from ``target`` to ``source``."""
    if source == target:
        return [int(source)]
    out = [int(target)]
    cur = int(target)
    n = len(pred_row)
    while cur != source:
        cur = int(pred_row[cur])
        if cur < 0 or len(out) > n:
            return []
        out.append(cur)
    out.reverse()
    return out


# ---------------------------------------------------------------------- building


def _norm_class(hw: object) -> str | None:
    if hw is None:
        return None
    s = str(hw).strip().lower()
    return s or None


def _line_parts(geom: BaseGeometry, label: str) -> list[np.ndarray]:
    """Coordinate arrays (2-D, finite, >= 2 points) of the line parts of ``geom``."""
    if isinstance(geom, LineString):
        parts = [geom]
    elif isinstance(geom, MultiLineString):
        parts = list(geom.geoms)
    elif hasattr(geom, "geoms") and all(isinstance(g, LineString | MultiLineString) for g in geom.geoms):
        parts = [p for g in geom.geoms for p in (g.geoms if isinstance(g, MultiLineString) else [g])]
    else:
        raise GeometryError.coded("NOT_A_LINE", "{label} is a {type}, not a line: use a line layer of roads and farm "
                                  "tracks.", label=label, type=geom.geom_type)
    out = []
    for p in parts:
        if p.is_empty:
            continue
        xy = shapely.get_coordinates(p)  # drops Z and M
        xy = xy[np.all(np.isfinite(xy), axis=1)]
        if len(xy) >= 2:
            out.append(xy)
    return out


def _insert_crossings(lines: list[np.ndarray]) -> tuple[list[np.ndarray], int]:
    """Add a vertex to both lines at every point where two lines cross or touch."""
    geoms = np.array([LineString(xy) for xy in lines], dtype=object)
    tree = shapely.STRtree(geoms)
    left, right = tree.query(geoms, predicate="intersects")
    keep = left < right
    left, right = left[keep], right[keep]
    extra: list[list[np.ndarray]] = [[] for _ in lines]
    if len(left):
        inter = shapely.intersection(geoms[left], geoms[right])
        for i, j, g in zip(left, right, inter):
            pts = shapely.get_coordinates(g)
            if len(pts):
                extra[i].append(pts)
                extra[j].append(pts)
    added = 0
    out = []
    for xy, ex in zip(lines, extra):
        if not ex:
            out.append(xy)
            continue
        pts = np.unique(np.vstack(ex), axis=0)
        seg = np.diff(xy, axis=0)
        seg_len2 = np.einsum("ij,ij->i", seg, seg)
        # The segment each point lies on: the one it is nearest to.
        rel = pts[:, None, :] - xy[None, :-1, :]
        t = np.clip(np.einsum("psk,sk->ps", rel, seg) / np.where(seg_len2 > 0, seg_len2, 1.0), 0.0, 1.0)
        proj = xy[None, :-1, :] + t[:, :, None] * seg[None, :, :]
        d2 = np.einsum("psk,psk->ps", pts[:, None, :] - proj, pts[:, None, :] - proj)
        s_idx = np.argmin(d2, axis=1)
        s_t = t[np.arange(len(pts)), s_idx]
        inner = (s_t > 0.0) & (s_t < 1.0)
        key_old = np.arange(len(xy), dtype=float)
        key_new = s_idx[inner] + s_t[inner]
        allkey = np.concatenate([key_old, key_new])
        allpts = np.vstack([xy, pts[inner]])
        order = np.argsort(allkey, kind="stable")
        out.append(allpts[order])
        added += int(inner.sum())
    return out, added


def build_road_graph(
    roads: Iterable[tuple[BaseGeometry | None, str | None]],
    *,
    drivable: Iterable[str] = DRIVABLE_HIGHWAYS,
    no_parking: Iterable[str] = NO_PARKING_HIGHWAYS,
    untagged_drivable: bool | None = None,
    node_at_crossings: bool = False,
    merge_tolerance: float = MERGE_TOLERANCE,
    max_spacing: float = MAX_SPACING,
    label: str = "ROADS",
    progress: Progress | None = None,
) -> RoadGraph:
    """The road graph of the drivable lines among ``roads``.

    Parameters
    ----------
    roads : (line geometry, highway class) pairs in the local metric frame. Z/M are dropped;
        MultiLineStrings are split into their parts; empty geometries are skipped.
    drivable : highway classes the car drives (default :data:`DRIVABLE_HIGHWAYS`;
        footway, path, cycleway, steps, bridleway, pedestrian are not in it).
    no_parking : drivable classes the car never stops on (motorways, trunk roads).
    untagged_drivable : whether a line with no class (None or "") is a road. ``None``
        (default) decides from the layer: a layer where no line has a class (hand-drawn
        tracks) is all roads; in a layer with classes (OSM) an untagged line is not.
    node_at_crossings : also join lines where they cross without a shared vertex (for
        hand-drawn layers; OSM bridges would wrongly become junctions).
    merge_tolerance : vertices closer than this (m) are one node.
    max_spacing : straight pieces longer than this (m) get evenly spaced parking nodes.
    label : the layer's name in messages.

    Raises
    ------
    RoadError
        No line of a drivable class.
    GeometryError
        A feature that is not a line.
    """
    # Long for its docstring and the graph's statistics; its steps are marked by the comments below.
    drivable = frozenset(_norm_class(c) for c in drivable) - {None}
    no_parking = frozenset(_norm_class(c) for c in no_parking) - {None}
    if not (max_spacing > 0 and math.isfinite(max_spacing)):
        raise RoadError.coded("PARKING_SPACING", "The parking spacing along roads must be more than 0 m (got "
                              "{value!r}).", value=max_spacing)
    items: list[tuple[list[np.ndarray], str | None]] = []
    n_in = 0
    for i, (geom, hw) in enumerate(roads):
        n_in += 1
        if geom is None or geom.is_empty:
            continue
        items.append((_line_parts(geom, feature_label(label, i)), _norm_class(hw)))
    if untagged_drivable is None:
        untagged_drivable = all(hw is None for _, hw in items)
    lines: list[np.ndarray] = []
    parkable: list[bool] = []
    excluded: dict[str, int] = {}
    n_drivable = 0
    for parts, hw in items:
        ok = untagged_drivable if hw is None else hw in drivable
        if not ok:
            key = hw or "(none)"
            excluded[key] = excluded.get(key, 0) + 1
            continue
        if not parts:
            continue
        n_drivable += 1
        for xy in parts:
            lines.append(xy)
            parkable.append(hw not in no_parking)
    if not lines:
        found = ", ".join(f"{k} {v}" for k, v in sorted(excluded.items(), key=lambda kv: (-kv[1], kv[0])))
        raise RoadError.coded(
            "ROADS_NOT_DRIVABLE", "{label} has {n} lines but none of a drivable class ({found}): the car drives only "
            "on {drivable}. Use a layer with the farm tracks and roads the car can take, or add their class to the "
            "drivable classes.", label=label, n=n_in, found=found or coded("NO_CLASS", "no class"),
            drivable=", ".join(sorted(drivable)))
    check_canceled(progress)
    crossings = 0
    if node_at_crossings:
        lines, crossings = _insert_crossings(lines)
    if progress is not None:
        progress.set_fraction(0.2)

    # Nodes: equal vertices first, then vertices within merge_tolerance, joined.
    counts = np.array([len(xy) for xy in lines])
    allxy = np.vstack(lines)
    uniq, inv = np.unique(allxy, axis=0, return_inverse=True)
    inv = inv.reshape(-1)
    if merge_tolerance > 0 and len(uniq) > 1:
        pairs = cKDTree(uniq).query_pairs(merge_tolerance, output_type="ndarray")
        if len(pairs):
            g = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(len(uniq), len(uniq)))
            _, lab = connected_components(g, directed=False)
            # Representative: the first unique vertex of each group (np.unique order).
            first = np.full(lab.max() + 1, -1, dtype=np.int64)
            order = np.arange(len(uniq))[::-1]
            first[lab[order]] = order
            uniq = uniq[first]
            inv = lab[inv]
    check_canceled(progress)
    if progress is not None:
        progress.set_fraction(0.5)

    # Edges between consecutive vertices of each line.
    ends = np.cumsum(counts)
    is_last = np.zeros(len(allxy), dtype=bool)
    is_last[ends - 1] = True
    a_idx = np.flatnonzero(~is_last)
    u = inv[a_idx]
    v = inv[a_idx + 1]
    line_of = np.repeat(np.arange(len(lines)), counts)[a_idx]
    park_e = np.asarray(parkable, dtype=bool)[line_of]
    w = np.hypot(*(uniq[v] - uniq[u]).T)
    zero = (u == v) | (w <= 1e-9)
    n_zero = int(zero.sum())
    u, v, w, park_e = u[~zero], v[~zero], w[~zero], park_e[~zero]
    lo, hi = np.minimum(u, v), np.maximum(u, v)
    order = np.lexsort((w, hi, lo))
    lo, hi, w, park_e = lo[order], hi[order], w[order], park_e[order]
    new = np.ones(len(lo), dtype=bool)
    new[1:] = (lo[1:] != lo[:-1]) | (hi[1:] != hi[:-1])
    # A duplicate edge is parkable if any of its copies is.
    grp = np.cumsum(new) - 1
    park_any = np.zeros(int(new.sum()), dtype=bool)
    np.logical_or.at(park_any, grp, park_e)
    n_dup = int(len(lo) - new.sum())
    lo, hi, w = lo[new], hi[new], w[new]
    park_e = park_any

    # Parking candidates along long straight pieces: an edge of length w becomes
    # k = ceil(w / max_spacing) equal pieces, nodes [lo, f, f+1, ..., f+k-2, hi].
    xy = uniq
    k = np.maximum(np.ceil(w / max_spacing - RATIO_TOL).astype(np.int64), 1)
    long_ = k > 1
    n_new = int((k[long_] - 1).sum())
    if n_new:
        kl = k[long_]
        e_lo, e_hi, e_park = lo[long_], hi[long_], park_e[long_]
        first_new = len(xy) + np.cumsum(kl - 1) - (kl - 1)
        rep = np.repeat(np.arange(len(kl)), kl - 1)
        frac = (np.arange(n_new) + len(xy) - first_new[rep] + 1) / kl[rep]
        new_xy = xy[e_lo[rep]] + (xy[e_hi[rep]] - xy[e_lo[rep]]) * frac[:, None]
        edge = np.repeat(np.arange(len(kl)), kl)
        pos = np.arange(int(kl.sum())) - np.repeat(np.cumsum(kl) - kl, kl)
        a_node = np.where(pos == 0, e_lo[edge], first_new[edge] + pos - 1)
        b_node = np.where(pos == kl[edge] - 1, e_hi[edge], first_new[edge] + pos)
        xy = np.vstack([xy, new_xy])
        lo = np.concatenate([lo[~long_], a_node])
        hi = np.concatenate([hi[~long_], b_node])
        park_e = np.concatenate([park_e[~long_], e_park[edge]])
        w = np.hypot(*(xy[hi] - xy[lo]).T)
    n = len(xy)
    matrix = csr_matrix(
        (np.concatenate([w, w]), (np.concatenate([lo, hi]), np.concatenate([hi, lo]))), shape=(n, n)
    )
    parking = np.zeros(n, dtype=bool)
    parking[lo[park_e]] = True
    parking[hi[park_e]] = True
    ncomp, comp = connected_components(matrix, directed=False)
    comp_len = np.bincount(comp[lo], weights=w, minlength=ncomp)
    length = float(w.sum())
    if progress is not None:
        progress.set_fraction(1.0)
    stats = RoadStats(
        lines_in=n_in,
        lines_drivable=n_drivable,
        excluded=dict(sorted(excluded.items())),
        untagged_drivable=bool(untagged_drivable),
        length_m=length,
        nodes=n,
        edges=int(len(w)),
        parking_nodes=int(parking.sum()),
        components=int(ncomp),
        largest_share=float(comp_len.max() / length) if length > 0 else 0.0,
        duplicates_removed=n_dup,
        zero_length_removed=n_zero,
        densified_nodes=n_new,
        crossings_added=crossings,
    )
    return RoadGraph(xy, matrix, parking, comp.astype(np.int64), comp_len, stats)


def check_reachable(
    graph: RoadGraph,
    depot_node: int,
    stop_nodes: dict[int, Sequence[int]],
    *,
    label: str | None = None,
) -> None:
    """:class:`RoadError` naming every sub-area whose stops the car cannot reach from the depot.

    ``stop_nodes`` maps sub-area id to its stop nodes.
    """
    c0 = int(graph.component[depot_node])
    bad = sorted(
        sid for sid, nodes in stop_nodes.items() if any(int(graph.component[n]) != c0 for n in nodes)
    )
    if not bad:
        return
    pieces = sorted({int(graph.component[n]) for sid in bad for n in stop_nodes[sid]} - {c0})
    km = ", ".join(f"{graph.component_length[c] / 1000:.1f} km" for c in pieces[:5])
    names = ", ".join(str(s) for s in bad)
    raise RoadError.coded(
        "ROADS_SUBAREAS_APART", "The car cannot reach sub-area{s} {names} from {label}: their roads are on a separate "
        "piece of the road network ({km}) from the depot's ({depot_km:.1f} km). Join the pieces in ROADS (a missing "
        "link, or a track drawn without a shared vertex: snap it, or node the layer at crossings), or move the depot.",
        s="s" if len(bad) > 1 else "", names=names, label=label or coded("THE_DEPOT", "the depot"), km=km,
        depot_km=graph.component_length[c0] / 1000)
