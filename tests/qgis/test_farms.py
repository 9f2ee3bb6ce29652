"""planmission with FARM_FIELD (issue 12): one mission per farm, farm_id on every layer, a FARMS
layer and a report that name the farm that could not be planned, the others planned as if alone."""

from __future__ import annotations

import pytest
from qgis.core import QgsProcessingException
from shapely.geometry import Point

from tests.farms import mini_farm, shift

from .conftest import assert_fails_writing_nothing, memory_layer

pytestmark = [pytest.mark.qgis, pytest.mark.slow]

FAST = {"PARTITION_POPULATION": 30, "PARTITION_ITERATIONS": 3, "UAV_POPULATION": 12, "UAV_ITERATIONS": 1,
        "MIQP_TIME_LIMIT_S": 10.0, "SEED": 2}
LAYERS = ("SUBAREAS", "TRAILS", "UAV_PATHS", "CAR_ROUTE", "STOPS")
EAST_M = 3000.0  # farm "east" lies 3 km east of farm "west", with its own road and depot


def season():
    """Farms west and east (3 fields each, a track and a depot each) and farm 'far': one field 3 km
    north of every road, out of radio range of anywhere the car can park."""
    fields, obstacles, roads, depot = mini_farm(3)
    f = [(g, "west") for _, g in fields] + [(shift(g, EAST_M, 0), "east") for _, g in fields]
    f.append((shift(fields[0][1], 0, 3000), "far"))
    r = [(g, hw, "west") for g, hw in roads] + [(shift(g, EAST_M, 0), hw, "east") for g, hw in roads]
    r += [(g, hw, "far") for g, hw in roads]  # the west farm's track, 3 km south of the far field
    d = [(depot, "west"), (shift(depot, EAST_M, 0), "east")]
    return f, [g for _, g in obstacles], r, d


def layers(f, obstacles, r, d, *, farm_attrs: bool = True) -> dict:
    out = {"FIELDS": memory_layer("Polygon", "EPSG:4326", [g.wkt for g, _ in f],
                                  {"farm": [v for _, v in f]} if farm_attrs else None, name="season_fields"),
           "OBSTACLES": memory_layer("Polygon", "EPSG:4326", [g.wkt for g in obstacles], name="sheds")}
    road_attrs = {"highway": [hw for _, hw, _ in r]}
    if farm_attrs:
        road_attrs["farm"] = [v for _, _, v in r]
    out["ROADS"] = memory_layer("LineString", "EPSG:4326", [g.wkt for g, _, _ in r], road_attrs, name="tracks")
    out["DEPOT"] = memory_layer("Point", "EPSG:4326", [g.wkt for g, _ in d],
                                {"farm": [v for _, v in d]} if farm_attrs else None, name="yards")
    return out


def features(path: str, drop: str | None = None) -> list:
    """(geometry WKB, attributes) of a layer as OGR reads it, ``drop`` left out."""
    from osgeo import ogr

    ds = ogr.Open(path)
    lyr = ds.GetLayer(0)
    defn = lyr.GetLayerDefn()
    names = [defn.GetFieldDefn(i).GetName() for i in range(defn.GetFieldCount())]
    out = []
    for feat in sorted(lyr, key=lambda x: x.GetFID()):
        g = feat.GetGeometryRef()
        out.append((bytes(g.ExportToIsoWkb()) if g else b"",
                    {n: feat.GetField(n) for n in names if n != drop}))
    return out


@pytest.fixture(scope="module")
def batch(run_alg, tmp_path_factory):
    tmp = tmp_path_factory.mktemp("farms")
    f, o, r, d = season()
    outs = {k: str(tmp / f"{k.lower()}.gpkg") for k in (*LAYERS, "FARMS")}
    res, fb = run_alg("planmission", {**layers(f, o, r, d), **FAST, "FARM_FIELD": "farm", "WORKERS": 2, **outs,
                                      "REPORT": str(tmp / "report.html"), "REPORT_PDF": str(tmp / "report.pdf"),
                                      "EXPORT_FOLDER": str(tmp / "ground")})
    return res, fb, outs, tmp


