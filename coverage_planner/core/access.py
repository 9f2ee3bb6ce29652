"""Access-point refinement: the reduced MIQP of the paper (Section VI-D) and its exact check.

With the assignment and order of the trails fixed (by :mod:`coverage_planner.core.assign`),
only the access points remain: where each UAV enters (and, for a loop, leaves) each trail.

The MIQP (:func:`refine_access_points`)
    One binary ``H_i`` per edge of every closed trail and the convex-hull formulation of
    "the access point lies on one of the trail's edges" (paper eq. 9-11)::

        x = sum_i x_i,   A_i x_i <= H_i b_i,   H_i x_lb <= x_i <= H_i x_ub,   sum_i H_i = 1

    where ``A_i x <= b_i`` is edge ``i`` as a polytope (on the edge's line, between its two
    ends) and ``[x_lb, x_ub]`` the trail's bounding box. An open trail's access points are its
    ends; its direction is one binary ``D`` (entry = first + D (last - first), exit = the other
    end), so the MIQP may turn an open trail round; ``open_direction=False`` keeps the GA's
    direction. Objective: the sum over every UAV of the squared distances between consecutive
    access points, car legs (take-off -> first entry, last exit -> landing) included.

    The objective is a sum over UAVs with no variable shared between UAVs, so the MIQP splits
    exactly into one independent MIQP per sortie; each is solved by SCIP through cvxpy under
    its share of the time limit. What makes it affordable (measured in ``bench/bench_uav.py``):

    * collinear runs of a loop's vertices are merged (one binary per straight side; the same
      feasible set);
    * a cheap start: the GA's access points improved by coordinate descent (each loop's point
      moved to the point of the loop nearest the midpoint of its neighbours, each open trail
      turned the shorter way); SCIP gets its binaries as a partial solution, so it starts
      from an incumbent no worse than the GA's plan;
    * exact pruning: an edge whose lower bound (every leg at least the distance between the
      sets it joins, the two legs at the edge at least the edge's distances to its neighbours)
      exceeds the start's objective cannot hold the optimum and gets no binary;
    * SCIP stops at a relative gap (``mip_gap``) or the time limit; its incumbent is near
      optimal long before it can prove it, so a short limit costs little;
    * a sortie of more than ``window`` trails is refined in overlapping windows (a rolling
      horizon: each window is the same MIQP with the access points around it fixed), because
      SCIP's time grows steeply with the chain's length; windows are only locally optimal.

Acceptance
    The objective is a proxy (squared distance), so a sortie's new access points are kept only
    if its real flight (Euclidean, spray + transit + car legs) gets strictly shorter, it still
    meets :meth:`Fleet.sortie_violations`, and the sorties still pass
    :func:`~coverage_planner.core.sorties.check_sorties`; otherwise that sortie keeps the GA's
    access points and the report says why. No sortie of the result is longer than its input.

The exact check (:func:`exact_access_points`)
    For a fixed order, the access points of one UAV form a chain, so dynamic programming over
    finely discretised candidate points (every vertex plus points every ``spacing`` metres
    along each edge; both directions of open trails) finds the optimum of the discretised
    problem, for the squared or the Euclidean objective. It is the reference for the MIQP's
    gap: with a spacing ``h`` the continuous optimum is at least the DP value minus
    ``sum over legs (2 d h + h^2)``, and at most the DP value.
"""

from __future__ import annotations

import math
import time
import warnings
from dataclasses import dataclass, field, replace
from typing import Sequence

import numpy as np

from .errors import InputError, MissingDependency
from .model import LENGTH_TOL, Fleet, Point, Sortie, Trail, UavPlan
from .progress import Progress, check_canceled
from .sorties import build_sortie, check_sorties, encode_point

#: Two consecutive edges of a loop whose directions differ by less than this (rad) are merged.
COLLINEAR_RAD = 1e-9


@dataclass(frozen=True)
class SortieRefine:
    """What the refinement did to one sortie."""

    uav: int
    status: str  # SCIP's status: optimal, gaplimit, timelimit, ... (or the solver error)
    gap: float  # SCIP's final relative gap (inf when it found no solution)
    n_binaries: int
    objective_before: float  # squared-distance objective, m²
    objective_after: float  # of the solver's access points (before the acceptance test), m²
    length_before: float  # real sortie length, m
    length_after: float  # of the returned sortie (equals before when not kept), m
    kept: bool  # True when the new access points were kept
    reason: str = ""
    solve_s: float = 0.0
    windows: int = 1  # MIQPs solved for this sortie (1: the whole sortie at once)


