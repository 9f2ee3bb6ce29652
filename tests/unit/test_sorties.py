"""Sorties: keys, visits, long-trail splitting, the greedy baseline and the plan checker."""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from shapely.geometry import LineString, box
from shapely.ops import linemerge

from coverage_planner.core.model import Fleet, Sortie, Trail, Visit
from coverage_planner.core.sorties import (
    build_sortie,
    check_sorties,
    decode_key,
    dedupe_path,
    encode_point,
    greedy_sorties,
    split_long_trails,
    visit_at,
    visit_for,
)
from coverage_planner.core.trails import offset_trails

FLEET = Fleet()


# --------------------------------------------------------------------------- hand-built trails
# Nested rectangles one swath apart are what the offset trails of a rectangle look like; the
# assign and access tests import these too.


def nested_loops(
    x0: float, y0: float, w: float, h: float, swath: float, n: int, *, first_id: int = 0, rotate: int = 0
) -> list[Trail]:
    """``n`` concentric closed rectangles, the outermost ``w`` x ``h`` at (x0, y0), ``swath`` apart.

    ``rotate`` shifts the start vertex of each loop (so that ``coords[0]`` is not always the
    same corner).
    """
    out = []
    for i in range(n):
        a, b = x0 + i * swath, y0 + i * swath
        c, d = x0 + w - i * swath, y0 + h - i * swath
        if c - a <= 0 or d - b <= 0:
            break
        ring = [(a, b), (c, b), (c, d), (a, d)]
        k = (i * rotate) % 4
        ring = ring[k:] + ring[:k]
        out.append(Trail(first_id + i, tuple(ring + [ring[0]]), True))
    return out


def centre_trail(trail_id: int, p: tuple[float, float], q: tuple[float, float]) -> Trail:
    return Trail(trail_id, (p, q), False, kind="centre")


SQUARE = Trail(0, ((0.0, 0.0), (100.0, 0.0), (100.0, 100.0), (0.0, 100.0), (0.0, 0.0)), True)


# --------------------------------------------------------------------------- keys


def test_decode_follows_the_perimeter_from_the_first_vertex():
    assert decode_key(SQUARE, 0.0) == (0.0, 0.0)
    assert decode_key(SQUARE, 0.25) == (100.0, 0.0)  # a corner exactly
    x, y = decode_key(SQUARE, 0.375)
    assert (x, y) == pytest.approx((100.0, 50.0))
    x, y = decode_key(SQUARE, 0.9)
    assert (x, y) == pytest.approx((0.0, 40.0))


@settings(max_examples=60, deadline=None)
@given(st.floats(min_value=0.0, max_value=0.999999))
def test_encode_inverts_decode_on_a_loop(key):
    p = decode_key(SQUARE, key)
    assert encode_point(SQUARE, p) == pytest.approx(key, abs=1e-9)


def test_encode_projects_a_point_off_the_loop():
    assert encode_point(SQUARE, (50.0, -7.0)) == pytest.approx(0.125)


def test_open_trail_key_is_the_direction():
    t = centre_trail(3, (0.0, 0.0), (50.0, 0.0))
    assert decode_key(t, 0.2) == (0.0, 0.0)
    assert decode_key(t, 0.7) == (50.0, 0.0)
    assert encode_point(t, (1.0, 1.0)) < 0.5
    assert encode_point(t, (49.0, 0.0)) >= 0.5
    v = visit_for(t, 0.7)
    assert v.entry == (50.0, 0.0) and v.exit == (0.0, 0.0) and v.path == ((50.0, 0.0), (0.0, 0.0))


@settings(max_examples=60, deadline=None)
@given(st.floats(min_value=0.0, max_value=0.999999), st.integers(min_value=0, max_value=3))
def test_a_loop_visit_flies_the_whole_loop_and_returns(key, rotate):
    t = nested_loops(10.0, 20.0, 130.0, 70.0, 6.5, 3, rotate=rotate)[-1]
    v = visit_for(t, key)
    assert v.entry == v.exit == v.path[0] == v.path[-1]
    # An access point within POINT_TOL of a corner stands for the corner: the path may cut it by
    # that much (found by hypothesis: key 7.8e-10 on a 296 m loop), never more.
    assert v.spray_length == pytest.approx(t.length, rel=1e-12, abs=2e-6)
    assert v.spray_length <= t.length + 1e-9
    s = Sortie(0, 1, (0.0, 0.0), (0.0, 0.0), (v,))
    assert check_sorties([s], [t], FLEET) == []


