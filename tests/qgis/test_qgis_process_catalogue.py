"""The catalogue through headless qgis_process (a subset: each run starts QGIS), and the same plan
through processing.run and qgis_process (issue 11)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
from qgis.core import QgsCoordinateTransformContext, QgsVectorFileWriter

from .conftest import ROOT
from .test_catalogue import (
    FAST,
    OUTS,
    _bowtie,
    _depot_far,
    _narrow_only,
    _no_crs,
    _obstacle_over_field,
    _roads_far,
    _roads_multi_z,
    _z,
    changed,
    layers,
    mini,
)

pytestmark = [pytest.mark.qgis, pytest.mark.slow]

sys.path.insert(0, str(ROOT / "scripts"))
from plan_digest import layer_digest  # noqa: E402


def to_files(farm, folder: Path) -> dict[str, str]:
    """The farm's layers as GeoPackages, as a batch user has them (a layer without a CRS as a
    shapefile without its .prj: a GeoPackage always records one, 'Undefined geographic SRS')."""
    out = {}
    for key, lyr in layers(farm).items():
        shp = not lyr.crs().isValid()
        path = folder / f"{key.lower()}.{'shp' if shp else 'gpkg'}"
        opts = QgsVectorFileWriter.SaveVectorOptions()
        opts.driverName = "ESRI Shapefile" if shp else "GPKG"
        err = QgsVectorFileWriter.writeAsVectorFormatV3(lyr, str(path), QgsCoordinateTransformContext(), opts)
        assert err[0] == QgsVectorFileWriter.WriterError.NoError, err
        if shp:
            path.with_suffix(".prj").unlink(missing_ok=True)
        out[key] = str(path)
    return out


def qgis_process(params: dict, out_dir: Path) -> subprocess.CompletedProcess:
    outs = {k: str(out_dir / f"{k.lower()}.gpkg") for k in OUTS}
    args = [f"{k}={v}" for k, v in {**FAST, "SEED": 1, **params, **outs}.items()]
    return subprocess.run([str(ROOT / "scripts" / "qgis_process"), "--json", "run", "coverageplanner:planmission",
                           "--", *args], capture_output=True, text=True, timeout=600)


CASES = [
    ("empty fields layer", changed(lambda f: setattr(f, "fields", [])), {}, r"FIELDS \('fields'\) has no features"),
    ("fields without a CRS", changed(_no_crs), {}, r"FIELDS \('fields'\) has no CRS"),
    ("K = 0", mini, {"NUM_UAVS": 0}, r"NUM_UAVS must be a whole number of at least 1"),
    ("SPEED = NaN", mini, {"SPEED": "nan"}, r"SPEED"),
    ("depot 50 km away", changed(_depot_far), {}, r"DEPOT is (49|50)\.\d km from the nearest drivable road"),
    ("bow-tie field", changed(_bowtie), {}, None),
    ("Z geometries", changed(_z), {}, None),
    ("roads as MultiLineString Z", changed(_roads_multi_z), {}, None),
    ("obstacle larger than its field", changed(_obstacle_over_field), {}, None),
    ("only a field narrower than one swath", changed(_narrow_only), {}, r"No trail fits in any field"),
    ("roads 5 km from the farm", changed(_roads_far), {}, r"field 1 is [\d,]+ m from the nearest road"),
    ("SWATH_WIDTH = 10⁶ m", mini, {"SWATH_WIDTH": 1e6}, r"SWATH_WIDTH is 1,000,000 m"),
]


@pytest.mark.parametrize("name,make,extra,expect", CASES, ids=[c[0] for c in CASES])
def test_qgis_process_catalogue(tmp_path, name, make, extra, expect):
    src, out = tmp_path / "in", tmp_path / "out"
    src.mkdir()
    out.mkdir()
    proc = qgis_process({**to_files(make(), src), **extra}, out)
    if expect is None:
        assert proc.returncode == 0, proc.stderr[-2000:]
        r = json.loads(proc.stdout[proc.stdout.index("{"):])["results"]
        assert float(r["COVERAGE"]) >= 0.98
    else:
        import re

        assert proc.returncode != 0
        assert re.search(expect, proc.stdout + proc.stderr), (proc.stdout + proc.stderr)[-2000:]
        assert "Traceback" not in proc.stdout + proc.stderr
        assert not list(out.iterdir()), "a failed run wrote files"


def test_processing_run_and_qgis_process_give_identical_layers(run_alg, tmp_path):
    src, a, b = tmp_path / "in", tmp_path / "a", tmp_path / "b"
    for d in (src, a, b):
        d.mkdir()
    files = to_files(mini(), src)
    proc = qgis_process(files, a)
    assert proc.returncode == 0, proc.stderr[-2000:]
    run_alg("planmission", {**FAST, "SEED": 1, **files, **{k: str(b / f"{k.lower()}.gpkg") for k in OUTS}})
    for k in OUTS:
        assert layer_digest(str(a / f"{k.lower()}.gpkg")) == layer_digest(str(b / f"{k.lower()}.gpkg")), k
