"""Sorties: how a UAV flies its trails, the greedy baseline, and the sortie checker.

How it works, the paper's deviations and the measured figures: ``docs/sorties.md``.
"""

from __future__ import annotations

import math
from bisect import bisect_right
from typing import Sequence

import numpy as np

from .errors import coded, sortie_label
from .model import LENGTH_TOL, Fleet, Point, Sortie, Trail, Visit, polyline_length

#: Default fraction of one tank an arc of a split trail may fill. 0.9 leaves 10 % of the
#: tank (360 m with the T16 figures) so an arc can share a sortie with a short trail, and
#: keeps the arc's own sortie (arc + car legs) clear of the battery limit in most layouts.
ARC_TANK_FILL = 0.9

#: Two points closer than this (m) are the same point (paths and geometry checks).
POINT_TOL = 1e-6

#: Consecutive points of a visit's path closer than this (m) are one point: a path never
#: repeats a point (a repeated vertex makes a zero-length segment in the TRAILS layer).
DEDUPE_TOL = 1e-9


# --------------------------------------------------------------------------- arc geometry


def _cumulative(coords: Sequence[Point]) -> list[float]:
    cum = [0.0]
    for a, b in zip(coords[:-1], coords[1:]):
        cum.append(cum[-1] + math.hypot(b[0] - a[0], b[1] - a[1]))
    return cum


def _point_at(coords: Sequence[Point], cum: Sequence[float], s: float) -> tuple[Point, int, float]:
    """Point at arc length ``s`` (clamped), the index of its segment and the fraction along it."""
    total = cum[-1]
    s = min(max(s, 0.0), total)
    i = bisect_right(cum, s) - 1
    i = min(max(i, 0), len(coords) - 2)
    # Skip zero-length segments so that the fraction is well defined.
    while i < len(coords) - 2 and cum[i + 1] - cum[i] <= 0.0:
        i += 1
    seg = cum[i + 1] - cum[i]
    if seg <= 0.0:
        return coords[i], i, 0.0
    t = (s - cum[i]) / seg
    if t <= 0.0:
        return coords[i], i, 0.0
    if t >= 1.0:
        return coords[i + 1], i, 1.0
    a, b = coords[i], coords[i + 1]
    return (a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])), i, t


def _same(p: Point, q: Point) -> bool:
    return abs(p[0] - q[0]) <= POINT_TOL and abs(p[1] - q[1]) <= POINT_TOL


def decode_key(trail: Trail, key: float) -> Point:
    """The entry point a key stands for (paper eq. 18).

    Parameters
    ----------
    trail : the trail.
    key : for a closed trail, the access point's arc position from ``coords[0]`` divided by
        the perimeter (taken modulo 1); for an open trail, ``< 0.5`` enters at the first
        point and ``>= 0.5`` at the last.
    """
    if not trail.closed:
        return trail.coords[0] if (key % 1.0) < 0.5 else trail.coords[-1]
    cum = _cumulative(trail.coords)
    p, _, _ = _point_at(trail.coords, cum, (key % 1.0) * cum[-1])
    return p


def _nearest(coords: Sequence[Point], point: Point) -> tuple[int, float, np.ndarray, float]:
    """The point of the polyline nearest to ``point``: (segment index, fraction along it, foot, distance)."""
    xy = np.asarray(coords, dtype=float)
    a, b = xy[:-1], xy[1:]
    d = b - a
    len2 = np.einsum("ij,ij->i", d, d)
    p = np.asarray(point, dtype=float)
    with np.errstate(invalid="ignore", divide="ignore"):
        t = np.where(len2 > 0, np.einsum("ij,ij->i", p - a, d) / np.where(len2 > 0, len2, 1.0), 0.0)
    t = np.clip(t, 0.0, 1.0)
    foot = a + t[:, None] * d
    dist = np.hypot(foot[:, 0] - p[0], foot[:, 1] - p[1])
    i = int(np.argmin(dist))
    return i, float(t[i]), foot[i], float(dist[i])


