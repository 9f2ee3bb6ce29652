"""The Python packages the planning core needs, and installing the missing ones from inside QGIS.

The way the QPIP plugin does it: QGIS's own Python runs ``pip install --target`` into a folder of
the plugin's in the QGIS profile (``<profile>/python/dependencies/coverage_planner/py3.11``), pinned
as in requirements.txt, and the plugin puts that folder on ``sys.path`` when it loads. ``--target``
installs outside the interpreter's environment, so Debian 12's "externally-managed-environment"
refusal does not apply, and nothing system-wide changes. Only the missing packages are installed
(a package QGIS's Python already has, e.g. Debian's numpy, is used as it is). No QGIS import here:
the plugin, the algorithms and the test share it.
"""

from __future__ import annotations

import importlib
import importlib.util
import os
import re
import shutil
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Sequence

from .__about__ import PLUGIN_DIR

#: What the planning core imports, as (import name, requirement name) pairs.
PACKAGES = (("numpy", "numpy"), ("shapely", "shapely"), ("pyclipper", "pyclipper"), ("scipy", "scipy"),
            ("ortools", "ortools"), ("cvxpy", "cvxpy"), ("pyscipopt", "pyscipopt"), ("pyproj", "pyproj"))
#: Not installed with pip: a pip pyproj wheel crashes QGIS at exit (requirements.txt); the system's is used.
SYSTEM_ONLY = {"pyproj": "Debian/Ubuntu: sudo apt install python3-pyproj; elsewhere it comes with QGIS"}


def requirements_file() -> Path:
    """requirements.txt: beside the package in the repository, inside it in the plugin zip."""
    inside = PLUGIN_DIR / "requirements.txt"
    return inside if inside.exists() else PLUGIN_DIR.parent / "requirements.txt"


def pins(path: Path | None = None) -> dict[str, str]:
    """requirement name -> ``name==version`` line of requirements.txt."""
    out = {}
    for line in (path or requirements_file()).read_text(encoding="utf-8").splitlines():
        line = line.split("#", 1)[0].strip()
        m = re.match(r"^([A-Za-z0-9_.-]+)(\[[^\]]*\])?==(\S+)$", line)
        if m:
            out[m.group(1).lower()] = f"{m.group(1)}=={m.group(3)}"
    return out


def deps_dir(profile_dir: str | os.PathLike | None = None) -> Path:
    """The plugin's package folder in the QGIS profile (one per Python version)."""
    if profile_dir is None:
        from qgis.core import QgsApplication

        profile_dir = QgsApplication.qgisSettingsDirPath()
    v = sys.version_info
    return Path(profile_dir) / "python" / "dependencies" / "coverage_planner" / f"py{v.major}.{v.minor}"


def activate(folder: Path) -> bool:
    """Puts ``folder`` on ``sys.path`` (after QGIS's own packages, so it only adds what is missing)."""
    if not folder.is_dir():
        return False
    if str(folder) not in sys.path:
        sys.path.append(str(folder))
    importlib.invalidate_caches()
    return True


def missing(import_names: Sequence[str] | None = None) -> list[str]:
    """The import names (of ``import_names``, default all the core needs) that cannot be imported."""
    names = list(import_names) if import_names is not None else [n for n, _ in PACKAGES]
    return [n for n in names if importlib.util.find_spec(n) is None]


def find_python() -> str | None:
    """The Python interpreter QGIS runs (inside QGIS ``sys.executable`` is QGIS itself)."""
    v = sys.version_info
    exe = "python.exe" if os.name == "nt" else f"python{v.major}.{v.minor}"
    candidates = [Path(sys.prefix) / exe, Path(sys.prefix) / "bin" / exe, Path(sys.base_prefix) / "bin" / exe,
                  Path(sys.executable)]
    which = shutil.which(exe)
    if which:
        candidates.append(Path(which))
    for c in candidates:
        if c.is_file() and os.access(c, os.X_OK) and _version(str(c)) == (v.major, v.minor):
            return str(c)
    return None


def _version(python: str) -> tuple[int, int] | None:
    try:
        out = subprocess.run([python, "-c", "import sys; print(sys.version_info[0], sys.version_info[1])"],
                             capture_output=True, text=True, timeout=30)
        a, b = out.stdout.split()
        return int(a), int(b)
    except (OSError, ValueError, subprocess.SubprocessError):
        return None


