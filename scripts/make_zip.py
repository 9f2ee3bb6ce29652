"""Builds the plugin zip that QGIS's Plugin Manager installs ("Install from ZIP").

The zip holds one folder, coverage_planner/, with the package, metadata.txt, resources/
and the compiled translations; no tests, caches or build files. Entries are sorted and
dated 1980-01-01 so the same tree gives the same zip.
"""

from __future__ import annotations

import sys
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SKIP_PARTS = {"__pycache__", ".pytest_cache"}
SKIP_SUFFIXES = {".pyc", ".pyo", ".ts"}


def files() -> list[tuple[Path, str]]:
    out: list[tuple[Path, str]] = []
    pkg = ROOT / "coverage_planner"
    for p in sorted(pkg.rglob("*")):
        rel = p.relative_to(pkg)
        if rel.parts[0] in ("metadata.txt", "resources", "i18n"):
            continue  # symlinks to the top level, added below from the real folders
        if p.is_file() and not SKIP_PARTS.intersection(rel.parts) and p.suffix not in SKIP_SUFFIXES:
            out.append((p, f"coverage_planner/{rel.as_posix()}"))
    out.append((ROOT / "metadata.txt", "coverage_planner/metadata.txt"))
    out.append((ROOT / "requirements.txt", "coverage_planner/requirements.txt"))
    for top in ("resources", "i18n"):
        for p in sorted((ROOT / top).rglob("*")):
            if p.is_file() and p.suffix not in SKIP_SUFFIXES:
                out.append((p, f"coverage_planner/{p.relative_to(ROOT).as_posix()}"))
    return out


def main(dest: str) -> int:
    target = ROOT / dest
    target.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(target, "w", zipfile.ZIP_DEFLATED) as z:
        for src, arc in files():
            info = zipfile.ZipInfo(arc, date_time=(1980, 1, 1, 0, 0, 0))
            info.external_attr = 0o644 << 16
            info.compress_type = zipfile.ZIP_DEFLATED
            z.writestr(info, src.read_bytes())
    print(f"{target} ({target.stat().st_size // 1024} KiB, {len(files())} files)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "build/coverage_planner.zip"))
