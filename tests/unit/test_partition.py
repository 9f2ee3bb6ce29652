"""PARTITION stage: Voronoi-seed GA, real feasibility witnesses, unfixable inputs, strip baseline."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
import shapely
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from shapely import affinity
from shapely.geometry import LineString, MultiPolygon, Polygon, box

from coverage_planner.core import geometry
from coverage_planner.core import partition as part
from coverage_planner.core.errors import Canceled, FleetError, InfeasibleError, InputError
from coverage_planner.core.model import Fleet
from coverage_planner.core.partition import (
    constraint_violation,
    default_radio_margin,
    min_enclosing_circle,
    partition_farm,
    partition_fitness,
    strip_baseline,
)
from coverage_planner.core.progress import NullProgress
from coverage_planner.core.sorties import check_sorties, greedy_sorties

#: A small fleet so that small farms need several sub-areas: K·A_max = 2 · 720 m · 6.5 m = 9,360 m².
SMALL = Fleet(num_uavs=2, speed=6.0, swath_width=6.5, spray_time=2.0, flight_time=4.0, comm_radius=300.0)
#: GA settings for unit tests (the paper's 200 x 15 runs in the benchmark).
FAST = dict(population=40, iterations=8)


# --------------------------------------------------------------------------- shared checkers


def _union(res) -> shapely.Geometry:
    return shapely.union_all([s.geometry for s in res.subareas])


def assert_tiles(res, farm) -> None:
    """Sub-areas cover the sprayable farm exactly once (areas to 1e-6 of the farm's area)."""
    area = farm.area
    union = _union(res)
    assert abs(union.area - area) <= 1e-6 * area
    assert union.symmetric_difference(farm).area <= 1e-6 * area
    geoms = [s.geometry for s in res.subareas]
    overlap = 0.0
    tree = shapely.STRtree(geoms)
    a, b = tree.query(geoms, predicate="intersects")
    for i, j in zip(a.tolist(), b.tolist()):
        if i < j:
            overlap += geoms[i].intersection(geoms[j]).area
    assert overlap <= 1e-6 * area
    assert abs(sum(s.area for s in res.subareas) - area) <= 1e-6 * area
    assert abs(res.area - area) <= 1e-6 * area


def assert_feasible(res, fleet: Fleet, stops: np.ndarray | None = None) -> None:
    """Every sub-area has a stop within the radio radius of all of it and <= K sorties that
    fly all its trails within the exact Fleet rule, re-checked from scratch."""
    radius = fleet.comm_radius - default_radio_margin(fleet.comm_radius)
    assert res.radio_radius == pytest.approx(radius)
    assert len(res.subareas) == len(res.stops) == len(res.sorties) == res.n_final
    ids = [t.trail_id for s in res.subareas for t in s.trails]
    assert len(ids) == len(set(ids)), "trail ids must be unique over the farm"
    for sa, stop, sorties in zip(res.subareas, res.stops, res.sorties):
        assert sa.subarea_id == res.subareas.index(sa) + 1
        hull = shapely.get_coordinates(sa.geometry.convex_hull)
        far = float(np.max(np.hypot(hull[:, 0] - stop[0], hull[:, 1] - stop[1])))
        assert far <= radius + 1e-6, f"sub-area {sa.subarea_id}: {far:.1f} m from its stop"
        assert sa.max_radius == pytest.approx(far, abs=1e-6)
        if stops is not None:
            assert np.min(np.hypot(stops[:, 0] - stop[0], stops[:, 1] - stop[1])) <= 1e-9
        assert check_sorties(sorties, sa.trails, fleet) == []
        assert len(sorties) <= fleet.num_uavs
        for s in sorties:
            assert s.subarea_id == sa.subarea_id
            assert fleet.sortie_ok(s.spray_length, s.length)
            assert s.takeoff == stop and s.landing == stop
        if sa.trails:
            assert greedy_sorties(sa.trails, stop, stop, fleet) is not None
        cover = sa.geometry.buffer(1e-6)
        for t in sa.trails:
            assert cover.covers(LineString(t.coords)), f"trail {t.trail_id} leaves sub-area {sa.subarea_id}"


def _signature(res) -> tuple:
    return (
        tuple(shapely.to_wkb(s.geometry) for s in res.subareas),
        res.stops,
        tuple(tuple(t.coords for t in s.trails) for s in res.subareas),
    )


# --------------------------------------------------------------------------- the method


def test_rectangle_with_obstacle_tiles_feasible_and_n_at_least_the_papers():
    farm = box(0, 0, 240, 160).difference(box(100, 60, 130, 90))
    res = partition_farm(farm, SMALL, seed=3, **FAST)
    cap = SMALL.num_uavs * SMALL.max_area_per_uav
    assert cap == pytest.approx(9360.0)
    assert res.n_initial == math.ceil(farm.area / cap) == 5
    assert res.n_final >= res.n_initial
    assert res.n_start >= res.n_initial
    assert_tiles(res, farm)
    assert_feasible(res, SMALL)
    assert 0.0 <= res.narrow_area <= 1e-3 * farm.area  # the cuts leave no real shards
    assert res.ga_runs and all(len(r.best) == FAST["iterations"] + 1 for r in res.ga_runs)
    assert all(b1 >= b0 - 1e-9 for r in res.ga_runs for b0, b1 in zip(r.best, r.best[1:])), "elites kept"


def test_paper_fleet_gives_seven_subareas_on_a_paper_sized_farm():
    # 617,210 m² (the paper's farm) with the paper's fleet: n >= ceil(617,210 / 93,600) = 7.
    farm = box(0, 0, 1010, 611.1)
    assert farm.area == pytest.approx(617_211, abs=1)
    res = partition_farm(farm, Fleet(), seed=0, population=60, iterations=10)
    assert res.n_initial == 7
    assert res.n_final >= 7
    assert_tiles(res, farm)
    assert_feasible(res, Fleet())


def test_stop_candidates_are_used_and_radio_holds():
    farm = MultiPolygon([box(0, 0, 150, 120), box(160, 0, 300, 120)])
    xs = np.arange(0, 301, 10.0)
    stops = np.vstack(
        [np.column_stack([xs, np.full_like(xs, -5.0)]), np.column_stack([xs, np.full_like(xs, 125.0)])]
    )
    res = partition_farm(farm, SMALL, stop_candidates=stops, seed=1, **FAST)
    assert_tiles(res, farm)
    assert_feasible(res, SMALL, stops)


def test_same_seed_same_partition():
    farm = Polygon([(0, 0), (260, 0), (260, 90), (120, 90), (120, 200), (0, 200)])
    a = partition_farm(farm, SMALL, seed=11, **FAST)
    b = partition_farm(farm, SMALL, seed=11, **FAST)
    assert _signature(a) == _signature(b)
    assert [r.best for r in a.ga_runs] == [r.best for r in b.ga_runs]


def test_fields_keep_their_ids_and_pieces_stay_in_their_field():
    f1 = box(0, 0, 120, 100)
    f2 = box(125, 0, 260, 100)
    res = partition_farm([("north", f1), ("south", f2)], SMALL, seed=2, **FAST)
    assert_tiles(res, shapely.union_all([f1, f2]))
    by_id = {"north": f1, "south": f2}
    for sa in res.subareas:
        for t in sa.trails:
            assert t.field_id in by_id
            assert by_id[t.field_id].buffer(1e-6).covers(LineString(t.coords))


def test_overlapping_fields_are_planned_once():
    f1 = box(0, 0, 120, 100)
    f2 = box(100, 0, 220, 100)
    res = partition_farm([(1, f1), (2, f2)], SMALL, seed=0, **FAST)
    union = shapely.union_all([f1, f2])
    assert_tiles(res, union)
    assert any("field 2 overlaps field(s) 1" in w for w in res.warnings)


def test_long_thin_field_is_split_until_radio_fits():
    # 2 km x 20 m: 40,000 m² fits one battery cycle of the paper's fleet by area, but no
    # 475 m radio disc holds it: at least ceil(2000 / 950) = 3 sub-areas.
    farm = box(0, 0, 2000, 20)
    res = partition_farm(farm, Fleet(), seed=0, **FAST)
    assert res.n_initial == 1
    assert res.n_final >= 3
    assert_tiles(res, farm)
    assert_feasible(res, Fleet())


def test_distant_clusters_are_partitioned_apart():
    # Two blocks 3 km apart: no sub-area may hold pieces of both.
    a = box(0, 0, 150, 100)
    b = box(3000, 0, 3150, 100)
    res = partition_farm(MultiPolygon([a, b]), SMALL, seed=0, **FAST)
    assert res.clusters == 2
    for sa in res.subareas:
        assert sa.geometry.intersects(a) != sa.geometry.intersects(b)
    assert_feasible(res, SMALL)


def test_large_cluster_is_cut_into_groups():
    farm = box(0, 0, 600, 150)  # 90,000 m² = 9.6 x K·A_max of SMALL: 10+ sub-areas, groups of <= 4
    res = partition_farm(farm, SMALL, seed=0, max_group=4, **FAST)
    assert res.groups >= 3
    assert all(r.n <= 4 + 2 for r in res.ga_runs)  # a group, or a group re-partitioned (repartitions=2)
    assert_tiles(res, farm)
    assert_feasible(res, SMALL)


def test_checker_rejects_what_does_not_fit_and_says_why():
    fleet = Fleet()
    radius = fleet.comm_radius - default_radio_margin(fleet.comm_radius)
    checker = part._Checker(fleet, radius, None, part.default_tools(), "skip", 3)
    big = checker.check([(1, box(0, 0, 400, 300))], "test")  # 120,000 m² > 93,600 m²
    assert not big.ok and big.reason.startswith("battery") and "4 tanks spray 14,400 m" in big.reason
    wide = checker.check([(1, box(0, 0, 1000, 30))], "test")  # 1 km long: no 475 m disc holds it
    assert not wide.ok and wide.reason.startswith("radio")
    ok = checker.check([(1, box(0, 0, 250, 250))], "test")
    assert ok.ok and ok.sorties and check_sorties(ok.sorties, ok.trails, fleet) == []


# --------------------------------------------------------------------------- unfixable input


def test_field_too_far_from_every_stop_is_named():
    near = box(0, 0, 100, 100)
    far = box(1500, 0, 1600, 100)
    stops = np.array([[50.0, -10.0], [0.0, -10.0], [100.0, -10.0]])
    with pytest.raises(InfeasibleError) as e:
        partition_farm([(7, near), (12, far)], Fleet(), stop_candidates=stops, **FAST)
    msg = str(e.value)
    assert "field 12" in msg and "field 7" not in msg
    assert "from the nearest road" in msg and "COMM_RADIUS is 500 m" in msg
    assert "add a road" in msg


def test_field_whose_transit_alone_exceeds_a_battery_is_named():
    # Radio would allow it (comm 5 km) but 2 x 700 m of transit exceeds the 1,080 m battery.
    fleet = Fleet(num_uavs=2, spray_time=2.0, flight_time=3.0, comm_radius=5000.0)
    field = box(700, 0, 760, 60)
    stops = np.array([[0.0, 0.0]])
    with pytest.raises(InfeasibleError) as e:
        partition_farm([("far", field)], fleet, stop_candidates=stops, **FAST)
    assert "field far" in str(e.value) and "battery" in str(e.value)


def test_cap_on_subareas_raises_with_the_figures():
    farm = box(0, 0, 240, 160)
    with pytest.raises(InfeasibleError, match="max_subareas"):
        partition_farm(farm, SMALL, max_subareas=2, **FAST)


@pytest.mark.parametrize(
    "kwargs",
    [
        dict(num_uavs=0),
        dict(num_uavs=2.5),
        dict(speed=0.0),
        dict(swath_width=-1.0),
        dict(spray_time=0.0),
        dict(flight_time=float("nan")),
        dict(comm_radius=0.0),
        dict(spray_time=20.0, flight_time=15.0),
    ],
)
def test_bad_fleet_is_a_fleet_error(kwargs):
    with pytest.raises(FleetError):
        Fleet(**kwargs)


@pytest.mark.parametrize(
    "kwargs",
    [
        dict(population=1),
        dict(iterations=-1),
        dict(weights=(-1.0, 1.0, 1.0)),
        dict(weights=(0.0, 0.0, 0.0)),
        dict(elite_fraction=1.5),
        dict(mutation_rate=-0.1),
        dict(narrow="wide"),
        dict(radio_margin=600.0),
        dict(penalty=-1.0),
        dict(max_group=0),
        dict(snap_fraction=1.0),
        dict(stop_candidates=np.zeros((3, 3))),
        dict(stop_candidates=np.zeros((0, 2))),
    ],
)
def test_bad_options_are_input_errors(kwargs):
    with pytest.raises(InputError):
        partition_farm(box(0, 0, 50, 50), Fleet(), **kwargs)


def test_empty_area_is_an_input_error():
    with pytest.raises(InputError, match="nothing to spray"):
        partition_farm(Polygon(), Fleet())


# --------------------------------------------------------------------------- progress and cancel


class _Recorder(NullProgress):
    def __init__(self, cancel_after: int | None = None) -> None:
        super().__init__()
        self.history: list[float] = []
        self.cancel_after = cancel_after

    def set_fraction(self, fraction: float) -> None:
        super().set_fraction(fraction)
        self.history.append(fraction)

    def canceled(self) -> bool:
        return self.cancel_after is not None and len(self.history) >= self.cancel_after


def test_progress_is_monotone_and_reaches_one():
    pr = _Recorder()
    partition_farm(box(0, 0, 240, 160), SMALL, progress=pr, **FAST)
    assert pr.history == sorted(pr.history)
    assert pr.history[-1] == pytest.approx(1.0)
    assert len(pr.history) >= FAST["iterations"]
    assert any("sub-areas" in m for m in pr.messages)


def test_cancel_is_honoured():
    pr = _Recorder(cancel_after=3)
    with pytest.raises(Canceled):
        partition_farm(box(0, 0, 240, 160), SMALL, progress=pr, **FAST)


# --------------------------------------------------------------------------- pieces of the method


def test_fitness_is_equation_one_with_scaled_weights():
    rng = np.random.default_rng(0)
    areas = rng.uniform(80, 120, size=(5, 6))
    perims = rng.uniform(30, 60, size=(5, 6))
    w = (0.7, 1.3, 2.0)
    f = partition_fitness(areas, perims, w)
    mu_a = areas.mean(axis=1)
    c0 = 2 * np.sqrt(np.pi * mu_a)
    raw = w[0] * mu_a**2 / areas.var(axis=1) + w[1] * perims.mean(axis=1) ** 2 / perims.var(axis=1)
    raw += w[2] * c0 / perims.max(axis=1)
    np.testing.assert_allclose(f, raw, rtol=1e-12)
    # Dimensionless: metres -> kilometres changes nothing.
    np.testing.assert_allclose(partition_fitness(areas * 1e-6, perims * 1e-3, w), f, rtol=1e-9)


def test_fitness_prefers_balanced_areas_and_survives_zero_variance():
    equal = np.full((1, 4), 100.0)
    perims = np.array([[40.0, 41.0, 39.0, 44.0]])
    unequal = np.array([[70.0, 130.0, 100.0, 100.0]])
    fe = partition_fitness(equal, perims)
    fu = partition_fitness(unequal, perims)
    assert np.isfinite(fe).all() and fe[0] > fu[0]
    both_flat = partition_fitness(equal, np.full((1, 4), 40.0))
    assert np.isfinite(both_flat).all()
    expected = 1 / part.AREA_CV2_FLOOR + 1 / part.PERIMETER_CV2_FLOOR + 2 * math.sqrt(math.pi * 100) / 40
    assert both_flat[0] == pytest.approx(expected)


def test_constraint_violation():
    caps = dict(area_cap=100.0, radius_cap=475.0)
    v = constraint_violation(np.array([[90.0, 110.0]]), np.array([[400.0, 570.0]]), **caps)
    assert v[0] == pytest.approx(0.1 + 0.2)
    assert constraint_violation(np.array([[90.0]]), np.array([[400.0]]), **caps)[0] == 0.0


def _exact_cells(farm, seeds):
    vor = shapely.voronoi_polygons(shapely.multipoints(seeds), extend_to=farm.envelope.buffer(1000))
    out = []
    for s in seeds:
        cell = next(c for c in vor.geoms if c.contains(shapely.Point(s)))
        out.append(cell.intersection(farm))
    return out


def test_sample_grid_estimates_areas_and_perimeters():
    farm = Polygon(
        [(0, 0), (400, 0), (400, 150), (170, 150), (170, 300), (0, 300)], [[(50, 50), (90, 50), (90, 90)]]
    )
    farm = affinity.rotate(farm, 17, origin=(0, 0))
    pieces = [(1, farm)]
    n = 5
    smp = part._build_samples(pieces, n, 400)
    assert smp.w.sum() == pytest.approx(farm.area, rel=1e-9)
    assert smp.bw.sum() == pytest.approx(farm.length, rel=1e-9)
    rng = np.random.default_rng(5)
    for _ in range(4):
        seeds = smp.xy[rng.choice(len(smp.xy), n, replace=False)]
        areas, perims, radii = part._cell_stats(smp, seeds[None], None)
        cells = _exact_cells(farm, seeds + smp.origin)
        exact_a = np.array([c.area for c in cells])
        exact_c = np.array([c.length for c in cells])
        np.testing.assert_allclose(areas[0], exact_a, rtol=0.03, atol=0.002 * farm.area)
        np.testing.assert_allclose(perims[0], exact_c, rtol=0.08)
        for c, r in zip(cells, radii[0]):
            _, mec = min_enclosing_circle(shapely.get_coordinates(c.convex_hull))
            assert mec - smp.h <= r <= 2.0 * mec + smp.h


def test_tidy_cuts_joins_small_fragments_without_unbalancing():
    field = box(0, 0, 100, 100)  # piece 0, cut at x = 90 by a Voronoi edge
    big, small = box(0, 0, 90, 100), box(90, 0, 100, 100)
    other = box(100, 0, 200, 100)  # piece 1, wholly in the second cell
    cells = [[(0, big)], [(0, small), (1, other)]]
    areas = [field.area, other.area]
    out = part._tidy_cuts(cells, areas, 6.5, area_cap=1e9, snap_fraction=0.3)
    assert [[k for k, _ in c] for c in out] == [[0], [1]]
    assert out[0][0][1].equals(field)
    # Not when the receiving sub-area would become the largest (balance kept) ...
    cells2 = [[(0, big)], [(0, small), (1, box(100, 0, 185, 100))]]
    out2 = part._tidy_cuts(cells2, [field.area, 8500.0], 6.5, area_cap=1e9, snap_fraction=0.3)
    assert [[k for k, _ in c] for c in out2] == [[0], [0, 1]]
    # ... nor with snapping off, but a shard narrower than a swath always joins.
    assert [[k for k, _ in c] for c in part._tidy_cuts(cells, areas, 6.5, 1e9, 0.0)] == [[0], [0, 1]]
    shard = [[(0, box(0, 0, 97, 100))], [(0, box(97, 0, 100, 100)), (1, other)]]
    out3 = part._tidy_cuts(shard, areas, 6.5, area_cap=1e9, snap_fraction=0.0)
    assert [[k for k, _ in c] for c in out3] == [[0], [1]]


def _brute_circle(pts):
    best = math.inf
    cands = []
    for a, b in itertools.combinations(pts, 2):
        cands.append(geometry._circle_two(a, b))
    for a, b, c in itertools.combinations(pts, 3):
        cands.append(geometry._circle_three(a, b, c))
    for c, r in cands:
        if np.all(np.hypot(*(pts - c).T) <= r + 1e-7):
            best = min(best, r)
    return best


@settings(max_examples=25, deadline=None)
@given(st.lists(st.tuples(st.floats(-100, 100), st.floats(-100, 100)), min_size=2, max_size=9, unique=True))
def test_min_enclosing_circle_is_the_smallest(points):
    pts = np.array(points)
    if len(np.unique(pts, axis=0)) < 2:
        return
    (cx, cy), r = min_enclosing_circle(pts)
    assert np.all(np.hypot(pts[:, 0] - cx, pts[:, 1] - cy) <= r + 1e-9)
    assert r <= _brute_circle(np.unique(pts, axis=0)) + 1e-6


def test_strip_baseline_equal_parallel_strips():
    farm = box(0, 0, 800, 300).difference(box(200, 100, 260, 160))
    strips = strip_baseline(farm, Fleet())
    assert len(strips) == 4
    areas = [s.area for s in strips]
    assert max(areas) - min(areas) <= 1e-6 * farm.area
    union = shapely.union_all([s.geometry for s in strips])
    assert union.symmetric_difference(farm).area <= 1e-6 * farm.area
    for a, b in itertools.combinations(strips, 2):
        assert a.geometry.intersection(b.geometry).area <= 1e-6 * farm.area
    # Default cuts are across the long (x) axis: every strip spans the farm's full height.
    for s in strips:
        y0, y1 = s.geometry.bounds[1], s.geometry.bounds[3]
        assert y0 == pytest.approx(0, abs=1e-6) and y1 == pytest.approx(300, abs=1e-6)
    across = strip_baseline(farm, Fleet(), angle=90.0)
    for s in across:
        x0, x1 = s.geometry.bounds[0], s.geometry.bounds[2]
        assert x0 == pytest.approx(0, abs=1e-6) and x1 == pytest.approx(800, abs=1e-6)


# --------------------------------------------------------------------------- random farms


@st.composite
def small_farms(draw):
    rects = []
    for _ in range(draw(st.integers(1, 3))):
        x = draw(st.floats(0, 250))
        y = draw(st.floats(0, 250))
        w = draw(st.floats(30, 130))
        h = draw(st.floats(30, 130))
        ang = draw(st.floats(0, 90))
        rects.append(affinity.rotate(box(x, y, x + w, y + h), ang, origin="centroid"))
    farm = shapely.union_all(rects)
    if draw(st.booleans()):
        c = farm.representative_point()
        hole = c.buffer(draw(st.floats(5, 15)), quad_segs=2)
        farm = farm.difference(hole)
    seed = draw(st.integers(0, 2**16))
    return farm, seed


@settings(max_examples=6, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(small_farms())
def test_random_small_farms_tile_and_are_feasible(case):
    farm, seed = case
    farm = part.MultiPolygon([p for p in part.polygon_parts(farm) if p.area > 1.0])
    res = partition_farm(farm, SMALL, seed=seed, population=24, iterations=5)
    cap = SMALL.num_uavs * SMALL.max_area_per_uav
    assert res.n_final >= res.n_initial == max(1, math.ceil(farm.area / cap - 1e-9))
    assert_tiles(res, farm)
    assert_feasible(res, SMALL)
