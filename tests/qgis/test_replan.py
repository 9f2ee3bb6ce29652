"""coverageplanner:replanremaining (issue 15): the rest of the sample farm's plan after an interruption.

One planmission run of the sample farm (module fixture) is resumed twice: with its first three
sub-areas (in visit order) completed, and with six completed, one sortie of the seventh, a SPRAYED
polygon that cuts the eighth's trails in half and one UAV fewer. Every figure is re-measured from the
output layers with shapely and pyproj (not the planner's code); bad input must fail naming what to
change, with nothing written.
"""

from __future__ import annotations

import json
import sys

import numpy as np
import pytest
from qgis.core import QgsVectorLayer, QgsWkbTypes
from shapely.geometry import Point, box
from shapely.ops import transform, unary_union

from .conftest import FARM, ROOT, assert_fails_writing_nothing, memory_layer
from .test_stages import car_track, drivable_roads, names, read, roads_of_layer, to_utm, worst_radio, xytm

pytestmark = [pytest.mark.qgis, pytest.mark.slow]

sys.path.insert(0, str(ROOT / "scripts"))
from plan_digest import layer_digest  # noqa: E402

FAST = {"PARTITION_POPULATION": 30, "PARTITION_ITERATIONS": 4, "UAV_POPULATION": 12, "UAV_ITERATIONS": 1,
        "MIQP_TIME_LIMIT_S": 10.0}
OUTS = ("SUBAREAS", "TRAILS", "UAV_PATHS", "CAR_ROUTE", "STOPS")
CONTRACT = {
    "SUBAREAS": ["subarea_id", "visit_order", "area_m2", "n_trails"],
    "TRAILS": ["trail_id", "subarea_id", "uav", "seq", "length_m"],
    "UAV_PATHS": ["subarea_id", "uav", "start_s", "end_s", "length_m", "spray_m", "litres", "speed_mps"],
    "CAR_ROUTE": ["leg", "from_subarea", "to_subarea", "length_m"],
    "STOPS": ["subarea_id", "kind", "arrive_s", "depart_s"],
}
HALF = 6.5 / 2.0


def farm_layers():
    return {k: QgsVectorLayer(str(FARM / f"{k.lower()}.geojson"), k.lower(), "ogr")
            for k in ("FIELDS", "OBSTACLES", "ROADS", "DEPOT")}


def outputs(tmp, tag):
    return {k: str(tmp / f"{k.lower()}_{tag}.gpkg") for k in OUTS}


def to_4326(g):
    from pyproj import Transformer

    return transform(Transformer.from_crs("EPSG:32654", "EPSG:4326", always_xy=True).transform, g)


class Layers:
    """The output layers of a run, read when a test asks (module fixtures hold paths, not QGIS layers:
    layers freed with the last test's arguments crashed QGIS)."""

    def __init__(self, res):
        self.paths = {k: res[k] for k in OUTS}

    def __getitem__(self, k):
        return read(self.paths[k])

    def items(self):
        return [(k, read(p)) for k, p in self.paths.items()]


def swaths(features):
    """The swaths of TRAILS features in UTM: half a swath each side, round ends."""
    return unary_union([to_utm(f.geometry()).buffer(HALF, quad_segs=16) for f in features])


@pytest.fixture(scope="module")
def plan(run_alg, tmp_path_factory):
    """The sample farm's plan, its layers read back, its sub-areas in visit order."""
    tmp = tmp_path_factory.mktemp("plan")
    res, _ = run_alg("planmission", {**farm_layers(), "SEED": 3, **FAST, **outputs(tmp, "plan")})
    order = [f["subarea_id"] for f in sorted(read(res["SUBAREAS"]).getFeatures(), key=lambda f: f["visit_order"])]
    fields = unary_union([to_utm(f.geometry()) for f in farm_layers()["FIELDS"].getFeatures()])
    return {"res": res, "layers": Layers(res), "order": order, "fields": fields, "tmp": tmp}


