"""Top-level task functions for tests/unit/test_parallel.py (spawned workers import them by name)."""

from __future__ import annotations

import os
import time
from pathlib import Path

from coverage_planner.core.errors import InfeasibleError


def square(x: int) -> int:
    time.sleep(0.05 * (5 - x % 5))  # later tasks finish first: results must still come back in order
    return x * x


def refuse_odd(x: int) -> int:
    if x % 2:
        raise InfeasibleError(f"farm {x}: out of radio range")
    return x


def slow(x: int) -> int:
    time.sleep(30)
    return x


def die_once(marker: str) -> str:
    """Kills its worker the first time (the marker file does not exist yet), then succeeds."""
    p = Path(marker)
    if not p.exists():
        p.write_text("died")
        os._exit(3)
    return "second try"


def die_always(_: object) -> None:
    os._exit(4)


def thread_env(_: object) -> tuple[str | None, ...]:
    """What a worker's numerical libraries were told (before numpy was imported)."""
    return tuple(os.environ.get(k) for k in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"))


def slow_big(payload: bytes) -> int:
    """30 s on a task whose argument is bigger than a pipe holds (queued ones block the pool's feeder)."""
    time.sleep(30)
    return len(payload)


def pid(_: object) -> int:
    """The worker's process id."""
    return os.getpid()
