"""PARTITION stage benchmark (paper Sections IV and VII).

For each farm: the paper's count n = ceil(A / (K·A_max)), where the search started and
where it ended, GA time (paper: 7 s for 200 x 15 on a 2.7 GHz i5; target <= 2 s on the
sample farm), the spread of sub-area areas, the largest stop-to-sub-area distance against
the radio radius, feasibility re-checked from scratch (radius + ``check_sorties`` on the
witness sorties), and the offset-trail turns per UAV after our partition against the usual
split into K equal-area parallel strips (paper: 48 -> 16 turns).

Farms: the synthetic sample farm (tests/data/sample_farm, with its drivable roads), the 162
Bayreuth farmland polygons with the OSM roads' parking nodes, and the 100 fiboa de_sh fields
(no roads: the car may park anywhere).

Run: ``PROJ_DATA=/usr/share/proj .venv/bin/python -m bench.bench_partition``
(or ``make bench BENCH=partition``).
"""

from __future__ import annotations

import json
import math
import statistics
import time
from pathlib import Path
from typing import Any, Callable, Sequence

import numpy as np
import shapely
from pyproj import Transformer
from shapely.geometry import shape

from bench.bench_car import _table  # the benches' one table printer
from coverage_planner.core.geometry import polygon_parts, prepare_farm
from coverage_planner.core.model import Fleet, Trail
from coverage_planner.core.partition import PartitionResult, partition_farm, strip_baseline
from coverage_planner.core.roads import build_road_graph
from coverage_planner.core.sorties import check_sorties
from coverage_planner.core.trails import offset_trails, trail_metrics

ROOT = Path(__file__).resolve().parents[1]
SAMPLE = ROOT / "tests" / "data" / "sample_farm"
SAMPLE_CRS = "EPSG:32654"  # the sample farm's README: compute in UTM 54N
NOT_DRIVABLE = {"footway", "path", "cycleway", "steps", "bridleway", "pedestrian"}

Farm = tuple[list[tuple[Any, Any]], np.ndarray | None]  # (field id, sprayable geometry), stop candidates


def _features(name: str) -> list[dict]:
    return json.loads((SAMPLE / name).read_text())["features"]


def sample_farm() -> Farm:
    tr = Transformer.from_crs("EPSG:4326", SAMPLE_CRS, always_xy=True)

    def local(g):
        return shapely.transform(g, lambda xy: np.column_stack(tr.transform(xy[:, 0], xy[:, 1])))

    def layer(name: str) -> list[tuple[Any, Any]]:
        return [(f["properties"]["fid"], local(shape(f["geometry"]))) for f in _features(name)]

    fields = layer("fields.geojson")
    obstacles = layer("obstacles.geojson")
    farm = prepare_farm(fields, obstacles, crs=SAMPLE_CRS)
    lines = _features("roads.geojson")
    roads = [(local(shape(f["geometry"])), f["properties"].get("highway")) for f in lines]
    graph = build_road_graph([(g, hw) for g, hw in roads if hw not in NOT_DRIVABLE])
    area = [(fa.fid, fa.sprayable) for fa in farm.fields if not fa.sprayable.is_empty]
    return area, graph.xy[graph.parking]


def bayreuth() -> Farm:
    from tests import datasets

    fields, crs = datasets.bayreuth_farmland()
    roads = [(g, hw) for g, hw in datasets.bayreuth_roads(crs) if hw not in NOT_DRIVABLE]
    graph = build_road_graph(roads)
    return [(f.name, f.polygon) for f in fields], graph.xy[graph.parking]


def de_sh() -> Farm:
    from tests import datasets

    return [(f.name, f.polygon) for f in datasets.fiboa("de_sh")], None


def _turns(trails: Sequence[Trail]) -> int:
    return sum(trail_metrics(t.coords, t.closed).turns for t in trails)


def _strip_turns(area: list[tuple[Any, Any]], fleet: Fleet) -> list[int]:
    """Offset-trail turns of each of the K strips (one UAV each), trails per field piece."""
    strips = strip_baseline(area, fleet)
    fields = [(fid, g) for fid, g in area]
    tree = shapely.STRtree([g for _, g in fields])
    out = []
    for s in strips:
        turns = 0
        for k in tree.query(s.geometry, predicate="intersects").tolist():
            fid, g = fields[k]
            for piece in polygon_parts(g.intersection(s.geometry)):
                if piece.area > 1e-3:
                    turns += _turns(offset_trails(piece, fleet.swath_width, field_id=fid).trails)
        out.append(turns)
    return out


