"""What the toolbox and the dialog show: help as written, labels, defaults, tags, decimals, the model."""

from __future__ import annotations

import re
from pathlib import Path
from urllib.parse import urlparse

import pytest

from .conftest import ROOT

pytestmark = pytest.mark.qgis

HELP = ROOT / "resources" / "help"


def algorithms(provider):
    return sorted(provider.algorithms(), key=lambda a: a.name())


def without_tables_and_code(html: str) -> str:
    html = re.sub(r"<table.*?</table>", "", html, flags=re.S)
    return re.sub(r"<code>.*?</code>", "", html, flags=re.S)


def test_the_provider_registers_the_model(provider):
    from qgis.core import QgsApplication

    names = {a.name() for a in provider.algorithms()}
    assert "coveragemission" in names
    alg = QgsApplication.processingRegistry().algorithmById("coverageplanner:coveragemission")
    assert alg is not None and alg.displayName() == "Coverage mission (stage by stage)"
    assert alg.group() == "Coverage planning"
    assert {c.algorithmId() for c in alg.childAlgorithms().values()} == {
        "coverageplanner:partitionfarm", "coverageplanner:planuavpaths", "coverageplanner:routecar"}
    copy = alg.create()
    assert copy.name() == "coveragemission" and len(copy.childAlgorithms()) == 3


def test_every_algorithm_has_a_help_page(provider):
    for alg in algorithms(provider):
        assert (HELP / f"{alg.name()}.md").exists(), alg.name()


_PARAM_ID = re.compile(r"(?<![\w`/.])([A-Z][A-Z0-9_]+)(?![\w`])")


def test_every_parameter_is_described_in_both_languages(provider):
    """Each page, English and Japanese, names every parameter (input or output) of its algorithm by
    its id or its label in that language, and the Japanese page is on par with the English one: the
    same sections and list items, and every parameter the English names."""
    import xml.etree.ElementTree as ET

    from coverage_planner.processing.help import short_label

    ja = {m.findtext("source"): m.findtext("translation") or ""
          for m in ET.parse(ROOT / "i18n" / "coverage_planner_ja.ts").getroot().iter("message")}
    for alg in algorithms(provider):
        defs = alg.parameterDefinitions()
        pages = {lang: (HELP / sub / f"{alg.name()}.md").read_text(encoding="utf-8")
                 for lang, sub in (("en", ""), ("ja", "ja"))}
        for lang, md in pages.items():
            ids = set(_PARAM_ID.findall(md))
            for d in defs:
                label = d.description() if lang == "en" else ja[d.description()]
                assert d.name() in ids or short_label(label) in md, (alg.name(), lang, d.name(), label)
        names = {d.name() for d in defs}
        en_ids, ja_ids = (set(_PARAM_ID.findall(pages[k])) & names for k in ("en", "ja"))
        assert en_ids <= ja_ids, (alg.name(), en_ids - ja_ids)
        for pattern in (r"^## ", r"^- "):
            assert len(re.findall(pattern, pages["en"], re.M)) == len(re.findall(pattern, pages["ja"], re.M)), \
                (alg.name(), pattern)


def test_japanese_lines_join_without_a_space():
    from coverage_planner.processing.help import markdown_to_html

    html = markdown_to_html("飛行、\n散布経路と UAV\nの移動。\nA line\nand the next.", lang="ja")
    assert html == "<h1>飛行、散布経路と UAV の移動。 A line and the next.</h1>".replace("h1", "p")


def test_help_panel_has_no_title_of_its_own_and_no_line_break(provider):
    """The dialog puts the algorithm's name above the help and turns each newline into <br>."""
    for alg in algorithms(provider):
        text = alg.shortHelpString()
        assert text and "\n" not in text, alg.name()
        assert "<h1>" not in text, alg.name()
        assert not text.startswith(f"<h2>{alg.displayName()}"), alg.name()


def test_paragraphs_are_reflowed_as_written(provider):
    """Every paragraph of the page (lines up to a blank line) is one <p>, whatever its line wraps."""
    alg = provider.algorithm("planmission")
    md = (HELP / "planmission.md").read_text(encoding="utf-8")
    first = md.split("\n\n")[1]  # the paragraph after the title: five lines in the file
    assert first.count("\n") >= 3
    html = alg.shortHelpString()
    paragraphs = re.findall(r"<p>(.*?)</p>", html)
    assert any(p.startswith("The whole plan in one call") and "step by step." in p for p in paragraphs)
    blocks = [b for b in md.split("\n\n") if b.strip() and not b.lstrip().startswith(("#", "-"))]
    assert len(paragraphs) <= len(blocks) + 1  # + the reference line


def test_help_names_parameters_by_their_labels(provider):
    from coverage_planner.processing.help import short_label

    for alg in algorithms(provider):
        text = without_tables_and_code(alg.shortHelpString())
        for d in alg.parameterDefinitions():
            text = text.replace(f"<b>{short_label(d.description())}</b>", "")  # a label may hold its id (W1)
        for d in alg.parameterDefinitions():
            assert not re.search(rf"(?<![\w`]){d.name()}(?![\w`])", text), (alg.name(), d.name())
    text = provider.algorithm("planmission").shortHelpString()
    assert "<b>Number of UAVs</b>" in text and "<b>Flight time per battery</b>" in text


