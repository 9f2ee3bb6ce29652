"""Independent planning tasks on several cores, or on a Dask cluster.

A task is a top-level function and its argument (both picklable); results come back in the
order of the tasks, whatever order the workers finish in, so a plan never depends on how many
workers ran it or on the load of the machine.

Engines:

* ``workers == 1``: in this process, one task after the other.
* ``"local"``: a process pool started with the *spawn* method and an explicit Python. The QGIS
  process holds Qt and must never be forked; on Linux and macOS ``sys.executable`` inside QGIS
  is the Python found on PATH (the project's venv), on Windows it is the QGIS binary, so the
  pool's interpreter is looked up next to the standard library instead (:func:`python_executable`).
* ``"dask"``: ``distributed.Client`` on ``scheduler`` (e.g. ``tcp://host:8786``), or a
  ``LocalCluster`` of ``workers`` processes on this machine when ``scheduler`` is empty. The
  workers need this package (the core never imports qgis): ``pip install`` the wheel built from
  ``pyproject.toml`` on each worker, or ``Client.upload_file`` a zip of ``coverage_planner/``.

One plan keeps one pool (:class:`WorkerPool`, from :meth:`Execution.open`): its local workers are
spawned as the plan starts and serve each parallel step in turn (the partition's fitness
evaluations and feasibility checks, then the sub-areas), so no step pays for a start-up.

Cancel is polled every :data:`POLL_S` seconds: pending tasks are dropped and running local
workers are terminated. A dead worker breaks its whole pool, so every task that pool lost runs
again in a worker of its own, and once more if that worker dies too; then the task's outcome is
:class:`WorkerLost`.
"""

from __future__ import annotations

import os
import shutil
import sys
import time
from concurrent.futures import FIRST_COMPLETED, Future, wait
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Iterator, Sequence

from .errors import PlanningError, coded
from .progress import NullProgress, Progress, canceled_error

#: Seconds between two looks at the cancel flag while tasks run.
POLL_S = 0.2
ENGINES = ("local", "dask")
#: How to get ENGINE=dask's optional packages (the pin of requirements.txt).
DASK_INSTALL = coded("DASK_INSTALL", "install them into the Python that runs QGIS: python3 -m pip install '{pin}' "
                     "(in this project: .venv/bin/python -m pip install '{pin}').", pin="dask[distributed]==2026.8.0")


class WorkerLost(PlanningError):
    """A worker process died twice on the same task."""


#: What a task whose worker died twice says, after its name.
WORKER_LOST = coded("WORKER_LOST", "the worker process planning it died on both tries (out of memory, a crash in a "
                    "solver, or a worker Python that cannot load the planner's packages): plan it again with fewer "
                    "WORKERS, or WORKERS=1.")


class EngineMissing(PlanningError):
    """ENGINE=dask without the dask and distributed packages."""


@dataclass(frozen=True)
class Execution:
    """Where the independent tasks of a plan run: WORKERS, ENGINE and DASK_SCHEDULER.

    ``workers`` 0 means every core this process may use; 1 plans in this process, in order.
    ``scheduler`` is a Dask scheduler's address (empty: a LocalCluster of ``workers`` processes).
    Never a part of the plan: the same inputs and SEED give the same plan whatever these are.
    """

    workers: int = 0
    engine: str = "local"
    scheduler: str = ""

    def __post_init__(self) -> None:
        if isinstance(self.workers, bool) or not isinstance(self.workers, int) or self.workers < 0:
            raise PlanningError.coded("WORKERS", "WORKERS must be a whole number of at least 0 (0 = every core; got "
                                      "{value!r}).", value=self.workers)
        if self.engine not in ENGINES:
            raise PlanningError.coded("ENGINE", "ENGINE must be one of {choices} (got {value!r}).",
                                      choices=", ".join(ENGINES), value=self.engine)

    @property
    def in_process(self) -> bool:
        """True when tasks run here, one after the other (one worker, local engine)."""
        return self.engine == "local" and default_workers(self.workers) == 1

    def open(self) -> WorkerPool:
        """The workers of one plan (a context manager), kept for each of its parallel steps."""
        return WorkerPool(self)

    def run(self, fn: Callable[[Any], Any], args: Sequence[Any], *, progress: Progress | None = None,
            on_done: Callable[[int, Outcome], None] | None = None) -> list[Outcome]:
        """:func:`run_tasks` with these settings."""
        return run_tasks(fn, args, workers=self.workers, engine=self.engine, scheduler=self.scheduler,
                         progress=progress, on_done=on_done)


