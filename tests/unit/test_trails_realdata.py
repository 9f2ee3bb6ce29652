"""Trails on real field boundaries: Fields2Cover's test fields and fiboa's de_sh and dk subsets
(inner rings are obstacles), and the committed sample farm. Coverage is area-weighted over each
data set."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from shapely.geometry import LineString, shape

from coverage_planner.core.geometry import prepare_farm
from coverage_planner.core.trails import coverage_stats, offset_trails, trail_metrics, zigzag_trails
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


def _sample_farm() -> list[tuple[object, object]]:
    if not (SAMPLE_FARM / "fields.geojson").exists():
        pytest.skip(f"{SAMPLE_FARM} has no fields.geojson")

    def layer(name: str) -> list[tuple[object, object]]:
        doc = json.loads((SAMPLE_FARM / name).read_text(encoding="utf-8"))
        feats = doc["features"]
        return [(f["properties"].get("name") or f["properties"]["fid"], shape(f["geometry"])) for f in feats]

    farm = prepare_farm(layer("fields.geojson"), layer("obstacles.geojson"), crs="EPSG:4326")
    fields = [(fa.fid, fa.sprayable) for fa in farm.fields if not fa.sprayable.is_empty]
    assert len(fields) == 65
    return fields


@pytest.mark.parametrize("pattern", sorted(PATTERNS))
def test_trails_cover_the_sample_farm(pattern):
    plan, least = PATTERNS[pattern]
    coverage, overspray, low = _check(_sample_farm(), plan)
    assert coverage >= least, coverage
    assert overspray <= 0.002, overspray
    assert not low, f"fields of 5,000 m² or more below 0.98 coverage: {low}"


def _totals(fields, **options) -> tuple[float, float, int, int, float]:
    """Coverage of the loops alone and with their centre passes (area-weighted), centre passes, turns
    and length of ``offset_trails`` over ``fields``."""
    alone = both = den = length = 0.0
    centre = turns = 0
    for name, poly in fields:
        trails = offset_trails(poly, W, field_id=name, **options).trails
        loops = [t for t in trails if t.kind == "loop"]
        cs, cl = coverage_stats(poly, trails, W), coverage_stats(poly, loops, W)
        both += cs.coverage * cs.coverable_area
        alone += cl.coverage * cl.coverable_area
        den += cs.coverable_area
        centre += len(trails) - len(loops)
        turns += sum(trail_metrics(t.coords, t.closed).turns for t in trails)
        length += sum(t.length for t in trails)
    return alone / den, both / den, centre, turns, length


@pytest.mark.parametrize("name", ["fields2cover", "sample farm"])
def test_pulled_corners_cover_more_with_fewer_trails(name):
    """Against plain mitred loops: the loops alone cover more than plain loops with their centre passes,
    with at most 60 % of the centre passes (19 -> 3 on the Fields2Cover fields, 49 -> 28 on the sample
    farm), no more turns, and at most 4 % more length (the detours round the corners)."""
    fields = _sample_farm() if name == "sample farm" else _real(name)
    alone, both, centre, turns, length = _totals(fields)
    alone0, both0, centre0, turns0, length0 = _totals(fields, pull_corners=False)
    assert alone > both0 > alone0, (alone, both0, alone0)
    assert both > both0 + 0.001, (both, both0)
    assert centre <= 0.6 * centre0, (centre, centre0)
    assert turns <= turns0, (turns, turns0)
    assert length0 < length <= 1.04 * length0, (length, length0)
