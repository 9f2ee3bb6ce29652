"""Errors of the planning core.

Every message is written for the person planning the job: it names the layer or
sub-area, says what is wrong in field units (m, m², min) and what would fix it.
The QGIS floor turns these into ``QgsProcessingException`` unchanged.
"""

from __future__ import annotations

from typing import Any, Iterable


class Text(str):
    """A message in English that carries what the QGIS floor needs to translate it.

    It is the English ``str`` itself (logs, reports, comparisons and pickling see the English), plus a
    stable ``code``, the English ``template`` (``str.format`` fields) and its ``params``. A param may
    itself be a :class:`Text` (a feature's label, a reason, a list of problems): the floor translates
    it first. A joined text (:meth:`join`) has ``parts`` and a separator instead of a template.
    """

    code: str | None
    template: str | None
    params: dict[str, Any]
    parts: tuple[Any, ...] | None
    sep: str

    def __new__(cls, english: str = "", code: str | None = None, template: str | None = None,
                params: dict[str, Any] | None = None, parts: tuple[Any, ...] | None = None, sep: str = ""):
        self = super().__new__(cls, english)
        self.code, self.template, self.params = code, template, dict(params or {})
        self.parts, self.sep = parts, sep
        return self

    def __reduce__(self):  # pickles as Text (worker processes hand back warnings and errors)
        return Text, (str(self), self.code, self.template, self.params, self.parts, self.sep)

    @classmethod
    def coded(cls, code: str, template: str, **params: Any) -> Text:
        """The message ``code``: its English ``template`` filled from ``params``."""
        return cls(template.format(**params), code, template, params)

    @classmethod
    def join(cls, sep: str, items: Iterable[Any]) -> Text:
        """``sep.join(items)`` whose items the floor translates one by one."""
        parts = tuple(items)
        return cls(sep.join(str(p) for p in parts), "JOIN", None, None, parts, sep)


def coded(code: str, template: str, **params: Any) -> Text:
    """:meth:`Text.coded`: a translatable message (a warning, a log line, a part of an error)."""
    return Text.coded(code, template, **params)


def joined(sep: str, items: Iterable[Any]) -> Text:
    """:meth:`Text.join`."""
    return Text.join(sep, items)


def in_subarea(subarea_id: Any, message: Any) -> Text:
    """"sub-area 3: <message>": a message of one sub-area."""
    return Text.coded("IN_SUBAREA", "sub-area {sid}: {message}", sid=subarea_id, message=message)


def feature_label(layer: str, fid: Any) -> Text:
    """"FIELDS feature 12": how messages name a feature of an input layer."""
    return Text.coded("FEATURE_LABEL", "{layer} feature {fid}", layer=layer, fid=fid)


def subarea_label(subarea_id: Any) -> Text:
    """"sub-area 3"."""
    return Text.coded("SUBAREA_LABEL", "sub-area {sid}", sid=subarea_id)


def sortie_label(subarea_id: Any, uav: Any) -> Text:
    """"sub-area 3, UAV 2": how messages name a sortie."""
    return Text.coded("SORTIE_LABEL", "sub-area {sid}, UAV {uav}", sid=subarea_id, uav=uav)


def localize(text: Any, translate) -> Any:
    """``text`` in the language of ``translate`` (template -> translated template): a :class:`Text`
    with its template translated and its params localized in turn, a joined text part by part;
    anything else as given. A translation that does not fit the params gives the English."""
    if not isinstance(text, Text):
        return text
    if text.parts is not None:
        return text.sep.join(str(localize(p, translate)) for p in text.parts)
    if not text.template:
        return str(text)
    try:
        return translate(text.template).format(**{k: localize(v, translate) for k, v in text.params.items()})
    except (KeyError, IndexError, ValueError, AttributeError):
        return str(text)


class PlanningError(ValueError):
    """Base class: the inputs cannot give a plan, and the message says why.

    A translatable error is made with :meth:`coded`: a stable ``code``, the English ``template``
    and its ``params``; the QGIS floor formats ``tr(template)`` with the params (the core cannot
    call QGIS's translator), and ``str()`` is the English message.
    """

    def __init__(self, message: str = "", *, code: str | None = None, template: str | None = None,
                 params: dict | None = None) -> None:
        super().__init__(message)
        self.code = code
        self.template = template
        self.params = dict(params or {})

    def __reduce__(self):  # keeps the code and params through pickling (errors from worker processes)
        return _rebuild, (type(self), str(self), self.code, self.template, self.params)

    @classmethod
    def coded(cls, code: str, template: str, **params):
        """The error ``code`` with its English ``template`` (``str.format`` fields) filled from ``params``
        (a param may be a :class:`Text`, translated in turn)."""
        return cls(template.format(**params), code=code, template=template, params=params)

    @classmethod
    def of(cls, text: Text):
        """The error whose message is ``text`` (a :class:`Text` made by :func:`coded`)."""
        return cls(str(text), code=text.code, template=text.template, params=text.params) if text.template \
            else cls.coded("TEXT", "{text}", text=text)

    @property
    def text(self) -> Text:
        """The message as a :class:`Text` (translatable when the error was coded)."""
        return Text(str(self), self.code, self.template, self.params)


def _rebuild(cls, message: str, code, template, params) -> PlanningError:
    err = cls.__new__(cls)
    ValueError.__init__(err, message)
    err.code, err.template, err.params = code, template, dict(params or {})
    return err


class InputError(PlanningError):
    """An input (layer, feature or parameter) is unusable as given."""


class GeometryError(InputError):
    """A feature's geometry is empty, of the wrong type, or cannot be repaired."""


class FleetError(InputError):
    """A fleet or car parameter is out of range (K < 1, a speed or time <= 0, ...)."""


class InfeasibleError(PlanningError):
    """The inputs are valid, but no plan can meet the battery, tank or radio limits."""


class RoadError(PlanningError):
    """The road network cannot serve the plan (no drivable road, pieces, too far)."""


class PlanCheckError(PlanningError):
    """The plan checker found a violation: the plan is not returned."""


class Canceled(PlanningError):
    """The user canceled the run."""


class MissingDependency(PlanningError):
    """A Python package the algorithm needs is not installed."""

    TEMPLATE = ("The Python package '{package}' is not installed in the Python that runs QGIS. Install it "
                "from Plugins > Coverage planner > Install Python packages… (outside QGIS: pip install -r "
                "requirements.txt).")

    def __init__(self, package: str, hint: str | None = None) -> None:
        self.package = package
        template = self.TEMPLATE if hint is None else self.TEMPLATE + " " + hint
        super().__init__(template.format(package=package), code="MISSING_PACKAGE", template=template,
                         params={"package": package})
