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

import dataclasses
import math
import time
from dataclasses import dataclass, field
from typing import Any, Mapping, Sequence

import numpy as np
from shapely.geometry import LineString, MultiPoint, Point
from shapely.geometry.base import BaseGeometry

from .errors import GeometryError, InfeasibleError, InputError, PlanCheckError, RoadError
from .geometry import LocalFrame, local_frame, polygon_parts, prepare_farm
from .model import LENGTH_TOL, CarSpec, Fleet, Sortie, Trail, UavPlan, Visit
from .pipeline import FeatureIn, MissionResult, MissionSettings, Row, _roads_local, depot_point, mission_rows
from .progress import NullProgress, Progress, SubProgress, check_canceled

RoadIn = tuple[BaseGeometry | None, Any]  # (line, highway class)
StopIn = tuple[Any, Any, BaseGeometry | None]  # (subarea_id, kind, point)
XY = tuple[float, float]  # a point (model.Point)
AttrFeatureIn = tuple[Any, BaseGeometry | None, Mapping[str, Any]]  # (fid, geometry, attributes)

STOP_KINDS = ("takeoff", "landing")


# ---------------------------------------------------------------------------- shared helpers


def _settings(settings: MissionSettings | None) -> MissionSettings:
    settings = settings or MissionSettings()
    return dataclasses.replace(settings, fleet=settings.fleet or Fleet(), car=settings.car or CarSpec())


def _whole(name: str, value: Any, lo: int, why: str = "") -> None:
    if not isinstance(value, (int, np.integer)) or isinstance(value, bool) or value < lo:
        raise InputError(f"{name} must be a whole number of at least {lo}{why} (got {value!r}).")


def _positive(name: str, value: Any) -> None:
    if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
        raise InputError(f"{name} must be greater than 0 (got {value!r}).")


def _road_graph(roads: Sequence[RoadIn], frame: LocalFrame, settings: MissionSettings):
    from .roads import build_road_graph

    kw = {} if settings.drivable is None else {"drivable": settings.drivable}
    return build_road_graph(_roads_local(roads, frame), **kw)


def _main_parking(graph) -> np.ndarray:
    """Node ids where the car may park on the largest piece of the road network."""
    idx = np.flatnonzero(graph.parking & (graph.component == graph.largest_component))
    if not len(idx):
        raise RoadError("The main piece of the road network has no place where the car may park "
                        "(only motorways or trunk roads): add the farm tracks to ROADS.")
    return idx


def _point_xy(geom: BaseGeometry) -> XY:
    p = geom if geom.geom_type == "Point" else geom.centroid
    return (float(p.x), float(p.y))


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


def _dedupe(xy: Sequence[XY], tol: float = 1e-9) -> list[XY]:
    out: list[XY] = []
    for p in xy:
        if not out or math.dist(out[-1], p) > tol:
            out.append((float(p[0]), float(p[1])))
    return out


# ---------------------------------------------------------------------------- partition


@dataclass
class PartitionStageResult:
    """The ``partitionfarm`` outputs and what they were made from."""

    subareas: list[Row]  # polygons: subarea_id, area_m2, perimeter_m, n_trails, spray_m, max_radius_m
    stops: list[Row]  # points: subarea_id, kind (takeoff and landing at the witness stop)
    partition: Any  # partition.PartitionResult (local frame)
    farm: Any  # geometry.Farm
    graph: Any  # roads.RoadGraph or None
    warnings: list[str] = field(default_factory=list)
    timings: dict = field(default_factory=dict)


