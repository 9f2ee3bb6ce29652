"""The catalogue of bad and awkward inputs (issue 11), through processing.run.

Every case ends either in a plan the plan checker accepted (planmission raises when any check
fails, so a returned plan is a checked one) or in a QgsProcessingException whose message names
the layer, the feature and what to change, with nothing written. The README's troubleshooting
table lists the messages; ``test_qgis_process_catalogue`` runs a subset through qgis_process.
"""

from __future__ import annotations

import math
import re
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import pytest
from qgis.core import QgsProcessingException, QgsVectorLayer

from tests.farms import ll, ll_box, ll_line, mini_farm

from .conftest import memory_layer

pytestmark = pytest.mark.qgis

FAST = {"PARTITION_POPULATION": 30, "PARTITION_ITERATIONS": 3, "UAV_POPULATION": 12, "UAV_ITERATIONS": 1,
        "MIQP_TIME_LIMIT_S": 10.0}
OUTS = ("SUBAREAS", "TRAILS", "UAV_PATHS", "CAR_ROUTE", "STOPS")
#: A guard against hangs, not a performance target (those live in make bench): every case here
#: plans a farm of at most a few hectares.
HANG_GUARD_S = 240.0


def wkt_ring(pts) -> str:
    return "(" + ", ".join(f"{x:.9f} {y:.9f}" for x, y in pts) + ")"


def poly_wkt(*rings_xy) -> str:
    """POLYGON WKT in EPSG:4326 from rings given in local metres (tests.farms.ll)."""
    return "POLYGON(" + ", ".join(wkt_ring([ll(x, y) for x, y in r]) for r in rings_xy) + ")"


def rect(x0, y0, x1, y1):
    return [(x0, y0), (x1, y0), (x1, y1), (x0, y1), (x0, y0)]


@dataclass
class Farm:
    """A planmission input: the mini farm (4 paddies on a track) unless a case changes a part."""

    fields: list = field(default_factory=list)  # WKT in EPSG:4326
    fields_type: str = "Polygon"
    fields_crs: str = "EPSG:4326"
    obstacles: list = field(default_factory=list)
    roads: list = field(default_factory=list)  # (WKT, highway)
    roads_type: str = "LineString"
    roads_crs: str = "EPSG:4326"
    depot: str | None = None
    params: dict = field(default_factory=dict)


def mini(n: int = 4) -> Farm:
    fields, obstacles, roads, depot = mini_farm(n)
    return Farm([g.wkt for _, g in fields], obstacles=[g.wkt for _, g in obstacles],
                roads=[(g.wkt, h) for g, h in roads], depot=depot.wkt)


def layers(farm: Farm) -> dict:
    out = {"FIELDS": memory_layer(farm.fields_type, farm.fields_crs, farm.fields, name="paddies"),
           "OBSTACLES": memory_layer("Polygon", "EPSG:4326", farm.obstacles, name="sheds")}
    if farm.roads:
        out["ROADS"] = memory_layer(farm.roads_type, farm.roads_crs, [w for w, _ in farm.roads],
                                    {"highway": [h for _, h in farm.roads]}, name="osm_roads")
    else:
        out["ROADS"] = memory_layer("LineString", "EPSG:4326", [], {}, name="osm_roads")
    if farm.depot is not None:
        out["DEPOT"] = memory_layer("Point", "EPSG:4326", [farm.depot], name="yard")
    return out


@dataclass(frozen=True)
class Case:
    name: str
    farm: Callable[[], Farm]
    expect: str  # "plan", or a regex the error message must match (layer, feature, remedy)
    warn: str = ""  # a regex one warning must match (for plans)
    check: Callable[[dict], None] | None = None


def with_fields(*wkts: str, keep: bool = True, **kw) -> Callable[[], Farm]:
    def make() -> Farm:
        f = mini()
        f.fields = (f.fields if keep else []) + list(wkts)
        for k, v in kw.items():
            setattr(f, k, v)
        return f
    return make


def with_params(**params) -> Callable[[], Farm]:
    def make() -> Farm:
        f = mini(2)
        f.params = params
        return f
    return make


