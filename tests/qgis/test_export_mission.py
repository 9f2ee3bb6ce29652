"""coverageplanner:exportmission and planmission's EXPORT_FOLDER (issue 9): the sample farm's plan
exported, every file of every sortie read back with an independent parser and compared with the layers."""

from __future__ import annotations

import datetime as dt
import json
from pathlib import Path

import pytest
from qgis.core import QgsProcessingException

from tests.export_checks import (
    check_same_polyline,
    dist_m,
    load_plan,
    nav_polyline,
    read_fence,
    read_waypoints,
    sprayed_runs,
)

from .conftest import FARM, memory_layer
from .test_plan_mission import FAST

pytestmark = pytest.mark.qgis

OUTS = ("SUBAREAS", "TRAILS", "UAV_PATHS", "CAR_ROUTE", "STOPS")
START = "2026-12-18T06:00:00"


@pytest.fixture(scope="module")
def sample(run_alg, tmp_path_factory):
    """The sample farm planned once (FAST settings) with EXPORT_FOLDER and a report."""
    tmp = tmp_path_factory.mktemp("export")
    params = {"FIELDS": str(FARM / "fields.geojson"), "OBSTACLES": str(FARM / "obstacles.geojson"),
              "ROADS": str(FARM / "roads.geojson"), "DEPOT": str(FARM / "depot.geojson"), "SEED": 3, **FAST,
              **{k: str(tmp / f"{k.lower()}.gpkg") for k in OUTS}, "REPORT": str(tmp / "report.html"),
              "EXPORT_FOLDER": str(tmp / "plan_export")}
    res, fb = run_alg("planmission", params)
    return res, tmp


def ogr_rows(path, *fields):
    """(attributes, [(lon, lat, m)]) of every feature, read with OGR (not QGIS)."""
    from osgeo import ogr

    ds = ogr.Open(str(path))
    lyr = ds.GetLayer(0)
    out = []
    for f in lyr:
        g = f.GetGeometryRef()
        pts = [(g.GetX(i), g.GetY(i), g.GetM(i)) for i in range(g.GetPointCount())] if g.GetPointCount() else \
            [(g.GetX(), g.GetY(), 0.0)]
        out.append(({k: f.GetField(k) for k in fields}, pts))
    return out


def layers(tmp):
    paths = ogr_rows(tmp / "uav_paths.gpkg", "subarea_id", "uav", "start_s", "end_s")
    trails = ogr_rows(tmp / "trails.gpkg", "trail_id", "subarea_id", "uav", "seq")
    by = {}
    for a, pts in sorted(trails, key=lambda r: r[0]["seq"]):
        by.setdefault((a["subarea_id"], a["uav"]), []).append([(x, y) for x, y, _ in pts])
    return paths, by


def dedup(pts):
    out = []
    for p in pts:
        if not out or dist_m(out[-1], p) > 1e-6:
            out.append(p)
    return out


def check_folder_against_layers(folder: Path, tmp: Path, firmware: str = "ArduPilot"):
    """Every sortie's .waypoints, .plan and .fence read back and compared with UAV_PATHS and TRAILS."""
    paths, trails = layers(tmp)
    spray_cmd, other = (216, 187) if firmware == "ArduPilot" else (187, 216)
    assert paths
    for a, pts in paths:
        key = (a["subarea_id"], a["uav"])
        stem = folder / f"subarea_{key[0]}_uav_{key[1]}"
        line = [(x, y) for x, y, _ in pts]
        # .waypoints through pymavlink
        wps = read_waypoints(stem.with_suffix(".waypoints"))
        cmds = [w.command for w in wps]
        assert cmds[1] == 22 and cmds[2] == 178 and cmds[-1] == 21 and 20 not in cmds and other not in cmds
        nav = nav_polyline([(w.command, w.x, w.y) for w in wps])
        # positions within 0.1 m of the layer's vertices, in order (home = take-off, land = landing)
        want = dedup(line)
        assert len(nav) == len(want), key
        assert max(dist_m(p, q) for p, q in zip(nav, want)) < 0.1
        check_same_polyline(nav, line, 1.0)
        # spraying exactly on the trails, in seq order
        runs = sprayed_runs([(w.command, w.x, w.y, w.param1) for w in wps[1:]])
        assert len(runs) == len(trails[key]) == cmds.count(spray_cmd) // 2
        for run, trail in zip(runs, trails[key]):
            trail = dedup(trail)
            assert len(run) == len(trail) and max(dist_m(p, q) for p, q in zip(run, trail)) < 0.01
        # .plan: QGC's loader rules, and the same items as .waypoints
        doc, mission = load_plan(stem.with_suffix(".plan"))
        assert mission["firmwareType"] == (3 if firmware == "ArduPilot" else 12)
        assert dist_m((mission["plannedHomePosition"][1], mission["plannedHomePosition"][0]), line[0]) < 0.1
        assert [it["command"] for it in mission["items"]] == cmds[1:]
        for it, w in zip(mission["items"], wps[1:]):
            if it["command"] in (16, 21, 22):
                assert abs(it["params"][4] - w.x) < 1e-9 and abs(it["params"][5] - w.y) < 1e-9
                assert it["frame"] == 3 and it["params"][6] == pytest.approx(w.z)
        assert len(doc["rallyPoints"]["points"]) >= 1
        # .fence through pymavlink's fence loader: the inclusion polygon holds the whole sortie
        from shapely.geometry import Point, Polygon

        fence = read_fence(stem.with_suffix(".fence"))
        ring = [(w.y, w.x) for w in fence if w.command == 5001]
        poly = Polygon(ring)
        assert all(poly.contains(Point(p)) for p in line)
        plan_ring = doc["geoFence"]["polygons"][0]["polygon"]
        assert len(plan_ring) == len(ring)
        assert all(abs(a - lat) < 1e-9 and abs(b - lon) < 1e-9 for (a, b), (lon, lat) in zip(plan_ring, ring))
    return paths, trails