def replan_params(plan, completed, **extra):
    return {**farm_layers(), "PLAN_TRAILS": plan["res"]["TRAILS"], "PLAN_UAV_PATHS": plan["res"]["UAV_PATHS"],
            "COMPLETED": completed, "SEED": 3, **FAST, **extra}


@pytest.fixture(scope="module")
def rest3(run_alg, plan):
    """The first three sub-areas (in visit order) completed."""
    done = plan["order"][:3]
    tmp = plan["tmp"]
    res, fb = run_alg("replanremaining", {**replan_params(plan, ",".join(map(str, done))), **outputs(tmp, "rest3"),
                                          "REPORT": str(tmp / "rest3.html")})
    return {"res": res, "fb": fb, "done": done, "layers": Layers(res)}


def sprayed_half(plan, sid):
    """A SPRAYED polygon: the western half of sub-area ``sid`` of the plan (UTM)."""
    sub = next(to_utm(f.geometry()) for f in plan["layers"]["SUBAREAS"].getFeatures() if f["subarea_id"] == sid)
    x0, y0, x1, y1 = sub.bounds
    return box(x0 - 20, y0 - 20, sub.centroid.x, y1 + 20)


def polygon_layer(utm_polygon):
    return memory_layer("Polygon", "EPSG:4326", [to_4326(utm_polygon).wkt], name="as_applied")


@pytest.fixture(scope="module")
def rest_k3(run_alg, plan):
    """Six sub-areas completed, UAV 1's sortie of the seventh, the eighth's western half SPRAYED; K = 3;
    the ground-station files of the new sorties."""
    order = plan["order"]
    tmp = plan["tmp"]
    completed = ",".join(map(str, order[:6])) + f",{order[6]}:1"
    half = sprayed_half(plan, order[7])
    res, fb = run_alg("replanremaining", {**replan_params(plan, completed, SPRAYED=polygon_layer(half), NUM_UAVS=3),
                                          **outputs(tmp, "k3"), "EXPORT_FOLDER": str(tmp / "export_k3")})
    return {"res": res, "fb": fb, "half": half, "completed": completed, "layers": Layers(res)}


# ---------------------------------------------------------------------------- the first three sub-areas done


def test_the_rest_is_a_plan_in_the_planmission_contract(plan, rest3):
    res, lyr = rest3["res"], rest3["layers"]
    for k, layer in lyr.items():
        assert names(layer) == CONTRACT[k], k
        assert layer.crs().authid() == "EPSG:4326"
    assert QgsWkbTypes.hasM(lyr["UAV_PATHS"].wkbType()) and QgsWkbTypes.hasM(lyr["CAR_ROUTE"].wkbType())
    n = res["SUBAREA_COUNT"]
    assert lyr["SUBAREAS"].featureCount() == n and lyr["STOPS"].featureCount() == 2 * n
    assert sorted(f["visit_order"] for f in lyr["SUBAREAS"].getFeatures()) == list(range(1, n + 1))
    # ids continue after the plan's: no sub-area or trail shares a number with one of the plan
    old = plan["layers"]
    assert min(f["subarea_id"] for f in lyr["SUBAREAS"].getFeatures()) > max(
        f["subarea_id"] for f in old["SUBAREAS"].getFeatures())
    assert min(f["trail_id"] for f in lyr["TRAILS"].getFeatures()) > max(
        f["trail_id"] for f in old["TRAILS"].getFeatures())
    assert res["COVERAGE"] >= 0.98 and res["OVERSPRAY"] <= 0.002
    assert res["DONE_AREA_M2"] > 0 and res["LEFT_AREA_M2"] > 0
    assert any("Done " in m and "plan checker: all checks passed" in m for m in rest3["fb"].infos)


