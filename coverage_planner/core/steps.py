"""The steps the mission is made of, shared by ``plan_mission`` and the stage algorithms.

Each step takes and returns frozen results in the local metric frame; ``pipeline`` chains
them for the whole mission, ``stages`` runs them one at a time (partitionfarm,
planuavpaths, routecar). Nothing here converts layers.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, replace
from typing import Any, Mapping, Sequence

import numpy as np
from shapely.geometry import Point as ShapelyPoint
from shapely.geometry.base import BaseGeometry

from .access import RefineReport
from .errors import FleetError, InputError, RoadError, Text, coded, feature_label
from .geometry import Farm, LocalFrame
from .model import CarTour, Fleet, MissionSettings, Point, SubAreaStops, Trail, UavPlan
from .progress import Progress, SubProgress
from .roads import RoadGraph
from .timeline import MissionTimeline

RoadIn = tuple[BaseGeometry | None, Any]  # (line, highway class)


# ---------------------------------------------------------------------------- roads and depot


def road_graph(roads: Sequence[RoadIn], frame: LocalFrame, settings: MissionSettings) -> RoadGraph:
    """The road graph of ``roads`` (input CRS) in the local frame, with the settings' drivable classes."""
    from .roads import build_road_graph

    local = [(frame.to_local(g) if g is not None and not g.is_empty else None, hw) for g, hw in roads]
    kw = {} if settings.drivable is None else {"drivable": settings.drivable}
    graph = build_road_graph(local, **kw)
    fleet = settings.fleet
    if fleet.has_no_fly:  # a forest road or a farmyard inside a NO_FLY area is no place to take off or land
        inside = fleet.no_fly.contains_many(graph.xy)
        if inside.any():
            graph = replace(graph, parking=graph.parking & ~inside, _trees={})
    return graph


def with_no_fly(areas: Sequence[BaseGeometry], settings: MissionSettings,
                near: BaseGeometry | None = None) -> MissionSettings:
    """The settings whose fleet flies round ``areas`` (NO_FLY, local frame) at CLEARANCE.

    Only the areas a UAV could meet are kept: those within twice COMM_RADIUS of ``near`` (the
    fields or the flights; every UAV stays within COMM_RADIUS of a car that parks near them).
    """
    from .nofly import NoFlyAreas

    if near is not None and not near.is_empty:
        reach = near.convex_hull.buffer(2.0 * settings.fleet.comm_radius)
        areas = [a for a in areas if a.intersects(reach)]
    if not areas:
        return settings
    fleet = replace(settings.fleet, no_fly=NoFlyAreas(list(areas), settings.fleet.clearance,
                                                           reach=settings.fleet.flight_length,
                                                           span=2.0 * settings.fleet.comm_radius))
    return replace(settings, fleet=fleet)


def local_no_fly(no_fly: Sequence[tuple[Any, BaseGeometry | None]], frame: LocalFrame,
                 name: str = "NO_FLY") -> list[BaseGeometry]:
    """NO_FLY features (input CRS) cleaned and in the local frame (repairs as for fields)."""
    import shapely

    from .geometry import as_multipolygon, clean_polygon

    out = []
    for fid, g in no_fly:
        res = clean_polygon(g, feature_label(name, fid))
        loc = frame.to_local(res.geometry)
        out.append(as_multipolygon(loc if loc.is_valid else shapely.make_valid(loc)))
    return [g for g in out if not g.is_empty]


def field_covered(fid: Any) -> Text:
    """The warning for a FIELDS feature the obstacles cover whole."""
    return coded("FIELD_COVERED_BY_OBSTACLES", "FIELDS feature {fid}: the obstacles cover it, so it has nothing to "
                 "spray.", fid=fid)


def check_stop_clear(fleet: Fleet, xy: Point, what: str) -> None:
    """A take-off or landing point the user gave must not lie within CLEARANCE of a NO_FLY area."""
    if fleet.has_no_fly and fleet.no_fly.contains(xy):
        raise InputError.coded("STOP_IN_NO_FLY", "{what} lies within CLEARANCE ({c:g} m) of a NO_FLY area, where no "
                               "UAV may take off or land: move it onto a road outside the NO_FLY areas, or lower "
                               "CLEARANCE.", what=what, c=fleet.clearance)