# --------------------------------------------------------------------------- no repeated point


def _repeats(path, tol: float = 1e-9) -> int:
    return sum(math.dist(a, b) <= tol for a, b in zip(path[:-1], path[1:]))


# A loop with a repeated vertex (as offsetting or splitting can leave) and collinear vertices.
DUP = Trail(4, ((0.0, 0.0), (50.0, 0.0), (50.0, 0.0), (100.0, 0.0), (100.0, 60.0), (0.0, 60.0), (0.0, 0.0)),
            True)


@pytest.mark.parametrize("key", [0.0, 50.0 / 320.0, 100.0 / 320.0, 160.0 / 320.0, 0.3, 0.999999999])
def test_a_loop_entered_on_a_vertex_never_repeats_it(key):
    v = visit_for(DUP, key)
    assert _repeats(v.path) == 0
    assert v.path[0] == v.path[-1] == v.entry
    assert v.spray_length == pytest.approx(DUP.length, abs=1e-6)  # a point within POINT_TOL of a vertex is it
    assert check_sorties([Sortie(0, 1, (-5.0, 0.0), (-5.0, 0.0), (v,))], [DUP], FLEET) == []


@pytest.mark.parametrize("point", [(100.0, 0.0), (100.0 + 4e-7, 3e-7), (50.0, 0.0), (100.0, 60.0 - 1e-8),
                                   (0.0, 0.0), (37.5, 60.0)])
def test_visit_at_a_vertex_starts_there_exactly(point):
    v = visit_at(DUP, point)
    assert _repeats(v.path) == 0
    near = min(DUP.coords, key=lambda q: math.dist(q, point))
    if math.dist(near, point) <= 1e-6:
        assert v.entry == near  # the vertex itself, not a point a hair off it
    else:
        assert v.entry == pytest.approx(point)
    assert check_sorties([Sortie(0, 1, (-5.0, 0.0), (-5.0, 0.0), (v,))], [DUP], FLEET) == []


def test_an_open_trail_with_a_repeated_vertex_is_flown_without_it():
    t = Trail(8, ((0.0, 0.0), (10.0, 0.0), (10.0, 0.0), (20.0, 5.0), (20.0, 5.0 + 1e-10)), False, kind="centre")
    for key in (0.0, 0.7):
        v = visit_for(t, key)
        assert _repeats(v.path) == 0 and len(v.path) == 3
        assert {v.entry, v.exit} == {(0.0, 0.0), (20.0, 5.0 + 1e-10)}  # the trail's own ends
        assert check_sorties([Sortie(0, 1, (0.0, -5.0), (0.0, -5.0), (v,))], [t], FLEET) == []


def test_dedupe_keeps_the_ends_and_the_checker_rejects_a_repeat():
    assert dedupe_path([(0.0, 0.0), (0.0, 0.0), (1.0, 0.0), (1.0, 1e-12), (1.0, 1e-12)]) == ((0.0, 0.0), (1.0, 1e-12))
    assert dedupe_path([(2.0, 2.0), (2.0, 2.0)]) == ((2.0, 2.0), (2.0, 2.0))  # a degenerate path keeps two points
    v = visit_for(SQUARE, 0.1)
    doubled = Visit(v.trail_id, v.entry, v.exit, v.path[:2] + v.path[1:], v.key)
    msgs = check_sorties([Sortie(0, 1, (-5.0, 0.0), (-5.0, 0.0), (doubled,))], [SQUARE], FLEET)
    assert any("repeats a point" in m for m in msgs)


# --------------------------------------------------------------------------- long trails


