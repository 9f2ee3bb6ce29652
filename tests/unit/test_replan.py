"""core.replan (issue 15) without QGIS: COMPLETED, the plan's layers, the ground left, the car's start,
and the rest of a small farm's plan (the sample farm's is in tests/qgis/test_replan.py)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from shapely.geometry import LineString, Point

from coverage_planner.core.errors import InputError, RoadError
from coverage_planner.core.model import Fleet, MissionSettings
from coverage_planner.core.pipeline import mission_rows, plan_mission
from coverage_planner.core.replan import (
    PlanSortieIn,
    PlanTrailIn,
    PriorPlan,
    parse_completed,
    read_plan,
    replan_mission,
    replan_tables,
    resolve_completed,
)
from tests.farms import ll, ll_box, ll_line, mini_farm

FAST = MissionSettings(fleet=Fleet(num_uavs=1), partition_population=30, partition_iterations=4, uav_population=12,
                       uav_iterations=1)


@pytest.mark.parametrize("text, whole, single", [
    ("1,2,3,4:1,4:2", (1, 2, 3), ((4, 1), (4, 2))),
    ("1-3; 5  4 : 2", (1, 2, 3, 5), ((4, 2),)),
    ("１、２，４：１", (1, 2), ((4, 1),)),  # typed on a Japanese keyboard
    ("3,3,3:1,3:1", (3,), ((3, 1),)),
    ("", (), ()),
    (None, (), ()),
])
def test_completed_is_read_as_written(text, whole, single):
    assert parse_completed(text) == (whole, single)


@pytest.mark.parametrize("bad", ["x", "1,2,x", "3-1", "4:", ":2", "4:1:2", "1.5", "2-"])
def test_a_malformed_completed_is_named(bad):
    with pytest.raises(InputError, match="COMPLETED: '.*' is neither a sub-area id") as e:
        parse_completed(bad)
    assert e.value.code == "COMPLETED_SYNTAX"


# ---------------------------------------------------------------------------- a small farm's plan


@pytest.fixture(scope="module")
def farm():
    fields, obstacles, roads, depot = mini_farm(4)
    res = plan_mission(fields, obstacles, roads, depot, crs="EPSG:4326", settings=FAST)
    rows = mission_rows(res)
    return {"fields": fields, "obstacles": obstacles, "roads": roads, "depot": depot, "res": res, "rows": rows,
            "plan": prior(rows)}


def prior(rows) -> PriorPlan:
    return PriorPlan(
        tuple(PlanSortieIn(i, r.attributes["subarea_id"], r.attributes["uav"], r.attributes["end_s"],
                           r.attributes["spray_m"], r.geometry) for i, r in enumerate(rows["UAV_PATHS"])),
        tuple(PlanTrailIn(i, r.attributes["trail_id"], r.attributes["subarea_id"], r.attributes["uav"],
                          r.attributes["length_m"], r.geometry) for i, r in enumerate(rows["TRAILS"])))


def replan(farm, completed, **kw):
    args = {"fields": farm["fields"], "obstacles": farm["obstacles"], "roads": farm["roads"], "depot": farm["depot"]}
    args.update({k: kw.pop(k) for k in list(kw) if k in args})
    return replan_mission(args["fields"], args["obstacles"], args["roads"], args["depot"], plan=farm["plan"],
                          completed=completed, crs="EPSG:4326", settings=kw.pop("settings", FAST), **kw)


def test_the_small_farm_plan_has_two_sub_areas(farm):
    assert len(farm["res"].tour.order) == 2  # what the tests below rely on


def test_completed_names_only_what_the_plan_has(farm):
    plan = read_plan(farm["plan"])
    first = farm["res"].tour.order[0]
    assert resolve_completed(f"{first}", plan).sorties == ((first, 1),)
    with pytest.raises(InputError, match=rf"COMPLETED names sortie {first}:2, but PLAN_UAV_PATHS has no sortie of "
                                         rf"UAV 2 in sub-area {first} \(its UAVs there are 1\)") as e:
        resolve_completed(f"{first}:2", plan)
    assert e.value.code == "COMPLETED_NO_SORTIE"
    with pytest.raises(InputError, match=r"COMPLETED names sub-area 9, but PLAN_UAV_PATHS has no sortie of sub-area 9 "
                                         r"\(its sub-areas are 1, 2\)"):
        resolve_completed("9:1", plan)


def test_layers_of_two_plans_are_refused(farm):
    p = farm["plan"]
    t0 = p.trails[0]
    with pytest.raises(InputError, match=r"Sortie \d:1 sprays [\d,.]+ m by PLAN_UAV_PATHS \(feature \d\) but its "
                                         r"trails in PLAN_TRAILS add up to"):
        read_plan(replace(p, trails=p.trails[1:]))
    with pytest.raises(InputError, match="PLAN_TRAILS feature 0 belongs to sub-area 7, UAV 1, but PLAN_UAV_PATHS has "
                                         "no such sortie"):
        read_plan(replace(p, trails=(replace(t0, subarea_id=7),) + p.trails[1:]))
    with pytest.raises(InputError, match=r"PLAN_UAV_PATHS has two sorties of sub-area \d, UAV 1 \(features 0 and 0\)"):
        read_plan(replace(p, sorties=p.sorties + p.sorties[:1]))
    with pytest.raises(InputError, match="PLAN_UAV_PATHS feature 0: uav is None, not a whole number"):
        read_plan(replace(p, sorties=(replace(p.sorties[0], uav=None),) + p.sorties[1:]))


def test_the_rest_of_the_small_farm(farm):
    """The first sub-area done, a field added: the rest is the other sub-area's ground and the new field,
    ids after the plan's, the car from the first sub-area's landing stop to the depot."""
    res0 = farm["res"]
    first, second = res0.tour.order
    new_field = (5, ll_box(4 * 95, 5, 4 * 95 + 60, 75))
    fields = list(farm["fields"]) + [new_field]
    rep = replan(farm, f"{first}", fields=fields)
    res = rep.mission
    assert res.check.ok
    assert [a.fid for a in rep.ground.added] == [5]
    assert min(sa.subarea_id for sa in res.partition.subareas) == 3
    assert min(t.trail_id for t in res.trails) > max(t.trail_id for t in res0.trails)
    # nothing of the first sub-area is planned again; all of the second and the new field is
    done = res0.partition.subareas[[sa.subarea_id for sa in res0.partition.subareas].index(first)].geometry
    assert sum(LineString(t.coords).intersection(done.buffer(-0.5)).length for t in res.trails) == 0.0
    g = rep.ground
    total = res0.farm.area + res.farm.fields[-1].sprayable.area  # the new field is left whole
    assert g.done_m2 == pytest.approx(done.area, rel=0.02)
    assert g.done_m2 + g.left_m2 + g.sliver_m2 == pytest.approx(total, rel=0.002)
    # the car: from the landing stop of the sortie flown, back to the depot; M from the restart
    landing = res0.stops[first].landing.point
    route = np.asarray(res.timeline.car_route)
    assert rep.start.source == "landing" and rep.start.sortie == (first, 1)
    assert np.hypot(*(route[0, :2] - landing)) < 1e-6 and route[0, 2] == 0.0
    assert np.hypot(*(route[-1, :2] - np.asarray(res0.depot))) < 1e-6
    assert res.tour.legs[0].from_subarea is None and res.tour.legs[-1].to_subarea is None
    assert rep.twice_m2 < 0.01 * rep.ground.left_m2


def test_same_inputs_same_rest(farm):
    a = replan(farm, "1:1")
    b = replan(farm, "1:1")
    ra, rb = mission_rows(a.mission), mission_rows(b.mission)
    assert {k: [(r.geometry.wkt, r.attributes, r.m) for r in v] for k, v in ra.items()} == \
           {k: [(r.geometry.wkt, r.attributes, r.m) for r in v] for k, v in rb.items()}


def test_everything_done_says_nothing_is_left(farm):
    with pytest.raises(InputError, match=r"Nothing is left to spray: COMPLETED and SPRAYED cover the fields") as e:
        replan(farm, "1,2")
    assert e.value.code == "NOTHING_LEFT"
    big = (1, ll_box(-100, -100, 600, 200))
    with pytest.raises(InputError, match="Nothing is left to spray"):
        replan(farm, "", sprayed=[big])


def test_a_car_position_off_the_roads_or_on_another_piece_is_refused(farm):
    with pytest.raises(InputError, match=r"CAR_POSITION is 3\.\d km from the nearest drivable road") as e:
        replan(farm, "1", car_position=Point(ll(150, -3000)))
    assert e.value.code == "CAR_POSITION_OFF_ROAD"
    island = (ll_line((150, -2000), (400, -2000)), "track")
    with pytest.raises(RoadError, match="CAR_POSITION is on a piece of the road network that is not connected"):
        replan(farm, "1", roads=list(farm["roads"]) + [island], car_position=Point(ll(200, -2001)))
    with pytest.raises(InputError, match="CAR_POSITION cannot be placed in the FIELDS CRS"):
        replan(farm, "1", car_position=Point(float("inf"), 0.0))


def test_a_car_position_on_the_road_is_where_the_car_starts(farm):
    rep = replan(farm, "1", car_position=Point(ll(-12, 1)))
    route = np.asarray(rep.mission.timeline.car_route)
    assert rep.start.source == "CAR_POSITION" and rep.start.snap_m < 13.0  # a road node every 25 m at most
    local = rep.mission.farm.frame.to_local(Point(ll(-12, 0)))
    assert np.hypot(route[0, 0] - local.x, route[0, 1] - local.y) < 13.0
    assert rep.mission.check.ok


def test_a_field_removed_since_the_plan_is_not_planned_and_is_said(farm):
    fields = [f for f in farm["fields"] if f[0] != 4]
    rep = replan(farm, "", fields=fields)
    field4 = next(fa for fa in farm["res"].farm.fields if fa.fid == 4)
    assert rep.ground.removed_m2 == pytest.approx(field4.sprayable.area, rel=0.05)
    assert not any(LineString(t.coords).intersects(field4.outline) for t in rep.mission.trails)
    assert rep.ground.done_m2 == 0.0 and rep.start.source == "depot"
    row = dict(next(t for t in replan_tables(rep) if t.key == "replan").rows)
    assert row["plan's ground no longer in the fields"].startswith(f"{rep.ground.removed_m2:,.0f} m²")


def test_the_plan_swath_is_read_from_its_trails_and_another_swath_width_is_refused(farm):
    """SWATH_WIDTH is the plan's or the rest is wrong (the ground done is measured with it): the plan's
    trails give its swath, and a width 1.5 m off is refused by name before anything is planned."""
    from dataclasses import replace

    from coverage_planner.core.errors import InputError
    from coverage_planner.core.geometry import local_frame
    from coverage_planner.core.replan import plan_swath, read_plan

    class _Farm:  # plan_swath needs the farm's frame only
        frame = local_frame("EPSG:4326", [g for _, g in farm["fields"]])

    assert plan_swath(_Farm, read_plan(farm["plan"])) == pytest.approx(FAST.fleet.swath_width, rel=0.02)
    wide = replace(FAST, fleet=replace(FAST.fleet, swath_width=FAST.fleet.swath_width + 1.5))
    with pytest.raises(InputError, match=r"PLAN_TRAILS's trails lie 6\.\d m apart, but SWATH_WIDTH is 8 m"):
        replan(farm, "1", settings=wide)
