"""Small synthetic farms for tests (plain shapely, lon/lat near 37.8N 138.9E).

The real sample farm lives in tests/data/sample_farm; these are the few-field farms a
test can plan in seconds, with a road along them.
"""

from __future__ import annotations

from shapely.geometry import LineString, Point, Polygon, box

LON0, LAT0 = 138.9, 37.8
# metres per degree at 37.8N (a local approximation is all a test farm needs)
MX, MY = 88_000.0, 111_000.0


def ll(x: float, y: float) -> tuple[float, float]:
    """Local metres (east, north of LON0/LAT0) to lon/lat."""
    return (LON0 + x / MX, LAT0 + y / MY)


def ll_box(x0: float, y0: float, x1: float, y1: float) -> Polygon:
    return Polygon([ll(x0, y0), ll(x1, y0), ll(x1, y1), ll(x0, y1)])


def ll_line(*pts: tuple[float, float]) -> LineString:
    return LineString([ll(x, y) for x, y in pts])


def mini_farm(n_fields: int = 4, *, width: float = 90.0, depth: float = 70.0, gap: float = 5.0):
    """A row of ``n_fields`` paddies north of a track, a pump house in the first, a depot.

    Returns (fields, obstacles, roads, depot) with fields/obstacles as (fid, Polygon),
    roads as (LineString, highway) and depot a Point, all in EPSG:4326.
    """
    fields = []
    for i in range(n_fields):
        x0 = i * (width + gap)
        fields.append((i + 1, ll_box(x0, gap, x0 + width, gap + depth)))
    obstacles = [(1, ll_box(30, 30, 42, 40))]
    east = n_fields * (width + gap)
    roads = [
        (ll_line((-20, 0), (east / 2, 0), (east, 0)), "track"),
        (ll_line((east / 2, 0), (east / 2, -40)), "unclassified"),
        (ll_line((-20, 0), (-20, gap + depth)), "footway"),
    ]
    depot = Point(ll(east / 2, -40))
    return fields, obstacles, roads, depot


def shift(geom, dx: float, dy: float):
    from shapely import affinity

    return affinity.translate(geom, dx / MX, dy / MY)


__all__ = ["box", "ll", "ll_box", "ll_line", "mini_farm", "shift"]
