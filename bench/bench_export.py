"""exportmission (issue 9): export time, file sizes and mission items per sortie, for the sample
farm's plan and the 162-field Bayreuth plan.

Each plan is made once with ``scripts/qgis_process run coverageplanner:planmission`` (default
settings, seed 0, as bench_mission; Bayreuth takes about 3.5 minutes), then exported with
``scripts/qgis_process run coverageplanner:exportmission`` as a user types it. "export s" is the
algorithm's own time (EXPORT_TIME_S: reading the layers, building and writing every file), "wall s"
the whole qgis_process run (QGIS start included).
"""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
from bench.bench_mission import md_table, mission_cases, run_planmission  # noqa: E402


def run_export(plan_dir: Path, out: Path):
    params = {"UAV_PATHS": plan_dir / "uav_paths.gpkg", "TRAILS": plan_dir / "trails.gpkg",
              "STOPS": plan_dir / "stops.gpkg", "CAR_ROUTE": plan_dir / "car_route.gpkg",
              "START_TIME": "2026-12-18T06:00:00", "OUTPUT_FOLDER": out}
    cmd = [str(ROOT / "scripts" / "qgis_process"), "--json", "run", "coverageplanner:exportmission", "--"]
    cmd += [f"{k}={v}" for k, v in params.items()]
    t = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.perf_counter() - t
    if proc.returncode != 0:
        return None, wall, (proc.stderr or proc.stdout)[-800:]
    return json.loads(proc.stdout[proc.stdout.index("{"):])["results"], wall, ""


def sizes(folder: Path) -> dict[str, int]:
    out: dict[str, int] = {}
    for p in folder.iterdir():
        key = p.suffix if p.name.startswith("subarea_") else p.name
        out[key] = out.get(key, 0) + p.stat().st_size
    return out


def kb(n: int) -> str:
    return f"{n / 1024:,.0f}"


def main() -> None:
    tmp = Path(tempfile.mkdtemp(prefix="bench_export_"))
    cases = [(name.split(" (")[0] if name.startswith("sample") else "Bayreuth (162 OSM fields)", inputs)
             for name, inputs, _ in mission_cases(tmp)]
    rows = []
    for name, inputs in cases:
        plan_dir = tmp / name.split()[0].lower()
        plan_dir.mkdir()
        res, pwall, _, err = run_planmission(inputs, plan_dir)
        if res is None:
            rows.append((name, f"planmission FAILED in {pwall:.0f} s: {err.strip().splitlines()[-1] if err else ''}"))
            continue
        out = plan_dir / "export"
        ex, wall, err = run_export(plan_dir, out)
        if ex is None:
            rows.append((name, f"exportmission FAILED in {wall:.0f} s: {err.strip().splitlines()[-1] if err else ''}"))
            continue
        manifest = json.loads((out / "export_manifest.json").read_text())
        items = sorted(s["items"] for s in manifest["sorties"])
        rows.append((name, res, pwall, ex, wall, sizes(out), items))
    print("\nexportmission through scripts/qgis_process (plans: planmission seed 0, default settings; "
          "ArduPilot, spray = transit 3 m)")
    head = ("farm", "plan s", "sorties", "export s", "wall s", "files", ".plan KB", ".waypoints KB", ".fence KB",
            "mission.gpx KB", "mission.kml KB", "items per sortie min/median/max")

    def cells(r):
        name, res, pwall, ex, wall, sz, items = r
        return [name, f"{pwall:.0f}", str(ex["SORTIE_COUNT"]), f"{float(ex['EXPORT_TIME_S']):.2f}", f"{wall:.1f}",
                str(ex["FILE_COUNT"]), kb(sz.get(".plan", 0)), kb(sz.get(".waypoints", 0)), kb(sz.get(".fence", 0)),
                kb(sz.get("mission.gpx", 0)), kb(sz.get("mission.kml", 0)),
                f"{items[0]}/{items[len(items) // 2]}/{items[-1]}"]

    md_table(head, rows, cells)
    for r in rows:
        if len(r) > 2:
            print(f"{r[0]}: items per sortie: {', '.join(map(str, r[6]))}")


if __name__ == "__main__":
    main()
    sys.exit(0)
