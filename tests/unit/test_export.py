"""core/export.py without QGIS: a small sortie's mission, read back with pymavlink and QGC's loader rules."""

from __future__ import annotations

import json
import math

import pytest

from coverage_planner.core.export import (
    ExportError,
    ExportSettings,
    SortieIn,
    StopIn,
    TrailIn,
    build_missions,
    fence_text,
    match_plan,
    plan_json,
    sortie_pieces,
    waypoints_text,
)
from tests.export_checks import (
    check_same_polyline,
    dist_m,
    nav_polyline,
    point_line_m,
    qgc_load,
    read_fence,
    read_waypoints,
    sprayed_runs,
)
from tests.farms import ll

# a sortie: car (0, -20) -> trail A (a closed square loop) -> trail B (an open line) -> car (30, -20)
TRAIL_A = [ll(0, 10), ll(20, 10), ll(20, 30), ll(0, 30), ll(0, 10)]
TRAIL_B = [ll(40, 10), ll(40, 60)]
PATH = [ll(0, -20)] + TRAIL_A + TRAIL_B + [ll(30, -20)]


def sortie(path=PATH, speed=6.0):
    xy = [(0, -20), (0, 10), (20, 10), (20, 30), (0, 30), (0, 10), (40, 10), (40, 60), (30, -20)]
    t = [0.0]
    for a, b in zip(xy[:-1], xy[1:]):
        t.append(t[-1] + math.dist(a, b) / speed)
    return SortieIn(2, 1, tuple(path), tuple(100 + x for x in t), 100.0, 100 + t[-1], fid=7)


def trails():
    return [TrailIn(11, 2, 1, 1, tuple(TRAIL_A), fid=1), TrailIn(12, 2, 1, 2, tuple(TRAIL_B), fid=2)]


STOPS = [StopIn(2, "takeoff", ll(0, -20), 90, 130), StopIn(2, "landing", ll(30, -20), 200, 600)]


def missions(**kw):
    return build_missions(match_plan([sortie()], trails(), STOPS), ExportSettings(**kw))


def test_trails_are_located_on_the_path():
    (p,) = match_plan([sortie()], trails(), STOPS)
    assert p.spans == ((1, 5), (6, 7))
    assert p.spraying() == [False, True, True, True, True, False, True, False, False]


@pytest.mark.parametrize("firmware", ["ArduPilot", "PX4"])
@pytest.mark.parametrize("transit", [None, 10.0])
def test_waypoints_read_back_with_pymavlink(tmp_path, firmware, transit):
    (m,) = missions(firmware=firmware, transit_altitude=transit, spray_altitude=3.0)
    path = tmp_path / "s.waypoints"
    path.write_text(waypoints_text(m))
    wps = read_waypoints(path)
    assert len(wps) == len(m.items) + 1
    assert wps[0].seq == 0 and wps[0].current == 1 and wps[0].command == 16  # line 0: the home
    assert dist_m((wps[0].y, wps[0].x), ll(0, -20)) < 0.01
    cmds = [w.command for w in wps[1:]]
    assert cmds[0] == 22 and cmds[1] == 178 and cmds[-1] == 21 and 20 not in cmds
    assert wps[2].param2 == 6.0
    spray_cmd = 216 if firmware == "ArduPilot" else 187
    assert 216 not in cmds if firmware == "PX4" else 187 not in cmds
    assert cmds.count(spray_cmd) == 4
    for w in wps[1:]:
        if w.command in (16, 22, 21):
            assert w.frame == 3
    # the flown polyline is the UAV path, the sprayed runs are the trails
    items = [(w.command, w.x, w.y) for w in wps]
    check_same_polyline(nav_polyline(items), PATH, 0.01)
    runs = sprayed_runs([(w.command, w.x, w.y, w.param1) for w in wps[1:]])
    assert len(runs) == 2
    for run, trail in zip(runs, (TRAIL_A, TRAIL_B)):
        assert len(run) == len(trail) and all(dist_m(a, b) < 0.01 for a, b in zip(run, trail))
    # altitudes: spray altitude while spraying, transit otherwise (climbs and descents in place)
    spraying = False
    for w in wps[1:]:
        if w.command in (216, 187):
            spraying = w.param1 > 0
        elif w.command == 16 and spraying:
            assert w.z == 3.0
    assert max(w.z for w in wps[1:] if w.command == 16) == (transit or 3.0)


