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
    "SUBAREAS": "ebcf823cde23edf0 (8 features)",
    "TRAILS": "df3f8b5023b90b56 (488 features)",
    # 80619dffbc849760 until UAV_PATHS gained `litres` (issue 10): the same geometry and fields, one more field
    "UAV_PATHS": "e05e5befc04adc25 (32 features)",
    "CAR_ROUTE": "cbbe95d34f08d3d4 (17 features)",
    "STOPS": "01d0796637a6f252 (16 features)",
}


@pytest.mark.skipif(not (FARM / "fields.geojson").exists(), reason="sample farm not generated")
def test_make_demo_plan_is_unchanged(run_alg, tmp_path):
    params = {k: QgsVectorLayer(str(FARM / f"{k.lower()}.geojson"), k.lower(), "ogr")
              for k in ("FIELDS", "OBSTACLES", "ROADS", "DEPOT")}
    outs = {k: str(tmp_path / f"{k.lower()}.gpkg") for k in DEMO_DIGESTS}
    run_alg("planmission", {**params, "SEED": 0, **outs})
    got = {k: layer_digest(p) for k, p in outs.items()}
    assert got == DEMO_DIGESTS
