"""A map of the plan, drawn with QGIS's own map renderer (for the report and for a quick look)."""

from __future__ import annotations

from qgis.core import (
    QgsCategorizedSymbolRenderer,
    QgsFeature,
    QgsField,
    QgsFillSymbol,
    QgsLineSymbol,
    QgsMapRendererSequentialJob,
    QgsMapSettings,
    QgsMarkerSymbol,
    QgsRendererCategory,
    QgsVectorLayer,
)
from qgis.PyQt.QtCore import QBuffer, QByteArray, QIODevice, QSize, QVariant
from qgis.PyQt.QtGui import QColor

from .convert import from_shapely

PALETTE = ["#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e", "#e6ab02", "#a6761d", "#1f78b4",
           "#b2df8a", "#fb9a99", "#cab2d6", "#ffff99"]


def _layer(kind: str, crs, rows, attr: str | None = None) -> QgsVectorLayer:
    lyr = QgsVectorLayer(f"{kind}?crs={crs.authid() or crs.toWkt()}", kind, "memory")
    if attr:
        lyr.dataProvider().addAttributes([QgsField(attr, QVariant.Int)])
        lyr.updateFields()
    feats = []
    for r in rows:
        f = QgsFeature(lyr.fields())
        f.setGeometry(from_shapely(r.geometry))
        if attr:
            f.setAttributes([int(r.attributes.get(attr) or 0)])
        feats.append(f)
    lyr.dataProvider().addFeatures(feats)
    lyr.updateExtents()
    return lyr


def _categories(lyr, attr: str, make_symbol) -> None:
    values = sorted({f[attr] for f in lyr.getFeatures()})
    cats = [QgsRendererCategory(v, make_symbol(PALETTE[i % len(PALETTE)]), str(v)) for i, v in enumerate(values)]
    lyr.setRenderer(QgsCategorizedSymbolRenderer(attr, cats))


def plan_map_png(rows: dict, crs, *, width: int = 1400, height: int = 1000) -> bytes:
    """PNG bytes of sub-areas (by id), UAV paths (by UAV), the car route and the stops."""
    sub = _layer("Polygon", crs, rows["SUBAREAS"], "subarea_id")
    _categories(sub, "subarea_id", lambda c: QgsFillSymbol.createSimple(
        {"color": QColor(c).lighter(160).name(), "outline_color": "#555555", "outline_width": "0.2"}))
    uav = _layer("LineString", crs, rows["UAV_PATHS"], "uav")
    _categories(uav, "uav", lambda c: QgsLineSymbol.createSimple({"color": c, "width": "0.15"}))
    car = _layer("LineString", crs, rows["CAR_ROUTE"])
    car.setRenderer(car.renderer().clone())
    car.renderer().setSymbol(QgsLineSymbol.createSimple({"color": "#000000", "width": "0.8"}))
    stops = _layer("Point", crs, rows["STOPS"])
    stops.renderer().setSymbol(QgsMarkerSymbol.createSimple(
        {"name": "square", "color": "#ffffff", "outline_color": "#000000", "size": "2"}))
    layers = [stops, car, uav, sub]
    ms = QgsMapSettings()
    ms.setLayers(layers)
    ms.setDestinationCrs(crs)
    ext = sub.extent()
    ext.grow(max(ext.width(), ext.height()) * 0.03)
    ms.setExtent(ext)
    ms.setOutputSize(QSize(width, height))
    ms.setBackgroundColor(QColor("#ffffff"))
    job = QgsMapRendererSequentialJob(ms)
    job.start()
    job.waitForFinished()
    img = job.renderedImage()
    data = QByteArray()
    buf = QBuffer(data)
    buf.open(QIODevice.OpenModeFlag.WriteOnly)
    img.save(buf, "PNG")
    buf.close()
    del layers, sub, uav, car, stops
    return bytes(data)
