"""Ground-station exports of a checked plan (issue 9): QGroundControl ``.plan``, MAVLink
``QGC WPL 110`` ``.waypoints``, ArduPilot fence files, and the data GPX/KML are made of.

Plain data in, dicts and text out; no QGIS. The QGIS floor reads the ``planmission`` layers,
converts every coordinate to WGS 84 lon/lat and hands them here as :class:`SortieIn`,
:class:`TrailIn` and :class:`StopIn`; it writes GPX and KML with OGR's drivers from
:func:`track_rows`.

The mission of one sortie, as the ground station flies it:

1. ``NAV_TAKEOFF`` (22) at the take-off stop, climbing to the altitude of the first leg;
2. ``DO_CHANGE_SPEED`` (178) to SPEED (ground speed);
3. ``NAV_WAYPOINT`` (16, frame 3: altitude relative to home) at every vertex of the sortie's
   UAV_PATHS line, in order. At the first vertex of each trail the UAV is at SPRAY_ALTITUDE and
   spraying is switched on (ArduPilot ``DO_SPRAYER`` 216 p1=1; PX4 has no DO_SPRAYER:
   ``DO_SET_ACTUATOR`` 187 with actuator 1 = +1); at the trail's last vertex it is switched off
   (p1=0; PX4 actuator 1 = -1). Transit between trails is flown at TRANSIT_ALTITUDE; when that
   differs from SPRAY_ALTITUDE, a waypoint straight above the trail's end (climb) and one straight
   above its start (descent) are added, so the horizontal path is unchanged;
4. ``NAV_LAND`` (21) at the landing stop (the car may have moved: not RTL).

So the flown polyline (home, waypoints, landing) is the UAV_PATHS line itself, and the parts
flown between spray on and off are exactly the sortie's trails.
"""

from __future__ import annotations

import hashlib
import json
import math
from dataclasses import dataclass, field
from typing import Iterable, Sequence

from .errors import InputError, Text, coded

LonLat = tuple[float, float]

# MAVLink numbers used here (common.xml)
MAV_CMD_NAV_WAYPOINT = 16
MAV_CMD_NAV_LAND = 21
MAV_CMD_NAV_TAKEOFF = 22
MAV_CMD_DO_CHANGE_SPEED = 178
MAV_CMD_DO_SET_ACTUATOR = 187
MAV_CMD_DO_SPRAYER = 216
MAV_CMD_NAV_FENCE_RETURN_POINT = 5000
MAV_CMD_NAV_FENCE_POLYGON_VERTEX_INCLUSION = 5001
MAV_CMD_NAV_FENCE_POLYGON_VERTEX_EXCLUSION = 5002
MAV_FRAME_GLOBAL = 0
MAV_FRAME_MISSION = 2
MAV_FRAME_GLOBAL_RELATIVE_ALT = 3
MAV_AUTOPILOT = {"ArduPilot": 3, "PX4": 12}  # MAV_AUTOPILOT_ARDUPILOTMEGA, MAV_AUTOPILOT_PX4
MAV_TYPE_QUADROTOR = 2
FIRMWARES = ("ArduPilot", "PX4")
NAN = float("nan")

#: Highest SPRAY_ALTITUDE accepted (m above the take-off point); spraying UAVs fly 2-5 m above the crop.
MAX_SPRAY_ALTITUDE = 30.0
#: A trail vertex matches a UAV_PATHS vertex when they are this close (m).
MATCH_TOL_M = 0.05
#: Names of the files of a whole mission; per sortie: ``subarea_<S>_uav_<U>.<ext>``.
MISSION_FILES = ("mission.gpx", "mission.kml", "export_manifest.json")
SORTIE_EXTS = ("plan", "waypoints", "fence")
MANIFEST = "export_manifest.json"
EARTH_R = 6_371_008.8


class ExportError(InputError):
    """The layers or parameters cannot be exported as given (the message says what to change)."""


# ------------------------------------------------------------------------------ inputs


@dataclass(frozen=True)
class SortieIn:
    """One UAV_PATHS feature: vertices in WGS 84 lon/lat with M (s since mission start)."""

    subarea_id: int
    uav: int
    lonlat: tuple[LonLat, ...]
    m: tuple[float, ...]
    start_s: float | None = None
    end_s: float | None = None
    fid: int | None = None


