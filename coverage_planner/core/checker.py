"""The plan checker: the last stage of the pipeline, independent of how the plan was found.

It re-measures the plan from its parts (trails, sorties, the timeline, the road graph) with
the one fleet rule, and the pipeline refuses to return a plan that fails any check.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Mapping, Sequence

import numpy as np
import shapely
from shapely.geometry import LineString
from shapely.geometry.base import BaseGeometry

from .errors import Text, coded, in_subarea, joined
from .model import LENGTH_TOL, TIME_TOL, Fleet, Trail, UavPlan

#: Coverage of the coverable area below this fails the plan. Offset loops leave a dry wedge of
#: about 2.3 m² behind every right-angled loop corner (docs/trails.md), about 1 % on 40 m paddies.
MIN_COVERAGE = 0.98
#: Overspray (share of the sprayable area sprayed outside it) above this fails the plan.
MAX_OVERSPRAY = 0.002
#: The car is "on the road" within this distance (m) of a road edge.
ROAD_TOL = 0.05
#: A trail may leave the sprayable area by this much (m): arc chords of round joins.
TRAIL_TOL = 0.02


@dataclass(frozen=True)
class CheckItem:
    name: str
    ok: bool
    value: str
    limit: str
    detail: str = ""


@dataclass(frozen=True)
class PlanCheck:
    items: tuple[CheckItem, ...]
    coverage: float
    overspray: float
    raw_share: float

    @property
    def ok(self) -> bool:
        return all(i.ok for i in self.items)

    def failures(self) -> list[str]:
        return [coded("CHECK_FAILED_DETAIL", "{name}: {value} (limit {limit}); {detail}", name=check_name(i.name),
                      value=i.value, limit=i.limit, detail=i.detail) if i.detail else
                coded("CHECK_FAILED", "{name}: {value} (limit {limit})", name=check_name(i.name), value=i.value,
                      limit=i.limit)
                for i in self.items if not i.ok]


def check_name(name: str) -> Text:
    """A check's name (one of the :class:`CheckItem` names) as a translatable text."""
    return Text(name, "CHECK_NAME", name)


#: Metres between the samples of the checker's own speed profile (:func:`envelope_flight_s`).
PROFILE_STEP_M = 0.25
#: Seconds the checker's flight time may exceed the battery before it fails the plan: its own
#: profile is sampled, so it differs from the planner's closed form by far less than this.
FLIGHT_TOL_S = 0.05


def envelope_flight_s(coords, speed: float, acceleration: float) -> float:
    """Seconds to fly a polyline from rest to rest, found without the planner's code.

    The fastest speed profile allowed by the corner model is the lower envelope of one cone per
    vertex: ``v(s)² = min(SPEED², min_j u_j² + 2·a·|s − s_j|)`` with ``u_j`` the vertex's corner
    limit (0 at both ends, ``SPEED·max(0, cos θ)`` between). It is sampled every
    :data:`PROFILE_STEP_M` (16 times a segment at least) and at every vertex, and ``∫ ds / v`` is summed
    with ``v²`` linear on
    each step, exact there. With ``acceleration == 0`` this is the length over SPEED.
    """
    xy = np.asarray(coords, dtype=float).reshape(-1, 2)
    step = np.hypot(*np.diff(xy, axis=0).T) if len(xy) > 1 else np.zeros(0)
    keep = np.concatenate([[True], step > 0.0]) if len(xy) else np.zeros(0, dtype=bool)
    xy = xy[keep]
    if len(xy) < 2:
        return 0.0
    seg = np.hypot(*np.diff(xy, axis=0).T)
    if acceleration <= 0:
        return float(seg.sum() / speed)
    s_v = np.concatenate([[0.0], np.cumsum(seg)])
    u = np.full(len(xy), float(speed))
    u[0] = u[-1] = 0.0
    if len(xy) > 2:
        din, dout = xy[1:-1] - xy[:-2], xy[2:] - xy[1:-1]
        cos = np.einsum("ij,ij->i", din, dout) / (np.hypot(*din.T) * np.hypot(*dout.T))
        u[1:-1] = speed * np.clip(cos, 0.0, 1.0)
    n_steps = np.maximum(16, np.ceil(seg / PROFILE_STEP_M).astype(int))  # 16 a segment at least: short ones too
    s = np.concatenate([s_v[i] + seg[i] * np.arange(k) / k for i, k in enumerate(n_steps)] + [s_v[-1:]])
    v2 = np.full(len(s), float(speed) ** 2)
    reach = (speed * speed - u * u) / (2.0 * acceleration)  # how far each cone is below SPEED²
    for j in np.flatnonzero(reach > 0):
        lo, hi = np.searchsorted(s, [s_v[j] - reach[j], s_v[j] + reach[j]])
        v2[lo:hi] = np.minimum(v2[lo:hi], u[j] ** 2 + 2.0 * acceleration * np.abs(s[lo:hi] - s_v[j]))
    v = np.sqrt(np.maximum(v2, 0.0))
    ds = np.diff(s)
    denom = v[:-1] + v[1:]
    return float(np.sum(np.where(denom > 0, 2.0 * ds / np.where(denom > 0, denom, 1.0), 0.0)))


