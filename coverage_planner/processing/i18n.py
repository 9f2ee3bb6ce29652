"""Translation for the QGIS floor: QGIS's language and the plugin's translation context."""

from __future__ import annotations

from qgis.PyQt.QtCore import QCoreApplication

#: The one translation context of the plugin (i18n/coverage_planner_<lang>.ts).
CONTEXT = "CoveragePlanner"


def tr(text: str) -> str:
    """``text`` in QGIS's language when the plugin's translation has it, else as given."""
    return QCoreApplication.translate(CONTEXT, text)


def ui_language() -> str:
    """QGIS's user interface language as two letters ("en", "ja", ...). QGIS writes the language it
    runs in to ``locale/userLocale`` (overridden in Settings > Options > General, or the system's)."""
    from qgis.core import QgsSettings
    from qgis.PyQt.QtCore import QLocale

    name = str(QgsSettings().value("locale/userLocale", "") or "") or QLocale().name()
    code = name[:2].lower()
    return code if code.isalpha() and len(code) == 2 and code != "c" else "en"


def localize(text) -> str:
    """A core message (a :class:`~coverage_planner.core.errors.Text`: warning, log line) in QGIS's
    language; a plain string as given."""
    from ..core.errors import localize as _localize

    return str(_localize(text, tr))


def format_error(error: Exception) -> str:
    """A core error in QGIS's language: its template translated and filled with its params, each
    param a translated message in turn (the English message when it has no template or the
    translation does not fit its params)."""
    text = getattr(error, "text", None)
    return localize(text) if text is not None else str(error)
