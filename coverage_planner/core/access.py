"""Access-point refinement: the reduced MIQP of the paper (Section VI-D) and its exact check.

How it works, the paper's deviations and the measured figures: ``docs/access-points.md``.
"""

from __future__ import annotations

import math
import time
import warnings
from dataclasses import dataclass, field, replace
from typing import Sequence

import numpy as np

from .errors import InfeasibleError, InputError, MissingDependency, coded, in_subarea, joined
from .model import LENGTH_TOL, Fleet, Point, Sortie, Trail, UavPlan
from .progress import Progress, check_canceled
from .sorties import check_sorties, visit_at, visit_for

#: Two consecutive edges of a loop whose directions differ by less than this (rad) are merged.
COLLINEAR_RAD = 1e-9

#: An access point closer than this (m) to a vertex of its loop is put on the vertex: solver
#: tolerances leave points a micrometre off a corner, which would be a needless tiny segment.
VERTEX_SNAP_M = 1e-3

#: SCIP settings of every MIQP besides the limits. SCIP looks only for chains better than the
#: start by more than its gap (the start's objective, so lowered, is its cutoff), so the primal
#: heuristics, which cost most of the root node, are off: node LP solutions are enough to find
#: such a chain when one exists. Five separation rounds at the root (more rounds cost more than
#: the nodes they save on these chains, measured in bench/bench_uav.py).
_SCIP_SETTINGS = {
    "separating/maxroundsroot": 5,
}


@dataclass(frozen=True)
class SortieRefine:
    """What the refinement did to one sortie.

    Objectives are the squared-distance objective of the sortie (m², car legs included):
    ``objective_before`` of the input, ``objective_start`` of the start handed to SCIP,
    ``objective_after`` of SCIP's decision after the exact polish (before the acceptance test).
    """

    uav: int
    status: str  # SCIP's status: optimal, gaplimit, nodelimit, timelimit, ... (or the solver error)
    gap: float  # SCIP's final relative gap (inf when it found no solution)
    n_binaries: int
    objective_before: float
    objective_after: float
    length_before: float  # real sortie length, m
    length_after: float  # of the returned sortie (equals before when not kept), m
    kept: bool  # True when the new access points were kept
    reason: str = ""
    solve_s: float = 0.0
    windows: int = 1  # chains solved for this sortie (1: the whole sortie at once)
    objective_start: float = math.nan
    objective_scip: float = math.nan  # SCIP's own incumbent before the exact polish (nan: none beat its cutoff)
    lower_bound: float = math.nan  # proven: no access points give less (m²)
    nodes: int = 0  # SCIP's branch-and-bound nodes
    n_stretches: int = 0  # stretches of loops left after the pruning (the MIQP's candidate sets)
    time_capped: bool = False  # SCIP stopped on the wall-clock safety cap (result may vary)

    @property
    def miqp_gain(self) -> float:
        """What SCIP and the polish took off the start's objective (m²)."""
        return self.objective_start - self.objective_after


@dataclass(frozen=True)
class RefineReport:
    """The outcome of :func:`refine_access_points`."""

    accepted: bool  # at least one sortie kept new access points and the total got shorter
    message: str
    miqp_s: float
    n_binaries: int
    n_pruned: int  # loop edges the lower bound removed entirely before the solve
    objective_before: float
    objective_after: float  # of the returned plan, m²
    inter_trail_before: float
    inter_trail_after: float
    transit_before: float
    transit_after: float
    sorties: tuple[SortieRefine, ...] = field(default_factory=tuple)
    time_capped: bool = False  # some SCIP solve stopped on the wall-clock cap: the result may vary
    objective_start: float = math.nan  # sum of the starts handed to SCIP, m²
    objective_miqp: float = math.nan  # sum of the sorties' objective_after (the MIQP's result before acceptance)
    lower_bound: float = math.nan  # sum of the sorties' proven lower bounds, m² (nan after windows)
    nodes: int = 0

    @property
    def start_gain(self) -> float:
        """What the start alone took off the input's objective (m²)."""
        return self.objective_before - self.objective_start

    @property
    def miqp_gain(self) -> float:
        """What SCIP and the polish took off the start's objective (m²)."""
        return self.objective_start - self.objective_miqp


# --------------------------------------------------------------------------- shared helpers


def _trail_map(trails: Sequence[Trail]) -> dict[object, Trail]:
    return {t.trail_id: t for t in trails}


def squared_objective(sortie: Sortie, fleet: Fleet | None = None) -> float:
    """The MIQP's objective for one sortie: sum of squared transit legs, car legs included (m²).

    With a ``fleet`` that flies round no-fly areas, a leg is the path it really flies, and each of
    its straight pieces counts (the MIQP's anchored legs, :func:`_anchors_of`)."""
    total = 0.0
    for a, b in _legs(sortie):
        path = fleet.transit(a, b) if fleet is not None and fleet.has_no_fly else (a, b)
        total += sum((q[0] - p[0]) ** 2 + (q[1] - p[1]) ** 2 for p, q in zip(path, path[1:]))
    return total


def _legs(sortie: Sortie) -> list[tuple[Point, Point]]:
    """The sortie's transit legs (from, to): take-off to the first entry, exit to entry, last exit to landing."""
    out, prev = [], sortie.takeoff
    for v in sortie.visits:
        out.append((prev, v.entry))
        prev = v.exit
    out.append((prev, sortie.landing))
    return out


def _simplified_ring(trail: Trail) -> np.ndarray:
    """The loop's vertices with repeated and collinear ones removed (closed: last == first).

    The vertices are copies of the trail's own coordinates, so a point put on one is exactly a
    vertex of the trail.
    """
    c = np.asarray(trail.coords[:-1], dtype=float)
    keep = [c[0]]
    for p in c[1:]:
        if math.hypot(p[0] - keep[-1][0], p[1] - keep[-1][1]) > 1e-9:
            keep.append(p)
    if len(keep) > 1 and math.hypot(keep[-1][0] - keep[0][0], keep[-1][1] - keep[0][1]) <= 1e-9:
        keep.pop()
    pts = np.asarray(keep)
    changed = True
    while changed and len(pts) > 3:
        changed = False
        n = len(pts)
        out = []
        for i in range(n):
            a, b, c2 = pts[i - 1], pts[i], pts[(i + 1) % n]
            u, w = b - a, c2 - b
            cross = u[0] * w[1] - u[1] * w[0]
            dot = u[0] * w[0] + u[1] * w[1]
            if abs(math.atan2(cross, dot)) < COLLINEAR_RAD:
                changed = True
                continue
            out.append(b)
        if changed:
            pts = np.asarray(out)
    return np.vstack([pts, pts[:1]])


def _same_point(p: Point, q: Point) -> bool:
    return abs(p[0] - q[0]) <= LENGTH_TOL and abs(p[1] - q[1]) <= LENGTH_TOL


def _sortie_with(sortie: Sortie, tmap: dict[object, Trail], choices: Sequence) -> Sortie:
    """The sortie flown with new access points: a point per loop, True/False (forward) per open trail."""
    visits = []
    for v, ch in zip(sortie.visits, choices):
        t = tmap[v.trail_id]
        if t.closed:
            visits.append(visit_at(t, (float(ch[0]), float(ch[1]))))
        else:
            visits.append(visit_for(t, 0.0 if ch else 0.5))
    return Sortie(sortie.subarea_id, sortie.uav, sortie.takeoff, sortie.landing, tuple(visits))