def changed(fn: Callable[[Farm], None], n: int = 4) -> Callable[[], Farm]:
    def make() -> Farm:
        f = mini(n)
        fn(f)
        return f
    return make


def _z(f: Farm) -> None:
    from shapely import wkt as swkt
    from shapely.geometry import Polygon

    f.fields = [Polygon([(x, y, 12.5) for x, y in swkt.loads(w).exterior.coords]).wkt for w in f.fields]
    f.fields_type = "PolygonZ"


def _m(f: Farm) -> None:
    from shapely import wkt as swkt

    out = []
    for w in f.fields:
        pts = ", ".join(f"{x:.9f} {y:.9f} {i}" for i, (x, y) in enumerate(swkt.loads(w).exterior.coords))
        out.append(f"POLYGON M (({pts}))")
    f.fields, f.fields_type = out, "PolygonM"


def _roads_multi_z(f: Farm) -> None:
    from shapely import wkt as swkt

    out = []
    for w, h in f.roads:
        pts = ", ".join(f"{x:.9f} {y:.9f} 400" for x, y in swkt.loads(w).coords)
        out.append((f"MULTILINESTRING Z (({pts}))", h))
    f.roads, f.roads_type = out, "MultiLineStringZ"


def _roads_degenerate(f: Farm) -> None:
    # a duplicated vertex, a zero-length road, a road that loops back to itself, a duplicate road
    a, b, c = ll(-20, 0), ll(190, 0), ll(380, 0)
    f.roads = [
        (f"LINESTRING({a[0]:.9f} {a[1]:.9f}, {b[0]:.9f} {b[1]:.9f}, {b[0]:.9f} {b[1]:.9f}, {c[0]:.9f} {c[1]:.9f})",
         "track"),
        (f"LINESTRING({b[0]:.9f} {b[1]:.9f}, {b[0]:.9f} {b[1]:.9f})", "track"),
        (ll_line((190, 0), (190, -40), (150, -40), (190, 0)).wkt, "unclassified"),
        (ll_line((-20, 0), (190, 0), (380, 0)).wkt, "track"),
    ]
    f.depot = None


def _roads_3857(f: Farm) -> None:
    from pyproj import Transformer
    from shapely import wkt as swkt
    from shapely.ops import transform

    tr = Transformer.from_crs("EPSG:4326", "EPSG:3857", always_xy=True).transform
    f.roads = [(transform(tr, swkt.loads(w)).wkt, h) for w, h in f.roads]
    f.roads_crs = "EPSG:3857"


def _roads_far(f: Farm) -> None:
    f.roads = [(ll_line((-20, -5000), (400, -5000)).wkt, "track")]
    f.depot = None


def _roads_pieces(f: Farm) -> None:
    f.fields.append(ll_box(3000, 5, 3090, 75).wkt)
    f.roads.append((ll_line((2980, 0), (3120, 0)).wkt, "track"))


def _depot_in_field(f: Farm) -> None:
    from shapely.geometry import Point

    f.depot = Point(ll(45, 40)).wkt


def _depot_far(f: Farm) -> None:
    from shapely.geometry import Point

    f.depot = Point(ll(50_000, 0)).wkt


def _obstacle_over_field(f: Farm) -> None:
    f.obstacles = [ll_box(-10, -5, 100, 90).wkt]  # covers paddy 1 (0..90 x 5..75) whole


def _obstacle_outside(f: Farm) -> None:
    f.obstacles = [ll_box(2000, 2000, 2050, 2050).wkt]


def _many_holes(f: Farm) -> None:
    holes = [rect(10 + 14 * i, 10 + 14 * j, 12 + 14 * i, 12 + 14 * j) for i in range(6) for j in range(4)]
    f.fields = [poly_wkt(rect(0, 5, 90, 75), *holes)] + f.fields[1:]


def _hole_touching_shell(f: Farm) -> None:
    f.fields = [poly_wkt(rect(0, 5, 90, 75), [(0, 40), (20, 30), (20, 50), (0, 40)])] + f.fields[1:]


