"""coverageplanner:replanremaining — the rest of an interrupted mission (issue 15), as a plan of its own."""

from __future__ import annotations

from qgis.core import (
    QgsProcessing,
    QgsProcessingException,
    QgsProcessingParameterFeatureSource,
    QgsProcessingParameterFileDestination,
    QgsProcessingParameterString,
    QgsWkbTypes,
)

from .base import CoveragePlannerAlgorithm, crs_string
from .parallel_params import add_parallel_parameters, execution_from
from .plan_mission import REQUIRED_ALL, MissionParameters, add_no_fly_parameter, add_roads_parameters, read_depot

#: The attributes read from the plan's layers (planmission's output contract).
PLAN_FIELDS = {
    "PLAN_UAV_PATHS": ("subarea_id", "uav", "end_s", "spray_m"),
    "PLAN_TRAILS": ("trail_id", "subarea_id", "uav", "length_m"),
}


class ReplanRemaining(CoveragePlannerAlgorithm):
    NAME = "replanremaining"
    DISPLAY = "Replan the rest of a mission"
    NEEDS = REQUIRED_ALL
    TAGS = ("replan", "resume", "interrupted", "remaining", "as-applied")

    def initAlgorithm(self, config=None):  # noqa: N802
        self.addParameter(QgsProcessingParameterFeatureSource(
            "FIELDS", self.tr("Fields as they are now"), [QgsProcessing.SourceType.TypeVectorPolygon]))
        self.addParameter(QgsProcessingParameterFeatureSource(
            "OBSTACLES", self.tr("No-spray obstacles"), [QgsProcessing.SourceType.TypeVectorPolygon], optional=True))
        add_no_fly_parameter(self)
        add_roads_parameters(self)
        self.addParameter(QgsProcessingParameterFeatureSource(
            "DEPOT", self.tr("Depot (where the car ends; default: the road nearest the farm's centre)"),
            [QgsProcessing.SourceType.TypeVectorPoint], optional=True))
        self.addParameter(QgsProcessingParameterFeatureSource(
            "PLAN_TRAILS", self.tr("Trails of the plan being resumed (its TRAILS)"),
            [QgsProcessing.SourceType.TypeVectorLine]))
        self.addParameter(QgsProcessingParameterFeatureSource(
            "PLAN_UAV_PATHS", self.tr("UAV paths of the plan being resumed (its UAV_PATHS)"),
            [QgsProcessing.SourceType.TypeVectorLine]))
        self.addParameter(QgsProcessingParameterString(
            "COMPLETED", self.tr("Completed: sub-areas done whole and sub-area:UAV sorties, e.g. 1,2,3,4:1,4:2"),
            "", optional=True))
        self.addParameter(QgsProcessingParameterFeatureSource(
            "SPRAYED", self.tr("Ground already sprayed (e.g. an as-applied map)"),
            [QgsProcessing.SourceType.TypeVectorPolygon], optional=True))
        self.addParameter(QgsProcessingParameterFeatureSource(
            "CAR_POSITION", self.tr("Where the car is now (default: the landing stop of the last completed sortie)"),
            [QgsProcessing.SourceType.TypeVectorPoint], optional=True))
        self.add_fleet_parameters(car=True)
        self.add_seed_parameter()
        MissionParameters.add_advanced(self)
        add_parallel_parameters(self)
        # planmission's layers, of the rest only (labels spelled out: scripts/update_ts.py collects them)
        self.add_sink("SUBAREAS", "Sub-areas left", QgsProcessing.SourceType.TypeVectorPolygon)
        self.add_sink("TRAILS", "Trails left", QgsProcessing.SourceType.TypeVectorLine)
        self.add_sink("UAV_PATHS", "UAV paths left", QgsProcessing.SourceType.TypeVectorLine, main=True)
        self.add_sink("CAR_ROUTE", "Car route left", QgsProcessing.SourceType.TypeVectorLine)
        self.add_sink("STOPS", "Car stops left", QgsProcessing.SourceType.TypeVectorPoint)
        self.addParameter(QgsProcessingParameterFileDestination(
            "REPORT", self.tr("Report of the rest"), self.tr("HTML files (*.html)"), optional=True))
        self.addParameter(QgsProcessingParameterFileDestination(
            "REPORT_PDF", self.tr("PDF report of the rest"), self.tr("PDF files (*.pdf)"), optional=True))
        from .export_mission import add_export_folder_parameter

        add_export_folder_parameter(self)  # the new sorties only

    def make_progress(self, feedback):
        from ..core.pipeline import MISSION_STEPS
        from .feedback import StepFeedback

        return StepFeedback(feedback, MISSION_STEPS)

    # -- reading -------------------------------------------------------------------
    def _check_plan_layer(self, parameters, name: str, context) -> None:
        source = self.parameterAsSource(parameters, name, context)
        if source is None:
            return
        names = [f.name() for f in source.fields()]
        missing = [f for f in PLAN_FIELDS[name] if f not in names]
        if missing:
            raise QgsProcessingException(self.tr(
                "{} ('{}') has no field {}: give the {} layer that planmission (or replanremaining) wrote for the "
                "plan being resumed, with its fields as written.").format(
                name, source.sourceName() or name, ", ".join(missing), name.replace("PLAN_", "")))

    def read_plan(self, parameters, context, crs):
        from ..core.replan import PlanSortieIn, PlanTrailIn, PriorPlan

        layers = {}
        for name in ("PLAN_UAV_PATHS", "PLAN_TRAILS"):
            self._check_plan_layer(parameters, name, context)
            feats, _, layer_name = self.read_features(
                parameters, name, context, want=QgsWkbTypes.GeometryType.LineGeometry, want_label="line",
                dest_crs=crs, attributes=PLAN_FIELDS[name])
            layers[name] = (feats, layer_name)
        paths, paths_name = layers["PLAN_UAV_PATHS"]
        trails, trails_name = layers["PLAN_TRAILS"]
        self.plan_layer_name = paths_name
        return PriorPlan(
            sorties=tuple(PlanSortieIn(fid, a["subarea_id"], a["uav"], a["end_s"], a["spray_m"], g)
                          for fid, g, a in paths),
            trails=tuple(PlanTrailIn(fid, a["trail_id"], a["subarea_id"], a["uav"], a["length_m"], g)
                         for fid, g, a in trails),
            sorties_name=f"PLAN_UAV_PATHS ('{paths_name}')", trails_name=f"PLAN_TRAILS ('{trails_name}')")

    def read_car_position(self, parameters, context, crs, progress):
        feats, pos_crs, name = self.read_features(
            parameters, "CAR_POSITION", context, want=QgsWkbTypes.GeometryType.PointGeometry, want_label="point",
            dest_crs=crs, optional=True)
        if pos_crs is None:
            return None
        pts = [g for _, g, _ in feats if g is not None]
        if not pts:
            raise QgsProcessingException(self.tr(
                "CAR_POSITION ('{}') has no point in the FIELDS CRS: add the point where the car stands (check the "
                "layer's CRS), or leave CAR_POSITION empty.").format(name))
        if len(pts) > 1:
            progress.warn(self.tr("CAR_POSITION has {} points; the first is used.").format(len(pts)))
        return pts[0]

    # -- running -------------------------------------------------------------------
    def compute(self, parameters, context, feedback, progress):
        from ..core.outputs import MISSION_LAYERS
        from ..core.pipeline import mission_rows, mission_summary
        from ..core.progress import begin_step
        from ..core.replan import replan_mission, replan_summary, replan_tables
        from .convert import wkb_type

        begin_step(progress, "read")
        fields, crs, fields_name = self.read_polygons(parameters, "FIELDS", context, feedback=feedback)
        if not fields:
            raise QgsProcessingException(self.tr(
                "FIELDS ('{}') has no features: add at least one field polygon.").format(fields_name))
        obstacles, _, _ = self.read_polygons(parameters, "OBSTACLES", context, dest_crs=crs, optional=True)
        no_fly, _, _ = self.read_polygons(parameters, "NO_FLY", context, dest_crs=crs, optional=True)
        sprayed, _, _ = self.read_polygons(parameters, "SPRAYED", context, dest_crs=crs, optional=True)
        from .plan_mission import read_roads

        roads, drivable, _ = read_roads(self, parameters, context, crs)
        depot = read_depot(self, parameters, context, crs, progress)
        plan = self.read_plan(parameters, context, crs)
        car_position = self.read_car_position(parameters, context, crs, progress)
        completed = self.parameterAsString(parameters, "COMPLETED", context)
        settings = MissionParameters.settings(self, parameters, context, drivable=drivable)
        from .export_mission import PlanExport

        export = PlanExport.from_parameters(self, parameters, context)  # checks EXPORT_FOLDER before planning
        execution = execution_from(self, parameters, context)
        rep = replan_mission(fields, obstacles, roads, depot, plan=plan, completed=completed, sprayed=sprayed,
                             car_position=car_position, crs=crs_string(crs), settings=settings, progress=progress,
                             no_fly=no_fly, execution=execution)
        res = rep.mission
        begin_step(progress, "write")
        rows = mission_rows(res)
        # planmission's NO_SPRAY reads the farm's outline less what is to spray: for the rest that would show the
        # ground sprayed already as walled in, so the rest has no NO_SPRAY layer (the report's done/left table says it)
        rows["NO_SPRAY"] = []
        summary = mission_summary(res)
        report_path = self.parameterAsFileOutput(parameters, "REPORT", context)
        pdf_path = self.parameterAsFileOutput(parameters, "REPORT_PDF", context)
        exports = export.prepare(rows, crs, context, settings.fleet.speed, no_fly) if export else None
        html = None
        if report_path or pdf_path:
            from .i18n import tr
            from .report import write_reports

            inputs = {"FIELDS": fields_name, "PLAN_UAV_PATHS": self.plan_layer_name, "COMPLETED": completed or "—",
                      "CRS": crs.authid() or crs.description()}
            html = write_reports(res, rows, crs, inputs=inputs, exports=exports, html_path=report_path,
                                 pdf_path=self.staged_file(pdf_path) if pdf_path else None, warn=progress.warn,
                                 title=tr("Spraying mission: the rest after an interruption"),
                                 tables=replan_tables(rep, inputs=inputs, tr=tr))
        # All computed and checked: only now write, so a failure leaves nothing half-written.
        out = {name: self.write_rows(parameters, name, context, layer.fields, wkb_type(layer), crs, rows[name])
               for name, layer in MISSION_LAYERS.items() if name != "NO_SPRAY"}
        if export:
            out["EXPORT_FOLDER"] = export.write(feedback)
        if report_path:
            out["REPORT"] = self.write_text(report_path, html)
        if pdf_path:
            out["REPORT_PDF"] = pdf_path
        progress.set_fraction(1.0)
        for w in res.warnings:
            progress.warn(w)
        extra = replan_summary(rep)
        feedback.pushInfo(self.tr(
            "Done {:.2f} ha, left {:.2f} ha: {} new sub-areas, {} sorties; the rest takes {:.2f} h (lower bound "
            "{:.2f} h) from the restart; coverage {:.4f}; {:.1f} m² sprayed twice; planned in {:.1f} s; plan "
            "checker: all checks passed."
        ).format(extra["DONE_AREA_M2"] / 10000, extra["LEFT_AREA_M2"] / 10000, summary["SUBAREA_COUNT"],
                 summary["SORTIE_COUNT"], summary["MISSION_TIME_S"] / 3600, summary["MISSION_LOWER_BOUND_S"] / 3600,
                 summary["COVERAGE"], extra["TWICE_AREA_M2"], summary["PLANNING_TIME_S"]))
        out.update(summary)
        out.update(extra)
        return out
