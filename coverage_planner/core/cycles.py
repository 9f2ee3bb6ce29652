"""Battery cycles that span sub-areas (CYCLE=needed), and the mission's bound T* with its gap.

The paper flies one sub-area per battery cycle: the fleet lands and is serviced at every
sub-area, however little of its tanks and batteries the sub-area used. With ``CYCLE=needed``
neighbouring sub-areas of the car's tour are flown in one cycle whenever the fleet can: each
UAV flies its sortie of the first sub-area and then, without landing, its sortie of the next,
while the car drives from the first sub-area's take-off stop to a landing stop by the next one.
The sub-areas are still what the radio range and the car's stops made them; only the swap
between them goes.

A join is kept only when all of this holds, checked by the stages' own rules:

- every joined sortie keeps within one tank and one battery (:meth:`Fleet.sortie_problems`,
  the plan checker's rule, flight to and from the car included);
- the car stage finds take-off and landing stops, on roads, from which the car keeps every UAV
  within radio range at every moment while it drives between them
  (:func:`coverage_planner.core.car.choose_stops`, the same search and exact check the
  sub-areas' stops pass);
- the joined cycle is over sooner than the two cycles with the swap and the drive between them.

When the whole mission with the joined cycles is not quicker than the paper's (the car's tour
is planned again over the cycles), the paper's plan is kept: ``needed`` is never slower than
``subarea``. The plan checker then checks the result as it checks every plan.

How it works and what it measured: ``docs/cycles.md``.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, replace
from typing import Mapping, Sequence

import numpy as np
import shapely

from .errors import InfeasibleError, InputError, RoadError, coded
from .model import CYCLES, DEFAULT_CYCLE, CarSpec, Fleet, MissionSettings, Point, Sortie, SubArea, SubAreaStops, UavPlan
from .parallel import chunk_cuts
from .progress import Progress, SubProgress, check_canceled

__all__ = ["CYCLES", "DEFAULT_CYCLE", "Cycles", "MissionBound", "check_cycle", "describe", "join_cycles",
           "joined_refine", "mission_bound", "paper_cycles"]

#: Exact radio checks a join's stop search may spend (the sub-areas' own search may spend 3,000).
JOIN_MAX_CHECKS = 60


def check_cycle(value: str) -> str:
    """The CYCLE value, or an error naming the choices."""
    v = str(value).strip().lower()
    if v not in CYCLES:
        raise InputError.coded("CYCLE_UNKNOWN", "CYCLE must be one of {choices}; got {value!r}.",
                               choices=", ".join(CYCLES), value=value)
    return v


# ---------------------------------------------------------------------- the bound and the gap


@dataclass(frozen=True)
class MissionBound:
    """T* and what the mission's time above it is made of (s).

    ``bound_s`` = spraying / K + (⌈S / (K·C)⌉ − 1) · SERVICE_TIME, where S is the spray length
    of the plan's trails, C what one sortie may spray (the tank, or the battery when it binds
    sooner: :meth:`Fleet.spray_length`), and spraying the seconds the UAVs spend spraying (S/v
    at the paper's constant speed; under the corner model the sprayed pieces as the timeline
    flies them). The gap, mission − T*, is exactly the sum of

    - ``swaps_s``: services beyond the fewest the tanks need, (cycles − ⌈S/(K·C)⌉) · SERVICE_TIME;
    - ``car_alone_s``: the car driving while no UAV is in the air (depot to the first stop,
      between cycles, back to the depot);
    - ``transit_s``: the UAVs' flight that does not spray (take-off, between trails, landing),
      per UAV (sum / K);
    - ``waiting_s``: UAV time in a cycle spent on the car (landed early, or never taking off),
      per UAV: K · the cycle's span minus the flight time of its sorties, summed, / K.
    """

    bound_s: float
    mission_s: float
    spray_s: float  # seconds of spraying over the whole fleet, / K
    cycles: int
    min_cycles: int
    swaps_s: float
    car_alone_s: float
    transit_s: float
    waiting_s: float

    @property
    def ratio(self) -> float:
        return self.mission_s / self.bound_s if self.bound_s > 0 else math.nan

    @property
    def gap_s(self) -> float:
        return self.mission_s - self.bound_s


def mission_bound(timeline, fleet: Fleet, car: CarSpec, spray_m: float) -> MissionBound:
    """T* of a timed mission (:class:`timeline.MissionTimeline`) and its gap, as :class:`MissionBound`."""
    k = max(fleet.num_uavs, 1)
    service = car.service_time * 60.0
    spray_total = 0.0
    flight_total = 0.0
    for ts in timeline.sorties:
        t = np.asarray(ts.times, dtype=float)
        if len(t) < 2:
            continue
        dt = np.diff(t)
        flight_total += float(t[-1] - t[0])
        spray_total += float(np.sum(dt[np.asarray(ts.spraying[:-1], dtype=bool)]))
    spray_s = spray_total / k
    cap = fleet.spray_length
    min_cycles = max(1, math.ceil(spray_m / (k * cap) - 1e-9)) if spray_m > 0 else 0
    bound = spray_s + max(min_cycles - 1, 0) * service
    cycles = len(timeline.subareas)
    swaps = (cycles - min_cycles) * service
    waiting = 0.0
    by_sid: dict[int, float] = {}
    for ts in timeline.sorties:
        by_sid[ts.subarea_id] = by_sid.get(ts.subarea_id, 0.0) + (ts.times[-1] - ts.times[0])
    for sa in timeline.subareas:
        span = max(sa.last_landing_s, sa.car_at_landing_s) - sa.car_arrive_s
        waiting += k * span - by_sid.get(sa.subarea_id, 0.0)
    waiting /= k
    transit = (flight_total - spray_total) / k
    mission = float(timeline.mission_s)
    # Every second of the mission is a cycle's span, a service or a drive with the fleet on the car:
    # the drives are what is left between one cycle's end (its service's) and the next's take-off.
    car_alone, prev = 0.0, 0.0
    for sa in timeline.subareas:
        car_alone += sa.car_arrive_s - prev
        prev = sa.service_end_s
    car_alone += mission - prev
    return MissionBound(bound, mission, spray_s, cycles, min_cycles, swaps, car_alone, transit, waiting)


# ---------------------------------------------------------------------- joining cycles


@dataclass(frozen=True)
class Cycles:
    """The battery cycles a mission flies: partition sub-area ids per cycle, in the tour's order."""

    groups: tuple[tuple[int, ...], ...]  # a sub-area two cycles share is in both
    mode: str  # "needed" | "subarea"
    subareas: int = 0  # the partition's sub-areas
    tried: int = 0  # joins examined
    kept_paper: bool = False  # joins were found but the whole mission was not quicker: the paper's plan kept
    moved_stops: int = 0  # stops moved towards the next cycle or from the last
    seconds: float = 0.0

    @property
    def joined(self) -> int:
        """Swaps saved: the partition's sub-areas less the cycles."""
        return self.subareas - len(self.groups)


