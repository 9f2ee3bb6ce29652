"""planmission's progress: named steps in order, and a cancel that leaves no output behind."""

from __future__ import annotations

import os

import pytest
from qgis.core import QgsProcessingException, QgsProcessingFeedback

from .conftest import FARM

pytestmark = pytest.mark.qgis

FAST = {"PARTITION_POPULATION": 60, "PARTITION_ITERATIONS": 6, "UAV_POPULATION": 20, "UAV_ITERATIONS": 1,
        "MIQP_TIME_LIMIT_S": 10.0}
OUTS = ("SUBAREAS", "TRAILS", "UAV_PATHS", "CAR_ROUTE", "STOPS")


class CancelAt(QgsProcessingFeedback):
    """Cancels, as the dialog's Cancel button does (feedback.cancel()), when a step's name appears."""

    def __init__(self, words: str | None) -> None:
        super().__init__()
        self.words = words
        self.texts: list[str] = []
        self.progress: list[float] = []
        self.connect_progress()

    def connect_progress(self) -> None:
        self.progressChanged.connect(self.progress.append)

    def setProgressText(self, text):  # noqa: N802
        self.texts.append(text)
        super().setProgressText(text)
        if self.words and self.words in text:
            self.cancel()


def farm_params(tmp_path, workers=1):
    # file paths, not layer objects: no QGIS layer may outlive QGIS (a segfault at exit)
    params = {k: str(FARM / f"{k.lower()}.geojson") for k in ("FIELDS", "OBSTACLES", "ROADS", "DEPOT")}
    params.update(SEED=3, WORKERS=workers, **FAST)
    outs = {k: str(tmp_path / f"{k.lower()}.gpkg") for k in OUTS}
    outs["REPORT"] = str(tmp_path / "report.html")
    return params, outs


@pytest.mark.parametrize("at", ["Planning the UAV sorties", "Writing the outputs"])
def test_cancel_in_planmission_leaves_no_output(provider, tmp_path, at):
    import processing
    from qgis.core import QgsProcessingContext

    params, outs = farm_params(tmp_path)
    fb = CancelAt(at)
    with pytest.raises(QgsProcessingException, match="[Cc]ancel"):
        processing.run("coverageplanner:planmission", {**params, **outs}, context=QgsProcessingContext(), feedback=fb)
    assert any(at in t for t in fb.texts), fb.texts
    assert not any("Writing" in t for t in fb.texts[:-1]), fb.texts  # it stopped where it was asked to
    for name, path in outs.items():
        assert not os.path.exists(path), f"{name} written by a canceled run"
    assert sorted(os.listdir(tmp_path)) == []  # no staging folder left either


def test_planmission_shows_named_steps_in_order(run_alg, provider, tmp_path):
    from coverage_planner.core.pipeline import MISSION_STEPS
    from coverage_planner.processing.feedback import STEP_LABELS

    params, outs = farm_params(tmp_path)
    fb = CancelAt(None)
    res, _ = run_alg("planmission", {**params, "UAV_PATHS": outs["UAV_PATHS"]}, feedback=fb)
    keys = ["read", *(k for k, _, _ in MISSION_STEPS), "write"]
    assert fb.texts == [f"Step {i + 1} of {len(keys)}: {STEP_LABELS[k]}" for i, k in enumerate(keys)]
    assert fb.progress == sorted(fb.progress) and fb.progress[-1] == pytest.approx(100.0)
    assert os.path.exists(res["UAV_PATHS"])


