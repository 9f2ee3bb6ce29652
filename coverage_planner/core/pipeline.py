"""The mission in one page: the planning core's steps in the paper's order.

:func:`plan_mission` is the one entry point the QGIS floor calls for the whole plan:
prepare -> partition -> per sub-area UAV plan (trails, GA, access points) -> car stops and
tour -> timeline -> check. Each step is a function of the core taking and returning frozen
results in the local metric frame (:mod:`steps` holds those the stage algorithms share);
:func:`mission_rows` turns the result into the output layers of :mod:`outputs`.
:func:`run_trails` is the ``generatetrails`` algorithm without QGIS.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field, replace
from typing import Any, Mapping, Sequence

import numpy as np
from shapely.geometry.base import BaseGeometry

from . import outputs
from .access import RefineReport
from .checker import PlanCheck, check_plan
from .cycles import Cycles, MissionBound, check_cycle, join_cycles, joined_refine, mission_bound, paper_cycles
from .cycles import describe as describe_cycles
from .errors import InputError, PlanCheckError, RoadError, Text, coded, feature_label, joined
from .fanout import plan_subareas
from .geometry import Farm, prepare_farm
from .model import NARROW_MODES, PATTERNS, CarTour, Fleet, MissionSettings, Point, SubAreaStops, Trail, UavPlan
from .outputs import CarRouteLeg, Row
from .parallel import Execution, WorkerPool, open_pool
from .partition import PartitionResult
from .progress import NullProgress, Progress, SubProgress, begin_step, check_canceled
from .roads import RoadGraph
from .steps import (
    RoadIn,
    SubAreaPlan,
    check_stop_clear,
    check_tank_reach,
    depot_point,
    field_covered,
    plan_car,
    point_xy,
    road_graph,
    with_no_fly,
)
from .timeline import MissionTimeline

FeatureIn = tuple[Any, BaseGeometry | None]  # (feature id, geometry) in the input CRS


@dataclass(frozen=True)
class FieldTrails:
    """What :func:`run_trails` made of one field."""

    field_fid: Any
    trails: int
    length_m: float
    turns: int
    sprayable_m2: float
    skipped: bool
    coverage: float | None = None
    overspray: float | None = None
    raw_share: float | None = None


@dataclass(frozen=True)
class TrailStageResult:
    """The ``generatetrails`` rows and the whole farm's figures (area-weighted over fields)."""

    rows: tuple[Row, ...]
    coverage: float
    overspray: float
    raw_share: float
    sprayable_area: float
    coverable_area: float
    total_length: float
    total_turns: int
    warnings: tuple[str, ...] = ()
    per_field: tuple[FieldTrails, ...] = ()
    narrow_area: float = 0.0  # m² left unsprayed because narrower than one swath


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
    """Trails for every field: the ``generatetrails`` algorithm without QGIS.

    Raises
    ------
    InputError : a bad swath width, pattern or narrow mode; unusable fields (named).
    """
    from .trails import coverage_stats, offset_trails, trail_metrics, zigzag_trails

    progress = progress or NullProgress()
    if not (isinstance(swath_width, (int, float)) and swath_width > 0):
        raise InputError.coded("SWATH_WIDTH_POSITIVE", "SWATH_WIDTH must be greater than 0 m (got {value!r}).",
                               value=swath_width)
    if pattern not in PATTERNS:
        raise InputError.coded("PATTERN", "PATTERN must be one of {choices} (got {value!r}).",
                               choices=", ".join(PATTERNS), value=pattern)
    if narrow not in NARROW_MODES:
        raise InputError.coded("NARROW_PARTS", "NARROW_PARTS must be one of {choices} (got {value!r}).",
                               choices=", ".join(NARROW_MODES), value=narrow)
    farm = prepare_farm(fields, obstacles, crs=crs)
    warnings = list(farm.notes)
    rows: list[Row] = []
    next_id = 1
    cov_num = cov_den = over_num = raw_num = spray_den = 0.0
    total_len = 0.0
    total_turns = 0
    narrow_area = 0.0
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
        narrow_area += float(getattr(res, "narrow_area", 0.0))
        flen = 0.0
        fturns = 0
        for t in res.trails:
            m = trail_metrics(t.coords, t.closed)
            flen += m.length
            fturns += m.turns
            rows.append(outputs.generated_trail_row(farm.frame, t, fa.fid, pattern, m))
        next_id += len(res.trails)
        total_len += flen
        total_turns += fturns
        info = FieldTrails(fa.fid, len(res.trails), flen, fturns, fa.sprayable.area, res.skipped)
        if with_coverage and res.trails:
            cs = coverage_stats(fa.sprayable, res.trails, swath_width)
            cov_num += cs.coverage * cs.coverable_area
            cov_den += cs.coverable_area
            over_num += cs.overspray * cs.sprayable_area
            raw_num += cs.raw_share * cs.sprayable_area
            spray_den += cs.sprayable_area
            info = FieldTrails(fa.fid, len(res.trails), flen, fturns, fa.sprayable.area, res.skipped,
                               cs.coverage, cs.overspray, cs.raw_share)
        elif with_coverage:
            spray_den += fa.sprayable.area
        per_field.append(info)
    progress.set_fraction(1.0)
    return TrailStageResult(
        rows=tuple(rows),
        coverage=cov_num / cov_den if cov_den else 0.0,
        overspray=over_num / spray_den if spray_den else 0.0,
        raw_share=raw_num / spray_den if spray_den else 0.0,
        sprayable_area=spray_den,
        coverable_area=cov_den,
        total_length=total_len,
        total_turns=total_turns,
        warnings=tuple(warnings),
        per_field=tuple(per_field),
        narrow_area=narrow_area,
    )