#: The checker's margin (m): a UAV path must keep CLEARANCE less this from every NO_FLY area.
NO_FLY_TOL = 0.1


def _no_fly_items(fleet: Fleet, paths: list, timeline) -> list[CheckItem]:
    """Every flown path and every stop keeps CLEARANCE (less :data:`NO_FLY_TOL`) from the NO_FLY
    areas as drawn: measured here with shapely on the areas themselves, not on the planner's
    grown areas or its search."""
    areas = list(fleet.no_fly.areas)
    tree = shapely.STRtree(areas)
    keep = max(fleet.clearance - NO_FLY_TOL, 0.0)
    bad = []
    for k, xy in enumerate(paths):
        line = LineString(xy) if len(xy) > 1 else shapely.Point(xy[0])
        near = tree.query(line, predicate="dwithin", distance=keep) if keep > 0 else tree.query(
            line, predicate="intersects")
        for i in near:
            d = float(shapely.distance(line, areas[int(i)]))
            if d < keep or (keep == 0 and line.crosses(areas[int(i)])):
                bad.append(coded("CHECK_NO_FLY_PATH", "sortie {k} comes within {d:.2f} m of NO_FLY area {area}",
                                 k=k + 1, d=d, area=int(i) + 1))
    stops_bad = []
    for st in timeline.stops:
        d = float(min((shapely.distance(shapely.Point(st.point), areas[int(i)])
                       for i in tree.query(shapely.Point(st.point), predicate="dwithin", distance=keep + 1.0)),
                      default=math.inf))
        if d < keep:
            if st.kind == "takeoff":
                stops_bad.append(coded("CHECK_NO_FLY_TAKEOFF", "sub-area {sid} takeoff stop {d:.2f} m from a NO_FLY "
                                       "area", sid=st.subarea_id, d=d))
            else:
                stops_bad.append(coded("CHECK_NO_FLY_LANDING", "sub-area {sid} landing stop {d:.2f} m from a NO_FLY "
                                       "area", sid=st.subarea_id, d=d))
    return [
        CheckItem("no UAV path enters a NO_FLY area or its clearance", not bad,
                  coded("CHECK_N_PATHS", "{n} path(s)", n=len(bad)),
                  coded("CHECK_ZERO_WITHIN", "0 within {keep:g} m", keep=keep), joined("; ", bad[:5])),
        CheckItem("no take-off or landing within the NO_FLY clearance", not stops_bad,
                  coded("CHECK_N_STOPS", "{n} stop(s)", n=len(stops_bad)), "0", joined("; ", stops_bad[:5])),
    ]


def car_off_road(route_xy: np.ndarray, graph) -> tuple[float, int]:
    """Largest distance (m) of the car route (vertices and segment midpoints) from the roads."""
    u, v, _ = graph.edges()
    if len(route_xy) == 0 or len(u) == 0:
        return (np.inf if len(route_xy) else 0.0), 0
    segs = shapely.linestrings(np.stack([graph.xy[u], graph.xy[v]], axis=1))
    tree = shapely.STRtree(segs)
    pts = [route_xy]
    if len(route_xy) > 1:
        pts.append((route_xy[:-1] + route_xy[1:]) / 2.0)
    allp = shapely.points(np.vstack(pts))
    _, dist = tree.query_nearest(allp, return_distance=True, all_matches=False)
    worst = int(np.argmax(dist))
    return float(dist[worst]), worst


