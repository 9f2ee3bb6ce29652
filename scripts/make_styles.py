"""Builds resources/styles/*.qml: the look of every output layer (issue 13).

The styles are made with QGIS's own symbology API and saved with ``saveNamedStyle``, so each
file is exactly what the Layer Styling panel would write. Colours come from the ids through
expressions (``color_hsv`` of ``subarea_id`` or ``uav``), so a layer looks the same in every
run and on every machine without knowing its values in advance. Run it after changing a style:

    source scripts/env.sh && .venv/bin/python scripts/make_styles.py [--out DIR]
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

os.environ.setdefault("QT_HASH_SEED", "0")  # Qt writes XML attributes in hash order: stable bytes
ROOT = Path(__file__).resolve().parents[1]

#: Hue per id: the golden angle spreads neighbouring ids apart.
HUE_SUBAREA = '(("subarea_id" * 137) % 360)'
HUE_UAV = '((coalesce("uav", 1) * 83 + 190) % 360)'
#: The styles' English words (coverage_planner.processing.styles.STYLE_LABELS, read once QGIS runs).
WORDS: dict[str, str] = {}


def _quoted(text: str) -> str:
    from qgis.core import QgsExpression

    return QgsExpression.quotedString(text)


def _dd(expression: str):
    from qgis.core import QgsProperty

    return QgsProperty.fromExpression(expression)


def _labels(layer, expression: str, *, size: float = 9.0, placement=None, buffer: bool = True,
            all_shown: bool = False) -> None:
    from qgis.core import (
        QgsPalLayerSettings,
        QgsTextBufferSettings,
        QgsTextFormat,
        QgsVectorLayerSimpleLabeling,
    )
    from qgis.PyQt.QtGui import QColor, QFont

    s = QgsPalLayerSettings()
    s.fieldName = expression
    s.isExpression = True
    if placement is not None:
        s.placement = placement
    fmt = QgsTextFormat()
    fmt.setFont(QFont("Sans Serif"))
    fmt.setSize(size)
    fmt.setColor(QColor("#202020"))
    if buffer:
        b = QgsTextBufferSettings()
        b.setEnabled(True)
        b.setSize(0.8)
        b.setColor(QColor("#ffffff"))
        fmt.setBuffer(b)
    s.setFormat(fmt)
    if all_shown:  # a label on every feature, even where the trails' and stops' labels crowd it
        s.displayAll = True
        s.priority = 10
    layer.setLabeling(QgsVectorLayerSimpleLabeling(s))
    layer.setLabelsEnabled(True)


def _arrows(color_expr: str, interval_mm: float):
    """A marker line of small arrows along the line's direction."""
    from qgis.core import QgsMarkerLineSymbolLayer, QgsMarkerSymbol, QgsSymbolLayer

    arrow = QgsMarkerSymbol.createSimple({"name": "arrowhead", "size": "1.6", "outline_width": "0.3"})
    arrow.symbolLayer(0).setDataDefinedProperty(QgsSymbolLayer.PropertyStrokeColor, _dd(color_expr))
    ml = QgsMarkerLineSymbolLayer(True, interval_mm)
    ml.setSubSymbol(arrow)
    return ml


def subareas(layer) -> None:
    from qgis.core import QgsFillSymbol, QgsPalLayerSettings, QgsSingleSymbolRenderer, QgsSymbolLayer

    sym = QgsFillSymbol.createSimple({"color": "200,200,200,110", "outline_color": "#404040", "outline_width": "0.4"})
    sym.symbolLayer(0).setDataDefinedProperty(
        QgsSymbolLayer.PropertyFillColor, _dd(f"color_hsva({HUE_SUBAREA}, 45, 95, 45)"))
    layer.setRenderer(QgsSingleSymbolRenderer(sym))
    # format() templates, so the plugin can put the words in the user's language (styles.translate_style)
    label = (f"if(\"visit_order\" IS NULL, format({_quoted(WORDS['subarea'])}, \"subarea_id\"), "
             f"format({_quoted(WORDS['subarea_visit'])}, \"subarea_id\", \"visit_order\"))")
    _labels(layer, label, size=10, placement=QgsPalLayerSettings.OverPoint, all_shown=True)


def _line(layer, color: str, width: str, line_style: str, arrow_interval_mm: float) -> None:
    """A line coloured by its UAV, with direction arrows."""
    from qgis.core import QgsLineSymbol, QgsSingleSymbolRenderer, QgsSymbolLayer

    sym = QgsLineSymbol.createSimple({"width": width, "line_style": line_style, "capstyle": "round",
                                      "joinstyle": "round"})
    sym.symbolLayer(0).setDataDefinedProperty(QgsSymbolLayer.PropertyStrokeColor, _dd(color))
    sym.appendSymbolLayer(_arrows(color, arrow_interval_mm))
    layer.setRenderer(QgsSingleSymbolRenderer(sym))


def trails(layer) -> None:
    _line(layer, f"color_hsv({HUE_UAV}, 80, 75)", "0.5", "solid", 12.0)  # spraying: solid


def uav_paths(layer) -> None:
    _line(layer, f"color_hsv({HUE_UAV}, 60, 55)", "0.25", "dash", 20.0)  # the whole sortie, transit: dashed


