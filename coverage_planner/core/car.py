"""The car: take-off and landing stops in each sub-area, and the tour between sub-areas (paper Section VII).

How it works, the paper's deviations and the measured figures: ``docs/car.md``.
"""

from __future__ import annotations

import heapq
import math
import time
from dataclasses import dataclass, replace
from typing import Mapping, Sequence

import numpy as np
import shapely
from scipy.sparse.csgraph import dijkstra

from .errors import InfeasibleError, InputError, RoadError, Text, coded, joined
from .model import (
    LENGTH_TOL,
    TIME_TOL,
    CarLeg,
    CarSpec,
    CarTour,
    Fleet,
    Point,
    Sortie,
    Stop,
    SubAreaStops,
    UavPlan,
    polyline_length,
)
from .parallel import chunk_cuts
from .progress import Progress, SubProgress, check_canceled
from .roads import RoadGraph, check_reachable, path_from_predecessors
from .timeline import car_trajectory, max_separation, sortie_trajectory

#: Pairs of stops given the exact radio check, at most, before falling back to the witness.
MAX_CHECKS = 3000

#: Departure times tried per stop pair, spread over the window the parked spells allow.
DEPARTURE_SAMPLES = 7


# ---------------------------------------------------------------------- the flights


@dataclass(frozen=True, eq=False)
class _Flight:
    """One sortie with its car legs cut off: what the stops do not change."""

    sortie: Sortie
    inner: np.ndarray  # (n, 2) first entry .. last exit, the flown polyline
    arc: np.ndarray  # (n,) arc length along ``inner``
    entry: np.ndarray  # first access point (objective)
    exit: np.ndarray  # last access point (objective)
    fixed_m: float  # flight metres without the two car legs (Sortie.length without them at constant speed)

    @staticmethod
    def of(s: Sortie, fleet: Fleet) -> _Flight:
        # first entry .. last exit as flown (legs between trails round the no-fly areas)
        wp = fleet.flight_path(replace(s, takeoff=s.visits[0].entry, landing=s.visits[-1].exit))
        inner = np.array([p for p, _ in wp[1:-1]], dtype=float)
        step = np.hypot(*np.diff(inner, axis=0).T) if len(inner) > 1 else np.zeros(0)
        arc = np.concatenate([[0.0], np.cumsum(step)])
        e = np.asarray(s.visits[0].entry, dtype=float)
        x = np.asarray(s.visits[-1].exit, dtype=float)
        if fleet.acceleration > 0:
            # flown from rest to rest between the car legs: with them from rest to rest too, never
            # less than the sortie flown through (Fleet.flown_m, which the exact check applies)
            fixed = fleet.path_m(inner)
        elif fleet.has_no_fly:
            fixed = float(arc[-1])
        else:
            fixed = s.length - math.dist(s.takeoff, s.visits[0].entry) - math.dist(s.visits[-1].exit, s.landing)
        return _Flight(s, inner, arc, e, x, fixed)


def _sortie_at(s: Sortie, takeoff: Point, landing: Point) -> Sortie:
    if not s.visits:  # nothing to fly: the UAV stays on the car
        return replace(s, takeoff=tuple(takeoff), landing=tuple(takeoff))
    return replace(s, takeoff=tuple(takeoff), landing=tuple(landing))


