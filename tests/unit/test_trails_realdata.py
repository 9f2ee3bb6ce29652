"""Offset trails on real field boundaries: Fields2Cover's test fields and fiboa's de_sh and dk
subsets (inner rings are obstacles). Coverage is area-weighted over each data set."""

from __future__ import annotations

import pytest
from shapely.geometry import LineString

from coverage_planner.core.trails import coverage_stats, offset_trails
from tests import datasets

W = 6.5
LOADERS = {
    "fields2cover": datasets.fields2cover,
    "fiboa_de_sh": lambda: datasets.fiboa("de_sh"),
    "fiboa_dk": lambda: datasets.fiboa("dk"),
}


@pytest.mark.realdata
@pytest.mark.parametrize("name", sorted(LOADERS))
def test_offset_trails_cover_real_fields(name):
    fields = LOADERS[name]()
    assert len(fields) == (4 if name == "fields2cover" else 100)
    cov_num = cov_den = over_num = spray_den = 0.0
    low = []
    for f in fields:
        res = offset_trails(f.polygon, W, field_id=f.name)
        assert not res.skipped, f.name
        grown = f.polygon.buffer(1e-6)
        for t in res.trails:
            assert grown.covers(LineString(t.coords)), f"{f.name}: trail {t.trail_id} leaves the field"
        cs = coverage_stats(f.polygon, res.trails, W)
        cov_num += cs.coverage * cs.coverable_area
        cov_den += cs.coverable_area
        over_num += cs.overspray * cs.sprayable_area
        spray_den += cs.sprayable_area
        if f.polygon.area >= 5000 and cs.coverage < 0.98:
            low.append((f.name, round(cs.coverage, 4)))
    coverage, overspray = cov_num / cov_den, over_num / spray_den
    assert coverage >= 0.995, (name, coverage)
    assert overspray <= 0.002, (name, overspray)
    assert not low, f"{name}: fields of 5,000 m² or more below 0.98 coverage: {low}"
