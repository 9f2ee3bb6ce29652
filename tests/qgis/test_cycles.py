"""planmission's CYCLE (issue 14) through Processing: one swap less on two small fields, the bound T* and
its gap in the results, the report's table, and a bad CYCLE named with nothing written."""

from __future__ import annotations

import pytest
from osgeo import ogr

from tests.farms import ll_box, ll_line

from .conftest import assert_fails_writing_nothing
from .test_plan_mission import FAST, layers_of, outputs

pytestmark = pytest.mark.qgis


def _two_small_fields():
    """Two 50 m paddies 900 m apart along one track (no stop within 500 m of both)."""
    fields = [(1, ll_box(0, 20, 50, 70)), (2, ll_box(900, 20, 950, 70))]
    roads = [(ll_line((-100, 0), (1100, 0)), "track")]
    return fields, [], roads, None


def _features(path: str) -> list[dict]:
    ds = ogr.Open(path)  # an independent reader
    lyr = ds.GetLayer(0)
    return [{k: f.GetField(k) for k in f.keys()} for f in lyr]


def test_two_small_fields_fly_as_one_cycle_and_the_paper_setting_keeps_two(run_alg, tmp_path):
    fl, ob, rd, dp = layers_of(*_two_small_fields())
    got = {}
    for cycle in ("subarea", "needed"):
        res, fb = run_alg("planmission", {"FIELDS": fl, "OBSTACLES": ob, "ROADS": rd, "SEED": 1, **FAST,
                                          "CYCLE": cycle, **outputs(tmp_path, cycle)})
        got[cycle] = (res, fb, _features(str(tmp_path / f"subareas{cycle}.gpkg")),
                      _features(str(tmp_path / f"stops{cycle}.gpkg")))
    paper, needed = got["subarea"][0], got["needed"][0]
    assert paper["CYCLE_COUNT"] == 2 and len(got["subarea"][2]) == 2
    assert needed["CYCLE_COUNT"] == 1 and len(got["needed"][2]) == 1  # one sub-area row per battery cycle
    assert len(got["needed"][3]) == 2  # one take-off and one landing stop
    assert needed["MISSION_TIME_S"] < paper["MISSION_TIME_S"] - 0.9 * 5 * 60  # a 5 min swap less, at least
    for res in (paper, needed):
        parts = (res["MISSION_BOUND_S"] + res["GAP_SWAPS_S"] + res["GAP_CAR_ALONE_S"] + res["GAP_TRANSIT_S"]
                 + res["GAP_WAITING_S"])
        assert parts == pytest.approx(res["MISSION_TIME_S"], abs=0.5)  # rounded to 0.1 s each
        assert res["MISSION_OVER_BOUND"] == pytest.approx(res["MISSION_TIME_S"] / res["MISSION_BOUND_S"], rel=1e-3)
    assert any("flown on without a swap: 1 + 2" in m or "flown on without a swap: 2 + 1" in m
               for m in got["needed"][1].infos)
    html = (tmp_path / "reportneeded.html").read_text(encoding="utf-8")
    assert "Mission time against its bound T*" in html and "mission time / T*" in html


def test_an_unknown_cycle_is_refused_writing_nothing(run_alg, tmp_path):
    fl, ob, rd, dp = layers_of(*_two_small_fields())
    outs = {k: v for k, v in outputs(tmp_path).items()}
    assert_fails_writing_nothing(run_alg, "planmission", {"FIELDS": fl, "OBSTACLES": ob, "ROADS": rd, **FAST,
                                                          "CYCLE": "sometimes"}, outs, "CYCLE")
