"""PARTITION on real fields: fiboa de_sh (car parks anywhere) and Bayreuth farmland with its roads."""

from __future__ import annotations

import numpy as np
import pytest
import shapely

from coverage_planner.core.model import Fleet
from coverage_planner.core.partition import partition_farm
from coverage_planner.core.roads import build_road_graph
from tests import datasets
from tests.unit.test_partition import assert_feasible, assert_tiles

#: OSM classes a car cannot use (the brief's list; roads.DRIVABLE_HIGHWAYS excludes them too).
NOT_DRIVABLE = {"footway", "path", "cycleway", "steps", "bridleway", "pedestrian"}

#: Smaller GA than the paper's 200 x 15 to keep the suite fast; the benchmark runs the paper's.
GA = dict(population=60, iterations=8)


@pytest.mark.realdata
def test_de_sh_every_subarea_feasible():
    fields = datasets.fiboa("de_sh")
    farm = shapely.union_all([f.polygon for f in fields])
    fleet = Fleet()
    res = partition_farm([(f.name, f.polygon) for f in fields], fleet, seed=0, **GA)
    assert res.n_final >= res.n_initial == 54
    assert_tiles(res, farm)
    assert_feasible(res, fleet)


@pytest.mark.realdata
def test_bayreuth_farmland_with_road_stops_every_subarea_feasible():
    fields, crs = datasets.bayreuth_farmland()
    assert len(fields) == 162
    roads = [(g, hw) for g, hw in datasets.bayreuth_roads(crs) if hw not in NOT_DRIVABLE]
    graph = build_road_graph(roads)
    stops = graph.xy[graph.parking]
    assert len(stops) > 1000
    farm = shapely.union_all([f.polygon for f in fields])
    fleet = Fleet()
    res = partition_farm([(f.name, f.polygon) for f in fields], fleet, stop_candidates=stops, seed=0, **GA)
    assert res.n_final >= res.n_initial == 63
    assert_tiles(res, farm)
    assert_feasible(res, fleet, np.asarray(stops))
