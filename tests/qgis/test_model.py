"""resources/models/coverage_mission.model3: partitionfarm -> planuavpaths -> routecar as one model.

The model is loaded from its file the way QGIS loads it, run with processing.run on the
sample farm, and the plan is checked from its output layers alone.
"""

from __future__ import annotations

import subprocess
import sys

import pytest
from qgis.core import QgsProcessingContext, QgsProcessingModelAlgorithm

from .conftest import FARM, ROOT
from .test_stages import SPRAY_M, check_car_plan, names, read, roads_of_layer, to_utm

pytestmark = pytest.mark.qgis

MODEL = ROOT / "resources" / "models" / "coverage_mission.model3"
FAST = {"PARTITION_POPULATION": 60, "PARTITION_ITERATIONS": 5, "UAV_POPULATION": 20, "UAV_ITERATIONS": 1,
        "MIQP_TIME_LIMIT_S": 10.0}
OUTPUTS = ("partitionfarm:SUBAREAS", "planuavpaths:TRAILS", "routecar:UAV_PATHS", "routecar:CAR_ROUTE",
           "routecar:STOPS")


def load_model() -> QgsProcessingModelAlgorithm:
    model = QgsProcessingModelAlgorithm()
    assert model.fromFile(str(MODEL)), MODEL
    return model


def canonical(path):
    """The model's XML as nested tuples, attributes sorted (Qt writes them in hash order)."""
    import xml.etree.ElementTree as ET

    def walk(e):
        return (e.tag, tuple(sorted(e.attrib.items())), tuple(walk(c) for c in e))

    return walk(ET.parse(path).getroot())


def test_model_file_chains_the_three_stages(provider):
    model = load_model()
    ok, errors = model.validate()
    assert ok, errors
    children = model.childAlgorithms()
    assert {c.algorithmId() for c in children.values()} == {
        "coverageplanner:partitionfarm", "coverageplanner:planuavpaths", "coverageplanner:routecar"}
    assert all(c.algorithm() is not None for c in children.values())
    inputs = {p.name() for p in model.parameterDefinitions() if not p.isDestination()}
    assert {"FIELDS", "OBSTACLES", "ROADS", "DEPOT", "NUM_UAVS", "SPEED", "SWATH_WIDTH", "SPRAY_TIME", "FLIGHT_TIME",
            "COMM_RADIUS", "CAR_SPEED", "SERVICE_TIME", "SEED"} <= inputs
    assert {p.name() for p in model.destinationParameterDefinitions()} == set(OUTPUTS)
    # routecar flies what planuavpaths planned from what partitionfarm cut
    src = children["planuavpaths"].parameterSources()
    assert src["SUBAREAS"][0].outputChildId() == "partitionfarm"
    assert src["STOPS"][0].outputChildId() == "partitionfarm"
    src = children["routecar"].parameterSources()
    assert {src["TRAILS"][0].outputChildId(), src["UAV_PATHS"][0].outputChildId()} == {"planuavpaths"}


def test_make_model_rebuilds_the_committed_file(tmp_path):
    out = tmp_path / "model.model3"
    proc = subprocess.run([sys.executable, str(ROOT / "scripts" / "make_model.py"), "--out", str(out)],
                          capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    assert canonical(out) == canonical(MODEL), "run scripts/make_model.py and commit the model"


@pytest.mark.skipif(not (FARM / "fields.geojson").exists(), reason="sample farm not generated")
def test_model_plans_the_sample_farm(provider, tmp_path):
    import processing
    from qgis.core import QgsProcessingFeedback

    params = {"FIELDS": str(FARM / "fields.geojson"), "OBSTACLES": str(FARM / "obstacles.geojson"),
              "ROADS": str(FARM / "roads.geojson"), "DEPOT": str(FARM / "depot.geojson"), "SEED": 2, **FAST}
    for k in OUTPUTS:
        params[k] = str(tmp_path / (k.replace(":", "_") + ".gpkg"))
    res = processing.run(load_model(), params, context=QgsProcessingContext(), feedback=QgsProcessingFeedback())
    subareas = read(res["partitionfarm:SUBAREAS"])
    trails = read(res["planuavpaths:TRAILS"])
    paths = read(res["routecar:UAV_PATHS"])
    assert names(trails) == ["trail_id", "subarea_id", "uav", "seq", "length_m"]
    n = subareas.featureCount()
    assert n >= 7  # 620,000 m² at 4 UAVs x 23,400 m² a battery cycle

    # the sub-areas are the farm
    from shapely.ops import unary_union

    fields = unary_union([to_utm(f.geometry()) for f in read(FARM / "fields.geojson").getFeatures()])
    obstacles = unary_union([to_utm(f.geometry()) for f in read(FARM / "obstacles.geojson").getFeatures()])
    farm = fields.difference(obstacles)
    sub_geom = {f["subarea_id"]: to_utm(f.geometry()) for f in subareas.getFeatures()}
    assert unary_union(list(sub_geom.values())).symmetric_difference(farm).area < 1e-4 * farm.area

    # every trail flown once, by one UAV, inside its sub-area; every sortie within both limits
    ids = [f["trail_id"] for f in trails.getFeatures()]
    assert len(ids) == len(set(ids)) > 300
    per_sortie: dict = {}
    for f in trails.getFeatures():
        per_sortie.setdefault((f["subarea_id"], f["uav"]), []).append(f["length_m"])
        assert sub_geom[f["subarea_id"]].buffer(0.05).contains(to_utm(f.geometry()))
    sorties = {(f["subarea_id"], f["uav"]): f for f in paths.getFeatures()}
    assert sorties.keys() == per_sortie.keys()
    for key, f in sorties.items():
        assert 1 <= f["uav"] <= 4
        assert f["spray_m"] == pytest.approx(sum(per_sortie[key]), abs=0.01)
        assert f["spray_m"] <= SPRAY_M and f["length_m"] <= 15 * 60 * 6.0
    spray = sum(f["spray_m"] for f in sorties.values())
    assert 0.9 < spray * 6.5 / farm.area < 1.1

    # the car: on the roads, back to back in time, stops in increasing time; radio at every moment
    check_car_plan({"CAR_ROUTE": res["routecar:CAR_ROUTE"], "STOPS": res["routecar:STOPS"],
                    "TIMED_UAV_PATHS": res["routecar:UAV_PATHS"]},
                   roads_of_layer(FARM / "roads.geojson"), depot=next(read(FARM / "depot.geojson").getFeatures()))
    assert read(res["routecar:STOPS"]).featureCount() == 2 * n