def test_help_cites_the_paper_by_title(provider):
    from coverage_planner.processing.help import PAPER_TITLE

    assert "Constrained Heterogeneous Vehicle Path Planning" in PAPER_TITLE
    paper = Path("/work/shared/paper")
    if paper.exists():  # the title is the paper's own
        tex = " ".join(p.read_text(errors="replace") for p in paper.glob("*.txt"))
        assert "Constrained Heterogeneous Vehicle Path Planning" in tex
    for alg in algorithms(provider):
        md = (HELP / f"{alg.name()}.md").read_text(encoding="utf-8")
        if "paper" in md:
            assert PAPER_TITLE in alg.shortHelpString(), alg.name()


def test_help_lists_the_defaults_the_dialog_uses(provider):
    """The table of defaults is made from the parameter definitions the dialog is made from, and
    those are the core's dataclass defaults."""
    from coverage_planner.core.model import CarSpec, Fleet, MissionSettings
    from coverage_planner.processing.help import format_value

    core = {}
    for obj in (Fleet(), CarSpec(), MissionSettings()):
        for k, v in vars(obj).items():
            if isinstance(v, (int, float)) and not isinstance(v, bool):
                core[k.upper()] = v
    for alg in algorithms(provider):
        text = alg.shortHelpString()
        table = re.search(r"<h3>Parameters and defaults</h3><table.*?</table>", text, flags=re.S)
        assert table, alg.name()
        rows = dict(re.findall(r"<td><code>(\w+)</code></td><td>(.*?)</td>", table.group(0)))
        for d in alg.parameterDefinitions():
            if d.isDestination():
                continue
            assert d.name() in rows, (alg.name(), d.name())
            assert rows[d.name()] == format_value(d, d.defaultValue()).replace("&", "&amp;"), (alg.name(), d.name())
            if d.name() in core and alg.name() != "coveragemission":
                assert float(d.defaultValue()) == pytest.approx(core[d.name()]), (alg.name(), d.name())
    rows = dict(re.findall(r"<td><code>(\w+)</code></td><td>(.*?)</td>", provider.algorithm("planmission")
                           .shortHelpString()))
    assert rows["SPEED"] == "6.0" and rows["NUM_UAVS"] == "4" and rows["COMM_RADIUS"] == "500"


def test_help_button_opens_the_rendered_page(provider):
    for alg in algorithms(provider):
        url = alg.helpUrl()
        assert url.startswith("file://"), alg.name()
        path = Path(urlparse(url).path)
        assert path.suffix == ".html" and path.exists(), url
        doc = path.read_text(encoding="utf-8")
        assert doc.count("<h1>") == 1 and f"<h1>{alg.displayName()}</h1>" in doc
        assert alg.shortHelpString() in doc


def test_every_algorithm_is_found_by_a_toolbox_search(provider):
    for alg in algorithms(provider):
        tags = alg.tags()
        for word in ("drone", "UAV", "spraying", "agriculture", "coverage"):
            assert word in tags, (alg.name(), word)


def test_toolbox_search_finds_the_algorithms_by_tag(provider):
    """As the toolbox filters: QgsProcessingToolboxProxyModel matches a search word to tags."""
    from qgis.core import QgsApplication
    from qgis.gui import QgsProcessingToolboxModel, QgsProcessingToolboxProxyModel

    model = QgsProcessingToolboxProxyModel(None, QgsApplication.processingRegistry())

    def shown(parent, found: set[str]) -> set[str]:
        for r in range(model.rowCount(parent)):
            idx = model.index(r, 0, parent)
            alg = model.toolboxModel().algorithmForIndex(model.mapToSource(idx))
            if alg is not None:
                found.add(alg.id())
            shown(idx, found)
        return found

    for word in ("drone", "agriculture"):
        model.setFilterString(word)
        found = shown(model.index(-1, -1), set())
        assert {"coverageplanner:planmission", "coverageplanner:coveragemission"} <= found, (word, found)
    assert QgsProcessingToolboxModel  # imported for the proxy's source model type


def test_numbers_show_sensible_decimals(provider):
    from qgis.core import QgsProcessingParameterNumber

    for alg in algorithms(provider):  # the model's numbers too (scripts/make_model.py copies them)
        for d in alg.parameterDefinitions():
            if isinstance(d, QgsProcessingParameterNumber) and d.dataType() == QgsProcessingParameterNumber.Type.Double:
                dec = d.metadata().get("widget_wrapper", {}).get("decimals")
                assert dec is not None and 0 <= dec <= 2, (alg.name(), d.name(), dec)
    pm = provider.algorithm("planmission")
    got = {n: pm.parameterDefinition(n).metadata()["widget_wrapper"]["decimals"]
           for n in ("SPEED", "SWATH_WIDTH", "COMM_RADIUS", "RESERVE", "SPRAY_TIME")}
    assert got == {"SPEED": 1, "SWATH_WIDTH": 1, "COMM_RADIUS": 0, "RESERVE": 0, "SPRAY_TIME": 1}


def test_output_names_are_short(provider):
    for alg in algorithms(provider):
        for d in alg.destinationParameterDefinitions():
            label = d.description().split(":")[-1]  # a model's outputs are "<child>:<name>"
            assert len(label) <= 24 and "(" not in label, (alg.name(), d.name(), d.description())


def test_decimals_follow_the_unit_so_new_parameters_get_them():
    from coverage_planner.processing.base import decimals_for

    assert decimals_for("ACCELERATION", "UAV acceleration (m/s²)") == 2
    assert decimals_for("CLEARANCE", "Clearance from no-fly areas (m)") == 1
    assert decimals_for("X", "Something without a unit") == 2
