"""core/stages.py without QGIS: each stage's rows, the round trip through layers, and the rules."""

from __future__ import annotations

import math

import numpy as np
import pytest
from shapely.geometry import LineString, Point, Polygon

from coverage_planner.core import stages
from coverage_planner.core.errors import GeometryError, InfeasibleError, InputError, RoadError
from coverage_planner.core.geometry import local_frame
from coverage_planner.core.model import Fleet, Sortie, Visit
from coverage_planner.core.pipeline import MissionSettings
from coverage_planner.core.progress import NullProgress
from coverage_planner.core.roads import build_road_graph
from coverage_planner.core.steps import point_xy
from tests.farms import ll, ll_box, ll_line, mini_farm

CRS = "EPSG:4326"
ONE = Fleet(num_uavs=1)
FAST = MissionSettings(fleet=ONE, partition_population=40, partition_iterations=3, uav_population=12,
                       uav_iterations=1, miqp_time_limit_s=10.0)


def rows_as_features(rows):
    return [(i + 1, r.geometry, r.attributes) for i, r in enumerate(rows)]


@pytest.fixture(scope="module")
def farm():
    fields, obstacles, roads, depot = mini_farm(4)
    part = stages.run_partition(fields, obstacles, roads, crs=CRS, settings=FAST)
    subs = [(r.attributes["subarea_id"], r.geometry) for r in part.subareas]
    stops = [(r.attributes["subarea_id"], r.attributes["kind"], r.geometry) for r in part.stops]
    uav = stages.run_uav_paths(subs, obstacles, stops, roads, crs=CRS, settings=FAST)
    return {"fields": fields, "obstacles": obstacles, "roads": roads, "depot": depot, "part": part, "uav": uav}


# ---------------------------------------------------------------------------- partition


def test_partition_rows_match_the_partition(farm):
    part = farm["part"]
    res = part.partition
    assert len(part.subareas) == res.n_final >= 2  # 25,000 m² with one 23,400 m² tank
    for row, sa, stop in zip(part.subareas, res.subareas, res.stops):
        a = row.attributes
        assert a["subarea_id"] == sa.subarea_id and a["n_trails"] == len(sa.trails) > 0
        assert a["area_m2"] == pytest.approx(sa.area, abs=0.01)
        assert a["spray_m"] == pytest.approx(sa.spray_length, abs=0.001) and a["spray_m"] <= ONE.spray_length
        # rows are in the input CRS (degrees), the partition in metres
        x0, y0, x1, y1 = row.geometry.bounds
        assert 138 < x0 < x1 < 139 and 37 < y0 < y1 < 38
        assert part.farm.frame.to_local(row.geometry).symmetric_difference(sa.geometry).area < 1e-3
        mine = [s for s in part.stops if s.attributes["subarea_id"] == sa.subarea_id]
        assert sorted(s.attributes["kind"] for s in mine) == ["landing", "takeoff"]
        for s in mine:
            assert math.dist(point_xy(part.farm.frame.to_local(s.geometry)), stop) < 1e-6
        # with roads, the stop is a parking node of the road graph's largest piece
        g = part.graph
        idx = np.flatnonzero(g.parking & (g.component == g.largest_component))
        assert np.min(np.hypot(*(g.xy[idx] - stop).T)) < 1e-6


def test_partition_same_seed_same_rows(farm):
    again = stages.run_partition(farm["fields"], farm["obstacles"], farm["roads"], crs=CRS, settings=FAST)
    for a, b in zip(farm["part"].subareas + farm["part"].stops, again.subareas + again.stops):
        assert a.geometry.equals_exact(b.geometry, 1e-12) and a.attributes == b.attributes


def test_partition_settings_are_checked_by_name(farm):
    f, o = farm["fields"], farm["obstacles"]
    with pytest.raises(InputError, match="W1, W2 and W3 are all 0"):
        stages.run_partition(f, o, crs=CRS, settings=FAST, weights=(0, 0, 0))
    with pytest.raises(InputError, match="W2 must be a number of at least 0"):
        stages.run_partition(f, o, crs=CRS, settings=FAST, weights=(1, -1, 1))
    from dataclasses import replace

    with pytest.raises(InputError, match="PARTITION_POPULATION must be a whole number of at least 2"):
        stages.run_partition(f, o, crs=CRS, settings=replace(FAST, partition_population=1))
    with pytest.raises(InputError, match="PARTITION_ITERATIONS"):
        stages.run_partition(f, o, crs=CRS, settings=replace(FAST, partition_iterations=0))


