"""Resume and replan (issue 15): the rest of a mission after rain, wind, a broken UAV or a new field.

A mission is interrupted; the crew knows what was done: sub-areas finished whole and single
sorties (COMPLETED, ``1,2,3,4:1,4:2``), and/or the ground an as-applied map shows sprayed (SPRAYED).
:func:`replan_mission` plans only what is left, as a mission of its own in the ``planmission``
contract:

1. The farm is prepared as ``planmission`` prepares it (FIELDS as they are now, OBSTACLES,
   NO_FLY, ROADS, DEPOT), so fields added or removed since the plan are simply the farm of today.
2. The ground done is the swath (half a swath each side, as the plan checker measures it) of every
   trail the completed sorties flew, from the plan's TRAILS, plus the SPRAYED polygons. The ground
   left is each field's sprayable area less it. Pieces of it narrower than one swath or smaller than
   one swath square (the seams along the sprayed ground, the dry wedges of the old loops) are left
   unsprayed with one warning that gives their count and area.
3. The ground left is partitioned, its sorties planned and the car routed exactly as a fresh plan
   (:func:`coverage_planner.core.partition.partition_farm`, :func:`coverage_planner.core.fanout.plan_subareas`,
   :func:`coverage_planner.core.steps.plan_car`), except that the car starts where it stands
   (CAR_POSITION; by default the landing stop of the last completed sortie) and ends at the depot,
   and that sub-area and trail ids continue after the plan's (so the new sorties and their exported
   files never share a name with the old ones, and the layers of both plans can be merged).
4. The plan checker checks the remainder against the ground left; the new swaths that reach over
   ground sprayed already are measured and reported (never silently).

M (seconds) runs from the restart: the car leaves CAR_POSITION at 0. Bad input (a COMPLETED entry
naming a sortie the plan does not have, a malformed COMPLETED, a CAR_POSITION off the roads) and a
farm with nothing left raise :class:`~coverage_planner.core.errors.InputError` naming what to change:
a finished mission is said so, never written as empty layers that look like a plan.
"""

from __future__ import annotations

import math
import re
import time
import unicodedata
from dataclasses import dataclass, field, replace
from typing import Any, Callable, Sequence

import numpy as np
import shapely
from shapely.geometry import LineString, MultiPolygon, Polygon
from shapely.geometry.base import BaseGeometry

from .errors import InputError, PlanCheckError, RoadError, coded, feature_label, joined
from .geometry import Farm, as_multipolygon, coverable, polygon_parts
from .model import MissionSettings, Point, SubArea
from .parallel import Execution
from .partition import PartitionResult
from .pipeline import MISSION_STEPS, FeatureIn, MissionResult, no_trail_message, prepare_mission
from .progress import NullProgress, Progress, SubProgress, begin_step, check_canceled
from .steps import RoadIn, local_no_fly, point_xy

Translate = Callable[[str], str]

#: A CAR_POSITION farther than this (m) from every drivable road of the depot's network is refused:
#: the car stands on a road or a yard next to one; farther is a wrong point or a wrong CRS.
CAR_MAX_OFF_ROAD_M = 500.0
#: A CAR_POSITION farther than this (m) from the roads gets a warning (the car starts from the road).
CAR_WARN_OFF_ROAD_M = 50.0
#: A field whose sprayable area the plan's swaths touch less than this share of is "added since the plan".
ADDED_SHARE = 0.01
#: A plan sub-area with more than this share of its trails outside today's FIELDS is "removed".
REMOVED_SHARE = 0.5
#: New swaths over ground sprayed already are warned about above this many m² (round joins graze it).
TWICE_WARN_M2 = 1.0
#: The ground left is cut by the completed swaths taken this much (m) narrower each side: a strip exactly
#: one swath wide between two completed trails (the trail of a sortie not flown) then keeps a trail of its
#: own (an offset loop needs a little more than one swath), whose swath overlaps the sprayed ground by
#: this much each side (counted in "sprayed twice").
SEAM_M = 0.02


# ---------------------------------------------------------------------------- the plan being resumed


@dataclass(frozen=True)
class PlanSortieIn:
    """One feature of the plan's UAV_PATHS (PLAN_UAV_PATHS): a sortie, its line in the input CRS."""

    fid: Any
    subarea_id: Any
    uav: Any
    end_s: Any
    spray_m: Any
    geometry: BaseGeometry | None


@dataclass(frozen=True)
class PlanTrailIn:
    """One feature of the plan's TRAILS (PLAN_TRAILS): a trail as flown, its line in the input CRS."""

    fid: Any
    trail_id: Any
    subarea_id: Any
    uav: Any
    length_m: Any
    geometry: BaseGeometry | None


@dataclass(frozen=True)
class PriorPlan:
    """The plan being resumed: its sorties and trails, and the names the messages give the layers."""

    sorties: tuple[PlanSortieIn, ...]
    trails: tuple[PlanTrailIn, ...]
    sorties_name: str = "PLAN_UAV_PATHS"
    trails_name: str = "PLAN_TRAILS"


@dataclass(frozen=True)
class _Sortie:
    subarea_id: int
    uav: int
    end_s: float
    landing: BaseGeometry  # a point, input CRS
    spray_m: float
    fid: Any