def _span_s(plan: UavPlan, st: SubAreaStops, fleet: Fleet, car: CarSpec) -> float:
    """Take-off to the end of the cycle: the last landing or the car's arrival at the landing stop."""
    from .timeline import uav_times

    end = st.depart_after_s + st.drive_m / car.car_speed
    for s in plan.sorties:
        if s.visits:
            coords = [p for p, _ in fleet.flight_path(s)]
            end = max(end, float(uav_times(coords, fleet)[-1]))
    return end


def _flown_or_inf(fleet: Fleet, s: Sortie) -> float:
    """The sortie's flown length; infinite when the NO_FLY areas close one of its legs."""
    if not s.visits:
        return 0.0
    try:
        return fleet.flown_length(s)
    except InfeasibleError:
        return math.inf


def _pairings(a: Sequence[Sortie], b: Sequence[Sortie], fleet: Fleet) -> list[list[tuple[int, int]]]:
    """Ways to give each UAV's first-part sortie ``a[i]`` a second part ``b[j]``: the longest first
    part with the shortest second (levels the cycle), and the nearest second part (least transit)."""
    from scipy.optimize import linear_sum_assignment

    n = max(len(a), len(b))
    la = [_flown_or_inf(fleet, s) for s in a] + [0.0] * (n - len(a))
    lb = [_flown_or_inf(fleet, s) for s in b] + [0.0] * (n - len(b))
    ia = sorted(range(n), key=lambda i: (-la[i], i))
    ib = sorted(range(n), key=lambda j: (lb[j], j))
    out = [sorted(zip(ia, ib))]
    cost = np.zeros((n, n))
    for i in range(n):
        for j in range(n):
            if i < len(a) and j < len(b) and a[i].visits and b[j].visits:
                cost[i, j] = math.dist(a[i].visits[-1].exit, b[j].visits[0].entry)
    r, c = linear_sum_assignment(cost)
    near = sorted(zip(r.tolist(), c.tolist()))
    if near != out[0]:
        out.append(near)
    return out


