"""The stage algorithms through processing.run: partitionfarm, planuavpaths, routecar.

Each test reads the output layers back and checks the plan from them (limits, radio range
with the car where the layers say it is, roads, times), and every failing run must leave no
output file behind.
"""

from __future__ import annotations

import math
import os

import numpy as np
import pytest
from qgis.core import QgsProcessingException, QgsProcessingFeedback, QgsVectorLayer, QgsWkbTypes
from shapely import wkt as shapely_wkt
from shapely.geometry import Point

from coverage_planner.core.checker import envelope_flight_s
from tests.farms import ll, ll_box, ll_line, mini_farm

from .conftest import FARM, assert_fails_writing_nothing, memory_layer

pytestmark = pytest.mark.qgis

FAST_PART = {"PARTITION_POPULATION": 60, "PARTITION_ITERATIONS": 5}
FAST_UAV = {"UAV_POPULATION": 20, "UAV_ITERATIONS": 1, "MIQP_TIME_LIMIT_S": 10.0}
SPRAY_M, FLIGHT_M, RADIO_M = 10 * 60 * 6.0, 15 * 60 * 6.0, 500.0


# ---------------------------------------------------------------------------- helpers (test_model uses them)


def read(path) -> QgsVectorLayer:
    lyr = QgsVectorLayer(str(path), "out", "ogr")
    assert lyr.isValid(), path
    return lyr


def names(lyr) -> list[str]:
    return [f.name() for f in lyr.fields() if f.name() != "fid"]


def to_utm(geom):
    """A QGIS or shapely geometry in EPSG:4326 as shapely in UTM 54N (metres)."""
    from pyproj import Transformer
    from shapely.ops import transform

    g = shapely_wkt.loads(geom.asWkt()) if hasattr(geom, "asWkt") else geom
    return transform(Transformer.from_crs("EPSG:4326", "EPSG:32654", always_xy=True).transform, g)


def xytm(feature) -> np.ndarray:
    """(n, 3) x, y (UTM 54N, m) and M (s) of a LineStringM feature in EPSG:4326."""
    from pyproj import Transformer

    line = feature.geometry().constGet()
    pts = [(line.xAt(i), line.yAt(i), line.mAt(i)) for i in range(line.numPoints())]
    arr = np.asarray(pts, dtype=float)
    x, y = Transformer.from_crs("EPSG:4326", "EPSG:32654", always_xy=True).transform(arr[:, 0], arr[:, 1])
    return np.column_stack([x, y, arr[:, 2]])


def position(track: np.ndarray, t: np.ndarray) -> np.ndarray:
    return np.column_stack([np.interp(t, track[:, 2], track[:, 0]), np.interp(t, track[:, 2], track[:, 1])])


def car_track(car_route_layer) -> np.ndarray:
    legs = sorted(car_route_layer.getFeatures(), key=lambda f: f["leg"])
    return np.vstack([xytm(f) for f in legs])


def worst_radio(uav_paths_layer, car_route_layer) -> float:
    """Largest UAV-car distance (m) over every sortie, from the layers' M times.

    Both move linearly between their breakpoints, so the distance is convex between
    consecutive breakpoints of either and its maximum is at one of them: exact."""
    car = car_track(car_route_layer)
    worst = 0.0
    for f in uav_paths_layer.getFeatures():
        uav = xytm(f)
        t0, t1 = uav[0, 2], uav[-1, 2]
        ts = np.unique(np.concatenate([uav[:, 2], car[(car[:, 2] >= t0) & (car[:, 2] <= t1), 2]]))
        d = np.hypot(*(position(uav, ts) - position(car, ts)).T)
        worst = max(worst, float(d.max()))
    return worst


def drivable_roads(roads):
    from shapely.ops import unary_union

    return unary_union([to_utm(g) for g, hw in roads if hw != "footway"])


