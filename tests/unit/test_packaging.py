"""The planning core builds as a wheel of its own, without the QGIS floor (issue 12: Dask workers)."""

from __future__ import annotations

import configparser
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_core_wheel_has_the_core_only_and_imports_without_qgis(tmp_path):
    src = tmp_path / "src"  # a copy, so the build leaves nothing in the work tree
    src.mkdir()
    for name in ("pyproject.toml", "README.md"):
        shutil.copy(ROOT / name, src / name)
    shutil.copytree(ROOT / "coverage_planner" / "core", src / "coverage_planner" / "core",
                    ignore=shutil.ignore_patterns("__pycache__"))
    out = tmp_path / "wheel"
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q", "-w", str(out),
                    str(src)], check=True, capture_output=True, timeout=300)
    (wheel,) = out.glob("*.whl")
    meta = configparser.ConfigParser(interpolation=None)
    meta.read(ROOT / "metadata.txt", encoding="utf-8")
    assert wheel.name == f"coverage_planner_core-{meta['general']['version']}-py3-none-any.whl"
    names = zipfile.ZipFile(wheel).namelist()
    core = sorted(p.name for p in (ROOT / "coverage_planner" / "core").glob("*.py"))
    assert sorted(n.split("/")[-1] for n in names if n.startswith("coverage_planner/core/")) == core
    assert not [n for n in names if n.startswith("coverage_planner/") and not n.startswith("coverage_planner/core/")]
    target = tmp_path / "site"
    subprocess.run([sys.executable, "-m", "pip", "install", "-q", "--no-deps", "--target", str(target), str(wheel)],
                   check=True, capture_output=True, timeout=300)
    probe = ("import sys; import coverage_planner.core.pipeline, coverage_planner.core.parallel; "
             "assert not any(m == 'qgis' or m.startswith('qgis.') for m in sys.modules); "
             "print(coverage_planner.core.pipeline.__file__)")
    res = subprocess.run([sys.executable, "-c", probe], cwd=tmp_path, env={"PYTHONPATH": str(target),
                         "PATH": "/usr/bin:/bin"}, capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr[-2000:]
    assert res.stdout.strip().startswith(str(target))
