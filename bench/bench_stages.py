"""The stage algorithms and the coverage_mission model on the sample farm, through processing.run.

For the GA settings of the QGIS tests ("fast") and the defaults (the paper's sizes), the wall time
of partitionfarm, planuavpaths and routecar run one after the other on each other's outputs, and of
the model that chains them, with the figures each reports.

Run: ``source scripts/env.sh && .venv/bin/python -m bench stages`` (needs PyQGIS).
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
FARM = ROOT / "tests" / "data" / "sample_farm"
SETTINGS = {
    "fast": {"PARTITION_POPULATION": 60, "PARTITION_ITERATIONS": 5, "UAV_POPULATION": 20, "UAV_ITERATIONS": 1,
             "MIQP_TIME_LIMIT_S": 0.5},
    "default": {},
}


def _run(alg, params):
    import processing
    from qgis.core import QgsProcessingContext, QgsProcessingFeedback

    t = time.perf_counter()
    res = processing.run(alg, params, context=QgsProcessingContext(), feedback=QgsProcessingFeedback())
    return res, time.perf_counter() - t


def main() -> None:
    sys.path.insert(0, str(ROOT / "scripts"))
    from make_model import start_qgis
    from qgis.core import QgsProcessingModelAlgorithm

    app, provider = start_qgis()  # noqa: F841  (keep alive)
    farm = {"FIELDS": str(FARM / "fields.geojson"), "OBSTACLES": str(FARM / "obstacles.geojson"),
            "ROADS": str(FARM / "roads.geojson")}
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp)
        for name, knobs in SETTINGS.items():
            part_k = {k: v for k, v in knobs.items() if k.startswith("PARTITION")}
            uav_k = {k: v for k, v in knobs.items() if not k.startswith("PARTITION")}
            p, tp = _run("coverageplanner:partitionfarm", {
                **farm, **part_k, "SUBAREAS": str(out / f"{name}_sub.gpkg"), "STOPS": str(out / f"{name}_st.gpkg")})
            rows.append((name, "partitionfarm", tp, f"{p['SUBAREA_COUNT']} sub-areas (paper's count "
                                                   f"{p['SUBAREA_COUNT_PAPER']})"))
            u, tu = _run("coverageplanner:planuavpaths", {
                "SUBAREAS": p["SUBAREAS"], "OBSTACLES": farm["OBSTACLES"], "STOPS": p["STOPS"], "ROADS": farm["ROADS"],
                **uav_k, "TRAILS": str(out / f"{name}_tr.gpkg"), "UAV_PATHS": str(out / f"{name}_up.gpkg")})
            rows.append((name, "planuavpaths", tu, f"{u['TRAIL_COUNT']} trails, {u['SORTIE_COUNT']} sorties, "
                                                  f"transit share {u['TRANSIT_SHARE']:.3f}"))
            c, tc = _run("coverageplanner:routecar", {
                "TRAILS": u["TRAILS"], "UAV_PATHS": u["UAV_PATHS"], "ROADS": farm["ROADS"],
                "DEPOT": str(FARM / "depot.geojson"), "CAR_ROUTE": str(out / f"{name}_car.gpkg"),
                "STOPS": str(out / f"{name}_cst.gpkg"), "TIMED_UAV_PATHS": str(out / f"{name}_tup.gpkg")})
            rows.append((name, "routecar", tc, f"mission {c['MISSION_TIME_S'] / 3600:.2f} h (bound "
                                              f"{c['MISSION_LOWER_BOUND_S'] / 3600:.2f} h), car "
                                              f"{c['CAR_DISTANCE_M'] / 1000:.2f} km"))
            model = QgsProcessingModelAlgorithm()
            model.fromFile(str(ROOT / "resources" / "models" / "coverage_mission.model3"))
            outs = {k: str(out / f"{name}_m_{k.replace(':', '_')}.gpkg")
                    for k in (p.name() for p in model.destinationParameterDefinitions())}
            _, tm = _run(model, {**farm, "DEPOT": str(FARM / "depot.geojson"), **knobs, **outs})
            rows.append((name, "coverage_mission model", tm, "the three above, chained"))
    print(f"{'settings':<9} {'algorithm':<24} {'wall s':>8}  result")
    for name, alg, t, what in rows:
        print(f"{name:<9} {alg:<24} {t:8.1f}  {what}")


if __name__ == "__main__":
    main()