def _spike(f: Farm) -> None:
    f.fields = [poly_wkt([(0, 5), (90, 5), (90, 75), (46, 75), (45, 160), (44, 75), (0, 75), (0, 5)])] + f.fields[1:]


def _duplicate_vertices(f: Farm) -> None:
    f.fields = [poly_wkt([(0, 5), (90, 5), (90, 5), (90, 75), (90, 75), (0, 75), (0, 5)])] + f.fields[1:]


def _bowtie(f: Farm) -> None:
    f.fields = [poly_wkt([(0, 5), (90, 75), (90, 5), (0, 75), (0, 5)])] + f.fields[1:]


def _self_intersecting(f: Farm) -> None:
    # a rectangle whose last edge folds back across the first: a ring that crosses itself
    f.fields = [poly_wkt([(0, 5), (90, 5), (90, 75), (30, 75), (60, -20), (0, 5)])] + f.fields[1:]


def _touching_parts(f: Farm) -> None:
    f.fields = ["MULTIPOLYGON(" + "(" + wkt_ring([ll(x, y) for x, y in rect(0, 5, 45, 75)]) + "), ("
                + wkt_ring([ll(x, y) for x, y in rect(45, 5, 90, 75)]) + "))"] + f.fields[1:]
    f.fields_type = "MultiPolygon"


def _huge_ring(f: Farm) -> None:
    # a round paddy of radius 40 m drawn with 100,000 vertices
    n = 100_000
    pts = [(45 + 40 * math.cos(2 * math.pi * k / n), 45 + 40 * math.sin(2 * math.pi * k / n)) for k in range(n)]
    f.fields = [poly_wkt(pts + [pts[0]])]


def _one_square_metre(f: Farm) -> None:
    f.fields = [ll_box(10, 10, 11, 11).wkt]


def _narrow_only(f: Farm) -> None:
    f.fields = [ll_box(0, 10, 200, 14).wkt]


def _no_crs(f: Farm) -> None:
    f.fields_crs = ""


def _subarea_check(res: dict) -> None:
    assert res["SUBAREA_COUNT"] >= 1 and res["COVERAGE"] >= 0.98