# ---------------------------------------------------------------------------- the mission


@dataclass(frozen=True)
class Prepared:
    """The farm in the local frame, the road graph, the depot and where the car may park."""

    farm: Farm
    graph: RoadGraph
    depot: Point  # the road node the car starts from
    candidates: np.ndarray  # (n, 2) parking nodes on the depot's piece of the road network
    warnings: tuple[str, ...]
    settings: MissionSettings | None = None  # the settings with the farm's NO_FLY areas in the fleet


@dataclass(frozen=True)
class MissionResult:
    """A checked plan and everything the outputs and the report are made from."""

    farm: Farm
    graph: RoadGraph
    partition: PartitionResult
    plans: Mapping[int, UavPlan]  # final: chosen stops, refined access points
    ga_plans: Mapping[int, UavPlan]  # before the MIQP (with the witness stop)
    refine: Mapping[int, RefineReport]
    stops: Mapping[int, SubAreaStops]
    tour: CarTour
    timeline: MissionTimeline
    check: PlanCheck
    settings: MissionSettings
    depot: Point
    warnings: tuple[str, ...] = ()
    timings: dict = field(default_factory=dict, compare=False)
    cycles: Cycles | None = None  # the battery cycles (CYCLE); None: one per sub-area

    @property
    def trails(self) -> list[Trail]:
        return [t for sa in self.partition.subareas for t in sa.trails]


def with_farm_no_fly(farm: Farm, settings: MissionSettings) -> MissionSettings:
    """The settings whose fleet flies round the farm's NO_FLY areas (grown by CLEARANCE)."""
    if not farm.no_fly:
        return settings
    return with_no_fly(farm.no_fly, settings, farm.sprayable if farm.area > 0 else None)