@dataclass(frozen=True)
class TrailIn:
    """One TRAILS feature (spray only, drawn from the access point)."""

    trail_id: int
    subarea_id: int
    uav: int
    seq: int
    lonlat: tuple[LonLat, ...]
    fid: int | None = None


@dataclass(frozen=True)
class StopIn:
    subarea_id: int
    kind: str  # takeoff | landing
    lonlat: LonLat
    arrive_s: float = 0.0
    depart_s: float = 0.0


@dataclass(frozen=True)
class CarLegIn:
    lonlat: tuple[LonLat, ...]
    m: tuple[float, ...]
    leg: int = 0


@dataclass(frozen=True)
class ExportSettings:
    speed: float = 6.0  # m/s, cruise and spray (planmission's SPEED)
    spray_altitude: float = 3.0  # m above the take-off point
    transit_altitude: float | None = None  # default: spray_altitude
    firmware: str = "ArduPilot"
    fence_margin: float = 20.0  # m
    hover_speed: float | None = None  # default: speed
    vehicle_type: int = MAV_TYPE_QUADROTOR

    @property
    def transit(self) -> float:
        return self.spray_altitude if self.transit_altitude is None else self.transit_altitude


def check_settings(s: ExportSettings) -> None:
    """Bad parameters raise :class:`ExportError` naming the parameter and the remedy."""
    if not (math.isfinite(s.spray_altitude) and 0 < s.spray_altitude <= MAX_SPRAY_ALTITUDE):
        raise ExportError.coded(
            "EXPORT_SPRAY_ALTITUDE", "SPRAY_ALTITUDE must be more than 0 m and at most {top:g} m above the take-off "
            "point (got {value:g} m): spraying UAVs fly 2-5 m above the crop.", top=MAX_SPRAY_ALTITUDE,
            value=s.spray_altitude)
    if not (math.isfinite(s.transit) and 0 < s.transit <= 120):
        raise ExportError.coded("EXPORT_TRANSIT_ALTITUDE", "TRANSIT_ALTITUDE must be more than 0 m and at most 120 m "
                                "(got {value:g} m); leave it empty to fly transit at SPRAY_ALTITUDE.", value=s.transit)
    if s.firmware not in FIRMWARES:
        raise ExportError.coded("EXPORT_FIRMWARE", "FIRMWARE must be one of {choices} (got {value!r}).",
                                choices=", ".join(FIRMWARES), value=s.firmware)
    if not (math.isfinite(s.speed) and s.speed > 0):
        raise ExportError.coded("EXPORT_SPEED", "SPEED must be greater than 0 m/s (got {value!r}).", value=s.speed)
    if not (math.isfinite(s.fence_margin) and s.fence_margin >= 0):
        raise ExportError.coded("EXPORT_FENCE_MARGIN", "FENCE_MARGIN must be 0 m or more (got {value!r}).",
                                value=s.fence_margin)


# ------------------------------------------------------------------------------ geometry


def local_xy(lonlat: Iterable[LonLat], origin: LonLat) -> list[tuple[float, float]]:
    """Metres east/north of ``origin`` (equirectangular: exact enough within a farm)."""
    lon0, lat0 = origin
    k = math.pi / 180 * EARTH_R
    c = math.cos(math.radians(lat0))
    return [((lon - lon0) * k * c, (lat - lat0) * k) for lon, lat in lonlat]


def from_local(xy: Iterable[tuple[float, float]], origin: LonLat) -> list[LonLat]:
    lon0, lat0 = origin
    k = math.pi / 180 * EARTH_R
    c = math.cos(math.radians(lat0))
    return [(lon0 + x / (k * c), lat0 + y / k) for x, y in xy]


def distance_m(a: LonLat, b: LonLat) -> float:
    (x, y), = local_xy([b], a)
    return math.hypot(x, y)


# ------------------------------------------------------------------------------ matching


