"""Sub-areas on several workers (issue 12): the same plan and log whatever WORKERS, in plan_mission
and in the planuavpaths stage; a failing sub-area is the same error; a bad WORKERS or ENGINE is named."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import shapely

from coverage_planner.core import stages
from coverage_planner.core.errors import InfeasibleError, PlanningError
from coverage_planner.core.model import Fleet
from coverage_planner.core.parallel import DASK_INSTALL, Execution
from coverage_planner.core.pipeline import MissionSettings, mission_rows, plan_mission
from coverage_planner.core.progress import NullProgress
from tests.farms import ll_box, mini_farm

CRS = "EPSG:4326"
FAST = MissionSettings(fleet=Fleet(num_uavs=1), partition_population=40, partition_iterations=3, uav_population=12,
                       uav_iterations=1, miqp_time_limit_s=10.0, seed=5)


def untimed(lines) -> list[str]:
    """Log lines without the seconds they report, and without the per-finished-task lines."""
    return [re.sub(r"\d+(\.\d+)? s\b", "<t> s", m) for m in lines if ": done (" not in m]


def rows_key(rows) -> list:
    return [(shapely.to_wkb(r.geometry), r.m, sorted(r.attributes.items())) for r in rows]


def test_plan_mission_is_the_same_for_one_and_two_workers():
    fields, obstacles, roads, depot = mini_farm(6)
    got = {}
    for w in (1, 2):
        p = NullProgress()
        res = plan_mission(fields, obstacles, roads, depot, crs=CRS, settings=FAST, progress=p,
                           execution=Execution(workers=w))
        got[w] = ({k: rows_key(v) for k, v in mission_rows(res).items()}, untimed(p.warnings),
                  untimed(p.messages))
        assert len(res.partition.subareas) >= 2
    assert got[1][0] == got[2][0]
    assert got[1][1] == got[2][1]  # the workers' warnings replayed in sub-area order
    assert got[1][2] == got[2][2]


def test_planuavpaths_stage_is_the_same_for_one_and_two_workers():
    fields, obstacles, roads, _ = mini_farm(6)
    part = stages.run_partition(fields, obstacles, roads, crs=CRS, settings=FAST)
    subs = [(r.attributes["subarea_id"], r.geometry) for r in part.subareas]
    out = {}
    for w in (1, 2):
        p = NullProgress()
        res = stages.run_uav_paths(subs, obstacles, None, roads, crs=CRS, settings=FAST, progress=p,
                                   execution=Execution(workers=w))
        out[w] = (rows_key(res.trails), rows_key(res.uav_paths), res.stops, res.stop_source,
                  untimed(p.messages), untimed(p.warnings))
        if w == 2:
            done = [m for m in p.messages if ": done (" in m]
            assert len(done) == len(subs) and done[-1].endswith(f"({len(subs)} of {len(subs)}).")
    assert out[1] == out[2]


def test_a_failing_subarea_is_the_same_named_error_with_two_workers():
    fields, _, _, _ = mini_farm(3)
    far = ll_box(5000, 5000, 5090, 5070)  # no stop of the others is near: its own stop is ~7 km from the car
    subs = [(1, fields[0][1]), (2, fields[1][1]), (3, far)]
    stops = [(sid, None, fields[0][1].centroid) for sid, _ in subs]
    msgs = []
    for w in (1, 2):
        with pytest.raises(InfeasibleError) as err:
            stages.run_uav_paths(subs, (), stops, None, crs=CRS, settings=FAST, execution=Execution(workers=w))
        msgs.append(str(err.value))
    assert msgs[0] == msgs[1] and msgs[0].startswith("sub-area 3:")


@pytest.mark.parametrize("kw, match", [({"workers": -1}, "WORKERS must be a whole number of at least 0"),
                                       ({"workers": 1.5}, "WORKERS"), ({"engine": "spark"}, "ENGINE must be one of")])
def test_bad_execution_settings_are_named(kw, match):
    with pytest.raises(PlanningError, match=match):
        Execution(**kw)


def test_the_dask_install_command_is_the_pin_of_requirements():
    req = (Path(__file__).resolve().parents[2] / "requirements.txt").read_text(encoding="utf-8")
    pin = re.search(r"^dask\[distributed\]==\S+", req, re.M).group(0)
    assert f"pip install '{pin}'" in DASK_INSTALL


def test_dask_local_cluster_of_two_workers_gives_the_same_plan():
    pytest.importorskip("distributed", reason="dask[distributed] is in requirements.txt; run make setup")
    fields, obstacles, roads, depot = mini_farm(6)
    got = []
    for ex in (Execution(workers=1), Execution(workers=2, engine="dask")):
        res = plan_mission(fields, obstacles, roads, depot, crs=CRS, settings=FAST, execution=ex)
        got.append({k: rows_key(v) for k, v in mission_rows(res).items()})
    assert got[0] == got[1]


def test_a_subarea_whose_worker_dies_twice_is_named():
    from coverage_planner.core.fanout import run_in_order
    from coverage_planner.core.parallel import WorkerLost
    from tests.unit import parallel_tasks as tasks

    with pytest.raises(WorkerLost, match=r"^sub-area 4: the worker process planning it died on both tries"):
        run_in_order(tasks.die_always, [1, 2], ["sub-area 4", "sub-area 9"], Execution(workers=2), NullProgress())


def test_draining_a_pool_whose_feeder_is_created_but_not_started_does_not_raise():
    """The pool's manager thread creates the call queue's feeder thread and then starts it; a plan
    that stops on bad input at that moment drained the queue and joined a thread not started
    ("cannot join thread before it is started": an internal error instead of the input's message)."""
    import threading
    from types import SimpleNamespace

    from coverage_planner.core.parallel import _drain

    queue = SimpleNamespace(_thread=threading.Thread(target=lambda: None), _reader=None)
    _drain(queue, timeout=0.1)  # raised RuntimeError before
    assert not queue._thread.is_alive()
