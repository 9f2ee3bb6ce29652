"""coverage_planner: a QGIS Processing plugin that plans UAV spraying with a ground vehicle."""


def classFactory(iface):  # noqa: N802 (QGIS's name)
    from .plugin import CoveragePlannerPlugin

    return CoveragePlannerPlugin(iface)
