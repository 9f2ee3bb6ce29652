"""Help pages: resources/help[/<lang>]/<algorithm>.md as the dialog's help panel and the Help button.

A page is written once, in Markdown, naming parameters by their ids (NUM_UAVS) so that it reads the
same in the repository; when it is shown, every id of a parameter the algorithm has becomes that
parameter's label as the dialog shows it (translated), the paper is cited by its title, and a table of
every parameter with its default is added from the algorithm's own parameter definitions (the dialog's
source), so the defaults shown are the ones the code uses.

QGIS's dialog puts the algorithm's name above the panel and turns every newline of the help into a
line break, so the panel's HTML has no title of its own and no newline. The Help button opens
:func:`help_file`, the same page as a stand-alone HTML document with its title.
"""

from __future__ import annotations

import html
import math
import re
from pathlib import Path

from qgis.core import (
    QgsProcessingAlgorithm,
    QgsProcessingParameterBoolean,
    QgsProcessingParameterDefinition,
    QgsProcessingParameterEnum,
    QgsProcessingParameterNumber,
)

from ..__about__ import RESOURCES_DIR
from .i18n import tr, ui_language

#: The method the plugin implements (its sections are what the help pages mean by "the paper").
PAPER_AUTHORS = "Di Deng, Wei Jing, Yuhe Fu, Ziyin Huang, Jiahong Liu and Kenji Shimada"
PAPER_TITLE = "Constrained Heterogeneous Vehicle Path Planning for Large-area Coverage"
#: The first mention of the paper in a page (not a possessive: "Section IV of the paper") gets its title.
_PAPER_PHRASE = {"en": re.compile(r"\bthe paper\b(?!')"), "ja": re.compile("論文")}

_ID = re.compile(r"(?<![\w`/.])([A-Z][A-Z0-9_]+)(?![\w`])")  # a parameter id (replaced only if it is one)


def help_source(name: str, lang: str | None = None) -> Path | None:
    """The Markdown page of an algorithm in ``lang`` (default: QGIS's language), else the English one."""
    lang = lang or ui_language()
    pages = [RESOURCES_DIR / "help" / f"{name}.md"]
    if lang != "en":
        pages.insert(0, RESOURCES_DIR / "help" / lang / f"{name}.md")
    return next((p for p in pages if p.exists()), None)


def short_label(label: str) -> str:
    """A parameter's label to name it inside a sentence: up to its unit in parentheses, its first comma
    or colon ("Flight time per battery, to and from the car included (min)": "Flight time per battery")."""
    out = re.split(r"\s*[（(]|, |: |、|：", label, maxsplit=1)[0].strip()
    return out or label


def format_value(defn: QgsProcessingParameterDefinition, value) -> str:
    """A parameter value as the dialog shows it (numbers with the parameter's decimals, enum labels)."""
    if value is None or (isinstance(value, str) and value == ""):
        return "—"
    if isinstance(defn, QgsProcessingParameterEnum):
        opts = defn.options()
        try:
            return opts[int(value)]
        except (TypeError, ValueError, IndexError):
            return str(value)
    if isinstance(defn, QgsProcessingParameterBoolean):
        return tr("yes") if value else tr("no")
    if isinstance(defn, QgsProcessingParameterNumber):
        try:
            v = float(value)
        except (TypeError, ValueError):
            return str(value)
        if defn.dataType() == QgsProcessingParameterNumber.Type.Integer:
            return f"{int(v):,}"
        nd = decimals_of(defn)
        return f"{v:,.{nd}f}"
    return str(value)


def decimals_of(defn: QgsProcessingParameterNumber) -> int:
    """The decimals a number parameter is shown with (its widget metadata), 2 when it has none."""
    wrapper = (defn.metadata() or {}).get("widget_wrapper") or {}
    return int(wrapper.get("decimals", 2))


def _range(defn) -> str:
    if not isinstance(defn, QgsProcessingParameterNumber):
        return ""
    lo, hi = defn.minimum(), defn.maximum()
    big = 1e300
    parts = []
    if math.isfinite(lo) and lo > -big:
        parts.append(format_value(defn, lo))
    else:
        parts.append("")
    if math.isfinite(hi) and hi < big:
        parts.append(format_value(defn, hi))
    else:
        parts.append("")
    if not any(parts):
        return ""
    return "–".join(parts) if all(parts) else (f"≥ {parts[0]}" if parts[0] else f"≤ {parts[1]}")


