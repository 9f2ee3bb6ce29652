"""The core's messages are coded, so the QGIS floor can put them in the user's language.

The core cannot call QGIS's translator: every error it raises and every warning or log line it
reports is a :class:`~coverage_planner.core.errors.Text` (a code, the English template and its
params; ``PlanningError.coded`` for errors). These tests read the core's source (so a new English
message cannot slip in uncoded) and translate real messages with the Japanese catalogue.
"""

from __future__ import annotations

import ast
import importlib
import pickle
import pkgutil
import re
import string
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
from shapely.geometry import LineString, Polygon

import coverage_planner.core as core
from coverage_planner.core.errors import InputError, PlanningError, Text, coded, joined, localize

ROOT = Path(__file__).resolve().parents[2]
CORE = ROOT / "coverage_planner" / "core"
JA_TS = ROOT / "i18n" / "coverage_planner_ja.ts"

#: Names of lists the core collects messages in before it reports or raises them.
MESSAGE_LISTS = {"warnings", "notes", "problems", "lines", "stranded", "unreachable", "bad", "stops_bad",
                 "battery", "reasons", "out"}
#: Unit words that are the same in every language ("12 m", "3.5 min").
UNITS = {"min", "km", "m²", "L/ha", "m/s"}


def error_classes() -> dict[str, type]:
    for m in pkgutil.walk_packages(core.__path__, "coverage_planner.core."):
        importlib.import_module(m.name)
    out, stack = {}, [PlanningError]
    while stack:
        c = stack.pop()
        out[c.__name__] = c
        stack.extend(c.__subclasses__())
    return out


def english(node: ast.AST) -> bool:
    """True when ``node`` builds English text in place: a literal, an f-string, a concatenation or
    a ``.format`` / ``"; ".join`` of words (units and separators alone are not English)."""
    if isinstance(node, ast.Constant) and isinstance(node.value, str):
        # words, not parameter names (SWATH_WIDTH, max_subareas), units or pins ("dask[distributed]==1.0")
        words = [w for w in re.findall(r"[A-Za-z][A-Za-z_]+", node.value)
                 if len(w) >= 3 and "_" not in w and not w.isupper() and w not in UNITS]
        return len(words) >= 2 and bool(re.search(r"\s", node.value.strip()))
    if isinstance(node, ast.JoinedStr):
        text = "".join(v.value for v in node.values if isinstance(v, ast.Constant))
        return english(ast.Constant(text))
    if isinstance(node, ast.BinOp) and isinstance(node.op, (ast.Add, ast.Mod)):
        return english(node.left) or english(node.right)
    if isinstance(node, ast.IfExp):
        return english(node.body) or english(node.orelse)
    if isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute):
        base = node.func.value
        if node.func.attr == "format" and english(base):
            return True
        if node.func.attr == "join" and isinstance(base, ast.Constant) and ";" in str(base.value):
            return True  # a list of messages: joined() keeps its parts translatable
    return False


def _name(func: ast.AST) -> str:
    return func.attr if isinstance(func, ast.Attribute) else func.id if isinstance(func, ast.Name) else ""


def core_files() -> list[Path]:
    return sorted(p for p in CORE.rglob("*.py") if p.name != "errors.py")  # errors.py: the mechanism itself


def uncoded_messages() -> list[str]:
    """Where the core builds a message in English without a code (file:line and the source)."""
    classes = error_classes()
    self_coded = {n for n, c in classes.items() if "__init__" in c.__dict__}  # e.g. MissingDependency
    found = []
    for path in core_files():
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in ast.walk(tree):
            if not isinstance(node, ast.Call):
                continue
            fn = _name(node.func)
            args = list(node.args) + [k.value for k in node.keywords]
            where = f"{path.relative_to(ROOT)}:{node.lineno}: {ast.unparse(node)[:110]}"
            if fn in classes:  # an error made from a message, not from a code
                if fn not in self_coded and args:
                    found.append(where)
                elif any(english(a) for a in args):
                    found.append(where)
            elif fn == "coded":
                ok = (len(node.args) >= 2 and isinstance(node.args[0], ast.Constant)
                      and (isinstance(node.args[1], ast.Constant)
                           or (isinstance(node.args[1], ast.Name) and node.args[1].id.endswith("TEMPLATE"))))
                if not ok or any(english(k.value) for k in node.keywords):
                    found.append(where)
            elif fn in ("warn", "info") and isinstance(node.func, ast.Attribute):
                if any(english(a) for a in node.args):
                    found.append(where)
            elif fn in ("append", "extend") and isinstance(node.func, ast.Attribute) \
                    and _name(node.func.value) in MESSAGE_LISTS and node.args:
                a = node.args[0]
                if english(a.elt if isinstance(a, (ast.GeneratorExp, ast.ListComp)) else a):
                    found.append(where)
    return found


def test_the_core_raises_and_reports_only_coded_messages():
    assert uncoded_messages() == []