@dataclass(frozen=True)
class Outcome:
    """What one task gave: its result, or the planning error it raised (never both)."""

    result: Any = None
    error: PlanningError | None = None


def chunk_cuts(n: int, parts: int) -> list[tuple[int, int]]:
    """``n`` items in at most ``parts`` runs of near-equal length, as (start, stop) pairs in order: one
    task per worker, so what every item needs (a road graph, samples) is sent once per worker."""
    k = max(1, min(parts, n))
    step = n / k  # as numpy.linspace(0, n, k + 1).round(), without numpy (the dialogs import this module)
    cuts = [round(i * step) for i in range(k)] + [n]
    return list(zip(cuts[:-1], cuts[1:]))


def default_workers(workers: int) -> int:
    """WORKERS as given (0 = every core this process may use)."""
    if workers > 0:
        return workers
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not Linux
        return max(1, os.cpu_count() or 1)


def python_executable() -> str:
    """A Python interpreter for spawned workers: ``sys.executable`` when it is one, else the
    interpreter installed with this Python's standard library (Windows QGIS: python3.exe)."""
    exe = Path(sys.executable)
    if exe.name.lower().startswith("python"):
        return str(exe)
    names = ["python3.exe", "python.exe"] if os.name == "nt" else [f"python{sys.version_info[0]}.{sys.version_info[1]}",
                                                                  "python3"]
    for base in (Path(sys.exec_prefix), Path(sys.exec_prefix) / "bin", Path(sys.base_exec_prefix) / "bin"):
        for n in names:
            if (base / n).exists():
                return str(base / n)
    found = shutil.which("python3")
    if found:
        return found
    raise PlanningError.coded("NO_WORKER_PYTHON", "No Python interpreter for the worker processes next to {exe}: set "
                              "WORKERS to 1.", exe=sys.executable)


def _call(fn: Callable[[Any], Any], arg: Any) -> Outcome:
    """Runs one task; a PlanningError is a result (the farm or sub-area is named in it)."""
    try:
        return Outcome(result=fn(arg))
    except PlanningError as e:
        return Outcome(error=e)


def run_tasks(fn: Callable[[Any], Any], args: Sequence[Any], *, workers: int = 1, engine: str = "local",
              scheduler: str = "", progress: Progress | None = None,
              on_done: Callable[[int, Outcome], None] | None = None) -> list[Outcome]:
    """``fn(arg)`` for every arg, in order of ``args``.

    Parameters
    ----------
    fn : a top-level function (workers import it by name).
    args : one argument per task (picklable).
    workers : processes to use (0 = every core); 1 runs here, in order.
    engine : ``"local"`` or ``"dask"``.
    scheduler : the Dask scheduler's address; empty starts a LocalCluster.
    progress : the fraction of tasks done; cancel is honoured within :data:`POLL_S`.
    on_done : called in this process with (task index, outcome) as each task finishes, in
        the order they finish (for progress messages; never for results).

    Raises
    ------
    Canceled : the user cancelled (:func:`progress.canceled_error`; nothing of the pending tasks runs on).
    EngineMissing : ``engine="dask"`` and dask is not installed.
    """
    progress = progress or NullProgress()
    done = on_done or _ignore
    if engine not in ENGINES:
        raise PlanningError.coded("ENGINE", "ENGINE must be one of {choices} (got {value!r}).",
                                  choices=", ".join(ENGINES), value=engine)
    n = default_workers(workers)
    if engine == "dask":
        return _run_dask(fn, args, n, scheduler, progress, done)
    if n == 1 or len(args) <= 1:
        out = []
        for k, a in enumerate(args):
            if progress.canceled():
                raise canceled_error()
            out.append(_call(fn, a))
            done(k, out[-1])
            progress.set_fraction((k + 1) / len(args))
        return out
    return _run_local(fn, args, min(n, len(args)), progress, done)


