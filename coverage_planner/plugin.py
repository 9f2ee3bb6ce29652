"""The QGIS plugin object: registers the Processing provider."""

from __future__ import annotations

from qgis.core import QgsApplication


class CoveragePlannerPlugin:
    def __init__(self, iface) -> None:
        self.iface = iface
        self.provider = None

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