def test_the_walk_finds_an_uncoded_message(tmp_path, monkeypatch):
    """The walk itself: an uncoded error, warning and coded param are each found."""
    bad = tmp_path / "bad.py"
    bad.write_text(
        "from .errors import InputError, coded\n"
        "def f(progress, warnings, n):\n"
        "    progress.warn(f'sub-area {n}: nothing left to spray')\n"
        "    warnings.append('the car parks far away')\n"
        "    coded('X', 'a {why}', why=f'because it is {n} m wide')\n"
        "    raise InputError(f'FIELDS feature {n} has no geometry.')\n", encoding="utf-8")
    monkeypatch.setattr(sys.modules[__name__], "core_files", lambda: [bad])
    monkeypatch.setattr(sys.modules[__name__], "ROOT", tmp_path)
    assert [w.split(":")[1] for w in uncoded_messages()] == ["3", "4", "5", "6"]


def coded_templates() -> dict[str, set[str]]:
    """code -> the English templates given for it in the core."""
    out: dict[str, set[str]] = {}
    for path in core_files():
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Call) and _name(node.func) == "coded" and len(node.args) >= 2 \
                    and isinstance(node.args[0], ast.Constant) and isinstance(node.args[1], ast.Constant):
                out.setdefault(node.args[0].value, set()).add(node.args[1].value)
    return out


def test_every_code_has_one_template():
    many = {c: t for c, t in coded_templates().items() if len(t) > 1}
    assert not many
    assert len(coded_templates()) > 200


def read_ts(path: Path) -> dict[str, str]:
    out = {}
    for msg in ET.parse(path).getroot().iter("message"):
        tr = msg.find("translation")
        if tr is not None and tr.get("type") not in ("unfinished", "obsolete") and tr.text:
            out[msg.findtext("source") or ""] = tr.text
    return out


def fields(template: str) -> set[str]:
    names, auto = set(), 0
    for _, name, _, _ in string.Formatter().parse(template):
        if name is None:
            continue
        key = name.split(".")[0].split("[")[0]
        if key == "":
            key, auto = str(auto), auto + 1
        names.add(key)
    return names


def test_translations_use_only_the_fields_of_their_english():
    """A translation may drop a field (an English plural "s") but never name one the English lacks,
    which would fail to format and show the English instead."""
    wrong = {src: tr for src, tr in read_ts(JA_TS).items() if not fields(tr) <= fields(src)}
    assert not wrong


@pytest.fixture(scope="module")
def ja():
    table = read_ts(JA_TS)
    return lambda s: table.get(s, s)


def test_real_errors_and_warnings_in_japanese(ja):
    """Errors and warnings the core really gives, nested params and all, through the Japanese catalogue."""
    from coverage_planner.core.geometry import prepare_farm
    from coverage_planner.core.model import Fleet
    from coverage_planner.core.roads import build_road_graph
    from coverage_planner.core.trails import offset_trails

    with pytest.raises(PlanningError) as e:
        Fleet(speed=60.0)
    assert str(e.value).startswith("SPEED is 60 m/s; no spraying UAV comes near that")
    assert localize(e.value.text, ja).startswith("SPEED が 60 m/s です")

    bowtie = Polygon([(0, 0), (0.001, 0.001), (0.001, 0), (0, 0.001)])
    farm = prepare_farm([(7, bowtie)], crs="EPSG:4326")
    note = farm.notes[0]
    assert note.startswith("FIELDS feature 7: invalid geometry (Self-intersection")
    assert localize(note, ja).startswith("FIELDS の地物 7: 不正なジオメトリ")

    res = offset_trails(Polygon([(0, 0), (200, 0), (200, 3), (0, 3)]), 6.5, field_id=4)
    w = res.warnings[0]
    assert w.startswith("field 4: the whole field (600 m²) is narrower than one swath (6.5 m) and left unsprayed")
    assert localize(w, ja).startswith("圃場 4: 圃場全体（600 m²）は散布幅 1 本（6.5 m）より狭く")

    with pytest.raises(PlanningError) as e:
        build_road_graph([(LineString([(0, 0), (100, 0)]), "footway")])
    assert localize(e.value.text, ja).startswith(
        "ROADS には 1 本の線がありますが、車が走れる種類のものがありません（footway 1）")


def test_a_text_pickles_and_compares_as_its_english():
    t = coded("IN_SUBAREA", "sub-area {sid}: {message}", sid=3, message=joined("; ", [coded("A", "x {n}", n=1), "y"]))
    back = pickle.loads(pickle.dumps(t))
    assert back == "sub-area 3: x 1; y" and isinstance(back, Text)
    assert back.params["message"].parts[0].params == {"n": 1}
    err = pickle.loads(pickle.dumps(InputError.coded("E", "bad {t}", t=t)))
    assert str(err) == "bad sub-area 3: x 1; y" and err.text.params["t"].code == "IN_SUBAREA"


def test_a_translation_that_does_not_fit_gives_the_english():
    t = coded("X", "{n} trails", n=3)
    assert localize(t, lambda s: "{m} 本") == "3 trails"
    assert localize("plain", lambda s: "訳") == "plain"
