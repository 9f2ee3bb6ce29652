"""Trail assignment and order for one sub-area: the Random-Key GA over OR-Tools routing (paper Section VI).

How it works, the paper's deviations and the measured figures: ``docs/uav-plan.md``.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from .errors import InfeasibleError, InputError, MissingDependency, PlanCheckError, coded, joined
from .model import LENGTH_TOL, Fleet, Point, Sortie, Trail, UavPlan
from .progress import Progress, check_canceled
from .sorties import build_sortie, check_sorties, encode_point, greedy_sorties

#: OR-Tools works in integers: lengths are counted in 1/UNITS_PER_M metres (decimetres).
UNITS_PER_M = 10


@dataclass(frozen=True)
class _Problem:
    """What every routing solve of one sub-area shares."""

    trails: tuple[Trail, ...]
    takeoff: np.ndarray
    landing: np.ndarray
    fleet: Fleet
    closed: np.ndarray  # bool (n,)
    lengths: np.ndarray  # (n,) m
    trail_m: np.ndarray  # (n,) flight metres of each trail (Fleet.trail_m; its length with ACCELERATION 0)
    cums: tuple[np.ndarray, ...]  # per trail: cumulative arc length of its vertices
    xs: tuple[np.ndarray, ...]
    ys: tuple[np.ndarray, ...]
    first: np.ndarray  # (n, 2) first vertex
    last: np.ndarray  # (n, 2) last vertex
    # Every closed trail's vertices on one increasing arc-length axis (trail i starts at base[i]),
    # so that one np.interp decodes every access point of a chromosome.
    base: np.ndarray  # (n,) start of each trail on the axis (closed trails only)
    perim: np.ndarray  # (n,) arc length of each trail's vertices (its length)
    axis: np.ndarray
    axis_x: np.ndarray
    axis_y: np.ndarray
    spray_units: list[int]  # per node (take-off, landing, trails...)
    flight_cap: int
    spray_cap: int
    span_coef: int
    drop_penalty: int


def _problem(trails: Sequence[Trail], takeoff: Point, landing: Point, fleet: Fleet) -> _Problem:
    cums, xs, ys = [], [], []
    for t in trails:
        c = np.asarray(t.coords, dtype=float)
        seg = np.hypot(np.diff(c[:, 0]), np.diff(c[:, 1]))
        cums.append(np.concatenate([[0.0], np.cumsum(seg)]))
        xs.append(c[:, 0].copy())
        ys.append(c[:, 1].copy())
    lengths = np.array([t.length for t in trails], dtype=float)
    # Flight metres of each trail flown whole from rest to rest, for any access point (Fleet.trail_m).
    trail_m = np.array([fleet.trail_m(t) for t in trails], dtype=float) if fleet.acceleration > 0 else lengths
    base = np.zeros(len(trails))
    axis, axis_x, axis_y = [], [], []
    at = 0.0
    for i, t in enumerate(trails):
        if not t.closed:
            continue
        base[i] = at
        axis.append(at + cums[i])
        axis_x.append(xs[i])
        axis_y.append(ys[i])
        at += float(cums[i][-1]) + 1.0  # a gap no key reaches keeps the axis increasing
    flight_cap = int(math.floor(fleet.flight_length * UNITS_PER_M))
    spray_cap = int(math.floor(fleet.spray_length * UNITS_PER_M))
    spray_units = [0, 0] + [int(math.ceil(v * UNITS_PER_M)) for v in lengths]
    return _Problem(
        trails=tuple(trails),
        takeoff=np.asarray(takeoff, dtype=float),
        landing=np.asarray(landing, dtype=float),
        fleet=fleet,
        closed=np.array([t.closed for t in trails], dtype=bool),
        lengths=lengths,
        trail_m=trail_m,
        cums=tuple(cums),
        xs=tuple(xs),
        ys=tuple(ys),
        first=np.array([t.coords[0] for t in trails], dtype=float),
        last=np.array([t.coords[-1] for t in trails], dtype=float),
        base=base,
        perim=np.array([float(c[-1]) for c in cums]),
        axis=np.concatenate(axis) if axis else np.zeros(1),
        axis_x=np.concatenate(axis_x) if axis_x else np.zeros(1),
        axis_y=np.concatenate(axis_y) if axis_y else np.zeros(1),
        spray_units=spray_units,
        flight_cap=flight_cap,
        spray_cap=spray_cap,
        # Larger than any possible total of arc costs: the longest sortie dominates.
        span_coef=fleet.num_uavs * flight_cap + 1,
        drop_penalty=(fleet.num_uavs * flight_cap + 1) * (flight_cap + 1),
    )


def _decode(pb: _Problem, keys: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Entry and exit points of every trail for a chromosome (paper eq. 18)."""
    n = len(pb.trails)
    entry = np.empty((n, 2))
    c = pb.closed
    if c.any():
        at = pb.base[c] + keys[c] * pb.perim[c]
        entry[c, 0] = np.interp(at, pb.axis, pb.axis_x)
        entry[c, 1] = np.interp(at, pb.axis, pb.axis_y)
    fwd = keys < 0.5
    open_ = ~pb.closed
    entry[open_ & fwd] = pb.first[open_ & fwd]
    entry[open_ & ~fwd] = pb.last[open_ & ~fwd]
    exit_ = entry.copy()
    exit_[open_ & fwd] = pb.last[open_ & fwd]
    exit_[open_ & ~fwd] = pb.first[open_ & ~fwd]
    return entry, exit_


