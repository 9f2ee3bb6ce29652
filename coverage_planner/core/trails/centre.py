"""Centre-line passes: a pass over each dry region the loops leave (straight, or along its medial axis)."""

from __future__ import annotations

import heapq
import math
from typing import Sequence

import numpy as np
import shapely
from scipy.spatial import Voronoi, cKDTree
from shapely.geometry import LineString, Polygon
from shapely.geometry.base import BaseGeometry

from .base import Region, coords_length, dedupe_coords

# --------------------------------------------------------------------------------------------
# Centre-line passes
# --------------------------------------------------------------------------------------------


def _covering_segment(v: np.ndarray, ref: np.ndarray, u: np.ndarray, reach: float) -> np.ndarray | None:
    """The shortest segment along direction ``u`` whose ``reach`` band holds every point ``v``
    (centred across them), or None if they are too wide for one."""
    nrm = np.array([-u[1], u[0]])
    t, h = (v - ref) @ u, (v - ref) @ nrm
    if (h.max() - h.min()) / 2.0 > reach - 0.01:
        return None
    hc = (h.max() + h.min()) / 2.0
    s = np.sqrt(np.maximum(reach * reach - (h - hc) ** 2, 0.0))
    a, b = float(np.min(t + s)), float(np.max(t - s))
    lo, hi = min(a, b), max(a, b)
    if hi - lo < 0.1:  # one point reaches it all: a pass of 10 cm
        lo, hi = (lo + hi) / 2 - 0.05, (lo + hi) / 2 + 0.05
    c = ref + hc * nrm
    return np.array([c + lo * u, c + hi * u])


def _straight_passes(pieces: Sequence[Region], reach: float) -> list[np.ndarray | None]:
    """For every piece a straight pass whose ``reach`` band covers it, or None where none does.

    The set within ``reach`` of a segment is convex, so a segment that reaches every vertex of the
    outer ring covers the piece. Tried along the principal axis of the piece (area moments,
    vectorised over all pieces), then along the direction of its least width (a hull edge).
    """
    if not pieces:
        return []
    sizes = np.array([len(p.outer) for p in pieces])
    n = len(pieces)
    pid = np.repeat(np.arange(n), sizes)
    last = np.cumsum(sizes) - 1
    first = last - sizes + 1
    v = np.vstack([p.outer for p in pieces])
    ref = v[first]
    v = v - ref[pid]  # piece-local coordinates keep the moments precise
    nxt = np.roll(v, -1, axis=0)
    nxt[last] = v[first]
    x0, y0, x1, y1 = v[:, 0], v[:, 1], nxt[:, 0], nxt[:, 1]
    cr = x0 * y1 - x1 * y0
    area = np.bincount(pid, cr, n) / 2.0
    area = np.where(np.abs(area) > 1e-12, area, 1e-12)
    cx = np.bincount(pid, (x0 + x1) * cr, n) / (6 * area)
    cy = np.bincount(pid, (y0 + y1) * cr, n) / (6 * area)
    sxx = np.bincount(pid, (x0 * x0 + x0 * x1 + x1 * x1) * cr, n) / 12 - area * cx * cx
    syy = np.bincount(pid, (y0 * y0 + y0 * y1 + y1 * y1) * cr, n) / 12 - area * cy * cy
    sxy = np.bincount(pid, (x0 * y1 + 2 * x0 * y0 + 2 * x1 * y1 + x1 * y0) * cr, n) / 24 - area * cx * cy
    sgn = np.sign(area)  # clockwise rings give negative moments
    theta = 0.5 * np.arctan2(2 * sxy * sgn, (sxx - syy) * sgn)
    out: list[np.ndarray | None] = []
    for i in range(n):
        vi = v[first[i] : last[i] + 1]
        c = _covering_segment(vi, np.zeros(2), np.array([math.cos(theta[i]), math.sin(theta[i])]), reach)
        if c is None:
            c = _min_width_segment(vi, reach)
        out.append(None if c is None else c + ref[i])
    return out


def _min_width_segment(v: np.ndarray, reach: float) -> np.ndarray | None:
    hull = shapely.convex_hull(shapely.multipoints(v))
    if hull.geom_type != "Polygon":
        return None
    hv = np.asarray(hull.exterior.coords)
    e = np.diff(hv, axis=0)
    ln = np.hypot(*e.T)
    e = e[ln > 1e-9] / ln[ln > 1e-9, None]
    if not len(e):
        return None
    h = hv[:-1] @ np.column_stack([-e[:, 1], e[:, 0]]).T  # (hull vertices, directions)
    i = int(np.argmin(h.max(axis=0) - h.min(axis=0)))
    return _covering_segment(v, hv[0], e[i], reach)


