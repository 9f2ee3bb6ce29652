"""Loaders for the public data in ../shared/data (read in place, never copied).

Every loader returns shapely geometries in a metric CRS (the file's own when it is
metric, else the UTM zone of its centre) and skips the calling test, with the reason,
when the data is absent. Needs GDAL's Python bindings (Debian's python3-gdal, which
QGIS brings), but no QGIS.
"""

from __future__ import annotations

import json
import os
import zipfile
from dataclasses import dataclass
from pathlib import Path

import pytest
import shapely
from shapely.geometry import LineString, MultiPolygon, Polygon, shape

from coverage_planner.core.geometry import local_frame, polygon_parts

ROOT = Path(__file__).resolve().parents[1]
SHARED = Path(os.environ.get("COVERAGE_PLANNER_SHARED", ROOT.parent / "shared"))
DATA = SHARED / "data"


def data_path(rel: str) -> Path:
    """Path of a file under ../shared/data, or skip the test saying what is missing."""
    p = DATA / rel
    if not p.exists():
        pytest.skip(f"real data not available: {p} is missing (CI has ../shared; see tests/README)")
    return p


@dataclass(frozen=True)
class RealField:
    name: str  # data set / feature id
    polygon: Polygon  # metric, inner rings kept (treat them as obstacles)
    crs: str  # the metric CRS of ``polygon``


def _ogr_polygons(path: str, layer: str | None = None) -> tuple[list[tuple[str, object]], str]:
    from osgeo import ogr, osr

    ds = ogr.Open(path)
    if ds is None:
        raise RuntimeError(f"GDAL cannot open {path}")
    lyr = ds.GetLayerByName(layer) if layer else ds.GetLayer(0)
    srs = lyr.GetSpatialRef()
    if srs is not None:
        srs.AutoIdentifyEPSG()
        code = srs.GetAuthorityCode(None)
        crs = f"EPSG:{code}" if code else srs.ExportToWkt()
    else:
        crs = "EPSG:4326"
    out = []
    for f in lyr:
        g = f.GetGeometryRef()
        if g is None:
            continue
        g2 = shapely.from_wkb(bytes(g.ExportToIsoWkb()))
        out.append((str(f.GetFID()), shapely.force_2d(g2)))
    del osr
    return out, crs


def _to_metric(items: list[tuple[str, object]], crs: str, dataset: str) -> list[RealField]:
    frame = local_frame(crs, [g for _, g in items])
    res: list[RealField] = []
    for fid, g in items:
        gl = frame.to_local(g)
        if not gl.is_valid:
            gl = shapely.make_valid(gl)
        for k, p in enumerate(polygon_parts(gl)):
            name = f"{dataset}:{fid}" + (f".{k}" if k else "")
            res.append(RealField(name, p, frame.local_crs.to_string()))
    return res


def fields2cover() -> list[RealField]:
    """The four Fields2Cover test fields: test1.xml, test.json, test_2_cell.json[0], [1]."""
    out: list[RealField] = []
    import xml.etree.ElementTree as ET

    xml = data_path("fields2cover/test1.xml")
    ns = {"gml": "http://www.opengis.net/gml"}
    ring = ET.parse(xml).getroot().find("Field/geometry/gml:Polygon", ns)
    coords = ring.find(".//gml:outerBoundaryIs//gml:coordinates", ns).text.split()
    # The file writes lon,lat pairs (ETRS89, EPSG:4258); read them as lon/lat.
    pts = [tuple(map(float, c.split(",")[:2])) for c in coords]
    out += _to_metric([("0", Polygon(pts))], "OGC:CRS84", "test1.xml")
    for name in ("test.json", "test_2_cell.json"):
        p = data_path(f"fields2cover/{name}")
        doc = json.loads(p.read_text())
        feats = doc["features"] if "features" in doc else [doc]
        geoms = [(str(i), shapely.force_2d(shape(f["geometry"]))) for i, f in enumerate(feats)]
        out += _to_metric(geoms, "EPSG:4326", name)
    return out


def fiboa(name: str) -> list[RealField]:
    """100 fields of fiboa's de_sh (Schleswig-Holstein) or dk (Denmark) test data."""
    if name == "de_sh":
        z = data_path("fiboa/de_sh/Feldbloecke_2026_GPKG.zip")
        inner = [n for n in zipfile.ZipFile(z).namelist() if n.endswith(".gpkg")][0]
        items, crs = _ogr_polygons(f"/vsizip/{z}/{inner}")
    elif name == "dk":
        z = data_path("fiboa/dk/Marker_2026.zip")
        inner = [n for n in zipfile.ZipFile(z).namelist() if n.endswith(".shp")][0]
        items, crs = _ogr_polygons(f"/vsizip/{z}/{inner}")
    else:
        raise ValueError(name)
    return _to_metric(items, crs, name)


def bayreuth_farmland() -> tuple[list[RealField], str]:
    """The 162 landuse=farmland polygons north of Bayreuth, in UTM 32N."""
    p = data_path("graphhopper_osm/north_bayreuth_farmland.geojson")
    doc = json.loads(p.read_text())
    items = [(str(f.get("id", i)), shapely.force_2d(shape(f["geometry"]))) for i, f in enumerate(doc["features"])]
    fields = _to_metric(items, "EPSG:4326", "bayreuth")
    return fields, fields[0].crs


def bayreuth_roads_path() -> str:
    """GDAL path of the OSM file (read it with the OSM driver, layer 'lines')."""
    return f"/vsigzip/{data_path('graphhopper_osm/north-bayreuth.osm.gz')}"


def bayreuth_roads(to_crs: str) -> list[tuple[LineString, str]]:
    """The OSM highway lines as (LineString in ``to_crs``, highway tag)."""
    from osgeo import ogr
    from pyproj import Transformer

    ds = ogr.Open(bayreuth_roads_path())
    lyr = ds.GetLayerByName("lines")
    tr = Transformer.from_crs("EPSG:4326", to_crs, always_xy=True)
    out = []
    for f in lyr:
        hw = f.GetField("highway")
        g = f.GetGeometryRef()
        if not hw or g is None:
            continue
        line = shapely.force_2d(shapely.from_wkb(bytes(g.ExportToIsoWkb())))
        line = shapely.transform(line, lambda xy: __import__("numpy").column_stack(tr.transform(xy[:, 0], xy[:, 1])))
        out.append((line, hw))
    return out


def multipolygon(fields: list[RealField]) -> MultiPolygon:
    return MultiPolygon([f.polygon for f in fields])
