"""Trail generation benchmark (paper Section V).

Tables:

0. Offset trails on small shapes (a paddy, a rectangle, an L, a triangle), corners pulled and plain
   mitred loops: trails, length, turns, coverage.
1. Offset trails per data set, as flown (corners pulled) and with plain mitred loops (the pattern
   before corner pulling): loops, centre passes, trails, length, turns, total and worst per-field
   trail time (best of 3 runs per field, coverage metrics not timed), ms per 100,000 m², coverage of
   the loops alone, area-weighted and worst coverage, worst overspray, area sprayed twice.
2. Zigzag trails per data set, with and without a headland: trails, turns, length, time (one
   run per field), area-weighted and worst coverage, worst overspray.
3. The four Fields2Cover test fields next to Fields2Cover 2.1.0's own boustrophedon figures
   (../shared/data/README.md; one 6.5 m headland): length and turns of our offset trails and of
   our zigzag with its headland.
4. Offset vs zigzag (with and without headland) on the sample farm: turns, total heading change,
   length and coverage per field and in total (target: offset turns <= 0.5 x zigzag turns).

Run: ``PROJ_DATA=/usr/share/proj .venv/bin/python -m bench.bench_trails``. Data sets that are
absent (../shared not mounted, sample farm not generated) are reported as such and skipped.
"""

from __future__ import annotations

import json
import math
import time
from pathlib import Path
from typing import Callable

import shapely
from shapely.geometry import shape

from coverage_planner.core.geometry import prepare_farm
from coverage_planner.core.trails import (
    TrailResult,
    coverage_stats,
    offset_trails,
    trail_metrics,
    zigzag_trails,
)

W = 6.5
ROOT = Path(__file__).resolve().parents[1]
SAMPLE_FARM = ROOT / "tests" / "data" / "sample_farm"

#: Fields2Cover 2.1.0 on its own test fields (6.5 m width, one 6.5 m headland, brute-force angle,
#: boustrophedon order, Dubins turns r = 3.25 m), from ../shared/data/README.md.
F2C_REFERENCE = {
    "test1.xml": (61, 25_666, 60, 60),
    "test.json": (25, 5_100, 24, 24),
    "test_2_cell.json[0]": (57, 21_161, 56, 56),
    "test_2_cell.json[1]": (88, 36_263, 87, 87),
}
F2C_NAMES = ["test1.xml", "test.json", "test_2_cell.json[0]", "test_2_cell.json[1]"]


def _real(loader: Callable[[], list]) -> list[tuple[str, object]] | str:
    """(name, sprayable polygon) pairs from a tests.datasets loader, or why they are missing."""
    import pytest

    try:
        return [(f.name, f.polygon) for f in loader()]
    except pytest.skip.Exception as e:  # the loaders skip when ../shared is absent
        return str(e)


def _sample_farm() -> list[tuple[str, object]] | str:
    fields_path = SAMPLE_FARM / "fields.geojson"
    if not fields_path.exists():
        return f"{fields_path} is missing"

    def read(p: Path) -> list[tuple[object, object]]:
        if not p.exists():
            return []
        doc = json.loads(p.read_text())
        return [
            (f["properties"].get("name") or f["properties"].get("fid", i), shape(f["geometry"]))
            for i, f in enumerate(doc["features"])
        ]

    farm = prepare_farm(read(fields_path), read(SAMPLE_FARM / "obstacles.geojson"), crs="EPSG:4326")
    return [(str(fa.fid), fa.sprayable) for fa in farm.fields]


def _timed(fn: Callable[[], TrailResult], repeat: int = 3) -> tuple[TrailResult, float]:
    best, res = math.inf, None
    for _ in range(repeat):
        t = time.perf_counter()
        res = fn()
        best = min(best, time.perf_counter() - t)
    assert res is not None
    return res, best


def _totals(res: TrailResult) -> tuple[float, int, float]:
    length = turns = heading = 0
    for t in res.trails:
        m = trail_metrics(t.coords, t.closed)
        length += m.length
        turns += m.turns
        heading += m.turning_rad
    return length, turns, heading