def test_sample_farm_export_every_sortie_reads_back(sample):
    res, tmp = sample
    folder = Path(res["EXPORT_FOLDER"])
    paths, _ = check_folder_against_layers(folder, tmp)
    manifest = json.loads((folder / "export_manifest.json").read_text())
    assert len(manifest["sorties"]) == len(paths) == res["SORTIE_COUNT"]
    assert not [p for p in folder.iterdir() if p.name.startswith(".exportmission-")]


def test_sample_farm_gpx_reads_back_with_gpxpy(sample, run_alg, tmp_path):
    import gpxpy

    res, tmp = sample
    out, _ = run_alg("exportmission", {"UAV_PATHS": str(tmp / "uav_paths.gpkg"), "TRAILS": str(tmp / "trails.gpkg"),
                                       "STOPS": str(tmp / "stops.gpkg"), "CAR_ROUTE": str(tmp / "car_route.gpkg"),
                                       "START_TIME": START, "OUTPUT_FOLDER": str(tmp_path / "x")})
    folder = Path(out["OUTPUT_FOLDER"])
    gpx = gpxpy.parse((folder / "mission.gpx").read_text(encoding="utf-8"))
    paths, _ = layers(tmp)
    start = dt.datetime.fromisoformat(START).astimezone(dt.UTC)
    assert len(gpx.tracks) == len(paths) + 1  # one per sortie, and the car
    by_name = {t.name: t for t in gpx.tracks}
    for a, pts in paths:
        trk = by_name[f"sub-area {a['subarea_id']} UAV {a['uav']}"]
        tp = [p for seg in trk.segments for p in seg.points]
        assert len(tp) == len(pts)
        assert max(dist_m((p.longitude, p.latitude), (x, y)) for p, (x, y, _) in zip(tp, pts)) < 0.1
        times = [p.time for p in tp]
        assert all(t is not None for t in times) and times == sorted(times)
        assert (times[0] - start).total_seconds() == pytest.approx(a["start_s"], abs=1e-3)
        assert (times[-1] - times[0]).total_seconds() == pytest.approx(a["end_s"] - a["start_s"], abs=2e-3)
    car = by_name["car"]
    ct = [p.time for seg in car.segments for p in seg.points]
    assert ct == sorted(ct) and (ct[-1] - start).total_seconds() == pytest.approx(res["MISSION_TIME_S"], abs=0.1)
    assert len(gpx.waypoints) == 2 * res["SUBAREA_COUNT"]


def test_sample_farm_kml_reads_back_with_ogr(sample):
    from osgeo import ogr

    res, tmp = sample
    folder = Path(res["EXPORT_FOLDER"])
    _, trails = layers(tmp)
    ds = ogr.Open(str(folder / "mission.kml"))
    names = [ds.GetLayer(i).GetName() for i in range(ds.GetLayerCount())]
    subs = sorted({k[0] for k in trails})
    assert names == [f"sub-area {s}" for s in subs] + ["car route", "car stops"]
    for s in subs:
        lyr = ds.GetLayerByName(f"sub-area {s}")
        sprayed = {}
        for f in lyr:
            assert f.GetField("altitudeMode") == "relativeToGround"
            uav = int(f.GetField("name").split()[1])
            g = f.GetGeometryRef()
            pts = [(g.GetX(i), g.GetY(i)) for i in range(g.GetPointCount())]
            if f.GetField("name").endswith("spraying"):
                assert "ff00b000" in f.GetStyleString().lower() or "#00B000" in f.GetStyleString()
                assert all(g.GetZ(i) == 3.0 for i in range(g.GetPointCount()))
                sprayed.setdefault(uav, []).append(pts)
        for uav, runs in sprayed.items():
            want = trails[(s, uav)]
            assert len(runs) == len(want)
            for run, trail in zip(runs, want):
                assert max(dist_m(p, q) for p, q in zip(run, trail)) < 0.1
    assert ds.GetLayerByName("car stops").GetFeatureCount() == 2 * res["SUBAREA_COUNT"]