CASES = [
    # --- layers
    Case("empty fields layer", changed(lambda f: setattr(f, "fields", [])),
         r"FIELDS \('paddies'\) has no features: add at least one field polygon"),
    Case("no roads at all", changed(lambda f: setattr(f, "roads", [])),
         r"ROADS \('osm_roads'\) has no features: load the farm's road layer"),
    Case("fields layer without a CRS", changed(_no_crs),
         r"FIELDS \('paddies'\) has no CRS: set it in Layer Properties"),
    Case("roads in another CRS (EPSG:3857)", changed(_roads_3857), "plan"),
    # --- field geometry
    Case("feature with no geometry", with_fields(None), r"FIELDS feature 5 has no geometry: delete the feature"),
    Case("feature with an empty geometry", with_fields("POLYGON EMPTY"),
         r"FIELDS feature 5 has no geometry: delete the feature"),
    Case("bow-tie field", changed(_bowtie), "plan", warn=r"FIELDS feature 1: invalid geometry .* repaired"),
    Case("self-intersecting ring", changed(_self_intersecting), "plan",
         warn=r"FIELDS feature 1: invalid geometry .* repaired"),
    Case("zero-area field", with_fields(poly_wkt([(0, 200), (50, 250), (100, 300), (0, 200)])),
         r"FIELDS feature 5 has no area left after repair .* redraw it"),
    Case("duplicate vertices", changed(_duplicate_vertices), "plan"),
    Case("spike", changed(_spike), "plan", warn=r"narrower than one"),
    Case("touching multipolygon parts", changed(_touching_parts), "plan"),
    Case("hole touching the shell", changed(_hole_touching_shell), "plan"),
    Case("24 holes", changed(_many_holes), "plan"),
    Case("Z geometries", changed(_z), "plan"),
    Case("M geometries", changed(_m), "plan"),
    Case("a field of 100,000 vertices", changed(_huge_ring), "plan"),
    Case("a farm of 1 m²", changed(_one_square_metre),
         r"No trail fits in any field: FIELDS feature 1 \(1 m²\) is narrower than one 6\.5 m swath.*SWATH_WIDTH"),
    Case("only a field narrower than one swath", changed(_narrow_only),
         r"No trail fits in any field: FIELDS feature 1 \(80\d m²\) is narrower than one 6\.5 m swath.*SWATH_WIDTH"),
    Case("a field narrower than one swath among others", with_fields(ll_box(0, 200, 200, 204).wkt), "plan",
         warn=r"narrower than one"),
    # --- obstacles
    Case("obstacle larger than its field", changed(_obstacle_over_field), "plan",
         warn=r"FIELDS feature 1: the obstacles cover it"),
    Case("obstacle outside every field", changed(_obstacle_outside), "plan"),
    # --- roads and depot
    Case("roads as MultiLineString Z", changed(_roads_multi_z), "plan"),
    Case("roads with duplicate nodes, zero-length and self-looping edges", changed(_roads_degenerate), "plan"),
    Case("roads 5 km from the farm", changed(_roads_far),
         r"field 1\b.* m from the nearest (drivable )?road"),
    Case("road network in pieces", changed(_roads_pieces), r"field 5\b.*(piece|reach)"),
    Case("depot inside a field", changed(_depot_in_field), "plan", warn=r"DEPOT lies inside FIELDS feature 1"),
    Case("depot 50 km away", changed(_depot_far),
         r"DEPOT is (49|50)\.\d km from the nearest drivable road of ROADS.*leave DEPOT empty"),
    # --- the fleet
    Case("K = 0", with_params(NUM_UAVS=0), r"NUM_UAVS must be a whole number of at least 1 \(got 0\)"),
    Case("K = 50", with_params(NUM_UAVS=50), "plan", warn=r"stay on the car"),
]
for _name in ("SPEED", "SWATH_WIDTH", "SPRAY_TIME", "FLIGHT_TIME", "COMM_RADIUS"):
    CASES.append(Case(f"{_name} = 0", with_params(**{_name: 0}), rf"{_name} must be .*greater than 0"))
    CASES.append(Case(f"{_name} = -1", with_params(**{_name: -1}), rf"{_name} must be .*greater than 0"))
    CASES.append(Case(f"{_name} = NaN", with_params(**{_name: float("nan")}), rf"{_name} must be"))
CASES += [
    Case("SPEED = 10⁶ m/s", with_params(SPEED=1e6), r"SPEED is 1,000,000 m/s; .*enter SPEED in m/s"),
    Case("SWATH_WIDTH = 10⁶ m", with_params(SWATH_WIDTH=1e6), r"SWATH_WIDTH is 1,000,000 m; .*enter SWATH_WIDTH in m"),
    Case("SPRAY_TIME = 10⁶ min", with_params(SPRAY_TIME=1e6), r"SPRAY_TIME \(1e\+06 min\) cannot exceed FLIGHT_TIME"),
    Case("FLIGHT_TIME = 10⁶ min", with_params(FLIGHT_TIME=1e6),
         r"FLIGHT_TIME is 1,000,000 min; .*enter FLIGHT_TIME in min"),
    Case("COMM_RADIUS = 10⁶ m", with_params(COMM_RADIUS=1e6), "plan"),
]


def _outputs(tmp: Path) -> dict:
    return {**{k: str(tmp / f"{k.lower()}.gpkg") for k in OUTS}, "REPORT": str(tmp / "report.html")}


@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_catalogue(run_alg, tmp_path, case):
    farm = case.farm()
    params = {**layers(farm), "SEED": 1, **FAST, **farm.params}
    outs = _outputs(tmp_path)
    t = time.perf_counter()
    if case.expect == "plan":
        res, fb = run_alg("planmission", {**params, **outs})
        for k in OUTS:
            assert QgsVectorLayer(res[k], k, "ogr").featureCount() > 0, k
        assert res["COVERAGE"] >= 0.98 and res["OVERSPRAY"] <= 0.002
        if case.warn:
            assert any(re.search(case.warn, w) for w in fb.warnings), fb.warnings
        if case.check:
            case.check(res)
    else:
        with pytest.raises(QgsProcessingException, match=case.expect) as err:
            run_alg("planmission", {**params, **outs})
        assert "internal error" not in str(err.value)  # a message for the user, not a bug report
        assert not list(tmp_path.iterdir()), "a failed run wrote files"
    assert time.perf_counter() - t < HANG_GUARD_S


