"""The look of every output layer: resources/styles/<output>.qml (made by scripts/make_styles.py).

Each GeoPackage output carries its style as the layer's default style (so it applies when the
file is opened later, in any QGIS project), and a layer loaded at the end of a run in the
desktop gets it through a Processing layer post-processor. A user's own default style in an
output file that already exists is kept. A style file missing from the plugin leaves the layer
with QGIS's default look and a warning that names the file.
"""

from __future__ import annotations

from pathlib import Path

from qgis.core import QgsProcessingLayerPostProcessorInterface, QgsVectorLayer

from ..__about__ import RESOURCES_DIR

#: Output parameter name -> style file (one look per kind of layer, whatever the algorithm).
STYLE_OF = {
    "SUBAREAS": "subareas",
    "TRAILS": "trails",
    "UAV_PATHS": "uav_paths",
    "TIMED_UAV_PATHS": "uav_paths",
    "CAR_ROUTE": "car_route",
    "STOPS": "stops",
    "NO_SPRAY": "no_spray",
    "FARMS": "farms",
}
#: Where a loaded output goes in the Layers panel, top first (points over lines over areas), so the
#: car route and its stops are not hidden under the sub-areas' fill; other layers keep their place.
LAYER_ORDER = ("STOPS", "CAR_ROUTE", "UAV_PATHS", "TIMED_UAV_PATHS", "TRAILS", "NO_SPRAY", "SUBAREAS", "FARMS")
#: The custom property that tells a layer loaded from one of the outputs which output it is.
OUTPUT_PROPERTY = "coverage_planner/output"
STYLE_NAME = "coverage_planner"
#: The words the styles put on the map (label expressions, as QGIS ``format()`` templates) and in the
#: legend (category labels). The QML files hold them in English (scripts/make_styles.py builds the
#: expressions from this table); a layer gets them in QGIS's language when its style is applied.
STYLE_LABELS = {
    "subarea": "Sub-area %1",
    "subarea_visit": "Sub-area %1 (visit %2)",
    "takeoff": "takeoff",
    "landing": "landing",
    "obstacle": "No-spray obstacle",
    "no_fly": "No-fly area and its clearance",
    "walled_in": "Walled in by no-fly areas",
    "farm_planned": "%1: planned",
    "farm_failed": "%1: not planned",
}


def style_file(output: str) -> Path | None:
    """The QML file of an output, or None when the output has no style of its own."""
    name = STYLE_OF.get(output)
    return RESOURCES_DIR / "styles" / f"{name}.qml" if name else None


def apply_style(layer: QgsVectorLayer, output: str, warn=None) -> bool:
    """Gives ``layer`` the style of ``output``; ``warn(message)`` is told when its file is missing."""
    path = style_file(output)
    if path is None:
        return False
    if not path.exists():
        if warn is not None:
            from .i18n import tr

            warn(tr("The style file {} is missing from the plugin: {} keeps QGIS's default look.").format(path, output))
        return False
    _, ok = layer.loadNamedStyle(str(path))
    if ok:
        translate_style(layer)
        layer.triggerRepaint()
    return bool(ok)


def translate_style(layer: QgsVectorLayer) -> None:
    """The style's words (:data:`STYLE_LABELS`) in QGIS's language: the labels' templates and the
    legend's category labels. A language without a translation keeps the English."""
    from qgis.core import QgsCategorizedSymbolRenderer, QgsExpression, QgsVectorLayerSimpleLabeling

    from .i18n import tr

    english = set(STYLE_LABELS.values())
    renderer = layer.renderer()
    if isinstance(renderer, QgsCategorizedSymbolRenderer):
        for i, cat in enumerate(renderer.categories()):
            if cat.label() in english:
                renderer.updateCategoryLabel(i, tr(cat.label()))
    labeling = layer.labeling()
    if layer.labelsEnabled() and isinstance(labeling, QgsVectorLayerSimpleLabeling):
        settings = labeling.settings()
        text = settings.fieldName
        for word in english:
            text = text.replace(QgsExpression.quotedString(word), QgsExpression.quotedString(tr(word)))
        if text != settings.fieldName:
            settings.fieldName = text
            layer.setLabeling(QgsVectorLayerSimpleLabeling(settings))


