"""coverageplanner:generatetrails through processing.run, and once through scripts/qgis_process."""

from __future__ import annotations

import json
import subprocess

import pytest
from qgis.core import QgsVectorLayer

from .conftest import FARM, ROOT, assert_fails_writing_nothing, memory_layer

pytestmark = pytest.mark.qgis

# ~120 m x 90 m field near 37.8N 138.9E (EPSG:4326), and a 20 m pump house inside it
LON, LAT = 138.9, 37.8
DX, DY = 1 / 88_000, 1 / 111_000  # degrees per metre, roughly


def lonlat_box(x0, y0, x1, y1):
    return (f"POLYGON(({LON + x0 * DX} {LAT + y0 * DY}, {LON + x1 * DX} {LAT + y0 * DY}, "
            f"{LON + x1 * DX} {LAT + y1 * DY}, {LON + x0 * DX} {LAT + y1 * DY}, {LON + x0 * DX} {LAT + y0 * DY}))")


def read_layer(path):
    lyr = QgsVectorLayer(str(path), "out", "ogr")
    assert lyr.isValid(), path
    return lyr


def test_trails_in_input_crs_inside_the_field(run_alg, tmp_path):
    fields = memory_layer("Polygon", "EPSG:4326", [lonlat_box(0, 0, 120, 90)])
    obstacles = memory_layer("Polygon", "EPSG:4326", [lonlat_box(50, 35, 70, 55)])
    out = tmp_path / "trails.gpkg"
    res, fb = run_alg("generatetrails", {"FIELDS": fields, "OBSTACLES": obstacles, "SWATH_WIDTH": 6.5,
                                         "PATTERN": 0, "TRAILS": str(out)})
    lyr = read_layer(out)
    assert lyr.crs().authid() == "EPSG:4326"
    assert lyr.featureCount() == res["TRAIL_COUNT"] > 5
    names = [f.name() for f in lyr.fields()]
    for want in ("trail_id", "field_fid", "pattern", "length_m", "turns", "turning_rad"):
        assert want in names
    field_geom = next(fields.getFeatures()).geometry()
    obstacle_geom = next(obstacles.getFeatures()).geometry()
    for f in lyr.getFeatures():
        g = f.geometry()
        assert field_geom.contains(g)
        assert not g.intersects(obstacle_geom)
        assert f["pattern"] == "offset"
    assert res["COVERAGE"] >= 0.99
    assert res["OVERSPRAY"] <= 0.002


def test_both_patterns_report_their_metrics(run_alg, tmp_path):
    fields = memory_layer("Polygon", "EPSG:4326", [lonlat_box(0, 0, 150, 100)])
    for k, pattern in enumerate(("offset", "zigzag")):
        out = tmp_path / f"{pattern}.gpkg"
        res, _ = run_alg("generatetrails", {"FIELDS": fields, "PATTERN": k, "TRAILS": str(out)})
        feats = list(read_layer(out).getFeatures())
        assert {f["pattern"] for f in feats} == {pattern}
        assert sum(f["turns"] for f in feats) == res["TOTAL_TURNS"] > 0
        assert sum(f["length_m"] for f in feats) == pytest.approx(res["TOTAL_LENGTH_M"], rel=1e-6)
        # ~15,000 m² at 6.5 m a swath is ~2,300 m of spraying, whatever the pattern
        assert 2000 < res["TOTAL_LENGTH_M"] < 2600
        assert res["COVERAGE"] >= 0.99


def _fails(run_alg, tmp_path, params, match):
    assert_fails_writing_nothing(run_alg, "generatetrails", params, {"TRAILS": str(tmp_path / "never.gpkg")}, match)


