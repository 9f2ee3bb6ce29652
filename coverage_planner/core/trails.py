"""Spray trails inside a field: offset loops (paper Section V), centre-line passes, the zigzag
baseline, and the metrics that compare them.

Everything here works in the local metric frame (metres). ``area`` is always the *sprayable*
area of one field: the field minus its obstacles, a shapely Polygon or MultiPolygon whose inner
rings are holes (obstacles, ponds, buildings) that no swath may enter. ``w`` is the swath width
and ``r = w/2`` the half swath.

Offset loops
    The first closed loop runs ``r`` inside the field edge and around every obstacle; each next
    loop one swath further in, until nothing is left; where the area pinches into pieces, each
    piece gets its own loops. Offsets are computed with pyclipper in integer millimetres (a feature
    narrower than that grid, such as a zero-width slit in a boundary, is closed).

    *Join type.* At a convex corner an inward offset is an exact sharp (mitred) corner whatever the
    join type: Clipper applies a join only where the offset edges diverge, i.e. at a reflex corner
    of the area (a notch in the edge, and every corner of an obstacle). The first loop uses a
    **round** join there (arc tolerance 1 cm, so an arc step turns by under 10 degrees and is never
    counted as a turn): the loop is then ``r`` from the boundary everywhere (an arc's chords cut it
    by the 1 cm tolerance, up to 2.3 cm where Clipper flies a short arc in one step, so a swath may
    graze an obstacle corner by that much) and its swath meets the edge without a gap. A mitre would
    also keep the loop inside (it lies farther from the corner), but leaves a dry wedge of
    ``(tan(φ/2) − φ/2)·r²`` between every two loops at a corner turning by φ (2.3 m² at a
    right-angled obstacle corner, per loop) and adds a sharp turn; on the fiboa de_sh fields plain
    loops (every loop offset from the boundary) cover 0.9902 of the coverable area with round joins
    and 0.9890 with mitres. Each further loop is the **mitred** offset of the previous (reference)
    loop by one swath: its reflex vertices are the 9-degree arc steps of the first loop, where a mitre lies
    within 2 cm of a round join. Successive loops thus stay exactly one swath apart (their edges are
    parallel at ``w``); round an obstacle a loop far out is a polygon with the first loop's steps,
    circumscribing the exact circle (0.3 % of its radius out at the vertices); and the vertex count
    stays that of the first loop instead of growing with every arc (offsetting the boundary afresh
    for every loop takes 1.5 times as long). These mitred offsets are the *reference* loops; the
    loops flown are the reference loops with their corners pulled.

Pulled corners
    A swath turning on the spot sweeps a disc, so behind a convex corner turning by φ the swath of
    loop k has a round outer side and a sharp inner side: the tip ``T`` of its band lies
    ``r/cos(φ/2)`` inside the corner, on its bisector. Loop k+1's corner, ``w/cos(φ/2)`` inside, has
    its disc ``r/cos(φ/2) − r`` short of ``T``: a dry wedge of ``(tan(φ/2) − φ/2)·r²`` (2.3 m² at a
    right angle), behind every corner of every loop. So every loop but the first has each corner
    turning by ``PULL_MIN_TURN_DEG`` or more moved out along its bisector until its disc reaches the
    inner edge of loop k's band there: by ``d = r·(1/cos(φ/2) − 1)`` (1.35 m at a right angle;
    ``r·(1/sin(α/2) − 1)`` for an interior angle α), which puts ``T`` on its disc, and less where
    loop k's corner is blunter than a plain corner (vertices that merge one level in; the distance
    is measured along the bisector, never more than ``d``). The disc and the bands of the two edges
    then cover the wedge.
    Moving only the vertex would tilt both edges all the way to the next vertices: on a rectangle,
    whose neighbours are corners too, it moves whole edges, so that loops built from the pulled ones
    run ``r·(1 − cos(φ/2))`` closer than a swath (0.95 m at right angles, 17 % more loops; on the
    fiboa de_sh fields 4 % more length and 37 % more turns for 0.9990 coverage), while loops built
    from the unpulled ones keep the wedges. Instead two *knees* on the edges,
    ``r·tan(φ/2)`` from the corner, keep the rest of each edge where it was. That is where the feet
    of ``T`` lie on the edges, and the tilted pieces between knee and corner lie outside the
    reference edges, so the band of a pulled loop still has its inner tip exactly at its reference
    loop's ``T``: loop k+1 is built from loop k's *reference* loop (a mitred offset, as before) and
    the same pull ``d`` reaches the pulled loop's tip; the pulls never compound. A knee bends the loop
    by β, ``tan β = (1 − cos(φ/2)) / (2·tan(φ/2) − sin(φ/2))``: at most 12.8 degrees (near φ = 90°),
    so no knee is a turn and no loop gets more turns; the pulled corner turns by ``φ + 2β``. The
    detour costs ``2·(√((L + d·sin(φ/2))² + (d·cos(φ/2))²) − L)`` of length, ``L = r·tan(φ/2)``, about
    as many metres as the wedge has m² (2.1 m for 2.3 m² at a right angle).

    So near corners "one swath apart" means: every vertex of loop k+1 but its pulled corners, knees
    included, lies one swath from loop k; a pulled corner lies closer, ``r·(1 + cos(φ/2))`` from
    loop k behind a plain corner (5.5 m at a right angle), its disc through the tip of loop k's band;
    no vertex lies farther than a swath (but where the mitred offsets themselves do, at reflex
    mitres). Sharper corners are pulled as if they turned by ``PULL_CAP_TURN_DEG`` (the pull grows
    without bound as φ → 180 degrees). Where an edge is too short for the knees of both its ends the
    two pulled corners are joined straight; where a neighbour that is no corner is closer than the
    knee, it serves as the knee; either way the pull is cut to keep every knee's bend under
    ``KNEE_TURN_DEG`` and every vertex that was no turn below the turn threshold, and a corner is
    left unpulled where pulling would add a turn or turn a corner the other way (checked on the
    millimetre grid, as flown). A level whose pulled loops would not be valid polygons inside the
    loops one level out, or would overlap each other, keeps its reference loops there; a loop's
    swath thus never leaves the area shrunk by ``r`` nor enters an obstacle.

Centre-line passes
    The loops leave two kinds of dry ground: strips along the ridge of the field, where the loops
    pinch off, and what is left of the wedges behind corners that could not be pulled fully (sharp
    corners, short edges). For level ``k`` they are exactly ``R_k`` minus the reach of the loop
    inside it, ``R_k`` being the ground inside the inner edge of the level ``k − 1`` swaths (the
    area shrunk by ``k`` swaths when no corner is pulled). Each dry piece gets a pass whose
    ``r`` band covers it: a straight segment where one reaches the whole piece (the set within
    ``r`` of a segment is convex, so reaching every vertex is enough), else a centre line along the
    piece's medial axis, taken from a Voronoi diagram of its densified boundary (scipy) and pruned
    *without losing coverage*: a leaf branch is cut only when the discs it carries fit in the
    ``r`` disc of the node it hangs on. Every dry piece lies at least one swath inside the area, so
    its pass never sprays outside. Passes whose ends nearly meet are flown as one. Small passes
    are flown only while they matter (see ``offset_trails``), so that a small wedge left behind a
    corner does not become a trail of a metre.

Zigzag baseline
    What spraying contractors fly, and Fields2Cover plans: a headland, then straight passes. The
    headland is the first loop of the offset pattern (``w/2`` inside the edge and round every
    obstacle, built by the same code); the passes fill the area shrunk by one swath, the inner edge
    of the headland's swath, ending on that edge so that their ends meet the headland's swath; the
    first and last pass run ``w/2`` inside it, the others one swath apart. The pass direction is the
    one with the fewest passes (a route of S passes turns 2(S − 1) times; the headland's turns do not
    depend on it). Consecutive passes are linked boustrophedon style while the link stays ``w/2``
    inside the field (it may run over the headland); otherwise a new trail starts. Where a pass ends
    against a slanted edge, its round-ended swath leaves a wedge of ``r²·(cot α − (π/2 − α))/2`` dry
    against the headland's swath (α the angle between pass and edge: 1.1 m² at 45 degrees, 13 m² at
    15 degrees); these wedges and the ground that no pass reaches round obstacles get fill passes by
    the rule of the offset centre passes. Without the headland (``headland=False``) the passes run in
    the area shrunk by ``w/2`` and their ends leave the corners against slanted edges dry: on the
    sample farm that covers 0.967 of the coverable area, with the headland 0.9998.

Narrow parts
    What no swath reaches without spraying outside (the area minus its opening by a disc of
    radius ``r``) stays dry, with a warning for every part of at least ``w²``
    (``narrow="skip"``), or gets a centre-line pass (``narrow="centreline"``), accepting that the
    swath sprays past its edges.

Coverage model
    A trail sprays a band ``r`` either side: the trail buffered by ``r`` with round joins and
    round caps, what a boom of width ``w`` sweeps when it turns on the spot at every vertex and
    at both ends. (A real boom switched off at the end of an open pass sprays a flat end; round
    caps flatter open passes by at most ``(1 − π/4)·r²`` per end.)
"""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass
from typing import Iterable, Sequence