@dataclass(frozen=True)
class SortiePlan:
    """A sortie with its trails located on its path: ``spans[k] = (i, j)`` means the k-th trail
    (by seq) is UAV_PATHS vertices i..j."""

    sortie: SortieIn
    trails: tuple[TrailIn, ...]
    spans: tuple[tuple[int, int], ...]
    takeoff: LonLat
    landing: LonLat
    stops: tuple[StopIn, ...]

    @property
    def name(self) -> str:
        return sortie_stem(self.sortie.subarea_id, self.sortie.uav)

    def spraying(self) -> list[bool]:
        """Per vertex: spraying from this vertex to the next."""
        flags = [False] * len(self.sortie.lonlat)
        for i, j in self.spans:
            for k in range(i, j):
                flags[k] = True
        return flags


def sortie_stem(subarea_id: int, uav: int) -> str:
    return f"subarea_{subarea_id}_uav_{uav}"


def _label(s: SortieIn) -> Text:
    if s.fid is None:
        return coded("EXPORT_SORTIE", "UAV_PATHS sortie sub-area {sid}, UAV {uav}", sid=s.subarea_id, uav=s.uav)
    return coded("EXPORT_SORTIE_FEATURE", "UAV_PATHS sortie sub-area {sid}, UAV {uav} (feature {fid})",
                 sid=s.subarea_id, uav=s.uav, fid=s.fid)


def match_plan(sorties: Sequence[SortieIn], trails: Sequence[TrailIn], stops: Sequence[StopIn] = ()
               ) -> list[SortiePlan]:
    """Checks the layers against the planmission contract and locates every trail on its sortie.

    Raises :class:`ExportError` naming the layer, the feature and the remedy."""
    if not sorties:
        raise ExportError.coded("EXPORT_NO_PATHS", "UAV_PATHS has no features: give the UAV_PATHS layer of a "
                                "planmission run.")
    seen: dict[tuple[int, int], SortieIn] = {}
    for s in sorties:
        key = (s.subarea_id, s.uav)
        if key in seen:
            raise ExportError.coded("EXPORT_TWO_SORTIES", "UAV_PATHS has two sorties for sub-area {sid}, UAV {uav} "
                                    "(features {a} and {b}): give the layer of one planmission run.",
                                    sid=s.subarea_id, uav=s.uav, a=seen[key].fid, b=s.fid)
        seen[key] = s
        if len(s.lonlat) < 2:
            raise ExportError.coded("EXPORT_SHORT_SORTIE", "{label} has fewer than two vertices: it is not a flight.",
                                    label=_label(s))
        if len(s.m) != len(s.lonlat) or any(not math.isfinite(t) for t in s.m):
            raise ExportError.coded("EXPORT_NO_M", "{label} has no M values (seconds since mission start at every "
                                    "vertex): give the UAV_PATHS layer planmission wrote (a LineStringM), not a copy "
                                    "saved without M.", label=_label(s))
        if any(b < a - 1e-6 for a, b in zip(s.m[:-1], s.m[1:])):
            raise ExportError.coded("EXPORT_M_DECREASES", "{label}: its M values (s since mission start) decrease "
                                    "along the line; the layer was edited or reversed: export the planmission output "
                                    "as written.", label=_label(s))
        if s.start_s is not None and abs(s.start_s - s.m[0]) > 0.01:
            raise ExportError.coded("EXPORT_START_S", "{label}: start_s ({start:.1f} s) is not the M of its first "
                                    "vertex ({m:.1f} s): the attributes do not belong to this line.", label=_label(s),
                                    start=s.start_s, m=s.m[0])
        if s.end_s is not None and abs(s.end_s - s.m[-1]) > 0.01:
            raise ExportError.coded("EXPORT_END_S", "{label}: end_s ({end:.1f} s) is not the M of its last vertex "
                                    "({m:.1f} s): the attributes do not belong to this line.", label=_label(s),
                                    end=s.end_s, m=s.m[-1])
    by_sortie: dict[tuple[int, int], list[TrailIn]] = {}
    for t in trails:
        key = (t.subarea_id, t.uav)
        if key not in seen:
            raise ExportError.coded(
                "EXPORT_TRAIL_NO_SORTIE", "TRAILS feature {fid} (trail {trail}) belongs to sub-area {sid}, UAV {uav}, "
                "but UAV_PATHS has no such sortie: give the TRAILS and UAV_PATHS of the same planmission run.",
                fid=t.fid, trail=t.trail_id, sid=t.subarea_id, uav=t.uav)
        if len(t.lonlat) < 2:
            raise ExportError.coded("EXPORT_SHORT_TRAIL", "TRAILS feature {fid} (trail {trail}) has fewer than two "
                                    "vertices.", fid=t.fid, trail=t.trail_id)
        by_sortie.setdefault(key, []).append(t)
    stops_by: dict[int, dict[str, StopIn]] = {}
    for st in stops:
        stops_by.setdefault(st.subarea_id, {})[st.kind] = st
    out = []
    for key in sorted(seen):
        s = seen[key]
        ts = sorted(by_sortie.get(key, []), key=lambda t: t.seq)
        if not ts:
            raise ExportError.coded("EXPORT_NO_TRAILS", "{label} has no trails in TRAILS: give the TRAILS and "
                                    "UAV_PATHS of the same planmission run.", label=_label(s))
        spans = _locate(s, ts)
        st = stops_by.get(s.subarea_id, {})
        takeoff, landing = s.lonlat[0], s.lonlat[-1]
        for kind, p in (("takeoff", takeoff), ("landing", landing)):
            if kind in st and distance_m(st[kind].lonlat, p) > 1.0:
                d = distance_m(st[kind].lonlat, p)
                if kind == "takeoff":
                    raise ExportError.coded("EXPORT_TAKEOFF_STOP", "STOPS: the takeoff stop of sub-area {sid} is "
                                            "{d:,.0f} m from where {label} starts: give the STOPS of the same "
                                            "planmission run (or leave STOPS empty).", sid=s.subarea_id, d=d,
                                            label=_label(s))
                raise ExportError.coded("EXPORT_LANDING_STOP", "STOPS: the landing stop of sub-area {sid} is {d:,.0f} "
                                        "m from where {label} ends: give the STOPS of the same planmission run (or "
                                        "leave STOPS empty).", sid=s.subarea_id, d=d, label=_label(s))
        out.append(SortiePlan(s, tuple(ts), tuple(spans), takeoff, landing, tuple(st.values())))
    return out


