"""Zips the planning core for ``distributed.Client.upload_file`` (ENGINE=dask, issue 12).

    .venv/bin/python scripts/core_zip.py [build/coverage_planner_core.zip]

The zip holds ``coverage_planner/core/*.py`` (and its sub-packages) and a one-line
``coverage_planner/__init__.py``: Python cannot import a namespace package from a zip, and the
plugin's own ``__init__`` belongs to QGIS. A worker that has the core's dependencies (those of
``pyproject.toml``) then plans with it after ``client.upload_file(path)``; a worker without them
needs the wheel (``pip install`` pulls them). Entries are sorted and dated 1980-01-01.
"""

from __future__ import annotations

import sys
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
STUB = '"""The planning core of coverage_planner, as uploaded to Dask workers (scripts/core_zip.py)."""\n'


def main(dest: str) -> int:
    target = (ROOT / dest) if not Path(dest).is_absolute() else Path(dest)
    target.parent.mkdir(parents=True, exist_ok=True)
    core = ROOT / "coverage_planner" / "core"
    files = sorted(p for p in core.rglob("*.py") if "__pycache__" not in p.parts)
    with zipfile.ZipFile(target, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr(zipfile.ZipInfo("coverage_planner/__init__.py", (1980, 1, 1, 0, 0, 0)), STUB)
        for p in files:
            info = zipfile.ZipInfo(f"coverage_planner/{p.relative_to(core.parent).as_posix()}", (1980, 1, 1, 0, 0, 0))
            info.compress_type = zipfile.ZIP_DEFLATED
            z.writestr(info, p.read_bytes())
    print(f"wrote {target} ({len(files)} core files)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "build/coverage_planner_core.zip"))