def _chain_dp(
    entries: Sequence[np.ndarray],
    exits: Sequence[np.ndarray],
    takeoff: np.ndarray,
    landing: np.ndarray,
    *,
    euclidean: bool = False,
    anchors: Sequence[_Anchor | None] = (),
) -> tuple[float, list[int]]:
    """Optimal chain take-off -> one candidate per visit -> landing (candidate ``j`` of visit ``k``
    is entered at ``entries[k][j]`` and left at ``exits[k][j]``). Returns (value, chosen indices).
    ``anchors`` (squared only): legs bent round no-fly areas, as in :func:`_leg_cost`."""
    if anchors and euclidean:
        raise ValueError("anchored legs are a squared objective")
    f = np.zeros(1)
    prev = np.asarray(takeoff, dtype=float)[None, :]
    back: list[np.ndarray] = []
    for k, (ent, ext) in enumerate(zip(entries, exits)):
        c = _dp_leg(prev, ent, anchors[k] if anchors else None)
        if euclidean:
            c = np.sqrt(c)
        tot = f[:, None] + c
        arg = np.argmin(tot, axis=0)
        f = tot[arg, np.arange(tot.shape[1])]
        back.append(arg)
        prev = ext
    la = np.asarray(landing, dtype=float)
    c = _dp_leg(prev, la[None, :], anchors[len(entries)] if anchors else None)[:, 0]
    if euclidean:
        c = np.sqrt(c)
    last = int(np.argmin(f + c))
    value = float(f[last] + c[last])
    idx = [last]
    for arg in reversed(back[1:]):
        idx.append(int(arg[idx[-1]]))
    idx.reverse()
    return value, idx


def _dp_leg(frm: np.ndarray, to: np.ndarray, anc: _Anchor | None) -> np.ndarray:
    """(len(frm), len(to)) squared costs of the legs frm[i] -> to[j]."""
    if anc is None:
        dx = to[None, :, 0] - frm[:, None, 0]
        dy = to[None, :, 1] - frm[:, None, 1]
        return dx * dx + dy * dy
    out = ((anc.first[0] - frm[:, 0]) ** 2 + (anc.first[1] - frm[:, 1]) ** 2)[:, None] + anc.inner
    return out + ((to[:, 0] - anc.last[0]) ** 2 + (to[:, 1] - anc.last[1]) ** 2)[None, :]


# --------------------------------------------------------------------------- one chain


@dataclass
class _Visit:
    """One visit of a chain in the local frame (coordinates minus the chain's origin).

    A loop has its simplified ring (``ring``: local, ``ring_xy``: the trail's own coordinates);
    an open trail its two ends and the directions it may be flown in (0: forward, 1: reversed).
    """

    ring: np.ndarray | None
    ring_xy: np.ndarray | None
    ends: tuple[np.ndarray, np.ndarray] | None = None
    dirs: tuple[int, ...] = (0, 1)

    def entry_exit(self, d: int) -> tuple[np.ndarray, np.ndarray]:
        f, g = self.ends
        return (f, g) if d == 0 else (g, f)


@dataclass(frozen=True)
class _Anchor:
    """A leg the no-fly areas bend: it leaves towards ``first`` and arrives from ``last`` (the first and
    last corners of its detour, local frame), and its pieces between them cost ``inner`` (m²). The
    leg's cost |first - from|² + inner + |to - last|² stays a convex quadratic of its ends."""

    first: np.ndarray
    last: np.ndarray
    inner: float


@dataclass
class _Chain:
    origin: np.ndarray
    takeoff: np.ndarray  # local
    landing: np.ndarray
    visits: list[_Visit]
    anchors: list[_Anchor | None] = field(default_factory=list)  # per leg (m + 1); empty: all straight

    def anchor(self, leg: int) -> _Anchor | None:
        return self.anchors[leg] if self.anchors else None

    @property
    def inner(self) -> float:
        return float(sum(a.inner for a in self.anchors if a is not None))


# A chain's solution: per visit (edge, t) on a loop's simplified ring, or (direction,) for an open trail.
_Sol = list[tuple]


def _anchors_of(sortie: Sortie, origin: np.ndarray, fleet: Fleet | None) -> list[_Anchor | None]:
    """Per leg of the sortie as it is: the anchor of its detour round the no-fly areas, or None."""
    if fleet is None or not fleet.has_no_fly:
        return []
    out: list[_Anchor | None] = []
    for a, b in _legs(sortie):
        path = fleet.transit(a, b)
        if len(path) <= 2:
            out.append(None)
            continue
        inner = float(sum((q[0] - p[0]) ** 2 + (q[1] - p[1]) ** 2 for p, q in zip(path[1:-1], path[2:-1])))
        out.append(_Anchor(np.asarray(path[1], float) - origin, np.asarray(path[-2], float) - origin, inner))
    return out if any(x is not None for x in out) else []


def _chain_of(sortie: Sortie, tmap: dict[object, Trail], open_direction: bool,
              fleet: Fleet | None = None) -> _Chain:
    coords = [np.asarray(tmap[v.trail_id].coords, dtype=float) for v in sortie.visits]
    origin = np.mean(np.vstack(coords + [np.array([sortie.takeoff, sortie.landing])]), axis=0)
    visits = []
    for v in sortie.visits:
        t = tmap[v.trail_id]
        if t.closed:
            ring_xy = _simplified_ring(t)
            visits.append(_Visit(ring_xy - origin, ring_xy))
        else:
            f = np.asarray(t.coords[0], dtype=float) - origin
            g = np.asarray(t.coords[-1], dtype=float) - origin
            dirs = (0, 1) if open_direction else ((0,) if _same_point(v.entry, t.coords[0]) else (1,))
            visits.append(_Visit(None, None, (f, g), dirs))
    return _Chain(origin, np.asarray(sortie.takeoff, float) - origin, np.asarray(sortie.landing, float) - origin,
                  visits, _anchors_of(sortie, origin, fleet))


def _loop_point(vis: _Visit, edge: int, t: float, *, local: bool = True) -> np.ndarray:
    ring = vis.ring if local else vis.ring_xy
    if t <= 0.0:
        return ring[edge]
    if t >= 1.0:
        return ring[edge + 1]
    return ring[edge] + t * (ring[edge + 1] - ring[edge])


def _points(ch: _Chain, sol: _Sol) -> tuple[list[np.ndarray], list[np.ndarray]]:
    ent, ext = [], []
    for vis, s in zip(ch.visits, sol):
        if vis.ring is None:
            a, b = vis.entry_exit(s[0])
        else:
            a = b = _loop_point(vis, s[0], s[1])
        ent.append(a)
        ext.append(b)
    return ent, ext


def _leg_cost(ch: _Chain, leg: int, frm: np.ndarray, to: np.ndarray) -> float:
    anc = ch.anchor(leg)
    if anc is None:
        return float((to[0] - frm[0]) ** 2 + (to[1] - frm[1]) ** 2)
    return float((anc.first[0] - frm[0]) ** 2 + (anc.first[1] - frm[1]) ** 2 + anc.inner
                 + (to[0] - anc.last[0]) ** 2 + (to[1] - anc.last[1]) ** 2)


def _objective(ch: _Chain, sol: _Sol) -> float:
    ent, ext = _points(ch, sol)
    prev = ch.takeoff
    total = 0.0
    for k, (a, b) in enumerate(zip(ent, ext)):
        total += _leg_cost(ch, k, prev, a)
        prev = b
    return total + _leg_cost(ch, len(ent), prev, ch.landing)


def _on_ring(ring: np.ndarray, p: np.ndarray) -> tuple[int, float, float]:
    """(edge, t, distance) of the point of the ring nearest ``p``."""
    a, b = ring[:-1], ring[1:]
    d = b - a
    len2 = np.einsum("ij,ij->i", d, d)
    t = np.clip(np.einsum("ij,ij->i", p - a, d) / np.where(len2 > 0, len2, 1.0), 0.0, 1.0)
    foot = a + t[:, None] * d
    dist = np.hypot(foot[:, 0] - p[0], foot[:, 1] - p[1])
    i = int(np.argmin(dist))
    return i, float(t[i]), float(dist[i])