def test_report_lists_the_files_per_sortie(sample):
    res, tmp = sample
    html = (tmp / "report.html").read_text(encoding="utf-8")
    assert "Ground-station files" in html
    paths, _ = layers(tmp)
    for a, _ in paths:
        assert f"subarea_{a['subarea_id']}_uav_{a['uav']}.plan" in html


def test_px4_with_a_transit_altitude(sample, run_alg, tmp_path):
    res, tmp = sample
    folder = tmp_path / "px4"
    out, fb = run_alg("exportmission", {"UAV_PATHS": str(tmp / "uav_paths.gpkg"), "TRAILS": str(tmp / "trails.gpkg"),
                                        "FIRMWARE": 1, "SPRAY_ALTITUDE": 2.5, "TRANSIT_ALTITUDE": 10.0,
                                        "OUTPUT_FOLDER": str(folder)})
    check_folder_against_layers(folder, tmp, firmware="PX4")
    wps = read_waypoints(next(folder.glob("*.waypoints")))
    alts = {w.z for w in wps[1:] if w.command == 16}
    assert alts == {2.5, 10.0}
    assert not any(fb.warnings)


# ----------------------------------------------------------------------------- bad input


def export(run_alg, tmp, folder, **kw):
    params = {"UAV_PATHS": str(tmp / "uav_paths.gpkg"), "TRAILS": str(tmp / "trails.gpkg"),
              "OUTPUT_FOLDER": str(folder), **kw}
    return run_alg("exportmission", params)


def test_uav_paths_without_m_or_fields_are_named(sample, run_alg, tmp_path):
    _, tmp = sample
    # the layer is read with OGR: a QGIS layer on the plan's file kept alive by pytest.raises'
    # traceback would be destroyed after QGIS exits
    fields = ("subarea_id", "uav", "start_s", "end_s", "length_m")
    rows = ogr_rows(tmp / "uav_paths.gpkg", *fields)
    flat = memory_layer("LineString", "EPSG:4326",
                        ["LINESTRING (" + ", ".join(f"{x:.10f} {y:.10f}" for x, y, _ in pts) + ")" for _, pts in rows],
                        {k: [a[k] for a, _ in rows] for k in fields}, name="paths_no_m")
    with pytest.raises(QgsProcessingException, match=r"UAV_PATHS \('paths_no_m'\) has no M values"):
        export(run_alg, tmp, tmp_path / "a", UAV_PATHS=flat)
    lacking = memory_layer("LineStringM", "EPSG:4326",
                           ["LINESTRING M (" + ", ".join(f"{x:.10f} {y:.10f} {m:.3f}" for x, y, m in pts) + ")"
                            for _, pts in rows],
                           {k: [a[k] for a, _ in rows] for k in ("subarea_id", "uav", "length_m")}, name="lacking")
    with pytest.raises(QgsProcessingException, match=r"UAV_PATHS \('lacking'\) lacks the field\(s\) start_s, end_s"):
        export(run_alg, tmp, tmp_path / "b", UAV_PATHS=lacking)
    assert not (tmp_path / "a").exists() or not any((tmp_path / "a").iterdir())


def test_trails_of_another_plan_are_named_and_nothing_is_written(sample, run_alg, tmp_path):
    _, tmp = sample
    fields = ("trail_id", "subarea_id", "uav", "seq")
    rows = ogr_rows(tmp / "trails.gpkg", *fields)
    attrs = {k: [a[k] for a, _ in rows] for k in fields}
    attrs["uav"][0] = 99
    bad = memory_layer("LineString", "EPSG:4326",
                       ["LINESTRING (" + ", ".join(f"{x:.10f} {y:.10f}" for x, y, _ in pts) + ")" for _, pts in rows],
                       attrs, name="other_trails")
    folder = tmp_path / "c"
    with pytest.raises(QgsProcessingException, match=r"TRAILS feature \d+ \(trail \d+\) belongs to sub-area \d+, "
                                                      r"UAV 99, but UAV_PATHS has no such sortie"):
        export(run_alg, tmp, folder, TRAILS=bad)
    assert not folder.exists() or not any(folder.iterdir())