def _first_exit(centres: np.ndarray, path: np.ndarray, arc: np.ndarray, radius: float) -> np.ndarray:
    """For a UAV that leaves each centre and flies straight to ``path[0]``, then along
    ``path``: the distance flown (m) when it first gets farther than ``radius`` from the
    centre, inf if it stays within it up to ``path[-1]``."""
    m = len(centres)
    out = np.full(m, np.inf)
    a = np.hypot(*(centres - path[0]).T)
    out[a > radius] = radius  # the first leg goes straight away from the centre
    rows = np.flatnonzero(a <= radius)
    if len(path) < 2 or not len(rows):
        return out
    for chunk in np.array_split(rows, max(1, len(rows) * len(path) // 2_000_000 + 1)):
        c = centres[chunk]
        d = np.hypot(c[:, None, 0] - path[None, :, 0], c[:, None, 1] - path[None, :, 1])
        d[:, 0] = a[chunk]
        outside = d > radius
        has = outside.any(axis=1)
        if not has.any():
            continue
        i = outside.argmax(axis=1)[has]
        cc = c[has]
        sig = _circle_exit(path[i - 1], path[i], cc, radius)
        out[chunk[has]] = a[chunk[has]] + arc[i - 1] + sig
    return out


def _circle_exit(p0: np.ndarray, p1: np.ndarray, centre: np.ndarray, radius: float) -> np.ndarray:
    """Distance along p0 -> p1 where it leaves the circle (centre, radius); p0 inside.
    inf where the segment stays inside. Arrays broadcast row-wise."""
    seg = p1 - p0
    length = np.hypot(seg[..., 0], seg[..., 1])
    safe = np.where(length > 0, length, 1.0)
    u = seg / safe[..., None]
    w = p0 - centre
    beta = np.einsum("...k,...k->...", u, w)
    gamma = np.einsum("...k,...k->...", w, w) - radius * radius
    sig = -beta + np.sqrt(np.maximum(beta * beta - gamma, 0.0))
    return np.where((length > 0) & (sig < length), np.maximum(sig, 0.0), np.inf)


# ---------------------------------------------------------------------- stop choice


class _NotInComponentError(RoadError):
    """Internal: the sub-area's only roads are on another piece of the network."""

    def __init__(self, subarea_id: int, message: Text) -> None:
        super().__init__(str(message), code=message.code, template=message.template, params=message.params)
        self.subarea_id = subarea_id


def _default_witness(plan: UavPlan) -> Point | None:
    pts = {tuple(s.takeoff) for s in plan.sorties} | {tuple(s.landing) for s in plan.sorties}
    return next(iter(pts)) if len(pts) == 1 else None


def choose_stops(
    graph: RoadGraph,
    plan: UavPlan,
    fleet: Fleet,
    car: CarSpec,
    *,
    witness: Point | None = None,
    component: int | None = None,
    max_checks: int = MAX_CHECKS,
    departure_samples: int = DEPARTURE_SAMPLES,
    radio_margin: float = 0.0,
    progress: Progress | None = None,
) -> SubAreaStops:
    """The take-off and landing stops of one sub-area (see the module docstring).

    Parameters
    ----------
    graph : the road graph.
    plan : the sub-area's sorties (their take-off and landing points are replaced).
    witness : the partition's car stop for the sub-area (snapped to the nearest parking
        node); default the sorties' own take-off point when they all share one.
    component : only stops on this piece of the road network (the depot's).
    max_checks : exact radio checks before the search stops and keeps the witness.
    departure_samples : departure times tried per pair of stops.
    radio_margin : m kept in hand for GNSS error: UAVs stay within
        ``comm_radius - radio_margin`` of the car (default 0: the exact rule).

    Raises
    ------
    RoadError
        No road stop keeps the UAVs in radio range (the message says how far the
        nearest road is), or the sub-area's roads are not connected to ``component``.
    InfeasibleError
        A sortie sprays more than one tank, whatever the stops.
    """
    # Long for its docstring; the search is _StopSearch.
    t_start = time.perf_counter()
    sid = plan.subarea_id
    if not (math.isfinite(radio_margin) and 0.0 <= radio_margin < fleet.comm_radius):
        raise InputError.coded("RADIO_MARGIN", "radio_margin must be at least 0 m and less than COMM_RADIUS "
                               "({radius:g} m); got {value!r}.", radius=fleet.comm_radius, value=radio_margin)
    radius = fleet.comm_radius - radio_margin
    for s in plan.sorties:
        if s.spray_length > fleet.spray_length + LENGTH_TOL:
            raise InfeasibleError.coded(
                "CAR_SORTIE_OVER_TANK", "sub-area {sid}, UAV {uav}: the sortie sprays {spray:,.0f} m but one tank "
                "sprays {tank:,.0f} m, wherever the car stops: re-plan the sub-area.", sid=sid, uav=s.uav,
                spray=s.spray_length, tank=fleet.spray_length)
    flights = [_Flight.of(s, fleet) for s in plan.sorties if s.visits]
    if not flights:
        raise InfeasibleError.coded("CAR_NOTHING_TO_STOP_FOR", "sub-area {sid}: no sortie flies anything, so there "
                                    "is nothing to stop for.", sid=sid)
    if witness is None:
        witness = _default_witness(plan)
    search = _StopSearch.build(graph, flights, fleet, car, radius=radius, witness=witness, component=component,
                               departure_samples=departure_samples, sid=sid, progress=progress)
    found, w_result, w_obj, checks, best_fail = search.run(max_checks, progress)
    from_witness = False
    if found is None:
        if w_result is None:
            raise _no_feasible_error(graph, sid, search.hull, radius, component, search.m, checks, best_fail, fleet)
        found = w_result
        from_witness = True
    elif w_result is not None and found[:2] == w_result[:2]:
        from_witness = True
    i, j, worst, dep, path = found
    ti, lj = int(search.cand[i]), int(search.cand[j])
    if progress is not None:
        progress.set_fraction(1.0)
    return SubAreaStops(
        subarea_id=sid,
        takeoff=Stop(sid, "takeoff", graph.point(ti), ti),
        landing=Stop(sid, "landing", graph.point(lj), lj),
        depart_after_s=float(dep),
        drive_m=polyline_length(path),
        drive_coords=tuple(path),
        objective=float(search.fa[i] + search.gb[j]),
        witness_objective=w_obj,
        worst_separation_m=float(worst),
        from_witness=from_witness,
        candidates=search.m,
        pairs_checked=checks,
        seconds=time.perf_counter() - t_start,
    )


#: A pair of stops found feasible: (take-off candidate, landing candidate, worst UAV-car
#: distance, departure time after the take-off, road path take-off .. landing).
_Found = tuple[int, int, float, float, tuple[Point, ...]]


class _StopSearch:
    """The stop search of one sub-area: the candidates, what each costs, and the exact check of a pair.

    Built once per sub-area (:meth:`build`); :meth:`run` examines pairs best-first by the
    paper's objective. Candidates are indexed 0..m-1 (``cand`` holds their node ids).
    """

    def __init__(self, graph: RoadGraph, flights: list[_Flight], fleet: Fleet, car: CarSpec, *, radius: float,
                 cand: np.ndarray, w_node: int, hull, band: np.ndarray, departure_samples: int) -> None:
        self.graph, self.flights, self.fleet, self.car = graph, flights, fleet, car
        self.radius = radius
        self.cand = cand
        self.w_node = w_node
        self.hull = hull
        self.band = band
        self.departure_samples = departure_samples
        self.sub = graph.matrix[band][:, band].tocsr()
        self.cand_local = np.searchsorted(band, cand)
        cxy = self.cxy = graph.xy[cand]
        m = self.m = len(cand)
        # Per candidate and flight: car legs, objective terms, parked-spell exit distances.
        nf = self.nf = len(flights)
        a = self.a = np.empty((m, nf))  # take-off leg, T -> inner[0]
        b = self.b = np.empty((m, nf))  # landing leg, inner[-1] -> L
        self.fa = np.zeros(m)
        self.gb = np.zeros(m)
        self.exit_t = np.empty((m, nf))  # distance flown when leaving disc(T, radius), inf: not before inner[-1]
        self.back_l = np.empty((m, nf))  # distance before landing when last outside disc(L, radius), likewise
        self.inner_len = np.array([f.arc[-1] for f in flights])
        self.fixed = np.array([f.fixed_m for f in flights])
        for k, f in enumerate(flights):
            a[:, k] = np.hypot(*(cxy - f.inner[0]).T)
            b[:, k] = np.hypot(*(cxy - f.inner[-1]).T)
            self.fa += np.sum((cxy - f.entry) ** 2, axis=1)
            self.gb += np.sum((cxy - f.exit) ** 2, axis=1)
            self.exit_t[:, k] = _first_exit(cxy, f.inner, f.arc, radius)
            rev = f.inner[::-1]
            self.back_l[:, k] = _first_exit(cxy, rev, self.inner_len[k] - f.arc[::-1], radius)
        self.entry_xy = np.array([f.inner[0] for f in flights])
        self.exit_xy = np.array([f.inner[-1] for f in flights])
        self.battery_cap = fleet.flight_length + LENGTH_TOL
        self.max_drive = car.car_speed * fleet.flight_length / fleet.speed
        self._routes: dict[int, tuple[np.ndarray, np.ndarray]] = {}

    @classmethod
    def build(cls, graph: RoadGraph, flights: list[_Flight], fleet: Fleet, car: CarSpec, *, radius: float,
              witness: Point | None, component: int | None, departure_samples: int, sid: int,
              progress: Progress | None) -> _StopSearch:
        """Candidates: parking nodes within radio range of the flown paths (and the witness's node);
        the band of roads the car may drive on: within 2R of them (farther, no UAV can be in range).

        Raises
        ------
        RoadError : no candidate.
        """
        pts = np.vstack([f.inner for f in flights])
        hull = shapely.MultiPoint(pts).convex_hull
        centre = np.asarray(hull.centroid.coords[0])
        reach = float(np.max(np.hypot(*(pts - centre).T)))
        near = graph.nodes_within(tuple(centre), reach + radius, parking_only=True, component=component)
        d_near = shapely.distance(hull, shapely.points(graph.xy[near])) if len(near) else np.zeros(0)
        cand = near[d_near <= radius]
        # The witness (car parked throughout) can only hold if every flown point is within
        # range of it, so one farther than that from the hull is no candidate.
        w_node = -1
        if witness is not None:
            wn, wd = graph.snap([witness], parking_only=True, component=component)
            w_node = int(wn[0])
            if progress is not None and w_node >= 0 and wd[0] > 1.0:
                progress.warn(coded(
                    "CAR_WITNESS_MOVED", "sub-area {sid}: the partition's car stop is {d:,.0f} m from the nearest "
                    "place the car may park on the depot's roads; that place was checked instead.", sid=sid,
                    d=float(wd[0])))
            if w_node >= 0 and shapely.distance(hull, shapely.Point(graph.point(w_node))) > radius:
                w_node = -1
            if w_node >= 0 and w_node not in set(cand.tolist()):
                cand = np.sort(np.append(cand, w_node))
        if not len(cand):
            raise _no_stop_error(graph, sid, hull, radius, component)
        band = graph.nodes_within(tuple(centre), reach + 2 * radius, parking_only=False, component=component)
        band = band[shapely.distance(hull, shapely.points(graph.xy[band])) <= 2 * radius]
        band = np.union1d(band, cand)
        search = cls(graph, flights, fleet, car, radius=radius, cand=cand, w_node=w_node, hull=hull, band=band,
                     departure_samples=departure_samples)
        check_canceled(progress)
        return search

    def routes_from(self, i: int) -> tuple[np.ndarray, np.ndarray]:
        """Road distances and predecessors from take-off candidate ``i`` within the band (cached)."""
        if i not in self._routes:
            dist, pred = dijkstra(self.sub, indices=int(self.cand_local[i]), return_predecessors=True,
                                  limit=self.max_drive)
            self._routes[i] = (dist, pred)
        return self._routes[i]

    def window(self, i: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """For take-off candidate i and every landing candidate: ok mask, departure window, drive."""
        m, nf, a, b, radius = self.m, self.nf, self.a, self.b, self.radius
        cxy, inner_len, v = self.cxy, self.inner_len, self.fleet.speed
        dist, _ = self.routes_from(i)
        drive_m = dist[self.cand_local]
        drive_s = drive_m / self.car.car_speed
        length = a[i][None, :] + inner_len[None, :] + b  # (m, nf) flown polyline
        fl = self.fleet
        ok = np.all(fl.leg_m(a[i][None, :]) + self.fixed[None, :] + fl.leg_m(b) <= self.battery_cap, axis=1)
        ok &= np.isfinite(drive_m)
        # Leaving disc(T): on the inner path, or else on the last leg towards L.
        ex = np.broadcast_to(self.exit_t[i][None, :], (m, nf)).copy()
        todo = ~np.isfinite(ex)
        if todo.any():
            sig = _circle_exit(self.exit_xy[None, :, :], cxy[:, None, :], cxy[i][None, None, :], radius)
            ex = np.where(todo, a[i][None, :] + inner_len[None, :] + sig, ex)
        # Last outside disc(L), counted back from the landing: inner path, or the first leg.
        bk = self.back_l.copy()
        todo = ~np.isfinite(bk)
        if todo.any():
            sig = _circle_exit(self.entry_xy[None, :, :], cxy[i][None, None, :], cxy[:, None, :], radius)
            bk = np.where(todo, b + inner_len[None, :] + sig, bk)
        dur = length / v
        t_exit = np.min(ex, axis=1) / v
        t_last_in = np.max(np.where(np.isfinite(bk), dur - bk / v, 0.0), axis=1)
        lo = np.maximum(0.0, t_last_in - drive_s)
        hi = np.minimum(t_exit, np.min(dur, axis=1) - drive_s)
        ok &= hi >= lo - TIME_TOL
        return ok, lo, np.maximum(hi, lo), drive_m

    def exact(self, i: int, j: int, lo: float, hi: float) -> tuple[float, float, tuple[Point, ...], list[Sortie]]:
        """Worst UAV-car distance for stops (i, j), best departure time, road path, sorties."""
        graph, fleet = self.graph, self.fleet
        tp, lp = graph.point(int(self.cand[i])), graph.point(int(self.cand[j]))
        sorties = [_sortie_at(f.sortie, tp, lp) for f in self.flights]
        try:
            if any(fleet.sortie_problems(s) for s in sorties):
                return math.inf, 0.0, (), sorties
        except InfeasibleError:  # the NO_FLY areas close the way between a stop and the trails
            return math.inf, 0.0, (), sorties
        if i == j:
            path: tuple[Point, ...] = (tp,)
            deps = [lo]
        else:
            _, pred = self.routes_from(i)
            loc = path_from_predecessors(pred, int(self.cand_local[i]), int(self.cand_local[j]))
            path = graph.coords_of(self.band[loc])
            deps = (sorted(set(np.linspace(lo, hi, max(1, self.departure_samples)).tolist())) if hi > lo
                    else [lo])
        trajs = [sortie_trajectory(s, fleet) for s in sorties]
        best = (math.inf, lo)
        end = max(tr.end for tr in trajs)
        for dep in deps:
            ctr = car_trajectory(tp, path, depart_s=dep, car_speed=self.car.car_speed, t0=0.0, t_end=end)
            worst = max(max_separation(tr, ctr, tr.start, tr.end)[0] for tr in trajs)
            if worst < best[0]:
                best = (worst, dep)
        return best[0], best[1], path, sorties

    def run(self, max_checks: int, progress: Progress | None
            ) -> tuple[_Found | None, _Found | None, float, int, float]:
        """The witness first (its objective bounds the search), then pairs best-first by objective.

        Returns the first feasible pair (None if none within ``max_checks``), the witness's
        result (None when it fails), its objective, the pairs checked and the smallest worst
        distance among failed pairs.
        """
        fa, gb, m, radius = self.fa, self.gb, self.m, self.radius
        checks = 0
        w_obj = math.nan
        w_result = None
        best_fail = (math.inf, -1, -1)
        if self.w_node >= 0:
            wi = int(np.searchsorted(self.cand, self.w_node))
            w_obj = float(fa[wi] + gb[wi])
            ok, lo, hi, _ = self.window(wi)
            worst, dep, path, _ = self.exact(wi, wi, float(lo[wi]), float(hi[wi]))
            checks += 1
            if worst <= radius + LENGTH_TOL:
                w_result = (wi, wi, worst, dep, path)
            else:
                best_fail = (worst, wi, wi)

        order_l = np.lexsort((np.arange(m), gb))
        g_min = float(gb[order_l[0]])
        heap: list[tuple[float, int, int]] = [(float(fa[i] + g_min), int(i), -1) for i in range(m)]
        heapq.heapify(heap)
        expanded: dict[int, tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]] = {}
        found = None
        bound = float(w_obj) if w_result is not None else math.inf
        while heap and checks < max_checks:
            key, i, pos = heapq.heappop(heap)
            if key > bound + 1e-9:
                break
            if pos < 0:
                ok, lo, hi, drive_m = self.window(i)
                js = np.flatnonzero(ok)
                js = js[np.lexsort((js, drive_m[js], gb[js]))]
                expanded[i] = (js, lo, hi, drive_m)
                if len(js):
                    heapq.heappush(heap, (float(fa[i] + gb[js[0]]), i, 0))
                continue
            js, lo, hi, drive_m = expanded[i]
            j = int(js[pos])
            if w_result is not None and i == w_result[0] and j == w_result[1]:
                found = w_result
                break
            worst, dep, path, _ = self.exact(i, j, float(lo[j]), float(hi[j]))
            checks += 1
            if checks % 50 == 0:
                check_canceled(progress)
            if worst <= radius + LENGTH_TOL:
                found = (i, j, worst, dep, path)
                break
            if worst < best_fail[0]:
                best_fail = (worst, i, j)
            if pos + 1 < len(js):
                heapq.heappush(heap, (float(fa[i] + gb[js[pos + 1]]), i, pos + 1))
        return found, w_result, w_obj, checks, best_fail[0]


def stops_near(
    graph: RoadGraph,
    plan: UavPlan,
    stops: SubAreaStops,
    fleet: Fleet,
    car: CarSpec,
    target: Point,
    *,
    move: str = "landing",
    component: int | None = None,
    tries: int = 6,
) -> list[SubAreaStops]:
    """Other stops for a sub-area, one of its two stops kept: with ``move="landing"`` the landing stop
    moves to the parking places nearest ``target`` (where the car goes next), with ``"takeoff"`` the
    take-off stop (to near where the car comes from). Only pairs that keep every sortie within its
    battery and every UAV in radio range of the car at every moment (the exact check
    :func:`choose_stops` applies) are returned, nearest first; at most ``tries`` are checked.
    ``plan``'s sorties may use any stops (they are replaced)."""
    flights = [_Flight.of(s, fleet) for s in plan.sorties if s.visits]
    if not flights:
        return []
    search = _StopSearch.build(graph, flights, fleet, car, radius=fleet.comm_radius, witness=None,
                               component=component, departure_samples=DEPARTURE_SAMPLES, sid=plan.subarea_id,
                               progress=None)
    keep = stops.takeoff.node if move == "landing" else stops.landing.node
    where = np.flatnonzero(search.cand == keep)
    if not len(where):
        return []
    fixed = int(where[0])
    near = np.argsort(np.hypot(*(search.cxy - np.asarray(target, dtype=float)).T), kind="stable")
    out = []
    if move == "landing":
        ok, lo, hi, _ = search.window(fixed)
    for m in near[:tries]:
        m = int(m)
        if int(search.cand[m]) == (stops.landing.node if move == "landing" else stops.takeoff.node):
            continue
        if move == "landing":
            i, j = fixed, m
        else:
            i, j = m, fixed
            ok, lo, hi, _ = search.window(i)
        if not ok[j]:
            continue
        worst, dep, path, _ = search.exact(i, j, float(lo[j]), float(hi[j]))
        if worst > fleet.comm_radius + LENGTH_TOL:
            continue
        ti, lj = int(search.cand[i]), int(search.cand[j])
        out.append(replace(stops, takeoff=Stop(plan.subarea_id, "takeoff", graph.point(ti), ti),
                           landing=Stop(plan.subarea_id, "landing", graph.point(lj), lj),
                           depart_after_s=float(dep), drive_m=polyline_length(path), drive_coords=tuple(path),
                           objective=float(search.fa[i] + search.gb[j]), worst_separation_m=float(worst),
                           from_witness=False))
    return out


def _nearest_parking(graph: RoadGraph, hull, component: int | None) -> tuple[float, int]:
    idx = np.flatnonzero(graph.parking & ((graph.component == component) if component is not None else True))
    if not len(idx):
        return math.inf, -1
    d = shapely.distance(hull, shapely.points(graph.xy[idx]))
    k = int(np.argmin(d))
    return float(d[k]), int(idx[k])


def _no_stop_error(graph: RoadGraph, sid: int, hull, radius: float, component: int | None) -> RoadError:
    d_here, _ = _nearest_parking(graph, hull, component)
    if component is not None:
        d_any, n_any = _nearest_parking(graph, hull, None)
        if d_any <= radius:
            c = int(graph.component[n_any])
            return _NotInComponentError(sid, coded(
                "CAR_ROADS_APART", "sub-area {sid}: its roads ({km:.1f} km, nearest {d:,.0f} m away) are not "
                "connected to the depot's road network", sid=sid, km=graph.component_length[c] / 1000, d=d_any))
    where = coded("CAR_NO_PARKING_ROAD", "no road the car may park on") if not math.isfinite(d_here) else coded(
        "CAR_NEAREST_PARKING", "the nearest road the car may park on is {d:,.0f} m from where the UAVs fly", d=d_here)
    return RoadError.coded(
        "CAR_NO_STOP", "sub-area {sid}: {where}, beyond the {radius:,.0f} m radio range. Add the farm track that "
        "serves it to ROADS, or raise COMM_RADIUS if your radios reach farther.", sid=sid, where=where, radius=radius)


def _no_feasible_error(
    graph: RoadGraph, sid: int, hull, radius: float, component: int | None, m: int, checks: int,
    best: float, fleet: Fleet,
) -> RoadError:
    d_here, _ = _nearest_parking(graph, hull, component)
    closest = coded("CAR_CLOSEST_PAIR", "; the closest pair leaves a UAV {d:,.0f} m from the car", d=best) \
        if math.isfinite(best) else coded(
            "CAR_NO_PAIR", "; no pair lets every battery last (the car legs make a sortie longer than {battery:,.0f} "
            "m) or lets the car reach the landing stop before the first landing", battery=fleet.flight_length)
    return RoadError.coded(
        "CAR_NO_FEASIBLE_STOPS", "sub-area {sid}: no road stops keep every UAV within the {radius:,.0f} m radio "
        "range: {m} parking spot{spots} within range of the sub-area (nearest {d:,.0f} m away), {checks} "
        "pair{pairs} checked{closest}. Re-plan the sub-area smaller, add roads to ROADS, or raise COMM_RADIUS if "
        "your radios reach farther.", sid=sid, radius=radius, m=m, spots="s" if m != 1 else "", d=d_here,
        checks=checks, pairs="s" if checks != 1 else "", closest=closest)


@dataclass(frozen=True)
class _StopsChunk:
    """Some sub-areas' stop searches, for one worker (picklable)."""

    graph: RoadGraph
    plans: tuple[UavPlan, ...]
    fleet: Fleet
    car: CarSpec
    witnesses: tuple[Point | None, ...]
    component: int
    max_checks: int
    radio_margin: float


def _stops_chunk(task: _StopsChunk) -> list[tuple[object, tuple[str, ...]]]:
    """:func:`choose_stops` of each plan of a chunk in a worker, with the warnings it gave; a planning
    error is returned in its place, so the caller raises the first in sub-area order (top-level:
    workers import it)."""
    from .errors import PlanningError
    from .progress import NullProgress

    out: list[tuple[object, tuple[str, ...]]] = []
    for plan, w in zip(task.plans, task.witnesses):
        rec = NullProgress()
        try:
            got: object = choose_stops(task.graph, plan, task.fleet, task.car, witness=w, component=task.component,
                                       max_checks=task.max_checks, radio_margin=task.radio_margin, progress=rec)
        except _NotInComponentError as e:
            got = _Unreachable(e.subarea_id, e.text)
        except PlanningError as e:
            got = e
        out.append((got, tuple(rec.warnings)))
    return out


@dataclass(frozen=True)
class _Unreachable:
    """A worker's :class:`_NotInComponentError`, as data."""

    subarea_id: int
    text: Text


def choose_all_stops(
    graph: RoadGraph,
    plans: Sequence[UavPlan],
    fleet: Fleet,
    car: CarSpec,
    *,
    depot: Point,
    witnesses: Mapping[int, Point] | None = None,
    max_checks: int = MAX_CHECKS,
    radio_margin: float = 0.0,
    progress: Progress | None = None,
    workers=None,
) -> dict[int, SubAreaStops]:
    """Stops for every sub-area, all on the depot's piece of the road network.

    ``witnesses`` maps sub-area id to the partition's stop; the other options are those of
    :func:`choose_stops`. ``workers`` (an open :class:`parallel.WorkerPool`) searches the sub-areas'
    stops side by side; the stops are the same.

    Raises
    ------
    RoadError
        Naming every sub-area the car cannot reach from the depot, or the first sub-area
        with no stop in radio range.
    """
    dnode, _ = graph.snap([depot])
    comp = int(graph.component[int(dnode[0])])
    out: dict[int, SubAreaStops] = {}
    unreachable: list[Text] = []
    n = max(len(plans), 1)
    if workers is not None and workers.size > 1 and len(plans) > 1:
        # in chunks, one per worker (the road graph is sent once per chunk); each sub-area's stops
        # depend on its plan alone, so the result is the same as here
        tasks = [_StopsChunk(graph, tuple(plans[a:b]), fleet, car, tuple((witnesses or {}).get(p.subarea_id)
                                                                         for p in plans[a:b]), comp, max_checks,
                             radio_margin) for a, b in chunk_cuts(len(plans), workers.size)]
        got = [r for chunk in workers.map(_stops_chunk, tasks, progress) for r in chunk]
    else:
        got = None
    for k, plan in enumerate(plans):
        check_canceled(progress)
        w = (witnesses or {}).get(plan.subarea_id)
        try:
            if got is not None:
                res, warned = got[k]
                for m in warned:
                    if progress is not None:
                        progress.warn(m)
                if isinstance(res, _Unreachable):
                    raise _NotInComponentError(res.subarea_id, res.text)
                if isinstance(res, BaseException):
                    raise res
                out[plan.subarea_id] = res
            else:
                out[plan.subarea_id] = choose_stops(
                    graph, plan, fleet, car, witness=w, component=comp, max_checks=max_checks,
                    radio_margin=radio_margin,
                    progress=SubProgress(progress, k / n, (k + 1) / n) if progress is not None else None,
                )
        except _NotInComponentError as e:
            unreachable.append(e.text)
        if progress is not None:
            progress.set_fraction((k + 1) / n)
    if unreachable:
        raise RoadError.coded(
            "CAR_UNREACHABLE", "The car cannot reach every sub-area from the depot: {which} (the depot's network is "
            "{km:.1f} km). Join the pieces in ROADS (a missing link, or tracks drawn without a shared vertex: snap "
            "them or node the layer at crossings), or move the depot.", which=joined("; ", unreachable),
            km=graph.component_length[comp] / 1000)
    return out


def apply_stops(plan: UavPlan, stops: SubAreaStops) -> UavPlan:
    """The plan with every sortie taking off at ``stops.takeoff`` and landing at ``stops.landing``."""
    if plan.subarea_id != stops.subarea_id:
        raise ValueError(f"stops of sub-area {stops.subarea_id} given for sub-area {plan.subarea_id}")
    tp, lp = stops.takeoff.point, stops.landing.point
    stats = dict(plan.stats)
    stats.update(car_objective_m2=stops.objective, car_drive_m=stops.drive_m,
                 car_depart_after_s=stops.depart_after_s, car_worst_separation_m=stops.worst_separation_m)
    return UavPlan(plan.subarea_id, tuple(_sortie_at(s, tp, lp) for s in plan.sorties), stats)


# ---------------------------------------------------------------------- the tour


def _solve_atsp(
    cost: np.ndarray, *, time_limit_s: float, solution_limit: int, progress: Progress | None
) -> tuple[list[int], str]:
    """Order of nodes 1..n from and back to node 0 minimising the asymmetric ``cost``."""
    from ortools.constraint_solver import pywrapcp, routing_enums_pb2

    n = cost.shape[0]
    manager = pywrapcp.RoutingIndexManager(n, 1, 0)
    routing = pywrapcp.RoutingModel(manager)
    routing.SetArcCostEvaluatorOfAllVehicles(routing.RegisterTransitMatrix(cost.astype(np.int64).tolist()))
    params = pywrapcp.DefaultRoutingSearchParameters()
    params.first_solution_strategy = routing_enums_pb2.FirstSolutionStrategy.PATH_CHEAPEST_ARC
    params.local_search_metaheuristic = routing_enums_pb2.LocalSearchMetaheuristic.GUIDED_LOCAL_SEARCH
    params.solution_limit = int(solution_limit)
    params.time_limit.FromMilliseconds(int(max(time_limit_s, 0.01) * 1000))
    if progress is not None:
        def on_solution() -> None:
            if progress.canceled():
                routing.solver().FinishCurrentSearch()
        routing.AddAtSolutionCallback(on_solution)
    sol = routing.SolveWithParameters(params)
    check_canceled(progress)
    rm = pywrapcp.RoutingModel
    status = {
        rm.ROUTING_SUCCESS: "solved (search limit reached)",
        rm.ROUTING_OPTIMAL: "optimal",
        rm.ROUTING_PARTIAL_SUCCESS_LOCAL_OPTIMUM_NOT_REACHED: "time limit",
        rm.ROUTING_FAIL_TIMEOUT: "time limit, no solution",
    }.get(routing.status(), f"status {routing.status()}")
    if sol is None:
        raise RoadError.coded("CAR_NO_TOUR", "OR-Tools found no car tour ({status}).", status=status)
    order = []
    idx = routing.Start(0)
    idx = sol.Value(routing.NextVar(idx))
    while not routing.IsEnd(idx):
        order.append(manager.IndexToNode(idx))
        idx = sol.Value(routing.NextVar(idx))
    return order, status


def plan_car_tour(
    graph: RoadGraph,
    stops: Sequence[SubAreaStops],
    depot: Point,
    *,
    time_limit_s: float = 10.0,
    solution_limit: int | None = None,
    progress: Progress | None = None,
    end: Point | None = None,
    order: Sequence[int] | None = None,
) -> CarTour:
    """The car's tour from ``depot`` through every sub-area and back (paper's ATSP).

    ``order`` (sub-area ids): drive them in this order instead of solving the ATSP (the legs are
    the same shortest road paths).

    Parameters
    ----------
    stops : the sub-areas' stops (from :func:`choose_all_stops`).
    depot : where the car starts and ends; snapped to the nearest road node.
    end : where the car ends instead, when it is not where it starts (a replanned mission: the car
        starts where it stands and ends at the depot); snapped to the nearest road node. The tour is
        then the shortest path from ``depot`` through every sub-area to ``end``.
    time_limit_s : a safety cap on the OR-Tools search.
    solution_limit : guided local search stops after this many solutions (default 20·n
        + 100, where the search had converged on random 20- and 50-sub-area tours), so the
        same inputs give the same tour whatever the machine's speed, unless the time cap is
        reached first (the status then says "time limit").

    Raises
    ------
    RoadError
        A sub-area the car cannot reach from the depot.
    """
    t0 = time.perf_counter()
    stops = list(stops)
    n = len(stops)
    dn, dd = graph.snap([depot])
    dnode = int(dn[0])
    check_reachable(graph, dnode, {s.subarea_id: (s.takeoff.node, s.landing.node) for s in stops})
    enode = dnode
    if end is not None:
        enode = int(graph.snap([end])[0][0])
        if int(graph.component[enode]) != int(graph.component[dnode]):
            raise RoadError.coded("CAR_END_UNREACHABLE", "The car cannot drive from where it starts to where the tour "
                                  "ends: the two are on pieces of the road network that are not connected. Join the "
                                  "pieces in ROADS.")
    sources = [dnode] + [s.landing.node for s in stops]
    dist, pred = graph.dijkstra(sources)
    targets = [enode] + [s.takeoff.node for s in stops]
    d = dist[:, targets]  # d[i, j]: from source i (0 depot, i landing of stop i-1) to target j
    np.fill_diagonal(d, 0.0)
    cost = np.ceil(d).astype(np.int64)
    check_canceled(progress)
    if order is not None:
        at = {s.subarea_id: k + 1 for k, s in enumerate(stops)}
        order, status = [at[sid] for sid in order], "given"
    elif n <= 1:
        order, status = list(range(1, n + 1)), "trivial"
    else:
        lim = solution_limit if solution_limit is not None else 20 * n + 100
        order, status = _solve_atsp(cost, time_limit_s=time_limit_s, solution_limit=lim, progress=progress)
    seq = [0] + order + [0]
    legs = []
    for a, b in zip(seq[:-1], seq[1:]):
        src = sources[a]
        dst = targets[b]
        nodes = path_from_predecessors(pred[a], src, dst)
        legs.append(CarLeg(
            None if a == 0 else stops[a - 1].subarea_id,
            None if b == 0 else stops[b - 1].subarea_id,
            float(dist[a, dst]),
            graph.coords_of(nodes),
        ))
    if progress is not None:
        progress.set_fraction(1.0)
    return CarTour(
        order=tuple(stops[k - 1].subarea_id for k in order),
        legs=tuple(legs),
        depot_node=dnode,
        depot_point=graph.point(dnode),
        depot_snap_m=float(dd[0]),
        between_m=float(sum(leg.length for leg in legs)),
        within_m=float(sum(s.drive_m for s in stops)),
        cost=cost,
        solver_s=time.perf_counter() - t0,
        status=status,
    )
