"""Shared test set-up: environment defaults so a bare `pytest` behaves like `make test`."""

from __future__ import annotations

import os
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
os.environ.setdefault("PROJ_DATA", "/usr/share/proj")
os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

# Property tests draw the same examples on every run (as every random choice here takes a seed):
# a failure is then reproducible, and CI does not depend on luck.
from hypothesis import settings as _hyp_settings  # noqa: E402

_hyp_settings.register_profile("coverage_planner", derandomize=True, deadline=None, print_blob=True)
_hyp_settings.load_profile("coverage_planner")


# ---------------------------------------------------------------------------- exit
# QGIS's own teardown at interpreter exit can crash (a Qt object freed after QGIS: seen as a segfault
# after the summary, which made `make test` fail with every test passed). Once pytest has printed its
# summary, the process ends here with pytest's own exit status; nothing of ours runs after this point.
_EXIT_STATUS = {}


def pytest_sessionfinish(session, exitstatus):
    _EXIT_STATUS["status"] = int(exitstatus)


import pytest  # noqa: E402


@pytest.hookimpl(tryfirst=True)
def pytest_unconfigure(config):
    import os
    import sys

    if "status" in _EXIT_STATUS and os.environ.get("COVERAGE_PLANNER_HARD_EXIT", "1") == "1":
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(_EXIT_STATUS["status"])