def main_parking(graph: RoadGraph) -> np.ndarray:
    """Node ids where the car may park on the largest piece of the road network.

    Raises
    ------
    RoadError : that piece has no parking node.
    """
    idx = np.flatnonzero(graph.parking & (graph.component == graph.largest_component))
    if not len(idx):
        raise RoadError.coded("MAIN_ROADS_NO_PARKING", "The main piece of the road network has no place where the car "
                              "may park (only motorways or trunk roads): add the farm tracks to ROADS.")
    return idx


def point_xy(geom: BaseGeometry) -> Point:
    """A point geometry as (x, y); the centroid of any other geometry."""
    p = geom if geom.geom_type == "Point" else geom.centroid
    return (float(p.x), float(p.y))


def check_tank_reach(farm: Farm, fleet: Fleet, layer: str = "FIELDS") -> None:
    """Refuses an APPLICATION_RATE whose tank sprays less than one straight run of a trail.

    The longest straight run is estimated by the longest outline edge of a field less one swath
    (the first loop runs half a swath inside it at both ends).

    Raises
    ------
    FleetError : naming the rate that would work with this tank and swath.
    """
    if fleet.application_rate <= 0:
        return
    longest, where = 0.0, None
    for fa in farm.fields:
        for poly in fa.sprayable.geoms:
            xy = np.asarray(poly.exterior.coords)
            if len(xy) > 1:
                edge = float(np.max(np.hypot(*np.diff(xy, axis=0).T))) - fleet.swath_width
                if edge > longest:
                    longest, where = edge, fa.fid
    if longest > 0 and fleet.tank_spray_length < longest:
        works = fleet.tank_volume * 10_000.0 / (fleet.swath_width * longest)
        raise FleetError.coded(
            "TANK_REACH", "APPLICATION_RATE {rate:g} L/ha lets one {tank:g} L tank spray {m:,.0f} m of a {w:g} m "
            "swath, less than one straight run of the trails ({longest:,.0f} m in {where}): at most {works:,.1f} L/ha "
            "works with this tank and swath (or give TANK_VOLUME the tank's real litres).",
            rate=fleet.application_rate, tank=fleet.tank_volume, m=fleet.tank_spray_length, w=fleet.swath_width,
            longest=longest, where=feature_label(layer, where), works=works)


#: A DEPOT farther than this (m) from every drivable road is a wrong point (or a wrong CRS), not a yard.
DEPOT_MAX_OFF_ROAD_M = 5000.0


def depot_point(graph: RoadGraph, depot: Point | None, centre: Point, *, warn_m: float, warnings: list[str],
                progress: Progress, centre_label: str | None = None,
                inside: Sequence[tuple[Any, BaseGeometry]] = ()) -> Point:
    """The road node the car starts from.

    The given ``depot`` snapped to the roads (a warning when it is more than ``warn_m`` off
    them, or inside one of the ``inside`` (fid, area) fields), else the node of the largest
    piece of the road network nearest ``centre``.

    Raises
    ------
    RoadError : the graph has no node.
    InputError : the depot is more than :data:`DEPOT_MAX_OFF_ROAD_M` from every drivable road.
    """
    if depot is not None:
        nodes, dist = graph.snap([depot])
        if not math.isfinite(float(dist[0])):
            raise RoadError.coded("DEPOT_NO_NODE", "DEPOT cannot be snapped: the road graph has no node.")
        if float(dist[0]) > DEPOT_MAX_OFF_ROAD_M:
            raise InputError.coded(
                "DEPOT_FAR", "DEPOT is {km:,.1f} km from the nearest drivable road of ROADS, so the car's way from it "
                "is unknown: put the depot point where the car starts on the farm's roads, add the roads that lead "
                "to it to ROADS, or leave DEPOT empty (the car then starts on the road nearest the farm).",
                km=float(dist[0]) / 1000)
        for fid, area in inside:
            if area.contains(ShapelyPoint(depot)):
                warnings.append(coded("DEPOT_IN_FIELD", "DEPOT lies inside FIELDS feature {fid}; the car starts from "
                                      "the nearest drivable road, {d:,.0f} m away. Move the depot point onto the road "
                                      "if that is wrong.", fid=fid, d=float(dist[0])))
                break
        if float(dist[0]) > warn_m:
            warnings.append(coded("DEPOT_OFF_ROAD", "DEPOT is {d:,.0f} m from the nearest drivable road; the car "
                                  "starts from that road instead. Move the depot point onto the road network if that "
                                  "is wrong.", d=float(dist[0])))
        return graph.point(int(nodes[0]))
    nodes, _ = graph.snap([centre], component=graph.largest_component)
    xy = graph.point(int(nodes[0]))
    progress.info(coded("NO_DEPOT", "No DEPOT given: the car starts from the road node nearest {centre} ({x:.0f}, "
                        "{y:.0f} in the local frame).", centre=centre_label or coded(
                            "SUBAREAS_CENTRE", "the sub-areas' centre"), x=xy[0], y=xy[1]))
    return xy


