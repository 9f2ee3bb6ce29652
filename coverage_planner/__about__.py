"""Plugin metadata, read from metadata.txt so that the version has one source."""

from __future__ import annotations

import configparser
from pathlib import Path

PLUGIN_DIR = Path(__file__).resolve().parent


def _metadata_path() -> Path:
    # In the repository metadata.txt sits beside the package; in the plugin zip, inside it.
    inside = PLUGIN_DIR / "metadata.txt"
    return inside if inside.exists() else PLUGIN_DIR.parent / "metadata.txt"


def _read() -> configparser.SectionProxy:
    cp = configparser.ConfigParser(interpolation=None)
    cp.read(_metadata_path(), encoding="utf-8")
    return cp["general"]


_META = _read()
__title__ = _META.get("name", "Coverage Planner")
__version__ = _META.get("version", "0.0.0")
RESOURCES_DIR = PLUGIN_DIR / "resources" if (PLUGIN_DIR / "resources").exists() else PLUGIN_DIR.parent / "resources"