def roads_of_layer(path):
    lyr = read(path)
    return [(shapely_wkt.loads(f.geometry().asWkt()), f["highway"]) for f in lyr.getFeatures()]


def layers(fields=(), obstacles=(), roads=(), depot=None, crs="EPSG:4326"):
    out = {}
    if fields:
        out["FIELDS"] = memory_layer("Polygon", crs, [g.wkt for _, g in fields], name="fields")
    out["OBSTACLES"] = memory_layer("Polygon", crs, [g.wkt for _, g in obstacles], name="obstacles")
    if roads:
        out["ROADS"] = memory_layer("LineString", crs, [g.wkt for g, _ in roads],
                                    {"highway": [h for _, h in roads]}, name="roads")
    if depot is not None:
        out["DEPOT"] = memory_layer("Point", crs, [depot.wkt], name="depot")
    return out


def outs(tmp_path, keys, tag=""):
    return {k: str(tmp_path / f"{k.lower()}{tag}.gpkg") for k in keys}


fails = assert_fails_writing_nothing


def features(path):
    """Geometry (7 decimals) and attributes of every feature: for determinism checks."""
    return [(f.geometry().asWkt(7), f.attributes()[1:]) for f in read(path).getFeatures()]


PART_OUT = ("SUBAREAS", "STOPS")
UAV_OUT = ("TRAILS", "UAV_PATHS")
CAR_OUT = ("CAR_ROUTE", "STOPS", "TIMED_UAV_PATHS")


# ---------------------------------------------------------------------------- a small farm, all three stages


@pytest.fixture(scope="module")
def mini(run_alg, tmp_path_factory):
    """The mini farm (4 paddies on a track) with one UAV: partition, then UAV paths from its stops."""
    tmp = tmp_path_factory.mktemp("mini")
    fields, obstacles, roads, depot = mini_farm(4)
    lyr = layers(fields, obstacles, roads, depot)

    fb = QgsProcessingFeedback()
    progress: list[float] = []
    fb.progressChanged.connect(progress.append)
    part_out = outs(tmp, PART_OUT, "_p")
    part, _ = run_alg("partitionfarm", {"FIELDS": lyr["FIELDS"], "OBSTACLES": lyr["OBSTACLES"],
                                              "ROADS": lyr["ROADS"], "NUM_UAVS": 1, "SEED": 1, **FAST_PART,
                                              **part_out}, feedback=fb)
    uav_out = outs(tmp, UAV_OUT, "_u")
    uav, uav_fb = run_alg("planuavpaths", {"SUBAREAS": part["SUBAREAS"], "OBSTACLES": lyr["OBSTACLES"],
                                           "STOPS": part["STOPS"], "ROADS": lyr["ROADS"], "NUM_UAVS": 1,
                                           "SEED": 1, **FAST_UAV, **uav_out})
    return {"tmp": tmp, "fields": fields, "obstacles": obstacles, "roads": roads, "depot": depot, "layers": lyr,
            "part": part, "part_progress": progress, "uav": uav, "uav_fb": uav_fb}


