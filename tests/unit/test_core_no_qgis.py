"""The planning core is a plain Python library: nothing under coverage_planner/core imports QGIS."""

from __future__ import annotations

import ast
from pathlib import Path

CORE = Path(__file__).resolve().parents[2] / "coverage_planner" / "core"
FORBIDDEN = ("qgis", "processing")


def _imports(path: Path) -> list[tuple[int, str]]:
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out += [(node.lineno, a.name) for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            out.append((node.lineno, node.module))
        elif isinstance(node, ast.Call) and getattr(node.func, "id", getattr(node.func, "attr", "")) in (
            "__import__",
            "import_module",
        ):
            if node.args and isinstance(node.args[0], ast.Constant) and isinstance(node.args[0].value, str):
                out.append((node.lineno, node.args[0].value))
    return out


def test_core_never_imports_qgis_or_processing():
    files = sorted(CORE.rglob("*.py"))
    assert files, f"no Python files under {CORE}"
    bad = [
        f"{p.relative_to(CORE.parent.parent)}:{line}: imports {name}"
        for p in files
        for line, name in _imports(p)
        if name.split(".")[0] in FORBIDDEN
    ]
    assert not bad, "coverage_planner/core must not import QGIS:\n" + "\n".join(bad)


def test_the_scan_catches_every_form_of_import(tmp_path):
    src = tmp_path / "m.py"
    src.write_text(
        "import os\nimport qgis.core\nfrom processing import run\nfrom qgis import core as c\n"
        "x = __import__('qgis')\n'''import qgis in a docstring does not count'''\nfrom . import processing\n"
    )
    names = [n for _, n in _imports(src)]
    assert names.count("qgis") == 2 and "qgis.core" in names and "processing" in names
    assert "os" in names and len(names) == 5  # the relative 'from . import processing' is the core's own
