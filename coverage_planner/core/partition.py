"""Partition of the farm into sub-areas, each covered by one battery cycle of the fleet (paper Section IV).

How it works, the paper's deviations and the measured figures: ``docs/partition.md``.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field, replace
from enum import Enum
from typing import Any, Callable, Sequence

import numpy as np
import shapely
from scipy.optimize import linear_sum_assignment
from scipy.spatial import cKDTree
from shapely import affinity
from shapely.geometry import MultiPolygon, Polygon
from shapely.geometry.base import BaseGeometry

from .errors import InfeasibleError, InputError, Text, coded, in_subarea, joined
from .geometry import MIN_PART_AREA, hull_points, min_enclosing_circle, polygon_parts
from .model import LENGTH_TOL, NARROW_MODES, RATIO_TOL, Fleet, Point, Sortie, SubArea, Trail
from .parallel import chunk_cuts
from .progress import Progress, SubProgress, check_canceled

FieldId = Any  # int | str: the FIELDS feature id a field part comes from

#: Squared coefficients of variation below these count as these: the sample grid measures
#: areas to about 1 % and perimeters to about 4 % (see the module docstring), so differences
#: below that are noise the GA must not chase.
AREA_CV2_FLOOR = 0.01**2
PERIMETER_CV2_FLOOR = 0.04**2

#: Elements of one (chromosomes x points x seeds) block when labelling (memory bound).
_LABEL_BLOCK = 4_000_000

#: Upper bound on grid samples per GA run (time bound on very large clusters).
MAX_SAMPLES = 40_000

#: Lloyd iterations applied to the relaxed part of the first population.
_LLOYD_STEPS = 6


def default_radio_margin(comm_radius: float) -> float:
    """The radio margin (m) used when none is given: max(5 % of ``comm_radius``, 10 m)."""
    return max(0.05 * comm_radius, 10.0)


# --------------------------------------------------------------------------- results


@dataclass(frozen=True)
class GaRun:
    """One GA run: which cluster or sub-area it split, into how many, and how it went."""

    label: str
    n: int
    seconds: float
    samples: int
    best: tuple[float, ...]  # best fitness per generation (initial population first)
    mean: tuple[float, ...]  # mean fitness per generation


@dataclass(frozen=True)
class PartitionResult:
    """The sub-areas and, for each, the car stop and sorties that prove it feasible.

    ``subareas[i]``, ``stops[i]`` and ``sorties[i]`` belong together. ``SubArea.trails``
    are the trails the witness sorties fly (offset trails, long ones already split into
    arcs); trail ids run from 1 over the whole farm. ``SubArea.max_radius`` is the farthest
    distance from ``stops[i]`` to the sub-area.
    """

    subareas: tuple[SubArea, ...]
    stops: tuple[Point, ...]
    sorties: tuple[tuple[Sortie, ...], ...]
    n_initial: int  # ceil(A / (K·A_max)), the paper's count
    n_start: int  # sum over clusters of ceil(A_c / (K·A_max)): where the search started
    n_final: int
    clusters: int  # pieces of farm farther apart than 2·radio_radius are in different clusters
    groups: int  # GA runs on groups of at most max_group sub-areas (clusters cut by straight lines)
    radio_radius: float  # comm_radius - margin, m
    area: float  # sprayable area partitioned, m²
    ga_runs: tuple[GaRun, ...]
    timings: dict = field(default_factory=dict, compare=False)
    warnings: tuple[str, ...] = ()
    narrow_area: float = 0.0  # m² the trails leave dry because it is narrower than one swath
    left_out: tuple[BaseGeometry, ...] = ()  # pieces only the NO_FLY areas make infeasible (named in warnings)

    @property
    def fitness_history(self) -> tuple[tuple[float, ...], ...]:
        """Best fitness per generation of every GA run, in run order."""
        return tuple(r.best for r in self.ga_runs)


@dataclass(frozen=True)
class PartitionTools:
    """The trail and sortie functions the feasibility check calls (swappable for research).

    Defaults are the planner's own: :func:`trails.offset_trails`,
    :func:`sorties.split_long_trails` and :func:`sorties.greedy_sorties`.
    """

    offset_trails: Callable[..., Any]
    split_long_trails: Callable[..., tuple[Trail, ...]]
    greedy_sorties: Callable[..., tuple[Sortie, ...] | None]


def default_tools() -> PartitionTools:
    from .sorties import greedy_sorties, split_long_trails
    from .trails import offset_trails

    return PartitionTools(offset_trails, split_long_trails, greedy_sorties)


# --------------------------------------------------------------------------- input


FieldPart = tuple[FieldId, Polygon]


def _field_pieces(
    area: BaseGeometry | Sequence[tuple[FieldId, BaseGeometry]],
) -> tuple[list[FieldPart], list[str]]:
    """Valid, pairwise disjoint polygons with the field each comes from."""
    if isinstance(area, BaseGeometry):
        items: list[tuple[FieldId, BaseGeometry]] = [(i + 1, p) for i, p in enumerate(polygon_parts(area))]
    else:
        items = list(area)
    pieces: list[FieldPart] = []
    for fid, g in items:
        if g is None or g.is_empty:
            continue
        if not g.is_valid:
            g = shapely.make_valid(g)
        for p in polygon_parts(g):
            if p.area > MIN_PART_AREA:
                pieces.append((fid, p))
    notes: list[str] = []
    if len(pieces) < 2:
        return pieces, notes
    # Overlapping fields would be sprayed twice: a point belongs to the first field holding it.
    geoms = [p for _, p in pieces]
    tree = shapely.STRtree(geoms)
    left, right = tree.query(geoms, predicate="intersects")
    earlier: dict[int, list[int]] = {}
    for i, j in zip(left.tolist(), right.tolist()):
        if j < i:
            earlier.setdefault(i, []).append(j)
    out: list[FieldPart] = []
    for i, (fid, p) in enumerate(pieces):
        js = earlier.get(i)
        if js:
            cut = shapely.union_all([geoms[j] for j in js])
            if p.intersection(cut).area > MIN_PART_AREA:
                before = p.area
                rest = p.difference(cut)
                parts = [q for q in polygon_parts(rest) if q.area > MIN_PART_AREA]
                others = sorted({str(pieces[j][0]) for j in js})
                lost = before - sum(q.area for q in parts)
                notes.append(coded("FIELDS_OVERLAP", "field {fid} overlaps field(s) {others} by {lost:,.0f} m²: the "
                                   "overlap is planned once, with the earlier field", fid=fid,
                                   others=", ".join(others), lost=lost))
                out.extend((fid, q) for q in parts)
                continue
        out.append((fid, p))
    return out, notes


def _stops_array(stop_candidates: Any) -> np.ndarray | None:
    if stop_candidates is None:
        return None
    arr = np.asarray(stop_candidates, dtype=float)
    if arr.ndim != 2 or arr.shape[1] != 2:
        raise InputError.coded("STOP_CANDIDATES_SHAPE", "stop_candidates must be an (m, 2) array of x, y in metres "
                               "(got shape {shape}).", shape=arr.shape)
    if len(arr) == 0:
        raise InputError.coded("NO_STOP_CANDIDATES", "The road layer gives no place where the car can park: add "
                               "drivable roads near the fields, or plan without roads (the car may then park "
                               "anywhere).")
    if not np.all(np.isfinite(arr)):
        raise InputError.coded("STOP_CANDIDATES_NAN", "stop_candidates has coordinates that are not finite numbers.")
    return np.unique(arr, axis=0)


# --------------------------------------------------------------------------- clusters


def _clusters(pieces: Sequence[FieldPart], gap: float) -> list[list[int]]:
    """Connected components of 'closer than ``gap``' (pieces farther apart never share a sub-area)."""
    n = len(pieces)
    parent = list(range(n))

    def find(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    if n > 1:
        geoms = [p for _, p in pieces]
        tree = shapely.STRtree(geoms)
        a, b = tree.query(geoms, predicate="dwithin", distance=gap)
        for i, j in zip(a.tolist(), b.tolist()):
            ri, rj = find(i), find(j)
            if ri != rj:
                parent[max(ri, rj)] = min(ri, rj)
    groups: dict[int, list[int]] = {}
    for i in range(n):
        groups.setdefault(find(i), []).append(i)
    return [groups[k] for k in sorted(groups)]


#: Directions tried for a straight cut of a cluster (every 15 degrees).
_CUT_ANGLES = 12


def _split_by_halfplane(pieces: Sequence[FieldPart], half: Polygon) -> tuple[list[FieldPart], list[FieldPart]]:
    """Pieces inside and outside ``half`` (a huge box standing for a half-plane)."""
    inside: list[FieldPart] = []
    outside: list[FieldPart] = []
    for fid, p in pieces:
        if half.contains(p):
            inside.append((fid, p))
        elif not half.intersects(p):
            outside.append((fid, p))
        else:
            inside.extend((fid, q) for q in polygon_parts(p.intersection(half)) if q.area > MIN_PART_AREA)
            outside.extend((fid, q) for q in polygon_parts(p.difference(half)) if q.area > MIN_PART_AREA)
    return inside, outside


def _bisect(pieces: Sequence[FieldPart], n: int, max_group: int) -> list[tuple[list[FieldPart], int]]:
    """Cut a cluster by straight lines into groups of at most ``max_group`` sub-areas.

    A group needing ``n > max_group`` sub-areas is cut in two with areas in the ratio
    ``floor(n/2) : ceil(n/2)`` exactly (so every group keeps the cluster's mean area per
    sub-area), along the direction, of ``_CUT_ANGLES``, that cuts the least length of field
    (a cut through the gaps between fields costs nothing), the mean convex-hull perimeter of
    the halves breaking near-ties (compact halves); then each half recursively.
    """
    if n <= max_group:
        return [(list(pieces), n)]
    from scipy.optimize import brentq
    from shapely.geometry import LineString

    n1 = n // 2
    union = shapely.union_all([p for _, p in pieces])
    total = union.area
    target = total * n1 / n
    c = union.centroid
    best: tuple[float, float, float] | None = None
    for k in range(_CUT_ANGLES):
        theta = math.pi * k / _CUT_ANGLES
        rot = affinity.rotate(union, -theta, origin=c, use_radians=True)
        x0, y0, x1, y1 = rot.bounds

        def excess(x: float, rot: BaseGeometry = rot, box0: tuple = (x0, y0, y1)) -> float:
            bx, by0, by1 = box0
            return float(shapely.clip_by_rect(rot, bx - 1.0, by0 - 1.0, x, by1 + 1.0).area) - target

        x = brentq(excess, x0, x1, xtol=1e-7 * max(1.0, x1 - x0), maxiter=200)
        cut = rot.intersection(LineString([(x, y0 - 1.0), (x, y1 + 1.0)])).length
        left = shapely.clip_by_rect(rot, x0 - 1.0, y0 - 1.0, x, y1 + 1.0)
        right = shapely.clip_by_rect(rot, x, y0 - 1.0, x1 + 1.0, y1 + 1.0)
        hull = (left.convex_hull.length + right.convex_hull.length) / 2.0
        score = cut + 0.5 * hull
        if best is None or score < best[0] - 1e-9:
            best = (score, theta, x)
    assert best is not None
    _, theta, x = best
    rot = affinity.rotate(union, -theta, origin=c, use_radians=True)
    x0, y0, x1, y1 = rot.bounds
    pad = 10.0 * max(x1 - x0, y1 - y0) + 10.0
    half = affinity.rotate(shapely.box(x0 - pad, y0 - pad, x, y1 + pad), theta, origin=c, use_radians=True)
    a, b = _split_by_halfplane(pieces, half)
    return _bisect(a, n1, max_group) + _bisect(b, n - n1, max_group)


# --------------------------------------------------------------------------- sample grid


@dataclass(frozen=True)
class _Samples:
    origin: np.ndarray  # (2,) world coordinates of the local origin
    xy: np.ndarray  # (M, 2) sample points (centred)
    w: np.ndarray  # (M,) m² each
    bxy: np.ndarray  # (B, 2) boundary piece midpoints (centred)
    bw: np.ndarray  # (B,) m each
    pa: np.ndarray  # (P,) neighbour pairs: first sample
    pb: np.ndarray  # (P,) second sample
    pw: np.ndarray  # (P,) m of boundary one label change stands for
    area: float
    h: float
    geom: BaseGeometry  # the pieces, centred and prepared (inside tests)
    tree: cKDTree  # over xy (snapping seeds into the farm)

    points: np.ndarray  # xy then bxy, float32 (what the labelling reads)
    points64: np.ndarray  # the same in float64


def _grid_spacing(area: float, perimeter: float, target: int, cap: int) -> float:
    # About area/h² interior cells plus perimeter/h boundary cells: solve for the target, then the cap.
    def count(h: float) -> float:
        return area / h**2 + perimeter / h

    h = math.sqrt(area / max(target, 1))
    while count(h) > max(target, 1) * 1.5:
        h *= 1.1
    while count(h) > cap:
        h *= 1.1
    return h


def _build_samples(pieces: Sequence[FieldPart], n: int, samples_per_subarea: int) -> _Samples:
    # Long because the sample grid, its weights and its spatial index are built together in one pass.
    geoms = [p for _, p in pieces]
    area = float(sum(p.area for p in geoms))
    perimeter = float(sum(p.length for p in geoms))
    h = _grid_spacing(area, perimeter, n * samples_per_subarea, MAX_SAMPLES)
    minx, miny, maxx, maxy = shapely.total_bounds(np.array(geoms, dtype=object))
    origin = np.array([(minx + maxx) / 2.0, (miny + maxy) / 2.0])
    nx = max(1, int(math.ceil((maxx - minx) / h)))
    ny = max(1, int(math.ceil((maxy - miny) / h)))
    cell_ids: list[np.ndarray] = []
    wts: list[np.ndarray] = []
    cxs: list[np.ndarray] = []
    cys: list[np.ndarray] = []
    bxy: list[np.ndarray] = []
    bw: list[np.ndarray] = []
    for p in geoms:
        px0, py0, px1, py1 = p.bounds
        i0 = max(0, int(math.floor((px0 - minx) / h)))
        i1 = min(nx - 1, int(math.floor((px1 - minx) / h)))
        j0 = max(0, int(math.floor((py0 - miny) / h)))
        j1 = min(ny - 1, int(math.floor((py1 - miny) / h)))
        ii, jj = np.meshgrid(np.arange(i0, i1 + 1), np.arange(j0, j1 + 1), indexing="ij")
        ii, jj = ii.ravel(), jj.ravel()
        x0 = minx + ii * h
        y0 = miny + jj * h
        boxes = shapely.box(x0, y0, x0 + h, y0 + h)
        shapely.prepare(p)
        touch = shapely.intersects(p, boxes)
        inside = touch & shapely.contains(p, boxes)
        edge = touch & ~inside
        ids_in = ii[inside] * ny + jj[inside]
        cell_ids.append(ids_in)
        wts.append(np.full(len(ids_in), h * h))
        cxs.append(x0[inside] + h / 2.0)
        cys.append(y0[inside] + h / 2.0)
        if edge.any():
            parts = shapely.intersection(boxes[edge], p)
            a = shapely.area(parts)
            c = shapely.get_coordinates(shapely.centroid(parts))
            keep = a > 0
            if len(c) == len(a):
                cell_ids.append((ii[edge] * ny + jj[edge])[keep])
                wts.append(a[keep])
                cxs.append(c[keep, 0])
                cys.append(c[keep, 1])
        for ring in [p.exterior, *p.interiors]:
            xy = shapely.get_coordinates(shapely.segmentize(ring, h / 2.0))
            if len(xy) < 2:
                continue
            seg = np.hypot(*(xy[1:] - xy[:-1]).T)
            bxy.append((xy[1:] + xy[:-1]) / 2.0)
            bw.append(seg)
    ids = np.concatenate(cell_ids)
    w_all = np.concatenate(wts)
    uniq, inv = np.unique(ids, return_inverse=True)
    w = np.bincount(inv, weights=w_all)
    cx = np.bincount(inv, weights=w_all * np.concatenate(cxs)) / w
    cy = np.bincount(inv, weights=w_all * np.concatenate(cys)) / w
    xy = np.column_stack([cx, cy]) - origin
    # 8-neighbour pairs of occupied cells (each pair once).
    index = -np.ones(nx * ny, dtype=np.int64)
    index[uniq] = np.arange(len(uniq))
    gi, gj = uniq // ny, uniq % ny
    pa: list[np.ndarray] = []
    pb: list[np.ndarray] = []
    pw: list[np.ndarray] = []
    for di, dj, step in ((1, 0, h), (0, 1, h), (1, 1, h / math.sqrt(2.0)), (1, -1, h / math.sqrt(2.0))):
        ni, nj = gi + di, gj + dj
        ok = (ni < nx) & (nj >= 0) & (nj < ny)
        other = np.full(len(uniq), -1, dtype=np.int64)
        other[ok] = index[ni[ok] * ny + nj[ok]]
        has = other >= 0
        pa.append(np.nonzero(has)[0])
        pb.append(other[has])
        pw.append(np.full(int(has.sum()), math.pi / 8.0 * step))
    union = shapely.union_all(geoms)
    geom = shapely.transform(union, lambda c: c - origin)
    all_pts = np.vstack([xy, np.vstack(bxy) - origin])
    shapely.prepare(geom)
    return _Samples(
        origin=origin,
        xy=xy,
        w=w,
        bxy=np.vstack(bxy) - origin,
        bw=np.concatenate(bw),
        pa=np.concatenate(pa),
        pb=np.concatenate(pb),
        pw=np.concatenate(pw),
        area=area,
        h=h,
        geom=geom,
        tree=cKDTree(xy),
        points=all_pts.astype(np.float32),
        points64=all_pts,
    )


# --------------------------------------------------------------------------- fitness


def _labels(points: np.ndarray, seeds: np.ndarray) -> np.ndarray:
    """Index of the nearest seed for every chromosome and point: (c, Q) from (Q, 2) and (c, n, 2).

    argmin over seeds of ``|s|² - 2 p·s`` (``|p|²`` is the same for every seed), in float32:
    coordinates are centred on the cluster, so the rounding moves a bisector by well under
    a millimetre.
    """
    s = seeds.astype(np.float32)
    p = points.astype(np.float32, copy=False)
    score = np.matmul(s, -2.0 * p.T)
    score += np.einsum("cnd,cnd->cn", s, s)[:, :, None]
    return np.argmin(score, axis=1)


def _cell_stats(
    smp: _Samples, pop: np.ndarray, progress: Progress | None
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Estimated area, perimeter and radius of every cell of every chromosome, (N, n) each.

    The radius is the farthest sample (grid or boundary) of the cell from the cell's area
    centroid: between the radius of the cell's smallest enclosing circle minus about one grid
    spacing (samples are cell centroids and boundary midpoints, not corners) and twice it.
    """
    n_pop, n = pop.shape[:2]
    pts = smp.points
    n_smp = len(smp.xy)
    chunk = max(1, _LABEL_BLOCK // max(1, len(pts) * n))
    areas = np.empty((n_pop, n))
    perims = np.empty((n_pop, n))
    radii = np.empty((n_pop, n))
    px, py = smp.points64[:, 0], smp.points64[:, 1]
    for c0 in range(0, n_pop, chunk):
        check_canceled(progress)
        c1 = min(n_pop, c0 + chunk)
        c = c1 - c0
        lab = _labels(pts, pop[c0:c1])
        lab += (np.arange(c) * n)[:, None]
        ls, lb = lab[:, :n_smp], lab[:, n_smp:]
        size = c * n
        w = np.tile(smp.w, c)
        flat = ls.ravel()
        area = np.bincount(flat, weights=w, minlength=size)
        safe = np.where(area > 0, area, 1.0)
        cx = np.bincount(flat, weights=w * np.tile(px[:n_smp], c), minlength=size) / safe
        cy = np.bincount(flat, weights=w * np.tile(py[:n_smp], c), minlength=size) / safe
        areas[c0:c1] = area.reshape(c, -1)
        per = np.bincount(lb.ravel(), weights=np.tile(smp.bw, c), minlength=size)
        la, lbb = ls[:, smp.pa], ls[:, smp.pb]
        r, k = np.nonzero(la != lbb)
        if len(r):
            wk = smp.pw[k]
            per += np.bincount(la[r, k], weights=wk, minlength=size)
            per += np.bincount(lbb[r, k], weights=wk, minlength=size)
        perims[c0:c1] = per.reshape(c, -1)
        d2 = (px[None, :] - cx[lab]) ** 2 + (py[None, :] - cy[lab]) ** 2
        far = np.zeros(size)
        np.maximum.at(far, lab.ravel(), d2.ravel())
        radii[c0:c1] = np.sqrt(far).reshape(c, -1)
    return areas, perims, radii


_ARRAYS = ("origin", "xy", "w", "bxy", "bw", "pa", "pb", "pw", "points", "points64")


@dataclass(frozen=True)
class _SamplesFile:
    """A GA run's samples written once to a file (in /dev/shm where there is one), so that each
    generation's tasks carry its path and not the arrays (half a megabyte on the sample farm, sent
    twice a generation, had cost the workers more than they saved)."""

    path: str
    area: float
    h: float

    @staticmethod
    def write(smp: _Samples) -> _SamplesFile:
        import os
        import tempfile
        import weakref

        where = "/dev/shm" if os.path.isdir("/dev/shm") and os.access("/dev/shm", os.W_OK) else None
        _remove_orphans(where or tempfile.gettempdir())
        fd, path = tempfile.mkstemp(prefix=f"{_PREFIX}{os.getpid()}_", suffix=".npz", dir=where)
        with os.fdopen(fd, "wb") as f:
            np.savez(f, **{k: getattr(smp, k) for k in _ARRAYS})
        weakref.finalize(smp, _remove, path)  # gone with the GA run's samples (or at exit)
        return _SamplesFile(path, float(smp.area), float(smp.h))

    def read(self) -> _Samples:
        got = _READ.get(self.path)
        if got is None:
            with np.load(self.path) as z:
                arrays = {k: z[k] for k in _ARRAYS}
            got = _Samples(area=self.area, h=self.h, geom=None, tree=None, **arrays)
            _READ.clear()  # one GA run at a time per worker
            _READ[self.path] = got
        return got


_READ: dict[str, _Samples] = {}  # a worker's samples of the GA run it evaluates
_WRITTEN: dict[int, tuple[_Samples, _SamplesFile]] = {}  # this process's: id(samples) -> file


_PREFIX = "coverage_planner_samples_"


def _remove_orphans(folder: str) -> None:
    """Removes sample files a killed plan left (its process is gone): /dev/shm is memory. POSIX only
    (on Windows os.kill would end the process it asks about)."""
    import os

    if os.name != "posix":
        return
    try:
        names = os.listdir(folder)
    except OSError:
        return
    for name in names:
        if not name.startswith(_PREFIX):
            continue
        pid = name[len(_PREFIX):].split("_", 1)[0]
        if not pid.isdigit():
            continue
        try:
            os.kill(int(pid), 0)
        except ProcessLookupError:
            _remove(os.path.join(folder, name))
        except OSError:
            pass


def _remove(path: str) -> None:
    import os

    try:
        os.remove(path)
    except OSError:
        pass


def _samples_file(smp: _Samples) -> _SamplesFile:
    got = _WRITTEN.get(id(smp))
    if got is None or got[0] is not smp:
        _WRITTEN.clear()
        got = (smp, _SamplesFile.write(smp))
        _WRITTEN[id(smp)] = got
    return got[1]


def _cell_stats_task(task: tuple[_Samples | _SamplesFile, np.ndarray]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """:func:`_cell_stats` of a slice of the population in a worker (top-level: workers import it)."""
    smp, pop = task
    if isinstance(smp, _SamplesFile):
        smp = smp.read()
    return _cell_stats(smp, pop, None)


def _population_stats(
    smp: _Samples, pop: np.ndarray, progress: Progress | None, workers: Any
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """:func:`_cell_stats` of the whole population, in slices on ``workers`` (an open
    :class:`parallel.WorkerPool`) when it has more than one. Each chromosome's figures depend
    on its own seeds only (nothing is summed across rows), so the slices give the same bits."""
    parts = workers.size if workers is not None else 1
    if parts <= 1 or len(pop) < 2 * parts:
        return _cell_stats(smp, pop, progress)
    shared = _samples_file(smp)  # what the figures read (the prepared geometry stays here)
    got = workers.map(_cell_stats_task, [(shared, pop[a:b]) for a, b in chunk_cuts(len(pop), parts)], progress)
    return tuple(np.concatenate([g[k] for g in got]) for k in range(3))  # type: ignore[return-value]


def partition_fitness(
    areas: np.ndarray, perimeters: np.ndarray, weights: Sequence[float] = (1.0, 1.0, 1.0)
) -> np.ndarray:
    """Equation (1) of the paper, scaled as the module docstring says, for rows of sub-areas.

    Parameters
    ----------
    areas, perimeters : (N, n) arrays, one row per partition.
    weights : (w1, w2, w3).

    Returns
    -------
    (N,) fitness, larger is better.
    """
    areas = np.atleast_2d(np.asarray(areas, dtype=float))
    perimeters = np.atleast_2d(np.asarray(perimeters, dtype=float))
    w1, w2, w3 = (float(x) for x in weights)
    mu_a = areas.mean(axis=1)
    mu_c = perimeters.mean(axis=1)
    safe_a = np.where(mu_a > 0, mu_a, 1.0)
    safe_c = np.where(mu_c > 0, mu_c, 1.0)
    cv2a = np.maximum(areas.var(axis=1) / safe_a**2, AREA_CV2_FLOOR)
    cv2c = np.maximum(perimeters.var(axis=1) / safe_c**2, PERIMETER_CV2_FLOOR)
    c0 = 2.0 * np.sqrt(math.pi * mu_a)
    cmax = perimeters.max(axis=1)
    t3 = np.where(cmax > 0, c0 / np.where(cmax > 0, cmax, 1.0), 0.0)
    return w1 / cv2a + w2 / cv2c + w3 * t3


def constraint_violation(
    areas: np.ndarray, radii: np.ndarray, *, area_cap: float, radius_cap: float
) -> np.ndarray:
    """Sum over the cells of each row of the relative excess over the area and radius caps.

    ``sum_j max(0, A_j / area_cap - 1) + max(0, r_j / radius_cap - 1)``; 0 when every cell
    is within both. The GA divides equation (1) by ``1 + penalty · violation``.
    """
    areas = np.atleast_2d(np.asarray(areas, dtype=float))
    radii = np.atleast_2d(np.asarray(radii, dtype=float))
    over_a = np.maximum(areas / area_cap - 1.0, 0.0).sum(axis=1)
    over_r = np.maximum(radii / radius_cap - 1.0, 0.0).sum(axis=1)
    return over_a + over_r


# --------------------------------------------------------------------------- GA


@dataclass(frozen=True)
class _GaOptions:
    population: int
    iterations: int
    weights: tuple[float, float, float]
    elite_fraction: float
    mutation_rate: float
    crossover_rate: float
    mutation_scale: float
    cvt_fraction: float
    samples_per_subarea: int
    penalty: float
    area_cap: float
    radius_cap: float
    tournament: int = 3


def _snap_inside(smp: _Samples, genes: np.ndarray) -> np.ndarray:
    """Genes outside the farm move to the nearest sample point. genes: (..., 2)."""
    flat = genes.reshape(-1, 2)
    inside = shapely.contains_xy(smp.geom, flat[:, 0], flat[:, 1])
    if not inside.all():
        bad = ~inside
        _, j = smp.tree.query(flat[bad])
        flat = flat.copy()
        flat[bad] = smp.xy[j]
    return flat.reshape(genes.shape)


def _lloyd(smp: _Samples, pop: np.ndarray, steps: int) -> np.ndarray:
    """Weighted Lloyd relaxation of whole chromosomes (centroidal Voronoi seeds)."""
    n_pop, n = pop.shape[:2]
    for _ in range(steps):
        lab = _labels(smp.xy, pop)
        off = (np.arange(n_pop) * n)[:, None]
        idx = (lab + off).ravel()
        w = np.bincount(idx, weights=np.tile(smp.w, n_pop), minlength=n_pop * n)
        sx = np.bincount(idx, weights=np.tile(smp.w * smp.xy[:, 0], n_pop), minlength=n_pop * n)
        sy = np.bincount(idx, weights=np.tile(smp.w * smp.xy[:, 1], n_pop), minlength=n_pop * n)
        ok = w > 0
        new = pop.reshape(-1, 2).copy()
        new[ok, 0] = sx[ok] / w[ok]
        new[ok, 1] = sy[ok] / w[ok]
        pop = _snap_inside(smp, new.reshape(n_pop, n, 2))
    return pop


def _run_ga(
    smp: _Samples, n: int, opts: _GaOptions, rng: np.random.Generator, progress: Progress | None,
    workers: Any = None,
) -> tuple[np.ndarray, list[float], list[float]]:
    """The GA of paper Section IV. Returns the best seeds (centred) and fitness history.

    ``workers`` (an open :class:`parallel.WorkerPool`, or None) evaluates each generation's
    chromosomes in slices; the random choices stay here, so the run is the same without it.
    """
    n_pop = opts.population
    p = smp.w / smp.w.sum()
    pop = np.empty((n_pop, n, 2))
    for i in range(n_pop):
        idx = rng.choice(len(smp.xy), size=n, replace=len(smp.xy) < n, p=p)
        pop[i] = smp.xy[idx]
    n_cvt = int(round(opts.cvt_fraction * n_pop))
    if n_cvt:
        pop[:n_cvt] = _lloyd(smp, pop[:n_cvt], _LLOYD_STEPS)
    n_elite = min(n_pop, max(1, int(round(opts.elite_fraction * n_pop))))
    sigma0 = opts.mutation_scale * math.sqrt(smp.area / n)
    best_hist: list[float] = []
    mean_hist: list[float] = []
    fit = np.zeros(n_pop)
    for gen in range(opts.iterations + 1):
        check_canceled(progress)
        areas, perims, radii = _population_stats(smp, pop, progress, workers)
        fit = partition_fitness(areas, perims, opts.weights)
        if opts.penalty > 0:
            viol = constraint_violation(areas, radii, area_cap=opts.area_cap, radius_cap=opts.radius_cap)
            fit = fit / (1.0 + opts.penalty * viol)
        best_hist.append(float(fit.max()))
        mean_hist.append(float(fit.mean()))
        if progress is not None:
            progress.set_fraction((gen + 1) / (opts.iterations + 1))
        if gen == opts.iterations:
            break
        order = np.argsort(-fit, kind="stable")
        elites = pop[order[:n_elite]]
        n_child = n_pop - n_elite
        if n_child <= 0:
            pop = elites
            continue
        # Tournament selection of two parents per child.
        cand = rng.integers(0, n_pop, size=(n_child, 2, opts.tournament))
        winners = np.take_along_axis(cand, np.argmax(fit[cand], axis=2)[..., None], axis=2)[..., 0]
        children = pop[winners[:, 0]].copy()
        do_cross = rng.random(n_child) < opts.crossover_rate
        masks = rng.random((n_child, n)) < 0.5
        for c in np.nonzero(do_cross)[0]:
            a = children[c]
            b = pop[winners[c, 1]]
            cost = ((a[:, None, :] - b[None, :, :]) ** 2).sum(axis=2)
            _, col = linear_sum_assignment(cost)
            children[c] = np.where(masks[c][:, None], a, b[col])
        sigma = sigma0 * (1.0 - 0.75 * gen / max(1, opts.iterations))
        mut = rng.random((n_child, n)) < opts.mutation_rate
        children = children + mut[..., None] * rng.normal(0.0, sigma, size=(n_child, n, 2))
        children = _snap_inside(smp, children)
        pop = np.concatenate([elites, children])
    best = pop[int(np.argmax(fit))]
    return best, best_hist, mean_hist


# --------------------------------------------------------------------------- exact clip


def _exact_partition(pieces: Sequence[FieldPart], seeds: np.ndarray) -> list[list[tuple[int, Polygon]]]:
    """Voronoi cells of ``seeds`` (world) clipped to the pieces: per cell, (piece index, polygon) list."""
    seeds = np.unique(seeds, axis=0)
    geoms = [p for _, p in pieces]
    if len(seeds) < 2:
        return [[(k, g) for k, g in enumerate(geoms)]]
    minx, miny, maxx, maxy = shapely.total_bounds(np.array(geoms, dtype=object))
    lo = np.minimum([minx, miny], seeds.min(axis=0))
    hi = np.maximum([maxx, maxy], seeds.max(axis=0))
    pad = float(max(hi - lo)) + 1.0
    env = shapely.box(lo[0] - pad, lo[1] - pad, hi[0] + pad, hi[1] + pad)
    vor = shapely.voronoi_polygons(shapely.multipoints(seeds), extend_to=env)
    cells = [c for c in vor.geoms if not c.is_empty]
    ctree = shapely.STRtree(cells)
    pts = shapely.points(seeds)
    si, ci = ctree.query(pts, predicate="intersects")
    cell_of: dict[int, int] = {}
    for s, c in zip(si.tolist(), ci.tolist()):
        cell_of.setdefault(s, c)  # a seed on no boundary lies in exactly one cell
    ptree = shapely.STRtree(geoms)
    out: list[list[tuple[int, Polygon]]] = []
    for s in range(len(seeds)):
        if s not in cell_of:
            continue
        cell = cells[cell_of[s]]
        got: list[tuple[int, Polygon]] = []
        for k in ptree.query(cell, predicate="intersects").tolist():
            g = geoms[k]
            inter = g if cell.contains(g) else g.intersection(cell)
            for q in polygon_parts(inter):
                if q.area > MIN_PART_AREA:
                    got.append((k, q))
        if got:
            out.append(got)
    return out


def _tidy_cuts(
    cells: list[list[tuple[int, Polygon]]],
    piece_areas: Sequence[float],
    swath_width: float,
    area_cap: float,
    snap_fraction: float,
) -> list[list[tuple[int, Polygon]]]:
    """Give small fragments of a cut field to the neighbouring fragment of the same field.

    A Voronoi edge that grazes a field leaves a shard narrower than one swath (offset trails
    would leave it dry) or a small corner (a few short loops and their turns). A fragment
    joins the fragment of the same field it shares the longest border with when it is
    narrower than a swath everywhere, smaller than ``4·w²``, or (``snap_fraction``) smaller
    than that share of its field, and, except for shards, when the receiving sub-area stays
    within ``area_cap`` and no larger than the largest sub-area was.
    """
    min_area = 4.0 * swath_width**2
    by_piece: dict[int, list[tuple[int, int]]] = {}
    for ci, cell in enumerate(cells):
        for fi, (k, _) in enumerate(cell):
            by_piece.setdefault(k, []).append((ci, fi))
    geoms = {(ci, fi): g for ci, cell in enumerate(cells) for fi, (_, g) in enumerate(cell)}
    cell_area = [sum(g.area for _, g in cell) for cell in cells]
    # Snapping may not make the largest sub-area larger: the GA's balance is kept.
    area_cap = min(area_cap, max(cell_area, default=0.0))
    gone: set[tuple[int, int]] = set()
    for k, frags in by_piece.items():
        if len(frags) < 2:
            continue
        for key in sorted(frags, key=lambda f: geoms[f].area):
            if key in gone:
                continue
            g = geoms[key]
            shard = g.area < min_area or g.buffer(-swath_width / 2.0).is_empty
            if not (shard or g.area < snap_fraction * piece_areas[k]):
                continue
            options = []
            for other in frags:
                if other == key or other in gone or other[0] == key[0]:
                    continue
                shared = g.boundary.intersection(geoms[other].boundary).length
                if shared > 1e-9 and (shard or cell_area[other[0]] + g.area <= area_cap):
                    options.append((shared, other))
            for _, best in sorted(options, key=lambda t: -t[0]):
                parts = polygon_parts(shapely.union_all([geoms[best], g]))
                if len(parts) == 1:
                    geoms[best] = parts[0]
                    cell_area[best[0]] += g.area
                    cell_area[key[0]] -= g.area
                    gone.add(key)
                    break
    out: list[list[tuple[int, Polygon]]] = []
    for ci, cell in enumerate(cells):
        kept = [(k, geoms[(ci, fi)]) for fi, (k, _) in enumerate(cell) if (ci, fi) not in gone]
        if kept:
            out.append(kept)
    return out


# --------------------------------------------------------------------------- radio


# --------------------------------------------------------------------------- feasibility


class FailureKind(Enum):
    """Why a candidate sub-area is not feasible."""

    RADIO = "radio"  # no stop within the radio radius of all of it
    BATTERY = "battery"  # its trails do not pack into K sorties within tank and battery


@dataclass(frozen=True)
class _Check:
    ok: bool
    pieces: tuple[FieldPart, ...]
    geometry: BaseGeometry
    stop: Point | None = None
    radius: float = math.inf
    trails: tuple[Trail, ...] = ()
    sorties: tuple[Sortie, ...] = ()
    reason: str = ""  # for messages: "<kind>: why"
    warnings: tuple[str, ...] = ()
    narrow_area: float = 0.0
    kind: FailureKind | None = None  # None when ok


class _Checker:
    """The real feasibility test of one candidate sub-area (radio, then trails and sorties)."""

    def __init__(
        self,
        fleet: Fleet,
        radius: float,
        stops: np.ndarray | None,
        tools: PartitionTools,
        narrow: str,
        stop_tries: int,
    ) -> None:
        self.fleet = fleet
        self.radius = radius
        self.stops = stops
        self.tree = cKDTree(stops) if stops is not None else None
        self.tools = tools
        self.narrow = narrow
        self.stop_tries = stop_tries
        self.calls = 0
        self.seconds = 0.0

    def _radio(self, geom: BaseGeometry) -> tuple[list[Point], float, str]:
        """Stops to try (best first), the farthest distance from the first, or why none fits."""
        hv = hull_points(geom)
        radius = self.radius
        centroid = np.array(geom.centroid.coords[0])
        if self.stops is None:
            c, r = min_enclosing_circle(hv)
            if r > radius + LENGTH_TOL:
                return [], r, coded("RADIO_ACROSS", "it is {d:,.0f} m across: no parking point is within "
                                    "{radius:,.0f} m of all of it", d=2 * r, radius=radius)
            order = [c]
            dc = float(np.max(np.hypot(*(hv - centroid).T)))
            if dc <= radius + LENGTH_TOL and math.dist(c, centroid) > 1.0:
                order.append((float(centroid[0]), float(centroid[1])))
            return order, r, ""
        hull_c = np.array(geom.convex_hull.centroid.coords[0])
        idx = self.tree.query_ball_point(hull_c, radius + LENGTH_TOL)
        if not idx:
            d, _ = self.tree.query(hull_c)
            return [], math.inf, coded("RADIO_NEAREST_STOP", "the nearest stop candidate is {d:,.0f} m from its "
                                       "centre, more than the radio radius {radius:,.0f} m", d=d, radius=radius)
        cand = self.stops[np.asarray(idx)]
        dmax = np.max(np.hypot(cand[:, None, 0] - hv[None, :, 0], cand[:, None, 1] - hv[None, :, 1]), axis=1)
        ok = dmax <= radius + LENGTH_TOL
        if not ok.any():
            b = int(np.argmin(dmax))
            return [], float(dmax[b]), coded("RADIO_BEST_STOP", "from the best stop candidate its farthest point is "
                                             "{d:,.0f} m away; the radio radius is {radius:,.0f} m", d=dmax[b],
                                             radius=radius)
        good = cand[ok]
        gd = dmax[ok]
        near = np.hypot(good[:, 0] - centroid[0], good[:, 1] - centroid[1])
        order_idx = list(np.lexsort((gd, near))[: self.stop_tries])
        central = int(np.argmin(gd))
        if central not in order_idx:
            order_idx.append(central)
        pts = [(float(good[i, 0]), float(good[i, 1])) for i in order_idx]
        return pts, float(gd[order_idx[0]]), ""

    def check(self, pieces: Sequence[FieldPart], label: str) -> _Check:
        t0 = time.perf_counter()
        self.calls += 1
        try:
            return self._check(tuple(pieces), label)
        finally:
            self.seconds += time.perf_counter() - t0

    def _check(self, pieces: tuple[FieldPart, ...], label: str) -> _Check:
        geom = shapely.union_all([p for _, p in pieces])
        order, radius, why = self._radio(geom)
        if not order:
            return _Check(False, pieces, geom, radius=radius, reason=coded("REASON_RADIO", "radio: {why}", why=why),
                          kind=FailureKind.RADIO)
        fleet = self.fleet
        trails: list[Trail] = []
        warnings: list[str] = []
        narrow_area = 0.0
        next_id = 1
        for fid, poly in pieces:
            res = self.tools.offset_trails(
                poly, fleet.swath_width, narrow=self.narrow, field_id=fid, first_id=next_id
            )
            narrow_area += float(getattr(res, "narrow_area", 0.0))
            trails.extend(res.trails)
            warnings.extend(res.warnings)
            if res.trails:
                next_id = max(int(t.trail_id) for t in trails) + 1
        trails_t = tuple(self.tools.split_long_trails(trails, fleet, first_id=next_id)) if trails else ()
        if not trails_t:
            far = self._farthest(geom, order[0])
            return _Check(True, pieces, geom, order[0], far, (), (), "", tuple(warnings), narrow_area)
        ids = {t.trail_id for t in trails_t}
        for stop in order:
            sorties = self.tools.greedy_sorties(trails_t, stop, stop, fleet, subarea_id=0)
            if sorties is None or len(sorties) > fleet.num_uavs:
                continue
            flown = {v.trail_id for s in sorties for v in s.visits}
            if flown != ids or any(fleet.sortie_problems(s) for s in sorties):
                continue
            return _Check(
                True, pieces, geom, stop, self._farthest(geom, stop), trails_t, tuple(sorties), "",
                tuple(warnings), narrow_area,
            )
        return _Check(
            False, pieces, geom, order[0], radius, trails_t,
            reason=self._explain(trails_t, order[0]), warnings=tuple(warnings), kind=FailureKind.BATTERY,
        )

    @staticmethod
    def _farthest(geom: BaseGeometry, stop: Point) -> float:
        hv = hull_points(geom)
        return float(np.max(np.hypot(hv[:, 0] - stop[0], hv[:, 1] - stop[1])))

    def _explain(self, trails: Sequence[Trail], stop: Point) -> str:
        f = self.fleet
        total = sum(t.length for t in trails)
        cap = f.num_uavs * f.spray_length
        if total > cap + LENGTH_TOL:
            return coded("REASON_TANKS", "battery: its trails are {total:,.0f} m long but {k} tanks spray {cap:,.0f} m",
                         total=total, k=f.num_uavs, cap=cap)
        worst = 0.0
        for t in trails:
            xy = np.asarray(t.coords)
            d = float(np.min(np.hypot(xy[:, 0] - stop[0], xy[:, 1] - stop[1])))
            worst = max(worst, t.length + 2.0 * d)
        if worst > f.flight_length + LENGTH_TOL:
            return coded("REASON_TRAIL_FAR", "battery: one trail with the flight to it and back is {worst:,.0f} m but "
                         "one battery flies {battery:,.0f} m", worst=worst, battery=f.flight_length)
        return coded("REASON_NO_PACKING", "battery: its {n} trails ({total:,.0f} m) do not pack into {k} sorties of "
                     "{spray:,.0f} m spray and {flight:,.0f} m flight", n=len(trails), total=total, k=f.num_uavs,
                     spray=f.spray_length, flight=f.flight_length)


def _check_task(task: tuple[_Checker, tuple[FieldPart, ...], str]) -> _Check:
    """One candidate sub-area's feasibility check in a worker (top-level: workers import it)."""
    checker, pieces, label = task
    return checker._check(pieces, label)


def _check_cells(checker: _Checker, cells: Sequence[Sequence[FieldPart]], label: str, progress: Progress | None,
                 workers: Any) -> list[_Check]:
    """:meth:`_Checker.check` of every cell, in cell order: on ``workers`` (an open
    :class:`parallel.WorkerPool`) when it has more than one and there is more than one cell.
    A check depends on its cell and the checker alone, so where it runs changes nothing."""
    check_canceled(progress)
    if workers is None or workers.size <= 1 or len(cells) <= 1:
        out = []
        for cell in cells:
            check_canceled(progress)
            out.append(checker.check(cell, label))
        return out
    t0 = time.perf_counter()
    out = workers.map(_check_task, [(checker, tuple(cell), label) for cell in cells], progress)
    checker.calls += len(cells)
    checker.seconds += time.perf_counter() - t0
    return out


# --------------------------------------------------------------------------- unfixable inputs


def _nearest_stop_profile(poly: Polygon, tree: cKDTree, step: float) -> tuple[float, float]:
    """(nearest, farthest) distance of the polygon's points to their nearest stop (sampled at ``step``)."""
    rings = [poly.exterior, *poly.interiors]
    pts = np.vstack([shapely.get_coordinates(shapely.segmentize(r, step)) for r in rings])
    x0, y0, x1, y1 = poly.bounds
    gx = np.arange(x0 + step / 2.0, x1, step)
    gy = np.arange(y0 + step / 2.0, y1, step)
    if len(gx) and len(gy):
        gx_all, gy_all = np.meshgrid(gx, gy)
        gx_all, gy_all = gx_all.ravel(), gy_all.ravel()
        inside = shapely.contains_xy(poly, gx_all, gy_all)
        pts = np.vstack([pts, np.column_stack([gx_all[inside], gy_all[inside]])])
    d, _ = tree.query(pts)
    return float(d.min()), float(d.max())


def _check_reachable(
    pieces: Sequence[FieldPart], fleet: Fleet, radius: float, margin: float, stops: np.ndarray | None
) -> None:
    """Raise :class:`InfeasibleError` for fields no number of sub-areas can serve."""
    if stops is None:
        return
    tree = cKDTree(stops)
    step = max(2.0, min(10.0, radius / 50.0))
    far: dict[FieldId, tuple[float, float]] = {}
    for fid, poly in pieces:
        near, farthest = _nearest_stop_profile(poly, tree, step)
        prev = far.get(fid)
        far[fid] = (min(near, prev[0]), max(farthest, prev[1])) if prev else (near, farthest)
    radio = [(fid, a, b) for fid, (a, b) in far.items() if b > radius + LENGTH_TOL]
    if radio:
        lines = []
        for fid, near, farthest in sorted(radio, key=lambda t: -t[2])[:10]:
            if near > radius:
                lines.append(coded("FIELD_FAR_FROM_ROAD", "field {fid} is {near:,.0f} m from the nearest road (stop "
                                   "candidate)", fid=fid, near=near))
            else:
                lines.append(coded("FIELD_REACHES_FAR", "field {fid} reaches {far:,.0f} m from the nearest road (stop "
                                   "candidate); its nearest point is {near:,.0f} m away", fid=fid, far=farthest,
                                   near=near))
        more = coded("MORE_FIELDS", " (and {n} more fields)", n=len(radio) - 10) if len(radio) > 10 else ""
        raise InfeasibleError.coded(
            "FIELDS_OUT_OF_RADIO", "{lines}{more}. COMM_RADIUS is {radio:,.0f} m and the planner keeps {margin:,.0f} m "
            "of it as a margin for GNSS error and where the car parks, so every sprayed point must be within "
            "{radius:,.0f} m of a stop: add a road or track near the field, raise COMM_RADIUS, or leave the field "
            "out.", lines=joined("; ", lines), more=more, radio=fleet.comm_radius, margin=margin, radius=radius)
    transit = [(fid, b) for fid, (_, b) in far.items() if 2.0 * b >= fleet.flight_length - LENGTH_TOL]
    if transit:
        fid, b = max(transit, key=lambda t: t[1])
        raise InfeasibleError.coded(
            "FIELD_BEYOND_BATTERY", "field {fid}: its farthest point is {b:,.0f} m from the nearest road, so the "
            "flight there and back ({both:,.0f} m) alone uses up one battery ({battery:,.0f} m, FLIGHT_TIME "
            "{minutes:g} min at {speed:g} m/s): add a road or track nearer the field.", fid=fid, b=b, both=2 * b,
            battery=fleet.flight_length, minutes=fleet.flight_time, speed=fleet.speed)


def _trail_length_task(task: tuple[PartitionTools, Sequence[FieldPart], float, str]) -> list[float]:
    """Offset-trail length (m) of each whole piece of ``task`` (top-level: workers import it)."""
    tools, pieces, swath, narrow = task
    out = []
    for fid, p in pieces:
        res = tools.offset_trails(p, swath, narrow=narrow, field_id=fid, first_id=1)
        out.append(float(sum(t.length for t in res.trails)))
    return out


def _trail_lengths(
    pieces: Sequence[FieldPart], fleet: Fleet, tools: PartitionTools, narrow: str, progress: Progress | None,
    workers: Any = None,
) -> list[float]:
    """Offset-trail length of every whole piece (m): in turn, or in slices of pieces on ``workers``."""
    parts = workers.size if workers is not None else 1
    if parts <= 1 or len(pieces) < 2:
        out = []
        for piece in pieces:
            check_canceled(progress)
            out.extend(_trail_length_task((tools, [piece], fleet.swath_width, narrow)))
        return out
    # interleaved slices: neighbouring pieces are often alike in size
    slices = [list(pieces[k::parts]) for k in range(parts)]
    got = workers.map(_trail_length_task, [(tools, sl, fleet.swath_width, narrow) for sl in slices], progress)
    out = [0.0] * len(pieces)
    for k, lengths in enumerate(got):
        out[k::parts] = lengths
    return out


# --------------------------------------------------------------------------- driver


def _validate(
    population: int,
    iterations: int,
    weights: Sequence[float],
    elite_fraction: float,
    mutation_rate: float,
    crossover_rate: float,
    mutation_scale: float,
    cvt_fraction: float,
    samples_per_subarea: int,
    repartitions: int,
    retries: int,
    narrow: str,
    penalty: float,
    max_group: int,
    bisect_fill: float,
    snap_fraction: float,
) -> tuple[float, float, float]:
    def whole(name: str, v: Any, lo: int) -> None:
        if not isinstance(v, int | np.integer) or isinstance(v, bool) or v < lo:
            raise InputError.coded("WHOLE_AT_LEAST", "{name} must be a whole number of at least {lo}{why} (got "
                                   "{value!r}).", name=name, lo=lo, why="", value=v)

    whole("population", population, 2)
    whole("iterations", iterations, 0)
    whole("samples_per_subarea", samples_per_subarea, 16)
    whole("repartitions", repartitions, 0)
    whole("retries", retries, 0)
    whole("max_group", max_group, 1)
    if not (isinstance(snap_fraction, int | float) and 0.0 <= snap_fraction < 1.0):
        raise InputError.coded("SNAP_FRACTION", "snap_fraction must be at least 0 and less than 1 (got {value!r}).",
                               value=snap_fraction)
    if not (isinstance(bisect_fill, int | float) and 0.5 <= bisect_fill <= 1.0):
        raise InputError.coded("BETWEEN", "{name} must be between {lo:g} and {hi:g} (got {value!r}).",
                               name="bisect_fill", lo=0.5, hi=1, value=bisect_fill)
    if not (isinstance(penalty, int | float) and math.isfinite(penalty) and penalty >= 0):
        raise InputError.coded("AT_LEAST_0", "{name} must be a number of at least 0 (got {value!r}).", name="penalty",
                               value=penalty)
    w = tuple(float(x) for x in weights)
    if len(w) != 3 or not all(math.isfinite(x) and x >= 0 for x in w) or sum(w) <= 0:
        raise InputError.coded("WEIGHTS", "weights must be three numbers >= 0, not all 0 (got {value!r}).",
                               value=weights)
    for name, v, lo, hi in (
        ("elite_fraction", elite_fraction, 0.0, 1.0),
        ("mutation_rate", mutation_rate, 0.0, 1.0),
        ("crossover_rate", crossover_rate, 0.0, 1.0),
        ("cvt_fraction", cvt_fraction, 0.0, 1.0),
    ):
        if not (isinstance(v, int | float) and lo <= v <= hi):
            raise InputError.coded("BETWEEN", "{name} must be between {lo:g} and {hi:g} (got {value!r}).", name=name,
                                   lo=lo, hi=hi, value=v)
    if not (isinstance(mutation_scale, int | float) and mutation_scale > 0):
        raise InputError.coded("GREATER_THAN_0", "{name} must be greater than 0 (got {value!r}).",
                               name="mutation_scale", value=mutation_scale)
    if narrow not in NARROW_MODES:
        raise InputError.coded("NARROW", "narrow must be 'skip' or 'centreline' (got {value!r}).", value=narrow)
    return w  # type: ignore[return-value]


class _Monotone:
    """Progress that never goes backwards (re-partitions revisit a cluster's range)."""

    def __init__(self, parent: Progress | None) -> None:
        self.parent = parent
        self.value = 0.0

    def set_fraction(self, fraction: float) -> None:
        if self.parent is not None and fraction > self.value:
            self.value = fraction
            self.parent.set_fraction(fraction)

    def info(self, message: str) -> None:
        if self.parent is not None:
            self.parent.info(message)

    def warn(self, message: str) -> None:
        if self.parent is not None:
            self.parent.warn(message)

    def canceled(self) -> bool:
        return self.parent is not None and self.parent.canceled()


@dataclass(frozen=True)
class _Group:
    """Field parts the GA partitions together (a cluster, or a straight-cut group of one)."""

    label: str
    pieces: list[FieldPart]
    n: int  # sub-areas to start from
    area_cap: float  # the GA's area cap per sub-area (K·A_max less the trails' overhead)


def _plan_groups(pieces: Sequence[FieldPart], clusters: Sequence[Sequence[int]], length_of: Sequence[float],
                 fleet: Fleet, max_group: int, bisect_fill: float) -> tuple[list[_Group], int]:
    """The groups the GA runs on, and the sub-area count the search starts from."""
    cap_area = fleet.num_uavs * fleet.max_area_per_uav
    spray_cap = fleet.num_uavs * fleet.spray_length
    n_start = 0
    work: list[_Group] = []
    for ci, members in enumerate(clusters):
        cp = [pieces[i] for i in members]
        a_c = sum(p.area for _, p in cp)
        l_c = sum(length_of[i] for i in members)
        need = max(a_c / cap_area, l_c / spray_cap)
        nc = max(1, math.ceil(need - RATIO_TOL))
        if nc > max_group:
            # Groups are partitioned apart, so each needs its own slack: start at bisect_fill.
            nc = max(nc, math.ceil(need / bisect_fill - RATIO_TOL))
        n_start += nc
        overhead = max(1.0, l_c * fleet.swath_width / a_c) if a_c > 0 else 1.0
        for gi, (gp, ng) in enumerate(_bisect(cp, nc, max_group)):
            label = coded("CLUSTER_GROUP", "cluster {c} group {g}", c=ci + 1, g=gi + 1) if nc > max_group else \
                coded("CLUSTER", "cluster {c}", c=ci + 1)
            work.append(_Group(label, gp, ng, cap_area / overhead))
    return work, n_start


@dataclass
class _Search:
    """The partition search over the groups: GA splits, feasibility checks, and the sub-area count."""

    fleet: Fleet
    opts: _GaOptions
    seed: int
    snap_fraction: float
    checker: _Checker
    stops: np.ndarray | None
    radius: float
    margin: float
    limit: int  # max sub-areas
    n_start: int
    n_initial: int
    repartitions: int
    retries: int
    progress: Progress | None  # cancel
    prog: Progress  # fractions and messages
    count: int  # sub-areas so far, the groups not yet searched at their start count
    workers: Any = None  # an open parallel.WorkerPool: fitness and checks in slices (the same results)
    runs: list[GaRun] = field(default_factory=list)
    timing: dict = field(default_factory=lambda: {"grid_s": 0.0, "ga_s": 0.0, "clip_s": 0.0})
    left_out: list[_Check] = field(default_factory=list)  # pieces only the NO_FLY areas make infeasible

    def split(self, pcs: Sequence[FieldPart], n: int, label: str, key: tuple[int, ...], sub: Progress | None,
              a_cap: float) -> list[list[FieldPart]]:
        """GA partition of ``pcs`` into (at most) ``n`` cells, exact clip, small fragments tidied."""
        if n <= 1:
            return [list(pcs)]
        tg = time.perf_counter()
        smp = _build_samples(pcs, n, self.opts.samples_per_subarea)
        self.timing["grid_s"] += time.perf_counter() - tg
        tg = time.perf_counter()
        rng = np.random.default_rng([self.seed, *key])
        best, bh, mh = _run_ga(smp, n, replace(self.opts, area_cap=a_cap), rng, sub, self.workers)
        dt = time.perf_counter() - tg
        self.timing["ga_s"] += dt
        self.runs.append(GaRun(label, n, dt, len(smp.xy), tuple(bh), tuple(mh)))
        tg = time.perf_counter()
        cells = _exact_partition(pcs, best + smp.origin)
        cells = _tidy_cuts(cells, [p.area for _, p in pcs], self.fleet.swath_width, a_cap, self.snap_fraction)
        self.timing["clip_s"] += time.perf_counter() - tg
        return [[(pcs[k][0], g) for k, g in cell] for cell in cells]

    def _check_all(self, cells: Sequence[Sequence[FieldPart]], label: str) -> list[_Check]:
        return _check_cells(self.checker, cells, label, self.progress, self.workers)

    def first_partition(self, wi: int, group: _Group, ga_prog: Progress) -> list[_Check]:
        """The group partitioned at its start count, again with the same count (another seed) when
        only batteries fail, then with one more sub-area at a time: the try with fewest failures."""
        best_try: list[_Check] | None = None
        n, left, attempt = group.n, self.retries, 0
        n0 = group.n
        while n <= n0 + self.repartitions and self.count - n0 + n <= self.limit:
            cells = self.split(group.pieces, n, group.label, (wi, attempt), ga_prog, group.area_cap)
            attempt += 1
            checks = self._check_all(cells, group.label)
            fails = [c for c in checks if not c.ok]
            # A search step, not a failure: worded as progress.
            self.prog.info(
                coded("TRYING_ALL_FIT", "{label}: trying {n} sub-areas: all fit.", label=group.label, n=len(checks))
                if not fails else
                coded("TRYING_SOME_FAIL", "{label}: trying {n} sub-areas: {bad} do not fit one battery cycle yet, "
                      "searching on ({why}).", label=group.label, n=len(checks), bad=len(fails),
                      why=joined("; ", [_failing(c) for c in fails]))
            )
            if best_try is None or len(fails) < sum(not c.ok for c in best_try):
                best_try = checks
            if not fails:
                break
            # Trails a little over the tanks are often a matter of where the seeds fell:
            # another GA run with the same n is cheaper than a sub-area more.
            if left > 0 and all(c.kind is FailureKind.BATTERY for c in fails):
                left -= 1
            else:
                n += 1
        assert best_try is not None
        self.count += len(best_try) - n0
        return best_try

    def _walled_by_no_fly(self, bad: _Check, label: str) -> bool:
        """Whether only the NO_FLY areas make ``bad`` (a sub-area no split can cure) infeasible: with the
        same fleet flying straight over them it would hold. Such a piece (a bay of a wood that no
        parking place reaches within radio range and battery) is left out and named, not the farm."""
        import copy
        from dataclasses import replace as _replace

        if not self.fleet.has_no_fly or bad.kind != FailureKind.BATTERY:
            return False
        straight = copy.copy(self.checker)
        straight.fleet = _replace(self.fleet, no_fly=None)
        return straight.check(list(bad.pieces), label).ok

    def repair(self, wi: int, group: _Group, checks: Sequence[_Check], hi: float) -> list[_Check]:
        """The feasible sub-areas of ``checks``, each failing one split in two (else three) until all hold.

        Raises
        ------
        InfeasibleError : a failure no split can cure, or more than ``limit`` sub-areas.
        """
        queue = [c for c in checks if not c.ok]
        accepted = [c for c in checks if c.ok]
        splits = 0
        while queue:
            check_canceled(self.progress)
            bad = queue.pop(0)
            _raise_if_unfixable(bad, self.stops, self.radius, self.margin, self.fleet)
            cells = [list(bad.pieces)]
            for m in (2, 3):
                if self.count - 1 + m > self.limit:
                    _raise_cap(self.limit, self.n_start, self.n_initial, [bad, *queue])
                splits += 1
                sub = SubProgress(self.prog, hi, hi)  # cancel only: the split's share is not known
                cells = self.split(bad.pieces, m, f"{group.label} split {splits}", (wi, 1000 + splits), sub,
                                   group.area_cap)
                if len(cells) >= 2:
                    break
            if len(cells) < 2:
                if self._walled_by_no_fly(bad, group.label):
                    self.left_out.append(bad)
                    self.count -= 1
                    continue
                raise InfeasibleError.coded("CANNOT_SPLIT", "{subarea} cannot be split further and is not feasible: "
                                            "{why}.", subarea=_describe(bad), why=bad.reason)
            self.count += len(cells) - 1
            for c in self._check_all(cells, group.label):
                (accepted.append(c) if c.ok else queue.append(c))
        return accepted


def partition_farm(
    area: BaseGeometry | Sequence[tuple[FieldId, BaseGeometry]],
    fleet: Fleet,
    *,
    stop_candidates: Any = None,
    seed: int = 0,
    population: int = 200,
    iterations: int = 15,
    weights: Sequence[float] = (1.0, 1.0, 1.0),
    elite_fraction: float = 0.1,
    mutation_rate: float = 0.15,
    crossover_rate: float = 0.9,
    mutation_scale: float = 0.25,
    cvt_fraction: float = 0.1,
    samples_per_subarea: int = 400,
    radio_margin: float | None = None,
    narrow: str = "skip",
    repartitions: int = 2,
    retries: int = 1,
    max_subareas: int | None = None,
    stop_tries: int = 3,
    penalty: float = 100.0,
    max_group: int = 8,
    bisect_fill: float = 0.96,
    snap_fraction: float = 0.3,
    tools: PartitionTools | None = None,
    progress: Progress | None = None,
    workers: Any = None,
) -> PartitionResult:
    """Split the sprayable farm into sub-areas one battery cycle of the fleet can cover.

    Parameters
    ----------
    area : the sprayable farm in the local metric frame (fields minus obstacles): one
        (multi)polygon, whose parts are then called field 1, 2, ..., or a sequence of
        (field id, geometry) pairs (ids appear in messages and in ``Trail.field_id``).
    fleet : the UAV fleet (K, speeds, tank, battery, radio).
    stop_candidates : (m, 2) array of points where the car may park (road nodes), local
        frame; ``None`` lets the car park anywhere.
    seed : seed of every random choice; the same inputs and seed give the same partition.
    population, iterations : GA size (the paper: 200 chromosomes, 15 iterations).
    weights : (w1, w2, w3) of the fitness, equation (1) (see the module docstring).
    elite_fraction : share of the population kept unchanged each generation.
    mutation_rate : probability that a seed of a child is moved.
    crossover_rate : probability that a child mixes two parents (else it copies one).
    mutation_scale : mutation step at the first generation, as a fraction of
        ``sqrt(A / n)``; it shrinks linearly to a quarter of that.
    cvt_fraction : share of the first population relaxed by Lloyd's algorithm.
    samples_per_subarea : grid samples per sub-area of the cheap fitness.
    radio_margin : m kept off COMM_RADIUS; default :func:`default_radio_margin`.
    narrow : what the trail generator does with parts narrower than a swath
        ("skip" or "centreline").
    repartitions : how many times a group is partitioned again with one more sub-area
        before only its failing sub-areas are split.
    retries : GA runs with another seed at the same count, before adding a sub-area, when
        every failure is a battery one (trails a little over the tanks).
    max_subareas : give up above this many sub-areas (default ``max(4·n_start, n_start + 10)``).
    stop_tries : stop candidates tried per sub-area (nearest its centroid first).
    penalty : the GA divides equation (1) by ``1 + penalty · violation``
        (:func:`constraint_violation`: cells over ``K·A_max`` or wider than the radio
        radius); 0 gives the paper's fitness alone.
    max_group : clusters needing more sub-areas than this are first cut by straight lines
        into groups of at most this many (see the module docstring).
    bisect_fill : a cluster that is cut into groups starts from ``need / bisect_fill``
        sub-areas, ``need`` the larger of its area over ``K·A_max`` and its whole fields'
        trail length over ``K·spray_length``, so that every group has some slack.
    snap_fraction : after the exact clip, a fragment of a cut field smaller than this share
        of the field joins the neighbouring fragment of the same field (fewer cut fields:
        fewer short loops, turns and dry shards), if that keeps every sub-area within the
        area cap and no larger than the largest one; fragments narrower than a swath always
        join. 0 keeps the Voronoi cells as they are.
    tools : the trail and sortie functions of the feasibility check (default: the planner's).
    progress : reports a fraction per GA generation; cancel is honoured.
    workers : an open :class:`parallel.WorkerPool` (or None: all here): each GA generation's
        fitness, the candidate sub-areas' feasibility checks and the fields' trail lengths run
        in slices on its workers. The random choices and the search's decisions stay here, and
        each evaluation depends only on its own candidate, so the partition is the same.

    Returns
    -------
    PartitionResult

    Raises
    ------
    InputError : an option is out of range or the area is empty.
    InfeasibleError : a field cannot be served from any stop, or no partition within
        ``max_subareas`` sub-areas is feasible.
    Canceled : the user canceled.
    """
    # Long for its docstring (every knob of the search); the steps are _plan_groups,
    # _Search.first_partition, _Search.repair and _finalise.
    t_start = time.perf_counter()
    if not isinstance(fleet, Fleet):
        raise InputError.coded("NOT_A_FLEET", "fleet must be a Fleet.")
    w = _validate(
        population, iterations, weights, elite_fraction, mutation_rate, crossover_rate, mutation_scale,
        cvt_fraction, samples_per_subarea, repartitions, retries, narrow, penalty, max_group,
        bisect_fill, snap_fraction,
    )
    margin = default_radio_margin(fleet.comm_radius) if radio_margin is None else float(radio_margin)
    if not (math.isfinite(margin) and 0 <= margin < fleet.comm_radius):
        raise InputError.coded("RADIO_MARGIN", "radio_margin must be at least 0 m and less than COMM_RADIUS "
                               "({radius:g} m); got {value!r}.", radius=fleet.comm_radius, value=margin)
    radius = fleet.comm_radius - margin
    stops = _stops_array(stop_candidates)
    pieces, notes = _field_pieces(area)
    if not pieces:
        raise InputError.coded("NOTHING_TO_SPRAY_AREA", "There is nothing to spray: the fields (minus obstacles) have "
                               "no area.")
    total_area = float(sum(p.area for _, p in pieces))
    prog = _Monotone(progress)
    tools = tools or default_tools()
    cap_area = fleet.num_uavs * fleet.max_area_per_uav
    opts = _GaOptions(
        population, iterations, w, float(elite_fraction), float(mutation_rate), float(crossover_rate),
        float(mutation_scale), float(cvt_fraction), int(samples_per_subarea),
        float(penalty), cap_area, radius,
    )
    n_initial = max(1, math.ceil(total_area / cap_area - RATIO_TOL))

    t0 = time.perf_counter()
    _check_reachable(pieces, fleet, radius, margin, stops)
    t_reach = time.perf_counter() - t0

    clusters = _clusters(pieces, 2.0 * radius)
    # Offset trails are a few % longer than area / swath (corners, centre passes): the spray
    # length of the whole fields is a second lower bound on the count, and sets the GA's area cap.
    tl = time.perf_counter()
    length_of = _trail_lengths(pieces, fleet, tools, narrow, progress, workers)
    t_length = time.perf_counter() - tl
    work, n_start = _plan_groups(pieces, clusters, length_of, fleet, max_group, bisect_fill)
    limit = max_subareas if max_subareas is not None else max(4 * n_start, n_start + 10)
    if not (isinstance(limit, int) and limit >= 1):
        raise InputError.coded("WHOLE_AT_LEAST", "{name} must be a whole number of at least {lo}{why} (got "
                               "{value!r}).", name="max_subareas", lo=1, why="", value=max_subareas)
    if n_start > limit:
        raise InfeasibleError.coded(
            "OVER_MAX_SUBAREAS", "The farm needs at least {n} sub-areas ({area:,.0f} m² at {cap:,.0f} m² per battery "
            "cycle of {k} UAVs) but max_subareas is {limit}: raise max_subareas.", n=n_start, area=total_area,
            cap=cap_area, k=fleet.num_uavs, limit=limit)
    t_groups = time.perf_counter() - t0 - t_reach - t_length

    search = _Search(
        fleet=fleet, opts=opts, seed=int(seed), snap_fraction=snap_fraction,
        checker=_Checker(fleet, radius, stops, tools, narrow, max(1, int(stop_tries))),
        stops=stops, radius=radius, margin=margin, limit=limit, n_start=n_start, n_initial=n_initial,
        repartitions=repartitions, retries=retries, progress=progress, prog=prog, count=n_start,
        workers=workers,
    )
    accepted: list[tuple[int, _Check]] = []
    done_area = 0.0
    for wi, group in enumerate(work):
        check_canceled(progress)
        g_area = sum(p.area for _, p in group.pieces)
        lo = done_area / total_area
        hi = (done_area + g_area) / total_area
        checks = search.first_partition(wi, group, SubProgress(prog, lo, lo + 0.6 * (hi - lo)))
        accepted.extend((wi, c) for c in search.repair(wi, group, checks, hi))
        done_area += g_area
        prog.set_fraction(done_area / total_area)
    runs, timing, checker = search.runs, search.timing, search.checker

    # Stable order: group (clusters in order), then west to east, south to north by centroid.
    accepted.sort(
        key=lambda t: (t[0], round(t[1].geometry.centroid.x, 3), round(t[1].geometry.centroid.y, 3))
    )
    subareas, stop_pts, sorties, warnings = _finalise([c for _, c in accepted])
    left = tuple(search.left_out)
    warnings = tuple(
        coded("NO_FLY_PIECE_LEFT_OUT", "FIELDS feature {fields}: a piece of {area:,.0f} m² is left out: no parking "
              "place reaches it round the NO_FLY areas (grown by CLEARANCE {c:g} m) within radio range and one "
              "battery ({why}); check NO_FLY and CLEARANCE, or add a road nearer it.",
              fields=", ".join(sorted({str(fid) for fid, _ in c.pieces})), area=c.geometry.area,
              c=fleet.clearance, why=c.reason)
        for c in left) + tuple(warnings)
    timing.update(
        reach_s=t_reach,
        length_s=t_length,
        groups_s=t_groups,
        check_s=checker.seconds,
        checks=checker.calls,
        total_s=time.perf_counter() - t_start,
    )
    return PartitionResult(
        subareas=subareas,
        stops=stop_pts,
        sorties=sorties,
        n_initial=n_initial,
        n_start=n_start,
        n_final=len(subareas),
        clusters=len(clusters),
        groups=len(work),
        radio_radius=radius,
        area=total_area,
        ga_runs=tuple(runs),
        left_out=tuple(c.geometry for c in left),
        timings=timing,
        warnings=tuple(notes) + warnings,
        narrow_area=float(sum(c.narrow_area for _, c in accepted)),
    )


def _describe(c: _Check) -> Text:
    fields = sorted({str(fid) for fid, _ in c.pieces})
    shown = ", ".join(fields[:6]) + (" ..." if len(fields) > 6 else "")
    return coded("SUBAREA_DESCRIBED", "the sub-area of {area:,.0f} m² in field(s) {shown}", area=c.geometry.area,
                 shown=shown)


def _failing(c: _Check) -> Text:
    """"<the sub-area>: <why it fails>"."""
    return coded("FAILING", "{subarea}: {why}", subarea=_describe(c), why=c.reason)


def _raise_cap(limit: int, n_start: int, n_initial: int, failing: Sequence[_Check]) -> None:
    raise InfeasibleError.coded(
        "NO_FEASIBLE_PARTITION", "No feasible partition with up to {limit} sub-areas (the area alone needs {paper}; "
        "the search started from {start}). Still failing: {lines}. Raise max_subareas, add roads nearer the fields, "
        "or check the fleet figures.", limit=limit, paper=n_initial, start=n_start,
        lines=joined("; ", [_failing(c) for c in failing[:5]]))


def _raise_if_unfixable(
    c: _Check, stops: np.ndarray | None, radius: float, margin: float, fleet: Fleet
) -> None:
    """A radio failure no split can cure: some point of the sub-area is beyond R of every stop."""
    if stops is None or c.kind is not FailureKind.RADIO:
        return
    tree = cKDTree(stops)
    for fid, poly in c.pieces:
        near, farthest = _nearest_stop_profile(poly, tree, max(1.0, min(5.0, radius / 100.0)))
        if farthest > radius + LENGTH_TOL:
            raise InfeasibleError.coded(
                "FIELD_OUT_OF_RADIO", "field {fid} reaches {far:,.0f} m from the nearest road (stop candidate); every "
                "sprayed point must be within {radius:,.0f} m of a stop (COMM_RADIUS {radio:,.0f} m less a "
                "{margin:,.0f} m margin): add a road or track near the field, raise COMM_RADIUS, or leave it out.",
                fid=fid, far=farthest, radius=radius, radio=fleet.comm_radius, margin=margin)


def _finalise(
    checks: Sequence[_Check],
) -> tuple[tuple[SubArea, ...], tuple[Point, ...], tuple[tuple[Sortie, ...], ...], tuple[str, ...]]:
    """Number sub-areas from 1 and trails from 1 over the farm; remap the witness sorties."""
    subareas: list[SubArea] = []
    stops: list[Point] = []
    sorties: list[tuple[Sortie, ...]] = []
    warnings: list[str] = []
    next_id = 1
    for sid, c in enumerate(checks, start=1):
        remap: dict[int, int] = {}
        trails = []
        for t in c.trails:
            remap[t.trail_id] = next_id
            trails.append(replace(t, trail_id=next_id))
            next_id += 1
        ss = tuple(
            replace(
                s,
                subarea_id=sid,
                visits=tuple(replace(v, trail_id=remap[v.trail_id]) for v in s.visits),
            )
            for s in c.sorties
        )
        geom = c.geometry
        subareas.append(
            SubArea(sid, geom, float(geom.area), float(geom.length), tuple(trails), float(c.radius))
        )
        assert c.stop is not None
        stops.append(c.stop)
        sorties.append(ss)
        warnings.extend(in_subarea(sid, w) for w in c.warnings)
    return tuple(subareas), tuple(stops), tuple(sorties), tuple(warnings)


# --------------------------------------------------------------------------- strip baseline


def strip_baseline(
    area: BaseGeometry | Sequence[tuple[FieldId, BaseGeometry]],
    fleet: Fleet,
    *,
    angle: float | None = None,
) -> tuple[SubArea, ...]:
    """The usual split the paper compares against: K parallel strips of equal area.

    Parameters
    ----------
    area : as for :func:`partition_farm`.
    fleet : ``num_uavs`` strips are made.
    angle : direction (degrees, counter-clockwise from x) along which the strips follow
        each other; the cuts are perpendicular to it. Default: the long axis of the farm's
        minimum rotated rectangle, so each strip spans the farm's short side.

    Returns
    -------
    K sub-areas (ids 1..K, no trails), each of area A/K to within 1e-9·A; a strip may be
    multipart. ``max_radius`` is the radius of its smallest enclosing circle.
    """
    pieces, _ = _field_pieces(area)
    if not pieces:
        raise InputError.coded("NOTHING_TO_SPRAY_AREA", "There is nothing to spray: the fields (minus obstacles) have "
                               "no area.")
    geom = shapely.union_all([p for _, p in pieces])
    n_strips = fleet.num_uavs
    if angle is None:
        rect = shapely.get_coordinates(geom.minimum_rotated_rectangle)[:4]
        e1, e2 = rect[1] - rect[0], rect[2] - rect[1]
        e = e1 if np.hypot(*e1) >= np.hypot(*e2) else e2
        theta = math.atan2(e[1], e[0])
    else:
        theta = math.radians(angle)
    c = geom.centroid
    rot = affinity.rotate(geom, -theta, origin=c, use_radians=True)
    minx, miny, maxx, maxy = rot.bounds
    total = rot.area

    def left_area(x: float) -> float:
        return float(shapely.clip_by_rect(rot, minx - 1.0, miny - 1.0, x, maxy + 1.0).area)

    cuts = [minx - 1.0]
    for k in range(1, n_strips):
        target = total * k / n_strips
        lo, hi = cuts[-1], maxx + 1.0
        for _ in range(100):
            mid = (lo + hi) / 2.0
            if left_area(mid) < target:
                lo = mid
            else:
                hi = mid
            if hi - lo < 1e-9 * max(1.0, maxx - minx):
                break
        cuts.append((lo + hi) / 2.0)
    cuts.append(maxx + 1.0)
    out: list[SubArea] = []
    for k in range(n_strips):
        strip = rot.intersection(shapely.box(cuts[k], miny - 1.0, cuts[k + 1], maxy + 1.0))
        strip = affinity.rotate(strip, theta, origin=c, use_radians=True)
        strip = MultiPolygon([p for p in polygon_parts(strip) if p.area > MIN_PART_AREA])
        if strip.is_empty:
            radius = 0.0
        else:
            _, radius = min_enclosing_circle(hull_points(strip))
        out.append(SubArea(k + 1, strip, float(strip.area), float(strip.length), (), radius))
    return tuple(out)


__all__ = [
    "GaRun",
    "PartitionResult",
    "PartitionTools",
    "default_radio_margin",
    "default_tools",
    "min_enclosing_circle",
    "partition_farm",
    "partition_fitness",
    "strip_baseline",
]
