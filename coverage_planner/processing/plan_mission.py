"""coverageplanner:planmission — the whole plan in one call (paper Sections IV–VII)."""

from __future__ import annotations

from qgis.core import (
    QgsProcessing,
    QgsProcessingException,
    QgsProcessingParameterDefinition,
    QgsProcessingParameterEnum,
    QgsProcessingParameterFeatureSource,
    QgsProcessingParameterField,
    QgsProcessingParameterFileDestination,
    QgsProcessingParameterString,
    QgsWkbTypes,
)

from .base import CoveragePlannerAlgorithm, crs_string
from .farms import add_farm_parameter, add_farms_output, compute_farms, write_one_farm
from .parallel_params import add_parallel_parameters, execution_from

REQUIRED_ALL = ("numpy", "shapely", "pyclipper", "scipy", "pyproj", "ortools", "cvxpy", "pyscipopt")


class MissionParameters:
    """Parameters and settings shared by planmission and the stage algorithms."""

    # (parameter, label, integer): CoveragePlannerAlgorithm.NUMBER_PARAMS' advanced group.
    ADVANCED = CoveragePlannerAlgorithm.number_params("advanced")

    @staticmethod
    def add_advanced(alg: CoveragePlannerAlgorithm, names: tuple[str, ...] | None = None) -> None:
        from ..core.model import MissionSettings

        defaults = MissionSettings()
        for name, label, integer in MissionParameters.ADVANCED:
            if names is None or name in names:
                alg.add_number(name, label, getattr(defaults, name.lower()), integer=integer, advanced=True)

    @staticmethod
    def settings(alg: CoveragePlannerAlgorithm, parameters, context, names: tuple[str, ...] | None = None, *,
                 car: bool = True, drivable=None):
        """MissionSettings from the fleet parameters, SEED and the advanced ``names`` an algorithm has
        (None: all of them). Settings an algorithm does not expose keep their defaults; values that
        must be positive are checked here, naming the parameter."""
        from ..core.model import MissionSettings

        kw = {}
        for name, _, integer in MissionParameters.ADVANCED:
            if names is not None and name not in names:
                continue
            v = (alg.parameterAsInt if integer else alg.parameterAsDouble)(parameters, name, context)
            if v <= 0:
                raise QgsProcessingException(alg.tr("{} must be greater than 0 (got {}).").format(name, v))
            kw[name.lower()] = v
        if alg.parameterDefinition("CYCLE") is not None:
            from ..core.model import CYCLES

            kw["cycle"] = cycle_from(alg, parameters, context, CYCLES)
        return MissionSettings(
            fleet=alg.fleet_from(parameters, context),
            car=alg.car_from(parameters, context) if car else None,
            seed=alg.parameterAsInt(parameters, "SEED", context),
            drivable=drivable,
            **kw,
        )


def add_cycle_parameter(alg: CoveragePlannerAlgorithm) -> None:
    """CYCLE: a battery swap when a battery or tank needs it (needed), or at every sub-area (the paper)."""
    from ..core.model import CYCLES, DEFAULT_CYCLE

    p = QgsProcessingParameterEnum(
        "CYCLE", alg.tr("Battery cycles (needed: fly on into the next sub-area when battery, tank and radio allow; "
                        "subarea: the paper's one sub-area per cycle)"), list(CYCLES), False, DEFAULT_CYCLE, False,
        usesStaticStrings=True)
    p.setFlags(p.flags() | QgsProcessingParameterDefinition.Flag.FlagAdvanced)
    alg.addParameter(p)


def cycle_from(alg: CoveragePlannerAlgorithm, parameters, context, choices) -> str:
    """CYCLE's value; an index (a model or a script may pass one) is taken as the choice it numbers."""
    raw = parameters.get("CYCLE") if parameters is not None else None
    value = alg.parameterAsEnumString(parameters, "CYCLE", context)
    if isinstance(raw, int) and not isinstance(raw, bool) and 0 <= raw < len(choices):
        value = choices[raw]
    if value not in choices:
        raise QgsProcessingException(alg.tr("CYCLE must be one of {} (got {!r}).").format(", ".join(choices), raw))
    return value


