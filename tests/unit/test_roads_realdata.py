"""The road graph of the real OSM extract north of Bayreuth (GraphHopper's test file).

The file is read as a user's layer would be: GDAL's OSM driver, layer ``lines``, the
``highway`` attribute (tests/datasets.py). The reference figures are computed here from
the raw lines, independently of core/roads.py.
"""

from __future__ import annotations

import heapq
import math
from collections import Counter

import pytest

from coverage_planner.core.roads import build_road_graph
from tests.datasets import bayreuth_roads

pytestmark = pytest.mark.realdata

CRS = "EPSG:32632"  # UTM 32N
CAR_CLASSES = {
    "motorway", "motorway_link", "trunk", "trunk_link", "primary", "primary_link", "secondary",
    "secondary_link", "tertiary", "tertiary_link", "unclassified", "residential", "living_street",
    "service", "track", "road",
}


@pytest.fixture(scope="module")
def roads():
    return bayreuth_roads(CRS)


@pytest.fixture(scope="module")
def graph(roads):
    return build_road_graph(roads)


@pytest.fixture(scope="module")
def plain(roads):
    """Adjacency over exact shared vertices, drivable lines only, duplicate segments once."""
    adj: dict[tuple, dict[tuple, float]] = {}
    for line, hw in roads:
        if hw not in CAR_CLASSES:
            continue
        c = list(line.coords)
        for p, q in zip(c[:-1], c[1:]):
            if p == q:
                continue
            w = math.dist(p, q)
            adj.setdefault(p, {})[q] = min(w, adj.get(p, {}).get(q, math.inf))
            adj.setdefault(q, {})[p] = min(w, adj.get(q, {}).get(p, math.inf))
    return adj


def _components(adj):
    seen: dict[tuple, int] = {}
    comps = []
    for s in adj:
        if s in seen:
            continue
        stack = [s]
        seen[s] = len(comps)
        members = [s]
        while stack:
            u = stack.pop()
            for v in adj[u]:
                if v not in seen:
                    seen[v] = len(comps)
                    stack.append(v)
                    members.append(v)
        comps.append(members)
    return comps


def _dijkstra(adj, s, t):
    dist = {s: 0.0}
    heap = [(0.0, s)]
    while heap:
        d, u = heapq.heappop(heap)
        if u == t:
            return d
        if d > dist[u]:
            continue
        for v, w in adj[u].items():
            nd = d + w
            if nd < dist.get(v, math.inf):
                dist[v] = nd
                heapq.heappush(heap, (nd, v))
    return math.inf


def test_lines_read_as_the_data_says(roads):
    assert len(roads) == 2056
    assert sum(line.length for line, _ in roads) / 1000 == pytest.approx(590, abs=1.0)
    classes = Counter(hw for _, hw in roads)
    assert classes["track"] == 900


def test_graph_sizes(roads, graph, plain):
    st = graph.stats
    drivable = [line for line, hw in roads if hw in CAR_CLASSES]
    assert st.lines_in == 2056
    assert st.lines_drivable == len(drivable)
    assert st.excluded == dict(Counter(hw for _, hw in roads if hw not in CAR_CLASSES))
    assert set(st.excluded) == {"path", "footway", "cycleway", "steps"}
    plain_km = sum(w for u in plain for w in plain[u].values()) / 2 / 1000
    assert st.length_m / 1000 == pytest.approx(plain_km, rel=1e-9)
    assert 500 < st.length_m / 1000 < sum(line.length for line in drivable) / 1000 + 1e-6
    comps = _components(plain)
    assert st.components == len(comps)
    assert st.largest_share > 0.95
    # Every straight piece is at most 25 m after densification.
    _, _, w = graph.edges()
    assert w.max() <= 25.0 + 1e-6
    assert st.parking_nodes < st.nodes  # motorway nodes are not parking spots


def test_shortest_path_matches_plain_dijkstra(graph, plain):
    comps = _components(plain)
    big = max(comps, key=len)
    west = min(big)
    east = max(big)
    north = max(big, key=lambda p: (p[1], p[0]))
    for s, t in [(west, east), (west, north), (north, east)]:
        want = _dijkstra(plain, s, t)
        a, da = graph.snap([s])
        b, db = graph.snap([t])
        assert da[0] < 1e-6 and db[0] < 1e-6
        path = graph.path(int(a[0]), int(b[0]))
        assert path.length == pytest.approx(want, rel=1e-9)
        assert path.coords[0] == pytest.approx(s) and path.coords[-1] == pytest.approx(t)
        assert sum(math.dist(p, q) for p, q in zip(path.coords[:-1], path.coords[1:])) == pytest.approx(want)
        assert want > 5_000  # across the extract, many km


def test_crossing_option_adds_junctions(roads, graph):
    noded = build_road_graph(roads, node_at_crossings=True)
    assert noded.stats.crossings_added > 0
    assert noded.stats.components <= graph.stats.components
    assert noded.stats.length_m == pytest.approx(graph.stats.length_m, rel=1e-6)
