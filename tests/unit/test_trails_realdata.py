"""Trails on real field boundaries: Fields2Cover's test fields and fiboa's de_sh and dk subsets
(inner rings are obstacles), and the committed sample farm. Coverage is area-weighted over each
data set."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from shapely.geometry import LineString, shape

from coverage_planner.core.geometry import prepare_farm
from coverage_planner.core.trails import coverage_stats, offset_trails, zigzag_trails
from tests import datasets

W = 6.5
LOADERS = {
    "fields2cover": datasets.fields2cover,
    "fiboa_de_sh": lambda: datasets.fiboa("de_sh"),
    "fiboa_dk": lambda: datasets.fiboa("dk"),
}
SAMPLE_FARM = Path(__file__).resolve().parents[1] / "data" / "sample_farm"


def _check(fields, plan) -> tuple[float, float, list]:
    """Plan every (name, polygon) with ``plan``; check that no trail leaves its field. Returns the
    area-weighted coverage and overspray, and the fields of 5,000 m² or more below 0.98 coverage."""
    cov_num = cov_den = over_num = spray_den = 0.0
    low = []
    for name, poly in fields:
        res = plan(poly, name)
        assert not res.skipped, name
        grown = poly.buffer(1e-6)
        for t in res.trails:
            assert grown.covers(LineString(t.coords)), f"{name}: {t.kind} trail {t.trail_id} leaves the field"
        cs = coverage_stats(poly, res.trails, W)
        cov_num += cs.coverage * cs.coverable_area
        cov_den += cs.coverable_area
        over_num += cs.overspray * cs.sprayable_area
        spray_den += cs.sprayable_area
        if poly.area >= 5000 and cs.coverage < 0.98:
            low.append((name, round(cs.coverage, 4)))
    return cov_num / cov_den, over_num / spray_den, low


def _real(name: str) -> list[tuple[str, object]]:
    fields = LOADERS[name]()
    assert len(fields) == (4 if name == "fields2cover" else 100)
    return [(f.name, f.polygon) for f in fields]


#: pattern: (plan, least area-weighted coverage)
PATTERNS = {
    "offset": (lambda p, fid: offset_trails(p, W, field_id=fid), 0.995),
    "zigzag": (lambda p, fid: zigzag_trails(p, W, field_id=fid), 0.99),  # with its headland
}


@pytest.mark.realdata
@pytest.mark.parametrize("pattern", sorted(PATTERNS))
@pytest.mark.parametrize("name", sorted(LOADERS))
def test_trails_cover_real_fields(name, pattern):
    plan, least = PATTERNS[pattern]
    coverage, overspray, low = _check(_real(name), plan)
    assert coverage >= least, (name, pattern, coverage)
    assert overspray <= 0.002, (name, pattern, overspray)
    assert not low, f"{name}, {pattern}: fields of 5,000 m² or more below 0.98 coverage: {low}"


def test_zigzag_with_headland_covers_the_sample_farm():
    if not (SAMPLE_FARM / "fields.geojson").exists():
        pytest.skip(f"{SAMPLE_FARM} has no fields.geojson")

    def layer(name: str) -> list[tuple[object, object]]:
        doc = json.loads((SAMPLE_FARM / name).read_text(encoding="utf-8"))
        feats = doc["features"]
        return [(f["properties"].get("name") or f["properties"]["fid"], shape(f["geometry"])) for f in feats]

    farm = prepare_farm(layer("fields.geojson"), layer("obstacles.geojson"), crs="EPSG:4326")
    fields = [(fa.fid, fa.sprayable) for fa in farm.fields if not fa.sprayable.is_empty]
    assert len(fields) == 65
    coverage, overspray, low = _check(fields, PATTERNS["zigzag"][0])
    assert coverage >= 0.99, coverage
    assert overspray <= 0.002, overspray
    assert not low, f"fields of 5,000 m² or more below 0.98 coverage: {low}"