def _locate(s: SortieIn, trails: Sequence[TrailIn]) -> list[tuple[int, int]]:
    origin = s.lonlat[0]
    path = local_xy(s.lonlat, origin)
    spans = []
    cursor = 1
    for t in trails:
        txy = local_xy(t.lonlat, origin)
        n = len(txy)
        found = None
        for i in range(cursor, len(path) - n + 1):
            if all(math.dist(path[i + k], txy[k]) <= MATCH_TOL_M for k in range(n)):
                found = i
                break
        if found is None:
            raise ExportError.coded(
                "EXPORT_TRAIL_NOT_ON_PATH", "TRAILS feature {fid} (trail {trail}, seq {seq}) of sub-area {sid}, UAV "
                "{uav} is not part of {label} where its seq puts it: give the TRAILS and UAV_PATHS of the same "
                "planmission run, unedited.", fid=t.fid, trail=t.trail_id, seq=t.seq, sid=t.subarea_id, uav=t.uav,
                label=_label(s))
        spans.append((found, found + n - 1))
        cursor = found + n
    if spans[-1][1] >= len(path) - 1 or spans[0][0] < 1:
        raise ExportError.coded("EXPORT_TRAILS_AT_ENDS", "{label}: its trails reach its take-off or landing point; "
                                "the path must go from the car to the trails and back.", label=_label(s))
    return spans


# ------------------------------------------------------------------------------ mission items


@dataclass(frozen=True)
class Item:
    command: int
    frame: int
    params: tuple[float, float, float, float, float, float, float]
    autocontinue: bool = True
    role: str = ""  # takeoff | speed | wp | spray_on | spray_off | land | climb | descend

    @property
    def is_nav(self) -> bool:
        return self.command in (MAV_CMD_NAV_WAYPOINT, MAV_CMD_NAV_TAKEOFF, MAV_CMD_NAV_LAND)


