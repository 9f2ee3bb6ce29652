"""The mission report: tables and a timeline chart a farmer or a client can be handed.

:func:`report_tables` makes every table once (plain strings, in the order the report shows them);
:func:`mission_report` lays them out as one self-contained HTML file with the maps the QGIS floor
draws, and the floor's print layout (the PDF) lays out the same tables. :func:`timeline_svg` is the
mission's timeline chart (the car and each UAV over the mission). Every heading and label goes
through ``tr`` (the QGIS floor passes its translator; the core cannot import QGIS).
"""

from __future__ import annotations

import html
import math
from dataclasses import dataclass
from typing import Callable, Sequence

from .errors import localize

Translate = Callable[[str], str]

#: Colours of the sub-areas in the timeline chart (the same order as the map styles' palette).
PALETTE = ("#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e", "#e6ab02", "#a6761d", "#1f78b4",
           "#b2df8a", "#fb9a99", "#cab2d6", "#fdbf6f")


def _same(text: str) -> str:
    return text


@dataclass(frozen=True)
class ReportTable:
    """One table of the report: ``key`` names it for the layouts, the rest is shown."""

    key: str
    title: str
    head: tuple[str, ...]
    rows: tuple[tuple[str, ...], ...]
    note: str = ""


@dataclass(frozen=True)
class PatternFigures:
    """Length, turns and total heading change of one trail pattern over the plan's sub-areas."""

    length_m: float
    turns: int
    turning_rad: float


def pattern_comparison(res) -> tuple[PatternFigures, PatternFigures]:
    """The plan's mitered-offset trails against zigzag trails over the same sub-areas (the paper's
    Table I, for the whole farm): (offset, zigzag)."""
    from .trails import trail_metrics, zigzag_trails

    def figures(trails) -> PatternFigures:
        ms = [trail_metrics(t.coords, t.closed) for t in trails]
        return PatternFigures(sum(m.length for m in ms), sum(m.turns for m in ms), sum(m.turning_rad for m in ms))

    zig = []
    for sa in res.partition.subareas:
        zig.extend(zigzag_trails(sa.geometry, res.settings.fleet.swath_width).trails)
    return figures(res.trails), figures(zig)


def _n(v: float, nd: int = 0) -> str:
    return "—" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:,.{nd}f}"