def run_partition(
    fields: Sequence[FeatureIn],
    obstacles: Sequence[FeatureIn] = (),
    roads: Sequence[RoadIn] | None = None,
    *,
    crs: str,
    settings: MissionSettings | None = None,
    weights: Sequence[float] = (1.0, 1.0, 1.0),
    progress: Progress | None = None,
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

    settings = _settings(settings)
    progress = progress or NullProgress()
    _whole("PARTITION_POPULATION", settings.partition_population, 2)
    _whole("PARTITION_ITERATIONS", settings.partition_iterations, 1)
    w = tuple(weights)
    if len(w) != 3:
        raise InputError(f"The fitness has three weights W1, W2, W3 (got {len(w)}).")
    for name, v in zip(("W1", "W2", "W3"), w):
        if not (isinstance(v, (int, float)) and math.isfinite(v) and v >= 0):
            raise InputError(f"{name} must be a number of at least 0 (got {v!r}).")
    if sum(w) <= 0:
        raise InputError("W1, W2 and W3 are all 0: at least one weight of the fitness must be above 0.")
    timings: dict[str, float] = {}
    t = time.perf_counter()
    farm = prepare_farm(fields, obstacles, crs=crs)
    warnings = list(farm.notes)
    if farm.area <= 0:
        raise InputError("Nothing is left to spray: the obstacles cover every field.")
    for fa in farm.fields:
        if fa.sprayable.is_empty:
            warnings.append(f"FIELDS feature {fa.fid}: the obstacles cover it, so it has nothing to spray.")
    graph = None
    candidates = None
    if roads is not None:
        graph = _road_graph(roads, farm.frame, settings)
        candidates = graph.xy[_main_parking(graph)]
        if graph.stats.components > 1:
            progress.info(f"ROADS has {graph.stats.components} pieces; the car parks on the largest "
                          f"({graph.component_length[graph.largest_component] / 1000:.1f} km).")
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
    frame = farm.frame
    sub_rows: list[Row] = []
    stop_rows: list[Row] = []
    for sa, stop in zip(part.subareas, part.stops):
        sub_rows.append(Row(frame.to_input(sa.geometry), {
            "subarea_id": sa.subarea_id, "area_m2": round(sa.area, 2), "perimeter_m": round(sa.perimeter, 2),
            "n_trails": len(sa.trails), "spray_m": round(sa.spray_length, 3),
            "max_radius_m": round(sa.max_radius, 3)}))
        (x, y), = frame.points_to_input([stop])
        for kind in STOP_KINDS:
            stop_rows.append(Row(Point(x, y), {"subarea_id": sa.subarea_id, "kind": kind}))
    progress.set_fraction(1.0)
    return PartitionStageResult(sub_rows, stop_rows, part, farm, graph, warnings, timings)


# ---------------------------------------------------------------------------- UAV paths


@dataclass
class UavStageResult:
    """The ``planuavpaths`` outputs and what they were made from (local frame)."""

    trails: list[Row]  # lines: trail_id, subarea_id, uav, seq, length_m (the flown spray path)
    uav_paths: list[Row]  # lines: subarea_id, uav, length_m, spray_m, transit_m (car to car)
    plans: dict  # sub-area id -> UavPlan (refined access points)
    subarea_trails: dict  # sub-area id -> tuple[Trail, ...]
    stops: dict  # sub-area id -> (take-off, landing) points
    stop_source: dict  # sub-area id -> "STOPS" | "road" | "circle" (smallest enclosing circle, or centroid)
    radio: dict  # sub-area id -> farthest distance (m) of a sortie point from the car
    frame: LocalFrame
    warnings: list[str] = field(default_factory=list)
    timings: dict = field(default_factory=dict)


def _subarea_ids(subareas: Sequence[FeatureIn], subarea_ids: Sequence[Any] | None) -> list[int]:
    raw = [fid for fid, _ in subareas] if subarea_ids is None else list(subarea_ids)
    if len(raw) != len(subareas):
        raise InputError(f"{len(raw)} sub-area ids for {len(subareas)} sub-areas.")
    ids: list[int] = []
    for (fid, _), v in zip(subareas, raw):
        iv = _whole_number(v)
        if iv is None:
            raise InputError(f"SUBAREAS feature {fid}: subarea_id is {v!r}, not a whole number: number the "
                             "sub-areas 1, 2, ... (or delete the subarea_id field to use the feature ids).")
        ids.append(iv)
    seen: dict[int, Any] = {}
    for (fid, _), sid in zip(subareas, ids):
        if sid in seen:
            raise InputError(f"SUBAREAS features {seen[sid]} and {fid} both have subarea_id {sid}: every "
                             "sub-area needs its own id.")
        seen[sid] = fid
    return ids


def _stops_by_subarea(stops: Sequence[StopIn], frame: LocalFrame, ids: set[int],
                      warnings: list[str]) -> dict[int, tuple[XY, XY]]:
    """STOPS points per sub-area: (take-off, landing), local frame."""
    got: dict[int, dict[str, XY]] = {}
    unknown: set[Any] = set()
    for k, (sid_raw, kind_raw, geom) in enumerate(stops, start=1):
        if geom is None or geom.is_empty:
            raise GeometryError(f"STOPS feature {k} has no point: delete it or draw the stop.")
        sid = _whole_number(sid_raw)
        if sid is None:
            raise InputError(f"STOPS feature {k}: subarea_id is {sid_raw!r}; each stop needs the subarea_id of "
                             "its sub-area (the STOPS output of partitionfarm has it).")
        kind = (str(kind_raw).strip().lower() if kind_raw is not None else "")
        if kind not in ("",) + STOP_KINDS:
            raise InputError(f"STOPS feature {k}: kind is {kind_raw!r}; it must be takeoff, landing, or empty "
                             "(both).")
        if sid not in ids:
            unknown.add(sid)
            continue
        xy = _point_xy(frame.to_local(geom))
        for kd in ((kind,) if kind else STOP_KINDS):
            prev = got.setdefault(sid, {}).get(kd)
            if prev is not None and math.dist(prev, xy) > 1e-6:
                raise InputError(f"STOPS has two {kd} points for sub-area {sid}: keep one.")
            got[sid][kd] = xy
    if unknown:
        warnings.append("STOPS has points for sub-area(s) " + ", ".join(str(s) for s in sorted(unknown))
                        + ", which are not in SUBAREAS: ignored.")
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
        pre = f"field {subarea_id}"
        warnings.extend(f"sub-area {subarea_id}{w[len(pre):]}" if w.startswith(pre) else w for w in res.warnings)
        if res.trails:
            next_id = max(int(t.trail_id) for t in trails) + 1
    if not trails:
        return (), warnings
    return tuple(split_long_trails(trails, fleet, first_id=next_id)), warnings


def sortie_radio_m(sortie: Sortie, stops: Sequence[XY]) -> tuple[float, XY]:
    """Farthest distance (m) of any point of the sortie from the car parked at any of ``stops``.

    The sortie is a polyline, and the distance from a fixed point is largest at a vertex, so
    the vertices give the exact figure.
    """
    pts = np.array([p for p, _ in sortie.waypoints()], dtype=float)
    return _farthest(pts, stops)


def _where(frame: LocalFrame, xy: XY) -> str:
    """A local point as layer coordinates, for messages."""
    (x, y), = frame.points_to_input([xy])
    return f"({x:.6f}, {y:.6f})" if abs(x) <= 360 and abs(y) <= 90 else f"({x:.1f}, {y:.1f})"


def _radio_error(sid: int, dist: float, at: XY, fleet: Fleet, frame: LocalFrame, what: str) -> InfeasibleError:
    return InfeasibleError(
        f"sub-area {sid}: {what} {dist:,.0f} m from the car's stop, beyond the {fleet.comm_radius:,.0f} m "
        f"radio range (COMM_RADIUS), at {_where(frame, at)} in the layer's CRS. Give the sub-area a stop "
        "nearer its middle (STOPS or ROADS), make it smaller, or raise COMM_RADIUS if your radios reach farther."
    )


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

    Raises
    ------
    InputError / GeometryError : a sub-area with nothing to spray (named), bad ids or stops.
    InfeasibleError : a sub-area the fleet cannot cover in one cycle, or a sortie point out of
        radio range of the stop (named, with the distance).
    """

    settings = _settings(settings)
    fleet = settings.fleet
    progress = progress or NullProgress()
    _whole("UAV_POPULATION", settings.uav_population, 2, " (the GA keeps its best fifth each generation)")
    _whole("UAV_ITERATIONS", settings.uav_iterations, 1)
    _whole("SOLVE_TIME_LIMIT_MS", settings.solve_time_limit_ms, 1)
    _positive("MIQP_TIME_LIMIT_S", settings.miqp_time_limit_s)
    if not subareas:
        raise InputError("SUBAREAS has no features: run partitionfarm first, or draw the sub-areas.")
    ids = _subarea_ids(subareas, subarea_ids)
    timings: dict[str, float] = {"trails_s": 0.0, "ga_s": 0.0, "miqp_s": 0.0}
    t_all = time.perf_counter()
    farm = prepare_farm(subareas, obstacles, crs=crs, fields_name="SUBAREAS")
    frame = farm.frame
    warnings = list(farm.notes)
    given = _stops_by_subarea(stops, frame, set(ids), warnings) if stops is not None else {}
    graph = parking = None
    if roads is not None:
        graph = _road_graph(roads, frame, settings)
        # Any piece of the road network: whether the car can get there is routecar's question.
        parking = np.flatnonzero(graph.parking)
        if not len(parking):
            raise RoadError("ROADS has no place where the car may park (only motorways or trunk roads): add "
                            "the farm tracks to ROADS.")
    order = sorted(range(len(ids)), key=lambda i: ids[i])
    for i in order:
        fa = farm.fields[i]
        if fa.sprayable.is_empty:
            raise InputError(f"SUBAREAS feature {fa.fid} (sub-area {ids[i]}) has nothing to spray: the obstacles "
                             "cover it. Delete it from SUBAREAS or redraw it.")
    plans: dict[int, UavPlan] = {}
    trails_of: dict[int, tuple[Trail, ...]] = {}
    stop_of: dict[int, tuple[XY, XY]] = {}
    source_of: dict[int, str] = {}
    radio_of: dict[int, float] = {}
    next_id = 1
    n = len(order)
    for k, i in enumerate(order):
        check_canceled(progress)
        sid, fa = ids[i], farm.fields[i]
        t = time.perf_counter()
        trails, tw = subarea_trails(fa.sprayable, fleet, subarea_id=sid, first_id=next_id)
        timings["trails_s"] += time.perf_counter() - t
        warnings.extend(tw)
        if not trails:
            warnings.append(f"sub-area {sid} (SUBAREAS feature {fa.fid}): no trail fits in it (every part is "
                            f"narrower than one {fleet.swath_width:g} m swath), so it is left out.")
            continue
        next_id = max(int(tr.trail_id) for tr in trails) + 1
        if sid in given:
            candidates, source_of[sid] = [given[sid]], "STOPS"
        elif graph is not None:
            takeoff, _ = _nearest_road_stop(graph, parking, fa.sprayable)
            candidates, source_of[sid] = [(takeoff, takeoff)], "road"
        else:
            # What partitionfarm proves a sub-area feasible from when the car may park anywhere: the
            # centre of its smallest enclosing circle (nearest to all of it), else its centroid.
            candidates, source_of[sid] = [(p, p) for p in free_stop_candidates(fa.sprayable)], "circle"
        for attempt, (takeoff, landing) in enumerate(candidates):
            try:
                plans[sid], trails_of[sid], radio_of[sid] = _plan_from_stop(
                    sid, trails, takeoff, landing, settings, frame, timings,
                    SubProgress(progress, k / n, (k + 1) / n))
            except InfeasibleError:
                if attempt + 1 == len(candidates):
                    raise
                continue
            stop_of[sid] = (takeoff, landing)
            break
        if source_of[sid] != "STOPS":
            where = ("the parking place on ROADS nearest the whole sub-area" if source_of[sid] == "road"
                     else "the centre of its smallest enclosing circle (no STOPS and no ROADS: the car is assumed "
                     "to park there)" if stop_of[sid][0] == candidates[0][0]
                     else "its centroid (no STOPS and no ROADS: the car is assumed to park there)")
            progress.info(f"sub-area {sid}: take-off and landing at {where}, {_where(frame, stop_of[sid][0])}.")
        progress.set_fraction((k + 1) / n)
    if not plans:
        raise InputError("No sub-area has a trail: every sub-area is narrower than one swath.")
    trail_rows, path_rows = uav_rows(plans, frame)
    timings["total_s"] = time.perf_counter() - t_all
    progress.set_fraction(1.0)
    return UavStageResult(trail_rows, path_rows, plans, trails_of, stop_of, source_of, radio_of, frame,
                          warnings, timings)


def free_stop_candidates(area: BaseGeometry) -> list[XY]:
    """Where the car should park for ``area`` when it may park anywhere, best first: the centre of
    the smallest circle around the area (the least radio range), then its centroid."""
    from .partition import min_enclosing_circle

    centre, _ = min_enclosing_circle(np.asarray(area.convex_hull.exterior.coords if area.convex_hull.geom_type
                                                == "Polygon" else area.convex_hull.coords, dtype=float))
    centroid = _point_xy(area.centroid)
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
    from . import access, assign
    from .sorties import check_sorties

    fleet = settings.fleet
    trails = tuple(trails)
    car_at = [takeoff] if math.dist(takeoff, landing) <= 1e-6 else [takeoff, landing]
    # Every trail vertex is flown, so this is the sortie figure before any planning.
    far, at = _farthest(np.vstack([np.asarray(tr.coords) for tr in trails]), car_at)
    if far > fleet.comm_radius + LENGTH_TOL:
        raise _radio_error(sid, far, at, fleet, frame, "a trail reaches")
    t = time.perf_counter()
    ga = assign.plan_subarea(
        trails, takeoff, landing, fleet, subarea_id=sid, seed=settings.seed + sid,
        population=settings.uav_population, iterations=settings.uav_iterations,
        solve_time_limit_ms=settings.solve_time_limit_ms, progress=SubProgress(progress, 0.0, 0.8),
    )
    timings["ga_s"] += time.perf_counter() - t
    t = time.perf_counter()
    plan, _ = access.refine_access_points(ga, trails, fleet, time_limit_s=settings.miqp_time_limit_s,
                                          progress=SubProgress(progress, 0.8, 1.0))
    timings["miqp_s"] += time.perf_counter() - t
    bad = check_sorties(plan.sorties, trails, fleet)  # the plan checker's rule, whatever the solvers did
    if bad:
        raise PlanCheckError(f"sub-area {sid}: the UAV plan failed its check, so nothing was written: "
                             + "; ".join(bad[:5]))
    worst = 0.0
    for s in plan.sorties:
        d, at = sortie_radio_m(s, car_at)
        if d > fleet.comm_radius + LENGTH_TOL:
            raise _radio_error(sid, d, at, fleet, frame, f"UAV {s.uav} flies")
        worst = max(worst, d)
    return plan, trails, worst


def uav_rows(plans: Mapping[int, UavPlan], frame: LocalFrame) -> tuple[list[Row], list[Row]]:
    """TRAILS (the flown spray path of each visit) and UAV_PATHS (car to car) rows, input CRS."""
    trails: list[Row] = []
    paths: list[Row] = []
    for sid in sorted(plans):
        for s in plans[sid].sorties:
            for seq, v in enumerate(s.visits, start=1):
                trails.append(Row(LineString(frame.points_to_input(v.path)), {
                    "trail_id": v.trail_id, "subarea_id": sid, "uav": s.uav, "seq": seq,
                    "length_m": round(v.spray_length, 3)}))
            xy = [p for p, _ in s.waypoints()]
            paths.append(Row(LineString(frame.points_to_input(xy)), {
                "subarea_id": sid, "uav": s.uav, "length_m": round(s.length, 3),
                "spray_m": round(s.spray_length, 3), "transit_m": round(s.transit_length, 3)}))
    return trails, paths


# ---------------------------------------------------------------------------- the car


def _int_attr(layer: str, fid: Any, attrs: Mapping[str, Any], name: str) -> int:
    v = attrs.get(name)
    iv = _whole_number(v)
    if iv is None:
        raise InputError(f"{layer} feature {fid} has no whole-number {name} (got {v!r}): use the {layer} "
                         "output of planuavpaths.")
    return iv


def _line_xy(layer: str, fid: Any, geom: BaseGeometry | None, frame: LocalFrame) -> list[XY]:
    if geom is None or geom.is_empty:
        raise GeometryError(f"{layer} feature {fid} has no geometry.")
    if geom.geom_type == "MultiLineString" and len(geom.geoms) == 1:
        geom = geom.geoms[0]
    if geom.geom_type != "LineString":
        raise GeometryError(f"{layer} feature {fid} is a {geom.geom_type}; each feature must be one line.")
    loc = frame.to_local(geom)
    return [(float(x), float(y)) for x, y in loc.coords]


def rebuild_plans(
    trails: Sequence[AttrFeatureIn],
    uav_paths: Sequence[AttrFeatureIn],
    frame: LocalFrame,
    *,
    tol: float = 0.01,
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
            raise InputError(f"TRAILS features {seen_trail[tid]} and {fid} have the same trail_id {tid}.")
        seen_trail[tid] = fid
        by_sortie.setdefault((sid, uav), []).append((seq, tid, fid, _dedupe(_line_xy("TRAILS", fid, geom, frame))))
    plans: dict[int, list[Sortie]] = {}
    seen_path: dict[tuple[int, int], Any] = {}
    for fid, geom, attrs in uav_paths:
        sid = _int_attr("UAV_PATHS", fid, attrs, "subarea_id")
        uav = _int_attr("UAV_PATHS", fid, attrs, "uav")
        key = (sid, uav)
        if key in seen_path:
            raise InputError(f"UAV_PATHS features {seen_path[key]} and {fid} are both sub-area {sid}, UAV {uav}: "
                             "a UAV flies one sortie per sub-area.")
        seen_path[key] = fid
        path = _dedupe(_line_xy("UAV_PATHS", fid, geom, frame))
        items = sorted(by_sortie.pop(key, []))
        if not items:
            raise InputError(f"UAV_PATHS feature {fid} (sub-area {sid}, UAV {uav}) has no trails in TRAILS: use "
                             "the TRAILS and UAV_PATHS of the same planuavpaths run.")
        seqs = [it[0] for it in items]
        if len(set(seqs)) != len(seqs):
            raise InputError(f"sub-area {sid}, UAV {uav}: two TRAILS features have the same seq.")
        visits = []
        for _, tid, tfid, xy in items:
            if len(xy) < 2:
                raise GeometryError(f"TRAILS feature {tfid} (trail {tid}) has fewer than two distinct points.")
            visits.append(Visit(tid, xy[0], xy[-1], tuple(xy)))
        s = Sortie(sid, uav, path[0], path[-1], tuple(visits))
        flown = _dedupe([p for p, _ in s.waypoints()])
        dev = math.inf if len(flown) != len(path) else max(math.dist(a, b) for a, b in zip(flown, path))
        if dev > tol:
            raise InputError(
                f"sub-area {sid}, UAV {uav}: UAV_PATHS feature {fid} ({LineString(path).length:,.0f} m) does not fly "
                f"the trails TRAILS gives for it ({s.length:,.0f} m with the legs between them): use the TRAILS and "
                "UAV_PATHS of the same planuavpaths run."
            )
        plans.setdefault(sid, []).append(s)
    if by_sortie:
        (sid, uav), items = sorted(by_sortie.items())[0]
        raise InputError(f"TRAILS has trails for sub-area {sid}, UAV {uav} (e.g. trail {items[0][1]}) but UAV_PATHS "
                         "has no sortie for them: use the TRAILS and UAV_PATHS of the same planuavpaths run.")
    return {sid: UavPlan(sid, tuple(sorted(ss, key=lambda s: s.uav))) for sid, ss in sorted(plans.items())}


def _trails_of_plan(plan: UavPlan) -> list[Trail]:
    """The trails a rebuilt plan flies (a loop's flown path is the loop from its access point)."""
    out = []
    for s in plan.sorties:
        for v in s.visits:
            closed = len(v.path) >= 4 and math.dist(v.path[0], v.path[-1]) <= 1e-6
            out.append(Trail(v.trail_id, v.path, closed))
    return out


@dataclass(frozen=True)
class _FrameOnly:
    frame: LocalFrame


@dataclass(frozen=True)
class _NoSubareas:
    subareas: tuple = ()


@dataclass
class CarStageResult:
    """The ``routecar`` outputs and what they were made from."""

    car_route: list[Row]  # LineStringM legs: leg, from_subarea, to_subarea, length_m
    stops: list[Row]  # points: subarea_id, kind, arrive_s, depart_s
    uav_paths: list[Row]  # LineStringM: subarea_id, uav, start_s, end_s, length_m, spray_m
    plans: dict  # sub-area id -> UavPlan with the chosen stops
    car_stops: dict  # sub-area id -> car.SubAreaStops
    tour: Any  # car.CarTour
    timeline: Any  # timeline.MissionTimeline
    graph: Any
    depot: XY
    warnings: list[str] = field(default_factory=list)
    timings: dict = field(default_factory=dict)



def check_car_plan(plans: Mapping[int, UavPlan], timeline, graph, fleet: Fleet) -> list[str]:
    """What the plan checker checks of a car plan when the fields are not known: every trail
    once by one UAV within both limits, radio range at every moment, the car on the roads,
    times never backwards. Failures as messages; empty when all hold."""
    from .checker import ROAD_TOL, _car_off_road
    from .sorties import check_sorties

    out: list[str] = []
    for sid, plan in plans.items():
        out.extend(f"sub-area {sid}: {m}" for m in check_sorties(plan.sorties, _trails_of_plan(plan), fleet))
    out.extend(timeline.battery)
    for r in timeline.radio:  # against this fleet's radio range, whatever the timeline was made with
        if r.worst_m > fleet.comm_radius + LENGTH_TOL:
            out.append(f"sub-area {r.subarea_id}: UAV {r.uav} is {r.worst_m:,.0f} m from the car at "
                       f"{r.at_s / 60:.1f} min, beyond the {fleet.comm_radius:,.0f} m radio range")
    route = np.asarray(timeline.car_route, dtype=float).reshape(-1, 3)
    off, _ = _car_off_road(route[:, :2], graph)
    if off > ROAD_TOL:
        out.append(f"the car route leaves the roads by {off:.2f} m")
    if len(route) > 1 and np.any(np.diff(route[:, 2]) < -1e-9):
        out.append("the car's times run backwards")
    for ts in timeline.sorties:
        if np.any(np.diff(np.asarray(ts.times)) < -1e-9):
            out.append(f"sub-area {ts.subarea_id}, UAV {ts.uav}: times run backwards")
    return out


def run_route_car(
    trails: Sequence[AttrFeatureIn],
    uav_paths: Sequence[AttrFeatureIn],
    roads: Sequence[RoadIn],
    depot: BaseGeometry | None = None,
    *,
    crs: str,
    settings: MissionSettings | None = None,
    progress: Progress | None = None,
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
    from . import car as car_mod
    from . import timeline as timeline_mod

    settings = _settings(settings)
    fleet, carspec = settings.fleet, settings.car
    progress = progress or NullProgress()
    if not uav_paths:
        raise InputError("UAV_PATHS has no features: run planuavpaths first.")
    if not trails:
        raise InputError("TRAILS has no features: run planuavpaths first.")
    timings: dict[str, float] = {}
    t_all = time.perf_counter()
    frame = local_frame(crs, [g for _, g, _ in uav_paths])
    plans = rebuild_plans(trails, uav_paths, frame)
    warnings: list[str] = []
    graph = _road_graph(roads, frame, settings)
    check_canceled(progress)
    pts = np.array([p for plan in plans.values() for s in plan.sorties for p, _ in s.waypoints()], dtype=float)
    c = MultiPoint(pts).convex_hull.centroid
    depot_xy = depot_point(graph, _point_xy(frame.to_local(depot)) if depot is not None and not depot.is_empty
                           else None, (float(c.x), float(c.y)), warn_m=settings.depot_snap_warn_m,
                           warnings=warnings, progress=progress)
    timings["prepare_s"] = time.perf_counter() - t_all
    t = time.perf_counter()
    witnesses = {sid: p.sorties[0].takeoff for sid, p in plans.items()}
    stops = car_mod.choose_all_stops(graph, list(plans.values()), fleet, carspec, depot=depot_xy,
                                     witnesses=witnesses, progress=SubProgress(progress, 0.0, 0.7))
    plans = {sid: car_mod.apply_stops(p, stops[sid]) for sid, p in plans.items()}
    timings["stops_s"] = time.perf_counter() - t
    t = time.perf_counter()
    tour = car_mod.plan_car_tour(graph, [stops[sid] for sid in plans], depot_xy,
                                 progress=SubProgress(progress, 0.7, 0.9))
    spray = sum(s.spray_length for p in plans.values() for s in p.sorties)
    tl = timeline_mod.mission_timeline(tour, stops, plans, fleet, carspec, area_m2=spray * fleet.swath_width)
    timings["tour_s"] = time.perf_counter() - t
    problems = check_car_plan(plans, tl, graph, fleet)
    if problems:
        raise PlanCheckError("The plan checker rejected the car plan, so nothing was written: "
                             + "; ".join(problems[:5]))
    res = MissionResult(farm=_FrameOnly(frame), graph=graph, partition=_NoSubareas(), plans=plans, ga_plans={},
                        refine={}, stops=stops, tour=tour, timeline=tl, check=None, settings=settings,
                        depot=depot_xy, warnings=warnings)
    rows = mission_rows(res)
    timings["total_s"] = time.perf_counter() - t_all
    progress.set_fraction(1.0)
    return CarStageResult(rows["CAR_ROUTE"], rows["STOPS"], rows["UAV_PATHS"], plans, stops, tour, tl, graph,
                          depot_xy, warnings, timings)


__all__ = [
    "CarStageResult", "PartitionStageResult", "UavStageResult", "check_car_plan", "depot_point",
    "rebuild_plans", "run_partition", "run_route_car", "run_uav_paths", "sortie_radio_m", "subarea_trails",
    "uav_rows",
]