def prepare_mission(fields: Sequence[FeatureIn], obstacles: Sequence[FeatureIn], roads: Sequence[RoadIn],
                    depot: BaseGeometry | None, *, crs: str, settings: MissionSettings,
                    progress: Progress, no_fly: Sequence[FeatureIn] = ()) -> Prepared:
    """Fields and roads in the local frame, the depot on the roads, and the parking candidates.

    ``no_fly`` (NO_FLY) areas grown by CLEARANCE are not sprayed, and the fleet of the returned
    ``settings`` flies round them; road places inside them are no stops.

    Raises
    ------
    InputError : nothing left to spray; a field the NO_FLY areas cover whole; a DEPOT inside one.
    RoadError : no parking place on the depot's piece of the road network, or fields only
        roads on another piece reach (named).
    """
    farm = prepare_farm(fields, obstacles, crs=crs, no_fly=no_fly, no_fly_grow=settings.fleet.clearance)
    settings = with_farm_no_fly(farm, settings)
    warnings = list(farm.notes)
    _check_no_fly_cover(farm, obstacles_only=prepare_farm(fields, obstacles, crs=crs) if farm.no_fly else None,
                        clearance=settings.fleet.clearance)
    if farm.area <= 0:
        raise InputError.coded("NOTHING_TO_SPRAY", "Nothing is left to spray: the obstacles cover every field.")
    check_tank_reach(farm, settings.fleet)
    warnings.extend(field_covered(fa.fid) for fa in farm.fields if fa.sprayable.is_empty)
    graph = road_graph(roads, farm.frame, settings)
    check_canceled(progress)
    # The depot: given, or the road node nearest the farm's centre on the main road network.
    dxy = point_xy(farm.frame.to_local(depot)) if depot is not None and not depot.is_empty else None
    if dxy is not None:
        check_stop_clear(settings.fleet, dxy, coded("THE_DEPOT_POINT", "The DEPOT point"))
    c = farm.sprayable.centroid
    depot_xy = depot_point(graph, dxy, (c.x, c.y), warn_m=settings.depot_snap_warn_m, warnings=warnings,
                           progress=progress, centre_label=coded("FARM_CENTRE", "the farm's centre"),
                           inside=[(fa.fid, fa.outline) for fa in farm.fields])
    dnode, _ = graph.snap([depot_xy])
    comp = int(graph.component[int(dnode[0])])
    candidates = graph.xy[graph.parking & (graph.component == comp)]
    if len(candidates) == 0:
        raise RoadError.coded("DEPOT_NO_PARKING",
                              "The depot's piece of the road network has no place where the car may park.")
    _check_fields_reachable(farm, graph, comp, settings.fleet)
    farm, left_out = leave_out_walled(farm, settings.fleet, candidates)
    warnings.extend(left_out)
    return Prepared(farm, graph, depot_xy, candidates, tuple(warnings), settings)