def _uav_turns(res: PartitionResult, fleet: Fleet) -> list[int]:
    """Turns each UAV flies over the whole farm in the witness sorties (UAV k: sortie k everywhere)."""
    per = [0] * fleet.num_uavs
    for sa, sorties in zip(res.subareas, res.sorties):
        by_id = {t.trail_id: t for t in sa.trails}
        for s in sorties:
            per[s.uav - 1] += _turns([by_id[v.trail_id] for v in s.visits])
    return per


def _recheck(res: PartitionResult, fleet: Fleet, area_total: float) -> tuple[int, float]:
    """(number of sub-areas passing the radius + check_sorties re-check, relative tiling error)."""
    ok = 0
    for sa, stop, sorties in zip(res.subareas, res.stops, res.sorties):
        hull = shapely.get_coordinates(sa.geometry.convex_hull)
        far = float(np.max(np.hypot(hull[:, 0] - stop[0], hull[:, 1] - stop[1])))
        if far <= res.radio_radius + 1e-6 and not check_sorties(sorties, sa.trails, fleet):
            ok += 1
    union = shapely.union_all([s.geometry for s in res.subareas])
    return ok, abs(union.area - area_total) / area_total


def run(name: str, loader: Callable[[], Farm], fleet: Fleet, seed: int = 0) -> tuple | None:
    try:
        area, stops = loader()
    except BaseException as e:  # tests.datasets skips (pytest's Skipped) when ../shared is absent
        if type(e).__name__ == "Skipped":
            print(f"{name}: skipped ({e})")
            return None
        raise
    total = sum(g.area for _, g in area)
    t = time.perf_counter()
    res = partition_farm(area, fleet, stop_candidates=stops, seed=seed)
    wall = time.perf_counter() - t
    ga = sum(r.seconds for r in res.ga_runs)
    areas = np.array([s.area for s in res.subareas])
    ok, tile_err = _recheck(res, fleet, total)
    ours = _uav_turns(res, fleet)
    strips = _strip_turns(area, fleet)
    whole_dry = sum(offset_trails(g, fleet.swath_width, field_id=f).narrow_area for f, g in area)
    single = [r for r in res.ga_runs if r.n > 1]
    first = f"{single[0].seconds:.2f}" if single else "-"
    return (
        name,
        len(area),
        f"{total / 1e6:.3f}",
        "-" if stops is None else len(stops),
        res.n_initial,
        res.n_start,
        res.n_final,
        f"{res.clusters}/{res.groups}",
        len(res.ga_runs),
        first,
        f"{ga:.1f}",
        f"{wall:.1f}",
        f"{100 * areas.std() / areas.mean():.1f}",
        f"{math.sqrt(areas.var()):,.0f}",
        f"{max(s.max_radius for s in res.subareas):.0f}/{res.radio_radius:.0f}",
        f"{ok}/{res.n_final}",
        f"{tile_err:.1e}",
        f"{whole_dry:,.0f}/{res.narrow_area:,.0f}",
        f"{statistics.mean(ours):.0f} ({max(ours)})",
        f"{statistics.mean(strips):.0f} ({max(strips)})",
    )


def main() -> None:
    fleet = Fleet()
    print(
        f"Fleet: K={fleet.num_uavs}, {fleet.speed:g} m/s, swath {fleet.swath_width:g} m, tank "
        f"{fleet.spray_length:,.0f} m, battery {fleet.flight_length:,.0f} m, radio {fleet.comm_radius:g} m; "
        f"K·A_max = {fleet.num_uavs * fleet.max_area_per_uav:,.0f} m². GA 200 x 15 (the paper's), seed 0."
    )
    rows = []
    for name, loader in (("sample farm", sample_farm), ("Bayreuth 162", bayreuth), ("fiboa de_sh", de_sh)):
        row = run(name, loader, fleet)
        if row is not None:
            rows.append(row)
    _table(
        rows,
        (
            "farm", "fields", "km²", "stops", "n paper", "n start", "n final", "clust/grp", "GA runs",
            "1st GA s", "GA s", "total s", "area CV %", "σ(A) m²", "max r/R m", "feasible", "tiling err",
            "dry m² fields/ours",
            "turns/UAV ours (max)", "turns/UAV strips (max)",
        ),
    )
    print(
        "\nn paper = ceil(A / (K·A_max)); n start adds the whole fields' trail-length bound and per-cluster "
        "rounding; GA s sums every GA run (first run: 200 x 15 on the first group); feasible = sub-areas "
        "passing the radius check and check_sorties on the witness sorties; dry m²: area the offset trails "
        "leave unsprayed as narrower than a swath, whole fields vs our sub-areas; turns: offset-trail "
        "vertices turning > 15°, per UAV over the whole farm (ours: UAV k flies sortie k in every "
        "sub-area; strips: UAV k flies strip k)."
    )


if __name__ == "__main__":
    main()