def test_the_rest_plans_only_the_other_sub_areas(plan, rest3):
    done = set(rest3["done"])
    others = unary_union([to_utm(f.geometry()) for f in plan["layers"]["SUBAREAS"].getFeatures()
                          if f["subarea_id"] not in done]).buffer(0.5)
    new = [to_utm(f.geometry()) for f in rest3["layers"]["TRAILS"].getFeatures()]
    outside = sum(g.difference(others).length for g in new)
    assert outside < 1.0, f"{outside:.1f} m of new trails in the sub-areas completed"
    # and the area planned is that of the other sub-areas (less the seams left as slivers)
    area = sum(f["area_m2"] for f in rest3["layers"]["SUBAREAS"].getFeatures())
    left = sum(f["area_m2"] for f in plan["layers"]["SUBAREAS"].getFeatures() if f["subarea_id"] not in done)
    assert area == pytest.approx(left, rel=0.01)


def test_flown_and_new_trails_cover_the_farm_as_the_original_did(plan, rest3):
    done = set(rest3["done"])
    fields = plan["fields"]
    old = list(plan["layers"]["TRAILS"].getFeatures())
    original = swaths(old).intersection(fields).area
    both = unary_union([swaths([f for f in old if f["subarea_id"] in done]),
                        swaths(rest3["layers"]["TRAILS"].getFeatures())]).intersection(fields).area
    assert abs(both - original) / original <= 0.001, (both, original)


def test_the_car_starts_at_the_last_landing_and_ends_at_the_depot(plan, rest3):
    lyr = rest3["layers"]
    done = set(rest3["done"])
    last = max((f for f in plan["layers"]["UAV_PATHS"].getFeatures() if f["subarea_id"] in done),
               key=lambda f: f["end_s"])
    landing = Point(xytm(last)[-1, :2])
    depot = Point(car_track(plan["layers"]["CAR_ROUTE"])[0, :2])
    car = car_track(lyr["CAR_ROUTE"])
    assert Point(car[0, :2]).distance(landing) < 0.05 and car[0, 2] == 0.0  # M from the restart
    assert Point(car[-1, :2]).distance(depot) < 0.05
    assert car[-1, 2] == pytest.approx(rest3["res"]["MISSION_TIME_S"], abs=0.1)
    legs = sorted(lyr["CAR_ROUTE"].getFeatures(), key=lambda f: f["leg"])
    t = 0.0
    road = drivable_roads(roads_of_layer(str(FARM / "roads.geojson")))
    for f in legs:
        xy = xytm(f)
        assert xy[0, 2] == pytest.approx(t, abs=1e-3) and np.all(np.diff(xy[:, 2]) >= -1e-9)
        t = xy[-1, 2]
        assert max(road.distance(Point(p)) for p in xy[:, :2]) < 0.05
    stop_at = {(f["subarea_id"], f["kind"]): to_utm(f.geometry()) for f in lyr["STOPS"].getFeatures()}
    for f in lyr["UAV_PATHS"].getFeatures():
        xy = xytm(f)
        assert f["spray_m"] <= 3600 + 1e-6 and xy[-1, 2] - xy[0, 2] <= 900 + 0.05
        assert Point(xy[0, :2]).distance(stop_at[(f["subarea_id"], "takeoff")]) < 0.01
        assert Point(xy[-1, :2]).distance(stop_at[(f["subarea_id"], "landing")]) < 0.01
    assert worst_radio(lyr["UAV_PATHS"], lyr["CAR_ROUTE"]) <= 500 + 1e-3


def test_the_report_says_what_was_done_and_what_is_left(rest3):
    text = open(rest3["res"]["REPORT"], encoding="utf-8").read()
    assert "<h2>Resumed mission: done and left</h2>" in text
    assert "the landing stop of sortie" in text and "all checks passed" in text
    done = rest3["done"]
    assert ", ".join(map(str, sorted(done))) in text
    assert "<title>Spraying mission: the rest after an interruption</title>" in text


# ---------------------------------------------------------------------------- SPRAYED, one sortie, K = 3