def test_partition_names_a_field_out_of_radio_range(farm):
    far = farm["fields"] + [(77, ll_box(0, 1800, 60, 1850))]
    with pytest.raises(InfeasibleError, match=r"field 77 is 1,[78]\d\d m from the nearest road"):
        stages.run_partition(far, farm["obstacles"], farm["roads"], crs=CRS, settings=FAST)


# ---------------------------------------------------------------------------- UAV paths


def test_uav_rows_fly_every_trail_once_within_limits(farm):
    uav = farm["uav"]
    ids = [r.attributes["trail_id"] for r in uav.trails]
    assert len(ids) == len(set(ids))
    assert sorted(ids) == sorted(t.trail_id for ts in uav.subarea_trails.values() for t in ts)
    for sid, plan in uav.plans.items():
        assert uav.stop_source[sid] == "STOPS"
        takeoff, landing = uav.stops[sid]
        assert len(plan.sorties) <= ONE.num_uavs
        for s in plan.sorties:
            assert not ONE.sortie_violations(s.spray_length, s.length)
            assert s.takeoff == takeoff and s.landing == landing
            assert stages.sortie_radio_m(s, [takeoff])[0] <= uav.radio[sid] <= ONE.comm_radius


def test_rebuild_plans_gives_back_the_sorties(farm):
    uav = farm["uav"]
    plans = stages.rebuild_plans(rows_as_features(uav.trails), rows_as_features(uav.uav_paths), uav.frame)
    assert plans.keys() == uav.plans.keys()
    for sid, plan in plans.items():
        orig = uav.plans[sid]
        assert [s.uav for s in plan.sorties] == [s.uav for s in orig.sorties]
        for a, b in zip(plan.sorties, orig.sorties):
            assert [v.trail_id for v in a.visits] == [v.trail_id for v in b.visits]
            assert math.dist(a.takeoff, b.takeoff) < 1e-6 and math.dist(a.landing, b.landing) < 1e-6
            assert a.length == pytest.approx(b.length, abs=1e-5)
            assert a.spray_length == pytest.approx(b.spray_length, abs=1e-5)


def test_rebuild_plans_refuses_layers_that_do_not_belong_together(farm):
    uav = farm["uav"]
    trails, paths = rows_as_features(uav.trails), rows_as_features(uav.uav_paths)
    fid, g, a = trails[0]
    from shapely import affinity

    moved = [(fid, affinity.translate(g, 0.001, 0), a)] + trails[1:]  # about 90 m east
    with pytest.raises(InputError, match="does not fly the trails"):
        stages.rebuild_plans(moved, paths, uav.frame)
    with pytest.raises(InputError, match="same trail_id"):
        stages.rebuild_plans(trails + [(999, g, a)], paths, uav.frame)
    with pytest.raises(InputError, match="no whole-number seq"):
        stages.rebuild_plans([(fid, g, {**a, "seq": None})] + trails[1:], paths, uav.frame)
    with pytest.raises(InputError, match="has no trails in TRAILS"):
        stages.rebuild_plans([t for t in trails if t[2]["subarea_id"] != 1], paths, uav.frame)
    with pytest.raises(InputError, match="UAV_PATHS has no sortie"):
        stages.rebuild_plans(trails, [p for p in paths if p[2]["subarea_id"] != 1], uav.frame)


def test_sortie_radio_is_the_exact_farthest_point():
    rng = np.random.default_rng(4)
    for _ in range(20):
        pts = [tuple(p) for p in rng.uniform(-300, 300, size=(6, 2))]
        v1 = Visit(1, pts[1], pts[2], (pts[1], pts[2]))
        v2 = Visit(2, pts[3], pts[4], (pts[3], (0.0, 0.0), pts[4]))
        s = Sortie(1, 1, pts[0], pts[5], (v1, v2))
        car = tuple(rng.uniform(-100, 100, size=2))
        d, at = stages.sortie_radio_m(s, [car])
        line = np.array([p for p, _ in s.waypoints()])
        steps = np.linspace(0, 1, 201)[:, None]
        dense = np.vstack([a + (b - a) * steps for a, b in zip(line[:-1], line[1:])])
        assert np.max(np.hypot(*(dense - car).T)) == pytest.approx(d, abs=1e-9)
        assert math.dist(at, car) == pytest.approx(d)


def test_road_stop_without_stops_is_the_minimax_parking_node():
    frame = local_frame(CRS, [ll_box(0, 0, 10, 10)])
    roads = [(frame.to_local(ll_line((-200, 0), (300, 0), (300, 250))), "track")]
    g = build_road_graph(roads)
    rng = np.random.default_rng(1)
    for _ in range(5):
        x, y = rng.uniform(0, 200), rng.uniform(30, 150)
        area = Polygon([(x, y), (x + 80, y), (x + 60, y + 50), (x, y + 40)])
        parking = np.flatnonzero(g.parking)
        best, far = stages._nearest_road_stop(g, parking, area)
        hv = np.asarray(area.exterior.coords)
        brute = [max(math.dist(g.xy[n], p) for p in hv) for n in parking]
        assert far == pytest.approx(min(brute)) and far == pytest.approx(max(math.dist(best, p) for p in hv))