def test_bad_input_is_rejected_with_advice(run_alg, tmp_path):
    good = memory_layer("Polygon", "EPSG:4326", [lonlat_box(0, 0, 100, 100)], name="paddies")
    _fails(run_alg, tmp_path, {"FIELDS": memory_layer("Polygon", "EPSG:4326", [], name="empty")},
           "FIELDS .*'empty'.* has no features")
    line = memory_layer("LineString", "EPSG:4326", [f"LINESTRING({LON} {LAT}, {LON + 0.001} {LAT})"], name="roads")
    _fails(run_alg, tmp_path, {"FIELDS": line}, "line layer; this needs a polygon layer")
    nogeom = memory_layer("Polygon", "EPSG:4326", [lonlat_box(0, 0, 100, 100), None])
    _fails(run_alg, tmp_path, {"FIELDS": nogeom}, "FIELDS feature 2 has no geometry")
    collapsed = memory_layer("Polygon", "EPSG:4326", [
        f"POLYGON(({LON} {LAT}, {LON + 0.001} {LAT + 0.001}, {LON + 0.002} {LAT + 0.002}, {LON} {LAT}))"])
    _fails(run_alg, tmp_path, {"FIELDS": collapsed}, "FIELDS feature 1 has no area left")
    _fails(run_alg, tmp_path, {"FIELDS": good, "SWATH_WIDTH": 0}, "SWATH_WIDTH is 0")
    _fails(run_alg, tmp_path, {"FIELDS": good, "SWATH_WIDTH": -2}, "must be greater than 0")
    nocrs = memory_layer("Polygon", "", ["POLYGON((0 0, 100 0, 100 100, 0 100, 0 0))"], name="nocrs")
    _fails(run_alg, tmp_path, {"FIELDS": nocrs}, "has no CRS")


def test_one_awkward_field_does_not_sink_the_layer(run_alg, tmp_path):
    # field 1 fine; field 2 a 4 m wide strip (narrower than a swath); field 3 covered by an obstacle
    fields = memory_layer("Polygon", "EPSG:4326", [lonlat_box(0, 0, 100, 80), lonlat_box(0, 100, 200, 104),
                                                    lonlat_box(300, 0, 340, 40)])
    obstacles = memory_layer("Polygon", "EPSG:4326", [lonlat_box(295, -5, 345, 45)])
    out = tmp_path / "t.gpkg"
    res, fb = run_alg("generatetrails", {"FIELDS": fields, "OBSTACLES": obstacles, "TRAILS": str(out)})
    fids = {f["field_fid"] for f in read_layer(out).getFeatures()}
    assert fids == {1}
    text = "\n".join(fb.warnings)
    assert "2" in text and "narrower" in text
    assert "3" in text
    res2, fb2 = run_alg("generatetrails", {"FIELDS": fields, "OBSTACLES": obstacles, "NARROW_PARTS": 1,
                                           "TRAILS": str(tmp_path / "c.gpkg")})
    fids2 = {f["field_fid"] for f in read_layer(tmp_path / "c.gpkg").getFeatures()}
    assert fids2 == {1, 2}
    # the hint names this algorithm's own parameter, by label and id, once
    hints = [w for w in fb.warnings if "NARROW_PARTS" in w]
    assert len(hints) == 1 and "'Parts narrower than one swath'" in hints[0], fb.warnings
    assert not [w for w in fb2.warnings if "NARROW_PARTS" in w]


@pytest.mark.skipif(not (FARM / "fields.geojson").exists(), reason="sample farm not generated")
def test_scripts_qgis_process_on_the_sample_farm(tmp_path):
    out = tmp_path / "farm_trails.gpkg"
    proc = subprocess.run(
        [str(ROOT / "scripts" / "qgis_process"), "--json", "run", "coverageplanner:generatetrails", "--",
         f"FIELDS={FARM / 'fields.geojson'}", f"OBSTACLES={FARM / 'obstacles.geojson'}",
         "SWATH_WIDTH=6.5", "PATTERN=0", f"TRAILS={out}"],
        capture_output=True, text=True, timeout=600,
    )
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    doc = json.loads(proc.stdout[proc.stdout.index("{"):])
    results = doc["results"]
    lyr = read_layer(out)
    assert lyr.featureCount() == int(results["TRAIL_COUNT"]) > 100
    assert lyr.crs().authid() == "EPSG:4326"
    assert float(results["COVERAGE"]) >= 0.99
    assert float(results["OVERSPRAY"]) <= 0.002