def _cache_key(pb: _Problem, keys: np.ndarray) -> bytes:
    k = np.where(pb.closed, np.round(keys, 7), (keys >= 0.5).astype(float))
    return k.tobytes()


@dataclass
class _Eval:
    """A solved chromosome: routes as trail indices per vehicle, and its real lengths (m).

    ``missing`` counts the trails the solve could not fit into any sortie (the routing model
    lets it drop a trail at a prohibitive penalty, so that a solve never searches in vain);
    only ``missing == 0`` is a plan, the count lets the GA climb towards one.
    """

    routes: list[list[int]]
    longest: float
    total: float
    missing: int = 0

    @property
    def fitness(self) -> tuple[float, float, float]:
        return (float(self.missing), self.longest, self.total)


_INFEASIBLE = (math.inf, math.inf, math.inf)

#: Local-search operators switched off in the fitness solves (see ``_Router._params``).
_UNUSED_OPERATORS = (
    "use_make_inactive",
    "use_make_chain_inactive",
    "use_shortest_path_swap_active",
    "use_extended_swap_active",
    "use_node_pair_swap_active",
    "use_relocate_pair",
    "use_light_relocate_pair",
    "use_exchange_pair",
    "use_relocate_subtrip",
    "use_exchange_subtrip",
    "use_global_cheapest_insertion_path_lns",
    "use_local_cheapest_insertion_path_lns",
    "use_relocate_path_global_cheapest_insertion_insert_unperformed",
    "use_lin_kernighan",
)


