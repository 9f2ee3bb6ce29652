"""planmission with FARM_FIELD (issue 12): one mission per farm value, every layer with farm_id,
a FARMS layer and a report that name the farms that could not be planned; EXPORT_FOLDER gets a
sub-folder per planned farm, REPORT_PDF a page of all farms and then each planned farm's pages."""

from __future__ import annotations

from qgis.core import (
    QgsProcessing,
    QgsProcessingException,
    QgsProcessingParameterField,
    QgsWkbTypes,
)

from .base import CoveragePlannerAlgorithm, crs_string
from .i18n import format_error, localize, ui_language


def add_farm_parameter(alg: CoveragePlannerAlgorithm) -> None:
    """FARM_FIELD: an optional attribute of FIELDS."""
    alg.addParameter(QgsProcessingParameterField(
        "FARM_FIELD", alg.tr("Farm attribute of the fields (one mission per farm; DEPOT and ROADS may carry it too)"),
        None, "FIELDS", optional=True))


def add_farms_output(alg: CoveragePlannerAlgorithm) -> None:
    """FARMS: one polygon per farm, planned or failed (without FARM_FIELD: the one farm)."""
    alg.add_sink("FARMS", "Farms",  # one per farm value: planned or failed, and why (see the help)
                 QgsProcessing.SourceType.TypeVectorPolygon)


def write_one_farm(alg: CoveragePlannerAlgorithm, parameters, context, fields_name: str, fields, crs, res):
    """FARMS without FARM_FIELD: the one farm planned (``farm_id`` = the FIELDS layer's name), when
    FARMS was given a destination; returns it (None when skipped)."""
    from ..core.season import FARMS, FarmPlan, FarmTask, farm_rows
    from .convert import wkb_type

    task = FarmTask(fields_name, tuple(fields), (), (), None, crs_string(crs), res.settings)
    return alg.write_rows(parameters, "FARMS", context, FARMS.fields, wkb_type(FARMS), crs,
                          farm_rows([FarmPlan(task, res)]))


def _has_field(alg, parameters, name: str, context, field: str) -> bool:
    source = alg.parameterAsSource(parameters, name, context)
    return source is not None and source.fields().lookupField(field) >= 0


