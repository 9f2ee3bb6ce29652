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


def test_workers_end_when_their_parent_is_killed(tmp_path):
    """QGIS or qgis_process killed (not closed) must not leave its workers behind: they held both ends of
    their task queue and waited on it for ever (seen here: orphans of killed benchmarks, 40 min later)."""
    import signal
    import subprocess
    import sys
    from pathlib import Path

    script = tmp_path / "orphans.py"
    script.write_text(
        "import time\n"
        "from coverage_planner.core.parallel import Execution\n"
        "if __name__ == '__main__':\n"
        "    with Execution(workers=2).open() as pool:\n"
        "        while not pool.ready:\n"
        "            time.sleep(0.1)\n"
        "        print(' '.join(str(p) for p in pool._pool._processes), flush=True)\n"
        "        time.sleep(600)\n")
    root = Path(__file__).resolve().parents[2]
    proc = subprocess.Popen([sys.executable, str(script)], stdout=subprocess.PIPE, text=True, cwd=root,
                            env={**os.environ, "PYTHONPATH": str(root)})
    try:
        pids = [int(p) for p in proc.stdout.readline().split()]
        assert len(pids) == 2
        for pid in pids:
            os.kill(pid, 0)  # alive
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=10)
        deadline = time.perf_counter() + 10
        alive = pids
        while alive and time.perf_counter() < deadline:
            time.sleep(0.2)
            alive = [p for p in pids if _alive(p)]
        assert not alive, f"workers {alive} outlived their killed parent"
    finally:
        if proc.poll() is None:
            proc.kill()


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    # a zombie (exited, not yet reaped by init) counts as gone
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().split()[2] != "Z"
    except OSError:
        return False


# ---------------------------------------------------------------------------- one pool for a whole plan


def started(pool):
    """``pool`` once its workers have started up (before that, its map works in this process)."""
    deadline = time.perf_counter() + 60
    while not pool.ready:
        assert time.perf_counter() < deadline, "the workers did not start"
        time.sleep(0.1)
    return pool


def test_a_plans_pool_maps_in_order_keeps_its_workers_and_retries_a_dead_one(tmp_path):
    import multiprocessing

    from coverage_planner.core.parallel import Execution

    with Execution(workers=2).open() as pool:
        assert pool.size == 2
        assert pool.map(tasks.pid, range(2)) == [os.getpid()] * 2  # here while the workers start up
        started(pool)
        assert pool.map(tasks.square, range(7)) == [x * x for x in range(7)]
        pids = {p for _ in range(3) for p in pool.map(tasks.pid, range(6))}
        assert len(pids) <= 2 and os.getpid() not in pids  # the same two workers, call after call
        assert pool.map(tasks.die_once, [str(tmp_path / "a"), str(tmp_path / "b")]) == ["second try"] * 2
        assert pool.map(tasks.square, range(3)) == [0, 1, 4]  # here, while a new pool starts up
        assert os.getpid() not in started(pool).map(tasks.pid, range(4))
        with pytest.raises(InfeasibleError, match="farm 1"):
            pool.map(tasks.refuse_odd, range(4))
        with pytest.raises(WorkerLost):
            started(pool).map(tasks.die_always, [1, 2])
    assert not multiprocessing.active_children()
    with Execution(workers=1).open() as here:
        assert here.size == 1 and here.map(tasks.pid, range(2)) == [os.getpid()] * 2


def _spread_farm():
    import numpy as np
    from shapely.geometry import MultiPolygon, box

    farm = MultiPolygon([box(0, 0, 150, 120), box(160, 0, 300, 120), box(0, 140, 300, 200)])
    xs = np.arange(0, 301, 10.0)
    stops = np.vstack([np.column_stack([xs, np.full_like(xs, -5.0)]), np.column_stack([xs, np.full_like(xs, 205.0)])])
    return farm, stops


def test_the_partition_on_two_workers_is_the_partition_in_this_process():
    """Its GA's fitness, the candidates' feasibility checks and the fields' trail lengths run on the
    workers; the random choices and the search stay here: the same sub-areas, stops, witness sorties
    and fitness histories, bit for bit."""
    import shapely

    from coverage_planner.core.parallel import Execution
    from coverage_planner.core.partition import partition_farm
    from tests.unit.test_partition import SMALL

    farm, stops = _spread_farm()
    kw = dict(stop_candidates=stops, seed=1, population=40, iterations=6)
    with Execution(workers=2).open() as pool:
        started(pool)
        sent: list[str] = []
        real = pool.map
        pool.map = lambda fn, args, progress=None: (sent.append((fn.__name__, pool.ready)), real(fn, args, progress))[1]
        two = partition_farm(farm, SMALL, workers=pool, **kw)
    one = partition_farm(farm, SMALL, **kw)
    assert {"_cell_stats_task", "_check_task", "_trail_length_task"} <= {name for name, _ in sent}
    assert all(on_workers for _, on_workers in sent)
    assert [shapely.to_wkb(s.geometry) for s in one.subareas] == [shapely.to_wkb(s.geometry) for s in two.subareas]
    assert one.subareas == two.subareas and one.stops == two.stops and one.sorties == two.sorties
    assert [r.best for r in one.ga_runs] == [r.best for r in two.ga_runs]
    assert [r.mean for r in one.ga_runs] == [r.mean for r in two.ga_runs]
    assert one.timings["checks"] == two.timings["checks"]


def test_cancel_during_a_partition_on_workers_stops_them_within_two_seconds():
    import multiprocessing

    from shapely.geometry import box

    from coverage_planner.core.model import Fleet
    from coverage_planner.core.parallel import Execution
    from coverage_planner.core.partition import partition_farm

    class CancelAfterAGeneration(NullProgress):
        """Cancels once the GA has reported a generation (the workers are up and evaluating)."""

        asked_at: float | None = None

        def canceled(self) -> bool:
            if self.fraction > 0 and self.asked_at is None:
                self.asked_at = time.perf_counter()
            return self.asked_at is not None

    p = CancelAfterAGeneration()
    with pytest.raises(Canceled, match="Canceled by the user"):
        with Execution(workers=2).open() as pool:
            started(pool)
            partition_farm(box(0, 0, 1010, 611.1), Fleet(), seed=0, population=4000, iterations=200,
                           workers=pool, progress=p)
    assert p.asked_at is not None and time.perf_counter() - p.asked_at < 2.0
    assert not multiprocessing.active_children()
