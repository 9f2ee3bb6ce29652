"""The independent parts of a plan on several workers: each sub-area's UAV plan.

After the partition, sub-areas are independent: each one's UAV plan (RKGA + OR-Tools, then
the access-point MIQP) depends only on its trails, its stops, the settings and its own seed
(``SEED + subarea_id``, see :func:`steps.plan_uavs`), never on which worker ran it or when it
finished. :func:`plan_subareas` runs them through :class:`parallel.Execution` and gives back
the plans, the log lines and the warnings in sub-area order, so one worker and many give the
same plan and the same log.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, Sequence

from .errors import coded, subarea_label
from .model import MissionSettings, Point, Trail
from .parallel import WORKER_LOST, Execution, Outcome, WorkerLost, WorkerPool
from .progress import NullProgress, Progress, SubProgress, check_canceled
from .steps import SubAreaPlan, plan_uavs


@dataclass(frozen=True)
class UavTask:
    """One sub-area's UAV plan to make: what a worker needs, and nothing else (picklable)."""

    subarea_id: int
    trails: tuple[Trail, ...]
    takeoff: Point
    landing: Point
    settings: MissionSettings


@dataclass(frozen=True)
class TaskLog:
    """What a task told its Progress, replayed by the caller in task order."""

    infos: tuple[str, ...] = ()
    warnings: tuple[str, ...] = ()

    def replay(self, progress: Progress) -> None:
        for m in self.infos:
            progress.info(m)
        for w in self.warnings:
            progress.warn(w)


class Recorder(NullProgress):
    """A worker's Progress: keeps what the task said, in order, for :class:`TaskLog`."""

    def log(self) -> TaskLog:
        return TaskLog(tuple(self.messages), tuple(self.warnings))


def plan_uavs_task(task: UavTask) -> tuple[SubAreaPlan, TaskLog]:
    """:func:`steps.plan_uavs` of one sub-area in a worker (a top-level function: workers import it)."""
    rec = Recorder()
    plan = plan_uavs(task.trails, task.takeoff, task.landing, task.settings, subarea_id=task.subarea_id,
                     progress=rec)
    return plan, rec.log()


def run_in_order(fn: Callable[[Any], tuple[Any, TaskLog]], tasks: Sequence[Any], labels: Sequence[str],
                 execution: Execution | WorkerPool, progress: Progress,
                 in_process: Callable[[Any, Progress], Any] | None = None,
                 costs: Sequence[float] | None = None) -> list[Any]:
    """``fn(task)`` for every task through ``execution``, results in task order.

    Each task's log is replayed in task order after all have finished (a worker cannot talk
    to QGIS); a line per finished task says which one, as it finishes. With one worker and
    ``in_process`` given (or only one task), ``in_process(task, progress)`` runs here instead, with the fine
    progress and cancel of the caller's own Progress. ``costs`` (an estimate per task) send
    the largest tasks first, so the last one to finish is a small one; results stay in task order.

    Raises
    ------
    PlanningError : the first failed task's error, in task order (the same one whatever the workers).
    Canceled : the user cancelled.
    """
    if in_process is not None and (execution.in_process or len(tasks) <= 1):  # one task: here, with fine cancel
        out = []
        for k, t in enumerate(tasks):
            check_canceled(progress)
            out.append(in_process(t, SubProgress(progress, k / len(tasks), (k + 1) / len(tasks))))
        return out
    n = len(tasks)
    order = sorted(range(n), key=lambda k: -costs[k]) if costs is not None else list(range(n))
    finished: list[int] = []

    def done(j: int, o: Outcome) -> None:
        finished.append(order[j])
        if o.error is not None:
            progress.info(coded("TASK_FAILED", "{label}: failed ({k} of {n}).", label=labels[order[j]],
                                k=len(finished), n=n))
        else:
            progress.info(coded("TASK_DONE", "{label}: done ({k} of {n}).", label=labels[order[j]], k=len(finished),
                                n=n))

    sent = execution.run(fn, [tasks[k] for k in order], progress=progress, on_done=done)
    outcomes: list[Outcome] = [Outcome()] * n
    for j, o in enumerate(sent):
        outcomes[order[j]] = o
    results = []
    for k, o in enumerate(outcomes):
        if isinstance(o.error, WorkerLost):
            raise WorkerLost.coded("TASK_WORKER_LOST", "{label}: {why}", label=labels[k], why=WORKER_LOST)
        if o.error is not None:
            raise o.error
        result, log = o.result
        log.replay(progress)
        results.append(result)
    return results


def plan_subareas(subareas: Sequence[tuple[int, Sequence[Trail], Point]], settings: MissionSettings,
                  execution: Execution | WorkerPool, progress: Progress) -> dict[int, SubAreaPlan]:
    """Every sub-area's UAV plan from its witness stop (take-off and landing there).

    Parameters
    ----------
    subareas : (sub-area id, trails, stop) of each sub-area, in the partition's order.
    execution : WORKERS / ENGINE / DASK_SCHEDULER, or the plan's open pool of workers; the plans are
        the same whatever it is.
    progress : a fraction per finished sub-area; cancel stops the workers.

    Raises
    ------
    InfeasibleError : a sub-area with no plan within both limits (the first in sub-area order).
    """
    tasks = [UavTask(sid, tuple(trails), stop, stop, settings) for sid, trails, stop in subareas]

    def here(t: UavTask, p: Progress) -> SubAreaPlan:
        return plan_uavs(t.trails, t.takeoff, t.landing, t.settings, subarea_id=t.subarea_id, progress=p)

    plans = run_in_order(plan_uavs_task, tasks, [subarea_label(t.subarea_id) for t in tasks], execution, progress,
                         in_process=here, costs=[sum(tr.length for tr in t.trails) for t in tasks])
    return {t.subarea_id: p for t, p in zip(tasks, plans)}


__all__ = ["Recorder", "TaskLog", "UavTask", "plan_subareas", "plan_uavs_task", "run_in_order"]
