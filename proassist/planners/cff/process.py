"""Run an external planner once, with a time limit, and never hang.

Each run gets its own process group (a new session), so on timeout the planner
and anything it started are killed together; the pipes are then drained with a
deadline of their own. Used by the Conformant-FF backend (one process a query).
"""

from __future__ import annotations

import os
import signal
import subprocess
import time
from dataclasses import dataclass

from ... import signals

DRAIN_S = 5.0  # after a kill, how long to wait for the pipes to close


@dataclass
class ProcessRun:
    stdout: str
    stderr: str
    returncode: int | None  # None: killed by us at the time limit
    killed: bool
    seconds: float


def run_limited(argv: list, cwd: str, time_s: float | None) -> ProcessRun:
    """``argv`` in ``cwd``, stdin closed; killed (whole group) after ``time_s`` seconds.
    Its temporary files go to ``cwd`` too (TMPDIR), so a killed run leaves none behind
    once the caller removes ``cwd``."""
    t0 = time.monotonic()
    with signals.starting_child() as in_child:
        proc = subprocess.Popen(argv, cwd=cwd, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, start_new_session=True, env=dict(os.environ, TMPDIR=cwd),
                                preexec_fn=in_child)
    killed = False
    try:
        out, err = proc.communicate(timeout=time_s if time_s else None)
    except subprocess.TimeoutExpired:
        killed = True
        _kill_group(proc)
        try:
            out, err = proc.communicate(timeout=DRAIN_S)
        except subprocess.TimeoutExpired:  # something escaped the group and holds a pipe
            for fh in (proc.stdout, proc.stderr):
                fh.close()
            out, err = b"", b""
    finally:
        if proc.poll() is None:  # interrupted (Ctrl-C): leave nothing running behind
            _kill_group(proc)
        proc.wait()
    return ProcessRun(out.decode(errors="replace"), err.decode(errors="replace"),
                      None if killed else proc.returncode, killed, time.monotonic() - t0)


def _kill_group(proc: subprocess.Popen) -> None:
    """Only while the leader is unreaped: its pid, the group's id, cannot be reused yet."""
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        pass
