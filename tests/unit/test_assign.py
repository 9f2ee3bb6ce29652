"""MVRP-RKGA: trail assignment and order of one sub-area (small GA settings: fast tests)."""

from __future__ import annotations

import pytest
from shapely.geometry import box

from coverage_planner.core.assign import plan_subarea
from coverage_planner.core.errors import Canceled, InfeasibleError, InputError
from coverage_planner.core.model import Fleet, Trail
from coverage_planner.core.progress import NullProgress
from coverage_planner.core.sorties import check_sorties, greedy_sorties, split_long_trails
from coverage_planner.core.trails import offset_trails

from .test_sorties import centre_trail, nested_loops

FLEET = Fleet(acceleration=0.0)  # the paper's constant speed: these tests check metre arithmetic
SMALL = dict(population=16, iterations=2, elites=3, solve_improvements=6, polish_improvements=40)


def _trails():
    return nested_loops(0, 0, 230, 190, 6.5, 12, rotate=1) + [
        centre_trail(40, (115.0, 70.0), (115.0, 120.0)),
        centre_trail(41, (60.0, 95.0), (170.0, 95.0)),
    ]


@pytest.fixture(scope="module")
def case():
    trails = _trails()
    takeoff, landing = (-30.0, -20.0), (-30.0, 210.0)
    plan = plan_subarea(trails, takeoff, landing, FLEET, subarea_id=5, seed=3, **SMALL)
    return trails, takeoff, landing, plan


def test_every_trail_flown_once_within_both_limits(case):
    trails, takeoff, landing, plan = case
    assert check_sorties(plan.sorties, trails, FLEET) == []
    flown = sorted(v.trail_id for s in plan.sorties for v in s.visits)
    assert flown == sorted(t.trail_id for t in trails)
    assert len(plan.sorties) <= FLEET.num_uavs
    for s in plan.sorties:
        assert s.subarea_id == 5 and s.takeoff == takeoff and s.landing == landing
        assert s.spray_length <= FLEET.spray_length and s.length <= FLEET.flight_length


def test_ga_never_worse_than_the_greedy_witness(case):
    trails, takeoff, landing, plan = case
    greedy = greedy_sorties(trails, takeoff, landing, FLEET)
    assert greedy is not None
    longest = max(s.length for s in plan.sorties)
    assert longest <= max(s.length for s in greedy) + 1e-9
    assert plan.stats["greedy_longest_m"] == pytest.approx(max(s.length for s in greedy))
    assert plan.stats["longest_sortie_m"] == pytest.approx(longest)
    # best fitness never gets worse from one generation to the next (elitism)
    hist = plan.stats["best_fitness"]
    assert all(b <= a + 1e-9 for a, b in zip(hist, hist[1:]))
    assert hist[-1] == pytest.approx(longest)


def test_stats_match_the_sorties(case):
    _, _, _, plan = case
    st = plan.stats
    assert st["inter_trail_ga_m"] == pytest.approx(sum(s.inter_trail_length for s in plan.sorties))
    assert st["transit_ga_m"] == pytest.approx(sum(s.transit_length for s in plan.sorties))
    assert st["total_flight_m"] == pytest.approx(sum(s.length for s in plan.sorties))
    assert st["n_solves"] >= SMALL["population"]
    assert st["ga_s"] > 0


def test_same_seed_same_plan(case):
    trails, takeoff, landing, plan = case
    again = plan_subarea(trails, takeoff, landing, FLEET, subarea_id=5, seed=3, **SMALL)
    assert again.sorties == plan.sorties
    assert again.stats["keys"] == plan.stats["keys"]


def test_offset_trails_of_a_field_with_an_obstacle():
    field = box(0, 0, 210, 170).difference(box(90, 60, 120, 95))
    trails = split_long_trails(offset_trails(field, FLEET.swath_width).trails, FLEET)
    plan = plan_subarea(trails, (-15.0, 80.0), (-15.0, 80.0), FLEET, seed=1, **SMALL)
    assert check_sorties(plan.sorties, trails, FLEET) == []
    greedy = greedy_sorties(trails, (-15.0, 80.0), (-15.0, 80.0), FLEET)
    if greedy is not None:
        assert plan.stats["longest_sortie_m"] <= max(s.length for s in greedy) + 1e-9


def test_fewer_trails_than_uavs_leaves_uavs_on_the_car():
    trails = nested_loops(0, 0, 60, 40, 6.5, 2)
    progress = NullProgress()
    plan = plan_subarea(trails, (-5.0, 0.0), (-5.0, 0.0), FLEET, progress=progress, **SMALL)
    assert check_sorties(plan.sorties, trails, FLEET) == []
    assert 1 <= len(plan.sorties) <= 2
    assert plan.stats["idle_uavs"] == FLEET.num_uavs - len(plan.sorties)
    assert any("stay on the car" in w for w in plan.stats["warnings"])
    assert any("stay on the car" in w for w in progress.warnings)


def test_tight_battery_is_met_exactly():
    # One UAV whose tank and battery barely allow the work (2,864 m of loops, 2,880 m of tank,
    # 3,078 m of battery): the plan meets the exact rule, decimetre rounding included.
    trails = nested_loops(0, 0, 150, 120, 6.5, 8)
    fleet = Fleet(num_uavs=1, spray_time=8.0, flight_time=8.55, acceleration=0.0)
    assert fleet.spray_length - sum(t.length for t in trails) < 20.0
    plan = plan_subarea(trails, (-10.0, -10.0), (-10.0, -10.0), fleet, **SMALL)
    assert check_sorties(plan.sorties, trails, fleet) == []
    (s,) = plan.sorties
    assert s.length <= fleet.flight_length
    assert fleet.flight_length - s.length < 250.0  # the limit really binds here


