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
