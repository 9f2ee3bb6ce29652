"""The output contract: every layer the algorithms write, its fields, and the rows of a plan.

Other tools read these layers, so names and types here do not change without a release
note. A layer's geometry is one of :class:`GeometryKind`; a ``LINESTRING_M`` carries one
measure per vertex, seconds since the mission start (the car leaves the depot at 0). Rows
are in the input CRS; the QGIS floor (``processing/convert.py``) only maps these types to
QGIS types and writes them.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum
from typing import TYPE_CHECKING, Any, Iterable, Mapping, Sequence

from shapely.geometry import LineString, Point, shape
from shapely.geometry import mapping as _mapping
from shapely.geometry.base import BaseGeometry

from .model import TIME_TOL, Fleet, UavPlan, polyline_length

if TYPE_CHECKING:
    from .geometry import Farm, LocalFrame
    from .partition import PartitionResult
    from .timeline import MissionTimeline


class GeometryKind(Enum):
    MULTIPOLYGON = "multipolygon"
    LINESTRING = "linestring"
    LINESTRING_M = "linestring_m"  # M = s since the mission start, one per vertex
    POINT = "point"


@dataclass(frozen=True)
class Layer:
    """One output layer: its geometry and its fields (name, Python type) in order.

    An ``int`` field whose name ends in ``_id`` is a 64-bit integer."""

    geometry: GeometryKind
    fields: tuple[tuple[str, type], ...]

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(n for n, _ in self.fields)


@dataclass(frozen=True)
class Row:
    """One output feature: geometry in the input CRS and its attributes.

    ``m`` carries one measure per vertex of a LineString (seconds since mission start)."""

    geometry: BaseGeometry
    attributes: dict[str, Any]
    m: tuple[float, ...] | None = None


# ---------------------------------------------------------------------------- the layers

#: generatetrails TRAILS.
GENERATED_TRAILS = Layer(GeometryKind.LINESTRING, (
    ("trail_id", int), ("field_fid", int), ("pattern", str), ("kind", str),
    ("length_m", float), ("turns", int), ("turning_rad", float),
))
#: planmission SUBAREAS.
SUBAREAS = Layer(GeometryKind.MULTIPOLYGON, (
    ("subarea_id", int), ("visit_order", int), ("area_m2", float), ("n_trails", int)))
#: planmission and planuavpaths TRAILS: the spray path as flown, from its access point.
FLOWN_TRAILS = Layer(GeometryKind.LINESTRING, (
    ("trail_id", int), ("subarea_id", int), ("uav", int), ("seq", int), ("length_m", float)))
#: planmission UAV_PATHS and routecar TIMED_UAV_PATHS: one sortie each, timed.
TIMED_UAV_PATHS = Layer(GeometryKind.LINESTRING_M, (
    ("subarea_id", int), ("uav", int), ("start_s", float), ("end_s", float), ("length_m", float),
    ("spray_m", float), ("litres", float), ("speed_mps", float)))
#: planmission and routecar CAR_ROUTE: legs covering the whole mission in time order.
CAR_ROUTE = Layer(GeometryKind.LINESTRING_M, (
    ("leg", int), ("from_subarea", int), ("to_subarea", int), ("length_m", float)))
#: planmission and routecar STOPS.
STOPS = Layer(GeometryKind.POINT, (
    ("subarea_id", int), ("kind", str), ("arrive_s", float), ("depart_s", float)))
#: partitionfarm SUBAREAS.
PARTITION_SUBAREAS = Layer(GeometryKind.MULTIPOLYGON, (
    ("subarea_id", int), ("area_m2", float), ("perimeter_m", float), ("n_trails", int),
    ("spray_m", float), ("max_radius_m", float)))
#: partitionfarm STOPS: the witness stop, as take-off and as landing.
PARTITION_STOPS = Layer(GeometryKind.POINT, (("subarea_id", int), ("kind", str)))
#: planuavpaths UAV_PATHS: one sortie each, car to car, untimed.
UAV_PATHS = Layer(GeometryKind.LINESTRING, (
    ("subarea_id", int), ("uav", int), ("length_m", float), ("spray_m", float), ("transit_m", float),
    ("litres", float)))

#: planmission NO_SPRAY: what of each field the plan does not spray, and why (:data:`NO_SPRAY_KINDS`).
NO_SPRAY = Layer(GeometryKind.MULTIPOLYGON, (("field_fid", int), ("kind", str), ("area_m2", float)))
#: Why a part of a field is not sprayed: an OBSTACLES polygon; a NO_FLY area grown by CLEARANCE; cut
#: off from every place the car may park by the NO_FLY areas (the plan leaves it out with a warning).
NO_SPRAY_KINDS = ("obstacle", "no_fly", "walled_in")

#: The layers of planmission, by output name.
MISSION_LAYERS: dict[str, Layer] = {
    "SUBAREAS": SUBAREAS, "TRAILS": FLOWN_TRAILS, "UAV_PATHS": TIMED_UAV_PATHS, "CAR_ROUTE": CAR_ROUTE,
    "STOPS": STOPS, "NO_SPRAY": NO_SPRAY,
}

STOP_KINDS = ("takeoff", "landing")


# ---------------------------------------------------------------------------- rows


def generated_trail_row(frame: LocalFrame, trail, field_fid: Any, pattern: str, metrics) -> Row:
    """A generatetrails row from a trail and its :func:`trails.trail_metrics`."""
    return Row(frame.to_input(LineString(trail.coords)), {
        "trail_id": trail.trail_id, "field_fid": field_fid, "pattern": pattern, "kind": trail.kind,
        "length_m": round(metrics.length, 3), "turns": metrics.turns, "turning_rad": round(metrics.turning_rad, 6),
    })


def partition_rows(part: PartitionResult, frame: LocalFrame) -> tuple[list[Row], list[Row]]:
    """partitionfarm's SUBAREAS and STOPS (the witness stop as take-off and landing)."""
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
    return sub_rows, stop_rows