def _joined_sorties(a: Sequence[Sortie], b: Sequence[Sortie], pairing: Sequence[tuple[int, int]], sid: int,
                    takeoff: Point, landing: Point) -> list[Sortie]:
    out = []
    for i, j in pairing:
        sa = a[i] if i < len(a) else None
        sb = b[j] if j < len(b) else None
        visits = (sa.visits if sa else ()) + (sb.visits if sb else ())
        uav = sa.uav if sa else (sb.uav if sb else i + 1)
        if visits:  # a UAV with nothing to fly stays on the car
            out.append(Sortie(sid, uav, takeoff, landing, tuple(visits)))
    uavs = sorted(s.uav for s in out)
    if len(set(uavs)) != len(uavs):  # UAV numbers must stay distinct: number them by first part
        out = [replace(s, uav=k + 1) for k, s in enumerate(out)]
    return sorted(out, key=lambda s: s.uav)


def _closed_is_infeasible(fn):
    """A join, spill or stop move whose new leg the NO_FLY areas close (the leg search raises
    InfeasibleError) is one that cannot be flown: the function gives None, as for any infeasible one."""
    import functools

    @functools.wraps(fn)
    def wrapper(*args, **kw):
        try:
            return fn(*args, **kw)
        except InfeasibleError:
            return None
    return wrapper


@_closed_is_infeasible
def _try_join(graph, cur_plan: UavPlan, cur_st: SubAreaStops, nxt_plan: UavPlan, nxt_st: SubAreaStops,
              fleet: Fleet, car: CarSpec, comp: int, between_m: float) -> tuple[UavPlan, SubAreaStops] | None:
    """``cur`` and ``nxt`` flown as one cycle, or None when that is not feasible or not quicker."""
    sid = cur_plan.subarea_id
    sep = (_span_s(cur_plan, cur_st, fleet, car) + car.service_time * 60.0 + between_m / car.car_speed
           + _span_s(nxt_plan, nxt_st, fleet, car))
    best = None
    for pairing in _pairings(cur_plan.sorties, nxt_plan.sorties, fleet):
        sorties = _joined_sorties(cur_plan.sorties, nxt_plan.sorties, pairing, sid, cur_st.takeoff.point,
                                  nxt_st.landing.point)
        if any(s.spray_length > fleet.spray_length + 1e-6 for s in sorties):
            continue  # the tanks do not hold both parts so paired
        # A quick necessary test before the stop search: the part between the first entry and the
        # last exit must fit the battery alone.
        inner = [replace(s, takeoff=s.visits[0].entry, landing=s.visits[-1].exit) for s in sorties if s.visits]
        if any(fleet.flown_m(s) > fleet.flight_length + 1e-6 for s in inner):
            continue
        got = _stopped(graph, UavPlan(sid, tuple(sorties), dict(cur_plan.stats)), fleet, car, comp)
        if got is None:
            continue
        stopped, st = got
        span = _span_s(stopped, st, fleet, car)
        if span < sep - 1e-6 and (best is None or span < best[0]):
            best = (span, stopped, st)
    return None if best is None else (best[1], best[2])


def _relabel(plan: UavPlan, sid: int) -> UavPlan:
    return UavPlan(sid, tuple(replace(s, subarea_id=sid) for s in plan.sorties), plan.stats)


def _join(graph, cur, nxt, between_m: float, fleet: Fleet, car: CarSpec, comp: int):
    """:func:`_try_join` of two cycles (:class:`_Cycle`): the joined cycle, or None."""
    got = _try_join(graph, cur.plan, cur.st, _relabel(nxt.plan, cur.cid), nxt.st, fleet, car, comp, between_m)
    return None if got is None else _Cycle(cur.cid, got[0], got[1], cur.parts + nxt.parts)


@_closed_is_infeasible
def _stopped(graph, plan: UavPlan, fleet: Fleet, car: CarSpec, comp: int) -> tuple[UavPlan, SubAreaStops] | None:
    """The plan with stops the car stage finds for it (radio at every moment), or None."""
    from .car import apply_stops, choose_stops

    try:
        st = choose_stops(graph, plan, fleet, car, witness=None, component=comp, max_checks=JOIN_MAX_CHECKS)
    except (RoadError, InfeasibleError):
        return None
    stopped = apply_stops(plan, st)
    if any(fleet.sortie_problems(s) for s in stopped.sorties):
        return None
    return stopped, st


