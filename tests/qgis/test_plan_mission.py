"""coverageplanner:planmission end to end: the output contract, the checker, bad input."""

from __future__ import annotations

import json
import re
import subprocess

import pytest
from qgis.core import QgsGeometry, QgsVectorLayer, QgsWkbTypes

from tests.farms import ll, ll_box, ll_line, mini_farm

from .conftest import FARM, ROOT, assert_fails_writing_nothing, memory_layer

pytestmark = pytest.mark.qgis

FAST = {"PARTITION_POPULATION": 60, "PARTITION_ITERATIONS": 6, "UAV_POPULATION": 20, "UAV_ITERATIONS": 1,
        "MIQP_TIME_LIMIT_S": 10.0}
OUTS = ("SUBAREAS", "TRAILS", "UAV_PATHS", "CAR_ROUTE", "STOPS")
CONTRACT = {
    "SUBAREAS": ["subarea_id", "visit_order", "area_m2", "n_trails"],
    "TRAILS": ["trail_id", "subarea_id", "uav", "seq", "length_m"],
    "UAV_PATHS": ["subarea_id", "uav", "start_s", "end_s", "length_m", "spray_m", "litres", "speed_mps"],
    "CAR_ROUTE": ["leg", "from_subarea", "to_subarea", "length_m"],
    "STOPS": ["subarea_id", "kind", "arrive_s", "depart_s"],
}


def layers_of(fields, obstacles, roads, depot, crs="EPSG:4326"):
    fl = memory_layer("Polygon", crs, [g.wkt for _, g in fields], name="fields")
    ob = memory_layer("Polygon", crs, [g.wkt for _, g in obstacles], name="obstacles")
    rd = memory_layer("LineString", crs, [g.wkt for g, _ in roads], {"highway": [h for _, h in roads]}, name="roads")
    dp = memory_layer("Point", crs, [depot.wkt], name="depot") if depot is not None else None
    return fl, ob, rd, dp


def outputs(tmp_path, tag=""):
    d = {k: str(tmp_path / f"{k.lower()}{tag}.gpkg") for k in OUTS}
    d["REPORT"] = str(tmp_path / f"report{tag}.html")
    return d


def read(path):
    lyr = QgsVectorLayer(path, "out", "ogr")
    assert lyr.isValid(), path
    return lyr


def plan(run_alg, tmp_path, fl, ob, rd, dp, tag="", **extra):
    params = {"FIELDS": fl, "OBSTACLES": ob, "ROADS": rd, "SEED": 3, **FAST, **outputs(tmp_path, tag), **extra}
    if dp is not None:
        params["DEPOT"] = dp
    return run_alg("planmission", params)


@pytest.fixture(scope="module")
def sample_plan(run_alg, tmp_path_factory):
    tmp = tmp_path_factory.mktemp("sample")
    fl = QgsVectorLayer(str(FARM / "fields.geojson"), "fields", "ogr")
    ob = QgsVectorLayer(str(FARM / "obstacles.geojson"), "obstacles", "ogr")
    rd = QgsVectorLayer(str(FARM / "roads.geojson"), "roads", "ogr")
    dp = QgsVectorLayer(str(FARM / "depot.geojson"), "depot", "ogr")
    res, fb = plan(run_alg, tmp, fl, ob, rd, dp)
    return res, fb, tmp


def test_sample_farm_plan_meets_the_output_contract(sample_plan):
    res, fb, tmp = sample_plan
    lyrs = {k: read(res[k] if isinstance(res[k], str) else res[k].source()) for k in OUTS}
    for k, lyr in lyrs.items():
        assert [f.name() for f in lyr.fields() if f.name() != "fid"] == CONTRACT[k], k
        assert lyr.crs().authid() == "EPSG:4326"
    assert QgsWkbTypes.hasM(lyrs["UAV_PATHS"].wkbType()) and QgsWkbTypes.hasM(lyrs["CAR_ROUTE"].wkbType())
    n = res["SUBAREA_COUNT"]
    assert lyrs["SUBAREAS"].featureCount() == n >= 7  # 620,000 m² / (4 · 23,400 m²) ⇒ at least 7
    assert sorted(f["visit_order"] for f in lyrs["SUBAREAS"].getFeatures()) == list(range(1, n + 1))
    assert lyrs["STOPS"].featureCount() == 2 * n
    assert res["COVERAGE"] >= 0.99 and res["OVERSPRAY"] <= 0.002


