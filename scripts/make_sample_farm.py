#!/usr/bin/env python3
"""Make the synthetic Niigata-like paddy farm used by the tests (``tests/data/sample_farm``).

The farm imitates the Echigo plain near 37.8 N 138.9 E: paddies of about 30 m x 100 m
(0.3 ha) up to about 100 m x 135 m, laid out in columns on a slightly rotated grid.
Each column has a farm road (``track``) on one long side and an irrigation ditch on the
other, the usual Japanese consolidation pattern (road | column | ditch | column | road);
a cross track splits the columns into a south and a north block. A prefectural road
(``tertiary``) runs along the south, a curved village road (``unclassified``) along the
north, a village cuts the south-west corner and a river embankment (with a ``track`` on
its crest) cuts the east side, so the outer edge is irregular. Levee paths between
paddies are ``footway`` (a car may not use them).

Everything is built in a local frame (metres; u across the columns, along a paddy's long
side; v along the columns, across the paddies), rotated onto UTM zone 54N (EPSG:32654) and written as
RFC 7946 GeoJSON (lon/lat, 1e-7 degree, sorted keys, stable order) so that the same seed
regenerates byte-identical files.

Usage::

    python scripts/make_sample_farm.py [--out tests/data/sample_farm] [--seed 2020]
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import shapely
import shapely.affinity
import shapely.ops
from pyproj import Transformer
from shapely.geometry import LineString, MultiPolygon, Point, Polygon, box
from shapely.geometry.base import BaseGeometry
from shapely.ops import split

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_OUT = ROOT / "tests" / "data" / "sample_farm"
DEFAULT_SEED = 2020

#: Where the farm's centre lies (lon, lat) and the metric CRS it is built in.
CENTRE_LONLAT = (138.9, 37.8)
LOCAL_CRS = "EPSG:32654"
#: Counter-clockwise rotation of the paddy grid from grid east, degrees.
GRID_ROTATION_DEG = 13.0
#: Field area the north road's position is tuned to (the paper's farm: 617,210 m²).
TARGET_AREA_M2 = 620_000.0
AREA_RANGE_M2 = (600_000.0, 640_000.0)
FIELD_COUNT_RANGE = (40, 80)

N_COLUMNS = 7
COLUMN_LENGTH_M = (105.0, 135.0)  # a paddy's long side (u)
#: Short sides (v) of paddies, m, and how often each occurs.
PADDY_WIDTHS_M = (30.0, 45.0, 60.0, 75.0, 90.0, 100.0)
PADDY_WIDTH_P = (0.06, 0.06, 0.10, 0.14, 0.26, 0.38)
LEVEE_M = 1.0  # gap between neighbouring paddies of a column (a levee, "aze")
DITCH_GAP_M = 2.0  # gap between two columns that share a ditch
SHOULDER_M = 0.5  # grass verge between a road's carriageway and a paddy
CROSS_TRACK_V = 372.0  # centre line of the track between the south and the north block
MIN_FIELD_M2 = 2_000.0  # smaller remains of a cut paddy are left as verge
MIN_FIELD_WIDTH_M = 12.0  # ... and so are slivers narrower than this

WIDTH_M = {"tertiary": 7.0, "unclassified": 5.0, "track": 4.0, "footway": 1.0}
DRIVABLE = ("tertiary", "unclassified", "track")
SNAP_M = 1e-6  # two road vertices this close are one node


# --------------------------------------------------------------------------- roads
@dataclass
class Way:
    """A road centre line being built (local uv metres), OSM-way-like."""

    highway: str
    coords: list[tuple[float, float]]
    name: str = ""
    trim: str = "none"  # "start", "end", "both": drop the overhang past the first/last junction
    junctions: set[tuple[float, float]] = field(default_factory=set)

    @property
    def line(self) -> LineString:
        return LineString(self.coords)


def _near_vertex(coords: list[tuple[float, float]], p: tuple[float, float]) -> tuple[float, float] | None:
    for c in coords:
        if math.hypot(c[0] - p[0], c[1] - p[1]) <= SNAP_M:
            return c
    return None


def _insert_vertex(way: Way, p: tuple[float, float]) -> None:
    """Make ``p`` a vertex of ``way`` (on the segment nearest to it)."""
    if _near_vertex(way.coords, p) == p:
        way.junctions.add(p)
        return
    if _near_vertex(way.coords, p) is not None:
        raise RuntimeError(f"two junctions closer than {SNAP_M} m on a {way.highway}")
    pt = Point(p)
    best = min(
        range(len(way.coords) - 1),
        key=lambda i: LineString(way.coords[i : i + 2]).distance(pt),
    )
    way.coords.insert(best + 1, p)
    way.junctions.add(p)


def node_ways(ways: list[Way]) -> None:
    """Give every pair of crossing ways a shared vertex at each crossing, as OSM ways
    share nodes, then cut the overhangs the builder marked with ``trim``."""
    for i in range(len(ways)):
        for j in range(i + 1, len(ways)):
            a, b = ways[i], ways[j]
            inter = a.line.intersection(b.line)
            if inter.is_empty:
                continue
            if inter.geom_type not in ("Point", "MultiPoint"):
                raise RuntimeError(f"{a.highway} and {b.highway} overlap along a line")
            for g in getattr(inter, "geoms", [inter]):
                p = (g.x, g.y)
                q = _near_vertex(a.coords, p) or _near_vertex(b.coords, p) or p
                _insert_vertex(a, q)
                _insert_vertex(b, q)
    for w in ways:
        idx = [k for k, c in enumerate(w.coords) if c in w.junctions]
        if not idx:
            raise RuntimeError(f"a {w.highway} meets no other road")
        lo = idx[0] if w.trim in ("start", "both") else 0
        hi = idx[-1] if w.trim in ("end", "both") else len(w.coords) - 1
        w.coords = w.coords[lo : hi + 1]


def _polyline(u: np.ndarray, v: np.ndarray) -> list[tuple[float, float]]:
    return [(float(a), float(b)) for a, b in zip(u, v)]


# --------------------------------------------------------------------------- layout
@dataclass(frozen=True)
class Layout:
    """The seed-drawn skeleton of the farm (local uv metres)."""

    road_bounds: tuple[float, ...]  # u of track centre lines (west side of even columns)
    columns: tuple[tuple[float, float], ...]  # (u0, u1) of each column's paddies
    road_side: tuple[str, ...]  # "west" / "east": where each column's track is
    plots: tuple[tuple[int, int, float, float], ...]  # (column, block, v0, v1)
    river_phase: float
    village_radius: tuple[float, ...]


def draw_layout(rng: np.random.Generator) -> Layout:
    gaps = [5.0 + 2 * SHOULDER_M if k % 2 == 0 else DITCH_GAP_M for k in range(N_COLUMNS + 1)]
    # gaps[k] is the strip at boundary k; even boundaries carry a 4 m track.
    u = 0.0
    columns = []
    bounds = [0.0]
    for c in range(N_COLUMNS):
        length = float(rng.uniform(*COLUMN_LENGTH_M))
        u0 = u + gaps[c] / 2.0
        u1 = u0 + length
        columns.append((u0, u1))
        u = u1 + gaps[c + 1] / 2.0
        bounds.append(u)
    road_bounds = tuple(bounds[k] for k in range(0, N_COLUMNS + 1, 2))
    road_side = tuple("west" if c % 2 == 0 else "east" for c in range(N_COLUMNS))
    half = WIDTH_M["track"] / 2.0 + SHOULDER_M
    blocks = [(-40.0, CROSS_TRACK_V - half), (CROSS_TRACK_V + half, 1100.0)]
    plots = []
    for c in range(N_COLUMNS):
        for b, (v0, v1) in enumerate(blocks):
            # A column's paddies are laid from the cross track outwards so that the
            # cut edges (tertiary road, north road) get the odd remainders.
            v = v1 if b == 0 else v0
            while (v > v0 + 20.0) if b == 0 else (v < v1 - 20.0):
                w = float(rng.choice(PADDY_WIDTHS_M, p=PADDY_WIDTH_P)) + float(rng.uniform(-2.5, 2.5))
                if b == 0:
                    plots.append((c, b, max(v0, v - w), v))
                    v -= w + LEVEE_M
                else:
                    plots.append((c, b, v, min(v1, v + w)))
                    v += w + LEVEE_M
    plots.sort(key=lambda t: (t[0], t[2]))
    return Layout(
        road_bounds=road_bounds,
        columns=tuple(columns),
        road_side=road_side,
        plots=tuple(plots),
        river_phase=float(rng.uniform(0.0, 2 * math.pi)),
        village_radius=tuple(float(x) for x in rng.uniform(0.85, 1.15, size=9)),
    )


def north_road(offset: float) -> Way:
    u = np.linspace(-260.0, 1000.0, 64)
    v = offset + 28.0 * np.sin(2 * math.pi * (u + 120.0) / 820.0) + 0.045 * u
    return Way("unclassified", _polyline(u, v), name="Kamishinden road", trim="end")


def tertiary_road() -> Way:
    # Straight, a few degrees off the paddy grid: the southern paddies end as trapezoids.
    return Way("tertiary", [(-320.0, -16.0), (1350.0, 47.0)], name="Prefectural Route 46")


def river_bank(layout: Layout) -> Way:
    # The river runs north-north-west: it leaves the easternmost column whole in the
    # south and eats two thirds of it in the north, meandering as it goes.
    b6 = layout.road_bounds[-1]
    length = layout.columns[-1][1] - layout.columns[-1][0]
    v = np.linspace(-80.0, 1060.0, 58)
    u = (
        b6
        + 30.0
        + 0.9 * (length + 10.0) * (1.0 - v / 950.0)
        + 22.0 * (1.0 + np.sin(math.pi * v / 430.0 + layout.river_phase))
    )
    return Way("track", _polyline(u, v), name="Shinkawa embankment", trim="both")


def village_polygon(layout: Layout) -> Polygon:
    phi = np.linspace(0.0, 2 * math.pi, len(layout.village_radius), endpoint=False)
    r = np.asarray(layout.village_radius)
    # A smooth closed curve through the jittered radii (periodic interpolation).
    t = np.linspace(0.0, 2 * math.pi, 96, endpoint=False)
    rr = np.interp(t, np.r_[phi, 2 * math.pi], np.r_[r, r[0]], period=2 * math.pi)
    cu, cv, ru, rv = -95.0, 150.0, 165.0, 190.0
    return (
        Polygon(zip(cu + ru * rr * np.cos(t), cv + rv * rr * np.sin(t)))
        .buffer(12.0)
        .buffer(-12.0)
        .simplify(0.5)
    )


def village_road() -> Way:
    pts = [(-150.0, -40.0), (-128.0, 40.0), (-96.0, 118.0), (-70.0, 190.0), (-38.0, 262.0), (12.0, 300.0)]
    return Way("unclassified", pts, name="Shimomura village road", trim="both")


YARD_UV = (-38.0, 262.0)  # the farm yard (depot) is on this vertex of the village road


def _side_of(line: Way, ref: tuple[float, float]) -> Polygon:
    """The part of a large box on the side of ``line`` that contains ``ref``."""
    big = box(-2000.0, -2000.0, 3000.0, 3000.0)
    ext = LineString(line.coords)
    # Extend the ends so the line cuts the box in two.
    (x0, y0), (x1, y1) = ext.coords[0], ext.coords[1]
    (xa, ya), (xb, yb) = ext.coords[-2], ext.coords[-1]
    d0 = np.array([x0 - x1, y0 - y1]) / math.hypot(x0 - x1, y0 - y1)
    d1 = np.array([xb - xa, yb - ya]) / math.hypot(xb - xa, yb - ya)
    long = LineString(
        [tuple(np.array([x0, y0]) + 6000 * d0), *ext.coords, tuple(np.array([xb, yb]) + 6000 * d1)]
    )
    for part in split(big, long).geoms:
        if part.contains(Point(ref)):
            return part
    raise RuntimeError("reference point on the cutting line")


# --------------------------------------------------------------------------- farm
@dataclass
class Farm:
    fields: list[tuple[BaseGeometry, str]]  # (geometry, note) in uv metres
    obstacles: list[tuple[Polygon, str]]  # (geometry, kind)
    ways: list[Way]
    depot: tuple[float, float]
    river: Polygon
    village: Polygon
    north_offset: float


def _pieces(geom: BaseGeometry) -> list[Polygon]:
    parts = [g for g in getattr(geom, "geoms", [geom]) if isinstance(g, Polygon)]
    keep = []
    for p in parts:
        # Cuts by curved strips leave centimetre-short edges at corners: drop those vertices.
        p = p.simplify(0.2)
        # An opening by half the minimum width removes slivers and needle tips.
        core = p.buffer(-MIN_FIELD_WIDTH_M / 2.0, join_style="mitre")
        if p.area >= MIN_FIELD_M2 and not core.is_empty:
            keep.append(p)
    return keep


def _rect(u0: float, v0: float, u1: float, v1: float) -> Polygon:
    return box(min(u0, u1), min(v0, v1), max(u0, u1), max(v0, v1))


def build_farm(seed: int, north_offset: float | None = None) -> Farm:
    """The whole farm for ``seed``; the north road's offset is tuned to the target area
    unless given."""
    if north_offset is None:
        lo, hi = 500.0, 1000.0
        for _ in range(30):
            mid = 0.5 * (lo + hi)
            area = sum(g.area for g, _ in build_farm(seed, mid).fields)
            lo, hi = (mid, hi) if area < TARGET_AREA_M2 else (lo, mid)
        north_offset = round(0.5 * (lo + hi), 3)
    rng = np.random.default_rng(seed)
    layout = draw_layout(rng)

    tert = tertiary_road()
    north = north_road(north_offset)
    bank = river_bank(layout)
    vroad = village_road()
    village = village_polygon(layout)
    tracks = [Way("track", [(u, -60.0), (u, 1200.0)], trim="both") for u in layout.road_bounds]
    cross = Way("track", [(-30.0, CROSS_TRACK_V), (1100.0, CROSS_TRACK_V)], trim="both")

    region = _side_of(tert, (300.0, 200.0)).intersection(_side_of(north, (300.0, 200.0)))
    river_side = _side_of(bank, (1500.0, 300.0))
    region = region.difference(river_side)
    # Only for pictures: the water between the embankment and a far bank 110 m on.
    river = river_side.difference(LineString(bank.coords).buffer(14.0, cap_style="flat")).intersection(
        LineString(bank.coords).buffer(124.0, cap_style="flat")
    )
    outside = village.buffer(3.0, join_style="mitre")

    # ---- roads (noded before the strips are cut out of the paddies)
    ways = [tert, north, vroad, bank, *tracks, cross]
    node_ways(ways)
    strips = shapely.union_all(
        [
            w.line.buffer(WIDTH_M[w.highway] / 2.0 + SHOULDER_M, cap_style="flat", join_style="mitre")
            for w in ways
        ]
        + [LineString(bank.coords).buffer(6.0, cap_style="flat", join_style="mitre")]  # embankment slopes
    )
    allowed = region.difference(strips).difference(outside)

    # ---- paddies
    paddies: list[dict] = []
    for c, b, v0, v1 in layout.plots:
        u0, u1 = layout.columns[c]
        cut = _rect(u0, v0, u1, v1).intersection(allowed)
        for p in _pieces(cut):
            paddies.append({"geom": p, "col": c, "block": b, "v0": v0, "v1": v1, "note": ""})

    def whole(p: dict) -> bool:
        u0, u1 = layout.columns[p["col"]]
        return abs(p["geom"].area - (u1 - u0) * (p["v1"] - p["v0"])) < 1e-6

    inner = [k for k, p in enumerate(paddies) if whole(p) and 2 <= p["col"] <= 4]
    used: set[int] = set()

    # L-shaped field: a paddy takes over the ditch-side part of its northern neighbour.
    for k in inner:
        nxt = k + 1
        same = nxt < len(paddies) and (paddies[nxt]["col"], paddies[nxt]["block"]) == (
            paddies[k]["col"],
            paddies[k]["block"],
        )
        if same and nxt in inner:
            a, b = paddies[k], paddies[nxt]
            u0, u1 = layout.columns[a["col"]]
            split_u = u0 + 0.45 * (u1 - u0) if layout.road_side[a["col"]] == "east" else u1 - 0.45 * (u1 - u0)
            ditch_u = u0 if layout.road_side[a["col"]] == "east" else u1
            foot = _rect(ditch_u, a["v1"], split_u, b["v1"])
            rest_u = split_u + (LEVEE_M if ditch_u < split_u else -LEVEE_M)
            road_u = u1 if ditch_u == u0 else u0
            a["geom"] = shapely.union_all([a["geom"], foot]).normalize()
            a["note"] = "L-shaped"
            b["geom"] = _rect(rest_u, b["v0"], road_u, b["v1"])
            b["note"] = "cut by the L-shaped neighbour"
            used |= {k, nxt}
            break

    # Multi-part field: one owner's paddies on both sides of a shared ditch.
    for k in inner:
        a = paddies[k]
        if k in used or layout.road_side[a["col"]] != "west":
            continue  # the column east of a "west" column shares its ditch
        cand = [
            j
            for j in inner
            if j not in used and paddies[j]["col"] == a["col"] + 1 and paddies[j]["block"] == a["block"]
        ]
        cand = [j for j in cand if min(a["v1"], paddies[j]["v1"]) - max(a["v0"], paddies[j]["v0"]) > 20.0]
        if cand:
            j = cand[0]
            a["geom"] = MultiPolygon([a["geom"], paddies[j]["geom"]])
            a["note"] = "two parts across a ditch"
            paddies[j]["geom"] = None
            used |= {k, j}
            break
    paddies = [p for p in paddies if p["geom"] is not None]

    # Holes: a grave plot and an electricity pylon base left standing in two paddies.
    big = [p for p in paddies if p["note"] == "" and whole(p) and p["v1"] - p["v0"] > 70]
    hole_hosts = [big[int(i)] for i in rng.choice(len(big), size=2, replace=False)]
    for p, (du, dv, kind) in zip(hole_hosts, [(7.0, 9.0, "grave plot"), (9.0, 9.0, "pylon base")]):
        g = p["geom"]
        minx, miny, maxx, maxy = g.bounds
        cu = float(rng.uniform(minx + 20, maxx - 20))
        cv = float(rng.uniform(miny + 20, maxy - 20))
        hole = shapely.affinity.rotate(
            _rect(cu - du / 2, cv - dv / 2, cu + du / 2, cv + dv / 2), float(rng.uniform(0, 90))
        )
        p["geom"] = g.difference(hole)
        p["note"] = f"hole: {kind}"

    # ---- obstacles (no-spray areas inside or overlapping a paddy)
    free = [p for p in paddies if p["note"] == "" and whole(p)]
    order = [free[int(i)] for i in rng.permutation(len(free))]
    obstacles: list[tuple[Polygon, str]] = []
    hosts: list[dict] = []

    def take(pred) -> dict:
        for p in order:
            if p not in hosts and pred(p):
                hosts.append(p)
                return p
        raise RuntimeError("no paddy left to host an obstacle")

    # Pump station: on the ditch side of a paddy, half over the ditch.
    p = take(lambda p: p["col"] in (1, 3, 5))
    u0, u1 = layout.columns[p["col"]]
    du = u0 if layout.road_side[p["col"]] == "east" else u1
    vm = p["v0"] + 6.0
    obstacles.append((_rect(du - 4.0, vm - 5.0, du + 4.0, vm + 5.0), "pump_station"))
    # Warehouse: in the road-side corner of a paddy.
    p = take(lambda p: p["v1"] - p["v0"] >= 40)
    u0, u1 = layout.columns[p["col"]]
    ru = u0 + 3.0 if layout.road_side[p["col"]] == "west" else u1 - 27.0
    obstacles.append((_rect(ru, p["v0"] + 3.0, ru + 24.0, p["v0"] + 18.0), "warehouse"))
    # Pond: an irrigation pond inside a large paddy.
    p = take(lambda p: p["v1"] - p["v0"] >= 80)
    u0, u1 = layout.columns[p["col"]]
    c = Point(0.5 * (u0 + u1) + float(rng.uniform(-15, 15)), 0.5 * (p["v0"] + p["v1"]))
    pond = shapely.affinity.scale(c.buffer(1.0, quad_segs=8), 17.0, 11.0)
    obstacles.append((shapely.affinity.rotate(pond, float(rng.uniform(-30, 30))), "pond"))
    # House plot at the village edge, overlapping a paddy near the village centre; slid
    # into the paddy until it is clear of the road strips.
    vc = village.centroid
    house = None
    for near in sorted(
        (p for p in paddies if p["note"] == "" and p not in hosts), key=lambda p: p["geom"].distance(vc)
    )[:6]:
        edge = np.array(shapely.ops.nearest_points(near["geom"], vc)[0].coords[0])
        inward = np.array(near["geom"].centroid.coords[0]) - edge
        for t in np.linspace(0.0, 0.5, 51):
            x, y = edge + t * inward
            house = _rect(x - 12.0, y - 10.0, x + 12.0, y + 10.0)
            if not house.intersects(strips):
                break
            house = None
        if house is not None:
            break
    if house is None:
        raise RuntimeError("no room for the house plot by the village")
    obstacles.append((house, "house"))
    hosts.append(near)

    # ---- footways: levee paths between two whole paddies, from the track to the ditch
    # (placed once the paddies are known)
    footway_plan = []
    hosts_ids = {id(h) for h in hosts}
    levees = []
    for a, b in zip(paddies, paddies[1:]):
        neighbours = abs(b["v0"] - a["v1"] - LEVEE_M) < 1e-6  # not two apart (a paddy taken away)
        if neighbours and a["col"] == b["col"] and a["block"] == b["block"] and whole(a) and whole(b):
            if a["note"] == b["note"] == "" and id(a) not in hosts_ids and id(b) not in hosts_ids:
                levees.append((a["col"], 0.5 * (a["v1"] + b["v0"])))
    for i in sorted(rng.choice(len(levees), size=min(10, len(levees)), replace=False)):
        col, v = levees[int(i)]
        u0, u1 = layout.columns[col]
        road_u = layout.road_bounds[(col + 1) // 2]
        ditch_u = u1 + DITCH_GAP_M / 2.0 if layout.road_side[col] == "west" else u0 - DITCH_GAP_M / 2.0
        step = 1.0 if ditch_u > road_u else -1.0
        footway_plan.append(
            Way("footway", [(road_u - 2.0 * step, v), (ditch_u - 0.2 * step, v)], trim="start")
        )
    ways.extend(footway_plan)
    node_ways(ways)

    # Numbered column by column from the south-west, as a farmer walks them.
    paddies.sort(key=lambda p: (p["col"], p["geom"].bounds[1]))
    fields = [(p["geom"], p["note"]) for p in paddies]
    return Farm(
        fields=fields,
        obstacles=obstacles,
        ways=ways,
        depot=YARD_UV,
        river=river,
        village=village,
        north_offset=north_offset,
    )


# --------------------------------------------------------------------------- output
def _to_utm() -> tuple[float, float, float, float]:
    tr = Transformer.from_crs("EPSG:4326", LOCAL_CRS, always_xy=True)
    cx, cy = tr.transform(*CENTRE_LONLAT)
    th = math.radians(GRID_ROTATION_DEG)
    return float(cx), float(cy), math.cos(th), math.sin(th)


#: Rough centre of the farm in the uv frame (moved onto CENTRE_LONLAT).
UV_CENTRE = (400.0, 380.0)


def uv_to_lonlat(geom: BaseGeometry) -> BaseGeometry:
    cx, cy, c, s = _to_utm()
    tr = Transformer.from_crs(LOCAL_CRS, "EPSG:4326", always_xy=True)

    def fn(xy: np.ndarray) -> np.ndarray:
        u = xy[:, 0] - UV_CENTRE[0]
        v = xy[:, 1] - UV_CENTRE[1]
        lon, lat = tr.transform(cx + c * u - s * v, cy + s * u + c * v)
        return np.round(np.column_stack([lon, lat]), 7)

    return shapely.transform(geom, fn)


def _feature(geom: BaseGeometry, props: dict) -> dict:
    if geom.geom_type in ("Polygon", "MultiPolygon"):
        geom = shapely.orient_polygons(geom)  # RFC 7946: exteriors counter-clockwise
    gj = shapely.geometry.mapping(geom)

    def lists(x):
        return (
            [lists(y) for y in x] if isinstance(x, list | tuple) and not isinstance(x[0], float) else list(x)
        )

    return {
        "type": "Feature",
        "geometry": {"type": gj["type"], "coordinates": lists(gj["coordinates"])},
        "properties": props,
    }


def _collection_text(features: list[dict]) -> str:
    rows = ",\n".join(json.dumps(f, sort_keys=True, separators=(",", ":")) for f in features)
    return '{"features":[\n' + rows + '\n],"type":"FeatureCollection"}\n'


def no_fly_areas(farm: Farm) -> list[tuple[Polygon, str]]:
    """Buildings no UAV may cross (issue 10's NO_FLY), drawn from the layout, no random draw: the
    village's houses (10 m x 8 m on a 32 m grid, at least 8 m inside the village and clear of the
    village road), the farm yard's barn beside the depot, and a machine shed standing in the
    largest paddy (which makes it a hole the trails go round)."""
    out: list[tuple[Polygon, str]] = []
    inner = farm.village.buffer(-8.0)
    road = village_road().line.buffer(12.0)
    minx, miny, maxx, maxy = farm.village.bounds
    for u in np.arange(math.floor(minx / 32.0) * 32.0, maxx, 32.0):
        for v in np.arange(math.floor(miny / 32.0) * 32.0, maxy, 32.0):
            house = _rect(u - 5.0, v - 4.0, u + 5.0, v + 4.0)
            if inner.contains(house) and not house.intersects(road):
                out.append((house, "house"))
    du, dv = YARD_UV
    barn = _rect(du - 34.0, dv + 10.0, du - 16.0, dv + 22.0)  # west of the yard, off the road
    if not any(barn.intersects(g) for g, _ in farm.fields) and not barn.intersects(village_road().line.buffer(6.0)):
        out.append((barn, "barn"))
    big = max((g for g, _ in farm.fields), key=lambda g: g.area)
    c = big.representative_point()
    shed = _rect(c.x - 8.0, c.y - 6.0, c.x + 8.0, c.y + 6.0)
    if big.buffer(-15.0).contains(shed):
        out.append((shed, "machine shed"))
    return out


def farm_features(farm: Farm) -> dict[str, list[dict]]:
    """The five layers as GeoJSON feature lists (lon/lat)."""
    fields = farm.fields
    out = {
        "fields": [
            _feature(uv_to_lonlat(g), {"fid": i, "name": f"P-{i:02d}"}) for i, (g, _) in enumerate(fields, 1)
        ],
        "obstacles": [
            _feature(uv_to_lonlat(g), {"fid": i, "kind": k}) for i, (g, k) in enumerate(farm.obstacles, 1)
        ],
        "roads": [],
        "depot": [_feature(uv_to_lonlat(Point(farm.depot)), {"fid": 1, "name": "Farm yard (car depot)"})],
        "nofly": [_feature(uv_to_lonlat(g), {"fid": i, "kind": k}) for i, (g, k) in enumerate(no_fly_areas(farm), 1)],
    }
    for i, w in enumerate(farm.ways, 1):
        props = {"fid": 9_000_000 + i, "highway": w.highway}
        if w.name:
            props["name"] = w.name
        out["roads"].append(_feature(uv_to_lonlat(w.line), props))
    return out


def write_farm(out_dir: Path, seed: int) -> tuple[Farm, dict[str, list[dict]]]:
    farm = build_farm(seed)
    feats = farm_features(farm)
    out_dir.mkdir(parents=True, exist_ok=True)
    for name, fl in feats.items():
        (out_dir / f"{name}.geojson").write_text(_collection_text(fl), encoding="utf-8")
    return farm, feats


# --------------------------------------------------------------------------- checks
def drivable_components(road_features: list[dict]) -> int:
    """How many connected pieces the drivable network has (nodes = shared vertices)."""
    parent: dict[tuple[float, float], tuple[float, float]] = {}

    def find(a):
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    for f in road_features:
        if f["properties"]["highway"] not in DRIVABLE:
            continue
        pts = [tuple(c) for c in f["geometry"]["coordinates"]]
        for p in pts:
            parent.setdefault(p, p)
        for a, b in zip(pts, pts[1:]):
            parent[find(a)] = find(b)
    return len({find(p) for p in parent})


def summary(farm: Farm, feats: dict[str, list[dict]]) -> str:
    to_utm = Transformer.from_crs("EPSG:4326", LOCAL_CRS, always_xy=True)

    def utm(f):
        g = shapely.geometry.shape(f["geometry"])
        return shapely.transform(g, lambda xy: np.column_stack(to_utm.transform(xy[:, 0], xy[:, 1])))

    fields = [utm(f) for f in feats["fields"]]
    roads = [(f["properties"]["highway"], utm(f)) for f in feats["roads"]]
    drive = shapely.union_all([g for h, g in roads if h in DRIVABLE])
    holes = sum(len(p.interiors) for g in fields for p in getattr(g, "geoms", [g]))
    multi = sum(g.geom_type == "MultiPolygon" for g in fields)
    far = max(
        max(drive.distance(Point(xy)) for xy in p.exterior.coords)
        for g in fields
        for p in getattr(g, "geoms", [g])
    )
    areas = [g.area for g in fields]
    lines = [
        f"fields: {len(fields)} (total {sum(areas):,.0f} m², "
        f"smallest {min(areas):,.0f}, largest {max(areas):,.0f}; "
        f"{holes} holes, {multi} multi-part, {sum(n == 'L-shaped' for _, n in farm.fields)} L-shaped)",
        f"obstacles: {len(feats['obstacles'])} ("
        + ", ".join(f["properties"]["kind"] for f in feats["obstacles"])
        + ")",
    ]
    km: dict[str, float] = {}
    for h, g in roads:
        km[h] = km.get(h, 0.0) + g.length / 1000.0
    lines.append(
        "roads: " + ", ".join(f"{h} {km[h]:.2f} km" for h in ("tertiary", "unclassified", "track", "footway"))
    )
    ncomp = drivable_components(feats["roads"])
    lines.append(f"drivable network: {'connected' if ncomp == 1 else f'NOT connected ({ncomp} pieces)'}")
    lines.append(f"farthest field corner from a drivable road: {far:.0f} m")
    lines.append(f"north road offset: {farm.north_offset:.3f} m")
    return "\n".join(lines)


def problems(farm: Farm, feats: dict[str, list[dict]]) -> list[str]:
    """What is wrong with the farm as written (empty when it is fit for the tests)."""
    out = []
    total = sum(g.area for g, _ in farm.fields)
    if not AREA_RANGE_M2[0] <= total <= AREA_RANGE_M2[1]:
        out.append(f"field area {total:,.0f} m² is outside {AREA_RANGE_M2}")
    if not FIELD_COUNT_RANGE[0] <= len(farm.fields) <= FIELD_COUNT_RANGE[1]:
        out.append(f"{len(farm.fields)} fields, not within {FIELD_COUNT_RANGE}")
    for f in feats["fields"] + feats["obstacles"]:
        g = shapely.geometry.shape(f["geometry"])
        if not g.is_valid:
            out.append(f"feature {f['properties']} is invalid: {shapely.is_valid_reason(g)}")
    fields = [g for g, _ in farm.fields]
    tree = shapely.STRtree(fields)
    for i, j in zip(*tree.query(fields, predicate="intersects")):
        if i < j:
            out.append(f"fields {i + 1} and {j + 1} touch or overlap")
    union = shapely.union_all(fields)
    for w in farm.ways:
        if w.line.relate_pattern(union, "T********"):
            out.append(f"a {w.highway} runs through a field")
        if w.highway in DRIVABLE and w.line.distance(union) < WIDTH_M[w.highway] / 2.0:
            out.append(f"a {w.highway} is closer to a field than half its width")
    for g, kind in farm.obstacles:
        if g.intersection(union).area <= 0.0:
            out.append(f"the {kind} lies in no field")
        if any(g.intersects(w.line) for w in farm.ways if w.highway in DRIVABLE):
            out.append(f"the {kind} lies on a road")
    if not any(farm.depot in w.coords for w in farm.ways if w.highway in DRIVABLE):
        out.append("the depot is not a road vertex")
    if drivable_components(feats["roads"]) != 1:
        out.append("the drivable roads are not connected")
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=DEFAULT_OUT, help="output folder (default: %(default)s)")
    ap.add_argument("--seed", type=int, default=DEFAULT_SEED, help="random seed (default: %(default)s)")
    args = ap.parse_args(argv)
    farm, feats = write_farm(args.out, args.seed)
    print(f"wrote {', '.join(f'{n}.geojson' for n in feats)} to {args.out}")
    print(summary(farm, feats))
    bad = problems(farm, feats)
    for msg in bad:
        print(f"problem: {msg}", file=sys.stderr)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