def _spills(cur_plan: UavPlan, cur_st: SubAreaStops, nxt_plan: UavPlan, nxt_st: SubAreaStops,
            fleet: Fleet) -> list[tuple[list[Sortie], list[Sortie]]]:
    """Each UAV flies on from its sortie of ``cur`` into the first trails of a sortie of ``nxt`` that its
    tank and battery still hold (the battery with the car legs to ``cur``'s take-off and ``nxt``'s
    landing stop): per pairing, (the joined sorties, the rest of ``nxt``'s sorties). No stop is searched."""
    sid, nid = cur_plan.subarea_id, nxt_plan.subarea_id
    tp, lp = cur_st.takeoff.point, nxt_st.landing.point
    out = []
    for pairing in _pairings(cur_plan.sorties, nxt_plan.sorties, fleet):
        merged, rest, moved = [], [], 0
        for i, j in pairing:
            a = cur_plan.sorties[i] if i < len(cur_plan.sorties) else None
            b = nxt_plan.sorties[j] if j < len(nxt_plan.sorties) else None
            av = a.visits if a else ()
            bv = b.visits if b else ()
            uav = a.uav if a else (b.uav if b else i + 1)
            take = 0
            room = fleet.spray_length - sum(v.spray_length for v in av)
            while take < len(bv) and bv[take].spray_length <= room + 1e-6:
                room -= bv[take].spray_length
                take += 1
            while take > 0 and not _fits(fleet, Sortie(sid, uav, tp, lp, tuple(av) + tuple(bv[:take]))):
                take -= 1
            moved += take
            if av or take:
                merged.append(Sortie(sid, uav, tp, lp, tuple(av) + tuple(bv[:take])))
            if b is not None and take < len(bv):  # a UAV with nothing left stays on the car
                rest.append(Sortie(nid, b.uav, nxt_st.takeoff.point, lp, tuple(bv[take:])))
        if not moved or not rest:
            continue
        if len({s.uav for s in merged}) != len(merged):
            merged = [replace(s, uav=k + 1) for k, s in enumerate(merged)]
        out.append((sorted(merged, key=lambda s: s.uav), sorted(rest, key=lambda s: s.uav)))
    return out


def _fits(fleet: Fleet, s: Sortie) -> bool:
    """Tank and battery hold the sortie (:meth:`Fleet.sortie_problems`); a leg the NO_FLY areas close
    does not fit."""
    try:
        return not fleet.sortie_problems(s)
    except InfeasibleError:
        return False


def _tanks_hold(a: Sequence[Sortie], b: Sequence[Sortie], fleet: Fleet) -> bool:
    """Whether some pairing of ``a``'s and ``b``'s sorties keeps every UAV within one tank."""
    cap = fleet.spray_length + 1e-6
    for pairing in _pairings(a, b, fleet):
        if all((a[i].spray_length if i < len(a) else 0.0) + (b[j].spray_length if j < len(b) else 0.0) <= cap
               for i, j in pairing):
            return True
    return False


def _signature(c) -> tuple:
    """What a cycle flies and from where: equal signatures, equal joins."""
    return (c.cid, tuple(c.parts), c.st.takeoff.node, c.st.landing.node,
            tuple((s.uav, tuple((v.trail_id, v.entry, v.exit) for v in s.visits)) for s in c.plan.sorties))


@dataclass
class _Cycle:
    cid: int
    plan: UavPlan  # with its stops' car legs
    st: SubAreaStops
    parts: list[int]  # the partition sub-areas it sprays in, in order


#: Sub-areas a chain of spills may reach before it must end in a whole join (a swap saved).
SPILL_DEPTH = 2


