"""Missing Python packages from inside QGIS: the offer (once), the install into the profile, then a run."""

from __future__ import annotations

import os
import socket
import subprocess
import sys
import textwrap

import pytest

from .conftest import FARM, ROOT

pytestmark = pytest.mark.qgis


def test_the_install_is_pinned_as_in_requirements_and_goes_into_the_profile(tmp_path):
    from coverage_planner import deps

    p = deps.pins()
    assert p["pyclipper"] == "pyclipper==1.3.0.post6" and p["ortools"].startswith("ortools==9.11")
    target = deps.deps_dir(tmp_path)
    assert target == tmp_path / "python" / "dependencies" / "coverage_planner" / \
        f"py{sys.version_info.major}.{sys.version_info.minor}"
    plan = deps.plan_install(["pyclipper", "ortools"], target)
    cmd = plan.command()
    assert cmd[1:4] == ["-m", "pip", "install"] and "--target" in cmd and str(target) in cmd
    assert cmd[-2:] == ["pyclipper==1.3.0.post6", "ortools==9.11.4210"]
    assert os.path.basename(plan.python).startswith("python3")
    with pytest.raises(deps.DependencyProblem, match="python3-pyproj"):
        deps.plan_install(["pyproj"], target)  # the system's pyproj only (a wheel crashes QGIS)
    assert "make setup" not in deps.manual_hint(["cvxpy"]) and "cvxpy==" in deps.manual_hint(["cvxpy"])


def test_the_desktop_offers_the_install_once(qgis_iface, monkeypatch, tmp_path):
    from qgis.core import QgsSettings

    from coverage_planner import deps
    from coverage_planner.processing import installer

    QgsSettings().remove(installer.SETTING)
    monkeypatch.setattr(deps, "missing", lambda names=None: ["pyclipper"])
    bar = qgis_iface.messageBar()
    bar.clearWidgets()
    inst = installer.Installer(qgis_iface, tmp_path)
    inst.offer_once()
    assert len(bar.items()) == 1 and "pyclipper" in bar.items()[0].text()
    inst.offer_once()
    assert len(bar.items()) == 1  # once
    bar.clearWidgets()
    QgsSettings().remove(installer.SETTING)


def _pypi_reachable() -> bool:
    try:
        socket.create_connection(("pypi.org", 443), timeout=5).close()
        return True
    except OSError:
        return False


@pytest.mark.slow
@pytest.mark.skipif(not _pypi_reachable(), reason="PyPI not reachable: the install needs the network")
def test_install_in_a_fresh_profile_without_the_venv_then_run_an_algorithm(tmp_path):
    """Debian's python3 with QGIS, no venv: generatetrails lacks shapely and pyclipper; the plugin's
    installer puts them into the profile; a new QGIS session then runs generatetrails."""
    profile = tmp_path / "profile"
    env = {k: v for k, v in os.environ.items() if k not in ("VIRTUAL_ENV", "PYTHONPATH", "PYTHONHOME")}
    env.update(PATH="/usr/bin:/bin", QGIS_CUSTOM_CONFIG_PATH=str(profile))
    head = textwrap.dedent(f"""
        import sys
        sys.path[:0] = [{str(ROOT)!r}, "/usr/share/qgis/python/plugins"]
        from qgis.core import QgsApplication
        app = QgsApplication([], False); app.initQgis()
        import coverage_planner
        plugin = coverage_planner.classFactory(None)
        from coverage_planner import deps
        from coverage_planner.processing.generate_trails import GenerateTrails
    """)
    install = head + textwrap.dedent("""
        names = deps.missing(GenerateTrails.NEEDS)
        print("MISSING", names)
        plan = deps.plan_install(names, deps.deps_dir())
        ok, log = deps.run_install(plan)
        print("INSTALLED", ok, log[-500:])
        app.exitQgis()
    """)
    proc = subprocess.run(["/usr/bin/python3", "-c", install], capture_output=True, text=True, env=env, timeout=1500)
    assert "INSTALLED True" in proc.stdout, proc.stdout[-3000:] + proc.stderr[-3000:]
    assert "MISSING ['shapely', 'pyclipper']" in proc.stdout, proc.stdout
    run = head + textwrap.dedent(f"""
        print("MISSING", deps.missing(GenerateTrails.NEEDS))
        from processing.core.Processing import Processing
        Processing.initialize()
        import processing
        plugin.initProcessing()
        res = processing.run("coverageplanner:generatetrails", {{
            "FIELDS": {str(FARM / "fields.geojson")!r}, "TRAILS": {str(tmp_path / "trails.gpkg")!r}}})
        print("TRAILS", res["TRAIL_COUNT"])
        plugin.unload()
        app.exitQgis()
    """)
    proc = subprocess.run(["/usr/bin/python3", "-c", run], capture_output=True, text=True, env=env, timeout=900)
    assert "MISSING []" in proc.stdout, proc.stdout[-3000:] + proc.stderr[-3000:]
    count = int(proc.stdout.split("TRAILS")[-1].split()[0])
    assert count > 100, proc.stdout
