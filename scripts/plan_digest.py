"""Digests of plans, to prove that a change of code changed no plan.

    .venv/bin/python scripts/plan_digest.py layers out/demo/*.gpkg   # one digest per layer file
    .venv/bin/python scripts/plan_digest.py trails                   # generatetrails' rows per data set

``layers`` reads each file with OGR (not with the code that wrote it) and hashes every
feature in fid order: its geometry as ISO WKB (M values included) and its attribute values.
The GeoPackage bytes themselves carry timestamps, so they are not compared.

``trails`` runs the trail stage behind ``generatetrails`` (``core.pipeline.run_trails``, offset
and zigzag) on the sample farm and on every shared data set in ../shared/data, in the data
set's own CRS, and hashes the rows (geometry WKB and attributes).
"""

from __future__ import annotations

import hashlib
import json
import sys
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def layer_digest(path: str) -> str:
    """sha256 (first 16 hex digits) of a layer's features as OGR reads them, and their count."""
    from osgeo import ogr

    ds = ogr.Open(path)
    if ds is None:
        raise SystemExit(f"OGR cannot open {path}")
    lyr = ds.GetLayer(0)
    h = hashlib.sha256()
    feats = sorted(lyr, key=lambda f: f.GetFID())
    for f in feats:
        g = f.GetGeometryRef()
        h.update(bytes(g.ExportToIsoWkb()) if g is not None else b"-")
        h.update(repr([f.GetField(i) for i in range(f.GetFieldCount())]).encode())
    return f"{h.hexdigest()[:16]} ({len(feats)} features)"


def rows_digest(rows) -> str:
    import shapely

    h = hashlib.sha256()
    for r in rows:
        h.update(shapely.to_wkb(r.geometry))
        h.update(repr(sorted(r.attributes.items())).encode())
    return f"{h.hexdigest()[:16]} ({len(rows)} trails)"


def _ogr_features(path: str) -> tuple[list, str]:
    import shapely
    from osgeo import ogr

    ds = ogr.Open(path)
    lyr = ds.GetLayer(0)
    srs = lyr.GetSpatialRef()
    srs.AutoIdentifyEPSG()
    code = srs.GetAuthorityCode(None)
    crs = f"EPSG:{code}" if code else srs.ExportToWkt()
    out = []
    for f in lyr:
        g = f.GetGeometryRef()
        if g is not None:
            out.append((f.GetFID(), shapely.force_2d(shapely.from_wkb(bytes(g.ExportToIsoWkb())))))
    return out, crs


def data_sets() -> list[tuple[str, list, list, str]]:
    """(name, fields, obstacles, crs) of the sample farm and every shared data set found."""
    from shapely.geometry import Polygon, shape

    farm = ROOT / "tests" / "data" / "sample_farm"
    fields, crs = _ogr_features(str(farm / "fields.geojson"))
    obstacles, _ = _ogr_features(str(farm / "obstacles.geojson"))
    out = [("sample farm", fields, obstacles, crs)]
    shared = ROOT.parent / "shared" / "data"
    f2c = shared / "fields2cover"
    if (f2c / "test.json").exists():
        import xml.etree.ElementTree as ET

        ns = {"gml": "http://www.opengis.net/gml"}
        ring = ET.parse(f2c / "test1.xml").getroot().find("Field/geometry/gml:Polygon", ns)
        coords = ring.find(".//gml:outerBoundaryIs//gml:coordinates", ns).text.split()
        out.append(("fields2cover test1.xml", [(0, Polygon([tuple(map(float, c.split(",")[:2])) for c in coords]))],
                    [], "OGC:CRS84"))
        for name in ("test.json", "test_2_cell.json"):
            doc = json.loads((f2c / name).read_text())
            feats = doc["features"] if "features" in doc else [doc]
            out.append((f"fields2cover {name}", [(i, shape(f["geometry"])) for i, f in enumerate(feats)], [],
                        "EPSG:4326"))
    for name, rel, ext in (("fiboa de_sh", "fiboa/de_sh/Feldbloecke_2026_GPKG.zip", ".gpkg"),
                           ("fiboa dk", "fiboa/dk/Marker_2026.zip", ".shp")):
        z = shared / rel
        if z.exists():
            inner = [n for n in zipfile.ZipFile(z).namelist() if n.endswith(ext)][0]
            feats, crs = _ogr_features(f"/vsizip/{z}/{inner}")
            out.append((name, feats, [], crs))
    bay = shared / "graphhopper_osm" / "north_bayreuth_farmland.geojson"
    if bay.exists():
        feats, crs = _ogr_features(str(bay))
        out.append(("bayreuth farmland", feats, [], crs))
    return out


def trails_digests() -> None:
    from coverage_planner.core.pipeline import run_trails

    for name, fields, obstacles, crs in data_sets():
        for pattern in ("offset", "zigzag"):
            res = run_trails(fields, obstacles, crs=crs, swath_width=6.5, pattern=pattern)
            print(f"{name:28s} {pattern:7s} {rows_digest(res.rows)}")


def main(argv: list[str]) -> None:
    if len(argv) >= 2 and argv[0] == "layers":
        for p in argv[1:]:
            print(f"{Path(p).name:20s} {layer_digest(p)}")
    elif argv == ["trails"]:
        trails_digests()
    else:
        raise SystemExit(__doc__)


if __name__ == "__main__":
    main(sys.argv[1:])
