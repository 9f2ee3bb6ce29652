"""Trail generation (paper Section V): offset loops, centre passes, zigzag baseline, metrics."""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from shapely import affinity
from shapely.geometry import LineString, MultiPolygon, Point, Polygon, box

from coverage_planner.core.errors import Canceled, InputError
from coverage_planner.core.geometry import coverable, polygon_parts
from coverage_planner.core.progress import NullProgress
from coverage_planner.core.trails import (
    ARC_TOLERANCE,
    coverage_stats,
    offset_trails,
    trail_metrics,
    zigzag_trails,
)

W = 6.5
R = W / 2


# ---------------------------------------------------------------- shared invariant checkers


def assert_inside(area, trails, tol=1e-6):
    """No trail leaves the field or enters an obstacle (within ``tol`` m)."""
    grown = area.buffer(tol)
    for t in trails:
        line = LineString(t.coords)
        assert grown.covers(line), f"trail {t.trail_id} ({t.kind}) leaves the sprayable area"


def assert_covers(area, trails, *, coverage=0.99, overspray=0.002):
    cs = coverage_stats(area, trails, W)
    assert cs.coverage >= coverage, cs
    assert cs.overspray <= overspray, cs
    return cs


def loop_levels(area, trails):
    """Level k of every plain loop (``pull_corners=False``), from its distance to the area boundary
    (w/2 + k·w)."""
    boundary = area.boundary
    out = {}
    for t in trails:
        if t.kind != "loop":
            continue
        pts = shapely.points(np.asarray(t.coords))
        d = float(np.min(shapely.distance(pts, boundary)))
        k = round((d - R) / W)
        assert abs(d - (R + k * W)) < 0.05, f"loop {t.trail_id} at {d:.3f} m from the edge"
        out[t.trail_id] = k
    return out


def pulled_levels(area, trails):
    """Level k of every loop of ``offset_trails(area, W)``: that of the plain loop it was pulled from
    (pulling changes neither the number nor the order of the loops)."""
    plain = [t for t in offset_trails(area, W, pull_corners=False).trails if t.kind == "loop"]
    loops = [t for t in trails if t.kind == "loop"]
    assert len(loops) == len(plain)
    levels = loop_levels(area, plain)
    return {t.trail_id: levels[p.trail_id] for t, p in zip(loops, plain)}


def vertex_turns(coords):
    """Signed heading change (rad, left positive) at every vertex of a closed trail."""
    c = np.asarray(coords)[:-1]
    e = np.roll(c, -1, axis=0) - c
    h = np.arctan2(e[:, 1], e[:, 0])
    return (h - np.roll(h, 1) + np.pi) % (2 * np.pi) - np.pi


def assert_loops_one_swath_apart(area, trails, tol=0.05):
    """What "one swath apart" means with pulled corners.

    Level 0 lies half a swath from the boundary everywhere. Every vertex of a level-k loop (k >= 1)
    lies at most one swath (+ tol) from the level k-1 loops, and exactly one swath (± tol) but at its
    pulled corners: a pulled corner lies closer, turns left (a convex vertex), and each of its
    neighbours either lies one swath out (a knee, or the vertex it leans on) or is a pulled corner
    itself (two corners joined straight across a short edge). Returns the loops by level and the
    pulled corners by level (vertex, distance to the level before).
    """
    levels = pulled_levels(area, trails)
    by_level: dict[int, list] = {}
    pulled: dict[int, list] = {}
    for t in trails:
        if t.trail_id in levels:
            by_level.setdefault(levels[t.trail_id], []).append(t)
    for k, ts in sorted(by_level.items()):
        ref = area.boundary if k == 0 else shapely.union_all([LineString(t.coords) for t in by_level[k - 1]])
        want = R if k == 0 else W
        for t in ts:
            c = np.asarray(t.coords)[:-1]
            d = shapely.distance(shapely.points(c), ref)
            msg = f"loop {t.trail_id} (level {k}): {d.min():.3f}..{d.max():.3f} m from the level before"
            if k == 0:
                assert np.all(np.abs(d - want) < tol), msg
                continue
            turn = vertex_turns(t.coords)
            # A reflex vertex (right turn by θ) is a mitre join of the level before: it may lie up to
            # w·(1/cos(θ/2) − 1) beyond one swath (Clipper's mitre of that level's reflex vertex).
            over = np.where(turn < 0, W * (1.0 / np.cos(np.minimum(np.abs(turn), 3.0) / 2.0) - 1.0), 0.0)
            assert np.all(d < W + over + tol), msg
            close = d < W - tol
            assert np.all(turn[close] > 0), msg + ": a pulled vertex that is no left turn"
            idx = np.nonzero(close)[0]
            for i in idx:
                for j in ((i - 1) % len(c), (i + 1) % len(c)):
                    assert close[j] or abs(d[j] - W) < tol, f"{msg}: neighbour of pulled corner {c[i]} off w"
            if len(idx):
                pulled.setdefault(k, []).extend((tuple(c[i]), float(d[i])) for i in idx)
    return by_level, pulled


def route_turns(trails):
    """Turns along a route through all trails: inside them, plus two per move to the next one."""
    return sum(trail_metrics(t.coords, t.closed).turns for t in trails) + 2 * max(len(trails) - 1, 0)


