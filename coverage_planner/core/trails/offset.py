"""Offset trails (paper Section V): mitred offset loops one swath apart, their corners pulled."""

from __future__ import annotations

import math

import numpy as np
import pyclipper
import shapely
from shapely.geometry import LineString, MultiPolygon, Polygon
from shapely.geometry.base import BaseGeometry

from ..errors import InputError, coded
from ..model import NARROW_MODES
from ..progress import Progress, check_canceled
from .base import (
    ARC_TOLERANCE,
    DRY_SHARE,
    KNEE_GAP,
    KNEE_TURN_DEG,
    MIN_LOOP_FRACTION,
    NARROW_WARN_FACTOR,
    PULL_CAP_TURN_DEG,
    PULL_MIN_TURN_DEG,
    SPECK_AREA,
    TURN_THRESHOLD_DEG,
    ClipperFrame,
    Region,
    TrailResult,
    check_width,
    clip_boolean,
    clip_offset,
    coords_length,
    dedupe_coords,
    field_start,
    fmt_area,
    in_field,
    make_trail,
    narrow_what,
    paths_geometry,
    region_list,
    tree_components,
)
from .centre import centre_passes, inside_parts
from .first_loop import fill_passes, first_loop, level_loops, simplify_tolerance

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


def _pull_ring(a: np.ndarray, frame: ClipperFrame, r: float, edge: np.ndarray) -> np.ndarray | None:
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


def _pull_level(comps, frame: ClipperFrame, r: float, w: float, region: BaseGeometry | None, edge: np.ndarray):
    """Level components ``comps`` (outer path, hole paths) with their loops' corners pulled toward
    ``edge`` (see :func:`_pull_ring`), and the region the pulled loops enclose.

    A component keeps its reference loops where the pulled ones would not be a valid polygon inside
    ``region`` (the region of the loops one level out), or would overlap another component; summits
    (see :func:`level_loops`) are never pulled.
    """
    out = list(comps)
    polys: list[Polygon | None] = []
    refs: list[Polygon | None] = []
    for ci, (outer, holes) in enumerate(comps):
        rings = [dedupe_coords(frame.to_float(q)) for q in (outer, *holes)]
        if not holes and coords_length(np.vstack([rings[0], rings[0][:1]])) < MIN_LOOP_FRACTION * w:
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
    # Long for its docstring; the steps are the first loop, the pulled levels, the centre passes and the narrow-part
    # warnings, in order below.
    w = check_width(swath_width)
    if narrow not in NARROW_MODES:
        raise InputError.coded("NARROW_PARTS", "NARROW_PARTS must be one of {choices} (got {value!r}).",
                               choices=", ".join(NARROW_MODES), value=narrow)
    st = field_start(area, field_id)
    if isinstance(st, TrailResult):
        return st
    frame = st.frame
    r = w / 2.0
    eps = 2.0 * ARC_TOLERANCE  # slack between offsets that should coincide (rounding, arcs)
    est_levels = max(1, int(math.sqrt(st.parts[0].area / math.pi) / w) + 1)  # for progress only

    check_canceled(progress)
    first = first_loop(st, w)
    loops: list[np.ndarray] = list(first.rings)
    dry: list[Region] = list(first.summit_dry)
    narrow_parts = first.narrow_parts
    prev = flown = first.inner  # the reference loops of the last level, and the loops flown there
    region = paths_geometry(first.inner, frame) if pull_corners else None
    if progress is not None:
        progress.set_fraction(min(0.9, 0.9 / est_levels))
    k = 1
    while True:
        check_canceled(progress)
        # R_k: the ground inside the inner edge of the level k-1 swaths, the area shrunk by k
        # swaths when nothing is pulled; loop k runs r inside it.
        ring_k = clip_offset(flown, -r, frame, join=pyclipper.JT_MITER)
        if not ring_k:
            break
        comps = tree_components(clip_offset(prev, -w, frame, tree=True, join=pyclipper.JT_MITER))
        prev = [q for outer, holes in comps for q in (outer, *holes)]
        if pull_corners:
            edge = np.vstack([np.hstack([q, np.roll(q, -1, axis=0)]) for q in map(frame.to_float, ring_k)])
            comps, region = _pull_level(comps, frame, r, w, region, edge)
        flown = [q for outer, holes in comps for q in (outer, *holes)]
        kept, _, rings = level_loops(comps, frame, w)
        loops.extend(rings)
        # What of R_k no loop-k swath reaches.
        reached = clip_offset(kept, r + eps, frame, arc_tolerance=eps)
        dry.extend(region_list(clip_boolean(ring_k, reached, pyclipper.CT_DIFFERENCE), frame, SPECK_AREA))
        if progress is not None:
            progress.set_fraction(min(0.9, 0.9 * (k + 1) / est_levels))
        k += 1

    trails = [make_trail(first_id + i, c, True, field_id, "loop") for i, c in enumerate(loops)]
    check_canceled(progress)
    budget = DRY_SHARE * (st.total_area - sum(p.area for p in narrow_parts))
    for c in fill_passes(dry, w, paths_geometry(first.inner, frame) if dry else None, budget):
        trails.append(make_trail(first_id + len(trails), c, False, field_id, "centre"))

    # Narrow parts: what no swath reaches without spraying outside. Corner slivers under w² are not
    # worth a word; a field with nothing else is reported whole.
    warnings: list[str] = []
    whole = not loops and not dry
    if whole:
        targets = narrow_parts or [
            Region(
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
        warnings.append(in_field(field_id, coded(
            # No parameter named here: the calling algorithm says how to spray it, if it can.
            "NARROW_SKIPPED", "{what} narrower than one swath ({w:g} m) and left unsprayed (only a centre-line pass, "
            "drifting beyond the edges, could spray it).", what=narrow_what(whole, st.total_area, targets), w=w)))
    elif targets:
        field_geom = MultiPolygon(st.parts).buffer(0) if len(st.parts) > 1 else st.parts[0]
        polys = [p.polygon() for p in targets]
        got = np.zeros(len(targets), dtype=bool)
        for c, _ in centre_passes(targets, r, simplify=simplify_tolerance(w)):
            for q in inside_parts(c, field_geom):
                trails.append(make_trail(first_id + len(trails), q, False, field_id, "centre"))
                got |= shapely.intersects(polys, LineString(q))
        narrow_area = float(sum(p.area for p, g in zip(targets, got) if not g))
        what = narrow_what(whole, st.total_area, targets)
        warnings.append(in_field(field_id, coded(
            "NARROW_CENTRE", "{what} narrower than one swath ({w:g} m) and gets a centre-line pass; the swath sprays "
            "up to {r:g} m past the edges there (drift, overspray).", what=what, w=w, r=r) if narrow_area <= 0 else
            coded("NARROW_CENTRE_MISSED", "{what} narrower than one swath ({w:g} m) and gets a centre-line pass; the "
                  "swath sprays up to {r:g} m past the edges there (drift, overspray). {missed} of it got no pass.",
                  what=what, w=w, r=r, missed=fmt_area(narrow_area))))
    if progress is not None:
        progress.set_fraction(1.0)
    return TrailResult(tuple(trails), tuple(warnings), narrow_area, skipped=False)