class _Walker:
    """The walk along the tour (:meth:`walk`), with the joins it tries."""

    def __init__(self, graph, order: Sequence[int], car_plan, fleet: Fleet, car: CarSpec, comp: int,
                 memo: dict | None = None) -> None:
        self.graph, self.order, self.car_plan = graph, list(order), car_plan
        self.fleet, self.car, self.comp = fleet, car, comp
        self.tried = 0
        self._near: dict[tuple[int, int, int], bool] = {}
        self.memo = memo if memo is not None else {}  # (what, cycle signature, sub-area) -> result, across walks

    def own(self, sid: int) -> _Cycle:
        return _Cycle(sid, self.car_plan.plans[sid], self.car_plan.stops[sid], [sid])

    def road_s(self, a: _Cycle, b: _Cycle) -> float:
        """The drive from where ``a`` lands to where ``b`` takes off (s)."""
        return float(self.graph.dijkstra([a.st.landing.node])[0][0, b.st.takeoff.node]) / self.car.car_speed

    def span(self, c: _Cycle) -> float:
        return _span_s(c.plan, c.st, self.fleet, self.car)

    def cost(self, cycles: Sequence[_Cycle]) -> float:
        """Take-off of the first to the end of the last: spans, services and the drives between."""
        service = self.car.service_time * 60.0
        return (sum(self.span(c) for c in cycles) + (len(cycles) - 1) * service
                + sum(self.road_s(a, b) for a, b in zip(cycles[:-1], cycles[1:])))

    def near(self, cur: _Cycle, sid: int) -> bool:
        """Whether ``cur``'s flight comes within twice the radio range of ``sid``'s: farther apart, a car
        between them cannot hold UAVs in both, and the join is not tried."""
        key = (cur.cid, len(cur.parts), sid)
        if key not in self._near:
            a = [p for s in cur.plan.sorties for v in s.visits for p in (v.entry, v.exit)]
            b = [p for s in self.car_plan.plans[sid].sorties for v in s.visits for p in (v.entry, v.exit)]
            if not a or not b:
                self._near[key] = False
            else:
                d = shapely.distance(shapely.MultiPoint(a).convex_hull, shapely.MultiPoint(b).convex_hull)
                self._near[key] = bool(d <= 2.0 * self.fleet.comm_radius)
        return self._near[key]

    def join(self, cur: _Cycle, sid: int) -> _Cycle | None:
        if not self.near(cur, sid):
            return None
        key = ("join", _signature(cur), sid)
        if key not in self.memo:
            nxt = self.own(sid)
            self.tried += 1
            self.memo[key] = _join(self.graph, cur, nxt, self.road_s(cur, nxt) * self.car.car_speed, self.fleet,
                                   self.car, self.comp)
        return self.memo[key]

    @_closed_is_infeasible
    def _could_chain(self, plan: UavPlan, st: SubAreaStops, k: int, depth: int) -> bool:
        """Whether the tanks alone let a chain from ``plan`` into ``order[k]`` end in a whole join (no
        stop is searched): the cheap test before :meth:`chain`."""
        if k + 1 >= len(self.order):
            return False
        nxt = self.own(self.order[k])
        after = self.car_plan.plans[self.order[k + 1]]
        for _, rest in _spills(plan, st, nxt.plan, nxt.st, self.fleet):
            if _tanks_hold(rest, after.sorties, self.fleet):
                return True
            if depth > 1 and self._could_chain(UavPlan(nxt.cid, tuple(rest)), nxt.st, k + 1, depth - 1):
                return True
        return False

    @_closed_is_infeasible
    def chain(self, cur: _Cycle, k: int, depth: int) -> tuple[list[_Cycle], _Cycle, int] | None:
        """``cur`` flies on into the first trails of ``order[k]``, whose rest flies on into the next
        sub-area and so on, until a rest joins a sub-area whole (within ``depth`` sub-areas): the
        cycles completed, the cycle still open, and the index of the next sub-area; None if no chain
        ends so."""
        if k + 1 >= len(self.order) or not self.near(cur, self.order[k]):
            return None
        if not self._could_chain(cur.plan, cur.st, k, depth):
            return None
        sid = self.order[k]
        nxt = self.own(sid)
        for merged_s, rest_s in _spills(cur.plan, cur.st, nxt.plan, nxt.st, self.fleet):
            self.tried += 1
            joined = _stopped(self.graph, UavPlan(cur.cid, tuple(merged_s), dict(cur.plan.stats)), self.fleet,
                              self.car, self.comp)
            if joined is None:
                continue
            left = _stopped(self.graph, UavPlan(sid, tuple(rest_s), dict(nxt.plan.stats)), self.fleet, self.car,
                            self.comp)
            if left is None:
                continue
            merged = _Cycle(cur.cid, joined[0], joined[1], cur.parts + [sid])
            rest = _Cycle(sid, left[0], left[1], [sid])
            whole = self.join(rest, self.order[k + 1])
            if whole is not None:
                return [merged], whole, k + 2
            if depth > 1:
                more = self.chain(rest, k + 1, depth - 1)
                if more is not None:
                    return [merged] + more[0], more[1], more[2]
        return None

    def walk(self, spill: bool, progress: Progress | None) -> list[_Cycle]:
        """The cycles along the tour: each sub-area joined whole to the cycle before it when the fleet
        can fly on and the two end sooner so; else, with ``spill``, a chain of spills that ends in a
        whole join (:meth:`chain`) when it is quicker than the cycles it replaces; else a cycle of its own."""
        order = self.order
        out: list[_Cycle] = []
        cur = self.own(order[0])
        k = 1
        while k < len(order):
            check_canceled(progress)
            sid = order[k]
            joined = self.join(cur, sid)
            if joined is not None:
                cur, k = joined, k + 1
                continue
            ch = self.chain(cur, k, SPILL_DEPTH) if spill else None
            if ch is not None:
                done, open_, nk = ch
                before = [cur] + [self.own(s) for s in order[k:nk]]
                if self.cost(done + [open_]) < self.cost(before) - 1.0:
                    out.extend(done)
                    cur, k = open_, nk
                    continue
            out.append(cur)
            cur, k = self.own(sid), k + 1
            if progress is not None:
                progress.set_fraction(k / len(order))
        out.append(cur)
        return out


