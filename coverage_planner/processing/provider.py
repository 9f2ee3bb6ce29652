"""The coverageplanner Processing provider."""

from __future__ import annotations

from qgis.core import QgsProcessingProvider
from qgis.PyQt.QtGui import QIcon

from ..__about__ import RESOURCES_DIR, __version__


class CoveragePlannerProvider(QgsProcessingProvider):
    def id(self) -> str:
        return "coverageplanner"  # models and qgis_process depend on it: never change

    def name(self) -> str:
        return self.tr("Coverage planner")

    def longName(self) -> str:  # noqa: N802
        return self.tr("Coverage planner {}").format(__version__)

    def icon(self) -> QIcon:
        return QIcon(str(RESOURCES_DIR / "icons" / "coverage_planner.svg"))

    def versionInfo(self) -> str:  # noqa: N802
        return __version__

    def loadAlgorithms(self) -> None:  # noqa: N802
        from .export_mission import ExportMission
        from .generate_trails import GenerateTrails
        from .partition_farm import PartitionFarm
        from .plan_mission import PlanMission
        from .plan_uav_paths import PlanUavPaths
        from .route_car import RouteCar

        for alg in (GenerateTrails(), PlanMission(), PartitionFarm(), PlanUavPaths(), RouteCar(), ExportMission()):
            self.addAlgorithm(alg)
