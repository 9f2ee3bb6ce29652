"""What every coverage_planner algorithm shares: parameters, tr(), help, errors, progress."""

from __future__ import annotations

import importlib.util
from pathlib import Path
from typing import Any, Callable

from qgis.core import (
    QgsFeatureRequest,
    QgsProcessing,
    QgsProcessingAlgorithm,
    QgsProcessingException,
    QgsProcessingFeedback,
    QgsProcessingParameterDefinition,
    QgsProcessingParameterNumber,
    QgsWkbTypes,
)
from qgis.PyQt.QtGui import QIcon

from ..__about__ import RESOURCES_DIR
from .i18n import format_error, localize, tr

#: Decimals a number shows in the dialog, by the unit in its label ("Swath width (m)"); integers show none.
DECIMALS_BY_UNIT = {"m": 1, "m/s": 1, "m/s²": 2, "min": 1, "s": 1, "ms": 0, "L": 1, "L/ha": 1, "%": 0, "km": 2}
#: Where the unit's rule does not fit the parameter.
DECIMALS_OF = {"COMM_RADIUS": 0, "MIQP_TIME_LIMIT_S": 0}


def decimals_for(name: str, label: str) -> int:
    """The decimals of a (non-integer) number parameter: :data:`DECIMALS_OF`, else by the unit in
    the first parentheses of its label, else 2."""
    import re

    if name in DECIMALS_OF:
        return DECIMALS_OF[name]
    m = re.search(r"\(([^)]*)\)", label)
    unit = m.group(1).split(";")[0].split(",")[0].split(" ")[0].strip() if m else ""
    return DECIMALS_BY_UNIT.get(unit, 2)


#: Python packages the planning core needs (the stage algorithms; planmission needs the solvers too).
REQUIRED = ("numpy", "shapely", "pyclipper", "scipy", "pyproj")


def install_hint(names: list[str]) -> str:
    """What to tell the user when packages are missing: the plugin's installer, or the command."""
    from .. import deps

    try:
        target = deps.deps_dir()
    except Exception:  # noqa: BLE001 (no QGIS profile: a script)
        target = None
    return tr("Install them from the menu Plugins > Coverage planner > Install Python packages…, or run: {}").format(
        deps.manual_hint(names, target))


def missing_packages(names: tuple[str, ...]) -> list[str]:
    return [n for n in names if importlib.util.find_spec(n) is None]


class FeedbackProgress:
    """Adapts QgsProcessingFeedback to the core's Progress protocol."""

    def __init__(self, feedback: QgsProcessingFeedback | None) -> None:
        self.feedback = feedback
        self.warnings: list[str] = []

    def set_fraction(self, fraction: float) -> None:
        if self.feedback is not None:
            self.feedback.setProgress(100.0 * min(max(fraction, 0.0), 1.0))

    def info(self, message: str) -> None:
        if self.feedback is not None:
            self.feedback.pushInfo(localize(message))  # the core's message in QGIS's language

    def warn(self, message: str) -> None:
        self.warnings.append(message)
        if self.feedback is not None:
            self.feedback.pushWarning(localize(message))

    def canceled(self) -> bool:
        return self.feedback is not None and self.feedback.isCanceled()


