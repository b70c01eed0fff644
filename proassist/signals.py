"""TERM, HUP and INT end a command the way Ctrl-C does: an exception unwinds the run,
so its ``with`` blocks stop the planner's worker processes (and a batch's runs) and
remove their temporary folders, and the command exits 128 + the signal's number
(cli/exits.py). Without a handler TERM and HUP would kill the process on the spot and
leave its workers running and its folders behind.
"""

from __future__ import annotations

import contextlib
import signal
import tempfile
import threading

HANDLED = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)


class Terminated(KeyboardInterrupt):
    """A TERM, HUP or INT signal; a KeyboardInterrupt, so whatever cleans up after
    Ctrl-C cleans up after it too."""

    def __init__(self, signum: int):
        self.signum = signum
        super().__init__(signal.Signals(signum).name)


@contextlib.contextmanager
def handled():
    """For the ``with`` block: the first of these signals raises Terminated; any after
    it (a second Ctrl-C while workers are being stopped) is noted and ignored, so the
    cleanup it would interrupt finishes. A signal ignored when the command started
    (``nohup``, a background job's INT) stays ignored."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    with _blocked():  # tempfile's first use probes its folder with a file it then removes: not to be cut short
        tempfile.gettempdir()
    state = {"raised": False}

    def on_signal(signum, frame):
        if not state["raised"]:
            state["raised"] = True
            raise Terminated(signum)

    previous = {}
    for s in HANDLED:
        if signal.getsignal(s) is not signal.SIG_IGN:
            previous[s] = signal.signal(s, on_signal)
    try:
        yield
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)


@contextlib.contextmanager
def _blocked():
    """The handled signals held back for the ``with`` block (delivered after it); yields
    the mask from before."""
    previous = signal.pthread_sigmask(signal.SIG_BLOCK, HANDLED)
    try:
        yield previous
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, previous)


@contextlib.contextmanager
def starting_child(first=None):
    """For the block that starts a child process: yields the ``preexec_fn`` to give Popen.

    In the parent the handled signals are held back until the block has recorded the
    new process, so a signal neither lands inside the interpreter's at-fork hooks
    (where Python prints the exception and drops it, and the run carries on as if
    never signalled) nor between the fork and the assignment (a child nobody would
    stop). In the child, ``first`` runs (if given), then the signals are made default
    again and the mask put back, since a blocked mask survives exec and a worker with
    TERM blocked would outlive its pool. Off the main thread, where no handler runs,
    only ``first`` is yielded."""
    if threading.current_thread() is not threading.main_thread():
        yield first
        return
    with _blocked() as previous:

        def in_child():
            if first is not None:
                first()
            for s in HANDLED:
                if signal.getsignal(s) is not signal.SIG_IGN:  # a nohup'd command's children stay immune too
                    signal.signal(s, signal.SIG_DFL)
            signal.pthread_sigmask(signal.SIG_SETMASK, previous)

        yield in_child


def describe(exc: KeyboardInterrupt) -> str:
    """What the command says on stderr: ``interrupted (SIGTERM)``; a plain
    KeyboardInterrupt (Ctrl-C caught by Python's own handler) has no name of its own."""
    return f"interrupted ({str(exc) or 'SIGINT'})"


def exit_code(exc: KeyboardInterrupt) -> int:
    """128 + the signal's number: 130 for INT (and a plain KeyboardInterrupt), 143 for TERM, 129 for HUP."""
    return 128 + getattr(exc, "signum", signal.SIGINT)
