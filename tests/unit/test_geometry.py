"""Geometry preparation: local metric frame, cleaning, obstacle subtraction."""

from __future__ import annotations

import pytest
from shapely.geometry import LineString, MultiPolygon, Point, Polygon, box

from coverage_planner.core.errors import GeometryError, InputError
from coverage_planner.core.geometry import (
    clean_polygon,
    coverable,
    local_frame,
    prepare_farm,
    utm_crs_for,
)


def test_utm_zone_for_niigata_and_south():
    assert utm_crs_for(138.9, 37.8).to_epsg() == 32654
    assert utm_crs_for(-58.4, -34.6).to_epsg() == 32721
    assert utm_crs_for(11.5, 50.0).to_epsg() == 32632


def test_geographic_input_planned_in_utm_and_returned_in_input_crs():
    # ~100 m x 100 m square near 37.8N 138.9E
    sq = box(138.9, 37.8, 138.9 + 100 / 88_000, 37.8 + 100 / 111_000)
    frame = local_frame("EPSG:4326", [sq])
    assert frame.local_crs.to_epsg() == 32654
    loc = frame.to_local(sq)
    assert loc.area == pytest.approx(100 * 100, rel=0.02)
    back = frame.to_input(loc)
    assert back.equals_exact(sq, 1e-9)


def test_metric_projected_crs_kept_as_is():
    frame = local_frame("EPSG:25832", [box(0, 0, 10, 10)])
    assert frame.identity
    g = box(500000, 5000000, 500010, 5000010)
    assert frame.to_local(g) is g


def test_feet_crs_is_replanned_in_metres():
    # NAD83 / Illinois East (ftUS): not metric, so planning goes to UTM
    g = box(1_000_000, 1_000_000, 1_000_328, 1_000_328)  # ~100 m square in US feet
    frame = local_frame("EPSG:3435", [g])
    assert not frame.identity
    assert frame.to_local(g).area == pytest.approx(100 * 100, rel=0.01)


def test_missing_crs_is_rejected_with_advice():
    with pytest.raises(InputError, match="no CRS"):
        local_frame(None, [box(0, 0, 1, 1)])


def test_bowtie_is_repaired_and_reported():
    bowtie = Polygon([(0, 0), (10, 10), (10, 0), (0, 10), (0, 0)])
    res = clean_polygon(bowtie, "FIELDS feature 7")
    assert res.repaired
    assert res.geometry.is_valid
    assert res.geometry.area == pytest.approx(50.0)
    assert "FIELDS feature 7" in res.note and "repaired" in res.note


def test_empty_and_wrong_type_are_rejected_by_name():
    with pytest.raises(GeometryError, match="FIELDS feature 3 has no geometry"):
        clean_polygon(None, "FIELDS feature 3")
    with pytest.raises(GeometryError, match="FIELDS feature 4 has no geometry"):
        clean_polygon(Polygon(), "FIELDS feature 4")
    with pytest.raises(GeometryError, match="LineString, not a polygon"):
        clean_polygon(LineString([(0, 0), (1, 1)]), "FIELDS feature 5")
    with pytest.raises(GeometryError, match="no area"):
        clean_polygon(Polygon([(0, 0), (1, 1), (2, 2), (0, 0)]), "FIELDS feature 6")


def test_prepare_farm_subtracts_obstacles_and_keeps_holes_and_parts():
    field = Polygon(box(0, 0, 100, 100).exterior.coords, [box(10, 10, 20, 20).exterior.coords])
    multi = MultiPolygon([box(200, 0, 250, 50), box(300, 0, 350, 50)])
    obstacle = Point(50, 50).buffer(10)
    farm = prepare_farm([(1, field), (2, multi)], [(9, obstacle)], crs="EPSG:32654")
    f1, f2 = farm.fields
    assert f1.sprayable.area == pytest.approx(100 * 100 - 100 - obstacle.area, rel=1e-6)
    assert len(f2.sprayable.geoms) == 2
    assert farm.area == pytest.approx(f1.sprayable.area + 2 * 2500)


def test_prepare_farm_rejects_empty_layer():
    with pytest.raises(InputError, match="FIELDS layer has no features"):
        prepare_farm([], crs="EPSG:32654")


def test_coverable_is_opening_by_half_swath():
    # a 4 m wide neck joins two squares: with a 6.5 m swath the neck is not coverable
    shape = box(0, 0, 30, 30).union(box(30, 13, 60, 17)).union(box(60, 0, 90, 30))
    cov = coverable(shape, 6.5)
    assert cov.area < shape.area
    assert not cov.intersects(box(40, 13, 50, 17))
    assert cov.contains(Point(15, 15))


def test_metres_labelled_as_degrees_are_rejected():
    with pytest.raises(InputError, match="not longitudes and latitudes"):
        local_frame("EPSG:4326", [box(500000, 4000000, 500100, 4000100)])