@dataclass(frozen=True)
class _Plan:
    sorties: dict[tuple[int, int], _Sortie]
    trails: dict[tuple[int, int], list[tuple[Any, BaseGeometry]]]  # (sub-area, UAV) -> (fid, line)
    max_subarea: int
    max_trail: int
    sorties_name: str
    trails_name: str

    @property
    def subareas(self) -> list[int]:
        return sorted({s for s, _ in self.sorties})

    def uavs_of(self, sid: int) -> list[int]:
        return sorted(u for s, u in self.sorties if s == sid)


def _whole(value: Any, layer: str, fid: Any, name: str) -> int:
    try:
        f = float(value)
    except (TypeError, ValueError):
        f = math.nan
    if not (math.isfinite(f) and f == int(f) and f >= 0):
        raise InputError.coded(
            "PLAN_ATTRIBUTE", "{layer} feature {fid}: {name} is {value!r}, not a whole number: give the layer "
            "planmission wrote, with its attributes as written.", layer=layer, fid=fid, name=name, value=value)
    return int(f)


def _number(value: Any, layer: str, fid: Any, name: str) -> float:
    try:
        f = float(value)
    except (TypeError, ValueError):
        f = math.nan
    if not math.isfinite(f):
        raise InputError.coded(
            "PLAN_NUMBER", "{layer} feature {fid}: {name} is {value!r}, not a number: give the layer planmission "
            "wrote, with its attributes as written.", layer=layer, fid=fid, name=name, value=value)
    return f


def read_plan(plan: PriorPlan) -> _Plan:
    """The plan's sorties and trails, checked to be one planmission run's.

    Raises
    ------
    InputError : an empty layer, a feature without geometry or with a wrong attribute, two sorties
        of one sub-area and UAV, a trail of no sortie, a sortie whose trails do not add up to its spray.
    """
    sn, tn = plan.sorties_name, plan.trails_name
    if not plan.sorties:
        raise InputError.coded("PLAN_EMPTY", "{layer} has no features: give the UAV_PATHS layer of the plan "
                               "being resumed (planmission's, or replanremaining's).", layer=sn)
    if not plan.trails:
        raise InputError.coded("PLAN_EMPTY_TRAILS", "{layer} has no features: give the TRAILS layer of the plan "
                               "being resumed (planmission's, or replanremaining's).", layer=tn)
    sorties: dict[tuple[int, int], _Sortie] = {}
    for s in plan.sorties:
        sid = _whole(s.subarea_id, sn, s.fid, "subarea_id")
        uav = _whole(s.uav, sn, s.fid, "uav")
        g = s.geometry
        if g is None or g.is_empty or g.geom_type != "LineString" or len(g.coords) < 2:
            raise InputError.coded("PLAN_GEOMETRY", "{layer} feature {fid} has no line: give the layer planmission "
                                   "wrote, as written.", layer=sn, fid=s.fid)
        key = (sid, uav)
        if key in sorties:
            raise InputError.coded(
                "PLAN_DUPLICATE", "{layer} has two sorties of sub-area {sid}, UAV {uav} (features {a} and {b}): "
                "give the UAV paths of one plan (layers of two plans merged must not repeat a sub-area).",
                layer=sn, sid=sid, uav=uav, a=sorties[key].fid, b=s.fid)
        last = shapely.Point(g.coords[-1])
        sorties[key] = _Sortie(sid, uav, _number(s.end_s, sn, s.fid, "end_s"), last,
                               _number(s.spray_m, sn, s.fid, "spray_m"), s.fid)
    trails: dict[tuple[int, int], list[tuple[Any, BaseGeometry]]] = {}
    lengths: dict[tuple[int, int], float] = {}
    max_trail = 0
    for t in plan.trails:
        key = (_whole(t.subarea_id, tn, t.fid, "subarea_id"), _whole(t.uav, tn, t.fid, "uav"))
        if t.trail_id is not None:
            max_trail = max(max_trail, _whole(t.trail_id, tn, t.fid, "trail_id"))
        g = t.geometry
        if g is None or g.is_empty or g.geom_type != "LineString" or len(g.coords) < 2:
            raise InputError.coded("PLAN_GEOMETRY", "{layer} feature {fid} has no line: give the layer planmission "
                                   "wrote, as written.", layer=tn, fid=t.fid)
        if key not in sorties:
            raise InputError.coded(
                "PLAN_TRAIL_ORPHAN", "{trails} feature {fid} belongs to sub-area {sid}, UAV {uav}, but {paths} has "
                "no such sortie: give the TRAILS and UAV_PATHS of the same plan.",
                trails=tn, fid=t.fid, sid=key[0], uav=key[1], paths=sn)
        trails.setdefault(key, []).append((t.fid, g))
        lengths[key] = lengths.get(key, 0.0) + _number(t.length_m, tn, t.fid, "length_m")
    for key, s in sorted(sorties.items()):
        got = lengths.get(key, 0.0)
        if abs(got - s.spray_m) > max(0.5, 1e-3 * s.spray_m):
            raise InputError.coded(
                "PLAN_MISMATCH", "Sortie {sid}:{uav} sprays {spray:,.1f} m by {paths} (feature {fid}) but its trails "
                "in {trails} add up to {got:,.1f} m: give the TRAILS and UAV_PATHS of the same plan.",
                sid=key[0], uav=key[1], spray=s.spray_m, paths=sn, fid=s.fid, trails=tn, got=got)
    max_sub = max(max(s for s, _ in sorties), max((s for s, _ in trails), default=0))
    return _Plan(sorties, trails, max_sub, max_trail, sn, tn)