def _ignore(k: int, outcome: Outcome) -> None:
    """The default ``on_done``."""


def _run_local(fn: Callable[[Any], Any], args: Sequence[Any], n: int, progress: Progress,
               done: Callable[[int, Outcome], None], pool: WorkerPool | None = None) -> list[Outcome]:
    """``args`` on ``n`` spawned workers: those of ``pool`` (kept for the next step) or a pool of
    their own (shut down at the end)."""
    results: dict[int, Outcome] = {}
    todo = list(range(len(args)))
    if pool is not None:
        broken = pool._pass(fn, args, todo, results, progress, done)
    else:
        own = _new_pool(n)
        try:
            broken = _pool_pass(own, fn, args, todo, results, progress, done)
        finally:
            own.shutdown(wait=True, cancel_futures=True)
    # A dead worker breaks the whole pool, so which task killed it is unknown: every task the pool
    # lost runs again in a worker of its own, and a task whose own worker dies is retried once more.
    for k in broken:
        if _alone(fn, args, k, results, progress, done) and _alone(fn, args, k, results, progress, done):
            results[k] = Outcome(error=WorkerLost.coded("TASK_DIED", "task {k}: its worker process died on "
                                                        "every try.", k=k + 1))
            done(k, results[k])
    return [results[k] for k in range(len(args))]


def _new_pool(n: int):
    """A process pool of ``n`` workers started with the spawn method and an explicit Python."""
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    ctx = multiprocessing.get_context("spawn")
    ctx.set_executable(python_executable())
    return ProcessPoolExecutor(max_workers=n, mp_context=ctx, initializer=one_thread_per_worker)


def _alone(fn: Callable[[Any], Any], args: Sequence[Any], k: int, results: dict[int, Outcome], progress: Progress,
           done: Callable[[int, Outcome], None]) -> bool:
    """Task ``k`` in a worker of its own; True when that worker died too."""
    pool = _new_pool(1)
    try:
        return bool(_pool_pass(pool, fn, args, [k], results, progress, done))
    finally:
        pool.shutdown(wait=True, cancel_futures=True)


def _pool_pass(pool, fn: Callable[[Any], Any], args: Sequence[Any], todo: list[int], results: dict[int, Outcome],
               progress: Progress, done_cb: Callable[[int, Outcome], None] | None,
               fraction: bool = True) -> list[int]:
    """Runs ``todo`` on ``pool``; fills ``results``; returns the tasks a dead worker broke (the pool
    is then broken too). On cancel the pool is terminated and :class:`Canceled` raised. ``fraction``
    False leaves the progress bar to the caller (cancel is still polled)."""
    from concurrent.futures.process import BrokenProcessPool

    try:
        futures: dict[Future, int] = {pool.submit(_call, fn, args[k]): k for k in todo}
    except BrokenProcessPool:
        return sorted(todo)
    broken: list[int] = []
    pending = set(futures)
    while pending:
        done, pending = wait(pending, timeout=POLL_S, return_when=FIRST_COMPLETED)
        if progress.canceled():
            _terminate(pool)
            raise canceled_error()
        for f in done:
            try:
                results[futures[f]] = f.result()
            except BrokenProcessPool:
                broken.append(futures[f])
                continue
            if done_cb is not None:
                done_cb(futures[f], results[futures[f]])
        if fraction:
            progress.set_fraction(len(results) / len(args))
    return sorted(broken)