def test_the_infeasible_farm_is_named_and_the_others_plan(batch):
    res, fb, outs, tmp = batch
    assert res["FARM_COUNT"] == 3 and res["FARMS_PLANNED"] == 2 and res["FARMS_FAILED"] == "far"
    missing = [w for w in fb.warnings if w.startswith("farm far was not planned and is missing from every output")]
    assert len(missing) == 1 and "field 7 is 3,005 m from the nearest road" in missing[0]
    farms = {a["farm_id"]: a for _, a in features(outs["FARMS"])}
    assert sorted(farms) == ["east", "far", "west"]
    assert farms["far"]["status"] == "failed" and "3,005 m from the nearest road" in farms["far"]["message"]
    assert farms["west"]["status"] == "planned" and farms["west"]["sorties"] > 0 and farms["west"]["message"] == ""
    html = (tmp / "report.html").read_text(encoding="utf-8")
    assert "1 farm(s) not planned: far" in html
    assert html.count("<h1>Farm ") == 2 and 'id="farm-west"' in html and 'id="farm-east"' in html
    # each planned farm's section: its print layout's maps, the whole farm and one per sub-area
    maps = sum(1 + farms[f]["subareas"] for f in ("west", "east"))
    assert html.count("data:image/png;base64") == maps


def test_every_layer_has_farm_id_of_the_planned_farms_only(batch):
    _, _, outs, _ = batch
    for name in LAYERS:
        got = {a["farm_id"] for _, a in features(outs[name])}
        assert got == {"west", "east"}, name


def test_a_farm_in_the_batch_is_the_farm_planned_alone(batch, run_alg, tmp_path):
    _, _, outs, _ = batch
    f, o, r, d = season()
    alone = [x for x in f if x[1] == "east"], o, [x for x in r if x[2] == "east"], [x for x in d if x[1] == "east"]
    solo = {k: str(tmp_path / f"{k.lower()}.gpkg") for k in LAYERS}
    run_alg("planmission", {**layers(*alone, farm_attrs=False), **FAST, "WORKERS": 1, **solo})
    for name in LAYERS:
        east = [(g, a) for g, a in features(outs[name]) if a["farm_id"] == "east"]
        assert [(g, {k: v for k, v in a.items() if k != "farm_id"}) for g, a in east] == features(solo[name]), name


def test_farms_without_the_attribute_on_roads_and_depot_use_all_roads_and_the_nearest_depot(run_alg, tmp_path):
    f, o, r, d = season()
    f = [x for x in f if x[1] != "far"]
    lay = layers(f, o, r, d)
    lay["ROADS"] = memory_layer("LineString", "EPSG:4326", [g.wkt for g, _, _ in r],
                                {"highway": [hw for _, hw, _ in r]}, name="tracks")
    lay["DEPOT"] = memory_layer("Point", "EPSG:4326", [g.wkt for g, _ in d], name="yards")
    outs = {k: str(tmp_path / f"{k.lower()}.gpkg") for k in ("STOPS", "CAR_ROUTE")}
    res, _ = run_alg("planmission", {**lay, **FAST, "FARM_FIELD": "farm", "WORKERS": 1, **outs})
    assert res["FARMS_PLANNED"] == 2 and res["FARMS_FAILED"] == ""
    # each farm's car starts from its own yard: its route begins within metres of that farm's depot
    from shapely import wkb

    starts = {}
    for g, a in features(outs["CAR_ROUTE"]):
        if a["leg"] == 1:
            starts[a["farm_id"]] = wkb.loads(g).coords[0][:2]
    west_yard, east_yard = Point(d[0][0].coords[0]), Point(d[1][0].coords[0])
    assert Point(starts["west"]).distance(west_yard) < Point(starts["west"]).distance(east_yard)
    assert Point(starts["east"]).distance(east_yard) < Point(starts["east"]).distance(west_yard)


