"""WORKERS (issue 12): the same layers for 1 and 2 workers through processing.run and through
qgis_process; cancel during a parallel run stops the workers within 2 s and writes nothing."""

from __future__ import annotations

import json
import multiprocessing
import subprocess
import sys
import time

import pytest
from qgis.core import QgsProcessingException, QgsVectorLayer

from .conftest import FARM, ROOT
from .test_digest import DEMO_DIGESTS

pytestmark = [pytest.mark.qgis, pytest.mark.slow]

sys.path.insert(0, str(ROOT / "scripts"))
from plan_digest import layer_digest  # noqa: E402

FILES = {**{k: str(FARM / f"{k.lower()}.geojson") for k in ("FIELDS", "OBSTACLES", "ROADS", "DEPOT")},
         "NO_FLY": str(FARM / "nofly.geojson")}  # the demo's layers (test_digest.DEMO_DIGESTS)
needs_farm = pytest.mark.skipif(not (FARM / "fields.geojson").exists(), reason="sample farm not generated")


def _layers() -> dict:
    return {k: QgsVectorLayer(p, k.lower(), "ogr") for k, p in FILES.items()}


@needs_farm
@pytest.mark.parametrize("workers", [1, 2])
def test_processing_run_gives_the_pinned_digests_with_one_and_two_workers(run_alg, tmp_path, workers):
    outs = {k: str(tmp_path / f"{k.lower()}.gpkg") for k in DEMO_DIGESTS}
    _, fb = run_alg("planmission", {**_layers(), "SEED": 0, "WORKERS": workers, **outs})
    assert {k: layer_digest(p) for k, p in outs.items()} == DEMO_DIGESTS
    done = [m for m in fb.infos if ": done (" in m]
    if workers == 2:  # progress per finished sub-area, from the parent process
        assert len(done) == 8 and done[-1].endswith("(8 of 8).")
    else:
        assert not done  # one worker plans in this process, with its own fine progress


@needs_farm
def test_qgis_process_gives_the_same_layers_with_one_and_two_workers(tmp_path):
    fast = {"PARTITION_POPULATION": 30, "PARTITION_ITERATIONS": 3, "UAV_POPULATION": 12, "UAV_ITERATIONS": 1}
    got = {}
    for w in (1, 2):
        out = tmp_path / f"w{w}"
        out.mkdir()
        outs = {k: str(out / f"{k.lower()}.gpkg") for k in DEMO_DIGESTS}
        args = [f"{k}={v}" for k, v in {**FILES, **fast, "SEED": 3, "WORKERS": w, **outs}.items()]
        proc = subprocess.run([str(ROOT / "scripts" / "qgis_process"), "--json", "run", "coverageplanner:planmission",
                               "--", *args], capture_output=True, text=True, timeout=600)
        assert proc.returncode == 0, proc.stderr[-2000:]
        doc = json.loads(proc.stdout[proc.stdout.index("{"):])
        assert doc["results"]["SUBAREA_COUNT"] >= 2
        got[w] = {k: layer_digest(p) for k, p in outs.items()}
    assert got[1] == got[2]


class CancelWhenFirstSubareaIsDone:
    """Feedback mixin: asks to cancel as soon as the first sub-area of a parallel run is reported done."""

    def __init__(self, base):
        self.base = base
        self.asked_at: float | None = None

    def make(self):
        mixin = self

        class Fb(self.base):
            def pushInfo(self, text):  # noqa: N802
                if ": done (" in text and mixin.asked_at is None:
                    mixin.asked_at = time.perf_counter()
                    self.cancel()
                super().pushInfo(text)

        return Fb()


@needs_farm
def test_cancel_during_a_parallel_run_stops_within_two_seconds_and_writes_nothing(run_alg, tmp_path):
    from qgis.core import QgsProcessingFeedback

    c = CancelWhenFirstSubareaIsDone(QgsProcessingFeedback)
    fb = c.make()
    outs = {k: str(tmp_path / f"{k.lower()}.gpkg") for k in DEMO_DIGESTS}
    # Paths, not layer objects: the exception's traceback would keep a layer alive past QGIS's exit (a crash).
    with pytest.raises(QgsProcessingException, match="Canceled by the user; nothing was written"):
        run_alg("planmission", {**FILES, "SEED": 0, "WORKERS": 2, **outs,
                                "REPORT": str(tmp_path / "report.html")}, feedback=fb)
    stopped = time.perf_counter()
    assert c.asked_at is not None, "the run never reached the parallel stage"
    assert stopped - c.asked_at < 2.0
    assert sorted(p.name for p in tmp_path.iterdir()) == []  # no layer, no report, no staging folder
    assert not multiprocessing.active_children()  # the workers are gone


def test_engine_dask_without_dask_names_the_install_command(run_alg, tmp_path, monkeypatch):
    import importlib.util

    real = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec",
                        lambda name, *a, **k: None if name in ("dask", "distributed") else real(name, *a, **k))
    with pytest.raises(QgsProcessingException, match=r"pip install 'dask\[distributed\]==2026\.8\.0'"):
        run_alg("planmission", {**_layers(), "ENGINE": "dask", "UAV_PATHS": str(tmp_path / "u.gpkg")})
    assert not list(tmp_path.iterdir())


def test_a_scheduler_without_engine_dask_is_refused_naming_both(run_alg, tmp_path):
    with pytest.raises(QgsProcessingException, match="DASK_SCHEDULER.*ENGINE"):
        run_alg("planmission", {**_layers(), "DASK_SCHEDULER": "tcp://10.0.0.1:8786",
                                "UAV_PATHS": str(tmp_path / "u.gpkg")})


@needs_farm
def test_engine_dask_local_cluster_of_two_workers_gives_the_pinned_digests(run_alg, tmp_path):
    pytest.importorskip("distributed", reason="dask[distributed] is in requirements.txt; run make setup")
    outs = {k: str(tmp_path / f"{k.lower()}.gpkg") for k in DEMO_DIGESTS}
    _, fb = run_alg("planmission", {**_layers(), "SEED": 0, "WORKERS": 2, "ENGINE": "dask", **outs})
    assert {k: layer_digest(p) for k, p in outs.items()} == DEMO_DIGESTS
    assert len([m for m in fb.infos if ": done (" in m]) == 8
