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
    g = box(500000, 5000000, 500010, 5000010)  # on the zone's central meridian: scale 0.9996
    frame = local_frame("EPSG:25832", [g])
    assert frame.identity
    assert frame.to_local(g) is g


# The same 100 m x 100 m square of ground near 50.0N 11.5E (Bayreuth) in four CRSs.
SQUARE_LL = [(11.5, 50.0), (11.5 + 100 / 71_700, 50.0), (11.5 + 100 / 71_700, 50.0 + 100 / 111_230),
             (11.5, 50.0 + 100 / 111_230)]
FEET = "+proj=tmerc +lat_0=0 +lon_0=9 +k=0.9996 +x_0=500000 +y_0=0 +ellps=GRS80 +units=us-ft +no_defs"


def _square_in(crs: str) -> Polygon:
    from pyproj import Transformer

    tr = Transformer.from_crs("EPSG:4326", crs, always_xy=True)
    return Polygon([tr.transform(x, y) for x, y in SQUARE_LL])


def _ground_area(g: Polygon, crs: str) -> float:
    """Geodesic area (m²) on the WGS 84 ellipsoid: the ground truth, free of any projection."""
    from pyproj import Geod, Transformer
    from shapely.ops import transform

    ll = transform(Transformer.from_crs(crs, "EPSG:4326", always_xy=True).transform, g)
    return abs(Geod(ellps="WGS84").geometry_area_perimeter(ll)[0])


@pytest.mark.parametrize("crs", ["EPSG:4326", "EPSG:3857", "EPSG:25832", FEET])
def test_every_crs_is_planned_in_ground_metres(crs):
    # Web Mercator's metres are 1.556x too long at 50N: planning in them was defect 1 of issue 11.
    g = _square_in(crs)
    frame = local_frame(crs, [g])
    loc = frame.to_local(g)
    assert loc.area == pytest.approx(_ground_area(g, crs), rel=1e-3)
    assert frame.to_input(loc).equals_exact(g, 1e-6 * max(abs(c) for c in g.bounds))


def test_web_mercator_and_far_grids_are_replanned_in_utm():
    assert local_frame("EPSG:3857", [_square_in("EPSG:3857")]).local_crs.to_epsg() == 32632
    # ETRS89 / UTM 32N used 9 degrees east of its zone (scale 1.007): replanned in zone 34
    far = box(1_200_000, 5_530_000, 1_200_100, 5_530_100)
    frame = local_frame("EPSG:25832", [far])
    assert frame.local_crs.to_epsg() == 32634
    assert frame.to_local(far).area == pytest.approx(_ground_area(far, "EPSG:25832"), rel=1e-3)
    assert abs(far.area / _ground_area(far, "EPSG:25832") - 1) > 1e-2  # the grid's own metres are off
    # LAEA Europe near its centre is kept; far from it (scale error > 0.1 %) it is not
    assert local_frame("EPSG:3035", [box(4321000, 3210000, 4321100, 3210100)]).identity
    assert not local_frame("EPSG:3035", [box(6321000, 1210000, 6321100, 1210100)]).identity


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
    x0, y0 = 500_000, 4_180_000  # UTM 54N near its central meridian: kept as the planning frame
    field = Polygon(box(x0, y0, x0 + 100, y0 + 100).exterior.coords,
                    [box(x0 + 10, y0 + 10, x0 + 20, y0 + 20).exterior.coords])
    multi = MultiPolygon([box(x0 + 200, y0, x0 + 250, y0 + 50), box(x0 + 300, y0, x0 + 350, y0 + 50)])
    obstacle = Point(x0 + 50, y0 + 50).buffer(10)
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
