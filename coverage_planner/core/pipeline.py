"""The stages in order: the one entry point the QGIS floor calls.

Each ``run_*`` function takes plain geometry in the input CRS, plans in the local metric
frame, and returns plain rows (geometry back in the input CRS plus attributes), so the
QGIS floor only converts features and writes sinks.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Sequence

from shapely.geometry import LineString
from shapely.geometry.base import BaseGeometry

from .errors import InputError
from .geometry import prepare_farm
from .progress import NullProgress, Progress, SubProgress, check_canceled

PATTERNS = ("offset", "zigzag")
NARROW_MODES = ("skip", "centreline")

FeatureIn = tuple[Any, BaseGeometry | None]


@dataclass(frozen=True)
class Row:
    """One output feature: geometry in the input CRS and its attributes."""

    geometry: BaseGeometry
    attributes: dict[str, Any]


@dataclass
class TrailStageResult:
    rows: list[Row]
    coverage: float
    overspray: float
    raw_share: float
    sprayable_area: float
    coverable_area: float
    total_length: float
    total_turns: int
    warnings: list[str] = field(default_factory=list)
    per_field: list[dict[str, Any]] = field(default_factory=list)


def run_trails(
    fields: Sequence[FeatureIn],
    obstacles: Sequence[FeatureIn] = (),
    *,
    crs: str,
    swath_width: float = 6.5,
    pattern: str = "offset",
    narrow: str = "skip",
    with_coverage: bool = True,
    progress: Progress | None = None,
) -> TrailStageResult:
    """Trails for every field: the ``generatetrails`` algorithm without QGIS."""
    from .trails import coverage_stats, offset_trails, trail_metrics, zigzag_trails

    progress = progress or NullProgress()
    if not (isinstance(swath_width, (int, float)) and swath_width > 0):
        raise InputError(f"SWATH_WIDTH must be greater than 0 m (got {swath_width!r}).")
    if pattern not in PATTERNS:
        raise InputError(f"PATTERN must be one of {', '.join(PATTERNS)} (got {pattern!r}).")
    if narrow not in NARROW_MODES:
        raise InputError(f"NARROW_PARTS must be one of {', '.join(NARROW_MODES)} (got {narrow!r}).")
    farm = prepare_farm(fields, obstacles, crs=crs)
    warnings = list(farm.notes)
    rows: list[Row] = []
    next_id = 1
    cov_num = cov_den = over_num = raw_num = spray_den = 0.0
    total_len = 0.0
    total_turns = 0
    per_field = []
    n = len(farm.fields)
    for i, fa in enumerate(farm.fields):
        check_canceled(progress)
        sub = SubProgress(progress, i / n, (i + 1) / n)
        if pattern == "offset":
            res = offset_trails(fa.sprayable, swath_width, narrow=narrow, field_id=fa.fid, first_id=next_id,
                                progress=sub)
        else:
            res = zigzag_trails(fa.sprayable, swath_width, field_id=fa.fid, first_id=next_id, progress=sub)
        warnings.extend(res.warnings)
        flen = 0.0
        fturns = 0
        for t in res.trails:
            m = trail_metrics(t.coords, t.closed)
            flen += m.length
            fturns += m.turns
            geom = farm.frame.to_input(LineString(t.coords))
            rows.append(Row(geom, {
                "trail_id": t.trail_id, "field_fid": fa.fid, "pattern": pattern, "kind": t.kind,
                "length_m": round(m.length, 3), "turns": m.turns, "turning_rad": round(m.turning_rad, 6),
            }))
        next_id += len(res.trails)
        total_len += flen
        total_turns += fturns
        info = {"field_fid": fa.fid, "trails": len(res.trails), "length_m": flen, "turns": fturns,
                "sprayable_m2": fa.sprayable.area, "skipped": res.skipped}
        if with_coverage and res.trails:
            cs = coverage_stats(fa.sprayable, res.trails, swath_width)
            cov_num += cs.coverage * cs.coverable_area
            cov_den += cs.coverable_area
            over_num += cs.overspray * cs.sprayable_area
            raw_num += cs.raw_share * cs.sprayable_area
            spray_den += cs.sprayable_area
            info.update(coverage=cs.coverage, overspray=cs.overspray, raw_share=cs.raw_share)
        elif with_coverage:
            spray_den += fa.sprayable.area
        per_field.append(info)
    progress.set_fraction(1.0)
    return TrailStageResult(
        rows=rows,
        coverage=cov_num / cov_den if cov_den else 0.0,
        overspray=over_num / spray_den if spray_den else 0.0,
        raw_share=raw_num / spray_den if spray_den else 0.0,
        sprayable_area=spray_den,
        coverable_area=cov_den,
        total_length=total_len,
        total_turns=total_turns,
        warnings=warnings,
        per_field=per_field,
    )
