"""The sample farm's plan (`make demo`: planmission, seed 0, default settings) is kept byte for byte.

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
    # Since the corner model (issue 10, item 3: ACCELERATION 2.5 m/s² by default) every layer is new: the
    # partition, the sorties and the times all count braking for corners. PAPER_DIGESTS below keeps the
    # plan of before, with ACCELERATION 0.
    "SUBAREAS": "f8a41173aaa3752e (8 features)",
    "TRAILS": "ff4b6df02d53950a (488 features)",
    "UAV_PATHS": "6c4106cc2e9504ce (32 features)",
    "CAR_ROUTE": "4bab8960dccb388b (17 features)",
    "STOPS": "83bdcd9ddd567aa3 (16 features)",
}


#: The same farm under the paper's fleet model (ACCELERATION 0: constant speed, corners free): the
#: plan of before the corner model (issue 10, item 3), byte for byte.
PAPER_DIGESTS = {
    "SUBAREAS": "ebcf823cde23edf0 (8 features)",
    "TRAILS": "df3f8b5023b90b56 (488 features)",
    "UAV_PATHS": "e05e5befc04adc25 (32 features)",
    "CAR_ROUTE": "cbbe95d34f08d3d4 (17 features)",
    "STOPS": "01d0796637a6f252 (16 features)",
}


def _digests(run_alg, tmp_path, **extra):
    params = {k: QgsVectorLayer(str(FARM / f"{k.lower()}.geojson"), k.lower(), "ogr")
              for k in ("FIELDS", "OBSTACLES", "ROADS", "DEPOT")}
    outs = {k: str(tmp_path / f"{k.lower()}.gpkg") for k in DEMO_DIGESTS}
    run_alg("planmission", {**params, "SEED": 0, **outs, **extra})
    return {k: layer_digest(p) for k, p in outs.items()}


@pytest.mark.skipif(not (FARM / "fields.geojson").exists(), reason="sample farm not generated")
def test_make_demo_plan_is_unchanged(run_alg, tmp_path):
    assert _digests(run_alg, tmp_path) == DEMO_DIGESTS


@pytest.mark.skipif(not (FARM / "fields.geojson").exists(), reason="sample farm not generated")
def test_the_papers_model_plans_as_before(run_alg, tmp_path):
    assert _digests(run_alg, tmp_path, ACCELERATION=0.0) == PAPER_DIGESTS
