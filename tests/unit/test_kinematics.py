"""The corner model (issue 10) against hand-computed cases."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from coverage_planner.core.kinematics import Motion, corner_limits, flight_time, vertex_times

M = Motion(speed=6.0, acceleration=2.5)


def test_straight_segment_long_enough_to_reach_speed():
    # accelerate 0 -> 6 m/s: 2.4 s over 7.2 m; brake the same; cruise (100 - 14.4) m at 6 m/s
    assert flight_time([(0, 0), (100, 0)], M) == pytest.approx(2 * 2.4 + 85.6 / 6.0)


def test_segment_too_short_to_reach_speed():
    # 10 m: peak sqrt(a·L) = 5 m/s < 6; time 2·sqrt(L/a) = 2·2 s
    assert flight_time([(0, 0), (10, 0)], M) == pytest.approx(4.0)


def test_square_loop_stops_at_every_corner():
    # a 50 m square from a corner back to it: four 90° turns, each a stop, four equal segments
    one = 2 * 2.4 + (50 - 14.4) / 6.0
    sq = [(0, 0), (50, 0), (50, 50), (0, 50), (0, 0)]
    assert flight_time(sq, M) == pytest.approx(4 * one)
    assert list(corner_limits(np.asarray(sq, float), 6.0)) == [0.0, 0.0, 0.0, 0.0, 0.0]


def test_u_turn_is_two_stops():
    # 100 m out, 6.5 m across, 100 m back: the across leg starts and ends at rest (peak sqrt(2.5·6.5))
    across = 2 * math.sqrt(6.5 / 2.5)
    leg = 2 * 2.4 + 85.6 / 6.0
    assert flight_time([(0, 0), (100, 0), (100, 6.5), (0, 6.5)], M) == pytest.approx(2 * leg + across)


def test_gentle_corner_is_passed_at_speed_cos_theta():
    # a 60° turn: the vertex is passed at 6·cos 60° = 3 m/s
    xy = np.array([(0, 0), (100, 0), (100 + 100 * math.cos(math.pi / 3), 100 * math.sin(math.pi / 3))])
    assert corner_limits(xy, 6.0)[1] == pytest.approx(3.0)
    # braking 6 -> 3 m/s takes 1.2 s over 5.4 m; accelerating back the same
    leg = 2.4 + 1.2 + (100 - 7.2 - 5.4) / 6.0
    assert flight_time(xy, M) == pytest.approx(2 * leg)


def test_constant_speed_is_the_paper_model():
    sq = [(0, 0), (50, 0), (50, 50), (0, 50), (0, 0)]
    assert flight_time(sq, Motion(6.0, 0.0)) == pytest.approx(200 / 6.0)


def test_repeated_points_take_no_time():
    t = vertex_times([(0, 0), (10, 0), (10, 0), (20, 0)], M)
    assert t[1] == t[2] and t[3] == pytest.approx(flight_time([(0, 0), (20, 0)], M))


@given(st.lists(st.tuples(st.floats(-200, 200), st.floats(-200, 200)), min_size=2, max_size=12),
       st.floats(0.5, 5.0))
def test_never_faster_than_constant_speed_and_times_rise(pts, accel):
    m = Motion(6.0, accel)
    t = vertex_times(pts, m)
    length = sum(math.dist(a, b) for a, b in zip(pts, pts[1:]))
    assert np.all(np.diff(t) >= -1e-9)
    assert t[-1] >= length / 6.0 - 1e-9