def _densify_rings(polys: Sequence[Polygon], spacing: float):
    """Boundary samples of every ring: points, ring of each point, first point and size of each
    ring, polygon of each ring."""
    pts, ring_of, ring_start, ring_size, ring_poly = [], [], [], [], []
    n = 0
    for pi, p in enumerate(polys):
        for ring in (p.exterior, *p.interiors):
            c = np.asarray(shapely.segmentize(ring, spacing).coords)[:-1]
            if len(c) < 3:
                continue
            ring_of.append(np.full(len(c), len(ring_size)))
            pts.append(c)
            ring_start.append(n)
            ring_size.append(len(c))
            ring_poly.append(pi)
            n += len(c)
    if not pts:
        return None
    return (
        np.vstack(pts),
        np.concatenate(ring_of),
        np.array(ring_start),
        np.array(ring_size),
        np.array(ring_poly),
    )


def _medial_graph(polys: Sequence[Polygon], spacing: float):
    """Voronoi approximation of the medial axes of ``polys`` (one diagram for all).

    Returns (vertex xy, vertex radius, edges (i, j)), the radius being the distance to the
    nearest boundary sample. A ridge is kept when its two samples are not neighbours on one ring
    (ridges between neighbours run out to the edge) and both its ends lie inside their polygon.
    """
    d = _densify_rings(polys, spacing)
    if d is None or len(d[0]) < 4:
        return None
    pts, ring_of, ring_start, ring_size, ring_poly = d
    origin = pts.mean(axis=0)  # qhull loses precision on large coordinates (eastings of 3e7 m)
    vor = Voronoi(pts - origin)
    rp = vor.ridge_points
    rv = np.asarray(vor.ridge_vertices, dtype=np.int64)
    a, b = rp[:, 0], rp[:, 1]
    gap = np.abs((a - ring_start[ring_of[a]]) - (b - ring_start[ring_of[b]]))
    adjacent = (ring_of[a] == ring_of[b]) & ((gap == 1) | (gap == ring_size[ring_of[a]] - 1))
    poly_a = ring_poly[ring_of[a]]
    ok = (rv >= 0).all(axis=1) & ~adjacent & (poly_a == ring_poly[ring_of[b]])
    rv, a, poly_a = rv[ok], a[ok], poly_a[ok]
    if not len(rv):
        return None
    verts = vor.vertices + origin
    inside = np.zeros(len(rv), dtype=bool)
    for pi, p in enumerate(polys):
        sel = np.nonzero(poly_a == pi)[0]
        if len(sel):
            shapely.prepare(p)
            v0, v1 = verts[rv[sel, 0]], verts[rv[sel, 1]]
            inside[sel] = shapely.contains_xy(p, v0[:, 0], v0[:, 1]) & shapely.contains_xy(
                p, v1[:, 0], v1[:, 1]
            )
    rv, a = rv[inside], a[inside]
    if not len(rv):
        return None
    used, inv = np.unique(rv.ravel(), return_inverse=True)
    edges = inv.reshape(-1, 2)
    xy = verts[used]
    rad = np.empty(len(used))
    rad[edges.ravel()] = np.hypot(*(xy[edges.ravel()] - pts[np.repeat(a, 2)]).T)
    return xy, rad, edges


def _prune(xy: np.ndarray, rad: np.ndarray, edges: np.ndarray, reach: float) -> list[dict[int, float]]:
    """Cut leaf branches whose discs fit in the ``reach`` disc of the node they hang on.

    ``need[v]`` is the radius around ``v`` a kept node must reach for ``v`` and the pruned discs
    hanging on it; a leaf ``u`` on ``p`` goes when ``|up| + need[u] <= reach``, and ``need[p]``
    grows to cover it. A component is never pruned below one edge. Returns the adjacency left.
    """
    adj: list[dict[int, float]] = [dict() for _ in range(len(xy))]
    lens = np.hypot(*(xy[edges[:, 0]] - xy[edges[:, 1]]).T)
    for (i, j), ln in zip(edges.tolist(), lens.tolist()):
        if i != j:
            adj[i][j] = adj[j][i] = ln
    need = rad.copy()
    heap = [(need[v] + next(iter(adj[v].values())), v) for v in range(len(adj)) if len(adj[v]) == 1]
    heapq.heapify(heap)
    while heap:
        _, u = heapq.heappop(heap)
        if len(adj[u]) != 1:
            continue
        ((p, ln),) = adj[u].items()
        if ln + need[u] > reach or len(adj[p]) == 1:
            continue
        del adj[p][u]
        adj[u].clear()
        need[p] = max(need[p], ln + need[u])
        if len(adj[p]) == 1:
            heapq.heappush(heap, (need[p] + next(iter(adj[p].values())), p))
    return adj