@dataclass(frozen=True)
class RefineReport:
    """The outcome of :func:`refine_access_points`."""

    accepted: bool  # at least one sortie kept new access points and the total got shorter
    message: str
    miqp_s: float
    n_binaries: int
    n_pruned: int  # loop edges the lower bound removed before the solve
    objective_before: float
    objective_after: float  # of the returned plan, m²
    inter_trail_before: float
    inter_trail_after: float
    transit_before: float
    transit_after: float
    sorties: tuple[SortieRefine, ...] = field(default_factory=tuple)


# --------------------------------------------------------------------------- shared helpers


def _trail_map(trails: Sequence[Trail]) -> dict[object, Trail]:
    return {t.trail_id: t for t in trails}


def squared_objective(sortie: Sortie) -> float:
    """The MIQP's objective for one sortie: sum of squared transit legs, car legs included (m²)."""
    prev = sortie.takeoff
    total = 0.0
    for v in sortie.visits:
        total += (v.entry[0] - prev[0]) ** 2 + (v.entry[1] - prev[1]) ** 2
        prev = v.exit
    total += (sortie.landing[0] - prev[0]) ** 2 + (sortie.landing[1] - prev[1]) ** 2
    return total


def _simplified_ring(trail: Trail) -> np.ndarray:
    """The loop's vertices with repeated and collinear ones removed (closed: last == first)."""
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


def _entry_exit(trail: Trail, point_or_dir) -> tuple[Point, Point]:
    if trail.closed:
        p = (float(point_or_dir[0]), float(point_or_dir[1]))
        return p, p
    fwd = bool(point_or_dir)
    a, b = trail.coords[0], trail.coords[-1]
    return (a, b) if fwd else (b, a)


def _sortie_with(sortie: Sortie, tmap: dict[object, Trail], choices: Sequence) -> Sortie:
    """The sortie flown with new access points: a point per loop, True/False (forward) per open trail."""
    spec = []
    for v, ch in zip(sortie.visits, choices):
        t = tmap[v.trail_id]
        if t.closed:
            spec.append((t, encode_point(t, (float(ch[0]), float(ch[1])))))
        else:
            spec.append((t, 0.0 if ch else 0.5))
    return build_sortie(sortie.subarea_id, sortie.uav, sortie.takeoff, sortie.landing, spec)


# --------------------------------------------------------------------------- the MIQP


def _nearest_on_ring(ring: np.ndarray, p: np.ndarray) -> np.ndarray:
    a, b = ring[:-1], ring[1:]
    d = b - a
    len2 = np.einsum("ij,ij->i", d, d)
    t = np.clip(np.einsum("ij,ij->i", p - a, d) / np.where(len2 > 0, len2, 1.0), 0.0, 1.0)
    foot = a + t[:, None] * d
    i = int(np.argmin(np.einsum("ij,ij->i", foot - p, foot - p)))
    return foot[i]


def _descent(
    sortie: Sortie,
    rings: list[np.ndarray | None],
    tmap: dict[object, Trail],
    *,
    flip_open: bool = True,
    sweeps: int = 4,
):
    """A cheap feasible point: each loop's access point moved in turn to the point of the loop
    nearest the midpoint of its neighbours (the exact minimiser of its two squared legs), each
    open trail turned the way its two legs are shorter, for a few sweeps. Returns the points
    (entry, exit per visit) and their squared objective: the MIQP's start and upper bound."""
    ent = [np.asarray(v.entry, dtype=float) for v in sortie.visits]
    ext = [np.asarray(v.exit, dtype=float) for v in sortie.visits]
    to = np.asarray(sortie.takeoff, dtype=float)
    la = np.asarray(sortie.landing, dtype=float)
    m = len(ent)
    for _ in range(sweeps):
        for j in range(m):
            ring = rings[j]
            prev = to if j == 0 else ext[j - 1]
            nxt = la if j == m - 1 else ent[j + 1]
            if ring is None:
                if flip_open:
                    a, b = ent[j], ext[j]
                    keep = np.sum((a - prev) ** 2) + np.sum((nxt - b) ** 2)
                    flip = np.sum((b - prev) ** 2) + np.sum((nxt - a) ** 2)
                    if flip < keep:
                        ent[j], ext[j] = b, a
                continue
            x = _nearest_on_ring(ring, (prev + nxt) / 2.0)
            ent[j] = x
            ext[j] = x
    prev = to
    total = 0.0
    for j in range(m):
        total += float(np.sum((ent[j] - prev) ** 2))
        prev = ext[j]
    total += float(np.sum((la - prev) ** 2))
    return ent, ext, total