class DependencyProblem(Exception):
    """The packages cannot be installed from inside QGIS; the message says what to do instead."""


@dataclass(frozen=True)
class InstallPlan:
    """One ``pip install --target`` run: the interpreter, the folder, the pinned requirements."""

    python: str
    target: Path
    requirements: tuple[str, ...]
    no_binary: tuple[str, ...] = ()

    def command(self) -> list[str]:
        cmd = [self.python, "-m", "pip", "install", "--disable-pip-version-check", "--no-input", "--upgrade",
               "--target", str(self.target)]
        for name in self.no_binary:
            cmd += ["--no-binary", name]
        return cmd + list(self.requirements)

    def command_line(self) -> str:
        import shlex

        return " ".join(shlex.quote(c) for c in self.command())


def plan_install(names: Sequence[str], target: Path) -> InstallPlan:
    """How to install the import ``names``, pinned as in requirements.txt, into ``target``.

    Raises
    ------
    DependencyProblem : no interpreter or pip, a package only the system provides, or shapely without
        the build tools it is built with on Linux (each message says what to do).
    """
    system = [n for n in names if n in SYSTEM_ONLY]
    if system:
        raise DependencyProblem("; ".join(f"{n}: {SYSTEM_ONLY[n]}" for n in system))
    python = find_python()
    if python is None:
        raise DependencyProblem(
            "QGIS's Python interpreter was not found next to QGIS, so the packages cannot be installed from here. "
            f"Install them into the Python that runs QGIS: {manual_hint(names, target)}")
    pip = subprocess.run([python, "-m", "pip", "--version"], capture_output=True, text=True, timeout=60)
    if pip.returncode != 0:
        raise DependencyProblem(
            f"{python} has no pip. Debian/Ubuntu: sudo apt install python3-pip; then use "
            "Plugins > Coverage planner > Install Python packages again.")
    req_of = dict(PACKAGES)
    pinned = pins()
    reqs = tuple(pinned.get(req_of[n], req_of[n]) for n in names)
    no_binary: tuple[str, ...] = ()
    if "shapely" in names and sys.platform.startswith("linux"):
        # requirements.txt: shapely is built against the system's GEOS (the wheel's GEOS fails inside QGIS).
        if shutil.which("geos-config") is None or shutil.which("cc") is None:
            raise DependencyProblem(
                "shapely is built from source against the system's GEOS, which needs the build tools: Debian/Ubuntu: "
                "sudo apt install build-essential libgeos-dev python3-dev; then use Plugins > Coverage planner > "
                "Install Python packages again.")
        no_binary = ("shapely",)
    return InstallPlan(python, target, reqs, no_binary)


def run_install(plan: InstallPlan, *, on_line: Callable[[str], None] | None = None,
                canceled: Callable[[], bool] | None = None) -> tuple[bool, str]:
    """Runs ``plan``; returns (success, the last lines of pip's output). No network, no write access
    to the profile or a failed build come back as ``False`` with pip's own words."""
    try:
        plan.target.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        return False, f"{plan.target} cannot be created ({e}): the QGIS profile folder is not writable."
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME", "VIRTUAL_ENV")}
    env["PIP_NO_WARN_SCRIPT_LOCATION"] = "1"
    try:
        proc = subprocess.Popen(plan.command(), stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)
    except OSError as e:
        return False, str(e)
    lines: list[str] = []
    assert proc.stdout is not None
    for line in proc.stdout:
        lines.append(line.rstrip())
        if on_line is not None:
            on_line(line.rstrip())
        if canceled is not None and canceled():
            proc.kill()
            proc.wait()
            return False, "canceled"
    ok = proc.wait() == 0
    return ok, "\n".join(lines[-25:])


def manual_hint(names: Sequence[str], target: Path | None = None) -> str:
    """The command a user can run themselves (a terminal), pinned as in requirements.txt."""
    req_of = dict(PACKAGES)
    pinned = pins()
    reqs = " ".join(pinned.get(req_of.get(n, n), n) for n in names if n not in SYSTEM_ONLY)
    where = f'--target "{target}"' if target is not None else "--user"
    return f"python3 -m pip install {where} --no-binary shapely {reqs}".strip()


__all__ = ["DependencyProblem", "InstallPlan", "PACKAGES", "activate", "deps_dir", "find_python", "manual_hint",
           "missing", "pins", "plan_install", "run_install"]
