"""The QGIS plugin object: registers the Processing provider and the translation."""

from __future__ import annotations

from qgis.core import QgsApplication
from qgis.PyQt.QtCore import QCoreApplication, QTranslator

from .__about__ import PLUGIN_DIR


class CoveragePlannerPlugin:
    def __init__(self, iface) -> None:
        self.iface = iface
        self.provider = None
        self.translator = None
        from .processing.i18n import ui_language

        # QGIS's language; a language without a translation (no .qm) stays English, no error.
        qm = PLUGIN_DIR / "i18n" / f"coverage_planner_{ui_language()}.qm"
        if qm.exists():
            self.translator = QTranslator()
            if self.translator.load(str(qm)):
                QCoreApplication.installTranslator(self.translator)

    def initProcessing(self) -> None:  # noqa: N802 (QGIS's name); qgis_process calls only this
        from .processing.provider import CoveragePlannerProvider

        self.provider = CoveragePlannerProvider()
        QgsApplication.processingRegistry().addProvider(self.provider)

    def initGui(self) -> None:  # noqa: N802
        self.initProcessing()

    def unload(self) -> None:
        if self.provider is not None:
            QgsApplication.processingRegistry().removeProvider(self.provider)
            self.provider = None
        if self.translator is not None:
            QCoreApplication.removeTranslator(self.translator)