def test_long_loop_splits_into_equal_arcs_that_make_up_the_loop():
    big = Trail(7, ((0.0, 0.0), (1500.0, 0.0), (1500.0, 900.0), (0.0, 900.0), (0.0, 0.0)), True, field_id="f")
    short = Trail(8, ((0.0, 0.0), (10.0, 0.0)), False)
    out = split_long_trails([big, short], FLEET)
    arcs = [t for t in out if t.kind == "arc"]
    assert out[-1] is short
    assert len(arcs) == math.ceil(big.length / (0.9 * FLEET.spray_length))  # 4800 m -> 2 arcs
    assert all(not a.closed and a.field_id == "f" for a in arcs)
    assert [a.trail_id for a in arcs] == [9, 10]
    lengths = [a.length for a in arcs]
    assert max(lengths) <= 0.9 * FLEET.spray_length
    assert max(lengths) - min(lengths) < 1e-6
    assert sum(lengths) == pytest.approx(big.length)
    # consecutive arcs meet; together they are the loop
    for a, b in zip(arcs, arcs[1:] + arcs[:1]):
        assert a.coords[-1] == pytest.approx(b.coords[0])
    merged = linemerge([LineString(a.coords) for a in arcs])
    assert merged.symmetric_difference(LineString(big.coords)).length < 1e-6


def test_long_open_trail_and_explicit_ids():
    t = Trail(1, ((0.0, 0.0), (4000.0, 0.0), (4000.0, 3000.0)), False)
    arcs = split_long_trails([t], FLEET, first_id=100)
    assert [a.trail_id for a in arcs] == [100, 101, 102]
    assert arcs[0].coords[0] == (0.0, 0.0) and arcs[-1].coords[-1] == (4000.0, 3000.0)
    assert sum(a.length for a in arcs) == pytest.approx(7000.0)
    assert all(a.length <= FLEET.spray_length for a in arcs)


def test_nothing_to_split_returns_the_same_trails():
    trails = nested_loops(0, 0, 300, 200, 6.5, 4)
    assert split_long_trails(trails, FLEET) == tuple(trails)


# --------------------------------------------------------------------------- greedy


def test_greedy_covers_nested_loops_within_the_rule():
    trails = nested_loops(0, 0, 240, 200, 6.5, 12, rotate=1) + [
        centre_trail(50, (120.0, 78.0), (120.0, 122.0)),
        centre_trail(51, (60.0, 100.0), (180.0, 100.0)),
    ]
    takeoff = landing = (-40.0, -25.0)
    sorties = greedy_sorties(trails, takeoff, landing, FLEET, subarea_id=3)
    assert sorties is not None
    assert check_sorties(sorties, trails, FLEET) == []
    assert {s.subarea_id for s in sorties} == {3}
    assert [s.uav for s in sorties] == list(range(1, len(sorties) + 1))
    for s in sorties:
        assert not FLEET.sortie_violations(s.spray_length, s.length)
        for v in s.visits:
            t = next(t for t in trails if t.trail_id == v.trail_id)
            if t.closed:
                assert v.entry == t.coords[0]  # the baseline enters loops at their start vertex


def test_greedy_gives_none_when_the_fleet_cannot_cover():
    trails = nested_loops(0, 0, 400, 400, 6.5, 20)  # about 27 km of spraying, 4 tanks spray 14.4 km
    assert sum(t.length for t in trails) > FLEET.num_uavs * FLEET.spray_length
    assert greedy_sorties(trails, (0.0, -10.0), (0.0, -10.0), FLEET) is None


def test_greedy_respects_the_battery_with_car_legs():
    # One loop of 3 km, 1.3 km from the car: 3,000 + 2 x 1,300 > 5,400 m of battery.
    far = Trail(0, ((1300.0, 0.0), (2300.0, 0.0), (2300.0, 500.0), (1300.0, 500.0), (1300.0, 0.0)), True)
    assert greedy_sorties([far], (0.0, 0.0), (0.0, 0.0), FLEET) is None
    near = Trail(0, ((1100.0, 0.0), (2100.0, 0.0), (2100.0, 500.0), (1100.0, 500.0), (1100.0, 0.0)), True)
    got = greedy_sorties([near], (0.0, 0.0), (0.0, 0.0), FLEET)
    assert got is not None and got[0].length == pytest.approx(3000.0 + 2 * 1100.0)


