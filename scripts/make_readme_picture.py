"""docs/images/sample_farm_plan.png: the sample farm's plan as the desktop shows it (README picture).

Plans tests/data/sample_farm with planmission (seed 0, the defaults), opens the GeoPackages it wrote
(each carries its style as the default style, as a user opening the files later sees them), and
draws them with QGIS's map renderer in the plan's metric frame. Rerun after a style or plan change:

    source scripts/env.sh && .venv/bin/python scripts/make_readme_picture.py [out.png]
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
FARM = ROOT / "tests" / "data" / "sample_farm"
sys.path[:0] = [str(ROOT), "/usr/share/qgis/python/plugins"]


def main(out: Path) -> int:
    from qgis.core import (
        QgsApplication,
        QgsCoordinateReferenceSystem,
        QgsCoordinateTransform,
        QgsFillSymbol,
        QgsLinePatternFillSymbolLayer,
        QgsMapRendererSequentialJob,
        QgsMapSettings,
        QgsProject,
        QgsVectorLayer,
    )
    from qgis.PyQt.QtCore import QSize
    from qgis.PyQt.QtGui import QColor

    app = QgsApplication([], False)
    app.initQgis()
    from processing.core.Processing import Processing

    Processing.initialize()
    import processing

    from coverage_planner.processing.provider import CoveragePlannerProvider

    provider = CoveragePlannerProvider()
    QgsApplication.processingRegistry().addProvider(provider)
    with tempfile.TemporaryDirectory() as tmp:
        outs = {k: str(Path(tmp) / f"{k.lower()}.gpkg") for k in ("SUBAREAS", "TRAILS", "UAV_PATHS", "CAR_ROUTE",
                                                                  "STOPS")}
        res = processing.run("coverageplanner:planmission", {
            "FIELDS": str(FARM / "fields.geojson"), "OBSTACLES": str(FARM / "obstacles.geojson"),
            "ROADS": str(FARM / "roads.geojson"), "DEPOT": str(FARM / "depot.geojson"), "SEED": 0, **outs})
        layers = [QgsVectorLayer(outs[k], k, "ogr") for k in ("STOPS", "CAR_ROUTE", "UAV_PATHS", "TRAILS", "SUBAREAS")]
        obstacles = QgsVectorLayer(str(FARM / "obstacles.geojson"), "obstacles", "ogr")
        hatch = QgsFillSymbol.createSimple({"color": "#ffffff", "outline_color": "#555555", "outline_width": "0.3"})
        hatch.appendSymbolLayer(QgsLinePatternFillSymbolLayer())  # no-spray obstacles hatched
        obstacles.renderer().setSymbol(hatch)
        utm = QgsCoordinateReferenceSystem("EPSG:32654")
        ms = QgsMapSettings()
        ms.setLayers(layers[:4] + [obstacles, layers[4]])
        ms.setDestinationCrs(utm)
        ext = QgsCoordinateTransform(layers[4].crs(), utm, QgsProject.instance()).transformBoundingBox(
            layers[4].extent())
        ext.grow(max(ext.width(), ext.height()) * 0.03)
        ms.setExtent(ext)
        ms.setOutputSize(QSize(1000, 840))
        ms.setBackgroundColor(QColor("#ffffff"))
        job = QgsMapRendererSequentialJob(ms)
        job.start()
        job.waitForFinished()
        out.parent.mkdir(parents=True, exist_ok=True)
        from qgis.PyQt.QtGui import QImage

        # 256 colours: a third of the file, no visible change for a map of flat colours
        job.renderedImage().convertToFormat(QImage.Format.Format_Indexed8).save(str(out), "PNG")
        print(f"{out}: {res['SUBAREA_COUNT']} sub-areas, {res['SORTIE_COUNT']} sorties, "
              f"mission {res['MISSION_TIME_S'] / 3600:.2f} h")
        del layers, obstacles, job
    app.exitQgis()
    return 0


if __name__ == "__main__":
    sys.exit(main(Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "docs" / "images" / "sample_farm_plan.png"))
