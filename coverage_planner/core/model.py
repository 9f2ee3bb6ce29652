"""Plain, frozen data shared by every stage of the planner.

All coordinates here are in the local metric frame (metres) chosen by
:mod:`coverage_planner.core.geometry`; the QGIS floor converts to and from layer CRSs.

One fleet model serves every stage: :class:`Fleet` holds the limits, and
:meth:`Fleet.sortie_violations` is the one rule that says whether a sortie is feasible.
Stages that decide something earlier (partition, assignment, MIQP) must check a rule
that is at least as strict as this one.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Sequence

if TYPE_CHECKING:
    import numpy as np

    from .nofly import NoFlyAreas

from .errors import FleetError, coded
from .kinematics import Motion, flight_time

Point = tuple[float, float]

#: Lengths are compared with this absolute tolerance (m): a plan within a micrometre
#: of a limit is within it. Stages that round (OR-Tools works in integers) round up.
LENGTH_TOL = 1e-6
#: A count from a ratio (``ceil(x - RATIO_TOL)``): a ratio this close above a whole number is that number.
RATIO_TOL = 1e-9

#: Times (s) are compared with this absolute tolerance: "never backwards", "within a leg".
TIME_TOL = 1e-9

#: Trail patterns of generatetrails: the paper's mitred offset loops, and the zigzag baseline.
PATTERNS = ("offset", "zigzag")
#: What the trails do with parts narrower than one swath: leave them dry, or a centre-line pass.
NARROW_MODES = ("skip", "centreline")


def _positive(name: str, value: float) -> None:
    if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
        raise FleetError.coded("FLEET_POSITIVE", "{name} must be a number greater than 0 (got {value!r}).",
                               name=name, value=value)


#: Upper bounds of the fleet figures, far above any spraying UAV's (DJI T16: 10 m/s top speed, 6.5 m
#: swath, 15 min battery): a larger value is a unit slip (km/h for m/s, s for min), not a UAV.
FLEET_MAXIMA = {"SPEED": (30.0, "m/s"), "SWATH_WIDTH": (50.0, "m"), "FLIGHT_TIME": (180.0, "min"),
                "ACCELERATION": (20.0, "m/s²")}


def _at_most(name: str, value: float) -> None:
    top, unit = FLEET_MAXIMA[name]
    if value > top:
        shown = f"{value:,.0f}" if value >= 1000 else f"{value:g}"
        raise FleetError.coded("FLEET_IMPLAUSIBLE", "{name} is {shown} {unit}; no spraying UAV comes near that "
                               "(at most {top:g} {unit} is accepted): enter {name} in {unit}.",
                               name=name, shown=shown, unit=unit, top=top)


@dataclass(frozen=True)
class Fleet:
    """The UAV fleet. Defaults are the paper's DJI T16 figures.

    Parameters
    ----------
    num_uavs : K, UAVs flying at once from the car.
    speed : cruise and spray speed, m/s.
    swath_width : spray width, m.
    spray_time : minutes of spraying one tank allows.
    flight_time : minutes of flight one battery allows, transit to and from the car included.
    comm_radius : m; every UAV stays within this distance of the car at every moment.
    tank_volume : litres one tank holds (TANK_VOLUME; the T16's is 16 L).
    application_rate : litres per hectare (APPLICATION_RATE); 0 = off, the tank then lasts
        SPRAY_TIME. When set, one tank sprays ``tank_volume·10,000 / (rate·swath_width)`` m, and
        the tighter of that and SPRAY_TIME binds.
    reserve : percent of FLIGHT_TIME never planned (RESERVE, 0-90): one battery flies
        FLIGHT_TIME·(1 − RESERVE/100).
    acceleration : m/s² (ACCELERATION; 2.5 is ArduPilot's WPNAV_ACCEL default; 0 = the paper's
        constant speed). A UAV starts and ends a sortie at rest, passes a vertex where its heading
        turns by θ at no more than SPEED·max(0, cos θ) and accelerates and brakes at this rate
        between (:mod:`coverage_planner.core.kinematics`). Flight is then measured in *flight
        metres*: seconds of flight times SPEED, so that one battery is still ``flight_length``.
    clearance : m kept from every NO_FLY area (CLEARANCE).
    no_fly : the farm's no-fly areas in the local frame (:class:`coverage_planner.core.nofly.NoFlyAreas`,
        grown by ``clearance``), or None. Every transit leg flies the shortest way around them
        (:meth:`flight_path`); the GA, the car's screens, the battery, the radio check and the
        outputs all read the flight through this model. Not part of equality or hashing.
    """

    num_uavs: int = 4
    speed: float = 6.0
    swath_width: float = 6.5
    spray_time: float = 10.0
    flight_time: float = 15.0
    comm_radius: float = 500.0
    tank_volume: float = 16.0
    application_rate: float = 0.0
    reserve: float = 0.0
    acceleration: float = 2.5
    clearance: float = 2.0
    no_fly: NoFlyAreas | None = field(default=None, compare=False, repr=False)

    def __post_init__(self) -> None:
        if not isinstance(self.num_uavs, int) or isinstance(self.num_uavs, bool) or self.num_uavs < 1:
            raise FleetError.coded("FLEET_NUM_UAVS", "NUM_UAVS must be a whole number of at least 1 (got {value!r}).",
                                   value=self.num_uavs)
        _positive("SPEED", self.speed)
        _positive("SWATH_WIDTH", self.swath_width)
        _positive("SPRAY_TIME", self.spray_time)
        _positive("FLIGHT_TIME", self.flight_time)
        _positive("COMM_RADIUS", self.comm_radius)
        for name, value in (("SPEED", self.speed), ("SWATH_WIDTH", self.swath_width),
                            ("FLIGHT_TIME", self.flight_time)):
            _at_most(name, value)
        if self.spray_time > self.flight_time:
            raise FleetError.coded(
                "FLEET_SPRAY_OVER_FLIGHT", "SPRAY_TIME ({spray:g} min) cannot exceed FLIGHT_TIME ({flight:g} min): "
                "spraying is part of the flight.", spray=self.spray_time, flight=self.flight_time)
        _positive("TANK_VOLUME", self.tank_volume)
        if not (isinstance(self.application_rate, (int, float)) and math.isfinite(self.application_rate)
                and self.application_rate >= 0):
            raise FleetError.coded("FLEET_APPLICATION_RATE", "APPLICATION_RATE must be 0 (off) or a number of "
                                   "litres per hectare above 0 (got {value!r}).", value=self.application_rate)
        if not (isinstance(self.reserve, (int, float)) and math.isfinite(self.reserve) and 0 <= self.reserve <= 90):
            raise FleetError.coded("FLEET_RESERVE",
                                   "RESERVE must be between 0 and 90 % of FLIGHT_TIME (got {value!r}).",
                                   value=self.reserve)
        if not (isinstance(self.acceleration, (int, float)) and math.isfinite(self.acceleration)
                and self.acceleration >= 0):
            raise FleetError.coded("FLEET_ACCELERATION", "ACCELERATION must be 0 (the paper's constant speed) or a "
                                   "number of m/s² above 0 (got {value!r}).", value=self.acceleration)
        _at_most("ACCELERATION", self.acceleration)
        if not (isinstance(self.clearance, (int, float)) and math.isfinite(self.clearance) and self.clearance >= 0):
            raise FleetError.coded("FLEET_CLEARANCE", "CLEARANCE must be 0 or more metres from the NO_FLY areas "
                                   "(got {value!r}).", value=self.clearance)

    @property
    def tank_spray_length(self) -> float:
        """Metres one tank sprays at APPLICATION_RATE: TANK_VOLUME·10,000 / (rate·SWATH_WIDTH); inf when off."""
        if self.application_rate <= 0:
            return math.inf
        return self.tank_volume * 10_000.0 / (self.application_rate * self.swath_width)

    @property
    def timed_spray_length(self) -> float:
        """Metres one tank sprays by SPRAY_TIME: SPRAY_TIME·60·SPEED."""
        return self.spray_time * 60.0 * self.speed

    @property
    def spray_length(self) -> float:
        """Metres of spraying one tank allows: the tighter of SPRAY_TIME and the litres."""
        return min(self.timed_spray_length, self.tank_spray_length)

    def litres(self, spray_m: float) -> float:
        """Litres sprayed over ``spray_m`` metres: rate·area at APPLICATION_RATE; with the rate off, the
        share of the tank that SPRAY_TIME empties (a full tank lasts SPRAY_TIME)."""
        if self.application_rate > 0:
            return spray_m * self.swath_width * self.application_rate / 10_000.0
        return self.tank_volume * spray_m / self.timed_spray_length

    @property
    def flight_length(self) -> float:
        """Metres of flight one battery allows: FLIGHT_TIME·60·SPEED, less the RESERVE never planned."""
        return self.flight_time * 60.0 * self.speed * (1.0 - self.reserve / 100.0)

    @property
    def max_area_per_uav(self) -> float:
        """A_max of the paper: m² one tank sprays, spray_length · swath_width."""
        return self.spray_length * self.swath_width

    # -- flight metres: seconds of flight under the corner model, times SPEED ----------------
    @property
    def motion(self) -> Motion:
        return Motion(self.speed, self.acceleration)

    @property
    def stop_m(self) -> float:
        """Flight metres one full stop costs over flying through at SPEED: SPEED²/ACCELERATION (0 when off)."""
        return self.speed * self.speed / self.acceleration if self.acceleration > 0 else 0.0

    def leg_m(self, d):
        """Flight metres of a straight leg of ``d`` m flown from rest to rest (numpy arrays too).

        ``d + SPEED²/a`` when the UAV reaches SPEED (``d ≥ SPEED²/a``), else ``2·SPEED·√(d/a)``;
        ``d`` itself with ACCELERATION 0. Never less than the leg's share of a sortie flown through.
        """
        if self.acceleration <= 0:
            return d
        a, v = self.acceleration, self.speed
        if isinstance(d, (int, float)):  # the scalar path stays in Python (the greedy calls it per candidate)
            return d + v * v / a if d >= v * v / a else 2.0 * v * math.sqrt(max(d, 0.0) / a)
        import numpy as np

        dd = np.asarray(d, dtype=float)
        out = np.where(dd >= v * v / a, dd + v * v / a, 2.0 * v * np.sqrt(np.maximum(dd, 0.0) / a))
        return float(out) if out.ndim == 0 else out

    def path_m(self, coords: Sequence[Point]) -> float:
        """Flight metres of a polyline flown from rest to rest (its length with ACCELERATION 0)."""
        if self.acceleration <= 0:
            return polyline_length(coords)
        return flight_time(coords, self.motion) * self.speed

    def trail_m(self, trail: Trail) -> float:
        """Flight metres of flying ``trail`` whole from rest to rest, whatever its access point: a bound.

        An open trail is flown end to end (the profile is the same either way). A loop entered at
        any point takes at most its time from ``coords[0]`` plus one full stop (SPEED/a seconds:
        adding a stop to a profile never costs more), so ``path_m(coords) + stop_m`` holds for every key.
        """
        if self.acceleration <= 0:
            return trail.length
        return self.path_m(trail.coords) + (self.stop_m if trail.closed else 0.0)

    # -- the flight as flown: around the no-fly areas ------------------------------------
    @property
    def has_no_fly(self) -> bool:
        return self.no_fly is not None and not self.no_fly.empty

    def transit(self, a: Point, b: Point) -> tuple[Point, ...]:
        """The transit leg from ``a`` to ``b``: straight, or the shortest way round the no-fly areas."""
        if not self.has_no_fly:
            return (tuple(a), tuple(b))
        return self.no_fly.leg(a, b).path

    def transit_m(self, a: Point, b: Point, within: float = math.inf) -> float:
        """Flight metres of the transit leg a → b flown from rest to rest (detours included); inf
        when the no-fly areas close every way between, or (``within`` given) when every way round
        is longer than ``within`` m (a leg's flight metres are never fewer than its length, so the
        search for a detour stops there)."""
        if not self.has_no_fly or not self.no_fly.blocks(tuple(a), tuple(b)):
            return self.leg_m(math.dist(a, b))
        from .errors import InfeasibleError

        try:
            leg = self.no_fly.leg(a, b, limit=within)
        except InfeasibleError:
            return math.inf
        return math.inf if leg is None else self.path_m(leg.path)

    def transit_matrix(self, frm: np.ndarray, to: np.ndarray) -> np.ndarray:
        """Flight metres of every transit leg ``frm[i]`` → ``to[j]`` from rest to rest (detours included).

        A leg the no-fly areas close gets ten batteries' worth: finite (the routing solver works in
        integers) and never within one battery."""
        import numpy as np

        dist = np.hypot(frm[:, None, 0] - to[None, :, 0], frm[:, None, 1] - to[None, :, 1])
        out = self.leg_m(dist)
        if self.has_no_fly:
            out = np.array(out, dtype=float, copy=True)
            for i, j in self.no_fly.blocked_pairs(frm, to):
                out[i, j] = min(self.transit_m(tuple(frm[i]), tuple(to[j])), 10.0 * self.flight_length)
        return out

    def flight_path(self, sortie: Sortie) -> list[tuple[Point, bool]]:
        """The sortie as flown, as (point, spraying-from-here) pairs: :meth:`Sortie.waypoints` with
        every transit leg routed round the no-fly areas (the same list when there are none)."""
        wp = sortie.waypoints()
        if not self.has_no_fly:
            return wp
        out: list[tuple[Point, bool]] = []
        for (p, spraying), (q, _) in zip(wp[:-1], wp[1:]):
            out.append((p, spraying))
            if not spraying and p != q:
                out.extend((r, False) for r in self.no_fly.leg(p, q).path[1:-1])
        out.append(wp[-1])
        return out

    def flown_length(self, sortie: Sortie) -> float:
        """Metres the sortie flies, detours included (:attr:`Sortie.length` when there are no no-fly areas)."""
        if not self.has_no_fly:
            return sortie.length
        return polyline_length([p for p, _ in self.flight_path(sortie)])

    def flown_m(self, sortie: Sortie) -> float:
        """Flight metres of the whole sortie flown take-off to landing, detours included: the battery's figure."""
        if self.acceleration <= 0:
            return self.flown_length(sortie)
        return self.path_m([p for p, _ in self.flight_path(sortie)])

    def flight_s(self, sortie: Sortie) -> float:
        """Seconds the sortie flies, take-off to landing."""
        return self.flown_m(sortie) / self.speed

    def sortie_violations(self, spray_m: float, flight_m: float) -> list[str]:
        """The one feasibility rule for a sortie; empty list when feasible.

        ``flight_m`` is in flight metres (:meth:`flown_m`): the flight's length with ACCELERATION 0,
        its seconds times SPEED otherwise.
        """
        out: list[str] = []
        if spray_m > self.spray_length + LENGTH_TOL:
            out.append(coded("SORTIE_OVER_TANK", "sprays {spray:,.0f} m ({litres:,.1f} L) but one tank sprays "
                             "{tank:,.0f} m", spray=spray_m, litres=self.litres(spray_m), tank=self.spray_length))
        if flight_m > self.flight_length + LENGTH_TOL:
            if self.acceleration > 0:
                out.append(coded("SORTIE_OVER_BATTERY_MIN", "flies {flight:,.2f} min but one battery flies "
                                 "{battery:,.2f} min", flight=flight_m / self.speed / 60,
                                 battery=self.flight_length / self.speed / 60))
            else:
                out.append(coded("SORTIE_OVER_BATTERY", "flies {flight:,.0f} m but one battery flies {battery:,.0f} m",
                                 flight=flight_m, battery=self.flight_length))
        return out

    def sortie_problems(self, sortie: Sortie) -> list[str]:
        """:meth:`sortie_violations` of a built sortie: its spray length and its flight (:meth:`flown_m`)."""
        return self.sortie_violations(sortie.spray_length, self.flown_m(sortie))

    def sortie_ok(self, spray_m: float, flight_m: float) -> bool:
        return not self.sortie_violations(spray_m, flight_m)