# ---------------------------------------------------------------------------- COMPLETED


_TOKEN = re.compile(r"^(\d+)(?:-(\d+)|:(\d+))?$")


def parse_completed(text: str | None) -> tuple[tuple[int, ...], tuple[tuple[int, int], ...]]:
    """COMPLETED as (sub-areas done whole, (sub-area, UAV) sorties done), each sorted and once.

    Entries are separated by commas, semicolons or spaces: ``3`` (sub-area 3), ``1-3`` (sub-areas 1
    to 3), ``4:2`` (sub-area 4's sortie by UAV 2). Full-width digits and punctuation are read as such.

    Raises
    ------
    InputError : an entry that is none of these.
    """
    norm = unicodedata.normalize("NFKC", text or "")
    norm = re.sub(r"\s*([:\-])\s*", r"\1", norm.replace("、", ","))
    whole: set[int] = set()
    single: set[tuple[int, int]] = set()
    for token in (t for t in re.split(r"[,;\s]+", norm) if t):
        m = _TOKEN.match(token)
        if m is None or (m.group(2) is not None and int(m.group(2)) < int(m.group(1))):
            raise InputError.coded(
                "COMPLETED_SYNTAX", "COMPLETED: '{token}' is neither a sub-area id (3), a range of them (1-3) nor a "
                "sortie as sub-area:UAV (4:2). Write what was done as comma-separated entries, e.g. 1,2,3,4:1,4:2.",
                token=token)
        a = int(m.group(1))
        if m.group(3) is not None:
            single.add((a, int(m.group(3))))
        else:
            whole.update(range(a, int(m.group(2) or a) + 1))
    return tuple(sorted(whole)), tuple(sorted(single))


@dataclass(frozen=True)
class Completed:
    """What was done, checked against the plan."""

    subareas: tuple[int, ...]  # sub-areas done whole (COMPLETED's ids)
    sorties: tuple[tuple[int, int], ...]  # every completed sortie, those of the whole sub-areas included

    @property
    def single(self) -> tuple[tuple[int, int], ...]:
        """The sorties named one by one (of sub-areas not done whole)."""
        return tuple(k for k in self.sorties if k[0] not in set(self.subareas))


def _id_list(ids: Sequence[int], limit: int = 12) -> str:
    return ", ".join(str(i) for i in ids[:limit]) + (" …" if len(ids) > limit else "")


def resolve_completed(text: str | None, plan: _Plan) -> Completed:
    """COMPLETED's entries as the plan's sorties.

    Raises
    ------
    InputError : a malformed entry; a sub-area or a sortie the plan does not have.
    """
    whole, single = parse_completed(text)
    have = set(plan.subareas)
    for sid in whole:
        if sid not in have:
            raise InputError.coded(
                "COMPLETED_NO_SUBAREA", "COMPLETED names sub-area {sid}, but {paths} has no sortie of sub-area {sid} "
                "(its sub-areas are {have}): check the ids against the plan's SUBAREAS, or give the UAV paths of "
                "the plan being resumed.", sid=sid, paths=plan.sorties_name, have=_id_list(plan.subareas))
    for sid, uav in single:
        if (sid, uav) not in plan.sorties:
            if sid not in have:
                raise InputError.coded(
                    "COMPLETED_NO_SUBAREA", "COMPLETED names sub-area {sid}, but {paths} has no sortie of sub-area "
                    "{sid} (its sub-areas are {have}): check the ids against the plan's SUBAREAS, or give the UAV "
                    "paths of the plan being resumed.", sid=sid, paths=plan.sorties_name,
                    have=_id_list(plan.subareas))
            raise InputError.coded(
                "COMPLETED_NO_SORTIE", "COMPLETED names sortie {sid}:{uav}, but {paths} has no sortie of UAV {uav} in "
                "sub-area {sid} (its UAVs there are {uavs}): check the UAV number (sub-area:UAV).",
                sid=sid, uav=uav, paths=plan.sorties_name, uavs=_id_list(plan.uavs_of(sid)))
    keys = {k for k in plan.sorties if k[0] in set(whole)} | set(single)
    for key in sorted(keys):
        if key not in plan.trails:
            raise InputError.coded(
                "COMPLETED_NO_TRAILS", "Sortie {sid}:{uav} of {paths} has no trails in {trails}, so the ground it "
                "sprayed is unknown: give the TRAILS of the same plan.", sid=key[0], uav=key[1],
                paths=plan.sorties_name, trails=plan.trails_name)
    return Completed(whole, tuple(sorted(keys)))


# ---------------------------------------------------------------------------- the ground left


@dataclass(frozen=True)
class AddedField:
    fid: Any
    area_m2: float


@dataclass(frozen=True)
class Ground:
    """The farm of today split into what was done and what is left (local frame)."""

    farm: Farm  # today's farm with each field's sprayable area replaced by the ground left to plan
    done: BaseGeometry  # the ground sprayed: completed swaths and SPRAYED (not clipped to the fields)
    done_m2: float  # of today's sprayable area
    sprayed_m2: float  # of that, SPRAYED's part
    left_m2: float  # the ground left to plan
    sliver_m2: float  # left unsprayed: narrower than one swath or smaller than a swath square
    slivers: int
    added: tuple[AddedField, ...]
    removed_m2: float  # the plan's swaths outside today's FIELDS
    removed_subareas: tuple[int, ...]


