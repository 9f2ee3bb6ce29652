"""Road graph: noding, classes, cleaning, densification, shortest paths, snapping, errors."""

from __future__ import annotations

import heapq
import math

import numpy as np
import pytest
from shapely.geometry import LineString, MultiLineString, Point

from coverage_planner.core.errors import GeometryError, RoadError
from coverage_planner.core.roads import build_road_graph, check_reachable


def _node_at(g, xy, tol=1e-6):
    n, d = g.snap([xy])
    assert d[0] < tol, f"no node at {xy} (nearest {d[0]:.3f} m)"
    return int(n[0])


def _dist(g, a, b):
    dist, _ = g.dijkstra([a])
    return float(dist[0, b])


# ---------------------------------------------------------------------- noding


def test_lines_join_at_shared_vertex_only():
    # A T-junction through a shared interior vertex, and a line crossing without one.
    roads = [
        (LineString([(0, 0), (100, 0), (200, 0)]), "track"),
        (LineString([(100, 0), (100, 100)]), "track"),
        (LineString([(150, -50), (150, 50)]), "residential"),  # crosses, no shared vertex
    ]
    g = build_road_graph(roads, max_spacing=1000)
    a, b, c = _node_at(g, (0, 0)), _node_at(g, (100, 100)), _node_at(g, (150, 50))
    assert _dist(g, a, b) == pytest.approx(200.0)
    assert not math.isfinite(_dist(g, a, c))  # a bridge, as OSM routers read it
    assert g.stats.components == 2
    assert g.stats.crossings_added == 0


def test_node_at_crossings_joins_hand_drawn_tracks():
    roads = [
        (LineString([(0, 0), (200, 0)]), None),
        (LineString([(150, -50), (150, 50)]), None),
    ]
    g = build_road_graph(roads, node_at_crossings=True, max_spacing=1000)
    assert g.stats.crossings_added == 2  # one vertex inserted in each line
    x = _node_at(g, (150, 0))
    assert g.matrix[x].nnz == 4
    assert _dist(g, _node_at(g, (0, 0)), _node_at(g, (150, 50))) == pytest.approx(200.0)
    assert g.stats.components == 1


def test_vertices_within_tolerance_merge():
    roads = [
        (LineString([(0, 0), (100, 0)]), "track"),
        (LineString([(100.004, 0.003), (100, 80)]), "track"),  # 5 mm off the end: snapped in QGIS
    ]
    g = build_road_graph(roads, max_spacing=1000)
    assert g.stats.components == 1
    assert g.n_nodes == 3


# ---------------------------------------------------------------------- classes


def test_footway_excluded_and_counted():
    roads = [
        (LineString([(0, 0), (100, 0)]), "track"),
        (LineString([(100, 0), (200, 0)]), "footway"),
        (LineString([(200, 0), (300, 0)]), "service"),
        (LineString([(300, 0), (300, 50)]), "cycleway"),
    ]
    g = build_road_graph(roads, max_spacing=1000)
    assert g.stats.excluded == {"cycleway": 1, "footway": 1}
    assert g.stats.lines_drivable == 2
    assert g.stats.length_m == pytest.approx(200.0)
    assert g.stats.components == 2  # the footway was the only link


def test_drivable_list_is_a_parameter():
    roads = [(LineString([(0, 0), (100, 0)]), "path"), (LineString([(100, 0), (200, 0)]), "track")]
    g = build_road_graph(roads, drivable={"path", "track"}, max_spacing=1000)
    assert g.stats.length_m == pytest.approx(200.0)
    assert g.stats.components == 1


def test_untagged_lines_auto():
    # A hand-drawn layer without classes: every line is a road.
    g = build_road_graph([(LineString([(0, 0), (50, 0)]), None), (LineString([(50, 0), (50, 9)]), "")])
    assert g.stats.untagged_drivable and g.stats.length_m == pytest.approx(59.0)
    # An OSM layer: a line without highway (a stream) is not.
    g = build_road_graph([(LineString([(0, 0), (50, 0)]), None), (LineString([(50, 0), (50, 9)]), "track")])
    assert not g.stats.untagged_drivable and g.stats.length_m == pytest.approx(9.0)
    assert g.stats.excluded == {"(none)": 1}


