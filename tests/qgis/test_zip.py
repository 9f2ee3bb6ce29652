"""The plugin zip installs like the Plugin Manager installs it: unzip into a plugins folder."""

from __future__ import annotations

import os
import subprocess
import sys
import zipfile

import pytest

from .conftest import ROOT

pytestmark = pytest.mark.qgis


def test_zip_unpacks_to_a_loadable_plugin(tmp_path):
    dest = tmp_path / "coverage_planner.zip"
    subprocess.run([sys.executable, str(ROOT / "scripts" / "make_zip.py"), str(dest)], check=True,
                   capture_output=True)
    with zipfile.ZipFile(dest) as z:
        names = z.namelist()
        assert all(n.startswith("coverage_planner/") for n in names)
        for must in ("coverage_planner/__init__.py", "coverage_planner/metadata.txt",
                     "coverage_planner/processing/provider.py", "coverage_planner/core/pipeline.py",
                     "coverage_planner/resources/help/generatetrails.md",
                     "coverage_planner/resources/icons/coverage_planner.svg"):
            assert must in names, must
        assert not [n for n in names if "__pycache__" in n or n.endswith(".pyc") or "/tests/" in n]
        plugins = tmp_path / "profile" / "profiles" / "default" / "python" / "plugins"
        plugins.mkdir(parents=True)
        z.extractall(plugins)
    env = dict(os.environ)
    env["QGIS_CUSTOM_CONFIG_PATH"] = str(tmp_path / "profile")
    env.pop("QGIS_PLUGINPATH", None)  # only the unzipped copy, as a user's profile has it
    env["PYTHONPATH"] = ""
    qp = "/usr/bin/qgis_process.bin"
    subprocess.run([qp, "plugins", "enable", "coverage_planner"], env=env, capture_output=True, timeout=120)
    proc = subprocess.run([qp, "list"], env=env, capture_output=True, text=True, timeout=120)
    assert "coverageplanner:generatetrails" in proc.stdout, proc.stdout[-2000:] + proc.stderr[-2000:]
    assert "coverageplanner:planmission" in proc.stdout
    # the loaded copy is the unzipped one, not the work tree
    info = subprocess.run([qp, "plugins"], env=env, capture_output=True, text=True, timeout=120)
    assert "coverage_planner" in info.stdout