def _lines_to_local(farm: Farm, lines: Sequence[BaseGeometry]) -> list[BaseGeometry]:
    """Lines in the input CRS to the local frame, in one transform."""
    if not lines:
        return []
    coll = farm.frame.to_local(shapely.GeometryCollection(list(lines)))
    return list(coll.geoms)


def _bands(lines: Sequence[BaseGeometry], half: float) -> BaseGeometry:
    """The swaths of ``lines``: buffered by ``half`` with round joins and caps, as the plan checker
    measures coverage (:func:`coverage_planner.core.trails.metrics.coverage_stats`)."""
    if not lines:
        return Polygon()
    return shapely.union_all(shapely.buffer(np.array(lines, dtype=object), half, quad_segs=16))


#: SWATH_WIDTH may differ from the plan's trail spacing by this share at most (the plan's trails are one
#: swath apart; the ground done is measured with SWATH_WIDTH, so another width would leave gaps or spray twice).
SWATH_TOLERANCE = 0.1
#: At least this many of the plan's trails with a neighbour give the plan's swath.
SWATH_MIN_TRAILS = 5


def plan_swath(farm: Farm, plan: _Plan) -> float | None:
    """The swath the plan was made with, read from its trails: along a trail (19 points from end to end)
    the nearest other trail beside it (the next offset loop, the next zigzag lane) is one swath away, less
    at the pulled corners and in narrow ends; a trail's median distance, and the 90th percentile of those
    over the plan (6.50 m for the sample farm's 6.5 m loops, 9.00 m for 9 m ones). None when fewer than
    :data:`SWATH_MIN_TRAILS` trails have a neighbour within 30 m."""
    lines = _lines_to_local(farm, [g for items in plan.trails.values() for _, g in items if g is not None])
    arr = np.array([g for g in lines if not g.is_empty and g.length > 0], dtype=object)
    if len(arr) < SWATH_MIN_TRAILS + 1:
        return None
    tree = shapely.STRtree(arr)
    at = np.linspace(0.05, 0.95, 19)
    per_trail: list[float] = []
    for k, g in enumerate(arr):
        cand = [int(c) for c in tree.query(g.buffer(30.0)) if int(c) != k]
        if not cand:
            continue
        pts = shapely.line_interpolate_point(g, at, normalized=True)
        d = np.min(shapely.distance(arr[cand][None, :], pts[:, None]), axis=1)
        d = d[d > 0.5]  # arcs of one loop meet at their ends
        if len(d):
            per_trail.append(float(np.median(d)))
    if len(per_trail) < SWATH_MIN_TRAILS:
        return None
    return float(np.percentile(per_trail, 90))


def check_swath(farm: Farm, plan: _Plan, swath_width: float) -> None:
    """SWATH_WIDTH must be the plan's: the ground done is the completed trails' swaths, measured with it."""
    got = plan_swath(farm, plan)
    if got is not None and abs(got - swath_width) > SWATH_TOLERANCE * swath_width:
        raise InputError.coded(
            "REPLAN_SWATH", "{trails}'s trails lie {got:.1f} m apart, but SWATH_WIDTH is {w:g} m: the ground sprayed "
            "is measured with SWATH_WIDTH, so the rest would leave strips unsprayed or spray some twice. Set "
            "SWATH_WIDTH to the plan's ({got:.1f} m, e.g. 6.5 for a DJI T16) and run again.",
            trails=plan.trails_name, got=got, w=swath_width)


