"""The stages one at a time: the plain-Python glue behind partitionfarm, planuavpaths, routecar.

``pipeline.plan_mission`` runs every stage in one call. These functions run one stage each,
so a user can look at (or edit) what a stage made before the next one runs: the partition
(sub-areas and the car stop that proves each feasible), the UAV plans of any sub-areas
(trails, sorties from a stop), and the car (stops on the roads, tour, timeline) for sorties
read back from layers. Each takes plain geometry in the input CRS, plans in the local
metric frame (:func:`geometry.prepare_farm` / :func:`geometry.local_frame`) and returns
:class:`pipeline.Row` lists in the input CRS, so the QGIS floor only converts features and
writes sinks.

What a stage promises is what the plan checker would check of its part:

* partition: every sub-area has a stop within radio range of all of it (less the
  partition's margin) and a set of at most K sorties from it that meet
  :meth:`Fleet.sortie_violations` (the core's witness);
* UAV paths: every trail flown once by one UAV, every sortie within both limits (car legs
  included), and every point of every sortie within ``comm_radius`` of the car parked at
  the stop (at both stops when a sub-area's take-off and landing differ: the car's drive
  between them is not known yet, so the UAVs must be in range of either);
* car: radio range at every moment with the car driving (the timeline's exact check), both
  limits with the new car legs, every trail once, the car on the roads, times increasing.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Any, Mapping, Sequence

import numpy as np
import shapely
from shapely.geometry import LineString, MultiPoint
from shapely.geometry.base import BaseGeometry

from . import outputs
from .checker import check_car_plan
from .errors import (
    GeometryError,
    InfeasibleError,
    InputError,
    PlanCheckError,
    RoadError,
    Text,
    coded,
    in_subarea,
    joined,
    subarea_label,
)
from .fanout import Recorder, TaskLog, run_in_order
from .geometry import Farm, LocalFrame, hull_points, local_frame, min_enclosing_circle, polygon_parts, prepare_farm
from .model import LENGTH_TOL, CarTour, Fleet, MissionSettings, Sortie, SubAreaStops, Trail, UavPlan, Visit
from .outputs import STOP_KINDS, Row
from .parallel import Execution
from .partition import PartitionResult
from .pipeline import FeatureIn
from .progress import NullProgress, Progress, check_canceled
from .roads import RoadGraph
from .sorties import dedupe_path
from .steps import (
    RoadIn,
    check_stop_clear,
    check_tank_reach,
    depot_point,
    field_covered,
    local_no_fly,
    main_parking,
    plan_car,
    plan_uavs,
    point_xy,
    road_graph,
    with_no_fly,
)
from .timeline import MissionTimeline

StopIn = tuple[Any, Any, BaseGeometry | None]  # (subarea_id, kind, point)
XY = tuple[float, float]  # a point (model.Point)
AttrFeatureIn = tuple[Any, BaseGeometry | None, Mapping[str, Any]]  # (fid, geometry, attributes)


# ---------------------------------------------------------------------------- shared helpers


def _whole(name: str, value: Any, lo: int, why: str = "") -> None:
    if not isinstance(value, (int, np.integer)) or isinstance(value, bool) or value < lo:
        raise InputError.coded("WHOLE_AT_LEAST", "{name} must be a whole number of at least {lo}{why} (got {value!r}).",
                               name=name, lo=lo, why=why, value=value)


def _positive(name: str, value: Any) -> None:
    if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
        raise InputError.coded("GREATER_THAN_0", "{name} must be greater than 0 (got {value!r}).", name=name,
                               value=value)


def _farthest(points: np.ndarray, stops: Sequence[XY]) -> tuple[float, XY]:
    """The largest distance from any of ``stops`` to any of ``points``, and that point."""
    best, at = 0.0, (float("nan"), float("nan"))
    for s in stops:
        d = np.hypot(points[:, 0] - s[0], points[:, 1] - s[1])
        k = int(np.argmax(d))
        if d[k] > best:
            best, at = float(d[k]), (float(points[k, 0]), float(points[k, 1]))
    return best, at


def _whole_number(v: Any) -> int | None:
    """``v`` as an int when it is a whole number (3, 3.0, "3"), else None (layers store ids as any of these)."""
    try:
        iv = int(v)
        return iv if v is not None and float(v) == iv else None
    except (TypeError, ValueError):
        return None


# ---------------------------------------------------------------------------- partition


@dataclass(frozen=True)
class PartitionStageResult:
    """The ``partitionfarm`` outputs (:data:`outputs.PARTITION_SUBAREAS`, :data:`outputs.PARTITION_STOPS`)
    and what they were made from."""

    subareas: list[Row]
    stops: list[Row]
    partition: PartitionResult  # local frame
    farm: Farm
    graph: RoadGraph | None
    warnings: tuple[str, ...] = ()
    timings: dict = field(default_factory=dict, compare=False)


def run_partition(
    fields: Sequence[FeatureIn],
    obstacles: Sequence[FeatureIn] = (),
    roads: Sequence[RoadIn] | None = None,
    *,
    crs: str,
    settings: MissionSettings | None = None,
    weights: Sequence[float] = (1.0, 1.0, 1.0),
    progress: Progress | None = None,
    no_fly: Sequence[FeatureIn] = (),
) -> PartitionStageResult:
    """Sub-areas of the farm, each with the car stop that proves it feasible (paper Section IV).

    Parameters
    ----------
    fields, obstacles : (feature id, polygon) pairs in ``crs``.
    roads : (line, highway class) pairs in ``crs``, or None. With roads the stop candidates
        are the parking nodes of the road graph's largest piece; without, the car may park
        anywhere (the stop is the centre of each sub-area's smallest enclosing circle).
    settings : fleet, seed and ``partition_population`` / ``partition_iterations``.
    weights : (W1, W2, W3) of the fitness, the paper's equation (1).
    progress : a fraction per GA generation; cancel is honoured.

    Raises
    ------
    InputError, GeometryError, FleetError : unusable inputs (named).
    InfeasibleError : a field no stop can serve (named, with the distance to the nearest road).
    RoadError : no drivable road in ``roads``.
    """
    from . import partition as partition_mod

    settings = settings or MissionSettings()
    progress = progress or NullProgress()
    _whole("PARTITION_POPULATION", settings.partition_population, 2)
    _whole("PARTITION_ITERATIONS", settings.partition_iterations, 1)
    w = tuple(weights)
    if len(w) != 3:
        raise InputError.coded("WEIGHTS_THREE", "The fitness has three weights W1, W2, W3 (got {n}).", n=len(w))
    for name, v in zip(("W1", "W2", "W3"), w):
        if not (isinstance(v, (int, float)) and math.isfinite(v) and v >= 0):
            raise InputError.coded("AT_LEAST_0", "{name} must be a number of at least 0 (got {value!r}).", name=name,
                                   value=v)
    if sum(w) <= 0:
        raise InputError.coded("WEIGHTS_ALL_0", "W1, W2 and W3 are all 0: at least one weight of the fitness must be "
                               "above 0.")
    timings: dict[str, float] = {}
    t = time.perf_counter()
    farm = prepare_farm(fields, obstacles, crs=crs, no_fly=no_fly, no_fly_grow=settings.fleet.clearance)
    settings = with_no_fly(farm.no_fly, settings, farm.sprayable if farm.area > 0 else None)
    check_tank_reach(farm, settings.fleet)
    warnings = list(farm.notes)
    if farm.area <= 0:
        raise InputError.coded("NOTHING_TO_SPRAY_NO_FLY", "Nothing is left to spray: the obstacles and NO_FLY areas "
                               "cover every field.")
    for fa in farm.fields:
        if fa.sprayable.is_empty:
            warnings.append(field_covered(fa.fid))
    graph = None
    candidates = None
    if roads is not None:
        graph = road_graph(roads, farm.frame, settings)
        candidates = graph.xy[main_parking(graph)]
        if graph.stats.components > 1:
            progress.info(coded("ROADS_PIECES", "ROADS has {n} pieces; the car parks on the largest ({km:.1f} km).",
                                n=graph.stats.components, km=graph.component_length[graph.largest_component] / 1000))
    timings["prepare_s"] = time.perf_counter() - t
    check_canceled(progress)
    t = time.perf_counter()
    part = partition_mod.partition_farm(
        [(fa.fid, fa.sprayable) for fa in farm.fields if not fa.sprayable.is_empty],
        settings.fleet, stop_candidates=candidates, seed=settings.seed,
        population=settings.partition_population, iterations=settings.partition_iterations,
        weights=w, progress=progress,
    )
    timings["partition_s"] = time.perf_counter() - t
    warnings.extend(part.warnings)
    sub_rows, stop_rows = outputs.partition_rows(part, farm.frame)
    progress.set_fraction(1.0)
    return PartitionStageResult(sub_rows, stop_rows, part, farm, graph, tuple(warnings), timings)


# ---------------------------------------------------------------------------- UAV paths


@dataclass(frozen=True)
class UavStageResult:
    """The ``planuavpaths`` outputs (:data:`outputs.FLOWN_TRAILS`, :data:`outputs.UAV_PATHS`) and
    what they were made from (local frame)."""

    trails: list[Row]
    uav_paths: list[Row]
    plans: Mapping[int, UavPlan]  # refined access points
    subarea_trails: Mapping[int, tuple[Trail, ...]]
    stops: Mapping[int, tuple[XY, XY]]  # (take-off, landing)
    stop_source: Mapping[int, str]  # "STOPS" | "road" | "circle" (smallest enclosing circle, or centroid)
    radio: Mapping[int, float]  # farthest distance (m) of a sortie point from the car
    frame: LocalFrame
    warnings: tuple[str, ...] = ()
    timings: dict = field(default_factory=dict, compare=False)


def _subarea_ids(subareas: Sequence[FeatureIn], subarea_ids: Sequence[Any] | None) -> list[int]:
    raw = [fid for fid, _ in subareas] if subarea_ids is None else list(subarea_ids)
    if len(raw) != len(subareas):
        raise InputError.coded("SUBAREA_IDS_COUNT", "{n} sub-area ids for {m} sub-areas.", n=len(raw),
                               m=len(subareas))
    ids: list[int] = []
    for (fid, _), v in zip(subareas, raw):
        iv = _whole_number(v)
        if iv is None:
            raise InputError.coded("SUBAREA_ID_NOT_WHOLE", "SUBAREAS feature {fid}: subarea_id is {value!r}, not a "
                                   "whole number: number the sub-areas 1, 2, ... (or delete the subarea_id field to "
                                   "use the feature ids).", fid=fid, value=v)
        ids.append(iv)
    seen: dict[int, Any] = {}
    for (fid, _), sid in zip(subareas, ids):
        if sid in seen:
            raise InputError.coded("SUBAREA_ID_TWICE", "SUBAREAS features {a} and {b} both have subarea_id {sid}: "
                                   "every sub-area needs its own id.", a=seen[sid], b=fid, sid=sid)
        seen[sid] = fid
    return ids


def _stops_by_subarea(stops: Sequence[StopIn], frame: LocalFrame, ids: set[int],
                      warnings: list[str]) -> dict[int, tuple[XY, XY]]:
    """STOPS points per sub-area: (take-off, landing), local frame."""
    got: dict[int, dict[str, XY]] = {}
    unknown: set[Any] = set()
    for k, (sid_raw, kind_raw, geom) in enumerate(stops, start=1):
        if geom is None or geom.is_empty:
            raise GeometryError.coded("STOP_NO_POINT", "STOPS feature {k} has no point: delete it or draw the stop.",
                                      k=k)
        sid = _whole_number(sid_raw)
        if sid is None:
            raise InputError.coded("STOP_SUBAREA_ID", "STOPS feature {k}: subarea_id is {value!r}; each stop needs the "
                                   "subarea_id of its sub-area (the STOPS output of partitionfarm has it).", k=k,
                                   value=sid_raw)
        kind = (str(kind_raw).strip().lower() if kind_raw is not None else "")
        if kind not in ("",) + STOP_KINDS:
            raise InputError.coded("STOP_KIND", "STOPS feature {k}: kind is {value!r}; it must be takeoff, landing, or "
                                   "empty (both).", k=k, value=kind_raw)
        if sid not in ids:
            unknown.add(sid)
            continue
        xy = point_xy(frame.to_local(geom))
        for kd in ((kind,) if kind else STOP_KINDS):
            prev = got.setdefault(sid, {}).get(kd)
            if prev is not None and math.dist(prev, xy) > LENGTH_TOL:
                if kd == "takeoff":
                    raise InputError.coded("STOPS_TWO_TAKEOFF", "STOPS has two takeoff points for sub-area {sid}: "
                                           "keep one.", sid=sid)
                raise InputError.coded("STOPS_TWO_LANDING", "STOPS has two landing points for sub-area {sid}: keep "
                                       "one.", sid=sid)
            got[sid][kd] = xy
    if unknown:
        warnings.append(coded("STOPS_UNKNOWN", "STOPS has points for sub-area(s) {ids}, which are not in SUBAREAS: "
                              "ignored.", ids=", ".join(str(s) for s in sorted(unknown))))
    out = {}
    for sid, d in got.items():
        t = d.get("takeoff", d.get("landing"))
        la = d.get("landing", t)
        out[sid] = (t, la)
    return out


def _nearest_road_stop(graph, parking: np.ndarray, area: BaseGeometry) -> tuple[XY, float]:
    """The parking node nearest the sub-area as a whole: the one whose farthest distance to
    the sub-area (a vertex of its convex hull) is smallest. Returns it and that distance."""
    hull = area.convex_hull
    hv = np.asarray(hull.exterior.coords if hull.geom_type == "Polygon" else hull.coords, dtype=float)
    xy = graph.xy[parking]
    worst = np.zeros(len(xy))
    for p in hv:
        np.maximum(worst, np.hypot(xy[:, 0] - p[0], xy[:, 1] - p[1]), out=worst)
    k = int(np.argmin(worst))
    return graph.point(int(parking[k])), float(worst[k])


def subarea_trails(area: BaseGeometry, fleet: Fleet, *, subarea_id: int, first_id: int = 1,
                   ) -> tuple[tuple[Trail, ...], list[str]]:
    """The trail stage for one sub-area: offset trails per piece, long ones cut into arcs.

    Returns the trails (ids from ``first_id``) and the trail stage's warnings, worded for the
    sub-area.
    """
    from .sorties import split_long_trails
    from .trails import offset_trails

    trails: list[Trail] = []
    warnings: list[str] = []
    next_id = first_id
    for piece in polygon_parts(area):
        res = offset_trails(piece, fleet.swath_width, field_id=subarea_id, first_id=next_id)
        trails.extend(res.trails)
        # the trail stage names the piece's field; here it is the sub-area
        warnings.extend(in_subarea(subarea_id, w.params["message"]) if getattr(w, "code", None) == "IN_FIELD"
                        else w for w in res.warnings)
        if res.trails:
            next_id = max(int(t.trail_id) for t in trails) + 1
    if not trails:
        return (), warnings
    return tuple(split_long_trails(trails, fleet, first_id=next_id)), warnings


def sortie_radio_m(sortie: Sortie, stops: Sequence[XY], fleet: Fleet | None = None) -> tuple[float, XY]:
    """Farthest distance (m) of any point of the sortie (as ``fleet`` flies it, round the no-fly
    areas) from the car parked at any of ``stops``.

    The sortie is a polyline, and the distance from a fixed point is largest at a vertex, so
    the vertices give the exact figure.
    """
    wp = fleet.flight_path(sortie) if fleet is not None else sortie.waypoints()
    pts = np.array([p for p, _ in wp], dtype=float)
    return _farthest(pts, stops)


def _where(frame: LocalFrame, xy: XY) -> str:
    """A local point as layer coordinates, for messages."""
    (x, y), = frame.points_to_input([xy])
    return f"({x:.6f}, {y:.6f})" if abs(x) <= 360 and abs(y) <= 90 else f"({x:.1f}, {y:.1f})"


def _radio_error(sid: int, dist: float, at: XY, fleet: Fleet, frame: LocalFrame, what: Text) -> InfeasibleError:
    return InfeasibleError.coded(
        "STAGE_RADIO", "sub-area {sid}: {what} {d:,.0f} m from the car's stop, beyond the {radius:,.0f} m radio range "
        "(COMM_RADIUS), at {at} in the layer's CRS. Give the sub-area a stop nearer its middle (STOPS or ROADS), make "
        "it smaller, or raise COMM_RADIUS if your radios reach farther.", sid=sid, what=what, d=dist,
        radius=fleet.comm_radius, at=_where(frame, at))


def _stop_candidates(sid: int, area: BaseGeometry, given: Mapping[int, tuple[XY, XY]], graph: RoadGraph | None,
                     parking: np.ndarray | None) -> tuple[list[tuple[XY, XY]], str]:
    """(take-off, landing) pairs to plan a sub-area from, best first, and where they come from."""
    if sid in given:
        return [given[sid]], "STOPS"
    if graph is not None:
        takeoff, _ = _nearest_road_stop(graph, parking, area)
        return [(takeoff, takeoff)], "road"
    # What partitionfarm proves a sub-area feasible from when the car may park anywhere: the
    # centre of its smallest enclosing circle (nearest to all of it), else its centroid.
    return [(p, p) for p in free_stop_candidates(area)], "circle"


def _stop_phrase(source: str, first: bool) -> str:
    """Where a sub-area takes off from, for the log (``first``: the first candidate was kept)."""
    if source == "road":
        return coded("STOP_FROM_ROAD", "the parking place on ROADS nearest the whole sub-area")
    if first:
        return coded("STOP_FROM_CIRCLE", "the centre of its smallest enclosing circle (no STOPS and no ROADS: the car "
                     "is assumed to park there)")
    return coded("STOP_FROM_CENTROID", "its centroid (no STOPS and no ROADS: the car is assumed to park there)")


def run_uav_paths(
    subareas: Sequence[FeatureIn],
    obstacles: Sequence[FeatureIn] = (),
    stops: Sequence[StopIn] | None = None,
    roads: Sequence[RoadIn] | None = None,
    *,
    crs: str,
    subarea_ids: Sequence[Any] | None = None,
    settings: MissionSettings | None = None,
    progress: Progress | None = None,
    no_fly: Sequence[FeatureIn] = (),
    execution: Execution | None = None,
) -> UavStageResult:
    """Trails and UAV sorties for each sub-area, from one car stop (paper Sections V-VI).

    Parameters
    ----------
    subareas : (feature id, polygon) pairs in ``crs``: partitionfarm's sub-areas or any polygons.
    obstacles : (feature id, polygon) pairs; subtracted from the sub-areas.
    stops : (subarea_id, kind, point) triples in ``crs``; kind takeoff, landing or None (both).
    roads : (line, highway) pairs; without a stop in ``stops`` a sub-area takes off from the
        parking node nearest the sub-area as a whole (the smallest farthest distance), on any
        piece of the road network, and without roads from the centre of the sub-area's smallest
        enclosing circle (what partitionfarm proves it feasible from), else its centroid.
    subarea_ids : the sub-area id of each feature (default: the feature ids).
    settings : fleet, seed, ``uav_population``, ``uav_iterations``, ``solve_time_limit_ms``,
        ``miqp_time_limit_s`` (as in :class:`pipeline.MissionSettings`).
    execution : WORKERS / ENGINE for the sub-areas' plans (default one worker, here); the plans
        are the same whatever it is.

    Raises
    ------
    InputError / GeometryError : a sub-area with nothing to spray (named), bad ids or stops.
    InfeasibleError : a sub-area the fleet cannot cover in one cycle, or a sortie point out of
        radio range of the stop (named, with the distance).
    """
    # Long for its docstring (every input of planuavpaths); the steps are _stop_candidates and _plan_from_stop.

    settings = settings or MissionSettings()
    fleet = settings.fleet
    progress = progress or NullProgress()
    _whole("UAV_POPULATION", settings.uav_population, 2,
           coded("GA_KEEPS_FIFTH", " (the GA keeps its best fifth each generation)"))
    _whole("UAV_ITERATIONS", settings.uav_iterations, 1)
    _whole("SOLVE_TIME_LIMIT_MS", settings.solve_time_limit_ms, 1)
    _positive("MIQP_TIME_LIMIT_S", settings.miqp_time_limit_s)
    if not subareas:
        raise InputError.coded("NO_SUBAREAS", "SUBAREAS has no features: run partitionfarm first, or draw the "
                               "sub-areas.")
    ids = _subarea_ids(subareas, subarea_ids)
    timings: dict[str, float] = {"trails_s": 0.0, "ga_s": 0.0, "miqp_s": 0.0}
    t_all = time.perf_counter()
    farm = prepare_farm(subareas, obstacles, crs=crs, fields_name="SUBAREAS", no_fly=no_fly,
                        no_fly_grow=fleet.clearance)
    settings = with_no_fly(farm.no_fly, settings, farm.sprayable if farm.area > 0 else None)
    fleet = settings.fleet
    check_tank_reach(farm, settings.fleet, "SUBAREAS")
    frame = farm.frame
    warnings = list(farm.notes)
    given = _stops_by_subarea(stops, frame, set(ids), warnings) if stops is not None else {}
    for sid, (tk, ld) in sorted(given.items()):
        check_stop_clear(fleet, tk, coded("STOPS_TAKEOFF_OF", "The STOPS take-off of sub-area {sid}", sid=sid))
        check_stop_clear(fleet, ld, coded("STOPS_LANDING_OF", "The STOPS landing of sub-area {sid}", sid=sid))
    graph = parking = None
    if roads is not None:
        graph = road_graph(roads, frame, settings)
        # Any piece of the road network: whether the car can get there is routecar's question.
        parking = np.flatnonzero(graph.parking)
        if not len(parking):
            raise RoadError.coded("ROADS_NO_PARKING", "ROADS has no place where the car may park (only motorways or "
                                  "trunk roads): add the farm tracks to ROADS.")
    order = sorted(range(len(ids)), key=lambda i: ids[i])
    for i in order:
        fa = farm.fields[i]
        if fa.sprayable.is_empty:
            raise InputError.coded("SUBAREA_COVERED", "SUBAREAS feature {fid} (sub-area {sid}) has nothing to spray: "
                                   "the obstacles cover it. Delete it from SUBAREAS or redraw it.", fid=fa.fid,
                                   sid=ids[i])
    # Trails and stop candidates in sub-area order (trail ids run on over the sub-areas), then the
    # sub-areas' plans on the workers `execution` gives: the same plans whatever it is.
    tasks: list[StageUavTask] = []
    source_of: dict[int, str] = {}
    next_id = 1
    for i in order:
        check_canceled(progress)
        sid, fa = ids[i], farm.fields[i]
        t = time.perf_counter()
        trails, tw = subarea_trails(fa.sprayable, fleet, subarea_id=sid, first_id=next_id)
        timings["trails_s"] += time.perf_counter() - t
        warnings.extend(tw)
        if not trails:
            warnings.append(coded("SUBAREA_NO_TRAIL", "sub-area {sid} (SUBAREAS feature {fid}): no trail fits in it "
                                  "(every part is narrower than one {w:g} m swath), so it is left out.", sid=sid,
                                  fid=fa.fid, w=fleet.swath_width))
            continue
        next_id = max(int(tr.trail_id) for tr in trails) + 1
        candidates, source_of[sid] = _stop_candidates(sid, fa.sprayable, given, graph, parking)
        tasks.append(StageUavTask(sid, tuple(trails), tuple(candidates), settings, frame))
    done = run_in_order(plan_stage_uav_task, tasks, [subarea_label(t.subarea_id) for t in tasks],
                        execution or Execution(workers=1), progress, in_process=_plan_stage_uav,
                        costs=[sum(tr.length for tr in t.trails) for t in tasks])
    plans: dict[int, UavPlan] = {}
    trails_of: dict[int, tuple[Trail, ...]] = {}
    stop_of: dict[int, tuple[XY, XY]] = {}
    radio_of: dict[int, float] = {}
    for task, got in zip(tasks, done):
        sid = task.subarea_id
        plans[sid], trails_of[sid], radio_of[sid], stop_of[sid] = got.plan, got.trails, got.radio, got.stop
        timings["ga_s"] += got.ga_s
        timings["miqp_s"] += got.miqp_s
        if source_of[sid] != "STOPS":
            where = _stop_phrase(source_of[sid], stop_of[sid][0] == task.candidates[0][0])
            progress.info(coded("SUBAREA_STOP_AT", "sub-area {sid}: take-off and landing at {where}, {at}.", sid=sid,
                                where=where, at=_where(frame, stop_of[sid][0])))
    if not plans:
        raise InputError.coded("NO_SUBAREA_TRAIL", "No sub-area has a trail: every sub-area is narrower than one "
                               "swath.")
    trail_rows, path_rows = uav_rows(plans, frame, fleet)
    timings["total_s"] = time.perf_counter() - t_all
    progress.set_fraction(1.0)
    return UavStageResult(trail_rows, path_rows, plans, trails_of, stop_of, source_of, radio_of, frame,
                          tuple(warnings), timings)


@dataclass(frozen=True)
class StageUavTask:
    """One sub-area of planuavpaths: its trails and the stops to try, best first (picklable)."""

    subarea_id: int
    trails: tuple[Trail, ...]
    candidates: tuple[tuple[XY, XY], ...]  # (take-off, landing)
    settings: MissionSettings
    frame: LocalFrame  # for the coordinates in messages


@dataclass(frozen=True)
class StageUavPlan:
    """What :func:`_plan_stage_uav` made of one sub-area."""

    plan: UavPlan
    trails: tuple[Trail, ...]
    radio: float
    stop: tuple[XY, XY]
    ga_s: float
    miqp_s: float


def _plan_stage_uav(task: StageUavTask, progress: Progress) -> StageUavPlan:
    """The sub-area planned from the first of its stops that gives a feasible plan.

    Raises
    ------
    InfeasibleError : from the last stop tried (named by sub-area).
    """
    timings = {"ga_s": 0.0, "miqp_s": 0.0}
    for attempt, (takeoff, landing) in enumerate(task.candidates):
        try:
            plan, trails, radio = _plan_from_stop(task.subarea_id, task.trails, takeoff, landing, task.settings,
                                                  task.frame, timings, progress)
        except InfeasibleError:
            if attempt + 1 == len(task.candidates):
                raise
            continue
        return StageUavPlan(plan, trails, radio, (takeoff, landing), timings["ga_s"], timings["miqp_s"])
    raise InputError.coded("SUBAREA_NO_STOP", "sub-area {sid}: no stop to plan it from.",  # candidates is never empty
                           sid=task.subarea_id)


def plan_stage_uav_task(task: StageUavTask) -> tuple[StageUavPlan, TaskLog]:
    """:func:`_plan_stage_uav` in a worker (top-level: workers import it by name)."""
    rec = Recorder()
    return _plan_stage_uav(task, rec), rec.log()


def free_stop_candidates(area: BaseGeometry) -> list[XY]:
    """Where the car should park for ``area`` when it may park anywhere, best first: the centre of
    the smallest circle around the area (the least radio range), then its centroid."""
    centre, _ = min_enclosing_circle(hull_points(area))
    centroid = point_xy(area.centroid)
    return [centre] if math.dist(centre, centroid) <= 1.0 else [centre, centroid]


def _plan_from_stop(sid: int, trails: Sequence[Trail], takeoff: XY, landing: XY, settings: MissionSettings,
                    frame: LocalFrame, timings: dict[str, float], progress: Progress
                    ) -> tuple[UavPlan, tuple[Trail, ...], float]:
    """GA, access points and the sortie check of one sub-area from the given stops.

    Returns the plan, its trails and the farthest distance of a sortie point from the car.

    Raises
    ------
    InfeasibleError : a trail or sortie out of radio range, or no plan within both limits.
    PlanCheckError : the plan fails the sortie checker (a bug).
    """
    from .sorties import check_sorties

    fleet = settings.fleet
    trails = tuple(trails)
    car_at = [takeoff] if math.dist(takeoff, landing) <= LENGTH_TOL else [takeoff, landing]
    # Every trail vertex is flown, so this is the sortie figure before any planning.
    far, at = _farthest(np.vstack([np.asarray(tr.coords) for tr in trails]), car_at)
    if far > fleet.comm_radius + LENGTH_TOL:
        raise _radio_error(sid, far, at, fleet, frame, coded("A_TRAIL_REACHES", "a trail reaches"))
    sub = plan_uavs(trails, takeoff, landing, settings, subarea_id=sid, progress=progress)
    timings["ga_s"] += sub.ga_s
    timings["miqp_s"] += sub.miqp_s
    plan = sub.plan
    bad = check_sorties(plan.sorties, trails, fleet)  # the plan checker's rule, whatever the solvers did
    if bad:
        raise PlanCheckError.coded("UAV_PLAN_CHECK", "sub-area {sid}: the UAV plan failed its check, so nothing was "
                                   "written: {problems}", sid=sid, problems=joined("; ", bad[:5]))
    worst = 0.0
    for s in plan.sorties:
        d, at = sortie_radio_m(s, car_at, fleet)
        if d > fleet.comm_radius + LENGTH_TOL:
            raise _radio_error(sid, d, at, fleet, frame, coded("UAV_FLIES", "UAV {uav} flies", uav=s.uav))
        worst = max(worst, d)
    return plan, trails, worst


def uav_rows(plans: Mapping[int, UavPlan], frame: LocalFrame, fleet: Fleet) -> tuple[list[Row], list[Row]]:
    """TRAILS (the flown spray path of each visit) and UAV_PATHS (car to car) rows, input CRS."""
    order = sorted(plans)
    return outputs.flown_trail_rows(plans, order, frame), outputs.uav_path_rows(plans, order, frame, fleet)


# ---------------------------------------------------------------------------- the car


def _int_attr(layer: str, fid: Any, attrs: Mapping[str, Any], name: str) -> int:
    v = attrs.get(name)
    iv = _whole_number(v)
    if iv is None:
        raise InputError.coded("ATTR_NOT_WHOLE", "{layer} feature {fid} has no whole-number {name} (got {value!r}): "
                               "use the {layer} output of planuavpaths.", layer=layer, fid=fid, name=name, value=v)
    return iv


def _line_xy(layer: str, fid: Any, geom: BaseGeometry | None, frame: LocalFrame) -> list[XY]:
    if geom is None or geom.is_empty:
        raise GeometryError.coded("LINE_EMPTY", "{layer} feature {fid} has no geometry.", layer=layer, fid=fid)
    if geom.geom_type == "MultiLineString" and len(geom.geoms) == 1:
        geom = geom.geoms[0]
    if geom.geom_type != "LineString":
        raise GeometryError.coded("NOT_ONE_LINE", "{layer} feature {fid} is a {type}; each feature must be one line.",
                                  layer=layer, fid=fid, type=geom.geom_type)
    loc = frame.to_local(geom)
    return [(float(x), float(y)) for x, y in loc.coords]


def rebuild_plans(
    trails: Sequence[AttrFeatureIn],
    uav_paths: Sequence[AttrFeatureIn],
    frame: LocalFrame,
    *,
    tol: float = 0.01,
    fleet: Fleet | None = None,
) -> dict[int, UavPlan]:
    """The sorties behind planuavpaths' TRAILS and UAV_PATHS layers (local frame).

    Each UAV path (``subarea_id``, ``uav``) is one sortie: take-off at its first vertex,
    landing at its last; its visits are the TRAILS features of that sub-area and UAV in
    ``seq`` order, each ``Visit(trail_id, entry=path[0], exit=path[-1], path)``. The rebuilt
    sortie must fly the UAV path (every vertex within ``tol`` m), so layers of two different
    runs are not mixed up.
    """
    by_sortie: dict[tuple[int, int], list[tuple[int, int, Any, list[XY]]]] = {}
    seen_trail: dict[int, Any] = {}
    for fid, geom, attrs in trails:
        tid = _int_attr("TRAILS", fid, attrs, "trail_id")
        sid = _int_attr("TRAILS", fid, attrs, "subarea_id")
        uav = _int_attr("TRAILS", fid, attrs, "uav")
        seq = _int_attr("TRAILS", fid, attrs, "seq")
        if tid in seen_trail:
            raise InputError.coded("TRAIL_ID_TWICE", "TRAILS features {a} and {b} have the same trail_id {tid}.",
                                   a=seen_trail[tid], b=fid, tid=tid)
        seen_trail[tid] = fid
        by_sortie.setdefault((sid, uav), []).append((seq, tid, fid, dedupe_path(_line_xy("TRAILS", fid, geom, frame))))
    plans: dict[int, list[Sortie]] = {}
    seen_path: dict[tuple[int, int], Any] = {}
    for fid, geom, attrs in uav_paths:
        sid = _int_attr("UAV_PATHS", fid, attrs, "subarea_id")
        uav = _int_attr("UAV_PATHS", fid, attrs, "uav")
        key = (sid, uav)
        if key in seen_path:
            raise InputError.coded("UAV_PATH_TWICE", "UAV_PATHS features {a} and {b} are both sub-area {sid}, UAV "
                                   "{uav}: a UAV flies one sortie per sub-area.", a=seen_path[key], b=fid, sid=sid,
                                   uav=uav)
        seen_path[key] = fid
        path = dedupe_path(_line_xy("UAV_PATHS", fid, geom, frame))
        items = sorted(by_sortie.pop(key, []))
        if not items:
            raise InputError.coded("UAV_PATH_NO_TRAILS", "UAV_PATHS feature {fid} (sub-area {sid}, UAV {uav}) has no "
                                   "trails in TRAILS: use the TRAILS and UAV_PATHS of the same planuavpaths run.",
                                   fid=fid, sid=sid, uav=uav)
        seqs = [it[0] for it in items]
        if len(set(seqs)) != len(seqs):
            raise InputError.coded("SEQ_TWICE", "sub-area {sid}, UAV {uav}: two TRAILS features have the same seq.",
                                   sid=sid, uav=uav)
        visits = []
        for _, tid, tfid, xy in items:
            if len(xy) < 2:
                raise GeometryError.coded("TRAIL_TOO_SHORT", "TRAILS feature {fid} (trail {tid}) has fewer than two "
                                          "distinct points.", fid=tfid, tid=tid)
            visits.append(Visit(tid, xy[0], xy[-1], tuple(xy)))
        s = Sortie(sid, uav, path[0], path[-1], tuple(visits))
        flown = dedupe_path([p for p, _ in (fleet.flight_path(s) if fleet is not None else s.waypoints())])
        dev = math.inf if len(flown) != len(path) else max(math.dist(a, b) for a, b in zip(flown, path))
        if dev > tol:
            raise InputError.coded(
                "UAV_PATH_MISMATCH", "sub-area {sid}, UAV {uav}: UAV_PATHS feature {fid} ({path:,.0f} m) does not fly "
                "the trails TRAILS gives for it ({flown:,.0f} m with the legs between them): use the TRAILS and "
                "UAV_PATHS of the same planuavpaths run.", sid=sid, uav=uav, fid=fid, path=LineString(path).length,
                flown=s.length)
        plans.setdefault(sid, []).append(s)
    if by_sortie:
        (sid, uav), items = sorted(by_sortie.items())[0]
        raise InputError.coded("TRAILS_NO_PATH", "TRAILS has trails for sub-area {sid}, UAV {uav} (e.g. trail {tid}) "
                               "but UAV_PATHS has no sortie for them: use the TRAILS and UAV_PATHS of the same "
                               "planuavpaths run.", sid=sid, uav=uav, tid=items[0][1])
    return {sid: UavPlan(sid, tuple(sorted(ss, key=lambda s: s.uav))) for sid, ss in sorted(plans.items())}


@dataclass(frozen=True)
class CarStageResult:
    """The ``routecar`` outputs (:data:`outputs.CAR_ROUTE`, :data:`outputs.STOPS`,
    :data:`outputs.TIMED_UAV_PATHS`) and what they were made from."""

    car_route: list[Row]
    stops: list[Row]
    uav_paths: list[Row]
    plans: Mapping[int, UavPlan]  # with the chosen stops
    car_stops: Mapping[int, SubAreaStops]
    tour: CarTour
    timeline: MissionTimeline
    graph: RoadGraph
    depot: XY
    warnings: tuple[str, ...] = ()
    timings: dict = field(default_factory=dict, compare=False)


def run_route_car(
    trails: Sequence[AttrFeatureIn],
    uav_paths: Sequence[AttrFeatureIn],
    roads: Sequence[RoadIn],
    depot: BaseGeometry | None = None,
    *,
    crs: str,
    settings: MissionSettings | None = None,
    progress: Progress | None = None,
    no_fly: Sequence[FeatureIn] = (),
) -> CarStageResult:
    """The car for sorties read back from planuavpaths' layers (paper Section VII).

    Rebuilds the sorties (:func:`rebuild_plans`), chooses each sub-area's take-off and landing
    stops on the roads (:func:`car.choose_all_stops`, the sorties' own take-off as witness),
    plans the tour (:func:`car.plan_car_tour`) and times the mission
    (:func:`timeline.mission_timeline`). The plan is returned only when
    :func:`check_car_plan` finds nothing.

    Parameters
    ----------
    trails, uav_paths : (feature id, line, attributes) triples in ``crs``: TRAILS needs
        ``trail_id, subarea_id, uav, seq``; UAV_PATHS needs ``subarea_id, uav``.
    roads : (line, highway) pairs in ``crs``.
    depot : the car's start and end (a point); default the road node nearest the sub-areas'
        centre, on the largest piece of the road network.
    settings : fleet, car, ``drivable``, ``depot_snap_warn_m``.

    Raises
    ------
    RoadError : no drivable road; a sub-area with no stop in radio range (named, with the
        distance to the nearest road); sub-areas the car cannot reach from the depot (named).
    PlanCheckError : the finished plan fails a check (nothing is returned).
    """
    settings = settings or MissionSettings()
    fleet = settings.fleet
    progress = progress or NullProgress()
    if not uav_paths:
        raise InputError.coded("NO_UAV_PATHS", "UAV_PATHS has no features: run planuavpaths first.")
    if not trails:
        raise InputError.coded("NO_TRAILS", "TRAILS has no features: run planuavpaths first.")
    timings: dict[str, float] = {}
    t_all = time.perf_counter()
    frame = local_frame(crs, [g for _, g, _ in uav_paths])
    if no_fly:
        lines = shapely.union_all([frame.to_local(g) for _, g, _ in uav_paths if g is not None])
        settings = with_no_fly(local_no_fly(no_fly, frame), settings, lines)
        fleet = settings.fleet
    plans = rebuild_plans(trails, uav_paths, frame, fleet=fleet)
    warnings: list[str] = []
    graph = road_graph(roads, frame, settings)
    check_canceled(progress)
    pts = np.array([p for plan in plans.values() for s in plan.sorties for p, _ in s.waypoints()], dtype=float)
    c = MultiPoint(pts).convex_hull.centroid
    dxy = point_xy(frame.to_local(depot)) if depot is not None and not depot.is_empty else None
    if dxy is not None:
        check_stop_clear(fleet, dxy, coded("THE_DEPOT_POINT", "The DEPOT point"))
    depot_xy = depot_point(graph, dxy, (float(c.x), float(c.y)), warn_m=settings.depot_snap_warn_m,
                           warnings=warnings, progress=progress)
    timings["prepare_s"] = time.perf_counter() - t_all
    witnesses = {sid: p.sorties[0].takeoff for sid, p in plans.items()}
    car = plan_car(graph, plans, depot_xy, settings, witnesses=witnesses, progress=progress)
    timings["stops_s"], timings["tour_s"] = car.stops_s, car.tour_s
    problems = check_car_plan(car.plans, car.timeline, graph, fleet)
    if problems:
        raise PlanCheckError.coded("CAR_PLAN_CHECK", "The plan checker rejected the car plan, so nothing was written: "
                                   "{problems}", problems=joined("; ", problems[:5]))
    rows = outputs.car_rows(car.timeline, frame, fleet)
    timings["total_s"] = time.perf_counter() - t_all
    progress.set_fraction(1.0)
    return CarStageResult(rows["CAR_ROUTE"], rows["STOPS"], rows["UAV_PATHS"], car.plans, car.stops, car.tour,
                          car.timeline, graph, depot_xy, tuple(warnings), timings)


__all__ = [
    "CarStageResult", "PartitionStageResult", "UavStageResult", "check_car_plan", "depot_point",
    "rebuild_plans", "run_partition", "run_route_car", "run_uav_paths", "sortie_radio_m", "subarea_trails",
    "uav_rows",
]
