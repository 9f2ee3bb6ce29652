"""UAV-PLAN stage benchmark (paper Section VI, Table II).

Per sub-area: its trails, the plain baseline (``greedy_sorties``: nearest neighbour, loops
entered at their first vertex), MVRP-RKGA (``plan_subarea``: GA100, OR-Tools fitness) and the
reduced MIQP (``refine_access_points``: SCIP through cvxpy), with

* GA time (paper: 14-51 s on a 2.7 GHz i5; target <= 2 s) and MIQP time (paper 0.18-13 s;
  target <= 1 s median, <= 3 s max);
* inter-trail flight (between trails, car legs excluded: the paper's Table II figure) after
  each step, and the MIQP's cut of it (paper: 37-66 %);
* the MIQP's gap to the exact optimum of the same squared objective, from the dynamic
  programme over access points every 0.5 m (``exact_access_points``; target <= 1 %), and the
  Euclidean optimum of the inter-trail flight for the same order (what the squared proxy
  leaves on the table);
* the longest sortie (car legs included) against the battery;
* how the MIQP's result was made: the share of its cut that the start (coarse DP + exact
  polish) already gave, what SCIP itself took off the start (m²), SCIP's proven gap, its nodes
  and status, and whether any wall-clock safety cap bound (GA or SCIP; "-" when none did).

Then the whole ``plan_mission`` on the sample farm (plain Python, no QGIS) with the current
``MissionSettings`` defaults and with the proposed UAV settings (``PROPOSED``), stage by stage,
and the proposed run repeated while two other processes keep the CPUs busy: its TRAILS layer
must be identical (the plan may not depend on the machine's load).

Sub-areas: four synthetic ones of about the paper's size (squares / an L / a long rectangle of
80,000-90,000 m2 with an obstacle; the car parked just outside a corner or an edge) and the
sub-areas the partition stage makes of the sample farm (tests/data/sample_farm) with their
car stops.

Run: ``PROJ_DATA=/usr/share/proj .venv/bin/python -m bench.bench_uav`` (or ``make bench BENCH=uav``).
"""

from __future__ import annotations

import hashlib
import json
import multiprocessing as mp
import statistics
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

from shapely.geometry import Point as SPoint
from shapely.geometry import Polygon, box

from bench.bench_car import _table  # the benches' one table printer
from coverage_planner.core.access import exact_access_points, refine_access_points, squared_objective
from coverage_planner.core.assign import plan_subarea
from coverage_planner.core.errors import PlanningError
from coverage_planner.core.model import Fleet, Point, Trail
from coverage_planner.core.sorties import check_sorties, greedy_sorties, split_long_trails
from coverage_planner.core.trails import offset_trails

ROOT = Path(__file__).resolve().parents[1]

#: The UAV-stage settings proposed for MissionSettings (see the module docstring of assign.py).
PROPOSED = dict(uav_population=20, uav_iterations=2, solve_time_limit_ms=2000, miqp_time_limit_s=10.0)

#: Paper Table II (7 sub-areas): GA100 and MIQP time (s) and inter-trail distance (m).
PAPER_GA_S = (34, 51, 26, 14, 43, 15, 17)
PAPER_MIQP_S = (0.28, 0.18, 2, 9.5, 13, 2.6, 1.0)
PAPER_GA_M = (841, 761, 415, 424, 777, 341, 648)
PAPER_MIQP_M = (532, 259, 244, 202, 432, 186, 228)


@dataclass(frozen=True)
class Case:
    name: str
    trails: tuple[Trail, ...]
    takeoff: Point
    landing: Point


def synthetic_cases(fleet: Fleet) -> list[Case]:
    shapes = [
        ("square+box", box(0, 0, 290, 290).difference(box(120, 100, 165, 150)), (-20.0, -20.0)),
        ("L+box", Polygon([(0, 0), (360, 0), (360, 150), (170, 150), (170, 320), (0, 320)]).difference(
            box(60, 60, 100, 100)), (200.0, -20.0)),
        ("square+pond", box(0, 0, 295, 295).difference(SPoint(150, 140).buffer(28, quad_segs=8)), (147.0, -15.0)),
        ("strip+box", box(0, 0, 430, 200).difference(box(250, 70, 290, 120)), (-15.0, 100.0)),
    ]
    out = []
    for name, area, car in shapes:
        trails = split_long_trails(offset_trails(area, fleet.swath_width).trails, fleet)
        out.append(Case(f"{name} {area.area / 1e3:.0f}k m2", trails, car, car))
    return out


