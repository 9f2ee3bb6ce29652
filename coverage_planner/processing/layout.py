"""The report as a QGIS print layout: the maps (legend, scale bar, north arrow), the timeline and
the report's tables, on A4 landscape pages; REPORT_PDF is the layout exported, the HTML report
embeds its map pages as pictures.

Pages: the whole plan; one per sub-area in visit order with its sorties; the timeline with the
paper's tables; the sub-areas, fleet and sorties; the car legs and the plan checker. The layers are
memory copies of the outputs with the outputs' own styles (resources/styles), in a project of the
layout's own, so nothing touches the user's project (and the layout can be built off the main thread).

A :class:`ReportBook` is one layout that holds several plans' pages one after the other (planmission's
REPORT_PDF with FARM_FIELD: a page with the table of farms, then each planned farm's pages).
"""

from __future__ import annotations

import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Sequence

from qgis.core import (
    QgsFeature,
    QgsLayerTree,
    QgsLayoutExporter,
    QgsLayoutFrame,
    QgsLayoutItemLabel,
    QgsLayoutItemLegend,
    QgsLayoutItemManualTable,
    QgsLayoutItemMap,
    QgsLayoutItemPage,
    QgsLayoutItemPicture,
    QgsLayoutItemScaleBar,
    QgsLayoutMultiFrame,
    QgsLayoutPoint,
    QgsLayoutSize,
    QgsLayoutTableColumn,
    QgsPrintLayout,
    QgsProject,
    QgsRectangle,
    QgsRenderContext,
    QgsTableCell,
    QgsTextFormat,
    QgsUnitTypes,
    QgsVectorLayer,
)
from qgis.PyQt.QtCore import QSize
from qgis.PyQt.QtGui import QColor, QFont

from ..core.outputs import MISSION_LAYERS
from ..core.report import ReportTable
from .convert import attribute_values, from_shapely, linestring_m, make_fields, wkb_type
from .styles import apply_style

MM = QgsUnitTypes.LayoutUnit.LayoutMillimeters
PAGE_W, PAGE_H = 297.0, 210.0
MARGIN = 10.0

#: The layers drawn, bottom first, with the label each gets in the legend.
DRAWN = (("SUBAREAS", "Sub-areas"), ("NO_SPRAY", "No-spray areas"), ("TRAILS", "Trails"), ("UAV_PATHS", "UAV paths"),
         ("CAR_ROUTE", "Car route"), ("STOPS", "Car stops"))


@dataclass(frozen=True)
class MapPage:
    """A page of the layout with a map on it: its index and caption (the HTML report shows these)."""

    page: int
    caption: str


def _memory_layer(name: str, title: str, crs, rows, warn) -> QgsVectorLayer:
    """A memory copy of one output (all its fields, M kept) with the output's style."""
    from qgis.core import QgsWkbTypes

    spec = MISSION_LAYERS[name]
    kind = wkb_type(spec)
    lyr = QgsVectorLayer(f"{QgsWkbTypes.displayString(kind)}?crs={crs.authid() or 'wkt:' + crs.toWkt()}", title,
                         "memory")
    lyr.dataProvider().addAttributes(list(make_fields(spec.fields)))
    lyr.updateFields()
    feats = []
    for r in rows:
        f = QgsFeature(lyr.fields())
        g = linestring_m(list(r.geometry.coords), r.m) if r.m is not None else from_shapely(r.geometry)
        if QgsWkbTypes.isMultiType(kind):
            g.convertToMultiType()  # a memory layer takes only its own geometry type
        f.setGeometry(g)
        f.setAttributes(attribute_values(spec.fields, r.attributes))
        feats.append(f)
    ok, _ = lyr.dataProvider().addFeatures(feats)
    if not ok:
        raise RuntimeError(f"{name}: the report's copy of the layer could not be made")
    lyr.updateExtents()
    apply_style(lyr, name, warn)
    return lyr


def _label(layout, text: str, page: int, x: float, y: float, w: float, h: float, size: float = 10,
           bold: bool = False) -> QgsLayoutItemLabel:
    item = QgsLayoutItemLabel(layout)
    item.setText(text)
    font = QFont("DejaVu Sans")
    font.setPointSizeF(size)
    font.setBold(bold)
    item.setFont(font)
    layout.addLayoutItem(item)
    item.attemptMove(QgsLayoutPoint(x, y, MM), True, False, page)
    item.attemptResize(QgsLayoutSize(w, h, MM))
    return item