def car_route(layer) -> None:
    from qgis.core import QgsLineSymbol, QgsSingleSymbolRenderer

    sym = QgsLineSymbol.createSimple({"width": "1.4", "color": "#ffffff", "capstyle": "round"})  # a casing
    top = QgsLineSymbol.createSimple({"width": "0.9", "color": "#1a1a1a", "capstyle": "round"})
    sym.appendSymbolLayer(top.symbolLayer(0).clone())
    layer.setRenderer(QgsSingleSymbolRenderer(sym))


def stops(layer) -> None:
    from qgis.core import QgsCategorizedSymbolRenderer, QgsMarkerSymbol, QgsRendererCategory

    cats = []
    for kind, color, angle in (("takeoff", "#2e7d32", "0"), ("landing", "#c62828", "180")):
        sym = QgsMarkerSymbol.createSimple({"name": "triangle", "color": color, "outline_color": "#ffffff",
                                            "outline_width": "0.4", "size": "3.2", "angle": angle})
        cats.append(QgsRendererCategory(kind, sym, WORDS[kind]))
    layer.setRenderer(QgsCategorizedSymbolRenderer("kind", cats))
    # numbered in visit order: the rank of the stop's arrival (routecar and planmission), else its sub-area
    _labels(layer, "coalesce(array_find(array_sort(array_distinct(aggregate(@layer_id, 'array_agg', "
                   "\"arrive_s\"))), \"arrive_s\") + 1, \"subarea_id\")", size=9)


def no_spray(layer) -> None:
    """Hatched by cause: obstacles grey diagonals, no-fly areas red cross-hatching, walled-in parts orange."""
    from qgis.core import (
        QgsCategorizedSymbolRenderer,
        QgsFillSymbol,
        QgsLinePatternFillSymbolLayer,
        QgsLineSymbol,
        QgsRendererCategory,
    )

    def hatch(color: str, angles: tuple[float, ...], spacing: float):
        sym = QgsFillSymbol.createSimple({"color": "255,255,255,90", "outline_color": color, "outline_width": "0.4"})
        for angle in angles:
            lines = QgsLinePatternFillSymbolLayer()
            lines.setLineAngle(angle)
            lines.setDistance(spacing)
            lines.setSubSymbol(QgsLineSymbol.createSimple({"color": color, "width": "0.3"}))
            sym.appendSymbolLayer(lines)
        return sym

    cats = [QgsRendererCategory("obstacle", hatch("#555555", (45.0,), 1.6), WORDS["obstacle"]),
            QgsRendererCategory("no_fly", hatch("#c62828", (45.0, 135.0), 1.6), WORDS["no_fly"]),
            QgsRendererCategory("walled_in", hatch("#ef6c00", (135.0,), 1.2), WORDS["walled_in"])]
    layer.setRenderer(QgsCategorizedSymbolRenderer("kind", cats))


def farms(layer) -> None:
    """Each farm's outline, dark and dashed over the plan (no fill), labelled with its id and status."""
    from qgis.core import QgsFillSymbol, QgsPalLayerSettings, QgsSingleSymbolRenderer

    sym = QgsFillSymbol.createSimple({"style": "no", "outline_color": "#263238", "outline_width": "0.8",
                                      "outline_style": "dash"})
    layer.setRenderer(QgsSingleSymbolRenderer(sym))
    label = (f"if(\"status\" = 'planned', format({_quoted(WORDS['farm_planned'])}, \"farm_id\"), "
             f"format({_quoted(WORDS['farm_failed'])}, \"farm_id\"))")
    _labels(layer, label, size=10, placement=QgsPalLayerSettings.OverPoint, all_shown=True)


#: output parameter name -> (style file, geometry type for an empty layer, fields, builder)
STYLES = {
    "subareas": ("Polygon", "subarea_id:integer&field=visit_order:integer", subareas),
    "trails": ("LineString", "trail_id:integer&field=uav:integer", trails),
    "uav_paths": ("LineString", "subarea_id:integer&field=uav:integer", uav_paths),
    "car_route": ("LineString", "leg:integer", car_route),
    "stops": ("Point", "subarea_id:integer&field=kind:string&field=arrive_s:double", stops),
    "no_spray": ("Polygon", "field_fid:integer&field=kind:string&field=area_m2:double", no_spray),
    "farms": ("Polygon", "farm_id:string&field=status:string", farms),
}


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--out", type=Path, default=ROOT / "resources" / "styles")
    args = ap.parse_args(argv)
    sys.path.insert(0, str(ROOT))
    from qgis.core import QgsApplication, QgsVectorLayer

    app = QgsApplication([], False)
    app.initQgis()
    global WORDS
    from coverage_planner.processing.styles import STYLE_LABELS as WORDS
    args.out.mkdir(parents=True, exist_ok=True)
    for name, (geom, fields, build) in STYLES.items():
        layer = QgsVectorLayer(f"{geom}?crs=EPSG:4326&field={fields}", name, "memory")
        build(layer)
        path = args.out / f"{name}.qml"
        msg, ok = layer.saveNamedStyle(str(path))
        if not ok:
            raise SystemExit(f"could not write {path}: {msg}")
        print(f"wrote {path}")
        del layer
    app.exitQgis()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