@dataclass(frozen=True)
class SortieMission:
    plan: SortiePlan
    settings: ExportSettings
    items: tuple[Item, ...]
    home: tuple[float, float, float]  # lat, lon, alt
    inclusion: tuple[tuple[float, float], ...]  # lat, lon (open ring)
    exclusions: tuple[tuple[tuple[float, float], ...], ...]
    rally: tuple[tuple[float, float, float], ...]  # lat, lon, alt (relative)

    @property
    def name(self) -> str:
        return self.plan.name


def _spray(on: bool, firmware: str) -> Item:
    if firmware == "PX4":  # PX4 has no DO_SPRAYER: the pump on actuator 1 (Actuator Set 1), +1 on, -1 off
        return Item(MAV_CMD_DO_SET_ACTUATOR, MAV_FRAME_MISSION, (1.0 if on else -1.0, NAN, NAN, NAN, NAN, NAN, 0.0),
                    role="spray_on" if on else "spray_off")
    return Item(MAV_CMD_DO_SPRAYER, MAV_FRAME_MISSION, (1.0 if on else 0.0, 0, 0, 0, 0, 0, 0),
                role="spray_on" if on else "spray_off")


def _wp(p: LonLat, alt: float, role: str = "wp") -> Item:
    return Item(MAV_CMD_NAV_WAYPOINT, MAV_FRAME_GLOBAL_RELATIVE_ALT, (0.0, 0.0, 0.0, NAN, p[1], p[0], alt), role=role)


def mission_items(plan: SortiePlan, settings: ExportSettings) -> list[Item]:
    """The mission of one sortie (see the module docstring)."""
    spray_alt, transit_alt = settings.spray_altitude, settings.transit
    lonlat = plan.sortie.lonlat
    starts = {i: k for k, (i, _) in enumerate(plan.spans)}
    ends = {j: k for k, (_, j) in enumerate(plan.spans)}
    first_alt = spray_alt if 1 in starts else transit_alt
    items = [Item(MAV_CMD_NAV_TAKEOFF, MAV_FRAME_GLOBAL_RELATIVE_ALT,
                  (0.0, 0.0, 0.0, NAN, plan.takeoff[1], plan.takeoff[0], max(first_alt, transit_alt)),
                  role="takeoff"),
             Item(MAV_CMD_DO_CHANGE_SPEED, MAV_FRAME_MISSION, (1.0, settings.speed, -1.0, 0.0, 0, 0, 0),
                  role="speed")]
    spraying = False
    for i in range(1, len(lonlat) - 1):
        p = lonlat[i]
        if i in starts:
            if transit_alt != spray_alt:
                items.append(_wp(p, transit_alt))
                items.append(_wp(p, spray_alt, "descend"))
            else:
                items.append(_wp(p, spray_alt))
            items.append(_spray(True, settings.firmware))
            spraying = True
        elif i in ends:
            items.append(_wp(p, spray_alt))
        else:
            items.append(_wp(p, spray_alt if spraying else transit_alt))
        if i in ends:
            items.append(_spray(False, settings.firmware))
            spraying = False
            if transit_alt != spray_alt:
                items.append(_wp(p, transit_alt, "climb"))
    items.append(Item(MAV_CMD_NAV_LAND, MAV_FRAME_GLOBAL_RELATIVE_ALT,
                      (0.0, 0.0, 0.0, NAN, plan.landing[1], plan.landing[0], 0.0), role="land"))
    return items


def fence_polygon(points: Sequence[LonLat], margin: float) -> list[tuple[float, float]]:
    """The convex hull of ``points`` grown by ``margin`` m (mitred corners, so it holds a disc of
    ``margin`` around every point), as an open ring of (lat, lon), counter-clockwise."""
    from shapely.geometry import MultiPoint

    origin = points[0]
    hull = MultiPoint(local_xy(points, origin)).convex_hull
    grown = hull.buffer(max(margin, 0.5), join_style="mitre", mitre_limit=2.0).simplify(0.5)
    ring = list(grown.exterior.coords)[:-1]
    return [(lat, lon) for lon, lat in from_local(ring, origin)]