def report_tables(res, *, inputs: dict[str, str] | None = None, tr: Translate = _same) -> list[ReportTable]:
    """Every table of the report of a :class:`~coverage_planner.core.pipeline.MissionResult`."""
    from .outputs import car_legs
    from .pipeline import mission_summary

    fleet = res.settings.fleet
    carspec = res.settings.car
    summ = mission_summary(res)
    tl = res.timeline
    timing = {t.subarea_id: t for t in tl.subareas}
    radio = {r.subarea_id: r for r in tl.radio}
    order = list(res.tour.order)
    out: list[ReportTable] = []

    lb = tl.lower_bound_s
    out.append(ReportTable("summary", tr("Summary"), (tr("figure"), tr("value")), (
        (tr("sub-areas"), str(summ["SUBAREA_COUNT"])),
        (tr("sorties"), str(summ["SORTIE_COUNT"])),
        (tr("mission time (car back at the depot)"), f"{tl.mission_s / 3600:.2f} h ({tl.mission_s / 60:,.0f} min)"),
        (tr("lower bound: area/(K·w·v) + (n−1)·service"), f"{lb / 3600:.2f} h"),
        (tr("sprayable area"), f"{res.farm.area:,.0f} m² ({res.farm.area / 10000:,.1f} ha)"),
        (tr("coverage of the coverable area"), f"{res.check.coverage:.4f}"),
        (tr("sprayed share of the sprayable area"), f"{res.check.raw_share:.4f}"),
        (tr("overspray"), f"{res.check.overspray:.5f}"),
        (tr("UAV transit share of flight"), f"{summ['TRANSIT_SHARE']:.3f}"),
        (tr("car distance"), f"{tl.car_distance_m / 1000:,.2f} km"),
        (tr("planning time"), f"{summ['PLANNING_TIME_S']:.1f} s"),
    )))
    from .pipeline import mission_bound_of

    bnd = mission_bound_of(res)
    cyc = res.cycles
    joined = [g for g in (cyc.groups if cyc else ()) if len(g) > 1]

    def share(v: float) -> str:
        return f"{v / 60:,.1f} min ({v / bnd.bound_s:.3f} × T*)" if bnd.bound_s > 0 else f"{v / 60:,.1f} min"

    out.append(ReportTable("bound", tr("Mission time against its bound T*"), (tr("figure"), tr("value")), (
        (tr("battery cycles (CYCLE)"), f"{len(tl.subareas)} ({cyc.mode if cyc else 'subarea'})"),
        (tr("fewest cycles the tanks need"), str(bnd.min_cycles)),
        (tr("T* = spraying / K + (fewest cycles − 1) · service"), f"{bnd.bound_s / 3600:.2f} h"),
        (tr("mission time / T*"), f"{bnd.ratio:.3f}"),
        (tr("gap: swaps beyond the fewest"), share(bnd.swaps_s)),
        (tr("gap: car driving with every UAV on it"), share(bnd.car_alone_s)),
        (tr("gap: UAV transit (per UAV)"), share(bnd.transit_s)),
        (tr("gap: UAVs waiting on the car (per UAV)"), share(bnd.waiting_s)),
    ), tr("Sub-areas flown on without a swap: {}.").format(
        "; ".join(" + ".join(str(x) for x in g) for g in joined)) if joined else ""))
    tank = f"{fleet.tank_volume:g} L" + (
        tr(" at {} L/ha = {} m").format(f"{fleet.application_rate:g}", f"{fleet.tank_spray_length:,.0f}")
        if fleet.application_rate > 0 else tr(" (no application rate: a tank lasts the spraying time)"))
    out.append(ReportTable("fleet", tr("Fleet and car"), (tr("parameter"), tr("value")), (
        (tr("UAVs (K)"), str(fleet.num_uavs)), (tr("speed"), f"{fleet.speed:g} m/s"),
        (tr("swath width"), f"{fleet.swath_width:g} m"),
        (tr("spraying per tank"), f"{fleet.spray_time:g} min = {fleet.timed_spray_length:,.0f} m"),
        (tr("tank"), tank),
        (tr("spray length per tank (the tighter binds)"), f"{fleet.spray_length:,.0f} m"),
        (tr("flight per battery (car legs included)"), f"{fleet.flight_time:g} min"
         + (tr(", {} % kept in reserve").format(f"{fleet.reserve:g}") if fleet.reserve > 0 else "")
         + f" = {fleet.flight_length:,.0f} m"),
        (tr("radio range UAV–car"), f"{fleet.comm_radius:,.0f} m"),
        (tr("car speed"), f"{carspec.car_speed:g} m/s"), (tr("service per stop"), f"{carspec.service_time:g} min"),
        (tr("seed"), str(res.settings.seed)),
    )))
    if inputs:
        out.append(ReportTable("inputs", tr("Inputs"), (tr("input"), tr("value")),
                               tuple((k, v) for k, v in inputs.items())))

    rows = []
    for sid in order:
        sa = next(s for s in res.partition.subareas if s.subarea_id == sid)
        t = timing[sid]
        rows.append((str(sid), str(t.order), _n(sa.area), str(len(sa.trails)), str(len(res.plans[sid].sorties)),
                     f"{t.flight_min:.2f}", _n(radio[sid].worst_m),
                     f"{sum(fleet.litres(s.spray_length) for s in res.plans[sid].sorties):,.1f}"))
    out.append(ReportTable("subareas", tr("Sub-areas"), (
        tr("sub-area"), tr("visit"), tr("area m²"), tr("trails"), tr("sorties"), tr("flight min"),
        tr("worst UAV–car m"), tr("litres")), tuple(rows)))

    # The paper's Table III: the flight time in each sub-area, take-off to the last landing.
    out.append(ReportTable("table3", tr("Flight time per sub-area (the paper's Table III)"),
                           (tr("sub-area"), *(str(s) for s in order)), (
        (tr("flight time (min)"), *(f"{timing[s].flight_min:.2f}" for s in order)),
        (tr("take-off (min since start)"), *(f"{timing[s].car_arrive_s / 60:.1f}" for s in order)),
        (tr("sorties"), *(str(len(res.plans[s].sorties)) for s in order)),
    )))

    # The paper's Table II: the flights between trails after the GA and after the access-point MIQP.
    refine = [res.refine.get(s) for s in order]
    before = sum(r.inter_trail_before for r in refine if r)
    after = sum(r.inter_trail_after for r in refine if r)
    out.append(ReportTable("miqp", tr("Flight between trails: GA, then the access-point MIQP (the paper's Table II)"),
                           (tr("sub-area"), *(str(s) for s in order), tr("all")), (
        (tr("after the GA (m)"), *(_n(r.inter_trail_before if r else math.nan) for r in refine), _n(before)),
        (tr("after the MIQP (m)"), *(_n(r.inter_trail_after if r else math.nan) for r in refine), _n(after)),
        (tr("MIQP time (s)"), *(_n(r.miqp_s if r else math.nan, 1) for r in refine),
         _n(sum(r.miqp_s for r in refine if r), 1)),
    ), tr("The MIQP moves the access points (where a UAV enters and leaves a trail); it keeps a sortie's new "
          "points only where the flight gets shorter.")))

    off, zig = pattern_comparison(res)
    out.append(ReportTable("patterns", tr("Trail pattern: mitered offset (planned) vs zigzag (the paper's Table I)"),
                           ("", tr("offset"), tr("zigzag")), (
        (tr("trail length (m)"), _n(off.length_m), _n(zig.length_m)),
        (tr("number of turns"), str(off.turns), str(zig.turns)),
        (tr("total turning angle (π)"), f"{off.turning_rad / math.pi:,.0f}π", f"{zig.turning_rad / math.pi:,.0f}π"),
    ), tr("Zigzag: straight passes one swath apart at the angle with the fewest turns, over the same sub-areas.")))

    rows = []
    for ts in tl.sorties:
        share = ts.spray_length / ts.length if ts.length else 0.0
        rows.append((str(ts.subarea_id), str(ts.uav), _n(ts.length), _n(ts.spray_length), f"{share:.3f}",
                     f"{(ts.times[-1] - ts.times[0]) / 60:.2f}", f"{ts.times[0] / 60:.1f}", f"{ts.times[-1] / 60:.1f}",
                     f"{ts.spray_length / fleet.spray_length:.3f}", f"{ts.length / fleet.flight_length:.3f}",
                     f"{fleet.litres(ts.spray_length):,.2f}"))
    total_l = sum(fleet.litres(ts.spray_length) for ts in tl.sorties)
    out.append(ReportTable("sorties", tr("Sorties"), (
        tr("sub-area"), tr("UAV"), tr("length m"), tr("spray m"), tr("spray share"), tr("time min"), tr("take-off min"),
        tr("landing min"), tr("tank used"), tr("battery used"), tr("litres")), tuple(rows),
        tr("Litres: {} L in all, in {} tank fills at the car (one per sortie, {} L tanks: {} tanks' worth{}).").format(
            f"{total_l:,.1f}", len(tl.sorties), f"{fleet.tank_volume:g}", f"{total_l / fleet.tank_volume:,.1f}",
            "" if fleet.application_rate > 0 else tr("; litres from the spraying time, no application rate set"))))

    depot = tr("depot")
    out.append(ReportTable("car", tr("Car legs"), (
        tr("leg"), tr("from"), tr("to"), tr("length m"), tr("start min"), tr("end min")), tuple(
        (str(leg.leg), depot if leg.from_subarea is None else str(leg.from_subarea),
         depot if leg.to_subarea is None else str(leg.to_subarea), _n(leg.length_m),
         f"{leg.t[0] / 60:.1f}", f"{leg.t[-1] / 60:.1f}") for leg in car_legs(tl))))

    out.append(ReportTable("checker", tr("Plan checker"), (
        tr("check"), tr("result"), tr("value"), tr("limit"), tr("detail")), tuple(
        (tr(i.name), tr("pass") if i.ok else tr("FAIL"), str(localize(i.value, tr)), str(localize(i.limit, tr)),
         str(localize(i.detail, tr))) for i in res.check.items)))
    return out


