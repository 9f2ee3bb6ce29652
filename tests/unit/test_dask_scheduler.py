"""DASK_SCHEDULER (issue 12): a real `dask scheduler` and `dask worker` processes that do not have
the plugin; Client.upload_file of scripts/core_zip.py's zip gives them the core, and the plan is
the one planned here."""

from __future__ import annotations

import os
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest
import shapely

from coverage_planner.core.model import Fleet
from coverage_planner.core.parallel import Execution
from coverage_planner.core.pipeline import MissionSettings, mission_rows, plan_mission
from tests.farms import mini_farm

ROOT = Path(__file__).resolve().parents[2]
FAST = MissionSettings(fleet=Fleet(num_uavs=1), partition_population=40, partition_iterations=3, uav_population=12,
                       uav_iterations=1, miqp_time_limit_s=10.0, seed=7)


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture
def cluster(tmp_path):
    """A scheduler and one `dask worker` with 2 processes, started without the project on their path."""
    pytest.importorskip("distributed", reason="dask[distributed] is in requirements.txt; run make setup")
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    addr = f"tcp://127.0.0.1:{_free_port()}"
    port = addr.rsplit(":", 1)[1]
    procs = [subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_scheduler", "--host", "127.0.0.1",
                               "--port", port, "--no-dashboard"], cwd=tmp_path, env=env,
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)]
    time.sleep(1.0)
    procs.append(subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_worker", addr, "--nworkers", "2",
                                   "--nthreads", "1", "--no-dashboard"], cwd=tmp_path, env=env,
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
    try:
        yield addr
    finally:
        for p in reversed(procs):
            p.terminate()
        for p in procs:
            try:
                p.wait(timeout=10)
            except subprocess.TimeoutExpired:
                p.kill()


def test_workers_without_the_plugin_plan_the_same_after_upload_file(cluster, tmp_path):
    import importlib

    from distributed import Client

    z = tmp_path / "core.zip"
    subprocess.run([sys.executable, str(ROOT / "scripts" / "core_zip.py"), str(z)], check=True, capture_output=True)
    with Client(cluster, timeout="30s") as client:
        client.wait_for_workers(2, timeout=60)
        with pytest.raises(ModuleNotFoundError):  # the workers have the dependencies, not the planner
            client.run(importlib.import_module, "coverage_planner.core.fanout")
        client.upload_file(str(z))
        client.run(importlib.import_module, "coverage_planner.core.fanout")
    fields, obstacles, roads, depot = mini_farm(6)
    got = []
    for ex in (Execution(workers=1), Execution(workers=2, engine="dask", scheduler=cluster)):
        res = plan_mission(fields, obstacles, roads, depot, crs="EPSG:4326", settings=FAST, execution=ex)
        got.append({k: [(shapely.to_wkb(r.geometry), r.m, sorted(r.attributes.items())) for r in v]
                    for k, v in mission_rows(res).items()})
        assert len(res.partition.subareas) >= 2
    assert got[0] == got[1]