def test_motorway_driven_but_not_parked_on():
    roads = [
        (LineString([(0, 0), (100, 0), (200, 0)]), "motorway"),
        (LineString([(100, 0), (100, 60)]), "track"),
    ]
    g = build_road_graph(roads, max_spacing=25)
    on_mw = np.isclose(g.xy[:, 1], 0.0) & ~np.isclose(g.xy[:, 0], 100.0)
    assert on_mw.sum() == 9 - 1  # nodes every 25 m over 200 m, less the junction
    assert not g.parking[on_mw].any()
    assert g.parking[_node_at(g, (100, 0))]  # the junction is on the track
    assert _dist(g, _node_at(g, (0, 0)), _node_at(g, (200, 0))) == pytest.approx(200.0)
    n, d = g.snap([(10, 1)], parking_only=True)
    assert g.point(int(n[0])) == pytest.approx((100.0, 0.0))
    assert d[0] == pytest.approx(math.hypot(90, 1))


# ---------------------------------------------------------------------- cleaning


def test_duplicates_and_zero_length_removed():
    roads = [
        (LineString([(0, 0), (0, 0), (100, 0)]), "track"),  # repeated vertex
        (LineString([(100, 0), (0, 0)]), "track"),  # the same road drawn backwards
        (LineString([(100, 0), (100, 0)]), "track"),  # a zero-length line
        (LineString([(0, 0, 5), (0, 30, 7)]), "track"),  # with Z
    ]
    g = build_road_graph(roads, max_spacing=1000)
    assert g.stats.zero_length_removed == 2
    assert g.stats.duplicates_removed == 1
    assert g.stats.edges == 2
    assert g.stats.length_m == pytest.approx(130.0)
    assert g.xy.shape[1] == 2


def test_multilinestring_parts_and_non_lines():
    g = build_road_graph([(MultiLineString([[(0, 0), (10, 0)], [(10, 0), (10, 10)]]), "track")])
    assert g.stats.length_m == pytest.approx(20.0) and g.stats.components == 1
    with pytest.raises(GeometryError, match="ROADS feature 1 is a Point, not a line"):
        build_road_graph([(LineString([(0, 0), (1, 0)]), "track"), (Point(3, 3), "track")])


# ---------------------------------------------------------------------- densification


@pytest.mark.parametrize("length,spacing,pieces", [(100.0, 25.0, 4), (30.0, 25.0, 2), (25.0, 25.0, 1),
                                                   (101.0, 25.0, 5), (7.0, 2.0, 4)])
def test_densification(length, spacing, pieces):
    g = build_road_graph([(LineString([(0, 0), (length, 0)]), "track")], max_spacing=spacing)
    assert g.n_nodes == pieces + 1
    assert g.stats.densified_nodes == pieces - 1
    _, _, w = g.edges()
    assert w.max() <= spacing + 1e-9
    assert np.allclose(w, length / pieces)
    assert g.stats.length_m == pytest.approx(length)
    assert g.parking.all()
    xs = np.sort(g.xy[:, 0])
    assert np.allclose(np.diff(xs), length / pieces)


def test_densified_graph_keeps_distances():
    roads = [
        (LineString([(0, 0), (300, 0), (300, 170)]), "track"),
        (LineString([(300, 0), (520, 40)]), "track"),
    ]
    coarse = build_road_graph(roads, max_spacing=1e6)
    fine = build_road_graph(roads, max_spacing=25)
    for p, q in [((0, 0), (300, 170)), ((0, 0), (520, 40)), ((300, 170), (520, 40))]:
        assert _dist(fine, _node_at(fine, p), _node_at(fine, q)) == pytest.approx(
            _dist(coarse, _node_at(coarse, p), _node_at(coarse, q))
        )
    _, _, w = fine.edges()
    assert w.max() <= 25 + 1e-9


# ---------------------------------------------------------------------- shortest paths


def _random_roads(rng, n_pts=14, n_lines=24):
    pts = rng.uniform(0, 1000, size=(n_pts, 2)).round(1)
    roads = []
    for _ in range(n_lines):
        k = rng.integers(2, 4)
        idx = rng.choice(n_pts, size=k, replace=False)
        roads.append((LineString(pts[idx]), "track"))
    return pts, roads


def _plain_dijkstra(adj, s):
    dist = {s: 0.0}
    heap = [(0.0, s)]
    while heap:
        d, u = heapq.heappop(heap)
        if d > dist[u]:
            continue
        for v, w in adj.get(u, ()):
            nd = d + w
            if nd < dist.get(v, math.inf):
                dist[v] = nd
                heapq.heappush(heap, (nd, v))
    return dist