def _chains(adj: list[dict[int, float]]) -> list[list[int]]:
    """Maximal chains of a graph: node runs between nodes of degree other than 2, then cycles."""
    deg = [len(a) for a in adj]
    seen: set[tuple[int, int]] = set()
    chains: list[list[int]] = []

    def walk(start: int, nxt: int) -> list[int]:
        chain = [start, nxt]
        seen.add((min(start, nxt), max(start, nxt)))
        prev, cur = start, nxt
        while deg[cur] == 2:
            x, y = adj[cur]
            nn = y if x == prev else x
            e = (min(cur, nn), max(cur, nn))
            if e in seen:
                break
            seen.add(e)
            chain.append(nn)
            prev, cur = cur, nn
        return chain

    for cycles in (False, True):
        for v in range(len(adj)):
            if deg[v] and (deg[v] == 2) == cycles:
                for u in sorted(adj[v]):
                    if (min(u, v), max(u, v)) not in seen:
                        chains.append(walk(v, u))
    return chains


def _link_order(n: int, links: dict[tuple[int, int], tuple[int, int]]) -> list[list[tuple[int, int]]]:
    """Order ``n`` linked polylines into runs of (index, entry end); end 0 is the first point.

    ``links`` maps an end to the end it joins, both ways, and holds no cycle.
    """
    seen: set[int] = set()
    out = []
    for i in range(n):
        if i in seen:
            continue
        c, e, guard = i, 0, 0
        while (c, e) in links and guard <= n:  # back to the free end of the run
            c2, f = links[(c, e)]
            c, e, guard = c2, 1 - f, guard + 1
        run = []
        while c not in seen:
            seen.add(c)
            run.append((c, e))
            if (c, 1 - e) not in links:
                break
            c, e = links[(c, 1 - e)]
        out.append(run)
    return out


def _stitch(lines: Sequence[np.ndarray], run: Sequence[tuple[int, int]]) -> np.ndarray:
    parts: list[np.ndarray] = []
    for c, e in run:
        a = lines[c] if e == 0 else lines[c][::-1]
        if parts and np.hypot(*(a[0] - parts[-1][-1])) < 1e-9:
            a = a[1:]
        parts.append(a)
    return np.vstack(parts)


def _end_dir(a: np.ndarray, end: int, probe: float = 2.0) -> np.ndarray:
    """Unit direction pointing out of polyline ``a`` at ``end`` (0: first point, 1: last),
    measured over about ``probe`` m."""
    seq = a if end == 1 else a[::-1]
    k = len(seq) - 2
    while k > 0 and np.hypot(*(seq[-1] - seq[k])) < probe:
        k -= 1
    d = seq[-1] - seq[k]
    n = float(np.hypot(*d))
    return d / n if n > 0 else np.zeros(2)


class _Links:
    """End-to-end links between polylines, refusing any that would close a cycle."""

    def __init__(self, n: int) -> None:
        self.links: dict[tuple[int, int], tuple[int, int]] = {}
        self.group = list(range(n))

    def _find(self, i: int) -> int:
        while self.group[i] != i:
            self.group[i] = self.group[self.group[i]]
            i = self.group[i]
        return i

    def add(self, a: tuple[int, int], b: tuple[int, int]) -> bool:
        if a in self.links or b in self.links or self._find(a[0]) == self._find(b[0]):
            return False
        self.links[a], self.links[b] = b, a
        self.group[self._find(a[0])] = self._find(b[0])
        return True


def _graph_paths(xy: np.ndarray, adj: list[dict[int, float]]) -> list[np.ndarray]:
    """Split a pruned medial graph into simple paths; at a junction the two straightest branches go on."""
    chains = _chains(adj)
    lines = [xy[c] for c in chains]
    ends: dict[int, list[tuple[int, int]]] = {}
    for ci, ch in enumerate(chains):
        if ch[0] != ch[-1]:
            for e, node in ((0, ch[0]), (1, ch[-1])):
                if len(adj[node]) >= 3:
                    ends.setdefault(node, []).append((ci, e))
    links = _Links(len(chains))
    for node in sorted(ends):
        cs = ends[node]
        dirs = [_end_dir(lines[c], e) for c, e in cs]
        pairs = sorted(
            (float(dirs[x] @ dirs[y]), x, y) for x in range(len(cs)) for y in range(x + 1, len(cs))
        )
        for cos, x, y in pairs:
            if cos > -0.5:  # going on would turn by more than 120 degrees
                break
            links.add(cs[x], cs[y])
    return [_stitch(lines, run) for run in _link_order(len(lines), links.links)]


