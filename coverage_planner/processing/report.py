"""planmission's REPORT (HTML) and REPORT_PDF: the core's tables and timeline, the layout's maps."""

from __future__ import annotations

from typing import Callable

from qgis.core import QgsCoordinateReferenceSystem

from .i18n import tr, ui_language


def frame_crs(res) -> QgsCoordinateReferenceSystem:
    """The plan's local metric CRS (the one it was planned in) as a QGIS CRS."""
    local = res.farm.frame.local_crs
    epsg = local.to_epsg()
    if epsg:
        return QgsCoordinateReferenceSystem(f"EPSG:{epsg}")
    return QgsCoordinateReferenceSystem.fromWkt(local.to_wkt())


def write_reports(res, rows: dict, crs, *, inputs: dict[str, str], exports, html_path: str | None,
                  pdf_path: str | None, warn: Callable[[str], None] | None = None,
                  title: str | None = None, tables=None, book=None) -> str | None:
    """Builds the print layout once; writes the PDF to ``pdf_path`` (when given) and returns the
    HTML (when ``html_path`` is given, else None). Paths are where to write now (staged). ``tables``
    replaces the mission's own (core.report.report_tables): a resumed mission's. ``book`` (a
    :class:`layout.ReportBook`): the plan's pages go at its end, for its owner to export."""
    from ..core.report import mission_report, report_tables, timeline_svg
    from .layout import ReportLayout

    title = title or tr("Spraying mission plan")
    tables = tables if tables is not None else report_tables(res, inputs=inputs, tr=tr)
    layout = ReportLayout(rows, crs, tables, timeline_svg(res, tr=tr), order=res.tour.order, title=title, tr=tr,
                          map_crs=frame_crs(res), warn=warn, book=book)
    try:
        if pdf_path:
            layout.export_pdf(pdf_path)
        if not html_path:
            return None
        return mission_report(res, title=title, inputs=inputs, maps=layout.map_images(), exports=exports, tr=tr,
                              lang=ui_language(), tables=tables)
    finally:
        layout.close()
