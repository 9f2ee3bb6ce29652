"""planmission with FARM_FIELD (issue 12): one mission per farm value, every layer with farm_id,
a FARMS layer and a report that name the farms that could not be planned."""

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
    from ..core.season import (
        FARMS,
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

    if PlanExport.from_parameters(alg, parameters, context):
        raise QgsProcessingException(alg.tr(
            "EXPORT_FOLDER is not written for a run of many farms (FARM_FIELD {}): leave EXPORT_FOLDER empty and run "
            "exportmission on one farm's layers (filter them by farm_id), or plan that farm alone.").format(farm_field))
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
    report_path = alg.parameterAsFileOutput(parameters, "REPORT", context)
    if parameters.get("REPORT_PDF") and alg.parameterAsFileOutput(parameters, "REPORT_PDF", context):
        progress.warn(alg.tr("REPORT_PDF is not written with FARM_FIELD (one layout per farm is not made yet): "
                             "the HTML REPORT has a section per farm."))
    html = None
    if report_path:
        from ..core.pipeline import mission_rows
        from .report import write_reports

        # each farm's section: its own print layout's maps (legend, scale bar, north arrow) and tables
        documents = [write_reports(p.result, mission_rows(p.result), crs,
                                   inputs={"FIELDS": fields_name, "CRS": crs.authid() or crs.description(),
                                           farm_field: p.task.farm_id},
                                   exports=None, html_path=report_path, pdf_path=None, warn=progress.warn,
                                   title=alg.tr("Farm {}").format(p.task.farm_id))
                     for p in plans if p.result is not None]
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


__all__ = ["add_farm_parameter", "add_farms_output", "compute_farms", "write_one_farm"]
