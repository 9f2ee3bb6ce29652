"""The whole pipeline in plain Python: random small farms with random roads, determinism."""

from __future__ import annotations

from dataclasses import replace

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from shapely.geometry import LineString, Point, box

from coverage_planner.core.errors import PlanningError
from coverage_planner.core.model import Fleet
from coverage_planner.core.pipeline import MISSION_STEPS, MissionSettings, mission_rows, plan_mission, run_trails
from coverage_planner.core.progress import NullProgress

X0, Y0 = 500_000.0, 4_180_000.0  # UTM 54N, metres
FAST = MissionSettings(partition_population=30, partition_iterations=4, uav_population=12, uav_iterations=1,
                       miqp_time_limit_s=10.0)


@st.composite
def farms(draw):
    """2-5 paddies south and north of an east-west road, random branch tracks, a depot."""
    n = draw(st.integers(2, 5))
    fields = []
    x = 0.0
    for i in range(n):
        w = draw(st.floats(40, 110))
        d = draw(st.floats(35, 120))
        north = draw(st.booleans())
        y0, y1 = (6.0, 6.0 + d) if north else (-6.0 - d, -6.0)
        fields.append((i + 1, box(X0 + x, Y0 + y0, X0 + x + w, Y0 + y1)))
        x += w + draw(st.floats(4, 30))
    roads = [(LineString([(X0 - 30, Y0), (X0 + x / 2, Y0), (X0 + x + 30, Y0)]), "track")]
    for _ in range(draw(st.integers(0, 2))):  # branch tracks that share a vertex with the road
        bx = draw(st.floats(0, x))
        roads[0] = (LineString(sorted(set(roads[0][0].coords) | {(X0 + bx, Y0)})), "track")
        roads.append((LineString([(X0 + bx, Y0), (X0 + bx, Y0 + draw(st.sampled_from([-150.0, 150.0])))]),
                      draw(st.sampled_from(["track", "unclassified", "service"]))))
    roads.append((LineString([(X0 - 30, Y0), (X0 - 30, Y0 + 200)]), "footway"))
    depot = Point(X0 - 30, Y0)
    obstacles = []
    if draw(st.booleans()):
        _, f = fields[0]
        c = f.centroid
        obstacles.append((1, box(c.x - 5, c.y - 5, c.x + 5, c.y + 5)))
    return fields, obstacles, roads, depot


@settings(max_examples=6, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(farms(), st.integers(0, 3))
def test_random_small_farms_get_a_checked_plan(farm, seed):
    fields, obstacles, roads, depot = farm
    s = MissionSettings(**{**FAST.__dict__, "seed": seed})
    res = plan_mission(fields, obstacles, roads, depot, crs="EPSG:32654", settings=s)
    assert res.check.ok  # plan_mission raises otherwise; the items say what was measured
    fleet = res.settings.fleet
    flown = [v.trail_id for p in res.plans.values() for so in p.sorties for v in so.visits]
    assert sorted(flown) == sorted(t.trail_id for t in res.trails)
    for p in res.plans.values():
        assert len(p.sorties) <= fleet.num_uavs
        assert len({so.uav for so in p.sorties}) == len(p.sorties)
        for so in p.sorties:
            assert fleet.sortie_ok(so.spray_length, so.length)
    assert res.timeline.mission_s >= res.timeline.lower_bound_s - 1e-6
    assert sorted(res.tour.order) == sorted(sa.subarea_id for sa in res.partition.subareas)


def test_same_seed_same_rows_and_another_seed_a_checked_plan_of_the_same_trails():
    fields = [(i + 1, box(X0 + i * 95, Y0 + 6, X0 + i * 95 + 90, Y0 + 126)) for i in range(9)]
    roads = [(LineString([(X0 - 20, Y0), (X0 + 900, Y0)]), "track")]
    depot = Point(X0 - 20, Y0)

    def rows(res):
        return {k: [(r.geometry.wkt, r.attributes, r.m) for r in v] for k, v in mission_rows(res).items()}

    a = rows(plan_mission(fields, [], roads, depot, crs="EPSG:32654", settings=FAST))
    b = rows(plan_mission(fields, [], roads, depot, crs="EPSG:32654", settings=FAST))
    assert a == b
    other = plan_mission(fields, [], roads, depot, crs="EPSG:32654", settings=replace(FAST, seed=FAST.seed + 1))
    assert other.check.ok and other.settings.seed == FAST.seed + 1
    # another seed, another partition: still every trail flown once, and the whole farm covered
    flown = sorted(v.trail_id for p in other.plans.values() for so in p.sorties for v in so.visits)
    assert flown == sorted(t.trail_id for t in other.trails)
    assert other.check.coverage >= 0.98 and sum(sa.area for sa in other.partition.subareas) == pytest.approx(
        sum(f.area for _, f in fields), rel=1e-6)


def test_a_fleet_that_cannot_reach_gets_a_planning_error_not_a_bad_plan():
    # one field 1.2 km from the only road: no radio range can hold
    fields = [(7, box(X0, Y0 + 1200, X0 + 80, Y0 + 1280))]
    roads = [(LineString([(X0 - 20, Y0), (X0 + 300, Y0)]), "track")]
    with pytest.raises(PlanningError, match="field 7"):
        plan_mission(fields, [], roads, None, crs="EPSG:32654", settings=FAST)


def test_a_small_fleet_still_gets_a_plan_with_more_subareas():
    fields = [(1, box(X0, Y0 + 6, X0 + 170, Y0 + 166))]  # 27,200 m²: ~4,200 m of trails
    roads = [(LineString([(X0 - 20, Y0), (X0 + 300, Y0)]), "track")]
    s1 = MissionSettings(**{**FAST.__dict__, "fleet": Fleet(num_uavs=1)})
    progress = NullProgress()
    res = plan_mission(fields, [], roads, None, crs="EPSG:32654", settings=s1, progress=progress)
    assert len(res.partition.subareas) >= 2  # one tank sprays 3,600 m
    assert progress.steps == [k for k, _, _ in MISSION_STEPS]  # the named steps, in order
    assert all(len(p.sorties) == 1 for p in res.plans.values())


def test_run_trails_keeps_going_past_awkward_fields():
    fields = [(1, box(0, 0, 100, 80)), (2, box(0, 100, 200, 104)), (3, box(300, 0, 340, 40))]
    obstacles = [(9, box(295, -5, 345, 45))]
    res = run_trails(fields, obstacles, crs="EPSG:32654", swath_width=6.5)
    assert {r.attributes["field_fid"] for r in res.rows} == {1}
    assert res.warnings == (
        "field 2: the whole field (796 m²) is narrower than one swath (6.5 m) and left unsprayed (only a "
        "centre-line pass, drifting beyond the edges, could spray it).",
        "field 3: obstacles cover the whole field; nothing to spray, field skipped.",
    )
    assert res.narrow_area == pytest.approx(796, abs=1)
    assert [(f.field_fid, f.trails > 0, f.skipped) for f in res.per_field] == [
        (1, True, False), (2, False, False), (3, False, True)]
    assert res.coverage >= 0.99
