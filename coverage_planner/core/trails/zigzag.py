"""The zigzag (boustrophedon) baseline: the headland loop, then straight passes."""

from __future__ import annotations

import math

import numpy as np
import pyclipper
import shapely
from shapely.geometry import LineString
from shapely.geometry.base import BaseGeometry

from ..geometry import polygon_parts
from ..progress import Progress, check_canceled
from . import base as shared
from .centre import inside_parts
from .first_loop import fill_passes, first_loop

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
    return [shared.dedupe_coords(_unrot(np.array(t), theta) + origin) for t in trails]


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
        key = (len(trails), swept, round(sum(shared.coords_length(c) for c in trails), 3), t)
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
) -> shared.TrailResult:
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
    # Long for its docstring; the steps are the headland, the pass direction, the passes and the fill passes.
    w = shared.check_width(swath_width)
    st = shared.field_start(area, field_id)
    if isinstance(st, shared.TrailResult):
        return st
    frame, base, r = st.frame, st.base, w / 2.0
    eps = 2.0 * shared.ARC_TOLERANCE
    check_canceled(progress)
    first = first_loop(st, w)
    inner = shared.paths_geometry(first.inner, frame)
    if inner is None or inner.is_empty:
        return shared.TrailResult(
            (),
            (shared.in_field(field_id, shared.coded(
                "NARROW_LEFT", "{what} narrower than one swath ({w:g} m) and left unsprayed.",
                what=shared.narrow_what(True, st.total_area, []), w=w)),),
            st.total_area,
            skipped=False,
        )
    origin = np.array([frame.ox, frame.oy])
    if headland:
        region, inset = shared.paths_geometry(shared.clip_offset(base, -w, frame), frame), r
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
    trails = [shared.make_trail(first_id + i, c, True, field_id, "loop") for i, c in enumerate(rings)]
    trails += [shared.make_trail(first_id + len(trails) + i, c, False, field_id, "zigzag")
               for i, c in enumerate(coords)]
    if headland:
        # Dry: what lies more than a swath inside the edge (beyond the headland's swath) and out of
        # the passes' reach, with the ground round summits the headland has no loop for.
        check_canceled(progress)
        pass_paths = [frame.to_int(c) for c in coords]
        reach = shared.clip_offset(pass_paths, r + eps, frame, arc_tolerance=eps, end=pyclipper.ET_OPENROUND)
        core = shared.clip_offset(base, -(w + eps), frame)
        dry = list(first.summit_dry)
        dry += shared.region_list(shared.clip_boolean(core, reach, pyclipper.CT_DIFFERENCE), frame, shared.SPECK_AREA)
        budget = shared.DRY_SHARE * (st.total_area - sum(p.area for p in first.narrow_parts))
        for c in fill_passes(dry, w, inner, budget):
            for q in inside_parts(c, inner):
                trails.append(shared.make_trail(first_id + len(trails), q, False, field_id, "centre"))
    big = [p for p in first.narrow_parts if p.area >= shared.NARROW_WARN_FACTOR * w * w]
    warnings = (
        (shared.in_field(field_id, shared.coded(
            "NARROW_LEFT", "{what} narrower than one swath ({w:g} m) and left unsprayed.",
            what=shared.narrow_what(False, st.total_area, big), w=w)),) if big else ()
    )
    if progress is not None:
        progress.set_fraction(1.0)
    return shared.TrailResult(tuple(trails), warnings, float(sum(p.area for p in big)), skipped=False)