def _text_format(size: float, bold: bool = False) -> QgsTextFormat:
    fmt = QgsTextFormat()
    font = QFont("DejaVu Sans")
    font.setBold(bold)
    fmt.setFont(font)
    fmt.setSize(size)
    fmt.setSizeUnit(QgsUnitTypes.RenderUnit.RenderPoints)
    return fmt


class ReportBook:
    """One print layout (A4 landscape pages) and the project its layers live in, for one plan or for
    several one after the other (:class:`ReportLayout` with ``book``). :meth:`close` frees them."""

    def __init__(self, title: str, crs) -> None:
        self.project = QgsProject()
        self.project.setCrs(crs)
        self.project.setEllipsoid("WGS84")
        self.layout = QgsPrintLayout(self.project)
        self.layout.initializeDefaults()
        self.layout.setName(title)
        self.trees: list[QgsLayerTree] = []  # the legends' trees: a legend does not own its tree
        self._tmp = tempfile.TemporaryDirectory(prefix="coverage_planner_report_")
        self._used_first = False  # the page initializeDefaults() made is the first page
        self._files = 0

    def new_page(self) -> int:
        """A new page at the end; its index."""
        pages = self.layout.pageCollection()
        if self._used_first:
            page = QgsLayoutItemPage(self.layout)
            page.setPageSize("A4", QgsLayoutItemPage.Orientation.Landscape)
            pages.addPage(page)
        self._used_first = True
        return pages.pageCount() - 1

    def file(self, name: str) -> Path:
        """A path of its own for a file a page shows (e.g. a chart), removed by :meth:`close`."""
        self._files += 1
        return Path(self._tmp.name) / f"{self._files}_{name}"

    def label(self, text: str, page: int, y: float, size: float = 9, bold: bool = False, h: float = 6) -> None:
        """A line of text across the page at ``y`` (mm)."""
        _label(self.layout, text, page, MARGIN, y, PAGE_W - 2 * MARGIN, h, size, bold)

    def table(self, t: ReportTable, page: int, x: float, y: float, w: float, size: float, *,
              fit: bool = False, widths: Sequence[float] | None = None, fill: bool = False) -> float:
        """Places ``t`` (its title above it) at ``x, y`` on ``page``; long tables run on over new
        pages; ``fit``: the columns share the width ``w``, or take ``widths`` (mm, the last column
        the rest of ``w``), and text wraps in them; ``fill``: the table takes the rest of the page
        and runs on over new pages however many lines its wrapped rows take. Returns the y below it."""
        from qgis.core import QgsLayoutTable

        _label(self.layout, t.title, page, x, y, w, 6, size + 2, True)
        y += 6.5
        table = QgsLayoutItemManualTable.create(self.layout)
        table.setIncludeTableHeader(True)
        columns = [QgsLayoutTableColumn(h) for h in t.head]
        if fit:
            pad = 2 * 0.8  # the cell margins
            given = [float(v) for v in (widths or ())][: len(columns) - 1]
            if given:
                cols = [v - pad for v in given] + [w - 1 - sum(given) - pad]
            else:
                cols = [(w - 1) / len(columns) - pad] * len(columns)
            table.setColumnWidths(cols)  # a manual table's own widths (its headers' are not used)
            table.setWrapBehavior(QgsLayoutTable.WrapBehavior.WrapText)
        table.setHeaders(columns)
        table.setTableContents([[QgsTableCell(c) for c in r] for r in t.rows])
        table.setContentTextFormat(_text_format(size))
        table.setHeaderTextFormat(_text_format(size, True))
        table.setCellMargin(0.8)
        table.setGridStrokeWidth(0.15)
        row_h = size * 0.3528 * 1.15 + 2 * 0.8 + 0.15
        need = (len(t.rows) + (2 if fit else 1)) * row_h + 1
        room = PAGE_H - MARGIN - y - (6 if t.note else 0)
        if fill:
            need = room + 1.0
        frame = QgsLayoutFrame(self.layout, table)
        frame.attemptMove(QgsLayoutPoint(x, y, MM), True, False, page)
        frame.attemptResize(QgsLayoutSize(w, min(need, room), MM))
        table.addFrame(frame)
        if need > room:
            table.setResizeMode(QgsLayoutMultiFrame.ResizeMode.RepeatUntilFinished)
        self.layout.addMultiFrame(table)
        table.recalculateFrameSizes()
        bottom = y + min(need, room)
        if t.note:
            _label(self.layout, t.note, page, x, bottom + 1, w, 5, size)
            bottom += 6
        return bottom

    def export_pdf(self, path: str) -> None:
        """Writes the layout as a PDF; raises OSError when it cannot."""
        exporter = QgsLayoutExporter(self.layout)
        settings = QgsLayoutExporter.PdfExportSettings()
        settings.dpi = 200
        settings.rasterizeWholeImage = False
        settings.forceVectorOutput = False
        settings.textRenderFormat = QgsRenderContext.TextFormatAlwaysText  # searchable text
        result = exporter.exportToPdf(path, settings)
        if result != QgsLayoutExporter.ExportResult.Success:
            raise OSError(f"{path}: the PDF could not be written ({exporter.errorMessage() or result})")

    def close(self) -> None:
        """Frees the layout before its project (the layout refers to it) and removes the charts' files."""
        self.layout = None  # first: its legends use the trees, its maps the layers
        self.trees = []
        if self.project is not None:
            self.project.clear()
        self.project = None
        self._tmp.cleanup()