class _Router:
    """One OR-Tools model per chromosome, built from numpy arrays (no Python callbacks)."""

    def __init__(self, pb: _Problem, solve_time_limit_ms: int, solve_improvements: int) -> None:
        try:
            from ortools.constraint_solver import pywrapcp, routing_enums_pb2
        except ImportError as exc:  # pragma: no cover - ortools is a hard requirement
            raise MissingDependency("ortools") from exc
        self.pywrapcp = pywrapcp
        self.enums = routing_enums_pb2
        self.pb = pb
        self.time_limit_ms = max(1, int(solve_time_limit_ms))
        self.improvements = max(1, int(solve_improvements))
        self.n_solves = 0
        self.n_warm = 0
        self.n_cold = 0
        self.n_time_capped = 0  # solves stopped by their time limit (not their solution limit)
        self.progress: Progress | None = None

    def _params(self, time_limit_ms: int, improvements: int):
        p = self.pywrapcp.DefaultRoutingSearchParameters()
        # Cold solves (no usable warm start) build their first routes by cheapest insertion:
        # unlike PATH_CHEAPEST_ARC it never backtracks, so on a tight sub-area it fails in a
        # millisecond instead of searching until the time limit (which would also make the
        # result depend on the machine's speed).
        p.first_solution_strategy = self.enums.FirstSolutionStrategy.LOCAL_CHEAPEST_INSERTION
        p.local_search_metaheuristic = self.enums.LocalSearchMetaheuristic.GREEDY_DESCENT
        # The solution limit (start + accepted improving moves) makes the work per solve, and so
        # the plan, deterministic; the time limit is only a safety net.
        p.solution_limit = improvements
        p.time_limit.FromMilliseconds(time_limit_ms)
        # Dropping a trail never pays (its penalty dominates): operators that make nodes inactive
        # are useless; the pair operators have no pairs to move; the LNS operators cost more
        # than a whole cheap solve.
        ops = p.local_search_operators
        off = 2  # OptionalBoolean.BOOL_FALSE
        for name in _UNUSED_OPERATORS:
            setattr(ops, name, off)
        return p

    def solve(
        self,
        keys: np.ndarray,
        hint: list[list[int]] | None,
        time_limit_ms: int | None = None,
        improvements: int | None = None,
    ) -> _Eval | None:
        # Long because one OR-Tools model is set up in one place (dimensions, limits, warm start).
        pb = self.pb
        n = len(pb.trails)
        n_uavs = pb.fleet.num_uavs
        tl = self.time_limit_ms if time_limit_ms is None else time_limit_ms
        imp = self.improvements if improvements is None else improvements
        entry, exit_ = _decode(pb, keys)
        # Node 0: take-off, node 1: landing, node 2 + i: trail i.
        frm = np.vstack([pb.takeoff, pb.landing, exit_])
        to = np.vstack([pb.takeoff, pb.landing, entry])
        # Flight metres, each leg (round the no-fly areas) and trail from rest to rest (metres with
        # ACCELERATION 0): never less than the sortie flown through, so a route within the cap holds the rule.
        service = np.concatenate([[0.0, 0.0], pb.trail_m])
        flight_m = pb.fleet.transit_matrix(frm, to) + service[:, None]
        units = np.ceil(flight_m * UNITS_PER_M).astype(np.int64)
        np.fill_diagonal(units, 0)

        mgr = self.pywrapcp.RoutingIndexManager(n + 2, n_uavs, [0] * n_uavs, [1] * n_uavs)
        model = self.pywrapcp.RoutingModel(mgr)
        cb = model.RegisterTransitMatrix(units.tolist())
        model.SetArcCostEvaluatorOfAllVehicles(cb)
        model.AddDimension(cb, 0, pb.flight_cap, True, "flight")
        sp = model.RegisterUnaryTransitVector(pb.spray_units)
        model.AddDimension(sp, 0, pb.spray_cap, True, "spray")
        model.GetDimensionOrDie("flight").SetGlobalSpanCostCoefficient(pb.span_coef)
        # Every trail may be dropped at a penalty larger than any plan's cost, so a solution
        # always exists: a solve never falls back to an exhaustive search, and an infeasible
        # chromosome shows as trails left out.
        for i in range(n):
            model.AddDisjunction([mgr.NodeToIndex(2 + i)], pb.drop_penalty)
        params = self._params(tl, imp)
        self.n_solves += 1
        progress = self.progress
        if progress is not None and imp > 50:
            # Long solves (the polish) end at the next solution once the user cancels.
            def on_solution() -> None:
                if progress.canceled():
                    model.solver().FinishCurrentSearch()

            model.AddAtSolutionCallback(on_solution)
        sol = None
        if hint is not None:
            model.CloseModelWithParameters(params)
            idx_routes = [[mgr.NodeToIndex(2 + i) for i in r] for r in hint]
            start = model.ReadAssignmentFromRoutes(idx_routes, True)
            if start is not None:
                sol = model.SolveFromAssignmentWithParameters(start, params)
                self.n_warm += 1
        if sol is None:
            self.n_cold += 1
            sol = model.SolveWithParameters(params)
        check_canceled(progress)
        # The search ends at a local optimum (SUCCESS) or on a limit (PARTIAL_SUCCESS...): fewer
        # solutions than the solution limit means the time limit stopped it, and the result may
        # then depend on the machine's load.
        rm = self.pywrapcp.RoutingModel
        st = model.status()
        if st == rm.ROUTING_FAIL_TIMEOUT or (
            st == rm.ROUTING_PARTIAL_SUCCESS_LOCAL_OPTIMUM_NOT_REACHED and model.solver().Solutions() < imp
        ):
            self.n_time_capped += 1
        if sol is None:
            return None
        routes: list[list[int]] = []
        lens: list[float] = []
        for v in range(n_uavs):
            i = model.Start(v)
            r: list[int] = []
            length = 0.0
            prev = 0
            while not model.IsEnd(i):
                i = sol.Value(model.NextVar(i))
                node = mgr.IndexToNode(i)
                length += flight_m[prev, node]
                prev = node
                if not model.IsEnd(i):
                    r.append(node - 2)
            routes.append(r)
            lens.append(length if r else 0.0)
        missing = n - sum(len(r) for r in routes)
        return _Eval(routes, max(lens), float(sum(lens)), missing)