def _project(coords: Sequence[Point], cum: Sequence[float], point: Point) -> tuple[float, float]:
    """Arc position of the point of the polyline nearest to ``point`` and the distance to it."""
    i, t, _, dist = _nearest(coords, point)
    a, b = coords[i], coords[i + 1]
    return float(cum[i] + t * math.hypot(b[0] - a[0], b[1] - a[1])), dist


def encode_point(trail: Trail, point: Point) -> float:
    """The key of an access point (paper eq. 17), the inverse of :func:`decode_key`.

    A point off a closed trail is first moved to the nearest point of the trail. For an open
    trail the key is 0.0 when ``point`` is nearer its first point (fly forward), else 0.5.
    """
    if not trail.closed:
        a, b = trail.coords[0], trail.coords[-1]
        da = math.hypot(point[0] - a[0], point[1] - a[1])
        db = math.hypot(point[0] - b[0], point[1] - b[1])
        return 0.0 if da <= db else 0.5
    cum = _cumulative(trail.coords)
    s, _ = _project(trail.coords, cum, point)
    k = s / cum[-1] if cum[-1] > 0 else 0.0
    return 0.0 if k >= 1.0 else k


def dedupe_path(path: Sequence[Point], tol: float = DEDUPE_TOL) -> tuple[Point, ...]:
    """``path`` without consecutive points closer than ``tol`` (m); its first and last points are kept.

    A path whose points all lie within ``tol`` of each other (a degenerate trail) keeps its two ends.
    """
    pts = [tuple(p) for p in path]
    if len(pts) < 2:
        return tuple(pts)
    out: list[Point] = [pts[0]]
    for q in pts[1:-1]:
        if math.hypot(q[0] - out[-1][0], q[1] - out[-1][1]) > tol:
            out.append(q)
    last = pts[-1]
    # The last point is the exit: a point just before it that repeats it goes, not the exit.
    while len(out) > 1 and math.hypot(last[0] - out[-1][0], last[1] - out[-1][1]) <= tol:
        out.pop()
    out.append(last)
    return tuple(out)


def loop_path_from(trail: Trail, point: Point, seg: int) -> tuple[Point, ...]:
    """The whole loop flown from ``point`` (lying on segment ``seg``) back to ``point``.

    Vertices within :data:`POINT_TOL` of the previous point (the access point on a vertex, a
    repeated vertex of the trail) are flown once: the path never repeats a point. A vertex
    within :data:`POINT_TOL` of the access point is stood for by it, so the path may be shorter
    than the loop by up to twice that (never longer).
    """
    coords = trail.coords
    n = len(coords)  # coords[n-1] == coords[0]
    path: list[Point] = [point]
    # Vertices after the access point round to the closing vertex, then from coords[1]...
    for j in range(seg + 1, n):
        q = coords[j]
        if not _same(q, path[-1]):
            path.append(q)
    for j in range(1, seg + 1):
        q = coords[j]
        if not _same(q, path[-1]):
            path.append(q)
    if _same(path[-1], point):
        path[-1] = point
    else:
        path.append(point)
    return dedupe_path(path)


def visit_for(trail: Trail, key: float) -> Visit:
    """The visit of ``trail`` entered at the access point ``key`` stands for."""
    key = float(key) % 1.0
    if not trail.closed:
        path = dedupe_path(trail.coords if key < 0.5 else tuple(reversed(trail.coords)))
        return Visit(trail.trail_id, path[0], path[-1], path, key)
    cum = _cumulative(trail.coords)
    p, i, t = _point_at(trail.coords, cum, key * cum[-1])
    if t >= 1.0:  # the access point is the segment's end vertex: start the path there
        i += 1
        p = trail.coords[i]
        if i >= len(trail.coords) - 1:
            i = 0
            p = trail.coords[0]
    path = loop_path_from(trail, p, i)
    return Visit(trail.trail_id, p, p, path, key)