def _prune(sortie: Sortie, rings: list[np.ndarray | None], tmap: dict[object, Trail], ub: float):
    """Edges of each loop that can hold the optimal access point (the others provably cannot).

    Lower bound with loop ``j`` on edge ``e``: every leg is at least the distance between the
    two sets it joins (take-off point, trails, landing point), and the two legs at loop ``j`` at
    least the distances from ``e`` to its neighbours. An edge whose bound exceeds the
    objective ``ub`` of a feasible point cannot carry the optimum.
    """
    import shapely
    from shapely.geometry import LineString, MultiPoint
    from shapely.geometry import Point as SPoint

    sets = [SPoint(sortie.takeoff)]
    for v, ring in zip(sortie.visits, rings):
        t = tmap[v.trail_id]
        sets.append(LineString(ring) if ring is not None else MultiPoint([t.coords[0], t.coords[-1]]))
    sets.append(SPoint(sortie.landing))
    delta2 = [float(sets[k].distance(sets[k + 1])) ** 2 for k in range(len(sets) - 1)]
    lb0 = float(sum(delta2))
    keep: list[np.ndarray | None] = []
    for j, ring in enumerate(rings):
        if ring is None:
            keep.append(None)
            continue
        edges = shapely.linestrings(np.stack([ring[:-1], ring[1:]], axis=1))
        d_prev = shapely.distance(edges, sets[j]) ** 2
        d_next = shapely.distance(edges, sets[j + 2]) ** 2
        lb = lb0 - delta2[j] - delta2[j + 1] + d_prev + d_next
        ok = np.nonzero(lb <= ub * (1 + 1e-9) + 1e-6)[0]
        if len(ok) == 0:  # cannot happen for a feasible ub; keep every edge rather than fail
            ok = np.arange(len(edges))
        keep.append(ok)
    return keep