@dataclass(frozen=True)
class CarSpec:
    """The ground vehicle: drives at car_speed (m/s); service_time (min) per stop."""

    car_speed: float = 8.0
    service_time: float = 5.0

    def __post_init__(self) -> None:
        _positive("CAR_SPEED", self.car_speed)
        if not (math.isfinite(self.service_time) and self.service_time >= 0):
            raise FleetError.coded("CAR_SERVICE_TIME", "SERVICE_TIME must be 0 or more minutes (got {value!r}).",
                                   value=self.service_time)


#: CYCLE's values (core/cycles.py): a swap when a battery or tank needs it, or the paper's one sub-area per cycle.
CYCLES = ("needed", "subarea")
DEFAULT_CYCLE = "needed"


@dataclass(frozen=True)
class MissionSettings:
    """Everything the mission needs besides the layers: the fleet, the car, the seed and the
    solver knobs. These defaults are the ones the dialogs and help pages show.

    ``fleet`` and ``car`` given as None take their defaults (``Fleet()``, ``CarSpec()``).
    """

    fleet: Fleet = field(default_factory=Fleet)
    car: CarSpec = field(default_factory=CarSpec)
    seed: int = 0
    partition_population: int = 200
    partition_iterations: int = 15
    uav_population: int = 20  # the GA's generations rarely improve on its polish (bench_uav)
    uav_iterations: int = 2
    solve_time_limit_ms: int = 2000  # a safety cap: solves stop on deterministic counts
    miqp_time_limit_s: float = 10.0  # a safety cap: SCIP stops on a node budget
    drivable: tuple[str, ...] | None = None  # default roads.DRIVABLE_HIGHWAYS
    depot_snap_warn_m: float = 500.0
    cycle: str = DEFAULT_CYCLE  # CYCLE: "needed" (a swap when a battery or tank needs it) | "subarea" (the paper)

    def __post_init__(self) -> None:
        if self.fleet is None:
            object.__setattr__(self, "fleet", Fleet())
        if self.car is None:
            object.__setattr__(self, "car", CarSpec())