def test_partitionfarm_sub_areas_cover_the_farm_and_each_has_a_stop_on_the_road(mini):
    part = mini["part"]
    sub = read(part["SUBAREAS"])
    assert names(sub) == ["subarea_id", "area_m2", "perimeter_m", "n_trails", "spray_m", "max_radius_m"]
    assert sub.crs().authid() == "EPSG:4326" and QgsWkbTypes.geometryType(sub.wkbType()) == 2
    feats = list(sub.getFeatures())
    # 25,000 m² with one UAV (23,400 m² a tank) needs two sub-areas at least
    assert len(feats) == part["SUBAREA_COUNT"] >= 2
    assert sorted(f["subarea_id"] for f in feats) == list(range(1, len(feats) + 1))
    from shapely.ops import unary_union

    farm = to_utm(unary_union([g for _, g in mini["fields"]]).difference(mini["obstacles"][0][1]))
    union = unary_union([to_utm(f.geometry()) for f in feats])
    assert union.symmetric_difference(farm).area < 1e-4 * farm.area
    assert sum(f["area_m2"] for f in feats) == pytest.approx(farm.area, rel=1e-4)
    stops = list(read(part["STOPS"]).getFeatures())
    assert names(read(part["STOPS"])) == ["subarea_id", "kind"]
    road = drivable_roads(mini["roads"])
    for f in feats:
        g = to_utm(f.geometry())
        assert 0 < f["spray_m"] <= SPRAY_M and f["n_trails"] > 0
        assert f["area_m2"] == pytest.approx(g.area, rel=1e-6)
        mine = [s for s in stops if s["subarea_id"] == f["subarea_id"]]
        assert sorted(s["kind"] for s in mine) == ["landing", "takeoff"]
        p, q = (to_utm(s.geometry()) for s in mine)
        assert p.distance(q) < 1e-6 and road.distance(p) < 0.01
        far = max(p.distance(Point(c)) for c in g.convex_hull.exterior.coords)
        assert far == pytest.approx(f["max_radius_m"], abs=0.01)
        assert far <= RADIO_M - 25.0  # the partition keeps a 25 m margin of the 500 m radio range


def test_partitionfarm_reports_progress_per_generation(mini):
    ups = [p for p in mini["part_progress"] if 0 < p < 100]
    assert len(ups) >= FAST_PART["PARTITION_ITERATIONS"]
    assert ups == sorted(ups)


def test_partitionfarm_without_roads_parks_anywhere(run_alg, tmp_path):
    fields, obstacles, _, _ = mini_farm(4)
    lyr = layers(fields, obstacles)
    res, fb = run_alg("partitionfarm", {"FIELDS": lyr["FIELDS"], "NUM_UAVS": 1, **FAST_PART,
                                        **outs(tmp_path, PART_OUT)})
    assert any("No ROADS" in m for m in fb.infos)
    stops = {s["subarea_id"]: to_utm(s.geometry()) for s in read(res["STOPS"]).getFeatures()}
    for f in read(res["SUBAREAS"]).getFeatures():
        g = to_utm(f.geometry())
        assert g.hausdorff_distance(stops[f["subarea_id"]]) <= RADIO_M - 25.0


def test_partitionfarm_bad_input_is_named(run_alg, tmp_path):
    fields, obstacles, roads, _ = mini_farm(3)
    lyr = layers(fields, obstacles, roads)
    base = {"FIELDS": lyr["FIELDS"], "ROADS": lyr["ROADS"], **FAST_PART}
    o = outs(tmp_path, PART_OUT, "_bad")
    fails(run_alg, "partitionfarm", {**base, "NUM_UAVS": 0}, o, "NUM_UAVS must be a whole number of at least 1")
    fails(run_alg, "partitionfarm", {**base, "SPEED": 0}, o, "SPEED must be a number greater than 0")
    fails(run_alg, "partitionfarm", {**base, "FLIGHT_TIME": -15}, o, "FLIGHT_TIME must be a number greater than 0")
    fails(run_alg, "partitionfarm", {**base, "COMM_RADIUS": 0}, o, "COMM_RADIUS must be a number greater than 0")
    fails(run_alg, "partitionfarm", {**base, "PARTITION_POPULATION": 1}, o, "PARTITION_POPULATION must be")
    fails(run_alg, "partitionfarm", {**base, "W1": 0, "W2": 0, "W3": 0}, o, "all 0")
    far = layers(fields + [(9, ll_box(0, 2000, 80, 2060))], obstacles, roads)
    fails(run_alg, "partitionfarm", {**base, "FIELDS": far["FIELDS"]}, o,
          r"field 4 is 2,0\d\d m from the nearest road")