def timeline_svg(res, *, tr: Translate = _same, width: int = 1000) -> str:
    """The mission over time as an SVG chart: one row for the car (driving, parked, service) and one
    per UAV (each sortie a bar in its sub-area's colour, labelled with the sub-area)."""
    tl = res.timeline
    k = res.settings.fleet.num_uavs
    colour = {sid: PALETTE[i % len(PALETTE)] for i, sid in enumerate(res.tour.order)}
    left, right, top, row_h, gap = 70, 20, 30, 26, 8
    height = top + (k + 1) * (row_h + gap) + 64
    total_min = max(tl.mission_s / 60.0, 1e-6)
    scale = (width - left - right) / total_min

    def x(t_s: float) -> float:
        return left + t_s / 60.0 * scale

    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
             f'viewBox="0 0 {width} {height}" font-family="sans-serif" font-size="12">',
             f'<rect x="0" y="0" width="{width}" height="{height}" fill="#ffffff"/>']
    # time axis: a tick every 10 or 15 or 30 min, whichever gives at most 14 ticks
    step = next(s for s in (5, 10, 15, 30, 60, 120, 240) if total_min / s <= 14)
    y_axis = top + (k + 1) * (row_h + gap)
    t = 0
    while t <= total_min + 1e-9:
        xx = left + t * scale
        parts.append(f'<line x1="{xx:.1f}" y1="{top - 4}" x2="{xx:.1f}" y2="{y_axis}" stroke="#dddddd"/>')
        parts.append(f'<text x="{xx:.1f}" y="{y_axis + 14}" text-anchor="middle" fill="#333333">{t:g}</text>')
        t += step
    parts.append(f'<text x="{(left + width - right) / 2:.0f}" y="{y_axis + 32}" text-anchor="middle" '
                 f'fill="#333333">{html.escape(tr("minutes since the start"))}</text>')

    def bar(row: int, a: float, b: float, fill: str, label: str = "", opacity: float = 1.0, dash: bool = False):
        y = top + row * (row_h + gap)
        w = max(x(b) - x(a), 0.8)
        extra = ' stroke="#333333" stroke-dasharray="3,2"' if dash else ' stroke="#333333" stroke-width="0.4"'
        parts.append(f'<rect x="{x(a):.1f}" y="{y}" width="{w:.1f}" height="{row_h}" fill="{fill}" '
                     f'fill-opacity="{opacity}"{extra}/>')
        if label and w > _text_width(label) + 4:
            parts.append(f'<text x="{x(a) + w / 2:.1f}" y="{y + row_h / 2 + 4}" text-anchor="middle" '
                         f'fill="#ffffff" font-weight="bold">{html.escape(label)}</text>')

    names = [tr("car")] + [tr("UAV {}").format(u) for u in range(1, k + 1)]
    for r, name in enumerate(names):
        y = top + r * (row_h + gap)
        parts.append(f'<text x="{left - 8}" y="{y + row_h / 2 + 4}" text-anchor="end" fill="#000000">'
                     f"{html.escape(name)}</text>")
    # the car: drives dark grey, parked at a sub-area in its colour (light), service hatched darker
    prev_end = 0.0
    for st in tl.subareas:
        c = colour[st.subarea_id]
        bar(0, prev_end, st.car_arrive_s, "#444444")
        bar(0, st.car_arrive_s, st.car_depart_s, c, str(st.subarea_id), 0.35)
        bar(0, st.car_depart_s, st.car_at_landing_s, "#444444")
        bar(0, st.car_at_landing_s, st.last_landing_s, c, "", 0.35)
        if st.service_end_s > st.last_landing_s:
            bar(0, st.last_landing_s, st.service_end_s, c, "", 0.8, dash=True)
        prev_end = st.service_end_s
    bar(0, prev_end, tl.mission_s, "#444444")
    for ts in tl.sorties:
        bar(ts.uav, ts.takeoff_s, ts.landing_s, colour.get(ts.subarea_id, "#999999"), str(ts.subarea_id))
    # legend
    ly = height - 6
    items = [("#444444", 1.0, tr("car driving")), ("#999999", 0.35, tr("car parked (sub-area colour)")),
             ("#999999", 0.8, tr("batteries and tanks serviced")), ("#1b9e77", 1.0, tr("a sortie (sub-area colour)"))]
    lx = left
    for fill, op, text in items:
        parts.append(f'<rect x="{lx}" y="{ly - 10}" width="14" height="10" fill="{fill}" fill-opacity="{op}" '
                     'stroke="#333333" stroke-width="0.4"/>')
        parts.append(f'<text x="{lx + 18}" y="{ly}" fill="#333333">{html.escape(text)}</text>')
        lx += 32 + _text_width(text)
    parts.append("</svg>")
    return "".join(parts)