def _keys_of(sorties: Sequence[Sortie], trails: Sequence[Trail]) -> tuple[np.ndarray, list[list[int]]]:
    """The chromosome and routes (trail indices per UAV) of a plan."""
    pos = {t.trail_id: i for i, t in enumerate(trails)}
    keys = np.zeros(len(trails))
    routes: list[list[int]] = []
    for s in sorties:
        r = []
        for v in s.visits:
            i = pos[v.trail_id]
            keys[i] = encode_point(trails[i], v.entry)
            r.append(i)
        routes.append(r)
    return keys, routes


def _eval_of(sorties: Sequence[Sortie], trails: Sequence[Trail], fleet: Fleet) -> _Eval:
    """The fitness of built sorties in the router's units: metres, or with ACCELERATION the flight
    metres of each leg and trail from rest to rest (:meth:`Fleet.leg_m`, :meth:`Fleet.trail_m`)."""
    _, routes = _keys_of(sorties, trails)
    if fleet.acceleration <= 0 and not fleet.has_no_fly:
        lens = [s.length for s in sorties]
    else:
        tm = {t.trail_id: fleet.trail_m(t) for t in trails}
        lens = []
        for s in sorties:
            pts = [s.takeoff] + [p for v in s.visits for p in (v.entry, v.exit)] + [s.landing]
            legs = [fleet.transit_m(pts[k], pts[k + 1]) for k in range(0, len(pts), 2)]
            lens.append(float(sum(legs)) + sum(tm[v.trail_id] for v in s.visits))
    return _Eval(routes, max(lens), float(sum(lens)))


def _sorties_from(
    pb: _Problem, keys: np.ndarray, routes: list[list[int]], subarea_id: int, takeoff: Point, landing: Point
) -> tuple[Sortie, ...]:
    out = []
    uav = 0
    for r in routes:
        if not r:
            continue
        uav += 1
        out.append(
            build_sortie(subarea_id, uav, takeoff, landing, [(pb.trails[i], float(keys[i])) for i in r])
        )
    return tuple(out)


def _check_inputs(
    trails: Sequence[Trail], takeoff: Point, landing: Point, fleet: Fleet, subarea_id: int
) -> None:
    """Raise the farmer-readable error for a sub-area no plan can serve."""
    if not trails:
        raise InputError.coded("GA_NO_TRAILS", "sub-area {sid}: there are no trails to plan (is the sub-area "
                               "empty?).", sid=subarea_id)
    ids = [t.trail_id for t in trails]
    if len(set(ids)) != len(ids):
        raise InputError.coded("GA_TRAIL_IDS", "sub-area {sid}: two trails share an id; trail ids must be unique.",
                               sid=subarea_id)
    n_uavs = fleet.num_uavs
    total = float(sum(t.length for t in trails))
    if total > n_uavs * fleet.spray_length + LENGTH_TOL:
        raise InfeasibleError.coded(
            "GA_OVER_FLEET", "sub-area {sid}: its trails need {need:,.2f} km of spraying but {k} UAVs spray "
            "{cap:,.2f} km in one battery cycle (one tank each); make the sub-area smaller or add UAVs.",
            sid=subarea_id, need=total / 1000, k=n_uavs, cap=n_uavs * fleet.spray_length / 1000)
    for t in trails:
        if t.length > fleet.spray_length + LENGTH_TOL:
            raise InfeasibleError.coded(
                "GA_TRAIL_OVER_TANK", "sub-area {sid}: trail {trail} is {length:,.2f} km long but one tank sprays "
                "{tank:,.2f} km; split it into arcs first (split_long_trails).", sid=subarea_id, trail=t.trail_id,
                length=t.length / 1000, tank=fleet.spray_length / 1000)
        # The shortest sortie flying only this trail, entered at its best point (vertices and
        # segment midpoints sampled for loops; both directions for open trails).
        c = np.asarray(t.coords, dtype=float)
        to, la = np.asarray(takeoff, float), np.asarray(landing, float)
        if t.closed:
            pts = np.vstack([c, (c[:-1] + c[1:]) / 2])
            legs = np.hypot(*(pts - to).T) + np.hypot(*(pts - la).T)
            best = float(legs.min())
        else:
            best = min(
                float(np.hypot(*(c[0] - to)) + np.hypot(*(c[-1] - la))),
                float(np.hypot(*(c[-1] - to)) + np.hypot(*(c[0] - la))),
            )
        # Metres are a lower bound of flight metres (a UAV never flies faster than SPEED), as an
        # early refusal must be; the exact rule is checked on the plan.
        if t.length + best > fleet.flight_length + LENGTH_TOL:
            raise InfeasibleError.coded(
                "GA_TRAIL_TOO_FAR", "sub-area {sid}: trail {trail} ({length:,.0f} m) is too far from the car: a "
                "sortie flying only it is about {sortie:,.0f} m but one battery flies {battery:,.0f} m; move the "
                "take-off/landing point closer.", sid=subarea_id, trail=t.trail_id, length=t.length,
                sortie=t.length + best, battery=fleet.flight_length)