def visit_at(trail: Trail, point: Point) -> Visit:
    """The visit of a closed trail entered at ``point`` (first moved to the nearest point of the trail).

    Unlike :func:`visit_for`, the access point is not rebuilt from a key: a point on a vertex
    (within :data:`POINT_TOL`) is that vertex exactly, and any other point keeps its coordinates.
    """
    if not trail.closed:
        raise ValueError(f"trail {trail.trail_id}: visit_at is for closed trails; use visit_for")
    coords = trail.coords
    cum = _cumulative(coords)
    i, _, foot, _ = _nearest(coords, point)
    q: Point = (float(foot[0]), float(foot[1]))
    if _same(q, coords[i + 1]):  # on the segment's end vertex: start the path there
        i += 1
        q = coords[i]
        if i >= len(coords) - 1:
            i, q = 0, coords[0]
    elif _same(q, coords[i]):
        q = coords[i]
    s = cum[i] + math.hypot(q[0] - coords[i][0], q[1] - coords[i][1])
    key = s / cum[-1] if cum[-1] > 0 else 0.0
    return Visit(trail.trail_id, q, q, loop_path_from(trail, q, i), 0.0 if key >= 1.0 else key)


def build_sortie(
    subarea_id: int,
    uav: int,
    takeoff: Point,
    landing: Point,
    visits_spec: Sequence[tuple[Trail, float]],
) -> Sortie:
    """A sortie flying ``visits_spec`` in order: (trail, key) pairs, see :func:`decode_key`."""
    visits = tuple(visit_for(t, k) for t, k in visits_spec)
    return Sortie(subarea_id, uav, tuple(takeoff), tuple(landing), visits)


# --------------------------------------------------------------------------- long trails


def split_long_trails(
    trails: Sequence[Trail],
    fleet: Fleet,
    *,
    first_id: int | None = None,
    fill: float = ARC_TANK_FILL,
) -> tuple[Trail, ...]:
    """Split every trail longer than one tank into open arcs of about equal length.

    A trail of length ``L > fleet.spray_length`` becomes ``n = ceil(L / (fill · spray_length))``
    open arcs of length ``L / n`` each (cut at equal arc-length steps from ``coords[0]``), so
    every arc fits one tank with ``(1 - fill)`` of it to spare. Arcs take new ids from
    ``first_id`` (default: one more than the largest id in ``trails``), keep the parent's
    ``field_id`` and have ``kind="arc"``; their union is the parent's geometry. Other trails
    are returned unchanged and in order; arcs replace their parent in place.
    """
    if not 0.0 < fill <= 1.0:
        raise ValueError(f"fill must be in (0, 1] (got {fill!r})")
    cap = fleet.spray_length
    if not any(t.length > cap + LENGTH_TOL for t in trails):
        return tuple(trails)
    next_id = first_id if first_id is not None else max(int(t.trail_id) for t in trails) + 1
    out: list[Trail] = []
    for t in trails:
        if t.length <= cap + LENGTH_TOL:
            out.append(t)
            continue
        n = max(math.ceil(t.length / (fill * cap) - 1e-12), math.ceil(t.length / cap))
        cum = _cumulative(t.coords)
        step = cum[-1] / n
        for k in range(n):
            s0, s1 = k * step, (k + 1) * step if k < n - 1 else cum[-1]
            p0, _, _ = _point_at(t.coords, cum, s0)
            p1, _, _ = _point_at(t.coords, cum, s1)
            pts: list[Point] = [p0]
            for j in range(1, len(t.coords) - 1):
                if s0 < cum[j] < s1 and not _same(t.coords[j], pts[-1]):
                    pts.append(t.coords[j])
            if not _same(p1, pts[-1]) or len(pts) == 1:
                pts.append(p1)
            out.append(Trail(next_id, tuple(pts), False, field_id=t.field_id, kind="arc"))
            next_id += 1
    return tuple(out)


# --------------------------------------------------------------------------- greedy baseline


#: Metres of slack on the straight-leg bound of :func:`_pack` (rounding only: it never rules out a fit).
_SLACK_M = 1e-6


def _d(p: Point, q: Point) -> float:
    return math.hypot(p[0] - q[0], p[1] - q[1])


def _ends(t: Trail) -> tuple[tuple[Point, Point, float], ...]:
    """(entry, exit, key) choices of the greedy: loops at their start vertex, open trails either way."""
    if t.closed:
        return ((t.coords[0], t.coords[0], 0.0),)
    return ((t.coords[0], t.coords[-1], 0.0), (t.coords[-1], t.coords[0], 0.5))


