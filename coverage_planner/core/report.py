"""The mission report: one self-contained HTML file a contractor can read and print.

Per sub-area: area, trails, sorties (length, time, spray share), transit before and after
the MIQP, car legs; the mission time against its lower bound; and the plan checker's results.
"""

from __future__ import annotations

import html
from typing import Any


def _fmt(v: Any, nd: int = 0) -> str:
    if isinstance(v, float):
        return f"{v:,.{nd}f}"
    return html.escape(str(v))


def _table(head: list[str], rows: list[list[Any]], cls: str = "") -> str:
    th = "".join(f"<th>{html.escape(h)}</th>" for h in head)
    body = "".join("<tr>" + "".join(f"<td>{c}</td>" for c in r) + "</tr>" for r in rows)
    return f'<table class="{cls}"><thead><tr>{th}</tr></thead><tbody>{body}</tbody></table>'


def mission_report(res, *, title: str = "Spraying mission plan", inputs: dict[str, str] | None = None,
                   map_png: bytes | None = None, exports=None) -> str:
    """HTML of the report for a :class:`~coverage_planner.core.pipeline.MissionResult`.

    ``map_png``, a picture of the plan (the QGIS floor draws it with QGIS's map renderer), is
    embedded so the file stands alone. ``exports`` (an :class:`~coverage_planner.core.export.ExportSummary`)
    adds the ground-station files per sortie."""
    # Long because it is the report's layout, section by section.
    from .outputs import car_legs
    from .pipeline import mission_summary

    fleet = res.settings.fleet
    carspec = res.settings.car
    summ = mission_summary(res)
    tl = res.timeline
    timing = {t.subarea_id: t for t in tl.subareas}
    radio = {r.subarea_id: r for r in tl.radio}
    parts = []
    parts.append(f"<h1>{html.escape(title)}</h1>")
    ok = res.check.ok
    parts.append(f'<p class="{"ok" if ok else "bad"}"><b>Plan checker: {"all checks passed" if ok else "FAILED"}'
                 "</b></p>")
    lb = tl.lower_bound_s
    parts.append(_table(["figure", "value"], [
        ["sub-areas", summ["SUBAREA_COUNT"]],
        ["sorties", summ["SORTIE_COUNT"]],
        ["mission time (car back at the depot)", f"{tl.mission_s / 3600:.2f} h ({tl.mission_s / 60:,.0f} min)"],
        ["lower bound: area/(K·w·v) + (n−1)·service", f"{lb / 3600:.2f} h"],
        ["sprayable area", f"{res.farm.area:,.0f} m²"],
        ["coverage of the coverable area", f"{res.check.coverage:.4f}"],
        ["sprayed share of the sprayable area", f"{res.check.raw_share:.4f}"],
        ["overspray", f"{res.check.overspray:.5f}"],
        ["UAV transit share of flight", f"{summ['TRANSIT_SHARE']:.3f}"],
        ["car distance", f"{tl.car_distance_m / 1000:,.2f} km"],
        ["planning time", f"{summ['PLANNING_TIME_S']:.1f} s"],
    ], "summary"))
    if map_png:
        import base64

        parts.append('<h2>Map</h2><p><img alt="sub-areas, UAV paths, car route and stops" style="max-width:100%" '
                     f'src="data:image/png;base64,{base64.b64encode(map_png).decode()}"></p>'
                     "<p>Sub-areas in colour, UAV sorties coloured by UAV, the car route in black, car stops as "
                     "squares.</p>")
    parts.append("<h2>Fleet and car</h2>")
    parts.append(_table(["parameter", "value"], [
        ["UAVs (K)", fleet.num_uavs], ["speed", f"{fleet.speed:g} m/s"], ["swath width", f"{fleet.swath_width:g} m"],
        ["spraying per tank", f"{fleet.spray_time:g} min = {fleet.timed_spray_length:,.0f} m"],
        ["tank", f"{fleet.tank_volume:g} L" + (
            f" at {fleet.application_rate:g} L/ha = {fleet.tank_spray_length:,.0f} m" if fleet.application_rate > 0
            else " (no application rate: a tank lasts the spraying time)")],
        ["spray length per tank (the tighter binds)", f"{fleet.spray_length:,.0f} m"],
        ["flight per battery (car legs included)", f"{fleet.flight_time:g} min"
         + (f", {fleet.reserve:g} % kept in reserve" if fleet.reserve > 0 else "")
         + f" = {fleet.flight_length:,.0f} m"],
        ["radio range UAV–car", f"{fleet.comm_radius:,.0f} m"],
        ["car speed", f"{carspec.car_speed:g} m/s"], ["service per stop", f"{carspec.service_time:g} min"],
        ["seed", res.settings.seed],
    ]))
    if inputs:
        parts.append("<h2>Inputs</h2>")
        parts.append(_table(["input", "value"], [[html.escape(k), html.escape(v)] for k, v in inputs.items()]))

    parts.append("<h2>Sub-areas</h2>")
    rows = []
    for sid in res.tour.order:
        sa = next(s for s in res.partition.subareas if s.subarea_id == sid)
        rep = res.refine.get(sid)
        t = timing[sid]
        rows.append([
            sid, t.order, _fmt(sa.area), len(sa.trails), len(res.plans[sid].sorties),
            _fmt(rep.inter_trail_before if rep else float("nan")),
            _fmt(rep.inter_trail_after if rep else float("nan")),
            f"{t.flight_min:.2f}", _fmt(radio[sid].worst_m),
            f"{sum(fleet.litres(s.spray_length) for s in res.plans[sid].sorties):,.1f}",
        ])
    parts.append(_table(["sub-area", "visit", "area m²", "trails", "sorties", "inter-trail m after GA",
                         "after MIQP", "flight min", "worst UAV–car m", "litres"], rows))

    parts.append("<h2>Sorties</h2>")
    rows = []
    for ts in tl.sorties:
        share = ts.spray_length / ts.length if ts.length else 0.0
        rows.append([ts.subarea_id, ts.uav, _fmt(ts.length), _fmt(ts.spray_length), f"{share:.3f}",
                     f"{(ts.times[-1] - ts.times[0]) / 60:.2f}", f"{ts.times[0] / 60:.1f}",
                     f"{ts.times[-1] / 60:.1f}",
                     f"{ts.spray_length / fleet.spray_length:.3f}", f"{ts.length / fleet.flight_length:.3f}",
                     f"{fleet.litres(ts.spray_length):,.2f}"])
    parts.append(_table(["sub-area", "UAV", "length m", "spray m", "spray share", "time min", "take-off min",
                         "landing min", "tank used", "battery used", "litres"], rows))
    total_l = sum(fleet.litres(ts.spray_length) for ts in tl.sorties)
    parts.append(f"<p><b>Litres:</b> {total_l:,.1f} L in all, in {len(tl.sorties)} tank fills at the car "
                 f"(one per sortie, {fleet.tank_volume:g} L tanks: {total_l / fleet.tank_volume:,.1f} tanks' worth"
                 f"{'' if fleet.application_rate > 0 else '; litres from the spraying time, no APPLICATION_RATE set'})."
                 "</p>")

    if exports is not None:
        from .export import report_html

        parts.append(report_html(exports))
    parts.append("<h2>Car legs</h2>")
    rows = []
    for leg in car_legs(res.timeline):
        frm = "depot" if leg.from_subarea is None else leg.from_subarea
        to = "depot" if leg.to_subarea is None else leg.to_subarea
        rows.append([leg.leg, frm, to, _fmt(leg.length_m), f"{leg.t[0] / 60:.1f}", f"{leg.t[-1] / 60:.1f}"])
    parts.append(_table(["leg", "from", "to", "length m", "start min", "end min"], rows))

    parts.append("<h2>Plan checker</h2>")
    parts.append(_table(["check", "result", "value", "limit", "detail"], [
        [html.escape(i.name), "pass" if i.ok else "<b>FAIL</b>", html.escape(i.value), html.escape(i.limit),
         html.escape(i.detail)] for i in res.check.items]))
    if res.warnings:
        parts.append("<h2>Warnings</h2><ul>" + "".join(f"<li>{html.escape(w)}</li>" for w in res.warnings)
                     + "</ul>")
    style = ("body{font-family:sans-serif;margin:2em;max-width:75em}table{border-collapse:collapse;margin:.5em 0 1.5em}"
             "td,th{border:1px solid #bbb;padding:.25em .6em;text-align:right}th{background:#eef3e8}"
             "td:first-child,th:first-child{text-align:left}.ok{color:#2e7d32}.bad{color:#c62828}")
    return (f'<!DOCTYPE html><html><head><meta charset="utf-8"><title>{html.escape(title)}</title>'
            f"<style>{style}</style></head><body>{''.join(parts)}</body></html>")
