"""Car stops (radio over time, battery, paper objective) and the ATSP tour between sub-areas.

Fixtures are built by hand: rectangular sub-areas flown as lanes (boustrophedon, one
zigzag visit per UAV) and ladders of farm tracks. Radio range is re-checked here by dense
sampling with an implementation of the motion independent of core/timeline.py.
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from shapely.geometry import LineString, box

from coverage_planner.core.car import (
    SubAreaStops,
    apply_stops,
    choose_all_stops,
    choose_stops,
    plan_car_tour,
)
from coverage_planner.core.errors import InfeasibleError, RoadError
from coverage_planner.core.model import CarSpec, Fleet, Point, Sortie, Stop, SubArea, UavPlan, Visit
from coverage_planner.core.progress import NullProgress
from coverage_planner.core.roads import build_road_graph

W = 6.5

# ---------------------------------------------------------------------- fixtures (shared with test_timeline)


def lanes(x0: float, y0: float, n: int, height: float, *, up: bool = True) -> list[Point]:
    """A zigzag over ``n`` lanes one swath apart, from (x0 + w/2, y0) upwards first."""
    pts: list[Point] = []
    for j in range(n):
        x = x0 + (j + 0.5) * W
        ys = (y0, y0 + height) if (j % 2 == 0) == up else (y0 + height, y0)
        pts += [(x, ys[0]), (x, ys[1])]
    return pts


def lanes_plan(
    sid: int, x0: float, y0: float, *, n: int = 5, height: float = 200.0, uavs: int = 4,
    at: Point = (0.0, 0.0),
) -> tuple[SubArea, UavPlan]:
    """A sub-area of uavs·n lanes; UAV k flies lanes k·n .. k·n+n-1 as one visit, from ``at``.

    With n odd every UAV enters at the south edge and leaves at the north edge.
    """
    sorties = []
    for u in range(uavs):
        pts = lanes(x0 + u * n * W, y0, n, height)
        v = Visit(100 * sid + u, pts[0], pts[-1], tuple(pts))
        sorties.append(Sortie(sid, u + 1, at, at, (v,)))
    geom = box(x0, y0, x0 + uavs * n * W, y0 + height)
    return SubArea(sid, geom, geom.area, geom.length), UavPlan(sid, tuple(sorties))


def ladder(
    xs: list[float], ys: tuple[float, ...] = (-50.0, 250.0), span: tuple[float, float] = (-1000.0, 1500.0),
    hw: str = "track",
) -> list[tuple[LineString, str]]:
    """Horizontal tracks at ``ys`` joined by vertical tracks at ``xs`` (shared vertices)."""
    xv = sorted({span[0], span[1], *xs})
    roads = [(LineString([(x, y) for x in xv]), hw) for y in ys]
    roads += [(LineString([(x, ys[0]), (x, ys[-1])]), hw) for x in xs]
    return roads


def on_node(graph, xy) -> Point:
    n, _ = graph.snap([xy], parking_only=True)
    return graph.point(int(n[0]))


# ---------------------------------------------------------------------- independent motion


def _along(coords: np.ndarray, s: np.ndarray) -> np.ndarray:
    seg = np.hypot(*np.diff(coords, axis=0).T)
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    s = np.clip(s, 0.0, cum[-1])
    return np.column_stack([np.interp(s, cum, coords[:, 0]), np.interp(s, cum, coords[:, 1])])


def uav_xy(s: Sortie, speed: float, t: np.ndarray) -> np.ndarray:
    xy = np.array([p for p, _ in s.waypoints()], dtype=float)
    return _along(xy, speed * t)


def car_xy(st: SubAreaStops, car_speed: float, t: np.ndarray) -> np.ndarray:
    path = np.asarray(st.drive_coords, dtype=float).reshape(-1, 2)
    if len(path) == 1:
        return np.repeat(path, len(t), axis=0)
    return _along(path, car_speed * np.maximum(t - st.depart_after_s, 0.0))


def dense_worst(st: SubAreaStops, sorties, fleet: Fleet, car: CarSpec, dt: float = 0.25) -> float:
    worst = 0.0
    for s in sorties:
        dur = s.length / fleet.speed
        t = np.append(np.arange(0.0, dur, dt), dur)
        d = np.hypot(*(uav_xy(s, fleet.speed, t) - car_xy(st, car.car_speed, t)).T)
        worst = max(worst, float(d.max()))
    return worst


def objective(plan: UavPlan, tp: Point, lp: Point) -> float:
    return sum(math.dist(tp, s.visits[0].entry) ** 2 + math.dist(lp, s.visits[-1].exit) ** 2
               for s in plan.sorties)


def assert_stops_hold(graph, plan, st, fleet, car):
    """Radio (dense), battery (exact rule), timing and road-node checks for chosen stops."""
    assert graph.parking[st.takeoff.node] and graph.parking[st.landing.node]
    assert graph.point(st.takeoff.node) == st.takeoff.point
    assert graph.point(st.landing.node) == st.landing.point
    assert st.drive_coords[0] == st.takeoff.point and st.drive_coords[-1] == st.landing.point
    new = apply_stops(plan, st)
    for s in new.sorties:
        assert s.takeoff == st.takeoff.point and s.landing == st.landing.point
        assert fleet.sortie_violations(s.spray_length, s.length) == []
    durations = [s.length / fleet.speed for s in new.sorties]
    assert st.depart_after_s >= 0.0
    assert st.depart_after_s + st.drive_m / car.car_speed <= min(durations) + 1e-9
    dense = dense_worst(st, new.sorties, fleet, car)
    assert dense <= fleet.comm_radius + 1e-6
    assert dense <= st.worst_separation_m + 1e-6  # the exact maximum is never below a sample
    assert st.worst_separation_m - dense < 0.25 * (fleet.speed + car.car_speed)
    assert st.objective == pytest.approx(objective(plan, st.takeoff.point, st.landing.point))
    return new


FLEET = Fleet(acceleration=0.0)  # the paper's constant speed: the dense check samples it
CAR = CarSpec()


# ---------------------------------------------------------------------- stops


def test_stops_hold_and_beat_the_witness():
    g = build_road_graph(ladder([-300.0, 430.0, 1200.0]))
    w = on_node(g, (65.0, -50.0))
    _, plan = lanes_plan(1, 0.0, 0.0, at=w)
    st = choose_stops(g, plan, FLEET, CAR)
    assert_stops_hold(g, plan, st, FLEET, CAR)
    assert st.witness_objective == pytest.approx(objective(plan, w, w))
    assert st.objective <= st.witness_objective
    # Entries are on the south edge, exits on the north edge: the car moves across.
    assert st.takeoff.point[1] == -50.0 and st.landing.point[1] == 250.0
    assert not st.from_witness
    # Better than ANY stop where the car stays parked throughout.
    parked = min(objective(plan, g.point(n), g.point(n)) for n in np.flatnonzero(g.parking))
    assert st.objective < parked
    # The drive is a shortest road path (the band does not cut it here).
    assert st.drive_m == pytest.approx(g.path(st.takeoff.node, st.landing.node).length)


def _brute_feasible(g, plan, tn, ln, fleet, car, deps=40):
    """Exact battery rule, timing, and dense radio over a grid of departure times."""
    tp, lp = g.point(tn), g.point(ln)
    sorties = [Sortie(s.subarea_id, s.uav, tp, lp, s.visits) for s in plan.sorties]
    if any(fleet.sortie_violations(s.spray_length, s.length) for s in sorties):
        return False
    path = g.path(tn, ln)
    drive_s = path.length / car.car_speed
    slack = min(s.length for s in sorties) / fleet.speed - drive_s
    if slack < 0:
        return False
    for dep in np.linspace(0.0, slack, deps):
        st = SubAreaStops(plan.subarea_id, Stop(0, "takeoff", tp, tn), Stop(0, "landing", lp, ln), float(dep),
                          path.length, path.coords, 0.0, 0.0, 0.0, False, 0, 0, 0.0)
        if dense_worst(st, sorties, fleet, car, dt=0.5) <= fleet.comm_radius:
            return True
    return False


def test_no_better_feasible_pair_exists_brute_force():
    fleet = Fleet(comm_radius=300.0, acceleration=0.0)
    g = build_road_graph(ladder([-200.0, 330.0], span=(-400.0, 700.0)), max_spacing=60.0)
    w = on_node(g, (65.0, -50.0))
    _, plan = lanes_plan(1, 0.0, 0.0, at=w)
    st = choose_stops(g, plan, fleet, CAR)
    assert_stops_hold(g, plan, st, fleet, CAR)
    nodes = np.flatnonzero(g.parking)
    better = [(t, lnode) for t in nodes for lnode in nodes
              if objective(plan, g.point(t), g.point(lnode)) < st.objective - 1e-6]
    assert better, "the fixture should leave pairs with a lower objective to rule out"
    for t, lnode in better:
        assert not _brute_feasible(g, plan, int(t), int(lnode), fleet, CAR), (g.point(t), g.point(lnode))


def test_battery_binds_the_choice():
    # UAVs 1-3 fly short lanes in the west; UAV 4 nearly a full battery in the east, ending
    # far north. The objective alone would put both stops west, which breaks UAV 4's battery.
    fleet = Fleet(comm_radius=3000.0, acceleration=0.0)
    g = build_road_graph([(LineString([(-500.0, -50.0), (2000.0, -50.0)]), "track")])
    sorties = []
    for u in range(3):
        pts = lanes(u * 3 * W, 0.0, 3, 100.0)
        sorties.append(Sortie(1, u + 1, (0.0, -50.0), (0.0, -50.0), (Visit(u, pts[0], pts[-1], tuple(pts)),)))
    long_pts = lanes(780.0, 0.0, 17, 200.0)  # 3,504 m of spray
    far = ((800.0, 900.0), (800.0, 950.0))
    sorties.append(Sortie(1, 4, (800.0, -50.0), (800.0, -50.0), (
        Visit(10, long_pts[0], long_pts[-1], tuple(long_pts)), Visit(11, far[0], far[1], far))))
    plan = UavPlan(1, tuple(sorties))
    st = choose_stops(g, plan, fleet, CAR, witness=(800.0, -50.0))
    new = assert_stops_hold(g, plan, st, fleet, CAR)
    park = np.flatnonzero(g.parking)
    t_best = min(park, key=lambda n: sum(math.dist(g.point(n), s.visits[0].entry) ** 2 for s in sorties))
    l_best = min(park, key=lambda n: sum(math.dist(g.point(n), s.visits[-1].exit) ** 2 for s in sorties))
    s4 = Sortie(1, 4, g.point(t_best), g.point(l_best), sorties[3].visits)
    assert fleet.sortie_violations(s4.spray_length, s4.length), "the unconstrained optimum must break UAV 4"
    assert st.objective > objective(plan, g.point(t_best), g.point(l_best))
    assert new.sorties[3].length <= fleet.flight_length + 1e-6


def test_witness_kept_when_nothing_else_is_checked():
    g = build_road_graph(ladder([-300.0, 430.0]))
    w = on_node(g, (65.0, -50.0))
    _, plan = lanes_plan(1, 0.0, 0.0, at=w)
    st = choose_stops(g, plan, FLEET, CAR, max_checks=1)
    assert st.from_witness and st.takeoff.point == w and st.landing.point == w
    assert st.drive_m == 0.0 and st.objective == pytest.approx(st.witness_objective)
    assert_stops_hold(g, plan, st, FLEET, CAR)


def test_no_road_in_radio_range():
    g = build_road_graph([(LineString([(-500.0, -700.0), (700.0, -700.0)]), "track")])
    _, plan = lanes_plan(7, 0.0, 0.0, at=(65.0, -700.0))
    msg = r"sub-area 7: the nearest road the car may park on is 700 m .* 500 m radio"
    with pytest.raises(RoadError, match=msg):
        choose_stops(g, plan, FLEET, CAR, witness=None)


def test_road_in_range_but_no_stop_keeps_radio():
    fleet = Fleet(comm_radius=200.0, acceleration=0.0)
    g = build_road_graph([(LineString([(-500.0, -150.0), (700.0, -150.0)]), "track")])
    _, plan = lanes_plan(3, 0.0, 0.0, at=(65.0, -150.0))
    msg = (r"sub-area 3: no road stops keep every UAV within the 200 m radio range"
           r".*nearest 150 m away.*leaves a UAV 3\d\d m from the car")
    with pytest.raises(RoadError, match=msg):
        choose_stops(g, plan, fleet, CAR)


def test_tank_overflow_is_not_a_road_problem():
    g = build_road_graph(ladder([0.0]))
    pts = lanes(0.0, 0.0, 19, 200.0)  # 19 lanes of 200 m: more than one tank
    plan = UavPlan(2, (Sortie(2, 1, (0.0, -50.0), (0.0, -50.0), (Visit(1, pts[0], pts[-1], tuple(pts)),)),))
    msg = "sub-area 2, UAV 1: the sortie sprays 3,917 m but one tank sprays 3,600 m"
    with pytest.raises(InfeasibleError, match=msg):
        choose_stops(g, plan, FLEET, CAR)


def test_all_stops_name_the_unreachable_subareas():
    roads = ladder([-300.0, 430.0], span=(-1000.0, 1000.0))
    roads.append((LineString([(3000.0, -50.0), (3500.0, -50.0)]), "track"))  # the depot's piece
    g = build_road_graph(roads)
    plans = [lanes_plan(i, 300.0 * i, 0.0, at=on_node(g, (300.0 * i + 65, -50.0)))[1] for i in (1, 2)]
    with pytest.raises(RoadError, match=r"cannot reach every sub-area.*sub-area 1: .*sub-area 2: .*0\.5 km"):
        choose_all_stops(g, plans, FLEET, CAR, depot=(3200.0, -40.0))
    ok = choose_all_stops(g, plans, FLEET, CAR, depot=(-900.0, -40.0))
    assert sorted(ok) == [1, 2]


def test_apply_stops_replaces_only_the_car_legs():
    g = build_road_graph(ladder([-300.0, 430.0]))
    _, plan = lanes_plan(1, 0.0, 0.0, at=on_node(g, (65.0, -50.0)))
    st = choose_stops(g, plan, FLEET, CAR)
    new = apply_stops(plan, st)
    assert [s.visits for s in new.sorties] == [s.visits for s in plan.sorties]
    assert [s.uav for s in new.sorties] == [s.uav for s in plan.sorties]
    assert new.stats["car_drive_m"] == pytest.approx(st.drive_m)
    with pytest.raises(ValueError):
        apply_stops(UavPlan(9, plan.sorties), st)


def test_stop_choice_is_deterministic():
    g = build_road_graph(ladder([-300.0, 430.0, 1200.0]))
    _, plan = lanes_plan(1, 0.0, 0.0, at=on_node(g, (65.0, -50.0)))
    a = choose_stops(g, plan, FLEET, CAR)
    b = choose_stops(g, plan, FLEET, CAR)
    def key(s):
        return (s.takeoff, s.landing, s.depart_after_s, s.drive_coords)

    assert key(a) == key(b)


# ---------------------------------------------------------------------- the tour


def grid_graph(step: float = 200.0, n: int = 6):
    xs = [i * step for i in range(n)]
    roads = [(LineString([(x, y) for x in xs]), "track") for y in xs]
    roads += [(LineString([(x, y) for y in xs]), "track") for x in xs]
    return build_road_graph(roads, max_spacing=50.0)


def fake_stops(g, sid: int, tn: int, ln: int) -> SubAreaStops:
    p = g.path(tn, ln)
    return SubAreaStops(sid, Stop(sid, "takeoff", g.point(tn), tn), Stop(sid, "landing", g.point(ln), ln),
                        0.0, p.length, p.coords, 0.0, 0.0, 0.0, False, 0, 0, 0.0)


def random_stops(g, n: int, seed: int) -> list[SubAreaStops]:
    rng = np.random.default_rng(seed)
    nodes = rng.choice(g.n_nodes, size=(n, 2), replace=False)
    return [fake_stops(g, 10 + i, int(a), int(b)) for i, (a, b) in enumerate(nodes)]


def test_tour_visits_every_subarea_once_from_and_back_to_the_depot():
    g = grid_graph()
    stops = random_stops(g, 12, seed=5)
    depot = (-30.0, 10.0)
    tour = plan_car_tour(g, stops, depot)
    assert sorted(tour.order) == sorted(s.subarea_id for s in stops)
    assert len(tour.legs) == len(stops) + 1
    by_id = {s.subarea_id: s for s in stops}
    assert tour.depot_point == (0.0, 0.0) and tour.depot_snap_m == pytest.approx(math.hypot(30, 10))
    ends = [tour.depot_point] + [by_id[i].takeoff.point for i in tour.order]
    starts = [tour.depot_point] + [by_id[i].landing.point for i in tour.order]
    for k, leg in enumerate(tour.legs):
        assert leg.coords[0] == starts[k] and leg.coords[-1] == ends[(k + 1) % len(ends)]
        assert leg.from_subarea == (None if k == 0 else tour.order[k - 1])
        assert leg.to_subarea == (None if k == len(stops) else tour.order[k])
        drawn = sum(math.dist(p, q) for p, q in zip(leg.coords[:-1], leg.coords[1:]))
        assert drawn == pytest.approx(leg.length)
    assert tour.between_m == pytest.approx(sum(leg.length for leg in tour.legs))
    assert tour.within_m == pytest.approx(sum(s.drive_m for s in stops))


@pytest.mark.parametrize("n,seed", [(2, 0), (3, 1), (4, 2), (5, 3), (6, 4), (7, 5), (7, 6), (6, 7)])
def test_tour_equals_brute_force(n, seed):
    g = grid_graph()
    stops = random_stops(g, n, seed)
    depot = g.point(int(np.random.default_rng(seed + 100).integers(g.n_nodes)))
    tour = plan_car_tour(g, stops, depot)
    # Costs, independently: whole metres rounded up of road distances.
    d0 = g.dijkstra([tour.depot_node])[0][0]
    cost = np.zeros((n + 1, n + 1), dtype=np.int64)
    for j, s in enumerate(stops):
        cost[0, j + 1] = math.ceil(d0[s.takeoff.node])
        dl = g.dijkstra([s.landing.node])[0][0]
        cost[j + 1, 0] = math.ceil(dl[tour.depot_node])
        for k, s2 in enumerate(stops):
            if k != j:
                cost[j + 1, k + 1] = math.ceil(dl[s2.takeoff.node])
    assert np.array_equal(tour.cost, cost)
    best = min(
        sum(cost[a, b] for a, b in zip((0, *p), (*p, 0))) for p in itertools.permutations(range(1, n + 1))
    )
    idx = {s.subarea_id: k + 1 for k, s in enumerate(stops)}
    seq = [idx[i] for i in tour.order]
    got = sum(cost[a, b] for a, b in zip((0, *seq), (*seq, 0)))
    assert got == best
    assert tour.between_m == pytest.approx(sum(leg.length for leg in tour.legs))
    assert abs(tour.between_m - got) <= n + 1  # ceil adds less than 1 m per leg


def test_tour_is_deterministic_and_asymmetric():
    g = grid_graph()
    stops = random_stops(g, 20, seed=11)
    a = plan_car_tour(g, stops, (0.0, 0.0))
    b = plan_car_tour(g, stops, (0.0, 0.0))
    assert a.order == b.order and a.between_m == b.between_m
    assert not np.array_equal(a.cost, a.cost.T)


def test_tour_refuses_an_unreachable_subarea():
    roads = [
        (LineString([(0.0, 0.0), (500.0, 0.0)]), "track"),
        (LineString([(900.0, 0.0), (950.0, 0.0)]), "track"),
    ]
    g = build_road_graph(roads)
    near = [int(i) for i in np.flatnonzero(g.xy[:, 0] <= 500.0)]
    far = [int(i) for i in np.flatnonzero(g.xy[:, 0] >= 900.0)]
    s_ok = fake_stops(g, 1, near[0], near[3])
    with pytest.raises(RoadError, match="cannot reach sub-area 2 from the depot"):
        plan_car_tour(g, [s_ok, fake_stops(g, 2, far[0], far[-1])], (0.0, 0.0))


def test_single_subarea_tour():
    g = grid_graph()
    st = fake_stops(g, 4, 7, 20)
    tour = plan_car_tour(g, [st], (0.0, 0.0))
    assert tour.order == (4,) and tour.status == "trivial"
    there, back = g.path(tour.depot_node, 7), g.path(20, tour.depot_node)
    assert tour.between_m == pytest.approx(there.length + back.length)


class _CancelAfter(NullProgress):
    """A progress whose user presses Cancel after ``n`` questions."""

    def __init__(self, n: int) -> None:
        super().__init__()
        self.n = n
        self.asked = 0

    def canceled(self) -> bool:
        self.asked += 1
        return self.asked > self.n


def test_cancel_is_honoured():
    from coverage_planner.core.errors import Canceled

    g = build_road_graph(ladder([-300.0, 430.0, 1200.0]))
    plans = [lanes_plan(i, 300.0 * i, 0.0, at=on_node(g, (300.0 * i + 65, -50.0)))[1] for i in (1, 2, 3)]
    with pytest.raises(Canceled):
        choose_all_stops(g, plans, FLEET, CAR, depot=(-900.0, -50.0), progress=_CancelAfter(1))
    stops = choose_all_stops(g, plans, FLEET, CAR, depot=(-900.0, -50.0))
    with pytest.raises(Canceled):
        plan_car_tour(g, list(stops.values()), (-900.0, -50.0), progress=_CancelAfter(0))
    with pytest.raises(Canceled):
        build_road_graph(ladder([0.0]), progress=_CancelAfter(0))


def test_radio_margin_tightens_the_range():
    g = build_road_graph(ladder([-300.0, 430.0, 1200.0]))
    _, plan = lanes_plan(1, 0.0, 0.0, at=on_node(g, (65.0, -50.0)))
    loose = choose_stops(g, plan, FLEET, CAR)
    tight = choose_stops(g, plan, FLEET, CAR, radio_margin=100.0)
    assert loose.worst_separation_m > 400.0  # the free choice uses more than 400 m
    assert tight.worst_separation_m <= 400.0 + 1e-6
    assert_stops_hold(g, plan, tight, Fleet(comm_radius=400.0, acceleration=0.0), CAR)
    assert tight.objective >= loose.objective
    from coverage_planner.core.errors import InputError

    with pytest.raises(InputError, match="radio_margin"):
        choose_stops(g, plan, FLEET, CAR, radio_margin=500.0)


def test_off_road_witness_is_snapped_with_a_warning():
    from coverage_planner.core.progress import NullProgress

    g = build_road_graph(ladder([-300.0, 430.0]))
    _, plan = lanes_plan(5, 0.0, 0.0, at=(65.0, -30.0))
    prog = NullProgress()
    st = choose_stops(g, plan, FLEET, CAR, progress=prog)
    assert len(prog.warnings) == 1
    assert prog.warnings[0].startswith("sub-area 5: the partition's car stop is 20 m")
    snapped = on_node(g, (65.0, -30.0))
    assert st.witness_objective == pytest.approx(objective(plan, snapped, snapped))
    assert_stops_hold(g, plan, st, FLEET, CAR)