def _access_rounds(
    pb: _Problem,
    router: _Router,
    keys: np.ndarray,
    best: _Eval,
    rounds: int,
    improvements: int,
    time_limit_ms: int,
    subarea_id: int,
    takeoff: Point,
    landing: Point,
    progress: Progress | None,
) -> tuple[np.ndarray, _Eval]:
    """Alternate the best access points for the routes (exact Euclidean DP) and a polish of the
    routes with them; a round is kept only when the plan gets better, else the loop stops."""
    from .access import exact_access_points

    for _ in range(rounds):
        check_canceled(progress)
        plan = UavPlan(subarea_id, _sorties_from(pb, keys, best.routes, subarea_id, takeoff, landing))
        ex = exact_access_points(plan, pb.trails, spacing=2.0, objective="euclidean")
        new_keys, routes = _keys_of(ex.plan.sorties, pb.trails)
        ev = router.solve(new_keys, routes, time_limit_ms=time_limit_ms, improvements=improvements)
        if ev is None or ev.missing > 0 or not ev.fitness < best.fitness:
            break
        keys, best = new_keys, ev
    return keys, best


def _fit(e: _Eval | None) -> tuple[float, float, float]:
    return e.fitness if e is not None else _INFEASIBLE


def _longest(e: _Eval | None) -> float:
    return e.longest if e is not None and e.missing == 0 else math.inf


class _Rkga:
    """The Random-Key GA of one sub-area (paper Algorithms 1-2): its population, the fitness cache,
    and one generation at a time. Chromosomes are decoded (and their fitness found) by ``router``."""

    def __init__(self, pb: _Problem, router: _Router, rng: np.random.Generator, *, population: int,
                 iterations: int, elites: int, crossover_rate: float, mutation_rate: float,
                 init_from_greedy: bool, progress: Progress | None) -> None:
        self.pb, self.router, self.rng = pb, router, rng
        self.population, self.iterations, self.elites = population, iterations, elites
        self.crossover_rate, self.mutation_rate = crossover_rate, mutation_rate
        self.init_from_greedy = init_from_greedy
        self.progress = progress
        self.cache: dict[bytes, _Eval | None] = {}
        self.hits = 0
        self.hint0: list[list[int]] | None = None

    def evaluate(self, keys: np.ndarray, hint: list[list[int]] | None) -> _Eval | None:
        ck = _cache_key(self.pb, keys)
        if ck in self.cache:
            self.hits += 1
            return self.cache[ck]
        check_canceled(self.progress)
        ev = self.router.solve(keys, hint)
        self.cache[ck] = ev
        return ev

    @staticmethod
    def ranked(p: np.ndarray, ev: list[_Eval | None]) -> tuple[np.ndarray, list[_Eval | None]]:
        order = sorted(range(len(ev)), key=lambda j: _fit(ev[j]))
        return p[order], [ev[j] for j in order]

    def initial_population(self, greedy, greedy_eval: _Eval | None, trails: Sequence[Trail]
                           ) -> tuple[np.ndarray, list[_Eval | None]]:
        """The greedy witness's keys first, the rest uniform (Alg. 2, line 1); ranked."""
        population, progress = self.population, self.progress
        pop = self.rng.random((population, len(trails)))
        if greedy is not None:
            gkeys, self.hint0 = _keys_of(greedy, trails)
            pop[0] = gkeys
        evals: list[_Eval | None] = []
        for j in range(population):
            evals.append(self.evaluate(pop[j], self.hint0 if (j == 0 or self.init_from_greedy) else None))
            if progress is not None and j % 10 == 0:
                progress.set_fraction(0.9 * j / population / (self.iterations + 1))
        if greedy_eval is not None and (evals[0] is None or evals[0].fitness > greedy_eval.fitness):
            evals[0] = greedy_eval  # the witness itself is a valid decoding of its keys
        return self.ranked(pop, evals)

    def next_generation(self, it: int, pop: np.ndarray, evals: list[_Eval | None], elite_improvements: int
                        ) -> tuple[np.ndarray, list[_Eval | None]]:
        """Elites and offspring of generation ``it``, ranked (Alg. 1, line 10)."""
        rng, population, elites, progress = self.rng, self.population, self.elites, self.progress
        n = pop.shape[1]
        n_off = population - elites
        # Parents (Alg. 2, line 4): binary tournaments; the fitter parent gives each gene with
        # probability crossover_rate (line 5); genes are redrawn with mutation_rate (line 6).
        a = rng.integers(0, population, size=(n_off, 2))
        b = rng.integers(0, population, size=(n_off, 2))
        pa = np.minimum(a[:, 0], a[:, 1])  # population is sorted: lower index is fitter
        pbi = np.minimum(b[:, 0], b[:, 1])
        better = np.minimum(pa, pbi)
        worse = np.maximum(pa, pbi)
        take = rng.random((n_off, n)) < self.crossover_rate
        off = np.where(take, pop[better], pop[worse])
        mut = rng.random((n_off, n)) < self.mutation_rate
        off = np.where(mut, rng.random((n_off, n)), off)
        off_evals = []
        for j in range(n_off):
            parent = evals[better[j]]
            off_evals.append(self.evaluate(off[j], parent.routes if parent is not None else self.hint0))
            if progress is not None and j % 10 == 0:
                progress.set_fraction(0.9 * (it + 1 + j / n_off) / (self.iterations + 1))
        # Next generation (line 7): elites and offspring, sorted (Alg. 1, line 10).
        pop, evals = self.ranked(np.vstack([pop[:elites], off]), evals[:elites] + off_evals)
        if elite_improvements > 0 and evals[0] is not None:
            # Memetic step: a longer solve of the best chromosome, so its better routes become
            # the warm start of its offspring.
            check_canceled(progress)
            better_ev = self.router.solve(pop[0], evals[0].routes, improvements=elite_improvements)
            if better_ev is not None and better_ev.fitness < evals[0].fitness:
                evals[0] = better_ev
                self.cache[_cache_key(self.pb, pop[0])] = better_ev
        return pop, evals