def test_partitionfarm_cancel_is_honoured(run_alg, tmp_path):
    fields, obstacles, roads, _ = mini_farm(4)
    lyr = layers(fields, obstacles, roads)
    fb = QgsProcessingFeedback()
    fb.progressChanged.connect(lambda p: fb.cancel() if p > 0 else None)
    o = outs(tmp_path, PART_OUT)
    with pytest.raises(QgsProcessingException, match="Canceled"):
        run_alg("partitionfarm", {"FIELDS": lyr["FIELDS"], "ROADS": lyr["ROADS"], "NUM_UAVS": 1, **FAST_PART, **o},
                feedback=fb)
    assert not any(os.path.exists(p) for p in o.values())


@pytest.mark.skipif(not (FARM / "fields.geojson").exists(), reason="sample farm not generated")
def test_partitionfarm_sample_farm_same_seed_same_sub_areas(run_alg, tmp_path):
    params = {"FIELDS": str(FARM / "fields.geojson"), "OBSTACLES": str(FARM / "obstacles.geojson"),
              "ROADS": str(FARM / "roads.geojson"), "SEED": 3, **FAST_PART}
    a, _ = run_alg("partitionfarm", {**params, **outs(tmp_path, PART_OUT, "a")})
    b, _ = run_alg("partitionfarm", {**params, **outs(tmp_path, PART_OUT, "b")})
    assert a["SUBAREA_COUNT"] >= 7  # 620,000 m² at 4 x 23,400 m² a cycle
    for k in PART_OUT:
        assert features(a[k]) == features(b[k]), k
    assert all(f["spray_m"] <= 4 * SPRAY_M for f in read(a["SUBAREAS"]).getFeatures())


# ---------------------------------------------------------------------------- planuavpaths


def test_planuavpaths_flies_every_trail_once_within_limits_and_radio_range(mini):
    uav = mini["uav"]
    trails = read(uav["TRAILS"])
    paths = read(uav["UAV_PATHS"])
    assert names(trails) == ["trail_id", "subarea_id", "uav", "seq", "length_m"]
    assert names(paths) == ["subarea_id", "uav", "length_m", "spray_m", "transit_m", "litres"]
    ids = [f["trail_id"] for f in trails.getFeatures()]
    assert len(ids) == len(set(ids)) == uav["TRAIL_COUNT"]
    stops = {}
    for s in read(mini["part"]["STOPS"]).getFeatures():
        stops[s["subarea_id"]] = to_utm(s.geometry())
    subareas = {f["subarea_id"]: to_utm(f.geometry()) for f in read(mini["part"]["SUBAREAS"]).getFeatures()}
    by_sortie: dict = {}
    for f in trails.getFeatures():
        by_sortie.setdefault((f["subarea_id"], f["uav"]), []).append(f)
        g = to_utm(f.geometry())
        assert g.length == pytest.approx(f["length_m"], abs=0.01)
        assert subareas[f["subarea_id"]].buffer(0.05).contains(g)
    assert paths.featureCount() == uav["SORTIE_COUNT"] == len(by_sortie)
    for f in paths.getFeatures():
        key = (f["subarea_id"], f["uav"])
        mine = sorted(by_sortie[key], key=lambda t: t["seq"])
        assert [t["seq"] for t in mine] == list(range(1, len(mine) + 1))
        assert f["spray_m"] == pytest.approx(sum(t["length_m"] for t in mine), abs=0.01)
        assert f["spray_m"] <= SPRAY_M and f["length_m"] <= FLIGHT_M
        g = to_utm(f.geometry())
        assert g.length == pytest.approx(f["length_m"], abs=0.01)
        assert f["length_m"] == pytest.approx(f["spray_m"] + f["transit_m"], abs=0.01)
        stop = stops[f["subarea_id"]]
        coords = list(g.coords)
        assert Point(coords[0]).distance(stop) < 0.01 and Point(coords[-1]).distance(stop) < 0.01
        assert max(stop.distance(Point(c)) for c in coords) <= RADIO_M
        # the path flies each trail whole, from its access point
        first = to_utm(mine[0].geometry())
        assert Point(coords[1]).distance(Point(first.coords[0])) < 0.01
    # sprayed length x swath is about the area: no sub-area left half planned
    spray = sum(f["spray_m"] for f in paths.getFeatures())
    area = sum(g.area for g in subareas.values())
    assert 0.85 < spray * 6.5 / area < 1.15