def test_greedy_on_offset_trails_of_a_field_with_an_obstacle():
    field = box(0, 0, 200, 160).difference(box(80, 60, 110, 90))
    trails = split_long_trails(offset_trails(field, FLEET.swath_width).trails, FLEET)
    sorties = greedy_sorties(trails, (-20.0, -20.0), (-20.0, 180.0), FLEET)
    assert sorties is not None
    assert check_sorties(sorties, trails, FLEET) == []


def test_greedy_of_nothing_is_no_sortie():
    assert greedy_sorties([], (0.0, 0.0), (0.0, 0.0), FLEET) == ()


# --------------------------------------------------------------------------- checker


def _plan():
    trails = nested_loops(0, 0, 100, 80, 6.5, 3) + [centre_trail(9, (40.0, 30.0), (60.0, 30.0))]
    s1 = build_sortie(0, 1, (-10.0, 0.0), (-10.0, 0.0), [(trails[0], 0.1), (trails[1], 0.6)])
    s2 = build_sortie(0, 2, (-10.0, 0.0), (-10.0, 0.0), [(trails[2], 0.3), (trails[3], 0.8)])
    return trails, [s1, s2]


def test_checker_accepts_a_valid_plan():
    trails, sorties = _plan()
    assert check_sorties(sorties, trails, FLEET) == []


def test_checker_finds_a_missing_and_a_doubled_trail():
    trails, (s1, s2) = _plan()
    s2_short = Sortie(0, 2, s2.takeoff, s2.landing, s2.visits[:1])
    msgs = check_sorties([s1, s2_short], trails, FLEET)
    assert any("trail 9" in m and "not flown" in m for m in msgs)
    s2_dup = Sortie(0, 2, s2.takeoff, s2.landing, s2.visits + s1.visits[:1])
    msgs = check_sorties([s1, s2_dup], trails, FLEET)
    assert any("trail 0 is flown by 2 UAVs" in m for m in msgs)
    s1_twice = Sortie(0, 1, s1.takeoff, s1.landing, s1.visits + s1.visits[:1])
    assert any("flown 2 times" in m for m in check_sorties([s1_twice, s2], trails, FLEET))


def test_checker_finds_uav_and_count_errors():
    trails, (s1, s2) = _plan()
    again = Sortie(0, 1, s2.takeoff, s2.landing, s2.visits)
    assert any("UAV 1 flies 2 sorties" in m for m in check_sorties([s1, again], trails, FLEET))
    small = Fleet(num_uavs=1)
    msgs = check_sorties([s1, s2], trails, small)
    assert any("2 sorties but the fleet has 1 UAVs" in m for m in msgs)
    assert any("UAV number must be 1..1" in m for m in msgs)


def test_checker_applies_the_exact_limits():
    trails, sorties = _plan()
    spray = sum(t.length for t in trails[:2])
    flight = sorties[0].length
    # limits just under this sortie's figures: both are reported
    tight = Fleet(spray_time=(spray - 1.0) / 360.0, flight_time=(flight - 1.0) / 360.0, acceleration=0.0)
    msgs = check_sorties(sorties[:1], trails[:2], tight)
    assert any("one tank sprays" in m for m in msgs) and any("one battery flies" in m for m in msgs)
    exact = Fleet(spray_time=spray / 360.0, flight_time=max(flight, spray) / 360.0, acceleration=0.0)
    assert check_sorties(sorties[:1], trails[:2], exact) == []