def ground_left(farm: Farm, plan: _Plan, completed: Completed, sprayed: Sequence[BaseGeometry],
                swath_width: float, progress: Progress | None = None) -> Ground:
    """The ground done (completed swaths and SPRAYED) and the ground left, field by field.

    Pieces of the ground left narrower than one swath, or whose coverable part is smaller than one
    swath square, are left out (counted in ``slivers``). The ground left is cut by the completed
    swaths less :data:`SEAM_M` each side; the figures (done, left, slivers) are of the swaths as
    sprayed. ``sprayed`` is in the local frame.
    """
    w = swath_width
    half = w / 2.0
    keys = sorted(plan.trails)
    lines_in = [g for k in keys for _, g in plan.trails[k]]
    owner = [k for k in keys for _ in plan.trails[k]]
    local = _lines_to_local(farm, lines_in)
    check_canceled(progress)
    done_keys = set(completed.sorties)
    flown = np.array([g for g, k in zip(local, owner) if k in done_keys], dtype=object)
    sprayed_parts = [p for g in sprayed for p in polygon_parts(g)]
    # One polygon per flown trail (its swath, and the same 2 cm narrower) and per SPRAYED part, in the
    # same order, so that one tree finds both near a field: each field works on its neighbours only.
    done_polys = np.array(list(shapely.buffer(flown, half, quad_segs=16)) + sprayed_parts, dtype=object)
    cut_polys = np.array(list(shapely.buffer(flown, half - SEAM_M, quad_segs=16)) + sprayed_parts, dtype=object)
    done_tree = shapely.STRtree(done_polys)
    all_polys = shapely.buffer(np.array(local, dtype=object), half, quad_segs=16)  # the plan's ground
    all_tree = shapely.STRtree(all_polys)
    sprayed_u = shapely.union_all(sprayed_parts) if sprayed_parts else None
    check_canceled(progress)
    fields = []
    done_m2 = sprayed_m2 = left_m2 = sliver_m2 = 0.0
    slivers = 0
    added: list[AddedField] = []
    min_keep = w * w
    for fa in farm.fields:
        check_canceled(progress)
        spray = fa.sprayable
        if spray.is_empty:
            fields.append(fa)
            continue
        near = all_tree.query(spray, predicate="intersects")
        if not len(near) or shapely.union_all(all_polys[near]).intersection(spray).area < ADDED_SHARE * spray.area:
            added.append(AddedField(fa.fid, float(spray.area)))
        if sprayed_u is not None:
            sprayed_m2 += float(spray.intersection(sprayed_u).area)
        idx = done_tree.query(spray, predicate="intersects")
        if not len(idx):
            left_m2 += float(spray.area)
            fields.append(fa)
            continue
        done_f = shapely.union_all(done_polys[idx])
        done_m2 += float(spray.intersection(done_f).area)
        keep, drop = [], []
        for p in polygon_parts(spray.difference(shapely.union_all(cut_polys[idx]))):
            (keep if p.area >= min_keep and coverable(p, w).area >= min_keep else drop).append(p)
        if drop:
            dry = shapely.area(shapely.difference(np.array(drop, dtype=object), done_f))
            sliver_m2 += float(dry.sum())
            slivers += int(np.count_nonzero(dry >= 1.0))
        left = as_multipolygon(MultiPolygon(keep)) if keep else MultiPolygon()
        left_m2 += float(left.difference(done_f).area) if keep else 0.0
        fields.append(replace(fa, sprayable=left))
    # The plan's ground no longer in FIELDS: a field removed (or redrawn smaller) since the plan.
    outlines = shapely.union_all([fa.outline for fa in farm.fields])
    shapely.prepare(outlines)
    per_sub: dict[int, list[float]] = {}
    outside = []
    for i, (g, (sid, _)) in enumerate(zip(local, owner)):
        out = 0.0
        if not outlines.contains(g):
            out = float(g.difference(outlines).length)
            outside.append(i)
        acc = per_sub.setdefault(sid, [0.0, 0.0])
        acc[0] += out
        acc[1] += float(g.length)
    removed_m2 = float(shapely.union_all(all_polys[outside]).difference(outlines).area) if outside else 0.0
    removed = tuple(sorted(s for s, (o, n) in per_sub.items() if n > 0 and o > REMOVED_SHARE * n))
    done = shapely.union_all(done_polys) if len(done_polys) else Polygon()
    return Ground(replace(farm, fields=tuple(fields)), done, done_m2, sprayed_m2, left_m2, sliver_m2, slivers,
                  tuple(added), removed_m2 if removed_m2 > w * w else 0.0, removed)


# ---------------------------------------------------------------------------- where the car starts


@dataclass(frozen=True)
class CarStart:
    point: Point  # the road node the car starts from (local frame)
    source: str  # "CAR_POSITION" | "landing" | "depot"
    sortie: tuple[int, int] | None = None  # the last completed sortie, for "landing"
    snap_m: float = 0.0


def car_start(prep, plan: _Plan, completed: Completed, car_position: BaseGeometry | None, warnings: list[str],
              progress: Progress) -> CarStart:
    """Where the car starts: CAR_POSITION, else the landing stop of the last completed sortie (the
    largest end_s), else the depot; on the depot's piece of the road network.

    Raises
    ------
    InputError : CAR_POSITION with no finite coordinates, or farther than :data:`CAR_MAX_OFF_ROAD_M`
        from the depot's roads.
    RoadError : CAR_POSITION is on a piece of the road network that the depot's does not join.
    """
    graph, farm = prep.graph, prep.farm
    dnode, _ = graph.snap([prep.depot])
    comp = int(graph.component[int(dnode[0])])
    if car_position is None or car_position.is_empty:
        if not completed.sorties:
            progress.info(coded("REPLAN_NOTHING_DONE", "Nothing completed: the car starts from the depot."))
            return CarStart(prep.depot, "depot")
        last = max(completed.sorties, key=lambda k: (plan.sorties[k].end_s, k))
        xy = point_xy(farm.frame.to_local(plan.sorties[last].landing))
        nodes, dist = graph.snap([xy], component=comp)
        return CarStart(graph.point(int(nodes[0])), "landing", last, float(dist[0]))
    loc = farm.frame.to_local(car_position)
    xy = point_xy(loc)
    if not all(math.isfinite(v) for v in xy):
        raise InputError.coded(
            "CAR_POSITION_CRS", "CAR_POSITION cannot be placed in the FIELDS CRS (its coordinates do not transform): "
            "check the CAR_POSITION layer's CRS (Layer Properties > Source), or leave CAR_POSITION empty (the car "
            "then starts at the landing stop of the last completed sortie).")
    nodes, dist = graph.snap([xy], component=comp)
    d = float(dist[0])
    if d > CAR_MAX_OFF_ROAD_M:
        _, d_any = graph.snap([xy])
        if float(d_any[0]) <= CAR_MAX_OFF_ROAD_M:
            raise RoadError.coded(
                "CAR_POSITION_PIECE", "CAR_POSITION is on a piece of the road network that is not connected to the "
                "depot's ({d:,.0f} m from the nearest road the car can drive from the depot): join the pieces in "
                "ROADS, or move CAR_POSITION onto the road where the car stands.", d=d)
        raise InputError.coded(
            "CAR_POSITION_OFF_ROAD", "CAR_POSITION is {km:,.1f} km from the nearest drivable road of ROADS: put the "
            "point where the car stands, on the farm's roads (or check its layer's CRS), or leave CAR_POSITION "
            "empty (the car then starts at the landing stop of the last completed sortie).", km=d / 1000.0)
    if d > CAR_WARN_OFF_ROAD_M:
        warnings.append(coded("REPLAN_CAR_OFF_ROAD", "CAR_POSITION is {d:,.0f} m from the nearest drivable road; the "
                              "car starts from that road. Move the point onto the road where the car stands if that is "
                              "wrong.", d=d))
    return CarStart(graph.point(int(nodes[0])), "CAR_POSITION", None, d)