@_closed_is_infeasible
def _better_stop(graph, mine: _Cycle, move: str, node: int, fleet: Fleet, car: CarSpec, comp: int) -> _Cycle | None:
    """``mine`` with its landing stop moved towards road node ``node`` (where the car goes next), or its
    take-off stop moved towards it (where the car comes from), when the car can get there while the
    UAVs still fly and the cycle with that drive then ends sooner; None otherwise."""
    from .car import apply_stops, stops_near

    def dist(a: int, b: Sequence[int]) -> np.ndarray:
        return graph.dijkstra([a])[0][0, list(b)]

    alts = stops_near(graph, mine.plan, mine.st, fleet, car, graph.point(node), move=move, component=comp)
    if not alts:
        return None
    if move == "landing":  # the cycle, then the drive from its landing to ``node``
        now = _span_s(mine.plan, mine.st, fleet, car) + dist(mine.st.landing.node, [node])[0] / car.car_speed
        ds = graph.dijkstra([a.landing.node for a in alts])[0][:, node]
    else:  # the drive from ``node`` to the take-off, then the cycle
        now = dist(node, [mine.st.takeoff.node])[0] / car.car_speed + _span_s(mine.plan, mine.st, fleet, car)
        ds = dist(node, [a.takeoff.node for a in alts])
    best = None
    for a, d in zip(alts, ds):
        plan = apply_stops(mine.plan, a)
        if any(fleet.sortie_problems(s) for s in plan.sorties):
            continue
        t = _span_s(plan, a, fleet, car) + d / car.car_speed
        if t < now - 1.0 and (best is None or t < best[0]):
            best = (t, _Cycle(mine.cid, plan, a, mine.parts))
    return None if best is None else best[1]


@dataclass(frozen=True)
class _Batch:
    """Stop moves or joins for one worker (picklable): the road graph goes once per batch."""

    graph: object
    fleet: Fleet
    car: CarSpec
    comp: int
    items: tuple  # ("move", cycle, "landing" | "takeoff", node) or ("join", cycle, cycle, between_m)


def _batch_task(task: _Batch) -> list:
    """The batch's moves (:func:`_better_stop`) and joins (:func:`_try_join`), in order (top-level:
    workers import it)."""
    out = []
    for item in task.items:
        if item[0] == "move":
            out.append(_better_stop(task.graph, item[1], item[2], item[3], task.fleet, task.car, task.comp))
        else:
            out.append(_join(task.graph, item[1], item[2], item[3], task.fleet, task.car, task.comp))
    return out


def _run_batches(graph, items: Sequence[tuple], fleet: Fleet, car: CarSpec, comp: int, workers,
                 progress: Progress | None) -> list:
    """:func:`_batch_task` over ``items``: on ``workers`` in one batch per worker when there are several,
    else here; the results are the same, in item order."""
    if workers is None or workers.size <= 1 or len(items) <= 1:
        return _batch_task(_Batch(graph, fleet, car, comp, tuple(items)))
    tasks = [_Batch(graph, fleet, car, comp, tuple(items[a:b])) for a, b in chunk_cuts(len(items), workers.size)]
    return [r for got in workers.map(_batch_task, tasks, progress) for r in got]


def _move_stops(graph, cycles: list[_Cycle], fleet: Fleet, car: CarSpec, comp: int, progress: Progress | None,
                memo: dict | None = None, depot: int | None = None, end: int | None = None, workers=None) -> int:
    """Stops moved so that the car drives with UAVs in the air rather than aboard (:func:`_better_stop`),
    in two rounds, each over all cycles at once: every landing stop towards the next cycle's take-off
    (the last towards ``end``), then every take-off towards the previous cycle's landing as it now is
    (the first towards ``depot``). Returns how many moved."""
    memo = memo if memo is not None else {}
    moved = 0
    n = len(cycles)
    for move in ("landing", "takeoff"):
        check_canceled(progress)
        if move == "landing":
            targets = [cycles[k + 1].st.takeoff.node for k in range(n - 1)] + [end]
        else:
            targets = [depot] + [cycles[k - 1].st.landing.node for k in range(1, n)]
        todo = [(k, ("move", cycles[k], move, int(t))) for k, t in enumerate(targets) if t is not None]
        keys = {k: (move, _signature(cycles[k]), item[3]) for k, item in todo}
        fresh = [(k, item) for k, item in todo if keys[k] not in memo]
        for (k, _), got in zip(fresh, _run_batches(graph, [item for _, item in fresh], fleet, car, comp, workers,
                                                   progress)):
            memo[keys[k]] = got
        for k, _ in todo:
            got = memo[keys[k]]
            if got is not None:
                cycles[k] = got
                moved += 1
    return moved