class _Tally:
    """Area-weighted coverage over a data set, the worst coverage of its fields of 5,000 m² or more,
    and the worst overspray."""

    def __init__(self) -> None:
        self.covered = self.coverable = 0.0
        self.worst_cov, self.worst_over = 1.0, 0.0

    def add(self, poly, res: TrailResult) -> None:
        if res.skipped:
            return
        cs = coverage_stats(poly, res.trails, W)
        self.covered += cs.coverage * cs.coverable_area
        self.coverable += cs.coverable_area
        self.worst_over = max(self.worst_over, cs.overspray)
        if poly.area >= 5000:
            self.worst_cov = min(self.worst_cov, cs.coverage)

    def cells(self) -> list[str]:
        """coverage, worst coverage, worst overspray."""
        return [f"{self.covered / self.coverable:.4f}", f"{self.worst_cov:.4f}", f"{self.worst_over:.5f}"]


def _row(cells: list[str], widths: list[int]) -> str:
    return "  ".join(c.rjust(w) if i else c.ljust(w) for i, (c, w) in enumerate(zip(cells, widths)))


def _table(title: str, head: list[str], rows: list[list[str]]) -> None:
    widths = [max(len(h), *(len(r[i]) for r in rows)) if rows else len(h) for i, h in enumerate(head)]
    print(f"\n{title}")
    print(_row(head, widths))
    print("  ".join("-" * w for w in widths))
    for r in rows:
        print(_row(r, widths))


def _sprayed_twice(trails) -> float:
    """m² sprayed by more than one trail (counted once per extra trail): the trails' swath areas
    less the area of their union."""
    bands = [shapely.buffer(shapely.linestrings(t.coords), W / 2, quad_segs=16) for t in trails]
    return float(sum(b.area for b in bands) - shapely.union_all(bands).area) if bands else 0.0


#: The offset pattern as flown (corners pulled) and with plain mitred loops (the code before corner pulling).
OFFSET_VARIANTS = (("pulled corners", True), ("plain loops", False))


def offset_table(sets: dict[str, list | str]) -> None:
    head = [
        "data set",
        "loops",
        "fields",
        "m²",
        "loops",
        "centre",
        "trails",
        "m",
        "turns",
        "trail s",
        "max field ms",
        "ms/100,000 m²",
        "loops-only cov",
        "coverage",
        "worst cov (>=5,000 m²)",
        "worst overspray",
        "sprayed twice",
        "narrow m²",
    ]
    rows = []
    for name, fields in sets.items():
        if isinstance(fields, str):
            rows.append([name, "absent: " + fields[:60]] + [""] * (len(head) - 2))
            continue
        for label, pull in OFFSET_VARIANTS:
            area = total = worst_t = narrow = length = twice = 0.0
            loops = centre = turns = 0
            tally, alone = _Tally(), _Tally()
            for fid, poly in fields:
                def plan(poly=poly, fid=fid, pull=pull) -> TrailResult:
                    return offset_trails(poly, W, pull_corners=pull, field_id=fid)

                res, dt = _timed(plan)
                total += dt
                worst_t = max(worst_t, dt)
                area += poly.area
                narrow += res.narrow_area
                loops += sum(t.kind == "loop" for t in res.trails)
                centre += sum(t.kind == "centre" for t in res.trails)
                ln, tu, _ = _totals(res)
                length += ln
                turns += tu
                tally.add(poly, res)
                loops_only = tuple(t for t in res.trails if t.kind == "loop")
                alone.add(poly, TrailResult(loops_only, (), 0.0, res.skipped))
                twice += _sprayed_twice(res.trails)
            rows.append(
                [
                    name,
                    label,
                    str(len(fields)),
                    f"{area:,.0f}",
                    str(loops),
                    str(centre),
                    str(loops + centre),
                    f"{length:,.0f}",
                    str(turns),
                    f"{total:.3f}",
                    f"{worst_t * 1e3:.1f}",
                    f"{total / area * 1e8:.1f}",
                    alone.cells()[0],
                    *tally.cells(),
                    f"{twice / area:.4f}",
                    f"{narrow:,.0f}",
                ]
            )
    _table(
        "Offset trails, corners pulled vs plain mitred loops (time: best of 3 runs per field, coverage "
        "metrics not timed; loops-only cov: the loops without their centre passes; sprayed twice: area "
        "in two trails' swaths, share of the field area)",
        head,
        rows,
    )


#: Small shapes where the corner wedges weigh most (local metres).
CORNER_SHAPES = {
    "paddy 40 m x 35 m": [(0, 0), (40, 0), (40, 35), (0, 35)],
    "rectangle 100 m x 60 m": [(0, 0), (100, 0), (100, 60), (0, 60)],
    "L 80 m x 80 m, 30 m arms": [(0, 0), (80, 0), (80, 30), (30, 30), (30, 80), (0, 80)],
    "triangle, 180 m sides": [(0, 0), (180, 0), (90, 156)],
}