class WorkerPool:
    """The worker processes of one plan, started once and used by each of its parallel steps: the
    partition's fitness evaluations and feasibility checks, then the sub-areas' UAV plans.

    Opened by :meth:`Execution.open` (a context manager; closing it stops the workers). On the
    local engine the workers are spawned at once and import the planner while the plan's first
    steps run here, so no step waits for a start-up of its own. One worker (WORKERS=1) opens no
    process: everything runs here. ENGINE=dask sends :meth:`run`'s tasks (sub-areas, farms) to the
    cluster and evaluates the partition here (:attr:`size` 1: its many small tasks are not worth a
    trip to a cluster).

    Results never depend on the pool: :meth:`map` gives back what ``fn`` gives here, in order.
    """

    def __init__(self, execution: Execution) -> None:
        self.execution = execution
        self._pool = None
        self._warming: list[Future] = []
        local = execution.engine == "local"
        #: Workers of :meth:`map` (1: in this process).
        self.size = default_workers(execution.workers) if local else 1

    @property
    def in_process(self) -> bool:
        """True when tasks run here, one after the other (as :attr:`Execution.in_process`)."""
        return self.execution.in_process

    def start(self) -> WorkerPool:
        """Spawns the local workers now (each imports the planner), without waiting for them."""
        if self.size > 1 and self._pool is None:
            self._pool = _new_pool(self.size)
            self._warming = [self._pool.submit(_warm_up) for _ in range(self.size)]
        return self

    @property
    def ready(self) -> bool:
        """True once the workers have started up (until then :meth:`map` works here: a spawned
        worker takes seconds to import the planner, and this process would only wait)."""
        if self._pool is None:  # never started, or dropped after a dead worker: start (again)
            self.start()
            return False
        self._warming = [f for f in self._warming if not f.done()]
        return not self._warming

    def close(self, now: bool = False) -> None:
        """Stops the workers: after their running tasks, or ``now`` (killed; a failed plan does not
        wait for a worker's start-up). A canceled pool is already gone."""
        pool, self._pool = self._pool, None
        if pool is not None and now:
            _terminate(pool)
        elif pool is not None:
            pool.shutdown(wait=True, cancel_futures=True)

    def __enter__(self) -> WorkerPool:
        return self.start()

    def __exit__(self, exc_type, exc, tb) -> None:
        self.close(now=exc_type is not None)

    def run(self, fn: Callable[[Any], Any], args: Sequence[Any], *, progress: Progress | None = None,
            on_done: Callable[[int, Outcome], None] | None = None) -> list[Outcome]:
        """:meth:`Execution.run` on these workers (a dead worker's tasks are retried as there)."""
        ex = self.execution
        if ex.engine != "local" or self.size == 1 or len(args) <= 1:
            return ex.run(fn, args, progress=progress, on_done=on_done)
        return _run_local(fn, args, self.size, progress or NullProgress(), on_done or _ignore, pool=self)

    def map(self, fn: Callable[[Any], Any], args: Sequence[Any], progress: Progress | None = None) -> list[Any]:
        """``fn(arg)`` for every arg, results in order, no progress fraction (the caller reports its own);
        cancel is polled every :data:`POLL_S`. The first task's PlanningError (in task order) is raised.
        Before the workers are :attr:`ready` (and with one worker) the tasks run here, in turn: ``fn``
        must give the same result wherever it runs.

        Raises
        ------
        PlanningError : the first failed task's, or :class:`WorkerLost` when a worker died twice on a task.
        Canceled : the user cancelled (the workers are stopped).
        """
        progress = progress or NullProgress()
        if self.size == 1 or len(args) <= 1 or not self.ready:
            out = []
            for a in args:
                if progress.canceled():
                    raise canceled_error()
                out.append(fn(a))
            return out
        results: dict[int, Outcome] = {}
        broken = self._pass(fn, args, list(range(len(args))), results, progress, None, fraction=False)
        for k in broken:
            if _alone(fn, args, k, results, progress, None) and _alone(fn, args, k, results, progress, None):
                raise WorkerLost.coded("TASK_LOST", "task {k}: {why}", k=k + 1, why=WORKER_LOST)
        out = []
        for k in range(len(args)):
            if results[k].error is not None:
                raise results[k].error
            out.append(results[k].result)
        return out

    def _pass(self, fn: Callable[[Any], Any], args: Sequence[Any], todo: list[int], results: dict[int, Outcome],
              progress: Progress, done: Callable[[int, Outcome], None] | None, fraction: bool = True) -> list[int]:
        """:func:`_pool_pass` on this pool (started if need be); a broken or canceled pool is dropped
        (the next step starts a new one)."""
        if self._pool is None:
            self._pool = _new_pool(self.size)
            self._warming = []
        try:
            broken = _pool_pass(self._pool, fn, args, todo, results, progress, done, fraction)
        except BaseException:
            dead, self._pool = self._pool, None
            _terminate(dead)
            raise
        if broken:
            dead, self._pool = self._pool, None
            dead.shutdown(wait=True, cancel_futures=True)
        return broken