def build_missions(plans: Sequence[SortiePlan], settings: ExportSettings,
                   no_fly: Sequence[Sequence[LonLat]] = ()) -> list[SortieMission]:
    """One :class:`SortieMission` per sortie.

    The geofence of a sortie holds its whole sub-area (the convex hull of every sortie of the
    sub-area and its car stops) grown by FENCE_MARGIN. ``no_fly`` (NO_FLY outer rings in lon/lat):
    those that meet the fence become its exclusion polygons."""
    check_settings(settings)
    by_sub: dict[int, list[LonLat]] = {}
    for p in plans:
        pts = by_sub.setdefault(p.sortie.subarea_id, [])
        pts.extend(p.sortie.lonlat)
        pts.extend(st.lonlat for st in p.stops)
    out = []
    for p in plans:
        inclusion = fence_polygon(by_sub[p.sortie.subarea_id], settings.fence_margin)
        exclusions = _near_exclusions(inclusion, no_fly)
        rally_pts = []
        for st in sorted(p.stops, key=lambda s: s.kind != "takeoff"):
            rally_pts.append(st.lonlat)
        if not rally_pts:
            rally_pts = [p.takeoff, p.landing]
        rally: list[tuple[float, float, float]] = []
        for q in rally_pts:
            if all(distance_m(q, (r[1], r[0])) > 0.5 for r in rally):
                rally.append((q[1], q[0], settings.transit))
        out.append(SortieMission(p, settings, tuple(mission_items(p, settings)),
                                 (p.takeoff[1], p.takeoff[0], 0.0), tuple(inclusion), tuple(exclusions),
                                 tuple(rally)))
    return out


def _near_exclusions(inclusion, no_fly) -> list[tuple[tuple[float, float], ...]]:
    if not no_fly:
        return []
    from shapely.geometry import Polygon

    fence = Polygon([(lon, lat) for lat, lon in inclusion])
    out = []
    for ring in no_fly:
        poly = Polygon(ring)
        if poly.is_valid and poly.intersects(fence):
            out.append(tuple((lat, lon) for lon, lat in list(poly.exterior.coords)[:-1]))
    return out


# ------------------------------------------------------------------------------ file formats


def _json_num(v: float):
    """QGC writes NaN parameters as null (JsonHelper::possibleNaNJsonValue reads them back)."""
    if isinstance(v, float) and math.isnan(v):
        return None
    if isinstance(v, float) and v.is_integer() and abs(v) < 1e15:
        return int(v) if abs(v) < 1e9 else v
    return v


def plan_json(m: SortieMission) -> dict:
    """The QGroundControl plan (``.plan``) as QGC's loader requires it: PlanMasterController
    (fileType "Plan", version 1, groundStation, mission/geoFence/rallyPoints objects),
    MissionController::_loadJsonMissionFileV2 (plannedHomePosition [lat, lon, alt], items,
    firmwareType), MissionItem::load (SimpleItem: 7 params, autoContinue, command, frame,
    doJumpId), GeoFenceController (version 2, polygons with version 1 and inclusion, circles)
    and RallyPointController (version 2, points [lat, lon, alt])."""
    s = m.settings
    items = []
    for k, it in enumerate(m.items, start=1):
        d = {"autoContinue": it.autocontinue, "command": it.command, "doJumpId": k, "frame": it.frame,
             "params": [_json_num(float(v)) for v in it.params], "type": "SimpleItem"}
        if it.is_nav and it.command != MAV_CMD_NAV_LAND:
            d.update({"AMSLAltAboveTerrain": None, "Altitude": it.params[6], "AltitudeMode": 1})
        items.append(d)
    polygons = [{"inclusion": True, "polygon": [[lat, lon] for lat, lon in m.inclusion], "version": 1}]
    polygons += [{"inclusion": False, "polygon": [[lat, lon] for lat, lon in ring], "version": 1}
                 for ring in m.exclusions]
    return {
        "fileType": "Plan",
        "geoFence": {"circles": [], "polygons": polygons, "version": 2},
        "groundStation": "QGroundControl",
        "mission": {
            "cruiseSpeed": s.speed,
            "firmwareType": MAV_AUTOPILOT[s.firmware],
            "globalPlanAltitudeMode": 1,
            "hoverSpeed": s.hover_speed if s.hover_speed is not None else s.speed,
            "items": items,
            "plannedHomePosition": list(m.home),
            "vehicleType": s.vehicle_type,
            "version": 2,
        },
        "rallyPoints": {"points": [list(p) for p in m.rally], "version": 2},
        "version": 1,
    }