def _pack(
    order_pool: list[int],
    trails: Sequence[Trail],
    ends: list[tuple[tuple[Point, Point, float], ...]],
    takeoff: Point,
    landing: Point,
    fleet: Fleet,
    spray_cap: float,
    flight_cap: float,
    trail_m: Sequence[float],
) -> list[list[tuple[int, float]]] | None:
    """Fill sorties one after the other with the nearest trail that still fits.

    Flight is counted in flight metres, each piece from rest to rest (:meth:`Fleet.leg_m`,
    ``trail_m``): never less than the sortie flown through, so a packed sortie holds the rule."""
    left = list(order_pool)
    sorties: list[list[tuple[int, float]]] = []
    n_uavs = fleet.num_uavs
    while left:
        if len(sorties) == n_uavs:
            return None
        cur = takeoff
        spray = 0.0
        flown = 0.0
        seq: list[tuple[int, float]] = []
        while True:
            # The nearest (straight) entry whose sortie still fits; ties to the first in pool order. The
            # candidates are tried nearest first, so the no-fly detours of the legs (transit_m) are searched
            # only for the few that come first; a straight leg's flight, never more than the detour's, rules
            # out at once those that cannot fit even straight.
            cands = []
            for idx in left:
                if spray + trails[idx].length > spray_cap:
                    continue
                for entry, exit_, key in ends[idx]:
                    cands.append((_d(cur, entry), len(cands), idx, entry, exit_, key))
            cands.sort(key=lambda c: (c[0], c[1]))
            best = None
            for leg, _, idx, entry, exit_, key in cands:
                home = fleet.leg_m(_d(exit_, landing))
                if flown + fleet.leg_m(leg) + trail_m[idx] + home > flight_cap + _SLACK_M:
                    continue
                # each detour is searched only as far as the battery left could fly it (then it is inf)
                there = fleet.transit_m(cur, entry, within=flight_cap - flown - trail_m[idx] - home + _SLACK_M)
                if flown + there + trail_m[idx] + home > flight_cap:
                    continue
                if (flown + there + trail_m[idx]
                        + fleet.transit_m(exit_, landing, within=flight_cap - flown - there - trail_m[idx] + _SLACK_M)
                        > flight_cap):
                    continue
                best = (idx, exit_, key, there)
                break
            if best is None:
                break
            idx, exit_, key, there = best
            seq.append((idx, key))
            spray += trails[idx].length
            flown += there + trail_m[idx]  # the leg measured above (a finite `there` is the leg's whole flight)
            cur = exit_
            left.remove(idx)
        if not seq:
            return None  # some trail cannot be flown even alone
        sorties.append(seq)
    return sorties


def _balanced_pack(
    trails: Sequence[Trail],
    ends: list[tuple[tuple[Point, Point, float], ...]],
    takeoff: Point,
    landing: Point,
    fleet: Fleet,
    spray_cap: float,
    flight_cap: float,
    trail_m: Sequence[float],
) -> list[list[tuple[int, float]]] | None:
    """Fallback: longest trail first into the emptiest sortie it fits, then NN order per sortie."""
    n_uavs = fleet.num_uavs
    bins: list[list[int]] = [[] for _ in range(n_uavs)]
    load = [0.0] * n_uavs
    for idx in sorted(range(len(trails)), key=lambda i: -trails[i].length):
        for b in sorted(range(n_uavs), key=lambda b: load[b]):
            if load[b] + trails[idx].length <= spray_cap:
                bins[b].append(idx)
                load[b] += trails[idx].length
                break
        else:
            return None
    out = []
    for members in bins:
        if not members:
            continue
        one = _pack(members, trails, ends, takeoff, landing, fleet, spray_cap, flight_cap, trail_m)
        if one is None or len(one) != 1:
            return None
        out.append(one[0])
    return out


