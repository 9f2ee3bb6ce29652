"""Real-data sweep (issue 11): every real field planned as a farm of its own.

Fields: the 100 fiboa de_sh fields, the 100 fiboa dk fields and the 162 OSM farmland fields north
of Bayreuth (../shared/data; read in place). Each is planned by ``pipeline.plan_mission`` (the
core behind planmission; default settings, seed 0) with a road:

* Bayreuth: its OpenStreetMap roads within 1.5 km of the field (the car starts at the road node
  nearest the field);
* fiboa (no roads in the data): a synthetic farm track along the field's longest boundary edge,
  5 m outside the field and 30 m longer at each end, the way most arable parcels are reached.

Inner rings are holes (not sprayed). A run passes when plan_mission returns (the plan checker
accepted it: coverage, overspray, every trail once, both limits of every sortie, radio range at
every moment, car on the roads); it may also end in a documented PlanningError (the README's
troubleshooting table), counted by kind. Anything else (another exception) is a failure.

    make bench BENCH=sweep          (about 15-25 minutes on 2 cores)
    SWEEP_LIMIT=10 make bench BENCH=sweep   (the first 10 fields of each data set)
"""

from __future__ import annotations

import math
import os
import re
import statistics
import time
from collections import Counter

from shapely.geometry import LineString, Point, Polygon
from shapely.geometry.base import BaseGeometry

#: A refusal is documented when its message matches one of these (README, Troubleshooting).
DOCUMENTED = {
    "beyond radio range of every road": r"is [\d,]+ m from the nearest road|beyond the [\d,]+ m radio range",
    "narrower than one swath": r"No trail fits in any field",
    "roads in pieces": r"cannot reach every field",
}


def synthetic_track(field: Polygon) -> LineString:
    """A track along the field's longest outer edge, 5 m outside it, 30 m longer at both ends."""
    ring = list(field.exterior.coords)
    a, b = max(zip(ring[:-1], ring[1:]), key=lambda e: math.dist(*e))
    dx, dy = b[0] - a[0], b[1] - a[1]
    n = math.hypot(dx, dy)
    ux, uy = dx / n, dy / n
    nx, ny = -uy, ux  # one normal; flip it to point away from the field
    if field.contains(Point((a[0] + b[0]) / 2 + nx, (a[1] + b[1]) / 2 + ny)):
        nx, ny = -nx, -ny
    off = 5.0
    return LineString([(a[0] - 30 * ux + off * nx, a[1] - 30 * uy + off * ny),
                       (b[0] + 30 * ux + off * nx, b[1] + 30 * uy + off * ny)])


def _cases():
    """(data set, field name, polygon, roads, crs) for every field found; and what was missing."""
    from tests import datasets

    out, missing = [], []
    limit = int(os.environ.get("SWEEP_LIMIT", "0")) or None
    for name in ("de_sh", "dk"):
        try:
            fields = datasets.fiboa(name)
        except BaseException as e:  # pytest.skip when ../shared is absent
            missing.append(f"fiboa {name}: {e}")
            continue
        for f in fields[:limit]:
            out.append((f"fiboa {name}", f.name, f.polygon, [(synthetic_track(f.polygon), "track")], f.crs))
    try:
        fields, crs = datasets.bayreuth_farmland()
        roads = datasets.bayreuth_roads(crs)
    except BaseException as e:
        missing.append(f"Bayreuth: {e}")
        return out, missing
    import shapely

    tree = shapely.STRtree([g for g, _ in roads])
    for f in fields[:limit]:
        near = tree.query(f.polygon.buffer(1500.0), predicate="intersects")
        out.append(("Bayreuth", f.name, f.polygon, [roads[int(i)] for i in sorted(near)], crs))
    return out, missing


def _kind(message: str) -> str | None:
    for kind, pattern in DOCUMENTED.items():
        if re.search(pattern, message):
            return kind
    return None


def _plan_one(polygon: BaseGeometry, roads, crs: str):
    from coverage_planner.core.pipeline import MissionSettings, plan_mission

    return plan_mission([(1, polygon)], [], roads, None, crs=crs, settings=MissionSettings(seed=0))


def main() -> None:
    from coverage_planner.core.errors import PlanningError

    cases, missing = _cases()
    for m in missing:
        print(f"(skipped: {m})")
    stats: dict[str, dict] = {}
    for data, fname, poly, roads, crs in cases:
        s = stats.setdefault(data, {"fields": 0, "passed": 0, "documented": Counter(), "failed": [], "times": [],
                                    "coverage": [], "overspray": [], "battery": [], "tank": []})
        s["fields"] += 1
        t = time.perf_counter()
        try:
            res = _plan_one(poly, roads, crs)
        except PlanningError as e:
            kind = _kind(str(e))
            if kind is None:
                s["failed"].append(f"{fname}: {type(e).__name__}: {str(e)[:160]}")
            else:
                s["documented"][kind] += 1
            s["times"].append(time.perf_counter() - t)
            continue
        except Exception as e:  # a bug: counted and shown
            s["failed"].append(f"{fname}: {type(e).__name__}: {str(e)[:160]}")
            s["times"].append(time.perf_counter() - t)
            continue
        s["times"].append(time.perf_counter() - t)
        s["passed"] += 1
        fleet = res.settings.fleet
        s["coverage"].append(res.check.coverage)
        s["overspray"].append(res.check.overspray)
        sorties = [so for p in res.plans.values() for so in p.sorties]
        s["battery"].append(max(so.length for so in sorties) / fleet.flight_length)
        s["tank"].append(max(so.spray_length for so in sorties) / fleet.spray_length)
    print("\nEvery field as its own farm (plan_mission, default settings, seed 0)")
    head = ("data set", "fields", "checked plans", "documented refusals", "failures", "worst coverage",
            "worst overspray", "worst battery use", "worst tank use", "s per field (median / max)")
    print(" | ".join(head))
    print(" | ".join("---" for _ in head))
    for data, s in stats.items():
        doc = ", ".join(f"{k}: {v}" for k, v in sorted(s["documented"].items())) or "0"
        print(" | ".join([
            data, str(s["fields"]), str(s["passed"]), doc, str(len(s["failed"])),
            f"{min(s['coverage']):.4f}" if s["coverage"] else "-",
            f"{max(s['overspray']):.5f}" if s["overspray"] else "-",
            f"{max(s['battery']):.3f}" if s["battery"] else "-",
            f"{max(s['tank']):.3f}" if s["tank"] else "-",
            f"{statistics.median(s['times']):.1f} / {max(s['times']):.1f}"]))
    for data, s in stats.items():
        for f in s["failed"]:
            print(f"FAILED {data} {f}")


if __name__ == "__main__":
    main()