def user_style_of(gpkg: str) -> str | None:
    """The QML of a default style someone else stored in an existing GeoPackage output, or None
    (none stored, or the one this plugin stored last time)."""
    import sqlite3

    if not Path(gpkg).exists():
        return None
    try:
        with sqlite3.connect(f"file:{gpkg}?mode=ro", uri=True) as db:
            row = db.execute("SELECT styleName, styleQML FROM layer_styles WHERE useAsDefault = 1 "
                             "ORDER BY update_time DESC LIMIT 1").fetchone()
    except sqlite3.Error:  # no layer_styles table: no style stored
        return None
    if row is None or row[0] == STYLE_NAME:
        return None
    return row[1]


def store_style(gpkg: str, output: str, keep_qml: str | None, warn=None) -> None:
    """Stores the output's style (or the user's ``keep_qml``) as the GeoPackage layer's default style."""
    layer = QgsVectorLayer(gpkg, output, "ogr")
    if not layer.isValid():
        return
    if keep_qml:
        from qgis.PyQt.QtXml import QDomDocument

        doc = QDomDocument()
        doc.setContent(keep_qml)
        layer.importNamedStyle(doc)
        name = "kept"
    elif not apply_style(layer, output, warn):
        return
    else:
        name = STYLE_NAME
    layer.saveStyleToDatabase(name, "coverage_planner output style", True, "")
    del layer


class StylePostProcessor(QgsProcessingLayerPostProcessorInterface):
    """Styles a layer the desktop loads at the end of a run, unless its file brings a style."""

    #: QGIS takes the C++ side of a post-processor and deletes it once the layer is loaded, but the
    #: Python side must outlive that: each run's post-processors are held here (the last few runs').
    _alive: list[StylePostProcessor] = []

    def __init__(self, output: str) -> None:
        super().__init__()
        self.output = output

    @classmethod
    def for_output(cls, output: str) -> StylePostProcessor:
        """A new post-processor for one layer (QGIS deletes it after use), kept referenced."""
        pp = cls(output)
        cls._alive = cls._alive[-63:] + [pp]
        return pp

    def postProcessLayer(self, layer, context, feedback):  # noqa: N802
        if not isinstance(layer, QgsVectorLayer):
            return
        if layer.providerType() == "ogr" and layer.listStylesInDatabase()[0]:
            layer.loadDefaultStyle()  # the file's own style: ours, or the user's kept one
        else:
            apply_style(layer, self.output, feedback.pushWarning if feedback is not None else None)
        project = context.project() if context is not None else None
        if project is not None:
            place_in_layer_tree(layer, self.output, project)


def place_in_layer_tree(layer: QgsVectorLayer, output: str, project) -> None:
    """Moves the loaded outputs of a run among themselves into :data:`LAYER_ORDER` (the desktop
    adds each on top, in the order of their layer ids), where the first of them stands."""
    layer.setCustomProperty(OUTPUT_PROPERTY, output)
    node = project.layerTreeRoot().findLayer(layer.id())
    if node is None or output not in LAYER_ORDER:
        return
    parent = node.parent()
    ours = [(i, c) for i, c in enumerate(parent.children()) if hasattr(c, "layer") and c.layer() is not None
            and c.layer().customProperty(OUTPUT_PROPERTY) in LAYER_ORDER]
    wanted = sorted(ours, key=lambda ic: LAYER_ORDER.index(ic[1].layer().customProperty(OUTPUT_PROPERTY)))
    if [c for _, c in wanted] == [c for _, c in ours]:
        return
    top = ours[0][0]
    # the moved copies first: a layer whose last node leaves the tree is removed from the project
    for k, (_, c) in enumerate(wanted):
        parent.insertChildNode(top + k, c.clone())
    for _, c in ours:
        parent.removeChildNode(c)


__all__ = ["STYLE_LABELS", "STYLE_OF", "StylePostProcessor", "apply_style", "store_style", "style_file",
           "translate_style", "user_style_of"]
