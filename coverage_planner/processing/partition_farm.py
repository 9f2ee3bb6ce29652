"""coverageplanner:partitionfarm — the farm cut into sub-areas, one battery cycle each (issue 3)."""

from __future__ import annotations

from qgis.core import (
    QgsProcessing,
    QgsProcessingException,
    QgsProcessingParameterFeatureSource,
)

from .base import CoveragePlannerAlgorithm, crs_string
from .plan_mission import MissionParameters, add_no_fly_parameter, add_roads_parameters, read_roads


class PartitionFarm(CoveragePlannerAlgorithm):
    NAME = "partitionfarm"  # never changes: models and qgis_process depend on it
    DISPLAY = "Partition the farm into sub-areas"
    ADVANCED = ("PARTITION_POPULATION", "PARTITION_ITERATIONS")

    def initAlgorithm(self, config=None):  # noqa: N802
        self.addParameter(QgsProcessingParameterFeatureSource(
            "FIELDS", self.tr("Fields"), [QgsProcessing.SourceType.TypeVectorPolygon]))
        self.addParameter(QgsProcessingParameterFeatureSource(
            "OBSTACLES", self.tr("No-spray obstacles"), [QgsProcessing.SourceType.TypeVectorPolygon], optional=True))
        add_no_fly_parameter(self)
        add_roads_parameters(self, optional=True)
        self.add_fleet_parameters()
        self.add_seed_parameter()
        MissionParameters.add_advanced(self, self.ADVANCED)
        weights = (self.tr("Fitness weight W1: area balance (equation 1)"),
                   self.tr("Fitness weight W2: perimeter balance (equation 1)"),
                   self.tr("Fitness weight W3: compactness, largest perimeter (equation 1)"))
        for k, label in enumerate(weights, start=1):
            self.add_number(f"W{k}", label, 1.0, minimum=0.0, advanced=True)
        self.add_sink("SUBAREAS", "Sub-areas", QgsProcessing.SourceType.TypeVectorPolygon, main=True)
        self.add_sink("STOPS", "Car stops",
                      QgsProcessing.SourceType.TypeVectorPoint)

    def compute(self, parameters, context, feedback, progress):
        from ..core.outputs import PARTITION_STOPS, PARTITION_SUBAREAS
        from ..core.stages import run_partition
        from .convert import wkb_type

        fields, crs, fields_name = self.read_polygons(parameters, "FIELDS", context, feedback=feedback)
        if not fields:
            raise QgsProcessingException(self.tr(
                "FIELDS ('{}') has no features: add at least one field polygon (or untick 'Selected features "
                "only').").format(fields_name))
        obstacles, _, _ = self.read_polygons(parameters, "OBSTACLES", context, dest_crs=crs, optional=True)
        no_fly, _, _ = self.read_polygons(parameters, "NO_FLY", context, dest_crs=crs, optional=True)
        roads, drivable, _ = read_roads(self, parameters, context, crs, optional=True)
        if roads is None:
            progress.info(self.tr("No ROADS: the car may park anywhere; each sub-area's stop is the centre of its "
                                  "smallest enclosing circle."))
        settings = MissionParameters.settings(self, parameters, context, self.ADVANCED, car=False,
                                              drivable=drivable)
        weights = tuple(self.parameterAsDouble(parameters, f"W{k}", context) for k in (1, 2, 3))
        res = run_partition(fields, obstacles, roads, crs=crs_string(crs), settings=settings, weights=weights,
                            progress=progress, no_fly=no_fly)
        # Everything is computed: only now write, so a failure leaves nothing half-written.
        out = {
            "SUBAREAS": self.write_rows(parameters, "SUBAREAS", context, PARTITION_SUBAREAS.fields,
                                        wkb_type(PARTITION_SUBAREAS), crs, res.subareas),
            "STOPS": self.write_rows(parameters, "STOPS", context, PARTITION_STOPS.fields, wkb_type(PARTITION_STOPS),
                                     crs, res.stops),
        }
        for w in res.warnings:
            progress.warn(w)
        part = res.partition
        feedback.pushInfo(self.tr(
            "{} sub-areas (the paper's count {}, the search started from {}), {:,.0f} m² in {} cluster(s); "
            "partitioned in {:.1f} s."
        ).format(part.n_final, part.n_initial, part.n_start, part.area, part.clusters,
                 res.timings.get("partition_s", 0.0)))
        out.update(SUBAREA_COUNT=part.n_final, SUBAREA_COUNT_PAPER=part.n_initial,
                   AREA_M2=round(part.area, 1), NARROW_AREA_M2=round(part.narrow_area, 1))
        return out