def corner_table() -> None:
    from shapely.geometry import Polygon

    head = ["shape", "loops", "trails", "m", "turns", "coverage"]
    rows = []
    for name, ring in CORNER_SHAPES.items():
        poly = Polygon(ring)
        for label, pull in OFFSET_VARIANTS:
            res = offset_trails(poly, W, pull_corners=pull)
            ln, tu, _ = _totals(res)
            cov = coverage_stats(poly, res.trails, W).coverage
            rows.append([name, label, str(len(res.trails)), f"{ln:,.1f}", str(tu), f"{cov:.4f}"])
    _table("Offset trails on small shapes, corners pulled vs plain mitred loops", head, rows)


ZIGZAG_VARIANTS = (("zigzag + headland", True), ("zigzag, no headland", False))


def zigzag_table(sets: dict[str, list | str]) -> None:
    head = [
        "data set",
        "pattern",
        "trails (headland+passes+fill)",
        "turns",
        "m",
        "trail s",
        "coverage",
        "worst cov (>=5,000 m²)",
        "worst overspray",
    ]
    rows = []
    for name, fields in sets.items():
        if isinstance(fields, str):
            rows.append([name, "absent: " + fields[:60]] + [""] * (len(head) - 2))
            continue
        for label, headland in ZIGZAG_VARIANTS:
            total = length = 0.0
            turns = 0
            kinds = {"loop": 0, "zigzag": 0, "centre": 0}
            tally = _Tally()
            for _, poly in fields:
                res, dt = _timed(lambda p=poly, h=headland: zigzag_trails(p, W, headland=h), repeat=1)
                total += dt
                for t in res.trails:
                    kinds[t.kind] += 1
                ln, tu, _ = _totals(res)
                length += ln
                turns += tu
                tally.add(poly, res)
            trails = f"{sum(kinds.values())} ({kinds['loop']}+{kinds['zigzag']}+{kinds['centre']})"
            rows.append([name, label, trails, str(turns), f"{length:,.0f}", f"{total:.3f}", *tally.cells()])
    _table("Zigzag trails per data set (time: one run per field)", head, rows)