def leave_out_walled(farm: Farm, fleet: Fleet, candidates: np.ndarray) -> tuple[Farm, list[str]]:
    """Field parts the NO_FLY areas wall in (no way from any place the car may park) are left out,
    each named in a warning; when nothing is left, a named error.

    The free air is the farm's reach less the grown no-fly areas; a field part must share a piece of
    it with at least one parking place (a clearing inside a wood, with its track inside the wood, has none).

    Raises
    ------
    InputError : every field is walled in.
    """
    from dataclasses import replace

    import shapely
    import shapely.ops
    from shapely.geometry import MultiPolygon, Polygon

    if not fleet.has_no_fly or farm.area <= 0 or not len(candidates):
        return farm, []
    reach = shapely.box(*farm.sprayable.buffer(2.0 * fleet.comm_radius).bounds)
    free = reach.difference(fleet.no_fly.union)
    pieces = list(getattr(free, "geoms", [free]))
    tree = shapely.STRtree(pieces)
    with_car = set(int(i) for i in tree.query(shapely.points(candidates), predicate="intersects")[1])
    cand_tree = shapely.STRtree(shapely.points(candidates))
    radius = fleet.comm_radius
    within: dict[int, BaseGeometry] = {}

    def in_radio(part: BaseGeometry) -> bool:
        """Whether a UAV can fly into ``part`` from a parking place without leaving its radio range: some
        place within COMM_RADIUS sees the part straight, or shares with it a piece of the free air within
        COMM_RADIUS of it (the car waits at its stop while its UAVs fly)."""
        near = cand_tree.query(part, predicate="dwithin", distance=radius)
        order = sorted(int(i) for i in near)
        for i in order:
            s_xy = (float(candidates[i][0]), float(candidates[i][1]))
            p = shapely.ops.nearest_points(part, shapely.Point(s_xy))[0]
            if not fleet.no_fly.blocks(s_xy, (p.x, p.y)):
                return True
        for i in order:
            if i not in within:
                s_pt = shapely.Point(candidates[i])
                air = free.intersection(s_pt.buffer(radius, quad_segs=16))
                within[i] = next((g for g in getattr(air, "geoms", [air]) if g.intersects(s_pt)), Polygon())
            if within[i].intersects(part):
                return True
        return False

    fields, walled, far = [], [], []
    for fa in farm.fields:
        keep = []
        for part in fa.sprayable.geoms:
            hit = set(int(i) for i in tree.query(part.representative_point(), predicate="intersects"))
            if hit and not hit & with_car:
                walled.append(fa.fid)
            elif not in_radio(part):
                far.append(fa.fid)
            else:
                keep.append(part)
        fields.append(fa if len(keep) == len(fa.sprayable.geoms) else replace(fa, sprayable=MultiPolygon(keep)))
    walled = list(dict.fromkeys(walled))
    far = [fid for fid in dict.fromkeys(far) if fid not in walled]
    if walled and all(f.sprayable.is_empty for f in fields):
        raise InputError.coded(
            "WALLED_IN_ALL", "{names}: the NO_FLY areas, grown by CLEARANCE ({c:g} m), close every way into the field "
            "from the roads where the car may park, so no UAV can reach it: check NO_FLY (a wood drawn round the "
            "field, a gap narrower than twice CLEARANCE), lower CLEARANCE, or leave the field out.",
            names=_fields_named(walled + far), c=fleet.clearance)
    if far and all(f.sprayable.is_empty for f in fields):
        raise InputError.coded(
            "OUT_OF_RADIO_ALL", "{names}: the NO_FLY areas, grown by CLEARANCE ({c:g} m), close every way into the "
            "field that stays within COMM_RADIUS ({r:g} m) of a place on the roads where the car may park, so no UAV "
            "can reach it: check NO_FLY (a wood drawn round the field, a gap narrower than twice CLEARANCE), lower "
            "CLEARANCE, or leave the field out.", names=_fields_named(far), c=fleet.clearance, r=fleet.comm_radius)
    notes = [coded("WALLED_IN", "FIELDS feature {fid} is left out (all or part of it): the NO_FLY areas, grown by "
                   "CLEARANCE ({c:g} m), close every way into it from the roads where the car may park; check NO_FLY "
                   "(a wood drawn round the field, a gap narrower than twice CLEARANCE), lower CLEARANCE, or leave "
                   "the field out.", fid=fid, c=fleet.clearance) for fid in walled]
    notes += [coded("OUT_OF_RADIO", "FIELDS feature {fid} is left out (all or part of it): the NO_FLY areas, grown "
                    "by CLEARANCE ({c:g} m), close every way into it that stays within COMM_RADIUS ({r:g} m) of a "
                    "place on the roads where the car may park; check NO_FLY (a wood drawn round the field, a gap "
                    "narrower than twice CLEARANCE), lower CLEARANCE, or leave the field out.", fid=fid,
                    c=fleet.clearance, r=fleet.comm_radius) for fid in far]
    return replace(farm, fields=tuple(fields)), notes


def _fields_named(fids: Sequence[Any]) -> Text:
    """"FIELDS feature 3, FIELDS feature 7" (the first ten, then "and more")."""
    names = joined(", ", [feature_label("FIELDS", fid) for fid in fids[:10]])
    return coded("AND_MORE", "{names} and more", names=names) if len(fids) > 10 else names