def _hopeless(trails: Sequence[Trail], ends: list[tuple[tuple[Point, Point, float], ...]], takeoff: Point,
              landing: Point, fleet: Fleet, spray_cap: float, flight_cap: float, trail_m: Sequence[float]) -> bool:
    """True when neither packing can cover the trails, known before either runs (no leg searched
    round a no-fly area): more spraying than the K tanks hold, or a trail that no sortie from
    ``takeoff`` to ``landing`` can hold even on straight legs (a sortie's flight up to a trail's entry
    is never less than one straight leg from the take-off to it, rest to rest, and so on after its exit)."""
    if sum(t.length for t in trails) > fleet.num_uavs * spray_cap * (1.0 + 1e-9) + 1e-6:
        return True
    for idx, t in enumerate(trails):
        if t.length > spray_cap:
            return True
        if all(fleet.leg_m(_d(takeoff, entry)) + trail_m[idx] + fleet.leg_m(_d(exit_, landing)) > flight_cap + _SLACK_M
               for entry, exit_, _ in ends[idx]):
            return True
    return False


def greedy_sorties(
    trails: Sequence[Trail],
    takeoff: Point,
    landing: Point,
    fleet: Fleet,
    *,
    subarea_id: int = 0,
) -> tuple[Sortie, ...] | None:
    """The plain baseline: nearest-neighbour sorties, access points at trail start vertices.

    Sortie after sortie (at most ``fleet.num_uavs``), the UAV flies from its position to the
    nearest unflown trail that still fits its tank and lets it reach the landing point within
    its battery; loops are entered at ``coords[0]``, open trails at whichever end is nearer.
    If that fails, a longest-trail-first packing into the emptiest sortie is tried. Every
    returned sortie meets :meth:`Fleet.sortie_violations` exactly (car legs included).

    Returns
    -------
    The sorties (UAVs numbered 1..), or ``None`` when neither packing covers every trail.
    """
    takeoff = (float(takeoff[0]), float(takeoff[1]))
    landing = (float(landing[0]), float(landing[1]))
    if not trails:
        return ()
    # A hair under the limits so that float sums of the built sorties stay within the rule.
    spray_cap = fleet.spray_length - 1e-7
    flight_cap = fleet.flight_length - 1e-7
    ends = [_ends(t) for t in trails]
    trail_m = [fleet.trail_m(t) for t in trails]
    if _hopeless(trails, ends, takeoff, landing, fleet, spray_cap, flight_cap, trail_m):
        return None
    plan = _pack(list(range(len(trails))), trails, ends, takeoff, landing, fleet, spray_cap, flight_cap, trail_m)
    if plan is None:
        plan = _balanced_pack(trails, ends, takeoff, landing, fleet, spray_cap, flight_cap, trail_m)
    if plan is None:
        return None
    sorties = tuple(
        build_sortie(subarea_id, k + 1, takeoff, landing, [(trails[i], key) for i, key in seq])
        for k, seq in enumerate(plan)
    )
    for s in sorties:
        if fleet.sortie_problems(s):
            return None
    return sorties


# --------------------------------------------------------------------------- checker


def _path_follows_trail(trail: Trail, v: Visit) -> str | None:
    """None when the visit's path is the trail geometry flown as the model says, else why not."""
    path = v.path
    if len(path) < 2:
        return coded("PATH_SHORT", "its path has fewer than two points")
    if not _same(path[0], v.entry) or not _same(path[-1], v.exit):
        return coded("PATH_ENDS", "its path does not start at its entry and end at its exit")
    if not trail.closed:
        fwd = dedupe_path(trail.coords)
        for cand in (fwd, tuple(reversed(fwd)), trail.coords, tuple(reversed(trail.coords))):
            if len(cand) == len(path) and all(_same(p, q) for p, q in zip(cand, path)):
                return None
        return coded("PATH_NOT_OPEN_TRAIL", "its path is not the open trail flown end to end")
    if not _same(v.entry, v.exit):
        return coded("PATH_LOOP_EXIT", "a loop must be left where it was entered")
    plen = polyline_length(path)
    if abs(plen - trail.length) > 1e-6 * max(1.0, trail.length):
        return coded("PATH_LOOP_LENGTH", "its path is {path:,.1f} m long but the loop is {loop:,.1f} m (not flown "
                     "whole)", path=plen, loop=trail.length)
    cum = _cumulative(trail.coords)
    for p in path:
        _, dist = _project(trail.coords, cum, p)
        if dist > POINT_TOL:
            return coded("PATH_OFF_TRAIL", "its path leaves the trail (a point is {dist:.3g} m off it)", dist=dist)
    pxy = np.asarray(path, dtype=float)
    for q in trail.coords[:-1]:
        if not np.any(np.hypot(pxy[:, 0] - q[0], pxy[:, 1] - q[1]) <= POINT_TOL):
            return coded("PATH_SKIPS_CORNER", "its path skips a corner of the loop")
    return None