def _final_sorties(pb: _Problem, best_keys: np.ndarray, best: _Eval, greedy, greedy_eval: _Eval | None,
                   trails: Sequence[Trail], fleet: Fleet, notes: list[str], subarea_id: int, takeoff: Point,
                   landing: Point) -> tuple[tuple[Sortie, ...], np.ndarray, list[str]]:
    """The best chromosome's sorties (the greedy baseline's if that is better), checked.

    Raises
    ------
    PlanCheckError : the sorties fail the sortie checker (a bug).
    """
    sorties = _sorties_from(pb, best_keys, best.routes, subarea_id, takeoff, landing)
    if greedy is not None and greedy_eval is not None and greedy_eval.fitness < _fit(best):
        sorties = greedy  # cannot happen when the seed decodes to the witness, kept as a guard
        best_keys, _ = _keys_of(greedy, trails)
        notes.append(coded("GA_GREEDY_BEST", "the GA found nothing better than the greedy baseline"))
    problems = check_sorties(sorties, trails, fleet)
    if problems:
        raise PlanCheckError.coded("GA_CHECK_FAILED", "sub-area {sid}: the assignment failed its check: {problems}",
                                   sid=subarea_id, problems=joined("; ", problems))
    return sorties, best_keys, notes


def _warn_after(router: _Router, sorties: Sequence[Sortie], n_uavs: int, subarea_id: int, notes: list[str],
                progress: Progress | None) -> int:
    """Notes (and warnings) on time-capped solves and idle UAVs; returns the idle UAVs."""
    if router.n_time_capped:
        msg = coded("GA_TIME_CAPPED", "sub-area {sid}: {capped} of {solves} routing solves stopped on their time "
                    "limit (the machine is slow or busy), so this plan may differ from run to run; raise the solve "
                    "time limit to make it repeatable", sid=subarea_id, capped=router.n_time_capped,
                    solves=router.n_solves)
        notes.append(msg)
        if progress is not None:
            progress.warn(msg)
    idle = n_uavs - len(sorties)
    if idle > 0:
        msg = coded("GA_IDLE_UAVS", "sub-area {sid}: {idle} of {k} UAVs have nothing to fly and stay on the car",
                    sid=subarea_id, idle=idle, k=n_uavs)
        notes.append(msg)
        if progress is not None:
            progress.warn(msg)
    return idle


