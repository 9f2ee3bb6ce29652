"""The plugin under the Japanese locale: names, labels, an error, help and the report in Japanese; a
locale without a translation stays English."""

from __future__ import annotations

import re
import subprocess
import sys

import pytest

from tests.farms import mini_farm

from .conftest import ROOT, memory_layer

pytestmark = pytest.mark.qgis


@pytest.fixture
def locale(provider):
    """Sets QGIS's language (locale/userLocale, as QGIS writes it) and loads the plugin's translation
    the way the plugin does; restores both afterwards."""
    from qgis.core import QgsSettings

    import coverage_planner

    settings = QgsSettings()
    before = settings.value("locale/userLocale")
    plugins = []

    def use(lang: str):
        settings.setValue("locale/userLocale", lang)
        plugin = coverage_planner.classFactory(None)  # installs the translation of QGIS's language
        plugins.append(plugin)
        return plugin

    yield use
    for p in plugins:
        p.unload()
    if before is None:
        settings.remove("locale/userLocale")
    else:
        settings.setValue("locale/userLocale", before)


@pytest.fixture(scope="module")
def qm_built():
    """The .qm as `make i18n` builds it from i18n/coverage_planner_ja.ts."""
    proc = subprocess.run(["make", "-s", "i18n"], cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    qm = ROOT / "i18n" / "coverage_planner_ja.qm"
    assert qm.exists() and qm.stat().st_size > 10_000
    return qm


def test_the_ts_file_is_complete():
    proc = subprocess.run([sys.executable, str(ROOT / "scripts" / "update_ts.py"), "--check"], capture_output=True,
                          text=True, timeout=120)
    assert proc.returncode == 0, proc.stdout + proc.stderr


def english(provider) -> dict[str, tuple[str, dict[str, str]]]:
    out = {}
    for a in provider.algorithms():
        fresh = a.create()  # held: its parameter definitions die with it
        out[a.name()] = (fresh.displayName(), {d.name(): d.description() for d in fresh.parameterDefinitions()})
    return out


def test_japanese_names_labels_help_and_an_error(provider, locale, qm_built, run_alg):
    from qgis.core import QgsProcessingException

    en = english(provider)
    plugin = locale("ja_JP")
    assert plugin.translator is not None
    for alg in provider.algorithms():
        fresh = alg.create()  # parameters are made (and translated) when an algorithm is created
        name, labels = en[alg.name()]
        assert fresh.displayName() != name, alg.name()
        for d in fresh.parameterDefinitions():
            assert d.description() != labels[d.name()], (alg.name(), d.name())
    pm = provider.algorithm("planmission").create()
    assert pm.displayName() == "作業全体の計画"
    assert pm.parameterDefinition("SWATH_WIDTH").description() == "散布幅 (m)"
    help_html = pm.shortHelpString()
    assert "全体の計画を 1 回で" in help_html  # resources/help/ja/planmission.md
    assert "<b>UAV の数</b>" in help_html and "パラメータと既定値" in help_html
    assert "Constrained Heterogeneous Vehicle Path Planning" in help_html  # the paper by its title
    fields, obstacles, roads, depot = mini_farm(2)
    fl = memory_layer("Polygon", "EPSG:4326", [g.wkt for _, g in fields])
    rd = memory_layer("LineString", "EPSG:4326", [g.wkt for g, _ in roads], {"highway": [h for _, h in roads]})
    with pytest.raises(QgsProcessingException, match="SPEED は 0 より大きい数値でなければなりません"):
        run_alg("planmission", {"FIELDS": fl, "ROADS": rd, "SPEED": 0.0, "UAV_PATHS": "memory:"})


def test_japanese_core_warnings_and_errors(provider, locale, qm_built, run_alg):
    """The core's own messages (coded, with nested params) reach the log and the error in Japanese."""
    from qgis.core import QgsProcessingException

    locale("ja_JP")
    bowtie = "POLYGON((0 0, 60 60, 60 0, 0 60, 0 0))"
    strip = "POLYGON((100 0, 300 0, 300 3, 100 3, 100 0))"
    fl = memory_layer("Polygon", "EPSG:32654", [bowtie, strip])
    res, fb = run_alg("generatetrails", {"FIELDS": fl, "TRAILS": "memory:"})
    assert any(w.startswith("FIELDS の地物 1: 不正なジオメトリ") for w in fb.warnings), fb.warnings
    narrow = r"圃場 2: 圃場全体（\d+ m²）は散布幅 1 本（6.5 m）より狭く"
    assert any(re.match(narrow, w) for w in fb.warnings), fb.warnings
    fields, obstacles, roads, depot = mini_farm(2)
    fl = memory_layer("Polygon", "EPSG:4326", [g.wkt for _, g in fields])
    rd = memory_layer("LineString", "EPSG:4326", [g.wkt for g, _ in roads], {"highway": ["footway"] * len(roads)})
    with pytest.raises(QgsProcessingException, match=r"^ROADS には \d+ 本の線がありますが、車が走れる種類のものがありま"
                       r"せん（footway \d+）。車両が走るのは .* だけです"):
        run_alg("planmission", {"FIELDS": fl, "ROADS": rd, "UAV_PATHS": "memory:"})


def test_japanese_report_headings(provider, locale, qm_built, run_alg, tmp_path):
    locale("ja_JP")
    fields, obstacles, roads, depot = mini_farm(3)
    fl = memory_layer("Polygon", "EPSG:4326", [g.wkt for _, g in fields])
    rd = memory_layer("LineString", "EPSG:4326", [g.wkt for g, _ in roads], {"highway": [h for _, h in roads]})
    res, fb = run_alg("planmission", {"FIELDS": fl, "ROADS": rd, "PARTITION_POPULATION": 40,
                                      "PARTITION_ITERATIONS": 3, "UAV_POPULATION": 10, "UAV_ITERATIONS": 1,
                                      "UAV_PATHS": "memory:", "REPORT": str(tmp_path / "r.html")})
    html = (tmp_path / "r.html").read_text(encoding="utf-8")
    for heading in ("概要", "地図", "タイムライン", "作業区画ごとの飛行時間（論文の表 III）", "計画チェック"):
        assert f"<h2>{heading}</h2>" in html, heading
    assert "<title>散布作業計画</title>" in html and 'lang="ja"' in html
    assert any(t.startswith("ステップ 1/7") for t in fb.texts), fb.texts


def _styled(output: str, fields: str, values: list):
    """A memory layer of one feature with ``output``'s style applied (the plugin's apply_style)."""
    from qgis.core import QgsExpression, QgsExpressionContext, QgsFeature, QgsVectorLayer

    from coverage_planner.processing.styles import apply_style

    geom = "Polygon" if output == "SUBAREAS" else "Point"
    layer = QgsVectorLayer(f"{geom}?crs=EPSG:4326&{fields}", output, "memory")
    f = QgsFeature(layer.fields())
    f.setAttributes(values)
    assert apply_style(layer, output)
    ctx = QgsExpressionContext()
    ctx.setFeature(f)
    label = QgsExpression(layer.labeling().settings().fieldName).evaluate(ctx)
    return layer, label


def test_styles_and_the_model_speak_japanese(provider, locale):
    """The map labels and legend of the styles, and the model's own labels and stages, under ja_JP."""
    locale("ja_JP")
    _, label = _styled("SUBAREAS", "field=subarea_id:integer&field=visit_order:integer", [3, 2])
    assert label == "作業区画 3（訪問 2 番目）"
    _, label = _styled("SUBAREAS", "field=subarea_id:integer&field=visit_order:integer", [3, None])
    assert label == "作業区画 3"
    stops, _ = _styled("STOPS", "field=subarea_id:integer&field=kind:string&field=arrive_s:double", [1, "takeoff", 5.0])
    assert [(c.value(), c.label()) for c in stops.renderer().categories()] == [("takeoff", "離陸"), ("landing", "着陸")]
    model = provider.algorithm("coveragemission").create()
    children = [model.childAlgorithm(c).description() for c in sorted(model.childAlgorithms())]
    assert children == ["作業区画への分割", "作業区画ごとの UAV 飛行経路の計画",
                        "車両経路の計画 (停車位置、巡回、タイムライン)"]
    outputs = {d.name(): d.description() for d in model.destinationParameterDefinitions()}
    assert all(not v.isascii() for v in outputs.values()), outputs


def test_a_locale_without_a_translation_stays_english(provider, locale):
    plugin = locale("fr_FR")
    assert plugin.translator is None
    pm = provider.algorithm("planmission").create()
    assert pm.displayName() == "Plan the whole mission"
    assert "The whole plan in one call" in pm.shortHelpString()
    _, label = _styled("SUBAREAS", "field=subarea_id:integer&field=visit_order:integer", [3, 2])
    assert label == "Sub-area 3 (visit 2)"
    model = provider.algorithm("coveragemission").create()
    assert model.childAlgorithm("partitionfarm").description() == "Partition the farm into sub-areas"