def check_sorties(sorties: Sequence[Sortie], trails: Sequence[Trail], fleet: Fleet) -> list[str]:
    """Every violation of the plan rules, as messages; empty when the sorties are a valid plan.

    Checks: every trail flown exactly once, by one UAV; at most ``fleet.num_uavs`` sorties,
    one per UAV (numbered 1..K); every sortie within tank and battery
    (:meth:`Fleet.sortie_violations`, car legs included); every visit's path is its trail's
    geometry (loops flown whole from the access point back to it, open trails end to end) and
    never repeats a point (:data:`DEDUPE_TOL`).
    """
    out: list[str] = []
    by_id = {t.trail_id: t for t in trails}
    if len(by_id) != len(trails):
        out.append(coded("TRAILS_SHARE_ID", "two trails share an id"))
    n_uavs = fleet.num_uavs
    if len(sorties) > n_uavs:
        out.append(coded("SORTIES_OVER_FLEET", "{n} sorties but the fleet has {k} UAVs (one sortie each per cycle)",
                         n=len(sorties), k=n_uavs))
    seen_uav: dict[int, int] = {}
    flown_by: dict[object, list[int]] = {}
    for s in sorties:
        label = sortie_label(s.subarea_id, s.uav)
        if not (isinstance(s.uav, int) and 1 <= s.uav <= n_uavs):
            out.append(coded("SORTIE_UAV_NUMBER", "{label}: UAV number must be 1..{k}", label=label, k=n_uavs))
        seen_uav[s.uav] = seen_uav.get(s.uav, 0) + 1
        for msg in fleet.sortie_problems(s):
            out.append(coded("SORTIE_PROBLEM", "{label}: the sortie {problem}", label=label, problem=msg))
        for v in s.visits:
            flown_by.setdefault(v.trail_id, []).append(s.uav)
            t = by_id.get(v.trail_id)
            if t is None:
                out.append(coded("SORTIE_UNKNOWN_TRAIL", "{label}: flies trail {trail}, which is not one of the "
                                 "sub-area's trails", label=label, trail=v.trail_id))
                continue
            why = _path_follows_trail(t, v)
            if why:
                out.append(coded("SORTIE_TRAIL_PATH", "{label}: trail {trail}: {why}", label=label, trail=v.trail_id,
                                 why=why))
            elif len(dedupe_path(v.path)) != len(v.path):
                out.append(coded("SORTIE_PATH_REPEATS", "{label}: trail {trail}: its path repeats a point",
                                 label=label, trail=v.trail_id))
    for uav, n in seen_uav.items():
        if n > 1:
            out.append(coded("UAV_SORTIES_PER_CYCLE", "UAV {uav} flies {n} sorties in one battery cycle", uav=uav, n=n))
    for t in trails:
        uavs = flown_by.get(t.trail_id, [])
        if not uavs:
            out.append(coded("TRAIL_NOT_FLOWN", "trail {trail} ({length:,.0f} m) is not flown", trail=t.trail_id,
                             length=t.length))
        elif len(uavs) > 1:
            if len(set(uavs)) > 1:
                out.append(coded("TRAIL_FLOWN_BY_MANY", "trail {trail} is flown by {n} UAVs ({uavs})",
                                 trail=t.trail_id, n=len(set(uavs)), uavs=sorted(set(uavs))))
            else:
                out.append(coded("TRAIL_FLOWN_TWICE", "trail {trail} is flown {n} times", trail=t.trail_id,
                                 n=len(uavs)))
    return out
