"""Outputs appear whole or not at all (issue 11): staged in a hidden folder, moved into place at the end."""

from __future__ import annotations

import pytest
from qgis.core import QgsProcessingContext, QgsProcessingException, QgsProcessingFeedback, QgsVectorLayer

from tests.farms import mini_farm

from .test_stages import FAST_PART, layers

pytestmark = pytest.mark.qgis


@pytest.fixture(scope="module")
def farm():
    fields, obstacles, roads, depot = mini_farm(3)
    return layers(fields, obstacles, roads, depot)


def _run(provider, params, context=None):
    import processing

    return processing.run("coverageplanner:partitionfarm", params, context=context or QgsProcessingContext(),
                          feedback=QgsProcessingFeedback())


def test_a_run_that_fails_while_writing_leaves_nothing_and_keeps_the_old_files(provider, farm, tmp_path):
    old = tmp_path / "subareas.gpkg"
    old.write_bytes(b"yesterday's plan")
    params = {"FIELDS": farm["FIELDS"], "ROADS": farm["ROADS"], "NUM_UAVS": 1, **FAST_PART,
              "SUBAREAS": str(old), "STOPS": "/dev/null/stops.gpkg"}  # the second output cannot be made
    with pytest.raises(QgsProcessingException):
        _run(provider, params)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["subareas.gpkg"]  # no hidden folder left
    assert old.read_bytes() == b"yesterday's plan"  # the previous file is untouched


def test_a_finished_run_moves_every_file_into_place(provider, farm, tmp_path):
    from qgis.core import QgsProcessingOutputLayerDefinition, QgsProject

    ctx = QgsProcessingContext()
    ctx.setProject(QgsProject.instance())
    stops = QgsProcessingOutputLayerDefinition(str(tmp_path / "stops.gpkg"), QgsProject.instance())  # "open it"
    res = _run(provider, {"FIELDS": farm["FIELDS"], "ROADS": farm["ROADS"], "NUM_UAVS": 1, **FAST_PART,
                          "SUBAREAS": str(tmp_path / "sub.shp"), "STOPS": stops}, ctx)
    names = sorted(p.name for p in tmp_path.iterdir())
    assert not [n for n in names if n.startswith(".")], names
    assert {"sub.shp", "sub.dbf", "sub.shx", "sub.prj", "stops.gpkg"} <= set(names)
    assert QgsVectorLayer(res["SUBAREAS"], "s", "ogr").featureCount() == res["SUBAREA_COUNT"]
    # the desktop loads the final files, not the staged ones
    assert list(ctx.layersToLoadOnCompletion()) == [str(tmp_path / "stops.gpkg")]