def check_plan(
    *,
    sprayable: BaseGeometry,
    trails: Sequence[Trail],
    plans: Mapping[int, UavPlan],
    timeline,
    graph,
    fleet: Fleet,
    min_coverage: float = MIN_COVERAGE,
    max_overspray: float = MAX_OVERSPRAY,
    workers=None,
) -> PlanCheck:
    """Every promise of a plan, re-measured. See the module docstring. ``workers`` (an open
    :class:`parallel.WorkerPool`) measures the coverage and checks the sorties side by side; the
    checks are the same."""
    items: list[CheckItem] = []
    by_sub: dict[int, list[Trail]] = {}
    trail_sub: dict[int, int] = {}
    for sid, plan in plans.items():
        for s in plan.sorties:
            for vis in s.visits:
                trail_sub.setdefault(vis.trail_id, sid)
    tmap = {t.trail_id: t for t in trails}
    for t in trails:
        by_sub.setdefault(trail_sub.get(t.trail_id, -1), []).append(t)
    unflown = by_sub.pop(-1, [])
    problems: list[str] = []
    if unflown:
        problems.append(coded("CHECK_UNFLOWN", "{n} trail(s) flown by no UAV (e.g. trail {trail})", n=len(unflown),
                              trail=unflown[0].trail_id))
    tasks = [("coverage", sprayable, tuple(trails), fleet.swath_width),
             ("sorties", tuple((sid, plan.sorties, tuple(by_sub.get(sid, []))) for sid, plan in plans.items()), fleet)]
    if workers is not None and workers.size > 1:
        cs, found = workers.map(_check_task, tasks)
    else:
        cs, found = (_check_task(t) for t in tasks)
    items.append(CheckItem("coverage of the coverable area", cs.coverage >= min_coverage - 1e-12,
                           f"{cs.coverage:.4f}", f"≥ {min_coverage:.3f}"))
    items.append(CheckItem("overspray", cs.overspray <= max_overspray + 1e-12, f"{cs.overspray:.5f}",
                           f"≤ {max_overspray:.4f}"))
    for sid, msg in found:
        problems.append(in_subarea(sid, msg))
    extra = set(trail_sub) - set(tmap)
    if extra:
        problems.append(coded("CHECK_EXTRA_TRAILS", "sorties fly trails that are not in the plan: {ids}",
                              ids=sorted(extra)[:5]))
    items.append(CheckItem("every trail flown once, by one UAV, within both limits", not problems,
                           coded("CHECK_N_PROBLEMS", "{n} problem(s)", n=len(problems)), "0",
                           joined("; ", problems[:5])))

    n_sorties = sum(len(p.sorties) for p in plans.values())
    worst_spray = max((s.spray_length for p in plans.values() for s in p.sorties), default=0.0)
    paths = [[q for q, _ in fleet.flight_path(s)] for p in plans.values() for s in p.sorties]
    worst_flight = max((float(LineString(xy).length) if len(xy) > 1 else 0.0 for xy in paths), default=0.0)
    battery_s = fleet.flight_length / fleet.speed
    worst_s = max((envelope_flight_s(xy, fleet.speed, fleet.acceleration) for xy in paths), default=0.0)
    items.append(CheckItem("longest spray of a sortie", worst_spray <= fleet.spray_length + LENGTH_TOL,
                           f"{worst_spray:,.0f} m", coded("CHECK_ONE_TANK", "≤ {m:,.0f} m (one tank)",
                                                          m=fleet.spray_length),
                           coded("CHECK_N_SORTIES", "{n} sorties", n=n_sorties)))
    if fleet.acceleration <= 0:
        items.append(CheckItem("longest flight of a sortie", worst_flight <= fleet.flight_length + LENGTH_TOL,
                               f"{worst_flight:,.0f} m", coded("CHECK_ONE_BATTERY", "≤ {m:,.0f} m (one battery)",
                                                               m=fleet.flight_length)))
    else:
        items.append(CheckItem("longest flight of a sortie, braking for corners",
                               worst_s <= battery_s + FLIGHT_TOL_S, f"{worst_s / 60:,.2f} min",
                               coded("CHECK_ONE_BATTERY_MIN", "≤ {min:,.2f} min (one battery)", min=battery_s / 60),
                               coded("CHECK_BRAKING", "the longest flies {m:,.0f} m at up to {speed:g} m/s, {acc:g} "
                                     "m/s² to speed up and slow down", m=worst_flight, speed=fleet.speed,
                                     acc=fleet.acceleration)))

    if fleet.no_fly is not None and fleet.no_fly.areas:
        items.extend(_no_fly_items(fleet, paths, timeline))

    worst_radio = max((r.worst_m for r in timeline.radio), default=0.0)
    bad_radio = [r for r in timeline.radio if not r.ok]
    items.append(CheckItem("UAV-car distance at every moment", not bad_radio, f"{worst_radio:,.0f} m",
                           f"≤ {fleet.comm_radius:,.0f} m",
                           joined("; ", [coded("CHECK_RADIO_AT", "sub-area {sid}, UAV {uav}: {m:,.0f} m at {min:.1f} "
                                               "min", sid=r.subarea_id, uav=r.uav, m=r.worst_m, min=r.at_s / 60)
                                         for r in bad_radio[:5]])))
    items.append(CheckItem("battery and tank (timeline)", not timeline.battery,
                           coded("CHECK_N_VIOLATIONS", "{n} violation(s)", n=len(timeline.battery)), "0",
                           joined("; ", timeline.battery[:5])))

    route = np.asarray(timeline.car_route, dtype=float).reshape(-1, 3)
    off, _ = car_off_road(route[:, :2], graph)
    items.append(CheckItem("car on the roads", off <= ROAD_TOL, coded("CHECK_M_OFF", "{m:.3f} m off", m=off),
                           f"≤ {ROAD_TOL} m"))
    times_ok = not _backwards(route, timeline)
    items.append(CheckItem("times never run backwards", times_ok,
                           coded("CHECK_YES", "yes") if times_ok else coded("CHECK_NO", "no"),
                           coded("CHECK_MONOTONE", "monotone")))

    outside = 0.0
    spray_grown = sprayable.buffer(TRAIL_TOL)
    shapely.prepare(spray_grown)
    for t in trails:
        line = LineString(t.coords)
        if not spray_grown.contains(line):
            outside = max(outside, line.difference(spray_grown).length)
    items.append(CheckItem("trails inside the sprayable area", outside == 0.0,
                           coded("CHECK_M_OUTSIDE", "{m:.2f} m outside", m=outside),
                           coded("CHECK_TOLERANCE", "0 m (tolerance {tol} m)", tol=TRAIL_TOL)))
    return PlanCheck(tuple(items), cs.coverage, cs.overspray, cs.raw_share)


