"""Live processes as /proc lists them, for tests that check what a command leaves
running, and a wait for a condition."""

from __future__ import annotations

import os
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