def _miqp_sortie(
    sortie: Sortie,
    tmap: dict[object, Trail],
    time_limit_s: float,
    open_direction: bool,
    mip_gap: float,
    prune: bool,
    abs_gap: float = 1.0,
) -> tuple[str, float, list, float, int, int]:
    """Solve the reduced MIQP of one sortie: (SCIP status, gap, choices, objective, binaries, pruned)."""
    try:
        import cvxpy as cp
    except ImportError as exc:  # pragma: no cover - cvxpy is a hard requirement
        raise MissingDependency("cvxpy") from exc
    pts_all = [np.asarray(tmap[v.trail_id].coords, dtype=float) for v in sortie.visits]
    origin = np.mean(np.vstack(pts_all + [np.array([sortie.takeoff, sortie.landing])]), axis=0)
    rings = [_simplified_ring(tmap[v.trail_id]) if tmap[v.trail_id].closed else None for v in sortie.visits]
    keep: list[np.ndarray | None] = [None if r is None else np.arange(len(r) - 1) for r in rings]
    n_pruned = 0
    d_ent, _, d_obj = _descent(sortie, rings, tmap, flip_open=open_direction)
    ga_obj = squared_objective(sortie)
    if d_obj <= ga_obj:
        start_ent, ub = d_ent, d_obj
    else:
        start_ent = [np.asarray(v.entry, dtype=float) for v in sortie.visits]
        ub = ga_obj
    if prune:
        keep = _prune(sortie, rings, tmap, ub)
        n_pruned = sum(len(r) - 1 - len(k) for r, k in zip(rings, keep) if r is not None)
    cons = []
    entries, exits, handles = [], [], []
    starts: list[tuple[object, np.ndarray]] = []  # (binary variable, its value in the start solution)
    n_bin = 0
    for v, ring0, kept in zip(sortie.visits, rings, keep):
        t = tmap[v.trail_id]
        if t.closed:
            ring = ring0 - origin
            a, b = ring[:-1][kept], ring[1:][kept]
            lb = np.minimum(a.min(axis=0), b.min(axis=0))  # box of the kept edges: x_lb, x_ub
            ub_box = np.maximum(a.max(axis=0), b.max(axis=0))
            n_edges = len(a)
            h_on = cp.Variable(n_edges, boolean=True)
            x_edge = cp.Variable((n_edges, 2))
            d = b - a
            lens = np.hypot(d[:, 0], d[:, 1])
            u = d / lens[:, None]  # along the edge
            nrm = np.column_stack([-u[:, 1], u[:, 0]])  # normal to the edge
            # Edge i as A_i x <= b_i: on its line (n0' x = a0) and between its ends (eq. 9-11).
            cons += [
                cp.sum(cp.multiply(x_edge, nrm), axis=1) == cp.multiply(np.einsum("ij,ij->i", nrm, a), h_on),
                cp.sum(cp.multiply(x_edge, u), axis=1) >= cp.multiply(np.einsum("ij,ij->i", u, a), h_on),
                cp.sum(cp.multiply(x_edge, u), axis=1) <= cp.multiply(np.einsum("ij,ij->i", u, b), h_on),
                x_edge >= cp.multiply(h_on[:, None] @ np.ones((1, 2)), np.tile(lb, (n_edges, 1))),
                x_edge <= cp.multiply(h_on[:, None] @ np.ones((1, 2)), np.tile(ub_box, (n_edges, 1))),
                cp.sum(h_on) == 1,
            ]
            x = cp.sum(x_edge, axis=0)
            entries.append(x)
            exits.append(x)
            handles.append(("loop", x))
            # The start solution's edge: the kept edge nearest the start point (on it, by construction).
            sp = start_ent[len(entries) - 1] - origin
            tt = np.clip(np.einsum("ij,ij->i", sp - a, d) / (lens * lens), 0.0, 1.0)
            gap_d = np.hypot(*(a + tt[:, None] * d - sp).T)
            j = int(np.argmin(gap_d))
            if gap_d[j] <= 1e-6 * max(1.0, float(np.abs(sp).max())):
                starts.append((h_on, np.eye(n_edges)[j]))
            n_bin += n_edges
        else:
            f = np.asarray(t.coords[0], dtype=float) - origin
            g = np.asarray(t.coords[-1], dtype=float) - origin
            if open_direction:
                rev = cp.Variable(boolean=True)  # 1 = reverse (enter at the last point)
                entries.append(f + rev * (g - f))
                exits.append(g + rev * (f - g))
                handles.append(("open", rev))
                fwd0 = _same_point(tuple(start_ent[len(entries) - 1]), t.coords[0])
                starts.append((rev, np.array([0.0 if fwd0 else 1.0])))
                n_bin += 1
            else:
                fwd = _same_point(v.entry, t.coords[0])
                entries.append(f if fwd else g)
                exits.append(g if fwd else f)
                handles.append(("fixed", fwd))
    to = np.asarray(sortie.takeoff, dtype=float) - origin
    la = np.asarray(sortie.landing, dtype=float) - origin
    terms = [cp.sum_squares(entries[0] - to)]
    for k in range(1, len(entries)):
        terms.append(cp.sum_squares(entries[k] - exits[k - 1]))
    terms.append(cp.sum_squares(la - exits[-1]))
    prob = cp.Problem(cp.Minimize(cp.sum(terms)), cons)
    params = {
        "limits/time": max(0.05, float(time_limit_s)),
        "limits/gap": float(mip_gap),
        "limits/absgap": float(abs_gap),
    }
    try:
        info = _solve_with_start(prob, starts, params)
    except cp.error.SolverError as exc:
        return f"solver error: {exc}", math.inf, [], math.nan, n_bin, n_pruned
    status = str(info.get("status", prob.status))
    gap = float(info.get("gap", math.inf))
    if prob.status not in (cp.OPTIMAL, cp.OPTIMAL_INACCURATE):
        return status, gap, [], math.nan, n_bin, n_pruned
    choices = []
    for kind, h in handles:
        if kind == "loop":
            val = np.asarray(h.value, dtype=float).ravel() + origin
            choices.append((float(val[0]), float(val[1])))
        elif kind == "open":
            choices.append(not (float(h.value) > 0.5))
        else:
            choices.append(bool(h))
    return status, gap, choices, float(prob.value), n_bin, n_pruned