def without_pieces(farm: Farm, pieces: Sequence[BaseGeometry]) -> Farm:
    """The farm with ``pieces`` (sub-areas the partition left out) no longer to spray."""
    from dataclasses import replace

    import shapely
    from shapely.geometry import MultiPolygon

    from .geometry import polygon_parts

    gone = shapely.union_all(list(pieces)).buffer(1e-3, join_style="mitre")
    fields = []
    for fa in farm.fields:
        if fa.sprayable.is_empty or not fa.sprayable.intersects(gone):
            fields.append(fa)
            continue
        fields.append(replace(fa, sprayable=MultiPolygon(polygon_parts(fa.sprayable.difference(gone)))))
    return replace(farm, fields=tuple(fields))


def _check_no_fly_cover(farm: Farm, *, obstacles_only: Farm | None, clearance: float) -> None:
    """A field that the NO_FLY areas (grown by CLEARANCE) cover whole is refused by name."""
    if obstacles_only is None:
        return
    gone = [fa.fid for fa, fo in zip(farm.fields, obstacles_only.fields)
            if fa.sprayable.is_empty and not fo.sprayable.is_empty]
    if gone:
        raise InputError.coded(
            "NO_FLY_COVERS_FIELD", "{names}: the NO_FLY areas, grown by CLEARANCE ({c:g} m), cover the whole field, so "
            "no UAV may spray it: leave it out of FIELDS, check that NO_FLY holds only buildings, woods and corridors "
            "(not the fields), or lower CLEARANCE.", names=_fields_named(gone), c=clearance)


def no_trail_message(farm: Farm, fleet: Fleet) -> Text:
    """Why a farm has no trail at all, naming its fields and what to change."""
    names = joined(", ", [coded("FEATURE_AREA", "{label} ({area:,.0f} m²)", label=feature_label("FIELDS", fa.fid),
                                area=fa.sprayable.area) for fa in farm.fields if not fa.sprayable.is_empty])
    return coded("NO_TRAIL_ANYWHERE", "No trail fits in any field: {names} is narrower than one {w:g} m swath "
                 "everywhere (or smaller than one swath square). Check SWATH_WIDTH (metres, e.g. 6.5 for a DJI T16), "
                 "or that FIELDS holds the fields and not their outlines as thin slivers.", names=names,
                 w=fleet.swath_width)


def _check_fields_reachable(farm: Farm, graph: RoadGraph, comp: int, fleet: Fleet) -> None:
    """Fields near roads the car cannot reach from the depot: say so, rather than "too far"."""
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
            stranded.append(coded("FIELD_STRANDED", "field {fid} (the nearest road the car can reach from the depot "
                                  "is {d:,.0f} m away)", fid=fa.fid, d=float(d_here.min())))
    if stranded:
        raise RoadError.coded(
            "FIELDS_UNREACHABLE", "The car cannot reach every field from the depot: the roads next to {which} are on "
            "a piece of the road network not connected to the depot's. Join the pieces in ROADS (a missing track or a "
            "junction without a shared vertex), or plan those fields separately.", which=joined("; ", stranded))


#: plan_mission's named steps and the share of its progress each takes: (key, start, end).
MISSION_STEPS: tuple[tuple[str, float, float], ...] = (
    ("prepare", 0.0, 0.02),
    ("partition", 0.02, 0.3),
    ("uavs", 0.3, 0.8),
    ("car", 0.8, 0.95),
    ("check", 0.95, 1.0),
)
_SPAN = {key: (start, end) for key, start, end in MISSION_STEPS}


