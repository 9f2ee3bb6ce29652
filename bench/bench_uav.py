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
* the longest sortie (car legs included) against the battery.

Sub-areas: four synthetic ones of about the paper's size (squares / an L / a long rectangle of
80,000-90,000 m2 with an obstacle; the car parked just outside a corner or an edge) and the
sub-areas the partition stage makes of the sample farm (tests/data/sample_farm) with their
car stops.

Run: ``PROJ_DATA=/usr/share/proj .venv/bin/python -m bench.bench_uav`` (or ``make bench BENCH=uav``).
"""

from __future__ import annotations

import statistics
import time
from dataclasses import dataclass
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


def sample_farm_cases(fleet: Fleet) -> tuple[list[Case], str]:
    """The partition stage's sub-areas of the sample farm, with their stops."""
    try:
        from bench.bench_partition import sample_farm
        from coverage_planner.core.partition import partition_farm
    except ImportError as exc:  # the partition stage is not there
        return [], f"sample farm skipped ({exc})"
    area, stops = sample_farm()
    t = time.perf_counter()
    res = partition_farm(area, fleet, stop_candidates=stops, seed=0)
    note = f"sample farm: {len(res.subareas)} sub-areas from partition_farm in {time.perf_counter() - t:.1f} s"
    cases = []
    for sa, stop in zip(res.subareas, res.stops):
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
    return row


def _f(v, fmt: str) -> str:
    return "-" if v is None else format(v, fmt)


def _print(rows: list[dict]) -> None:
    head = ("sub-area", "trails", "spray m", "greedy longest", "greedy inter", "GA s", "solves",
            "GA longest", "GA inter", "MIQP s", "MIQP inter", "cut %", "Eucl-opt inter", "gap %",
            "(DP grid %)", "longest/batt %", "SCIP")
    table = []
    for r in rows:
        if "error" in r:
            table.append((r["name"], r["trails"], f"{r['spray']:,.0f}", _f(r["greedy_longest"], ",.0f"),
                          _f(r["greedy_inter"], ",.0f"), "infeasible: " + r["error"][:70], *[""] * 11))
            continue
        cut = 100.0 * (1 - r["miqp_inter"] / r["ga_inter"]) if r["ga_inter"] > 0 else 0.0
        table.append((
            r["name"], r["trails"], f"{r['spray']:,.0f}", _f(r["greedy_longest"], ",.0f"),
            _f(r["greedy_inter"], ",.0f"), f"{r['ga_s']:.2f}", r["solves"], f"{r['ga_longest']:,.0f}",
            f"{r['ga_inter']:,.0f}", f"{r['miqp_s']:.2f}", f"{r['miqp_inter']:,.0f}", f"{cut:.0f}",
            f"{r['eu_inter']:,.0f}", f"{r['gap_pct']:+.3f}", f"{r['gap_bound_pct']:.2f}",
            f"{r['battery_pct']:.0f}", r["scip"] + ("" if r["check"] else " CHECK FAILED"),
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
        f"shorter (median); every plan passes check_sorties: {all(r['check'] for r in ok)}"
    )


def main() -> None:
    fleet = Fleet()
    cases = synthetic_cases(fleet)
    farm, note = sample_farm_cases(fleet)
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