#: What a worker imports as it starts (:meth:`WorkerPool.start`): the planner and its solvers.
WARM_UP_MODULES = ("coverage_planner.core.partition", "coverage_planner.core.fanout", "cvxpy", "pyscipopt",
                   "ortools.constraint_solver.pywrapcp")


def _warm_up() -> None:
    """Imports :data:`WARM_UP_MODULES` (an optional one that is missing is the task's business)."""
    import importlib

    for name in WARM_UP_MODULES:
        try:
            importlib.import_module(name)
        except ImportError:
            pass


#: Thread pools of numerical libraries a worker keeps to one thread (Dask's nannies set the same):
#: one worker per core, so a BLAS thread per core and worker would only contend.
ONE_THREAD_ENV = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")


def one_thread_per_worker() -> None:
    """A local worker's initializer: runs before it imports numpy (spawn starts a fresh interpreter).
    It also starts :func:`_exit_with_parent`."""
    for name in ONE_THREAD_ENV:
        os.environ.setdefault(name, "1")
    import threading

    threading.Thread(target=_exit_with_parent, args=(os.getppid(),), name="exit-with-parent", daemon=True).start()


#: How often a worker looks whether the process that started it is still there (s).
PARENT_POLL_S = 1.0


def _exit_with_parent(parent: int) -> None:
    """Ends this worker when its parent is gone (QGIS or qgis_process killed, not closed): a pool's
    workers hold both ends of their task queue, so they would otherwise wait on it for ever."""
    import time

    while True:
        time.sleep(PARENT_POLL_S)
        if os.getppid() != parent:
            os._exit(0)


def _terminate(pool) -> None:
    """Stops a local pool now: pending tasks dropped, running workers killed.

    The pool's feeder thread may be blocked writing a queued task (a sub-area's trails, the
    fleet's no-fly areas: more than a pipe holds) to workers that will never read it; the pool's
    manager thread would then wait for it for ever, and Python waits for the manager at exit. So
    the call queue is told first not to wait for its feeder (a daemon thread, gone at exit)."""
    procs = list((getattr(pool, "_processes", None) or {}).values())
    queue = getattr(pool, "_call_queue", None)
    manager = getattr(pool, "_executor_manager_thread", None)
    if queue is not None:
        queue.cancel_join_thread()
    pool.shutdown(wait=False, cancel_futures=True)
    for p in procs:
        p.terminate()
    for p in procs:
        p.join(timeout=2.0)
    for p in procs:  # SIGTERM not yet acted on (a worker stalled in a page fault under load): SIGKILL
        if p.is_alive():
            p.kill()
            p.join(timeout=2.0)
    if queue is not None:
        _drain(queue)
    # The pool's manager thread joins the dead workers too; one it reaped first reads as alive here
    # until that thread has recorded its exit code (a plan's caller must find no worker left).
    if manager is not None and manager.is_alive():
        manager.join(timeout=2.0)
    end = time.monotonic() + 2.0
    while any(p.is_alive() for p in procs) and time.monotonic() < end:
        time.sleep(0.02)


