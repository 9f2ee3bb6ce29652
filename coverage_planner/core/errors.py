"""Errors of the planning core.

Every message is written for the person planning the job: it names the layer or
sub-area, says what is wrong in field units (m, m², min) and what would fix it.
The QGIS floor turns these into ``QgsProcessingException`` unchanged.
"""

from __future__ import annotations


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
        """The error ``code`` with its English ``template`` (``str.format`` fields) filled from ``params``."""
        return cls(template.format(**params), code=code, template=template, params=params)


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