def test_sample_farm_log_reads_as_progress_and_names_only_its_own_parameters(sample_plan, provider):
    """Every hint in the log names a parameter planmission has (no NARROW_PARTS, which it has not),
    and the partition's search steps do not read as failures."""
    res, fb, tmp = sample_plan
    alg = provider.algorithm("planmission")
    log = fb.warnings + fb.infos
    assert any("narrower than one swath" in w for w in fb.warnings)  # the sample farm's narrow part
    for line in log:
        for token in re.findall(r"(?<![\w'`])[A-Z][A-Z0-9]*_[A-Z0-9_]+(?![\w'`])", line):
            assert alg.parameterDefinition(token) is not None, (token, line)
        assert "infeasible" not in line, line
    assert any("trying" in line and "all fit" in line for line in fb.infos)


def test_sample_farm_every_trail_once_and_every_sortie_within_limits(sample_plan):
    res, _, _ = sample_plan
    trails = list(read(res["TRAILS"]).getFeatures())
    ids = [f["trail_id"] for f in trails]
    assert len(ids) == len(set(ids))
    per_sortie = {}
    for f in trails:
        per_sortie.setdefault((f["subarea_id"], f["uav"]), []).append(f)
    for f in read(res["UAV_PATHS"]).getFeatures():
        key = (f["subarea_id"], f["uav"])
        spray = sum(t["length_m"] for t in per_sortie.pop(key))
        assert f["spray_m"] == pytest.approx(spray, abs=0.01)
        assert f["spray_m"] <= 10 * 60 * 6 + 1e-6
        assert f["length_m"] <= 15 * 60 * 6 + 1e-6
        # M is seconds since mission start, increasing along the sortie, braking for corners at 2.5 m/s²
        # (the default ACCELERATION): slower than 6 m/s throughout, within one battery
        line = f.geometry().constGet()
        ms = [line.mAt(i) for i in range(line.numPoints())]
        assert ms == sorted(ms) and ms[0] == pytest.approx(f["start_s"], abs=1e-3)
        assert ms[-1] == pytest.approx(f["end_s"], abs=1e-3)
        assert f["length_m"] / 6.0 < ms[-1] - ms[0] <= 15 * 60 + 0.05
    assert not per_sortie, "trails assigned to a sortie that has no UAV path"


def test_sample_farm_car_route_covers_the_mission_on_the_roads(sample_plan):
    res, _, _ = sample_plan
    legs = sorted(read(res["CAR_ROUTE"]).getFeatures(), key=lambda f: f["leg"])
    t = 0.0
    for f in legs:
        line = f.geometry().constGet()
        ms = [line.mAt(i) for i in range(line.numPoints())]
        assert ms[0] == pytest.approx(t, abs=1e-3) and ms == sorted(ms)
        t = ms[-1]
    assert t == pytest.approx(res["MISSION_TIME_S"], abs=0.1)
    assert legs[0]["from_subarea"] is None or str(legs[0]["from_subarea"]) == "NULL"
    roads = QgsVectorLayer(str(FARM / "roads.geojson"), "roads", "ogr")
    drivable = QgsGeometry.unaryUnion([r.geometry() for r in roads.getFeatures() if r["highway"] != "footway"])
    for f in legs:
        for v in f.geometry().vertices():
            assert drivable.distance(QgsGeometry(v.clone())) < 1e-6  # degrees: about 0.1 m
    report = (res["REPORT"])
    text = open(report, encoding="utf-8").read()
    assert "all checks passed" in text and "Sub-areas" in text


def test_same_seed_gives_identical_layers(run_alg, tmp_path):
    fields, obstacles, roads, depot = mini_farm(10, depth=120)
    lyrs = layers_of(fields, obstacles, roads, depot)
    a, _ = plan(run_alg, tmp_path, *lyrs, tag="a")
    b, _ = plan(run_alg, tmp_path, *lyrs, tag="b")
    assert a["SUBAREA_COUNT"] >= 2
    for k in OUTS:
        fa = [(f.geometry().asWkt(6), f.attributes()[1:]) for f in read(a[k]).getFeatures()]
        fb = [(f.geometry().asWkt(6), f.attributes()[1:]) for f in read(b[k]).getFeatures()]
        assert fa == fb, k


def test_layers_in_differing_crs_are_reprojected(run_alg, tmp_path):
    from pyproj import Transformer
    from shapely.ops import transform

    fields, obstacles, roads, depot = mini_farm(3)
    tr = Transformer.from_crs("EPSG:4326", "EPSG:32654", always_xy=True).transform
    roads_utm = [(transform(tr, g), h) for g, h in roads]
    fl, ob, _, dp = layers_of(fields, obstacles, roads, depot)
    rd = memory_layer("LineString", "EPSG:32654", [g.wkt for g, _ in roads_utm], {"highway": [h for _, h in roads]})
    res, _ = plan(run_alg, tmp_path, fl, ob, rd, dp)
    assert read(res["CAR_ROUTE"]).crs().authid() == "EPSG:4326"
    assert res["COVERAGE"] >= 0.99


