"""The QGIS plugin object: registers the Processing provider and the translation, and offers to
install the Python packages the planning core needs when some are missing."""

from __future__ import annotations

from qgis.core import QgsApplication
from qgis.PyQt.QtCore import QCoreApplication, QTranslator

from .__about__ import PLUGIN_DIR

MENU = "&Coverage planner"


class CoveragePlannerPlugin:
    def __init__(self, iface) -> None:
        self.iface = iface
        self.provider = None
        self.translator = None
        self.action = None
        self.installer = None
        from . import deps
        from .processing.i18n import ui_language

        deps.activate(deps_folder())  # packages installed from inside QGIS earlier (Install Python packages)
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
        if self.iface is None:
            return
        from qgis.PyQt.QtWidgets import QAction

        from .processing.i18n import tr
        from .processing.installer import Installer

        self.installer = Installer(self.iface, deps_folder())
        self.action = QAction(tr("Install Python packages…"), self.iface.mainWindow())
        self.action.triggered.connect(self.installer.offer_or_install)
        self.iface.addPluginToMenu(tr(MENU), self.action)
        self.installer.offer_once()

    def unload(self) -> None:
        if self.action is not None and self.iface is not None:
            from .processing.i18n import tr

            self.iface.removePluginMenu(tr(MENU), self.action)
            self.action = None
        if self.provider is not None:
            QgsApplication.processingRegistry().removeProvider(self.provider)
            self.provider = None
        if self.translator is not None:
            QCoreApplication.removeTranslator(self.translator)
            self.translator = None


def deps_folder():
    from . import deps

    return deps.deps_dir(QgsApplication.qgisSettingsDirPath())