def test_cancel_from_the_dialog_leaves_no_output(provider, qgis_iface, tmp_path, monkeypatch):
    """As a user does it: planmission's dialog (its run in a background task), Run, then Cancel while the
    UAV stage runs on two worker processes (once the first sub-area is reported done)."""
    import multiprocessing
    import time

    from processing.gui.AlgorithmDialog import AlgorithmDialog
    from qgis.core import QgsApplication
    from qgis.PyQt.QtCore import QCoreApplication
    from qgis.PyQt.QtWidgets import QTextEdit

    params, outs = farm_params(tmp_path, workers=2)
    for name in ("browserModel", "activeLayer"):  # pytest-qgis's iface leaves these to a MagicMock
        monkeypatch.setattr(qgis_iface, name, lambda: None, raising=False)
    dlg = AlgorithmDialog(QgsApplication.processingRegistry().createAlgorithmById("coverageplanner:planmission"),
                          False, None)
    dlg.setParameters({**params, **outs})
    dlg.runAlgorithm()
    assert dlg.feedback is not None, [w.text() for w in dlg.messageBar().items()]  # running in a background task
    log = dlg.findChild(QTextEdit, "txtLog")  # the dialog's Log tab
    clicked_at = None
    workers_seen = 0
    deadline = time.time() + 180
    while dlg.feedback is not None and time.time() < deadline:  # the dialog drops its feedback when done
        QCoreApplication.processEvents()
        if clicked_at is None and ": done (" in log.toPlainText():  # a worker finished a sub-area, others run
            workers_seen = len(multiprocessing.active_children())
            assert dlg.cancelButton().isEnabled()
            dlg.cancelButton().click()
            clicked_at = time.perf_counter()
        time.sleep(0.02)
    stopped = time.perf_counter()
    assert clicked_at is not None, log.toPlainText()[-2000:]
    assert workers_seen == 2, "the UAV stage did not run on two workers"
    assert dlg.feedback is None, "the run did not stop"
    assert stopped - clicked_at < 2.0
    text = log.toPlainText()
    assert "Canceled by the user; nothing was written." in text, text[-2000:]
    assert "Execution completed" not in text and "Writing the outputs" not in text, text[-2000:]
    for name, path in outs.items():
        assert not os.path.exists(path), f"{name} written by a canceled run"
    assert sorted(os.listdir(tmp_path)) == []
    assert not multiprocessing.active_children()  # no worker left
    dlg.close()
    dlg.deleteLater()


def test_a_dialog_run_writes_the_reports_from_its_background_task(provider, qgis_iface, tmp_path, monkeypatch):
    """The dialog runs planmission in a background task, so the report's print layout is built off
    the main thread: it must come out whole there too."""
    import time

    from processing.gui.AlgorithmDialog import AlgorithmDialog
    from qgis.core import QgsApplication
    from qgis.PyQt.QtCore import QCoreApplication

    from tests.farms import mini_farm

    from .conftest import memory_layer

    for name in ("browserModel", "activeLayer"):
        monkeypatch.setattr(qgis_iface, name, lambda: None, raising=False)
    fields, obstacles, roads, depot = mini_farm(3)
    fl = memory_layer("Polygon", "EPSG:4326", [g.wkt for _, g in fields])
    rd = memory_layer("LineString", "EPSG:4326", [g.wkt for g, _ in roads], {"highway": [h for _, h in roads]})
    paths = {}
    for name, lyr in (("fields", fl), ("roads", rd)):  # files, as a user picks them
        from qgis.core import QgsVectorFileWriter

        paths[name] = str(tmp_path / f"{name}.gpkg")
        QgsVectorFileWriter.writeAsVectorFormat(lyr, paths[name], "utf-8", lyr.crs(), "GPKG")
    out = tmp_path / "out"
    out.mkdir()
    params = {"FIELDS": paths["fields"], "ROADS": paths["roads"], "PARTITION_POPULATION": 40,
              "PARTITION_ITERATIONS": 3, "UAV_POPULATION": 10, "UAV_ITERATIONS": 1,
              "UAV_PATHS": str(out / "uav_paths.gpkg"), "REPORT": str(out / "report.html"),
              "REPORT_PDF": str(out / "report.pdf")}
    dlg = AlgorithmDialog(QgsApplication.processingRegistry().createAlgorithmById("coverageplanner:planmission"),
                          False, None)
    dlg.setParameters(params)
    dlg.runAlgorithm()
    deadline = time.time() + 240
    while dlg.feedback is not None and time.time() < deadline:
        QCoreApplication.processEvents()
        time.sleep(0.05)
    assert dlg.feedback is None, "the run did not finish"
    assert (out / "report.pdf").read_bytes().startswith(b"%PDF")
    html = (out / "report.html").read_text(encoding="utf-8")
    assert "<h2>Timeline</h2>" in html and html.count("data:image/png;base64,") >= 2
    dlg.close()
    dlg.deleteLater()
