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
#: Metres round every area's box: the frame of :meth:`NoFlyAreas._piece_of` (its pieces of free air).
FRAME_M = 1000.0
#: Metres: the visibility graph's corners stand this far out from the grown areas, on an outline
#: simplified within half of it (fewer nodes; never inside an area).
NODE_SLACK = 0.2


#: The built state of the areas this process has unpickled (a worker's), by their digest: see
#: :meth:`NoFlyAreas.__setstate__`.
_BUILT: dict[tuple, dict] = {}


def _digest(areas: Sequence[BaseGeometry]) -> str:
    import hashlib

    h = hashlib.sha1()
    for wkb in shapely.to_wkb(np.array(list(areas), dtype=object)) if len(areas) else ():
        h.update(wkb)
    return h.hexdigest()


@dataclass(frozen=True)
class _Beyond:
    """A leg's cache entry: no way round is at most ``limit`` m long (a longer limit searches again)."""

    limit: float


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
    reach : metres: no leg longer than this is of use (one battery's flight); the search for a way
        round stops, and says there is none, once every way it has not tried is longer.
    span : metres: no way strays further than this from its leg's ends, and no straight piece of a
        way round is longer (2·COMM_RADIUS: a UAV stays within COMM_RADIUS of the car, which waits
        within COMM_RADIUS of where it takes off and lands).
    """

    def __init__(self, areas: Sequence[BaseGeometry], clearance: float, reach: float = math.inf,
                 span: float = math.inf) -> None:
        self.clearance = float(clearance)
        self.reach = float(reach)
        self.span = float(span)
        self.areas: tuple[BaseGeometry, ...] = tuple(a for a in areas if a is not None and not a.is_empty)
        self._build()

    def __getstate__(self) -> dict:  # workers rebuild the trees (and start with an empty cache of legs)
        return {"clearance": self.clearance, "areas": self.areas, "reach": self.reach, "span": self.span}

    def __setstate__(self, state: dict) -> None:
        self.clearance, self.areas = state["clearance"], state["areas"]
        self.reach = state.get("reach", math.inf)
        self.span = state.get("span", math.inf)
        # A worker gets the fleet, and these areas, with every task: the areas it has built before are
        # taken as built, with their corners, edges and pieces of free air (each a function of the areas
        # alone), so a task does not grow and index a thousand woods again and search their edges anew.
        # Each task starts with an empty cache of legs, as it would alone.
        key = (self.clearance, self.reach, self.span, _digest(self.areas))
        built = _BUILT.get(key)
        if built is None:
            self._build()
            if len(_BUILT) >= 4:
                _BUILT.clear()
            _BUILT[key] = self.__dict__
        else:
            self.__dict__.update(built)
            self._cache = {}

    def _build(self) -> None:
        grown = [a.buffer(self.clearance, join_style="mitre", mitre_limit=2.0) for a in self.areas]
        merged = shapely.union_all(grown) if grown else Polygon()
        self.parts: list[Polygon] = [p for p in getattr(merged, "geoms", [merged]) if not p.is_empty]
        # the inside, a millimetre in: a path may touch an edge (that is the clearance) but not cross it
        self._inner = np.array([p.buffer(-EDGE_TOL, join_style="mitre") for p in self.parts], dtype=object)
        shapely.prepare(self._inner)  # a line against a wood of a thousand vertices: indexed, not scanned
        self._tree = shapely.STRtree(self._inner) if self.parts else None
        self._part_tree = shapely.STRtree(self.parts) if self.parts else None
        self._bounds = shapely.bounds(np.array(self.parts, dtype=object)).reshape(-1, 4)
        self._cache: dict[tuple[XY, XY], Leg | InfeasibleError] = {}  # a leg, or why there is none
        self._corners: dict[int, _Corners] = {}
        # the visible edges between the corners of each pair of parts, per prune flag: one flat store
        self._store = {True: _BlockStore(), False: _BlockStore()}
        self._graphs: dict[tuple, tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]] = {}
        self._free: tuple[np.ndarray, shapely.STRtree] | None = None  # the pieces of free air (lazy)
        self._piece_memo: dict[XY, int | None] = {}
        # per end point: the corners of each part it sees (a trail's end starts and ends many legs)
        self._seen: dict[tuple[XY, bool], dict] = {}

    @property
    def empty(self) -> bool:
        return not self.parts

    @property
    def union(self) -> BaseGeometry:
        """All grown areas as one geometry (for subtracting from fields and filtering stops)."""
        return shapely.union_all(self.parts) if self.parts else Polygon()

    def _hits(self, geoms: np.ndarray) -> np.ndarray:
        """The indices of ``geoms`` that enter a grown area: the STR-tree's boxes, then the prepared
        areas (much quicker than the tree's own predicate on areas of many vertices)."""
        if self._tree is None or not len(geoms):
            return np.zeros(0, dtype=int)
        gi, ai = self._tree.query(geoms)
        if not len(gi):
            return np.zeros(0, dtype=int)
        return np.unique(gi[shapely.intersects(self._inner[ai], geoms[gi])])

    def contains(self, p: XY) -> bool:
        """Whether ``p`` is inside a grown area (closer to a no-fly area than the clearance)."""
        return len(self._hits(np.array([Point(p)], dtype=object))) > 0

    def contains_many(self, xy: np.ndarray) -> np.ndarray:
        """(n,) bool: which points lie inside a grown area."""
        out = np.zeros(len(xy), dtype=bool)
        if self._tree is not None and len(xy):
            out[self._hits(shapely.points(np.asarray(xy, dtype=float)))] = True
        return out

    def blocked_pairs(self, frm: np.ndarray, to: np.ndarray) -> list[tuple[int, int]]:
        """The pairs (i, j) whose straight line ``frm[i]`` → ``to[j]`` enters a grown area (one bulk query)."""
        if self._tree is None or not len(frm) or not len(to):
            return []
        n, m = len(frm), len(to)
        a = np.repeat(np.asarray(frm, dtype=float), m, axis=0)
        b = np.tile(np.asarray(to, dtype=float), (n, 1))
        blocked = ~self._visible_pairs(a, b)
        return [(int(k // m), int(k % m)) for k in np.flatnonzero(blocked)]

    def blocks(self, a: XY, b: XY) -> bool:
        """Whether the straight line a-b enters a grown area."""
        if self._tree is None or a == b:
            return False
        return len(self._hits(np.array([LineString([a, b])], dtype=object))) > 0

    def leg(self, a: XY, b: XY, limit: float = math.inf) -> Leg | None:
        """The shortest path from ``a`` to ``b`` that keeps the clearance (straight when it can).

        With a ``limit`` (metres), None when no way round is that short: the search then stops as
        soon as the ways it has left are longer (a sortie's budget bounds most legs the greedy asks).

        Raises
        ------
        InfeasibleError : an end lies inside a grown area, or the areas close every way.
        """
        a = (float(a[0]), float(a[1]))
        b = (float(b[0]), float(b[1]))
        if not self.blocks(a, b):
            d = math.dist(a, b)
            return Leg((a, b), d) if d <= limit else None
        key = (a, b)
        got = self._cache.get(key)
        if got is None:
            back = self._cache.get((b, a))  # the way back is the way there, reversed
            if isinstance(back, Leg):
                got = Leg(back.path[::-1], back.length)
            elif back is not None:
                got = back  # no way there: no way back (or none within its limit)
        if got is None or (isinstance(got, _Beyond) and got.limit < limit):
            try:
                got = self._detour(a, b, limit)
            except InfeasibleError as exc:  # remembered: the search is the costly part
                got = exc
            if got is None:
                got = _Beyond(limit)
        self._cache[key] = got
        if isinstance(got, InfeasibleError):
            raise got
        if isinstance(got, _Beyond) or got.length > limit:
            return None
        return got

    # -- the search ------------------------------------------------------------------
    def _detour(self, a: XY, b: XY, limit: float = math.inf) -> Leg | None:
        for p in (a, b):
            if self.contains(p):
                raise InfeasibleError.coded(
                    "NO_FLY_POINT", "the point ({x:.1f}, {y:.1f}) of the local frame is within CLEARANCE ({c:g} m) of "
                    "a NO_FLY area: no UAV may take off, spray or turn there.", x=p[0], y=p[1], c=self.clearance)
        assert self._part_tree is not None
        ra, rb = self._piece_of(a), self._piece_of(b)
        if ra is not None and rb is not None and ra != rb:  # no search can join two pieces of free air
            raise InfeasibleError.coded(
                "NO_FLY_CLOSED", "no way from ({ax:.1f}, {ay:.1f}) to ({bx:.1f}, {by:.1f}) in the local frame "
                "keeps CLEARANCE ({c:g} m) from the NO_FLY areas: they close every way between.", ax=a[0],
                ay=a[1], bx=b[0], by=b[1], c=self.clearance)
        near = set(int(i) for i in self._part_tree.query(LineString([a, b]), predicate="intersects"))
        prune = True
        # A way of at most `limit` m stays within limit/2 of the leg's middle, so it turns only at corners of
        # the areas in that box, and the search's box grows no further. Once the search has them all, its
        # graph holds every such way (visibility is checked against every area): a shortest way longer than
        # `limit` (or, with every edge tried, none) means there is none that short. A search without the
        # limit finds a way of the same length when there is one that short, and none otherwise.
        disc = (self._parts_in_box(a, b, scale=(limit + 1.0) / max(math.dist(a, b), 1.0))
                if math.isfinite(limit) else None)
        while True:
            path = self._search(a, b, sorted(near), prune)
            if disc is not None and disc <= near and (path is None and not prune or
                                                      path is not None and _length(path) > limit):
                return None
            if path is not None:
                grown = near | self._parts_near(path)
                if grown == near:
                    return Leg(tuple(path), _length(path))
                near = grown
                continue
            scale = 2.0 + len(near) / 4.0
            # a way of at most `reach` m stays within reach/2 of the leg's middle: once the box holds that
            # disc and every area in it, a longer search cannot find a way a UAV could fly
            cap_all = min(self.reach / 2.0, self.span + math.dist(a, b) / 2.0) + 0.5
            cap = min(cap_all, limit / 2.0 + 0.5)  # and a way of at most `limit` m within limit/2
            scale = min(scale, max(2.0, 2.0 * cap / max(math.dist(a, b), 1.0)))
            wider = self._parts_in_box(a, b, scale=scale)
            if wider <= near and prune:
                # the tangent rule holds for the areas' own corners; the nodes stand NODE_SLACK out, on a
                # simplified outline, where a nearly straight stretch can need an edge the rule drops: before
                # saying there is no way, every edge of the widest set is tried (once; the blocks are cached)
                prune = False
                continue
            if wider <= near:
                if cap < cap_all and scale * max(math.dist(a, b), 1.0) >= 2.0 * cap - 1e-9:
                    return None  # every area within limit/2 searched, every edge tried: none that short
                if math.isfinite(cap) and scale * max(math.dist(a, b), 1.0) >= 2.0 * cap - 1e-9:
                    raise InfeasibleError.coded(
                        "NO_FLY_OUT_OF_REACH", "no way from ({ax:.1f}, {ay:.1f}) to ({bx:.1f}, {by:.1f}) in the "
                        "local frame keeps CLEARANCE ({c:g} m) from the NO_FLY areas within one battery's flight "
                        "({reach:.0f} m) and radio range ({radio:.0f} m).", ax=a[0], ay=a[1], bx=b[0], by=b[1],
                        c=self.clearance,
                        reach=self.reach, radio=self.span / 2.0)
                raise InfeasibleError.coded(
                    "NO_FLY_CLOSED", "no way from ({ax:.1f}, {ay:.1f}) to ({bx:.1f}, {by:.1f}) in the local frame "
                    "keeps CLEARANCE ({c:g} m) from the NO_FLY areas: they close every way between.", ax=a[0],
                    ay=a[1], bx=b[0], by=b[1], c=self.clearance)
            near |= wider

    def _piece_of(self, p: XY) -> int | None:
        """Which piece of free air ``p`` is in: the ground outside the areas (a millimetre in, as every
        path's check) within a frame round them all, cut into its connected pieces: the open country
        and each clearing or courtyard the areas close. Every way the search can find runs inside one
        piece (its corners and ends lie in the frame), so two ends in two pieces have none, and a wood
        round a clearing is not searched edge by edge to learn it. None when ``p`` lies outside the frame
        or on a piece's edge (the search decides)."""
        if self._free is None:
            x0, y0 = self._bounds[:, :2].min(axis=0) - FRAME_M
            x1, y1 = self._bounds[:, 2:].max(axis=0) + FRAME_M
            free = shapely.box(x0, y0, x1, y1).difference(shapely.union_all(self._inner))
            pieces = np.array([g for g in getattr(free, "geoms", [free]) if not g.is_empty], dtype=object)
            shapely.prepare(pieces)
            self._free = (pieces, shapely.STRtree(pieces))
        got = self._piece_memo.get(p, -1)
        if got != -1:
            return got
        pieces, tree = self._free
        pt = Point(p)
        cand = tree.query(pt)  # boxes; then each prepared piece's own test, the piece first
        hit = cand[shapely.contains_properly(pieces[cand], pt)] if len(cand) else cand
        got = int(hit[0]) if len(hit) == 1 else None
        if len(self._piece_memo) > 50000:
            self._piece_memo.clear()
        self._piece_memo[p] = got
        return got

    def _parts_near(self, path: Sequence[XY]) -> set[int]:
        assert self._part_tree is not None
        return set(int(i) for i in self._part_tree.query(LineString(path).convex_hull, predicate="intersects"))

    def _parts_in_box(self, a: XY, b: XY, scale: float) -> set[int]:
        assert self._part_tree is not None
        cx, cy = (a[0] + b[0]) / 2, (a[1] + b[1]) / 2
        r = scale * max(math.dist(a, b), 1.0) / 2
        box = shapely.box(cx - r, cy - r, cx + r, cy + r)
        return set(int(i) for i in self._part_tree.query(box, predicate="intersects"))

    def _corners_of(self, i: int) -> _Corners:
        """The nodes a shortest path may turn at round grown area ``i``: the convex corners of the area
        grown by :data:`NODE_SLACK` and simplified within it (a wood's outline of hundreds of vertices
        becomes a few dozen; the simplified outline stays outside the area, so its corners are free
        air), with their neighbours on that outline. A shortest path round polygons bends only at
        convex corners, and leaves each along a line that has both neighbours on one side."""
        if i not in self._corners:
            poly = self.parts[i].buffer(NODE_SLACK, join_style="mitre", mitre_limit=2.0).simplify(
                NODE_SLACK / 2, preserve_topology=True)
            xs, ps, ns = [], [], []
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
                    xs.append(xy[keep])
                    ps.append(prev[keep])
                    ns.append(nxt[keep])
            self._corners[i] = _Corners(_stack(xs), _stack(ps), _stack(ns))
        return self._corners[i]

    def _visible_pairs(self, frm: np.ndarray, to: np.ndarray) -> np.ndarray:
        """(len(frm),) bool: whether the straight line ``frm[k]`` → ``to[k]`` stays out of every grown
        area (one bulk query; a point to itself is visible)."""
        ok = np.ones(len(frm), dtype=bool)
        if self._tree is None or not len(frm):
            return ok
        moving = np.flatnonzero(np.any(frm != to, axis=1))
        if len(moving):
            lines = shapely.linestrings(np.stack([frm[moving], to[moving]], axis=1))
            ok[moving[self._hits(lines)]] = False
        return ok

    def _pairs(self, parts: Sequence[int]) -> tuple[np.ndarray, np.ndarray]:
        """The pairs (k, m) of positions in ``parts`` (k <= m, row by row) whose parts may share an edge:
        those no further apart than ``span`` (parts further apart share no piece of a way)."""
        ps = np.asarray(parts, dtype=np.int64)
        k, m = np.triu_indices(len(ps))
        if math.isfinite(self.span) and len(k):
            bb = self._bounds
            bi, bj = bb[ps[k]], bb[ps[m]]
            gap = np.max(np.stack([bi[:, 0] - bj[:, 2], bj[:, 0] - bi[:, 2], bi[:, 1] - bj[:, 3],
                                   bj[:, 1] - bi[:, 3]]), axis=0)
            keep = gap <= self.span
            k, m = k[keep], m[keep]
        return k, m

    def _ensure_blocks(self, parts: Sequence[int], prune: bool = True) -> None:
        """Compute (in one bulk query) the visible tangent edges between the corners of every pair of
        ``parts`` not yet known. Visibility is against every grown area, so a pair's block holds for
        any search that meets it."""
        store = self._store[prune]
        ps = np.asarray(parts, dtype=np.int64)
        k, m = self._pairs(parts)
        keys = ps[k] * len(self.parts) + ps[m]
        new = ~store.known(keys)
        todo = list(zip(ps[k[new]].tolist(), ps[m[new]].tolist()))
        if not todo:
            return
        cand = []
        for i, j in todo:
            ci, cj = self._corners_of(i), self._corners_of(j)
            if i == j:
                u, v = np.triu_indices(len(ci.xy), k=1)
            else:
                u, v = np.divmod(np.arange(len(ci.xy) * len(cj.xy)), max(len(cj.xy), 1))
            keep = np.any(ci.xy[u] != cj.xy[v], axis=1)
            if prune:
                keep &= ci.tangent(u, cj.xy[v]) & cj.tangent(v, ci.xy[u])
            if math.isfinite(self.span):
                keep &= np.hypot(*(ci.xy[u] - cj.xy[v]).T) <= self.span
            cand.append((u[keep], v[keep]))
        frm = np.concatenate([self._corners_of(i).xy[u] for (i, _), (u, _) in zip(todo, cand)] or [np.zeros((0, 2))])
        to = np.concatenate([self._corners_of(j).xy[v] for (_, j), (_, v) in zip(todo, cand)] or [np.zeros((0, 2))])
        ok = self._visible_pairs(frm, to)
        start = 0
        for (i, j), (u, v) in zip(todo, cand):
            seg = ok[start:start + len(u)]
            start += len(u)
            u, v = u[seg], v[seg]
            w = np.hypot(*(self._corners_of(i).xy[u] - self._corners_of(j).xy[v]).T)
            store.add(i * len(self.parts) + j, u, v, w)
        store.commit()

    def _graph(self, parts: Sequence[int], prune: bool = True) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """The corner nodes of ``parts`` (xy, and the node offset of each part) and the edges between them
        (rows, cols, lengths), cached by the set of parts."""
        key = (*parts, prune)
        g = self._graphs.get(key)
        if g is None:
            self._ensure_blocks(parts, prune)
            sizes = [len(self._corners_of(i).xy) for i in parts]
            off = dict(zip(parts, np.concatenate([[0], np.cumsum(sizes)[:-1]]).astype(int)))
            xy = np.concatenate([self._corners_of(i).xy for i in parts]) if len(parts) else np.zeros((0, 2))
            # every pair's block, pair after pair (row by row) as a loop over the pairs would stack them
            ps = np.asarray(parts, dtype=np.int64)
            k, m = self._pairs(parts)
            offs = np.array([off[i] for i in parts], dtype=np.int64)
            u, v, w, pair = self._store[prune].gather(ps[k] * len(self.parts) + ps[m])
            if len(self._graphs) > 4096:
                self._graphs.clear()
            g = self._graphs[key] = (xy, u + offs[k[pair]], v + offs[m[pair]], w)
        return g

    def _ends(self, p: XY, parts: Sequence[int], memo: dict, prune: bool = True) -> tuple[np.ndarray, np.ndarray]:
        """The corners of ``parts`` (graph order) that ``p`` sees along a tangent line, and how far."""
        idx, dist, base = [], [], 0
        todo = [i for i in parts if i not in memo]
        if todo:
            pts = np.asarray(p, dtype=float)
            cand = []
            for i in todo:
                c = self._corners_of(i)
                ok_k = np.ones(len(c.xy), dtype=bool)
                if prune:
                    ok_k &= c.tangent(np.arange(len(c.xy)), np.repeat(pts[None, :], len(c.xy), axis=0))
                if math.isfinite(self.span):
                    ok_k &= np.hypot(*(c.xy - pts).T) <= self.span
                k = np.flatnonzero(ok_k)
                cand.append(k)
            to = np.concatenate([self._corners_of(i).xy[k] for i, k in zip(todo, cand)] or [np.zeros((0, 2))])
            ok = self._visible_pairs(np.repeat(pts[None, :], len(to), axis=0), to)
            start = 0
            for i, k in zip(todo, cand):
                seg = ok[start:start + len(k)]
                start += len(k)
                k = k[seg]
                memo[i] = (k, np.hypot(*(self._corners_of(i).xy[k] - pts).T))
        for i in parts:
            k, d = memo[i]
            idx.append(k + base)
            dist.append(d)
            base += len(self._corners_of(i).xy)
        return np.concatenate(idx).astype(int), np.concatenate(dist)

    def _seen_from(self, p: XY, prune: bool) -> dict:
        """The memo of :meth:`_ends` for the point ``p``: what it sees depends on the point alone, and
        the legs of a sortie search (the greedy's, the access points') start and end at the same trail
        ends again and again."""
        key = (p, prune)
        got = self._seen.get(key)
        if got is None:
            if len(self._seen) > 20000:
                self._seen.clear()
            got = self._seen[key] = {}
        return got

    def _search(self, a: XY, b: XY, parts: Sequence[int], prune: bool = True) -> list[XY] | None:
        """The shortest path a → b over the visibility graph of ``a``, ``b`` and the corners of ``parts``
        (the straight line a-b is blocked: :meth:`leg` asked). Only tangent edges are kept (a shortest
        path never bends at a corner it could cut); the corners' edges come from the cache, and ``a``
        and ``b`` join them by one bulk visibility query each, remembered per point and part."""
        from scipy.sparse import coo_matrix
        from scipy.sparse.csgraph import dijkstra

        xy, rows, cols, ws = self._graph(parts, prune)
        n = len(xy)
        if n == 0:
            return None
        ia, da = self._ends(a, parts, self._seen_from(a, prune), prune)
        ib, db = self._ends(b, parts, self._seen_from(b, prune), prune)
        if not len(ia) or not len(ib):
            return None
        r = np.concatenate([rows, np.full(len(ia), n), ib])
        c = np.concatenate([cols, ia, np.full(len(ib), n + 1)])
        w = np.concatenate([ws, da, db])
        graph = coo_matrix((w, (r, c)), shape=(n + 2, n + 2)).tocsr()
        dist, pred = dijkstra(graph, directed=False, indices=n, return_predecessors=True)
        if not math.isfinite(dist[n + 1]):
            return None
        path = [n + 1]
        while path[-1] != n:
            path.append(int(pred[path[-1]]))
        return [a, *(tuple(map(float, xy[k])) for k in reversed(path[1:-1])), b]


class _BlockStore:
    """The edges of every pair of parts computed so far, in one flat array per field, and per pair key
    (``i * n + j``) where its block starts and ends: a graph of hundreds of parts gathers its pairs'
    blocks by a few array operations (a loop over its pairs in Python was most of a search's time)."""

    def __init__(self) -> None:
        self.keys = np.zeros(0, dtype=np.int64)  # sorted
        self.start = np.zeros(0, dtype=np.int64)
        self.end = np.zeros(0, dtype=np.int64)
        self.u = np.zeros(0, dtype=np.int64)
        self.v = np.zeros(0, dtype=np.int64)
        self.w = np.zeros(0)
        self._new: list[tuple[int, np.ndarray, np.ndarray, np.ndarray]] = []

    def known(self, keys: np.ndarray) -> np.ndarray:
        if not len(self.keys):
            return np.zeros(len(keys), dtype=bool)
        at = np.searchsorted(self.keys, keys)
        return (at < len(self.keys)) & (self.keys[np.minimum(at, len(self.keys) - 1)] == keys)

    def add(self, key: int, u: np.ndarray, v: np.ndarray, w: np.ndarray) -> None:
        self._new.append((int(key), u, v, w))

    def commit(self) -> None:
        if not self._new:
            return
        n0 = len(self.u)
        lens = np.array([len(u) for _, u, _, _ in self._new], dtype=np.int64)
        starts = n0 + np.concatenate([[0], np.cumsum(lens)[:-1]]).astype(np.int64)
        keys = np.array([k for k, _, _, _ in self._new], dtype=np.int64)
        self.u = np.concatenate([self.u, *(np.asarray(u, dtype=np.int64) for _, u, _, _ in self._new)])
        self.v = np.concatenate([self.v, *(np.asarray(v, dtype=np.int64) for _, _, v, _ in self._new)])
        self.w = np.concatenate([self.w, *(np.asarray(w, dtype=float) for _, _, _, w in self._new)])
        allk = np.concatenate([self.keys, keys])
        order = np.argsort(allk, kind="stable")
        self.keys = allk[order]
        self.start = np.concatenate([self.start, starts])[order]
        self.end = np.concatenate([self.end, starts + lens])[order]
        self._new = []

    def gather(self, keys: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """The blocks of ``keys`` (all known), concatenated in that order, and for each edge the index
        of its pair in ``keys``."""
        at = np.searchsorted(self.keys, keys)
        st, en = self.start[at], self.end[at]
        lens = en - st
        total = int(lens.sum())
        pair = np.repeat(np.arange(len(keys)), lens)
        idx = np.arange(total) - np.repeat(np.cumsum(lens) - lens, lens) + st[pair]
        return self.u[idx], self.v[idx], self.w[idx], pair


def _length(path: Sequence[XY]) -> float:
    return float(sum(math.dist(p, q) for p, q in zip(path, path[1:])))


def _stack(parts: list[np.ndarray]) -> np.ndarray:
    return np.concatenate(parts) if parts else np.zeros((0, 2))


@dataclass(frozen=True)
class _Corners:
    """The convex corners of one grown area's node outline, with each one's neighbours on it."""

    xy: np.ndarray
    prev: np.ndarray
    nxt: np.ndarray

    def tangent(self, k: np.ndarray, other: np.ndarray) -> np.ndarray:
        """Whether the line from corner ``k[m]`` to ``other[m]`` has both of the corner's neighbours on one
        side (or on it): the only lines a shortest path leaves a corner by."""
        u = self.xy[k]
        d = other - u
        c1 = d[:, 0] * (self.prev[k, 1] - u[:, 1]) - d[:, 1] * (self.prev[k, 0] - u[:, 0])
        c2 = d[:, 0] * (self.nxt[k, 1] - u[:, 1]) - d[:, 1] * (self.nxt[k, 0] - u[:, 0])
        # a neighbour up to NODE_SLACK across the line still counts as on it: the outline is simplified
        # within half of that, and the line may run in the band between the outline and the area
        tol = NODE_SLACK * np.hypot(d[:, 0], d[:, 1]) + 1e-9
        return ((c1 >= -tol) & (c2 >= -tol)) | ((c1 <= tol) & (c2 <= tol))


__all__ = ["EDGE_TOL", "Leg", "NoFlyAreas"]