def plan_mission(
    fields: Sequence[FeatureIn],
    obstacles: Sequence[FeatureIn],
    roads: Sequence[RoadIn],
    depot: BaseGeometry | None,
    *,
    crs: str,
    settings: MissionSettings | None = None,
    progress: Progress | None = None,
    no_fly: Sequence[FeatureIn] = (),
    execution: Execution | WorkerPool | None = None,
) -> MissionResult:
    """The whole plan: prepare, partition, per sub-area UAV plan, car stops and tour, timeline, check.

    All geometry is in ``crs`` (the QGIS floor reprojects every layer into the FIELDS CRS).
    ``no_fly``: the NO_FLY polygons (buildings, woods, corridors), flown round at CLEARANCE.
    ``execution`` (WORKERS, ENGINE; default one worker, here) is where the partition's fitness
    evaluations and feasibility checks and the sub-areas' UAV plans run: one pool of workers,
    started as the plan starts (or an open :class:`parallel.WorkerPool`, kept open). The plan
    is the same whatever it is.

    Raises
    ------
    PlanningError : a subclass with an actionable message (bad input, infeasible fleet, roads).
    PlanCheckError : the finished plan fails a check (it is never returned).
    """
    settings = settings or MissionSettings()
    settings = replace(settings, cycle=check_cycle(settings.cycle))
    progress = progress or NullProgress()
    with open_pool(execution) as workers:  # spawned now: they start up while the farm is prepared
        return _plan_mission(fields, obstacles, roads, depot, crs, settings, progress, no_fly, workers)


def _plan_mission(fields: Sequence[FeatureIn], obstacles: Sequence[FeatureIn], roads: Sequence[RoadIn],
                  depot: BaseGeometry | None, crs: str, settings: MissionSettings, progress: Progress,
                  no_fly: Sequence[FeatureIn], workers: WorkerPool) -> MissionResult:
    """:func:`plan_mission` on open workers."""
    from .partition import partition_farm

    fleet = settings.fleet
    timings: dict[str, float] = {}
    t_all = t = time.perf_counter()

    # 0. the farm and the roads in the local frame; the depot
    begin_step(progress, "prepare")
    prep = prepare_mission(fields, obstacles, roads, depot, crs=crs, settings=settings, progress=progress,
                           no_fly=no_fly)
    farm, graph = prep.farm, prep.graph
    settings = prep.settings
    fleet = settings.fleet
    timings["prepare_s"] = time.perf_counter() - t

    # 1. partition into sub-areas, each with its trails and a stop that proves it feasible
    t = time.perf_counter()
    begin_step(progress, "partition")
    part = partition_farm(
        [(fa.fid, fa.sprayable) for fa in farm.fields if not fa.sprayable.is_empty],
        fleet, stop_candidates=prep.candidates, seed=settings.seed,
        population=settings.partition_population, iterations=settings.partition_iterations,
        progress=SubProgress(progress, *_SPAN["partition"]), workers=workers,
    )
    if part.left_out:
        farm = without_pieces(farm, part.left_out)
    if not any(sa.trails for sa in part.subareas):
        if part.left_out:
            raise InputError.of(part.warnings[0])
        raise InputError.of(no_trail_message(farm, fleet))
    timings["partition_s"] = time.perf_counter() - t
    progress.info(coded("PARTITION_DONE", "Partition: {n} sub-areas (the paper's count {paper}) in {s:.1f} s.",
                        n=part.n_final, paper=part.n_initial, s=timings["partition_s"]))

    # 2. per sub-area: UAV plan from the witness stop (RKGA + OR-Tools), then the access-point MIQP,
    #    on as many workers as `execution` gives (each sub-area seeded from SEED and its id)
    t = time.perf_counter()
    begin_step(progress, "uavs")
    uav: dict[int, SubAreaPlan] = plan_subareas(
        [(sa.subarea_id, sa.trails, stop) for sa, stop in zip(part.subareas, part.stops)], settings,
        workers, SubProgress(progress, *_SPAN["uavs"]))
    timings["uav_s"] = time.perf_counter() - t

    # 3. the car: stops under radio range and battery, the tour over sub-areas, the timeline
    t = time.perf_counter()
    begin_step(progress, "car")
    witnesses = {sa.subarea_id: stop for sa, stop in zip(part.subareas, part.stops)}
    c0, c1 = _SPAN["car"]
    cmid = c0 + 0.7 * (c1 - c0) if settings.cycle == "needed" else c1
    car = plan_car(graph, {sid: u.plan for sid, u in uav.items()}, prep.depot, settings, witnesses=witnesses,
                   area_m2=farm.area, progress=SubProgress(progress, c0, cmid), workers=workers)
    refine = {s: u.refine for s, u in uav.items()}
    if settings.cycle == "needed":
        # battery cycles over several sub-areas where the fleet can fly on (docs/cycles.md)
        part, car, cycles = join_cycles(graph, part, car, settings, prep.depot, area_m2=farm.area,
                                        progress=SubProgress(progress, cmid, c1), workers=workers)
        refine = joined_refine(refine, cycles)
    else:
        cycles = paper_cycles(car.tour.order)
    progress.info(describe_cycles(cycles))
    timings["car_s"] = time.perf_counter() - t

    # 4. the checker: the plan is returned only if every promise holds
    t = time.perf_counter()
    begin_step(progress, "check")
    trails = [tr for sa in part.subareas for tr in sa.trails]
    chk = check_plan(sprayable=farm.sprayable, trails=trails, plans=car.plans, timeline=car.timeline,
                     graph=graph, fleet=fleet, workers=workers)
    timings["check_s"] = time.perf_counter() - t
    timings["total_s"] = time.perf_counter() - t_all
    if not chk.ok:
        raise PlanCheckError.coded("PLAN_CHECK", "The plan checker rejected the plan, so nothing was written: "
                                   "{problems}", problems=joined("; ", chk.failures()))
    progress.set_fraction(1.0)
    return MissionResult(
        farm=farm, graph=graph, partition=part, plans=car.plans, ga_plans={s: u.ga for s, u in uav.items()},
        refine=refine, stops=car.stops, tour=car.tour, timeline=car.timeline,
        check=chk, settings=settings, depot=prep.depot, warnings=prep.warnings + tuple(part.warnings),
        timings=timings, cycles=cycles)