def test_folder_with_another_plans_files_needs_overwrite(sample, run_alg, tmp_path):
    _, tmp = sample
    folder = tmp_path / "d"
    folder.mkdir()
    (folder / "subarea_77_uav_1.plan").write_text("{}")
    (folder / "notes.txt").write_text("the crew's notes")
    with pytest.raises(QgsProcessingException, match=r"already holds the mission files of a different plan "
                                                      r"\(subarea_77_uav_1.plan\).*OVERWRITE"):
        export(run_alg, tmp, folder)
    assert sorted(p.name for p in folder.iterdir()) == ["notes.txt", "subarea_77_uav_1.plan"]
    export(run_alg, tmp, folder, OVERWRITE=True)
    names = {p.name for p in folder.iterdir()}
    assert "subarea_77_uav_1.plan" not in names and "notes.txt" in names and "mission.gpx" in names
    export(run_alg, tmp, folder)  # the same plan again: its own files are replaced without OVERWRITE


def test_folder_that_cannot_be_written_is_named(sample, run_alg, tmp_path):
    _, tmp = sample
    blocker = tmp_path / "a_file"
    blocker.write_text("x")
    with pytest.raises(QgsProcessingException, match=r"OUTPUT_FOLDER \(.*a_file/sub\) cannot be created"):
        export(run_alg, tmp, blocker / "sub")


@pytest.mark.parametrize("alt", [0.0, -2.0, 31.0])
def test_bad_spray_altitude_is_named(sample, run_alg, tmp_path, alt):
    _, tmp = sample
    with pytest.raises(QgsProcessingException, match=r"SPRAY_ALTITUDE must be more than 0 m and at most 30 m"):
        export(run_alg, tmp, tmp_path / "e", SPRAY_ALTITUDE=alt)


def test_failure_while_writing_leaves_nothing(sample, run_alg, tmp_path, monkeypatch):
    from coverage_planner.processing import export_mission

    _, tmp = sample

    def broken(*a, **k):
        raise OSError("disk full")

    monkeypatch.setattr(export_mission, "write_kml", broken)
    folder = tmp_path / "f"
    with pytest.raises(QgsProcessingException, match="disk full"):
        export(run_alg, tmp, folder)
    assert list(folder.iterdir()) == []


def test_default_start_is_the_next_six_local(sample, run_alg, tmp_path):
    _, tmp = sample
    before = dt.datetime.now().astimezone()
    export(run_alg, tmp, tmp_path / "g")
    manifest = json.loads((tmp_path / "g" / "export_manifest.json").read_text())
    start = dt.datetime.fromisoformat(manifest["mission_start"])
    local = start.astimezone()
    assert (local.hour, local.minute, local.second) == (6, 0, 0)
    assert before < start <= before + dt.timedelta(hours=25)


def test_scripts_qgis_process_exports_the_plan(sample, tmp_path):
    """Headless, as a crew member types it; a misspelt parameter would be ignored by qgis_process, so
    the PX4 and altitude choices are checked in the files."""
    import subprocess

    from .conftest import ROOT

    _, tmp = sample
    folder = tmp_path / "qp"
    proc = subprocess.run(
        [str(ROOT / "scripts" / "qgis_process"), "--json", "run", "coverageplanner:exportmission", "--",
         f"UAV_PATHS={tmp / 'uav_paths.gpkg'}", f"TRAILS={tmp / 'trails.gpkg'}", f"STOPS={tmp / 'stops.gpkg'}",
         f"CAR_ROUTE={tmp / 'car_route.gpkg'}", "FIRMWARE=1", "SPRAY_ALTITUDE=4", "TRANSIT_ALTITUDE=12",
         f"START_TIME={START}", f"OUTPUT_FOLDER={folder}"],
        capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    r = json.loads(proc.stdout[proc.stdout.index("{"):])["results"]
    assert int(r["SORTIE_COUNT"]) == len(list(folder.glob("*.plan")))
    check_folder_against_layers(folder, tmp, firmware="PX4")
    wps = read_waypoints(next(folder.glob("*.waypoints")))
    assert {w.z for w in wps[1:] if w.command == 16} == {4.0, 12.0}
    manifest = json.loads((folder / "export_manifest.json").read_text())
    assert dt.datetime.fromisoformat(manifest["mission_start"]) == dt.datetime.fromisoformat(START).astimezone()