def test_fields_without_a_farm_value_are_named(run_alg, tmp_path):
    f, o, r, d = season()
    f = [(g, v if k != 2 else None) for k, (g, v) in enumerate(f)]
    lay = layers(f, o, r, d)
    assert_fails_writing_nothing(run_alg, "planmission", {**lay, **FAST, "FARM_FIELD": "farm"},
                                 {"UAV_PATHS": str(tmp_path / "u.gpkg")},
                                 r"FIELDS features 3 have no farm value \(1 of 7\)")


def test_a_farm_field_fields_lacks_is_named(run_alg, tmp_path):
    f, o, r, d = season()
    with pytest.raises(QgsProcessingException, match="FARM_FIELD 'owner' is not an attribute of FIELDS"):
        run_alg("planmission", {**layers(f, o, r, d), **FAST, "FARM_FIELD": "owner",
                                "UAV_PATHS": str(tmp_path / "u.gpkg")})


def test_when_every_farm_fails_nothing_is_written_and_each_is_named(run_alg, tmp_path):
    f, o, r, d = season()
    far = [(g, "far") for g, v in f if v == "far"] + [(shift(g, 0, 2000), "far2") for g, v in f if v == "far"]
    outs = {k: str(tmp_path / f"{k.lower()}.gpkg") for k in ("UAV_PATHS", "FARMS")}
    assert_fails_writing_nothing(run_alg, "planmission", {**layers(far, o, r, d), **FAST, "FARM_FIELD": "farm"},
                                 outs, r"No farm could be planned, so nothing was written: farm far: .*; farm far2: ")



def test_without_farm_field_farms_holds_the_one_farm_named_after_fields(run_alg, tmp_path):
    f, o, r, d = season()
    west = [x for x in f if x[1] == "west"], o, [x for x in r if x[2] == "west"], [x for x in d if x[1] == "west"]
    outs = {"FARMS": str(tmp_path / "farms.gpkg"), "UAV_PATHS": str(tmp_path / "u.gpkg")}
    res, _ = run_alg("planmission", {**layers(*west, farm_attrs=False), **FAST, "WORKERS": 1, **outs})
    (only,) = [a for _, a in features(outs["FARMS"])]
    assert only["farm_id"] == "season_fields" and only["status"] == "planned"
    assert only["sorties"] == res["SORTIE_COUNT"] and only["n_fields"] == 3
    assert "farm_id" not in features(outs["UAV_PATHS"])[0][1]  # the other layers keep their contract


def test_no_fly_reaches_every_farm(run_alg, tmp_path):
    f, o, r, d = season()
    f = [x for x in f if x[1] != "far"]
    east_depot = d[1][0]
    shed = east_depot.buffer(0.0002)  # a no-fly area over the east farm's yard (about 20 m round it)
    lay = {**layers(f, o, r, d), "NO_FLY": memory_layer("Polygon", "EPSG:4326", [shed.wkt], name="sheds_no_fly")}
    res, fb = run_alg("planmission", {**lay, **FAST, "FARM_FIELD": "farm", "WORKERS": 2,
                                      "FARMS": str(tmp_path / "farms.gpkg")})
    assert res["FARMS_PLANNED"] == 1 and res["FARMS_FAILED"] == "east"
    farms = {a["farm_id"]: a for _, a in features(str(tmp_path / "farms.gpkg"))}
    assert "The DEPOT point lies within CLEARANCE" in farms["east"]["message"]
    assert farms["west"]["status"] == "planned"


