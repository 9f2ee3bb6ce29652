"""The stages in order: the one entry point the QGIS floor calls.

Each ``run_*`` function takes plain geometry in the input CRS, plans in the local metric
frame, and returns plain rows (geometry back in the input CRS plus attributes), so the
QGIS floor only converts features and writes sinks.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Sequence

from shapely.geometry import LineString, Point
from shapely.geometry.base import BaseGeometry

from .errors import InputError, RoadError
from .geometry import prepare_farm
from .progress import NullProgress, Progress, SubProgress, check_canceled

PATTERNS = ("offset", "zigzag")
NARROW_MODES = ("skip", "centreline")

FeatureIn = tuple[Any, BaseGeometry | None]


@dataclass(frozen=True)
class Row:
    """One output feature: geometry in the input CRS and its attributes.

    ``m`` carries one measure per vertex of a LineString (seconds since mission start)."""

    geometry: BaseGeometry
    attributes: dict[str, Any]
    m: tuple[float, ...] | None = None


@dataclass
class TrailStageResult:
    rows: list[Row]
    coverage: float
    overspray: float
    raw_share: float
    sprayable_area: float
    coverable_area: float
    total_length: float
    total_turns: int
    warnings: list[str] = field(default_factory=list)
    per_field: list[dict[str, Any]] = field(default_factory=list)


def run_trails(
    fields: Sequence[FeatureIn],
    obstacles: Sequence[FeatureIn] = (),
    *,
    crs: str,
    swath_width: float = 6.5,
    pattern: str = "offset",
    narrow: str = "skip",
    with_coverage: bool = True,
    progress: Progress | None = None,
) -> TrailStageResult:
    """Trails for every field: the ``generatetrails`` algorithm without QGIS."""
    from .trails import coverage_stats, offset_trails, trail_metrics, zigzag_trails

    progress = progress or NullProgress()
    if not (isinstance(swath_width, (int, float)) and swath_width > 0):
        raise InputError(f"SWATH_WIDTH must be greater than 0 m (got {swath_width!r}).")
    if pattern not in PATTERNS:
        raise InputError(f"PATTERN must be one of {', '.join(PATTERNS)} (got {pattern!r}).")
    if narrow not in NARROW_MODES:
        raise InputError(f"NARROW_PARTS must be one of {', '.join(NARROW_MODES)} (got {narrow!r}).")
    farm = prepare_farm(fields, obstacles, crs=crs)
    warnings = list(farm.notes)
    rows: list[Row] = []
    next_id = 1
    cov_num = cov_den = over_num = raw_num = spray_den = 0.0
    total_len = 0.0
    total_turns = 0
    per_field = []
    n = len(farm.fields)
    for i, fa in enumerate(farm.fields):
        check_canceled(progress)
        sub = SubProgress(progress, i / n, (i + 1) / n)
        if pattern == "offset":
            res = offset_trails(fa.sprayable, swath_width, narrow=narrow, field_id=fa.fid, first_id=next_id,
                                progress=sub)
        else:
            res = zigzag_trails(fa.sprayable, swath_width, field_id=fa.fid, first_id=next_id, progress=sub)
        warnings.extend(res.warnings)
        flen = 0.0
        fturns = 0
        for t in res.trails:
            m = trail_metrics(t.coords, t.closed)
            flen += m.length
            fturns += m.turns
            geom = farm.frame.to_input(LineString(t.coords))
            rows.append(Row(geom, {
                "trail_id": t.trail_id, "field_fid": fa.fid, "pattern": pattern, "kind": t.kind,
                "length_m": round(m.length, 3), "turns": m.turns, "turning_rad": round(m.turning_rad, 6),
            }))
        next_id += len(res.trails)
        total_len += flen
        total_turns += fturns
        info = {"field_fid": fa.fid, "trails": len(res.trails), "length_m": flen, "turns": fturns,
                "sprayable_m2": fa.sprayable.area, "skipped": res.skipped}
        if with_coverage and res.trails:
            cs = coverage_stats(fa.sprayable, res.trails, swath_width)
            cov_num += cs.coverage * cs.coverable_area
            cov_den += cs.coverable_area
            over_num += cs.overspray * cs.sprayable_area
            raw_num += cs.raw_share * cs.sprayable_area
            spray_den += cs.sprayable_area
            info.update(coverage=cs.coverage, overspray=cs.overspray, raw_share=cs.raw_share)
        elif with_coverage:
            spray_den += fa.sprayable.area
        per_field.append(info)
    progress.set_fraction(1.0)
    return TrailStageResult(
        rows=rows,
        coverage=cov_num / cov_den if cov_den else 0.0,
        overspray=over_num / spray_den if spray_den else 0.0,
        raw_share=raw_num / spray_den if spray_den else 0.0,
        sprayable_area=spray_den,
        coverable_area=cov_den,
        total_length=total_len,
        total_turns=total_turns,
        warnings=warnings,
        per_field=per_field,
    )


# ---------------------------------------------------------------------------- the mission


@dataclass(frozen=True)
class MissionSettings:
    """Everything ``plan_mission`` needs besides the layers (solver knobs have defaults)."""

    fleet: Any = None  # model.Fleet; default Fleet()
    car: Any = None  # model.CarSpec; default CarSpec()
    seed: int = 0
    partition_population: int = 200
    partition_iterations: int = 15
    uav_population: int = 20  # the GA's generations rarely improve on its polish (bench_uav)
    uav_iterations: int = 2
    solve_time_limit_ms: int = 2000  # a safety cap: solves stop on deterministic counts
    miqp_time_limit_s: float = 10.0  # a safety cap: SCIP stops on a node budget
    drivable: tuple[str, ...] | None = None  # default roads.DRIVABLE_HIGHWAYS
    depot_snap_warn_m: float = 500.0


@dataclass
class MissionResult:
    """A checked plan and everything the outputs and the report are made from."""

    farm: Any
    graph: Any
    partition: Any
    plans: dict  # sub-area id -> UavPlan (final: chosen stops, refined access points)
    ga_plans: dict  # sub-area id -> UavPlan before the MIQP (with the witness stop)
    refine: dict  # sub-area id -> access.RefineReport
    stops: dict  # sub-area id -> car.SubAreaStops
    tour: Any
    timeline: Any
    check: Any
    settings: MissionSettings
    depot: tuple[float, float]
    warnings: list[str] = field(default_factory=list)
    timings: dict = field(default_factory=dict)

    @property
    def trails(self) -> list:
        return [t for sa in self.partition.subareas for t in sa.trails]


def _roads_local(roads: Sequence[tuple[BaseGeometry | None, Any]], frame) -> list[tuple[BaseGeometry | None, Any]]:
    out = []
    for g, hw in roads:
        out.append((frame.to_local(g) if g is not None and not g.is_empty else None, hw))
    return out


#: A DEPOT farther than this (m) from every drivable road is a wrong point (or a wrong CRS), not a yard.
DEPOT_MAX_OFF_ROAD_M = 5000.0


def depot_point(graph, depot: tuple[float, float] | None, centre: tuple[float, float], *, warn_m: float,
                warnings: list[str], progress: Progress, centre_label: str = "the sub-areas' centre",
                inside: Sequence[tuple[Any, BaseGeometry]] = ()) -> tuple[float, float]:
    """The road node the car starts from: the given depot snapped to the roads (with a warning
    when it is more than ``warn_m`` off them or inside one of the ``inside`` (fid, area) fields),
    else the node of the largest piece of the road network nearest ``centre``.

    Raises
    ------
    InputError : the depot is more than :data:`DEPOT_MAX_OFF_ROAD_M` from every drivable road.
    """
    if depot is not None:
        nodes, dist = graph.snap([depot])
        if not math.isfinite(float(dist[0])):
            raise RoadError("DEPOT cannot be snapped: the road graph has no node.")
        if float(dist[0]) > DEPOT_MAX_OFF_ROAD_M:
            raise InputError(
                f"DEPOT is {float(dist[0]) / 1000:,.1f} km from the nearest drivable road of ROADS, so the car's way "
                "from it is unknown: put the depot point where the car starts on the farm's roads, add the roads "
                "that lead to it to ROADS, or leave DEPOT empty (the car then starts on the road nearest the farm)."
            )
        for fid, area in inside:
            if area.contains(Point(depot)):
                warnings.append(f"DEPOT lies inside FIELDS feature {fid}; the car starts from the nearest drivable "
                                f"road, {float(dist[0]):,.0f} m away. Move the depot point onto the road if that is "
                                "wrong.")
                break
        if float(dist[0]) > warn_m:
            warnings.append(
                f"DEPOT is {float(dist[0]):,.0f} m from the nearest drivable road; the car starts from that "
                "road instead. Move the depot point onto the road network if that is wrong."
            )
        return graph.point(int(nodes[0]))
    nodes, _ = graph.snap([centre], component=graph.largest_component)
    xy = graph.point(int(nodes[0]))
    progress.info(f"No DEPOT given: the car starts from the road node nearest {centre_label} "
                  f"({xy[0]:.0f}, {xy[1]:.0f} in the local frame).")
    return xy


def no_trail_message(farm, fleet) -> str:
    """Why a farm has no trail at all, naming its fields and what to change."""
    names = ", ".join(f"FIELDS feature {fa.fid} ({fa.sprayable.area:,.0f} m²)" for fa in farm.fields
                      if not fa.sprayable.is_empty)
    return (f"No trail fits in any field: {names} is narrower than one {fleet.swath_width:g} m swath everywhere "
            "(or smaller than one swath square). Check SWATH_WIDTH (metres, e.g. 6.5 for a DJI T16), or that "
            "FIELDS holds the fields and not their outlines as thin slivers.")


def _check_fields_reachable(farm, graph, comp: int, fleet) -> None:
    """Fields near roads the car cannot reach from the depot: say so, rather than "too far"."""
    import numpy as np

    from .errors import RoadError
    from .partition import default_radio_margin

    radius = fleet.comm_radius - default_radio_margin(fleet.comm_radius)
    stranded = []
    for fa in farm.fields:
        if fa.sprayable.is_empty:
            continue
        pts = np.vstack([np.asarray(p.exterior.coords) for p in fa.sprayable.geoms])
        _, d_here = graph.snap(pts, parking_only=True, component=comp)
        _, d_any = graph.snap(pts, parking_only=True)
        if float(d_here.max()) > radius and float(d_any.max()) <= radius:
            stranded.append(f"field {fa.fid} (the nearest road the car can reach from the depot is "
                            f"{float(d_here.min()):,.0f} m away)")
    if stranded:
        raise RoadError(
            "The car cannot reach every field from the depot: the roads next to "
            + "; ".join(stranded)
            + " are on a piece of the road network not connected to the depot's. Join the pieces in ROADS "
            "(a missing track or a junction without a shared vertex), or plan those fields separately."
        )


def plan_mission(
    fields: Sequence[FeatureIn],
    obstacles: Sequence[FeatureIn],
    roads: Sequence[tuple[BaseGeometry | None, Any]],
    depot: BaseGeometry | None,
    *,
    crs: str,
    settings: MissionSettings | None = None,
    progress: Progress | None = None,
) -> MissionResult:
    """The whole plan: partition, trails, UAV sorties, car stops and tour, timeline, check.

    All geometry is in ``crs`` (the QGIS floor reprojects every layer into the FIELDS CRS).
    Raises a :class:`PlanningError` subclass with an actionable message, or
    :class:`PlanCheckError` when the finished plan fails a check (it is never returned).
    """
    import dataclasses
    import time

    from . import access, assign, car, checker, partition, timeline
    from . import roads as roads_mod
    from .errors import PlanCheckError, RoadError
    from .model import CarSpec, Fleet

    settings = settings or MissionSettings()
    fleet = settings.fleet or Fleet()
    carspec = settings.car or CarSpec()
    settings = dataclasses.replace(settings, fleet=fleet, car=carspec)
    progress = progress or NullProgress()
    timings: dict[str, float] = {}
    t_all = time.perf_counter()

    t = time.perf_counter()
    farm = prepare_farm(fields, obstacles, crs=crs)
    warnings = list(farm.notes)
    if farm.area <= 0:
        raise InputError("Nothing is left to spray: the obstacles cover every field.")
    warnings.extend(f"FIELDS feature {fa.fid}: the obstacles cover it, so it has nothing to spray."
                    for fa in farm.fields if fa.sprayable.is_empty)
    frame = farm.frame
    kw = {} if settings.drivable is None else {"drivable": settings.drivable}
    graph = roads_mod.build_road_graph(_roads_local(roads, frame), **kw)
    timings["prepare_s"] = time.perf_counter() - t
    check_canceled(progress)

    # The depot: given, or the road node nearest the farm's centre on the main road network.
    dxy = None
    if depot is not None and not depot.is_empty:
        dp = frame.to_local(depot)
        dxy = (float(dp.x), float(dp.y)) if dp.geom_type == "Point" else (float(dp.centroid.x), float(dp.centroid.y))
    c = farm.sprayable.centroid
    depot_xy = depot_point(graph, dxy, (c.x, c.y), warn_m=settings.depot_snap_warn_m, warnings=warnings,
                           progress=progress, centre_label="the farm's centre",
                           inside=[(fa.fid, fa.outline) for fa in farm.fields])
    dnode, _ = graph.snap([depot_xy])
    comp = int(graph.component[int(dnode[0])])
    candidates = graph.xy[graph.parking & (graph.component == comp)]
    if len(candidates) == 0:
        raise RoadError("The depot's piece of the road network has no place where the car may park.")
    _check_fields_reachable(farm, graph, comp, fleet)

    # 1. partition (with trails and a feasibility witness per sub-area)
    t = time.perf_counter()
    part = partition.partition_farm(
        [(fa.fid, fa.sprayable) for fa in farm.fields if not fa.sprayable.is_empty],
        fleet, stop_candidates=candidates, seed=settings.seed,
        population=settings.partition_population, iterations=settings.partition_iterations,
        progress=SubProgress(progress, 0.0, 0.3),
    )
    warnings.extend(part.warnings)
    if not any(sa.trails for sa in part.subareas):
        raise InputError(no_trail_message(farm, fleet))
    timings["partition_s"] = time.perf_counter() - t
    progress.info(f"Partition: {part.n_final} sub-areas (the paper's count {part.n_initial}) in "
                  f"{timings['partition_s']:.1f} s.")

    # 2. UAV plans per sub-area: RKGA + OR-Tools, then the MIQP
    t = time.perf_counter()
    ga_plans: dict[int, Any] = {}
    plans: dict[int, Any] = {}
    refine: dict[int, Any] = {}
    n = len(part.subareas)
    for i, (sa, stop) in enumerate(zip(part.subareas, part.stops)):
        check_canceled(progress)
        sub = SubProgress(progress, 0.3 + 0.5 * i / n, 0.3 + 0.5 * (i + 0.8) / n)
        ga = assign.plan_subarea(
            sa.trails, stop, stop, fleet, subarea_id=sa.subarea_id, seed=settings.seed + sa.subarea_id,
            population=settings.uav_population, iterations=settings.uav_iterations,
            solve_time_limit_ms=settings.solve_time_limit_ms, progress=sub,
        )
        ga_plans[sa.subarea_id] = ga
        refined, rep = access.refine_access_points(ga, sa.trails, fleet, time_limit_s=settings.miqp_time_limit_s)
        if not rep.accepted:
            progress.info(f"sub-area {sa.subarea_id}: kept the GA's access points ({rep.message})")
        plans[sa.subarea_id] = refined
        refine[sa.subarea_id] = rep
    timings["uav_s"] = time.perf_counter() - t

    # 3. the car: stops under radio range and battery, then the tour over sub-areas
    t = time.perf_counter()
    witnesses = {sa.subarea_id: stop for sa, stop in zip(part.subareas, part.stops)}
    stops = car.choose_all_stops(graph, list(plans.values()), fleet, carspec, depot=depot_xy,
                                 witnesses=witnesses, progress=SubProgress(progress, 0.8, 0.9))
    plans = {sid: car.apply_stops(p, stops[sid]) for sid, p in plans.items()}
    tour = car.plan_car_tour(graph, [stops[sa.subarea_id] for sa in part.subareas], depot_xy)
    tl = timeline.mission_timeline(tour, stops, plans, fleet, carspec, area_m2=farm.area)
    timings["car_s"] = time.perf_counter() - t
    progress.set_fraction(0.95)

    # 4. the checker: the plan is returned only if every promise holds
    t = time.perf_counter()
    trails = [tr for sa in part.subareas for tr in sa.trails]
    chk = checker.check_plan(sprayable=farm.sprayable, trails=trails, plans=plans, timeline=tl,
                             graph=graph, fleet=fleet)
    timings["check_s"] = time.perf_counter() - t
    timings["total_s"] = time.perf_counter() - t_all
    if not chk.ok:
        raise PlanCheckError(
            "The plan checker rejected the plan, so nothing was written: " + "; ".join(chk.failures())
        )
    progress.set_fraction(1.0)
    return MissionResult(farm, graph, part, plans, ga_plans, refine, stops, tour, tl, chk, settings,
                         depot_xy, warnings, timings)


def _line_rows_coords(frame, xy) -> list[tuple[float, float]]:
    return frame.points_to_input(xy)


def _polyline_length(xy) -> float:
    import math

    return float(sum(math.dist(a, b) for a, b in zip(xy[:-1], xy[1:])))


def car_legs(res: MissionResult) -> list[dict[str, Any]]:
    """The car's route cut into legs that cover the whole mission, in time order.

    Legs alternate: the drive to a sub-area (``from_subarea`` the previous one, None for
    the depot), then the spell at it (take-off stop, drive to the landing stop, service),
    and finally the drive back to the depot. Parked spells are repeated points with
    increasing time.
    """
    route = list(res.timeline.car_route)
    bounds: list[tuple[float, float, Any, Any]] = []
    prev = None
    t_prev = route[0][2] if route else 0.0
    for st in res.timeline.subareas:
        sid = st.subarea_id
        bounds.append((t_prev, st.car_arrive_s, prev, sid))
        bounds.append((st.car_arrive_s, st.service_end_s, sid, sid))
        prev, t_prev = sid, st.service_end_s
    bounds.append((t_prev, route[-1][2] if route else t_prev, prev, None))
    legs = []
    for k, (a, b, frm, to) in enumerate(bounds, start=1):
        pts = [p for p in route if a - 1e-9 <= p[2] <= b + 1e-9]
        if not pts:
            # a zero-length drive: the car is already where the leg ends
            here = min(route, key=lambda p: abs(p[2] - a))
            pts = [(here[0], here[1], a)]
        if len(pts) == 1:
            pts = [pts[0], (pts[0][0], pts[0][1], b)]
        xy = [(p[0], p[1]) for p in pts]
        legs.append({"leg": k, "from_subarea": frm, "to_subarea": to, "xy": xy,
                     "t": [p[2] for p in pts], "length_m": _polyline_length(xy)})
    return legs


def mission_rows(res: MissionResult) -> dict[str, list[Row]]:
    """The output layers of ``planmission`` (see the README's output contract), input CRS."""
    from shapely.geometry import LineString, Point, shape
    from shapely.geometry import mapping as _mapping

    frame = res.farm.frame
    order = {sid: i + 1 for i, sid in enumerate(res.tour.order)}
    out: dict[str, list[Row]] = {k: [] for k in ("SUBAREAS", "TRAILS", "UAV_PATHS", "CAR_ROUTE", "STOPS")}
    for sa in res.partition.subareas:
        geom = frame.to_input(shape(_mapping(sa.geometry)))
        out["SUBAREAS"].append(Row(geom, {"subarea_id": sa.subarea_id, "visit_order": order[sa.subarea_id],
                                          "area_m2": round(sa.area, 2), "n_trails": len(sa.trails)}))
    for sid in res.tour.order:
        for s in res.plans[sid].sorties:
            for seq, v in enumerate(s.visits, start=1):
                xy = _line_rows_coords(frame, v.path)
                out["TRAILS"].append(Row(LineString(xy), {
                    "trail_id": v.trail_id, "subarea_id": sid, "uav": s.uav, "seq": seq,
                    "length_m": round(v.spray_length, 3)}))
    for ts in res.timeline.sorties:
        xy = _line_rows_coords(frame, ts.coords)
        out["UAV_PATHS"].append(Row(LineString(xy), {
            "subarea_id": ts.subarea_id, "uav": ts.uav, "start_s": round(ts.times[0], 3),
            "end_s": round(ts.times[-1], 3), "length_m": round(ts.length, 3),
            "spray_m": round(ts.spray_length, 3)}, m=tuple(ts.times)))
    for leg in car_legs(res):
        xy = _line_rows_coords(frame, leg["xy"])
        out["CAR_ROUTE"].append(Row(LineString(xy), {
            "leg": leg["leg"], "from_subarea": leg["from_subarea"], "to_subarea": leg["to_subarea"],
            "length_m": round(leg["length_m"], 3)}, m=tuple(leg["t"])))
    for stop in res.timeline.stops:
        (x, y), = frame.points_to_input([stop.point])
        out["STOPS"].append(Row(Point(x, y), {"subarea_id": stop.subarea_id, "kind": stop.kind,
                                              "arrive_s": round(stop.arrive_s, 3),
                                              "depart_s": round(stop.depart_s, 3)}))
    return out


def mission_summary(res: MissionResult) -> dict[str, Any]:
    """The figures `make demo`, the log and the report lead with."""
    sorties = [s for p in res.plans.values() for s in p.sorties]
    transit = sum(s.transit_length for s in sorties)
    flown = sum(s.length for s in sorties)
    return {
        "SUBAREA_COUNT": len(res.partition.subareas),
        "SORTIE_COUNT": len(sorties),
        "MISSION_TIME_S": round(res.timeline.mission_s, 1),
        "MISSION_LOWER_BOUND_S": round(res.timeline.lower_bound_s, 1),
        "COVERAGE": round(res.check.coverage, 5),
        "OVERSPRAY": round(res.check.overspray, 6),
        "TRANSIT_SHARE": round(transit / flown, 4) if flown else 0.0,
        "CAR_DISTANCE_M": round(res.timeline.car_distance_m, 1),
        "PLANNING_TIME_S": round(res.timings.get("total_s", 0.0), 2),
    }