def test_planuavpaths_takes_off_from_the_road_or_the_circle_centre(run_alg, tmp_path):
    box = ll_box(0, 20, 60, 80)
    sub = memory_layer("Polygon", "EPSG:4326", [box.wkt], name="drawn")
    road = [(ll_line((-50, 0), (150, 0)), "track")]
    lyr = layers(roads=road)
    res, fb = run_alg("planuavpaths", {"SUBAREAS": sub, "ROADS": lyr["ROADS"], "NUM_UAVS": 2, **FAST_UAV,
                                       **outs(tmp_path, UAV_OUT, "r")})
    assert any("no subarea_id field" in m for m in fb.infos)
    assert any("parking place on ROADS" in m for m in fb.infos)
    paths = list(read(res["UAV_PATHS"]).getFeatures())
    assert {f["subarea_id"] for f in paths} == {1}  # the feature id
    for f in paths:
        start = to_utm(f.geometry()).coords[0]
        assert drivable_roads(road).distance(Point(start)) < 0.01
        # the road point nearest the middle of the box (its farthest corner is nearest)
        assert to_utm(Point(ll(30, 0))).distance(Point(start)) < 13.0
    res, fb = run_alg("planuavpaths", {"SUBAREAS": sub, "NUM_UAVS": 2, **FAST_UAV, **outs(tmp_path, UAV_OUT, "c")})
    assert any("smallest enclosing circle" in m for m in fb.infos)
    centre = to_utm(box).centroid  # a rectangle's smallest enclosing circle is centred on its centroid
    for f in read(res["UAV_PATHS"]).getFeatures():
        g = to_utm(f.geometry())
        assert Point(g.coords[0]).distance(centre) < 0.01 and Point(g.coords[-1]).distance(centre) < 0.01


def test_planuavpaths_more_uavs_than_trails_leaves_some_on_the_car(run_alg, tmp_path):
    sub = memory_layer("Polygon", "EPSG:4326", [ll_box(0, 0, 20, 20).wkt], {"subarea_id": [7]})
    res, fb = run_alg("planuavpaths", {"SUBAREAS": sub, "NUM_UAVS": 8, **FAST_UAV, **outs(tmp_path, UAV_OUT)})
    assert res["SORTIE_COUNT"] < 8
    assert any("sub-area 7" in w and "stay on the car" in w for w in fb.warnings)
    assert {f["subarea_id"] for f in read(res["UAV_PATHS"]).getFeatures()} == {7}