def read_depot(alg: CoveragePlannerAlgorithm, parameters, context, crs, progress):
    """The optional DEPOT point in ``crs`` (shapely), or None; the first point when there are several."""
    feats, depot_crs, name = alg.read_features(
        parameters, "DEPOT", context, want=QgsWkbTypes.GeometryType.PointGeometry, want_label="point",
        dest_crs=crs, optional=True)
    if depot_crs is None:
        return None
    pts = [g for _, g, _ in feats if g is not None]
    if not pts:
        raise QgsProcessingException(alg.tr(
            "DEPOT ('{}') has no point: add the yard where the car starts, or leave DEPOT empty.").format(name))
    if len(pts) > 1:
        progress.warn(alg.tr("DEPOT has {} points; the first is used.").format(len(pts)))
    return pts[0]


def add_no_fly_parameter(alg: CoveragePlannerAlgorithm) -> None:
    """NO_FLY: buildings, woods, power-line corridors no UAV may cross (CLEARANCE is kept from them)."""
    alg.addParameter(QgsProcessingParameterFeatureSource(
        "NO_FLY", alg.tr("No-fly areas (buildings, woods, power lines: flown round at the clearance, not sprayed)"),
        [QgsProcessing.SourceType.TypeVectorPolygon], optional=True))


def add_roads_parameters(alg: CoveragePlannerAlgorithm, *, optional: bool = False) -> None:
    alg.addParameter(QgsProcessingParameterFeatureSource(
        "ROADS", alg.tr("Roads (e.g. OSM lines with a highway attribute)"),
        [QgsProcessing.SourceType.TypeVectorLine], optional=optional))
    alg.addParameter(QgsProcessingParameterField(
        "HIGHWAY_FIELD", alg.tr("Road class attribute"), "highway", "ROADS", optional=True))
    p = QgsProcessingParameterString(
        "DRIVABLE", alg.tr("Road classes the car may drive (comma-separated; empty: OSM's drivable classes)"),
        "", optional=True)
    p.setFlags(p.flags() | QgsProcessingParameterDefinition.Flag.FlagAdvanced)
    alg.addParameter(p)


def read_roads(alg: CoveragePlannerAlgorithm, parameters, context, dest_crs, *, optional: bool = False):
    """(line, highway) pairs of ROADS in ``dest_crs``, the drivable list, and the layer name."""
    field = alg.parameterAsString(parameters, "HIGHWAY_FIELD", context) or "highway"
    feats, crs, name = alg.read_features(
        parameters, "ROADS", context, want=QgsWkbTypes.GeometryType.LineGeometry, want_label="line",
        dest_crs=dest_crs, attributes=(field,), optional=optional)
    if crs is None:
        return None, None, name
    if not feats:
        raise QgsProcessingException(alg.tr(
            "ROADS ('{}') has no features: load the farm's road layer (e.g. OSM lines) or draw the farm tracks."
        ).format(name))
    text = alg.parameterAsString(parameters, "DRIVABLE", context).strip()
    drivable = tuple(c.strip() for c in text.split(",") if c.strip()) or None
    roads = [(g, a.get(field)) for _, g, a in feats]
    return roads, drivable, name


