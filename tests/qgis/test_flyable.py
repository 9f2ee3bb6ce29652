"""Flyable sorties through planmission (issue 10, items 2 and 3): NO_FLY, CLEARANCE, ACCELERATION.

The outputs are read back with OGR and measured with pyproj and shapely, not with the planner.
"""

from __future__ import annotations

import numpy as np
import pytest
import shapely
from osgeo import ogr
from pyproj import Transformer
from qgis.core import QgsProcessingException
from shapely.geometry import Point

from coverage_planner.core.checker import envelope_flight_s
from tests.farms import ll_box, mini_farm

from .test_plan_mission import FAST, layers_of, memory_layer, outputs

pytestmark = pytest.mark.qgis

UTM = Transformer.from_crs("EPSG:4326", "EPSG:32654", always_xy=True)
#: A machine shed inside field 2, a tree line along the gap between fields 2 and 3, a barn south of the track.
NO_FLY = [ll_box(120, 30, 140, 45), ll_box(186, 3, 189, 74), ll_box(250, -15, 270, -5)]


def _utm(g):
    return shapely.transform(g, lambda xy: np.column_stack(UTM.transform(xy[:, 0], xy[:, 1])))


def _params(tmp_path, no_fly=NO_FLY, **extra):
    fl, ob, rd, dp = layers_of(*mini_farm(4))
    nf = memory_layer("Polygon", "EPSG:4326", [g.wkt for g in no_fly], name="nofly")
    return {"FIELDS": fl, "OBSTACLES": ob, "ROADS": rd, "DEPOT": dp, "NO_FLY": nf, "SEED": 1, **FAST,
            **outputs(tmp_path), **extra}


@pytest.fixture(scope="module")
def planned(tmp_path_factory, run_alg):
    tmp = tmp_path_factory.mktemp("flyable")
    res, fb = run_alg("planmission", _params(tmp, CLEARANCE=3.0))
    return res, fb


def _sorties(path):
    ds = ogr.Open(path)  # read back with OGR, not with the code that wrote it
    out = []
    for f in ds.GetLayer(0):
        g = f.GetGeometryRef()
        pts = [g.GetPoint(i) for i in range(g.GetPointCount())]
        ms = [g.GetM(i) for i in range(g.GetPointCount())]
        out.append((f.GetField("start_s"), f.GetField("end_s"), f.GetField("speed_mps"), pts, ms))
    return out


def test_no_uav_path_comes_within_the_clearance_of_a_no_fly_area(planned):
    res, _ = planned
    areas = [_utm(a) for a in NO_FLY]
    sorties = _sorties(res["UAV_PATHS"])
    assert sorties
    worst = min(shapely.LineString([UTM.transform(x, y) for x, y, *_ in pts]).distance(a)
                for *_, pts, _ in sorties for a in areas)
    assert worst >= 3.0 - 0.1
    ds = ogr.Open(res["STOPS"])
    for f in ds.GetLayer(0):
        p = Point(UTM.transform(f.GetGeometryRef().GetX(), f.GetGeometryRef().GetY()))
        assert min(p.distance(a) for a in areas) >= 3.0 - 0.1


def test_m_values_follow_the_corner_model_and_fit_one_battery(planned):
    res, _ = planned
    for start, end, speed, pts, ms in _sorties(res["UAV_PATHS"]):
        assert speed == 6.0
        assert ms[0] == pytest.approx(start, abs=1e-3) and ms[-1] == pytest.approx(end, abs=1e-3)
        assert all(b >= a for a, b in zip(ms, ms[1:]))
        xy = [UTM.transform(x, y) for x, y, *_ in pts]
        # the checker's own envelope (not the planner's passes) gives the same flight time
        assert end - start == pytest.approx(envelope_flight_s(xy, 6.0, 2.5), abs=0.5)
        assert end - start <= 15 * 60 + 0.05
        length = shapely.LineString(xy).length
        assert end - start > length / 6.0  # braking for corners makes it slower than constant speed


def test_the_shed_inside_a_field_is_not_sprayed(planned):
    res, _ = planned
    shed = _utm(NO_FLY[0]).buffer(3.0)
    ds = ogr.Open(res["TRAILS"])
    for f in ds.GetLayer(0):
        g = f.GetGeometryRef()
        line = shapely.LineString([UTM.transform(*g.GetPoint_2D(i)) for i in range(g.GetPointCount())])
        assert line.distance(shed) > 0.0


def test_the_papers_model_is_quicker_than_braking_for_corners(planned, run_alg, tmp_path):
    res, _ = planned
    paper, _ = run_alg("planmission", _params(tmp_path, CLEARANCE=3.0, ACCELERATION=0.0))
    flight = sum(e - s for s, e, *_ in _sorties(res["UAV_PATHS"]))
    flight0 = sum(e - s for s, e, *_ in _sorties(paper["UAV_PATHS"]))
    assert flight > flight0


@pytest.mark.parametrize("extra, msg", [
    ({"ACCELERATION": -1.0}, r"ACCELERATION must be 0 \(the paper's constant speed\)"),
    ({"ACCELERATION": 250.0}, r"ACCELERATION is 250 m/s²"),
    ({"CLEARANCE": -2.0}, r"CLEARANCE must be 0 or more metres"),
])
def test_bad_fleet_values_are_named(run_alg, tmp_path, extra, msg):
    with pytest.raises(QgsProcessingException, match=msg):
        run_alg("planmission", _params(tmp_path, **extra))
    assert not any(tmp_path.iterdir())


def test_a_depot_inside_a_no_fly_area_is_refused(run_alg, tmp_path):
    _, _, _, depot = mini_farm(4)
    x, y = depot.x, depot.y
    around = shapely.box(x - 1e-4, y - 1e-4, x + 1e-4, y + 1e-4)
    with pytest.raises(QgsProcessingException, match=r"The DEPOT point lies within CLEARANCE \(2 m\) of a NO_FLY"):
        run_alg("planmission", _params(tmp_path, no_fly=NO_FLY + [around]))
    assert not any(tmp_path.iterdir())


def test_a_field_walled_in_is_refused_by_name(run_alg, tmp_path):
    ring = ll_box(-10, -3, 100, 85).difference(ll_box(-6, 2, 96, 80))  # a wood all round field 1
    with pytest.raises(QgsProcessingException, match=r"FIELDS feature 1: the NO_FLY areas.*close every way"):
        run_alg("planmission", _params(tmp_path, no_fly=[ring]))
    assert not any(tmp_path.iterdir())
