"""CYCLE=needed (issue 14): battery cycles that span sub-areas, and the bound T* with its gap."""

from __future__ import annotations

from collections import Counter
from dataclasses import replace

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from shapely.geometry import LineString, Point, box

from coverage_planner.core.cycles import check_cycle, mission_bound
from coverage_planner.core.errors import InputError, PlanningError
from coverage_planner.core.model import Fleet
from coverage_planner.core.pipeline import mission_bound_of, mission_summary, plan_mission
from tests.unit.test_pipeline import FAST
from tests.unit.test_pipeline_properties import grid_farms

CRS = "EPSG:32654"


def _two_small_fields():
    """Two 50 m paddies 900 m apart along one track: no stop is within 500 m of both, so the partition
    makes two sub-areas; each needs far less than one tank."""
    x, y = 500_000.0, 4_180_000.0  # UTM 54N
    fields = [(1, box(x, y + 20, x + 50, y + 70)), (2, box(x + 900, y + 20, x + 950, y + 70))]
    roads = [(LineString([(x - 100, y), (x + 1100, y)]), "track")]
    return fields, roads, Point(x - 100, y)


def _plan(fields, roads, depot, cycle, obstacles=(), seed=0, **fleet):
    s = replace(FAST, cycle=cycle, seed=seed, fleet=Fleet(**fleet) if fleet else FAST.fleet)
    return plan_mission(fields, list(obstacles), roads, depot, crs=CRS, settings=s)


def _flown(res):
    return Counter(v.trail_id for p in res.plans.values() for s in p.sorties for v in s.visits)


@pytest.mark.parametrize("acceleration", [0.0, 2.5])
def test_two_small_subareas_are_flown_with_one_swap_less(acceleration):
    fields, roads, depot = _two_small_fields()
    paper = _plan(fields, roads, depot, "subarea", acceleration=acceleration)
    needed = _plan(fields, roads, depot, "needed", acceleration=acceleration)
    assert len(paper.partition.subareas) == 2 and len(paper.timeline.subareas) == 2
    assert len(needed.timeline.subareas) == 1  # one battery cycle: one swap less
    assert needed.cycles.groups == ((1, 2),) or sorted(needed.cycles.groups[0]) == [1, 2]
    assert needed.cycles.joined == 1
    assert needed.timeline.mission_s < paper.timeline.mission_s - 0.9 * 60 * paper.settings.car.service_time
    # every trail of both fields is flown once, in the one cycle, and the checker passed (else it raises)
    assert _flown(needed) == _flown(paper) and set(_flown(needed).values()) == {1}
    assert needed.check.ok
    # the car drove from the first field to the second while the UAVs flew: radio held at every moment
    assert all(r.ok for r in needed.timeline.radio)
    st = next(iter(needed.stops.values()))
    assert st.drive_m > 400 and st.takeoff.node != st.landing.node
    assert mission_summary(needed)["CYCLE_COUNT"] == 1


def test_the_paper_setting_keeps_one_cycle_per_subarea():
    fields, roads, depot = _two_small_fields()
    paper = _plan(fields, roads, depot, "subarea")
    assert paper.cycles.mode == "subarea" and paper.cycles.joined == 0
    assert [len(g) for g in paper.cycles.groups] == [1, 1]


def test_the_gap_over_the_bound_adds_up():
    fields, roads, depot = _two_small_fields()
    for cycle in ("subarea", "needed"):
        res = _plan(fields, roads, depot, cycle)
        b = mission_bound_of(res)
        parts = b.bound_s + b.swaps_s + b.car_alone_s + b.transit_s + b.waiting_s
        assert parts == pytest.approx(res.timeline.mission_s, abs=1e-6)
        assert min(b.car_alone_s, b.transit_s, b.waiting_s + 1e-9, b.swaps_s) >= 0
        # the bound: spraying per UAV + the fewest services the tanks need (one tank here: none)
        spray = sum(s.spray_length for p in res.plans.values() for s in p.sorties)
        assert b.min_cycles == 1 and b.bound_s == pytest.approx(b.spray_s)
        if res.settings.fleet.acceleration == 0:
            assert b.spray_s == pytest.approx(spray / (4 * res.settings.fleet.speed))
        assert b.bound_s <= res.timeline.mission_s


def test_the_bound_counts_the_services_the_tanks_need():
    """S = 2.5 tanks of the fleet: ⌈2.5⌉ − 1 = 2 services in T*."""
    fields, roads, depot = _two_small_fields()
    res = _plan(fields, roads, depot, "subarea", acceleration=0.0)
    fleet = res.settings.fleet
    spray = sum(s.spray_length for p in res.plans.values() for s in p.sorties)
    small = replace(fleet, spray_time=spray / (2.5 * fleet.num_uavs * fleet.speed * 60.0))
    b = mission_bound(res.timeline, small, res.settings.car, spray)
    assert b.min_cycles == 3
    assert b.bound_s == pytest.approx(spray / (4 * fleet.speed) + 2 * res.settings.car.service_time * 60.0)


def test_an_unknown_cycle_is_named():
    with pytest.raises(InputError, match="CYCLE must be one of needed, subarea"):
        check_cycle("sometimes")
    fields, roads, depot = _two_small_fields()
    with pytest.raises(InputError, match="CYCLE"):
        _plan(fields, roads, depot, "sometimes")


@settings(max_examples=6, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(grid_farms(), st.integers(0, 1), st.sampled_from([0.0, 2.5]))
def test_needed_is_never_slower_than_subarea(farm, seed, acceleration):
    fields, obstacles, roads, depot = farm
    try:
        paper = _plan(fields, roads, depot, "subarea", obstacles, seed, acceleration=acceleration)
    except PlanningError:
        return  # a farm the planner refuses (documented errors: test_pipeline_properties)
    needed = _plan(fields, roads, depot, "needed", obstacles, seed, acceleration=acceleration)
    assert needed.timeline.mission_s <= paper.timeline.mission_s + 1e-6
    assert needed.check.ok and _flown(needed) == _flown(paper)
    assert len(needed.timeline.subareas) <= len(paper.timeline.subareas)


def test_a_hop_the_no_fly_areas_close_is_no_join_and_no_error():
    """The second paddy lies in a clearing of a wood (NO_FLY) that a forest track crosses: the car drives
    through, but no UAV may fly from one paddy to the other. Joining them must be refused as infeasible,
    not stop the plan (it did: "no way ... keeps CLEARANCE ... they close every way between", the
    Bayreuth fields with the OSM woods)."""
    fields, roads, depot = _two_small_fields()
    x, y = 500_000.0, 4_180_000.0
    clearing = box(x + 800, y - 120, x + 1050, y + 170)
    wood = clearing.buffer(60, join_style="mitre").difference(clearing)
    s = replace(FAST, cycle="needed")
    res = plan_mission(fields, [], roads, depot, crs=CRS, settings=s, no_fly=[(1, wood)])
    assert res.check.ok
    assert len(res.timeline.subareas) == 2 and res.cycles.joined == 0
    paper = plan_mission(fields, [], roads, depot, crs=CRS, settings=replace(s, cycle="subarea"), no_fly=[(1, wood)])
    assert res.timeline.mission_s <= paper.timeline.mission_s + 1e-6