class PlanMission(CoveragePlannerAlgorithm):
    NAME = "planmission"
    DISPLAY = "Plan the whole mission"
    NEEDS = REQUIRED_ALL

    def initAlgorithm(self, config=None):  # noqa: N802
        self.addParameter(QgsProcessingParameterFeatureSource(
            "FIELDS", self.tr("Fields"), [QgsProcessing.SourceType.TypeVectorPolygon]))
        self.addParameter(QgsProcessingParameterFeatureSource(
            "OBSTACLES", self.tr("No-spray obstacles"), [QgsProcessing.SourceType.TypeVectorPolygon], optional=True))
        add_no_fly_parameter(self)
        add_roads_parameters(self)
        self.addParameter(QgsProcessingParameterFeatureSource(
            "DEPOT", self.tr("Depot (car start and end; default: the road nearest the farm's centre)"),
            [QgsProcessing.SourceType.TypeVectorPoint], optional=True))
        add_farm_parameter(self)  # issue 12: one mission per farm
        self.add_fleet_parameters(car=True)
        self.add_seed_parameter()
        MissionParameters.add_advanced(self)
        add_cycle_parameter(self)
        add_parallel_parameters(self)
        for name, label, typ in (
            ("SUBAREAS", "Sub-areas", QgsProcessing.SourceType.TypeVectorPolygon),
            ("TRAILS", "Trails", QgsProcessing.SourceType.TypeVectorLine),
            ("UAV_PATHS", "UAV paths", QgsProcessing.SourceType.TypeVectorLine),
            ("CAR_ROUTE", "Car route", QgsProcessing.SourceType.TypeVectorLine),
            ("STOPS", "Car stops", QgsProcessing.SourceType.TypeVectorPoint),
            ("NO_SPRAY", "No-spray areas", QgsProcessing.SourceType.TypeVectorPolygon),
        ):
            self.add_sink(name, label, typ, main=name == "UAV_PATHS")
        add_farms_output(self)
        self.addParameter(QgsProcessingParameterFileDestination(
            "REPORT", self.tr("Report"), self.tr("HTML files (*.html)"), optional=True))
        self.addParameter(QgsProcessingParameterFileDestination(
            "REPORT_PDF", self.tr("PDF report"), self.tr("PDF files (*.pdf)"), optional=True))
        from .export_mission import add_export_folder_parameter

        add_export_folder_parameter(self)  # issue 9: ground-station files (exportmission's defaults)

    def make_progress(self, feedback):
        from ..core.pipeline import MISSION_STEPS
        from .feedback import StepFeedback

        return StepFeedback(feedback, MISSION_STEPS)

    def compute(self, parameters, context, feedback, progress):
        from ..core.outputs import MISSION_LAYERS
        from ..core.pipeline import mission_rows, mission_summary, plan_mission
        from ..core.progress import begin_step
        from .convert import wkb_type

        farm_field = self.parameterAsString(parameters, "FARM_FIELD", context)
        if farm_field:
            return compute_farms(self, parameters, context, feedback, progress, farm_field)
        begin_step(progress, "read")
        fields, crs, fields_name = self.read_polygons(parameters, "FIELDS", context, feedback=feedback)
        if not fields:
            raise QgsProcessingException(self.tr(
                "FIELDS ('{}') has no features: add at least one field polygon.").format(fields_name))
        obstacles, _, _ = self.read_polygons(parameters, "OBSTACLES", context, dest_crs=crs, optional=True)
        no_fly, _, _ = self.read_polygons(parameters, "NO_FLY", context, dest_crs=crs, optional=True)
        roads, drivable, _ = read_roads(self, parameters, context, crs)
        depot = read_depot(self, parameters, context, crs, progress)
        settings = MissionParameters.settings(self, parameters, context, drivable=drivable)
        from .export_mission import PlanExport

        export = PlanExport.from_parameters(self, parameters, context)  # checks EXPORT_FOLDER before planning
        execution = execution_from(self, parameters, context)
        res = plan_mission(fields, obstacles, roads, depot, crs=crs_string(crs), settings=settings, progress=progress,
                           no_fly=no_fly, execution=execution)
        begin_step(progress, "write")
        rows = mission_rows(res)
        summary = mission_summary(res)
        report_path = self.parameterAsFileOutput(parameters, "REPORT", context)
        pdf_path = self.parameterAsFileOutput(parameters, "REPORT_PDF", context)
        exports = export.prepare(rows, crs, context, settings.fleet.speed, no_fly) if export else None
        html = None
        if report_path or pdf_path:
            from .report import write_reports

            inputs = {"FIELDS": fields_name, "CRS": crs.authid() or crs.description()}
            html = write_reports(res, rows, crs, inputs=inputs, exports=exports, html_path=report_path,
                                 pdf_path=self.staged_file(pdf_path) if pdf_path else None, warn=progress.warn)
        # All computed and checked: only now write, so a failure leaves nothing half-written.
        out = {name: self.write_rows(parameters, name, context, layer.fields, wkb_type(layer), crs, rows[name])
               for name, layer in MISSION_LAYERS.items()}
        out["FARMS"] = write_one_farm(self, parameters, context, fields_name, fields, crs, res)
        if export:
            out["EXPORT_FOLDER"] = export.write(feedback)
        if report_path:
            out["REPORT"] = self.write_text(report_path, html)
        if pdf_path:
            out["REPORT_PDF"] = pdf_path
        progress.set_fraction(1.0)
        for w in res.warnings:
            progress.warn(w)
        feedback.pushInfo(self.tr(
            "{} sub-areas, {} sorties; mission {:.2f} h (lower bound {:.2f} h; {:.3f} × T* = {:.2f} h); coverage "
            "{:.4f}; transit share {:.3f}; planned in {:.1f} s; plan checker: all checks passed."
        ).format(summary["SUBAREA_COUNT"], summary["SORTIE_COUNT"], summary["MISSION_TIME_S"] / 3600,
                 summary["MISSION_LOWER_BOUND_S"] / 3600, summary["MISSION_OVER_BOUND"],
                 summary["MISSION_BOUND_S"] / 3600, summary["COVERAGE"], summary["TRANSIT_SHARE"],
                 summary["PLANNING_TIME_S"]))
        out.update(summary)
        return out