def plan_subarea(
    trails: Sequence[Trail],
    takeoff: Point,
    landing: Point,
    fleet: Fleet,
    *,
    subarea_id: int = 0,
    seed: int = 0,
    population: int = 20,
    iterations: int = 2,
    elites: int | None = None,
    crossover_rate: float = 0.7,
    mutation_rate: float = 0.1,
    solve_improvements: int = 10,
    solve_time_limit_ms: int = 2000,
    init_from_greedy: bool = False,
    elite_improvements: int = 0,
    polish_improvements: int = 1000,
    polish_time_limit_ms: int = 20000,
    access_rounds: int = 0,
    progress: Progress | None = None,
) -> UavPlan:
    """Assign the trails of one sub-area to the UAVs and order them (MVRP-RKGA).

    Parameters
    ----------
    trails : the sub-area's trails (each no longer than one tank: see ``split_long_trails``).
    takeoff, landing : where the car releases and picks up the UAVs (local frame, m).
    fleet : the fleet; every sortie meets :meth:`Fleet.sortie_violations`.
    subarea_id : used in the sorties and in messages.
    seed : seeds every random choice; same inputs and seed give the same plan.
    population : chromosomes per generation. The paper's GA100 used 100; on the sample farm 20
        chromosomes and 2 generations give plans about as short (the polish of the best one
        matters far more than the population; measured in bench/bench_uav.py) in a fifth of the
        work.
    iterations : generations after the initial population.
    elites : best chromosomes carried unchanged into the next generation; default: a fifth of
        the population (at least 1).
    crossover_rate : probability that an offspring's gene comes from its better parent
        (uniform, biased crossover; the other parent gives the rest).
    mutation_rate : probability that a gene is redrawn uniformly in [0, 1).
    solve_improvements : OR-Tools solution limit of one fitness solve (the warm start plus the
        improving local-search moves it may accept); deterministic, unlike a time limit.
    solve_time_limit_ms : safety time limit of one fitness solve. A solve normally ends on its
        solution limit in about 10 ms; if the time limit stops one instead (a very slow or busy
        machine), the plan may depend on the load, and ``stats`` and ``warnings`` say so.
    init_from_greedy : warm-start every chromosome of the first population from the greedy
        routes (less diverse); by default only the greedy seed is, the others are solved cold.
    elite_improvements : solution limit of the extra solve the best chromosome of every
        generation gets (its routes then warm-start its offspring); 0 switches it off.
    polish_improvements, polish_time_limit_ms : the same for the final solve of the best
        chromosome (0 improvements: no polish). It normally reaches a local optimum (a few
        hundred improving moves) before its solution limit.
    access_rounds : after the polish, this many rounds of: the best access points for the
        current routes (the exact Euclidean DP of :func:`access.exact_access_points` on a 2 m
        grid), then a polish of the routes with them (kept only when the plan gets better).
        Off by default: it makes the GA's access points near optimal for its order, which is
        the MIQP's job in the paper's pipeline.
    progress : optional; reports the fraction done and honours cancel between solves (and
        during the polish).

    Returns
    -------
    UavPlan
        Sorties (UAVs numbered 1..k, k <= n_uavs; UAVs with nothing to fly stay on the car) and
        ``stats``: ``ga_s``, ``n_solves``, ``n_cache_hits``, ``n_warm``, ``n_cold``,
        ``best_fitness`` (longest sortie after each generation, m), ``longest_sortie_m``,
        ``total_flight_m``, ``transit_ga_m`` (all transit, car legs included),
        ``inter_trail_ga_m`` (between trails only, the paper's figure),
        ``greedy_longest_m``, ``greedy_inter_trail_m`` (None when the greedy finds no plan),
        ``idle_uavs``, ``warnings`` (list of str), ``keys`` (the best chromosome),
        ``n_time_capped`` (solves stopped by their time limit, normally 0) and ``time_capped``.

    Raises
    ------
    InputError
        No trails, or two trails with one id.
    InfeasibleError
        The fleet cannot cover the sub-area in one battery cycle (the message gives the
        needed and the available lengths).
    """
    t_start = time.perf_counter()
    takeoff = (float(takeoff[0]), float(takeoff[1]))
    landing = (float(landing[0]), float(landing[1]))
    trails = tuple(trails)
    _check_inputs(trails, takeoff, landing, fleet, subarea_id)
    if elites is None:
        elites = max(1, population // 5)
    if population < 2 or elites < 1 or elites >= population:
        raise InputError.coded("GA_POPULATION", "GA settings: need population >= 2 and 1 <= elites < population "
                               "(got {population}, {elites}).", population=population, elites=elites)
    if not (0.0 <= crossover_rate <= 1.0 and 0.0 <= mutation_rate <= 1.0):
        raise InputError.coded("GA_RATES", "GA settings: crossover_rate and mutation_rate must be in [0, 1].")
    rng = np.random.default_rng(seed)
    pb = _problem(trails, takeoff, landing, fleet)
    router = _Router(pb, solve_time_limit_ms, solve_improvements)
    router.progress = progress
    n = len(trails)
    n_uavs = fleet.num_uavs
    notes: list[str] = []
    # Long for its docstring and the stats it returns; the GA's steps are _Rkga's methods.

    greedy = greedy_sorties(trails, takeoff, landing, fleet, subarea_id=subarea_id)
    greedy_eval = _eval_of(greedy, trails, fleet) if greedy else None
    ga = _Rkga(pb, router, rng, population=population, iterations=iterations, elites=elites,
               crossover_rate=crossover_rate, mutation_rate=mutation_rate, init_from_greedy=init_from_greedy,
               progress=progress)
    pop, evals = ga.initial_population(greedy, greedy_eval, trails)
    history = [_longest(evals[0])]
    for it in range(iterations):
        pop, evals = ga.next_generation(it, pop, evals, elite_improvements)
        history.append(_longest(evals[0]))
    longest, hits = _longest, ga.hits

    best_keys, best = pop[0], evals[0]
    if best is not None and polish_improvements > 0:
        check_canceled(progress)
        polished = router.solve(
            best_keys, best.routes, time_limit_ms=polish_time_limit_ms, improvements=polish_improvements
        )
        if polished is not None and polished.fitness < best.fitness:
            best = polished
            history.append(longest(best))
    if best is not None and best.missing == 0 and access_rounds > 0:
        best_keys, best = _access_rounds(pb, router, best_keys, best, access_rounds, polish_improvements,
                                         polish_time_limit_ms, subarea_id, takeoff, landing, progress)
        history.append(longest(best))
    if best is None or best.missing > 0:
        need = float(sum(t.length for t in trails))
        left = coded("GA_LEAVES_OUT", " (the best found leaves {missing} out)", missing=best.missing) \
            if best is not None else ""
        raise InfeasibleError.coded(
            "GA_INFEASIBLE", "sub-area {sid}: no assignment of its {n} trails{left} ({need:,.2f} km of spraying) to "
            "{k} UAVs keeps every sortie within one tank ({tank:,.0f} m) and one battery ({battery:,.0f} m, car "
            "legs included); make the sub-area smaller or move the car closer.", sid=subarea_id, n=n, left=left,
            need=need / 1000, k=n_uavs, tank=fleet.spray_length, battery=fleet.flight_length)
    sorties, best_keys, notes = _final_sorties(pb, best_keys, best, greedy, greedy_eval, trails, fleet, notes,
                                               subarea_id, takeoff, landing)
    idle = _warn_after(router, sorties, n_uavs, subarea_id, notes, progress)
    if progress is not None:
        progress.set_fraction(1.0)
    ga_s = time.perf_counter() - t_start
    stats = {
        "ga_s": ga_s,
        "n_solves": router.n_solves,
        "n_cache_hits": hits,
        "n_warm": router.n_warm,
        "n_cold": router.n_cold,
        "best_fitness": history,
        "longest_sortie_m": max(s.length for s in sorties),
        "total_flight_m": float(sum(s.length for s in sorties)),
        "transit_ga_m": float(sum(s.transit_length for s in sorties)),
        "inter_trail_ga_m": float(sum(s.inter_trail_length for s in sorties)),
        "greedy_longest_m": max(s.length for s in greedy) if greedy else None,
        "greedy_inter_trail_m": float(sum(s.inter_trail_length for s in greedy)) if greedy else None,
        "idle_uavs": idle,
        "warnings": notes,
        "keys": tuple(float(k) for k in best_keys),
        "seed": seed,
        "n_time_capped": router.n_time_capped,
        "time_capped": router.n_time_capped > 0,
    }
    return UavPlan(subarea_id, sorties, stats)


__all__ = ["plan_subarea", "UNITS_PER_M"]
