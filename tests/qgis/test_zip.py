"""The plugin zip (make zip: qgis-plugin-ci) installs through QGIS's own "Install from ZIP" in a fresh
profile, loads, registers its algorithms and the model, and runs."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
import zipfile

import pytest

from .conftest import FARM, ROOT

pytestmark = pytest.mark.qgis


@pytest.fixture(scope="module")
def plugin_zip(tmp_path_factory):
    dest = tmp_path_factory.mktemp("zip") / "coverage_planner.zip"
    proc = subprocess.run([sys.executable, str(ROOT / "scripts" / "make_zip.py"), str(dest)], capture_output=True,
                          text=True, timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "qgis-plugin-ci" in proc.stdout
    return dest


def test_zip_holds_the_plugin_with_its_changelog_translations_and_requirements(plugin_zip):
    import configparser

    with zipfile.ZipFile(plugin_zip) as z:
        names = z.namelist()
        assert all(n.startswith("coverage_planner/") for n in names)
        for must in ("coverage_planner/__init__.py", "coverage_planner/metadata.txt",
                     "coverage_planner/processing/provider.py", "coverage_planner/core/pipeline.py",
                     "coverage_planner/resources/help/generatetrails.md",
                     "coverage_planner/resources/help/ja/planmission.md",
                     "coverage_planner/resources/models/coverage_mission.model3",
                     "coverage_planner/resources/styles/subareas.qml",
                     "coverage_planner/resources/icons/coverage_planner.svg",
                     "coverage_planner/i18n/coverage_planner_ja.qm", "coverage_planner/requirements.txt"):
            assert must in names, must
        assert not [n for n in names if "__pycache__" in n or n.endswith((".pyc", ".ts")) or "/tests/" in n]
        assert not [i for i in z.infolist() if (i.external_attr >> 16) & 0o170000 == 0o120000]  # no symlinks
        meta = configparser.ConfigParser(interpolation=None)
        meta.read_string(z.read("coverage_planner/metadata.txt").decode("utf-8"))
    g = meta["general"]
    from coverage_planner.__about__ import __version__

    assert g["version"] == __version__
    assert f"Version {__version__}:" in g["changelog"] and "Japanese" in g["changelog"]  # from CHANGELOG.md
    assert "ortools" in g["about"] and "Install Python packages" in g["about"]


def test_install_from_zip_in_a_fresh_profile(plugin_zip, tmp_path):
    """QGIS's Plugin Manager code path (pyplugin_installer's installFromZipFile: unzip into the
    profile, load, start), a stub iface, then the installed copy's algorithms run."""
    profile = tmp_path / "profile"
    plugins = profile / "profiles" / "default" / "python" / "plugins"
    script = textwrap.dedent(f"""
        import sys
        sys.path[:0] = ["/usr/share/qgis/python", "/usr/share/qgis/python/plugins"]  # as QGIS sets them up
        from qgis.core import QgsApplication, QgsSettings
        app = QgsApplication([], True); app.initQgis()
        QgsSettings().setValue("app/plugin_installer/checkOnStart", False)  # no repository fetch
        from qgis.PyQt.QtWidgets import QMainWindow
        import qgis.utils

        class Stub:
            def __init__(self): self.window = QMainWindow()
            def mainWindow(self): return self.window
            def __getattr__(self, name): return lambda *a, **k: Stub2()

        class Stub2:
            def __getattr__(self, name): return lambda *a, **k: Stub2()

        qgis.utils.iface = Stub()
        qgis.utils.home_plugin_path = {str(plugins)!r}
        qgis.utils.plugin_paths = [{str(plugins)!r}]
        sys.path.insert(0, {str(plugins)!r})
        import pyplugin_installer.installer as inst
        inst.iface = qgis.utils.iface
        from processing.core.Processing import Processing
        Processing.initialize()
        installer = inst.QgsPluginInstaller()
        installer.installFromZipFile({str(plugin_zip)!r})
        import coverage_planner
        print("FROM", coverage_planner.__file__)
        print("STARTED", "coverage_planner" in qgis.utils.active_plugins)
        prov = QgsApplication.processingRegistry().providerById("coverageplanner")
        print("ALGS", sorted(a.name() for a in prov.algorithms()))
        import processing
        from qgis.core import QgsProcessingContext
        res = processing.run("coverageplanner:generatetrails", {{
            "FIELDS": {str(FARM / "fields.geojson")!r}, "TRAILS": {str(tmp_path / "t.gpkg")!r}}},
            context=QgsProcessingContext())  # the stub iface has no map canvas for a default context
        print("TRAILS", res["TRAIL_COUNT"])
        qgis.utils.unloadPlugin("coverage_planner")
        app.exitQgis()
    """)
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["QGIS_CUSTOM_CONFIG_PATH"] = str(profile)
    env.pop("QGIS_PLUGINPATH", None)  # only the installed copy, as a user's profile has it
    proc = subprocess.run([sys.executable, "-c", script], env=env, cwd=tmp_path, capture_output=True, text=True,
                          timeout=300)
    out = proc.stdout
    assert f"FROM {plugins / 'coverage_planner' / '__init__.py'}" in out, out[-3000:] + proc.stderr[-3000:]
    assert "STARTED True" in out, out + proc.stderr[-3000:]
    for name in ("generatetrails", "planmission", "coveragemission", "exportmission"):
        assert f"'{name}'" in out, out
    assert "\nTRAILS " in out, out + proc.stderr[-3000:]
    assert int(out.split("\nTRAILS ")[-1].split()[0]) > 100, out
