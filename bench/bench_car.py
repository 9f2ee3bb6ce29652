"""CAR stage benchmark on the real OSM extract north of Bayreuth.

1. Road graph: read time (GDAL OSM driver), build time and size.
2. Stop choice: synthetic sub-areas (4 UAVs x 5 lanes x 200 m, the lanes' south edge 40 m
   north of a parking node of the largest road piece) placed at random on the real graph.
3. ATSP: OR-Tools tour time and length vs sub-area count (7, 20, 50), with the
   brute-force optimum for 7 and a nearest-neighbour tour for scale.

Run: ``make bench BENCH=car`` (or ``.venv/bin/python -m bench car``).
"""

from __future__ import annotations

import itertools
import math
import statistics
import time
from typing import Sequence

import numpy as np

from coverage_planner.core.car import apply_stops, choose_all_stops, choose_stops, plan_car_tour
from coverage_planner.core.errors import PlanningError
from coverage_planner.core.model import CarSpec, Fleet, Sortie, SubArea, UavPlan, Visit
from coverage_planner.core.roads import build_road_graph
from coverage_planner.core.timeline import mission_timeline

CRS = "EPSG:32632"
SEED = 7
W = 6.5


def _lanes_plan(sid: int, x0: float, y0: float, at: tuple[float, float], n: int = 5, height: float = 200.0,
                uavs: int = 4) -> tuple[SubArea, UavPlan]:
    from shapely.geometry import box

    sorties = []
    for u in range(uavs):
        pts = []
        for j in range(n):
            x = x0 + (u * n + j + 0.5) * W
            ys = (y0, y0 + height) if j % 2 == 0 else (y0 + height, y0)
            pts += [(x, ys[0]), (x, ys[1])]
        sorties.append(Sortie(sid, u + 1, at, at, (Visit(100 * sid + u, pts[0], pts[-1], tuple(pts)),)))
    geom = box(x0, y0, x0 + uavs * n * W, y0 + height)
    return SubArea(sid, geom, geom.area, geom.length), UavPlan(sid, tuple(sorties))


def _table(rows: list[tuple], head: tuple[str, ...]) -> None:
    cells = [tuple(str(c) for c in r) for r in [head, *rows]]
    widths = [max(len(r[i]) for r in cells) for i in range(len(head))]
    for k, r in enumerate(cells):
        print("  ".join(c.rjust(w) for c, w in zip(r, widths)))
        if k == 0:
            print("  ".join("-" * w for w in widths))


def _tour_cost(cost: np.ndarray, seq: Sequence[int]) -> int:
    """Cost of depot -> seq -> depot."""
    return int(sum(cost[a, b] for a, b in zip((0, *seq), (*seq, 0))))


def _nearest_neighbour_length(cost: np.ndarray) -> int:
    n = cost.shape[0]
    left = set(range(1, n))
    cur, total = 0, 0
    while left:
        nxt = min(left, key=lambda j: (cost[cur, j], j))
        total += int(cost[cur, nxt])
        left.remove(nxt)
        cur = nxt
    return total + int(cost[cur, 0])