# ---------------------------------------------------------------------------- UAVs of a sub-area


@dataclass(frozen=True)
class SubAreaPlan:
    """The UAV plan of one sub-area: the GA's, the MIQP's refinement of it, and how long each took."""

    ga: UavPlan  # RKGA + OR-Tools, access points at the GA's keys
    plan: UavPlan  # access points refined by the MIQP (or the GA's, when it was not accepted)
    refine: RefineReport
    ga_s: float
    miqp_s: float


def plan_uavs(trails: Sequence[Trail], takeoff: Point, landing: Point, settings: MissionSettings, *,
              subarea_id: int, progress: Progress) -> SubAreaPlan:
    """The UAV plan of one sub-area from the car's stops: RKGA + OR-Tools, then the access-point MIQP.

    Raises
    ------
    InfeasibleError : no plan within both limits (named by sub-area).
    """
    from .access import refine_access_points
    from .assign import plan_subarea

    t = time.perf_counter()
    ga = plan_subarea(
        trails, takeoff, landing, settings.fleet, subarea_id=subarea_id, seed=settings.seed + subarea_id,
        population=settings.uav_population, iterations=settings.uav_iterations,
        solve_time_limit_ms=settings.solve_time_limit_ms, progress=SubProgress(progress, 0.0, 0.8),
    )
    ga_s = time.perf_counter() - t
    t = time.perf_counter()
    plan, rep = refine_access_points(ga, trails, settings.fleet, time_limit_s=settings.miqp_time_limit_s,
                                     progress=SubProgress(progress, 0.8, 1.0))
    return SubAreaPlan(ga, plan, rep, ga_s, time.perf_counter() - t)


# ---------------------------------------------------------------------------- the car


@dataclass(frozen=True)
class CarPlan:
    """The car's part of the mission and the UAV plans re-timed for its stops."""

    stops: Mapping[int, SubAreaStops]
    plans: Mapping[int, UavPlan]  # sub-area id -> plan with the chosen stops' car legs
    tour: CarTour
    timeline: MissionTimeline
    stops_s: float
    tour_s: float  # the tour and the timeline


def plan_car(graph: RoadGraph, plans: Mapping[int, UavPlan], depot: Point, settings: MissionSettings, *,
             witnesses: Mapping[int, Point], area_m2: float | None = None, progress: Progress,
             end: Point | None = None, workers=None) -> CarPlan:
    """Stops under radio range and battery for every sub-area, the tour over them, and the timeline.

    The car starts at ``depot`` and comes back to it, or ends at ``end`` when given (a replanned
    mission starts where the car stands and ends at the depot).

    ``witnesses`` are stops known to be feasible (the partition's, or the sorties' own
    take-off); ``area_m2`` is the sprayed area for the timeline's lower bound (default: the
    sorties' spray length times the swath width). Sub-areas are toured from ``plans``' order.

    Raises
    ------
    RoadError : a sub-area with no stop in radio range, or not reachable from the depot.
    """
    from .car import apply_stops, choose_all_stops, plan_car_tour
    from .timeline import mission_timeline

    fleet, carspec = settings.fleet, settings.car
    t = time.perf_counter()
    stops = choose_all_stops(graph, list(plans.values()), fleet, carspec, depot=depot, witnesses=witnesses,
                             progress=SubProgress(progress, 0.0, 0.7), workers=workers)
    stopped = {sid: apply_stops(p, stops[sid]) for sid, p in plans.items()}
    stops_s = time.perf_counter() - t
    t = time.perf_counter()
    tour = plan_car_tour(graph, [stops[sid] for sid in stopped], depot, progress=SubProgress(progress, 0.7, 0.9),
                         end=end)
    if area_m2 is None:
        area_m2 = sum(s.spray_length for p in stopped.values() for s in p.sorties) * fleet.swath_width
    tl = mission_timeline(tour, stops, stopped, fleet, carspec, area_m2=area_m2)
    return CarPlan(stops, stopped, tour, tl, stops_s, time.perf_counter() - t)
