"""planmission end to end (issue 5): the sample farm and the 162 Bayreuth fields, through qgis_process.

Each run is a real `scripts/qgis_process run coverageplanner:planmission` as a user types it;
wall time and the child's peak memory (ru_maxrss) are measured around the process.
"""

from __future__ import annotations

import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
FARM = ROOT / "tests" / "data" / "sample_farm"
SHARED = Path(os.environ.get("COVERAGE_PLANNER_SHARED", ROOT.parent / "shared")) / "data"
OUTS = ("SUBAREAS", "TRAILS", "UAV_PATHS", "CAR_ROUTE", "STOPS")
sys.path.insert(0, str(ROOT / "scripts"))
from plan_digest import layer_digest  # noqa: E402


def run_planmission(inputs: dict[str, str], out_dir: Path, extra: dict[str, object] | None = None):
    params = dict(inputs)
    params.update({k: str(out_dir / f"{k.lower()}.gpkg") for k in OUTS})
    params["REPORT"] = str(out_dir / "report.html")
    params.update({k: str(v) for k, v in (extra or {}).items()})
    cmd = [str(ROOT / "scripts" / "qgis_process"), "--json", "run", "coverageplanner:planmission", "--"]
    cmd += [f"{k}={v}" for k, v in params.items()]
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    t = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.perf_counter() - t
    peak_mb = max(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss, before) / 1024.0
    if proc.returncode != 0:
        return None, wall, peak_mb, (proc.stderr or proc.stdout)[-1500:]
    doc = json.loads(proc.stdout[proc.stdout.index("{"):])
    return doc["results"], wall, peak_mb, ""


def sortie_minutes(uav_paths: str) -> list[float]:
    from osgeo import ogr

    ds = ogr.Open(uav_paths)
    lyr = ds.GetLayer(0)
    return [(f.GetField("end_s") - f.GetField("start_s")) / 60.0 for f in lyr]


def md_table(head, rows, cells) -> None:
    """Prints a Markdown table: ``cells(row)`` for each row; a (name, message) row is a failed case."""
    print(" | ".join(head))
    print(" | ".join("---" for _ in head))
    for r in rows:
        print(f"{r[0]} | {r[1]}" if len(r) == 2 else " | ".join(cells(r)))


def mission_cases(tmp: Path) -> list[tuple[str, dict[str, str], str]]:
    """(name, planmission inputs, target) for the sample farm and, when ../shared has it, Bayreuth.

    QGIS 3.22's Processing cannot open a /vsigzip/ string as a layer: the OSM file is unzipped to
    ``tmp`` (outside the project), as a user would before calling qgis_process."""
    cases = [("sample farm (65 paddies, 620,004 m²)", {
        "FIELDS": str(FARM / "fields.geojson"), "OBSTACLES": str(FARM / "obstacles.geojson"),
        "ROADS": str(FARM / "roads.geojson"), "DEPOT": str(FARM / "depot.geojson")}, "≤ 20 s")]
    osm = SHARED / "graphhopper_osm" / "north-bayreuth.osm.gz"
    farmland = SHARED / "graphhopper_osm" / "north_bayreuth_farmland.geojson"
    if osm.exists() and farmland.exists():
        import gzip
        import shutil

        plain = tmp / "north-bayreuth.osm"
        with gzip.open(osm, "rb") as src, open(plain, "wb") as dst:
            shutil.copyfileobj(src, dst)
        cases.append(("Bayreuth (162 OSM fields, OSM roads)", {
            "FIELDS": str(farmland), "ROADS": f"{plain}|layername=lines"}, "≤ 180 s, ≤ 2 GB"))
    else:
        print(f"(Bayreuth skipped: {osm} not found)")
    return cases


def main() -> None:
    rows = []
    cases = mission_cases(Path(tempfile.mkdtemp(prefix="bench_mission_")))
    digests = []
    for name, inputs, target in cases:
        with tempfile.TemporaryDirectory() as d:
            res, wall, peak, err = run_planmission(inputs, Path(d))
            if res is None:
                rows.append((name, f"FAILED in {wall:.0f} s: {err.strip().splitlines()[-1] if err else ''}"))
                continue
            mins = sortie_minutes(str(Path(d) / "uav_paths.gpkg"))
            rows.append((name, res, wall, peak, target, min(mins), max(mins)))
            digests.append((name, {k: layer_digest(str(Path(d) / f"{k.lower()}.gpkg")) for k in OUTS}))
    print("\nplanmission through scripts/qgis_process (seed 0, default settings)")
    head = ("farm", "wall s", "planning s", "peak MB", "target", "sub-areas", "sorties", "sortie min",
            "mission h", "lower bound h", "transit share", "coverage")

    def cells(r):
        name, res, wall, peak, target, lo, hi = r
        return [name, f"{wall:.1f}", f"{float(res['PLANNING_TIME_S']):.1f}", f"{peak:.0f}", target,
                str(res["SUBAREA_COUNT"]), str(res["SORTIE_COUNT"]), f"{lo:.2f}–{hi:.2f}",
                f"{float(res['MISSION_TIME_S']) / 3600:.2f}", f"{float(res['MISSION_LOWER_BOUND_S']) / 3600:.2f}",
                f"{float(res['TRANSIT_SHARE']):.3f}", f"{float(res['COVERAGE']):.4f}"]

    md_table(head, rows, cells)
    print("paper: UAV planning alone < 4 min; flight per sub-area 8.4–9.97 min (Table III); mission 1.5 h")
    print("\nlayer digests (scripts/plan_digest.py: OGR-read features, fid order; a refactor must keep them)")
    for name, d in digests:
        for k, v in d.items():
            print(f"{name} | {k} | {v}")


if __name__ == "__main__":
    main()
    sys.exit(0)
