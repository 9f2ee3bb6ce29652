"""The whole pipeline on random farms in random CRSs (issue 11): a checked plan or a documented error.

Random paddies (some with holes and obstacles) around a random grid of farm tracks, drawn in
UTM 54N metres and handed to the planner in EPSG:4326, EPSG:3857 or UTM; the plan checker passes
(plan_mission raises otherwise) or the error is a PlanningError with one of the documented
messages (README, "Troubleshooting").
"""

from __future__ import annotations

import re

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from pyproj import Transformer
from shapely.geometry import LineString, Point, Polygon, box
from shapely.ops import transform

from coverage_planner.core.errors import PlanningError
from coverage_planner.core.pipeline import plan_mission
from tests.unit.test_pipeline import FAST

X0, Y0 = 500_000.0, 4_180_000.0  # UTM 54N
CRSS = ("EPSG:4326", "EPSG:3857", "EPSG:32654")
#: What a random farm may legitimately be refused for (the README's troubleshooting table).
DOCUMENTED = (
    r"field \S+ is [\d,]+ m from the nearest road",  # out of radio range of every road
    r"cannot reach every field from the depot",  # roads in pieces
    r"No trail fits in any field",
)


@st.composite
def grid_farms(draw):
    nx, ny = draw(st.integers(2, 4)), draw(st.integers(2, 3))
    step = draw(st.floats(110, 260))
    xs = [X0 + i * step for i in range(nx)]
    ys = [Y0 + j * step for j in range(ny)]
    roads = []
    for y in ys:  # east-west tracks with a vertex at every crossing
        roads.append((LineString([(x, y) for x in xs]), "track"))
    for x in xs:
        if draw(st.booleans()) or x == xs[0]:
            roads.append((LineString([(x, y) for y in ys]), draw(st.sampled_from(["track", "unclassified"]))))
    fields, obstacles = [], []
    fid = 0
    for i in range(nx - 1):
        for j in range(ny - 1):
            if not draw(st.booleans()):
                continue
            fid += 1
            m = draw(st.floats(6, 20))
            x0, y0, x1, y1 = xs[i] + m, ys[j] + m, xs[i + 1] - m, ys[j + 1] - m
            shell = box(x0, y0, x1, y1)
            if draw(st.booleans()):  # a pond: a hole
                cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
                r = draw(st.floats(4, 15))
                shell = Polygon(shell.exterior.coords, [box(cx - r, cy - r, cx + r, cy + r).exterior.coords])
            fields.append((fid, shell))
            if draw(st.booleans()):  # a shed near a corner: an obstacle
                obstacles.append((fid, box(x0 + 5, y0 + 5, x0 + 17, y0 + 13)))
    if not fields:
        fields.append((1, box(xs[0] + 8, ys[0] + 8, xs[1] - 8, ys[1] - 8)))
    depot = Point(xs[0], ys[0])
    return fields, obstacles, roads, depot


@settings(max_examples=8, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(grid_farms(), st.sampled_from(CRSS), st.integers(0, 2))
def test_random_farms_in_random_crs_plan_or_fail_as_documented(farm, crs, seed):
    fields, obstacles, roads, depot = farm
    tr = Transformer.from_crs("EPSG:32654", crs, always_xy=True).transform

    def to(g):
        return transform(tr, g)

    from dataclasses import replace

    try:
        res = plan_mission([(f, to(g)) for f, g in fields], [(f, to(g)) for f, g in obstacles],
                           [(to(g), h) for g, h in roads], to(depot), crs=crs, settings=replace(FAST, seed=seed))
    except PlanningError as e:
        assert any(re.search(p, str(e)) for p in DOCUMENTED), str(e)
        return
    assert res.check.ok
    assert res.farm.frame.local_crs.to_epsg() == 32654  # planned in ground metres whatever the input CRS
    area = sum(g.area for _, g in fields) - sum(g.area for _, g in obstacles)
    assert abs(res.farm.area - area) <= 0.01 * area + 1.0  # the same ground, whatever the CRS
    fleet = res.settings.fleet
    for p in res.plans.values():
        assert len(p.sorties) <= fleet.num_uavs
        for so in p.sorties:
            assert fleet.sortie_ok(so.spray_length, so.length)


_DIGEST_SCRIPT = """
import hashlib, sys
import shapely
from shapely.geometry import LineString, Point, box
sys.path.insert(0, {root!r})
from coverage_planner.core.pipeline import mission_rows, plan_mission
from tests.unit.test_pipeline import FAST
X0, Y0 = 500_000.0, 4_180_000.0
fields = [(i + 1, box(X0 + i * 95, Y0 + 6, X0 + i * 95 + 90, Y0 + 126)) for i in range(5)]
roads = [(LineString([(X0 - 20, Y0), (X0 + 250, Y0), (X0 + 500, Y0)]), "track"),
         (LineString([(X0 + 250, Y0), (X0 + 250, Y0 - 60)]), "unclassified")]
rows = mission_rows(plan_mission(fields, [(1, box(X0 + 30, Y0 + 30, X0 + 40, Y0 + 40))], roads,
                                 Point(X0 + 250, Y0 - 60), crs="EPSG:32654", settings=FAST))
h = hashlib.sha256()
for k in sorted(rows):
    for r in rows[k]:
        h.update(shapely.to_wkb(r.geometry)); h.update(repr(sorted(r.attributes.items())).encode())
        h.update(repr(r.m).encode())
print(h.hexdigest())
"""


def test_same_plan_whatever_the_hash_seed():
    """No dependence on dict or set order: two interpreters with other string hashes plan alike."""
    import os
    import subprocess
    import sys
    from pathlib import Path

    root = str(Path(__file__).resolve().parents[2])
    out = []
    for seed in ("1", "4242"):
        env = {**os.environ, "PYTHONHASHSEED": seed}
        proc = subprocess.run([sys.executable, "-c", _DIGEST_SCRIPT.format(root=root)], env=env, capture_output=True,
                              text=True, timeout=600)
        assert proc.returncode == 0, proc.stderr[-2000:]
        out.append(proc.stdout.strip().splitlines()[-1])
    assert out[0] == out[1] and len(out[0]) == 64