def main() -> None:
    try:
        from tests.datasets import bayreuth_roads
        t = time.perf_counter()
        roads = bayreuth_roads(CRS)
        read_s = time.perf_counter() - t
    except BaseException as e:  # pytest.skip when ../shared is absent
        print(f"bench car skipped: {e}")
        return

    # 1. Road graph.
    print("Road graph, north-bayreuth.osm.gz (graphhopper test data, OSM 2014; ODbL)")
    rows = []
    graph = None
    variants = (("shared vertices (default)", {}), ("+ geometric crossings", {"node_at_crossings": True}))
    for label, kw in variants:
        times = []
        for _ in range(3):
            t = time.perf_counter()
            g = build_road_graph(roads, **kw)
            times.append(time.perf_counter() - t)
        st = g.stats
        rows.append((label, st.lines_in, st.lines_drivable, f"{sum(ln.length for ln, _ in roads) / 1000:.0f}",
                     f"{st.length_m / 1000:.1f}", st.nodes, st.edges, st.parking_nodes, st.components,
                     f"{100 * st.largest_share:.1f}", st.crossings_added, f"{1000 * min(times):.0f}"))
        graph = graph or g
    print(f"(reading the file with GDAL: {read_s:.2f} s)")
    _table(rows, ("noding", "lines", "drivable", "all km", "drivable km", "nodes", "edges", "parking",
                  "pieces", "largest %", "crossings", "build ms"))
    assert graph is not None
    rng = np.random.default_rng(SEED)
    t = time.perf_counter()
    src = rng.choice(np.flatnonzero(graph.component == graph.largest_component), size=8, replace=False)
    graph.dijkstra(src)
    print(f"dijkstra from 8 sources over the whole graph: {1000 * (time.perf_counter() - t):.0f} ms")

    # 2. Stop choice on synthetic sub-areas.
    fleet, car = Fleet(), CarSpec()
    cand = np.flatnonzero(graph.parking & (graph.component == graph.largest_component))
    picks = rng.choice(cand, size=400, replace=False)
    chosen: list[int] = []
    for p in picks:  # spread out: at least 600 m apart
        if all(math.dist(graph.point(int(p)), graph.point(q)) > 600 for q in chosen):
            chosen.append(int(p))
        if len(chosen) == 50:
            break
    plans, subs, stops, times, fails = [], [], {}, [], []
    for k, node in enumerate(chosen):
        x, y = graph.point(node)
        sa, plan = _lanes_plan(k + 1, x - 65.0, y + 40.0, at=(x, y))
        t = time.perf_counter()
        try:
            stops[plan.subarea_id] = choose_stops(graph, plan, fleet, car, component=graph.largest_component)
        except PlanningError as e:
            fails.append(str(e))
            continue
        times.append(time.perf_counter() - t)
        plans.append(plan)
        subs.append(sa)
    ss = list(stops.values())
    moved = sum(s.takeoff.node != s.landing.node for s in ss)
    gain = [1 - s.objective / s.witness_objective for s in ss if s.witness_objective > 0]
    print(f"\nStop choice: {len(chosen)} synthetic sub-areas (4 UAVs x 5 lanes x 200 m), K={fleet.num_uavs}, "
          f"R={fleet.comm_radius:g} m")
    _table([(
        len(ss), len(fails), f"{1000 * statistics.median(times):.0f}", f"{1000 * max(times):.0f}",
        f"{statistics.median(s.candidates for s in ss):.0f}",
        f"{statistics.median(s.pairs_checked for s in ss):.0f}",
        max(s.pairs_checked for s in ss), moved, sum(s.from_witness for s in ss),
        f"{100 * statistics.median(gain):.0f}", f"{max(s.worst_separation_m for s in ss):.0f}",
    )], ("planned", "failed", "median ms", "max ms", "candidates", "pairs checked", "max pairs", "T != L",
         "witness kept", "objective gain %", "worst UAV-car m"))
    for msg in fails[:3]:
        print("  failed:", msg[:160])
    t = time.perf_counter()
    choose_all_stops(graph, plans[:20], fleet, car, depot=graph.point(chosen[0]))
    print(f"choose_all_stops for 20 sub-areas: {time.perf_counter() - t:.2f} s")

    # 3. ATSP.
    print("\nCar tour (OR-Tools routing, guided local search, solution limit 20n+100)")
    rows = []
    depot = graph.point(chosen[0])
    tl, tl_s = None, 0.0
    for n in (7, 20, 50):
        sel = ss[:n]
        if len(sel) < n:
            rows.append((n, "-", "-", "-", "-", "-", "-", "not enough sub-areas"))
            continue
        t = time.perf_counter()
        tour = plan_car_tour(graph, sel, depot)
        solve_s = time.perf_counter() - t
        index = {s.subarea_id: k + 1 for k, s in enumerate(sel)}
        got = _tour_cost(tour.cost, [index[i] for i in tour.order])
        brute = "-"
        if n <= 8:
            best = min(_tour_cost(tour.cost, p) for p in itertools.permutations(range(1, n + 1)))
            brute = f"{best / 1000:.2f}"
        nn = _nearest_neighbour_length(tour.cost)
        rows.append((n, f"{solve_s:.2f}", f"{got / 1000:.2f}", brute, f"{nn / 1000:.2f}",
                     f"{tour.within_m / 1000:.2f}", tour.status, ""))
        if n == 20:
            rebuilt = {p.subarea_id: apply_stops(p, stops[p.subarea_id]) for p in plans
                       if p.subarea_id in {s.subarea_id for s in sel}}
            t = time.perf_counter()
            tl = mission_timeline(tour, stops, rebuilt, fleet, car,
                                  area_m2=sum(s.area for s in subs if s.subarea_id in rebuilt))
            tl_s = time.perf_counter() - t
    _table(rows, ("sub-areas", "time s", "tour km", "brute-force km", "nearest-nbr km", "within km", "status",
                  "note"))
    if tl is not None:
        print(f"\nTimeline, 20 sub-areas: {tl_s * 1000:.0f} ms; mission {tl.mission_s / 3600:.2f} h, "
              f"lower bound {tl.lower_bound_s / 3600:.2f} h; car {tl.car_distance_m / 1000:.1f} km; "
              f"worst UAV-car {max(r.worst_m for r in tl.radio):.0f} m; radio ok {tl.radio_ok}; "
              f"battery violations {len(tl.battery)}")


if __name__ == "__main__":
    main()
