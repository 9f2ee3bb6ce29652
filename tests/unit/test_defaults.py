"""One source for each default: the help pages and README state the core dataclasses' defaults."""

from __future__ import annotations

import re
from dataclasses import fields
from pathlib import Path

import pytest

from coverage_planner.core.model import CarSpec, Fleet, MissionSettings

ROOT = Path(__file__).resolve().parents[2]
PAGES = sorted((ROOT / "resources" / "help").glob("*.md")) + [ROOT / "README.md"]


def _defaults() -> dict[str, float]:
    out = {}
    for obj in (Fleet(), CarSpec(), MissionSettings()):
        for f in fields(obj):
            v = getattr(obj, f.name)
            if isinstance(v, (int, float)) and not isinstance(v, bool):
                out[f.name.upper()] = float(v)
    return out


def test_the_defaults_are_named_like_the_parameters():
    d = _defaults()
    for name in ("NUM_UAVS", "SWATH_WIDTH", "COMM_RADIUS", "CAR_SPEED", "UAV_POPULATION", "MIQP_TIME_LIMIT_S"):
        assert name in d


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.name)
def test_a_page_states_the_core_defaults(page: Path):
    """Wherever a page writes ``PARAMETER (number`` the number is the core's default."""
    d = _defaults()
    text = page.read_text(encoding="utf-8")
    stated = re.findall(r"(?<![·\w])([A-Z][A-Z0-9_]{2,}) \((\d[\d,]*(?:\.\d+)?)\b", text)
    for name, num in stated:
        if name in d:
            assert float(num.replace(",", "")) == d[name], f"{page.name}: {name} ({num}) but the default is {d[name]:g}"


def test_planuavpaths_help_names_its_advanced_defaults():
    text = (ROOT / "resources" / "help" / "planuavpaths.md").read_text(encoding="utf-8")
    for name in ("UAV_POPULATION", "UAV_ITERATIONS", "SOLVE_TIME_LIMIT_MS", "MIQP_TIME_LIMIT_S"):
        assert re.search(rf"{name} \(\d", text), name
