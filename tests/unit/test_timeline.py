"""Mission timeline: vertex times, the car's timed route, stops, radio check over time, bounds."""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st
from shapely.geometry import LineString

from coverage_planner.core.car import SubAreaStops, apply_stops, choose_all_stops, plan_car_tour
from coverage_planner.core.errors import PlanCheckError
from coverage_planner.core.model import CarSpec, Fleet, Stop, UavPlan
from coverage_planner.core.roads import build_road_graph
from coverage_planner.core.timeline import (
    Trajectory,
    max_separation,
    mission_lower_bound,
    mission_timeline,
)
from tests.unit.test_car import W, ladder, lanes_plan, on_node

FLEET = Fleet(acceleration=0.0)  # the paper's constant speed: times are hand-summed
CAR = CarSpec()
DEPOT = (-900.0, -45.0)


def build_mission(fleet: Fleet = FLEET, car: CarSpec = CAR, xs=(0.0, 600.0, 1000.0)):
    g = build_road_graph(ladder([-300.0, 430.0, 800.0, 1300.0]))
    subs, plans = [], []
    for i, x0 in enumerate(xs):
        sa, p = lanes_plan(i + 1, x0, 0.0, at=on_node(g, (x0 + 65.0, -50.0)))
        subs.append(sa)
        plans.append(p)
    stops = choose_all_stops(g, plans, fleet, car, depot=DEPOT)
    tour = plan_car_tour(g, list(stops.values()), DEPOT)
    rebuilt = {p.subarea_id: apply_stops(p, stops[p.subarea_id]) for p in plans}
    tl = mission_timeline(tour, stops, rebuilt, fleet, car, area_m2=sum(s.area for s in subs))
    return g, subs, stops, tour, rebuilt, tl


@pytest.fixture(scope="module")
def mission():
    return build_mission()


def route_xy(tl, t):
    arr = np.asarray(tl.car_route)
    return np.column_stack([np.interp(t, arr[:, 2], arr[:, 0]), np.interp(t, arr[:, 2], arr[:, 1])])


def test_times_are_monotone_and_start_together(mission):
    _, _, stops, tour, rebuilt, tl = mission
    arr = np.asarray(tl.car_route)
    assert np.all(np.diff(arr[:, 2]) >= 0.0)
    assert arr[0, 2] == 0.0 and tuple(arr[0, :2]) == tour.depot_point
    assert tuple(arr[-1, :2]) == tour.depot_point and arr[-1, 2] == pytest.approx(tl.mission_s)
    by_sub = {t.subarea_id: t for t in tl.subareas}
    assert [t.subarea_id for t in tl.subareas] == list(tour.order)
    for ts in tl.sorties:
        times = np.asarray(ts.times)
        assert np.all(np.diff(times) >= 0.0)
        assert len(ts.coords) == len(ts.times) == len(ts.spraying)
        assert ts.takeoff_s == pytest.approx(by_sub[ts.subarea_id].car_arrive_s)  # all take off together
        assert ts.landing_s - ts.takeoff_s == pytest.approx(ts.length / FLEET.speed)
        # Every vertex time is the flown distance so far over the speed.
        seg = np.hypot(*np.diff(np.asarray(ts.coords), axis=0).T)
        assert np.allclose(np.diff(times), seg / FLEET.speed)
        assert ts.coords[0] == stops[ts.subarea_id].takeoff.point
        assert ts.coords[-1] == stops[ts.subarea_id].landing.point
    # Sub-areas follow one another: the next starts after the previous service ends.
    for a, b in zip(tl.subareas[:-1], tl.subareas[1:]):
        assert b.car_arrive_s > a.service_end_s
        serviced = max(a.last_landing_s, a.car_at_landing_s) + CAR.service_time * 60
        assert a.service_end_s == pytest.approx(serviced)
    last = tl.subareas[-1]
    assert last.service_end_s == pytest.approx(last.last_landing_s)  # no service after the last


