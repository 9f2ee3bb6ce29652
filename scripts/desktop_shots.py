"""Tries the plugin as a desktop user would, and saves screenshots of what they see.

The QGIS desktop (``qgis``, its real main window) on a virtual X display (``xvfb-run``: run
``scripts/setup --desktop`` once), a fresh profile per language, the plugin zip installed through
the Plugin Manager's *Install from ZIP* code, the sample farm's layers loaded into the project,
planmission's dialog opened on them, run with its defaults, and the result in the map:

    source scripts/env.sh && .venv/bin/python scripts/desktop_shots.py [OUT_DIR] [--lang en,ja]

Each language gives OUT_DIR/<lang>_1_installed.png (main window after the install),
<lang>_2_dialog.png (the dialog: parameters and help), <lang>_3_log.png (the dialog's log after
the run), <lang>_4_map.png (the main window with the styled outputs), <lang>_5_model.png (the model's
dialog), and <lang>_log.txt (what the run told the user). The plugin's Python packages come from the
project's .venv (a user installs them with Plugins > Coverage planner > Install Python packages…).
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

try:
    ROOT = Path(__file__).resolve().parents[1]
except NameError:  # run by QGIS's --code, which has no __file__: the inner part needs no ROOT
    ROOT = Path.cwd()
FARM = ROOT / "tests" / "data" / "sample_farm"


def outer(argv: list[str]) -> int:
    args = [a for a in argv if not a.startswith("--")]
    out = Path(args[0]) if args else ROOT / "out" / "desktop"
    langs = next((a.split("=", 1)[1] for a in argv if a.startswith("--lang=")), "en,ja").split(",")
    out.mkdir(parents=True, exist_ok=True)
    zip_path = out / "coverage_planner.zip"
    subprocess.run([sys.executable, str(ROOT / "scripts" / "make_zip.py"), str(zip_path)], check=True)
    site = subprocess.run([sys.executable, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                          capture_output=True, text=True, check=True).stdout.strip()
    rc = 0
    for lang in langs:
        profiles = ROOT / ".tmp" / "desktop" / lang
        subprocess.run(["rm", "-rf", str(profiles)], check=True)
        profiles.mkdir(parents=True)
        env = {k: v for k, v in os.environ.items()
               if k not in ("QT_QPA_PLATFORM", "QGIS_PLUGINPATH", "QGIS_CUSTOM_CONFIG_PATH", "PYTHONPATH")}
        env.update(PYTHONPATH=site, DESK_INNER="1", DESK_ZIP=str(zip_path), DESK_OUT=str(out), DESK_LANG=lang,
                   DESK_FARM=str(FARM))
        t0 = time.time()
        cmd = ["xvfb-run", "-a", "-s", "-screen 0 1600x1000x24", "qgis", "--profiles-path", str(profiles), "--nologo",
               "--noversioncheck", "--lang", lang, "--code", str(Path(__file__).resolve())]
        proc = subprocess.run(cmd,
                              env=env, capture_output=True, text=True, timeout=1200)
        (out / f"{lang}_qgis_stderr.txt").write_text(proc.stderr[-20000:], encoding="utf-8")
        done = (out / f"{lang}_done.txt").exists()
        print(f"{lang}: QGIS exited {proc.returncode} after {time.time() - t0:.0f} s; "
              f"{'all shots taken' if done else 'NOT finished: see ' + str(out / f'{lang}_qgis_stderr.txt')}")
        rc = rc or (0 if done else 1)
    return rc


# ------------------------------------------------------------------ inside the QGIS desktop


def inner() -> None:
    from qgis.core import QgsApplication, QgsProject, QgsVectorLayer
    from qgis.PyQt.QtCore import QTimer
    from qgis.PyQt.QtWidgets import QTextEdit
    from qgis.utils import iface

    out, lang, farm = Path(os.environ["DESK_OUT"]), os.environ["DESK_LANG"], Path(os.environ["DESK_FARM"])
    log = open(out / f"{lang}_log.txt", "w", encoding="utf-8")
    state: dict = {}

    def say(text: str) -> None:
        log.write(text + "\n")
        log.flush()

    def shot(widget, name: str) -> None:
        QgsApplication.processEvents()
        widget.grab().save(str(out / f"{lang}_{name}.png"))
        say(f"shot {name}: {widget.width()}x{widget.height()}")

    def later(ms: int, fn) -> None:
        def run():
            try:
                fn()
            except Exception:  # noqa: BLE001 - the log says what broke; QGIS must still exit
                import traceback

                say(traceback.format_exc())
                QgsApplication.exit(1)
        QTimer.singleShot(ms, run)

    def message(text, tag, level) -> None:  # QGIS's log messages panel, e.g. Processing's tracebacks
        say(f"[log {tag} {int(level)}] {text}")

    QgsApplication.messageLog().messageReceived.connect(message)

    def install() -> None:
        iface.mainWindow().resize(1600, 1000)
        import pyplugin_installer

        pyplugin_installer.instance().installFromZipFile(os.environ["DESK_ZIP"])
        import coverage_planner

        say(f"installed from {coverage_planner.__file__}")
        for name in ("fields", "obstacles", "nofly", "roads", "depot"):
            lyr = QgsVectorLayer(str(farm / f"{name}.geojson"), name, "ogr")
            QgsProject.instance().addMapLayer(lyr)
            state[name] = lyr
        iface.zoomToActiveLayer()
        later(1500, lambda: (shot(iface.mainWindow(), "1_installed"), later(200, dialog)))

    def dialog() -> None:
        import processing

        params = {"FIELDS": state["fields"], "OBSTACLES": state["obstacles"], "NO_FLY": state["nofly"],
                  "ROADS": state["roads"], "DEPOT": state["depot"], "REPORT": str(out / f"{lang}_report.html")}
        dlg = processing.createAlgorithmDialog("coverageplanner:planmission", params)
        dlg.resize(1200, 860)
        dlg.show()
        state["dlg"] = dlg
        say(f"dialog: {dlg.windowTitle()}")
        later(1500, lambda: (shot(dlg, "2_dialog"), run()))

    def run() -> None:
        dlg = state["dlg"]
        state["t0"] = time.time()
        dlg.runButton().click()
        later(2000, wait)

    def log_text(dlg) -> str:
        return "\n".join(w.toPlainText() for w in dlg.findChildren(QTextEdit) if w.objectName() == "txtLog")

    def wait() -> None:
        dlg = state["dlg"]
        # the run is a background task (in any language): done when no task is left and the log says so
        done = QgsApplication.taskManager().countActiveTasks() == 0 and "Results" in log_text(dlg) \
            or QgsApplication.taskManager().countActiveTasks() == 0 and time.time() - state["t0"] > 20
        if not done and time.time() - state["t0"] < 900:
            later(1000, wait)
            return
        later(1500, lambda: report(dlg))

    def report(dlg) -> None:
        say(f"run finished after {time.time() - state['t0']:.0f} s")
        say("--- the dialog's log:\n" + log_text(dlg))
        shot(dlg, "3_log")
        dlg.close()
        later(3000, lambda: (shot(iface.mainWindow(), "4_map"), later(200, model)))

    def model() -> None:
        import processing

        dlg = processing.createAlgorithmDialog("coverageplanner:coveragemission", {})
        dlg.resize(1200, 860)
        dlg.show()
        state["mdlg"] = dlg
        later(1500, lambda: (shot(dlg, "5_model"), dlg.close(), finish()))

    def finish() -> None:
        (out / f"{lang}_done.txt").write_text("ok\n")
        log.close()
        QgsProject.instance().setDirty(False)
        QgsApplication.exit(0)

    later(3000, install)


if os.environ.get("DESK_INNER"):
    inner()
elif __name__ == "__main__":
    sys.exit(outer(sys.argv[1:]))