def _fmt(v: float, nd: int) -> str:
    if isinstance(v, float) and math.isnan(v):
        return "nan"
    return f"{float(v):.{nd}f}"


def _wpl_line(seq: int, current: int, frame: int, command: int, params: Sequence[float], autocontinue: int,
              nan_as_zero: bool) -> str:
    ps = [0.0 if (nan_as_zero and isinstance(v, float) and math.isnan(v)) else v for v in params]
    cols = [str(seq), str(current), str(frame), str(command)]
    cols += [_fmt(v, 8) for v in ps[:4]]
    cols += [_fmt(ps[4], 10), _fmt(ps[5], 10), _fmt(ps[6], 6), str(autocontinue)]
    return "\t".join(cols)


def waypoints_text(m: SortieMission) -> str:
    """``QGC WPL 110``: line 0 the home position (frame 0, absolute), then the items, 12
    tab-separated columns (INDEX, CURRENT, FRAME, COMMAND, P1-P4, LAT, LON, ALT, AUTOCONTINUE),
    10 decimals for latitude and longitude (pymavlink's own writer keeps 6, about 0.1 m).

    ArduPilot: a NaN parameter (yaw "unchanged") is written 0, which ArduPilot treats alike and
    which Mission Planner's parser reads; PX4 keeps ``nan``, its "no change"."""
    zero = m.settings.firmware == "ArduPilot"
    lat, lon, alt = m.home
    lines = ["QGC WPL 110",
             _wpl_line(0, 1, MAV_FRAME_GLOBAL, MAV_CMD_NAV_WAYPOINT, (0, 0, 0, 0, lat, lon, alt), 1, True)]
    for k, it in enumerate(m.items, start=1):
        lines.append(_wpl_line(k, 0, it.frame, it.command, it.params, int(it.autocontinue), zero))
    return "\n".join(lines) + "\n"


def fence_text(m: SortieMission) -> str:
    """ArduPilot's polygon fence (4.0 and later) as Mission Planner's Fence plan and MAVProxy's
    ``fence load`` read it: ``QGC WPL 110`` fence items, the return point (5000, the landing stop)
    first, then the inclusion polygon's vertices (5001, p1 = vertex count) and any exclusion
    polygon's (5002). (The older "lat lon per line" .fen form holds one inclusion polygon only.)"""
    lines = ["QGC WPL 110"]
    seq = 0
    lat, lon = m.plan.landing[1], m.plan.landing[0]
    lines.append(_wpl_line(seq, 0, MAV_FRAME_GLOBAL, MAV_CMD_NAV_FENCE_RETURN_POINT, (0, 0, 0, 0, lat, lon, 0), 1,
                           True))
    rings = [(MAV_CMD_NAV_FENCE_POLYGON_VERTEX_INCLUSION, m.inclusion)]
    rings += [(MAV_CMD_NAV_FENCE_POLYGON_VERTEX_EXCLUSION, r) for r in m.exclusions]
    for cmd, ring in rings:
        for la, lo in ring:
            seq += 1
            lines.append(_wpl_line(seq, 0, MAV_FRAME_GLOBAL, cmd, (len(ring), 0, 0, 0, la, lo, 0), 1, True))
    return "\n".join(lines) + "\n"


# ------------------------------------------------------------------------------ GPX / KML data


@dataclass(frozen=True)
class TrackPiece:
    """A run of the flown polyline that is all spraying or all transit (for KML styling)."""

    lonlat: tuple[LonLat, ...]
    spraying: bool
    altitude: float


def sortie_pieces(m: SortieMission) -> list[TrackPiece]:
    """The UAV_PATHS line cut at spray on/off: spraying pieces are exactly the trails."""
    p = m.plan
    pts = p.sortie.lonlat
    flags = p.spraying()
    out = []
    start = 0
    for i in range(1, len(pts)):
        last = i == len(pts) - 1
        if last or flags[i] != flags[start]:
            out.append(TrackPiece(tuple(pts[start:i + 1]), flags[start],
                                  m.settings.spray_altitude if flags[start] else m.settings.transit))
            start = i
    return out