def test_export_folder_has_a_sub_folder_per_planned_farm_that_reads_back(batch):
    """Each planned farm's ground-station files in EXPORT_FOLDER/<farm_id>, read back with pymavlink,
    QGC's .plan rules and gpxpy against that farm's UAV_PATHS and CAR_ROUTE (as OGR reads them)."""
    import json

    import gpxpy
    from shapely import wkb
    from shapely.geometry import Polygon

    from tests.export_checks import dist_m, load_plan, nav_polyline, read_fence, read_waypoints

    def dedup(pts):
        out = []
        for p in pts:
            if not out or dist_m(out[-1], p) > 1e-6:
                out.append(p)
        return out

    res, fb, outs, tmp = batch
    ground = tmp / "ground"
    assert res["EXPORT_FOLDER"] == str(ground)
    assert sorted(p.name for p in ground.iterdir()) == ["east", "west"]  # the failed farm has none
    for farm in ("east", "west"):
        folder = ground / farm
        paths = [(g, a) for g, a in features(outs["UAV_PATHS"]) if a["farm_id"] == farm]
        assert paths and f"farm {farm}: ground-station files in {folder}" in fb.infos
        manifest = json.loads((folder / "export_manifest.json").read_text(encoding="utf-8"))
        assert len(manifest["sorties"]) == len(paths)
        gpx = gpxpy.parse((folder / "mission.gpx").read_text(encoding="utf-8"))
        tracks = {t.name: [p for seg in t.segments for p in seg.points] for t in gpx.tracks}
        assert len(tracks) == len(paths) + 1 and "car" in tracks
        for g, a in paths:
            line = [c[:2] for c in wkb.loads(g).coords]
            stem = folder / f"subarea_{a['subarea_id']}_uav_{a['uav']}"
            wps = read_waypoints(stem.with_suffix(".waypoints"))
            nav = nav_polyline([(w.command, w.x, w.y) for w in wps])
            want = dedup(line)
            assert len(nav) == len(want) and max(dist_m(p, q) for p, q in zip(nav, want)) < 0.1, (farm, stem)
            _, mission = load_plan(stem.with_suffix(".plan"))
            assert [it["command"] for it in mission["items"]] == [w.command for w in wps][1:]
            fence = Polygon([(w.y, w.x) for w in read_fence(stem.with_suffix(".fence")) if w.command == 5001])
            assert all(fence.contains(Point(p)) for p in line)
            trk = tracks[f"sub-area {a['subarea_id']} UAV {a['uav']}"]
            assert len(trk) == len(line)
            assert max(dist_m((p.longitude, p.latitude), q) for p, q in zip(trk, line)) < 0.1


def test_report_pdf_has_the_farms_page_then_each_planned_farms_pages(batch):
    """REPORT_PDF read back with poppler (pdfinfo, pdftotext): page 1 the table of every farm, the failed
    one with why; then each planned farm's pages (its plan, a page per sub-area, timeline, 4 table pages)."""
    import subprocess

    res, _, outs, tmp = batch
    pdf = tmp / "report.pdf"
    assert res["REPORT_PDF"] == str(pdf)
    info = subprocess.run(["pdfinfo", str(pdf)], capture_output=True, text=True, check=True).stdout
    pages = int(next(line.split()[-1] for line in info.splitlines() if line.startswith("Pages:")))
    subareas = {a["farm_id"]: a["subareas"] for _, a in features(outs["FARMS"]) if a["status"] == "planned"}
    assert pages == 1 + sum(n + 6 for n in subareas.values())

    def text(page: int) -> str:
        return subprocess.run(["pdftotext", "-layout", "-f", str(page), "-l", str(page), str(pdf), "-"],
                              capture_output=True, text=True, check=True).stdout

    first = text(1)
    assert "Spraying plans: 3 farms (farm)" in first and "1 farm(s) not planned: far" in first
    assert all(f in first for f in ("east", "west", "far", "failed", "planned"))
    page = 2
    for farm in ("east", "west"):  # farm order
        head = text(page)
        assert head.lstrip().startswith(f"Farm {farm}"), (page, head[:200])
        assert f"{subareas[farm]} sub-areas in visit order" in head
        for k in range(1, subareas[farm] + 1):
            assert "(visit " in text(page + k)
        page += subareas[farm] + 6
    assert page == pages + 1