def test_stops_layer_parsing():
    frame = local_frame(CRS, [ll_box(0, 0, 10, 10)])
    p, q = Point(ll(0, 0)), Point(ll(50, 0))
    warnings: list[str] = []
    got = stages._stops_by_subarea([(1, None, p), (2, "takeoff", p), (2, "Landing", q), (5, "takeoff", q)],
                                   frame, {1, 2}, warnings)
    (t1, l1), (t2, l2) = got[1], got[2]
    assert t1 == l1 and math.dist(t2, l2) > 40
    assert warnings and "sub-area(s) 5" in warnings[0]
    with pytest.raises(InputError, match="two takeoff points for sub-area 1"):
        stages._stops_by_subarea([(1, "takeoff", p), (1, "takeoff", q)], frame, {1}, [])
    with pytest.raises(InputError, match="kind is 'depot'"):
        stages._stops_by_subarea([(1, "depot", p)], frame, {1}, [])
    with pytest.raises(InputError, match="subarea_id is None"):
        stages._stops_by_subarea([(None, "takeoff", p)], frame, {1}, [])
    with pytest.raises(GeometryError, match="STOPS feature 1 has no point"):
        stages._stops_by_subarea([(1, "takeoff", None)], frame, {1}, [])


def test_uav_stage_bad_input_is_named():
    long_ = [(1, ll_box(0, 0, 1000, 30))]
    stop = [(1, "takeoff", Point(ll(-5, 15)))]
    with pytest.raises(InfeasibleError, match=r"sub-area 1: a trail reaches 1,0\d\d m from the car's stop"):
        stages.run_uav_paths(long_, (), stop, crs=CRS, settings=FAST)
    subs = [(1, ll_box(0, 0, 50, 50)), (2, ll_box(100, 0, 140, 40))]
    with pytest.raises(InputError, match=r"SUBAREAS feature 2 \(sub-area 12\) has nothing to spray"):
        stages.run_uav_paths(subs, [(1, ll_box(95, -5, 145, 45))], crs=CRS, subarea_ids=[11, 12], settings=FAST)
    with pytest.raises(InputError, match="both have subarea_id 3"):
        stages.run_uav_paths(subs, crs=CRS, subarea_ids=[3, 3], settings=FAST)
    with pytest.raises(InputError, match="subarea_id is 'x'"):
        stages.run_uav_paths(subs, crs=CRS, subarea_ids=[1, "x"], settings=FAST)
    from dataclasses import replace

    with pytest.raises(InputError, match="UAV_POPULATION must be a whole number of at least 2"):
        stages.run_uav_paths(subs, crs=CRS, settings=replace(FAST, uav_population=1))
    big = [(1, ll_box(0, 0, 300, 250))]
    with pytest.raises(InfeasibleError, match=r"sub-area 1: its trails need .* 2 UAVs spray 7\.20 km"):
        stages.run_uav_paths(big, crs=CRS, settings=replace(FAST, fleet=Fleet(num_uavs=2)))


def test_subarea_trails_split_what_one_tank_cannot_spray():
    fleet = Fleet(spray_time=1.0, flight_time=15.0)  # 360 m a tank
    frame = local_frame(CRS, [ll_box(0, 0, 10, 10)])
    area = frame.to_local(ll_box(0, 0, 200, 40))
    trails, warnings = stages.subarea_trails(area, fleet, subarea_id=3, first_id=10)
    ids = [t.trail_id for t in trails]
    assert len(set(ids)) == len(ids) and min(ids) >= 10  # arcs take new ids after their parents' ids
    assert all(t.length <= fleet.spray_length + 1e-6 for t in trails)
    assert any(t.kind == "arc" for t in trails)
    assert all(area.buffer(0.05).contains(LineString(t.coords)) for t in trails)


# ---------------------------------------------------------------------------- the car


@pytest.fixture(scope="module")
def car(farm):
    uav = farm["uav"]
    return stages.run_route_car(rows_as_features(uav.trails), rows_as_features(uav.uav_paths), farm["roads"],
                                farm["depot"], crs=CRS, settings=FAST)


