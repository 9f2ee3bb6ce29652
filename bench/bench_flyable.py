"""Flyable sorties (issue 10): the corner model, litres and no-fly areas, measured.

1. Offset loops vs zigzag (with its headland) under the corner model, per data set: length, turns and
   flight time per hectare at constant speed (the paper's model) and braking for corners
   (ACCELERATION 2.5 m/s²). A field's flight is its trails chained in order (each trail whole, a straight
   hop to the next), flown from rest to rest: the paper's claim that offset loops save turning time,
   tested rather than assumed.
2. planmission through qgis_process on the sample farm (with its nofly.geojson) and on the Bayreuth fields
   (with ../shared/data/graphhopper_osm/north_bayreuth_nofly.geojson, 1,113 OSM buildings and woods):
   the paper's model; ACCELERATION 2.5 with APPLICATION_RATE 10 L/ha; the same with NO_FLY. Planning time,
   sub-areas, sorties, mission time, UAV transit (from UAV_PATHS) and the longest sortie.
3. The partition alone on the Bayreuth fields with and without that NO_FLY layer (the core, no QGIS;
   ACCELERATION 2.5, 10 L/ha, seed 0, a small GA: population 20, 3 generations, one process): its wall and
   CPU time, sub-areas and feasibility checks, and the no-fly legs it searched. The no-fly search's cost sits
   in the feasibility checks' witness sorties, and this part shows it in minutes rather than an hour.

    make bench BENCH=flyable               (parts 1-3; part 2 plans Bayreuth three times)
    FLYABLE_PARTS=3 make bench BENCH=flyable
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np

from bench.bench_mission import FARM, SHARED, md_table, mission_cases, run_planmission, sortie_minutes
from bench.bench_trails import _real, _sample_farm
from coverage_planner.core.kinematics import Motion, flight_time
from coverage_planner.core.trails import offset_trails, trail_metrics, zigzag_trails

W, V, A = 6.5, 6.0, 2.5


def _chain(trails) -> list[tuple[float, float]]:
    pts: list[tuple[float, float]] = []
    for t in trails:
        pts.extend(tuple(p) for p in t.coords)
    return pts


def pattern_table() -> None:
    from tests import datasets

    sets = {"sample farm": _sample_farm(), "fiboa de_sh": _real(lambda: datasets.fiboa("de_sh")),
            "fiboa dk": _real(lambda: datasets.fiboa("dk")), "fields2cover": _real(datasets.fields2cover)}
    print("\nOffset loops vs zigzag + headland, per hectare (each field's trails chained, flown rest to rest)")
    head = ["data set", "fields", "ha", "pattern", "m/ha", "turns/ha", "min/ha constant speed",
            "min/ha braking (2.5 m/s²)", "braking cost"]
    rows = []
    for name, fields in sets.items():
        if isinstance(fields, str):
            rows.append((name, f"skipped: {fields}"))
            continue
        for pattern in ("offset", "zigzag"):
            length = turns = t0 = t1 = area = 0.0
            n = 0
            for _, poly in fields:
                res = offset_trails(poly, W) if pattern == "offset" else zigzag_trails(poly, W)
                if not res.trails:
                    continue
                n += 1
                area += poly.area / 10_000.0
                pts = _chain(res.trails)
                xy = np.asarray(pts)
                length += float(np.hypot(*np.diff(xy, axis=0).T).sum())
                turns += sum(trail_metrics(t.coords, t.closed).turns for t in res.trails)
                t0 += flight_time(pts, Motion(V, 0.0))
                t1 += flight_time(pts, Motion(V, A))
            rows.append((name, n, area, pattern, length / area, turns / area, t0 / 60 / area, t1 / 60 / area,
                         t1 / t0 - 1.0))
    md_table(head, rows, lambda r: [r[0], str(r[1]), f"{r[2]:,.1f}", r[3], f"{r[4]:,.0f}", f"{r[5]:,.1f}",
                                    f"{r[6]:.2f}", f"{r[7]:.2f}", f"+{100 * r[8]:.1f} %"])


def _transit_km(uav_paths: str) -> float:
    from osgeo import ogr

    ds = ogr.Open(uav_paths)
    return sum(f.GetField("length_m") - f.GetField("spray_m") for f in ds.GetLayer(0)) / 1000.0


def mission_table() -> None:
    print("\nplanmission under the paper's model, braking for corners with litres, and with NO_FLY (qgis_process)")
    head = ["farm", "model", "planning s", "sub-areas", "sorties", "mission h", "UAV transit km",
            "longest sortie min", "peak MB"]
    rows = []
    nofly_of = {0: FARM / "nofly.geojson", 1: SHARED / "graphhopper_osm" / "north_bayreuth_nofly.geojson"}
    configs = (("paper (ACCELERATION 0)", {"ACCELERATION": 0.0}, False),
               ("2.5 m/s², 10 L/ha", {"ACCELERATION": 2.5, "APPLICATION_RATE": 10.0}, False),
               ("2.5 m/s², 10 L/ha, NO_FLY", {"ACCELERATION": 2.5, "APPLICATION_RATE": 10.0}, True))
    with tempfile.TemporaryDirectory() as tmp:
        for k, (name, inputs, _) in enumerate(mission_cases(Path(tmp))):
            for label, extra, with_nf in configs:
                ins = dict(inputs)
                if with_nf:
                    if not nofly_of[k].exists():
                        rows.append((name, f"{label}: skipped, {nofly_of[k]} not found"))
                        continue
                    ins["NO_FLY"] = str(nofly_of[k])
                out = Path(tmp) / f"{k}-{len(rows)}"
                out.mkdir()
                res, wall, peak, err = run_planmission(ins, out, {"SEED": 0, **extra})
                if res is None:
                    rows.append((f"{name}, {label}", f"failed: {err.strip().splitlines()[-1] if err else '?'}"))
                    continue
                mins = sortie_minutes(str(out / "uav_paths.gpkg"))
                rows.append((name.split(" (")[0], label, wall, res["SUBAREA_COUNT"], res["SORTIE_COUNT"],
                             res["MISSION_TIME_S"] / 3600, _transit_km(str(out / "uav_paths.gpkg")), max(mins), peak))
    md_table(head, rows, lambda r: [r[0], r[1], f"{r[2]:.1f}", str(r[3]), str(r[4]), f"{r[5]:.2f}", f"{r[6]:.2f}",
                                    f"{r[7]:.2f}", f"{r[8]:,.0f}"])


def partition_table() -> None:
    import json
    import os
    import time

    import shapely
    from pyproj import Transformer
    from shapely.geometry import shape

    from coverage_planner.core import nofly
    from coverage_planner.core.model import Fleet, MissionSettings
    from coverage_planner.core.partition import partition_farm
    from coverage_planner.core.pipeline import prepare_mission
    from coverage_planner.core.progress import NullProgress
    from tests import datasets

    path = SHARED / "graphhopper_osm" / "north_bayreuth_nofly.geojson"
    print("\nThe partition alone, Bayreuth fields, ACCELERATION 2.5, 10 L/ha, seed 0, GA population 20 x 3 "
          f"(load average {os.getloadavg()[0]:.1f})")
    if not path.exists():
        print(f"skipped: {path} not found")
        return
    fields, crs = datasets.bayreuth_farmland()
    roads = datasets.bayreuth_roads(crs)
    tr = Transformer.from_crs("EPSG:4326", crs, always_xy=True)
    areas = []
    for i, f in enumerate(json.loads(path.read_text())["features"]):
        g = shapely.force_2d(shape(f["geometry"]))
        areas.append((i, shapely.transform(g, lambda xy: np.column_stack(tr.transform(xy[:, 0], xy[:, 1])))))
    legs = {"n": 0}
    real = nofly.NoFlyAreas._detour

    def counted(self, a, b, *args, **kw):
        legs["n"] += 1
        return real(self, a, b, *args, **kw)

    nofly.NoFlyAreas._detour = counted
    rows = []
    try:
        for label, nf in (("without NO_FLY", ()), (f"NO_FLY ({len(areas):,} OSM areas)", areas)):
            legs["n"] = 0
            settings = MissionSettings(fleet=Fleet(acceleration=2.5, application_rate=10.0))
            prep = prepare_mission([(f.name, f.polygon) for f in fields], [], roads, None, crs=crs,
                                   settings=settings, progress=NullProgress(), no_fly=nf)
            w0, c0 = time.perf_counter(), time.process_time()
            part = partition_farm([(fa.fid, fa.sprayable) for fa in prep.farm.fields if not fa.sprayable.is_empty],
                                  prep.settings.fleet, stop_candidates=prep.candidates, seed=0, population=20,
                                  iterations=3)
            rows.append((label, time.perf_counter() - w0, time.process_time() - c0, part.n_final,
                         int(part.timings.get("checks", 0)), float(part.timings.get("check_s", 0.0)), legs["n"]))
    finally:
        nofly.NoFlyAreas._detour = real
    md_table(["NO_FLY", "partition s", "CPU s", "sub-areas", "feasibility checks", "checks s", "no-fly legs searched"],
             rows, lambda r: [r[0], f"{r[1]:.1f}", f"{r[2]:.1f}", str(r[3]), str(r[4]), f"{r[5]:.1f}", f"{r[6]:,}"])


def main() -> None:
    import os

    parts = os.environ.get("FLYABLE_PARTS", "1 2 3").split()
    if "1" in parts:
        pattern_table()
    if "2" in parts:
        mission_table()
    if "3" in parts:
        partition_table()


if __name__ == "__main__":
    main()