def _check_task(task: tuple):
    """One of the plan checker's two big measurements, in a worker or here (top-level: workers import
    it): the coverage of the sprayable area, or every sub-area's sorties against its trails (the
    problems as (sub-area id, message) pairs)."""
    from .sorties import check_sorties
    from .trails import coverage_stats

    if task[0] == "coverage":
        _, sprayable, trails, swath = task
        return coverage_stats(sprayable, list(trails), swath)
    _, subs, fleet = task
    return [(sid, msg) for sid, sorties, trails in subs for msg in check_sorties(sorties, list(trails), fleet)]


def _backwards(route: np.ndarray, timeline) -> list[str]:
    """Who runs backwards in time: the car (``route`` rows x, y, t) and the timed sorties."""
    out = []
    if len(route) > 1 and np.any(np.diff(route[:, 2]) < -TIME_TOL):
        out.append(coded("CHECK_CAR_BACKWARDS", "the car's times run backwards"))
    for ts in timeline.sorties:
        if np.any(np.diff(np.asarray(ts.times)) < -TIME_TOL):
            out.append(coded("CHECK_UAV_BACKWARDS", "sub-area {sid}, UAV {uav}: times run backwards",
                             sid=ts.subarea_id, uav=ts.uav))
    return out


def trails_of_plan(plan: UavPlan) -> list[Trail]:
    """The trails a plan flies, rebuilt from its visits (a loop's flown path is the loop from its
    access point), for checks where the trails themselves are not known."""
    out = []
    for s in plan.sorties:
        for v in s.visits:
            closed = len(v.path) >= 4 and math.dist(v.path[0], v.path[-1]) <= LENGTH_TOL
            out.append(Trail(v.trail_id, v.path, closed))
    return out


def check_car_plan(plans: Mapping[int, UavPlan], timeline, graph, fleet: Fleet) -> list[str]:
    """What :func:`check_plan` checks of a car plan when the fields are not known.

    Every trail once by one UAV within both limits, radio range at every moment, the car on
    the roads, times never backwards. Returns the failures as messages (empty when all hold).
    """
    from .sorties import check_sorties

    out: list[str] = []
    for sid, plan in plans.items():
        out.extend(in_subarea(sid, m) for m in check_sorties(plan.sorties, trails_of_plan(plan), fleet))
    out.extend(timeline.battery)
    for r in timeline.radio:  # against this fleet's radio range, whatever the timeline was made with
        if r.worst_m > fleet.comm_radius + LENGTH_TOL:
            out.append(coded("CHECK_RADIO_BEYOND", "sub-area {sid}: UAV {uav} is {m:,.0f} m from the car at {min:.1f} "
                             "min, beyond the {radius:,.0f} m radio range", sid=r.subarea_id, uav=r.uav, m=r.worst_m,
                             min=r.at_s / 60, radius=fleet.comm_radius))
    route = np.asarray(timeline.car_route, dtype=float).reshape(-1, 3)
    off, _ = car_off_road(route[:, :2], graph)
    if off > ROAD_TOL:
        out.append(coded("CHECK_CAR_OFF_ROAD", "the car route leaves the roads by {m:.2f} m", m=off))
    out.extend(_backwards(route, timeline))
    return out
