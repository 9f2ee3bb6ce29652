"""Transit around no-fly areas (issue 10): straight when clear, shortest way around otherwise."""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from shapely.geometry import LineString, Point, box

from coverage_planner.core.errors import InfeasibleError
from coverage_planner.core.nofly import NODE_SLACK, NoFlyAreas


def test_clear_line_flies_straight():
    nf = NoFlyAreas([box(100, 100, 110, 110)], clearance=2.0)
    leg = nf.leg((0, 0), (50, 0))
    assert leg.path == ((0.0, 0.0), (50.0, 0.0)) and leg.length == 50.0 and not leg.detour


def test_a_barn_between_is_flown_around_at_the_clearance():
    # a 20 x 10 m barn across the line y = 5; clearance 2 m: around its grown corner (x 48..72, y -2..12)
    barn = box(50, 0, 70, 10)
    nf = NoFlyAreas([barn], clearance=2.0)
    leg = nf.leg((0, 5), (120, 5))
    assert leg.detour
    route = LineString(leg.path)
    assert route.distance(barn) >= 2.0 - 1e-6
    # hand-computed: (0,5) -> (48,12) -> (72,12) -> (120,5), or the same below (y = -2)
    expect = math.hypot(48, 7) + 24 + math.hypot(48, 7)
    # its corners stand NODE_SLACK (0.2 m) farther out, on the diagonal of the mitre: a few cm longer
    assert expect <= leg.length <= expect + 4 * NODE_SLACK
    assert route.distance(barn) <= 2.0 + 2 * NODE_SLACK


def test_a_wall_of_buildings_is_gone_round_not_through():
    # five sheds in a row with 1 m gaps: the gaps are narrower than twice the clearance, so closed
    sheds = [box(40 + 12 * i, -30, 51 + 12 * i, 30) for i in range(5)]
    nf = NoFlyAreas(sheds, clearance=2.0)
    assert nf.blocks((0, 0), (150, 0))
    leg = nf.leg((0, 0), (150, 0))
    route = LineString(leg.path)
    assert min(route.distance(s) for s in sheds) >= 2.0 - 1e-6
    assert max(abs(y) for _, y in leg.path) >= 32.0 - 1e-6  # over one end of the wall
    assert leg.length > 150.0


def test_a_leg_searched_within_a_limit_is_the_leg_or_none():
    """``leg(a, b, limit)``: the very leg when its way round is that short, None when it is longer (the
    search stopped early); a later search without the limit, or with a longer one, is not misled."""
    sheds = [box(40 + 12 * i, -30, 51 + 12 * i, 30) for i in range(5)]
    full = NoFlyAreas(sheds, clearance=2.0).leg((0, 0), (150, 0))
    nf = NoFlyAreas(sheds, clearance=2.0)
    assert nf.leg((0, 0), (150, 0), limit=full.length - 1.0) is None
    assert nf.leg((150, 0), (0, 0), limit=full.length - 2.0) is None  # the way back, from the memo
    got = nf.leg((0, 0), (150, 0), limit=full.length + 1e-6)
    assert got == full
    assert nf.leg((0, 0), (150, 0)) == full
    assert nf.leg((0, 0), (10, 0), limit=5.0) is None  # a straight leg longer than the limit
    assert nf.leg((0, 0), (10, 0), limit=10.0).length == 10.0


def test_a_ring_of_woods_closes_every_way_in():
    ring = box(-50, -50, 50, 50).difference(box(-30, -30, 30, 30))
    nf = NoFlyAreas([ring], clearance=2.0)
    with pytest.raises(InfeasibleError, match="close every way"):
        nf.leg((0, 0), (200, 0))


def test_a_clearing_is_known_closed_without_a_search_and_ways_inside_it_fly():
    """The pieces of free air: a leg from the open country into a clearing is refused before any
    visibility graph is built (a wood of thousands of corners took a minute to learn it edge by edge);
    legs within the clearing, and round the wood outside, are searched and flown as before."""
    ring = box(-50, -50, 50, 50).difference(box(-30, -30, 30, 30))
    shed = box(-5, -20, 5, 20)  # inside the clearing
    nf = NoFlyAreas([ring, shed], clearance=2.0)
    searched = []
    real = nf._search
    nf._search = lambda *a, **k: (searched.append(a), real(*a, **k))[1]
    with pytest.raises(InfeasibleError, match="close every way"):
        nf.leg((-20, 0), (200, 0))
    assert searched == []
    inside = nf.leg((-20, 0), (20, 0))  # round the shed, within the clearing
    assert inside.detour and all(abs(x) <= 28 and abs(y) <= 28 for x, y in inside.path)
    outside = nf.leg((-80, 0), (80, 0))
    assert outside.detour and max(abs(y) for _, y in outside.path) >= 52.0 - 1e-6
    assert len(searched) >= 2


def test_an_end_inside_the_clearance_is_refused():
    nf = NoFlyAreas([box(0, 0, 10, 10)], clearance=2.0)
    assert nf.contains((11.0, 5.0)) and not nf.contains((12.5, 5.0))
    with pytest.raises(InfeasibleError, match="within CLEARANCE"):
        nf.leg((11.0, 5.0), (11.0, 40.0))  # starts 1 m from the box: inside its 2 m clearance


@settings(max_examples=40, deadline=None)
@given(st.lists(st.tuples(st.floats(10, 190), st.floats(-60, 60), st.floats(2, 25), st.floats(2, 25)),
                min_size=1, max_size=12),
       st.floats(0.5, 4.0))
def test_random_areas_never_entered(rects, clearance):
    areas = [box(x, y, x + w, y + h) for x, y, w, h in rects]
    nf = NoFlyAreas(areas, clearance)
    a, b = (0.0, 0.0), (200.0, 0.0)
    if nf.contains(a) or nf.contains(b):
        return
    try:
        leg = nf.leg(a, b)
    except InfeasibleError:
        return
    route = LineString(leg.path)
    assert min(route.distance(r) for r in areas) >= clearance - 0.1
    assert leg.length >= 200.0 - 1e-9
    assert leg.path[0] == a and leg.path[-1] == b
    assert Point(a).distance(Point(b)) <= leg.length


def test_a_way_along_a_wiggly_outline_is_found_and_as_short_as_with_every_edge():
    """A wood whose long edges wiggle by centimetres (as OSM outlines do), with the field in a bay of it
    and the car across the bay's wall: the only way round runs along nearly straight stretches, where
    the tangent rule on the simplified node outline must not lose it (Bayreuth had such a leg)."""
    import numpy as np
    from shapely.geometry import Polygon

    rng = np.random.default_rng(3)
    xs = np.linspace(0.0, 300.0, 101)

    def wiggle(y0):
        return [(float(x), y0 + float(rng.uniform(-0.05, 0.05))) for x in xs]

    outer = wiggle(0.0) + [(300.0, 200.0)] + wiggle(200.0)[::-1]
    wood = Polygon(outer).difference(Polygon([(100, 40), (200, 40), (200, 250), (100, 250)]))  # a bay from the north
    nf = NoFlyAreas([wood], 2.0)
    a, b = (150.0, -20.0), (150.0, 100.0)  # the car south of the wood, the field in the bay
    leg = nf.leg(a, b)
    assert leg.detour and not nf.blocks(leg.path[0], leg.path[1])
    full = nf._search(a, b, list(range(len(nf.parts))), False)
    full_len = sum(math.dist(p, q) for p, q in zip(full, full[1:]))
    assert leg.length <= full_len * 1.01