def _fails(run_alg, tmp_path, lyrs, match, **extra):
    fl, ob, rd, dp = lyrs
    params = {"FIELDS": fl, "OBSTACLES": ob, "ROADS": rd, "SEED": 3, **FAST, **extra}
    if dp is not None:
        params["DEPOT"] = dp
    assert_fails_writing_nothing(run_alg, "planmission", params, outputs(tmp_path, "bad"), match)


def test_bad_roads_are_named(run_alg, tmp_path):
    fields, obstacles, roads, depot = mini_farm(3)
    fl, ob, _, dp = layers_of(fields, obstacles, roads, depot)
    empty = memory_layer("LineString", "EPSG:4326", [], {}, name="noroads")
    _fails(run_alg, tmp_path, (fl, ob, empty, dp), "ROADS .*has no features")
    foot = memory_layer("LineString", "EPSG:4326", [roads[0][0].wkt], {"highway": ["footway"]}, name="paths")
    _fails(run_alg, tmp_path, (fl, ob, foot, dp), r"ROADS has 1 lines but none of a drivable class \(footway 1\)")


def test_field_beyond_radio_range_of_every_road_is_named(run_alg, tmp_path):
    fields, obstacles, roads, depot = mini_farm(3)
    far = (99, ll_box(0, 1500, 80, 1560))  # 1.5 km north of the only road
    lyrs = layers_of(fields + [far], obstacles, roads, depot)
    _fails(run_alg, tmp_path, lyrs,
           r"field 4 is 1,500 m from the nearest road \(stop candidate\)\. COMM_RADIUS is 500 m")


def test_road_graph_in_pieces_names_what_the_car_cannot_reach(run_alg, tmp_path):
    fields, obstacles, roads, depot = mini_farm(3)
    island_field = (50, ll_box(3000, 5, 3090, 75))
    island_road = (ll_line((2980, 0), (3120, 0)), "track")
    lyrs = layers_of(fields + [island_field], obstacles, roads + [island_road], depot)
    _fails(run_alg, tmp_path, lyrs,
           r"The car cannot reach every field from the depot: the roads next to field 4 \(the nearest road "
           r"the car can reach from the depot is [\d,]+ m away\) are on a piece of the road network not connected")


def test_depot_far_off_the_roads_is_snapped_with_a_warning(run_alg, tmp_path):
    from shapely.geometry import Point

    fields, obstacles, roads, _ = mini_farm(3)
    lyrs = layers_of(fields, obstacles, roads, Point(ll(100, -900)))
    res, fb = plan(run_alg, tmp_path, *lyrs)
    assert any("DEPOT" in w and "from the nearest drivable road" in w for w in fb.warnings)
    assert res["SUBAREA_COUNT"] >= 1


@pytest.mark.skipif(not (FARM / "fields.geojson").exists(), reason="sample farm not generated")
def test_scripts_qgis_process_plans_the_sample_farm(tmp_path):
    outs = outputs(tmp_path)
    args = [f"{k}={v}" for k, v in {**FAST, **outs}.items()]
    proc = subprocess.run(
        [str(ROOT / "scripts" / "qgis_process"), "--json", "run", "coverageplanner:planmission", "--",
         f"FIELDS={FARM / 'fields.geojson'}", f"OBSTACLES={FARM / 'obstacles.geojson'}",
         f"ROADS={FARM / 'roads.geojson'}", f"DEPOT={FARM / 'depot.geojson'}", *args],
        capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    doc = json.loads(proc.stdout[proc.stdout.index("{"):])
    r = doc["results"]
    assert int(r["SUBAREA_COUNT"]) >= 7 and float(r["COVERAGE"]) >= 0.99
    assert read(outs["UAV_PATHS"]).featureCount() == int(r["SORTIE_COUNT"])


def test_a_road_the_transform_cannot_reproject_is_named(run_alg, tmp_path):
    """A line whose coordinates are not in the layer's CRS (here far outside UTM's domain) is not
    dropped without a word (the car would then lack a road): the error names the layer, the feature
    and what to check."""
    from pyproj import Transformer
    from shapely.ops import transform

    fields, obstacles, roads, depot = mini_farm(3)
    tr = Transformer.from_crs("EPSG:4326", "EPSG:32654", always_xy=True).transform
    wkts = [transform(tr, g).wkt for g, _ in roads] + ["LINESTRING (1e25 1e25, 2e25 2e25)"]
    fl, ob, _, dp = layers_of(fields, obstacles, roads, depot)
    rd = memory_layer("LineString", "EPSG:32654", wkts, {"highway": [h for _, h in roads] + ["track"]}, name="roads")
    _fails(run_alg, tmp_path, (fl, ob, rd, dp),
           r"ROADS \('roads'\): feature 4 could not be reprojected from EPSG:32654 to EPSG:4326 .*Check that the "
           r"layer's CRS is the one its coordinates are in")