def _inline(text: str, alg: QgsProcessingAlgorithm | None, lang: str, cited: list[bool]) -> str:
    """One line of Markdown as HTML: escapes, **bold**, *italic*, `code`, [links](url), parameter ids
    as labels, the first mention of the paper cited by title."""
    pieces = re.split(r"(`[^`]+`)", text)
    out = []
    for piece in pieces:
        if piece.startswith("`") and piece.endswith("`") and len(piece) > 1:
            out.append(f"<code>{html.escape(piece[1:-1])}</code>")
            continue
        esc = html.escape(piece, quote=False)
        esc = re.sub(r"\*\*(.+?)\*\*", r"<b>\1</b>", esc)
        esc = re.sub(r"(?<![\w*])\*(?!\s)(.+?)(?<!\s)\*(?![\w*])", r"<i>\1</i>", esc)
        esc = re.sub(r"\[([^\]]+)\]\(([^)\s]+)\)", r'<a href="\2">\1</a>', esc)
        if alg is not None:
            esc = _ID.sub(lambda m: _param_label(alg, m.group(1)), esc)
        phrase = _PAPER_PHRASE.get(lang)
        if phrase is not None and not cited[0]:
            esc, n = phrase.subn(lambda m: f"{m.group(0)} <i>{html.escape(PAPER_TITLE)}</i> (Deng et al.)", esc,
                                 count=1)
            cited[0] = cited[0] or n > 0
        out.append(esc)
    return "".join(out)


def _param_label(alg: QgsProcessingAlgorithm, name: str) -> str:
    d = alg.parameterDefinition(name)
    if d is None:
        return name
    return f"<b>{html.escape(short_label(d.description()), quote=False)}</b>"


def _wide(ch: str) -> bool:
    import unicodedata

    return unicodedata.east_asian_width(ch) in "WF"


def reflow(lines: list[str]) -> str:
    """Lines of a paragraph as one: joined by a space, or by nothing between two Japanese characters
    (Japanese has no spaces between words, so a line break there is no space either)."""
    out = ""
    for line in lines:
        if out and not (_wide(out[-1]) and _wide(line[0])):
            out += " "
        out += line
    return out


def markdown_to_html(text: str, alg: QgsProcessingAlgorithm | None = None, *, lang: str = "en",
                     title: bool = True) -> str:
    """The Markdown of a help page as HTML blocks, one per line of output.

    Headings (#), paragraphs (consecutive lines reflowed into one), lists (``- `` items, indented
    lines continue the item), **bold**, *italic*, `code` and links. With ``alg``, parameter ids become
    the labels the dialog shows; ``title=False`` drops the page's first-level heading (the dialog
    shows the algorithm's name above its help).
    """
    blocks: list[str] = []
    para: list[str] = []
    items: list[list[str]] = []
    cited = [False]

    def flush() -> None:
        if para:
            blocks.append(f"<p>{_inline(reflow(para), alg, lang, cited)}</p>")
            para.clear()
        if items:
            lis = "".join(f"<li>{_inline(reflow(it), alg, lang, cited)}</li>" for it in items)
            blocks.append(f"<ul>{lis}</ul>")
            items.clear()

    for raw in text.splitlines():
        line = raw.rstrip()
        stripped = line.strip()
        if not stripped:
            flush()
            continue
        if stripped.startswith("#"):
            flush()
            level = len(stripped) - len(stripped.lstrip("#"))
            if level == 1 and not title:
                continue
            h = min(level + (0 if title else 1), 4)
            blocks.append(f"<h{h}>{_inline(stripped.lstrip('#').strip(), alg, lang, cited)}</h{h}>")
            continue
        if stripped.startswith("- ") or stripped.startswith("* "):
            if para:
                flush()
            items.append([stripped[2:].strip()])
            continue
        if items and line[:1].isspace():
            items[-1].append(stripped)  # an item's continuation line
            continue
        if items:
            flush()
        para.append(stripped)
    flush()
    if cited[0]:
        blocks.append(f"<p><small>{html.escape(tr('Reference'))}: {html.escape(PAPER_AUTHORS)}, "
                      f"<i>{html.escape(PAPER_TITLE)}</i>.</small></p>")
    return "\n".join(blocks)