def test_a_sprayed_polygon_that_cuts_trails_in_half(plan, rest_k3):
    half = rest_k3["half"]
    sid = plan["order"][7]
    cut = [to_utm(f.geometry()) for f in plan["layers"]["TRAILS"].getFeatures() if f["subarea_id"] == sid]
    assert any(g.intersects(half) and not half.contains(g) for g in cut)  # the polygon cuts its trails
    new = swaths(rest_k3["layers"]["TRAILS"].getFeatures())
    inside = new.intersection(half).area
    assert inside <= 0.001 * half.area, f"{inside:.1f} m² of SPRAYED sprayed again"
    assert rest_k3["res"]["TWICE_AREA_M2"] <= 0.001 * half.area + 1.0
    # the other half of the sub-area is sprayed now: its trails' ground, less SPRAYED, is covered
    rest = swaths([f for f in plan["layers"]["TRAILS"].getFeatures() if f["subarea_id"] == sid]).difference(
        half.buffer(HALF))
    assert new.intersection(rest).area >= 0.98 * rest.area


def test_one_sortie_done_its_ground_is_not_sprayed_again_but_the_others_are(plan, rest_k3):
    sid = plan["order"][6]
    trails = [f for f in plan["layers"]["TRAILS"].getFeatures() if f["subarea_id"] == sid]
    flown = swaths([f for f in trails if f["uav"] == 1])
    others = swaths([f for f in trails if f["uav"] != 1]).difference(flown.buffer(HALF))
    new = swaths(rest_k3["layers"]["TRAILS"].getFeatures())
    # the new swaths reach at most the 2 cm seam (core.replan.SEAM_M) into the ground flown, each side
    length = sum(to_utm(f.geometry()).length for f in trails if f["uav"] == 1)
    assert new.intersection(flown).area <= 2 * 0.02 * length + 1.0
    assert new.intersection(others).area >= 0.98 * others.area


def test_ground_sprayed_twice_is_said(plan, rest_k3):
    """TWICE_AREA_M2 is the new swaths over the ground flown and SPRAYED, measured here again."""
    whole = set(plan["order"][:6])
    one = plan["order"][6]
    flown = swaths([f for f in plan["layers"]["TRAILS"].getFeatures()
                    if f["subarea_id"] in whole or (f["subarea_id"] == one and f["uav"] == 1)])
    new = swaths(rest_k3["layers"]["TRAILS"].getFeatures())
    twice = new.intersection(flown.union(rest_k3["half"])).area
    assert twice > 1.0  # the seams along the sortie flown
    assert rest_k3["res"]["TWICE_AREA_M2"] == pytest.approx(twice, rel=0.05, abs=1.0)
    assert any(f"{rest_k3['res']['TWICE_AREA_M2']:,.0f} m² is sprayed twice" in w for w in rest_k3["fb"].warnings)


def test_one_uav_fewer(rest_k3):
    lyr = rest_k3["layers"]
    per_sub: dict[int, list[int]] = {}
    for f in lyr["UAV_PATHS"].getFeatures():
        assert 1 <= f["uav"] <= 3
        per_sub.setdefault(f["subarea_id"], []).append(f["uav"])
        xy = xytm(f)
        assert f["spray_m"] <= 3600 + 1e-6 and xy[-1, 2] - xy[0, 2] <= 900 + 0.05
    assert all(len(v) == len(set(v)) <= 3 for v in per_sub.values())
    assert rest_k3["res"]["SORTIE_COUNT"] == sum(len(v) for v in per_sub.values())


def test_the_ground_station_files_are_those_of_the_new_sorties_only(rest_k3):
    folder = rest_k3["res"]["EXPORT_FOLDER"]
    from pathlib import Path

    plans = sorted(Path(folder).glob("*.plan"))
    want = sorted(f"subarea_{f['subarea_id']}_uav_{f['uav']}.plan" for f in rest_k3["layers"]["UAV_PATHS"]
                  .getFeatures())
    assert [p.name for p in plans] == want
    for p in plans:  # QGroundControl's JSON, read with json
        doc = json.loads(p.read_text(encoding="utf-8"))
        assert doc["fileType"] == "Plan" and len(doc["mission"]["items"]) > 2