def _text_width(text: str, size: float = 12) -> float:
    """About how wide ``text`` is in the chart's sans-serif font (CJK characters are full width)."""
    import unicodedata

    return sum(size if unicodedata.east_asian_width(c) in "WF" else 0.55 * size for c in text)


def _html_table(t: ReportTable) -> str:
    th = "".join(f"<th>{html.escape(h)}</th>" for h in t.head)
    body = "".join("<tr>" + "".join(
        f"<td>{'<b>' + html.escape(c) + '</b>' if c in ('FAIL',) else html.escape(c)}</td>" for c in r) + "</tr>"
        for r in t.rows)
    note = f"<p>{html.escape(t.note)}</p>" if t.note else ""
    return f'<h2>{html.escape(t.title)}</h2><table class="{t.key}"><thead><tr>{th}</tr></thead><tbody>{body}' \
           f"</tbody></table>{note}"


def mission_report(res, *, title: str | None = None, inputs: dict[str, str] | None = None,
                   map_png: bytes | None = None, maps: Sequence[tuple[str, bytes]] = (), exports=None,
                   tr: Translate = _same, lang: str = "en", tables: Sequence[ReportTable] | None = None) -> str:
    """HTML of the report for a :class:`~coverage_planner.core.pipeline.MissionResult`.

    ``maps`` are (caption, PNG) pictures of the plan the QGIS floor draws (its print layout: the
    whole farm, then one per sub-area); ``map_png`` one picture only. They are embedded, so the file
    stands alone. ``exports`` (an :class:`~coverage_planner.core.export.ExportSummary`) adds the
    ground-station files per sortie. ``tables`` replaces :func:`report_tables`' (a resumed mission's,
    :func:`coverage_planner.core.replan.replan_tables`, whose ``replan`` table follows the summary)."""
    import base64

    title = title or tr("Spraying mission plan")
    tables = {t.key: t for t in (tables if tables is not None else report_tables(res, inputs=inputs, tr=tr))}
    ok = res.check.ok
    parts = [f"<h1>{html.escape(title)}</h1>",
             f'<p class="{"ok" if ok else "bad"}"><b>{html.escape(tr("Plan checker"))}: '
             f'{html.escape(tr("all checks passed") if ok else tr("FAILED"))}</b></p>',
             _html_table(tables["summary"])]
    if "replan" in tables:
        parts.append(_html_table(tables["replan"]))
    if "bound" in tables:
        parts.append(_html_table(tables["bound"]))
    pictures = list(maps) or ([(tr("The plan"), map_png)] if map_png else [])

    def picture(caption: str, png: bytes) -> str:
        return (f'<figure><img alt="{html.escape(caption)}" style="max-width:100%;border:1px solid #ccc" '
                f'src="data:image/png;base64,{base64.b64encode(png).decode()}"><figcaption>{html.escape(caption)}'
                "</figcaption></figure>")

    if pictures:
        parts.append(f"<h2>{html.escape(tr('Map'))}</h2>" + picture(*pictures[0]))
    parts.append(f"<h2>{html.escape(tr('Timeline'))}</h2>")
    parts.append(f'<div class="timeline">{timeline_svg(res, tr=tr)}</div>')
    for key in ("table3", "fleet", "inputs", "subareas", "miqp", "patterns", "sorties"):
        if key in tables:
            parts.append(_html_table(tables[key]))
    if len(pictures) > 1:
        parts.append(f"<h2>{html.escape(tr('Sub-area maps'))}</h2>")
        parts.extend(picture(c, p) for c, p in pictures[1:])
    if exports is not None:
        from .export import report_html

        parts.append(report_html(exports, tr=tr))
    parts.append(_html_table(tables["car"]))
    parts.append(_html_table(tables["checker"]))
    if res.warnings:
        parts.append(f"<h2>{html.escape(tr('Warnings'))}</h2><ul>"
                     + "".join(f"<li>{html.escape(str(localize(w, tr)))}</li>" for w in res.warnings) + "</ul>")
    style = ("body{font-family:sans-serif;margin:2em;max-width:75em}table{border-collapse:collapse;margin:.5em 0 1.5em}"
             "td,th{border:1px solid #bbb;padding:.25em .6em;text-align:right}th{background:#eef3e8}"
             "td:first-child,th:first-child{text-align:left}.ok{color:#2e7d32}.bad{color:#c62828}"
             "figure{margin:1em 0}figcaption{color:#555}.timeline svg{max-width:100%;height:auto}"
             "@media print{figure,table{page-break-inside:avoid}}")
    return (f'<!DOCTYPE html><html lang="{html.escape(lang)}"><head><meta charset="utf-8">'
            f"<title>{html.escape(title)}</title><style>{style}</style></head><body>{''.join(parts)}</body></html>")


__all__ = ["PatternFigures", "ReportTable", "mission_report", "pattern_comparison", "report_tables", "timeline_svg"]