def test_planuavpaths_bad_input_is_named(run_alg, tmp_path):
    o = outs(tmp_path, UAV_OUT, "_bad")
    big = memory_layer("Polygon", "EPSG:4326", [ll_box(0, 0, 300, 250).wkt], {"subarea_id": [1]})
    fails(run_alg, "planuavpaths", {"SUBAREAS": big, "NUM_UAVS": 2, **FAST_UAV}, o,
          r"sub-area 1: its trails need 1\d\.\d\d km of spraying but 2 UAVs spray 7\.20 km")
    long_ = memory_layer("Polygon", "EPSG:4326", [ll_box(0, 0, 1000, 30).wkt], {"subarea_id": [4]})
    stop = memory_layer("Point", "EPSG:4326", [Point(ll(-5, 15)).wkt], {"subarea_id": [4], "kind": ["takeoff"]})
    fails(run_alg, "planuavpaths", {"SUBAREAS": long_, "STOPS": stop, **FAST_UAV}, o,
          r"sub-area 4: a trail reaches 1,0\d\d m from the car's stop, beyond the 500 m radio range")
    two = memory_layer("Polygon", "EPSG:4326", [ll_box(0, 0, 50, 50).wkt, None], name="two")
    fails(run_alg, "planuavpaths", {"SUBAREAS": two, **FAST_UAV}, o, "SUBAREAS feature 2 has no geometry")
    covered = memory_layer("Polygon", "EPSG:4326", [ll_box(0, 0, 50, 50).wkt, ll_box(100, 0, 140, 40).wkt],
                           {"subarea_id": [10, 11]})
    obstacle = memory_layer("Polygon", "EPSG:4326", [ll_box(95, -5, 145, 45).wkt])
    fails(run_alg, "planuavpaths", {"SUBAREAS": covered, "OBSTACLES": obstacle, **FAST_UAV}, o,
          r"SUBAREAS feature 2 \(sub-area 11\) has nothing to spray")
    dup = memory_layer("Polygon", "EPSG:4326", [ll_box(0, 0, 50, 50).wkt, ll_box(100, 0, 140, 40).wkt],
                       {"subarea_id": [3, 3]})
    fails(run_alg, "planuavpaths", {"SUBAREAS": dup, **FAST_UAV}, o, "both have subarea_id 3")
    odd = memory_layer("Point", "EPSG:4326", [Point(ll(25, 25)).wkt], {"subarea_id": [1], "kind": ["parking"]})
    fails(run_alg, "planuavpaths", {"SUBAREAS": big, "STOPS": odd, **FAST_UAV}, o, "kind is 'parking'")


def test_planuavpaths_same_seed_same_paths(run_alg, tmp_path):
    sub = memory_layer("Polygon", "EPSG:4326", [ll_box(0, 0, 70, 50).wkt], {"subarea_id": [2]})
    params = {"SUBAREAS": sub, "NUM_UAVS": 2, "SEED": 5, "UAV_POPULATION": 20, "UAV_ITERATIONS": 1,
              "MIQP_TIME_LIMIT_S": 5}
    a, _ = run_alg("planuavpaths", {**params, **outs(tmp_path, UAV_OUT, "a")})
    b, _ = run_alg("planuavpaths", {**params, **outs(tmp_path, UAV_OUT, "b")})
    for k in UAV_OUT:
        assert features(a[k]) == features(b[k]), k


# ---------------------------------------------------------------------------- routecar


