"""Litres per hectare (issue 10, item 1): the tank in litres, in every stage and in the checker."""

from __future__ import annotations

import math

import pytest
from shapely.geometry import LineString, Point, box

from coverage_planner.core.errors import FleetError
from coverage_planner.core.model import Fleet
from coverage_planner.core.pipeline import plan_mission
from tests.unit.test_pipeline import FAST

X0, Y0 = 500_000.0, 4_180_000.0


def test_tank_in_litres_hand_computed():
    f = Fleet(application_rate=10.0)  # 16 L at 10 L/ha over a 6.5 m swath
    assert f.tank_spray_length == pytest.approx(16 * 10_000 / (10 * 6.5))  # 2,461.5 m
    assert f.spray_length == pytest.approx(2461.538, abs=1e-3)  # tighter than SPRAY_TIME's 3,600 m
    assert f.litres(1000.0) == pytest.approx(1000 * 6.5 * 10 / 10_000)  # 6.5 L
    assert Fleet(application_rate=3.0).spray_length == pytest.approx(3600.0)  # 8,205 m by litres: time binds
    off = Fleet()
    assert off.spray_length == 3600.0 and math.isinf(off.tank_spray_length)
    assert off.litres(1800.0) == pytest.approx(8.0)  # half the spraying time, half the tank


@pytest.mark.parametrize("kw, msg", [
    ({"tank_volume": 0.0}, "TANK_VOLUME must be a number greater than 0"),
    ({"tank_volume": -4.0}, "TANK_VOLUME must be a number greater than 0"),
    ({"application_rate": -1.0}, "APPLICATION_RATE must be 0 \\(off\\)"),
    ({"application_rate": float("nan")}, "APPLICATION_RATE must be 0 \\(off\\)"),
])
def test_bad_tank_figures_are_named(kw, msg):
    with pytest.raises(FleetError, match=msg):
        Fleet(**kw)


def _farm(n: int = 6):
    fields = [(i + 1, box(X0 + i * 95, Y0 + 6, X0 + i * 95 + 90, Y0 + 126)) for i in range(n)]
    roads = [(LineString([(X0 - 20, Y0), (X0 + n * 95 + 20, Y0)]), "track")]
    return fields, roads, Point(X0 - 20, Y0)


def test_a_binding_rate_gives_more_sorties_each_within_one_tank():
    fields, roads, depot = _farm()
    off = plan_mission(fields, [], roads, depot, crs="EPSG:32654", settings=FAST)
    fleet = Fleet(application_rate=40.0)  # 16 L sprays 615 m
    from dataclasses import replace

    on = plan_mission(fields, [], roads, depot, crs="EPSG:32654", settings=replace(FAST, fleet=fleet))
    sorties = [s for p in on.plans.values() for s in p.sorties]
    assert on.check.ok
    assert max(s.spray_length for s in sorties) <= fleet.tank_spray_length + 1e-6
    assert max(fleet.litres(s.spray_length) for s in sorties) <= 16.0 + 1e-9
    assert len(sorties) > sum(len(p.sorties) for p in off.plans.values())
    total = sum(fleet.litres(s.spray_length) for s in sorties)
    assert total == pytest.approx(sum(t.length for t in on.trails) * 6.5 * 40 / 10_000)


def test_a_rate_whose_tank_cannot_spray_one_run_names_a_rate_that_works():
    fields, roads, depot = _farm(2)  # 120 m long edges: a straight run of 113.5 m
    with pytest.raises(FleetError, match=r"APPLICATION_RATE 300 L/ha lets one 16 L tank spray 82 m .* "
                                         r"at most 216\.\d L/ha works"):
        plan_mission(fields, [], roads, depot, crs="EPSG:32654", settings=FAST.__class__(
            **{**FAST.__dict__, "fleet": Fleet(application_rate=300.0)}))


def test_reserve_is_never_planned():
    f = Fleet(reserve=20.0, acceleration=0.0)  # 15 min at 6 m/s = 5,400 m, 20 % kept: 4,320 m
    assert f.flight_length == pytest.approx(4320.0)
    assert Fleet().flight_length == 5400.0
    assert f.sortie_violations(1000.0, 4400.0) == ["flies 4,400 m but one battery flies 4,320 m"]
    for bad in (-1.0, 95.0, float("nan")):
        with pytest.raises(FleetError, match="RESERVE must be between 0 and 90 %"):
            Fleet(reserve=bad)