def _plan_ok(run_alg, tmp_path, params) -> tuple[dict, object]:
    res, fb = run_alg("planmission", {"SEED": 1, **FAST, **params, **_outputs(tmp_path)})
    assert res["COVERAGE"] >= 0.98 and res["OVERSPRAY"] <= 0.002
    return res, fb


def test_curved_fields_from_a_gpkg(run_alg, tmp_path_factory):
    """CurvePolygon fields (a GeoPackage drawn with QGIS's arc tools) are planned on their arcs."""
    from osgeo import ogr, osr

    src = tmp_path_factory.mktemp("curved") / "curved.gpkg"
    ds = ogr.GetDriverByName("GPKG").CreateDataSource(str(src))
    srs = osr.SpatialReference()
    srs.ImportFromEPSG(4326)
    lyr = ds.CreateLayer("fields", srs, ogr.wkbCurvePolygon)
    for x in (0, 95):  # two paddies with a round north end (a half disc of radius 45 m)
        (x0, y0), (x1, y1), (xm, ym) = ll(x, 5), ll(x + 90, 5), ll(x + 45, 50)
        feat = ogr.Feature(lyr.GetLayerDefn())
        feat.SetGeometry(ogr.CreateGeometryFromWkt(
            f"CURVEPOLYGON(COMPOUNDCURVE(({x0} {y0}, {x1} {y1}), CIRCULARSTRING({x1} {y1}, {xm} {ym}, {x0} {y0})))"))
        lyr.CreateFeature(feat)
    ds = None
    fields = QgsVectorLayer(f"{src}|layername=fields", "curved", "ogr")
    assert fields.isValid() and fields.featureCount() == 2
    lyr = layers(mini())
    res, _ = _plan_ok(run_alg, tmp_path_factory.mktemp("curved_out"), {"FIELDS": fields, "ROADS": lyr["ROADS"]})
    from qgis.core import QgsCoordinateReferenceSystem, QgsDistanceArea, QgsProject

    da = QgsDistanceArea()  # the ground truth: ellipsoidal area of the curved polygons as QGIS draws them
    da.setSourceCrs(QgsCoordinateReferenceSystem("EPSG:4326"), QgsProject.instance().transformContext())
    da.setEllipsoid("WGS84")
    truth = sum(da.measureArea(f.geometry()) for f in fields.getFeatures())
    area = sum(f["area_m2"] for f in QgsVectorLayer(res["SUBAREAS"], "s", "ogr").getFeatures())
    assert area == pytest.approx(truth, rel=2e-3)


def test_selected_features_only(provider, tmp_path):
    """'Selected features only' in the dialog: only the selected fields are planned."""
    import processing
    from qgis.core import QgsProcessingContext, QgsProcessingFeatureSourceDefinition, QgsProcessingFeedback, QgsProject

    lyr = layers(mini(6))
    fields = lyr["FIELDS"]
    QgsProject.instance().addMapLayer(fields)
    try:
        ids = sorted(f.id() for f in fields.getFeatures())[:2]
        fields.selectByIds(ids)
        src = QgsProcessingFeatureSourceDefinition(fields.id(), True)
        ctx = QgsProcessingContext()
        ctx.setProject(QgsProject.instance())  # what the dialog does: the source names a project layer
        res = processing.run("coverageplanner:planmission", {
            "FIELDS": src, "ROADS": lyr["ROADS"], "DEPOT": lyr["DEPOT"], "SEED": 1, **FAST, **_outputs(tmp_path)},
            context=ctx, feedback=QgsProcessingFeedback())
        area = sum(f["area_m2"] for f in QgsVectorLayer(res["SUBAREAS"], "s", "ogr").getFeatures())
        assert area == pytest.approx(2 * 90 * 70, rel=0.02)
    finally:
        QgsProject.instance().removeMapLayer(fields.id())
