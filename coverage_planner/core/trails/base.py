"""Shared by every trail pattern: the results, the tolerances, the Clipper frame and the field start."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Iterable, Sequence

import numpy as np
import pyclipper
import shapely
from shapely.geometry import MultiPolygon, Polygon
from shapely.geometry.base import BaseGeometry

from ..errors import InputError, Text, coded
from ..geometry import polygon_parts
from ..model import Point, Trail

#: Clipper works in integers: coordinates are scaled to millimetres around a local origin.
CLIPPER_SCALE = 1000.0
#: Arc tolerance of round joins (m). The chord of a join arc lies at most this far inside the arc,
#: and an arc step turns by 2·acos(1 − tol/r): 9 degrees at r = 3.25 m.
ARC_TOLERANCE = 0.01
#: Dry pieces smaller than this (m²) are ignored.
SPECK_AREA = 1.0
#: A centre pass is flown only if it serves at least this share of ``w²`` of dry ground.
MIN_PASS_SHARE = 0.25
#: Smaller passes are still flown, largest first, while more than this share of the coverable area
#: would stay dry.
DRY_SHARE = 0.005
#: Centre passes whose ends are at most this many swaths apart are joined into one.
CHAIN_GAP_FACTOR = 0.5
#: A loop shorter than this many swaths is not flown: its region is a point-like summit of the
#: field's distance map, and the centre-line stage covers it with the strip around it.
MIN_LOOP_FRACTION = 0.5
#: Narrow parts smaller than this many ``w²`` are corner slivers: no warning, no pass.
NARROW_WARN_FACTOR = 1.0
#: Tolerance (m) for "inside": trails may touch the boundary within this distance.
INSIDE_TOL = 1e-6
#: A vertex turning by more than this (degrees) is a turn (see :func:`trail_metrics`).
TURN_THRESHOLD_DEG = 15.0
#: Loop corners turning by at least this (degrees) are pulled: a 30-degree corner leaves a wedge of
#: only 0.06 m² at r = 3.25 m.
PULL_MIN_TURN_DEG = 30.0
#: Sharper corners are pulled as if they turned by this much (degrees): a pull of 2.9·r, knees 3.7·r
#: from the corner; the rest of their wedge gets a centre pass.
PULL_CAP_TURN_DEG = 150.0
#: A knee bends a loop by at most this (degrees), so that it is never a turn.
KNEE_TURN_DEG = 14.0
#: Knees keep at least this far (m) from the next vertex (no millimetre edges, no turn noise).
KNEE_GAP = 0.05


# --------------------------------------------------------------------------------------------
# Results
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class TrailResult:
    """Trails of one field and what the farmer should know about them.

    Attributes
    ----------
    trails : the trails, ids ``first_id, first_id + 1, ...``.
    warnings : farmer-readable messages naming the field and the area in m².
    narrow_area : m² of sprayable area left unsprayed because it is narrower than a swath
        (parts of at least ``w²``, or the whole field when nothing else is left; with
        ``narrow="centreline"`` only what got no pass).
    skipped : True when nothing sprayable is left (an obstacle covers the whole field).
    """

    trails: tuple[Trail, ...]
    warnings: tuple[str, ...]
    narrow_area: float
    skipped: bool = False


@dataclass(frozen=True)
class TrailMetrics:
    """Length (m), turns (vertices turning by more than the threshold) and total heading change (rad)."""

    length: float
    turns: int
    turning_rad: float


@dataclass(frozen=True)
class CoverageStats:
    """How well trails cover a field (definitions in :func:`coverage_stats`).

    Attributes
    ----------
    coverage : share of the coverable area within ``w/2`` of a trail.
    overspray : area sprayed outside the sprayable area, as a share of the sprayable area.
    raw_share : share of the sprayable area sprayed.
    coverable_area, sprayable_area : m².
    """

    coverage: float
    overspray: float
    raw_share: float
    coverable_area: float
    sprayable_area: float


# --------------------------------------------------------------------------------------------
# Small helpers
# --------------------------------------------------------------------------------------------


def check_width(swath_width: float) -> float:
    ok = isinstance(swath_width, int | float) and not isinstance(swath_width, bool)
    if not (ok and math.isfinite(swath_width) and swath_width > 0):
        raise InputError.coded("TRAILS_SWATH_WIDTH", "SWATH_WIDTH must be a number greater than 0 m (got {value!r}).",
                               value=swath_width)
    return float(swath_width)


def clean_area(area: BaseGeometry | None) -> list[Polygon]:
    """The polygons of ``area`` (valid, non-empty), largest first."""
    if area is None or area.is_empty:
        return []
    if area.has_z:
        area = shapely.force_2d(area)
    if not area.is_valid:
        area = shapely.make_valid(area)
    parts = [p for p in polygon_parts(area) if p.area > 1e-6]
    return sorted(parts, key=lambda p: -p.area)


def fmt_area(a: float) -> str:
    return f"{a:,.0f} m²" if a >= 10 else f"{a:,.1f} m²"


def _as_tuple(coords: np.ndarray) -> tuple[Point, ...]:
    return tuple(map(tuple, np.asarray(coords, dtype=float).tolist()))


def coords_length(coords: np.ndarray) -> float:
    return float(np.hypot(*np.diff(coords, axis=0).T).sum())


def make_trail(tid: int, coords: np.ndarray, closed: bool, field_id: int | str, kind: str) -> Trail:
    return Trail(tid, _as_tuple(coords), closed, field_id, kind, length=coords_length(coords))


def dedupe_coords(coords: np.ndarray, tol: float = 1e-9) -> np.ndarray:
    """Drop points that repeat the previous one."""
    if len(coords) < 2:
        return coords
    keep = np.ones(len(coords), dtype=bool)
    keep[1:] = np.hypot(*(np.diff(coords, axis=0).T)) > tol
    return coords[keep]


@dataclass(frozen=True)
class ClipperFrame:
    """Integer millimetre frame for Clipper: ``int = round((xy - origin) * scale)``."""

    ox: float
    oy: float
    scale: float = CLIPPER_SCALE

    def to_int(self, coords: np.ndarray) -> list[tuple[int, int]]:
        a = np.rint((np.asarray(coords, dtype=float) - (self.ox, self.oy)) * self.scale).astype(np.int64)
        return [tuple(p) for p in a.tolist()]

    def to_float(self, path: Sequence[Sequence[int]]) -> np.ndarray:
        return np.asarray(path, dtype=float) / self.scale + (self.ox, self.oy)


def _area_paths(parts: Iterable[Polygon], frame: ClipperFrame) -> list[list[tuple[int, int]]]:
    """Clipper paths of polygons: outer rings counter-clockwise, holes clockwise."""
    paths = []
    for p in parts:
        p = shapely.geometry.polygon.orient(p, 1.0)
        for ring in (p.exterior, *p.interiors):
            path = frame.to_int(np.asarray(ring.coords)[:-1])
            if len(path) >= 3:
                paths.append(path)
    return pyclipper.CleanPolygons(paths, 1.0)


def clip_offset(
    paths,
    delta: float,
    frame: ClipperFrame,
    *,
    tree: bool = False,
    join: int = pyclipper.JT_ROUND,
    arc_tolerance: float = ARC_TOLERANCE,
    end: int = pyclipper.ET_CLOSEDPOLYGON,
):
    """Offset closed paths by ``delta`` m (negative shrinks); a PolyTree with ``tree=True``.
    ``end=pyclipper.ET_OPENROUND`` offsets open paths instead (their band, with round caps)."""
    if not paths:
        return None if tree else []
    off = pyclipper.PyclipperOffset(10.0, arc_tolerance * frame.scale)
    off.AddPaths(paths, join, end)
    return (off.Execute2 if tree else off.Execute)(delta * frame.scale)


def clip_boolean(subject, clip, op, *, tree: bool = True):
    """Clipper boolean ``subject op clip`` (non-zero fill); a PolyTree, or paths with ``tree=False``."""
    if not subject or (not clip and op == pyclipper.CT_INTERSECTION):
        return None if tree else []
    pc = pyclipper.Pyclipper()
    pc.AddPaths(subject, pyclipper.PT_SUBJECT, True)
    if clip:
        pc.AddPaths(clip, pyclipper.PT_CLIP, True)
    return (pc.Execute2 if tree else pc.Execute)(op, pyclipper.PFT_NONZERO, pyclipper.PFT_NONZERO)


def tree_components(node) -> list[tuple[list, list[list]]]:
    """(outer path, hole paths) of every outer ring of a Clipper PolyTree, in tree order."""
    out: list[tuple[list, list[list]]] = []
    if node is None:
        return out
    stack = list(reversed(node.Childs))
    while stack:
        n = stack.pop()
        if n.IsHole:  # islands inside a hole come after it
            stack.extend(reversed(n.Childs))
            continue
        out.append((n.Contour, [h.Contour for h in n.Childs]))
        for h in reversed(n.Childs):
            stack.extend(reversed(h.Childs))
    return out


def ring_trail(path, frame: ClipperFrame) -> np.ndarray:
    a = dedupe_coords(frame.to_float(path))
    return np.vstack([a, a[:1]])


def paths_geometry(paths, frame: ClipperFrame) -> BaseGeometry | None:
    """Prepared shapely geometry (m) of Clipper paths (non-zero fill)."""
    polys = [
        Polygon(frame.to_float(outer), [frame.to_float(h) for h in holes if len(h) >= 3])
        for outer, holes in tree_components(clip_boolean(paths, [], pyclipper.CT_UNION))
        if len(outer) >= 3
    ]
    if not polys:
        return None
    g = MultiPolygon(polys) if len(polys) > 1 else polys[0]
    if not g.is_valid:
        g = shapely.make_valid(g)
    shapely.prepare(g)
    return g


@dataclass(frozen=True)
class Region:
    """A piece of ground (m): outer ring and holes as open coordinate arrays, and its area."""

    outer: np.ndarray
    holes: tuple[np.ndarray, ...]
    area: float

    def polygon(self) -> Polygon:
        p = Polygon(self.outer, list(self.holes))
        if p.is_valid:
            return p
        return max(polygon_parts(shapely.make_valid(p)), key=lambda q: q.area, default=Polygon())


def region_list(tree, frame: ClipperFrame, min_area: float) -> list[Region]:
    s2 = frame.scale**2
    out = []
    for outer, holes in tree_components(tree):
        a = (abs(pyclipper.Area(outer)) - sum(abs(pyclipper.Area(h)) for h in holes)) / s2
        if a >= min_area and len(outer) >= 3:
            out.append(
                Region(frame.to_float(outer), tuple(frame.to_float(h) for h in holes if len(h) >= 3), a)
            )
    return out


@dataclass(frozen=True)
class FieldStart:
    """What both patterns need first: the area's parts, its Clipper frame and paths."""

    parts: list[Polygon]
    frame: ClipperFrame
    base: list
    total_area: float