def polyline_length(coords: Sequence[Point]) -> float:
    return float(
        sum(math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in zip(coords[:-1], coords[1:]))
    )


@dataclass(frozen=True)
class Trail:
    """A spray path.

    ``closed`` trails are loops: ``coords`` repeats the first point at the end, and a UAV
    enters and leaves at the same access point after flying the whole loop. Open trails
    (centre lines of strips narrower than a swath, zigzag passes, arcs of a loop too long
    for one tank) are flown from one end to the other, in either direction.
    """

    trail_id: int
    coords: tuple[Point, ...]
    closed: bool
    field_id: int | str = 0
    kind: str = "loop"  # loop | centre | zigzag | arc
    length: float = field(default=-1.0, compare=False)

    def __post_init__(self) -> None:
        if len(self.coords) < 2:
            raise ValueError(f"trail {self.trail_id}: needs at least two points")
        if self.length < 0:
            object.__setattr__(self, "length", polyline_length(self.coords))


@dataclass(frozen=True)
class SubArea:
    """What one battery cycle of the fleet covers (a polygon, possibly multipart)."""

    subarea_id: int
    geometry: object  # shapely Polygon | MultiPolygon, local frame
    area: float
    perimeter: float
    trails: tuple[Trail, ...] = ()
    max_radius: float = 0.0  # radius of the smallest radio disc found for it, m

    @property
    def spray_length(self) -> float:
        return float(sum(t.length for t in self.trails))