def sample_farm_layers() -> tuple[list, list, list, object]:
    """The sample farm's layers as plan_mission takes them (lon/lat, EPSG:4326)."""
    from shapely.geometry import shape

    def load(name: str) -> list[tuple]:
        doc = json.loads((ROOT / "tests" / "data" / "sample_farm" / f"{name}.geojson").read_text(encoding="utf-8"))
        return [(f["properties"].get("fid", i), shape(f["geometry"]), f["properties"])
                for i, f in enumerate(doc["features"])]

    fields = [(fid, g) for fid, g, _ in load("fields")]
    obstacles = [(fid, g) for fid, g, _ in load("obstacles")]
    roads = [(g, p.get("highway")) for _, g, p in load("roads")]
    depot = load("depot")[0][1]
    return fields, obstacles, roads, depot


def _mission(settings_kw: dict):
    from coverage_planner.core.pipeline import MissionSettings, plan_mission

    fields, obstacles, roads, depot = sample_farm_layers()
    t = time.perf_counter()
    res = plan_mission(fields, obstacles, roads, depot, crs="EPSG:4326", settings=MissionSettings(**settings_kw))
    res.timings["wall_s"] = time.perf_counter() - t
    return res


def _trails_digest(res) -> str:
    from coverage_planner.core.pipeline import mission_rows

    rows = mission_rows(res)["TRAILS"]
    return hashlib.sha256(repr([(r.attributes, tuple(r.geometry.coords)) for r in rows]).encode()).hexdigest()[:16]


def sample_farm_cases(res) -> tuple[list[Case], str]:
    """The sub-areas plan_mission's partition made of the sample farm, with their witness stops."""
    part = res.partition
    note = (f"sample farm: {len(part.subareas)} sub-areas from plan_mission's partition "
            f"({res.timings['partition_s']:.1f} s)")
    cases = []
    for sa, stop in zip(part.subareas, part.stops):
        p = (float(stop[0]), float(stop[1]))
        cases.append(Case(f"farm sub-area {sa.subarea_id}", tuple(sa.trails), p, p))
    return cases, note


def _inter(sorties: Sequence) -> float:
    return float(sum(s.inter_trail_length for s in sorties))


def _longest(sorties: Sequence) -> float:
    return max(s.length for s in sorties)


def run_case(case: Case, fleet: Fleet, seed: int = 0) -> dict:
    row: dict = {"name": case.name, "trails": len(case.trails), "spray": sum(t.length for t in case.trails)}
    t = time.perf_counter()
    greedy = greedy_sorties(case.trails, case.takeoff, case.landing, fleet)
    row["greedy_ms"] = (time.perf_counter() - t) * 1e3
    row["greedy_longest"] = _longest(greedy) if greedy else None
    row["greedy_inter"] = _inter(greedy) if greedy else None
    try:
        plan = plan_subarea(case.trails, case.takeoff, case.landing, fleet, seed=seed)
    except PlanningError as exc:
        row["error"] = str(exc)
        return row
    row["ga_s"] = plan.stats["ga_s"]
    row["ga_capped"] = plan.stats["n_time_capped"]
    row["solves"] = plan.stats["n_solves"]
    row["ga_longest"] = plan.stats["longest_sortie_m"]
    row["ga_inter"] = plan.stats["inter_trail_ga_m"]
    refined, rep = refine_access_points(plan, case.trails, fleet)
    row["miqp_s"] = rep.miqp_s
    row["miqp_inter"] = rep.inter_trail_after
    row["miqp_longest"] = _longest(refined.sorties)
    row["accepted"] = rep.accepted
    row["binaries"] = rep.n_binaries
    row["pruned"] = rep.n_pruned
    row["check"] = not check_sorties(refined.sorties, case.trails, fleet)
    # The MIQP's squared objective (of the solver's points, kept or not) against the DP optimum.
    t = time.perf_counter()
    ex = exact_access_points(plan, case.trails, spacing=0.5)
    row["dp_s"] = time.perf_counter() - t
    miqp_obj = sum(r.objective_after for r in rep.sorties)
    row["gap_pct"] = 100.0 * (miqp_obj - ex.value) / ex.value
    row["gap_bound_pct"] = 100.0 * ex.bound / ex.value
    eu = exact_access_points(plan, case.trails, spacing=0.5, objective="euclidean")
    row["eu_inter"] = _inter(eu.plan.sorties)
    row["battery_pct"] = 100.0 * row["miqp_longest"] / fleet.flight_length
    row["scip"] = ",".join(sorted({r.status for r in rep.sorties}))
    row["obj_before"] = sum(squared_objective(s) for s in plan.sorties)
    cut = rep.objective_before - rep.objective_miqp
    row["start_share_pct"] = 100.0 * rep.start_gain / cut if cut > 0 else 100.0
    row["scip_gain"] = rep.miqp_gain
    row["proven_gap_pct"] = 100.0 * max(r.gap for r in rep.sorties)
    row["nodes"] = rep.nodes
    row["miqp_capped"] = sum(r.time_capped for r in rep.sorties)
    return row


