"""The planning core of coverage_planner: a library in its own right (no QGIS import)."""