#: Parts of a no-spray area smaller than this (m²) are slivers of the geometry operations.
NO_SPRAY_MIN_AREA = 0.01


def no_spray_rows(farm: Farm, clearance: float, frame: LocalFrame) -> list[Row]:
    """NO_SPRAY: for every field (in FIELDS order) the parts of its outline the plan does not spray,
    one row per cause: under OBSTACLES, within CLEARANCE of a NO_FLY area, or walled in by them."""
    import shapely
    from shapely.geometry import MultiPolygon

    from .geometry import polygon_parts

    no_fly = shapely.union_all([g.buffer(clearance, join_style="mitre", mitre_limit=2.0) if clearance > 0 else g
                                for g in farm.no_fly]) if farm.no_fly else None
    rows: list[Row] = []
    for fa in farm.fields:
        left = fa.outline.difference(fa.sprayable)
        if left.is_empty:
            continue
        parts = {"obstacle": left.intersection(farm.obstacles) if not farm.obstacles.is_empty else None}
        rest = left.difference(parts["obstacle"]) if parts["obstacle"] is not None else left
        parts["no_fly"] = rest.intersection(no_fly) if no_fly is not None else None
        parts["walled_in"] = rest.difference(parts["no_fly"]) if parts["no_fly"] is not None else rest
        for kind in NO_SPRAY_KINDS:
            polys = [p for p in polygon_parts(parts[kind]) if p.area >= NO_SPRAY_MIN_AREA] \
                if parts[kind] is not None else []
            if polys:
                geom = MultiPolygon(polys)
                rows.append(Row(frame.to_input(geom), {"field_fid": fa.fid, "kind": kind,
                                                       "area_m2": round(geom.area, 2)}))
    return rows


def subarea_rows(part: PartitionResult, visit_order: Sequence[int], frame: LocalFrame) -> list[Row]:
    """planmission's SUBAREAS: the partition's sub-areas with their place in the car's tour."""
    order = {sid: i + 1 for i, sid in enumerate(visit_order)}
    return [Row(frame.to_input(shape(_mapping(sa.geometry))), {
        "subarea_id": sa.subarea_id, "visit_order": order[sa.subarea_id], "area_m2": round(sa.area, 2),
        "n_trails": len(sa.trails)}) for sa in part.subareas]


def flown_trail_rows(plans: Mapping[int, UavPlan], order: Iterable[int], frame: LocalFrame) -> list[Row]:
    """TRAILS: each visit's spray path as flown, sub-areas in ``order``, sorties by UAV."""
    rows: list[Row] = []
    for sid in order:
        for s in plans[sid].sorties:
            for seq, v in enumerate(s.visits, start=1):
                rows.append(Row(LineString(frame.points_to_input(v.path)), {
                    "trail_id": v.trail_id, "subarea_id": sid, "uav": s.uav, "seq": seq,
                    "length_m": round(v.spray_length, 3)}))
    return rows


def uav_path_rows(plans: Mapping[int, UavPlan], order: Iterable[int], frame: LocalFrame,
                  fleet: Fleet) -> list[Row]:
    """planuavpaths' UAV_PATHS: one untimed line per sortie, car to car, with the litres it sprays."""
    rows: list[Row] = []
    for sid in order:
        for s in plans[sid].sorties:
            xy = [p for p, _ in fleet.flight_path(s)]
            flown = fleet.flown_length(s)
            transit = s.transit_length if not fleet.has_no_fly else flown - s.spray_length
            rows.append(Row(LineString(frame.points_to_input(xy)), {
                "subarea_id": sid, "uav": s.uav, "length_m": round(flown, 3),
                "spray_m": round(s.spray_length, 3), "transit_m": round(transit, 3),
                "litres": round(fleet.litres(s.spray_length), 3)}))
    return rows