def _sol_of_sortie(ch: _Chain, sortie: Sortie) -> _Sol:
    """The chain solution of the sortie's own access points."""
    sol: _Sol = []
    for vis, v in zip(ch.visits, sortie.visits):
        if vis.ring is None:
            f = vis.ends[0] + ch.origin
            sol.append((0 if _same_point(v.entry, (float(f[0]), float(f[1]))) else 1,))
        else:
            e, t, _ = _on_ring(vis.ring, np.asarray(v.entry, float) - ch.origin)
            sol.append((e, t))
    return sol


def _snap(vis: _Visit, edge: int, t: float) -> tuple[int, float]:
    """Put a point within VERTEX_SNAP_M of an end of its edge on that end (t = 0 or 1)."""
    length = float(np.hypot(*(vis.ring[edge + 1] - vis.ring[edge])))
    if t * length <= VERTEX_SNAP_M:
        return edge, 0.0
    if (1.0 - t) * length <= VERTEX_SNAP_M:
        return edge, 1.0
    return edge, t


def _polish(ch: _Chain, sol: _Sol) -> _Sol:
    """The exact optimum of the continuous positions with the edges and directions of ``sol`` kept.

    Every loop's access point moves along its edge (``t`` in [0, 1]): the squared chain is a
    bounded linear least-squares problem, solved exactly (scipy's BVLS). Points within
    :data:`VERTEX_SNAP_M` of a vertex are then put on it.
    """
    from scipy.optimize import lsq_linear

    m = len(ch.visits)
    loops = [k for k, vis in enumerate(ch.visits) if vis.ring is not None]
    if not loops:
        return list(sol)
    col = {k: c for c, k in enumerate(loops)}
    n_rows = 2 * (m + 1 + sum(a is not None for a in ch.anchors))
    a_mat = np.zeros((n_rows, len(loops)))
    rhs = np.zeros(n_rows)  # the legs' pieces are a_mat @ t + rhs

    def add(row: int, k: int, sign: float, entry: bool) -> None:
        vis = ch.visits[k]
        if vis.ring is None:
            a, b = vis.entry_exit(sol[k][0])
            rhs[row:row + 2] += sign * (a if entry else b)
        else:
            e = sol[k][0]
            p, q = vis.ring[e], vis.ring[e + 1]
            a_mat[row:row + 2, col[k]] += sign * (q - p)
            rhs[row:row + 2] += sign * p

    r = 0
    for leg in range(m + 1):
        anc = ch.anchor(leg)
        if leg < m:
            add(r, leg, 1.0, True)
        else:
            rhs[r:r + 2] += ch.landing
        if anc is not None:  # two pieces: (to - last) and (first - from)
            rhs[r:r + 2] -= anc.last
            r += 2
            rhs[r:r + 2] += anc.first
        if leg > 0:
            add(r, leg - 1, -1.0, False)
        else:
            rhs[r:r + 2] -= ch.takeoff
        r += 2
    res = lsq_linear(a_mat, -rhs, bounds=(0.0, 1.0), method="bvls", tol=1e-12)
    out = list(sol)
    for k in loops:
        t = min(max(float(res.x[col[k]]), 0.0), 1.0)
        out[k] = _snap(ch.visits[k], sol[k][0], t)
    return out


def _dp_start(ch: _Chain, spacing: float, max_points: int, extra: _Sol | None) -> _Sol:
    """The coarse DP's chain: candidates every ``spacing`` m along every edge (vertices and the
    points of ``extra`` included), so it is never worse than ``extra``."""
    entries, exits, labels = [], [], []
    for k, vis in enumerate(ch.visits):
        if vis.ring is None:
            pe = [vis.entry_exit(d) for d in vis.dirs]
            entries.append(np.array([p for p, _ in pe]))
            exits.append(np.array([q for _, q in pe]))
            labels.append([(d,) for d in vis.dirs])
            continue
        ring = vis.ring
        seg = np.hypot(*np.diff(ring, axis=0).T)
        h = max(spacing, float(seg.sum()) / max_points)
        pts, lab = [], []
        for i in range(len(seg)):
            n = max(1, int(math.ceil(seg[i] / h)))
            ts = np.arange(n) / n
            pts.append(ring[i] + ts[:, None] * (ring[i + 1] - ring[i]))
            lab += [(i, float(t)) for t in ts]
        if extra is not None:
            e, t = extra[k]
            pts.append(_loop_point(vis, e, t)[None, :])
            lab.append((e, t))
        p = np.vstack(pts)
        entries.append(p)
        exits.append(p)
        labels.append(lab)
    _, idx = _chain_dp(entries, exits, ch.takeoff, ch.landing, anchors=ch.anchors)
    return [labels[k][j] for k, j in enumerate(idx)]


# --------------------------------------------------------------------------- exact pruning


def _seg_seg_d2(p0: np.ndarray, p1: np.ndarray, q0: np.ndarray, q1: np.ndarray) -> np.ndarray:
    """Squared distance between segments [p0, p1] and [q0, q1] (broadcast over leading axes;
    a segment may be a point)."""

    def pt_seg(x: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        d = b - a
        l2 = d[..., 0] ** 2 + d[..., 1] ** 2
        w = x - a
        t = np.clip((w[..., 0] * d[..., 0] + w[..., 1] * d[..., 1]) / np.where(l2 > 0, l2, 1.0), 0.0, 1.0)
        fx = w[..., 0] - t * d[..., 0]
        fy = w[..., 1] - t * d[..., 1]
        return fx * fx + fy * fy

    def cross(u: np.ndarray, v: np.ndarray) -> np.ndarray:
        return u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]

    p0, p1, q0, q1 = np.broadcast_arrays(p0, p1, q0, q1)
    d = np.minimum(np.minimum(pt_seg(p0, q0, q1), pt_seg(p1, q0, q1)),
                   np.minimum(pt_seg(q0, p0, p1), pt_seg(q1, p0, p1)))
    u, v = p1 - p0, q1 - q0
    crossing = (cross(u, q0 - p0) * cross(u, q1 - p0) < 0) & (cross(v, p0 - q0) * cross(v, p1 - q0) < 0)
    return np.where(crossing, 0.0, d)


@dataclass
class _Cells:
    """Candidate sets of one visit for the lower bound: cell ``j`` is entered somewhere on the
    segment ``[e0[j], e1[j]]`` and left somewhere on ``[x0[j], x1[j]]`` (the same stretch of a
    loop; the two ends of an open trail); ``lab[j]`` is (edge, t0, t1) or (direction, 0, 0)."""

    e0: np.ndarray
    e1: np.ndarray
    x0: np.ndarray
    x1: np.ndarray
    lab: np.ndarray

    def take(self, keep: np.ndarray) -> _Cells:
        return _Cells(self.e0[keep], self.e1[keep], self.x0[keep], self.x1[keep], self.lab[keep])


def _cells_lower_bounds(ch: _Chain, cells: list[_Cells]) -> list[np.ndarray]:
    """For every cell, a lower bound on the objective of any chain passing through it.

    Each leg costs at least the squared distance between the two cells it joins, so a
    forward and a backward dynamic programme over cells give, for cell ``c`` of visit ``k``,
    ``F_k(c) + B_k(c) <= objective`` of every chain with visit ``k`` in ``c``.
    """
    m = len(cells)
    legs = []
    p0 = p1 = ch.takeoff[None, :]
    for k, c in enumerate(cells):
        legs.append(_cells_leg(ch.anchor(k), p0, p1, c.e0, c.e1))
        p0, p1 = c.x0, c.x1
    last = _cells_leg(ch.anchor(m), p0, p1, ch.landing[None], ch.landing[None])[:, 0]
    fwd = [legs[0][0]]
    for k in range(1, m):
        fwd.append((fwd[-1][:, None] + legs[k]).min(axis=0))
    bwd: list[np.ndarray] = [np.empty(0)] * m
    bwd[m - 1] = last
    for k in range(m - 2, -1, -1):
        bwd[k] = (legs[k + 1] + bwd[k + 1][None, :]).min(axis=1)
    return [fwd[k] + bwd[k] for k in range(m)]