def test_route_car_plan_holds_and_covers_the_mission(farm, car):
    assert stages.check_car_plan(car.plans, car.timeline, car.graph, ONE) == []
    assert sorted(car.tour.order) == sorted(farm["uav"].plans)
    legs = car.car_route
    assert legs[0].m[0] == 0.0 and legs[-1].m[-1] == pytest.approx(car.timeline.mission_s)
    for a, b in zip(legs[:-1], legs[1:]):
        assert a.m[-1] == pytest.approx(b.m[0])
    assert len(car.stops) == 2 * len(car.plans)
    times = [(r.attributes["arrive_s"], r.attributes["depart_s"]) for r in car.stops]
    assert all(a <= d for a, d in times) and all(d0 <= a1 + 1e-6 for (_, d0), (a1, _) in zip(times[:-1], times[1:]))
    # the same trails, the same UAVs; only the car legs changed
    for sid, plan in car.plans.items():
        before = farm["uav"].plans[sid]
        for a, b in zip(plan.sorties, before.sorties):
            assert a.spray_length == pytest.approx(b.spray_length, abs=1e-5)
            assert [v.trail_id for v in a.visits] == [v.trail_id for v in b.visits]


def test_car_plan_check_fails_what_it_should(farm, car):
    tight = Fleet(num_uavs=1, spray_time=5.0, flight_time=6.0, acceleration=0.0)  # 1,800 m a tank, 2,160 m a battery
    problems = stages.check_car_plan(car.plans, car.timeline, car.graph, tight)
    assert any("one tank sprays 1,800 m" in p for p in problems)
    assert any("one battery flies 2,160 m" in p for p in problems)
    short = Fleet(num_uavs=1, comm_radius=50.0)
    problems = stages.check_car_plan(car.plans, car.timeline, car.graph, short)
    assert any("beyond the 50 m radio range" in p for p in problems)
    frame = farm["uav"].frame
    shifted = build_road_graph([(frame.to_local(ll_line((-20, -60), (400, -60))), "track")])
    assert any("leaves the roads" in p for p in stages.check_car_plan(car.plans, car.timeline, shifted, ONE))


def test_route_car_depot_off_the_roads_is_snapped_with_a_warning(farm):
    uav = farm["uav"]
    progress = NullProgress()
    res = stages.run_route_car(rows_as_features(uav.trails), rows_as_features(uav.uav_paths), farm["roads"],
                               Point(ll(150, -900)), crs=CRS, settings=FAST, progress=progress)
    assert any(w.startswith("DEPOT is 8") for w in res.warnings)
    assert res.graph.snap([res.depot])[1][0] < 1e-9
    res = stages.run_route_car(rows_as_features(uav.trails), rows_as_features(uav.uav_paths), farm["roads"],
                               crs=CRS, settings=FAST, progress=progress)
    assert any("No DEPOT given" in m for m in progress.messages)


def test_route_car_road_problems_are_named(farm):
    uav = farm["uav"]
    t, p = rows_as_features(uav.trails), rows_as_features(uav.uav_paths)
    with pytest.raises(RoadError, match="none of a drivable class"):
        stages.run_route_car(t, p, [(ll_line((-20, 0), (400, 0)), "footway")], crs=CRS, settings=FAST)
    with pytest.raises(RoadError, match=r"sub-area 1: the nearest road the car may park on is 1,5\d\d m"):
        stages.run_route_car(t, p, [(ll_line((-20, -1500), (400, -1500)), "track")], crs=CRS, settings=FAST)


def test_uav_stage_without_stops_or_roads_takes_off_where_the_partition_proves_feasible():
    # Issue 11, defect 2: a sub-area of a big and a small field 820 m apart. Its centroid lies near
    # the big field, 760 m from the small one (beyond the 500 m radio); the centre of its smallest
    # enclosing circle is ~425 m from both, which is what partitionfarm proves the sub-area from.
    from shapely.geometry import MultiPolygon

    sub = [(1, MultiPolygon([ll_box(0, 0, 100, 100), ll_box(820, 40, 840, 60)]))]
    progress = NullProgress()
    res = stages.run_uav_paths(sub, crs=CRS, settings=FAST, progress=progress)
    takeoff, landing = res.stops[1]
    assert takeoff == landing
    assert res.radio[1] <= 500.0
    from coverage_planner.core.partition import min_enclosing_circle

    centre, radius = min_enclosing_circle(np.asarray(res.frame.to_local(sub[0][1]).convex_hull.exterior.coords))
    assert math.dist(takeoff, centre) < 1e-6 and radius < 430
    assert any("smallest enclosing circle" in m for m in progress.messages)
    flown = {v.trail_id for s in res.plans[1].sorties for v in s.visits}
    assert flown == {t.trail_id for t in res.subarea_trails[1]}
