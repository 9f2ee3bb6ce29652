"""Styled outputs (issue 13): every output carries its look, in the file and when loaded."""

from __future__ import annotations

import shutil

import pytest
from qgis.core import (
    QgsCategorizedSymbolRenderer,
    QgsProcessingContext,
    QgsProcessingFeedback,
    QgsProcessingOutputLayerDefinition,
    QgsProject,
    QgsPropertyCollection,
    QgsSingleSymbolRenderer,
    QgsSymbolLayer,
    QgsVectorLayer,
)
from qgis.PyQt.QtGui import QColor

from tests.farms import mini_farm

from .conftest import ROOT
from .test_plan_mission import FAST, OUTS, layers_of

pytestmark = pytest.mark.qgis


def _plan(tmp_path, context=None, **dest):
    import processing

    fl, ob, rd, dp = layers_of(*mini_farm(3))
    outs = {k: dest.get(k, str(tmp_path / f"{k.lower()}.gpkg")) for k in OUTS + ("NO_SPRAY",)}
    outs.update({k: v for k, v in dest.items() if k not in outs})
    fb = QgsProcessingFeedback()
    warnings: list[str] = []
    fb.pushWarning = warnings.append  # type: ignore[method-assign]
    res = processing.run("coverageplanner:planmission", {"FIELDS": fl, "OBSTACLES": ob, "ROADS": rd, "DEPOT": dp,
                                                         **FAST, **outs}, context=context or QgsProcessingContext(),
                         feedback=fb)
    return res, warnings


def _renderer_of_file(path: str):
    lyr = QgsVectorLayer(path, "out", "ogr")  # loads the GeoPackage's default style, as a user's QGIS does
    assert lyr.isValid()
    return lyr


def test_every_output_file_carries_its_style(provider, tmp_path):
    res, _ = _plan(tmp_path)
    sub = _renderer_of_file(res["SUBAREAS"])
    assert isinstance(sub.renderer(), QgsSingleSymbolRenderer)
    fill = sub.renderer().symbol().symbolLayer(0)
    assert "subarea_id" in fill.dataDefinedProperties().property(QgsSymbolLayer.PropertyFillColor).expressionString()
    assert sub.labelsEnabled() and "subarea_id" in sub.labeling().settings().fieldName
    lines = {k: _renderer_of_file(res[k]) for k in ("TRAILS", "UAV_PATHS")}  # keep the layers alive
    for k, lyr in lines.items():
        sym = lyr.renderer().symbol()
        color = sym.symbolLayer(0).dataDefinedProperties().property(QgsSymbolLayer.PropertyStrokeColor)
        assert '"uav"' in color.expressionString(), k
        assert sym.symbolLayerCount() == 2  # the line and its direction arrows
    pens = {k: lyr.renderer().symbol().symbolLayer(0).penStyle() for k, lyr in lines.items()}
    assert pens["UAV_PATHS"] != pens["TRAILS"]  # transit dashed apart from spraying
    car = _renderer_of_file(res["CAR_ROUTE"])
    assert car.renderer().symbol().width() >= 1.0  # bold
    stops = _renderer_of_file(res["STOPS"])
    assert isinstance(stops.renderer(), QgsCategorizedSymbolRenderer)
    assert {c.value() for c in stops.renderer().categories()} == {"takeoff", "landing"}
    assert "arrive_s" in stops.labeling().settings().fieldName  # numbered in visit order
    no_spray = _renderer_of_file(res["NO_SPRAY"])  # the pump house of field 1, hatched
    assert isinstance(no_spray.renderer(), QgsCategorizedSymbolRenderer)
    assert no_spray.renderer().classAttribute() == "kind"
    hatches = {c.value(): [type(sl).__name__ for sl in c.symbol().symbolLayers()]
               for c in no_spray.renderer().categories()}
    assert hatches == {"obstacle": ["QgsSimpleFillSymbolLayer", "QgsLinePatternFillSymbolLayer"],
                       "no_fly": ["QgsSimpleFillSymbolLayer"] + ["QgsLinePatternFillSymbolLayer"] * 2,  # cross-hatched
                       "walled_in": ["QgsSimpleFillSymbolLayer", "QgsLinePatternFillSymbolLayer"]}
    (f,) = list(no_spray.getFeatures())
    assert (f["field_fid"], f["kind"]) == (1, "obstacle") and f["area_m2"] == pytest.approx(120.0, rel=0.01)