def _drain(queue, timeout: float = 2.0) -> None:
    """Lets the pool's feeder thread finish: what it still writes to the killed workers is read
    and dropped here until the pool's manager closes the queue and the feeder exits (no thread
    is left blocked in a write when the interpreter exits)."""
    feeder = getattr(queue, "_thread", None)
    reader = getattr(queue, "_reader", None)
    end = time.monotonic() + timeout
    while feeder is not None and reader is not None and feeder.is_alive() and time.monotonic() < end:
        try:
            if reader.poll(0.05):
                reader.recv_bytes()
        except (OSError, EOFError, TypeError, ValueError):
            # the pool's manager thread closed the queue meanwhile: a closed connection's handle is None,
            # and reading it raises TypeError ('NoneType' object cannot be interpreted as an integer)
            break
    if feeder is not None and feeder.ident is not None:
        # the pool's manager thread creates the feeder and then starts it: one not yet started has written nothing
        try:
            feeder.join(timeout=max(0.0, end - time.monotonic()))
        except RuntimeError:  # created but not started between the check and the join
            pass


@contextmanager
def open_pool(execution: Execution | WorkerPool | None) -> Iterator[WorkerPool]:
    """The pool of one plan: ``execution``'s own (WORKERS=1 when None), closed on exit, or an
    already open pool, which its owner closes."""
    if isinstance(execution, WorkerPool):
        yield execution
        return
    with (execution or Execution(workers=1)).open() as pool:
        yield pool


def _run_dask(fn: Callable[[Any], Any], args: Sequence[Any], n: int, scheduler: str,
              progress: Progress, done: Callable[[int, Outcome], None]) -> list[Outcome]:
    try:
        from distributed import Client, LocalCluster, as_completed
    except ImportError as e:
        raise EngineMissing.coded("ENGINE_DASK_MISSING", "ENGINE=dask needs the Python packages dask and distributed: "
                                  "{install} Or use ENGINE=local.", install=DASK_INSTALL) from e
    cluster = None
    if scheduler:
        client = Client(scheduler, timeout="10s")
    else:
        import multiprocessing

        # The LocalCluster's nannies spawn their workers with this Python too (never QGIS's binary).
        multiprocessing.get_context("spawn").set_executable(python_executable())
        cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(cluster)
    try:
        futures = client.map(_call, [fn] * len(args), list(args), pure=False, retries=1)
        index = {f.key: k for k, f in enumerate(futures)}
        results: dict[int, Outcome] = {}
        it = as_completed(futures, with_results=False)
        while len(results) < len(args):
            if progress.canceled():
                client.cancel(futures)
                if cluster is not None:
                    _kill_local_workers(client)
                raise canceled_error()
            batch = it.next_batch(block=False)
            if not batch:
                time.sleep(POLL_S)
                continue
            for f in batch:
                k = index[f.key]
                try:
                    results[k] = f.result()
                except Exception as e:  # the worker died (after the retry) or the task could not run
                    results[k] = Outcome(error=WorkerLost.coded("TASK_DASK_FAILED", "task {k} failed on the Dask "
                                                                      "cluster: {error}", k=k + 1, error=e))
                done(k, results[k])
            progress.set_fraction(len(results) / len(args))
        return [results[k] for k in range(len(args))]
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def _kill_local_workers(client) -> None:
    """Kills the worker processes of our own LocalCluster now: Dask cannot stop a running task, and
    its nannies wait 4 s before they kill a busy worker. (A remote cluster finishes its running
    tasks on its own; their results are dropped.)"""
    import signal

    try:
        pids = client.run(os.getpid, wait=True)  # runs on each worker's event loop, not its busy thread
    except Exception:  # a worker already gone
        return
    for pid in pids.values():
        try:
            os.kill(pid, signal.SIGKILL if hasattr(signal, "SIGKILL") else signal.SIGTERM)
        except OSError:
            pass


__all__ = ["DASK_INSTALL", "ENGINES", "WORKER_LOST", "EngineMissing", "Execution", "Outcome", "WorkerLost",
           "WorkerPool", "default_workers", "open_pool", "python_executable", "run_tasks"]
