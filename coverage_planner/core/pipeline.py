"""The stages in order: the one entry point the QGIS floor calls.

Each ``run_*`` function takes plain geometry in the input CRS, plans in the local metric
frame, and returns plain rows (geometry back in the input CRS plus attributes), so the
QGIS floor only converts features and writes sinks.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Sequence

from shapely.geometry import LineString
from shapely.geometry.base import BaseGeometry

from .errors import InputError
from .geometry import prepare_farm
from .progress import NullProgress, Progress, SubProgress, check_canceled

PATTERNS = ("offset", "zigzag")
NARROW_MODES = ("skip", "centreline")

FeatureIn = tuple[Any, BaseGeometry | None]


@dataclass(frozen=True)
class Row:
    """One output feature: geometry in the input CRS and its attributes."""

    geometry: BaseGeometry
    attributes: dict[str, Any]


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
    uav_population: int = 100
    uav_iterations: int = 3
    solve_time_limit_ms: int = 200
    miqp_time_limit_s: float = 3.0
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
    import math
    import time

    from . import access, assign, car, checker, partition, timeline
    from . import roads as roads_mod
    from .errors import PlanCheckError, RoadError
    from .model import CarSpec, Fleet

    settings = settings or MissionSettings()
    fleet = settings.fleet or Fleet()
    carspec = settings.car or CarSpec()
    progress = progress or NullProgress()
    timings: dict[str, float] = {}
    t_all = time.perf_counter()

    t = time.perf_counter()
    farm = prepare_farm(fields, obstacles, crs=crs)
    warnings = list(farm.notes)
    if farm.area <= 0:
        raise InputError("Nothing is left to spray: the obstacles cover every field.")
    frame = farm.frame
    kw = {} if settings.drivable is None else {"drivable": settings.drivable}
    graph = roads_mod.build_road_graph(_roads_local(roads, frame), **kw)
    timings["prepare_s"] = time.perf_counter() - t
    check_canceled(progress)

    # The depot: given, or the road node nearest the farm's centre on the main road network.
    if depot is not None and not depot.is_empty:
        dp = frame.to_local(depot)
        dxy = (float(dp.x), float(dp.y)) if dp.geom_type == "Point" else (float(dp.centroid.x), float(dp.centroid.y))
        nodes, dist = graph.snap([dxy])
        if not math.isfinite(float(dist[0])):
            raise RoadError("DEPOT cannot be snapped: the road graph has no node.")
        if float(dist[0]) > settings.depot_snap_warn_m:
            warnings.append(
                f"DEPOT is {float(dist[0]):,.0f} m from the nearest drivable road; the car starts from "
                "that road instead. Move the depot point onto the road network if that is wrong."
            )
            progress.warn(warnings[-1])
        depot_xy = graph.point(int(nodes[0]))
    else:
        c = farm.sprayable.centroid
        nodes, _ = graph.snap([(c.x, c.y)], component=graph.largest_component)
        depot_xy = graph.point(int(nodes[0]))
        progress.info(f"No DEPOT given: the car starts from the road node nearest the farm's centre "
                      f"({depot_xy[0]:.0f}, {depot_xy[1]:.0f} in the local frame).")
    dnode, _ = graph.snap([depot_xy])
    comp = int(graph.component[int(dnode[0])])
    candidates = graph.xy[graph.parking & (graph.component == comp)]
    if len(candidates) == 0:
        raise RoadError("The depot's piece of the road network has no place where the car may park.")

    # 1. partition (with trails and a feasibility witness per sub-area)
    t = time.perf_counter()
    part = partition.partition_farm(
        [(fa.fid, fa.sprayable) for fa in farm.fields if not fa.sprayable.is_empty],
        fleet, stop_candidates=candidates, seed=settings.seed,
        population=settings.partition_population, iterations=settings.partition_iterations,
        progress=SubProgress(progress, 0.0, 0.3),
    )
    warnings.extend(part.warnings)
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
