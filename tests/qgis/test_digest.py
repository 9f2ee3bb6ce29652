"""The sample farm's plan (`make demo`: planmission, seed 0, default settings, its NO_FLY layer) is kept byte for byte.

A change of code that is not meant to change plans (a refactor) must keep these digests; a change
that is meant to change plans updates them here, and says so in its commit. The digests are of
the features as OGR reads them back (scripts/plan_digest.py), not of the GeoPackage bytes.
"""

from __future__ import annotations

import sys

import pytest
from qgis.core import QgsVectorLayer

from .conftest import FARM, ROOT

pytestmark = [pytest.mark.qgis, pytest.mark.slow]

sys.path.insert(0, str(ROOT / "scripts"))
from plan_digest import layer_digest  # noqa: E402

DEMO_DIGESTS = {
    # Since issue 14 the default is CYCLE=needed: the sample farm's eight sub-areas stay eight cycles (no
    # two fit one cycle's tanks), but landing stops move towards the next take-off and take-off stops towards
    # the last landing (the first from the depot) where the radio allows, so the stops, the car route and the
    # sorties' car legs change. SUBAREA_DIGESTS keeps the plan of before.
    "SUBAREAS": "d5363fde8b1b192b (8 features)",
    "TRAILS": "93686b70d0f9b47f (486 features)",
    "UAV_PATHS": "9b98e6a8f71d773d (32 features)",
    "CAR_ROUTE": "0e8293348a19f2d5 (17 features)",
    "STOPS": "04a4544911dceaf5 (16 features)",
}

#: CYCLE=subarea (the paper's one sub-area per cycle): the default plan of before issue 14, byte for byte.
SUBAREA_DIGESTS = {
    # Since issue 10 (items 2 and 3) every layer is new: braking for corners (ACCELERATION 2.5 m/s² by default)
    # changes the partition, the sorties and the times; the sample farm's NO_FLY layer (village houses, a barn, a
    # shed in the largest paddy) changes the trails and the transit. PAPER_DIGESTS keeps the plan of before.
    # The detours' corners stand 0.2 m out since nofly.NODE_SLACK (the sub-areas unchanged, the sorties not).
    "SUBAREAS": "d5363fde8b1b192b (8 features)",
    "TRAILS": "93686b70d0f9b47f (486 features)",
    "UAV_PATHS": "861b855c6ccaf01f (32 features)",
    "CAR_ROUTE": "f52e5baad2b18ee9 (17 features)",
    "STOPS": "dfb4edf66854e54c (16 features)",
}


#: The same farm under the paper's fleet model (ACCELERATION 0: constant speed, corners free), one cycle per
#: sub-area (CYCLE=subarea) and without NO_FLY: the plan of before issue 10's items 2 and 3, byte for byte,
#: except that UAV_PATHS gained speed_mps (e05e5befc04adc25 before; the same digest with that field dropped
#: by ogr2ogr -select).
PAPER_DIGESTS = {
    "SUBAREAS": "ebcf823cde23edf0 (8 features)",
    "TRAILS": "df3f8b5023b90b56 (488 features)",
    "UAV_PATHS": "e9a0eda4e3aef4a4 (32 features)",
    "CAR_ROUTE": "cbbe95d34f08d3d4 (17 features)",
    "STOPS": "01d0796637a6f252 (16 features)",
}


def _digests(run_alg, tmp_path, layers=("FIELDS", "OBSTACLES", "ROADS", "DEPOT", "NO_FLY"), **extra):
    files = {"NO_FLY": "nofly"}
    params = {k: QgsVectorLayer(str(FARM / f"{files.get(k, k.lower())}.geojson"), k.lower(), "ogr") for k in layers}
    outs = {k: str(tmp_path / f"{k.lower()}.gpkg") for k in DEMO_DIGESTS}
    run_alg("planmission", {**params, "SEED": 0, **outs, **extra})
    return {k: layer_digest(p) for k, p in outs.items()}


@pytest.mark.skipif(not (FARM / "fields.geojson").exists(), reason="sample farm not generated")
def test_make_demo_plan_is_unchanged(run_alg, tmp_path):
    assert _digests(run_alg, tmp_path) == DEMO_DIGESTS


@pytest.mark.skipif(not (FARM / "fields.geojson").exists(), reason="sample farm not generated")
def test_one_cycle_per_subarea_plans_as_before(run_alg, tmp_path):
    assert _digests(run_alg, tmp_path, CYCLE="subarea") == SUBAREA_DIGESTS


@pytest.mark.skipif(not (FARM / "fields.geojson").exists(), reason="sample farm not generated")
def test_the_papers_model_plans_as_before(run_alg, tmp_path):
    assert _digests(run_alg, tmp_path, ("FIELDS", "OBSTACLES", "ROADS", "DEPOT"), ACCELERATION=0.0,
                    CYCLE="subarea") == PAPER_DIGESTS
