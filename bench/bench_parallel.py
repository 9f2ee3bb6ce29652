"""WORKERS, ENGINE and many farms (issue 12): what two cores and a Dask cluster buy.

1. WORKERS 1 vs 2 through ``scripts/qgis_process run coverageplanner:planmission`` (seed 0,
   defaults) on the sample farm and, unless PARALLEL_QUICK is set, on the 162 Bayreuth fields:
   wall time of the whole process, the algorithm's own PLANNING_TIME_S, and whether the five
   layers are identical (digests).
2. Where the time goes (the sample farm in the core, no QGIS): prepare, partition (and inside it
   trail lengths, sample grid, GA, feasibility checks), UAV stage, car, checker, for 1 and 2
   workers. The partition's evaluations and the UAV stage run on the workers.
3. A season: the 162 OSM farmland fields north of Bayreuth grouped into farms by k-means on
   their centroids (scipy kmeans2, seed 0; SEASON_BAYREUTH_FARMS, default 24), each with its
   OSM roads within 1.5 km, plus the first SEASON_FIBOA (default 4) fields of fiboa de_sh and of
   dk, each a one-field farm with a synthetic track along its longest edge (as bench_sweep:
   fiboa has no roads). Planned as one batch by ``core.season.plan_farms`` (what planmission
   runs with FARM_FIELD), default settings, seed 0, once with ENGINE local and once with a Dask
   LocalCluster, 2 workers each, each engine in a fresh process: farms per minute and the peak
   RSS of the largest worker process (ru_maxrss of the reaped children).
4. Growth: each farm's planning time (one core) against its sprayable area, the least-squares
   slope in log-log, and from the season's figures what N workers need for 1,000 such farms.

    make bench BENCH=parallel                      (about 12 minutes on 2 cores)
    PARALLEL_QUICK=1 make bench BENCH=parallel     (no Bayreuth in part 1, about 6 minutes)
    PARALLEL_PARTS="1 2" make bench BENCH=parallel (only those parts; 4 needs 3)
"""

from __future__ import annotations

import json
import math
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
OUTS = ("SUBAREAS", "TRAILS", "UAV_PATHS", "CAR_ROUTE", "STOPS")
SEASON_CRS = "EPSG:32632"  # Bayreuth's UTM zone (tests/datasets.bayreuth_farmland)


# ---------------------------------------------------------------------------- 1. WORKERS 1 vs 2


def part_workers(quick: bool) -> dict[str, float]:
    """The table; returns each case's PLANNING_TIME_S with one worker."""
    from plan_digest import layer_digest

    from bench.bench_mission import md_table, mission_cases, run_planmission

    print("\n## 1. WORKERS 1 vs 2 through qgis_process (planmission, seed 0, defaults)\n")
    rows = []
    with tempfile.TemporaryDirectory(prefix="bench_parallel_") as tmp:
        cases = mission_cases(Path(tmp))
        if quick:
            cases = cases[:1]
        for name, inputs, _ in cases:
            got = {}
            for w in (1, 2):
                out = Path(tmp) / f"{len(rows)}_w{w}"
                out.mkdir()
                res, wall, peak, err = run_planmission(inputs, out, {"SEED": 0, "WORKERS": w})
                if res is None:
                    rows.append((name, f"WORKERS={w} failed: {err[-300:]}"))
                    break
                got[w] = (wall, float(res["PLANNING_TIME_S"]), peak,
                          {k: layer_digest(str(out / f"{k.lower()}.gpkg")) for k in OUTS})
            if len(got) == 2:
                rows.append((name, got[1], got[2]))
    md_table(["case", "wall s W=1", "wall s W=2", "wall ratio", "planning s W=1", "planning s W=2",
              "planning ratio", "peak MB W=1 / W=2", "same layers"], rows,
             lambda r: [r[0], f"{r[1][0]:.1f}", f"{r[2][0]:.1f}", f"{r[2][0] / r[1][0]:.2f}", f"{r[1][1]:.1f}",
                        f"{r[2][1]:.1f}", f"{r[2][1] / r[1][1]:.2f}", f"{r[1][2]:.0f} / {r[2][2]:.0f}",
                        "yes" if r[1][3] == r[2][3] else "NO"])
    print("\n(peak MB: ru_maxrss of the largest process qgis_process started, workers included; target ratio "
          f"≤ 0.6; now {load()})")
    return {r[0]: r[1][1] for r in rows if len(r) == 3}


# ---------------------------------------------------------------------------- 2. where the time goes


