"""Many farms in one run (issue 12, FARM_FIELD): one mission per farm, each with its own
partition, car and depot, planned on the workers of :class:`parallel.Execution`.

A farm planned here is exactly the farm planned alone with the same inputs and SEED: its
fields, the obstacles that touch them, its roads (all of ROADS, or those carrying its farm
value and those carrying none) and its depot. A farm that cannot be planned is a result
(:class:`FarmPlan` with its error), named in every output; the others still plan.
"""

from __future__ import annotations

import html
import math
import re
from dataclasses import dataclass, replace
from enum import Enum
from typing import Any, Callable, Sequence

import shapely
from shapely.geometry.base import BaseGeometry

from . import outputs
from .errors import Canceled, InputError, PlanningError, Text, coded, localize
from .fanout import Recorder, TaskLog
from .geometry import polygon_parts
from .model import MissionSettings
from .outputs import GeometryKind, Layer, Row
from .parallel import WORKER_LOST, Execution, Outcome, WorkerLost
from .pipeline import FeatureIn, MissionResult, mission_rows, mission_summary, plan_mission
from .progress import Progress, SubProgress, check_canceled
from .report import ReportTable
from .steps import RoadIn

FarmFeatureIn = tuple[Any, BaseGeometry | None, Any]  # (feature id, geometry, farm value)
FarmRoadIn = tuple[BaseGeometry | None, Any, Any]  # (line, highway class, farm value or None)
FarmDepotIn = tuple[BaseGeometry | None, Any]  # (point, farm value or None)


class FarmStatus(Enum):
    PLANNED = "planned"
    FAILED = "failed"


#: The FARMS layer: one feature per farm (the union of its fields), planned or failed, and why.
FARMS = Layer(GeometryKind.MULTIPOLYGON, (
    ("farm_id", str), ("status", str), ("message", str), ("n_fields", int), ("subareas", int), ("sorties", int),
    ("mission_s", float), ("coverage", float), ("car_m", float), ("planning_s", float)))


def with_farm_id(layer: Layer) -> Layer:
    """A mission layer with ``farm_id`` (text) as its first field."""
    return Layer(layer.geometry, (("farm_id", str), *layer.fields))


@dataclass(frozen=True)
class FarmTask:
    """One farm's mission inputs, in the input CRS (picklable: a worker plans it)."""

    farm_id: str
    fields: tuple[FeatureIn, ...]
    obstacles: tuple[FeatureIn, ...]
    roads: tuple[RoadIn, ...]
    depot: BaseGeometry | None
    crs: str
    settings: MissionSettings
    no_fly: tuple[FeatureIn, ...] = ()  # the whole NO_FLY layer: legs are flown round it outside the fields too

    @property
    def area(self) -> float:
        """Field area in the input CRS's units (only to send the largest farms first)."""
        return float(sum(g.area for _, g in self.fields if g is not None))


@dataclass(frozen=True)
class FarmPlan:
    """A farm's checked mission, or the error that stopped it (never both)."""

    task: FarmTask
    result: MissionResult | None
    error: str = ""
    log: TaskLog = TaskLog()

    @property
    def status(self) -> FarmStatus:
        return FarmStatus.PLANNED if self.result is not None else FarmStatus.FAILED


def farm_key(value: Any) -> str | None:
    """A farm attribute value as the farm's id (text; None for an empty value). 3.0 and 3 are farm 3."""
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return None
    if isinstance(value, float) and value.is_integer():
        value = int(value)
    text = str(value).strip()
    return text or None


