"""A small progress protocol, so the core can report and be canceled without QGIS."""

from __future__ import annotations

from typing import Protocol, runtime_checkable

from .errors import Canceled


class Progress(Protocol):
    """What a long stage needs from its caller (the QGIS feedback adapts to this)."""

    def set_fraction(self, fraction: float) -> None:
        """Report overall progress in [0, 1]."""

    def info(self, message: str) -> None:
        """Report a step or a figure."""

    def warn(self, message: str) -> None:
        """Report something the user should look at; the run goes on."""

    def canceled(self) -> bool:
        """True once the user asked to stop."""


@runtime_checkable
class StepProgress(Progress, Protocol):
    """Progress that also shows which named step of a long driver is running (the QGIS floor
    shows it as a step of its own)."""

    def step(self, key: str) -> None:
        """The step ``key`` (one of the driver's step keys, e.g. :data:`pipeline.MISSION_STEPS`) begins."""


def begin_step(progress: Progress | None, key: str) -> None:
    """Tells ``progress`` that the step ``key`` begins (when it shows steps), then checks for cancel."""
    if isinstance(progress, StepProgress):
        progress.step(key)
    check_canceled(progress)


class NullProgress:
    """Progress that records warnings and steps and never cancels (library and test use)."""

    def __init__(self) -> None:
        self.warnings: list[str] = []
        self.messages: list[str] = []
        self.steps: list[str] = []
        self.fraction = 0.0

    def step(self, key: str) -> None:
        self.steps.append(key)

    def set_fraction(self, fraction: float) -> None:
        self.fraction = fraction

    def info(self, message: str) -> None:
        self.messages.append(message)

    def warn(self, message: str) -> None:
        self.warnings.append(message)

    def canceled(self) -> bool:
        return False


class SubProgress:
    """Maps [0, 1] of a sub-step onto [start, end] of its parent."""

    def __init__(self, parent: Progress, start: float, end: float) -> None:
        self.parent = parent
        self.start = start
        self.end = end

    def set_fraction(self, fraction: float) -> None:
        f = min(max(fraction, 0.0), 1.0)
        self.parent.set_fraction(self.start + (self.end - self.start) * f)

    def info(self, message: str) -> None:
        self.parent.info(message)

    def warn(self, message: str) -> None:
        self.parent.warn(message)

    def canceled(self) -> bool:
        return self.parent.canceled()


def canceled_error() -> Canceled:
    """What a run the user canceled raises (coded, so the floor shows it translated)."""
    return Canceled.coded("CANCELED", "Canceled by the user; nothing was written.")


def check_canceled(progress: Progress | None) -> None:
    """Raise :class:`Canceled` if the user asked to stop."""
    if progress is not None and progress.canceled():
        raise canceled_error()
