"""planmission's NO_SPRAY layer: what of each field is not sprayed, and why (issue 13: hatched in the maps)."""

from __future__ import annotations

from dataclasses import replace

import pytest
from shapely.geometry import MultiPolygon
from shapely.geometry import box as _box

from coverage_planner.core.geometry import as_multipolygon, prepare_farm
from coverage_planner.core.outputs import MISSION_LAYERS, NO_SPRAY_KINDS, no_spray_rows


def box(x0, y0, x1, y1):
    """A box in metres near UTM 54N's central meridian (where the local frame is the layer's own)."""
    return _box(500_000 + x0, 4_000_000 + y0, 500_000 + x1, 4_000_000 + y1)


def test_no_spray_parts_by_cause_add_up_to_what_is_not_sprayed():
    field = box(0, 0, 200, 100)
    obstacle = box(20, 20, 40, 30)  # 200 m²
    no_fly = box(150, -10, 210, 40)  # a wood over the field's south-east corner
    farm = prepare_farm([(5, field)], [(1, obstacle)], crs="EPSG:32654", no_fly=[(1, no_fly)], no_fly_grow=2.0)
    assert farm.frame.identity
    fa = farm.fields[0]
    # a part the NO_FLY areas wall in is left out of the sprayable area by the pipeline: here by hand
    walled = box(100, 90, 110, 100)
    farm = replace(farm, fields=(replace(fa, sprayable=as_multipolygon(fa.sprayable.difference(walled))),))
    rows = no_spray_rows(farm, 2.0, farm.frame)
    got = {r.attributes["kind"]: r for r in rows}
    assert list(got) == list(NO_SPRAY_KINDS)
    assert all(r.attributes["field_fid"] == 5 for r in rows)
    assert got["obstacle"].attributes["area_m2"] == pytest.approx(200.0)
    assert got["no_fly"].attributes["area_m2"] == pytest.approx(52 * 42, rel=1e-6)  # the wood grown by 2 m, mitred
    assert got["walled_in"].attributes["area_m2"] == pytest.approx(100.0)
    assert got["obstacle"].geometry.equals(MultiPolygon([obstacle]))
    left = farm.fields[0].outline.difference(farm.fields[0].sprayable).area
    assert sum(r.attributes["area_m2"] for r in rows) == pytest.approx(left, abs=0.05)
    assert MISSION_LAYERS["NO_SPRAY"].names == ("field_fid", "kind", "area_m2")


def test_a_field_with_nothing_left_out_has_no_row():
    farm = prepare_farm([(1, box(0, 0, 50, 50))], crs="EPSG:32654")
    assert no_spray_rows(farm, 2.0, farm.frame) == []