def check_car_plan(res, roads, uav_paths_in=None, *, depot=None):
    """The plan checker's rules, re-measured from routecar's output layers.

    ``res`` maps CAR_ROUTE, STOPS, TIMED_UAV_PATHS to layer paths (and MISSION_TIME_S, when
    known); ``uav_paths_in`` is the planuavpaths layer routecar read, when there is one."""
    route = read(res["CAR_ROUTE"])
    timed = read(res["TIMED_UAV_PATHS"])
    stops = read(res["STOPS"])
    assert names(route) == ["leg", "from_subarea", "to_subarea", "length_m"]
    assert names(stops) == ["subarea_id", "kind", "arrive_s", "depart_s"]
    assert names(timed) == ["subarea_id", "uav", "start_s", "end_s", "length_m", "spray_m", "litres", "speed_mps"]
    assert QgsWkbTypes.hasM(route.wkbType()) and QgsWkbTypes.hasM(timed.wkbType())
    assert route.crs().authid() == "EPSG:4326"
    # the car: legs back to back in time, from the depot and back, on the drivable roads
    legs = sorted(route.getFeatures(), key=lambda f: f["leg"])
    t = 0.0
    road = drivable_roads(roads)
    for f in legs:
        xy = xytm(f)
        assert xy[0, 2] == pytest.approx(t, abs=1e-3) and np.all(np.diff(xy[:, 2]) >= -1e-9)
        t = xy[-1, 2]
        assert max(road.distance(Point(p)) for p in xy[:, :2]) < 0.05
    if "MISSION_TIME_S" in res:
        assert t == pytest.approx(res["MISSION_TIME_S"], abs=0.1)
    car = car_track(route)
    assert math.dist(car[0, :2], car[-1, :2]) < 0.01  # back at the depot
    if depot is not None:  # the car starts at the depot's road node (the depots here are on a road vertex)
        assert Point(car[0, :2]).distance(to_utm(depot.geometry() if hasattr(depot, "geometry") else depot)) < 0.05
    # the stops: times increase over the mission
    st = sorted(stops.getFeatures(), key=lambda f: (f["arrive_s"], f["kind"] != "takeoff"))
    last = 0.0
    for f in st:
        assert last - 1e-6 <= f["arrive_s"] <= f["depart_s"] + 1e-6
        last = f["depart_s"]
    stop_at = {(f["subarea_id"], f["kind"]): to_utm(f.geometry()) for f in st}
    # the UAVs: the same sorties, timed, within both limits, from the stop to the stop
    after = {}
    for f in timed.getFeatures():
        xy = xytm(f)
        assert f["spray_m"] <= SPRAY_M and f["length_m"] <= FLIGHT_M
        # M follows the corner model (ACCELERATION 2.5 m/s²): the checker's own envelope gives the same
        # duration, slower than constant speed, within one battery
        dur = xy[-1, 2] - xy[0, 2]
        assert dur == pytest.approx(envelope_flight_s(xy[:, :2], 6.0, 2.5), abs=0.5)
        assert dur * 6.0 >= f["length_m"] - 1e-6 and dur <= FLIGHT_M / 6.0 + 0.05
        assert Point(xy[0, :2]).distance(stop_at[(f["subarea_id"], "takeoff")]) < 0.01
        assert Point(xy[-1, :2]).distance(stop_at[(f["subarea_id"], "landing")]) < 0.01
        after[(f["subarea_id"], f["uav"])] = f["spray_m"]
    if uav_paths_in is not None:
        before = {(f["subarea_id"], f["uav"]): f["spray_m"] for f in read(uav_paths_in).getFeatures()}
        assert after.keys() == before.keys()
        assert all(after[k] == pytest.approx(before[k], abs=0.01) for k in before)
    assert worst_radio(timed, route) <= RADIO_M + 1e-3


def car_params(mini, **extra):
    return {"TRAILS": mini["uav"]["TRAILS"], "UAV_PATHS": mini["uav"]["UAV_PATHS"], "ROADS": mini["layers"]["ROADS"],
            "NUM_UAVS": 1, **extra}


def test_routecar_plans_the_car_for_planuavpaths_sorties(run_alg, mini, tmp_path):
    res, fb = run_alg("routecar", {**car_params(mini, DEPOT=mini["layers"]["DEPOT"]), **outs(tmp_path, CAR_OUT)})
    assert res["SUBAREA_COUNT"] == mini["part"]["SUBAREA_COUNT"]
    check_car_plan(res, mini["roads"], mini["uav"]["UAV_PATHS"], depot=mini["depot"])


def test_routecar_without_depot_and_with_a_far_depot(run_alg, mini, tmp_path):
    res, fb = run_alg("routecar", {**car_params(mini), **outs(tmp_path, CAR_OUT, "n")})
    assert any("No DEPOT given" in m for m in fb.infos)
    check_car_plan(res, mini["roads"], mini["uav"]["UAV_PATHS"])
    far = memory_layer("Point", "EPSG:4326", [Point(ll(150, -900)).wkt])
    res, fb = run_alg("routecar", {**car_params(mini, DEPOT=far), **outs(tmp_path, CAR_OUT, "f")})
    assert any(w.startswith("DEPOT is 8") and "from the nearest drivable road" in w for w in fb.warnings)
    check_car_plan(res, mini["roads"], mini["uav"]["UAV_PATHS"])