def f2c_table(fields: list | str) -> None:
    if isinstance(fields, str):
        print(f"\nFields2Cover comparison: data absent ({fields})")
        return
    head = [
        "field",
        "m²",
        "F2C swaths",
        "F2C m",
        "F2C turns",
        "F2C heading",
        "zigzag passes",
        "zigzag m",
        "zigzag turns",
        "zigzag heading",
        "zigzag coverage",
        "offset loops+centre",
        "offset m",
        "offset turns",
        "offset heading",
        "offset coverage",
    ]
    rows = []
    for label, (_, poly) in zip(F2C_NAMES, fields):
        sw, f_len, f_turns, f_head = F2C_REFERENCE[label]
        z = zigzag_trails(poly, W)
        o = offset_trails(poly, W)
        zl, zt, zh = _totals(z)
        ol, ot, oh = _totals(o)
        passes = sum(len(t.coords) // 2 for t in z.trails if t.kind == "zigzag")
        extra = [f"{sum(t.kind == k for t in z.trails)} {k}" for k in ("zigzag", "loop", "centre")]
        n_loop = sum(t.kind == "loop" for t in o.trails)
        rows.append(
            [
                label,
                f"{poly.area:,.0f}",
                str(sw),
                f"{f_len:,}",
                str(f_turns),
                f"{f_head}π",
                f"{passes} ({', '.join(extra)})",
                f"{zl:,.0f}",
                str(zt),
                f"{zh / math.pi:.1f}π",
                f"{coverage_stats(poly, z.trails, W).coverage:.4f}",
                f"{n_loop}+{len(o.trails) - n_loop}",
                f"{ol:,.0f}",
                str(ot),
                f"{oh / math.pi:.1f}π",
                f"{coverage_stats(poly, o.trails, W).coverage:.4f}",
            ]
        )
    _table(
        "Fields2Cover test fields: Fields2Cover 2.1.0 boustrophedon (headland, swaths, Dubins turns) vs ours",
        head,
        rows,
    )
    print(
        "F2C counts one turn per U-turn (π); ours count every vertex turning by more than 15 degrees, so a "
        "square U-turn is two.\nOur zigzag: one headland loop w/2 inside the edge (F2C: one 6.5 m headland), "
        "passes in the area inside it, straight links, fill passes for dry wedges; its length and turns "
        "include the headland loop. F2C's length includes its headland and Dubins turns."
    )


def _pattern_row(label: str, v: list, offset_turns: int) -> list[str]:
    """A totals row from [length, turns, heading, covered m², coverable m²]."""
    length, turns, heading, covered, coverable_m2 = v
    return [
        label,
        str(turns),
        f"{heading / math.pi:.0f}π",
        f"{length:,.0f}",
        f"{covered / coverable_m2:.4f}",
        f"{offset_turns / max(turns, 1):.2f}",
    ]


def farm_turns_table(fields: list | str) -> None:
    if isinstance(fields, str):
        print(f"\nSample farm: absent ({fields})")
        return
    plans: dict[str, Callable] = {
        "offset": lambda p, f: offset_trails(p, W, field_id=f),
        "zigzag + headland": lambda p, f: zigzag_trails(p, W, field_id=f),
        "zigzag, no headland": lambda p, f: zigzag_trails(p, W, headland=False, field_id=f),
    }
    rows = []
    # per pattern: length, turns, heading, covered m², coverable m²
    tot = {k: [0.0, 0, 0.0, 0.0, 0.0] for k in plans}
    meets = 0
    farm = [(fid, poly) for fid, poly in fields if not poly.is_empty]
    for fid, poly in farm:
        row = [fid, f"{poly.area:,.0f}"]
        turns = {}
        for key, plan in plans.items():
            res = plan(poly, fid)
            ln, tu, hd = _totals(res)
            cs = coverage_stats(poly, res.trails, W)
            for i, x in enumerate((ln, tu, hd, cs.coverage * cs.coverable_area, cs.coverable_area)):
                tot[key][i] += x
            turns[key] = tu
            row += [str(len(res.trails)), str(tu), f"{hd / math.pi:.1f}π", f"{ln:,.0f}", f"{cs.coverage:.4f}"]
        zt = turns["zigzag + headland"]
        meets += turns["offset"] <= 0.5 * zt
        row.append(f"{turns['offset'] / zt:.2f}" if zt else "-")
        rows.append(row)
    head = ["field", "m²"]
    for key in plans:
        head += [f"{key}: trails", "turns", "heading", "m", "coverage"]
    head.append("offset/zigzag+headland turns")
    _table("Sample farm, per field: offset vs zigzag with and without headland", head, rows)
    o, z = tot["offset"], tot["zigzag + headland"]
    print(
        f"\nSample farm totals over {len(farm)} fields: offset {o[1]} turns, {o[2] / math.pi:.0f}π, "
        f"{o[0]:,.0f} m; zigzag + headland {z[1]} turns, {z[2] / math.pi:.0f}π, {z[0]:,.0f} m; "
        f"offset/zigzag turns {o[1] / max(z[1], 1):.2f} (target <= 0.5; met on {meets} of {len(farm)} fields)"
    )
    # The comparison depends on the baseline: a zigzag that does not search its angle turns more.
    rows = [_pattern_row(key, v, o[1]) for key, v in tot.items()]
    for key, headland in ZIGZAG_VARIANTS:
        for label, ang in (("east-west passes", 0.0), ("north-south passes", 90.0)):
            v = [0.0, 0, 0.0, 0.0, 0.0]
            for fid, poly in farm:
                res = zigzag_trails(poly, W, angle=ang, headland=headland, field_id=fid)
                cs = coverage_stats(poly, res.trails, W)
                for i, x in enumerate((*_totals(res), cs.coverage * cs.coverable_area, cs.coverable_area)):
                    v[i] += x
            rows.append(_pattern_row(f"{key}, {label}", v, o[1]))
    _table(
        "Sample farm totals by pattern (searched angle unless named; local UTM frame; the paddies lie on a "
        "grid rotated 13 degrees)",
        ["pattern", "turns", "heading", "m", "coverage", "offset turns / these"],
        rows,
    )


def main() -> None:
    from tests import datasets

    f2c = _real(datasets.fields2cover)
    sets: dict[str, list | str] = {
        "fields2cover": f2c,
        "fiboa de_sh": _real(lambda: datasets.fiboa("de_sh")),
        "fiboa dk": _real(lambda: datasets.fiboa("dk")),
        "sample farm": _sample_farm(),
    }
    print(f"swath width {W} m; shapely {shapely.__version__}, GEOS {shapely.geos_version_string}")
    corner_table()
    offset_table(sets)
    zigzag_table(sets)
    f2c_table(f2c)
    farm_turns_table(sets["sample farm"])


if __name__ == "__main__":
    main()