def test_car_parked_while_uavs_away_only_where_planned(mission):
    _, _, stops, _, _, tl = mission
    dt = 0.5
    for tm in tl.subareas:
        st = stops[tm.subarea_id]
        t = np.arange(tm.car_arrive_s, tm.service_end_s, dt)
        xy = route_xy(tl, t)
        parked_t = t <= tm.car_depart_s
        parked_l = t >= tm.car_at_landing_s
        assert np.allclose(xy[parked_t], st.takeoff.point)
        assert np.allclose(xy[parked_l], st.landing.point)
        moving = ~parked_t & ~parked_l
        if st.drive_m > 0:
            assert moving.any()
            step = np.hypot(*np.diff(xy[moving], axis=0).T)
            assert np.all(step <= CAR.car_speed * dt + 1e-6)
            assert np.all(step > 0)  # never stops between the two stops
            on_road = shapely.distance(LineString(st.drive_coords), shapely.points(xy[moving]))
            assert on_road.max() < 1e-6  # the car follows its road path
        assert tm.car_at_landing_s <= tm.first_landing_s + 1e-9  # arrives before the first landing
        assert tm.car_depart_s >= tm.car_arrive_s  # leaves after the (common) take-off
        s_t = [s for s in tl.stops if s.subarea_id == tm.subarea_id]
        assert [s.kind for s in s_t] == ["takeoff", "landing"]
        assert s_t[0].arrive_s == tm.car_arrive_s and s_t[0].depart_s == tm.car_depart_s
        assert s_t[1].arrive_s == tm.car_at_landing_s and s_t[1].depart_s == tm.service_end_s
    # Between sub-areas the car drives at car_speed and never waits.
    bounds = [(0.0, tl.subareas[0].car_arrive_s)]
    bounds += [(a.service_end_s, b.car_arrive_s) for a, b in zip(tl.subareas[:-1], tl.subareas[1:])]
    bounds += [(tl.subareas[-1].service_end_s, tl.mission_s)]
    for a, b in bounds:
        t = np.arange(a, b, dt)
        step = np.hypot(*np.diff(route_xy(tl, t), axis=0).T)
        assert np.all(step > 0) and np.all(step <= CAR.car_speed * dt + 1e-6)


def test_radio_check_matches_dense_sampling(mission):
    _, _, _, _, _, tl = mission
    for rc in tl.radio:
        dense = 0.0
        for ts in (s for s in tl.sorties if s.subarea_id == rc.subarea_id):
            t = np.append(np.arange(ts.takeoff_s, ts.landing_s, 0.25), ts.landing_s)
            c = np.asarray(ts.coords)
            u = np.column_stack([np.interp(t, ts.times, c[:, 0]), np.interp(t, ts.times, c[:, 1])])
            dense = max(dense, float(np.hypot(*(u - route_xy(tl, t)).T).max()))
        assert dense <= rc.worst_m + 1e-6
        assert rc.worst_m - dense < 0.25 * (FLEET.speed + CAR.car_speed)
        assert rc.ok and rc.worst_m <= FLEET.comm_radius
    assert tl.radio_ok and tl.battery == () and tl.problems() == []


def test_mission_time_and_lower_bound(mission):
    _, subs, stops, tour, rebuilt, tl = mission
    area = sum(s.area for s in subs)
    n = len(subs)
    lb = area / (FLEET.num_uavs * FLEET.swath_width * FLEET.speed) + (n - 1) * CAR.service_time * 60
    assert tl.lower_bound_s == pytest.approx(lb)
    assert mission_lower_bound(area, FLEET, CAR, n) == pytest.approx(lb)
    assert tl.mission_s >= tl.lower_bound_s
    # The mission time, summed independently: legs, flights (car arrives before landings), services.
    expect = sum(leg.length for leg in tour.legs) / CAR.car_speed
    for sid in tour.order:
        expect += max(s.length for s in rebuilt[sid].sorties) / FLEET.speed
    expect += (n - 1) * CAR.service_time * 60
    assert tl.mission_s == pytest.approx(expect)
    assert tl.car_distance_m == pytest.approx(tour.between_m + tour.within_m)
    for tm in tl.subareas:
        longest = max(s.length for s in rebuilt[tm.subarea_id].sorties)
        assert tm.flight_min == pytest.approx(longest / FLEET.speed / 60)
    # The lanes tile each sub-area exactly, so spray length · swath >= area: the bound is a true bound.
    assert sum(s.spray_length for p in rebuilt.values() for s in p.sorties) * W >= area