def _cells_leg(anc: _Anchor | None, p0: np.ndarray, p1: np.ndarray, q0: np.ndarray, q1: np.ndarray) -> np.ndarray:
    """(len(p0), len(q0)): the least cost of a leg from somewhere on [p0, p1] to somewhere on [q0, q1]."""
    if anc is None:
        return _seg_seg_d2(p0[:, None], p1[:, None], q0[None], q1[None])
    out = _seg_seg_d2(p0, p1, anc.first[None], anc.first[None])[:, None] + anc.inner
    return out + _seg_seg_d2(anc.last[None], anc.last[None], q0, q1)[None, :]


def _initial_cells(ch: _Chain) -> list[_Cells]:
    out = []
    for vis in ch.visits:
        if vis.ring is None:
            pe = [vis.entry_exit(d) for d in vis.dirs]
            e = np.array([p for p, _ in pe])
            x = np.array([q for _, q in pe])
            lab = np.array([[d, 0.0, 0.0] for d in vis.dirs])
            out.append(_Cells(e, e, x, x, lab))
        else:
            a, b = vis.ring[:-1], vis.ring[1:]
            lab = np.column_stack([np.arange(len(a)), np.zeros(len(a)), np.ones(len(a))])
            out.append(_Cells(a, b, a, b, lab))
    return out


