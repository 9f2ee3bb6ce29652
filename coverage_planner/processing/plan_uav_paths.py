"""coverageplanner:planuavpaths — trails and UAV sorties for each sub-area, from a car stop (issue 4)."""

from __future__ import annotations

from qgis.core import (
    QgsProcessing,
    QgsProcessingException,
    QgsProcessingParameterFeatureSource,
    QgsWkbTypes,
)

from .base import CoveragePlannerAlgorithm, crs_string
from .parallel_params import add_parallel_parameters, execution_from
from .plan_mission import REQUIRED_ALL, MissionParameters, add_no_fly_parameter, add_roads_parameters, read_roads


def read_polygons_with_ids(alg: CoveragePlannerAlgorithm, parameters, name: str, context, *, id_field: str,
                           dest_crs=None):
    """(fid, geometry) pairs of a polygon source, the ``id_field`` values (None when the layer has
    no such field), its CRS and its layer name."""
    feats, crs, layer_name = alg.read_features(
        parameters, name, context, want=QgsWkbTypes.GeometryType.PolygonGeometry, want_label="polygon",
        dest_crs=dest_crs, attributes=(id_field,))
    ids = None
    source = alg.parameterAsSource(parameters, name, context)
    if source is not None and source.fields().lookupField(id_field) >= 0:
        ids = [a.get(id_field) for _, _, a in feats]
    return [(fid, g) for fid, g, _ in feats], ids, crs, layer_name


class PlanUavPaths(CoveragePlannerAlgorithm):
    NAME = "planuavpaths"  # never changes: models and qgis_process depend on it
    DISPLAY = "Plan the UAV paths of each sub-area"
    NEEDS = REQUIRED_ALL
    ADVANCED = ("UAV_POPULATION", "UAV_ITERATIONS", "SOLVE_TIME_LIMIT_MS", "MIQP_TIME_LIMIT_S")

    def initAlgorithm(self, config=None):  # noqa: N802
        self.addParameter(QgsProcessingParameterFeatureSource(
            "SUBAREAS", self.tr("Sub-areas (partitionfarm's, or polygons you drew)"),
            [QgsProcessing.SourceType.TypeVectorPolygon]))
        self.addParameter(QgsProcessingParameterFeatureSource(
            "OBSTACLES", self.tr("No-spray obstacles"), [QgsProcessing.SourceType.TypeVectorPolygon], optional=True))
        add_no_fly_parameter(self)
        self.addParameter(QgsProcessingParameterFeatureSource(
            "STOPS", self.tr("Car stops (subarea_id, kind; e.g. partitionfarm's)"),
            [QgsProcessing.SourceType.TypeVectorPoint], optional=True))
        add_roads_parameters(self, optional=True)
        self.add_fleet_parameters()
        self.add_seed_parameter()
        MissionParameters.add_advanced(self, self.ADVANCED)
        add_parallel_parameters(self)
        self.add_sink("TRAILS", "Trails", QgsProcessing.SourceType.TypeVectorLine)
        self.add_sink("UAV_PATHS", "UAV paths", QgsProcessing.SourceType.TypeVectorLine,
                      main=True)

    def compute(self, parameters, context, feedback, progress):
        from ..core.outputs import FLOWN_TRAILS, UAV_PATHS
        from ..core.stages import run_uav_paths
        from .convert import wkb_type

        subareas, ids, crs, name = read_polygons_with_ids(self, parameters, "SUBAREAS", context,
                                                          id_field="subarea_id")
        if not subareas:
            raise QgsProcessingException(self.tr(
                "SUBAREAS ('{}') has no features: run partitionfarm first, or draw the sub-areas."
            ).format(name))
        if ids is None:
            progress.info(self.tr("SUBAREAS has no subarea_id field: the feature ids number the sub-areas."))
        obstacles, _, _ = self.read_polygons(parameters, "OBSTACLES", context, dest_crs=crs, optional=True)
        no_fly, _, _ = self.read_polygons(parameters, "NO_FLY", context, dest_crs=crs, optional=True)
        stop_feats, stops_crs, _ = self.read_features(
            parameters, "STOPS", context, want=QgsWkbTypes.GeometryType.PointGeometry, want_label="point",
            dest_crs=crs, attributes=("subarea_id", "kind"), optional=True)
        stops = None
        if stops_crs is not None:
            stops = [(a.get("subarea_id"), a.get("kind"), g) for _, g, a in stop_feats]
        roads, drivable, _ = read_roads(self, parameters, context, crs, optional=True)
        settings = MissionParameters.settings(self, parameters, context, self.ADVANCED, car=False,
                                              drivable=drivable)
        res = run_uav_paths(subareas, obstacles, stops, roads, crs=crs_string(crs), subarea_ids=ids,
                            settings=settings, progress=progress, no_fly=no_fly,
                            execution=execution_from(self, parameters, context))
        # Everything is computed and checked: only now write, so a failure leaves nothing half-written.
        out = {
            "TRAILS": self.write_rows(parameters, "TRAILS", context, FLOWN_TRAILS.fields, wkb_type(FLOWN_TRAILS),
                                      crs, res.trails),
            "UAV_PATHS": self.write_rows(parameters, "UAV_PATHS", context, UAV_PATHS.fields, wkb_type(UAV_PATHS),
                                         crs, res.uav_paths),
        }
        for w in res.warnings:
            progress.warn(w)
        sorties = [s for p in res.plans.values() for s in p.sorties]
        flown = sum(s.length for s in sorties)
        transit = sum(s.transit_length for s in sorties)
        feedback.pushInfo(self.tr(
            "{} sub-areas, {} trails, {} sorties; longest sortie {:,.0f} m (one battery flies {:,.0f} m); transit "
            "share {:.3f}; farthest UAV from the car {:,.0f} m (radio range {:,.0f} m); planned in {:.1f} s."
        ).format(len(res.plans), len(res.trails), len(sorties), max(s.length for s in sorties),
                 settings.fleet.flight_length, transit / flown if flown else 0.0, max(res.radio.values()),
                 settings.fleet.comm_radius, res.timings.get("total_s", 0.0)))
        out.update(SUBAREA_COUNT=len(res.plans), TRAIL_COUNT=len(res.trails), SORTIE_COUNT=len(sorties),
                   TRANSIT_SHARE=round(transit / flown, 4) if flown else 0.0,
                   MAX_RADIO_M=round(max(res.radio.values()), 1))
        return out
