"""Spray trails inside a field, one module per concept (the paper's Section V and the baseline).

* :mod:`.offset` — offset loops, corners pulled (:func:`offset_trails`);
* :mod:`.centre` — centre-line passes over what the loops leave dry;
* :mod:`.first_loop` — the first loop and the fill passes both patterns share;
* :mod:`.zigzag` — the zigzag (boustrophedon) baseline (:func:`zigzag_trails`);
* :mod:`.metrics` — trail metrics and the coverage model (:func:`trail_metrics`, :func:`coverage_stats`);
* :mod:`.base` — results, tolerances and helpers shared by all of them.

How each works, and the figures behind the choices: ``docs/trails.md``.
"""

from .base import (
    ARC_TOLERANCE,
    CHAIN_GAP_FACTOR,
    CLIPPER_SCALE,
    DRY_SHARE,
    INSIDE_TOL,
    KNEE_GAP,
    KNEE_TURN_DEG,
    MIN_LOOP_FRACTION,
    MIN_PASS_SHARE,
    NARROW_WARN_FACTOR,
    PULL_CAP_TURN_DEG,
    PULL_MIN_TURN_DEG,
    SPECK_AREA,
    TURN_THRESHOLD_DEG,
    CoverageStats,
    TrailMetrics,
    TrailResult,
)
from .metrics import coverage_stats, trail_metrics
from .offset import offset_trails
from .zigzag import zigzag_trails

__all__ = [
    "ARC_TOLERANCE",
    "CHAIN_GAP_FACTOR",
    "CLIPPER_SCALE",
    "CoverageStats",
    "DRY_SHARE",
    "INSIDE_TOL",
    "KNEE_GAP",
    "KNEE_TURN_DEG",
    "MIN_LOOP_FRACTION",
    "MIN_PASS_SHARE",
    "NARROW_WARN_FACTOR",
    "PULL_CAP_TURN_DEG",
    "PULL_MIN_TURN_DEG",
    "SPECK_AREA",
    "TURN_THRESHOLD_DEG",
    "TrailMetrics",
    "TrailResult",
    "coverage_stats",
    "offset_trails",
    "trail_metrics",
    "zigzag_trails",
]
