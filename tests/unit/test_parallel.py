"""Tasks on spawned local workers and on a Dask LocalCluster (issue 12)."""

from __future__ import annotations

import os
import time

import pytest

from coverage_planner.core.errors import Canceled, InfeasibleError
from coverage_planner.core.parallel import WorkerLost, python_executable, run_tasks
from coverage_planner.core.progress import NullProgress
from tests.unit import parallel_tasks as tasks


class CancelAfter(NullProgress):
    """A Progress that asks to cancel once ``after`` seconds have passed."""

    def __init__(self, after: float) -> None:
        super().__init__()
        self.t0 = time.perf_counter()
        self.after = after

    def canceled(self) -> bool:
        return time.perf_counter() - self.t0 > self.after


def test_results_in_task_order_whatever_the_workers():
    one = [o.result for o in run_tasks(tasks.square, range(8), workers=1)]
    two = [o.result for o in run_tasks(tasks.square, range(8), workers=2)]
    assert one == two == [x * x for x in range(8)]


def test_a_planning_error_is_a_result_of_its_task():
    out = run_tasks(tasks.refuse_odd, range(4), workers=2)
    assert [o.result for o in out] == [0, None, 2, None]
    assert isinstance(out[1].error, InfeasibleError) and "farm 1" in str(out[1].error)


def test_cancel_stops_the_workers_within_two_seconds():
    t = time.perf_counter()
    with pytest.raises(Canceled):
        run_tasks(tasks.slow, range(4), workers=2, progress=CancelAfter(1.0))
    assert time.perf_counter() - t < 1.0 + 2.0 + 3.0  # cancel seen within POLL_S, workers killed (+ spawn time)


def test_a_dead_worker_is_retried_once_then_reported(tmp_path):
    out = run_tasks(tasks.die_once, [str(tmp_path / "a"), str(tmp_path / "b")], workers=2)
    assert [o.result for o in out] == ["second try", "second try"]
    out = run_tasks(tasks.die_always, [1, 2], workers=2)
    assert all(isinstance(o.error, WorkerLost) for o in out)


def test_worker_python_is_a_python():
    assert "python" in python_executable().lower()


def test_dask_local_cluster_gives_the_same_results():
    pytest.importorskip("distributed", reason="dask[distributed] is in requirements.txt; run make setup")
    out = run_tasks(tasks.square, range(6), workers=2, engine="dask")
    assert [o.result for o in out] == [x * x for x in range(6)]
    out = run_tasks(tasks.refuse_odd, range(3), workers=2, engine="dask")
    assert isinstance(out[1].error, InfeasibleError)


def test_cancel_on_a_dask_local_cluster_kills_its_busy_workers_within_two_seconds():
    pytest.importorskip("distributed", reason="dask[distributed] is in requirements.txt; run make setup")
    import multiprocessing

    class CancelWhenRunning(NullProgress):
        """Cancels 8 s in: the LocalCluster is up and its workers are busy in `slow` (30 s each)."""

        def __init__(self) -> None:
            super().__init__()
            self.asked: float | None = None
            self.t0 = time.perf_counter()

        def canceled(self) -> bool:
            if self.asked is None and time.perf_counter() - self.t0 > 8.0:
                self.asked = time.perf_counter()
            return self.asked is not None

    p = CancelWhenRunning()
    with pytest.raises(Canceled):
        run_tasks(tasks.slow, range(4), workers=2, engine="dask", progress=p)
    assert time.perf_counter() - p.asked < 2.0  # Dask's own nannies wait 4 s before killing a busy worker
    assert not multiprocessing.active_children()


def test_local_workers_keep_numerical_libraries_to_one_thread():
    out = run_tasks(tasks.thread_env, [0, 1], workers=2)
    assert [o.result for o in out] == [("1", "1", "1")] * 2


def test_python_exits_after_a_cancel_with_big_tasks_queued(tmp_path):
    """A cancelled pool must not keep Python from exiting: its feeder thread was blocked writing a
    queued 2 MB task to killed workers, and Python waited at exit for the pool's manager for ever."""
    import subprocess
    import sys
    from pathlib import Path

    script = tmp_path / "cancel_exit.py"
    script.write_text(
        "import time\n"
        "from coverage_planner.core.errors import Canceled\n"
        "from coverage_planner.core.parallel import run_tasks\n"
        "from tests.unit import parallel_tasks as tasks\n"
        "from tests.unit.test_parallel import CancelAfter\n"
        "if __name__ == '__main__':\n"
        "    try:\n"
        "        run_tasks(tasks.slow_big, [bytes(2_000_000)] * 6, workers=2, progress=CancelAfter(4.0))\n"
        "    except Canceled:\n"
        "        print('canceled', flush=True)\n")
    root = Path(__file__).resolve().parents[2]
    t = time.perf_counter()
    proc = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=120, cwd=root,
                          env={**os.environ, "PYTHONPATH": str(root)})
    assert proc.stdout.strip() == "canceled", proc.stderr[-2000:]
    assert time.perf_counter() - t < 4.0 + 20.0  # cancel at 4 s, then exit (spawn and imports included)