def test_empty_subarea_is_an_input_error():
    with pytest.raises(InputError, match="sub-area 4: there are no trails"):
        plan_subarea([], (0.0, 0.0), (0.0, 0.0), FLEET, subarea_id=4)


def test_too_much_spraying_is_infeasible_with_figures():
    trails = nested_loops(0, 0, 400, 400, 6.5, 20)
    msg = r"sub-area 7: .* need 2[0-9.]+ km of spraying but 4 UAVs spray 14.40 km"
    with pytest.raises(InfeasibleError, match=msg):
        plan_subarea(trails, (0.0, -10.0), (0.0, -10.0), FLEET, subarea_id=7)


def test_a_trail_longer_than_a_tank_is_infeasible():
    big = Trail(3, ((0.0, 0.0), (1000.0, 0.0), (1000.0, 1000.0), (0.0, 1000.0), (0.0, 0.0)), True)
    with pytest.raises(InfeasibleError, match=r"trail 3 is 4.00 km long but one tank sprays 3.60 km"):
        plan_subarea([big], (0.0, -1.0), (0.0, -1.0), FLEET, subarea_id=2)


def test_a_trail_too_far_from_the_car_is_infeasible():
    far = Trail(0, ((1300.0, 0.0), (2300.0, 0.0), (2300.0, 500.0), (1300.0, 500.0), (1300.0, 0.0)), True)
    with pytest.raises(InfeasibleError, match="too far from the car"):
        plan_subarea([far], (0.0, 0.0), (0.0, 0.0), FLEET, subarea_id=1)


def test_packing_that_cannot_be_done_is_infeasible():
    # Five loops of 2.6 km each: 13 km fit the 14.4 km of four tanks in total, but no tank
    # takes two of them, so four UAVs cannot fly five.
    trails = [
        Trail(i, ((0.0, 200.0 * i), (1000.0, 200.0 * i), (1000.0, 200.0 * i + 300.0),
                  (0.0, 200.0 * i + 300.0), (0.0, 200.0 * i)), True)
        for i in range(5)
    ]
    with pytest.raises(InfeasibleError, match="sub-area 9: no assignment of its 5 trails"):
        plan_subarea(trails, (-10.0, 0.0), (-10.0, 0.0), FLEET, subarea_id=9, **SMALL)


class _CancelAfter(NullProgress):
    def __init__(self, n: int) -> None:
        super().__init__()
        self.n = n

    def canceled(self) -> bool:
        self.n -= 1
        return self.n < 0


def test_cancel_is_honoured():
    with pytest.raises(Canceled):
        plan_subarea(_trails(), (-30.0, -20.0), (-30.0, -20.0), FLEET, progress=_CancelAfter(5), **SMALL)


def test_bad_ga_settings_are_input_errors():
    with pytest.raises(InputError, match="elites"):
        plan_subarea(_trails(), (0.0, 0.0), (0.0, 0.0), FLEET, population=5, elites=5)


def test_default_settings_give_a_checked_plan_with_no_time_cap(case):
    trails, takeoff, landing, _ = case
    plan = plan_subarea(trails, takeoff, landing, FLEET, subarea_id=5, seed=3)
    assert check_sorties(plan.sorties, trails, FLEET) == []
    # every solve ended on its solution limit or at a local optimum, never on the clock
    assert plan.stats["n_time_capped"] == 0 and not plan.stats["time_capped"]
    assert plan.stats["n_solves"] == 20 + 2 * (20 - 4) + 1  # population, offspring, polish (elites = 20 // 5)
    greedy = greedy_sorties(trails, takeoff, landing, FLEET)
    assert plan.stats["longest_sortie_m"] <= max(s.length for s in greedy) + 1e-9


def test_a_solve_stopped_by_the_clock_is_reported(case):
    trails, takeoff, landing, _ = case
    progress = NullProgress()
    plan = plan_subarea(trails, takeoff, landing, FLEET, subarea_id=5, seed=3, population=6, elites=2,
                        iterations=1, solve_improvements=2000, solve_time_limit_ms=1, polish_improvements=0,
                        progress=progress)
    assert plan.stats["n_time_capped"] > 0 and plan.stats["time_capped"]
    assert any("stopped on their time limit" in w for w in plan.stats["warnings"])
    assert any("may differ from run to run" in w for w in progress.warnings)
    assert check_sorties(plan.sorties, trails, FLEET) == []  # still a valid plan
    assert plan.stats["longest_sortie_m"] <= plan.stats["greedy_longest_m"] + 1e-9


def test_access_rounds_never_make_the_plan_worse(case):
    trails, takeoff, landing, plan = case
    better = plan_subarea(trails, takeoff, landing, FLEET, subarea_id=5, seed=3, access_rounds=2, **SMALL)
    assert check_sorties(better.sorties, trails, FLEET) == []
    assert better.stats["longest_sortie_m"] <= plan.stats["longest_sortie_m"] + 1e-9
    hist = better.stats["best_fitness"]
    assert all(b <= a + 1e-9 for a, b in zip(hist, hist[1:]))