def split_farms(fields: Sequence[FarmFeatureIn], obstacles: Sequence[FeatureIn], roads: Sequence[FarmRoadIn],
                depots: Sequence[FarmDepotIn], *, farm_field: str, crs: str, settings: MissionSettings,
                roads_by_farm: bool, depots_by_farm: bool, no_fly: Sequence[FeatureIn] = ()) -> list[FarmTask]:
    """The farms of FIELDS, in the order of their ids (numbers numerically, then text).

    Parameters
    ----------
    fields : (fid, polygon, farm value); every field needs a farm value.
    roads : (line, highway, farm value); with ``roads_by_farm`` a farm gets the roads of its
        value and those with none (shared roads), else every road.
    depots : (point, farm value); with ``depots_by_farm`` a farm's depot is the point with its
        value (none: the road nearest the farm), else the DEPOT point nearest the farm's fields.
    no_fly : NO_FLY, given whole to every farm (a farm's legs and car stops reach beyond its fields).

    Raises
    ------
    InputError : fields without a farm value (named), or a farm value on two DEPOT points.
    """
    groups: dict[str, list[FeatureIn]] = {}
    blank = []
    for fid, geom, value in fields:
        key = farm_key(value)
        if key is None:
            blank.append(fid)
            continue
        groups.setdefault(key, []).append((fid, geom))
    if blank:
        shown = ", ".join(str(f) for f in blank[:10]) + (" ..." if len(blank) > 10 else "")
        raise InputError.coded("FARM_BLANK", "FIELDS features {shown} have no {field} value ({n} of {total}): give "
                               "every field its farm in {field}, or leave FARM_FIELD empty to plan one farm.",
                               shown=shown, field=farm_field, n=len(blank), total=len(fields))
    depot_of: dict[str, BaseGeometry] = {}
    if depots_by_farm:
        for geom, value in depots:
            key = farm_key(value)
            if key is None or geom is None:
                continue
            if key in depot_of:
                raise InputError.coded("FARM_TWO_DEPOTS", "DEPOT has two points with {field} = {key}: keep one depot "
                                       "per farm.", field=farm_field, key=key)
            depot_of[key] = geom
    points = [g for g, _ in depots if g is not None and not g.is_empty]
    tasks = []
    for key in sorted(groups, key=_id_order):
        feats = groups[key]
        geoms = [g for _, g in feats if g is not None and not g.is_empty]
        hull = shapely.union_all(geoms).envelope if geoms else None
        obs = tuple((fid, g) for fid, g in obstacles
                    if g is not None and hull is not None and g.intersects(hull))
        if roads_by_farm:
            rds = tuple((g, hw) for g, hw, v in roads if farm_key(v) in (None, key))
        else:
            rds = tuple((g, hw) for g, hw, _ in roads)
        if depots_by_farm:
            depot = depot_of.get(key)
        elif points and hull is not None:
            c = hull.centroid
            depot = min(points, key=lambda p: p.distance(c))
        else:
            depot = None
        tasks.append(FarmTask(key, tuple(feats), obs, rds, depot, crs, settings, tuple(no_fly)))
    return tasks


def _id_order(key: str) -> tuple[int, float, str]:
    try:
        return (0, float(key), key)
    except ValueError:
        return (1, 0.0, key)


def plan_farm_task(task: FarmTask) -> tuple[MissionResult, TaskLog]:
    """One farm's mission in a worker (top-level: workers import it by name); its sub-areas in turn."""
    rec = Recorder()
    res = plan_mission(task.fields, task.obstacles, task.roads, task.depot, crs=task.crs, settings=task.settings,
                       progress=rec, no_fly=task.no_fly, execution=Execution(workers=1))
    return res, rec.log()


def plan_farms(tasks: Sequence[FarmTask], execution: Execution, progress: Progress) -> list[FarmPlan]:
    """Every farm's mission: farms on the workers (each farm's sub-areas in turn), or, for one farm
    or one worker, farm after farm with the sub-areas on the workers. A failed farm is a result.

    Raises
    ------
    Canceled : the user cancelled (no farm's plan is returned).
    """
    if len(tasks) == 1 or execution.in_process:
        plans = []
        for k, t in enumerate(tasks):
            check_canceled(progress)
            rec = _Forward(progress)
            sub = SubProgress(rec, k / len(tasks), (k + 1) / len(tasks))
            try:
                res = plan_mission(t.fields, t.obstacles, t.roads, t.depot, crs=t.crs, settings=t.settings,
                                   progress=sub, no_fly=t.no_fly, execution=execution)
                plans.append(FarmPlan(t, res, log=rec.log()))
            except Canceled:
                raise
            except PlanningError as e:
                plans.append(FarmPlan(t, None, e.text, rec.log()))
            progress.info(_farm_done(t.farm_id, plans[-1].status, k + 1, len(tasks)))
        return plans
    order = sorted(range(len(tasks)), key=lambda k: -tasks[k].area)
    count = [0]

    def done(j: int, o: Outcome) -> None:
        count[0] += 1
        state = FarmStatus.FAILED if o.error is not None else FarmStatus.PLANNED
        progress.info(_farm_done(tasks[order[j]].farm_id, state, count[0], len(tasks)))

    sent = execution.run(plan_farm_task, [tasks[k] for k in order], progress=progress, on_done=done)
    plans: list[FarmPlan | None] = [None] * len(tasks)
    for j, o in enumerate(sent):
        t = tasks[order[j]]
        if isinstance(o.error, WorkerLost):
            plans[order[j]] = FarmPlan(t, None, WORKER_LOST)
        elif o.error is not None:
            plans[order[j]] = FarmPlan(t, None, o.error.text)
        else:
            res, log = o.result
            plans[order[j]] = FarmPlan(t, res, log=log)
    return [p for p in plans if p is not None]