def _subareas(part, cycles: Sequence[_Cycle], swath: float) -> list[SubArea]:
    """What each cycle covers: its sub-areas, and of a sub-area it shares with the next cycle, the
    ground its trails spray (one swath wide)."""
    by_id = {sa.subarea_id: sa for sa in part.subareas}
    trail_of = {t.trail_id: t for sa in part.subareas for t in sa.trails}
    owner = {t.trail_id: sa.subarea_id for sa in part.subareas for t in sa.trails}
    left = {sid: sa.geometry for sid, sa in by_id.items()}
    last = {sid: k for k, c in enumerate(cycles) for sid in c.parts}  # the cycle that flies a sub-area's rest
    out = []
    for k, c in enumerate(cycles):
        flown = {v.trail_id for s in c.plan.sorties for v in s.visits}
        pieces, trails = [], []
        for sid in c.parts:
            mine = [t for t in by_id[sid].trails if t.trail_id in flown]
            trails.extend(mine)
            if not mine:
                continue
            if last[sid] == k:
                piece = left[sid]
            else:
                band = shapely.union_all([shapely.buffer(shapely.LineString(t.coords), swath / 2.0, cap_style="flat",
                                                         join_style="mitre") for t in mine])
                piece = shapely.intersection(left[sid], band)
            left[sid] = shapely.difference(left[sid], piece)
            pieces.append(piece)
        extra = [trail_of[t] for t in sorted(flown) if owner.get(t) not in c.parts]
        trails.extend(extra)
        if not pieces:  # nothing sprayed in it (a sub-area with no trail): what is left of its parts
            pieces = [left[sid] for sid in c.parts]
        geom = shapely.union_all(pieces) if len(pieces) > 1 else pieces[0]
        out.append(SubArea(c.cid, geom, float(geom.area), float(geom.length), tuple(trails),
                           max(by_id[s].max_radius for s in c.parts)))
    return sorted(out, key=lambda sa: sa.subarea_id)


def join_cycles(graph, part, car_plan, settings: MissionSettings, depot: Point, *, area_m2: float | None,
                progress: Progress | None = None, end: Point | None = None, workers=None):
    """CYCLE=needed: neighbouring sub-areas of the tour flown in one battery cycle where the fleet can.

    ``part`` is the partition, ``car_plan`` the car stage's plan of it (one cycle per sub-area,
    :func:`coverage_planner.core.steps.plan_car`). Two walks along the tour are made: one that
    joins whole sub-areas only, and one that also lets each UAV fly on into the first trails of the
    next sub-area that its tank and battery still hold (the rest of it is then the next cycle, which
    may join the one after). The quickest whole mission of the two and the paper's is kept.

    Returns ``(part, car_plan, cycles)``: the partition with one sub-area per cycle (its id is its
    first sub-area's; a sub-area shared by two cycles is cut along the trails each flies), the car's
    plan of the cycles, and :class:`Cycles`. When the paper's plan is the quickest, ``part`` and
    ``car_plan`` come back unchanged.
    """
    from .car import plan_car_tour
    from .steps import CarPlan
    from .timeline import mission_timeline

    t0 = time.perf_counter()
    fleet, car = settings.fleet, settings.car
    order = list(car_plan.tour.order)
    single = tuple((sid,) for sid in order)
    if len(order) < 2:
        return part, car_plan, Cycles(single, "needed", len(order), seconds=time.perf_counter() - t0)
    dnode = int(graph.snap([depot])[0][0])
    enode = int(graph.snap([end])[0][0]) if end is not None else dnode
    comp = int(graph.component[dnode])
    best = None
    tried = 0
    found = False
    seen = []
    memo: dict = {}
    # The first join each walk tries at every sub-area (its own cycle and the next), side by side on the
    # workers; the walks then find them in ``memo`` (a join depends on its two cycles alone).
    first = _Walker(graph, order, car_plan, fleet, car, comp, memo)
    pairs = [(first.own(a), first.own(b)) for a, b in zip(order[:-1], order[1:]) if first.near(first.own(a), b)]
    items = [("join", a, b, first.road_s(a, b) * car.car_speed) for a, b in pairs]
    for (a, b), got in zip(pairs, _run_batches(graph, items, fleet, car, comp, workers, progress)):
        memo[("join", _signature(a), b.cid)] = got
        tried += 1
    for k, spill in enumerate((False, True)):
        sub = SubProgress(progress, k / 2, (k + 1) / 2) if progress is not None else None
        walker = _Walker(graph, order, car_plan, fleet, car, comp, memo)
        cycles = walker.walk(spill, sub)
        tried += walker.tried
        shape = [tuple(c.parts) for c in cycles]
        if shape in seen:
            continue  # no spill: the same cycles as the walk before
        seen.append(shape)
        moved = _move_stops(graph, cycles, fleet, car, comp, sub, memo, depot=dnode, end=enode, workers=workers)
        found = True
        stops = {c.cid: c.st for c in cycles}
        plans = {c.cid: c.plan for c in cycles}
        # the walk's order: the paper's tour, whose stops were moved for it (solving the ATSP again over
        # the cycles cost 3 s on Bayreuth and gave no quicker mission there or on the sample farm)
        tour = plan_car_tour(graph, [c.st for c in cycles], depot, end=end, order=[c.cid for c in cycles])
        tl = mission_timeline(tour, stops, plans, fleet, car, area_m2=area_m2)
        if not tl.radio_ok or tl.battery:
            continue
        if tl.mission_s < car_plan.timeline.mission_s - 1e-6 and (best is None or tl.mission_s < best[0] - 1e-6):
            best = (tl.mission_s, cycles, stops, plans, tour, tl, moved)
    if best is None:
        return part, car_plan, Cycles(single, "needed", len(order), tried, kept_paper=found,
                                      seconds=time.perf_counter() - t0)
    _, cycles, stops, plans, tour, tl, moved = best
    by_cid = {c.cid: c for c in cycles}
    wit = dict(zip((sa.subarea_id for sa in part.subareas), part.stops))
    subareas = _subareas(part, cycles, fleet.swath_width)
    new_part = replace(part, subareas=tuple(subareas), stops=tuple(wit[sa.subarea_id] for sa in subareas),
                       sorties=tuple(plans[sa.subarea_id].sorties for sa in subareas))
    new_car = CarPlan(stops, plans, tour, tl, car_plan.stops_s, car_plan.tour_s)
    cyc = Cycles(tuple(tuple(by_cid[cid].parts) for cid in tour.order), "needed", len(order), tried,
                 moved_stops=moved, seconds=time.perf_counter() - t0)
    return new_part, new_car, cyc


