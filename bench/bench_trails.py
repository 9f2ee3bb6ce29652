"""Trail generation benchmark (paper Section V).

Tables:

1. Offset trails per data set: fields, total and worst per-field trail time (best of 3 runs per
   field, coverage metrics not timed), ms per 100,000 m², area-weighted and worst coverage,
   worst overspray.
2. The four Fields2Cover test fields next to Fields2Cover 2.1.0's own boustrophedon figures
   (../shared/data/README.md): length and turns of our offset and zigzag trails.
3. Offset vs zigzag turns on the sample farm (target: offset turns <= 0.5 x zigzag turns).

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


def _row(cells: list[str], widths: list[int]) -> str:
    return "  ".join(c.rjust(w) if i else c.ljust(w) for i, (c, w) in enumerate(zip(cells, widths)))


def _table(title: str, head: list[str], rows: list[list[str]]) -> None:
    widths = [max(len(h), *(len(r[i]) for r in rows)) if rows else len(h) for i, h in enumerate(head)]
    print(f"\n{title}")
    print(_row(head, widths))
    print("  ".join("-" * w for w in widths))
    for r in rows:
        print(_row(r, widths))


def offset_table(sets: dict[str, list | str]) -> None:
    head = [
        "data set",
        "fields",
        "m²",
        "loops",
        "centre",
        "trail s",
        "max field ms",
        "ms/100,000 m²",
        "coverage",
        "worst cov (>=5,000 m²)",
        "worst overspray",
        "narrow m²",
    ]
    rows = []
    for name, fields in sets.items():
        if isinstance(fields, str):
            rows.append([name, "absent: " + fields[:60]] + [""] * (len(head) - 2))
            continue
        area = total = worst_t = cov_num = cov_den = narrow = 0.0
        worst_cov, worst_over, loops, centre = 1.0, 0.0, 0, 0
        for fid, poly in fields:
            res, dt = _timed(lambda poly=poly, fid=fid: offset_trails(poly, W, field_id=fid))
            total += dt
            worst_t = max(worst_t, dt)
            area += poly.area
            narrow += res.narrow_area
            loops += sum(t.kind == "loop" for t in res.trails)
            centre += sum(t.kind == "centre" for t in res.trails)
            if res.skipped:
                continue
            cs = coverage_stats(poly, res.trails, W)
            cov_num += cs.coverage * cs.coverable_area
            cov_den += cs.coverable_area
            worst_over = max(worst_over, cs.overspray)
            if poly.area >= 5000:
                worst_cov = min(worst_cov, cs.coverage)
        rows.append(
            [
                name,
                str(len(fields)),
                f"{area:,.0f}",
                str(loops),
                str(centre),
                f"{total:.3f}",
                f"{worst_t * 1e3:.1f}",
                f"{total / area * 1e8:.1f}",
                f"{cov_num / cov_den:.4f}",
                f"{worst_cov:.4f}",
                f"{worst_over:.5f}",
                f"{narrow:,.0f}",
            ]
        )
    _table("Offset trails (time: best of 3 runs per field, coverage metrics not timed)", head, rows)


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
        "offset loops+centre",
        "offset m",
        "offset turns",
        "offset heading",
    ]
    rows = []
    for label, (_, poly) in zip(F2C_NAMES, fields):
        sw, f_len, f_turns, f_head = F2C_REFERENCE[label]
        z = zigzag_trails(poly, W)
        o = offset_trails(poly, W)
        zl, zt, zh = _totals(z)
        ol, ot, oh = _totals(o)
        passes = sum(len(t.coords) // 2 for t in z.trails)
        n_loop = sum(t.kind == "loop" for t in o.trails)
        rows.append(
            [
                label,
                f"{poly.area:,.0f}",
                str(sw),
                f"{f_len:,}",
                str(f_turns),
                f"{f_head}π",
                f"{passes} ({len(z.trails)} trails)",
                f"{zl:,.0f}",
                str(zt),
                f"{zh / math.pi:.1f}π",
                f"{n_loop}+{len(o.trails) - n_loop}",
                f"{ol:,.0f}",
                str(ot),
                f"{oh / math.pi:.1f}π",
            ]
        )
    _table(
        "Fields2Cover test fields: Fields2Cover 2.1.0 boustrophedon (headland, swaths, Dubins turns) vs ours",
        head,
        rows,
    )
    print(
        "F2C counts one turn per U-turn (π); ours count every vertex turning by more than 15 degrees, so a "
        "square U-turn is two.\nOur zigzag has no headland loop and straight links; F2C's length includes "
        "its headland and Dubins turns."
    )


def farm_turns_table(fields: list | str) -> None:
    if isinstance(fields, str):
        print(f"\nSample farm: absent ({fields})")
        return
    rows = []
    tot = {"o": [0.0, 0, 0.0], "z": [0.0, 0, 0.0]}
    meets = 0
    n = 0
    for fid, poly in fields:
        if poly.is_empty:
            continue
        o, z = offset_trails(poly, W, field_id=fid), zigzag_trails(poly, W, field_id=fid)
        ol, ot, oh = _totals(o)
        zl, zt, zh = _totals(z)
        for k, v in (("o", (ol, ot, oh)), ("z", (zl, zt, zh))):
            tot[k] = [a + b for a, b in zip(tot[k], v)]
        meets += ot <= 0.5 * zt
        n += 1
        co = coverage_stats(poly, o.trails, W).coverage
        cz = coverage_stats(poly, z.trails, W).coverage
        rows.append(
            [
                fid,
                f"{poly.area:,.0f}",
                str(len(o.trails)),
                str(ot),
                f"{oh / math.pi:.1f}π",
                f"{ol:,.0f}",
                f"{co:.4f}",
                str(len(z.trails)),
                str(zt),
                f"{zh / math.pi:.1f}π",
                f"{zl:,.0f}",
                f"{cz:.4f}",
                f"{ot / zt:.2f}" if zt else "-",
            ]
        )
    head = [
        "field",
        "m²",
        "offset trails",
        "turns",
        "heading",
        "m",
        "coverage",
        "zigzag trails",
        "turns",
        "heading",
        "m",
        "coverage",
        "offset/zigzag turns",
    ]
    _table("Sample farm, per field: offset vs zigzag", head, rows)
    (ol, ot, oh), (zl, zt, zh) = tot["o"], tot["z"]
    print(
        f"\nSample farm totals over {n} fields: offset {ot} turns, {oh / math.pi:.0f}π, {ol:,.0f} m; "
        f"zigzag {zt} turns, {zh / math.pi:.0f}π, {zl:,.0f} m; offset/zigzag turns {ot / max(zt, 1):.2f} "
        f"(target <= 0.5; met on {meets} of {n} fields)"
    )
    # The comparison depends on the baseline: a zigzag that does not search its angle turns more.
    rows = [
        ["offset", str(ot), f"{oh / math.pi:.0f}π", f"{ol:,.0f}", "1.00"],
        ["zigzag, searched angle", str(zt), f"{zh / math.pi:.0f}π", f"{zl:,.0f}", f"{ot / max(zt, 1):.2f}"],
    ]
    for label, ang in (("zigzag, east-west passes", 0.0), ("zigzag, north-south passes", 90.0)):
        fl, ft, fh = 0.0, 0, 0.0
        for fid, poly in fields:
            if not poly.is_empty:
                a, b, c = _totals(zigzag_trails(poly, W, angle=ang, field_id=fid))
                fl, ft, fh = fl + a, ft + b, fh + c
        rows.append([label, str(ft), f"{fh / math.pi:.0f}π", f"{fl:,.0f}", f"{ot / max(ft, 1):.2f}"])
    _table(
        "Sample farm totals by pattern (local UTM frame; the paddies lie on a grid rotated 13 degrees)",
        ["pattern", "turns", "heading", "m", "offset turns / these"],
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
    offset_table(sets)
    f2c_table(f2c)
    farm_turns_table(sets["sample farm"])


if __name__ == "__main__":
    main()
