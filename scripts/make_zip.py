"""Builds the plugin zip that QGIS's Plugin Manager installs ("Install from ZIP"), with qgis-plugin-ci.

qgis-plugin-ci packages what git holds of coverage_planner/ (``git archive``), writes the version,
the commit and the latest CHANGELOG.md entries into metadata.txt, and zips it as one folder
coverage_planner/. In this repository metadata.txt, resources/ and i18n/ sit at the top and
coverage_planner/ links to them, and git would archive the links, not the files; so the plugin is
first copied with the links resolved (plus requirements.txt, which the installer reads, and the
.qm translations built from i18n/*.ts) into a staging repository, where qgis-plugin-ci runs as
it would on a plain plugin. No tests, caches or .ts files go in.

    python scripts/make_zip.py [build/coverage_planner.zip]
"""

from __future__ import annotations

import configparser
import shutil
import subprocess
import sys
import tempfile
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SKIP = shutil.ignore_patterns("__pycache__", "*.pyc", "*.pyo", "*.ts", ".pytest_cache")


def version() -> str:
    cp = configparser.ConfigParser(interpolation=None)
    cp.read(ROOT / "metadata.txt", encoding="utf-8")
    return cp["general"]["version"]


def stage(where: Path) -> Path:
    """The plugin as a plain folder (links resolved) in a fresh git repository at ``where``."""
    plugin = where / "coverage_planner"
    shutil.copytree(ROOT / "coverage_planner", plugin, symlinks=False, ignore=SKIP)
    shutil.copy(ROOT / "requirements.txt", plugin / "requirements.txt")
    for ts in sorted((ROOT / "i18n").glob("*.ts")):
        subprocess.run(["lrelease", "-silent", str(ts), "-qm", str(plugin / "i18n" / f"{ts.stem}.qm")], check=True)
    for name in ("CHANGELOG.md", ".qgis-plugin-ci"):
        shutil.copy(ROOT / name, where / name)
    git = ["git", "-C", str(where), "-c", "user.name=make zip", "-c", "user.email=make-zip@invalid"]
    subprocess.run(git[:3] + ["init", "-q"], check=True)
    subprocess.run(git + ["add", "-A"], check=True)
    subprocess.run(git + ["commit", "-q", "-m", f"coverage_planner {version()}"], check=True)
    return plugin


def main(dest: str) -> int:
    target = (ROOT / dest).resolve()
    target.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="coverage_planner_zip_") as tmp:
        where = Path(tmp)
        stage(where)
        ver = version()
        proc = subprocess.run([sys.executable, "-m", "qgispluginci", "package", ver], cwd=where,
                              capture_output=True, text=True)
        built = where / f"coverage_planner.{ver}.zip"
        if proc.returncode != 0 or not built.exists():
            print(proc.stdout[-3000:] + proc.stderr[-3000:], file=sys.stderr)
            return 1
        shutil.move(str(built), target)
    with zipfile.ZipFile(target) as z:
        n = len(z.namelist())
    print(f"{target} ({target.stat().st_size // 1024} KiB, {n} files, qgis-plugin-ci, version {ver})")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "build/coverage_planner.zip"))