def test_plan_meets_qgc_loader_rules():
    for fw, code in (("ArduPilot", 3), ("PX4", 12)):
        (m,) = missions(firmware=fw)
        doc = json.loads(json.dumps(plan_json(m), allow_nan=False))  # NaN must be null, as QGC writes it
        mission = qgc_load(doc)
        assert mission["firmwareType"] == code and mission["version"] == 2 and mission["cruiseSpeed"] == 6.0
        assert mission["plannedHomePosition"][:2] == pytest.approx([ll(0, -20)[1], ll(0, -20)[0]])
        ids = [it["doJumpId"] for it in mission["items"]]
        assert ids == list(range(1, len(ids) + 1))
        fence = doc["geoFence"]["polygons"]
        assert [p["inclusion"] for p in fence] == [True]
        ring = [(lon, lat) for lat, lon in fence[0]["polygon"]]
        ring.append(ring[0])
        from shapely.geometry import Point, Polygon

        poly = Polygon(ring)
        for p in PATH:  # every point of the sortie at least FENCE_MARGIN inside the fence
            assert poly.contains(Point(p)) and point_line_m(p, ring) >= 20.0 - 0.05
        rally = [(lon, lat) for lat, lon, _ in doc["rallyPoints"]["points"]]
        assert len(rally) == 2 and dist_m(rally[0], ll(0, -20)) < 0.01 and dist_m(rally[1], ll(30, -20)) < 0.01


def test_fence_file_reads_back_with_pymavlink(tmp_path):
    (m,) = missions()
    path = tmp_path / "s.fence"
    path.write_text(fence_text(m))
    items = read_fence(path)
    assert items[0].command == 5000
    verts = [w for w in items if w.command == 5001]
    assert len(verts) == len(m.inclusion) >= 3 and all(int(w.param1) == len(verts) for w in verts)
    assert all(abs(w.x - lat) < 1e-9 and abs(w.y - lon) < 1e-9 for w, (lat, lon) in zip(verts, m.inclusion))


def test_no_fly_hook_adds_exclusion_polygons():
    no_fly = [[ll(50, 0), ll(60, 0), ll(60, 10), ll(50, 10), ll(50, 0)], [ll(5000, 0), ll(5010, 0), ll(5010, 10)]]
    (m,) = build_missions(match_plan([sortie()], trails(), STOPS), ExportSettings(), no_fly=no_fly)
    polys = plan_json(m)["geoFence"]["polygons"]
    assert [p["inclusion"] for p in polys] == [True, False]  # the far one is left out
    assert "5002" in fence_text(m)


def test_pieces_split_spraying_from_transit():
    (m,) = missions(transit_altitude=8.0)
    pieces = sortie_pieces(m)
    assert [p.spraying for p in pieces] == [False, True, False, True, False]
    assert [len(p.lonlat) for p in pieces if p.spraying] == [5, 2]
    assert {p.altitude for p in pieces} == {3.0, 8.0}


def test_waypoints_keep_more_than_eight_decimals():
    (m,) = missions()
    line = waypoints_text(m).splitlines()[4]
    lat = line.split("\t")[8]
    assert len(lat.split(".")[1]) >= 8 and len(line.split("\t")) == 12


@pytest.mark.parametrize("alt", [0.0, -1.0, 30.5, float("nan")])
def test_bad_spray_altitude_is_refused(alt):
    with pytest.raises(ExportError, match="SPRAY_ALTITUDE"):
        missions(spray_altitude=alt)


def test_trail_of_a_missing_sortie_is_named():
    bad = trails() + [TrailIn(99, 2, 3, 1, tuple(TRAIL_B), fid=5)]
    with pytest.raises(ExportError, match=r"TRAILS feature 5 \(trail 99\).*sub-area 2, UAV 3.*no such sortie"):
        match_plan([sortie()], bad, STOPS)


def test_trail_off_its_path_is_named():
    moved = [trails()[0], TrailIn(12, 2, 1, 2, (ll(41, 10), ll(41, 60)), fid=2)]
    with pytest.raises(ExportError, match=r"TRAILS feature 2 \(trail 12, seq 2\).*not part of UAV_PATHS"):
        match_plan([sortie()], moved, STOPS)


def test_path_without_m_is_named():
    s = sortie()
    no_m = SortieIn(s.subarea_id, s.uav, s.lonlat, tuple(math.nan for _ in s.m), fid=7)
    with pytest.raises(ExportError, match=r"feature 7.*no M values"):
        match_plan([no_m], trails(), STOPS)


def test_stop_elsewhere_is_named():
    stops = [StopIn(2, "takeoff", ll(300, -20))]
    with pytest.raises(ExportError, match="STOPS: the takeoff stop of sub-area 2"):
        match_plan([sortie()], trails(), stops)
