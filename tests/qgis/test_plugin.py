"""The plugin as QGIS loads it: metadata, provider, algorithms, help, missing packages."""

from __future__ import annotations

import configparser
import os
import subprocess
import sys
import textwrap

import pytest

from .conftest import ROOT

pytestmark = pytest.mark.qgis


def test_metadata_declares_a_processing_provider():
    cp = configparser.ConfigParser()
    cp.read(ROOT / "metadata.txt")
    g = cp["general"]
    assert g["hasProcessingProvider"] == "yes"
    assert g["qgisMinimumVersion"] == "3.22"
    from coverage_planner.__about__ import __version__

    assert __version__ == g["version"]


def test_provider_lists_its_algorithms_with_help(provider):
    names = {a.name() for a in provider.algorithms()}
    assert "generatetrails" in names
    for alg in provider.algorithms():
        assert alg.name().isalnum() and alg.name().islower()
        assert alg.shortHelpString(), f"{alg.name()} has no help text"
        assert alg.displayName()


def test_classfactory_registers_and_unloads():
    """As QGIS does it: classFactory, initProcessing (qgis_process) / initGui, unload."""
    script = textwrap.dedent(f"""
        import sys
        sys.path[:0] = [{str(ROOT)!r}, "/usr/share/qgis/python/plugins"]
        from qgis.core import QgsApplication
        app = QgsApplication([], False); app.initQgis()
        import coverage_planner
        plugin = coverage_planner.classFactory(None)
        plugin.initProcessing()
        reg = QgsApplication.processingRegistry()
        prov = reg.providerById("coverageplanner")
        print("ALGS", sorted(a.name() for a in prov.algorithms()))
        plugin.unload()
        print("AFTER", reg.providerById("coverageplanner"))
        app.exitQgis()
    """)
    proc = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120)
    assert "ALGS" in proc.stdout and "generatetrails" in proc.stdout, proc.stdout + proc.stderr
    assert "AFTER None" in proc.stdout, proc.stdout + proc.stderr


def test_missing_package_fails_the_algorithm_not_the_plugin(tmp_path):
    """Debian's python without the venv lacks pyclipper: loading works, running names the package."""
    script = textwrap.dedent(f"""
        import sys
        sys.path[:0] = [{str(ROOT)!r}, "/usr/share/qgis/python/plugins"]
        from qgis.core import QgsApplication, QgsProcessingException, QgsVectorLayer
        app = QgsApplication([], False); app.initQgis()
        from processing.core.Processing import Processing
        Processing.initialize()
        import processing
        from coverage_planner.processing.provider import CoveragePlannerProvider
        prov = CoveragePlannerProvider()
        assert QgsApplication.processingRegistry().addProvider(prov)
        print("LOADED", len(prov.algorithms()))
        lyr = QgsVectorLayer("Polygon?crs=EPSG:32654", "f", "memory")
        try:
            processing.run("coverageplanner:generatetrails", {{"FIELDS": lyr, "TRAILS": "memory:"}})
        except QgsProcessingException as e:
            print("ERROR", e)
        del lyr
        app.exitQgis()
    """)
    env = {k: v for k, v in os.environ.items() if k not in ("VIRTUAL_ENV", "PYTHONPATH", "PYTHONHOME")}
    env["PATH"] = "/usr/bin:/bin"
    proc = subprocess.run(["/usr/bin/python3", "-c", script], capture_output=True, text=True, env=env,
                          timeout=120)
    out = proc.stdout
    assert "LOADED" in out, proc.stdout + proc.stderr
    assert "ERROR" in out and "pyclipper" in out and "pip install" in out, out
