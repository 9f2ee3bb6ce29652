"""Access-point refinement: the reduced MIQP (SCIP through cvxpy) and its exact DP check."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from shapely.geometry import LineString, Point, box

from coverage_planner.core.access import exact_access_points, refine_access_points, squared_objective
from coverage_planner.core.assign import plan_subarea
from coverage_planner.core.errors import InputError
from coverage_planner.core.model import Fleet, Trail, UavPlan
from coverage_planner.core.sorties import build_sortie, check_sorties, split_long_trails
from coverage_planner.core.trails import offset_trails

from .test_sorties import centre_trail, nested_loops

FLEET = Fleet()


def _plan(sorties) -> UavPlan:
    return UavPlan(0, tuple(sorties))


def test_one_loop_is_entered_at_its_point_nearest_the_car():
    loop = nested_loops(0, 0, 120, 80, 6.5, 1)[0]
    car = (150.0, 30.0)
    s = build_sortie(0, 1, car, car, [(loop, 0.6)])
    out, rep = refine_access_points(_plan([s]), [loop], FLEET, mip_gap=1e-6)
    assert rep.accepted and rep.sorties[0].kept
    (v,) = out.sorties[0].visits
    assert v.entry == pytest.approx((120.0, 30.0), abs=1e-5)
    assert out.sorties[0].length == pytest.approx(loop.length + 60.0, abs=1e-4)


def test_different_takeoff_and_landing_meet_at_the_midpoint_projection():
    loop = nested_loops(0, 0, 100, 100, 6.5, 1)[0]
    s = build_sortie(0, 1, (130.0, 20.0), (130.0, 60.0), [(loop, 0.0)])
    out, _ = refine_access_points(_plan([s]), [loop], FLEET, mip_gap=1e-6)
    v = out.sorties[0].visits[0]
    assert v.entry == pytest.approx((100.0, 40.0), abs=1e-5)  # minimiser of the two squared legs


def test_open_trail_is_turned_round_when_that_is_shorter():
    loop = nested_loops(0, 0, 60, 60, 6.5, 1)[0]
    strip = centre_trail(5, (10.0, 80.0), (90.0, 80.0))
    car = (100.0, 85.0)
    s = build_sortie(0, 1, car, car, [(strip, 0.0), (loop, 0.5)])  # enters the strip at its far end
    out, rep = refine_access_points(_plan([s]), [loop, strip], FLEET, mip_gap=1e-6)
    assert rep.accepted
    v = out.sorties[0].visits[0]
    assert v.entry == (90.0, 80.0) and v.exit == (10.0, 80.0)
    fixed, _ = refine_access_points(_plan([s]), [loop, strip], FLEET, mip_gap=1e-6, open_direction=False)
    assert fixed.sorties[0].visits[0].entry == (10.0, 80.0)


def _chain_case():
    loops = nested_loops(0, 0, 140, 90, 6.5, 4, rotate=1)
    strip = centre_trail(9, (40.0, 45.0), (100.0, 45.0))
    trails = loops + [strip]
    rng = np.random.default_rng(4)
    order = [loops[0], loops[2], strip, loops[3], loops[1]]
    s = build_sortie(0, 1, (-25.0, 10.0), (160.0, -10.0), [(t, float(rng.random())) for t in order])
    return trails, s


def test_miqp_matches_the_exact_dp_within_the_discretisation():
    trails, s = _chain_case()
    out, rep = refine_access_points(_plan([s]), trails, FLEET, mip_gap=1e-7, abs_gap=0.0, time_limit_s=10.0)
    r = rep.sorties[0]
    assert r.status in ("optimal", "gaplimit") and r.gap <= 1e-6  # SCIP's tolerances: 1e-6
    ex = exact_access_points(_plan([s]), trails, spacing=0.25)
    assert ex.bound > 0
    # continuous optimum in [DP - bound, DP]; SCIP's optimum is the continuous optimum
    assert ex.value - ex.bound - 1e-6 <= r.objective_after <= ex.value * (1 + 1e-6) + 1e-6
    # and a much finer DP gets closer to it from above
    fine = exact_access_points(_plan([s]), trails, spacing=0.05)
    assert r.objective_after <= fine.value * (1 + 1e-6) + 1e-6
    assert fine.value <= ex.value + 1e-6
    assert r.objective_after <= r.objective_before


def test_pruning_does_not_change_the_optimum():
    trails, s = _chain_case()
    _, with_p = refine_access_points(_plan([s]), trails, FLEET, mip_gap=1e-7, abs_gap=0.0, prune=True)
    _, without = refine_access_points(_plan([s]), trails, FLEET, mip_gap=1e-7, abs_gap=0.0, prune=False)
    assert with_p.n_pruned > 0 and without.n_pruned == 0
    assert with_p.n_binaries < without.n_binaries
    assert with_p.sorties[0].objective_after == pytest.approx(without.sorties[0].objective_after, rel=1e-6)


def _ga_case():
    field = box(0, 0, 210, 170).difference(box(90, 60, 120, 95))
    trails = split_long_trails(offset_trails(field, FLEET.swath_width).trails, FLEET)
    car = (-15.0, 80.0)
    plan = plan_subarea(trails, car, car, FLEET, seed=2, population=16, iterations=2, elites=3,
                        solve_improvements=6, polish_improvements=40)
    return trails, plan


@pytest.fixture(scope="module")
def ga_case():
    return _ga_case()


def test_refined_plan_is_valid_and_never_longer(ga_case):
    trails, plan = ga_case
    out, rep = refine_access_points(plan, trails, FLEET, time_limit_s=6.0)
    assert check_sorties(out.sorties, trails, FLEET) == []
    assert [s.uav for s in out.sorties] == [s.uav for s in plan.sorties]
    for before, after in zip(plan.sorties, out.sorties):
        assert [v.trail_id for v in after.visits] == [v.trail_id for v in before.visits]  # order kept
        assert after.length <= before.length + 1e-9
    total_b = sum(s.length for s in plan.sorties)
    total_a = sum(s.length for s in out.sorties)
    if rep.accepted:
        assert total_a < total_b
    else:
        assert out.sorties == plan.sorties and rep.message.startswith("kept the GA plan")
    assert rep.inter_trail_after == pytest.approx(sum(s.inter_trail_length for s in out.sorties))
    assert out.stats["inter_trail_miqp_m"] == pytest.approx(rep.inter_trail_after)
    assert out.stats["miqp_s"] == pytest.approx(rep.miqp_s)
    assert rep.objective_after <= rep.objective_before + 1e-6
    for r in rep.sorties:
        assert r.kept == (r.length_after < r.length_before)


def test_gap_to_the_exact_optimum_on_the_ga_plan(ga_case):
    trails, plan = ga_case
    _, rep = refine_access_points(plan, trails, FLEET, time_limit_s=6.0, abs_gap=0.0)
    ex = exact_access_points(plan, trails, spacing=0.5)
    for r, dp in zip(rep.sorties, ex.per_sortie):
        # SCIP's primal <= dual bound * (1 + gap) <= optimum * (1 + gap) <= DP value * (1 + gap)
        assert math.isfinite(r.gap)
        assert r.objective_after <= dp * (1 + r.gap) + 1e-6


def test_a_plan_with_nothing_to_gain_is_kept_with_a_reason():
    loop = nested_loops(0, 0, 120, 80, 6.5, 1)[0]
    car = (150.0, 30.0)
    best = build_sortie(0, 1, car, car, [(loop, (120 + 30) / loop.length)])  # already at (120, 30)
    assert best.visits[0].entry == pytest.approx((120.0, 30.0))
    out, rep = refine_access_points(_plan([best]), [loop], FLEET)
    assert not rep.accepted and out.sorties == (best,)
    assert "kept the GA plan" in rep.message
    (r,) = rep.sorties
    assert not r.kept and ("no better access points" in r.reason or "would not get shorter" in r.reason)
    # SCIP proved that nothing beats the input's point by more than its gap limit
    assert r.status == "optimal" and r.gap <= 5e-3 + 1e-9
    assert squared_objective(best) * (1 - 5e-3) - 1e-6 <= r.lower_bound <= squared_objective(best) + 1e-6


def test_exact_euclidean_dp_is_the_shortest_transit_for_the_order():
    trails, s = _chain_case()
    ex = exact_access_points(_plan([s]), trails, spacing=0.25, objective="euclidean")
    (ns,) = ex.plan.sorties
    assert ns.transit_length == pytest.approx(ex.value, rel=1e-9)
    assert ns.transit_length <= s.transit_length
    out, _ = refine_access_points(_plan([s]), trails, FLEET, mip_gap=1e-7, abs_gap=0.0)
    # the MIQP optimises a proxy: it cannot beat the Euclidean optimum by more than the grid
    assert out.sorties[0].transit_length >= ex.value - ex.bound - 1e-6
    assert check_sorties(ex.plan.sorties, trails, FLEET) == []


def test_dp_on_a_loop_and_a_point_is_the_shapely_distance():
    loop = nested_loops(0, 0, 90, 70, 6.5, 1)[0]
    car = (37.0, 120.0)
    s = build_sortie(0, 1, car, car, [(loop, 0.1)])
    ex = exact_access_points(_plan([s]), [loop], spacing=0.1, objective="euclidean")
    d = LineString(loop.coords).distance(Point(car))
    assert math.isclose(ex.value, 2 * d, abs_tol=1e-9)


def test_bad_inputs_are_input_errors():
    trails, s = _chain_case()
    with pytest.raises(InputError, match="objective"):
        exact_access_points(_plan([s]), trails, objective="manhattan")
    with pytest.raises(InputError, match="not given"):
        refine_access_points(_plan([s]), trails[:2], FLEET)
    with pytest.raises(InputError, match="no sorties"):
        refine_access_points(_plan([]), trails, FLEET)
    assert squared_objective(s) > 0


def test_an_access_point_on_a_corner_is_the_vertex_itself():
    # The car diagonal from the corner (100, 100): the optimum is the corner. SCIP's tolerances
    # would leave it a micrometre off; the exact polish puts it on the vertex, and the path does
    # not repeat the point.
    loop = Trail(0, ((0.0, 0.0), (100.0, 0.0), (100.0, 100.0), (0.0, 100.0), (0.0, 0.0)), True)
    car = (130.0, 130.0)
    s = build_sortie(0, 1, car, car, [(loop, 0.3)])
    out, rep = refine_access_points(_plan([s]), [loop], FLEET)
    assert rep.accepted
    (v,) = out.sorties[0].visits
    assert v.entry == (100.0, 100.0)  # exactly
    assert all(math.dist(a, b) > 1e-9 for a, b in zip(v.path[:-1], v.path[1:]))
    assert check_sorties(out.sorties, [loop], FLEET) == []


def test_report_keeps_the_start_and_scip_apart(ga_case):
    trails, plan = ga_case
    _, rep = refine_access_points(plan, trails, FLEET)
    assert not rep.time_capped and rep.nodes >= 0
    assert rep.objective_start <= rep.objective_before + 1e-6 and rep.start_gain >= -1e-6
    for r in rep.sorties:
        assert r.objective_start <= r.objective_before + 1e-6
        assert r.objective_after <= r.objective_start + 1e-6  # SCIP never returns worse than its start
        assert r.lower_bound <= r.objective_after + 1e-6  # a proven bound
        assert r.status in ("optimal", "gaplimit", "nodelimit") and r.gap <= 5e-3 + 1e-9
    # Started from the GA's own points, SCIP itself does the work, and its result is as good.
    _, from_input = refine_access_points(plan, trails, FLEET, start="input")
    assert from_input.objective_start == pytest.approx(from_input.objective_before)
    assert from_input.miqp_gain > 0.1 * from_input.objective_before
    for a, b in zip(from_input.sorties, rep.sorties):
        if a.status in ("optimal", "gaplimit"):
            assert a.objective_after <= b.objective_after / (1 - a.gap) + 1e-6


def _load_script(burn: bool) -> str:
    """A script that refines the ga_case plan and prints the access points (optionally under load)."""
    root = Path(__file__).resolve().parents[2]
    return f"""