class _Forward(Recorder):
    """Passes fractions and cancel to the caller's Progress, keeps the farm's messages for its log."""

    def __init__(self, parent: Progress) -> None:
        super().__init__()
        self.parent = parent

    def set_fraction(self, fraction: float) -> None:
        self.parent.set_fraction(fraction)

    def canceled(self) -> bool:
        return self.parent.canceled()


def season_rows(plans: Sequence[FarmPlan]) -> dict[str, list[Row]]:
    """The mission layers of every planned farm, each row with its ``farm_id`` (farm order)."""
    out: dict[str, list[Row]] = {name: [] for name in outputs.MISSION_LAYERS}
    for p in plans:
        if p.result is None:
            continue
        for name, rows in mission_rows(p.result).items():
            out[name].extend(replace(r, attributes={"farm_id": p.task.farm_id, **r.attributes}) for r in rows)
    return out


def farm_rows(plans: Sequence[FarmPlan]) -> list[Row]:
    """The FARMS layer: each farm's fields (input CRS) with its status, figures or error."""
    rows = []
    for p in plans:
        # the fields as drawn, repaired as the plan repairs them (a bow-tie would stop the union)
        geoms = [g if g.is_valid else shapely.make_valid(g) for _, g in p.task.fields
                 if g is not None and not g.is_empty]
        # make_valid may leave lines of a collapsed ring: keep the polygon parts
        geom = shapely.MultiPolygon(polygon_parts(shapely.union_all(geoms))) if geoms else shapely.MultiPolygon()
        a: dict[str, Any] = {"farm_id": p.task.farm_id, "status": p.status.value, "message": p.error,
                             "n_fields": len(p.task.fields)}
        if p.result is not None:
            s = mission_summary(p.result)
            a.update(subareas=s["SUBAREA_COUNT"], sorties=s["SORTIE_COUNT"], mission_s=s["MISSION_TIME_S"],
                     coverage=s["COVERAGE"], car_m=s["CAR_DISTANCE_M"], planning_s=s["PLANNING_TIME_S"])
        rows.append(Row(geom, a))
    return rows


def season_summary(plans: Sequence[FarmPlan]) -> dict[str, Any]:
    """The algorithm's figures for a batch: farm counts and which farms are missing."""
    ok = [p for p in plans if p.result is not None]
    failed = [p.task.farm_id for p in plans if p.result is None]
    return {
        "FARM_COUNT": len(plans),
        "FARMS_PLANNED": len(ok),
        "FARMS_FAILED": ", ".join(failed),
        "SUBAREA_COUNT": sum(len(p.result.partition.subareas) for p in ok),
        "SORTIE_COUNT": sum(len(s.sorties) for p in ok for s in p.result.plans.values()),
        "PLANNING_TIME_S": round(sum(p.result.timings.get("total_s", 0.0) for p in ok), 2),
    }


def _farm_done(farm_id: str, status: FarmStatus, k: int, n: int) -> Text:
    if status is FarmStatus.PLANNED:
        return coded("FARM_PLANNED", "farm {farm}: planned ({k} of {n}).", farm=farm_id, k=k, n=n)
    return coded("FARM_FAILED", "farm {farm}: failed ({k} of {n}).", farm=farm_id, k=k, n=n)