def test_routecar_reprojects_layers_in_other_crs(run_alg, mini, tmp_path):
    from pyproj import Transformer
    from shapely.ops import transform

    utm = Transformer.from_crs("EPSG:4326", "EPSG:32654", always_xy=True).transform
    merc = Transformer.from_crs("EPSG:4326", "EPSG:3857", always_xy=True).transform
    rd = memory_layer("LineString", "EPSG:32654", [transform(utm, g).wkt for g, _ in mini["roads"]],
                      {"highway": [h for _, h in mini["roads"]]})
    dp = memory_layer("Point", "EPSG:3857", [transform(merc, mini["depot"]).wkt])
    res, _ = run_alg("routecar", {**car_params(mini, ROADS=rd, DEPOT=dp), **outs(tmp_path, CAR_OUT)})
    check_car_plan(res, mini["roads"], mini["uav"]["UAV_PATHS"], depot=mini["depot"])


def test_routecar_bad_roads_and_layers_are_named(run_alg, mini, tmp_path):
    o = outs(tmp_path, CAR_OUT, "_bad")
    foot = layers(roads=[(ll_line((-20, 0), (400, 0)), "footway")])["ROADS"]
    fails(run_alg, "routecar", car_params(mini, ROADS=foot), o, "none of a drivable class")
    away = layers(roads=[(ll_line((-20, -1500), (400, -1500)), "track")])["ROADS"]
    fails(run_alg, "routecar", car_params(mini, ROADS=away), o,
          r"sub-area \d: the nearest road the car may park on is 1,5\d\d m from where the UAVs fly")
    # TRAILS of one run with UAV_PATHS of another
    sub = memory_layer("Polygon", "EPSG:4326", [ll_box(0, 5, 90, 75).wkt], {"subarea_id": [1]})
    other, _ = run_alg("planuavpaths", {"SUBAREAS": sub, "NUM_UAVS": 1, "SEED": 9, **FAST_UAV,
                                        **outs(tmp_path, UAV_OUT, "_other")})
    fails(run_alg, "routecar", car_params(mini, TRAILS=other["TRAILS"]), o, "does not fly the trails")


def test_routecar_names_sub_areas_on_another_piece_of_road(run_alg, tmp_path):
    subs = memory_layer("Polygon", "EPSG:4326", [ll_box(0, 10, 60, 60).wkt, ll_box(2000, 10, 2060, 60).wkt],
                        {"subarea_id": [1, 2]})
    roads = [(ll_line((-100, 0), (200, 0)), "track"), (ll_line((1900, 0), (2200, 0)), "track")]
    lyr = layers(roads=roads, depot=Point(ll(-100, 0)))
    uav, _ = run_alg("planuavpaths", {"SUBAREAS": subs, "ROADS": lyr["ROADS"], "NUM_UAVS": 1, **FAST_UAV,
                                      **outs(tmp_path, UAV_OUT)})
    fails(run_alg, "routecar", {"TRAILS": uav["TRAILS"], "UAV_PATHS": uav["UAV_PATHS"], "ROADS": lyr["ROADS"],
                                "DEPOT": lyr["DEPOT"], "NUM_UAVS": 1}, outs(tmp_path, CAR_OUT),
          r"cannot reach every sub-area from the depot: sub-area 2\b")


def test_planuavpaths_cancel_is_honoured(run_alg, tmp_path):
    sub = memory_layer("Polygon", "EPSG:4326", [ll_box(0, 0, 120, 80).wkt], {"subarea_id": [1]})
    fb = QgsProcessingFeedback()
    fb.progressChanged.connect(lambda p: fb.cancel() if p > 0 else None)
    o = outs(tmp_path, UAV_OUT)
    with pytest.raises(QgsProcessingException, match="Canceled"):
        run_alg("planuavpaths", {"SUBAREAS": sub, **FAST_UAV, **o}, feedback=fb)
    assert not any(os.path.exists(p) for p in o.values())