def joined_refine(refine: Mapping[int, object], cycles: Cycles) -> dict[int, object]:
    """The MIQP's reports per cycle: the sums of its sub-areas' (a sub-area two cycles share counts in
    the first)."""
    if cycles.mode != "needed" or cycles.joined <= 0:
        return dict(refine)
    seen: set[int] = set()
    out: dict[int, object] = {}
    for g in cycles.groups:
        own = [s for s in g if s not in seen and refine.get(s) is not None]
        seen.update(g)
        if not own:
            continue
        rs = [refine[s] for s in own]
        out[g[0]] = rs[0] if len(rs) == 1 else replace(rs[0], **{f: sum(getattr(r, f) for r in rs) for f in (
            "miqp_s", "n_binaries", "n_pruned", "objective_before", "objective_after", "inter_trail_before",
            "inter_trail_after", "transit_before", "transit_after")}, sorties=tuple(x for r in rs for x in r.sorties),
            accepted=any(r.accepted for r in rs))
    return out


def paper_cycles(order: Sequence[int]) -> Cycles:
    """CYCLE=subarea: one cycle per sub-area."""
    return Cycles(tuple((sid,) for sid in order), "subarea", len(order))


def describe(cycles: Cycles) -> str:
    """One line for the log."""
    if cycles.mode == "subarea":
        return coded("CYCLES_PAPER", "Battery cycles: one per sub-area (CYCLE=subarea), {n} in all.",
                     n=len(cycles.groups))
    if cycles.joined <= 0 and cycles.moved_stops <= 0:
        why = (coded("CYCLES_KEPT_PAPER", "no plan with cycles over several sub-areas or moved stops was quicker")
               if cycles.kept_paper else coded("CYCLES_ONE", "one sub-area"))
        return coded("CYCLES_NONE", "Battery cycles: one per sub-area, the paper's plan ({why}), {n} in all.",
                     why=why, n=len(cycles.groups))
    joined = [g for g in cycles.groups if len(g) > 1]
    parts = "; ".join(" + ".join(str(s) for s in g) for g in joined)
    flown = coded("CYCLES_FLOWN_ON", "; flown on without a swap: {parts}", parts=parts) if joined else ""
    return coded("CYCLES_DONE", "Battery cycles: {n} for {m} sub-areas ({saved} swaps saved{flown}); {moved} stops "
                 "moved so that the car drives on while the UAVs fly.", n=len(cycles.groups), m=cycles.subareas,
                 saved=cycles.joined, flown=flown, moved=cycles.moved_stops)