# ---------------------------------------------------------------------------- the replan


@dataclass(frozen=True)
class ReplanResult:
    """The remainder's plan (a checked :class:`MissionResult` of the ground left) and what was done."""

    mission: MissionResult
    completed: Completed
    ground: Ground
    start: CarStart
    twice_m2: float  # new swaths over ground sprayed already
    plan_subareas: int  # sub-areas and sorties of the plan resumed
    plan_sorties: int
    subarea_offset: int  # new sub-area ids are this plus 1, 2, ...
    trail_offset: int
    timings: dict = field(default_factory=dict, compare=False)

    @property
    def warnings(self) -> tuple[str, ...]:
        return self.mission.warnings


def _renumber(part: PartitionResult, sub_offset: int, trail_offset: int) -> PartitionResult:
    """The partition with sub-area ids after ``sub_offset`` and trail ids after ``trail_offset``."""
    subareas: list[SubArea] = []
    sorties = []
    for sa, ss in zip(part.subareas, part.sorties):
        sid = sa.subarea_id + sub_offset
        subareas.append(replace(sa, subarea_id=sid,
                                trails=tuple(replace(t, trail_id=t.trail_id + trail_offset) for t in sa.trails)))
        sorties.append(tuple(replace(s, subarea_id=sid, visits=tuple(
            replace(v, trail_id=v.trail_id + trail_offset) for v in s.visits)) for s in ss))
    warnings = tuple(_renumber_text(w, sub_offset) for w in part.warnings)
    return replace(part, subareas=tuple(subareas), sorties=tuple(sorties), warnings=warnings)


def _renumber_text(text: str, offset: int) -> str:
    """A partition warning ("sub-area 3: ...") with the sub-area's new id."""
    m = re.match(r"sub-area (\d+):", text)
    return f"sub-area {int(m.group(1)) + offset}:{text[m.end():]}" if m else text


_SPAN = {key: (start, end) for key, start, end in MISSION_STEPS}


def nothing_left_error(ground: Ground, farm_m2: float) -> InputError:
    return InputError.coded(
        "NOTHING_LEFT", "Nothing is left to spray: COMPLETED and SPRAYED cover the fields ({done:,.0f} m² of "
        "{total:,.0f} m² sprayed; {sliver:,.0f} m² in pieces narrower than one swath left as they are). The "
        "mission is finished, so no plan was written. If ground is still to spray, check COMPLETED (a sub-area "
        "named that was not finished) and SPRAYED (a polygon wider than the ground sprayed).",
        done=ground.done_m2, total=farm_m2, sliver=ground.sliver_m2)