import numpy as np
import pyclipper
import shapely
from scipy.spatial import Voronoi, cKDTree
from shapely.geometry import LineString, MultiPolygon, Polygon
from shapely.geometry.base import BaseGeometry

from .errors import InputError
from .geometry import coverable, polygon_parts
from .model import NARROW_MODES, Point, Trail
from .progress import Progress, check_canceled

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


def _check_width(swath_width: float) -> float:
    ok = isinstance(swath_width, int | float) and not isinstance(swath_width, bool)
    if not (ok and math.isfinite(swath_width) and swath_width > 0):
        raise InputError(f"SWATH_WIDTH must be a number greater than 0 m (got {swath_width!r}).")
    return float(swath_width)


def _clean_area(area: BaseGeometry | None) -> list[Polygon]:
    """The polygons of ``area`` (valid, non-empty), largest first."""
    if area is None or area.is_empty:
        return []
    if area.has_z:
        area = shapely.force_2d(area)
    if not area.is_valid:
        area = shapely.make_valid(area)
    parts = [p for p in polygon_parts(area) if p.area > 1e-6]
    return sorted(parts, key=lambda p: -p.area)


def _fmt_area(a: float) -> str:
    return f"{a:,.0f} m²" if a >= 10 else f"{a:,.1f} m²"


def _as_tuple(coords: np.ndarray) -> tuple[Point, ...]:
    return tuple(map(tuple, np.asarray(coords, dtype=float).tolist()))


def _length(coords: np.ndarray) -> float:
    return float(np.hypot(*np.diff(coords, axis=0).T).sum())


def _trail(tid: int, coords: np.ndarray, closed: bool, field_id: int | str, kind: str) -> Trail:
    return Trail(tid, _as_tuple(coords), closed, field_id, kind, length=_length(coords))


def _dedupe(coords: np.ndarray, tol: float = 1e-9) -> np.ndarray:
    """Drop points that repeat the previous one."""
    if len(coords) < 2:
        return coords
    keep = np.ones(len(coords), dtype=bool)
    keep[1:] = np.hypot(*(np.diff(coords, axis=0).T)) > tol
    return coords[keep]


@dataclass(frozen=True)
class _Frame:
    """Integer millimetre frame for Clipper: ``int = round((xy - origin) * scale)``."""

    ox: float
    oy: float
    scale: float = CLIPPER_SCALE

    def to_int(self, coords: np.ndarray) -> list[tuple[int, int]]:
        a = np.rint((np.asarray(coords, dtype=float) - (self.ox, self.oy)) * self.scale).astype(np.int64)
        return [tuple(p) for p in a.tolist()]

    def to_float(self, path: Sequence[Sequence[int]]) -> np.ndarray:
        return np.asarray(path, dtype=float) / self.scale + (self.ox, self.oy)


def _area_paths(parts: Iterable[Polygon], frame: _Frame) -> list[list[tuple[int, int]]]:
    """Clipper paths of polygons: outer rings counter-clockwise, holes clockwise."""
    paths = []
    for p in parts:
        p = shapely.geometry.polygon.orient(p, 1.0)
        for ring in (p.exterior, *p.interiors):
            path = frame.to_int(np.asarray(ring.coords)[:-1])
            if len(path) >= 3:
                paths.append(path)
    return pyclipper.CleanPolygons(paths, 1.0)


