"""How long a UAV takes along a polyline when it must slow down for corners.

The model (issue 10, the flyable-sorties fleet model): the UAV starts and ends at rest; it
passes a vertex where its heading turns by θ at no more than ``speed · max(0, cos θ)`` (a turn
of 90° or more is a stop); between vertices it accelerates and brakes at ``acceleration``,
never above ``speed``. The speed at every vertex is the largest that these limits allow: a
forward pass (how fast it can be after accelerating from the previous vertex) and a backward
pass (how fast it may be and still brake for the next one), the usual trapezoidal profile of
waypoint navigation (ArduPilot's WPNAV_ACCEL is 2.5 m/s² by default).

``acceleration = 0`` is the paper's model: constant ``speed`` everywhere, corners free.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np

Point = tuple[float, float]


@dataclass(frozen=True)
class Motion:
    """The UAV's speed limits: cruise ``speed`` (m/s) and ``acceleration`` (m/s², 0 = instant)."""

    speed: float
    acceleration: float = 0.0

    @property
    def constant_speed(self) -> bool:
        return self.acceleration <= 0.0


def corner_limits(xy: np.ndarray, speed: float) -> np.ndarray:
    """The speed allowed at each vertex: 0 at both ends, ``speed · max(0, cos θ)`` between.

    ``xy`` is (n, 2) with no two consecutive points equal.
    """
    n = len(xy)
    lim = np.full(n, speed, dtype=float)
    if n:
        lim[0] = lim[-1] = 0.0
    if n > 2:
        d_in = xy[1:-1] - xy[:-2]
        d_out = xy[2:] - xy[1:-1]
        dot = np.einsum("ij,ij->i", d_in, d_out)
        norm = np.linalg.norm(d_in, axis=1) * np.linalg.norm(d_out, axis=1)
        cos = np.clip(dot / norm, -1.0, 1.0)
        lim[1:-1] = speed * np.maximum(0.0, cos)
    return lim


def vertex_speeds(xy: np.ndarray, motion: Motion) -> np.ndarray:
    """Speed (m/s) at each vertex: the corner limits, then the forward and backward passes."""
    v = corner_limits(xy, motion.speed)
    seg = np.linalg.norm(np.diff(xy, axis=0), axis=1)
    a = motion.acceleration
    for i in range(1, len(v)):  # forward: no faster than accelerating from the previous vertex allows
        v[i] = min(v[i], math.sqrt(v[i - 1] ** 2 + 2.0 * a * seg[i - 1]))
    for i in range(len(v) - 2, -1, -1):  # backward: slow enough to brake for the next vertex
        v[i] = min(v[i], math.sqrt(v[i + 1] ** 2 + 2.0 * a * seg[i]))
    return v


def segment_time(length: float, v0: float, v1: float, motion: Motion) -> float:
    """Seconds to fly ``length`` m entering at ``v0`` and leaving at ``v1`` (both reachable):
    accelerate to the peak speed the length allows (at most ``speed``), cruise, brake."""
    if length <= 0.0:
        return 0.0
    a, vmax = motion.acceleration, motion.speed
    peak = min(vmax, math.sqrt(max(0.0, (2.0 * a * length + v0 * v0 + v1 * v1) / 2.0)))
    ramp = (2.0 * peak * peak - v0 * v0 - v1 * v1) / (2.0 * a)  # metres spent accelerating and braking
    cruise = max(0.0, length - ramp)
    return (peak - v0) / a + (peak - v1) / a + (cruise / peak if peak > 0 else 0.0)