def season_report(plans: Sequence[FarmPlan], *, farm_field: str, documents: Sequence[str],
                  tr: Callable[[str], str] = lambda s: s, lang: str = "en") -> str:
    """One HTML file: a summary table of every farm (failed ones with their reason first), then a
    section per planned farm: the body of its mission report ``documents[i]``
    (:func:`report.mission_report`, whose style the whole file takes). Text through ``tr``, the
    floor's translator."""
    head = [tr("farm"), tr("status"), tr("fields"), tr("sub-areas"), tr("sorties"), tr("mission h"), tr("coverage"),
            tr("car km"), tr("planned in s"), tr("why not planned")]
    rows = []
    for p in sorted(plans, key=lambda q: q.status is FarmStatus.PLANNED):
        if p.result is None:
            rows.append([html.escape(p.task.farm_id), f"<b>{html.escape(tr('FAILED'))}</b>", len(p.task.fields), "",
                         "", "", "", "", "", html.escape(str(localize(p.error, tr)))])
            continue
        s = mission_summary(p.result)
        rows.append([html.escape(p.task.farm_id), html.escape(tr("planned")), len(p.task.fields), s["SUBAREA_COUNT"],
                     s["SORTIE_COUNT"], f"{s['MISSION_TIME_S'] / 3600:.2f}", f"{s['COVERAGE']:.4f}",
                     f"{s['CAR_DISTANCE_M'] / 1000:,.2f}", f"{s['PLANNING_TIME_S']:.1f}", ""])
    th = "".join(f"<th>{html.escape(h)}</th>" for h in head)
    body = "".join("<tr>" + "".join(f"<td>{c}</td>" for c in r) + "</tr>" for r in rows)
    failed = [p.task.farm_id for p in plans if p.result is None]
    title = tr("Spraying plans: {} farms").format(len(plans))
    parts = [f"<h1>{html.escape(title)} ({html.escape(farm_field)})</h1>",
             f'<p class="{"bad" if failed else "ok"}"><b>'
             + html.escape(tr("{} farm(s) not planned: {}").format(len(failed), ", ".join(failed)) if failed
                           else tr("every farm planned")) + "</b></p>",
             f'<table class="summary"><thead><tr>{th}</tr></thead><tbody>{body}</tbody></table>']
    planned = [p for p in plans if p.result is not None]
    for p, doc in zip(planned, documents):
        parts.append(f'<section id="farm-{html.escape(p.task.farm_id)}" style="page-break-before:always">'
                     f"{_between(doc, '<body>', '</body>')}</section>")
    style = _between(documents[0], "<style>", "</style>") if documents else ""
    return (f'<!DOCTYPE html><html lang="{html.escape(lang)}"><head><meta charset="utf-8"><title>'
            f"{html.escape(title)}</title><style>{style}</style></head><body>{''.join(parts)}</body></html>")


#: Names Windows keeps for devices: never a folder name, whatever the extension.
_RESERVED = {"CON", "PRN", "AUX", "NUL", *(f"COM{i}" for i in range(1, 10)), *(f"LPT{i}" for i in range(1, 10))}


def farm_folders(farm_ids: Sequence[str]) -> dict[str, str]:
    """A sub-folder name for each farm (EXPORT_FOLDER with FARM_FIELD): the farm's value with the
    characters no file system takes (``<>:"/\\|?*``, control characters; trailing dots and spaces)
    made ``_``, ``farm_`` before a name Windows reserves or an empty one, and ``_2``, ``_3``, ... after
    a name an earlier farm took, letter case ignored (Windows and macOS ignore it). Farm order decides."""
    out: dict[str, str] = {}
    taken: set[str] = set()
    for fid in farm_ids:
        name = re.sub(r'[<>:"/\\|?*\x00-\x1f]', "_", str(fid)).strip().rstrip(". ")
        if not name or name.split(".")[0].upper() in _RESERVED:
            name = f"farm_{name}"
        base, k = name, 1
        while name.casefold() in taken:
            k += 1
            name = f"{base}_{k}"
        taken.add(name.casefold())
        out[fid] = name
    return out


def season_table(plans: Sequence[FarmPlan], tr: Callable[[str], str] = str) -> ReportTable:
    """The table of every farm (failed ones first, with why) for REPORT_PDF's first page."""
    head = ("farm_id", tr("status"), tr("fields"), tr("sub-areas"), tr("sorties"), tr("mission h"), tr("coverage"),
            tr("car km"), tr("why not planned"))
    rows = []
    for p in sorted(plans, key=lambda q: q.status is FarmStatus.PLANNED):
        if p.result is None:
            rows.append((p.task.farm_id, tr("failed"), str(len(p.task.fields)), "", "", "", "", "", p.error))
            continue
        s = mission_summary(p.result)
        rows.append((p.task.farm_id, tr("planned"), str(len(p.task.fields)), str(s["SUBAREA_COUNT"]),
                     str(s["SORTIE_COUNT"]), f"{s['MISSION_TIME_S'] / 3600:.2f}", f"{s['COVERAGE']:.4f}",
                     f"{s['CAR_DISTANCE_M'] / 1000:,.2f}", ""))
    return ReportTable("farms", tr("Farms"), head, tuple(rows))


def _between(document: str, start: str, end: str) -> str:
    """The text of ``document`` between the first ``start`` and the last ``end`` (all of it if absent)."""
    i, j = document.find(start), document.rfind(end)
    return document[i + len(start):j] if i >= 0 and j > i else document


__all__ = ["FARMS", "FarmPlan", "FarmStatus", "FarmTask", "farm_folders", "farm_key", "farm_rows", "plan_farm_task",
           "plan_farms", "season_report", "season_rows", "season_summary", "season_table", "split_farms",
           "with_farm_id"]
