"""Independent readers of the exported files (issue 9) and the checks every test applies.

Nothing here imports coverage_planner: the files are read back with pymavlink (``.waypoints``,
``.fence``), with the rules of QGroundControl's own loader (``.plan``, re-stated below from
PlanMasterController / MissionController / MissionItem / GeoFenceController / RallyPointController /
QGCFencePolygon / JsonHelper), with gpxpy (GPX) and with OGR (KML), and compared with the layers.
"""

from __future__ import annotations

import json
import math
import os

os.environ.setdefault("MAVLINK20", "1")  # pymavlink's fence loader needs MAVLink 2

from pyproj import Geod  # noqa: E402

GEOD = Geod(ellps="WGS84")
NAV = (16, 21, 22)
SPRAY_CMDS = (216, 187)


def dist_m(a, b) -> float:
    """Geodesic distance between two (lon, lat)."""
    return GEOD.inv(a[0], a[1], b[0], b[1])[2]


def point_line_m(p, line) -> float:
    """Distance (m) from lon/lat ``p`` to a lon/lat polyline (local metres around p)."""
    k = math.pi / 180 * 6_371_008.8
    c = math.cos(math.radians(p[1]))
    px, py = 0.0, 0.0
    best = math.inf
    pts = [((lon - p[0]) * k * c, (lat - p[1]) * k) for lon, lat in line]
    for (ax, ay), (bx, by) in zip(pts[:-1], pts[1:]):
        dx, dy = bx - ax, by - ay
        sq = dx * dx + dy * dy
        t = 0.0 if sq == 0 else max(0.0, min(1.0, ((px - ax) * dx + (py - ay) * dy) / sq))
        best = min(best, math.hypot(ax + t * dx - px, ay + t * dy - py))
    return best


# ----------------------------------------------------------------------------- QGC's loader


class QgcLoadError(AssertionError):
    pass


def _need(obj, key, types, where, required=True):
    if key not in obj:
        if required:
            raise QgcLoadError(f"{where}: the following required keys are missing: {key}")
        return
    v = obj[key]
    ok = any((t is float and (isinstance(v, (int, float)) and not isinstance(v, bool) or v is None))
             or (t is not float and isinstance(v, t) and not (t is int and isinstance(v, bool))) for t in types)
    if not ok:
        raise QgcLoadError(f"{where}: incorrect value type for {key}: {v!r}")


def _coord(v, n, where):
    if not isinstance(v, list) or len(v) != n:
        raise QgcLoadError(f"{where}: coordinate array must contain {n} values")
    for x in v:
        if not (x is None or (isinstance(x, (int, float)) and not isinstance(x, bool))):
            raise QgcLoadError(f"{where}: coordinate array may only contain double values")