def compute_farms(alg: CoveragePlannerAlgorithm, parameters, context, feedback, progress, farm_field: str) -> dict:
    """The whole run with FARM_FIELD: read, split into farms, plan them, write every layer with farm_id."""
    from ..core.errors import PlanningError
    from ..core.outputs import MISSION_LAYERS
    from ..core.pipeline import mission_rows
    from ..core.season import (
        FARMS,
        farm_folders,
        farm_rows,
        plan_farms,
        season_report,
        season_rows,
        season_summary,
        split_farms,
        with_farm_id,
    )
    from .convert import wkb_type
    from .export_mission import PlanExport
    from .parallel_params import execution_from
    from .plan_mission import MissionParameters, read_roads

    export = PlanExport.from_parameters(alg, parameters, context)  # checks EXPORT_FOLDER before planning
    if not _has_field(alg, parameters, "FIELDS", context, farm_field):
        raise QgsProcessingException(alg.tr(
            "FARM_FIELD '{}' is not an attribute of FIELDS: pick the attribute that names each field's farm.").format(
            farm_field))
    feats, crs, fields_name = alg.read_features(
        parameters, "FIELDS", context, want=QgsWkbTypes.GeometryType.PolygonGeometry, want_label="polygon",
        attributes=(farm_field,), feedback=feedback)
    if not feats:
        raise QgsProcessingException(alg.tr(
            "FIELDS ('{}') has no features: add at least one field polygon.").format(fields_name))
    obstacles, _, _ = alg.read_polygons(parameters, "OBSTACLES", context, dest_crs=crs, optional=True)
    no_fly, _, _ = alg.read_polygons(parameters, "NO_FLY", context, dest_crs=crs, optional=True)
    roads, drivable, _ = read_roads(alg, parameters, context, crs)
    roads_by_farm = _has_field(alg, parameters, "ROADS", context, farm_field)
    road_farms = [None] * len(roads)
    if roads_by_farm:
        rf, _, _ = alg.read_features(parameters, "ROADS", context, want=QgsWkbTypes.GeometryType.LineGeometry,
                                     want_label="line", dest_crs=crs, attributes=(farm_field,))
        road_farms = [a.get(farm_field) for _, _, a in rf]
    depot_feats, depot_crs, _ = alg.read_features(
        parameters, "DEPOT", context, want=QgsWkbTypes.GeometryType.PointGeometry, want_label="point",
        dest_crs=crs, attributes=(farm_field,), optional=True)
    depots_by_farm = depot_crs is not None and _has_field(alg, parameters, "DEPOT", context, farm_field)
    settings = MissionParameters.settings(alg, parameters, context, drivable=drivable)
    execution = execution_from(alg, parameters, context)
    try:
        tasks = split_farms([(fid, g, a.get(farm_field)) for fid, g, a in feats], obstacles,
                            [(g, hw, v) for (g, hw), v in zip(roads, road_farms)],
                            [(g, a.get(farm_field)) for _, g, a in depot_feats], farm_field=farm_field,
                            crs=crs_string(crs), settings=settings, roads_by_farm=roads_by_farm,
                            depots_by_farm=depots_by_farm, no_fly=no_fly)
    except PlanningError as e:
        raise QgsProcessingException(format_error(e)) from None
    progress.info(alg.tr("{} farms in FIELDS ('{}' by {}): {}.").format(
        len(tasks), fields_name, farm_field, ", ".join(t.farm_id for t in tasks)))
    plans = plan_farms(tasks, execution, progress)
    failed = [p for p in plans if p.result is None]
    if len(failed) == len(plans):
        raise QgsProcessingException(alg.tr("No farm could be planned, so nothing was written: {}").format(
            "; ".join(alg.tr("farm {}: {}").format(p.task.farm_id, localize(p.error)) for p in failed)))

    rows = season_rows(plans)
    planned = [p for p in plans if p.result is not None]
    per_farm = {p.task.farm_id: mission_rows(p.result) for p in planned}
    exports = {}
    if export:  # a sub-folder per planned farm, its files built now and written after the layers
        names = farm_folders([p.task.farm_id for p in planned])
        for p in planned:
            sub = export.sub_folder(names[p.task.farm_id])
            if sub.folder.exists() and not sub.folder.is_dir():
                raise QgsProcessingException(alg.tr(
                    "EXPORT_FOLDER ({}) holds a file named {}, where farm {}'s ground-station files go: move the "
                    "file, or choose another folder.").format(export.folder, sub.folder.name, p.task.farm_id))
            exports[p.task.farm_id] = (sub, sub.prepare(per_farm[p.task.farm_id], crs, context,
                                                        p.result.settings.fleet.speed, no_fly))
    report_path = alg.parameterAsFileOutput(parameters, "REPORT", context)
    pdf_path = (alg.parameterAsFileOutput(parameters, "REPORT_PDF", context)
                if parameters.get("REPORT_PDF") else "")
    html = None
    if report_path or pdf_path:
        from .report import write_reports

        book = farms_book(alg, plans, farm_field, crs, planned[0].result) if pdf_path else None
        try:
            # each farm's section: its own print layout's maps (legend, scale bar, north arrow) and tables
            documents = [write_reports(p.result, per_farm[p.task.farm_id], crs,
                                       inputs={"FIELDS": fields_name, "CRS": crs.authid() or crs.description(),
                                               farm_field: p.task.farm_id},
                                       exports=exports[p.task.farm_id][1] if p.task.farm_id in exports else None,
                                       html_path=report_path, pdf_path=None, warn=progress.warn,
                                       title=alg.tr("Farm {}").format(p.task.farm_id), book=book)
                         for p in planned]
            if book is not None:
                book.export_pdf(alg.staged_file(pdf_path))
        finally:
            if book is not None:
                book.close()
        if report_path:
            html = season_report(plans, farm_field=farm_field, documents=documents, tr=alg.tr, lang=ui_language())
    # All farms computed and checked: only now write, so a failure leaves nothing half-written.
    out = {}
    for name, layer in MISSION_LAYERS.items():
        spec = with_farm_id(layer)
        out[name] = alg.write_rows(parameters, name, context, spec.fields, wkb_type(spec), crs, rows[name])
    out["FARMS"] = alg.write_rows(parameters, "FARMS", context, FARMS.fields, wkb_type(FARMS), crs,
                                  farm_rows(plans))
    if html is not None:
        out["REPORT"] = alg.write_text(report_path, html)
    if pdf_path:
        out["REPORT_PDF"] = pdf_path
    if export:
        for fid, (sub, _) in exports.items():
            sub.write(feedback)
            progress.info(alg.tr("farm {}: ground-station files in {}").format(fid, sub.folder))
        out["EXPORT_FOLDER"] = str(export.folder)
    for p in plans:
        ws = (p.result.warnings if p.result is not None else ()) + p.log.warnings
        for w in ws:
            progress.warn(alg.tr("farm {}: {}").format(p.task.farm_id, localize(w)))
    for p in failed:
        progress.warn(alg.tr("farm {} was not planned and is missing from every output: {}").format(
            p.task.farm_id, localize(p.error)))
    summary = season_summary(plans)
    feedback.pushInfo(alg.tr("{} of {} farms planned{}; {} sub-areas, {} sorties in all.").format(
        summary["FARMS_PLANNED"], summary["FARM_COUNT"],
        alg.tr(" (not planned: {})").format(summary["FARMS_FAILED"]) if failed else "", summary["SUBAREA_COUNT"],
        summary["SORTIE_COUNT"]))
    out.update(summary)
    return out


def farms_book(alg: CoveragePlannerAlgorithm, plans, farm_field: str, crs, first):
    """REPORT_PDF's book for many farms, its first page the table of every farm (the farms' pages follow)."""
    from ..core.season import season_table
    from .i18n import tr
    from .layout import MARGIN, PAGE_W, ReportBook
    from .report import frame_crs

    failed = [p.task.farm_id for p in plans if p.result is None]
    book = ReportBook(alg.tr("Spraying plans: {} farms").format(len(plans)), frame_crs(first))
    page = book.new_page()
    book.label(alg.tr("Spraying plans: {} farms ({})").format(len(plans), farm_field), page, 6, 15, True, 9)
    book.label(alg.tr("{} farm(s) not planned: {}").format(len(failed), ", ".join(failed)) if failed
               else alg.tr("every farm planned"), page, 16, 10, True)
    # farm, status, fields, sub-areas, sorties, mission h, coverage, car km (mm); why not planned takes the rest
    book.table(season_table(plans, tr), page, MARGIN, 24, PAGE_W - 2 * MARGIN, 7.5, fit=True,
               widths=(34, 16, 12, 16, 14, 16, 16, 16), fill=True)
    return book


__all__ = ["add_farm_parameter", "farms_book", "add_farms_output", "compute_farms", "write_one_farm"]