@pytest.mark.parametrize("seed", range(6))
def test_shortest_paths_match_plain_dijkstra(seed):
    rng = np.random.default_rng(seed)
    pts, roads = _random_roads(rng)
    adj: dict[tuple, list] = {}
    for line, _ in roads:
        c = list(line.coords)
        for p, q in zip(c[:-1], c[1:]):
            w = math.dist(p, q)
            adj.setdefault(p, []).append((q, w))
            adj.setdefault(q, []).append((p, w))
    g = build_road_graph(roads, max_spacing=40.0)
    verts = sorted(adj)
    for s in verts[:5]:
        ref = _plain_dijkstra(adj, s)
        a = _node_at(g, s)
        dist, pred = g.dijkstra([a])
        for t in verts:
            b = _node_at(g, t)
            want = ref.get(t, math.inf)
            got = float(dist[0, b])
            if not math.isfinite(want):
                assert not math.isfinite(got)
                continue
            assert got == pytest.approx(want, abs=1e-6)
            path = g.path(a, b)
            assert path.length == pytest.approx(want, abs=1e-6)
            assert path.coords[0] == pytest.approx(s) and path.coords[-1] == pytest.approx(t)
            seg = sum(math.dist(p, q) for p, q in zip(path.coords[:-1], path.coords[1:]))
            assert seg == pytest.approx(want, abs=1e-6)
            for u, v in zip(path.nodes[:-1], path.nodes[1:]):
                assert g.matrix[u, v] > 0  # every step is an edge of the graph


def test_path_between_pieces_raises():
    g = build_road_graph([
        (LineString([(0, 0), (10, 0)]), "track"),
        (LineString([(50, 0), (60, 0)]), "track"),
    ])
    with pytest.raises(RoadError, match="separate pieces"):
        g.path(_node_at(g, (0, 0)), _node_at(g, (60, 0)))


# ---------------------------------------------------------------------- snapping, components


def test_snap_matches_brute_force():
    rng = np.random.default_rng(3)
    _, roads = _random_roads(rng)
    g = build_road_graph(roads, max_spacing=30.0)
    q = rng.uniform(-100, 1100, size=(50, 2))
    nodes, d = g.snap(q)
    brute = np.hypot(q[:, None, 0] - g.xy[None, :, 0], q[:, None, 1] - g.xy[None, :, 1])
    assert np.allclose(d, brute.min(axis=1))
    assert np.allclose(brute[np.arange(len(q)), nodes], d)
    lab = g.largest_component
    nodes_c, d_c = g.snap(q, component=lab)
    assert (g.component[nodes_c] == lab).all()
    mask = g.component == lab
    assert np.allclose(d_c, brute[:, mask].min(axis=1))
    within = g.nodes_within((500.0, 500.0), 200.0)
    assert set(within) == set(np.flatnonzero(np.hypot(*(g.xy - 500.0).T) <= 200.0))


def test_components_and_lengths():
    roads = [
        (LineString([(0, 0), (100, 0)]), "track"),
        (LineString([(100, 0), (100, 100)]), "track"),
        (LineString([(500, 0), (530, 0)]), "track"),
    ]
    g = build_road_graph(roads)
    assert g.stats.components == 2
    assert sorted(g.component_length.tolist()) == pytest.approx([30.0, 200.0])
    assert g.stats.largest_share == pytest.approx(200.0 / 230.0)
    depot = _node_at(g, (0, 0))
    check_reachable(g, depot, {1: [_node_at(g, (100, 100))]})
    with pytest.raises(RoadError, match=r"cannot reach sub-areas 4, 9 from the depot.*0\.0 km.*0\.2 km"):
        check_reachable(g, depot, {4: [_node_at(g, (500, 0))], 9: [_node_at(g, (530, 0))], 2: [depot]})


# ---------------------------------------------------------------------- errors


def test_no_drivable_road_message():
    roads = [(LineString([(0, 0), (1, 0)]), "footway")] * 7 + [(LineString([(0, 0), (0, 1)]), "path")] * 5
    with pytest.raises(RoadError) as e:
        build_road_graph(roads)
    msg = str(e.value)
    assert msg.startswith("ROADS has 12 lines but none of a drivable class (footway 7, path 5)")
    assert "track" in msg


def test_empty_layer_message():
    with pytest.raises(RoadError, match="ROADS has 0 lines"):
        build_road_graph([])