def replan_mission(
    fields: Sequence[FeatureIn],
    obstacles: Sequence[FeatureIn],
    roads: Sequence[RoadIn],
    depot: BaseGeometry | None,
    *,
    plan: PriorPlan,
    completed: str | None = None,
    sprayed: Sequence[FeatureIn] = (),
    car_position: BaseGeometry | None = None,
    crs: str,
    settings: MissionSettings | None = None,
    progress: Progress | None = None,
    no_fly: Sequence[FeatureIn] = (),
    execution: Execution | None = None,
) -> ReplanResult:
    """The rest of a mission: what ``plan`` left undone after ``completed`` and ``sprayed``.

    The inputs are :func:`~coverage_planner.core.pipeline.plan_mission`'s (FIELDS as they are now,
    the fleet as it is now) plus the plan resumed, COMPLETED (see :func:`parse_completed`), the
    SPRAYED polygons and CAR_POSITION, all in ``crs``. DEPOT is where the car ends.

    Raises
    ------
    InputError : bad COMPLETED or plan layers, CAR_POSITION off the roads, nothing left to spray.
    PlanningError : as plan_mission (fleet, roads, infeasible).
    PlanCheckError : the remainder fails a check (it is never returned).
    """
    from .checker import check_plan
    from .fanout import plan_subareas
    from .partition import partition_farm
    from .steps import plan_car

    settings = settings or MissionSettings()
    progress = progress or NullProgress()
    timings: dict[str, float] = {}
    t_all = t = time.perf_counter()

    # 0. the plan and COMPLETED first (cheap, and their errors need no farm), then the farm of today
    begin_step(progress, "prepare")
    prior = read_plan(plan)
    done = resolve_completed(completed, prior)
    prep = prepare_mission(fields, obstacles, roads, depot, crs=crs, settings=settings, progress=progress,
                           no_fly=no_fly)
    settings = prep.settings
    fleet = settings.fleet
    warnings = list(prep.warnings)
    sprayed_local = local_no_fly(sprayed, prep.farm.frame, "SPRAYED") if sprayed else []
    if not done.sorties and not sprayed_local:
        progress.info(coded("REPLAN_ALL_LEFT", "Neither COMPLETED nor SPRAYED says anything was done: the whole farm "
                            "is planned, from where the car stands."))
    check_swath(prep.farm, prior, fleet.swath_width)
    ground = ground_left(prep.farm, prior, done, sprayed_local, fleet.swath_width, progress)
    if ground.left_m2 <= 0:
        raise nothing_left_error(ground, prep.farm.area)
    if ground.slivers:
        warnings.append(coded(
            "REPLAN_SLIVERS", "{n} piece(s) of unsprayed ground ({m2:,.0f} m² in all), narrower than one {w:g} m swath "
            "or smaller than one swath square, along the ground sprayed already and the field edges: left unsprayed "
            "(a swath there would spray the sprayed ground again or outside the field); spray them by hand if they "
            "matter.", n=ground.slivers, m2=ground.sliver_m2, w=fleet.swath_width))
    if ground.added:
        added = joined(", ", [coded("FEATURE_AREA", "{label} ({area:,.0f} m²)", label=feature_label("FIELDS", a.fid),
                                    area=a.area_m2) for a in ground.added[:10]])
        if len(ground.added) > 10:
            added = coded("AND_MORE", "{names} and more", names=added)
        warnings.append(coded("REPLAN_ADDED", "Fields the plan did not cover (added since the plan) are planned "
                              "whole: {fields}.", fields=added))
    if ground.removed_subareas:
        warnings.append(coded("REPLAN_REMOVED", "Sub-area(s) {ids} of the plan lie mostly outside FIELDS (removed "
                              "since the plan?): their ground outside FIELDS is not planned.",
                              ids=_id_list(ground.removed_subareas)))
    start = car_start(prep, prior, done, car_position, warnings, progress)
    farm = ground.farm
    timings["prepare_s"] = time.perf_counter() - t

    # 1. the ground left, partitioned as a fresh plan partitions (ids after the plan's)
    t = time.perf_counter()
    begin_step(progress, "partition")
    part = partition_farm(
        [(fa.fid, fa.sprayable) for fa in farm.fields if not fa.sprayable.is_empty],
        fleet, stop_candidates=prep.candidates, seed=settings.seed,
        population=settings.partition_population, iterations=settings.partition_iterations,
        progress=SubProgress(progress, *_SPAN["partition"]),
    )
    if not any(sa.trails for sa in part.subareas):
        raise InputError.of(no_trail_message(farm, fleet))
    part = _renumber(part, prior.max_subarea, prior.max_trail)
    timings["partition_s"] = time.perf_counter() - t
    progress.info(coded("REPLAN_PARTITION", "Partition of the ground left: {n} sub-areas ({first}–{last}) in "
                        "{s:.1f} s.", n=part.n_final, first=part.subareas[0].subarea_id,
                        last=part.subareas[-1].subarea_id,
                        s=timings["partition_s"]))

    # 2. the sorties of each sub-area
    t = time.perf_counter()
    begin_step(progress, "uavs")
    uav = plan_subareas(
        [(sa.subarea_id, sa.trails, stop) for sa, stop in zip(part.subareas, part.stops)], settings,
        execution or Execution(workers=1), SubProgress(progress, *_SPAN["uavs"]))
    timings["uav_s"] = time.perf_counter() - t

    # 3. the car: from where it stands, through the sub-areas, to the depot
    t = time.perf_counter()
    begin_step(progress, "car")
    witnesses = {sa.subarea_id: stop for sa, stop in zip(part.subareas, part.stops)}
    car = plan_car(prep.graph, {sid: u.plan for sid, u in uav.items()}, start.point, settings, witnesses=witnesses,
                   area_m2=farm.area, progress=SubProgress(progress, *_SPAN["car"]), end=prep.depot)
    timings["car_s"] = time.perf_counter() - t

    # 4. the checker, on the ground left; the new swaths over the ground sprayed, measured
    t = time.perf_counter()
    begin_step(progress, "check")
    trails = [tr for sa in part.subareas for tr in sa.trails]
    chk = check_plan(sprayable=farm.sprayable, trails=trails, plans=car.plans, timeline=car.timeline,
                     graph=prep.graph, fleet=fleet)
    twice = float(_bands([LineString(tr.coords) for tr in trails], fleet.swath_width / 2.0)
                  .intersection(ground.done).area) if not ground.done.is_empty else 0.0
    timings["check_s"] = time.perf_counter() - t
    timings["total_s"] = time.perf_counter() - t_all
    if not chk.ok:
        raise PlanCheckError.coded("REPLAN_CHECK_FAILED", "The plan checker rejected the plan of the ground left, so "
                                   "nothing was written: {problems}", problems=joined("; ", chk.failures()))
    if twice > TWICE_WARN_M2:
        warnings.append(coded("REPLAN_TWICE", "{m2:,.0f} m² is sprayed twice: the new swaths reach over ground "
                              "COMPLETED or SPRAYED already (where the ground left meets it).", m2=twice))
    progress.set_fraction(1.0)
    mission = MissionResult(
        farm=farm, graph=prep.graph, partition=part, plans=car.plans, ga_plans={s: u.ga for s, u in uav.items()},
        refine={s: u.refine for s, u in uav.items()}, stops=car.stops, tour=car.tour, timeline=car.timeline,
        check=chk, settings=settings, depot=start.point, warnings=tuple(warnings) + tuple(part.warnings),
        timings=timings)
    return ReplanResult(mission, done, ground, start, twice, len(prior.subareas), len(prior.sorties),
                        prior.max_subarea, prior.max_trail, timings)