def field_start(area: BaseGeometry | None, field_id: int | str) -> FieldStart | TrailResult:
    """Clean the area, or the skipped result when nothing sprayable is left."""
    parts = clean_area(area)
    base: list = []
    if parts:
        frame = ClipperFrame(
            math.floor(min(p.bounds[0] for p in parts)), math.floor(min(p.bounds[1] for p in parts))
        )
        base = _area_paths(parts, frame)
    if base:
        return FieldStart(parts, frame, base, float(sum(p.area for p in parts)))
    if not parts:
        msg = in_field(field_id, coded("FIELD_COVERED", "obstacles cover the whole field; nothing to spray, field "
                                       "skipped."))
    else:
        msg = in_field(field_id, coded("FIELD_TOO_SMALL", "the sprayable area ({area}) is too small to spray; field "
                                       "skipped.", area=fmt_area(sum(p.area for p in parts))))
    return TrailResult((), (msg,), 0.0, skipped=True)


def in_field(field_id: int | str, message: Text) -> Text:
    """"field 7: <message>": a trail warning of one field (a stage names the sub-area instead)."""
    return coded("IN_FIELD", "field {fid}: {message}", fid=field_id, message=message)


def narrow_what(whole: bool, total: float, pieces: Sequence[Region]) -> Text:
    """What of a field is narrower than one swath: the whole field, or its narrow parts."""
    n = len(pieces)
    area = fmt_area(sum(p.area for p in pieces))
    if whole:
        return coded("NARROW_WHOLE", "the whole field ({area}) is", area=fmt_area(total))
    if n > 1:
        return coded("NARROW_N_PARTS", "{n} parts of {area} are", n=n, area=area)
    return coded("NARROW_PART", "{n} part of {area} is", n=n, area=area)
