"""Geometry preparation: local metric frame, polygon cleaning, sprayable area.

The planner works in ground metres. A projected CRS in metres whose scale error over the
data's extent is at most :data:`MAX_SCALE_ERROR` is planned as it is; anything else
(geographic, Web Mercator, feet, a national grid far from its centre) is projected to the
UTM zone of the data's centre with pyproj. Results go back to the input CRS with the inverse
transform.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Iterable, Sequence

import numpy as np
import shapely
from pyproj import CRS, Transformer
from shapely.geometry import MultiPolygon, Polygon
from shapely.geometry.base import BaseGeometry

from .errors import GeometryError, InputError, coded, feature_label
from .model import Point

#: Polygon parts smaller than this (m²) are dropped while cleaning (repair debris).
MIN_PART_AREA = 1e-3


def utm_crs_for(lon: float, lat: float) -> CRS:
    """The WGS 84 / UTM zone CRS that contains (lon, lat)."""
    zone = int(np.floor((lon + 180.0) / 6.0)) % 60 + 1
    south = lat < 0
    return CRS.from_epsg((32700 if south else 32600) + zone)


#: A metric input CRS is planned as it is only when its point scale (along the meridian and
#: the parallel) is within this of 1 everywhere over the data (UTM within its zone: <= 0.1 %).
MAX_SCALE_ERROR = 1e-3


def _is_metric(crs: CRS) -> bool:
    if not crs.is_projected:
        return False
    units = {ax.unit_name.lower() for ax in crs.axis_info}
    return bool(units) and all(u in ("metre", "meter", "m") for u in units)


def scale_error(crs: CRS, lonlat: np.ndarray) -> float:
    """The largest |scale - 1| of the projected ``crs`` at the WGS 84 points ``lonlat`` (n, 2).

    Both the meridional and the parallel scale count, so a non-conformal grid is judged by its
    worse direction. Points the projection cannot evaluate count as infinite error.
    """
    from pyproj import Proj

    to_geo = Transformer.from_crs(CRS.from_epsg(4326), crs.geodetic_crs, always_xy=True)
    lon, lat = to_geo.transform(lonlat[:, 0], lonlat[:, 1])
    try:
        f = Proj(crs).get_factors(np.asarray(lon, dtype=float), np.asarray(lat, dtype=float), errcheck=True)
    except Exception:  # outside the projection's domain
        return math.inf
    err = np.maximum(np.abs(np.asarray(f.meridional_scale) - 1.0), np.abs(np.asarray(f.parallel_scale) - 1.0))
    return float(np.max(err)) if np.all(np.isfinite(err)) else math.inf


@dataclass(frozen=True)
class LocalFrame:
    """A pair of transforms between the input CRS and the local metric CRS."""

    input_crs: CRS
    local_crs: CRS

    @property
    def identity(self) -> bool:
        return self.input_crs == self.local_crs

    def _transform(self, geom: BaseGeometry, forward: bool) -> BaseGeometry:
        if self.identity:
            return geom
        src, dst = (self.input_crs, self.local_crs) if forward else (self.local_crs, self.input_crs)
        tr = Transformer.from_crs(src, dst, always_xy=True)

        def fn(xy: np.ndarray) -> np.ndarray:
            x, y = tr.transform(xy[:, 0], xy[:, 1])
            return np.column_stack([x, y])

        return shapely.transform(geom, fn)

    def to_local(self, geom: BaseGeometry) -> BaseGeometry:
        return self._transform(geom, True)

    def to_input(self, geom: BaseGeometry) -> BaseGeometry:
        return self._transform(geom, False)

    def points_to_input(self, xy: Sequence[tuple[float, float]]) -> list[tuple[float, float]]:
        if self.identity:
            return [(float(x), float(y)) for x, y in xy]
        tr = Transformer.from_crs(self.local_crs, self.input_crs, always_xy=True)
        arr = np.asarray(xy, dtype=float).reshape(-1, 2)
        x, y = tr.transform(arr[:, 0], arr[:, 1])
        return list(zip(map(float, x), map(float, y)))


def local_frame(crs: str | CRS | None, geoms: Iterable[BaseGeometry]) -> LocalFrame:
    """Choose the metric frame for geometries given in ``crs``.

    ``crs`` is anything pyproj accepts (an authority string, WKT). A projected CRS in metres
    whose scale error over the data (its centre and the corners of its bounds) is at most
    :data:`MAX_SCALE_ERROR` is kept as it is; anything else (geographic, Web Mercator, feet,
    a grid used far from its centre) is planned in the UTM zone of the data's centre.

    Raises
    ------
    InputError : no CRS, no geometry, or degrees that are not longitudes and latitudes.
    """
    if crs is None or (isinstance(crs, str) and not crs.strip()):
        raise InputError.coded("NO_CRS", "The layer has no CRS: set the layer's CRS (Layer Properties > Source) and "
                               "run again.")
    in_crs = crs if isinstance(crs, CRS) else CRS.from_user_input(crs)
    geoms = [g for g in geoms if g is not None and not g.is_empty]
    if not geoms:
        raise InputError.coded("NO_GEOMETRY_FOR_FRAME", "No geometry to choose a local projection from.")
    minx, miny, maxx, maxy = shapely.total_bounds(np.array(geoms, dtype=object))
    if in_crs.is_geographic and not (-180.0 <= minx <= maxx <= 360.0 and -90.0 <= miny <= maxy <= 90.0):
        raise InputError.coded(
            "CRS_NOT_DEGREES", "The layer's CRS is {crs} (degrees) but its coordinates run from ({minx:.6g}, "
            "{miny:.6g}) to ({maxx:.6g}, {maxy:.6g}), which are not longitudes and latitudes: set the layer's true "
            "CRS (Layer Properties > Source) and run again.", crs=in_crs.name, minx=minx, miny=miny, maxx=maxx,
            maxy=maxy)
    probe = np.array([((minx + maxx) / 2.0, (miny + maxy) / 2.0), (minx, miny), (minx, maxy), (maxx, miny),
                      (maxx, maxy)], dtype=float)
    if not in_crs.is_geographic:
        to_ll = Transformer.from_crs(in_crs, CRS.from_epsg(4326), always_xy=True)
        x, y = to_ll.transform(probe[:, 0], probe[:, 1])
        probe = np.column_stack([x, y])
        if not np.all(np.isfinite(probe)):
            raise InputError.coded(
                "CRS_OUT_OF_RANGE", "The layer's coordinates ({minx:.6g}, {miny:.6g}) to ({maxx:.6g}, {maxy:.6g}) "
                "lie outside what its CRS {crs} can project: set the layer's true CRS (Layer Properties > Source).",
                minx=minx, miny=miny, maxx=maxx, maxy=maxy, crs=in_crs.name)
    if _is_metric(in_crs) and scale_error(in_crs, probe) <= MAX_SCALE_ERROR:
        return LocalFrame(in_crs, in_crs)
    cx, cy = probe[0]
    return LocalFrame(in_crs, utm_crs_for(float(cx), float(cy)))


def polygon_parts(geom: BaseGeometry | None) -> list[Polygon]:
    """The polygons in any geometry (collections walked), empty ones dropped."""
    if geom is None or geom.is_empty:
        return []
    if isinstance(geom, Polygon):
        return [geom]
    if isinstance(geom, MultiPolygon):
        return [p for p in geom.geoms if not p.is_empty]
    if hasattr(geom, "geoms"):
        out: list[Polygon] = []
        for g in geom.geoms:
            out.extend(polygon_parts(g))
        return out
    return []


def as_multipolygon(geom: BaseGeometry | None, min_area: float = MIN_PART_AREA) -> MultiPolygon:
    """The polygon parts of ``geom`` larger than ``min_area`` (m² in the local frame)."""
    parts = [p for p in polygon_parts(geom) if p.area > min_area]
    return MultiPolygon(parts)


# ---------------------------------------------------------------------------- circles and hulls


def _circle_two(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, float]:
    c = (a + b) / 2.0
    return c, float(np.hypot(*(a - c)))


def _circle_three(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> tuple[np.ndarray, float]:
    bx, by = b - a
    cx, cy = c - a
    d = 2.0 * (bx * cy - by * cx)
    if abs(d) < 1e-12 * max(1.0, bx * bx + by * by + cx * cx + cy * cy):
        pairs = [_circle_two(a, b), _circle_two(a, c), _circle_two(b, c)]
        return max(pairs, key=lambda t: t[1])
    ux = (cy * (bx * bx + by * by) - by * (cx * cx + cy * cy)) / d
    uy = (bx * (cx * cx + cy * cy) - cx * (bx * bx + by * by)) / d
    centre = a + np.array([ux, uy])
    return centre, float(math.hypot(ux, uy))


def min_enclosing_circle(points: np.ndarray) -> tuple[Point, float]:
    """Smallest circle holding every point (Welzl's algorithm, iterative, deterministic order).

    Returns
    -------
    (centre, radius); the radius is at least the farthest distance from the centre to a point.
    """
    pts = np.unique(np.asarray(points, dtype=float).reshape(-1, 2), axis=0)
    if len(pts) == 0:
        raise ValueError("no points")
    pts = pts[np.random.default_rng(0).permutation(len(pts))]
    eps = 1e-9

    def outside(p: np.ndarray, c: np.ndarray, r: float) -> bool:
        return float(np.hypot(*(p - c))) > r * (1.0 + 1e-12) + eps

    c, r = pts[0].copy(), 0.0
    for i in range(1, len(pts)):
        if not outside(pts[i], c, r):
            continue
        c, r = pts[i].copy(), 0.0
        for j in range(i):
            if not outside(pts[j], c, r):
                continue
            c, r = _circle_two(pts[i], pts[j])
            for k in range(j):
                if outside(pts[k], c, r):
                    c, r = _circle_three(pts[i], pts[j], pts[k])
    r = float(np.max(np.hypot(*(pts - c).T)))
    return (float(c[0]), float(c[1])), r


def hull_points(geom: BaseGeometry) -> np.ndarray:
    """The vertices of the convex hull of ``geom``, (n, 2)."""
    hull = geom.convex_hull
    return shapely.get_coordinates(hull)


@dataclass(frozen=True)
class CleanResult:
    geometry: MultiPolygon
    repaired: bool
    note: str = ""


#: The English of the error for a feature whose repair leaves no area (code NO_AREA_LEFT).
NO_AREA_LEFT_TEMPLATE = ("{label} has no area left after repair (self-intersecting or collapsed ring): redraw it "
                         "(Vertex tool / Check Geometries) and run again.")


def clean_polygon(geom: BaseGeometry | None, label: str) -> CleanResult:
    """A valid (multi)polygon from a feature geometry, or a :class:`GeometryError`.

    ``label`` names the feature in messages (e.g. "FIELDS feature 12"). Z/M values are
    dropped; invalid rings are repaired with ``make_valid`` and the repair is reported;
    a geometry with no area left after repair is rejected.
    """
    if geom is None or geom.is_empty:
        raise GeometryError.coded("POLYGON_EMPTY", "{label} has no geometry: delete the feature or draw its polygon.",
                                  label=label)
    if geom.has_z:
        geom = shapely.force_2d(geom)
    if not polygon_parts(geom) and geom.geom_type not in ("Polygon", "MultiPolygon"):
        raise GeometryError.coded("NOT_A_POLYGON", "{label} is a {type}, not a polygon: use a polygon layer for "
                                  "fields and obstacles.", label=label, type=geom.geom_type)
    repaired = False
    note = ""
    # Layer units may be degrees: drop repair debris relative to the feature's own size.
    min_area = 1e-9 * max(p.area for p in polygon_parts(geom)) if polygon_parts(geom) else 0.0
    if not geom.is_valid:
        reason = shapely.is_valid_reason(geom)
        fixed = shapely.make_valid(geom)
        repaired = True
        before = sum(p.area for p in polygon_parts(geom))
        out = as_multipolygon(fixed, min_area)
        note = coded("REPAIRED", "{label}: invalid geometry ({reason}) repaired; area {before:,.1f} -> {after:,.1f} "
                     "in layer units", label=label, reason=reason, before=before, after=out.area)
    else:
        out = as_multipolygon(geom, min_area)
    if out.is_empty or out.area <= 0.0:
        raise GeometryError.coded("NO_AREA_LEFT", NO_AREA_LEFT_TEMPLATE, label=label)
    return CleanResult(out, repaired, note)


def sprayable(fields: BaseGeometry, obstacles: BaseGeometry | None = None) -> MultiPolygon:
    """Fields minus obstacles (holes of the fields stay holes)."""
    area = fields
    if obstacles is not None and not obstacles.is_empty:
        area = area.difference(obstacles)
    return as_multipolygon(area)


def coverable(area: BaseGeometry, swath_width: float) -> BaseGeometry:
    """What a swath can reach without spraying outside: the opening of ``area`` by a
    disc of half a swath (buffer -w/2, then +w/2)."""
    r = swath_width / 2.0
    return area.buffer(-r, quad_segs=16).buffer(r, quad_segs=16)


@dataclass(frozen=True)
class FieldArea:
    """One field feature, ready to plan: local frame, obstacles and holes subtracted."""

    fid: int | str
    outline: MultiPolygon  # the field as drawn (holes kept), local frame
    sprayable: MultiPolygon  # outline minus obstacles; may be empty


@dataclass(frozen=True)
class Farm:
    frame: LocalFrame
    fields: tuple[FieldArea, ...]
    obstacles: MultiPolygon  # local frame
    notes: tuple[str, ...] = ()  # repairs and other remarks for the user
    no_fly: tuple[BaseGeometry, ...] = ()  # NO_FLY polygons, local frame, as drawn (not grown)

    @property
    def sprayable(self) -> MultiPolygon:
        return as_multipolygon(shapely.union_all([f.sprayable for f in self.fields if not f.sprayable.is_empty]))

    @property
    def area(self) -> float:
        return float(sum(f.sprayable.area for f in self.fields))


def prepare_farm(
    fields: Sequence[tuple[int | str, BaseGeometry | None]],
    obstacles: Sequence[tuple[int | str, BaseGeometry | None]] = (),
    *,
    crs: str | CRS | None,
    fields_name: str = "FIELDS",
    obstacles_name: str = "OBSTACLES",
    no_fly: Sequence[tuple[int | str, BaseGeometry | None]] = (),
    no_fly_grow: float = 0.0,
    no_fly_name: str = "NO_FLY",
) -> Farm:
    """Clean, project and subtract: the common first step of every stage.

    ``fields``, ``obstacles`` and ``no_fly`` are (feature id, geometry in ``crs``) pairs. Invalid
    rings are repaired and reported in ``notes``; unrepairable ones raise :class:`GeometryError`
    naming the layer and feature. Multipart fields stay one field. No-fly areas grown by
    ``no_fly_grow`` m (CLEARANCE) are not sprayed either; unlike obstacles, no UAV flies over them.
    """
    if not fields:
        raise InputError.coded("NO_FIELDS", "The {layer} layer has no features: add at least one field polygon.",
                               layer=fields_name)
    cleaned: list[tuple[int | str, MultiPolygon]] = []
    notes: list[str] = []
    for fid, g in fields:
        res = clean_polygon(g, feature_label(fields_name, fid))
        if res.note:
            notes.append(res.note)
        cleaned.append((fid, res.geometry))
    obs: list[MultiPolygon] = []
    for fid, g in obstacles:
        res = clean_polygon(g, feature_label(obstacles_name, fid))
        if res.note:
            notes.append(res.note)
        obs.append(res.geometry)
    frame = local_frame(crs, [g for _, g in cleaned])

    def local(g: MultiPolygon, label: str) -> MultiPolygon:
        out = frame.to_local(g)
        out = as_multipolygon(out if out.is_valid else shapely.make_valid(out))
        # Collinear slivers are "valid" (1e-17 deg²) and keep a few cm² after projection:
        # a part whose mean width (2·area/perimeter) is under 1 cm is no field.
        out = MultiPolygon([p for p in out.geoms if 2.0 * p.area / p.length >= 0.01])
        if out.is_empty:  # a sliver of collinear points is "valid" with an area of 1e-17 deg²
            raise GeometryError.coded("NO_AREA_LEFT", NO_AREA_LEFT_TEMPLATE, label=label)
        return out

    obs_local = (
        as_multipolygon(shapely.union_all([local(o, feature_label(obstacles_name, fid))
                                           for (fid, _), o in zip(obstacles, obs)]))
        if obs else MultiPolygon()
    )
    nf_local: list[BaseGeometry] = []
    for fid, g in no_fly:
        res = clean_polygon(g, feature_label(no_fly_name, fid))
        if res.note:
            notes.append(res.note)
        nf_local.append(local(res.geometry, feature_label(no_fly_name, fid)))
    blocks = list(obs_local.geoms) + [
        p for g in nf_local for p in as_multipolygon(
            g.buffer(no_fly_grow, join_style="mitre", mitre_limit=2.0) if no_fly_grow > 0 else g).geoms]
    tree = shapely.STRtree(blocks) if blocks else None
    areas: list[FieldArea] = []
    for fid, g in cleaned:
        gl = local(g, f"{fields_name} feature {fid}")
        spray = gl
        if tree is not None:
            hits = tree.query(gl, predicate="intersects")
            if len(hits):
                spray = as_multipolygon(gl.difference(shapely.union_all(tree.geometries.take(hits))))
        areas.append(FieldArea(fid, gl, spray))
    return Farm(frame, tuple(areas), obs_local, tuple(notes), tuple(nf_local))
