"""Times every UAV and the car over the whole mission, and checks radio range over time.

How it works, the paper's deviations and the measured figures: ``docs/timeline.md``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Mapping, Sequence

import numpy as np

from .errors import PlanCheckError, coded, sortie_label
from .kinematics import profile_points, vertex_times
from .model import LENGTH_TOL, CarSpec, CarTour, Fleet, Point, Sortie, Stop, SubAreaStops, UavPlan

# ---------------------------------------------------------------------- trajectories


@dataclass(frozen=True, eq=False)
class Trajectory:
    """A position that moves between (time, point) breakpoints along straight segments.

    ``t`` is non-decreasing; before ``t[0]`` and after ``t[-1]`` the position is held. The speed
    is constant on each piece between breakpoints (the car, a UAV at the paper's constant speed, a
    UAV's cruise) except on the pieces ``ramps`` marks (a UAV accelerating or braking): there the
    position is only known to stay on the piece, and :func:`max_separation` bounds distances over
    the piece's hull.
    """

    t: np.ndarray  # (n,) s
    xy: np.ndarray  # (n, 2) m
    ramps: np.ndarray | None = None  # (n - 1,) bool: the piece is not flown at constant speed

    def at(self, times: np.ndarray | float) -> np.ndarray:
        """Positions (m, 2) at ``times``."""
        tt = np.atleast_1d(np.asarray(times, dtype=float))
        return np.column_stack([np.interp(tt, self.t, self.xy[:, 0]), np.interp(tt, self.t, self.xy[:, 1])])

    @property
    def start(self) -> float:
        return float(self.t[0])

    @property
    def end(self) -> float:
        return float(self.t[-1])


def polyline_times(coords: Sequence[Point] | np.ndarray, speed: float, t0: float = 0.0) -> np.ndarray:
    """Time (s) at every vertex of a polyline flown at ``speed`` from ``t0``."""
    xy = np.asarray(coords, dtype=float).reshape(-1, 2)
    if len(xy) == 0:
        return np.zeros(0)
    step = np.hypot(*np.diff(xy, axis=0).T) if len(xy) > 1 else np.zeros(0)
    return t0 + np.concatenate([[0.0], np.cumsum(step)]) / speed


def uav_times(coords: Sequence[Point] | np.ndarray, fleet: Fleet, t0: float = 0.0) -> np.ndarray:
    """Time (s) at every vertex of a UAV's flight from rest at ``t0`` to rest, under the fleet's
    corner model (:func:`coverage_planner.core.kinematics.vertex_times`; SPEED throughout with
    ACCELERATION 0)."""
    if fleet.acceleration <= 0:
        return polyline_times(coords, fleet.speed, t0)
    return t0 + vertex_times(np.asarray(coords, dtype=float).reshape(-1, 2), fleet.motion)


def sortie_trajectory(sortie: Sortie, fleet: Fleet, t0: float = 0.0) -> Trajectory:
    """The UAV's flight: take-off at ``t0``, along :meth:`Fleet.flight_path` (:func:`uav_times`)."""
    return uav_trajectory([p for p, _ in fleet.flight_path(sortie)], fleet, t0)


def uav_trajectory(coords: Sequence[Point], fleet: Fleet, t0: float = 0.0) -> Trajectory:
    """A UAV flying ``coords`` from rest at ``t0`` to rest under the fleet's corner model: the
    cruise pieces at constant speed, the ramps (accelerating, braking) marked."""
    xy = np.asarray(coords, dtype=float).reshape(-1, 2)
    if fleet.acceleration <= 0:
        return Trajectory(polyline_times(xy, fleet.speed, t0), xy)
    pts, t, lin = profile_points(xy, fleet.motion)
    return Trajectory(t0 + t, pts, ~lin)


def car_trajectory(
    takeoff: Point,
    path: Sequence[Point],
    *,
    depart_s: float,
    car_speed: float,
    t0: float,
    t_end: float,
) -> Trajectory:
    """The car in one sub-area: parked at ``takeoff`` from ``t0``, leaves at ``t0 + depart_s``,
    drives ``path`` (take-off stop .. landing stop) at ``car_speed``, parked until ``t_end``."""
    pts = np.asarray(path, dtype=float).reshape(-1, 2) if len(path) else np.asarray([takeoff], dtype=float)
    t_dep = t0 + depart_s
    drive_t = polyline_times(pts, car_speed, t_dep)
    t = np.concatenate([[t0], drive_t, [max(t_end, drive_t[-1])]])
    xy = np.vstack([np.asarray(takeoff, dtype=float)[None, :], pts, pts[-1:]])
    return Trajectory(t, xy)


def max_separation(a: Trajectory, b: Trajectory, t0: float, t1: float) -> tuple[float, float]:
    """The largest distance (m) between ``a`` and ``b`` over [t0, t1], and when (s).

    Exact when both move at constant speed between breakpoints. Over the pieces ``a.ramps`` marks
    (a UAV accelerating or braking; ``b`` must have none), a bound never below the truth: the
    largest distance from either end of the piece to where ``b`` is at the piece's start and end
    times and at ``b``'s breakpoints between (distance is convex, so its largest value over the two
    hulls is at their corners); the time returned is then that of the corner pair.
    """
    if t1 < t0:
        t0, t1 = t1, t0
    if b.ramps is not None and b.ramps.any():
        raise ValueError("max_separation: only the first trajectory may have ramps")
    d, when = _max_separation_linear(a, b, t0, t1)
    if a.ramps is not None and a.ramps.any():
        dh, wh = _max_separation_ramps(a, b, t0, t1)
        if dh > d:
            return dh, wh
    return d, when


def _max_separation_linear(a: Trajectory, b: Trajectory, t0: float, t1: float) -> tuple[float, float]:
    ts = np.concatenate([a.t, b.t])
    ts = ts[(ts > t0) & (ts < t1)]
    ts = np.concatenate([[t0, t1], ts])
    d = np.hypot(*(a.at(ts) - b.at(ts)).T)
    i = int(np.argmax(d))
    return float(d[i]), float(ts[i])


def _max_separation_ramps(a: Trajectory, b: Trajectory, t0: float, t1: float) -> tuple[float, float]:
    lo = np.clip(a.t[:-1], t0, t1)
    hi = np.clip(a.t[1:], t0, t1)
    seg = np.flatnonzero((hi > lo) & a.ramps)
    if not len(seg):
        return -1.0, t0
    best, when = -1.0, t0
    # b at every segment's ends, then b's breakpoints inside each segment's window
    bl, bh = b.at(lo[seg]), b.at(hi[seg])
    ends = (a.xy[seg], a.xy[seg + 1])
    for bp, tt in ((bl, lo[seg]), (bh, hi[seg])):
        for ap in ends:
            d = np.hypot(*(ap - bp).T)
            i = int(np.argmax(d))
            if d[i] > best:
                best, when = float(d[i]), float(tt[i])
    inner = b.t[(b.t > t0) & (b.t < t1)]
    if len(inner):
        k = np.searchsorted(a.t, inner, side="right") - 1  # a's piece at each of b's breakpoints
        k = np.clip(k, 0, len(a.t) - 2)
        on_ramp = a.ramps[k]
        inner, k = inner[on_ramp], k[on_ramp]
        bp = b.at(inner)
        for ap in ((a.xy[k], a.xy[k + 1]) if len(inner) else ()):
            d = np.hypot(*(ap - bp).T)
            i = int(np.argmax(d))
            if d[i] > best:
                best, when = float(d[i]), float(inner[i])
    return best, when


# ---------------------------------------------------------------------- mission


@dataclass(frozen=True)
class TimedSortie:
    """One sortie with the time of every vertex (for LineStringM output)."""

    subarea_id: int
    uav: int
    coords: tuple[Point, ...]
    spraying: tuple[bool, ...]  # spraying from this vertex to the next
    times: tuple[float, ...]  # s since mission start
    length: float
    spray_length: float

    @property
    def takeoff_s(self) -> float:
        return self.times[0]

    @property
    def landing_s(self) -> float:
        return self.times[-1]


@dataclass(frozen=True)
class SubAreaTiming:
    """When things happen in one sub-area (s since mission start)."""

    subarea_id: int
    order: int  # 1 = first visited
    car_arrive_s: float  # at the take-off stop; the UAVs take off at once
    car_depart_s: float  # leaves the take-off stop
    car_at_landing_s: float  # arrives at the landing stop
    first_landing_s: float
    last_landing_s: float
    service_end_s: float  # batteries and tanks swapped (= last landing for the last sub-area)

    @property
    def flight_min(self) -> float:
        """The sub-area's flight time, take-off to last landing (the paper's Table III)."""
        return (self.last_landing_s - self.car_arrive_s) / 60.0


@dataclass(frozen=True)
class RadioCheck:
    """The worst UAV-car distance in one sub-area, against the radio range."""

    subarea_id: int
    worst_m: float
    uav: int
    at_s: float
    comm_radius: float

    @property
    def ok(self) -> bool:
        return self.worst_m <= self.comm_radius + LENGTH_TOL


@dataclass(frozen=True)
class MissionTimeline:
    """Every UAV and the car in time; checks of radio range and batteries."""

    sorties: tuple[TimedSortie, ...]
    car_route: tuple[tuple[float, float, float], ...]  # (x, y, t); parked spells repeat the point
    stops: tuple[Stop, ...]
    subareas: tuple[SubAreaTiming, ...]
    radio: tuple[RadioCheck, ...]
    battery: tuple[str, ...]  # violations of Fleet.sortie_violations; empty when all hold
    mission_s: float
    lower_bound_s: float
    car_distance_m: float

    @property
    def radio_ok(self) -> bool:
        return all(r.ok for r in self.radio)

    def car_trajectory(self) -> Trajectory:
        arr = np.asarray(self.car_route, dtype=float).reshape(-1, 3)
        return Trajectory(arr[:, 2], arr[:, :2])

    def problems(self) -> list[str]:
        """Radio and battery violations as messages; empty when the mission holds."""
        out = list(self.battery)
        for r in self.radio:
            if not r.ok:
                out.append(coded("CHECK_RADIO_BEYOND", "sub-area {sid}: UAV {uav} is {m:,.0f} m from the car at "
                                 "{min:.1f} min, beyond the {radius:,.0f} m radio range", sid=r.subarea_id,
                                 uav=r.uav, m=r.worst_m, min=r.at_s / 60, radius=r.comm_radius))
        return out


def mission_lower_bound(area_m2: float, fleet: Fleet, car: CarSpec, n_subareas: int) -> float:
    """A lower bound (s) of the mission time: area / (K·w·v) + (n−1)·service_time.

    Each metre flown sprays at most one swath width, so K UAVs need at least this long to
    spray ``area_m2``; between sub-areas the fleet is serviced n−1 times.
    """
    spray = area_m2 / (fleet.num_uavs * fleet.swath_width * fleet.speed)
    return float(spray + max(n_subareas - 1, 0) * car.service_time * 60.0)


def _timed_sortie(s: Sortie, fleet: Fleet, t0: float) -> TimedSortie:
    wp = fleet.flight_path(s)
    coords = tuple((float(p[0]), float(p[1])) for p, _ in wp)
    times = uav_times(coords, fleet, t0)
    return TimedSortie(
        s.subarea_id, s.uav, coords, tuple(bool(f) for _, f in wp), tuple(float(t) for t in times),
        fleet.flown_length(s), s.spray_length,
    )


def _append(route: list[tuple[float, float, float]], xy: np.ndarray, t: np.ndarray) -> None:
    for (x, y), tt in zip(xy, t):
        p = (float(x), float(y), float(tt))
        if route and route[-1] == p:
            continue
        route.append(p)


def mission_timeline(
    tour: CarTour,
    stops: Mapping[int, SubAreaStops],
    plans: Mapping[int, UavPlan],
    fleet: Fleet,
    car: CarSpec,
    *,
    area_m2: float | None = None,
) -> MissionTimeline:
    """Time the whole mission from the car tour, the stops and the UAV plans.

    Parameters
    ----------
    tour : the car's visit order and legs (:func:`coverage_planner.core.car.plan_car_tour`).
    stops : sub-area id -> its chosen stops.
    plans : sub-area id -> its UAV plan, with the sorties already using the stops
        (:func:`coverage_planner.core.car.apply_stops`).
    area_m2 : area the plan covers, for the lower bound (default: 0, i.e. services only).

    Raises
    ------
    PlanCheckError
        A sortie does not take off or land at its sub-area's stop.
    """
    # Long for its docstring; one pass over the tour in time order (drive, spell at a sub-area, checks).
    route: list[tuple[float, float, float]] = []
    timed: list[TimedSortie] = []
    out_stops: list[Stop] = []
    timings: list[SubAreaTiming] = []
    radio: list[RadioCheck] = []
    battery: list[str] = []
    service = car.service_time * 60.0
    t = 0.0
    car_m = 0.0
    legs = list(tour.legs)
    n = len(tour.order)
    for i, sid in enumerate(tour.order):
        st = stops[sid]
        plan = plans[sid]
        leg = legs[i]
        leg_xy = np.asarray(leg.coords, dtype=float).reshape(-1, 2)
        leg_t = polyline_times(leg_xy, car.car_speed, t)
        _append(route, leg_xy, leg_t)
        car_m += leg.length
        t_arr = float(leg_t[-1]) if len(leg_t) else t
        tks: list[TimedSortie] = []
        trajs: list[tuple[int, Trajectory]] = []
        for s in plan.sorties:
            p, q = s.takeoff, st.takeoff.point
            if math.dist(p, q) > LENGTH_TOL:
                raise PlanCheckError.coded("TIMELINE_TAKEOFF_AWAY", "sub-area {sid}, UAV {uav}: the sortie would take "
                                           "off at ({x:.1f}, {y:.1f}) but the car stops at ({cx:.1f}, {cy:.1f}): "
                                           "rebuild the sorties with apply_stops().", sid=sid, uav=s.uav, x=p[0],
                                           y=p[1], cx=q[0], cy=q[1])
            p, q = s.landing, st.landing.point
            if math.dist(p, q) > LENGTH_TOL:
                raise PlanCheckError.coded("TIMELINE_LANDING_AWAY", "sub-area {sid}, UAV {uav}: the sortie would land "
                                           "at ({x:.1f}, {y:.1f}) but the car stops at ({cx:.1f}, {cy:.1f}): rebuild "
                                           "the sorties with apply_stops().", sid=sid, uav=s.uav, x=p[0], y=p[1],
                                           cx=q[0], cy=q[1])
            ts = _timed_sortie(s, fleet, t_arr)
            tks.append(ts)
            trajs.append((s.uav, uav_trajectory(ts.coords, fleet, ts.times[0])))
            for msg in fleet.sortie_problems(s):
                battery.append(coded("SORTIE_PROBLEM", "{label}: the sortie {problem}", label=sortie_label(sid, s.uav),
                                     problem=msg))
        timed.extend(tks)
        landings = [ts.landing_s for ts in tks] or [t_arr]
        first_land, last_land = min(landings), max(landings)
        car_dep = t_arr + st.depart_after_s
        drive_xy = np.asarray(st.drive_coords, dtype=float).reshape(-1, 2)
        drive_t = polyline_times(drive_xy, car.car_speed, car_dep)
        car_at_l = float(drive_t[-1]) if len(drive_t) else car_dep
        service_end = max(last_land, car_at_l) + (service if i < n - 1 else 0.0)
        ctraj = car_trajectory(
            st.takeoff.point, st.drive_coords, depart_s=st.depart_after_s, car_speed=car.car_speed,
            t0=t_arr, t_end=service_end,
        )
        _append(route, ctraj.xy, ctraj.t)
        car_m += st.drive_m
        worst = (0.0, 0, t_arr)
        for uav, tr in trajs:
            d, when = max_separation(tr, ctraj, tr.start, tr.end)
            if d > worst[0]:
                worst = (d, uav, when)
        radio.append(RadioCheck(sid, worst[0], worst[1], worst[2], fleet.comm_radius))
        out_stops.append(Stop(sid, "takeoff", st.takeoff.point, st.takeoff.node, t_arr, car_dep))
        out_stops.append(Stop(sid, "landing", st.landing.point, st.landing.node, car_at_l, service_end))
        timings.append(
            SubAreaTiming(sid, i + 1, t_arr, car_dep, car_at_l, first_land, last_land, service_end)
        )
        t = service_end
    last = legs[n] if len(legs) > n else None
    if last is not None:
        xy = np.asarray(last.coords, dtype=float).reshape(-1, 2)
        lt = polyline_times(xy, car.car_speed, t)
        _append(route, xy, lt)
        car_m += last.length
        if len(lt):
            t = float(lt[-1])
    lb = mission_lower_bound(area_m2 or 0.0, fleet, car, n)
    return MissionTimeline(
        sorties=tuple(timed),
        car_route=tuple(route),
        stops=tuple(out_stops),
        subareas=tuple(timings),
        radio=tuple(radio),
        battery=tuple(battery),
        mission_s=float(t),
        lower_bound_s=lb,
        car_distance_m=float(car_m),
    )
