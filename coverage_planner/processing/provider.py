"""The coverageplanner Processing provider."""

from __future__ import annotations

from qgis.core import QgsProcessingModelAlgorithm, QgsProcessingProvider
from qgis.PyQt.QtGui import QIcon

from ..__about__ import RESOURCES_DIR, __version__
from .i18n import tr

#: The Processing models the provider ships (resources/models/<file>.model3, made by scripts/make_model.py).
MODEL_FILE = RESOURCES_DIR / "models" / "coverage_mission.model3"
#: The model's own labels, of its layer inputs and outputs (its numbers and stages take their algorithms'
#: labels). scripts/make_model.py writes them into the model in English; the provider shows the model's
#: labels in QGIS's language.
MODEL_LABELS = {
    "FIELDS": "Fields",
    "OBSTACLES": "No-spray obstacles",
    "NO_FLY": "No-fly areas (buildings, woods, power lines)",
    "ROADS": "Roads (lines with a highway attribute)",
    "DEPOT": "Depot (car start and end)",
    "SUBAREAS": "Sub-areas",
    "TRAILS": "Trails",
    "TIMED_UAV_PATHS": "UAV paths (M = s since start)",
    "CAR_ROUTE": "Car route (M = s since start)",
    "STOPS": "Car stops",
}


def translate_model(model: QgsProcessingModelAlgorithm) -> None:
    """The model's inputs, stages and outputs labelled in QGIS's language (the file keeps English)."""
    for d in model.parameterDefinitions():
        d.setDescription(tr(d.description()))
    for child_id in list(model.childAlgorithms()):
        c = model.childAlgorithm(child_id)  # the model's own child, not a copy
        c.setDescription(tr(c.description()))
        outs = c.modelOutputs()
        for o in outs.values():
            o.setDescription(tr(o.description()))
        c.setModelOutputs(outs)
    model.updateDestinationParameters()  # the outputs' parameters take the translated labels


class CoverageMissionModel(QgsProcessingModelAlgorithm):
    """resources/models/coverage_mission.model3 as an algorithm of this provider: in the toolbox under
    the plugin's group, with a fixed name (``coverageplanner:coveragemission``), tags and help."""

    NAME = "coveragemission"

    def __init__(self) -> None:
        super().__init__()
        if not self.fromFile(str(MODEL_FILE)):
            raise RuntimeError(f"{MODEL_FILE} could not be read")  # a broken zip; test_zip guards it
        translate_model(self)

    def createInstance(self):  # noqa: N802
        return CoverageMissionModel()

    def name(self) -> str:
        return self.NAME

    def displayName(self) -> str:  # noqa: N802
        return tr("Coverage mission (stage by stage)")

    def group(self) -> str:
        return tr("Coverage planning")

    def groupId(self) -> str:  # noqa: N802
        return "coverageplanning"

    def icon(self) -> QIcon:
        return QIcon(str(RESOURCES_DIR / "icons" / "coverage_planner.svg"))

    def tags(self) -> list[str]:
        from .base import CoveragePlannerAlgorithm

        return [tr(t) for t in CoveragePlannerAlgorithm.COMMON_TAGS + ("model",)]

    def shortHelpString(self) -> str:  # noqa: N802
        from .help import help_body

        return help_body(self)

    def helpUrl(self) -> str:  # noqa: N802
        from .help import help_file

        path = help_file(self)
        return path.as_uri() if path is not None else ""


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
        from .replan_remaining import ReplanRemaining
        from .route_car import RouteCar

        for alg in (GenerateTrails(), PlanMission(), PartitionFarm(), PlanUavPaths(), RouteCar(), ExportMission()):
            self.addAlgorithm(alg)
        self.addAlgorithm(ReplanRemaining())  # issue 15
        if MODEL_FILE.exists():
            self.addAlgorithm(CoverageMissionModel())
