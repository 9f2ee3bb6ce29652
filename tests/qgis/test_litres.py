"""APPLICATION_RATE and TANK_VOLUME through planmission (issue 10, item 1): litres on UAV_PATHS and in the report."""

from __future__ import annotations

import pytest
from osgeo import ogr
from qgis.core import QgsProcessingException

from tests.farms import mini_farm

from .test_plan_mission import FAST, layers_of, outputs

pytestmark = pytest.mark.qgis


def _params(tmp_path, **extra):
    fl, ob, rd, dp = layers_of(*mini_farm(4))
    return {"FIELDS": fl, "OBSTACLES": ob, "ROADS": rd, "DEPOT": dp, "SEED": 1, **FAST, **outputs(tmp_path), **extra}


def test_litres_per_sortie_follow_the_rate_and_fit_the_tank(run_alg, tmp_path):
    res, _ = run_alg("planmission", _params(tmp_path, APPLICATION_RATE=30.0, TANK_VOLUME=12.0))
    ds = ogr.Open(res["UAV_PATHS"])  # read back with OGR, not with the code that wrote it
    feats = list(ds.GetLayer(0))
    assert feats
    for f in feats:
        assert f.GetField("litres") == pytest.approx(f.GetField("spray_m") * 6.5 * 30.0 / 10_000, abs=1e-3)
        assert f.GetField("litres") <= 12.0 + 1e-6  # 12 L at 30 L/ha: 615 m a tank
        assert f.GetField("spray_m") <= 12.0 * 10_000 / (30.0 * 6.5) + 1e-3
    text = open(res["REPORT"], encoding="utf-8").read()
    total = sum(f.GetField("litres") for f in feats)
    assert f"Litres: {total:,.1f} L in all" in text  # the sorties table's note


@pytest.mark.parametrize("extra, msg", [
    ({"APPLICATION_RATE": -1.0}, r"APPLICATION_RATE must be 0 \(off\)"),
    ({"TANK_VOLUME": 0.0}, r"TANK_VOLUME must be a number greater than 0"),
    ({"APPLICATION_RATE": 400.0},
     r"APPLICATION_RATE 400 L/ha lets one 16 L tank spray 62 m .* at most 294\.5 L/ha works"),
])
def test_bad_tank_figures_are_named_and_nothing_written(run_alg, tmp_path, extra, msg):
    with pytest.raises(QgsProcessingException, match=msg):
        run_alg("planmission", _params(tmp_path, **extra))
    assert not list(tmp_path.iterdir())


def _longest_sortie(path: str) -> float:
    ds = ogr.Open(path)
    return max(f.GetField("length_m") for f in ds.GetLayer(0))


def test_reserve_shortens_every_sortie(run_alg, tmp_path):
    battery = 0.40 * 15 * 60 * 6.0  # 15 min less a 60 % reserve: 2,160 m
    full, _ = run_alg("planmission", _params(tmp_path / "full", NUM_UAVS=1))
    assert _longest_sortie(full["UAV_PATHS"]) > battery  # without the reserve some sortie flies farther
    res, _ = run_alg("planmission", _params(tmp_path, NUM_UAVS=1, RESERVE=60.0))
    assert _longest_sortie(res["UAV_PATHS"]) <= battery + 1e-3
    assert "60 % kept in reserve" in open(res["REPORT"], encoding="utf-8").read()
    with pytest.raises(QgsProcessingException, match=r"RESERVE must be between 0 and 90 %"):
        run_alg("planmission", _params(tmp_path / "bad", RESERVE=95.0))