# ---------------------------------------------------------------------------- the report


def replan_summary(rep: ReplanResult) -> dict[str, Any]:
    """The figures the log and the algorithm's outputs give besides :func:`mission_summary`'s."""
    g = rep.ground
    return {
        "DONE_AREA_M2": round(g.done_m2, 1),
        "LEFT_AREA_M2": round(g.left_m2, 1),
        "SLIVER_AREA_M2": round(g.sliver_m2, 1),
        "TWICE_AREA_M2": round(rep.twice_m2, 1),
        "ADDED_FIELDS": len(g.added),
    }


def _ha(m2: float) -> str:
    return f"{m2:,.0f} m² ({m2 / 10000:,.2f} ha)"


def replan_table(rep: ReplanResult, head: tuple[str, ...], *, tr: Translate = lambda s: s):
    """The report's table of what was done and what is left (key ``replan``), with the summary's ``head``."""
    from .report import ReportTable

    g = rep.ground
    res = rep.mission
    total = g.done_m2 + g.left_m2 + g.sliver_m2
    ids = [sa.subarea_id for sa in res.partition.subareas]
    if rep.start.source == "CAR_POSITION":
        start = tr("CAR_POSITION ({} m from the road)").format(f"{rep.start.snap_m:,.0f}")
    elif rep.start.source == "landing":
        start = tr("the landing stop of sortie {}, the last completed").format(
            f"{rep.start.sortie[0]}:{rep.start.sortie[1]}")
    else:
        start = tr("the depot (nothing completed)")
    none = tr("none")
    rows = (
        (tr("plan resumed"), tr("{} sub-areas, {} sorties").format(rep.plan_subareas, rep.plan_sorties)),
        (tr("done: sub-areas whole"), _id_list(rep.completed.subareas, 40) or none),
        (tr("done: single sorties"), ", ".join(f"{s}:{u}" for s, u in rep.completed.single) or none),
        (tr("ground sprayed (in today's fields)"),
         _ha(g.done_m2) + (f" = {g.done_m2 / total:.1%}" if total > 0 else "")),
        (tr("of it in SPRAYED"), _ha(g.sprayed_m2)),
        (tr("ground left, planned here"), _ha(g.left_m2)),
        (tr("left unsprayed: narrower than one swath"), tr("{} pieces, {}").format(g.slivers, _ha(g.sliver_m2))),
        (tr("sprayed twice: new swaths over sprayed ground"), f"{rep.twice_m2:,.1f} m²"),
        (tr("fields added since the plan"),
         ", ".join(f"{a.fid} ({a.area_m2:,.0f} m²)" for a in g.added[:20]) or none),
        (tr("plan's ground no longer in the fields"),
         _ha(g.removed_m2) + (tr(" (sub-areas {})").format(_id_list(g.removed_subareas)) if g.removed_subareas
                              else "")),
        (tr("the car starts at"), start),
        (tr("new sub-areas"), f"{ids[0]}–{ids[-1]}" if len(ids) > 1 else str(ids[0])),
        (tr("mission time of the remainder"), f"{res.timeline.mission_s / 3600:.2f} h "
                                              f"({res.timeline.mission_s / 60:,.0f} min)"),
    )
    return ReportTable("replan", tr("Resumed mission: done and left"), head, rows,
                       tr("Times (M) run from the restart: the car leaves where it stands at 0 min. Sub-area and "
                          "trail ids continue after the plan's."))


def replan_tables(rep: ReplanResult, *, inputs: dict[str, str] | None = None, tr: Translate = lambda s: s):
    """Every table of the remainder's report: the mission's (:func:`report.report_tables`), the
    ``replan`` table after the summary, the car's first leg from where it stands."""
    from .report import ReportTable, report_tables

    tables = report_tables(rep.mission, inputs=inputs, tr=tr)
    out: list[ReportTable] = []
    for t in tables:
        if t.key == "car" and t.rows:
            first = (t.rows[0][0], tr("car position"), *t.rows[0][2:])
            t = replace(t, rows=(first, *t.rows[1:]))
        out.append(t)
        if t.key == "summary":
            out.append(replan_table(rep, t.head, tr=tr))
    return out


__all__ = [
    "CAR_MAX_OFF_ROAD_M", "AddedField", "CarStart", "Completed", "Ground", "PlanSortieIn", "PlanTrailIn",
    "PriorPlan", "ReplanResult", "car_start", "ground_left", "parse_completed", "read_plan", "replan_mission",
    "replan_summary", "replan_table", "replan_tables", "resolve_completed",
]
