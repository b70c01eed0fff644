"""A run-wide time limit that covers every stage, not only the ones that check a clock.

Parsing, grounding, listing beliefs and the independent validation are plain
Python loops with no clock of their own; rather than thread a deadline through
all of them, the run sets an alarm (SIGALRM) for its deadline, and the alarm
raises ``RunTimeLimit`` wherever the run then is. It derives from BaseException,
like KeyboardInterrupt, so no ``except Exception`` on the way swallows it, and
``with`` blocks on the way out stop the planner's worker processes and remove
their temporary folders.

Signals reach only the main thread: elsewhere (a run started from another thread)
the alarm is not set, and only the limits the stages check themselves apply.
"""

from __future__ import annotations

import contextlib
import signal
import threading
import time


class RunTimeLimit(BaseException):
    """The run's time limit was reached; ``phase`` says during what."""

    def __init__(self, seconds: float, phase: str):
        self.seconds, self.phase = seconds, phase
        super().__init__(f"the run time limit of {seconds:g} s was reached during {phase}")


class RunClock:
    """The deadline of one run, ``seconds`` after it is made (None: no limit).

    ``phase`` names what the run is doing, for the message when the limit hits."""

    def __init__(self, seconds: float | None, phase: str = "reading the input"):
        self.seconds, self.phase = seconds, phase
        self.start = time.monotonic()
        self._armed = False

    def left(self) -> float | None:
        """Seconds to the deadline (≤ 0 once past it), or None without a limit."""
        return None if self.seconds is None else self.start + self.seconds - time.monotonic()

    def check(self) -> None:
        """RunTimeLimit if the deadline has passed (for code that asks before a step)."""
        left = self.left()
        if left is not None and left <= 0:
            raise RunTimeLimit(self.seconds, self.phase)

    def arm(self, grace: float = 0.0) -> None:
        """Raise RunTimeLimit ``grace`` seconds after the deadline, wherever the run is
        then. A grace lets a stage that enforces the limit itself (a planner query given
        the time left) end on its own and report what it did."""
        if self.seconds is None or threading.current_thread() is not threading.main_thread():
            return
        if not self._armed:
            self._previous = signal.signal(signal.SIGALRM, self._ring)
            self._armed = True
        signal.setitimer(signal.ITIMER_REAL, max(1e-3, self.left() + grace))

    def disarm(self) -> None:
        if self._armed:
            signal.setitimer(signal.ITIMER_REAL, 0)
            signal.signal(signal.SIGALRM, self._previous)
            self._armed = False

    def _ring(self, signum, frame):
        raise RunTimeLimit(self.seconds, self.phase)


NOT_FINISHED = "not finished"  # how an unchecked plan's "validation" begins (unchecked)


def unchecked(exc: BaseException) -> str:
    """The ``"validation"`` of a plan whose check a limit cut short (``"valid"`` is null)."""
    if isinstance(exc, RunTimeLimit):
        return f"{NOT_FINISHED} within the run time limit of {exc.seconds:g} s: the plan is unchecked"
    return f"{NOT_FINISHED}: out of memory (--memory-limit): the plan is unchecked"


def cut_short(record: dict) -> bool:
    """Whether a record's plan was left unchecked by a limit (its command then exits 3)."""
    return record.get("valid") is None and str(record.get("validation", "")).startswith(NOT_FINISHED)


_running: list = []  # the clock of the run in progress, if any


@contextlib.contextmanager
def run_clock(seconds: float | None):
    """A RunClock armed for the ``with`` block, disarmed after it however it ends.
    Inside another run_clock block, that block's clock: a command that reads its
    input before it starts the run (cli/) starts the run's clock first, so the
    reading counts too."""
    if _running:
        yield _running[-1]
        return
    clock = RunClock(seconds)
    _running.append(clock)
    try:
        clock.arm()
        yield clock
    finally:
        _running.pop()
        clock.disarm()