def _f(v, fmt: str) -> str:
    return "-" if v is None else format(v, fmt)


def _print(rows: list[dict]) -> None:
    head = ("sub-area", "trails", "spray m", "greedy longest", "greedy inter", "GA s", "solves",
            "GA longest", "GA inter", "MIQP s", "MIQP inter", "cut %", "Eucl-opt inter", "gap %",
            "(DP grid %)", "longest/batt %", "start share %", "SCIP gain m2", "proven gap %", "nodes",
            "capped", "SCIP")
    table = []
    for r in rows:
        if "error" in r:
            table.append((r["name"], r["trails"], f"{r['spray']:,.0f}", _f(r["greedy_longest"], ",.0f"),
                          _f(r["greedy_inter"], ",.0f"), "infeasible: " + r["error"][:70], *[""] * 16))
            continue
        cut = 100.0 * (1 - r["miqp_inter"] / r["ga_inter"]) if r["ga_inter"] > 0 else 0.0
        table.append((
            r["name"], r["trails"], f"{r['spray']:,.0f}", _f(r["greedy_longest"], ",.0f"),
            _f(r["greedy_inter"], ",.0f"), f"{r['ga_s']:.2f}", r["solves"], f"{r['ga_longest']:,.0f}",
            f"{r['ga_inter']:,.0f}", f"{r['miqp_s']:.2f}", f"{r['miqp_inter']:,.0f}", f"{cut:.0f}",
            f"{r['eu_inter']:,.0f}", f"{r['gap_pct']:+.3f}", f"{r['gap_bound_pct']:.2f}",
            f"{r['battery_pct']:.0f}", f"{r['start_share_pct']:.1f}", f"{r['scip_gain']:.1f}",
            f"{r['proven_gap_pct']:.2f}", r["nodes"],
            (f"GA {r['ga_capped']} MIQP {r['miqp_capped']}" if r["ga_capped"] or r["miqp_capped"] else "-"),
            r["scip"] + ("" if r["check"] else " CHECK FAILED"),
        ))
    _table(table, head)


def _paper() -> None:
    print("\nPaper Table II (MVRP-RKGA100 + MIQP, 2.7 GHz i5):")
    rows = []
    for k in range(7):
        cut = 100.0 * (1 - PAPER_MIQP_M[k] / PAPER_GA_M[k])
        rows.append((k + 1, PAPER_GA_S[k], PAPER_MIQP_S[k], PAPER_GA_M[k], PAPER_MIQP_M[k], f"{cut:.0f}"))
    _table(rows, ("sub-area", "GA100 s", "MIQP s", "GA inter m", "MIQP inter m", "cut %"))


