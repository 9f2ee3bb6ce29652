"""Trail metrics (length, turns) and the coverage model that compares patterns."""

from __future__ import annotations

import math
from typing import Iterable, Sequence

import numpy as np
import shapely
from shapely.geometry import LineString, MultiPolygon, Polygon
from shapely.geometry.base import BaseGeometry

from ..geometry import coverable
from ..model import Point, Trail
from .base import TURN_THRESHOLD_DEG, CoverageStats, TrailMetrics, check_width, clean_area, dedupe_coords

# --------------------------------------------------------------------------------------------
# Metrics
# --------------------------------------------------------------------------------------------


def trail_metrics(
    coords: Sequence[Point] | np.ndarray, closed: bool, *, turn_threshold_deg: float = TURN_THRESHOLD_DEG
) -> TrailMetrics:
    """Length, turns and total heading change of one trail.

    A turn is a vertex where the heading changes by more than ``turn_threshold_deg``;
    ``turning_rad`` sums ``|heading change|`` over every vertex. A closed trail includes its closing
    vertex (whether or not ``coords`` repeats the first point), so a convex loop turns by exactly
    2π. Repeated points are ignored.
    """
    c = dedupe_coords(np.asarray(coords, dtype=float).reshape(-1, 2))
    if closed and len(c) > 1 and np.hypot(*(c[0] - c[-1])) <= 1e-9:
        c = c[:-1]
    if len(c) < 2:
        return TrailMetrics(0.0, 0, 0.0)
    seg = np.vstack([c[1:] - c[:-1], c[:1] - c[-1:]]) if closed else c[1:] - c[:-1]
    heading = np.arctan2(seg[:, 1], seg[:, 0])
    change = np.diff(np.concatenate([heading[-1:], heading])) if closed else np.diff(heading)
    change = np.abs((change + np.pi) % (2 * np.pi) - np.pi)
    turns = int(np.count_nonzero(change > math.radians(turn_threshold_deg)))
    return TrailMetrics(float(np.hypot(*seg.T).sum()), turns, float(change.sum()))


def _spray_bands(trails: Iterable[Trail], half: float) -> BaseGeometry:
    """The union of the trails buffered by ``half`` (round joins and caps)."""
    lines = [LineString(t.coords) for t in trails if len(t.coords) >= 2]
    if not lines:
        return Polygon()
    return shapely.union_all(shapely.buffer(np.array(lines, dtype=object), half, quad_segs=16))


def coverage_stats(area: BaseGeometry, trails: Iterable[Trail], swath_width: float) -> CoverageStats:
    """Coverage of the coverable area, overspray, and sprayed share of the sprayable ``area``.

    With ``bands`` the trails buffered by ``w/2`` (round joins and caps) and
    ``coverable = geometry.coverable(area, w)``: coverage = area(bands ∩ coverable) /
    area(coverable); overspray = area(bands outside area) / area(area); raw_share =
    area(bands ∩ area) / area(area). With no coverable area, coverage is 1.0 (nothing a swath
    could reach was missed).
    """
    w = check_width(swath_width)
    parts = clean_area(area)
    spray = MultiPolygon(parts)
    sa = float(spray.area)
    cov = coverable(spray, w) if parts else Polygon()
    ca = float(cov.area)
    bands = _spray_bands(trails, w / 2.0)
    if bands.is_empty:
        return CoverageStats(0.0 if ca > 0 else 1.0, 0.0, 0.0, ca, sa)
    inside = float(bands.intersection(spray).area) if sa > 0 else 0.0
    return CoverageStats(
        coverage=float(bands.intersection(cov).area) / ca if ca > 0 else 1.0,
        overspray=(float(bands.area) - inside) / sa if sa > 0 else 0.0,
        raw_share=inside / sa if sa > 0 else 0.0,
        coverable_area=ca,
        sprayable_area=sa,
    )
