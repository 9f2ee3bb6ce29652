"""Brings i18n/coverage_planner_<lang>.ts up to date with the strings the plugin translates.

Collected from the source (Python's own parser, so implicit string concatenation is one string):
every ``tr("...")`` / ``self.tr("...")`` call, the labels given to ``add_number``/``add_sink``, the
labels of ``NUMBER_PARAMS``, the values of ``*_LABELS`` tables and tag tuples, the core's coded
message templates (``coded(code, "template", ...)``, ``SomeError.coded(...)`` and ``*TEMPLATE``
constants), the
algorithms' ``DISPLAY`` and ``GROUP`` names and the plan checker's item names.
Translations already in the file are kept, strings no longer in the code are dropped, new ones are
added unfinished. ``--check`` changes nothing and fails when the file is not up to date or a
string has no translation (tests/unit/test_i18n.py runs it).

    python scripts/update_ts.py [--check] [i18n/coverage_planner_ja.ts ...]
"""

from __future__ import annotations

import ast
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CONTEXT = "CoveragePlanner"
LABEL_TABLES = ("_LABELS", "COMMON_TAGS", "TAGS", "DRAWN", "MENU")


def _strings(node: ast.AST) -> list[str]:
    return [n.value for n in ast.walk(node) if isinstance(n, ast.Constant) and isinstance(n.value, str)]


def _name(func: ast.AST) -> str:
    return func.attr if isinstance(func, ast.Attribute) else func.id if isinstance(func, ast.Name) else ""


def source_strings(root: Path = ROOT) -> list[str]:
    """Every string the plugin passes through its translator, in source order, once each."""
    found: list[str] = []
    for path in sorted((root / "coverage_planner").rglob("*.py")):
        tree = ast.parse(path.read_text(encoding="utf-8"), str(path))
        for node in ast.walk(tree):
            if isinstance(node, ast.Call):
                fn = _name(node.func)
                args = node.args
                if fn == "tr" and args and isinstance(args[0], ast.Constant) and isinstance(args[0].value, str):
                    found.append(args[0].value)
                elif fn in ("add_number", "add_sink") and len(args) >= 2 and isinstance(args[1], ast.Constant):
                    found.append(args[1].value)
                elif fn == "coded" and len(args) >= 2 and isinstance(args[1], ast.Constant):
                    found.append(args[1].value)
                elif fn == "CheckItem" and args and isinstance(args[0], ast.Constant):
                    found.append(args[0].value)
            elif isinstance(node, (ast.Assign, ast.AnnAssign)):
                targets = node.targets if isinstance(node, ast.Assign) else [node.target]
                names = [t.id for t in targets if isinstance(t, ast.Name)]
                if not names or node.value is None:
                    continue
                if (names[0] in ("DISPLAY", "GROUP") or names[0].endswith("TEMPLATE")) \
                        and isinstance(node.value, ast.Constant):
                    found.append(node.value.value)  # an algorithm's name and group, an error's template
                elif names[0] == "NUMBER_PARAMS":
                    found.extend(elt.elts[1].value for elt in node.value.elts)  # (name, label, integer, group)
                elif names[0].endswith(LABEL_TABLES):
                    if isinstance(node.value, ast.Dict):
                        found.extend(s for v in node.value.values for s in _strings(v))
                    elif isinstance(node.value, ast.Tuple) and names[0] == "DRAWN":
                        found.extend(elt.elts[1].value for elt in node.value.elts)
                    else:
                        found.extend(_strings(node.value))
    return list(dict.fromkeys(s for s in found if s.strip()))


def read_ts(path: Path) -> dict[str, str]:
    """source -> translation ('' when unfinished) of the plugin's context in a .ts file."""
    if not path.exists():
        return {}
    out = {}
    for msg in ET.parse(path).getroot().iter("message"):
        src = msg.findtext("source") or ""
        tr = msg.find("translation")
        out[src] = "" if tr is None or tr.get("type") in ("unfinished", "obsolete") else (tr.text or "")
    return out


def write_ts(path: Path, lang: str, strings: list[str], known: dict[str, str]) -> str:
    ts = ET.Element("TS", version="2.1", language=lang)
    ctx = ET.SubElement(ts, "context")
    ET.SubElement(ctx, "name").text = CONTEXT
    for s in strings:
        msg = ET.SubElement(ctx, "message")
        ET.SubElement(msg, "source").text = s
        tr = ET.SubElement(msg, "translation")
        if known.get(s):
            tr.text = known[s]
        else:
            tr.set("type", "unfinished")
    ET.indent(ts, "    ")
    return '<?xml version="1.0" encoding="utf-8"?>\n<!DOCTYPE TS>\n' + ET.tostring(ts, encoding="unicode") + "\n"


def main(argv: list[str]) -> int:
    check = "--check" in argv
    files = [Path(a) for a in argv if not a.startswith("--")] or sorted((ROOT / "i18n").glob("*.ts"))
    strings = source_strings()
    bad = 0
    for path in files:
        known = read_ts(path)
        lang = ET.parse(path).getroot().get("language", "") if path.exists() else path.stem.split("_")[-1]
        text = write_ts(path, lang, strings, known)
        missing = [s for s in strings if not known.get(s)]
        stale = [s for s in known if s not in strings]
        if check:
            if missing or stale:
                bad += 1
                print(f"{path}: {len(missing)} string(s) without a translation, {len(stale)} no longer in the code")
                for s in missing[:20]:
                    print(f"  missing: {s!r}")
                for s in stale[:20]:
                    print(f"  stale:   {s!r}")
        else:
            path.write_text(text, encoding="utf-8")
            print(f"{path}: {len(strings)} strings, {len(missing)} unfinished, {len(stale)} dropped")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