def zigzag_passes(trails):
    """Pass pieces of the zigzag trails (kind "zigzag"): each is pass, link, pass, ..., two points
    per pass."""
    zz = [t for t in trails if t.kind == "zigzag"]
    assert all(len(t.coords) % 2 == 0 for t in zz)
    return sum(len(t.coords) // 2 for t in zz)


# ---------------------------------------------------------------- metrics


def test_square_loop_metrics_hand_computed():
    sq = [(0, 0), (10, 0), (10, 10), (0, 10), (0, 0)]
    m = trail_metrics(sq, True)
    assert m.length == pytest.approx(40.0)
    assert m.turns == 4
    assert m.turning_rad == pytest.approx(2 * math.pi)
    # the closing vertex counts whether or not the first point is repeated
    m2 = trail_metrics(sq[:-1], True)
    assert (m2.turns, m2.length) == (4, pytest.approx(40.0))
    assert m2.turning_rad == pytest.approx(2 * math.pi)


def test_open_path_metrics_hand_computed():
    m = trail_metrics([(0, 0), (10, 0), (10, 5)], False)
    assert (m.length, m.turns, m.turning_rad) == (pytest.approx(15.0), 1, pytest.approx(math.pi / 2))
    # a U-turn: two right angles
    u = trail_metrics([(0, 0), (10, 0), (10, 6.5), (0, 6.5)], False)
    assert u.turns == 2 and u.turning_rad == pytest.approx(math.pi)
    # gentle 10-degree bends are not turns but count in the heading change
    pts = [(0.0, 0.0)]
    for i in range(1, 6):
        a = math.radians(10 * i)
        pts.append((pts[-1][0] + math.cos(a), pts[-1][1] + math.sin(a)))
    g = trail_metrics(pts, False)
    assert g.turns == 0 and g.turning_rad == pytest.approx(math.radians(40))
    assert trail_metrics(pts, False, turn_threshold_deg=5).turns == 4
    # repeated points do not make a turn
    assert trail_metrics([(0, 0), (5, 0), (5, 0), (10, 0)], False).turns == 0


def test_convex_loop_turns_by_two_pi():
    ang = np.linspace(0, 2 * math.pi, 37)[:-1]
    circle = np.column_stack([40 * np.cos(ang), 40 * np.sin(ang)])
    m = trail_metrics(circle, True)
    assert m.turning_rad == pytest.approx(2 * math.pi)
    assert m.turns == 0  # 10-degree steps
    ellipse = np.column_stack([50 * np.cos(ang), 30 * np.sin(ang)])  # sharper at the ends of its long axis
    m = trail_metrics(ellipse, True)
    assert m.turning_rad == pytest.approx(2 * math.pi)
    assert 0 < m.turns < 36


def test_coverage_stats_hand_computed():
    from coverage_planner.core.model import Trail

    area = box(0, 0, 100, 20)
    inside = Trail(1, ((10.0, 10.0), (90.0, 10.0)), False, kind="centre")
    band = 80 * W + math.pi * R * R  # a stadium: the pass's swath with round ends
    coverable_area = 2000 - 4 * (1 - math.pi / 4) * R * R  # the corners no swath reaches
    cs = coverage_stats(area, [inside], W)
    assert cs.sprayable_area == pytest.approx(2000)
    assert cs.coverable_area == pytest.approx(coverable_area, rel=1e-3)
    assert cs.coverage == pytest.approx(band / coverable_area, rel=1e-3)
    assert cs.raw_share == pytest.approx(band / 2000, rel=1e-3)
    assert cs.overspray == pytest.approx(0, abs=1e-9)
    # a pass along the edge sprays half its swath outside
    edge = Trail(2, ((10.0, 0.0), (90.0, 0.0)), False, kind="centre")
    cs = coverage_stats(area, [edge], W)
    assert cs.overspray == pytest.approx(band / 2 / 2000, rel=1e-3)
    assert coverage_stats(area, [], W).coverage == 0.0


# ---------------------------------------------------------------- offset trails: simple shapes


def test_rectangle_plain_loops_hand_computed():
    area = box(0, 0, 100, 60)
    res = offset_trails(area, W, pull_corners=False, field_id="A", first_id=5)
    loops = [t for t in res.trails if t.kind == "loop"]
    # loops at 3.25, 9.75, ..., 29.25 m from the edge: 5 rectangles of perimeter 320 - 8 d
    assert len(loops) == 5
    for k, t in enumerate(loops):
        d = R + k * W
        m = trail_metrics(t.coords, True)
        assert t.closed and t.coords[0] == t.coords[-1]
        assert m.length == pytest.approx(320 - 8 * d, abs=0.01)
        assert (m.turns, m.turning_rad) == (4, pytest.approx(2 * math.pi))
    assert [t.trail_id for t in res.trails] == list(range(5, 5 + len(res.trails)))
    assert all(t.field_id == "A" for t in res.trails)
    assert res.warnings == () and res.narrow_area == 0 and not res.skipped
    assert_inside(area, res.trails)
    _, pulled = assert_loops_one_swath_apart(area, res.trails)
    assert pulled == {}
    # a (tan 45° - 45°)·r² wedge behind each corner of loops 1..4 stays dry: 16 of 2.27 m²
    cs = coverage_stats(area, res.trails, W)
    wedge = (1 - math.pi / 4) * R * R
    assert cs.coverable_area * (1 - cs.coverage) == pytest.approx(16 * wedge, rel=0.01)


def test_rectangle_pulled_corners_hand_computed():
    area = box(0, 0, 100, 60)
    res = offset_trails(area, W, field_id="A", first_id=5)
    loops = [t for t in res.trails if t.kind == "loop"]
    assert [t.kind for t in res.trails] == ["loop"] * 5  # no centre pass: nothing is left dry
    assert [t.trail_id for t in res.trails] == list(range(5, 10))
    d = R * (math.sqrt(2) - 1)  # the pull of a right-angled corner, r·(1/cos 45° - 1) = 1.346 m
    q = d / math.sqrt(2)  # ... in x and in y
    ell = math.hypot(R + q, q)  # knee (r from the corner) to pulled corner
    beta = math.atan2(q, R + q)  # the bend at a knee: 12.8 degrees
    assert math.degrees(beta) == pytest.approx(12.76, abs=0.01)
    assert trail_metrics(loops[0].coords, True).length == pytest.approx(2 * (93.5 + 53.5), abs=0.01)
    for k, t in enumerate(loops[1:], start=1):
        e = R + k * W
        x0, y0, x1, y1 = e, e, 100 - e, 60 - e
        corners = [((x0, y0), (-1, -1)), ((x1, y0), (1, -1)), ((x1, y1), (1, 1)), ((x0, y1), (-1, 1))]
        want = set()
        for (cx, cy), (sx, sy) in corners:
            want.add((cx + sx * q, cy + sy * q))  # pulled along the bisector
            want.add((cx - sx * R, cy))  # knees r·tan 45° = r from the corner
            if y1 - y0 > 2 * R:  # the 1.5 m ends of the last loop have no room: corners joined straight
                want.add((cx, cy - sy * R))
        got = {(round(x, 3), round(y, 3)) for x, y in t.coords}
        assert got == {(round(x, 3), round(y, 3)) for x, y in want}, k
        m = trail_metrics(t.coords, True)
        assert m.turns == 4  # the knees are no turns
        if k < 4:
            assert m.length == pytest.approx(2 * (x1 - x0 + y1 - y0) - 8 * R + 8 * ell, abs=0.01)
            assert m.turning_rad == pytest.approx(2 * math.pi + 16 * beta, abs=1e-3)  # the millimetre grid
        else:
            short = y1 - y0 + 2 * q  # the end joined straight between two pulled corners
            assert m.length == pytest.approx(2 * (x1 - x0 - 2 * R) + 4 * ell + 2 * short, abs=0.01)
            assert m.turning_rad == pytest.approx(2 * math.pi + 8 * beta, abs=1e-3)
        # every pulled corner's disc passes through the tip of the previous loop's swath band, at
        # (e - r, e - r) for the bottom-left corner; it lies r·(1 + cos 45°) from that loop
        prev = LineString(loops[k - 1].coords)
        for (cx, cy), (sx, sy) in corners:
            v, tip = Point(cx + sx * q, cy + sy * q), Point(cx + sx * R, cy + sy * R)
            assert v.distance(tip) == pytest.approx(R, abs=0.002)
            assert tip.distance(prev) == pytest.approx(R, abs=0.002)
            assert v.distance(prev) == pytest.approx(R * (1 + math.sqrt(0.5)), abs=0.002)
    assert_inside(area, res.trails)
    _, pulled = assert_loops_one_swath_apart(area, res.trails)
    assert sorted(pulled) == [1, 2, 3, 4] and all(len(v) == 4 for v in pulled.values())
    # the wedges are gone: the loops cover all they can (less millimetre slivers between them)
    cs = assert_covers(area, res.trails, coverage=0.99995, overspray=1e-9)
    plain = offset_trails(area, W, pull_corners=False)
    assert cs.coverage > coverage_stats(area, plain.trails, W).coverage + 0.006
    assert sum(trail_metrics(t.coords, True).turns for t in loops) == 20 == sum(
        trail_metrics(t.coords, True).turns for t in plain.trails
    )


CORNER_SHAPES = {
    "rotated rectangle": affinity.rotate(box(0, 0, 160, 90), 23),
    "triangle": Polygon([(0, 0), (180, 0), (90, 156)]),  # 120-degree turns
    "rhombus": Polygon([(0, 0), (120, 0), (180, 104), (60, 104)]),  # 60- and 120-degree turns
    "pentagon": Polygon([(0, 0), (120, 15), (150, 70), (90, 110), (10, 80)]),
}


@pytest.mark.parametrize("name", sorted(CORNER_SHAPES))
def test_pulled_corners_follow_the_derivation(name):
    """Every corner with room for its knees: pulled by r·(1/cos(φ/2) - 1) along its bisector, knees
    r·tan(φ/2) out on its edges, its disc through the tip of the previous loop's band (r/cos(φ/2)
    out from the reference corner, r from the previous loop) and r·(1 + cos(φ/2)) from that loop."""
    area = CORNER_SHAPES[name]
    plain = [t for t in offset_trails(area, W, pull_corners=False).trails if t.kind == "loop"]
    res = offset_trails(area, W)
    loops = [t for t in res.trails if t.kind == "loop"]
    assert len(loops) == len(plain)
    levels = loop_levels(area, plain)
    lines = {t.trail_id: LineString(t.coords) for t in loops}
    checked = 0
    for ref, t in zip(plain, loops):
        k = levels[ref.trail_id]
        flown = np.asarray(t.coords)
        m0, m1 = trail_metrics(ref.coords, True), trail_metrics(t.coords, True)
        assert m1.turns == m0.turns
        if k == 0:
            assert t.coords == ref.coords  # the first loop is never pulled
            continue
        out = [lines[q.trail_id] for p, q in zip(plain, loops) if levels[p.trail_id] == k - 1]
        prev = shapely.union_all(out)
        c = np.asarray(ref.coords)[:-1]
        phi = vertex_turns(ref.coords)
        e = np.roll(c, -1, axis=0) - c
        ln = np.hypot(*e.T)
        u = e / ln[:, None]
        want = np.where(phi >= math.radians(30), R * np.tan(np.minimum(phi, math.radians(150)) / 2), 0.0)
        room = want + np.roll(want, -1) <= ln - 0.05
        for i in np.nonzero((phi >= math.radians(30)) & room & np.roll(room, 1))[0]:
            half = phi[i] / 2
            b = np.roll(u, 1, axis=0)[i] - u[i]
            b /= np.hypot(*b)
            v = c[i] + R * (1 / math.cos(half) - 1) * b
            knees = [c[i] - want[i] * np.roll(u, 1, axis=0)[i], c[i] + want[i] * u[i]]
            for p in (v, *knees):
                assert np.min(np.hypot(*(flown - p).T)) < 0.002, (name, k, c[i])
            tip = Point(c[i] + R / math.cos(half) * b)
            assert tip.distance(Point(v)) == pytest.approx(R, abs=0.002)
            assert tip.distance(prev) == pytest.approx(R, abs=0.002)
            assert Point(v).distance(prev) == pytest.approx(R * (1 + math.cos(half)), abs=0.002)
            checked += 1
    assert checked >= 8
    assert_inside(area, res.trails)
    assert_loops_one_swath_apart(area, res.trails)
    # the loops alone now cover what plain loops and their centre passes covered
    alone = coverage_stats(area, loops, W).coverage
    assert alone >= coverage_stats(area, offset_trails(area, W, pull_corners=False).trails, W).coverage - 1e-4


def test_rectangle_centre_strip_gets_one_straight_pass():
    area = box(0, 0, 100, 30)
    res = offset_trails(area, W)
    loops = [t for t in res.trails if t.kind == "loop"]
    centre = [t for t in res.trails if t.kind == "centre"]
    assert len(loops) == 2  # at 3.25 and 9.75 m; the 4 m strip in the middle is left for a pass
    assert len(centre) == 1 and not centre[0].closed
    (x0, y0), (x1, y1) = centre[0].coords[0], centre[0].coords[-1]
    # the strip is x 13..87, y 13..17: its pass runs on y = 15 as short as its r-band allows,
    # sqrt(3.25² - 2²) = 2.562 m inside the strip's ends
    assert y0 == pytest.approx(15, abs=1e-6) and y1 == pytest.approx(15, abs=1e-6)
    assert sorted([x0, x1]) == [pytest.approx(15.562, abs=0.01), pytest.approx(84.438, abs=0.01)]
    assert_inside(area, res.trails)
    assert_covers(area, res.trails, coverage=0.996)


def test_l_shape():
    area = Polygon([(0, 0), (80, 0), (80, 30), (30, 30), (30, 80), (0, 80)])
    res = offset_trails(area, W)
    assert_inside(area, res.trails)
    assert_covers(area, res.trails)
    assert_loops_one_swath_apart(area, res.trails)
    first = res.trails[0]
    m = trail_metrics(first.coords, True)
    # five convex corners are turns; the reflex corner is a round arc, no turn
    assert m.turns == 5
    assert m.turning_rad == pytest.approx(3 * math.pi, abs=1e-3)  # 5 x 90 deg + the 90 deg arc
    assert m.length == pytest.approx(2 * (73.5 + 73.5) - 2 * R + 0.5 * math.pi * R, abs=0.05)


def test_field_with_hole_loops_round_the_obstacle():
    field, hole = box(0, 0, 120, 120), box(50, 50, 70, 70)
    area = field.difference(hole)
    res = offset_trails(area, W, field_id=2)
    assert_inside(area, res.trails)
    assert_covers(area, res.trails)
    by_level, _ = assert_loops_one_swath_apart(area, res.trails)
    # level 0: the field's outer loop and one loop round the obstacle, a rounded square with no turn
    assert len(by_level[0]) == 2
    around = [t for t in by_level[0] if LineString(t.coords).distance(hole) < R + 0.1]
    outer = [t for t in by_level[0] if Polygon(t.coords).contains(field.buffer(-R - 0.01))]
    assert len(around) == 1 and len(outer) == 1
    m = trail_metrics(around[0].coords, True)
    assert m.turns == 0 and m.turning_rad == pytest.approx(2 * math.pi, abs=1e-6)
    assert m.length == pytest.approx(4 * 20 + 2 * math.pi * R, abs=0.05)
    assert LineString(around[0].coords).distance(hole) == pytest.approx(R, abs=0.011)
    for t in res.trails:
        assert not LineString(t.coords).intersects(hole.buffer(R - 0.02))


def test_pinched_area_gives_each_piece_its_own_loops():
    left, right = box(0, 0, 60, 60), box(80, 0, 140, 60)
    area = left.union(box(60, 25, 80, 35)).union(right)  # joined by a 10 m neck
    res = offset_trails(area, W)
    assert_inside(area, res.trails)
    # small squares lose about 1 % in the 2.3 m² wedges behind the loop corners (16 per square)
    assert_covers(area, res.trails, coverage=0.985)
    by_level, _ = assert_loops_one_swath_apart(area, res.trails)
    assert len(by_level[0]) == 1  # one loop round the whole area, through the neck
    for k in range(1, max(by_level) + 1):  # the neck closes at level 1: a loop on each side
        sides = sorted("L" if Polygon(t.coords).within(left) else "R" for t in by_level[k])
        assert sides == ["L", "R"], (k, sides)


def test_strip_narrower_than_a_swath_is_left_with_a_warning():
    strip = box(0, 0, 100, 4)
    res = offset_trails(strip, W, field_id=7)
    assert res.trails == ()
    assert not res.skipped
    assert res.narrow_area == pytest.approx(400)
    (msg,) = res.warnings
    assert "field 7" in msg and "400 m²" in msg and "narrower than one swath" in msg


def test_strip_gets_a_centre_line_with_narrow_centreline():
    strip = box(0, 0, 100, 4)
    res = offset_trails(strip, W, field_id=7, narrow="centreline")
    assert len(res.trails) == 1
    t = res.trails[0]
    assert t.kind == "centre" and not t.closed
    assert all(abs(y - 2) < 1e-6 for _, y in t.coords)
    assert_inside(strip, res.trails)
    cs = coverage_stats(strip, res.trails, W)
    assert cs.raw_share > 0.999  # the whole strip is sprayed ...
    assert cs.overspray > 0.5  # ... and the swath sprays past both edges
    (msg,) = res.warnings
    assert "field 7" in msg and "400 m²" in msg and "overspray" in msg
    assert res.narrow_area == 0


def test_narrow_appendix_warned_but_field_sprayed():
    area = box(0, 0, 60, 60).union(box(60, 28, 100, 31))  # a 3 m x 40 m ditch bank
    res = offset_trails(area, W, field_id="P-07")
    (msg,) = res.warnings
    assert "field P-07" in msg and "1 part of" in msg
    assert 110 <= res.narrow_area <= 125
    assert any(t.kind == "loop" for t in res.trails)
    assert_inside(area, res.trails)
    assert_covers(area, res.trails, coverage=0.985)
    # with centre lines the appendix gets one more pass, inside the field, and overspray rises
    res2 = offset_trails(area, W, field_id="P-07", narrow="centreline")
    bank = box(61, 28, 100, 31)
    extra = [t for t in res2.trails if t.kind == "centre" and LineString(t.coords).intersects(bank)]
    assert len(extra) == 1 and extra[0].length > 30
    assert_inside(area, res2.trails)
    cs1, cs2 = coverage_stats(area, res.trails, W), coverage_stats(area, res2.trails, W)
    assert cs2.raw_share > cs1.raw_share + 0.02
    assert cs2.overspray > cs1.overspray + 0.01


def test_corner_slivers_do_not_warn():
    # a triangle's sharp corners cannot be reached, but they are slivers, not narrow parts
    area = Polygon([(0, 0), (100, 0), (50, 80)])
    res = offset_trails(area, W)
    assert res.warnings == ()
    assert_covers(area, res.trails)


@pytest.mark.parametrize("fn", [offset_trails, zigzag_trails])
def test_obstacle_covering_the_field_skips_it(fn):
    field = box(0, 0, 50, 50)
    sprayable = field.difference(box(-5, -5, 60, 60))
    res = fn(sprayable, W, field_id=3)
    assert res.skipped and res.trails == ()
    (msg,) = res.warnings
    assert "field 3" in msg and "obstacles cover the whole field" in msg
    assert fn(None, W, field_id=3).skipped
    assert fn(MultiPolygon(), W, field_id=3).skipped


def test_multipolygon_field_gets_trails_in_every_part():
    area = MultiPolygon([box(0, 0, 50, 40), box(60, 0, 110, 40)])  # across a ditch
    res = offset_trails(area, W)
    assert_inside(area, res.trails)
    assert_covers(area, res.trails)
    for part in area.geoms:
        assert any(Polygon(t.coords).within(part) for t in res.trails if t.closed)


def test_bad_parameters_raise_input_errors():
    with pytest.raises(InputError, match="SWATH_WIDTH"):
        offset_trails(box(0, 0, 10, 10), 0)
    with pytest.raises(InputError, match="SWATH_WIDTH"):
        zigzag_trails(box(0, 0, 10, 10), float("nan"))
    with pytest.raises(InputError, match="NARROW_PARTS"):
        offset_trails(box(0, 0, 10, 10), W, narrow="spray")


def test_deterministic():
    area = Polygon([(0, 0), (130, 10), (140, 90), (60, 120), (-10, 70)]).difference(box(40, 40, 55, 60))
    a, b = offset_trails(area, W), offset_trails(area, W)
    assert a == b and [t.coords for t in a.trails] == [t.coords for t in b.trails]
    z1, z2 = zigzag_trails(area, W), zigzag_trails(area, W)
    assert [t.coords for t in z1.trails] == [t.coords for t in z2.trails]


class _CancelAfter(NullProgress):
    def __init__(self, n: int) -> None:
        super().__init__()
        self.calls = 0
        self.n = n

    def canceled(self) -> bool:
        self.calls += 1
        return self.calls > self.n


def test_progress_reaches_one_and_cancel_is_honoured():
    area = box(0, 0, 200, 150)
    p = NullProgress()
    offset_trails(area, W, progress=p)
    assert p.fraction == 1.0
    with pytest.raises(Canceled):
        offset_trails(area, W, progress=_CancelAfter(3))
    with pytest.raises(Canceled):
        zigzag_trails(area, W, progress=_CancelAfter(2))


def test_z_coordinates_and_invalid_rings_are_tolerated():
    flat = offset_trails(box(0, 0, 80, 40), W)
    with_z = offset_trails(Polygon([(0, 0, 5), (80, 0, 5), (80, 40, 6), (0, 40, 6)]), W)
    assert [t.coords for t in with_z.trails] == [t.coords for t in flat.trails]
    bowtie = Polygon([(0, 0), (60, 60), (60, 0), (0, 60)])  # self-intersecting: repaired, not refused
    res = offset_trails(bowtie, W)
    assert res.trails and not res.skipped


def test_large_utm_coordinates_keep_their_precision():
    # fiboa de_sh uses EPSG:4647, whose eastings carry the zone: 3.2e7 m
    area = affinity.translate(box(0, 0, 100, 30), 32_426_000, 6_004_000)
    res = offset_trails(area, W)
    assert [t.kind for t in res.trails] == ["loop", "loop", "centre"]
    assert res.trails[2].length == pytest.approx(68.876, abs=0.01)
    assert_covers(area, res.trails, coverage=0.996)


# ---------------------------------------------------------------- zigzag


def test_zigzag_rectangle_without_headland_hand_computed():
    area = box(0, 0, 100, 30)
    res = zigzag_trails(area, W, headland=False, field_id=4, first_id=1)
    assert len(res.trails) == 1
    t = res.trails[0]
    assert t.kind == "zigzag" and not t.closed and t.trail_id == 1 and t.field_id == 4
    ys = sorted({round(y, 3) for _, y in t.coords})
    # passes along the long side, w/2 from the edges and one swath apart, the last on the far edge
    assert ys == pytest.approx([3.251, 9.751, 16.251, 22.751, 26.749], abs=1e-3)
    m = trail_metrics(t.coords, False)
    assert m.turns == 8 and m.turning_rad == pytest.approx(4 * math.pi)
    assert_inside(area, res.trails)
    cs = coverage_stats(area, res.trails, W)
    assert cs.overspray <= 1e-6 and cs.coverage > 0.99


def test_zigzag_rectangle_with_headland_hand_computed():
    area = box(0, 0, 100, 30)
    res = zigzag_trails(area, W, field_id=4, first_id=1)
    # a right-angled field leaves no wedge at the pass ends: no fill pass
    assert [t.kind for t in res.trails] == ["loop", "zigzag"]
    head, zz = res.trails
    assert (head.trail_id, zz.trail_id) == (1, 2) and head.field_id == zz.field_id == 4
    # the headland: a closed rectangle 3.25 m inside the edge, 2 x (93.5 + 23.5) m, four corners
    assert head.closed and head.coords[0] == head.coords[-1]
    m = trail_metrics(head.coords, True)
    assert m.length == pytest.approx(234, abs=0.01) and m.turns == 4
    assert head.coords == offset_trails(area, W).trails[0].coords
    # the passes fill 6.5..93.5 x 6.5..23.5 (the area shrunk by one swath): the first and last w/2
    # inside it, and they run from edge to edge of it, meeting the headland's swath
    assert not zz.closed
    assert sorted({round(y, 3) for _, y in zz.coords}) == pytest.approx([9.751, 16.251, 20.249], abs=1e-3)
    assert sorted({round(x, 3) for x, _ in zz.coords}) == pytest.approx([6.5, 93.5], abs=1e-3)
    m = trail_metrics(zz.coords, False)
    assert m.turns == 4 and m.turning_rad == pytest.approx(2 * math.pi)
    assert m.length == pytest.approx(3 * 87 + 6.5 + 3.998, abs=0.01)
    assert_inside(area, res.trails)
    cs = coverage_stats(area, res.trails, W)
    assert cs.overspray <= 1e-6 and cs.coverage > 0.999


@pytest.mark.parametrize("headland", [True, False])
def test_zigzag_given_angle(headland):
    area = box(0, 0, 100, 30)
    res = zigzag_trails(area, W, angle=90, headland=headland)
    xs = {round(x, 3) for t in res.trails if t.kind == "zigzag" for x, _ in t.coords}
    assert len(xs) >= 12  # passes across the short side now
    assert route_turns(res.trails) > route_turns(zigzag_trails(area, W, headland=headland).trails)


@pytest.mark.parametrize("headland", [True, False])
def test_zigzag_splits_round_obstacles_and_stays_inside(headland):
    hole = box(60, 30, 90, 70)
    area = box(0, 0, 150, 100).difference(hole)
    res = zigzag_trails(area, W, headland=headland)
    assert_inside(area, res.trails)
    for t in res.trails:  # round the obstacle's corners the pass centres keep r, within the arc tolerance
        assert LineString(t.coords).distance(hole) >= R - ARC_TOLERANCE - 0.002  # and mm rounding
    assert coverage_stats(area, res.trails, W).overspray <= 1e-6
    zz = [t for t in res.trails if t.kind == "zigzag"]
    assert len(zz) >= 2  # the obstacle splits the passes into trails on either side
    loops = [t for t in res.trails if t.closed]
    if headland:
        # one headland loop round the field, one round the obstacle, the passes a swath clear of both
        assert [t.kind for t in loops] == ["loop", "loop"]
        gaps = sorted(LineString(t.coords).distance(hole) for t in loops)
        assert gaps == [pytest.approx(R, abs=ARC_TOLERANCE + 0.002), pytest.approx(30 - R, abs=0.002)]
        for t in zz:  # the passes (every other segment); links between them may cut over the headland
            for a, b in zip(t.coords[::2], t.coords[1::2]):
                assert LineString([a, b]).distance(hole) >= W - ARC_TOLERANCE - 0.002
        assert_covers(area, res.trails, coverage=0.995, overspray=1e-6)
    else:
        assert loops == []


ZIGZAG_SHAPES = {
    "rectangle": affinity.rotate(box(0, 0, 140, 60), 23),
    "l-shape": Polygon([(0, 0), (80, 0), (80, 30), (30, 30), (30, 80), (0, 80)]),
    "convex": Polygon([(0, 0), (120, 15), (150, 70), (90, 110), (10, 80)]),
    "with-hole": Polygon([(0, 0), (150, -20), (170, 90), (20, 100)]).difference(box(60, 30, 90, 60)),
    "two-holes": Polygon([(0, 0), (160, 10), (150, 120), (-10, 100)])
    .difference(affinity.rotate(box(30, 30, 50, 45), 30))
    .difference(Point(110, 70).buffer(9)),
}


@pytest.mark.parametrize("headland", [True, False])
@pytest.mark.parametrize("name", sorted(ZIGZAG_SHAPES))
def test_zigzag_angle_beats_100_random_angles(name, headland):
    """Fields2Cover's swath-generator check: the chosen angle costs no more than 100 random ones.

    The cost is the number of passes S: a route of S passes turns 2(S - 1) times (the headland
    loop and the fill passes do not depend on the angle's choice of S).
    """
    area = ZIGZAG_SHAPES[name]
    chosen = zigzag_trails(area, W, headland=headland).trails
    best = zigzag_passes(chosen)
    assert route_turns([t for t in chosen if t.kind == "zigzag"]) <= 2 * (best - 1)
    rng = np.random.default_rng(20)
    worse = 0
    for a in rng.uniform(0, 180, 100):
        other = zigzag_passes(zigzag_trails(area, W, angle=float(a), headland=headland).trails)
        assert best <= other, (name, a)
        worse += other > best
    assert worse >= 50  # the search matters: most random angles need more passes


@pytest.mark.parametrize("name", sorted(ZIGZAG_SHAPES))
def test_headland_is_the_first_offset_loop_and_pass_ends_meet_its_swath(name):
    area = ZIGZAG_SHAPES[name]
    res = zigzag_trails(area, W)
    heads = [t for t in res.trails if t.kind == "loop"]
    off = offset_trails(area, W)
    levels = pulled_levels(area, off.trails)
    first = [t.coords for t in off.trails if levels.get(t.trail_id) == 0]
    assert [t.coords for t in heads] == first  # the same loops, in the same order
    assert all(t.closed for t in heads) and res.trails[: len(heads)] == tuple(heads)
    # every zigzag vertex is a pass end, on the inner edge of the headland's swath: w from the
    # boundary (less the 1 cm chords of the round joins round obstacle corners)
    boundary = area.boundary
    for t in res.trails:
        if t.kind == "zigzag":
            d = shapely.distance(shapely.points(np.asarray(t.coords)), boundary)
            assert np.all(np.abs(d - W) <= ARC_TOLERANCE + 0.002), (t.trail_id, d.min(), d.max())
    assert_inside(area, res.trails)
    assert_covers(area, res.trails, coverage=0.99, overspray=0.002)


def test_oblique_pass_ends_get_fill_passes_only_where_they_matter():
    # a parallelogram whose short sides slant 15 degrees off the passes: at every pass end the
    # pass's swath leaves a ~13 m² wedge against the headland's swath
    s = 60 / math.tan(math.radians(15))
    area = Polygon([(0, 0), (300, 0), (300 + s, 60), (s, 60)])
    res = zigzag_trails(area, W, angle=0)
    kinds = [t.kind for t in res.trails]
    assert kinds[0] == "loop" and "centre" in kinds
    main = [t for t in res.trails if t.kind != "centre"]
    fill = [t for t in res.trails if t.kind == "centre"]
    left = coverable(area, W).difference(
        shapely.union_all([LineString(t.coords).buffer(R, quad_segs=16) for t in main])
    )
    for t in fill:  # each fill pass is short and serves at least an eighth of a swath square
        assert not t.closed and t.length < 3 * W
        served = LineString(t.coords).buffer(R, quad_segs=16).intersection(left).area
        assert served >= W * W / 8, (t.trail_id, served)
    without = coverage_stats(area, main, W).coverage
    cs = assert_covers(area, res.trails, coverage=0.995, overspray=1e-4)
    assert cs.coverage > without + 0.002  # the fill passes matter
    assert_inside(area, res.trails)
    # without a headland the same field stays dry at the pass ends
    assert coverage_stats(area, zigzag_trails(area, W, angle=0, headland=False).trails, W).coverage < 0.98


def test_zigzag_headland_on_a_field_thinner_than_two_swaths():
    area = box(0, 0, 120, 11)  # the headland loop covers it all: no room for passes
    res = zigzag_trails(area, W)
    assert [t.kind for t in res.trails] == ["loop"]
    assert_covers(area, res.trails, coverage=0.995, overspray=1e-6)
    assert_inside(area, res.trails)


# ---------------------------------------------------------------- property tests


@st.composite
def fields_with_obstacles(draw):
    """A star-shaped field of 5-10 corners (50-130 m from its centre, at least ~8 degrees apart, so no
    needle thinner than Clipper's 1 mm grid) with up to two obstacles."""
    n = draw(st.integers(5, 10))
    gaps = np.array(draw(st.lists(st.floats(0.3, 1.5), min_size=n, max_size=n)))
    ang = draw(st.floats(0, 2 * math.pi)) + np.cumsum(gaps) * (2 * math.pi / gaps.sum())
    rad = np.array(draw(st.lists(st.floats(50, 130), min_size=n, max_size=n)))
    field = Polygon(np.column_stack([rad * np.cos(ang), rad * np.sin(ang)]) + (500_000, 5_000_000))
    field = max(polygon_parts(shapely.make_valid(field)), key=lambda p: p.area)
    holes = []
    for _ in range(draw(st.integers(0, 2))):
        c = np.array(field.centroid.coords[0]) + draw(st.tuples(st.floats(-45, 45), st.floats(-45, 45)))
        hw, hh = draw(st.floats(2, 12)), draw(st.floats(2, 12))
        h = affinity.rotate(box(c[0] - hw, c[1] - hh, c[0] + hw, c[1] + hh), draw(st.floats(0, 180)))
        if field.buffer(-4).contains(h) and all(h.distance(o) > 3 for o in holes):
            holes.append(h)
    area = field
    for h in holes:
        area = area.difference(h)
    return area, holes


@settings(max_examples=20, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(fields_with_obstacles())
def test_offset_trails_properties(case):
    area, holes = case
    res = offset_trails(area, W)
    assert not res.skipped
    assert_inside(area, res.trails)
    for h in holes:
        for t in res.trails:
            assert not LineString(t.coords).crosses(h) and not h.contains(Point(t.coords[0]))
    assert_covers(area, res.trails, coverage=0.99, overspray=0.002)
    assert_loops_one_swath_apart(area, res.trails)
    # pulled loops: simple rings, half a swath inside the area (less the chords of the first loop's
    # round joins, up to 2.3 cm inside where Clipper flies a short arc in one step), no more turns and
    # no fewer vertices than the loops they come from
    inner = area.buffer(-(R - 0.025), quad_segs=32)
    plain = [t for t in offset_trails(area, W, pull_corners=False).trails if t.kind == "loop"]
    loops = [t for t in res.trails if t.kind == "loop"]
    for t, p in zip(loops, plain):
        assert inner.covers(LineString(t.coords)), t.trail_id
        assert t.coords == p.coords or Polygon(t.coords).is_valid, t.trail_id  # no pull makes it cross itself
        assert trail_metrics(t.coords, True).turns <= trail_metrics(p.coords, True).turns, t.trail_id
        assert len(t.coords) >= len(p.coords)
    cs, cs0 = coverage_stats(area, loops, W), coverage_stats(area, plain, W)
    assert cs.coverage >= cs0.coverage - 1e-4  # the loops alone never cover less


@settings(max_examples=20, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(fields_with_obstacles())
def test_zigzag_with_headland_properties(case):
    area, holes = case
    res = zigzag_trails(area, W)
    assert not res.skipped
    assert_inside(area, res.trails)
    for h in holes:
        for t in res.trails:
            assert not LineString(t.coords).crosses(h) and not h.contains(Point(t.coords[0]))
    heads = [t for t in res.trails if t.kind == "loop"]
    # the headland: round the field and every obstacle (one loop where an obstacle is closer than a
    # swath to the edge or to another), w/2 from the boundary
    assert 1 <= len(heads) <= 1 + len(holes) and all(t.closed for t in heads)
    assert set(loop_levels(area, heads).values()) == {0}
    assert_covers(area, res.trails, coverage=0.99, overspray=0.002)


@settings(max_examples=10, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(fields_with_obstacles())
def test_zigzag_without_headland_properties(case):
    area, holes = case
    res = zigzag_trails(area, W, headland=False)
    assert_inside(area, res.trails)
    assert all(t.kind == "zigzag" for t in res.trails)
    assert coverage_stats(area, res.trails, W).overspray <= 0.002