def car_legs(res: MissionResult) -> list[CarRouteLeg]:
    """The car's route of a mission cut into legs (see :func:`outputs.car_legs`)."""
    return outputs.car_legs(res.timeline)


def mission_rows(res: MissionResult) -> dict[str, list[Row]]:
    """The output layers of ``planmission`` (:data:`outputs.MISSION_LAYERS`), input CRS."""
    frame = res.farm.frame
    rows = {"SUBAREAS": outputs.subarea_rows(res.partition, res.tour.order, frame),
            "TRAILS": outputs.flown_trail_rows(res.plans, res.tour.order, frame)}
    rows.update(outputs.car_rows(res.timeline, frame, res.settings.fleet))
    rows["NO_SPRAY"] = outputs.no_spray_rows(res.farm, res.settings.fleet.clearance, frame)
    return {name: rows[name] for name in outputs.MISSION_LAYERS}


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
        **bound_summary(res),
    }


def mission_bound_of(res: MissionResult) -> MissionBound:
    """T* of the plan and what its gap is made of (:func:`cycles.mission_bound`)."""
    spray_m = sum(s.spray_length for p in res.plans.values() for s in p.sorties)
    return mission_bound(res.timeline, res.settings.fleet, res.settings.car, spray_m)


def bound_summary(res: MissionResult) -> dict[str, Any]:
    """The figures of T* and the gap that planmission returns."""
    b = mission_bound_of(res)
    cyc = res.cycles or paper_cycles(res.tour.order)
    return {
        "CYCLE_COUNT": len(cyc.groups),
        "MISSION_BOUND_S": round(b.bound_s, 1),
        "MISSION_OVER_BOUND": round(b.ratio, 4),
        "GAP_SWAPS_S": round(b.swaps_s, 1),
        "GAP_CAR_ALONE_S": round(b.car_alone_s, 1),
        "GAP_TRANSIT_S": round(b.transit_s, 1),
        "GAP_WAITING_S": round(b.waiting_s, 1),
    }