def _offset(
    paths,
    delta: float,
    frame: _Frame,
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


def _boolean(subject, clip, op, *, tree: bool = True):
    """Clipper boolean ``subject op clip`` (non-zero fill); a PolyTree, or paths with ``tree=False``."""
    if not subject or (not clip and op == pyclipper.CT_INTERSECTION):
        return None if tree else []
    pc = pyclipper.Pyclipper()
    pc.AddPaths(subject, pyclipper.PT_SUBJECT, True)
    if clip:
        pc.AddPaths(clip, pyclipper.PT_CLIP, True)
    return (pc.Execute2 if tree else pc.Execute)(op, pyclipper.PFT_NONZERO, pyclipper.PFT_NONZERO)


def _components(node) -> list[tuple[list, list[list]]]:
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


def _ring_trail(path, frame: _Frame) -> np.ndarray:
    a = _dedupe(frame.to_float(path))
    return np.vstack([a, a[:1]])


def _paths_geometry(paths, frame: _Frame) -> BaseGeometry | None:
    """Prepared shapely geometry (m) of Clipper paths (non-zero fill)."""
    polys = [
        Polygon(frame.to_float(outer), [frame.to_float(h) for h in holes if len(h) >= 3])
        for outer, holes in _components(_boolean(paths, [], pyclipper.CT_UNION))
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
class _Piece:
    """A piece of ground (m): outer ring and holes as open coordinate arrays, and its area."""

    outer: np.ndarray
    holes: tuple[np.ndarray, ...]
    area: float

    def polygon(self) -> Polygon:
        p = Polygon(self.outer, list(self.holes))
        if p.is_valid:
            return p
        return max(polygon_parts(shapely.make_valid(p)), key=lambda q: q.area, default=Polygon())


def _piece_list(tree, frame: _Frame, min_area: float) -> list[_Piece]:
    s2 = frame.scale**2
    out = []
    for outer, holes in _components(tree):
        a = (abs(pyclipper.Area(outer)) - sum(abs(pyclipper.Area(h)) for h in holes)) / s2
        if a >= min_area and len(outer) >= 3:
            out.append(
                _Piece(frame.to_float(outer), tuple(frame.to_float(h) for h in holes if len(h) >= 3), a)
            )
    return out


@dataclass(frozen=True)
class _Start:
    """What both patterns need first: the area's parts, its Clipper frame and paths."""

    parts: list[Polygon]
    frame: _Frame
    base: list
    total_area: float


def _start(area: BaseGeometry | None, field_id: int | str) -> _Start | TrailResult:
    """Clean the area, or the skipped result when nothing sprayable is left."""
    parts = _clean_area(area)
    base: list = []
    if parts:
        frame = _Frame(
            math.floor(min(p.bounds[0] for p in parts)), math.floor(min(p.bounds[1] for p in parts))
        )
        base = _area_paths(parts, frame)
    if base:
        return _Start(parts, frame, base, float(sum(p.area for p in parts)))
    if not parts:
        msg = f"field {field_id}: obstacles cover the whole field; nothing to spray, field skipped."
    else:
        msg = (
            f"field {field_id}: the sprayable area ({_fmt_area(sum(p.area for p in parts))}) is too small "
            "to spray; field skipped."
        )
    return TrailResult((), (msg,), 0.0, skipped=True)


def _narrow_phrase(field_id: int | str, whole: bool, total: float, pieces: Sequence[_Piece], w: float) -> str:
    n = len(pieces)
    area = sum(p.area for p in pieces)
    what = (
        f"the whole field ({_fmt_area(total)}) is"
        if whole
        else f"{n} part{'s' if n > 1 else ''} of {_fmt_area(area)} {'are' if n > 1 else 'is'}"
    )
    return f"field {field_id}: {what} narrower than one swath ({w:g} m)"


# --------------------------------------------------------------------------------------------
# Centre-line passes
# --------------------------------------------------------------------------------------------


def _covering_segment(v: np.ndarray, ref: np.ndarray, u: np.ndarray, reach: float) -> np.ndarray | None:
    """The shortest segment along direction ``u`` whose ``reach`` band holds every point ``v``
    (centred across them), or None if they are too wide for one."""
    nrm = np.array([-u[1], u[0]])
    t, h = (v - ref) @ u, (v - ref) @ nrm
    if (h.max() - h.min()) / 2.0 > reach - 0.01:
        return None
    hc = (h.max() + h.min()) / 2.0
    s = np.sqrt(np.maximum(reach * reach - (h - hc) ** 2, 0.0))
    a, b = float(np.min(t + s)), float(np.max(t - s))
    lo, hi = min(a, b), max(a, b)
    if hi - lo < 0.1:  # one point reaches it all: a pass of 10 cm
        lo, hi = (lo + hi) / 2 - 0.05, (lo + hi) / 2 + 0.05
    c = ref + hc * nrm
    return np.array([c + lo * u, c + hi * u])


def _straight_passes(pieces: Sequence[_Piece], reach: float) -> list[np.ndarray | None]:
    """For every piece a straight pass whose ``reach`` band covers it, or None where none does.

    The set within ``reach`` of a segment is convex, so a segment that reaches every vertex of the
    outer ring covers the piece. Tried along the principal axis of the piece (area moments,
    vectorised over all pieces), then along the direction of its least width (a hull edge).
    """
    if not pieces:
        return []
    sizes = np.array([len(p.outer) for p in pieces])
    n = len(pieces)
    pid = np.repeat(np.arange(n), sizes)
    last = np.cumsum(sizes) - 1
    first = last - sizes + 1
    v = np.vstack([p.outer for p in pieces])
    ref = v[first]
    v = v - ref[pid]  # piece-local coordinates keep the moments precise
    nxt = np.roll(v, -1, axis=0)
    nxt[last] = v[first]
    x0, y0, x1, y1 = v[:, 0], v[:, 1], nxt[:, 0], nxt[:, 1]
    cr = x0 * y1 - x1 * y0
    area = np.bincount(pid, cr, n) / 2.0
    area = np.where(np.abs(area) > 1e-12, area, 1e-12)
    cx = np.bincount(pid, (x0 + x1) * cr, n) / (6 * area)
    cy = np.bincount(pid, (y0 + y1) * cr, n) / (6 * area)
    sxx = np.bincount(pid, (x0 * x0 + x0 * x1 + x1 * x1) * cr, n) / 12 - area * cx * cx
    syy = np.bincount(pid, (y0 * y0 + y0 * y1 + y1 * y1) * cr, n) / 12 - area * cy * cy
    sxy = np.bincount(pid, (x0 * y1 + 2 * x0 * y0 + 2 * x1 * y1 + x1 * y0) * cr, n) / 24 - area * cx * cy
    sgn = np.sign(area)  # clockwise rings give negative moments
    theta = 0.5 * np.arctan2(2 * sxy * sgn, (sxx - syy) * sgn)
    out: list[np.ndarray | None] = []
    for i in range(n):
        vi = v[first[i] : last[i] + 1]
        c = _covering_segment(vi, np.zeros(2), np.array([math.cos(theta[i]), math.sin(theta[i])]), reach)
        if c is None:
            c = _min_width_segment(vi, reach)
        out.append(None if c is None else c + ref[i])
    return out


def _min_width_segment(v: np.ndarray, reach: float) -> np.ndarray | None:
    hull = shapely.convex_hull(shapely.multipoints(v))
    if hull.geom_type != "Polygon":
        return None
    hv = np.asarray(hull.exterior.coords)
    e = np.diff(hv, axis=0)
    ln = np.hypot(*e.T)
    e = e[ln > 1e-9] / ln[ln > 1e-9, None]
    if not len(e):
        return None
    h = hv[:-1] @ np.column_stack([-e[:, 1], e[:, 0]]).T  # (hull vertices, directions)
    i = int(np.argmin(h.max(axis=0) - h.min(axis=0)))
    return _covering_segment(v, hv[0], e[i], reach)


def _densify_rings(polys: Sequence[Polygon], spacing: float):
    """Boundary samples of every ring: points, ring of each point, first point and size of each
    ring, polygon of each ring."""
    pts, ring_of, ring_start, ring_size, ring_poly = [], [], [], [], []
    n = 0
    for pi, p in enumerate(polys):
        for ring in (p.exterior, *p.interiors):
            c = np.asarray(shapely.segmentize(ring, spacing).coords)[:-1]
            if len(c) < 3:
                continue
            ring_of.append(np.full(len(c), len(ring_size)))
            pts.append(c)
            ring_start.append(n)
            ring_size.append(len(c))
            ring_poly.append(pi)
            n += len(c)
    if not pts:
        return None
    return (
        np.vstack(pts),
        np.concatenate(ring_of),
        np.array(ring_start),
        np.array(ring_size),
        np.array(ring_poly),
    )


def _medial_graph(polys: Sequence[Polygon], spacing: float):
    """Voronoi approximation of the medial axes of ``polys`` (one diagram for all).

    Returns (vertex xy, vertex radius, edges (i, j)), the radius being the distance to the
    nearest boundary sample. A ridge is kept when its two samples are not neighbours on one ring
    (ridges between neighbours run out to the edge) and both its ends lie inside their polygon.
    """
    d = _densify_rings(polys, spacing)
    if d is None or len(d[0]) < 4:
        return None
    pts, ring_of, ring_start, ring_size, ring_poly = d
    origin = pts.mean(axis=0)  # qhull loses precision on large coordinates (eastings of 3e7 m)
    vor = Voronoi(pts - origin)
    rp = vor.ridge_points
    rv = np.asarray(vor.ridge_vertices, dtype=np.int64)
    a, b = rp[:, 0], rp[:, 1]
    gap = np.abs((a - ring_start[ring_of[a]]) - (b - ring_start[ring_of[b]]))
    adjacent = (ring_of[a] == ring_of[b]) & ((gap == 1) | (gap == ring_size[ring_of[a]] - 1))
    poly_a = ring_poly[ring_of[a]]
    ok = (rv >= 0).all(axis=1) & ~adjacent & (poly_a == ring_poly[ring_of[b]])
    rv, a, poly_a = rv[ok], a[ok], poly_a[ok]
    if not len(rv):
        return None
    verts = vor.vertices + origin
    inside = np.zeros(len(rv), dtype=bool)
    for pi, p in enumerate(polys):
        sel = np.nonzero(poly_a == pi)[0]
        if len(sel):
            shapely.prepare(p)
            v0, v1 = verts[rv[sel, 0]], verts[rv[sel, 1]]
            inside[sel] = shapely.contains_xy(p, v0[:, 0], v0[:, 1]) & shapely.contains_xy(
                p, v1[:, 0], v1[:, 1]
            )
    rv, a = rv[inside], a[inside]
    if not len(rv):
        return None
    used, inv = np.unique(rv.ravel(), return_inverse=True)
    edges = inv.reshape(-1, 2)
    xy = verts[used]
    rad = np.empty(len(used))
    rad[edges.ravel()] = np.hypot(*(xy[edges.ravel()] - pts[np.repeat(a, 2)]).T)
    return xy, rad, edges


def _prune(xy: np.ndarray, rad: np.ndarray, edges: np.ndarray, reach: float) -> list[dict[int, float]]:
    """Cut leaf branches whose discs fit in the ``reach`` disc of the node they hang on.

    ``need[v]`` is the radius around ``v`` a kept node must reach for ``v`` and the pruned discs
    hanging on it; a leaf ``u`` on ``p`` goes when ``|up| + need[u] <= reach``, and ``need[p]``
    grows to cover it. A component is never pruned below one edge. Returns the adjacency left.
    """
    adj: list[dict[int, float]] = [dict() for _ in range(len(xy))]
    lens = np.hypot(*(xy[edges[:, 0]] - xy[edges[:, 1]]).T)
    for (i, j), ln in zip(edges.tolist(), lens.tolist()):
        if i != j:
            adj[i][j] = adj[j][i] = ln
    need = rad.copy()
    heap = [(need[v] + next(iter(adj[v].values())), v) for v in range(len(adj)) if len(adj[v]) == 1]
    heapq.heapify(heap)
    while heap:
        _, u = heapq.heappop(heap)
        if len(adj[u]) != 1:
            continue
        ((p, ln),) = adj[u].items()
        if ln + need[u] > reach or len(adj[p]) == 1:
            continue
        del adj[p][u]
        adj[u].clear()
        need[p] = max(need[p], ln + need[u])
        if len(adj[p]) == 1:
            heapq.heappush(heap, (need[p] + next(iter(adj[p].values())), p))
    return adj


def _chains(adj: list[dict[int, float]]) -> list[list[int]]:
    """Maximal chains of a graph: node runs between nodes of degree other than 2, then cycles."""
    deg = [len(a) for a in adj]
    seen: set[tuple[int, int]] = set()
    chains: list[list[int]] = []

    def walk(start: int, nxt: int) -> list[int]:
        chain = [start, nxt]
        seen.add((min(start, nxt), max(start, nxt)))
        prev, cur = start, nxt
        while deg[cur] == 2:
            x, y = adj[cur]
            nn = y if x == prev else x
            e = (min(cur, nn), max(cur, nn))
            if e in seen:
                break
            seen.add(e)
            chain.append(nn)
            prev, cur = cur, nn
        return chain

    for cycles in (False, True):
        for v in range(len(adj)):
            if deg[v] and (deg[v] == 2) == cycles:
                for u in sorted(adj[v]):
                    if (min(u, v), max(u, v)) not in seen:
                        chains.append(walk(v, u))
    return chains


def _link_order(n: int, links: dict[tuple[int, int], tuple[int, int]]) -> list[list[tuple[int, int]]]:
    """Order ``n`` linked polylines into runs of (index, entry end); end 0 is the first point.

    ``links`` maps an end to the end it joins, both ways, and holds no cycle.
    """
    seen: set[int] = set()
    out = []
    for i in range(n):
        if i in seen:
            continue
        c, e, guard = i, 0, 0
        while (c, e) in links and guard <= n:  # back to the free end of the run
            c2, f = links[(c, e)]
            c, e, guard = c2, 1 - f, guard + 1
        run = []
        while c not in seen:
            seen.add(c)
            run.append((c, e))
            if (c, 1 - e) not in links:
                break
            c, e = links[(c, 1 - e)]
        out.append(run)
    return out


def _stitch(lines: Sequence[np.ndarray], run: Sequence[tuple[int, int]]) -> np.ndarray:
    parts: list[np.ndarray] = []
    for c, e in run:
        a = lines[c] if e == 0 else lines[c][::-1]
        if parts and np.hypot(*(a[0] - parts[-1][-1])) < 1e-9:
            a = a[1:]
        parts.append(a)
    return np.vstack(parts)


def _end_dir(a: np.ndarray, end: int, probe: float = 2.0) -> np.ndarray:
    """Unit direction pointing out of polyline ``a`` at ``end`` (0: first point, 1: last),
    measured over about ``probe`` m."""
    seq = a if end == 1 else a[::-1]
    k = len(seq) - 2
    while k > 0 and np.hypot(*(seq[-1] - seq[k])) < probe:
        k -= 1
    d = seq[-1] - seq[k]
    n = float(np.hypot(*d))
    return d / n if n > 0 else np.zeros(2)


class _Links:
    """End-to-end links between polylines, refusing any that would close a cycle."""

    def __init__(self, n: int) -> None:
        self.links: dict[tuple[int, int], tuple[int, int]] = {}
        self.group = list(range(n))

    def _find(self, i: int) -> int:
        while self.group[i] != i:
            self.group[i] = self.group[self.group[i]]
            i = self.group[i]
        return i

    def add(self, a: tuple[int, int], b: tuple[int, int]) -> bool:
        if a in self.links or b in self.links or self._find(a[0]) == self._find(b[0]):
            return False
        self.links[a], self.links[b] = b, a
        self.group[self._find(a[0])] = self._find(b[0])
        return True


def _graph_paths(xy: np.ndarray, adj: list[dict[int, float]]) -> list[np.ndarray]:
    """Split a pruned medial graph into simple paths; at a junction the two straightest branches go on."""
    chains = _chains(adj)
    lines = [xy[c] for c in chains]
    ends: dict[int, list[tuple[int, int]]] = {}
    for ci, ch in enumerate(chains):
        if ch[0] != ch[-1]:
            for e, node in ((0, ch[0]), (1, ch[-1])):
                if len(adj[node]) >= 3:
                    ends.setdefault(node, []).append((ci, e))
    links = _Links(len(chains))
    for node in sorted(ends):
        cs = ends[node]
        dirs = [_end_dir(lines[c], e) for c, e in cs]
        pairs = sorted(
            (float(dirs[x] @ dirs[y]), x, y) for x in range(len(cs)) for y in range(x + 1, len(cs))
        )
        for cos, x, y in pairs:
            if cos > -0.5:  # going on would turn by more than 120 degrees
                break
            links.add(cs[x], cs[y])
    return [_stitch(lines, run) for run in _link_order(len(lines), links.links)]


def _medial_passes(polys: Sequence[Polygon], reach: float, *, simplify: float) -> list[np.ndarray]:
    """Centre lines along the medial axes of ``polys``, pruned as far as ``reach`` discs allow."""
    g = _medial_graph(polys, max(min(reach / 6.0, 1.0), 0.05)) if polys else None
    if g is None:
        return []
    xy, rad, edges = g
    out = []
    for path in _graph_paths(xy, _prune(xy, rad, edges, reach)):
        line = LineString(path)
        if simplify > 0:
            line = line.simplify(simplify, preserve_topology=False)
        c = _dedupe(np.asarray(line.coords))
        if len(c) >= 2:
            out.append(c)
    return out


def _centre_passes(
    pieces: Sequence[_Piece], reach: float, *, simplify: float
) -> list[tuple[np.ndarray, float]]:
    """(pass, dry area it serves) covering thin ``pieces``: straight where one segment reaches the
    whole piece, else along the pruned medial axis (the lines crossing a piece share its area)."""
    straight = _straight_passes(pieces, reach)
    out = [(c, p.area) for c, p in zip(straight, pieces) if c is not None]
    rest = [p for c, p in zip(straight, pieces) if c is None]
    if not rest:
        return out
    polys = [p.polygon() for p in rest]
    lines = _medial_passes(polys, reach, simplify=simplify)
    served = np.zeros(len(lines))
    hit = np.zeros(len(rest), dtype=bool)
    if lines:
        # a piece's area is shared among the lines crossing it, by length
        pi, li = shapely.STRtree([LineString(c) for c in lines]).query(polys, predicate="intersects")
        ln = np.array([_length(c) for c in lines])[li] + 1e-9
        per_piece = np.bincount(pi, ln, len(rest))
        np.add.at(served, li, np.array([rest[i].area for i in pi.tolist()]) * ln / per_piece[pi])
        hit[pi] = True
    out.extend((c, float(sv)) for c, sv in zip(lines, served))
    for i in np.nonzero(~hit)[0].tolist():  # too small for its samples: a pass through its middle
        c = _straight_passes([rest[i]], 1e9)[0]
        if c is not None:
            out.append((c, rest[i].area))
    return out


def _chain_passes(
    passes: list[tuple[np.ndarray, float]],
    *,
    gap: float,
    inside: BaseGeometry | None,
    max_turn_deg: float = 60.0,
) -> list[tuple[np.ndarray, float]]:
    """Join passes end to end where the ends are at most ``gap`` m apart, the link stays in
    ``inside`` and neither end turns by more than ``max_turn_deg``; shortest links first."""
    if len(passes) < 2 or gap <= 0:
        return passes
    lines = [c for c, _ in passes]
    ends = np.array([[c[0], c[-1]] for c in lines]).reshape(-1, 2)
    pairs = cKDTree(ends).query_pairs(gap, output_type="ndarray")
    pairs = pairs[(pairs[:, 0] // 2) != (pairs[:, 1] // 2)] if len(pairs) else pairs
    if not len(pairs):
        return passes
    order = np.argsort(np.hypot(*(ends[pairs[:, 0]] - ends[pairs[:, 1]]).T), kind="stable")
    cos_max = math.cos(math.radians(max_turn_deg))
    cand = []
    for k in order.tolist():
        ea, eb = int(pairs[k, 0]), int(pairs[k, 1])
        a, b = (ea // 2, ea % 2), (eb // 2, eb % 2)
        da, db = _end_dir(lines[a[0]], a[1]), _end_dir(lines[b[0]], b[1])
        link = ends[eb] - ends[ea]
        ln = float(np.hypot(*link))
        if ln > 1e-6:
            if da @ link / ln < cos_max or -(db @ link) / ln < cos_max:
                continue
        elif -(da @ db) < cos_max:
            continue
        cand.append((a, b, LineString([ends[ea], ends[eb]])))
    if inside is not None and cand:
        ok = shapely.covered_by(np.array([c[2] for c in cand], dtype=object), inside)
        cand = [c for c, o in zip(cand, ok) if o]
    links = _Links(len(lines))
    for a, b, _ in cand:
        links.add(a, b)
    return [
        (_dedupe(_stitch(lines, run)), float(sum(passes[c][1] for c, _ in run)))
        for run in _link_order(len(lines), links.links)
    ]


def _inside_parts(c: np.ndarray, geom: BaseGeometry) -> list[np.ndarray]:
    """The pieces of polyline ``c`` inside ``geom`` (a narrow part's pass can graze its edge)."""
    line = LineString(c)
    if geom.covers(line):
        return [c]
    cut = line.intersection(geom)
    return [
        np.asarray(g.coords)
        for g in getattr(cut, "geoms", [cut])
        if g.geom_type == "LineString" and g.length > 0.01
    ]


# --------------------------------------------------------------------------------------------
# The first loop and the fill passes (both patterns)
# --------------------------------------------------------------------------------------------


def _level_loops(comps, frame: _Frame, w: float) -> tuple[list, list, list[np.ndarray]]:
    """(paths flown, summit outers, loop coordinates) of one offset level's components.

    A component without holes whose loop is shorter than ``MIN_LOOP_FRACTION·w`` is a point-like
    summit: no loop; the centre-line stage covers it with the dry ground around it.
    """
    kept, summits, rings = [], [], []
    for outer, holes in comps:
        ring = _ring_trail(outer, frame)
        if not holes and _length(ring) < MIN_LOOP_FRACTION * w:
            summits.append(outer)
            continue
        kept.append(outer)
        kept.extend(holes)
        rings.append(ring)
        rings.extend(_ring_trail(h, frame) for h in holes)
    return kept, summits, rings


@dataclass(frozen=True)
class _FirstLoop:
    """The first closed loop of a field, ``r`` inside its edge and round every obstacle.

    Attributes
    ----------
    inner : Clipper paths of the area shrunk by ``r``: where a swath centre may go without
        spraying outside.
    rings : the loops flown (closed coordinate arrays), each component's outer ring before its holes.
    narrow_parts : what no swath reaches without spraying outside (the area minus its opening).
    summit_dry : the ground round point-like summits that get no loop (for centre passes).
    """

    inner: list
    rings: list[np.ndarray]
    narrow_parts: list[_Piece]
    summit_dry: list[_Piece]


def _first_loop(st: _Start, w: float) -> _FirstLoop:
    """Level 0 of the offset pattern, also the headland of the zigzag pattern."""
    frame, base, r = st.frame, st.base, w / 2.0
    eps = 2.0 * ARC_TOLERANCE
    comps = _components(_offset(base, -r, frame, tree=True))
    inner = [q for outer, holes in comps for q in (outer, *holes)]
    kept, summits, rings = _level_loops(comps, frame, w)
    reached = _offset(kept, r + eps, frame, arc_tolerance=eps)
    reached_all = _offset(inner, r + eps, frame, arc_tolerance=eps) if summits else reached
    narrow_parts = _piece_list(_boolean(base, reached_all, pyclipper.CT_DIFFERENCE), frame, SPECK_AREA)
    summit_dry: list[_Piece] = []
    if summits:
        within = _boolean(base, reached_all, pyclipper.CT_INTERSECTION, tree=False)
        summit_dry = _piece_list(_boolean(within, reached, pyclipper.CT_DIFFERENCE), frame, SPECK_AREA)
    return _FirstLoop(inner, rings, narrow_parts, summit_dry)


def _simplify_tolerance(w: float) -> float:
    """How far (m) a centre line may be simplified: 2 % of a swath, at most 10 cm."""
    return min(0.1, 0.02 * w)


def _fill_passes(
    dry: Sequence[_Piece], w: float, inside: BaseGeometry | None, budget: float
) -> list[np.ndarray]:
    """Centre passes for the dry pieces that matter, largest first.

    Passes whose ends lie within ``CHAIN_GAP_FACTOR·w`` of each other, with a link inside ``inside``
    that turns by under 60 degrees, are flown as one; then every pass serving at least
    ``MIN_PASS_SHARE·w²`` of dry ground is flown, and smaller ones down to half that while more than
    ``budget`` m² would stay dry.
    """
    if not dry:
        return []
    r = w / 2.0
    passes = _centre_passes(dry, r, simplify=_simplify_tolerance(w))
    passes = _chain_passes(passes, gap=CHAIN_GAP_FACTOR * w, inside=inside)
    left = float(sum(p.area for p in dry))
    out = []
    for c, served in sorted(passes, key=lambda cs: -cs[1]):
        if served >= MIN_PASS_SHARE * w * w or (left > budget and served >= MIN_PASS_SHARE * w * w / 2):
            out.append(c)
            left -= served
    return out


# --------------------------------------------------------------------------------------------
# Corner pulling
# --------------------------------------------------------------------------------------------


def _ring_turns(a: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Signed turn at every vertex of the open ring ``a`` (left positive), the unit direction and
    the length of every edge (edge ``i`` runs from vertex ``i`` to ``i + 1``)."""
    e = np.concatenate([a[1:], a[:1]]) - a
    ln = np.hypot(e[:, 0], e[:, 1])
    u = e / np.maximum(ln, 1e-12)[:, None]
    u_in = np.concatenate([u[-1:], u[:-1]])
    phi = np.arctan2(u_in[:, 0] * u[:, 1] - u_in[:, 1] * u[:, 0], (u_in * u).sum(axis=1))
    return phi, u, ln


def _pull_limit(c: np.ndarray, s: np.ndarray, lever: np.ndarray, bend: np.ndarray | float) -> np.ndarray:
    """The largest pull of a corner (``c, s`` = cos, sin of half its turn) whose knee ``lever`` m from
    the corner bends the loop by at most ``bend`` rad: the knee bends by β, tan β = d·c / (lever + d·s)."""
    t = np.tan(np.maximum(bend, 0.0))
    den = c - t * s
    return np.where(den > 1e-9, t * lever / np.maximum(den, 1e-9), np.inf)


def _pulled_ring(
    a: np.ndarray,
    turns: tuple[np.ndarray, np.ndarray, np.ndarray],
    r: float,
    sel: np.ndarray,
    reach: np.ndarray,
) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    """Reference loop ``a`` (open coordinates, its region on the left) with its convex corners pulled.

    A corner ``sel`` (turning by φ >= ``PULL_MIN_TURN_DEG``; ``turns`` is :func:`_ring_turns` of ``a``)
    moves out along its bisector by ``reach`` (see :func:`_pull_ring`), at most
    ``r·(1/cos(φ/2) − 1)``, and two knees on its edges, ``r·tan(φ/2)`` from it, keep the rest of the
    edges where they were. Where an edge is too short for the knees of both its ends, two pulled
    corners are joined straight, and a neighbour that is no corner becomes the knee itself. A knee
    bends the loop by at most ``KNEE_TURN_DEG`` (a neighbour used as knee keeps its own bend below the
    turn threshold); the pull is cut to keep it so.

    Returns (flown ring, source vertex of every flown vertex, True where the flown vertex is the
    corner or the vertex itself rather than a knee), or None when no corner is pulled.
    """
    n = len(a)
    nx, pv = np.arange(1, n + 1) % n, np.arange(-1, n - 1) % n  # next and previous vertex
    phi, u, ln = turns
    u_in = u[pv]
    ph = np.minimum(phi, math.radians(PULL_CAP_TURN_DEG))
    c, s = np.cos(ph / 2.0), np.sin(ph / 2.0)
    d = np.where(sel, np.minimum(reach, r * (1.0 / c - 1.0)), 0.0)
    want = np.where(sel, r * np.tan(ph / 2.0), 0.0)  # knee distance from the corner
    sel_next, sel_prev = sel[nx], sel[pv]
    fits = want + want[nx] <= ln - KNEE_GAP  # edge i holds the knees of both its ends
    fits_in = fits[pv]
    knee, turn = math.radians(KNEE_TURN_DEG), math.radians(TURN_THRESHOLD_DEG)
    budget = np.where(np.abs(phi) <= turn, knee + phi, knee)  # bend allowed at a vertex used as knee
    lean_prev = sel_prev & ~sel & ~fits_in  # the corner before this vertex uses it as knee
    lean_next = sel_next & ~sel & ~fits
    budget = budget * np.where(lean_prev & lean_next, 0.5, 1.0)
    out_knee, in_knee = sel & fits, sel & fits_in
    lim = np.where(out_knee | in_knee, _pull_limit(c, s, want, knee), np.inf)
    lean_out, lean_in = sel & ~fits & ~sel_next, sel & ~fits_in & ~sel_prev
    lim = np.minimum(lim, np.where(lean_out, _pull_limit(c, s, ln, budget[nx]), np.inf))
    lim = np.minimum(lim, np.where(lean_in, _pull_limit(c, s, ln[pv], budget[pv]), np.inf))
    d = np.minimum(d, lim)
    sel = sel & (d > 1e-3)
    if not sel.any():
        return None
    b = _outward_bisectors(u_in, u)
    knee_in, knee_out = a - want[:, None] * u_in, a + want[:, None] * u
    pts = np.stack([knee_in, a + np.where(sel, d, 0.0)[:, None] * b, knee_out], axis=1)
    mask = np.column_stack([sel & fits_in, np.ones(n, dtype=bool), sel & fits])
    src = np.repeat(np.arange(n), mask.sum(axis=1))
    main = np.column_stack([np.zeros(n, dtype=bool), np.ones(n, dtype=bool), np.zeros(n, dtype=bool)])[mask]
    return pts[mask], src, main


def _outward_bisectors(u_in: np.ndarray, u_out: np.ndarray) -> np.ndarray:
    """Unit outward bisector at every vertex turning left from ``u_in`` to ``u_out``."""
    b = u_in - u_out
    return b / np.maximum(np.hypot(b[:, 0], b[:, 1]), 1e-12)[:, None]


def _ray_hits(p: np.ndarray, b: np.ndarray, seg: np.ndarray, length: float) -> np.ndarray:
    """Distance along every ray ``p + t·b`` (unit ``b``, ``0 <= t <= length``) to the first of the
    segments ``seg`` (rows x0, y0, x1, y1) it meets, ``length`` where it meets none."""
    if not len(seg):
        return np.full(len(p), length)
    a0, e = seg[None, :, :2], seg[None, :, 2:] - seg[None, :, :2]
    q = a0 - p[:, None, :]
    bx, by = b[:, None, 0], b[:, None, 1]
    den = bx * e[..., 1] - by * e[..., 0]
    ok = np.abs(den) > 1e-12
    den = np.where(ok, den, 1.0)
    t = (q[..., 0] * e[..., 1] - q[..., 1] * e[..., 0]) / den
    s = (q[..., 0] * by - q[..., 1] * bx) / den
    t = np.where(ok & (s >= 0.0) & (s <= 1.0) & (t >= 0.0) & (t <= length), t, length)
    return t.min(axis=1)


def _pull_ring(a: np.ndarray, frame: _Frame, r: float, edge: np.ndarray) -> np.ndarray | None:
    """Reference loop ``a`` (open coordinates on the millimetre grid) with its corners pulled (see
    :func:`_pulled_ring`), on the grid, or None when no corner is pulled.

    A corner moves out just far enough for its disc to reach ``edge`` (segments x0, y0, x1, y1), the
    inner edge of the swath band of the loops one level out, along its bisector: the tip of that band
    when the corner is the mitred offset of a corner out there, ``r·(1/cos(φ/2) − 1)`` away; less
    where that level's corner was blunter (vertices that merged one level in). A corner whose pull
    would add a turn or turn a corner the other way (checked on the grid, as flown) is left as it is."""
    if len(a) < 3:
        return None
    turns = _ring_turns(a)
    phi, u, _ = turns
    is_corner = phi >= math.radians(PULL_MIN_TURN_DEG)
    corner = np.nonzero(is_corner)[0]
    if not len(corner):
        return None
    cap = r * (1.0 / math.cos(math.radians(PULL_CAP_TURN_DEG) / 2.0) - 1.0)
    reach = np.zeros(len(a))
    hits = _ray_hits(a[corner], _outward_bisectors(u[corner - 1], u[corner]), edge, cap + r)
    reach[corner] = np.maximum(hits - r, 0.0)
    turn = math.radians(TURN_THRESHOLD_DEG)
    was_turn = np.abs(phi) > turn
    sel = is_corner.copy()
    origin = np.array([frame.ox, frame.oy])
    for _ in range(4):
        pulled = _pulled_ring(a, turns, r, sel, reach)
        if pulled is None:
            return None
        pts, src, main = pulled
        flown = np.rint((pts - origin) * frame.scale) / frame.scale + origin  # on the grid, as flown
        step = flown - np.concatenate([flown[-1:], flown[:-1]])
        keep = np.hypot(step[:, 0], step[:, 1]) > 1e-9
        flown, src, main = flown[keep], src[keep], main[keep]
        now = _ring_turns(flown)[0]
        # no new turn, and no corner turning the other way (two corners pulled past a third)
        bad = (np.abs(now) > turn) & ~(main & was_turn[src] & (now * phi[src] > 0))
        bad |= main & is_corner[src] & (now <= 0)
        if not bad.any():
            return flown
        j = np.unique(src[bad])  # the corner itself, or the corners leaning on j
        sel[np.concatenate([j - 1, j, (j + 1) % len(a)])] = False
    return None


def _pull_level(comps, frame: _Frame, r: float, w: float, region: BaseGeometry | None, edge: np.ndarray):
    """Level components ``comps`` (outer path, hole paths) with their loops' corners pulled toward
    ``edge`` (see :func:`_pull_ring`), and the region the pulled loops enclose.

    A component keeps its reference loops where the pulled ones would not be a valid polygon inside
    ``region`` (the region of the loops one level out), or would overlap another component; summits
    (see :func:`_level_loops`) are never pulled.
    """
    out = list(comps)
    polys: list[Polygon | None] = []
    refs: list[Polygon | None] = []
    for ci, (outer, holes) in enumerate(comps):
        rings = [_dedupe(frame.to_float(q)) for q in (outer, *holes)]
        if not holes and _length(np.vstack([rings[0], rings[0][:1]])) < MIN_LOOP_FRACTION * w:
            polys.append(None)
            refs.append(None)
            continue
        ref = Polygon(rings[0], rings[1:])
        refs.append(ref)
        polys.append(ref)
        pulled = [_pull_ring(a, frame, r, edge) for a in rings]
        if all(p is None for p in pulled):
            continue
        fl = [a if p is None else p for a, p in zip(rings, pulled)]
        poly = Polygon(fl[0], fl[1:])
        if poly.is_valid and (region is None or region.covers(poly)):
            out[ci] = tuple(q if p is None else frame.to_int(p) for q, p in zip((outer, *holes), pulled))
            out[ci] = (out[ci][0], list(out[ci][1:]))
            polys[ci] = poly
    live = [i for i, p in enumerate(polys) if p is not None]
    if len(live) > 1 and any(out[i] is not comps[i] for i in live):
        geoms = np.array([polys[i] for i in live], dtype=object)
        pa, pb = shapely.STRtree(geoms).query(geoms, predicate="intersects")
        for x, y in zip(pa.tolist(), pb.tolist()):
            for i in (live[x], live[y]) if x < y else ():
                if out[i] is not comps[i]:  # a pulled component meets another: keep its reference
                    out[i], polys[i] = comps[i], refs[i]
    kept = [p for p in polys if p is not None]
    geom = None
    if kept:
        geom = MultiPolygon(kept) if len(kept) > 1 else kept[0]
        shapely.prepare(geom)
    return out, geom


# --------------------------------------------------------------------------------------------
# Offset trails
# --------------------------------------------------------------------------------------------


def offset_trails(
    area: BaseGeometry | None,
    swath_width: float,
    *,
    narrow: str = "skip",
    pull_corners: bool = True,
    field_id: int | str = 0,
    first_id: int = 0,
    progress: Progress | None = None,
) -> TrailResult:
    """Closed offset loops one swath apart, plus centre-line passes for what they leave dry.

    Parameters
    ----------
    area : the sprayable area of one field in metres (Polygon or MultiPolygon; holes are obstacles).
    swath_width : spray width ``w`` (m).
    narrow : ``"skip"`` leaves parts narrower than a swath unsprayed, with a warning;
        ``"centreline"`` gives them a centre-line pass (the swath then sprays past their edges).
    pull_corners : True (default): the convex corners of every loop but the first are pulled out
        so that their swath reaches the tip of the previous loop's swath (see the module docstring);
        False: plain mitred loops, with a dry wedge behind every corner (for comparison).
    field_id : names the field in trails and warnings.
    first_id : id of the first trail; the next ones count up.
    progress : optional progress and cancel.

    Returns
    -------
    TrailResult
        Loops (closed, ``kind="loop"``, outermost level first, each piece's outer ring before its
        holes), then centre passes (open, ``kind="centre"``). An area with nothing sprayable gives
        ``skipped=True`` and a warning; it never raises for that.

    Notes
    -----
    See the module docstring for the join types and the coverage model. Which dry pieces get a
    pass: pieces under ``SPECK_AREA`` (1 m²) are ignored; passes whose ends lie within
    ``CHAIN_GAP_FACTOR·w`` of each other, with a link that stays half a swath inside the area and
    turns by under 60 degrees, are flown as one; then, largest first, every pass serving at least
    ``MIN_PASS_SHARE·w²`` (10.6 m² at 6.5 m) is flown, and smaller ones down to half that while
    more than ``DRY_SHARE`` (0.5 %) of the coverable area would stay dry. With pulled corners the
    fiboa de_sh and dk fields keep 0.08 % and 0.07 % of their coverable area dry (plain loops:
    0.24 % and 0.29 %, mostly the 2.3 m² wedges behind right-angled corners), with half the centre
    passes (378 and 219 instead of 766 and 431), 1.2 % and 1.5 % more length and no more turns; a
    40 m × 35 m paddy is covered whole (plain loops: 0.987) for 7.6 % more length. Pulling takes about
    two thirds as long again as the plain loops (``bench/bench_trails.py``).
    """
    w = _check_width(swath_width)
    if narrow not in NARROW_MODES:
        raise InputError(f"NARROW_PARTS must be one of {', '.join(NARROW_MODES)} (got {narrow!r}).")
    st = _start(area, field_id)
    if isinstance(st, TrailResult):
        return st
    frame = st.frame
    r = w / 2.0
    eps = 2.0 * ARC_TOLERANCE  # slack between offsets that should coincide (rounding, arcs)
    est_levels = max(1, int(math.sqrt(st.parts[0].area / math.pi) / w) + 1)  # for progress only

    check_canceled(progress)
    first = _first_loop(st, w)
    loops: list[np.ndarray] = list(first.rings)
    dry: list[_Piece] = list(first.summit_dry)
    narrow_parts = first.narrow_parts
    prev = flown = first.inner  # the reference loops of the last level, and the loops flown there
    region = _paths_geometry(first.inner, frame) if pull_corners else None
    if progress is not None:
        progress.set_fraction(min(0.9, 0.9 / est_levels))
    k = 1
    while True:
        check_canceled(progress)
        # R_k: the ground inside the inner edge of the level k-1 swaths, the area shrunk by k
        # swaths when nothing is pulled; loop k runs r inside it.
        ring_k = _offset(flown, -r, frame, join=pyclipper.JT_MITER)
        if not ring_k:
            break
        comps = _components(_offset(prev, -w, frame, tree=True, join=pyclipper.JT_MITER))
        prev = [q for outer, holes in comps for q in (outer, *holes)]
        if pull_corners:
            edge = np.vstack([np.hstack([q, np.roll(q, -1, axis=0)]) for q in map(frame.to_float, ring_k)])
            comps, region = _pull_level(comps, frame, r, w, region, edge)
        flown = [q for outer, holes in comps for q in (outer, *holes)]
        kept, _, rings = _level_loops(comps, frame, w)
        loops.extend(rings)
        # What of R_k no loop-k swath reaches.
        reached = _offset(kept, r + eps, frame, arc_tolerance=eps)
        dry.extend(_piece_list(_boolean(ring_k, reached, pyclipper.CT_DIFFERENCE), frame, SPECK_AREA))
        if progress is not None:
            progress.set_fraction(min(0.9, 0.9 * (k + 1) / est_levels))
        k += 1

    trails = [_trail(first_id + i, c, True, field_id, "loop") for i, c in enumerate(loops)]
    check_canceled(progress)
    budget = DRY_SHARE * (st.total_area - sum(p.area for p in narrow_parts))
    for c in _fill_passes(dry, w, _paths_geometry(first.inner, frame) if dry else None, budget):
        trails.append(_trail(first_id + len(trails), c, False, field_id, "centre"))

    # Narrow parts: what no swath reaches without spraying outside. Corner slivers under w² are not
    # worth a word; a field with nothing else is reported whole.
    warnings: list[str] = []
    whole = not loops and not dry
    if whole:
        targets = narrow_parts or [
            _Piece(
                np.asarray(p.exterior.coords)[:-1],
                tuple(np.asarray(h.coords)[:-1] for h in p.interiors),
                p.area,
            )
            for p in st.parts
        ]
    else:
        targets = [p for p in narrow_parts if p.area >= NARROW_WARN_FACTOR * w * w]
    narrow_area = 0.0
    if targets and narrow == "skip":
        narrow_area = st.total_area if whole else float(sum(p.area for p in targets))
        warnings.append(
            f"{_narrow_phrase(field_id, whole, st.total_area, targets, w)} and left unsprayed; "
            "choose 'spray a centre line' for NARROW_PARTS to spray it, accepting drift beyond the edges."
        )
    elif targets:
        field_geom = MultiPolygon(st.parts).buffer(0) if len(st.parts) > 1 else st.parts[0]
        polys = [p.polygon() for p in targets]
        got = np.zeros(len(targets), dtype=bool)
        for c, _ in _centre_passes(targets, r, simplify=_simplify_tolerance(w)):
            for q in _inside_parts(c, field_geom):
                trails.append(_trail(first_id + len(trails), q, False, field_id, "centre"))
                got |= shapely.intersects(polys, LineString(q))
        narrow_area = float(sum(p.area for p, g in zip(targets, got) if not g))
        warnings.append(
            f"{_narrow_phrase(field_id, whole, st.total_area, targets, w)} and gets a centre-line "
            f"pass; the swath sprays up to {r:g} m past the edges there (drift, overspray)."
            + (f" {_fmt_area(narrow_area)} of it got no pass." if narrow_area > 0 else "")
        )
    if progress is not None:
        progress.set_fraction(1.0)
    return TrailResult(tuple(trails), tuple(warnings), narrow_area, skipped=False)


# --------------------------------------------------------------------------------------------
# Zigzag (boustrophedon) baseline
# --------------------------------------------------------------------------------------------


def _rot(xy: np.ndarray, theta: float) -> np.ndarray:
    """Rotate points by ``-theta``: direction ``theta`` becomes the x axis."""
    c, s = math.cos(theta), math.sin(theta)
    return np.column_stack([xy[:, 0] * c + xy[:, 1] * s, -xy[:, 0] * s + xy[:, 1] * c])


def _unrot(xy: np.ndarray, theta: float) -> np.ndarray:
    c, s = math.cos(theta), math.sin(theta)
    return np.column_stack([xy[:, 0] * c - xy[:, 1] * s, xy[:, 0] * s + xy[:, 1] * c])


def _scan_levels(ymin: float, ymax: float, w: float) -> np.ndarray:
    """Pass positions: the first on the low edge, then one swath apart, and a last one on the high
    edge when the regular ones stop short of it."""
    d = 1e-3  # off the edges themselves, where a pass would only touch the area
    lo, hi = ymin + d, ymax - d
    if hi <= lo:
        return np.array([(ymin + ymax) / 2.0])
    ys = lo + w * np.arange(int(math.floor((hi - lo) / w)) + 1)
    if hi - ys[-1] > 0.05 * w:
        ys = np.append(ys, hi)
    return ys


def _pass_counts(edges: np.ndarray, thetas: np.ndarray, w: float, inset: float = 0.0) -> np.ndarray:
    """Number of pass pieces at every angle of ``thetas``: scanline crossings of the ring edges
    (``edges`` rows x0, y0, x1, y1), halved; the scanlines are those of :func:`_scan_levels` over
    the edges' extent across the passes, less ``inset`` on either side."""
    c, s = np.cos(thetas)[None, :], np.sin(thetas)[None, :]
    y0 = -edges[:, 0:1] * s + edges[:, 1:2] * c
    y1 = -edges[:, 2:3] * s + edges[:, 3:4] * c
    lo, hi = np.minimum(y0, y1), np.maximum(y0, y1)
    ymin, ymax = lo.min(axis=0) + inset, hi.max(axis=0) - inset
    d = 1e-3
    first, last = ymin + d, ymax - d
    thin = last <= first  # a single line through the middle
    first = np.where(thin, (ymin + ymax) / 2.0, first)
    n = np.where(thin, 1, np.floor((last - first) / w).astype(np.int64) + 1)  # lines first + i·w, i < n
    extra = ~thin & (last - (first + (n - 1) * w) > 0.05 * w)  # a last line on the far edge

    def below(y: np.ndarray) -> np.ndarray:  # regular lines strictly below y
        return np.clip(np.ceil((y - first) / w), 0, n)

    cnt = below(hi) - below(lo)
    cnt += extra & (lo <= last) & (last < hi)
    return (cnt.sum(axis=0) // 2).astype(np.int64)


def _boustrophedon(
    region: BaseGeometry,
    theta: float,
    w: float,
    origin: np.ndarray,
    *,
    links: BaseGeometry | None = None,
    inset: float = 0.0,
) -> list[np.ndarray]:
    """Passes at angle ``theta`` clipped to ``region``, linked end to end boustrophedon style.

    The passes lie one swath apart, the first and last ``inset`` inside ``region``'s extent across
    them (see :func:`_scan_levels`). A trail goes on to a pass of the next line when the straight
    link from its end to that pass's end on the same side stays in ``links`` (default ``region``);
    otherwise it ends and the pass starts a new trail.
    """
    geom = shapely.transform(region, lambda xy: _rot(xy - origin, theta))
    minx, miny, maxx, maxy = geom.bounds
    ys = _scan_levels(miny + inset, maxy - inset, w)
    xs0, xs1 = np.full(len(ys), minx - 1.0), np.full(len(ys), maxx + 1.0)
    lines = shapely.linestrings(np.stack([np.column_stack([xs0, ys]), np.column_stack([xs1, ys])], axis=1))
    rows: list[list[tuple[float, float]]] = []
    for g in shapely.intersection(lines, geom):
        segs = []
        for part in getattr(g, "geoms", [g]):
            if part.geom_type == "LineString" and part.length > 1e-3:
                x = np.asarray(part.coords)[:, 0]
                segs.append((float(x.min()), float(x.max())))
        rows.append(sorted(segs))
    link_geom = geom if links is None else shapely.transform(links, lambda xy: _rot(xy - origin, theta))
    slack = link_geom.buffer(1e-5, quad_segs=2)
    shapely.prepare(slack)
    trails: list[list[tuple[float, float]]] = []
    ends: list[tuple[int, int, float]] = []  # open trails: (index, direction of the last pass, x of its end)
    for i, segs in enumerate(rows):
        y = float(ys[i])
        cand = sorted(
            (abs((b if d > 0 else a) - xe), ti, d, xe, si)
            for ti, d, xe in ends
            for si, (a, b) in enumerate(segs)
        )
        ok = []
        if cand:
            y0 = float(ys[i - 1])
            link_lines = [
                LineString([(xe, y0), (segs[si][1] if d > 0 else segs[si][0], y)]) for _, _, d, xe, si in cand
            ]
            ok = shapely.covered_by(np.array(link_lines, dtype=object), slack)
        used_t: set[int] = set()
        used_s: set[int] = set()
        nxt: list[tuple[int, int, float]] = []
        for (_, ti, d, _, si), good in zip(cand, ok):
            if good and ti not in used_t and si not in used_s:
                used_t.add(ti)
                used_s.add(si)
                a, b = segs[si]
                trails[ti] += [(b, y), (a, y)] if d > 0 else [(a, y), (b, y)]
                nxt.append((ti, -d, a if d > 0 else b))
        for si, (a, b) in enumerate(segs):
            if si not in used_s:
                trails.append([(a, y), (b, y)])
                nxt.append((len(trails) - 1, 1, b))
        ends = nxt
    return [_dedupe(_unrot(np.array(t), theta) + origin) for t in trails]


def _zigzag_angle(
    region: BaseGeometry,
    w: float,
    origin: np.ndarray,
    *,
    links: BaseGeometry | None = None,
    inset: float = 0.0,
    shortlist: int = 8,
    progress: Progress | None = None,
) -> float:
    """The pass angle (rad, in [0, π)) with the fewest turns for passes in ``region``.

    A route of S passes turns 2(S − 1) times (two right angles after every pass but the last,
    within a trail or on the way to the next one), so the search minimises the number of pass
    pieces S over every edge direction of the convex hull (a convex area is narrowest across one
    of them) and a sweep in 0.1-degree steps. Among the angles with the fewest passes (the hull
    directions and the middle of every run of the sweep), the ``shortlist`` first get their trails
    built (``links`` and ``inset`` as in :func:`_boustrophedon`); fewer trails win, then a hull
    direction (passes parallel to a field edge leave no dry sawtooth along it), then the shorter
    route, then the smaller angle.
    """
    rows = []
    for p in polygon_parts(region):
        for ring in (p.exterior, *p.interiors):
            c = np.asarray(ring.coords) - origin
            rows.append(np.hstack([c[:-1], c[1:]]))
    edges = np.vstack(rows)
    hull = np.asarray(shapely.convex_hull(region).exterior.coords) - origin
    d = np.diff(hull, axis=0)
    hull_angles = np.unique(np.round(np.mod(np.arctan2(d[:, 1], d[:, 0]), math.pi), 12))
    hull_angles = hull_angles[hull_angles < math.pi - 1e-12]
    sweep = np.radians(np.arange(0.0, 180.0, 0.1))
    h_counts = _pass_counts(edges, hull_angles, w, inset)
    s_counts = _pass_counts(edges, sweep, w, inset)
    fewest = min(int(h_counts.min()), int(s_counts.min()))
    cands = [(float(t), 0) for t, n in zip(hull_angles, h_counts) if n == fewest]
    runs = []
    on = np.concatenate([[False], s_counts == fewest, [False]])
    starts, stops = np.nonzero(on[1:] & ~on[:-1])[0], np.nonzero(~on[1:] & on[:-1])[0]
    if len(starts) > 1 and on[1] and on[-2]:  # a run across 180 degrees wraps round
        starts, stops = starts[1:], np.concatenate([stops[1:-1], [stops[0] + len(sweep)]])
    for a, b in zip(starts.tolist(), stops.tolist()):
        runs.append((-(b - a), float(sweep[((a + b - 1) // 2) % len(sweep)])))
    cands += [(t, 1) for _, t in sorted(runs)]
    best: tuple | None = None
    for i, (t, swept) in enumerate(cands[:shortlist]):
        check_canceled(progress)
        trails = _boustrophedon(region, t, w, origin, links=links, inset=inset)
        key = (len(trails), swept, round(sum(_length(c) for c in trails), 3), t)
        best = key if best is None or key < best else best
        if progress is not None:
            progress.set_fraction(0.1 + 0.7 * (i + 1) / min(shortlist, len(cands)))
    assert best is not None
    return best[3]


def zigzag_trails(
    area: BaseGeometry | None,
    swath_width: float,
    *,
    angle: float | None = None,
    headland: bool = True,
    field_id: int | str = 0,
    first_id: int = 0,
    progress: Progress | None = None,
) -> TrailResult:
    """The zigzag (boustrophedon) baseline: a headland loop, then straight passes one swath apart,
    linked into open trails, as spraying contractors and Fields2Cover fly a field.

    Parameters
    ----------
    area : the sprayable area of one field in metres (holes are obstacles).
    swath_width : spray width ``w`` (m).
    angle : pass direction in degrees, counter-clockwise from the x axis (east) of the local
        frame; None searches the direction with the fewest turns, i.e. the fewest passes (see
        ``_zigzag_angle``).
    headland : True (default): one headland swath round the field edge and every obstacle, and
        the passes in the area inside it; False: passes only, reaching to the field edge.
    field_id, first_id, progress : as in :func:`offset_trails`.

    Returns
    -------
    TrailResult
        With ``headland=True``: the headland loops first (closed, ``kind="loop"``; the first loop
        of :func:`offset_trails`, ``w/2`` inside the edge and round every obstacle, outer ring
        before holes), then the passes (open, ``kind="zigzag"``), then fill passes (open,
        ``kind="centre"``). The passes fill the area shrunk by one swath, the inner edge of the
        headland's swath: they end on it, so their ends meet the headland's swath, and the first
        and last run ``w/2`` inside it. A trail goes on to the next pass while the link between
        the two pass ends stays ``w/2`` inside the field and clear of obstacles (a link runs over
        the headland); otherwise a new trail starts. What stays dry between the headland and the
        pass ends (the wedges at pass ends against a slanted edge, the ground round an obstacle)
        gets fill passes by the rule of offset centre passes (see :func:`offset_trails`: a pass
        is flown if it serves ``MIN_PASS_SHARE·w²``, smaller ones while more than ``DRY_SHARE``
        of the coverable area would stay dry).

        With ``headland=False``: only passes, ``kind="zigzag"``, in the area shrunk by ``w/2``:
        the first pass ``w/2`` from the edge, the last ``w/2`` from the far edge, pass ends
        ``w/2`` from the edge, so the corners between pass ends and a slanted edge stay dry.

        Either way no swath sprays outside the area, and parts narrower than a swath stay dry,
        with a warning as in :func:`offset_trails`.
    """
    w = _check_width(swath_width)
    st = _start(area, field_id)
    if isinstance(st, TrailResult):
        return st
    frame, base, r = st.frame, st.base, w / 2.0
    eps = 2.0 * ARC_TOLERANCE
    check_canceled(progress)
    first = _first_loop(st, w)
    inner = _paths_geometry(first.inner, frame)
    if inner is None or inner.is_empty:
        return TrailResult(
            (),
            (f"{_narrow_phrase(field_id, True, st.total_area, [], w)} and left unsprayed.",),
            st.total_area,
            skipped=False,
        )
    origin = np.array([frame.ox, frame.oy])
    if headland:
        region, inset = _paths_geometry(_offset(base, -w, frame), frame), r
    else:
        region, inset = inner, 0.0
    if progress is not None:
        progress.set_fraction(0.1)
    coords: list[np.ndarray] = []
    if region is not None and not region.is_empty:
        if angle is not None:
            theta = math.radians(float(angle)) % math.pi
        else:
            theta = _zigzag_angle(region, w, origin, links=inner, inset=inset, progress=progress)
        check_canceled(progress)
        passes = _boustrophedon(region, theta, w, origin, links=inner, inset=inset)
        coords = [c for c in passes if len(c) >= 2]
    rings = first.rings if headland else []
    trails = [_trail(first_id + i, c, True, field_id, "loop") for i, c in enumerate(rings)]
    trails += [_trail(first_id + len(trails) + i, c, False, field_id, "zigzag") for i, c in enumerate(coords)]
    if headland:
        # Dry: what lies more than a swath inside the edge (beyond the headland's swath) and out of
        # the passes' reach, with the ground round summits the headland has no loop for.
        check_canceled(progress)
        pass_paths = [frame.to_int(c) for c in coords]
        reach = _offset(pass_paths, r + eps, frame, arc_tolerance=eps, end=pyclipper.ET_OPENROUND)
        core = _offset(base, -(w + eps), frame)
        dry = list(first.summit_dry)
        dry += _piece_list(_boolean(core, reach, pyclipper.CT_DIFFERENCE), frame, SPECK_AREA)
        budget = DRY_SHARE * (st.total_area - sum(p.area for p in first.narrow_parts))
        for c in _fill_passes(dry, w, inner, budget):
            for q in _inside_parts(c, inner):
                trails.append(_trail(first_id + len(trails), q, False, field_id, "centre"))
    big = [p for p in first.narrow_parts if p.area >= NARROW_WARN_FACTOR * w * w]
    warnings = (
        (f"{_narrow_phrase(field_id, False, st.total_area, big, w)} and left unsprayed.",) if big else ()
    )
    if progress is not None:
        progress.set_fraction(1.0)
    return TrailResult(tuple(trails), warnings, float(sum(p.area for p in big)), skipped=False)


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
    c = _dedupe(np.asarray(coords, dtype=float).reshape(-1, 2))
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
    w = _check_width(swath_width)
    parts = _clean_area(area)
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