def test_checker_finds_a_path_that_is_not_the_trail():
    trails, (s1, s2) = _plan()
    v = s1.visits[0]
    half = Visit(v.trail_id, v.entry, v.exit, v.path[:3] + (v.path[-1],), v.key)
    bad = Sortie(0, 1, s1.takeoff, s1.landing, (half,) + s1.visits[1:])
    msgs = check_sorties([bad, s2], trails, FLEET)
    assert any("not flown whole" in m or "skips a corner" in m for m in msgs)
    o = s2.visits[1]
    wrong = Visit(o.trail_id, o.entry, o.exit, (o.path[0], (50.0, 31.0), o.path[-1]), o.key)
    bad2 = Sortie(0, 2, s2.takeoff, s2.landing, (s2.visits[0], wrong))
    assert any("not the open trail" in m for m in check_sorties([s1, bad2], trails, FLEET))
    moved = Visit(v.trail_id, v.entry, (0.0, 0.0), v.path, v.key)
    bad3 = Sortie(0, 1, s1.takeoff, s1.landing, (moved,) + s1.visits[1:])
    msgs = check_sorties([bad3, s2], trails, FLEET)
    assert any("does not start at its entry and end at its exit" in m for m in msgs)


def _pack_every_candidate(order_pool, trails, ends, takeoff, landing, fleet, spray_cap, flight_cap, trail_m):
    """The greedy's packing as first written: every candidate's legs measured (detours searched) before
    the nearest that fits is taken. ``sorties._pack`` tries them nearest first; it must give the same."""
    left = list(order_pool)
    out = []
    while left:
        if len(out) == fleet.num_uavs:
            return None
        cur, spray, flown, seq = takeoff, 0.0, 0.0, []
        while True:
            best = None
            for idx in left:
                if spray + trails[idx].length > spray_cap:
                    continue
                for entry, exit_, key in ends[idx]:
                    leg = math.hypot(cur[0] - entry[0], cur[1] - entry[1])
                    if (flown + fleet.transit_m(cur, entry) + trail_m[idx]
                            + fleet.transit_m(exit_, landing) > flight_cap):
                        continue
                    if best is None or leg < best[0]:
                        best = (leg, idx, exit_, key, entry)
            if best is None:
                break
            leg, idx, exit_, key, entry = best
            seq.append((idx, key))
            spray += trails[idx].length
            flown += fleet.transit_m(cur, entry) + trail_m[idx]
            cur = exit_
            left.remove(idx)
        if not seq:
            return None
        out.append(seq)
    return out


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 10_000), acceleration=st.sampled_from([0.0, 2.5]), uavs=st.integers(1, 4))
def test_the_greedy_with_no_fly_packs_as_if_every_candidate_were_measured(seed, acceleration, uavs):
    """Nearest-first with the straight-leg bound, and the packings known hopeless before they run, give
    the sorties of measuring every candidate's detours (or None exactly when that gives None)."""
    import numpy as np

    from coverage_planner.core import sorties as packing
    from coverage_planner.core.nofly import NoFlyAreas

    rng = np.random.default_rng(seed)
    fields = [box(x, y, x + w, y + h) for x, y, w, h in
              zip(rng.uniform(0, 600, 3), rng.uniform(0, 600, 3), rng.uniform(20, 160, 3), rng.uniform(20, 160, 3))]
    sheds = [box(x, y, x + 15, y + 40) for x, y in zip(rng.uniform(-50, 650, 12), rng.uniform(-50, 650, 12))]
    fleet = Fleet(num_uavs=int(uavs), acceleration=acceleration, no_fly=NoFlyAreas(sheds, 2.0))
    ground = shapely_union(fields).difference(fleet.no_fly.union)
    trails = split_long_trails(offset_trails(ground, fleet.swath_width).trails, fleet) if not ground.is_empty else []
    if not trails:
        return
    car = (float(rng.uniform(-100, 0)), float(rng.uniform(-100, 700)))
    if fleet.no_fly.contains(car):
        return
    ends = [packing._ends(t) for t in trails]
    trail_m = [fleet.trail_m(t) for t in trails]
    caps = (fleet.spray_length - 1e-7, fleet.flight_length - 1e-7)
    ref = _pack_every_candidate(list(range(len(trails))), trails, ends, car, car, fleet, *caps, trail_m)
    assert packing._pack(list(range(len(trails))), trails, ends, car, car, fleet, *caps, trail_m) == ref
    if packing._hopeless(trails, ends, car, car, fleet, *caps, trail_m):
        assert ref is None
        assert packing._balanced_pack(trails, ends, car, car, fleet, *caps, trail_m) is None


def shapely_union(geoms):
    import shapely

    return shapely.union_all(geoms)
