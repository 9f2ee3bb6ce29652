"""The desktop's offer to install missing Python packages (a message bar, once), and the install
itself as a background task (coverage_planner.deps does the work)."""

from __future__ import annotations

from pathlib import Path

from qgis.core import Qgis, QgsApplication, QgsMessageLog, QgsSettings, QgsTask

from .. import deps
from .i18n import tr

SETTING = "coverage_planner/dependencies_offered"  # the missing set the bar was last shown for


class Installer:
    def __init__(self, iface, target: Path) -> None:
        self.iface = iface
        self.target = target
        self.task: QgsTask | None = None

    def offer_once(self) -> None:
        """Shows the offer when packages are missing, once for each set of missing packages."""
        names = deps.missing()
        if not names:
            return
        key = ",".join(sorted(names))
        settings = QgsSettings()
        if settings.value(SETTING, "") == key:
            return
        settings.setValue(SETTING, key)
        self._offer(names)

    def offer_or_install(self) -> None:
        names = deps.missing()
        if not names:
            self.iface.messageBar().pushMessage(tr("Coverage planner"), tr(
                "Every Python package the planner needs is installed."), Qgis.MessageLevel.Success, 5)
            return
        self._offer(names)

    def _offer(self, names: list[str]) -> None:
        from qgis.PyQt.QtWidgets import QPushButton

        bar = self.iface.messageBar()
        text = tr("The planner needs the Python packages {}, which QGIS's Python does not have. Install them for "
                  "this QGIS profile (pinned versions, about 200 MB)?").format(", ".join(names))
        widget = bar.createMessage(tr("Coverage planner"), text)
        button = QPushButton(tr("Install"), widget)

        def start() -> None:
            bar.popWidget(widget)
            self.install(names)

        button.clicked.connect(start)
        widget.layout().addWidget(button)
        bar.pushWidget(widget, Qgis.MessageLevel.Warning, 0)

    def install(self, names: list[str]) -> None:
        bar = self.iface.messageBar()
        try:
            plan = deps.plan_install(names, self.target)
        except deps.DependencyProblem as e:
            bar.pushMessage(tr("Coverage planner"), str(e), Qgis.MessageLevel.Critical, 0)
            return

        def run(task: QgsTask):
            return deps.run_install(plan, on_line=lambda line: QgsMessageLog.logMessage(line, "Coverage planner"),
                                    canceled=task.isCanceled)

        def finished(exception, result=None) -> None:
            ok, log = result if result else (False, str(exception))
            if ok:
                deps.activate(self.target)
                still = deps.missing()
                if not still:
                    bar.pushMessage(tr("Coverage planner"), tr("The Python packages are installed in {}.").format(
                        self.target), Qgis.MessageLevel.Success, 10)
                    return
                log = tr("still missing: {}").format(", ".join(still))
            bar.pushMessage(tr("Coverage planner"), tr(
                "The packages could not be installed (no network, or no write access to the profile?). pip said: {} "
                "— install them yourself with: {}").format(log.splitlines()[-1] if log else "",
                                                           deps.manual_hint(names, self.target)),
                Qgis.MessageLevel.Critical, 0)

        self.task = QgsTask.fromFunction(tr("Installing Python packages for the coverage planner"), run,
                                         on_finished=finished)
        QgsApplication.taskManager().addTask(self.task)
        bar.pushMessage(tr("Coverage planner"), tr("Installing {} in the background (see the task bar)…").format(
            ", ".join(names)), Qgis.MessageLevel.Info, 10)