@dataclass(frozen=True)
class Visit:
    """One trail flown in a sortie: enter at ``entry``, spray ``path``, leave at ``exit``."""

    trail_id: int
    entry: Point
    exit: Point
    path: tuple[Point, ...]  # the spray line flown, entry ... exit
    key: float = 0.0  # the access point's normalised arc position (RKGA key)

    @property
    def spray_length(self) -> float:
        return polyline_length(self.path)


@dataclass(frozen=True)
class Sortie:
    """One take-off-to-landing flight of one UAV."""

    subarea_id: int
    uav: int  # 1..K
    takeoff: Point
    landing: Point
    visits: tuple[Visit, ...]

    @property
    def spray_length(self) -> float:
        return float(sum(v.spray_length for v in self.visits))

    def waypoints(self) -> list[tuple[Point, bool]]:
        """The flown polyline as (point, spraying-from-here) pairs, take-off to landing."""
        pts: list[tuple[Point, bool]] = [(self.takeoff, False)]
        for v in self.visits:
            for p in v.path[:-1]:
                pts.append((p, True))
            pts.append((v.path[-1], False))
        pts.append((self.landing, False))
        return pts

    @property
    def transit_length(self) -> float:
        prev = self.takeoff
        total = 0.0
        for v in self.visits:
            total += math.hypot(v.entry[0] - prev[0], v.entry[1] - prev[1])
            prev = v.exit
        total += math.hypot(self.landing[0] - prev[0], self.landing[1] - prev[1])
        return total

    @property
    def length(self) -> float:
        return self.spray_length + self.transit_length

    @property
    def inter_trail_length(self) -> float:
        """Transit between trails only (the paper's Table II figure), car legs excluded."""
        total = 0.0
        for a, b in zip(self.visits[:-1], self.visits[1:]):
            total += math.hypot(b.entry[0] - a.exit[0], b.entry[1] - a.exit[1])
        return total


