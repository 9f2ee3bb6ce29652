"""Resume and replan (issue 15) on the sample farm, in the core (no QGIS).

The sample farm is planned as `make demo` plans it (default settings, seed 0, its NO_FLY layer), then
interrupted in four ways; for each, the rest is replanned (``replan_mission``: the car starts at the
landing stop of the last completed sortie) and the same ground is planned from scratch
(``plan_mission`` with the ground left as FIELDS, the car from and back to the depot). The table gives
both planning times and both mission times, and the whole farm planned again (what the crew could do
before) for scale.

Run: ``make bench BENCH=replan`` (a few minutes: nine plans at the default GA sizes).
"""

from __future__ import annotations

import json
import os
import time
from pathlib import Path

from shapely.geometry import box, shape

ROOT = Path(__file__).resolve().parents[1]
FARM = ROOT / "tests" / "data" / "sample_farm"


def _load(name: str):
    feats = json.loads((FARM / f"{name}.geojson").read_text(encoding="utf-8"))["features"]
    return feats


def farm_inputs():
    fields = [(f["properties"].get("fid", i + 1), shape(f["geometry"])) for i, f in enumerate(_load("fields"))]
    obstacles = [(f["properties"].get("fid", i + 1), shape(f["geometry"])) for i, f in enumerate(_load("obstacles"))]
    no_fly = [(f["properties"].get("fid", i + 1), shape(f["geometry"])) for i, f in enumerate(_load("nofly"))]
    roads = [(shape(f["geometry"]), f["properties"].get("highway")) for f in _load("roads")]
    depot = shape(_load("depot")[0]["geometry"])
    return fields, obstacles, roads, depot, no_fly


def prior_of(rows):
    from coverage_planner.core.replan import PlanSortieIn, PlanTrailIn, PriorPlan

    return PriorPlan(
        tuple(PlanSortieIn(i, r.attributes["subarea_id"], r.attributes["uav"], r.attributes["end_s"],
                           r.attributes["spray_m"], r.geometry) for i, r in enumerate(rows["UAV_PATHS"])),
        tuple(PlanTrailIn(i, r.attributes["trail_id"], r.attributes["subarea_id"], r.attributes["uav"],
                          r.attributes["length_m"], r.geometry) for i, r in enumerate(rows["TRAILS"])))


def west_half(res, sid):
    """The western half of sub-area ``sid`` (local frame) in the input CRS: an as-applied polygon that
    cuts its trails in half."""
    sa = next(s for s in res.partition.subareas if s.subarea_id == sid)
    x0, y0, x1, y1 = sa.geometry.bounds
    return res.farm.frame.to_input(box(x0 - 20, y0 - 20, sa.geometry.centroid.x, y1 + 20))


def main() -> None:
    from coverage_planner.core.model import Fleet, MissionSettings
    from coverage_planner.core.pipeline import mission_rows, plan_mission
    from coverage_planner.core.replan import replan_mission

    fields, obstacles, roads, depot, no_fly = farm_inputs()
    settings = MissionSettings()
    t = time.perf_counter()
    full = plan_mission(fields, obstacles, roads, depot, crs="EPSG:4326", settings=settings, no_fly=no_fly)
    full_s = time.perf_counter() - t
    rows = mission_rows(full)
    plan = prior_of(rows)
    order = list(full.tour.order)
    n_sorties = sum(len(p.sorties) for p in full.plans.values())
    print(f"\nthe whole sample farm (seed 0, default settings, NO_FLY): {len(order)} sub-areas, {n_sorties} sorties, "
          f"mission {full.timeline.mission_s / 3600:.2f} h, planned in {full_s:.1f} s")

    def ids(k):
        return ",".join(map(str, order[:k]))

    k3 = MissionSettings(fleet=Fleet(num_uavs=3))
    cases = [
        ("first 3 sub-areas done", ids(3), (), settings),
        ("first 6 sub-areas done", ids(6), (), settings),
        ("first 3 done, a UAV down (K 4 → 3)", ids(3), (), k3),
        ("first 3 done, the 4th half SPRAYED", ids(3), [(1, west_half(full, order[3]))], settings),
        ("first 3 done, and UAVs 1-2 of the 4th", ids(3) + f",{order[3]}:1,{order[3]}:2", (), settings),
    ]
    out = []
    for name, completed, sprayed, s in cases:
        t = time.perf_counter()
        rep = replan_mission(fields, obstacles, roads, depot, plan=plan, completed=completed, sprayed=sprayed,
                             crs="EPSG:4326", settings=s, no_fly=no_fly)
        re_s = time.perf_counter() - t
        frame = rep.mission.farm.frame
        left = [(fa.fid, frame.to_input(fa.sprayable)) for fa in rep.ground.farm.fields if not fa.sprayable.is_empty]
        t = time.perf_counter()
        fresh = plan_mission(left, obstacles, roads, depot, crs="EPSG:4326", settings=s, no_fly=no_fly)
        fresh_s = time.perf_counter() - t
        m = rep.mission
        out.append((name, rep, re_s, fresh, fresh_s, m))
        print(f"  {name}: replanned in {re_s:.1f} s, fresh plan in {fresh_s:.1f} s", flush=True)

    print("\nreplanremaining vs a fresh plan of the same ground (planmission with the ground left as FIELDS; "
          "the car from and back to the depot)")
    head = ("case", "left ha", "slivers m²", "twice m²", "replan s", "fresh s", "whole farm s",
            "prepare s re/fresh", "UAVs s re/fresh", "sub-areas re/fresh", "sorties re/fresh", "mission h re",
            "mission h fresh", "Δ mission min", "coverage re")
    print(" | ".join(head))
    print(" | ".join("---" for _ in head))
    for name, rep, re_s, fresh, fresh_s, m in out:
        g = rep.ground
        print(" | ".join([
            name, f"{g.left_m2 / 10000:.2f}", f"{g.sliver_m2:,.0f}", f"{rep.twice_m2:,.0f}", f"{re_s:.1f}",
            f"{fresh_s:.1f}", f"{full_s:.1f}",
            f"{m.timings['prepare_s']:.1f}/{fresh.timings['prepare_s']:.1f}",
            f"{m.timings['uav_s']:.1f}/{fresh.timings['uav_s']:.1f}",
            f"{len(m.partition.subareas)}/{len(fresh.partition.subareas)}",
            f"{sum(len(p.sorties) for p in m.plans.values())}/{sum(len(p.sorties) for p in fresh.plans.values())}",
            f"{m.timeline.mission_s / 3600:.2f}", f"{fresh.timeline.mission_s / 3600:.2f}",
            f"{(m.timeline.mission_s - fresh.timeline.mission_s) / 60:+.1f}", f"{m.check.coverage:.4f}"]))
    print("replan s: replan_mission (reading the plan, the ground left, then partition, sorties, car, checker); "
          "fresh s: plan_mission of the same ground; whole farm s: the farm planned again from scratch; prepare s: "
          "the farm, the roads and (replan) the ground left; UAVs s: the sub-areas' sorties (seeded by sub-area id, "
          "so the two plans' GA runs differ).")
    print(f"load average at the end: {', '.join(f'{v:.1f}' for v in os.getloadavg())} (others share these cores: "
          "times are wall times)")


if __name__ == "__main__":
    main()
