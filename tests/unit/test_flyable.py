"""Flyable sorties (issue 10): the corner model and the no-fly areas in every stage.

The planner counts flight in *flight metres* (seconds under the corner model times SPEED) with
each leg and trail flown from rest to rest, a bound that must never be below the sortie flown
through; the checker re-times every flight with its own envelope integration; the no-fly areas
are checked on the areas as drawn, with shapely.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from shapely.geometry import LineString, Point, box

from coverage_planner.core.assign import plan_subarea
from coverage_planner.core.checker import FLIGHT_TOL_S, NO_FLY_TOL, envelope_flight_s
from coverage_planner.core.errors import FleetError, InputError
from coverage_planner.core.kinematics import Motion, flight_time, profile_points
from coverage_planner.core.model import Fleet, Trail
from coverage_planner.core.nofly import NoFlyAreas
from coverage_planner.core.sorties import check_sorties, visit_for
from coverage_planner.core.timeline import Trajectory, max_separation, uav_trajectory

from .test_sorties import nested_loops

SMALL = dict(population=12, iterations=1, elites=3, solve_improvements=6, polish_improvements=30)
V, A = 6.0, 2.5


# ---------------------------------------------------------------------------- flight metres


def test_leg_m_is_a_straight_leg_from_rest_to_rest_hand_computed():
    f = Fleet()
    # 100 m: 100/6 s at speed plus 6/2.5 s lost to speeding up and braking -> 100 + 36/2.5 = 114.4 flight metres
    assert f.leg_m(100.0) == pytest.approx(114.4)
    # 10 m is too short to reach 6 m/s (needs 14.4 m): 2·sqrt(10/2.5) s = 4 s -> 24 flight metres
    assert f.leg_m(10.0) == pytest.approx(24.0)
    assert f.leg_m(0.0) == 0.0
    assert Fleet(acceleration=0.0).leg_m(100.0) == 100.0
    for d in (0.5, 3.0, 14.4, 50.0, 700.0):
        assert f.leg_m(d) == pytest.approx(flight_time([(0, 0), (d, 0)], Motion(V, A)) * V)


def test_trail_m_bounds_every_access_point_of_a_loop():
    f = Fleet()
    (loop,) = nested_loops(0, 0, 80, 50, 6.5, 1)
    assert f.trail_m(loop) >= f.path_m(loop.coords)
    for key in np.linspace(0.0, 0.999, 37):
        v = visit_for(loop, float(key))
        assert f.path_m(v.path) <= f.trail_m(loop) + 1e-9


@settings(max_examples=40, deadline=None)
@given(st.lists(st.tuples(st.floats(-200, 200), st.floats(-200, 200)), min_size=3, max_size=12, unique=True),
       st.floats(0.0, 0.999))
def test_trail_m_bounds_random_loops(pts, key):
    ring = list(pts) + [pts[0]]
    if LineString(ring).length < 1.0:
        return
    loop = Trail(1, tuple(ring), True)
    f = Fleet()
    assert f.path_m(visit_for(loop, key).path) <= f.trail_m(loop) + 1e-6


def test_bad_acceleration_and_clearance_are_refused():
    for bad in (-1.0, float("nan"), float("inf")):
        with pytest.raises(FleetError, match="ACCELERATION must be 0"):
            Fleet(acceleration=bad)
    with pytest.raises(FleetError, match="ACCELERATION is 100"):
        Fleet(acceleration=100.0)
    for bad in (-0.5, float("nan")):
        with pytest.raises(FleetError, match="CLEARANCE must be 0 or more"):
            Fleet(clearance=bad)


# ---------------------------------------------------------------------------- the checker's own timing


@settings(max_examples=40, deadline=None)
@given(st.lists(st.tuples(st.floats(-300, 300), st.floats(-300, 300)), min_size=2, max_size=15),
       st.floats(0.5, 8.0))
def test_the_checkers_envelope_agrees_with_the_planners_profile(pts, accel):
    """Two ways to the same figure: the forward/backward passes and the envelope of cones."""
    planner = flight_time(pts, Motion(V, accel))
    checker = envelope_flight_s(pts, V, accel)
    assert checker >= planner - 1e-6  # the sampled envelope never flies faster
    assert checker - planner <= 1e-3 * max(1.0, planner) + 0.01


def test_envelope_square_loop_hand_computed():
    sq = [(0, 0), (100, 0), (100, 100), (0, 100), (0, 0)]
    assert envelope_flight_s(sq, V, A) == pytest.approx(4 * (100 / V + V / A), abs=1e-2)
    assert envelope_flight_s(sq, V, 0.0) == pytest.approx(400 / V)


# ---------------------------------------------------------------------------- plans under the corner model


def _accelerated_case():
    trails = nested_loops(0, 0, 160, 120, 6.5, 7) + nested_loops(200, 0, 100, 90, 6.5, 5, first_id=100)
    return trails, (-30.0, -20.0)


def test_ga_plan_holds_the_exact_rule_with_corners():
    trails, stop = _accelerated_case()
    fleet = Fleet(num_uavs=3, flight_time=12.0)
    plan = plan_subarea(trails, stop, stop, fleet, subarea_id=1, seed=2, **SMALL)
    assert check_sorties(plan.sorties, trails, fleet) == []
    for s in plan.sorties:
        exact = fleet.flown_m(s)
        assert exact <= fleet.flight_length + 1e-6
        # the planner's flight metres include braking: always more than the length flown
        assert exact > s.length
        # and the checker's own timing agrees
        assert envelope_flight_s([p for p, _ in s.waypoints()], V, A) * V <= fleet.flight_length + FLIGHT_TOL_S * V


def test_corners_make_a_tight_battery_infeasible_that_constant_speed_allows():
    """One UAV, one battery that the paper's model fills to 98 %: braking for 4 corners of each
    loop makes the same sorties too long, and the GA says so instead of planning them."""
    trails = nested_loops(0, 0, 150, 120, 6.5, 8)
    paper = Fleet(num_uavs=1, spray_time=8.0, flight_time=8.55, acceleration=0.0)
    plan = plan_subarea(trails, (-10.0, -10.0), (-10.0, -10.0), paper, **SMALL)
    (s,) = plan.sorties
    corners = Fleet(num_uavs=1, spray_time=8.0, flight_time=8.55)
    assert corners.sortie_problems(s)  # the paper's plan is not flyable with braking
    assert any("min but one battery flies 8.55 min" in m for m in corners.sortie_problems(s))
    from coverage_planner.core.errors import InfeasibleError

    with pytest.raises(InfeasibleError, match="one battery"):
        plan_subarea(trails, (-10.0, -10.0), (-10.0, -10.0), corners, **SMALL)


# ---------------------------------------------------------------------------- radio with ramps


def _dense_positions(coords, t, fleet):
    """Where the UAV is at times ``t``: s(t) integrated finely from the envelope (independent)."""
    xy = np.asarray(coords, float)
    seg = np.hypot(*np.diff(xy, axis=0).T)
    s_v = np.concatenate([[0], np.cumsum(seg)])
    s = np.linspace(0, s_v[-1], int(s_v[-1] / 0.05) + 2)
    u = np.full(len(xy), V)
    u[0] = u[-1] = 0
    din, dout = xy[1:-1] - xy[:-2], xy[2:] - xy[1:-1]
    if len(xy) > 2:
        u[1:-1] = V * np.clip(np.einsum("ij,ij->i", din, dout) / (np.hypot(*din.T) * np.hypot(*dout.T)), 0, 1)
    v2 = np.minimum(V * V, np.min(u[None, :] ** 2 + 2 * A * np.abs(s[:, None] - s_v[None, :]), axis=1))
    v = np.sqrt(np.maximum(v2, 1e-12))
    ts = np.concatenate([[0], np.cumsum(2 * np.diff(s) / (v[:-1] + v[1:]))])
    sq = np.interp(t, ts, s)
    return np.column_stack([np.interp(sq, s_v, xy[:, 0]), np.interp(sq, s_v, xy[:, 1])])


def test_radio_bound_is_never_below_a_dense_simulation():
    fleet = Fleet()
    path = [(0, 0), (120, 0), (120, 40), (10, 40), (10, 80), (200, 80), (0, 0)]
    uav = uav_trajectory(path, fleet)
    car = Trajectory(np.array([0.0, 30.0, 80.0]), np.array([[0.0, -20.0], [150.0, -20.0], [150.0, -20.0]]))
    bound, _ = max_separation(uav, car, uav.start, uav.end)
    t = np.linspace(uav.start, uav.end, 20001)
    dense = float(np.max(np.hypot(*(_dense_positions(path, t, fleet) - car.at(t)).T)))
    assert bound >= dense - 1e-6
    assert bound - dense < V * V / (2 * A) + 1.0  # at most one ramp's length over


def test_profile_points_keep_the_cruise_exact():
    pts, t, lin = profile_points([(0, 0), (100, 0)], Motion(V, A))
    # 7.2 m to speed up, 85.6 m at 6 m/s, 7.2 m to brake
    assert pts[:, 0].tolist() == pytest.approx([0.0, 7.2, 92.8, 100.0])
    assert t.tolist() == pytest.approx([0.0, 2.4, 2.4 + 85.6 / 6, 4.8 + 85.6 / 6])
    assert lin.tolist() == [False, True, False]


# ---------------------------------------------------------------------------- no-fly in the plan


def test_a_wall_of_buildings_between_the_car_and_the_field_is_flown_round():
    trails = nested_loops(0, 0, 120, 80, 6.5, 5)
    sheds = [box(-60 + 12 * i, -45, -49 + 12 * i, -35) for i in range(8)]  # a row of sheds south of the field
    stop = (-20.0, -120.0)
    fleet = Fleet(num_uavs=2, no_fly=NoFlyAreas(sheds, 2.0))
    plan = plan_subarea(trails, stop, stop, fleet, subarea_id=1, seed=0, **SMALL)
    assert check_sorties(plan.sorties, trails, fleet) == []
    detoured = 0
    for s in plan.sorties:
        flown = LineString([p for p, _ in fleet.flight_path(s)])
        straight = LineString([p for p, _ in s.waypoints()])
        assert min(flown.distance(b) for b in sheds) >= 2.0 - NO_FLY_TOL
        if any(straight.intersects(b) for b in sheds):
            detoured += 1
            assert fleet.flown_length(s) > s.length
    assert detoured >= 1  # the straight line was refused at least once


@settings(max_examples=6, deadline=None)
@given(st.lists(st.tuples(st.floats(-120, 200), st.floats(-150, -20), st.floats(4, 25), st.floats(4, 25)),
                min_size=1, max_size=10),
       st.floats(0.5, 4.0), st.floats(0.0, 3.0))
def test_random_no_fly_layers_are_never_entered_and_the_battery_holds(rects, clearance, accel):
    trails = nested_loops(0, 0, 100, 70, 6.5, 4)
    stop = (40.0, -180.0)
    # as after prepare_farm: the no-fly areas grown by CLEARANCE are not part of the sprayed field
    field = box(0, 0, 100, 70).buffer(clearance + 0.5)
    areas = [a for a in (box(x, y, x + w, y + h) for x, y, w, h in rects) if not a.intersects(field)]
    if not areas:
        return
    nf = NoFlyAreas(areas, clearance)
    if nf.contains(stop):
        return
    fleet = Fleet(num_uavs=3, acceleration=accel, clearance=clearance, no_fly=nf)
    try:
        plan = plan_subarea(trails, stop, stop, fleet, subarea_id=1, seed=0, **SMALL)
    except Exception as e:  # a closed way in is a named refusal, never a wrong plan
        assert "battery" in str(e) or "CLEARANCE" in str(e) or "no assignment" in str(e)
        return
    assert check_sorties(plan.sorties, trails, fleet) == []
    for s in plan.sorties:
        xy = [p for p, _ in fleet.flight_path(s)]
        line = LineString(xy)
        assert min(line.distance(a) for a in areas) >= clearance - NO_FLY_TOL
        assert envelope_flight_s(xy, fleet.speed, accel) * fleet.speed <= fleet.flight_length + FLIGHT_TOL_S * V


def test_no_fly_pickles_for_workers():
    import pickle

    nf = NoFlyAreas([box(50, 0, 70, 10)], 2.0)
    f = Fleet(no_fly=nf)
    g = pickle.loads(pickle.dumps(f))
    assert g.no_fly.leg((0, 5), (120, 5)).length == pytest.approx(nf.leg((0, 5), (120, 5)).length)
    assert g == f  # the areas are not part of equality


# ---------------------------------------------------------------------------- the whole mission


def _ring_farm():
    from coverage_planner.core.pipeline import plan_mission

    field = box(0, 0, 120, 90)
    other = box(300, 0, 400, 90)
    road = LineString([(-100, -60), (500, -60)])
    return plan_mission, field, other, road


def test_a_field_walled_in_by_woods_is_left_out_by_name_and_alone_refused():
    plan_mission, field, other, road = _ring_farm()
    ring = box(-20, -20, 140, 110).difference(box(-12, -12, 132, 102))
    with pytest.raises(InputError, match=r"FIELDS feature 1: the NO_FLY areas, grown by CLEARANCE \(2 m\), close "
                                         r"every way into the field"):
        plan_mission([(1, field)], [], [(road, "track")], None, crs="EPSG:32654", no_fly=[(1, ring)])
    from coverage_planner.core.model import MissionSettings

    quick = MissionSettings(partition_population=20, partition_iterations=3, uav_population=8, uav_iterations=1)
    res = plan_mission([(1, field), (2, other)], [], [(road, "track")], None, crs="EPSG:32654",
                       no_fly=[(1, ring)], settings=quick)
    assert any(w.startswith("FIELDS feature 1 is left out") and "close every way into it" in w for w in res.warnings)
    assert not any(t.field_id == 1 for t in res.trails) and any(t.field_id == 2 for t in res.trails)


def test_a_field_whose_only_way_in_leaves_radio_range_is_left_out_by_name():
    """A wood round the field with its one gap on the far side from the road: there is a way in, but
    the UAV would fly out of COMM_RADIUS of every place the car may park (the car waits at its stop)."""
    plan_mission, field, other, road = _ring_farm()
    ring = box(-20, -20, 140, 110).difference(box(-12, -12, 132, 102)).difference(box(55, 95, 75, 120))
    from coverage_planner.core.model import Fleet, MissionSettings

    quick = MissionSettings(fleet=Fleet(comm_radius=150.0), partition_population=20, partition_iterations=3,
                            uav_population=8, uav_iterations=1)
    with pytest.raises(InputError, match=r"FIELDS feature 1: the NO_FLY areas, grown by CLEARANCE \(2 m\), close "
                                         r"every way into the field that stays within COMM_RADIUS \(150 m\)"):
        plan_mission([(1, field)], [], [(road, "track")], None, crs="EPSG:32654", no_fly=[(1, ring)],
                     settings=quick)
    wide = MissionSettings(fleet=Fleet(comm_radius=500.0), partition_population=20, partition_iterations=3,
                           uav_population=8, uav_iterations=1)
    res = plan_mission([(1, field)], [], [(road, "track")], None, crs="EPSG:32654", no_fly=[(1, ring)],
                       settings=wide)  # with a wider radio range the gap is in reach: planned
    assert any(t.field_id == 1 for t in res.trails) and res.check.ok


def test_a_piece_only_the_no_fly_detour_makes_too_far_for_one_battery_is_left_out_by_name():
    """A small field behind a long wall of wood: radio reaches it round the wall's end, but that way
    costs more than one (short) battery, which the straight flight over the wall would not. The
    partition leaves that piece out and names it; the rest of the farm plans and passes the checker."""
    from coverage_planner.core.model import Fleet, MissionSettings
    from coverage_planner.core.pipeline import plan_mission

    near, far = box(0, 0, 120, 60), box(170, 0, 200, 30)
    wall = box(140, -300, 150, 300)
    road = LineString([(-100, -60), (130, -60)])
    fleet = Fleet(flight_time=1000.0 / 6.0 / 60.0, spray_time=1.5, acceleration=0.0, comm_radius=600.0)
    quick = MissionSettings(fleet=fleet, partition_population=20, partition_iterations=3, uav_population=8,
                            uav_iterations=1)
    res = plan_mission([(1, near), (2, far)], [], [(road, "track")], None, crs="EPSG:32654",
                       no_fly=[(1, wall)], settings=quick)
    assert any(w.startswith("FIELDS feature 2: a piece of") and "is left out" in w for w in res.warnings)
    assert not any(t.field_id == 2 for t in res.trails) and any(t.field_id == 1 for t in res.trails)
    assert res.check.ok


def test_a_field_the_no_fly_areas_cover_is_refused_by_name():
    plan_mission, field, other, road = _ring_farm()
    with pytest.raises(InputError, match="FIELDS feature 2: the NO_FLY areas, grown by CLEARANCE"):
        plan_mission([(1, field), (2, other)], [], [(road, "track")], None, crs="EPSG:32654",
                     no_fly=[(7, other.buffer(1.0))])


def test_a_depot_inside_a_no_fly_area_is_refused():
    plan_mission, field, other, road = _ring_farm()
    with pytest.raises(InputError, match=r"The DEPOT point lies within CLEARANCE \(2 m\) of a NO_FLY area"):
        plan_mission([(1, field)], [], [(road, "track")], Point(200, -60), crs="EPSG:32654",
                     no_fly=[(1, box(190, -70, 210, -50))])


def test_road_places_inside_a_no_fly_area_are_never_stops():
    from dataclasses import replace

    from coverage_planner.core.model import MissionSettings
    from coverage_planner.core.steps import road_graph, with_no_fly

    class Frame:  # the identity frame: the roads are already local
        @staticmethod
        def to_local(g):
            return g

    roads = [(LineString([(0, 0), (100, 0), (200, 0)]), "track")]
    s = with_no_fly([box(90, -10, 110, 10)], replace(MissionSettings(), fleet=Fleet()))
    g = road_graph(roads, Frame(), s)
    near = np.hypot(g.xy[:, 0] - 100, g.xy[:, 1]) < 1
    assert near.any() and not g.parking[near].any()
    assert g.parking[~near].all()


def test_a_stops_point_inside_a_no_fly_area_is_refused():
    from coverage_planner.core.stages import run_uav_paths

    sub = box(0, 0, 120, 90)
    stops = [(1, "takeoff", Point(60, -30)), (1, "landing", Point(60, -30))]
    with pytest.raises(InputError, match=r"The STOPS take-off of sub-area 1 lies within CLEARANCE \(2 m\) of a NO_FLY"):
        run_uav_paths([(1, sub)], [], stops, None, crs="EPSG:32654", subarea_ids=[1],
                      no_fly=[(4, box(50, -40, 70, -20))])