def _medial_passes(polys: Sequence[Polygon], reach: float, *, simplify: float) -> list[np.ndarray]:
    """Centre lines along the medial axes of ``polys``, pruned as far as ``reach`` discs allow."""
    g = _medial_graph(polys, max(min(reach / 6.0, 1.0), 0.05)) if polys else None
    if g is None:
        return []
    xy, rad, edges = g
    out = []
    for path in _graph_paths(xy, _prune(xy, rad, edges, reach)):
        line = LineString(path)
        if simplify > 0:
            line = line.simplify(simplify, preserve_topology=False)
        c = dedupe_coords(np.asarray(line.coords))
        if len(c) >= 2:
            out.append(c)
    return out


def centre_passes(
    pieces: Sequence[Region], reach: float, *, simplify: float
) -> list[tuple[np.ndarray, float]]:
    """(pass, dry area it serves) covering thin ``pieces``: straight where one segment reaches the
    whole piece, else along the pruned medial axis (the lines crossing a piece share its area)."""
    straight = _straight_passes(pieces, reach)
    out = [(c, p.area) for c, p in zip(straight, pieces) if c is not None]
    rest = [p for c, p in zip(straight, pieces) if c is None]
    if not rest:
        return out
    polys = [p.polygon() for p in rest]
    lines = _medial_passes(polys, reach, simplify=simplify)
    served = np.zeros(len(lines))
    hit = np.zeros(len(rest), dtype=bool)
    if lines:
        # a piece's area is shared among the lines crossing it, by length
        pi, li = shapely.STRtree([LineString(c) for c in lines]).query(polys, predicate="intersects")
        ln = np.array([coords_length(c) for c in lines])[li] + 1e-9
        per_piece = np.bincount(pi, ln, len(rest))
        np.add.at(served, li, np.array([rest[i].area for i in pi.tolist()]) * ln / per_piece[pi])
        hit[pi] = True
    out.extend((c, float(sv)) for c, sv in zip(lines, served))
    for i in np.nonzero(~hit)[0].tolist():  # too small for its samples: a pass through its middle
        c = _straight_passes([rest[i]], 1e9)[0]
        if c is not None:
            out.append((c, rest[i].area))
    return out


def chain_passes(
    passes: list[tuple[np.ndarray, float]],
    *,
    gap: float,
    inside: BaseGeometry | None,
    max_turn_deg: float = 60.0,
) -> list[tuple[np.ndarray, float]]:
    """Join passes end to end where the ends are at most ``gap`` m apart, the link stays in
    ``inside`` and neither end turns by more than ``max_turn_deg``; shortest links first."""
    if len(passes) < 2 or gap <= 0:
        return passes
    lines = [c for c, _ in passes]
    ends = np.array([[c[0], c[-1]] for c in lines]).reshape(-1, 2)
    pairs = cKDTree(ends).query_pairs(gap, output_type="ndarray")
    pairs = pairs[(pairs[:, 0] // 2) != (pairs[:, 1] // 2)] if len(pairs) else pairs
    if not len(pairs):
        return passes
    order = np.argsort(np.hypot(*(ends[pairs[:, 0]] - ends[pairs[:, 1]]).T), kind="stable")
    cos_max = math.cos(math.radians(max_turn_deg))
    cand = []
    for k in order.tolist():
        ea, eb = int(pairs[k, 0]), int(pairs[k, 1])
        a, b = (ea // 2, ea % 2), (eb // 2, eb % 2)
        da, db = _end_dir(lines[a[0]], a[1]), _end_dir(lines[b[0]], b[1])
        link = ends[eb] - ends[ea]
        ln = float(np.hypot(*link))
        if ln > 1e-6:
            if da @ link / ln < cos_max or -(db @ link) / ln < cos_max:
                continue
        elif -(da @ db) < cos_max:
            continue
        cand.append((a, b, LineString([ends[ea], ends[eb]])))
    if inside is not None and cand:
        ok = shapely.covered_by(np.array([c[2] for c in cand], dtype=object), inside)
        cand = [c for c, o in zip(cand, ok) if o]
    links = _Links(len(lines))
    for a, b, _ in cand:
        links.add(a, b)
    return [
        (dedupe_coords(_stitch(lines, run)), float(sum(passes[c][1] for c, _ in run)))
        for run in _link_order(len(lines), links.links)
    ]


def inside_parts(c: np.ndarray, geom: BaseGeometry) -> list[np.ndarray]:
    """The pieces of polyline ``c`` inside ``geom`` (a narrow part's pass can graze its edge)."""
    line = LineString(c)
    if geom.covers(line):
        return [c]
    cut = line.intersection(geom)
    return [
        np.asarray(g.coords)
        for g in getattr(cut, "geoms", [cut])
        if g.geom_type == "LineString" and g.length > 0.01
    ]