def part_breakdown() -> tuple[float, float]:
    """The table; returns the sample farm's sprayable area (m²) and its planning time with one worker."""
    from bench.bench_uav import sample_farm_layers
    from coverage_planner.core.parallel import Execution
    from coverage_planner.core.pipeline import MissionSettings, plan_mission

    print("\n## 2. Where the time goes: the sample farm in the core (no QGIS), seconds\n")
    fields, obstacles, roads, depot = sample_farm_layers()
    keys = ("prepare_s", "partition_s", "uav_s", "car_s", "check_s", "total_s")
    part_keys = ("length_s", "grid_s", "ga_s", "check_s")  # the partition's own (wall) times
    print("WORKERS | " + " | ".join(k[:-2] for k in keys) + " | partition: trail lengths | grid | GA | checks "
          "| rest")
    print(" | ".join("---" for _ in range(len(keys) + 6)))
    one = (0.0, 0.0)
    for w in (1, 2):
        res = plan_mission(fields, obstacles, roads, depot, crs="EPSG:4326", settings=MissionSettings(seed=0),
                           execution=Execution(workers=w))
        pt = res.partition.timings
        rest = pt["total_s"] - sum(pt[k] for k in part_keys)
        print(f"{w} | " + " | ".join(f"{res.timings[k]:.1f}" for k in keys) + " | "
              + " | ".join(f"{pt[k]:.1f}" for k in part_keys) + f" | {rest:.1f}")
        if w == 1:
            one = (res.farm.area, res.timings["total_s"])
    print("\n(on the workers: the partition's trail lengths, each GA generation's fitness (the GA's selection, "
          "crossover and mutation stay in the process, inside `GA`) and the candidates' feasibility checks, then "
          "the UAV stage; in one process: preparing, the partition's grid, clip and search, the car and the "
          f"checker; now {load()})")
    return one


# ---------------------------------------------------------------------------- 3. a season


def season_tasks():
    """The season's FarmTasks (see the module docstring) and a line saying where they came from."""
    import numpy as np
    import shapely
    from scipy.cluster.vq import kmeans2

    from bench.bench_sweep import synthetic_track
    from coverage_planner.core.model import MissionSettings
    from coverage_planner.core.season import FarmTask
    from tests import datasets

    settings = MissionSettings(seed=0)
    n_farms = int(os.environ.get("SEASON_BAYREUTH_FARMS", "24"))
    n_fiboa = int(os.environ.get("SEASON_FIBOA", "4"))
    fields, crs = datasets.bayreuth_farmland()
    assert crs.upper().endswith("32632"), crs
    roads = datasets.bayreuth_roads(crs)
    tree = shapely.STRtree([g for g, _ in roads])
    xy = np.array([f.polygon.centroid.coords[0] for f in fields])
    _, label = kmeans2(xy, n_farms, seed=np.random.default_rng(0), minit="++")
    tasks = []
    for k in range(n_farms):
        members = [(i + 1, fields[i].polygon) for i in np.flatnonzero(label == k)]
        if not members:
            continue
        near = tree.query(shapely.union_all([g for _, g in members]).buffer(1500.0), predicate="intersects")
        tasks.append(FarmTask(f"bayreuth-{k + 1:02d}", tuple(members), (),
                              tuple(roads[int(i)] for i in sorted(near)), None, crs, settings))
    for name in ("de_sh", "dk"):
        for f in datasets.fiboa(name)[:n_fiboa]:
            tasks.append(FarmTask(f.name, ((1, f.polygon),), (), ((synthetic_track(f.polygon), "track"),), None,
                                  f.crs, settings))
    return tasks, (f"{len(tasks)} farms: the 162 Bayreuth fields in {n_farms} k-means groups (OSM roads within 1.5 km)"
                   f" + the first {n_fiboa} fields of fiboa de_sh and dk (one-field farms, synthetic track)")


def run_season(engine: str, workers: int) -> dict:
    """One batch of the season on one engine (run in a fresh process: ru_maxrss covers only its workers)."""
    from coverage_planner.core.parallel import Execution
    from coverage_planner.core.progress import NullProgress
    from coverage_planner.core.season import plan_farms

    tasks, origin = season_tasks()
    t = time.perf_counter()
    plans = plan_farms(tasks, Execution(workers=workers, engine=engine), NullProgress())
    wall = time.perf_counter() - t
    per_farm = []
    for p in plans:
        if p.result is not None:
            per_farm.append((p.task.farm_id, p.result.farm.area, p.result.timings["total_s"]))
    return {
        "engine": engine, "workers": workers, "farms": len(plans), "planned": len(per_farm),
        "failed": [(p.task.farm_id, p.error[:160]) for p in plans if p.result is None], "wall_s": wall,
        "peak_worker_mb": resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024.0,
        "parent_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0, "per_farm": per_farm,
        "origin": origin,
    }


