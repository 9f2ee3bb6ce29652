"""QGIS tests: Processing initialised once, the coverageplanner provider registered."""

from __future__ import annotations

import os
import sys
from pathlib import Path
from typing import Mapping

import pytest

ROOT = Path(__file__).resolve().parents[2]
FARM = ROOT / "tests" / "data" / "sample_farm"
sys.path.insert(0, "/usr/share/qgis/python/plugins")  # for `import processing`


@pytest.fixture(scope="session")
def provider(qgis_processing):
    from qgis.core import QgsApplication

    from coverage_planner.processing.provider import CoveragePlannerProvider

    reg = QgsApplication.processingRegistry()
    prov = reg.providerById("coverageplanner")
    if prov is None:
        prov = CoveragePlannerProvider()  # keep the reference: the registry does not own Python objects
        reg.addProvider(prov)
    yield prov


@pytest.fixture(scope="session")
def run_alg(provider):
    """processing.run with a fresh context and feedback that records warnings."""
    import processing
    from qgis.core import QgsProcessingContext, QgsProcessingFeedback

    class Recorder(QgsProcessingFeedback):
        def __init__(self):
            super().__init__()
            self.warnings: list[str] = []
            self.infos: list[str] = []
            self.texts: list[str] = []  # progress texts: the named steps
            self.debug: list[str] = []  # an internal error's traceback goes here (shown if a test fails)

        def pushWarning(self, text):  # noqa: N802
            self.warnings.append(text)
            super().pushWarning(text)

        def pushInfo(self, text):  # noqa: N802
            self.infos.append(text)
            super().pushInfo(text)

        def setProgressText(self, text):  # noqa: N802
            self.texts.append(text)
            super().setProgressText(text)

        def pushDebugInfo(self, text):  # noqa: N802
            self.debug.append(text)
            super().pushDebugInfo(text)

    def run(alg: str, params: dict, feedback=None):
        import sys

        fb = feedback or Recorder()
        ctx = QgsProcessingContext()
        try:
            res = processing.run(f"coverageplanner:{alg}", params, context=ctx, feedback=fb)
        except Exception:
            for text in getattr(fb, "debug", ()):  # pytest shows it with the failing test
                print(text, file=sys.stderr)
            raise
        return res, fb

    return run


def memory_layer(geom_type: str, crs: str, wkts: list[str], fields: dict[str, list] | None = None, name="layer"):
    """A memory layer from WKT strings (tests build their own small inputs)."""
    from qgis.core import QgsFeature, QgsField, QgsGeometry, QgsVectorLayer
    from qgis.PyQt.QtCore import QVariant

    lyr = QgsVectorLayer(f"{geom_type}?crs={crs}", name, "memory")  # crs="" makes a layer with no CRS
    pr = lyr.dataProvider()
    fields = fields or {}
    for k, vals in fields.items():
        typ = QVariant.Int if isinstance(vals[0], int) else QVariant.Double if isinstance(vals[0], float) \
            else QVariant.String
        pr.addAttributes([QgsField(k, typ)])
    lyr.updateFields()
    feats = []
    for i, w in enumerate(wkts):
        f = QgsFeature(lyr.fields())
        if w is not None:
            f.setGeometry(QgsGeometry.fromWkt(w))
        f.setAttributes([fields[k][i] for k in fields])
        feats.append(f)
    pr.addFeatures(feats)
    lyr.updateExtents()
    return lyr


def assert_fails_writing_nothing(run_alg, alg: str, params: dict, outputs: Mapping[str, str], match: str) -> None:
    """Run ``alg`` with ``params`` and the ``outputs`` destinations: it must raise a
    QgsProcessingException whose message matches ``match`` (``re.search``), and none of the
    ``outputs`` files may exist afterwards."""
    from qgis.core import QgsProcessingException

    with pytest.raises(QgsProcessingException, match=match):
        run_alg(alg, {**params, **outputs})
    for name, path in outputs.items():
        assert not os.path.exists(path), f"{name} was written by a failed run"