def test_loaded_layers_get_the_style_through_a_post_processor(provider, tmp_path):
    """Temporary outputs loaded as the desktop loads them (Processing's handleAlgorithmResults): every
    one loads, gets its style from its post-processor, and they stand points over lines over areas."""
    from processing.gui.Postprocessing import handleAlgorithmResults

    ctx = QgsProcessingContext()
    project = QgsProject()
    ctx.setProject(project)
    temp = {k: QgsProcessingOutputLayerDefinition("TEMPORARY_OUTPUT", project)
            for k in OUTS + ("NO_SPRAY", "FARMS")}
    res, _ = _plan(tmp_path, ctx, **temp)
    assert {d.outputName for d in ctx.layersToLoadOnCompletion().values() if d.postProcessor() is not None} == \
        set(temp)
    layer = res["SUBAREAS"]  # processing.run hands back the temporary layers the desktop would load
    assert isinstance(layer, QgsVectorLayer) and layer.featureCount() > 0
    assert not layer.labelsEnabled()  # a temporary layer has no style until the post-processor runs
    for name in temp:  # processing.run took them out of the context's store: put them back, as after a run
        ctx.temporaryLayerStore().addMapLayer(res[name])
    assert handleAlgorithmResults(provider.algorithm("planmission"), ctx, QgsProcessingFeedback())
    assert layer.labelsEnabled() and "subarea_id" in layer.labeling().settings().fieldName
    order = [n.layer().name() for n in project.layerTreeRoot().findLayers()]
    assert order == ["Car stops", "Car route", "UAV paths", "Trails", "No-spray areas", "Sub-areas", "Farms"]
    assert sorted(lyr.name() for lyr in project.mapLayers().values()) == sorted(order)  # moved, not removed


def test_every_layer_to_load_on_completion_is_there(provider):
    """What the desktop loads after a run exists: a temporary output registers its layer only, not
    also "memory:<name>" (which the dialog reported as "not correctly generated")."""
    import processing

    from .conftest import memory_layer

    ctx = QgsProcessingContext()
    project = QgsProject()
    ctx.setProject(project)
    fields, _, _, _ = mini_farm(2)
    fl = memory_layer("Polygon", "EPSG:4326", [g.wkt for _, g in fields])
    res = processing.run("coverageplanner:generatetrails", {
        "FIELDS": fl, "TRAILS": QgsProcessingOutputLayerDefinition("TEMPORARY_OUTPUT", project)}, context=ctx)
    assert list(ctx.layersToLoadOnCompletion()) == [res["TRAILS"].id()]  # processing.run took it from the store


def test_a_users_own_style_in_an_existing_output_is_kept(provider, tmp_path):
    res, _ = _plan(tmp_path)
    mine = QgsVectorLayer(res["SUBAREAS"], "mine", "ogr")
    mine.renderer().symbol().setColor(QColor("#123456"))
    mine.renderer().symbol().symbolLayer(0).setDataDefinedProperties(QgsPropertyCollection())  # a plain fill
    mine.saveStyleToDatabase("my look", "", True, "")
    del mine
    res2, _ = _plan(tmp_path)  # the same destinations again
    again = QgsVectorLayer(res2["SUBAREAS"], "again", "ogr")
    assert again.renderer().symbol().color().name() == "#123456"


def test_a_missing_style_file_warns_and_the_layer_still_loads(provider, tmp_path, monkeypatch):
    from coverage_planner.processing import styles

    fake = tmp_path / "resources"
    shutil.copytree(ROOT / "resources" / "styles", fake / "styles")
    (fake / "styles" / "trails.qml").unlink()
    monkeypatch.setattr(styles, "RESOURCES_DIR", fake)
    res, warnings = _plan(tmp_path / "out")
    assert any("trails.qml is missing" in w for w in warnings)
    assert QgsVectorLayer(res["TRAILS"], "t", "ogr").featureCount() > 0


def test_make_styles_rebuilds_the_committed_files(tmp_path):
    import subprocess
    import sys

    proc = subprocess.run([sys.executable, str(ROOT / "scripts" / "make_styles.py"), "--out", str(tmp_path)],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-2000:]
    for path in sorted((ROOT / "resources" / "styles").glob("*.qml")):
        assert (tmp_path / path.name).read_bytes() == path.read_bytes(), f"run scripts/make_styles.py ({path.name})"