class CoveragePlannerAlgorithm(QgsProcessingAlgorithm):
    """Base of every algorithm: subclasses set NAME, DISPLAY, GROUP, NEEDS and implement compute()."""

    NAME = ""
    DISPLAY = ""
    GROUP = "Coverage planning"
    GROUP_ID = "coverageplanning"
    NEEDS: tuple[str, ...] = REQUIRED

    #: Toolbox search words of every algorithm; a subclass adds its own in TAGS.
    COMMON_TAGS = ("drone", "UAV", "spraying", "agriculture", "coverage", "farm", "crop protection",
                   "path planning", "fleet")
    TAGS: tuple[str, ...] = ()

    def tr(self, text: str) -> str:
        return tr(text)

    def tags(self) -> list[str]:
        return [self.tr(t) for t in self.COMMON_TAGS + self.TAGS]

    def createInstance(self):  # noqa: N802
        return type(self)()

    def name(self) -> str:
        return self.NAME

    def displayName(self) -> str:  # noqa: N802
        return self.tr(self.DISPLAY)

    def group(self) -> str:
        return self.tr(self.GROUP)

    def groupId(self) -> str:  # noqa: N802
        return self.GROUP_ID

    def icon(self) -> QIcon:
        return QIcon(str(RESOURCES_DIR / "icons" / "coverage_planner.svg"))

    def shortHelpString(self) -> str:  # noqa: N802
        from .help import help_body

        return help_body(self)

    def helpUrl(self) -> str:  # noqa: N802
        from .help import help_file

        path = help_file(self)
        return path.as_uri() if path is not None else ""

    # -- shared parameter builders -------------------------------------------------
    def add_number(self, name: str, label: str, default: float, *, minimum: float | None = None,
                   maximum: float | None = None, integer: bool = False, advanced: bool = False,
                   optional: bool = False) -> None:
        typ = QgsProcessingParameterNumber.Type.Integer if integer else QgsProcessingParameterNumber.Type.Double
        p = QgsProcessingParameterNumber(name, self.tr(label), typ, default, optional)
        if not integer:
            p.setMetadata({"widget_wrapper": {"decimals": decimals_for(name, label)}})
        if minimum is not None:
            p.setMinimum(minimum)
        if maximum is not None:
            p.setMaximum(maximum)
        if advanced:
            p.setFlags(p.flags() | QgsProcessingParameterDefinition.Flag.FlagAdvanced)
        self.addParameter(p)

    def add_sink(self, name: str, label: str, typ, *, main: bool = False) -> None:
        """An output layer; keep ``label`` short (it becomes the layer's name in the Layers panel; the
        help says what the layer holds). Every output is optional, as in QGIS's own
        algorithms: the main one defaults to a temporary layer, the others are written only when
        given a destination (the dialog creates them by default; ``qgis_process`` skips those it is
        not given)."""
        from qgis.core import QgsProcessingParameterFeatureSink

        default = QgsProcessing.TEMPORARY_OUTPUT if main else None
        self.addParameter(QgsProcessingParameterFeatureSink(
            name, self.tr(label), typ, default, True, True))

    # The number parameters every algorithm shares, in one table: (parameter, label, integer, group).
    # The parameter is the Fleet, CarSpec or MissionSettings field in upper case, and its default is
    # that field's (the fleet's are the DJI T16 figures); "advanced" ones are solver knobs.
    NUMBER_PARAMS = (
        ("NUM_UAVS", "Number of UAVs (K)", True, "fleet"),
        ("SPEED", "UAV speed (m/s)", False, "fleet"),
        ("SWATH_WIDTH", "Swath width (m)", False, "fleet"),
        ("SPRAY_TIME", "Spraying time per tank (min)", False, "fleet"),
        ("FLIGHT_TIME", "Flight time per battery, to and from the car included (min)", False, "fleet"),
        ("COMM_RADIUS", "Radio range UAV-car (m)", False, "fleet"),
        ("TANK_VOLUME", "Tank volume (L)", False, "fleet"),
        ("APPLICATION_RATE", "Application rate (L/ha; 0 = off: a tank lasts the spraying time)", False, "fleet"),
        ("RESERVE", "Battery reserve never planned (% of the flight time)", False, "fleet"),
        ("ACCELERATION", "UAV acceleration and braking (m/s²; 0 = constant speed, corners free)", False, "fleet"),
        ("CLEARANCE", "Clearance kept from the no-fly areas (m)", False, "fleet"),
        ("CAR_SPEED", "Car speed (m/s)", False, "car"),
        ("SERVICE_TIME", "Service time at the car per stop: batteries and tanks (min)", False, "car"),
        ("PARTITION_POPULATION", "Partition GA: population", True, "advanced"),
        ("PARTITION_ITERATIONS", "Partition GA: iterations", True, "advanced"),
        ("UAV_POPULATION", "UAV plan GA (RKGA): population", True, "advanced"),
        ("UAV_ITERATIONS", "UAV plan GA (RKGA): iterations", True, "advanced"),
        ("SOLVE_TIME_LIMIT_MS", "OR-Tools routing: safety time limit per solve (ms)", True, "advanced"),
        ("MIQP_TIME_LIMIT_S", "Access-point MIQP (SCIP): safety time limit per sub-area (s)", False, "advanced"),
    )

    @classmethod
    def number_params(cls, group: str) -> tuple[tuple[str, str, bool], ...]:
        """(parameter, label, integer) of one group of :attr:`NUMBER_PARAMS`."""
        return tuple((n, label, integer) for n, label, integer, g in cls.NUMBER_PARAMS if g == group)

    def add_fleet_parameters(self, *, car: bool = False) -> None:
        from ..core.model import CarSpec, Fleet

        for spec, group in ((Fleet(), "fleet"), (CarSpec(), "car") if car else (None, "")):
            for name, label, integer in self.number_params(group):
                self.add_number(name, label, getattr(spec, name.lower()), integer=integer)

    def add_seed_parameter(self) -> None:
        self.add_number("SEED", "Random seed (same inputs and seed give the same plan)", 0, integer=True)

    def fleet_from(self, parameters, context):
        """The core's Fleet from the parameters; bad values raise a clear QgsProcessingException."""
        from ..core.errors import FleetError
        from ..core.model import Fleet

        try:
            return Fleet(
                num_uavs=self.parameterAsInt(parameters, "NUM_UAVS", context),
                speed=self.parameterAsDouble(parameters, "SPEED", context),
                swath_width=self.parameterAsDouble(parameters, "SWATH_WIDTH", context),
                spray_time=self.parameterAsDouble(parameters, "SPRAY_TIME", context),
                flight_time=self.parameterAsDouble(parameters, "FLIGHT_TIME", context),
                comm_radius=self.parameterAsDouble(parameters, "COMM_RADIUS", context),
                tank_volume=self.parameterAsDouble(parameters, "TANK_VOLUME", context),
                application_rate=self.parameterAsDouble(parameters, "APPLICATION_RATE", context),
                reserve=self.parameterAsDouble(parameters, "RESERVE", context),
                acceleration=self.parameterAsDouble(parameters, "ACCELERATION", context),
                clearance=self.parameterAsDouble(parameters, "CLEARANCE", context),
            )
        except FleetError as e:
            raise QgsProcessingException(format_error(e)) from e

    def car_from(self, parameters, context):
        from ..core.errors import FleetError
        from ..core.model import CarSpec

        try:
            return CarSpec(car_speed=self.parameterAsDouble(parameters, "CAR_SPEED", context),
                           service_time=self.parameterAsDouble(parameters, "SERVICE_TIME", context))
        except FleetError as e:
            raise QgsProcessingException(format_error(e)) from e

    # -- running -------------------------------------------------------------------
    def processAlgorithm(self, parameters: dict[str, Any], context, feedback) -> dict[str, Any]:  # noqa: N802
        missing = missing_packages(self.NEEDS)
        if missing:
            raise QgsProcessingException(self.tr(
                "This algorithm needs the Python package(s) {} which are not installed. {}"
            ).format(", ".join(missing), install_hint(missing)))
        from ..core.errors import PlanningError
        from .staging import Staging

        self._staging = Staging()
        self._staged_paths: dict[str, str] = {}
        self._feedback = feedback
        try:
            try:
                out = self.compute(parameters, context, feedback, self.make_progress(feedback))
                self._commit_outputs(context)
                return out
            except BaseException:
                self._staging.discard()  # a failed or cancelled run leaves nothing behind
                raise
        except QgsProcessingException:
            raise
        except PlanningError as e:
            raise QgsProcessingException(format_error(e)) from None  # the message says it all; no traceback
        except Exception as e:  # a bug of ours: say so plainly, keep the traceback for the log
            import traceback

            if feedback is not None:
                feedback.pushDebugInfo(traceback.format_exc())
            raise QgsProcessingException(self.tr(
                "{} stopped on an internal error ({}: {}). Nothing was written. Please report it "
                "with the log (Processing > History)."
            ).format(self.name(), type(e).__name__, e)) from e

    def _commit_outputs(self, context) -> None:
        """Moves the staged outputs into place; the layers QGIS loads afterwards are the final files."""
        self._staging.commit()
        if not self._staged_paths:
            return
        loads = context.layersToLoadOnCompletion()
        context.setLayersToLoadOnCompletion({self._staged_paths.get(k, k): v for k, v in loads.items()})

    def make_progress(self, feedback) -> FeedbackProgress:
        """The core's Progress on ``feedback`` (an algorithm with named steps returns a StepFeedback)."""
        return FeedbackProgress(feedback)

    def compute(self, parameters, context, feedback, progress: FeedbackProgress) -> dict[str, Any]:
        raise NotImplementedError

    def _staged(self, parameters, name: str, context) -> tuple[dict[str, Any], str | None]:
        """``parameters`` with the output ``name`` pointed into a hidden staging folder when it is a
        plain file, and the final destination (None when written directly)."""
        from qgis.core import QgsProcessingOutputLayerDefinition, QgsProperty

        from .staging import is_plain_file

        given = parameters.get(name)
        raw = given.sink.staticValue() if isinstance(given, QgsProcessingOutputLayerDefinition) else given
        if not sink_requested(parameters, name) or str(raw).startswith((QgsProcessing.TEMPORARY_OUTPUT, "memory:")):
            # Not parameterAsOutputLayer: it would register "memory:<name>" to load on completion beside
            # the layer the sink really makes, and the desktop would report it as "not correctly generated".
            return parameters, None
        dest = self.parameterAsOutputLayer(parameters, name, context)
        if not is_plain_file(dest):
            return parameters, None
        tmp = self._staging.stage(dest)
        if isinstance(given, QgsProcessingOutputLayerDefinition):
            definition = QgsProcessingOutputLayerDefinition(given)
            definition.sink = QgsProperty.fromValue(tmp)
        else:
            definition = QgsProcessingOutputLayerDefinition(tmp)
        self._staged_paths[tmp] = dest
        return {**parameters, name: definition}, dest

    def staged_file(self, path: str) -> str:
        """Where to write a file output (a PDF) now: its place in the staging folder, moved to
        ``path`` when every output is written."""
        from .staging import is_plain_file

        return self._staging.stage(path) if is_plain_file(path) else path

    def write_text(self, path: str, text: str) -> str:
        """Writes a text output (a report) through the staging folder; returns ``path``."""
        from .staging import is_plain_file

        target = self._staging.stage(path) if is_plain_file(path) else path
        Path(target).write_text(text, encoding="utf-8")
        return path

    # -- writing layers ------------------------------------------------------------
    def write_rows(self, parameters, name: str, context, spec, wkb_type, crs, rows) -> str | None:
        """Writes core rows (see core.pipeline.Row) to the sink ``name``; returns its destination
        (None when the optional output was skipped).

        Call only once everything is computed, so that a failure leaves nothing half-written.
        """
        from qgis.core import QgsFeature, QgsFeatureSink

        from .convert import attribute_values, from_shapely, linestring_m, make_fields

        fields = make_fields(spec)
        staged, final = self._staged(parameters, name, context)
        sink, dest = self.parameterAsSink(staged, name, context, fields, wkb_type, crs)
        if sink is None:
            if not sink_requested(parameters, name):
                return None  # an optional output the user skipped
            raise QgsProcessingException(self.invalidSinkError(parameters, name))
        for row in rows:
            f = QgsFeature(fields)
            if row.m is not None:
                f.setGeometry(linestring_m(list(row.geometry.coords), row.m))
            else:
                f.setGeometry(from_shapely(row.geometry))
            f.setAttributes(attribute_values(spec, row.attributes))
            if not sink.addFeature(f, QgsFeatureSink.Flag.FastInsert):
                raise QgsProcessingException(self.tr("{}: a feature could not be written ({}).").format(
                    name, sink.lastError() if hasattr(sink, "lastError") else "write failed"))
        sink.flushBuffer()
        del sink  # closes the file before it is moved into place
        self._style_output(name, dest, final, context)
        return final or dest

    def _style_output(self, name: str, written: str, final: str | None, context) -> None:
        """The output's look: stored in a GeoPackage as its default style (a user's own default style
        in the file being replaced is kept), and applied when the desktop loads the layer."""
        from .styles import StylePostProcessor, store_style, style_file, user_style_of

        if style_file(name) is None:
            return
        warn = self._feedback.pushWarning if self._feedback is not None else None
        if final is not None and final.lower().endswith(".gpkg"):
            store_style(written, name, user_style_of(final), warn)
        if context.willLoadLayerOnCompletion(written):
            context.layerToLoadOnCompletionDetails(written).setPostProcessor(StylePostProcessor.for_output(name))

    # -- reading layers ------------------------------------------------------------
    def read_polygons(self, parameters, name: str, context, *, dest_crs=None, optional: bool = False,
                      feedback=None) -> tuple[list[tuple[Any, Any]], Any, str]:
        """(fid, shapely geometry) pairs of a polygon source, its CRS, and its layer name.

        With ``dest_crs`` the features are reprojected into it (layers of differing CRS are
        reprojected, not rejected).
        """
        feats, crs, layer_name = self.read_features(
            parameters, name, context, want=QgsWkbTypes.GeometryType.PolygonGeometry, want_label="polygon",
            dest_crs=dest_crs, optional=optional, feedback=feedback)
        return [(fid, g) for fid, g, _ in feats], crs, layer_name

    def read_features(self, parameters, name: str, context, *, want, want_label: str, dest_crs=None,
                      attributes: tuple[str, ...] = (), optional: bool = False, feedback=None):
        """(fid, shapely geometry, {attribute: value}) triples of any source, reprojected to ``dest_crs``.

        Returns ``([], None, name)`` for an optional parameter left empty.
        """
        source = self.parameterAsSource(parameters, name, context)
        if source is None:
            if optional:
                return [], None, name
            raise QgsProcessingException(self.tr("{}: the layer could not be read.").format(name))
        layer_name = source.sourceName() or name
        check_source_type(source, name, layer_name, want, want_label, self.tr)
        crs = source.sourceCrs()
        if not crs.isValid():
            raise QgsProcessingException(self.tr(
                "{} ('{}') has no CRS: set it in Layer Properties > Source (fields drawn in "
                "EPSG:4326 are fine) and run again."
            ).format(name, layer_name))
        if feedback is not None and "undefined" in crs.description().lower():
            feedback.pushWarning(self.tr(
                "{} ('{}') has the CRS '{}' (a GeoPackage written without one): its coordinates are read as "
                "that CRS. Set the layer's true CRS (Layer Properties > Source) if the plan lands in the wrong place."
            ).format(name, layer_name, crs.description()))
        src_crs = crs
        if dest_crs is not None and dest_crs != crs:
            crs = dest_crs
        names = [f.name() for f in source.fields()]
        out, failed = self._read_all(source, names, attributes, src_crs, crs, context, feedback)
        if failed:  # a transform that failed once is tried again, afresh, before the user is told
            out, failed = self._read_all(source, names, attributes, src_crs, crs, context, feedback)
        if failed:
            raise QgsProcessingException(self.tr(
                "{} ('{}'): feature {} could not be reprojected from {} to {} (the coordinate transform gave no "
                "finite coordinates). Check that the layer's CRS is the one its coordinates are in (Layer Properties > "
                "Source), or save the layer in the FIELDS layer's CRS and run again."
            ).format(name, layer_name, ", ".join(str(i) for i in failed[:5]) + (" …" if len(failed) > 5 else ""),
                     src_crs.authid() or src_crs.description(), crs.authid() or crs.description()))
        return out, crs, layer_name

    @staticmethod
    def _read_all(source, names, attributes, src_crs, crs, context, feedback):
        """Every feature of ``source`` in ``crs``, and the ids of those whose geometry the transform
        lost (QGIS reports a failed transform through the request's callback, or leaves coordinates
        that are not finite): a geometry is never dropped or bent without the user knowing."""
        import numpy as np
        import shapely

        from .convert import to_shapely

        failed: list[int] = []
        req = QgsFeatureRequest()
        if crs != src_crs:
            req.setDestinationCrs(crs, context.transformContext())
            req.setTransformErrorCallback(lambda f: failed.append(int(f.id())))
        out = []
        for f in source.getFeatures(req):
            if feedback is not None and feedback.isCanceled():
                break
            attrs = {a: (f[a] if a in names else None) for a in attributes}
            attrs = {k: (None if v is None or (hasattr(v, "isNull") and v.isNull()) else v) for k, v in attrs.items()}
            g = to_shapely(f.geometry())
            if crs != src_crs and g is not None and not np.all(np.isfinite(shapely.get_coordinates(g))):
                failed.append(int(f.id()))
            out.append((f.id(), g, attrs))
        return out, sorted(set(failed))


def sink_requested(parameters: dict[str, Any], name: str) -> bool:
    """Whether the user gave the output ``name`` a destination (skipped outputs have none)."""
    from qgis.core import QgsProcessingOutputLayerDefinition

    v = parameters.get(name)
    if isinstance(v, QgsProcessingOutputLayerDefinition):
        v = v.sink.staticValue()
    return v is not None and str(v).strip() != ""


def check_source_type(source, name: str, layer_name: str, want, want_label: str, tr: Callable[[str], str]) -> None:
    gtype = QgsWkbTypes.geometryType(source.wkbType())
    if gtype != want:
        got = QgsWkbTypes.geometryDisplayString(gtype)
        raise QgsProcessingException(tr(
            "{} ('{}') is a {} layer; this needs a {} layer."
        ).format(name, layer_name, got.lower() or "non-spatial", want_label))


def crs_string(crs) -> str:
    """What pyproj should read for a QGIS CRS: its authority id, else its WKT."""
    return crs.authid() or crs.toWkt()


__all__ = ["CoveragePlannerAlgorithm", "FeedbackProgress", "QgsProcessing", "crs_string"]