import json, multiprocessing as mp, sys
sys.path.insert(0, {str(root)!r})
from tests.unit.test_access import _ga_case
from coverage_planner.core.access import refine_access_points
from coverage_planner.core.model import Fleet

def burn(stop):
    x = 0
    while not stop.is_set():
        x += 1

if __name__ == "__main__":
    trails, plan = _ga_case()
    stop = mp.Event()
    procs = [mp.Process(target=burn, args=(stop,)) for _ in range({2 if burn else 0})]
    for p in procs:
        p.start()
    out, rep = refine_access_points(plan, trails, Fleet())
    stop.set()
    for p in procs:
        p.join()
    print(json.dumps([[v.entry, v.path] for s in out.sorties for v in s.visits]))
    print(json.dumps([r.time_capped for r in rep.sorties]))
"""


def test_same_access_points_in_another_process_under_load(ga_case, tmp_path):
    # The result may not depend on timing: refine here, then again in a fresh process while two
    # other processes keep the CPUs busy. Every limit that decides is a count, so the access
    # points are identical (floats compared exactly, through JSON's round trip).
    import json
    import subprocess
    import sys

    trails, plan = ga_case
    out, rep = refine_access_points(plan, trails, FLEET)
    here = json.loads(json.dumps([[v.entry, v.path] for s in out.sorties for v in s.visits]))
    script = tmp_path / "refine_under_load.py"
    script.write_text(_load_script(burn=True))
    proc = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-2000:]
    lines = proc.stdout.strip().splitlines()
    capped = json.loads(lines[-1])
    assert not any(capped), "SCIP hit its safety cap under load; the test machine is far too slow"
    assert json.loads(lines[-2]) == here


def test_the_wall_clock_cap_is_reported_and_the_plan_stays_valid(ga_case):
    trails, plan = ga_case
    out, rep = refine_access_points(plan, trails, FLEET, time_limit_s=1e-4, prune=False, mip_gap=0.0,
                                    abs_gap=0.0, start="input")
    assert rep.time_capped and any(r.time_capped and "timelimit" in r.status for r in rep.sorties)
    assert "safety cap" in rep.message and out.stats["miqp_time_capped"]
    assert check_sorties(out.sorties, trails, FLEET) == []
    for before, after in zip(plan.sorties, out.sorties):
        assert after.length <= before.length + 1e-9


def test_windows_refine_long_sorties_locally(ga_case):
    trails, plan = ga_case
    out, rep = refine_access_points(plan, trails, FLEET, window=4)
    assert check_sorties(out.sorties, trails, FLEET) == []
    assert any(r.windows > 1 for r in rep.sorties)
    for before, after in zip(plan.sorties, out.sorties):
        assert after.length <= before.length + 1e-9
    assert rep.objective_after <= rep.objective_before


def test_cancel_is_honoured_between_sorties(ga_case):
    from coverage_planner.core.errors import Canceled
    from coverage_planner.core.progress import NullProgress

    class CancelNow(NullProgress):
        def canceled(self) -> bool:
            return True

    trails, plan = ga_case
    with pytest.raises(Canceled):
        refine_access_points(plan, trails, FLEET, progress=CancelNow())


def _key_nearest(trail, p):
    keys = np.linspace(0.0, 1.0, 401)[:-1]
    pts = [build_sortie(0, 1, p, p, [(trail, float(k))]).visits[0].entry for k in keys]
    return float(keys[int(np.argmin([math.dist(q, p) for q in pts]))])


def test_the_miqp_sees_the_detour_round_a_no_fly_building(monkeypatch):
    """A shed between the car and the field: the leg to the field's nearest point flies round the
    shed. With straight legs the MIQP keeps that nearest point (the straight-line optimum the GA
    gave it); with the detour's anchors it moves the access point along the field to where the
    detour ends, and the real flight gets shorter (hand-computed: about 13 m)."""
    from dataclasses import replace

    import coverage_planner.core.access as access
    from coverage_planner.core.access import _chain_of, _objective, _sol_of_sortie
    from coverage_planner.core.nofly import NoFlyAreas

    a = replace(nested_loops(0, 0, 60, 60, 6.5, 1)[0], trail_id=1)
    fleet = Fleet(num_uavs=1, acceleration=0.0, no_fly=NoFlyAreas([box(20, 70, 40, 100)], 2.0))
    car = (30.0, 150.0)
    s = build_sortie(0, 1, car, car, [(a, _key_nearest(a, (30.0, 60.0)))])
    assert s.visits[0].entry == pytest.approx((30.0, 60.0))
    assert len(fleet.transit(car, s.visits[0].entry)) > 2  # the leg is bent round the shed
    # the chain's objective of the sortie as it is equals the sortie's own (anchored legs = real pieces)
    ch = _chain_of(s, {1: a}, True, fleet)
    assert ch.anchor(0) is not None and ch.anchor(1) is not None
    assert _objective(ch, _sol_of_sortie(ch, s)) == pytest.approx(squared_objective(s, fleet), rel=1e-9)

    out, rep = refine_access_points(_plan([s]), [a], fleet, mip_gap=1e-6)
    assert rep.accepted and rep.sorties[0].kept
    new = out.sorties[0]
    assert new.visits[0].entry[0] == pytest.approx(20.0 - 2.0 - 0.2, abs=0.3)  # below the detour's corner
    assert fleet.flown_m(s) - fleet.flown_m(new) == pytest.approx(13.4, abs=1.0)
    assert not check_sorties([new], [a], fleet)

    monkeypatch.setattr(access, "_anchors_of", lambda *args: [])  # the same refinement with straight legs
    straight, rep2 = refine_access_points(_plan([s]), [a], fleet, mip_gap=1e-6)
    assert not rep2.accepted and straight.sorties[0] == s