def test_same_seed_same_rest(run_alg, plan, rest_k3):
    """The last sub-area left (a small run, twice), with SPRAYED and K = 3: the same layers byte for byte."""
    tmp = plan["tmp"]
    params = replan_params(plan, ",".join(map(str, plan["order"][:8])), SPRAYED=polygon_layer(rest_k3["half"]),
                           NUM_UAVS=3)
    a, _ = run_alg("replanremaining", {**params, **outputs(tmp, "same_a")})
    b, _ = run_alg("replanremaining", {**params, **outputs(tmp, "same_b")})
    for k in OUTS:
        assert layer_digest(a[k]) == layer_digest(b[k]), k


# ---------------------------------------------------------------------------- bad input


def fails(run_alg, plan, tmp_path, match, completed="1", **extra):
    outs = {**outputs(tmp_path, "bad"), "REPORT": str(tmp_path / "bad.html")}
    assert_fails_writing_nothing(run_alg, "replanremaining", replan_params(plan, completed, **extra), outs, match)


def test_completed_naming_what_the_plan_has_not_is_refused(run_alg, plan, tmp_path):
    sid = plan["order"][0]
    fails(run_alg, plan, tmp_path, rf"COMPLETED names sortie {sid}:7, but PLAN_UAV_PATHS \('uav_paths_plan'\) has "
          rf"no sortie of UAV 7 in sub-area {sid} \(its UAVs there are 1, 2, 3, 4\)", completed=f"{sid}:7")
    fails(run_alg, plan, tmp_path, r"COMPLETED names sub-area 99, but PLAN_UAV_PATHS .* has no sortie of sub-area "
          r"99 \(its sub-areas are 1, 2", completed="1,99")
    fails(run_alg, plan, tmp_path, r"COMPLETED: 'x' is neither a sub-area id", completed="1,2,x")


def test_sprayed_covering_everything_says_nothing_is_left(run_alg, plan, tmp_path):
    x0, y0, x1, y1 = plan["fields"].bounds
    everything = memory_layer("Polygon", "EPSG:4326", [to_4326(box(x0 - 50, y0 - 50, x1 + 50, y1 + 50)).wkt])
    fails(run_alg, plan, tmp_path, r"Nothing is left to spray: COMPLETED and SPRAYED cover the fields \([\d,]+ m² of "
          r"[\d,]+ m² sprayed.*no plan was written", SPRAYED=everything)


def test_a_car_position_off_the_roads_is_refused(run_alg, plan, tmp_path):
    x0, y0, _, _ = plan["fields"].bounds
    far = memory_layer("Point", "EPSG:4326", [to_4326(Point(x0 - 20_000, y0)).wkt])
    fails(run_alg, plan, tmp_path, r"CAR_POSITION is 1\d\.\d km from the nearest drivable road of ROADS",
          CAR_POSITION=far)


def test_layers_of_another_plan_are_refused(run_alg, plan, rest3, tmp_path):
    fails(run_alg, plan, tmp_path, r"PLAN_TRAILS \('trails_rest3'\) feature \d+ belongs to sub-area \d+, UAV \d, but "
          r"PLAN_UAV_PATHS \('uav_paths_plan'\) has no such sortie", PLAN_TRAILS=rest3["res"]["TRAILS"])
    fails(run_alg, plan, tmp_path, r"PLAN_UAV_PATHS \('trails_plan'\) has no field end_s, spray_m",
          PLAN_UAV_PATHS=plan["res"]["TRAILS"])


def test_the_help_names_every_new_parameter(provider):
    alg = provider.algorithm("replanremaining")
    text = alg.shortHelpString()
    for name in ("COMPLETED", "SPRAYED", "CAR_POSITION", "PLAN_TRAILS", "PLAN_UAV_PATHS"):
        assert f"<code>{name}</code>" in text  # the table of parameters
    assert "1,2,3,4:1,4:2" in text