def sortie_altitudes(m: SortieMission) -> list[float]:
    """Relative altitude at each UAV_PATHS vertex (0 on the ground at take-off and landing)."""
    p = m.plan
    n = len(p.sortie.lonlat)
    flags = p.spraying()
    alts = []
    for i in range(n):
        if i == 0 or i == n - 1:
            alts.append(0.0)
        elif flags[i] or flags[i - 1]:
            alts.append(m.settings.spray_altitude)
        else:
            alts.append(m.settings.transit)
    return alts


# ------------------------------------------------------------------------------ the folder


def sortie_files(subarea_id: int, uav: int) -> list[str]:
    stem = sortie_stem(subarea_id, uav)
    return [f"{stem}.{e}" for e in SORTIE_EXTS]


def is_export_file(name: str) -> bool:
    """A file name this export writes (so OVERWRITE removes only ours)."""
    import re

    return name in MISSION_FILES or re.fullmatch(r"subarea_-?\d+_uav_-?\d+\.(plan|waypoints|fence)", name) is not None


def plan_digest(sorties: Sequence[SortieIn]) -> str:
    """Identifies the plan a folder's files were made from (vertices to the cm, M to 0.1 s)."""
    h = hashlib.sha256()
    for s in sorted(sorties, key=lambda s: (s.subarea_id, s.uav)):
        h.update(f"{s.subarea_id}/{s.uav}:".encode())
        for (lon, lat), t in zip(s.lonlat, s.m):
            h.update(f"{lon:.7f},{lat:.7f},{t:.1f};".encode())
    return h.hexdigest()[:16]


def manifest_json(digest: str, missions: Sequence[SortieMission], start_iso: str) -> str:
    return json.dumps({
        "generator": "coverage_planner exportmission",
        "plan_digest": digest,
        "mission_start": start_iso,
        "firmware": missions[0].settings.firmware if missions else None,
        "sorties": [{"subarea_id": m.plan.sortie.subarea_id, "uav": m.plan.sortie.uav,
                     "files": sortie_files(m.plan.sortie.subarea_id, m.plan.sortie.uav), "items": len(m.items)}
                    for m in missions],
    }, indent=1) + "\n"


@dataclass
class ExportSummary:
    folder: str
    files: dict[tuple[int, int], list[str]] = field(default_factory=dict)  # per sortie
    mission_files: list[str] = field(default_factory=list)
    items: dict[tuple[int, int], int] = field(default_factory=dict)


def summary_of(folder: str, missions: Sequence[SortieMission]) -> ExportSummary:
    """What :func:`write` will write (file names and items per sortie), before writing."""
    out = ExportSummary(folder, mission_files=list(MISSION_FILES))
    for m in missions:
        key = (m.plan.sortie.subarea_id, m.plan.sortie.uav)
        out.files[key] = sortie_files(*key)
        out.items[key] = len(m.items)
    return out


def report_html(summary: ExportSummary, *, tr=lambda s: s) -> str:
    """The report's section listing the files per sortie (headings through ``tr``, the floor's translator)."""
    import html

    rows = "".join(
        f"<tr><td>{sid}</td><td>{uav}</td><td>{summary.items.get((sid, uav), '')}</td><td>"
        + ", ".join(f"<code>{html.escape(f)}</code>" for f in files) + "</td></tr>"
        for (sid, uav), files in sorted(summary.files.items()))
    whole = ", ".join(f"<code>{html.escape(f)}</code>" for f in summary.mission_files)
    head = "".join(f"<th>{html.escape(h)}</th>" for h in (tr("sub-area"), tr("UAV"), tr("mission items"),
                                                                    tr("files")))
    return (f"<h2>{html.escape(tr('Ground-station files'))}</h2>"
            "<p>" + tr("In {folder}. Whole mission: {files}.").format(
                folder=f"<code>{html.escape(summary.folder)}</code>", files=whole) + "</p>"
            f"<table><thead><tr>{head}</tr></thead><tbody>{rows}</tbody></table>")
