"""coverageplanner:routecar — the car's stops, tour and the timed mission for planned sorties (issue 5)."""

from __future__ import annotations

from qgis.core import (
    QgsProcessing,
    QgsProcessingException,
    QgsProcessingParameterFeatureSource,
    QgsWkbTypes,
)

from .base import REQUIRED, CoveragePlannerAlgorithm, crs_string
from .plan_mission import MissionParameters, add_no_fly_parameter, add_roads_parameters, read_depot, read_roads


class RouteCar(CoveragePlannerAlgorithm):
    NAME = "routecar"  # never changes: models and qgis_process depend on it
    DISPLAY = "Route the car (stops, tour, mission timeline)"
    NEEDS = REQUIRED + ("ortools",)

    def initAlgorithm(self, config=None):  # noqa: N802
        self.addParameter(QgsProcessingParameterFeatureSource(
            "TRAILS", self.tr("Trails (planuavpaths' TRAILS)"), [QgsProcessing.SourceType.TypeVectorLine]))
        self.addParameter(QgsProcessingParameterFeatureSource(
            "UAV_PATHS", self.tr("UAV paths (planuavpaths' UAV_PATHS)"), [QgsProcessing.SourceType.TypeVectorLine]))
        add_no_fly_parameter(self)
        add_roads_parameters(self)
        self.addParameter(QgsProcessingParameterFeatureSource(
            "DEPOT", self.tr("Depot (car start and end; default: the road nearest the sub-areas' centre)"),
            [QgsProcessing.SourceType.TypeVectorPoint], optional=True))
        self.add_fleet_parameters(car=True)
        self.add_sink("CAR_ROUTE", "Car route", QgsProcessing.SourceType.TypeVectorLine,
                      main=True)
        self.add_sink("STOPS", "Car stops", QgsProcessing.SourceType.TypeVectorPoint)
        self.add_sink("TIMED_UAV_PATHS", "Timed UAV paths",
                      QgsProcessing.SourceType.TypeVectorLine)

    def compute(self, parameters, context, feedback, progress):
        from ..core.outputs import CAR_ROUTE, STOPS, TIMED_UAV_PATHS
        from ..core.stages import run_route_car
        from .convert import wkb_type

        line = QgsWkbTypes.GeometryType.LineGeometry
        paths, crs, paths_name = self.read_features(
            parameters, "UAV_PATHS", context, want=line, want_label="line", attributes=("subarea_id", "uav"))
        if not paths:
            raise QgsProcessingException(self.tr(
                "UAV_PATHS ('{}') has no features: run planuavpaths first.").format(paths_name))
        trails, _, trails_name = self.read_features(
            parameters, "TRAILS", context, want=line, want_label="line", dest_crs=crs,
            attributes=("trail_id", "subarea_id", "uav", "seq"))
        if not trails:
            raise QgsProcessingException(self.tr(
                "TRAILS ('{}') has no features: run planuavpaths first.").format(trails_name))
        roads, drivable, _ = read_roads(self, parameters, context, crs)
        no_fly, _, _ = self.read_polygons(parameters, "NO_FLY", context, dest_crs=crs, optional=True)
        depot = read_depot(self, parameters, context, crs, progress)
        settings = MissionParameters.settings(self, parameters, context, (), car=True, drivable=drivable)
        res = run_route_car(trails, paths, roads, depot, crs=crs_string(crs), settings=settings, progress=progress,
                            no_fly=no_fly)
        # All computed and checked: only now write, so a failure leaves nothing half-written.
        out = {
            "CAR_ROUTE": self.write_rows(parameters, "CAR_ROUTE", context, CAR_ROUTE.fields, wkb_type(CAR_ROUTE),
                                         crs, res.car_route),
            "STOPS": self.write_rows(parameters, "STOPS", context, STOPS.fields, wkb_type(STOPS), crs, res.stops),
            "TIMED_UAV_PATHS": self.write_rows(parameters, "TIMED_UAV_PATHS", context, TIMED_UAV_PATHS.fields,
                                               wkb_type(TIMED_UAV_PATHS), crs, res.uav_paths),
        }
        for w in res.warnings:
            progress.warn(w)
        tl = res.timeline
        feedback.pushInfo(self.tr(
            "{} sub-areas in the order {}; mission {:.2f} h (lower bound {:.2f} h); car {:.2f} km; worst UAV-car "
            "distance {:,.0f} m (radio range {:,.0f} m); planned in {:.1f} s; checks passed."
        ).format(len(res.plans), ", ".join(str(s) for s in res.tour.order), tl.mission_s / 3600,
                 tl.lower_bound_s / 3600, tl.car_distance_m / 1000, max((r.worst_m for r in tl.radio), default=0.0),
                 settings.fleet.comm_radius, res.timings.get("total_s", 0.0)))
        out.update(SUBAREA_COUNT=len(res.plans), SORTIE_COUNT=len(tl.sorties), MISSION_TIME_S=round(tl.mission_s, 1),
                   MISSION_LOWER_BOUND_S=round(tl.lower_bound_s, 1), CAR_DISTANCE_M=round(tl.car_distance_m, 1),
                   VISIT_ORDER=",".join(str(s) for s in res.tour.order))
        return out