def _refine_sortie(
    sortie: Sortie,
    tmap: dict[object, Trail],
    budget_s: float,
    open_direction: bool,
    mip_gap: float,
    prune: bool,
    window: int,
    abs_gap: float,
) -> tuple[str, float, Sortie | None, int, int, int]:
    """The MIQP of one sortie, or of overlapping windows of it when it is long.

    A sortie of at most ``window`` trails is one MIQP. A longer one is swept once from the
    take-off to the landing in windows of ``window`` consecutive trails that overlap by half:
    each window is the same MIQP with the access points just outside it held fixed (a
    sub-sortie whose "take-off" and "landing" are those points), so it only changes the legs in
    and around the window and the total objective never grows. Returns (SCIP statuses, the
    gap, the new sortie or None, binaries, pruned edges, windows); the gap is SCIP's for a
    single MIQP and ``inf`` for windows (their optimality is only local).
    """
    m = len(sortie.visits)
    if m <= window:
        status, gap, choices, _, n_bin, n_pr = _miqp_sortie(
            sortie, tmap, budget_s, open_direction, mip_gap, prune, abs_gap
        )
        return status, gap, (_sortie_with(sortie, tmap, choices) if choices else None), n_bin, n_pr, 1
    step = max(1, window // 2)
    starts = list(range(0, m - window + 1, step))
    if starts[-1] != m - window:
        starts.append(m - window)
    cur = sortie
    statuses: set[str] = set()
    n_bin = n_pr = 0
    t_end = time.perf_counter() + budget_s
    improved = False
    for w, k in enumerate(starts):
        share = max(0.05, (t_end - time.perf_counter()) / (len(starts) - w))
        prev = cur.takeoff if k == 0 else cur.visits[k - 1].exit
        nxt = cur.landing if k + window == m else cur.visits[k + window].entry
        sub = Sortie(cur.subarea_id, cur.uav, prev, nxt, cur.visits[k : k + window])
        st, _, choices, _, nb, npr = _miqp_sortie(sub, tmap, share, open_direction, mip_gap, prune, abs_gap)
        statuses.add(st)
        n_bin += nb
        n_pr += npr
        if not choices:
            continue
        new_sub = _sortie_with(sub, tmap, choices)
        if squared_objective(new_sub) < squared_objective(sub) - 1e-9:
            cur = Sortie(cur.subarea_id, cur.uav, cur.takeoff, cur.landing,
                         cur.visits[:k] + new_sub.visits + cur.visits[k + window :])
            improved = True
    return ",".join(sorted(statuses)), math.inf, (cur if improved else None), n_bin, n_pr, len(starts)


def _solve_with_start(
    prob, starts: list[tuple[object, np.ndarray]], scip_params: dict, verbose: bool = False
) -> dict:
    """Solve ``prob`` with SCIP through cvxpy, handing SCIP the start solution's binaries.

    cvxpy's SCIP interface has no warm start, so this goes through cvxpy's documented
    low-level path (``get_problem_data`` / ``solve_via_data`` / ``unpack_results``) with a
    subclass of its SCIP interface that adds the binaries as a *partial* solution; SCIP's
    ``completesol`` heuristic completes it, so the search starts from an incumbent no worse
    than the GA's access points and the gap limit can stop it early. Returns SCIP's own
    status (``optimal``, ``gaplimit``, ``timelimit``, ...) and final relative gap.
    """
    import cvxpy as cp
    from cvxpy.reductions.inverse_data import InverseData
    from cvxpy.reductions.solvers.conic_solvers.scip_conif import SCIP

    data, chain, inverse = prob.get_problem_data(cp.SCIP)
    offsets = None
    for inv in reversed(inverse):
        if isinstance(inv, InverseData) and all(var.id in inv.var_offsets for var, _ in starts):
            offsets = inv.var_offsets
            break
    hint: list[tuple[int, float]] = []
    if offsets is not None:
        for var, vals in starts:
            base = offsets[var.id]
            hint += [(base + k, float(v)) for k, v in enumerate(vals)]

    info: dict = {}

    class _ScipWithStart(SCIP):
        def _solve(self, model, variables, constraints, data, dims):  # noqa: ANN001 - cvxpy's signature
            if hint:
                sol = model.createPartialSol()
                for i, val in hint:
                    model.setSolVal(sol, variables[i], val)
                model.addSol(sol)
            out = super()._solve(model, variables, constraints, data, dims)
            info["status"] = model.getStatus()
            info["gap"] = model.getGap() if model.getNSols() > 0 else math.inf
            return out

    raw = _ScipWithStart().solve_via_data(data, False, verbose, {"scip_params": dict(scip_params)})
    with warnings.catch_warnings():
        # cvxpy warns "may be inaccurate" on a gap or time limit; the caller reports SCIP's status.
        warnings.simplefilter("ignore", UserWarning)
        prob.unpack_results(raw, chain, inverse)
    return info


def _same_point(p: Point, q: Point) -> bool:
    return abs(p[0] - q[0]) <= 1e-6 and abs(p[1] - q[1]) <= 1e-6


def refine_access_points(
    plan: UavPlan,
    trails: Sequence[Trail],
    fleet: Fleet,
    *,
    time_limit_s: float = 1.0,
    mip_gap: float = 1e-3,
    abs_gap: float = 1.0,
    prune: bool = True,
    window: int = 12,
    open_direction: bool = True,
    progress: Progress | None = None,
) -> tuple[UavPlan, RefineReport]:
    """Move the access points of a fixed assignment to shorten the flights (reduced MIQP).

    Parameters
    ----------
    plan : the GA's plan (assignment and order are kept).
    trails : the sub-area's trails (the ones the plan flies).
    fleet : the fleet; every returned sortie meets :meth:`Fleet.sortie_violations`.
    time_limit_s : SCIP time for the whole sub-area, shared among its sorties.
    mip_gap : SCIP's relative gap limit (``limits/gap``); 1e-3 stops within 0.1 % of the optimum.
    abs_gap : SCIP's absolute gap limit (``limits/absgap``, m²): 1 m² is a few centimetres of
        leg; it matters for windows, whose objective can be small.
    prune : drop the edges a lower bound proves cannot hold the optimum (exact; see ``_prune``).
    window : a sortie of more trails is refined in overlapping windows of this many trails
        (see ``_refine_sortie``): SCIP's time grows steeply with the chain's length.
    open_direction : let the MIQP turn open trails round (one binary each).
    progress : optional; fraction per sortie, cancel checked between sorties.

    Returns
    -------
    (UavPlan, RefineReport)
        The plan with the kept access points (its ``stats`` gain ``miqp_s``,
        ``inter_trail_miqp_m``, ``transit_miqp_m``, ``miqp_accepted``, ``miqp_message``) and
        the report. When nothing is kept the input plan's sorties are returned unchanged.
    """
    t0 = time.perf_counter()
    tmap = _trail_map(trails)
    if not plan.sorties:
        raise InputError(f"sub-area {plan.subarea_id}: the plan has no sorties to refine.")
    for s in plan.sorties:
        for v in s.visits:
            if v.trail_id not in tmap:
                raise InputError(
                    f"sub-area {plan.subarea_id}: the plan flies trail {v.trail_id}, which is not given."
                )
    out_sorties: list[Sortie] = []
    rep: list[SortieRefine] = []
    n_bin_total = 0
    n_pruned_total = 0
    deadline = t0 + time_limit_s
    for k, s in enumerate(plan.sorties):
        check_canceled(progress)
        t_s = time.perf_counter()
        share = max(0.05, (deadline - t_s) / (len(plan.sorties) - k))
        obj_before = squared_objective(s)
        status, gap, new, n_bin, n_pruned, n_win = _refine_sortie(
            s, tmap, share, open_direction, mip_gap, prune, window, abs_gap
        )
        n_bin_total += n_bin
        n_pruned_total += n_pruned
        solve_s = time.perf_counter() - t_s
        if new is None:
            out_sorties.append(s)
            why = f"SCIP gave no better solution ({status})"
            rep.append(SortieRefine(s.uav, status, gap, n_bin, obj_before, obj_before, s.length, s.length,
                                    False, why, solve_s, n_win))
            continue
        obj_after = squared_objective(new)
        why = ""
        viol = fleet.sortie_violations(new.spray_length, new.length)
        if viol:
            why = "the new access points break a limit: " + "; ".join(viol)
        elif new.length >= s.length - LENGTH_TOL:
            why = (f"the real flight would not get shorter ({new.length:,.1f} m vs {s.length:,.1f} m): "
                   f"the squared-distance objective is only a proxy")
        else:
            bad = check_sorties([new], [tmap[v.trail_id] for v in s.visits], fleet)
            if bad:
                why = "the new sortie fails its check: " + "; ".join(bad)
        kept = not why
        out_sorties.append(new if kept else s)
        rep.append(SortieRefine(s.uav, status, gap, n_bin, obj_before, obj_after, s.length,
                                (new if kept else s).length, kept, why, solve_s, n_win))
        if progress is not None:
            progress.set_fraction((k + 1) / len(plan.sorties))
    miqp_s = time.perf_counter() - t0
    total_before = sum(s.length for s in plan.sorties)
    total_after = sum(s.length for s in out_sorties)
    problems = check_sorties(out_sorties, trails, fleet)
    n_kept = sum(r.kept for r in rep)
    if problems:
        out_sorties = list(plan.sorties)
        accepted = False
        message = "kept the GA plan: the refined plan failed its check (" + "; ".join(problems) + ")"
    elif n_kept == 0 or total_after >= total_before - LENGTH_TOL:
        out_sorties = list(plan.sorties)
        accepted = False
        reasons = "; ".join(f"UAV {r.uav}: {r.reason}" for r in rep if r.reason)
        message = "kept the GA plan: no sortie got shorter" + (f" ({reasons})" if reasons else "")
    else:
        accepted = True
        message = (f"new access points on {n_kept} of {len(rep)} sorties: total flight "
                   f"{total_before:,.0f} m -> {total_after:,.0f} m")
        not_kept = [r for r in rep if not r.kept]
        if not_kept:
            message += "; " + "; ".join(
                f"UAV {r.uav} kept its GA access points: {r.reason}" for r in not_kept
            )
    if progress is not None and not accepted:
        progress.info(f"sub-area {plan.subarea_id}: {message}")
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
        longest_sortie_m=max(s.length for s in out_sorties),
        total_flight_m=float(sum(s.length for s in out_sorties)),
    )
    report = RefineReport(
        accepted=accepted,
        message=message,
        miqp_s=miqp_s,
        n_binaries=n_bin_total,
        n_pruned=n_pruned_total,
        objective_before=float(sum(squared_objective(s) for s in plan.sorties)),
        objective_after=float(sum(squared_objective(s) for s in out_sorties)),
        inter_trail_before=inter_b,
        inter_trail_after=inter_a,
        transit_before=tr_b,
        transit_after=tr_a,
        sorties=tuple(rep),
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
        raise InputError(f"objective must be 'squared' or 'euclidean' (got {objective!r}).")
    tmap = _trail_map(trails)
    per: list[float] = []
    bound = 0.0
    hmax = 0.0
    new_sorties = []
    for s in plan.sorties:
        cands = [_candidates(tmap[v.trail_id], spacing, max_points) for v in s.visits]
        prev_exit = np.asarray([s.takeoff], dtype=float)
        f = np.zeros(1)
        back: list[np.ndarray] = []
        for entry, exit_, h in cands:
            hmax = max(hmax, h)
            dx = entry[None, :, 0] - prev_exit[:, None, 0]
            dy = entry[None, :, 1] - prev_exit[:, None, 1]
            d2 = dx * dx + dy * dy
            c = d2 if objective == "squared" else np.sqrt(d2)
            tot = f[:, None] + c
            arg = np.argmin(tot, axis=0)
            f = tot[arg, np.arange(tot.shape[1])]
            back.append(arg)
            prev_exit = exit_
        la = np.asarray(s.landing, dtype=float)
        d2 = (la[0] - prev_exit[:, 0]) ** 2 + (la[1] - prev_exit[:, 1]) ** 2
        c = d2 if objective == "squared" else np.sqrt(d2)
        last = int(np.argmin(f + c))
        per.append(float(f[last] + c[last]))
        idx = [last]
        for arg in reversed(back[1:]):
            idx.append(int(arg[idx[-1]]))
        idx.reverse()
        choices = []
        for (entry, _, _), v, j in zip(cands, s.visits, idx):
            t = tmap[v.trail_id]
            choices.append(tuple(entry[j]) if t.closed else (j == 0))
        ns = _sortie_with(s, tmap, choices)
        new_sorties.append(ns)
        # The continuous optimum rounded to the grid moves every access point by at most h/2,
        # so every leg d by at most h: its square by at most 2 d h + h^2. With m legs and
        # sum d^2 <= V (the optimum is at most the DP value V), sum d <= sqrt(m V).
        m_legs = len(s.visits) + 1
        h = max([c[2] for c in cands] + [0.0])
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
           "squared_objective"]