def _summary(rows: list[dict]) -> None:
    ok = [r for r in rows if "error" not in r]
    if not ok:
        return
    ga = [r["ga_s"] for r in ok]
    mq = [r["miqp_s"] for r in ok]
    cuts = [100.0 * (1 - r["miqp_inter"] / r["ga_inter"]) for r in ok if r["ga_inter"] > 0]
    gains = [100.0 * (1 - r["ga_longest"] / r["greedy_longest"]) for r in ok if r["greedy_longest"]]
    print(
        f"\nsummary over {len(ok)} sub-areas: GA {statistics.median(ga):.2f} s median / {max(ga):.2f} s max "
        f"(target <= 2 s); MIQP {statistics.median(mq):.2f} s median / {max(mq):.2f} s max (target <= 1 s "
        f"median, <= 3 s max); MIQP cut of inter-trail flight {statistics.median(cuts):.0f} % median "
        f"(paper 37-66 %); MIQP gap to the DP optimum {max(r['gap_pct'] for r in ok):+.3f} % max "
        f"(target <= 1 %); GA longest sortie vs greedy {statistics.median(gains) if gains else 0:.1f} % "
        f"shorter (median); every plan passes check_sorties: {all(r['check'] for r in ok)}; "
        f"share of the MIQP's cut from its start {statistics.median(r['start_share_pct'] for r in ok):.1f} % "
        f"median (SCIP's own gain {sum(r['scip_gain'] for r in ok):.1f} m2 in all); SCIP's proven gap "
        f"{max(r['proven_gap_pct'] for r in ok):.2f} % max; safety caps hit: "
        f"{sum(r['ga_capped'] for r in ok)} GA solves, {sum(r['miqp_capped'] for r in ok)} SCIP solves"
    )


def _burn(stop) -> None:  # noqa: ANN001 - a multiprocessing Event
    x = 0
    while not stop.is_set():
        x += 1


def _mission_table(runs: list[tuple[str, object]]) -> None:
    keys = ("prepare_s", "partition_s", "uav_s", "car_s", "check_s", "total_s")
    rows = []
    for label, res in runs:
        ga = sum(p.stats["ga_s"] for p in res.ga_plans.values())
        mq = sum(r.miqp_s for r in res.refine.values())
        capped = sum(p.stats.get("n_time_capped", 0) for p in res.ga_plans.values())
        capped_m = sum(getattr(r, "time_capped", False) for r in res.refine.values())
        rows.append((label, len(res.partition.subareas), *(f"{res.timings[k]:.2f}" for k in keys), f"{ga:.2f}",
                     f"{mq:.2f}", f"{max(s.length for p in res.plans.values() for s in p.sorties):,.0f}",
                     f"{res.timeline.mission_s / 60:.1f}", f"GA {capped} MIQP {capped_m}", _trails_digest(res)))
    _table(rows, ("run", "sub-areas", *keys, "GA s (sum)", "MIQP s (sum)", "longest sortie m", "mission min",
                  "safety caps hit", "TRAILS digest"))


def main() -> None:
    import cvxpy  # noqa: F401 - imported once here, so that no sub-area's MIQP time includes it

    fleet = Fleet()
    print("whole plan_mission on the sample farm (target: <= 20 s):", flush=True)
    current = _mission({})
    proposed = _mission(PROPOSED)
    stop = mp.Event()
    burners = [mp.Process(target=_burn, args=(stop,)) for _ in range(2)]
    for b in burners:
        b.start()
    try:
        loaded = _mission(PROPOSED)
    finally:
        stop.set()
        for b in burners:
            b.join()
    _mission_table([("MissionSettings() defaults", current), (f"proposed {PROPOSED}", proposed),
                    ("proposed, 2 CPU burners", loaded)])
    same = _trails_digest(proposed) == _trails_digest(loaded)
    print(f"proposed settings, the same plan with and without CPU load: {same}")
    cases = synthetic_cases(fleet)
    farm, note = sample_farm_cases(proposed)
    print(note)
    rows = []
    for c in cases + farm:
        rows.append(run_case(c, fleet))
        print(f"  {c.name}: done", flush=True)
    print()
    _print(rows)
    _summary(rows)
    _paper()


if __name__ == "__main__":
    main()