def timed_uav_path_rows(timeline: MissionTimeline, frame: LocalFrame, fleet: Fleet) -> list[Row]:
    """UAV_PATHS of planmission (TIMED_UAV_PATHS of routecar): one LineStringM per sortie, M the seconds
    since mission start under the corner model, ``speed_mps`` the cruise SPEED (a ground station's)."""
    return [Row(LineString(frame.points_to_input(ts.coords)), {
        "subarea_id": ts.subarea_id, "uav": ts.uav, "start_s": round(ts.times[0], 3),
        "end_s": round(ts.times[-1], 3), "length_m": round(ts.length, 3),
        "spray_m": round(ts.spray_length, 3), "litres": round(fleet.litres(ts.spray_length), 3),
        "speed_mps": fleet.speed}, m=tuple(ts.times)) for ts in timeline.sorties]


@dataclass(frozen=True)
class CarRouteLeg:
    """One CAR_ROUTE feature: a drive, or the spell at one sub-area; ``None`` is the depot."""

    leg: int
    from_subarea: int | None
    to_subarea: int | None
    xy: tuple[tuple[float, float], ...]
    t: tuple[float, ...]  # s since mission start, one per vertex
    length_m: float


def car_legs(timeline: MissionTimeline) -> list[CarRouteLeg]:
    """The car's route cut into legs that cover the whole mission, in time order.

    Legs alternate: the drive to a sub-area (``from_subarea`` the previous one, None for
    the depot), then the spell at it (take-off stop, drive to the landing stop, service),
    and finally the drive back to the depot. Parked spells are repeated points with
    increasing time.
    """
    route = list(timeline.car_route)
    bounds: list[tuple[float, float, Any, Any]] = []
    prev = None
    t_prev = route[0][2] if route else 0.0
    for st in timeline.subareas:
        sid = st.subarea_id
        bounds.append((t_prev, st.car_arrive_s, prev, sid))
        bounds.append((st.car_arrive_s, st.service_end_s, sid, sid))
        prev, t_prev = sid, st.service_end_s
    bounds.append((t_prev, route[-1][2] if route else t_prev, prev, None))
    legs = []
    for k, (a, b, frm, to) in enumerate(bounds, start=1):
        pts = [p for p in route if a - TIME_TOL <= p[2] <= b + TIME_TOL]
        if not pts:
            # a zero-length drive: the car is already where the leg ends
            here = min(route, key=lambda p: abs(p[2] - a))
            pts = [(here[0], here[1], a)]
        if len(pts) == 1:
            pts = [pts[0], (pts[0][0], pts[0][1], b)]
        xy = tuple((p[0], p[1]) for p in pts)
        legs.append(CarRouteLeg(k, frm, to, xy, tuple(p[2] for p in pts), polyline_length(xy)))
    return legs


def car_route_rows(timeline: MissionTimeline, frame: LocalFrame) -> list[Row]:
    """CAR_ROUTE: the legs of :func:`car_legs` as LineStringM."""
    return [Row(LineString(frame.points_to_input(leg.xy)), {
        "leg": leg.leg, "from_subarea": leg.from_subarea, "to_subarea": leg.to_subarea,
        "length_m": round(leg.length_m, 3)}, m=leg.t) for leg in car_legs(timeline)]


def car_stop_rows(timeline: MissionTimeline, frame: LocalFrame) -> list[Row]:
    """STOPS: where and when the car parks (take-off and landing of each sub-area)."""
    rows = []
    for stop in timeline.stops:
        (x, y), = frame.points_to_input([stop.point])
        rows.append(Row(Point(x, y), {"subarea_id": stop.subarea_id, "kind": stop.kind,
                                      "arrive_s": round(stop.arrive_s, 3), "depart_s": round(stop.depart_s, 3)}))
    return rows


def car_rows(timeline: MissionTimeline, frame: LocalFrame, fleet: Fleet) -> dict[str, list[Row]]:
    """The layers the car's plan makes: UAV_PATHS (timed), CAR_ROUTE, STOPS."""
    return {"UAV_PATHS": timed_uav_path_rows(timeline, frame, fleet),
            "CAR_ROUTE": car_route_rows(timeline, frame),
            "STOPS": car_stop_rows(timeline, frame)}