def part_season() -> list[dict]:
    print("\n## 3. A season: local vs Dask LocalCluster, 2 workers each, default settings, seed 0\n")
    runs = []
    for engine in ("local", "dask"):
        proc = subprocess.run([sys.executable, "-m", "bench.bench_parallel", "--season", engine, "2"],
                              capture_output=True, text=True, cwd=ROOT, timeout=3600)
        if proc.returncode != 0:
            print(f"{engine}: failed: {proc.stderr[-1500:]}")
            continue
        runs.append(json.loads(proc.stdout.strip().splitlines()[-1]))
    if not runs:
        return runs
    print(runs[0]["origin"] + "\n")
    print("engine | farms | planned | wall s | farms/min | farm-s per farm (one core) | peak MB per worker | "
          "parent MB")
    print(" | ".join("---" for _ in range(8)))
    for r in runs:
        core_s = sum(s for _, _, s in r["per_farm"]) / max(1, r["planned"])
        print(f"{r['engine']} | {r['farms']} | {r['planned']} | {r['wall_s']:.1f} | {60 * r['farms'] / r['wall_s']:.2f}"
              f" | {core_s:.1f} | {r['peak_worker_mb']:.0f} | {r['parent_mb']:.0f}")
    for fid, why in runs[0]["failed"]:
        print(f"- not planned: {fid}: {why}")
    return runs


# ---------------------------------------------------------------------------- 4. growth


def part_growth(runs: list[dict], whole: list[tuple[str, float, float]]) -> None:
    """``whole``: (farm, area m², planning s with one worker) of parts 1-2, fitted with the season's farms."""
    import numpy as np

    print("\n## 4. Growth: planning time (one core, per farm) against sprayable area\n")
    if not runs:
        print("(no season run)")
        return
    per = runs[0]["per_farm"] + [w for w in whole if w[2] > 0]
    for name, a, t in whole:
        print(f"- whole farm in the fit: {name}, {a / 1e6:.2f} km², {t:.1f} s with one worker")
    area = np.array([a for _, a, _ in per]) / 1e6
    secs = np.array([s for _, _, s in per])
    keep = (area > 0) & (secs > 0)
    slope, icpt = np.polyfit(np.log(area[keep]), np.log(secs[keep]), 1)
    print(f"{keep.sum()} farms of {area[keep].min():.3f}–{area[keep].max():.3f} km²: log-log slope {slope:.2f} "
          f"(time ≈ {math.exp(icpt):.1f} s · (km²)^{slope:.2f}; target ≤ 1.15)\n")
    print("km² band | farms | median s | s per km²")
    print("--- | --- | --- | ---")
    for lo, hi in ((0, 0.05), (0.05, 0.2), (0.2, 0.5), (0.5, 10)):
        m = keep & (area >= lo) & (area < hi)
        if m.any():
            print(f"{lo:g}–{hi:g} | {m.sum()} | {np.median(secs[m]):.1f} | {secs[m].sum() / area[m].sum():.1f}")
    season_s = [s for _, _, s in runs[0]["per_farm"]]
    mean_s = sum(season_s) / len(season_s)  # the season's farms only (the whole farms above are bigger)
    peak = max(r["peak_worker_mb"] for r in runs)
    print(f"\nOn paper, 1,000 farms like these ({mean_s:.1f} s of one core each, {peak:.0f} MB per worker), "
          "ignoring the scheduler's overhead and the farms' spread:")
    print("workers N | hours | memory N × peak GB")
    print("--- | --- | ---")
    for n in (2, 8, 32, 128):
        print(f"{n} | {1000 * mean_s / n / 3600:.2f} | {n * peak / 1024:.1f}")


def load() -> str:
    """The machine's load averages: a ratio of wall times means little on a machine others load too."""
    one, five, _ = os.getloadavg()
    return f"load average {one:.1f} (1 min), {five:.1f} (5 min) on {os.cpu_count()} cores"


def main() -> None:
    sys.path.insert(0, str(ROOT / "scripts"))
    print(f"(before: {load()})")
    quick = bool(os.environ.get("PARALLEL_QUICK"))
    parts = {int(p) for p in os.environ.get("PARALLEL_PARTS", "1 2 3 4").split()}
    planning = part_workers(quick) if 1 in parts else {}
    if 2 in parts or 4 in parts:
        area, secs = part_breakdown()
        whole = [("sample farm (core)", area, secs)]
    bay = [t for name, t in planning.items() if name.startswith("Bayreuth")]
    if bay and 4 in parts:  # its field area (shared/data/README.md: 5.84 km²), planning time through qgis_process
        whole.append(("Bayreuth, 162 fields (qgis_process)", 5.84e6, bay[0]))
    if 3 in parts or 4 in parts:
        runs = part_season()
        if 4 in parts:
            part_growth(runs, whole)
    print(f"\n(after: {load()})")


if __name__ == "__main__":
    if len(sys.argv) == 4 and sys.argv[1] == "--season":
        sys.path.insert(0, str(ROOT))
        print(json.dumps(run_season(sys.argv[2], int(sys.argv[3]))))
    else:
        main()