def vertex_times(coords: Sequence[Point], motion: Motion) -> np.ndarray:
    """Seconds from the first vertex to each vertex of the polyline, flown from rest to rest.

    Consecutive duplicate points take no time. With ``motion.acceleration == 0`` this is the
    length so far over ``motion.speed``.
    """
    xy = np.asarray(coords, dtype=float).reshape(-1, 2)
    if len(xy) == 0:
        return np.zeros(0)
    seg = np.linalg.norm(np.diff(xy, axis=0), axis=1)
    if motion.constant_speed:
        return np.concatenate([[0.0], np.cumsum(seg) / motion.speed])
    keep = np.concatenate([[True], seg > 0.0])  # the profile is over the distinct points
    pts = xy[keep]
    if len(pts) < 2:
        return np.zeros(len(xy))
    v = vertex_speeds(pts, motion)
    lengths = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    t = np.concatenate([[0.0], np.cumsum([segment_time(float(L), float(v[i]), float(v[i + 1]), motion)
                                          for i, L in enumerate(lengths)])])
    return t[np.cumsum(keep) - 1]  # a repeated point shares the time of the point it repeats


def profile_points(coords: Sequence[Point], motion: Motion) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The flight as pieces of known motion: points (m, 2), their times (m,) from 0 and, per piece
    (m − 1,), whether the speed is constant on it.

    Each segment is cut where the UAV stops accelerating and where it starts braking, so the cruise
    between is flown at constant speed (exactly linear in time) and only the short ramps
    (at most SPEED²/(2·ACCELERATION) m each) are not. With ``acceleration == 0`` these are the
    polyline's own vertices, every piece constant.
    """
    xy = np.asarray(coords, dtype=float).reshape(-1, 2)
    t = vertex_times(xy, motion)
    if motion.constant_speed or len(xy) < 2:
        return xy, t, np.ones(max(len(xy) - 1, 0), dtype=bool)
    seg = np.linalg.norm(np.diff(xy, axis=0), axis=1)
    keep = np.concatenate([[True], seg > 0.0])
    pts, tt = xy[keep], t[keep]
    if len(pts) < 2:
        return xy[:1], t[:1], np.zeros(0, dtype=bool)
    v = vertex_speeds(pts, motion)
    a, vmax = motion.acceleration, motion.speed
    out_xy: list[np.ndarray] = [pts[0]]
    out_t: list[float] = [float(tt[0])]
    lin: list[bool] = []
    for i in range(len(pts) - 1):
        p, q = pts[i], pts[i + 1]
        length = float(np.hypot(*(q - p)))
        v0, v1 = float(v[i]), float(v[i + 1])
        peak = min(vmax, math.sqrt(max(0.0, (2.0 * a * length + v0 * v0 + v1 * v1) / 2.0)))
        d_acc = max(0.0, (peak * peak - v0 * v0) / (2.0 * a))
        d_brk = max(0.0, (peak * peak - v1 * v1) / (2.0 * a))
        cruise = length - d_acc - d_brk
        u = (q - p) / length
        t0 = out_t[-1]
        if cruise > 1e-9:
            t_acc = t0 + (peak - v0) / a
            if d_acc > 1e-9:
                out_xy.append(p + d_acc * u)
                out_t.append(t_acc)
                lin.append(v0 == peak)
            out_xy.append(p + (length - d_brk) * u)
            out_t.append(t_acc + cruise / peak)
            lin.append(True)
            if d_brk > 1e-9:
                out_xy.append(q)
                out_t.append(float(tt[i + 1]))
                lin.append(v1 == peak)
            else:
                out_xy[-1] = q
                out_t[-1] = float(tt[i + 1])
        else:
            out_xy.append(q)
            out_t.append(float(tt[i + 1]))
            lin.append(False)
    return np.asarray(out_xy), np.asarray(out_t), np.asarray(lin, dtype=bool)


def flight_time(coords: Sequence[Point], motion: Motion) -> float:
    """Seconds to fly the polyline from rest to rest."""
    t = vertex_times(coords, motion)
    return float(t[-1]) if len(t) else 0.0


__all__ = ["Motion", "corner_limits", "flight_time", "profile_points", "segment_time", "vertex_speeds",
           "vertex_times"]