def test_violations_are_reported():
    g, subs, stops, tour, rebuilt, _ = build_mission()
    sid = tour.order[0]
    far = on_node(g, (1500.0, 250.0))  # the far end of the north track
    bad = SubAreaStops(sid, Stop(sid, "takeoff", far, -1), Stop(sid, "landing", far, -1), 0.0, 0.0, (far,),
                       0.0, 0.0, 0.0, False, 0, 0, 0.0)
    plan = rebuilt[sid]
    moved = UavPlan(sid, tuple(type(s)(s.subarea_id, s.uav, far, far, s.visits) for s in plan.sorties))
    tl = mission_timeline(tour, {**stops, sid: bad}, {**rebuilt, sid: moved}, FLEET, CAR)
    rc = next(r for r in tl.radio if r.subarea_id == sid)
    assert not rc.ok and rc.worst_m > FLEET.comm_radius
    said = [p for p in tl.problems() if p.startswith(f"sub-area {sid}: UAV {rc.uav} is ")]
    assert len(said) == 1 and "beyond the 500 m radio range" in said[0]
    too_long = [s for s in moved.sorties if s.length > FLEET.flight_length]
    assert len(tl.battery) == len(too_long)


def test_battery_violation_reported(mission):
    _, _, stops, tour, rebuilt, _ = mission
    short = Fleet(flight_time=3.0, spray_time=3.0, acceleration=0.0)  # 1,080 m: the lanes fit, lanes + car legs do not
    tl = mission_timeline(tour, stops, rebuilt, short, CAR)
    sorties = [s for p in rebuilt.values() for s in p.sorties]
    assert all(s.spray_length <= short.spray_length for s in sorties)
    assert all(s.length > short.flight_length for s in sorties)
    assert len(tl.battery) == len(sorties)
    assert all("but one battery flies 1,080 m" in b for b in tl.battery)
    assert tl.problems()[: len(sorties)] == list(tl.battery)


def test_sorties_must_use_the_stops():
    g, subs, stops, tour, rebuilt, _ = build_mission()
    sid = tour.order[0]
    raw = {sid: UavPlan(sid, tuple(type(s)(s.subarea_id, s.uav, (1.0, 2.0), (1.0, 2.0), s.visits)
                                   for s in rebuilt[sid].sorties))}
    with pytest.raises(PlanCheckError, match=f"sub-area {sid}, UAV 1: the sortie would take off at"):
        mission_timeline(tour, stops, {**rebuilt, **raw}, FLEET, CAR)


# ---------------------------------------------------------------------- the exact radio primitive


def _traj(draw_pts, draw_dt):
    t = np.concatenate([[0.0], np.cumsum(draw_dt)])
    return Trajectory(t, np.asarray(draw_pts, dtype=float))


coords = st.lists(st.tuples(st.floats(-500, 500), st.floats(-500, 500)), min_size=2, max_size=7)


@settings(max_examples=60, deadline=None)
@given(coords, coords, st.data())
def test_max_separation_is_the_exact_maximum(pa, pb, data):
    dta = data.draw(st.lists(st.floats(0.5, 30.0), min_size=len(pa) - 1, max_size=len(pa) - 1))
    dtb = data.draw(st.lists(st.floats(0.5, 30.0), min_size=len(pb) - 1, max_size=len(pb) - 1))
    a, b = _traj(pa, dta), _traj(pb, dtb)
    t1 = max(a.end, b.end)
    d, when = max_separation(a, b, 0.0, t1)
    ts = np.linspace(0.0, t1, 20001)
    dense = np.hypot(*(a.at(ts) - b.at(ts)).T)
    assert dense.max() <= d + 1e-6
    # Linear relative motion: a dense grid misses the maximum by at most the relative speed · step.
    vmax = 2 * 1000.0 * math.sqrt(2) / 0.5
    assert d - dense.max() <= vmax * (ts[1] - ts[0]) + 1e-6
    assert 0.0 <= when <= t1
    assert float(np.hypot(*(a.at(when) - b.at(when)).T)[0]) == pytest.approx(d)


def test_max_separation_on_a_pass_by():
    # The UAV flies past a parked car: the farthest moments are the two ends, not the sampled middle.
    uav = Trajectory(np.array([0.0, 100.0]), np.array([[-600.0, 100.0], [600.0, 100.0]]))
    car = Trajectory(np.array([0.0, 100.0]), np.array([[0.0, 0.0], [0.0, 0.0]]))
    d, when = max_separation(uav, car, 0.0, 100.0)
    assert d == pytest.approx(math.hypot(600, 100)) and when in (0.0, 100.0)
    d, when = max_separation(uav, car, 25.0, 75.0)
    assert d == pytest.approx(math.hypot(300, 100))