def _split(vis: _Visit, c: _Cells, parts: int, min_len: float) -> _Cells:
    """Every cell of a loop cut into up to ``parts`` equal stretches no shorter than ``min_len``
    (ends of edges kept exact); shorter cells stay whole."""
    e0, e1, lab = [], [], []
    lens = np.hypot(*(c.e1 - c.e0).T)
    for (ei, t0, t1), length in zip(c.lab, lens):
        k = int(min(parts, max(1, length // min_len)))
        ts = np.linspace(t0, t1, k + 1)
        a, b = vis.ring[int(ei)], vis.ring[int(ei) + 1]
        pts = a + ts[:, None] * (b - a)
        if ts[0] <= 0.0:
            pts[0] = a
        if ts[-1] >= 1.0:
            pts[-1] = b
        e0.append(pts[:-1])
        e1.append(pts[1:])
        lab.append(np.column_stack([np.full(k, ei), ts[:-1], ts[1:]]))
    if not lab:
        return c
    p, q, lb = np.vstack(e0), np.vstack(e1), np.vstack(lab)
    return _Cells(p, q, p, q, lb)


def _prune(
    ch: _Chain, ub: float, start: _Sol, rounds: int, parts: int = 4, min_len: float = 2.0
) -> tuple[list[_Cells], float]:
    """Cells that can hold a chain no worse than ``ub`` (exact), and the proven lower bound.

    The bound holds for every chain: a chain through a dropped cell costs more than ``ub``, one
    through a kept cell at least the smallest bound of the kept cells.

    Cells whose lower bound exceeds ``ub`` are dropped; the survivors are split into ``parts``
    (none shorter than ``min_len`` m: the edges of a curved loop are short already) and bounded
    again, ``rounds`` times. The cells holding the start are always kept, so the start
    (objective ``ub``) stays a solution of the pruned problem.
    """
    tol = 1e-9 * abs(ub) + 1e-6
    cells = _initial_cells(ch)
    lower = -math.inf
    for r in range(rounds + 1):
        lbs = _cells_lower_bounds(ch, cells)
        lower = max(lower, min(ub, min(float(lb.min()) for lb in lbs)))
        new = []
        for vis, c, lb, s in zip(ch.visits, cells, lbs, start):
            keep = lb <= ub + tol
            if vis.ring is None:
                keep |= c.lab[:, 0] == s[0]
            else:
                keep |= (c.lab[:, 0] == s[0]) & (c.lab[:, 1] <= s[1]) & (s[1] <= c.lab[:, 2])
            c = c.take(keep)
            if vis.ring is not None and r < rounds:
                c = _split(vis, c, parts, min_len)
            new.append(c)
        cells = new
    return cells, lower


def _stretches(c: _Cells) -> list[tuple[int, float, float]]:
    """Contiguous cells of one edge merged: (edge, t0, t1) stretches in edge order."""
    out: list[list[float]] = []
    for ei, t0, t1 in sorted(map(tuple, c.lab)):
        if out and out[-1][0] == ei and abs(t0 - out[-1][2]) <= 1e-12:
            out[-1][2] = t1
        else:
            out.append([ei, t0, t1])
    return [(int(e), float(a), float(b)) for e, a, b in out]


# --------------------------------------------------------------------------- the MIQP


@dataclass
class _MiqpResult:
    status: str
    gap: float
    sol: _Sol | None  # SCIP's decision (its incumbent's stretches and directions), None if none
    objective: float  # SCIP's incumbent objective (m²), nan if none
    dual_bound: float
    nodes: int
    n_binaries: int


def _miqp(
    ch: _Chain,
    stretches: list[list[tuple[int, float, float]] | None],
    dirs: list[tuple[int, ...] | None],
    start: _Sol,
    start_objective: float,
    target: float,
    scip_params: dict,
) -> _MiqpResult:
    """The reduced MIQP of one chain over the given stretches (loops) and directions (open trails).

    Coordinates are divided by the chain's extent so that SCIP sees numbers near 1 (its LP solver
    then needs no tolerance below its floor, and the search is several times faster). SCIP's
    cutoff is ``target``: it searches only for chains better than that. When it proves there is
    none ("infeasible" under the cutoff), the start is within the gap limits of the optimum and
    the status is reported as ``optimal``. The gap is computed from SCIP's dual bound against the
    better of the start and SCIP's incumbent.
    """
    # Long because the model is stated in one place (variables, eq. 9-11, objective, SCIP's start): splitting it would
    # scatter the formulation.
    try:
        import cvxpy as cp
    except ImportError as exc:  # pragma: no cover - cvxpy is a hard requirement
        raise MissingDependency("cvxpy") from exc
    m = len(ch.visits)
    seg_a, seg_b, stretch_lab = [], [], []
    of_loop: dict[int, list[int]] = {}
    free_open: list[int] = []
    for k, vis in enumerate(ch.visits):
        if vis.ring is None:
            if len(dirs[k]) == 2:
                free_open.append(k)
            continue
        of_loop[k] = []
        for e, t0, t1 in stretches[k]:
            of_loop[k].append(len(seg_a))
            seg_a.append(_loop_point(vis, e, t0))
            seg_b.append(_loop_point(vis, e, t1))
            stretch_lab.append((e, t0, t1))
    n_p, n_r = len(seg_a), len(free_open)
    n_bin = sum(len(ix) for ix in of_loop.values() if len(ix) > 1) + n_r
    if n_p == 0 and n_r == 0:
        return _MiqpResult("nothing to decide", 0.0, list(start), start_objective, start_objective, 0, 0)
    pts = [ch.takeoff, ch.landing] + seg_a + seg_b + [p for vis in ch.visits if vis.ends for p in vis.ends]
    scale = max(1.0, float(np.abs(np.asarray(pts)).max()))
    # Entry and exit of every visit as affine maps of X (n_p, 2) and R (n_r,): E = ME X + RE R + cE.
    me = np.zeros((m, max(n_p, 1)))
    ce = np.zeros((m, 2))
    cx = np.zeros((m, 2))
    re_ = np.zeros((m, max(n_r, 1), 2))
    rx = np.zeros((m, max(n_r, 1), 2))
    for k, ix in of_loop.items():
        me[k, ix] = 1.0
    for k, vis in enumerate(ch.visits):
        if vis.ring is not None:
            continue
        if k in free_open:
            f, g = vis.ends[0] / scale, vis.ends[1] / scale
            q = free_open.index(k)
            ce[k], cx[k] = f, g
            re_[k, q], rx[k, q] = g - f, f - g
        else:
            a, b = vis.entry_exit(dirs[k][0])
            ce[k], cx[k] = a / scale, b / scale
    # Legs: L_0 = E_0 - takeoff, L_k = E_k - X_{k-1}, L_m = landing - X_{m-1}; a leg bent round
    # no-fly areas is two pieces, E_k - last and first - X_{k-1} (its inner pieces are a constant).
    d_in = np.vstack([np.eye(m), np.zeros((1, m))])
    d_out = np.vstack([np.zeros((1, m)), np.eye(m)])
    piece_c = np.zeros((m + 1, 2))
    piece_c[0] -= ch.takeoff / scale
    piece_c[m] += ch.landing / scale
    if ch.anchors:
        rows_in, rows_out, consts = [], [], []
        for leg in range(m + 1):
            anc = ch.anchor(leg)
            c_in = piece_c[leg] if leg == m else np.zeros(2)
            c_out = piece_c[leg] if leg == 0 else np.zeros(2)
            if anc is None:
                rows_in.append(d_in[leg])
                rows_out.append(d_out[leg])
                consts.append(c_in + c_out)
            else:
                rows_in += [d_in[leg], np.zeros(m)]
                rows_out += [np.zeros(m), d_out[leg]]
                consts += [c_in - anc.last / scale, c_out + anc.first / scale]
        d_in, d_out, piece_c = np.array(rows_in), np.array(rows_out), np.array(consts)
    leg_c = d_in @ ce - d_out @ cx + piece_c
    cons = []
    x_var = h_var = r_var = None
    if n_p:
        x_var = cp.Variable((n_p, 2))
        h_var = cp.Variable(n_p, boolean=True)
        a, b = np.asarray(seg_a) / scale, np.asarray(seg_b) / scale
        d = b - a
        lens = np.hypot(d[:, 0], d[:, 1])
        u = d / np.where(lens > 0, lens, 1.0)[:, None]  # along the stretch
        nrm = np.column_stack([-u[:, 1], u[:, 0]])  # normal to it
        # Stretch i as A_i x <= b_i (eq. 9-11), scaled by H_i: on its line, between its ends.
        along = cp.sum(cp.multiply(x_var, u), axis=1)
        cons += [
            cp.sum(cp.multiply(x_var, nrm), axis=1) == cp.multiply(np.einsum("ij,ij->i", nrm, a), h_var),
            along >= cp.multiply(np.einsum("ij,ij->i", u, a), h_var),
            along <= cp.multiply(np.einsum("ij,ij->i", u, b), h_var),
        ]
        sel = np.zeros((len(of_loop), n_p))
        for row, ix in enumerate(of_loop.values()):
            sel[row, ix] = 1.0
        cons.append(sel @ h_var == 1)
        lx = (d_in - d_out) @ me[:, :n_p]
        terms = [lx @ x_var[:, 0], lx @ x_var[:, 1]]
    else:
        terms = [np.zeros(len(d_in)), np.zeros(len(d_in))]
    if n_r:
        r_var = cp.Variable(n_r, boolean=True)
        for c in range(2):
            terms[c] = terms[c] + (d_in @ re_[:, :, c] - d_out @ rx[:, :, c]) @ r_var
    legs = cp.hstack([terms[0] + leg_c[:, 0], terms[1] + leg_c[:, 1]])
    prob = cp.Problem(cp.Minimize(cp.sum_squares(legs)), cons)

    variables = [v for v in (x_var, h_var, r_var) if v is not None]
    s2 = scale * scale
    inner = ch.inner  # the bent legs' inner pieces: a constant SCIP does not see
    params = dict(scip_params)
    params["limits/absgap"] = float(params.get("limits/absgap", 0.0)) / s2
    try:
        info = _solve_scip(prob, variables, params, cutoff=(target - inner) / s2)
    except cp.error.SolverError as exc:
        return _MiqpResult(f"solver error: {exc}", math.inf, None, math.nan, -math.inf, 0, n_bin)
    status = str(info.get("status", "unknown"))
    dual = float(info.get("dual", -math.inf)) * s2 + inner
    values = info.get("values")
    sol: _Sol | None = None
    objective = math.nan
    if values is not None:
        sol = list(start)
        if n_p:
            hv = values[h_var.id]
            xv = values[x_var.id].reshape((n_p, 2), order="F") * scale
            for k, ix in of_loop.items():
                i = ix[int(np.argmax(hv[ix]))]
                e, t0, t1 = stretch_lab[i]
                # The point on the stretch, as a position along its edge (the polish re-solves it exactly).
                p, q = ch.visits[k].ring[e], ch.visits[k].ring[e + 1]
                dd = q - p
                sol[k] = (e, float(np.clip(np.dot(xv[i] - p, dd) / float(np.dot(dd, dd)), t0, t1)))
        if n_r:
            rv = values[r_var.id]
            for q, k in enumerate(free_open):
                sol[k] = (1 if rv[q] > 0.5 else 0,)
        objective = _objective(ch, sol)
    if status == "infeasible":
        # Nothing beats the cutoff: SCIP proved the start optimal (within its gap limits).
        status, dual = "optimal", min(target, dual if math.isfinite(dual) else target)
    best = min(start_objective, objective) if math.isfinite(objective) else start_objective
    gap = max(0.0, (best - dual) / best) if best > 0 and math.isfinite(dual) else (0.0 if best <= dual else math.inf)
    return _MiqpResult(status, gap, sol, objective, dual, int(info.get("nodes", 0)), n_bin)


def _solve_scip(prob, variables: list, scip_params: dict, *, cutoff: float | None = None,
                verbose: bool = False) -> dict:
    """Solve ``prob`` with SCIP through cvxpy with an objective cutoff; SCIP's own figures.

    cvxpy's SCIP interface sets no objective limit and does not report SCIP's dual bound or node
    count, so this goes through cvxpy's documented low-level path (``get_problem_data`` /
    ``solve_via_data``) with a subclass of its SCIP interface that sets :data:`_SCIP_SETTINGS`,
    the parameters and the ``cutoff`` (SCIP's ``setObjlimit``: only better solutions count), and
    reads SCIP's status, dual bound, node count and best solution. Returns ``status``,
    ``nodes``, ``dual`` and, when SCIP found a solution better than the cutoff, ``values``
    (variable id -> flat values in cvxpy's order).
    """
    import cvxpy as cp
    from cvxpy.reductions.inverse_data import InverseData
    from cvxpy.reductions.solvers.conic_solvers.scip_conif import SCIP

    data, _, inverse = prob.get_problem_data(cp.SCIP)
    offset = float(data.get("offset", 0.0))
    offsets = None
    for inv in reversed(inverse):
        if isinstance(inv, InverseData) and all(var.id in inv.var_offsets for var in variables):
            offsets = inv.var_offsets
            break
    info: dict = {}

    class _ScipWithCutoff(SCIP):
        def _solve(self, model, variables_, constraints, data, dims):  # noqa: ANN001 - cvxpy's signature
            from pyscipopt import SCIP_PARAMSETTING

            model.setHeuristics(SCIP_PARAMSETTING.OFF)
            model.setParams(dict(_SCIP_SETTINGS))
            model.setParams(dict(scip_params))
            if cutoff is not None:
                model.setObjlimit(cutoff - offset)
            out = super()._solve(model, variables_, constraints, data, dims)
            info["status"] = model.getStatus()
            info["nodes"] = int(model.getNTotalNodes())
            info["dual"] = float(model.getDualbound()) + offset
            if model.getNSols() > 0 and "primal" in out and offsets is not None:
                x = np.asarray(out["primal"], dtype=float)
                info["values"] = {v.id: x[offsets[v.id]:offsets[v.id] + v.size] for v in variables}
            return out

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        _ScipWithCutoff().solve_via_data(data, False, verbose, {"scip_params": {}})
    return info


# --------------------------------------------------------------------------- one sortie


@dataclass
class _ChainResult:
    sol: _Sol
    objective: float  # of ``sol`` (m², local frame)
    objective_start: float
    objective_scip: float
    lower_bound: float
    status: str
    gap: float
    nodes: int
    n_binaries: int
    n_stretches: int
    n_pruned: int  # loop edges with no stretch left


def _solve_chain(
    ch: _Chain,
    input_sol: _Sol,
    *,
    start: str,
    start_spacing: float,
    prune: bool,
    prune_rounds: int,
    scip_params: dict,
) -> _ChainResult:
    """Start, exact pruning, SCIP, exact polish for one chain (see the module docstring)."""
    input_obj = _objective(ch, input_sol)
    if start == "dp":
        cand = _polish(ch, _dp_start(ch, start_spacing, 4000, input_sol))
        start_sol = cand if _objective(ch, cand) <= input_obj else list(input_sol)
    else:
        start_sol = list(input_sol)
    ub = _objective(ch, start_sol)
    # Only solutions better than the start by more than SCIP's gap limits are worth finding: a
    # chain within them is "optimal" by SCIP's own stopping rule. So the pruning and SCIP's cutoff
    # both use that target; if SCIP proves nothing beats it, the start is within the gap.
    target = min(ub * (1.0 - float(scip_params.get("limits/gap", 0.0))),
                 ub - float(scip_params.get("limits/absgap", 0.0)))
    target = max(target, 0.0)
    if prune:
        cells, lower = _prune(ch, target, start_sol, prune_rounds)
    else:
        cells, lower = _initial_cells(ch), -math.inf
    stretches = [None if vis.ring is None else _stretches(c) for vis, c in zip(ch.visits, cells)]
    dirs = [tuple(int(d) for d in c.lab[:, 0]) if vis.ring is None else None for vis, c in zip(ch.visits, cells)]
    n_stretches = sum(len(p) for p in stretches if p is not None)
    n_pruned = sum(len(vis.ring) - 1 - len({e for e, _, _ in p}) for vis, p in zip(ch.visits, stretches) if p)
    res = _miqp(ch, stretches, dirs, start_sol, ub, target, scip_params)
    sol, obj = start_sol, ub
    if res.sol is not None:
        polished = _polish(ch, res.sol)
        p_obj = _objective(ch, polished)
        if p_obj < ub:
            sol, obj = polished, p_obj
    lower = max(lower, res.dual_bound) if math.isfinite(res.dual_bound) else lower
    return _ChainResult(sol, obj, ub, res.objective if res.sol is not None else math.nan, min(lower, obj),
                        res.status, res.gap, res.nodes, res.n_binaries, n_stretches, n_pruned)


def _choices(ch: _Chain, sol: _Sol) -> list:
    """Per visit: the access point (the trail's own coordinates) of a loop, or True (forward)."""
    out = []
    for vis, s in zip(ch.visits, sol):
        if vis.ring is None:
            out.append(s[0] == 0)
        else:
            p = _loop_point(vis, s[0], s[1], local=False)
            out.append((float(p[0]), float(p[1])))
    return out


def _spans(m: int, window: int | None) -> list[tuple[int, int]]:
    """The visits [k0, k1) of each chain a sortie of ``m`` visits is refined in."""
    if window is None or window <= 0 or window >= m:
        return [(0, m)]
    step = max(1, window // 2)
    ks = list(range(0, m - window + 1, step))
    if ks[-1] != m - window:
        ks.append(m - window)
    return [(k, k + window) for k in ks]


def _refine_sortie(
    sortie: Sortie,
    tmap: dict[object, Trail],
    *,
    window: int | None,
    open_direction: bool,
    start: str,
    start_spacing: float,
    prune: bool,
    prune_rounds: int,
    scip_params: dict,
    fleet: Fleet | None = None,
) -> tuple[Sortie | None, dict]:
    """The refined sortie (None when nothing got better) and the figures of its solve(s).

    A sortie of more than ``window`` trails is swept once from the take-off to the landing in
    windows of ``window`` consecutive trails overlapping by half: each window is the same chain
    with the access points just outside it held fixed, so the objective never grows.
    """
    m = len(sortie.visits)
    spans = _spans(m, window)
    cur = sortie
    figs = {"status": set(), "gap": 0.0, "nodes": 0, "n_bin": 0, "n_stretches": 0, "n_pruned": 0,
            "obj_start": 0.0, "obj_scip": math.nan, "lower": math.nan, "windows": len(spans)}
    start_gain = 0.0
    improved = False
    for k0, k1 in spans:
        prev = cur.takeoff if k0 == 0 else cur.visits[k0 - 1].exit
        nxt = cur.landing if k1 == m else cur.visits[k1].entry
        sub = Sortie(cur.subarea_id, cur.uav, prev, nxt, cur.visits[k0:k1])
        ch = _chain_of(sub, tmap, open_direction, fleet)
        before = _sol_of_sortie(ch, sub)
        r = _solve_chain(ch, before, start=start, start_spacing=start_spacing, prune=prune,
                         prune_rounds=prune_rounds, scip_params=scip_params)
        figs["status"].add(r.status)
        figs["gap"] = max(figs["gap"], r.gap)
        for key, val in (("nodes", r.nodes), ("n_bin", r.n_binaries), ("n_stretches", r.n_stretches),
                         ("n_pruned", r.n_pruned)):
            figs[key] += val
        if len(spans) == 1:
            figs["obj_start"], figs["obj_scip"], figs["lower"] = r.objective_start, r.objective_scip, r.lower_bound
        before_obj = _objective(ch, before)
        if r.objective < before_obj - 1e-9:
            new_sub = _sortie_with(sub, tmap, _choices(ch, r.sol))
            if _window_better(new_sub, sub, fleet):
                cur = Sortie(cur.subarea_id, cur.uav, cur.takeoff, cur.landing,
                             cur.visits[:k0] + new_sub.visits + cur.visits[k1:])
                improved = True
                start_gain += before_obj - r.objective_start
    if len(spans) > 1:
        # Windows: a window changes only the legs in and around it, so the start's share adds up
        # over the windows; there is no bound for the whole sortie (each window is optimal only
        # locally), and the gap is that of the worst window.
        figs["obj_start"] = squared_objective(sortie, fleet) - start_gain
    return (cur if improved else None), figs


def _window_better(new: Sortie, old: Sortie, fleet: Fleet | None) -> bool:
    """Whether a window's new access points are kept: a smaller squared objective, or, where legs bend
    round no-fly areas (whose pieces the squared objective only anchors), less real transit."""
    if fleet is None or not fleet.has_no_fly:
        return squared_objective(new) < squared_objective(old) - 1e-9
    return _transit_length(new, fleet) < _transit_length(old, fleet) - 1e-9


def _transit_length(s: Sortie, fleet: Fleet) -> float:
    """The sortie's transit flown round the no-fly areas; infinite when they close one of its legs (new
    access points whose hop no way round joins)."""
    try:
        return float(sum(sum(math.dist(p, q) for p, q in zip(path, path[1:]))
                         for path in (fleet.transit(a, b) for a, b in _legs(s))))
    except InfeasibleError:
        return math.inf


def _refine_one(s: Sortie, tmap: dict[int, Trail], fleet: Fleet, *, scip_params: dict, window: int,
                open_direction: bool, start: str, start_spacing: float, prune: bool, prune_rounds: int
                ) -> tuple[Sortie, SortieRefine, int]:
    """One sortie's access points by the MIQP, kept only when the real flight gets shorter and every
    check holds. Returns the sortie flown (the new one or ``s``), what happened, and the loop edges pruned."""
    t_s = time.perf_counter()
    obj_before = squared_objective(s, fleet)
    new, f = _refine_sortie(s, tmap, window=window, open_direction=open_direction, start=start,
                            start_spacing=start_spacing, prune=prune, prune_rounds=prune_rounds,
                            scip_params=scip_params, fleet=fleet)
    status = ",".join(sorted(f["status"]))
    capped = "timelimit" in f["status"]
    common = dict(solve_s=time.perf_counter() - t_s, windows=f["windows"], objective_start=f["obj_start"],
                  objective_scip=f["obj_scip"], lower_bound=f["lower"], nodes=f["nodes"],
                  n_stretches=f["n_stretches"], time_capped=capped)
    if new is None:
        why = coded("MIQP_NO_BETTER", "no better access points than the input's (SCIP: {status})", status=status)
        common["objective_start"] = min(obj_before, f["obj_start"])
        return s, SortieRefine(s.uav, status, f["gap"], f["n_bin"], obj_before, obj_before, s.length,
                               s.length, False, why, **common), f["n_pruned"]
    why: str = ""
    try:
        obj_after = squared_objective(new, fleet)
        viol = fleet.sortie_problems(new)
    except InfeasibleError:  # a hop between the new access points that the NO_FLY areas close
        obj_after, viol = math.inf, None
    if viol is None:
        why = coded("MIQP_CLOSED", "the NO_FLY areas close a hop between the new access points")
    elif viol:
        why = coded("MIQP_BREAKS_LIMIT", "the new access points break a limit: {problems}",
                    problems=joined("; ", viol))
    elif fleet.flown_m(new) >= fleet.flown_m(s) - LENGTH_TOL:
        new_t, old_t = _flight_text(fleet, new), _flight_text(fleet, s)
        if fleet.acceleration <= 0:
            why = coded("MIQP_NOT_SHORTER", "the real flight would not get shorter ({new} vs {old}): the "
                        "squared-distance objective is only a proxy", new=new_t, old=old_t)
        else:
            why = coded("MIQP_NOT_QUICKER", "the real flight would not get quicker ({new} vs {old}): the "
                        "squared-distance objective is only a proxy", new=new_t, old=old_t)
    else:
        bad = check_sorties([new], [tmap[v.trail_id] for v in s.visits], fleet)
        if bad:
            why = coded("MIQP_FAILS_CHECK", "the new sortie fails its check: {problems}", problems=joined("; ", bad))
    kept = not why
    flown = new if kept else s
    return flown, SortieRefine(s.uav, status, f["gap"], f["n_bin"], obj_before, obj_after, s.length,
                               flown.length, kept, why, **common), f["n_pruned"]


def _flight_text(fleet: Fleet, s: Sortie) -> str:
    if fleet.acceleration <= 0:
        return f"{s.length:,.1f} m"
    return f"{fleet.flight_s(s) / 60:,.2f} min"


def _verdict(plan: UavPlan, out_sorties: list[Sortie], rep: Sequence[SortieRefine], trails: Sequence[Trail],
             fleet: Fleet, time_limit_s: float) -> tuple[list[Sortie], bool, str, bool]:
    """Whether the refined plan replaces the GA's (it must pass the sortie check and fly less), and
    the message that says why. Returns the sorties, accepted, the message, time-capped."""
    total_before = sum(fleet.flown_m(s) for s in plan.sorties)
    total_after = sum(fleet.flown_m(s) for s in out_sorties)
    problems = check_sorties(out_sorties, trails, fleet)
    n_kept = sum(r.kept for r in rep)
    time_capped = any(r.time_capped for r in rep)
    if problems:
        out_sorties = list(plan.sorties)
        accepted = False
        message = coded("MIQP_KEPT_CHECK", "kept the GA plan: the refined plan failed its check ({problems})",
                        problems=joined("; ", problems))
    elif n_kept == 0 or total_after >= total_before - LENGTH_TOL:
        out_sorties = list(plan.sorties)
        accepted = False
        reasons = [coded("MIQP_UAV_REASON", "UAV {uav}: {reason}", uav=r.uav, reason=r.reason) for r in rep if r.reason]
        message = coded("MIQP_KEPT_REASONS", "kept the GA plan: no sortie got shorter ({reasons})",
                        reasons=joined("; ", reasons)) if reasons else \
            coded("MIQP_KEPT", "kept the GA plan: no sortie got shorter")
    else:
        accepted = True
        if fleet.acceleration <= 0:
            change = f"{total_before:,.0f} m -> {total_after:,.0f} m"
        else:
            change = f"{total_before / fleet.speed / 60:,.1f} min -> {total_after / fleet.speed / 60:,.1f} min"
        message = coded("MIQP_NEW_ACCESS", "new access points on {kept} of {n} sorties: total flight {change}",
                        kept=n_kept, n=len(rep), change=change)
        not_kept = [r for r in rep if not r.kept]
        if not_kept:
            message = joined("; ", [message, *(coded("MIQP_UAV_KEPT", "UAV {uav} kept its GA access points: {reason}",
                                                     uav=r.uav, reason=r.reason) for r in not_kept)])
    if time_capped:
        capped_uavs = ", ".join(str(r.uav) for r in rep if r.time_capped)
        message = joined("; ", [message, coded(
            "MIQP_TIME_CAP", "SCIP stopped on its {cap:g} s safety cap for UAV {uavs} (the machine is slow or busy): "
            "these access points may differ from run to run", cap=time_limit_s, uavs=capped_uavs)])
    return out_sorties, accepted, message, time_capped


def refine_access_points(
    plan: UavPlan,
    trails: Sequence[Trail],
    fleet: Fleet,
    *,
    time_limit_s: float = 10.0,
    mip_gap: float = 5e-3,
    abs_gap: float = 1.0,
    node_limit: int = 100,
    prune: bool = True,
    prune_rounds: int = 2,
    window: int | None = None,
    open_direction: bool = True,
    start: str = "dp",
    start_spacing: float = 2.0,
    progress: Progress | None = None,
) -> tuple[UavPlan, RefineReport]:
    """Move the access points of a fixed assignment to shorten the flights (reduced MIQP).

    Parameters
    ----------
    plan : the GA's plan (assignment and order are kept).
    trails : the sub-area's trails (the ones the plan flies).
    fleet : the fleet; every returned sortie meets :meth:`Fleet.sortie_violations`.
    time_limit_s : wall-clock safety cap of SCIP for the whole sub-area, split evenly among its
        sorties (and windows). The work is bounded by ``node_limit``; the cap only binds on a
        machine far slower or busier than usual, and then the report says ``time_capped``.
    mip_gap : SCIP's relative gap limit (``limits/gap``): 5e-3 stops once SCIP has proved the
        access points within 0.5 % of the optimum (SCIP looks only for chains better than the
        start by more than this; see the module docstring).
    abs_gap : SCIP's absolute gap limit (``limits/absgap``, m²): 1 m² is a few centimetres of leg.
    node_limit : SCIP's node budget per sortie (``limits/nodes`` and ``limits/totalnodes``): the
        deterministic work limit.
    prune : drop the loop stretches a lower bound proves cannot hold a solution better than the
        start (exact); False gives SCIP every edge of every loop.
    prune_rounds : how often the surviving stretches are split in four and bounded again.
    window : refine sorties of more trails in overlapping windows of this many trails (a rolling
        horizon, only locally optimal); None or 0 refines every sortie whole.
    open_direction : let the MIQP turn open trails round (one binary each).
    start : ``"dp"`` (the coarse DP and the exact polish, never worse than the input) or
        ``"input"`` (SCIP starts from the plan's own access points).
    start_spacing : candidate spacing of the start's DP along every edge (m).
    progress : optional; fraction per sortie, cancel checked between sorties.

    Returns
    -------
    (UavPlan, RefineReport)
        The plan with the kept access points (its ``stats`` gain ``miqp_s``,
        ``inter_trail_miqp_m``, ``transit_miqp_m``, ``miqp_accepted``, ``miqp_message``,
        ``miqp_time_capped``) and the report. When nothing is kept the input plan's sorties are
        returned unchanged.

    Raises
    ------
    InputError
        The plan has no sorties, flies a trail not given, or a setting is out of range.
    """
    # Long for its docstring (every solver knob); the steps are _refine_one and _verdict.
    t0 = time.perf_counter()
    tmap = _trail_map(trails)
    if not plan.sorties:
        raise InputError.coded("MIQP_NO_SORTIES", "sub-area {sid}: the plan has no sorties to refine.",
                               sid=plan.subarea_id)
    for s in plan.sorties:
        for v in s.visits:
            if v.trail_id not in tmap:
                raise InputError.coded("MIQP_TRAIL_NOT_GIVEN", "sub-area {sid}: the plan flies trail {trail}, "
                                       "which is not given.", sid=plan.subarea_id, trail=v.trail_id)
    if start not in ("dp", "input"):
        raise InputError.coded("MIQP_START", "start must be 'dp' or 'input' (got {value!r}).", value=start)
    if not (time_limit_s > 0 and node_limit >= 1 and mip_gap >= 0 and abs_gap >= 0 and start_spacing > 0
            and prune_rounds >= 0):
        raise InputError.coded("MIQP_SETTINGS", "MIQP settings: need time_limit_s > 0, node_limit >= 1, "
                               "mip_gap >= 0, abs_gap >= 0, start_spacing > 0 and prune_rounds >= 0.")
    n_chains = sum(len(_spans(len(s.visits), window)) for s in plan.sorties)
    scip_params = {
        "limits/nodes": int(node_limit),
        "limits/totalnodes": int(node_limit),  # restarts included
        "limits/gap": float(mip_gap),
        "limits/absgap": float(abs_gap),
        # A fixed share, not "what is left": the settings, and so the result, never depend on
        # how long the earlier sorties took.
        "limits/time": max(1e-3, float(time_limit_s) / n_chains),
    }
    out_sorties: list[Sortie] = []
    rep: list[SortieRefine] = []
    n_pruned = 0
    for k, s in enumerate(plan.sorties):
        check_canceled(progress)
        new, r, pruned = _refine_one(s, tmap, fleet, scip_params=scip_params, window=window,
                                     open_direction=open_direction, start=start, start_spacing=start_spacing,
                                     prune=prune, prune_rounds=prune_rounds)
        n_pruned += pruned
        out_sorties.append(new)
        rep.append(r)
        if progress is not None:
            progress.set_fraction((k + 1) / len(plan.sorties))
    miqp_s = time.perf_counter() - t0
    out_sorties, accepted, message, time_capped = _verdict(plan, out_sorties, rep, trails, fleet, time_limit_s)
    if time_capped and progress is not None:
        progress.warn(in_subarea(plan.subarea_id, message))
    if progress is not None and not accepted:
        progress.info(in_subarea(plan.subarea_id, message))
    inter_b = float(sum(s.inter_trail_length for s in plan.sorties))
    inter_a = float(sum(s.inter_trail_length for s in out_sorties))
    tr_b = float(sum(s.transit_length for s in plan.sorties))
    tr_a = float(sum(s.transit_length for s in out_sorties))
    stats = dict(plan.stats)
    stats.update(
        miqp_s=miqp_s,
        inter_trail_miqp_m=inter_a,
        transit_miqp_m=tr_a,
        miqp_accepted=accepted,
        miqp_message=message,
        miqp_time_capped=time_capped,
        longest_sortie_m=max(s.length for s in out_sorties),
        total_flight_m=float(sum(s.length for s in out_sorties)),
    )
    report = RefineReport(
        accepted=accepted,
        message=message,
        miqp_s=miqp_s,
        n_binaries=sum(r.n_binaries for r in rep),
        n_pruned=n_pruned,
        objective_before=float(sum(squared_objective(s, fleet) for s in plan.sorties)),
        objective_after=float(sum(squared_objective(s, fleet) for s in out_sorties)),
        inter_trail_before=inter_b,
        inter_trail_after=inter_a,
        transit_before=tr_b,
        transit_after=tr_a,
        sorties=tuple(rep),
        time_capped=time_capped,
        objective_start=float(sum(r.objective_start for r in rep)),
        objective_miqp=float(sum(r.objective_after for r in rep)),
        lower_bound=float(sum(r.lower_bound for r in rep)),
        nodes=sum(r.nodes for r in rep),
    )
    return replace(plan, sorties=tuple(out_sorties), stats=stats), report


# --------------------------------------------------------------------------- exact check (DP)


@dataclass(frozen=True)
class ExactResult:
    """The DP optimum of the access points for a fixed assignment and order."""

    objective: str  # "squared" or "euclidean"
    value: float  # total over sorties of the optimum (m² or m)
    per_sortie: tuple[float, ...]
    bound: float  # the continuous optimum is >= value - bound (and <= value)
    spacing: float  # the largest candidate spacing used, m
    plan: UavPlan  # the plan flown with the DP's access points


def _candidates(trail: Trail, spacing: float, max_points: int) -> tuple[np.ndarray, np.ndarray, float]:
    """Candidate (entry, exit) pairs of a trail and the spacing used."""
    if not trail.closed:
        a = np.asarray(trail.coords[0], dtype=float)
        b = np.asarray(trail.coords[-1], dtype=float)
        return np.vstack([a, b]), np.vstack([b, a]), 0.0
    ring = _simplified_ring(trail)
    seg = np.hypot(*np.diff(ring, axis=0).T)
    h = max(spacing, float(seg.sum()) / max_points)
    pts = []
    h_eff = 0.0
    for i in range(len(seg)):
        m = max(1, int(math.ceil(seg[i] / h)))
        h_eff = max(h_eff, float(seg[i]) / m)
        t = np.arange(m) / m
        pts.append(ring[i] + t[:, None] * (ring[i + 1] - ring[i]))
    p = np.vstack(pts)
    return p, p, h_eff


def exact_access_points(
    plan: UavPlan,
    trails: Sequence[Trail],
    *,
    spacing: float = 0.5,
    objective: str = "squared",
    max_points: int = 4000,
) -> ExactResult:
    """Optimal access points for the plan's assignment and order, by DP over a fine grid.

    Parameters
    ----------
    plan : the assignment and order (the access points are ignored).
    trails : the trails the plan flies.
    spacing : candidate spacing along every edge of a loop (m); raised for a loop that would
        otherwise get more than ``max_points`` candidates.
    objective : ``"squared"`` (the MIQP's objective) or ``"euclidean"`` (the real transit).
    """
    if objective not in ("squared", "euclidean"):
        raise InputError.coded("MIQP_OBJECTIVE", "objective must be 'squared' or 'euclidean' (got {value!r}).",
                               value=objective)
    tmap = _trail_map(trails)
    per: list[float] = []
    bound = 0.0
    hmax = 0.0
    new_sorties = []
    for s in plan.sorties:
        cands = [_candidates(tmap[v.trail_id], spacing, max_points) for v in s.visits]
        value, idx = _chain_dp([c[0] for c in cands], [c[1] for c in cands], np.asarray(s.takeoff, float),
                               np.asarray(s.landing, float), euclidean=objective == "euclidean")
        per.append(value)
        choices = []
        for (entry, _, _), v, j in zip(cands, s.visits, idx):
            t = tmap[v.trail_id]
            choices.append(tuple(entry[j]) if t.closed else (j == 0))
        new_sorties.append(_sortie_with(s, tmap, choices))
        # The continuous optimum rounded to the grid moves every access point by at most h/2,
        # so every leg d by at most h: its square by at most 2 d h + h^2. With m legs and
        # sum d^2 <= V (the optimum is at most the DP value V), sum d <= sqrt(m V).
        m_legs = len(s.visits) + 1
        h = max([c[2] for c in cands] + [0.0])
        hmax = max(hmax, h)
        if objective == "squared":
            bound += 2 * h * math.sqrt(m_legs * per[-1]) + m_legs * h * h
        else:
            bound += m_legs * h
    return ExactResult(
        objective=objective,
        value=float(sum(per)),
        per_sortie=tuple(per),
        bound=bound,
        spacing=hmax,
        plan=replace(plan, sorties=tuple(new_sorties)),
    )


__all__ = ["refine_access_points", "exact_access_points", "RefineReport", "SortieRefine", "ExactResult",
           "squared_objective", "VERTEX_SNAP_M"]
