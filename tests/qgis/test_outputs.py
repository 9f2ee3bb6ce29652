"""Every output but the main one is optional (issue 11, defect 3), and the stages chain without STOPS
(defect 2): partitionfarm's sub-areas plan in planuavpaths with nothing else."""

from __future__ import annotations

import json
import subprocess

import pytest

from tests.farms import mini_farm

from .conftest import FARM, ROOT
from .test_stages import FAST_PART, FAST_UAV, layers, read

pytestmark = pytest.mark.qgis

FAST_MISSION = {**FAST_PART, **FAST_UAV}


@pytest.fixture(scope="module")
def mini_layers():
    fields, obstacles, roads, depot = mini_farm(4)
    return layers(fields, obstacles, roads, depot)


def only_main(run_alg, tmp_path, alg, params, main):
    """Runs ``alg`` with only ``main`` given a destination; returns its results."""
    path = tmp_path / f"{alg}_{main.lower()}.gpkg"
    res, _ = run_alg(alg, {**params, main: str(path)})
    assert read(res[main]).featureCount() > 0
    assert sorted(p.name for p in tmp_path.iterdir()) == [path.name], "an output nobody asked for was written"
    return res


def test_generatetrails_with_only_its_main_output(run_alg, tmp_path, mini_layers):
    only_main(run_alg, tmp_path, "generatetrails", {"FIELDS": mini_layers["FIELDS"]}, "TRAILS")


def test_partitionfarm_with_only_subareas_then_planuavpaths_with_only_subareas(run_alg, tmp_path, mini_layers):
    part = only_main(run_alg, tmp_path, "partitionfarm",
                     {"FIELDS": mini_layers["FIELDS"], "ROADS": mini_layers["ROADS"], "NUM_UAVS": 1, **FAST_PART},
                     "SUBAREAS")
    assert not part.get("STOPS")
    uav_dir = tmp_path / "uav"
    uav_dir.mkdir()
    uav = only_main(run_alg, uav_dir, "planuavpaths", {"SUBAREAS": part["SUBAREAS"], "NUM_UAVS": 1, **FAST_UAV},
                    "UAV_PATHS")
    assert not uav.get("TRAILS")
    assert uav["SUBAREA_COUNT"] == part["SUBAREA_COUNT"]


def test_routecar_and_planmission_with_only_their_main_output(run_alg, tmp_path, mini_layers):
    lyr = mini_layers
    uav, _ = run_alg("planuavpaths", {"SUBAREAS": lyr["FIELDS"], "NUM_UAVS": 4, **FAST_UAV,
                                      "TRAILS": str(tmp_path / "t.gpkg"), "UAV_PATHS": str(tmp_path / "u.gpkg")})
    car_dir = tmp_path / "car"
    car_dir.mkdir()
    car = only_main(run_alg, car_dir, "routecar", {"TRAILS": uav["TRAILS"], "UAV_PATHS": uav["UAV_PATHS"],
                                                   "ROADS": lyr["ROADS"], "NUM_UAVS": 4}, "CAR_ROUTE")
    assert not car.get("STOPS") and not car.get("TIMED_UAV_PATHS")
    mission_dir = tmp_path / "mission"
    mission_dir.mkdir()
    res = only_main(run_alg, mission_dir, "planmission", {"FIELDS": lyr["FIELDS"], "ROADS": lyr["ROADS"],
                                                          **FAST_MISSION}, "UAV_PATHS")
    assert all(not res.get(k) for k in ("SUBAREAS", "TRAILS", "CAR_ROUTE", "STOPS", "REPORT"))


@pytest.mark.skipif(not (FARM / "fields.geojson").exists(), reason="sample farm not generated")
def test_qgis_process_partitionfarm_with_only_subareas(tmp_path):
    sub = tmp_path / "subareas.gpkg"
    proc = subprocess.run(
        [str(ROOT / "scripts" / "qgis_process"), "--json", "run", "coverageplanner:partitionfarm", "--",
         f"FIELDS={FARM / 'fields.geojson'}", f"ROADS={FARM / 'roads.geojson'}", f"SUBAREAS={sub}",
         *[f"{k}={v}" for k, v in FAST_PART.items()]],
        capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    r = json.loads(proc.stdout[proc.stdout.index("{"):])["results"]
    assert read(sub).featureCount() == int(r["SUBAREA_COUNT"])
    assert sorted(p.name for p in tmp_path.iterdir()) == ["subareas.gpkg"]
