"""Live processes as /proc lists them, for tests that check what a command leaves
running, a wait for a condition, and a child started as from a terminal."""

from __future__ import annotations

import contextlib
import os
import signal
import time

PARENT, GROUP = 1, 2  # fields of /proc/PID/stat after the state: ppid, pgrp


def live(field: int, value: int) -> list:
    """Pids whose /proc stat ``field`` (PARENT or GROUP) is ``value``; zombies count as gone."""
    found = []
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                with open(f"/proc/{entry}/stat") as fh:
                    fields = fh.read().rsplit(")", 1)[1].split()  # after "pid (comm)"
            except OSError:
                continue
            if int(fields[field]) == value and fields[0] != "Z":
                found.append(int(entry))
    return found


def wait_for(predicate, timeout: float = 60.0):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        value = predicate()
        if value:
            return value
        time.sleep(0.1)
    raise AssertionError("timed out waiting")


TERMINAL_SIGNALS = (signal.SIGINT, signal.SIGHUP, signal.SIGTERM)


@contextlib.contextmanager
def signals_as_from_a_terminal():
    """For a test that handles signals in its own process: as_from_a_terminal for the
    test's block, the dispositions put back after it."""
    previous = {s: signal.signal(s, signal.SIG_DFL) for s in TERMINAL_SIGNALS}
    try:
        yield
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)


def as_from_a_terminal():
    """Popen's preexec_fn for a command a test sends signals: INT, HUP and TERM at their
    defaults, as a terminal's foreground job has them. A test run in the background
    (``pytest &`` in a script has INT ignored, ``nohup`` HUP) would hand its children the
    ignored signals, and a command leaves a signal that was ignored when it started ignored."""
    for s in TERMINAL_SIGNALS:
        signal.signal(s, signal.SIG_DFL)
