"""WORKERS, ENGINE and DASK_SCHEDULER: where the independent parts of a plan run (issue 12).

Advanced parameters shared by planmission and planuavpaths; :func:`execution_from` turns them
into the core's :class:`parallel.Execution`. They never change the plan, only how fast it comes.
"""

from __future__ import annotations

from qgis.core import (
    QgsProcessingException,
    QgsProcessingParameterDefinition,
    QgsProcessingParameterEnum,
    QgsProcessingParameterNumber,
    QgsProcessingParameterString,
)

PARALLEL_PARAMS = ("WORKERS", "ENGINE", "DASK_SCHEDULER")


def add_parallel_parameters(alg) -> None:
    """The three advanced parameters, defaults from :class:`core.parallel.Execution`."""
    from ..core.parallel import ENGINES, Execution

    default = Execution()
    workers = QgsProcessingParameterNumber(
        "WORKERS", alg.tr("Worker processes (0 = every core; 1 = plan in this process)"),
        QgsProcessingParameterNumber.Type.Integer, default.workers, False, 0)
    engine = QgsProcessingParameterEnum(
        "ENGINE", alg.tr("Engine (local: processes on this computer; dask: a Dask cluster)"), list(ENGINES),
        False, default.engine, False, usesStaticStrings=True)
    scheduler = QgsProcessingParameterString(
        "DASK_SCHEDULER", alg.tr("Dask scheduler address, e.g. tcp://host:8786 (empty: a LocalCluster here)"),
        default.scheduler, optional=True)
    for p in (workers, engine, scheduler):
        p.setFlags(p.flags() | QgsProcessingParameterDefinition.Flag.FlagAdvanced)
        alg.addParameter(p)


def execution_from(alg, parameters, context):
    """The core's Execution from WORKERS, ENGINE and DASK_SCHEDULER.

    Raises
    ------
    QgsProcessingException : a bad value, or ENGINE=dask without dask installed (naming the install command).
    """
    import importlib.util

    from ..core.errors import PlanningError
    from ..core.parallel import DASK_INSTALL, Execution
    from .i18n import format_error, localize

    engine = alg.parameterAsEnumString(parameters, "ENGINE", context) or "local"
    try:
        ex = Execution(workers=alg.parameterAsInt(parameters, "WORKERS", context), engine=engine,
                       scheduler=(alg.parameterAsString(parameters, "DASK_SCHEDULER", context) or "").strip())
    except PlanningError as e:
        raise QgsProcessingException(format_error(e)) from None
    if ex.engine == "dask" and (importlib.util.find_spec("dask") is None
                                or importlib.util.find_spec("distributed") is None):
        raise QgsProcessingException(alg.tr(
            "ENGINE=dask needs the Python packages dask and distributed, which are not installed: {} "
            "Or set ENGINE to local.").format(localize(DASK_INSTALL)))
    if ex.scheduler and ex.engine != "dask":
        raise QgsProcessingException(alg.tr(
            "DASK_SCHEDULER is given ({}) but ENGINE is {}: set ENGINE to dask to use the cluster, or clear "
            "DASK_SCHEDULER.").format(ex.scheduler, ex.engine))
    return ex


__all__ = ["PARALLEL_PARAMS", "add_parallel_parameters", "execution_from"]