@dataclass(frozen=True)
class UavPlan:
    """The sorties of one sub-area and how they were found."""

    subarea_id: int
    sorties: tuple[Sortie, ...]
    stats: dict = field(default_factory=dict, compare=False)  # ga_s, miqp_s, transit_ga_m, ...


@dataclass(frozen=True)
class Stop:
    """Where the car parks for a sub-area: a road node."""

    subarea_id: int
    kind: str  # takeoff | landing
    point: Point
    node: int = -1
    arrive_s: float = 0.0
    depart_s: float = 0.0


# ---------------------------------------------------------------------- the car's plan


@dataclass(frozen=True)
class SubAreaStops:
    """The car's stops in one sub-area and how it moves between them."""

    subarea_id: int
    takeoff: Stop  # arrive_s/depart_s are left 0 here: mission_timeline() gives timed stops
    landing: Stop
    depart_after_s: float  # the car leaves T this long after the take-off
    drive_m: float  # road distance T -> L
    drive_coords: tuple[Point, ...]  # road path T .. L (one point when T = L)
    objective: float  # m², the paper's sum of squares
    witness_objective: float  # m², the same for the witness stop (nan without one)
    worst_separation_m: float  # largest UAV-car distance over the sub-area's flights
    from_witness: bool  # True when the witness stop was kept (nothing better found)
    candidates: int  # parking nodes considered
    pairs_checked: int  # pairs given the exact radio check
    seconds: float


@dataclass(frozen=True)
class CarLeg:
    """One drive between stops; ``None`` is the depot."""

    from_subarea: int | None
    to_subarea: int | None
    length: float
    coords: tuple[Point, ...]


@dataclass(frozen=True)
class CarTour:
    """The car's tour: visit order, the legs between sub-areas, and the solver's figures."""

    order: tuple[int, ...]  # sub-area ids in visit order
    legs: tuple[CarLeg, ...]  # depot -> first, ..., last -> depot (n + 1 legs)
    depot_node: int
    depot_point: Point  # the node the car starts from
    depot_snap_m: float  # distance from the given depot to that node
    between_m: float  # sum of the legs
    within_m: float  # sum of the drives inside sub-areas (T -> L)
    cost: np.ndarray  # (n+1, n+1) integer metres, index 0 = depot, i = order of ``stops`` input
    solver_s: float
    status: str

    @property
    def total_m(self) -> float:
        return self.between_m + self.within_m
