"""planmission's progress as named steps: QgsProcessingMultiStepFeedback over the core's steps."""

from __future__ import annotations

from typing import Sequence

from qgis.core import QgsProcessingFeedback, QgsProcessingMultiStepFeedback

from .base import FeedbackProgress
from .i18n import tr

#: What the dialog shows for each step, the core's (pipeline.MISSION_STEPS) between reading and writing.
STEP_LABELS = {
    "read": "Reading the layers",
    "prepare": "Preparing the farm and the road network",
    "partition": "Partitioning the farm into sub-areas",
    "uavs": "Planning the UAV sorties of each sub-area",
    "car": "Choosing the car's stops and tour",
    "check": "Checking the plan",
    "write": "Writing the outputs",
}


class StepFeedback(FeedbackProgress):
    """The core's Progress (with steps) on a QgsProcessingMultiStepFeedback: each step gets the whole
    progress bar's share of its own, its name over the bar and in the log.

    ``core_steps`` are the core driver's (key, start, end): the fractions it reports between
    ``start`` and ``end`` are that step's 0–100 %. ``before`` and ``after`` are the floor's own steps,
    whose fractions are their own.
    """

    def __init__(self, feedback: QgsProcessingFeedback | None, core_steps: Sequence[tuple[str, float, float]],
                 *, before: Sequence[str] = ("read",), after: Sequence[str] = ("write",)) -> None:
        self.keys = [*before, *(k for k, _, _ in core_steps), *after]
        self.spans = {k: (a, b) for k, a, b in core_steps}
        self.parent = feedback
        self.multi = QgsProcessingMultiStepFeedback(len(self.keys), feedback) if feedback is not None else None
        super().__init__(self.multi)
        self.current: str | None = None

    def step(self, key: str) -> None:
        i = self.keys.index(key)
        self.current = key
        if self.multi is None:
            return
        self.multi.setCurrentStep(i)
        self.multi.setProgress(0.0)  # QgsFeedback drops a value equal to its last: the new step starts at 0
        label = tr(STEP_LABELS[key])
        # the progress text is the step's log line too: the dialog's log and qgis_process show it
        # (a pushInfo as well printed every step twice there)
        self.multi.setProgressText(tr("Step {} of {}: {}").format(i + 1, len(self.keys), label))

    def set_fraction(self, fraction: float) -> None:
        """A core step's fraction is the core driver's (mapped onto the step); the floor's own
        steps (reading, writing) give their own fraction."""
        if self.multi is None or self.current is None:
            return
        a, b = self.spans.get(self.current, (0.0, 1.0))
        local = (fraction - a) / (b - a) if b > a else 1.0
        self.multi.setProgress(100.0 * min(max(local, 0.0), 1.0))

    def canceled(self) -> bool:
        return self.parent is not None and self.parent.isCanceled()


__all__ = ["STEP_LABELS", "StepFeedback"]
