"""coverageplanner:generatetrails — spray trails for every field (paper Section V)."""

from __future__ import annotations

from qgis.core import (
    QgsProcessing,
    QgsProcessingException,
    QgsProcessingParameterDefinition,
    QgsProcessingParameterEnum,
    QgsProcessingParameterFeatureSource,
)

from ..core.model import NARROW_MODES, PATTERNS, Fleet
from .base import CoveragePlannerAlgorithm, crs_string

#: The dialog's labels, in the order of the core's mode names.
PATTERN_LABELS = {"offset": "offset (concentric loops)", "zigzag": "zigzag (boustrophedon baseline)"}
NARROW_LABELS = {"skip": "leave unsprayed (warn)", "centreline": "spray a centre line (drift accepted)"}


class GenerateTrails(CoveragePlannerAlgorithm):
    FIELDS = "FIELDS"
    OBSTACLES = "OBSTACLES"
    SWATH_WIDTH = "SWATH_WIDTH"
    PATTERN = "PATTERN"
    NARROW_PARTS = "NARROW_PARTS"
    TRAILS = "TRAILS"

    NAME = "generatetrails"
    DISPLAY = "Generate spray trails"

    def initAlgorithm(self, config=None):  # noqa: N802
        self.addParameter(QgsProcessingParameterFeatureSource(
            self.FIELDS, self.tr("Fields"), [QgsProcessing.SourceType.TypeVectorPolygon]))
        self.addParameter(QgsProcessingParameterFeatureSource(
            self.OBSTACLES, self.tr("No-spray obstacles"), [QgsProcessing.SourceType.TypeVectorPolygon],
            optional=True))
        self.add_number(self.SWATH_WIDTH, "Swath width (m)", Fleet().swath_width)
        self.addParameter(QgsProcessingParameterEnum(
            self.PATTERN, self.tr("Pattern"), options=[self.tr(PATTERN_LABELS[m]) for m in PATTERNS],
            defaultValue=0))
        p = QgsProcessingParameterEnum(
            self.NARROW_PARTS, self.tr("Parts narrower than one swath"),
            options=[self.tr(NARROW_LABELS[m]) for m in NARROW_MODES], defaultValue=0)
        p.setFlags(p.flags() | QgsProcessingParameterDefinition.Flag.FlagAdvanced)
        self.addParameter(p)
        self.add_sink(self.TRAILS, "Trails", QgsProcessing.SourceType.TypeVectorLine, main=True)

    def compute(self, parameters, context, feedback, progress):
        from ..core.outputs import GENERATED_TRAILS
        from ..core.pipeline import run_trails
        from .convert import wkb_type

        width = self.parameterAsDouble(parameters, self.SWATH_WIDTH, context)
        if width <= 0:
            raise QgsProcessingException(self.tr(
                "SWATH_WIDTH is {} m: it must be greater than 0 (the DJI T16 sprays 6.5 m)."
            ).format(width))
        fields, crs, fields_name = self.read_polygons(parameters, self.FIELDS, context, feedback=feedback)
        if not fields:
            raise QgsProcessingException(self.tr(
                "FIELDS ('{}') has no features: add at least one field polygon (or untick "
                "'Selected features only')."
            ).format(fields_name))
        obstacles, _, _ = self.read_polygons(parameters, self.OBSTACLES, context, dest_crs=crs, optional=True,
                                             feedback=feedback)
        pattern = PATTERNS[self.parameterAsEnum(parameters, self.PATTERN, context)]
        narrow = NARROW_MODES[self.parameterAsEnum(parameters, self.NARROW_PARTS, context)]
        res = run_trails(fields, obstacles, crs=crs_string(crs), swath_width=width, pattern=pattern,
                         narrow=narrow, progress=progress)
        for w in res.warnings:
            progress.warn(w)
        if narrow == "skip" and res.narrow_area > 0:
            progress.warn(self.tr(
                "{:,.0f} m² narrower than one swath is left unsprayed: set '{}' to '{}' ({}) to spray it along a "
                "centre line, accepting drift beyond the edges."
            ).format(res.narrow_area, self.tr("Parts narrower than one swath"), self.tr(NARROW_LABELS["centreline"]),
                     self.NARROW_PARTS))
        # Everything is computed: only now open the sink, so a failure leaves nothing half-written.
        dest = self.write_rows(parameters, self.TRAILS, context, GENERATED_TRAILS.fields,
                               wkb_type(GENERATED_TRAILS), crs, res.rows)
        feedback.pushInfo(self.tr(
            "{} trails, {:.0f} m, {} turns; coverage {:.4f} of the coverable area, overspray {:.4f}, "
            "sprayed share of the sprayable area {:.4f}."
        ).format(len(res.rows), res.total_length, res.total_turns, res.coverage, res.overspray, res.raw_share))
        return {
            self.TRAILS: dest,
            "TRAIL_COUNT": len(res.rows),
            "TOTAL_LENGTH_M": res.total_length,
            "TOTAL_TURNS": res.total_turns,
            "COVERAGE": res.coverage,
            "OVERSPRAY": res.overspray,
            "SPRAYED_SHARE": res.raw_share,
        }
