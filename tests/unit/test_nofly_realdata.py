"""Ways round the real no-fly layer north of Bayreuth (1,113 OSM buildings and woods, ../shared/data)."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from coverage_planner.core.nofly import NoFlyAreas
from tests import datasets

pytestmark = pytest.mark.realdata


def test_the_way_into_a_bay_of_a_wood_is_found():
    """A parking place 13 m from a field's trail, across a strip of wood: the one way round is 1.4 km
    along the wood's outline, whose OSM edges are nearly straight for long stretches. The tangent rule
    on the simplified node outline once lost it (and with it the whole Bayreuth plan)."""
    import shapely
    from pyproj import Transformer
    from shapely.geometry import shape

    _, crs = datasets.bayreuth_farmland()
    doc = json.loads(datasets.data_path("graphhopper_osm/north_bayreuth_nofly.geojson").read_text())
    tr = Transformer.from_crs("EPSG:4326", crs, always_xy=True)
    areas = [shapely.transform(shapely.force_2d(shape(f["geometry"])),
                               lambda xy: np.column_stack(tr.transform(xy[:, 0], xy[:, 1]))) for f in doc["features"]]
    a, b = (684825.2757490361, 5541251.568790259), (684838.512, 5541249.746)
    near = [g for g in areas if g.distance(shapely.Point(a)) < 3000]
    nf = NoFlyAreas(near, 2.0, reach=5400.0, span=1000.0)
    assert nf.blocks(a, b)
    leg = nf.leg(a, b)
    assert leg.length == pytest.approx(1414.6, abs=1.0)
    assert not any(nf.blocks(p, q) for p, q in zip(leg.path, leg.path[1:]))
    assert math.dist(leg.path[0], a) == 0 and math.dist(leg.path[-1], b) == 0