def qgc_load(doc: dict) -> dict:
    """QGroundControl's checks when it opens a .plan; returns the mission object or raises."""
    _need(doc, "groundStation", (str,), "plan")
    _need(doc, "fileType", (str,), "plan")
    _need(doc, "version", (float,), "plan")
    if doc["fileType"] != "Plan":
        raise QgcLoadError("Incorrect file type key")
    if int(doc["version"]) != 1:
        raise QgcLoadError("Plan file version must be 1")
    for k in ("mission", "geoFence", "rallyPoints"):
        _need(doc, k, (dict,), "plan")
    m = doc["mission"]
    _need(m, "plannedHomePosition", (list,), "mission")
    _need(m, "items", (list,), "mission")
    _need(m, "firmwareType", (float,), "mission")
    for k in ("vehicleType", "cruiseSpeed", "hoverSpeed", "globalPlanAltitudeMode"):
        _need(m, k, (float,), "mission", required=False)
    _coord(m["plannedHomePosition"], 3, "plannedHomePosition")
    for i, it in enumerate(m["items"]):
        where = f"mission item {i}"
        if not isinstance(it, dict):
            raise QgcLoadError(f"{where} is not an object")
        _need(it, "type", (str,), where)
        if it["type"] != "SimpleItem":
            raise QgcLoadError(f"{where}: type {it['type']}")
        for k, t in (("frame", (float,)), ("command", (float,)), ("params", (list,)), ("autoContinue", (bool,))):
            _need(it, k, t, where)
        _need(it, "doJumpId", (float,), where, required=False)
        if len(it["params"]) != 7:
            raise QgcLoadError(f"{where}: params key must contains 7 values")
        for p in it["params"]:
            if not (p is None or (isinstance(p, (int, float)) and not isinstance(p, bool))):
                raise QgcLoadError(f"{where}: param must be double or null")
        alt_keys = [k for k in ("AltitudeMode", "Altitude", "AMSLAltAboveTerrain") if k in it]
        if alt_keys:
            for k in ("AltitudeMode", "Altitude", "AMSLAltAboveTerrain"):
                _need(it, k, (float,), where)
    f = doc["geoFence"]
    if f.get("version", 1) != 1:
        _need(f, "version", (float,), "geoFence")
        _need(f, "circles", (list,), "geoFence")
        _need(f, "polygons", (list,), "geoFence")
        if f["version"] != 2:
            raise QgcLoadError("GeoFence supports version 2")
        for p in f["polygons"]:
            _need(p, "version", (float,), "fence polygon")
            _need(p, "inclusion", (bool,), "fence polygon")
            _need(p, "polygon", (list,), "fence polygon")
            if p["version"] != 1:
                raise QgcLoadError("GeoFence Polygon only supports version 1")
            for c in p["polygon"]:
                _coord(c, 2, "fence vertex")
    r = doc["rallyPoints"]
    if r.get("version") != 1:
        _need(r, "version", (float,), "rallyPoints")
        _need(r, "points", (list,), "rallyPoints")
        if r["version"] != 2:
            raise QgcLoadError("Rally Points supports version 2")
        for c in r["points"]:
            _coord(c, 3, "rally point")
    return m


# ----------------------------------------------------------------------------- readers


def read_waypoints(path):
    """pymavlink's MAVWPLoader: [(seq, frame, command, p1..p4, lat, lon, alt, autocontinue)]."""
    from pymavlink import mavwp

    wp = mavwp.MAVWPLoader()
    n = wp.load(str(path))
    return [wp.wp(i) for i in range(n)]


def read_fence(path):
    from pymavlink import mavutil, mavwp

    assert mavutil.mavlink20()
    f = mavwp.MissionItemProtocol_Fence()
    n = f.load(str(path))
    return [f.wp(i) for i in range(n)]


def nav_polyline(items):
    """The flown polyline (lon, lat) of mission items given as (command, lat, lon) triples; the
    first home point included; vertical climbs and descents (same place) collapse."""
    out = []
    for cmd, lat, lon in items:
        if cmd in NAV and not (out and out[-1] == (lon, lat)):
            out.append((lon, lat))
    return out


def sprayed_runs(items):
    """Per spray on/off pair, the NAV positions (lon, lat) flown while spraying (both ends included)."""
    runs, cur, last = [], None, None
    for cmd, lat, lon, p1 in items:
        if cmd in NAV:
            last = (lon, lat)
            if cur is not None and cur[-1] != last:
                cur.append(last)
        elif cmd in SPRAY_CMDS:
            on = p1 > 0
            if on:
                assert cur is None, "spray switched on twice"
                cur = [last]
            else:
                assert cur is not None, "spray switched off while off"
                runs.append(cur)
                cur = None
    assert cur is None, "spraying still on at the end"
    return runs


def check_same_polyline(a, b, tol_m: float) -> float:
    """Both ways: every vertex of each within ``tol_m`` of the other; returns the worst distance."""
    worst = 0.0
    for p in a:
        worst = max(worst, point_line_m(p, b))
    for p in b:
        worst = max(worst, point_line_m(p, a))
    assert worst <= tol_m, f"polylines {worst:.3f} m apart"
    return worst


def load_plan(path):
    with open(path, encoding="utf-8") as fh:
        doc = json.load(fh)
    return doc, qgc_load(doc)