class ReportLayout:
    """The print layout of a plan's report.

    ``rows`` are the output layers' rows (core.pipeline.mission_rows), ``tables`` the report's
    (core.report.report_tables), ``timeline_svg`` its chart; ``tr`` translates what the pages say.
    ``book``: the pages go at the end of that :class:`ReportBook`, which its owner exports and closes
    (default: a book of its own, exported by :meth:`export_pdf` and freed by :meth:`close`).
    """

    def __init__(self, rows: dict, crs, tables: Sequence[ReportTable], timeline_svg: str, *,
                 order: Sequence[int], title: str, tr: Callable[[str], str], map_crs=None, warn=None,
                 book: ReportBook | None = None) -> None:
        from qgis.core import QgsCoordinateTransform

        self.tr = tr
        self.tables = {t.key: t for t in tables}
        # Maps in the plan's metric frame (a lon/lat map is stretched), measured on the ellipsoid.
        self.map_crs = map_crs if map_crs is not None and map_crs.isValid() else crs
        self._own = book is None
        self.book = ReportBook(title, self.map_crs) if book is None else book
        self.project = self.book.project
        self.layout = self.book.layout
        self.to_map = QgsCoordinateTransform(crs, self.map_crs, self.project)
        self.crs = crs
        self.rows = rows
        self.warn = warn
        self.maps: list[MapPage] = []
        self.layers = {name: _memory_layer(name, tr(label), crs, rows[name], warn) for name, label in DRAWN}
        self.project.addMapLayers(list(self.layers.values()), False)
        n = len(order)
        self._map_page(0, title, None, self.layers["SUBAREAS"].extent(),
                       tr("The whole plan: {} sub-areas in visit order, {} sorties").format(
                           n, len(rows["UAV_PATHS"])))
        for k, sid in enumerate(order, start=1):
            self._subarea_page(sid, k, n)
        self._timeline_page(timeline_svg)
        self._tables_page(tr("Sub-areas, fleet and car"), ("replan", "subareas", "fleet", "inputs"))
        self._tables_page(tr("Mission time against its bound"), ("bound",))
        self._tables_page(tr("Sorties"), ("sorties",))
        self._tables_page(tr("Car legs and plan checker"), ("car", "checker"))

    # -- pages ---------------------------------------------------------------------
    def _new_page(self) -> int:
        return self.book.new_page()

    def _map_page(self, page_hint: int, heading: str, subarea: int | None, extent: QgsRectangle, caption: str,
                  side: ReportTable | None = None) -> None:
        tr = self.tr
        page = self._new_page()
        _label(self.layout, heading, page, MARGIN, 6, PAGE_W - 2 * MARGIN, 9, 15, True)
        _label(self.layout, caption, page, MARGIN, 15, PAGE_W - 2 * MARGIN, 6, 9)
        layers = self._layers_for(subarea)
        mp = QgsLayoutItemMap(self.layout)
        mp.setCrs(self.map_crs)
        mp.setLayers(list(reversed(layers)))  # the top layer first
        mp.setKeepLayerSet(True)
        mp.setFrameEnabled(True)
        mp.setBackgroundColor(QColor("#ffffff"))
        self.layout.addLayoutItem(mp)
        mw, mh = 205.0, 178.0
        ext = self.to_map.transformBoundingBox(QgsRectangle(extent))
        ext.grow(max(ext.width(), ext.height()) * 0.04)
        mp.attemptMove(QgsLayoutPoint(MARGIN, 22, MM), True, False, page)
        # A new map has no extent (zooming it gives NaN) and setExtent() reshapes the item to the
        # extent: size it, give it the extent, size it back, then fit the extent into it.
        mp.attemptResize(QgsLayoutSize(mw, mh, MM))
        mp.setExtent(ext)
        mp.attemptResize(QgsLayoutSize(mw, mh, MM))
        mp.zoomToExtent(ext)

        north = QgsLayoutItemPicture(self.layout)
        svg = _north_arrow_svg()
        if svg:
            north.setPicturePath(svg)
            north.setLinkedMap(mp)
            self.layout.addLayoutItem(north)
            north.attemptMove(QgsLayoutPoint(MARGIN + mw - 16, 25, MM), True, False, page)
            north.attemptResize(QgsLayoutSize(12, 16, MM))
        else:
            _label(self.layout, "N ↑", page, MARGIN + mw - 14, 25, 12, 8, 12, True)

        bar = QgsLayoutItemScaleBar(self.layout)
        bar.setStyle("Single Box")
        bar.setLinkedMap(mp)
        bar.setUnits(QgsUnitTypes.DistanceUnit.DistanceMeters)
        bar.setUnitLabel("m")
        bar.setNumberOfSegments(4)
        bar.setNumberOfSegmentsLeft(0)
        bar.setUnitsPerSegment(_nice_segment(mp.extent().width() * _metres_per_unit(self.map_crs) / 6))
        bar.setBackgroundEnabled(True)
        bar.setBackgroundColor(QColor(255, 255, 255, 220))
        self.layout.addLayoutItem(bar)
        bar.attemptMove(QgsLayoutPoint(MARGIN + 3, 22 + mh - 14, MM), True, False, page)
        bar.applyDefaultSize()

        legend = QgsLayoutItemLegend(self.layout)
        legend.setTitle(tr("Legend"))
        legend.setLinkedMap(mp)
        legend.setAutoUpdateModel(False)
        tree = QgsLayerTree()
        for lyr in reversed(layers):
            tree.addLayer(lyr)
        self.book.trees.append(tree)
        legend.model().setRootGroup(tree)
        self.layout.addLayoutItem(legend)
        legend.attemptMove(QgsLayoutPoint(MARGIN + mw + 5, 22, MM), True, False, page)
        legend.adjustBoxSize()
        if side is not None:
            self._table(side, page, MARGIN + mw + 5, 95, PAGE_W - MARGIN - (MARGIN + mw + 5), 6.5, fit=True)
        self.maps.append(MapPage(page, caption if subarea is None else heading + " — " + caption))

    def _layers_for(self, subarea: int | None) -> list[QgsVectorLayer]:
        if subarea is None:
            return [self.layers[n] for n, _ in DRAWN]
        out = [self.layers["SUBAREAS"]]
        for name in ("TRAILS", "UAV_PATHS", "STOPS"):
            lyr = _memory_layer(name, self.tr(dict(DRAWN)[name]), self.crs,
                                [r for r in self.rows[name] if r.attributes.get("subarea_id") == subarea], self.warn)
            self.project.addMapLayer(lyr, False)
            out.append(lyr)
        out.insert(3, self.layers["CAR_ROUTE"])
        return out

    def _subarea_page(self, sid: int, k: int, n: int) -> None:
        tr = self.tr
        sub = [r for r in self.rows["SUBAREAS"] if r.attributes.get("subarea_id") == sid]
        b = sub[0].geometry.bounds if sub else self.layers["SUBAREAS"].extent().toRectF().getCoords()
        extent = QgsRectangle(b[0], b[1], b[2], b[3])
        for name in ("STOPS", "UAV_PATHS"):
            for r in self.rows[name]:
                if r.attributes.get("subarea_id") == sid:
                    g = r.geometry.bounds
                    extent.combineExtentWith(QgsRectangle(g[0], g[1], g[2], g[3]))
        sorties = self.tables["sorties"]
        mine = tuple(r for r in sorties.rows if r[0] == str(sid))
        side = ReportTable("sorties_of", tr("Its sorties"), (sorties.head[1], sorties.head[2], sorties.head[3],
                                                             sorties.head[6], sorties.head[7], sorties.head[10]),
                           tuple((r[1], r[2], r[3], r[6], r[7], r[10]) for r in mine))
        self._map_page(k, tr("Sub-area {} (visit {} of {})").format(sid, k, n), sid, extent,
                       tr("{} sorties; its trails and UAV paths, the car's stops").format(len(mine)), side)

    def _timeline_page(self, svg: str) -> None:
        tr = self.tr
        page = self._new_page()
        _label(self.layout, tr("Timeline"), page, MARGIN, 6, PAGE_W - 2 * MARGIN, 9, 15, True)
        path = self.book.file("timeline.svg")
        path.write_text(svg, encoding="utf-8")
        pic = QgsLayoutItemPicture(self.layout)
        pic.setPicturePath(str(path))
        pic.setResizeMode(QgsLayoutItemPicture.ResizeMode.Zoom)
        self.layout.addLayoutItem(pic)
        pic.attemptMove(QgsLayoutPoint(MARGIN, 17, MM), True, False, page)
        pic.attemptResize(QgsLayoutSize(PAGE_W - 2 * MARGIN, 62, MM))
        y = 84.0
        for key in ("table3", "miqp", "patterns"):
            y = self._table(self.tables[key], page, MARGIN, y, PAGE_W - 2 * MARGIN, 7.5) + 4

    def _tables_page(self, heading: str, keys: Sequence[str]) -> None:
        page = self._new_page()
        _label(self.layout, heading, page, MARGIN, 6, PAGE_W - 2 * MARGIN, 9, 15, True)
        y = 18.0
        for key in keys:
            if key in self.tables:
                y = self._table(self.tables[key], page, MARGIN, y, PAGE_W - 2 * MARGIN, 7.5) + 4

    def _table(self, t: ReportTable, page: int, x: float, y: float, w: float, size: float, *,
               fit: bool = False) -> float:
        return self.book.table(t, page, x, y, w, size, fit=fit)

    # -- output --------------------------------------------------------------------
    def map_images(self, dpi: float = 96) -> list[tuple[str, bytes]]:
        """(caption, PNG) of every map page."""
        from qgis.PyQt.QtCore import QBuffer, QByteArray, QIODevice

        exporter = QgsLayoutExporter(self.layout)
        out = []
        for mp in self.maps:
            img = exporter.renderPageToImage(mp.page, QSize(), dpi)
            data = QByteArray()
            buf = QBuffer(data)
            buf.open(QIODevice.OpenModeFlag.WriteOnly)
            img.save(buf, "PNG")
            buf.close()
            out.append((mp.caption, bytes(data)))
        return out

    def export_pdf(self, path: str) -> None:
        """Writes its book as a PDF (all of the book's pages); raises OSError when it cannot."""
        self.book.export_pdf(path)

    def close(self) -> None:
        """Drops its pages' references; frees its book when the book is its own."""
        self.maps = []
        self.layout = None
        self.layers = {}
        self.project = None
        if self._own:
            self.book.close()


def _north_arrow_svg() -> str | None:
    from qgis.core import QgsApplication

    for base in QgsApplication.svgPaths():
        p = Path(base) / "arrows" / "NorthArrow_02.svg"
        if p.exists():
            return str(p)
    return None


def _metres_per_unit(crs) -> float:
    if crs.isGeographic():  # only when no metric frame was given: about a degree of longitude at 45°
        return 78_700.0
    return QgsUnitTypes.fromUnitToUnitFactor(crs.mapUnits(), QgsUnitTypes.DistanceUnit.DistanceMeters)


def _nice_segment(metres: float) -> float:
    """A round segment length (1, 2, 2.5 or 5 × 10^k m) near ``metres``."""
    import math

    if metres <= 0:
        return 100.0
    k = 10 ** math.floor(math.log10(metres))
    return min((m * k for m in (1, 2, 2.5, 5, 10)), key=lambda v: abs(v - metres))


__all__ = ["MapPage", "ReportBook", "ReportLayout"]
