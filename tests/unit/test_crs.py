"""One farm in four CRSs gets the same plan (issue 11, defect 1: Web Mercator was planned in its own metres)."""

from __future__ import annotations

import pytest
from pyproj import Transformer
from shapely.geometry import LineString, Point, box
from shapely.ops import transform

from coverage_planner.core.pipeline import mission_summary, plan_mission
from tests.unit.test_pipeline import FAST

# Three paddies north of a track near Bayreuth (50.0N 11.6E), drawn in UTM 32N metres.
X0, Y0 = 686_000.0, 5_541_000.0
FEET = "+proj=tmerc +lat_0=0 +lon_0=9 +k=0.9996 +x_0=500000 +y_0=0 +ellps=GRS80 +units=us-ft +no_defs"
CRSS = ["EPSG:25832", "EPSG:4326", "EPSG:3857", FEET]


def farm_in(crs: str):
    tr = Transformer.from_crs("EPSG:32632", crs, always_xy=True).transform

    def to(g):
        return transform(tr, g)

    fields = [(i + 1, to(box(X0 + i * 95, Y0 + 6, X0 + i * 95 + 90, Y0 + 96))) for i in range(3)]
    obstacles = [(1, to(box(X0 + 30, Y0 + 30, X0 + 42, Y0 + 40)))]
    roads = [(to(LineString([(X0 - 20, Y0), (X0 + 150, Y0), (X0 + 300, Y0)])), "track")]
    depot = to(Point(X0 + 150, Y0))
    return fields, obstacles, roads, depot


@pytest.fixture(scope="module")
def plans():
    return {crs: plan_mission(*farm_in(crs), crs=crs, settings=FAST) for crs in CRSS}


@pytest.mark.parametrize("crs", CRSS[1:])
def test_same_farm_same_plan_whatever_the_crs(plans, crs):
    ref, res = plans[CRSS[0]], plans[crs]
    assert res.farm.frame.local_crs.to_epsg() in (25832, 32632)  # planned in ground metres
    a, b = mission_summary(ref), mission_summary(res)
    assert b["SORTIE_COUNT"] == a["SORTIE_COUNT"]
    assert b["SUBAREA_COUNT"] == a["SUBAREA_COUNT"]
    trail_a = sum(t.length for t in ref.trails)
    trail_b = sum(t.length for t in res.trails)
    assert trail_b == pytest.approx(trail_a, rel=5e-3)
    assert b["MISSION_TIME_S"] == pytest.approx(a["MISSION_TIME_S"], rel=5e-3)
    assert b["COVERAGE"] == pytest.approx(a["COVERAGE"], abs=5e-3)
