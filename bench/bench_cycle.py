"""Battery cycles (issue 14): CYCLE=subarea (the paper: one sub-area per cycle) against CYCLE=needed.

For the sample farm (with its NO_FLY layer, as `make demo`) and the 162 Bayreuth fields with their OSM
roads, under the paper's model (ACCELERATION 0) and the corner model (2.5 m/s²), seed 0, default
settings, two workers, planned in the core (no QGIS) from the same layers: cycles, swaps beyond the
fewest the tanks need, mean tank use per sortie, car distance, UAV transit share, mission time, T*,
mission / T* and what the gap is made of (docs/cycles.md), and the planning time of each.

    make bench BENCH=cycle                  (about 12 minutes on 2 cores)
    CYCLE_QUICK=1 make bench BENCH=cycle    (the sample farm only)
"""

from __future__ import annotations

import json
import os
import time

from bench.bench_mission import FARM, SHARED, md_table


def _sample_farm():
    from shapely.geometry import shape

    def load(name: str) -> list[tuple]:
        doc = json.loads((FARM / f"{name}.geojson").read_text(encoding="utf-8"))
        return [(f["properties"].get("fid", i), shape(f["geometry"]), f["properties"])
                for i, f in enumerate(doc["features"])]

    return dict(fields=[(fid, g) for fid, g, _ in load("fields")], obstacles=[(fid, g) for fid, g, _ in
                load("obstacles")], roads=[(g, p.get("highway")) for _, g, p in load("roads")],
                depot=load("depot")[0][1], no_fly=[(fid, g) for fid, g, _ in load("nofly")], crs="EPSG:4326")


def _bayreuth():
    from tests import datasets

    if not (SHARED / "graphhopper_osm" / "north-bayreuth.osm.gz").exists():
        return None
    fields, crs = datasets.bayreuth_farmland()
    return dict(fields=[(f.name, f.polygon) for f in fields], obstacles=[], roads=datasets.bayreuth_roads(crs),
                depot=None, no_fly=[], crs=crs)


def _plan(farm: dict, cycle: str, acceleration: float):
    from coverage_planner.core.model import Fleet, MissionSettings
    from coverage_planner.core.parallel import Execution
    from coverage_planner.core.pipeline import mission_bound_of, mission_summary, plan_mission

    t = time.perf_counter()
    res = plan_mission(farm["fields"], farm["obstacles"], farm["roads"], farm["depot"], crs=farm["crs"],
                       settings=MissionSettings(fleet=Fleet(acceleration=acceleration), cycle=cycle),
                       no_fly=farm["no_fly"], execution=Execution(workers=2))
    wall = time.perf_counter() - t
    fleet = res.settings.fleet
    sorties = [s for p in res.plans.values() for s in p.sorties]
    return dict(res=res, wall=wall, summary=mission_summary(res), bound=mission_bound_of(res),
                tank=sum(s.spray_length for s in sorties) / (len(sorties) * fleet.spray_length))


def main() -> None:
    farms = [("sample farm", _sample_farm())]
    if not os.environ.get("CYCLE_QUICK"):
        bay = _bayreuth()
        if bay is None:
            print(f"(Bayreuth skipped: {SHARED / 'graphhopper_osm'} not found)")
        else:
            farms.append(("Bayreuth (162 OSM fields)", bay))
    print(f"\nCYCLE=subarea vs CYCLE=needed (seed 0, defaults, 2 workers; load average {os.getloadavg()[0]:.1f})")
    rows = []
    for name, farm in farms:
        for acc in (0.0, 2.5):
            got = {c: _plan(farm, c, acc) for c in ("subarea", "needed")}
            for c in ("subarea", "needed"):
                g = got[c]
                rows.append((name, acc, c, g, got["subarea"]["wall"]))
    md_table(["farm", "ACCELERATION", "CYCLE", "cycles", "swaps beyond the fewest", "tank use per sortie",
              "car km", "transit share", "mission h", "T* h", "mission / T*", "gap: swaps / car alone / transit / "
              "waiting (min)", "planning s", "planning / subarea's"], rows,
             lambda r: [r[0], f"{r[1]:g}", r[2], str(r[3]["bound"].cycles),
                        str(r[3]["bound"].cycles - r[3]["bound"].min_cycles), f"{r[3]['tank']:.3f}",
                        f"{r[3]['summary']['CAR_DISTANCE_M'] / 1000:.2f}", f"{r[3]['summary']['TRANSIT_SHARE']:.3f}",
                        f"{r[3]['bound'].mission_s / 3600:.3f}", f"{r[3]['bound'].bound_s / 3600:.3f}",
                        f"{r[3]['bound'].ratio:.3f}",
                        " / ".join(f"{v / 60:.0f}" for v in (r[3]["bound"].swaps_s, r[3]["bound"].car_alone_s,
                                                             r[3]["bound"].transit_s, r[3]["bound"].waiting_s)),
                        f"{r[3]['wall']:.1f}", f"{r[3]['wall'] / r[4]:.2f}"])
    print("\n(targets: mission / T* ≤ 1.15 on the sample farm and ≤ 1.2 on Bayreuth, planning ≤ 1.5 × subarea's; "
          f"now load average {os.getloadavg()[0]:.1f})")


if __name__ == "__main__":
    main()