def parameters_table(alg: QgsProcessingAlgorithm) -> str:
    """Every input parameter of ``alg``: its label, its name for qgis_process, its default and range."""
    rows = []
    for d in alg.parameterDefinitions():
        if d.isDestination() or d.flags() & QgsProcessingParameterDefinition.Flag.FlagHidden:
            continue
        label = d.description()
        if d.flags() & QgsProcessingParameterDefinition.Flag.FlagOptional:
            label += " " + tr("(optional)")
        if d.flags() & QgsProcessingParameterDefinition.Flag.FlagAdvanced:
            label += " " + tr("[advanced]")
        rows.append(f"<tr><td>{html.escape(label)}</td><td><code>{d.name()}</code></td>"
                    f"<td>{html.escape(format_value(d, d.defaultValue()))}</td>"
                    f"<td>{html.escape(_range(d))}</td></tr>")
    outs = [f"<tr><td>{html.escape(d.description())}</td><td><code>{d.name()}</code></td><td></td><td></td></tr>"
            for d in alg.destinationParameterDefinitions()]
    head = (f"<tr><th>{html.escape(tr('Parameter'))}</th><th>{html.escape(tr('Name'))}</th>"
            f"<th>{html.escape(tr('Default'))}</th><th>{html.escape(tr('Range'))}</th></tr>")
    out = [f"<h3>{html.escape(tr('Parameters and defaults'))}</h3>",
           f'<table border="1" cellspacing="0" cellpadding="3">{head}{"".join(rows)}</table>']
    if outs:
        out += [f"<h3>{html.escape(tr('Outputs'))}</h3>",
                f'<table border="1" cellspacing="0" cellpadding="3">{"".join(outs)}</table>']
    return "\n".join(out)


def help_body(alg: QgsProcessingAlgorithm, name: str | None = None, lang: str | None = None) -> str:
    """The help panel's HTML: the page without its title, then the parameters with their defaults;
    no newline (the dialog would turn each into a line break)."""
    lang = lang or ui_language()
    src = help_source(name or alg.name(), lang)
    text = src.read_text(encoding="utf-8") if src else ""
    page_lang = src.parent.name if src and src.parent.name != "help" else "en"
    body = markdown_to_html(text, alg, lang=page_lang, title=False) if text else ""
    return (body + "\n" + parameters_table(alg)).replace("\n", "")


def help_document(alg: QgsProcessingAlgorithm, name: str | None = None, lang: str | None = None) -> str:
    """The page as a stand-alone HTML document (what the Help button opens)."""
    lang = lang or ui_language()
    body = help_body(alg, name, lang)
    css = ("body{font-family:sans-serif;max-width:52em;margin:1em auto;line-height:1.4}"
           "code{background:#f3f3f3}table{border-collapse:collapse}td,th{padding:3px 6px;text-align:left}")
    return (f'<!DOCTYPE html><html lang="{lang}"><head><meta charset="utf-8"><title>{html.escape(alg.displayName())}'
            f"</title><style>{css}</style></head><body><h1>{html.escape(alg.displayName())}</h1>{body}</body></html>")


def help_folder() -> Path:
    """Where the rendered pages go: QGIS's cache folder of the user's profile (writable), else the
    system's temporary folder."""
    import tempfile

    try:
        from qgis.core import QgsApplication

        base = Path(QgsApplication.qgisSettingsDirPath()) / "cache"
    except Exception:  # noqa: BLE001 (no QGIS application: a script)
        base = Path(tempfile.gettempdir())
    return base / "coverage_planner" / "help"


def help_file(alg: QgsProcessingAlgorithm, name: str | None = None, lang: str | None = None) -> Path | None:
    """The rendered page of ``alg`` as an HTML file (rewritten when its content changed); None when
    it cannot be written."""
    lang = lang or ui_language()
    name = name or alg.name()
    if help_source(name, lang) is None:
        return None
    doc = help_document(alg, name, lang)
    path = help_folder() / lang / f"{name}.html"
    try:
        if not path.exists() or path.read_text(encoding="utf-8") != doc:
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(doc, encoding="utf-8")
    except OSError:
        return None
    return path


__all__ = ["PAPER_TITLE", "help_body", "help_document", "help_file", "help_source", "markdown_to_html",
           "parameters_table", "short_label"]
