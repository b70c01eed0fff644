"""TERM, HUP and INT sent to a real ``proassist conformant`` process (to it alone, as
``kill PID`` does): it exits 128 + the signal's number, its planner workers are gone,
and so are their temporary folders. Nothing of the process group is left."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time

import pytest

from proassist.cli import exits

from conftest import BENCH, needs_shared
from processes import GROUP, as_from_a_terminal, live, wait_for

pytestmark = needs_shared

# The native planner searches this one until its time limit (60 s here; 10 s gave
# "limit" with 183,267 expansions on the test machine, 2026-12-18).
LONG = BENCH / "blocksworld" / "ipc08-blocks-4" if BENCH else None


def group_members(pgid: int) -> list:
    return live(GROUP, pgid)


@pytest.mark.parametrize("sig, code", [(signal.SIGTERM, exits.TERMINATED), (signal.SIGHUP, exits.HANGUP),
                                       (signal.SIGINT, exits.INTERRUPTED)])
def test_a_signal_ends_conformant_its_workers_and_its_temporary_folders(tmp_path, sig, code):
    env = {**os.environ, "TMPDIR": str(tmp_path)}  # the run's temporary folders go here, and only its
    proc = subprocess.Popen([sys.executable, "-m", "proassist", "conformant", str(LONG / "domain.pddl"),
                             str(LONG / "problem.pddl"), "--time-limit", "120", "--workers", "2", "--json"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env, start_new_session=True,
                            preexec_fn=as_from_a_terminal)
    try:
        wait_for(lambda: len(group_members(proc.pid)) >= 3, timeout=60)  # the command and its two workers
        assert [p.name for p in tmp_path.iterdir() if p.name.startswith("proassist-native-")]
        time.sleep(1.0)  # the workers are searching
        os.kill(proc.pid, sig)
        out, err = proc.communicate(timeout=30)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.communicate()
    assert proc.returncode == code, err
    assert b"interrupted" in err and b"Traceback" not in err
    assert b'"status": "interrupted"' in out  # --json: an object on this exit too
    wait_for(lambda: not group_members(proc.pid), timeout=10)
    assert not [p.name for p in tmp_path.iterdir() if p.name.startswith(("proassist-native-", "proassist-cff-"))]


def test_workers_die_with_a_killed_parent(tmp_path):
    """SIGKILL leaves no handler to run: the kernel stops the workers (PR_SET_PDEATHSIG),
    instead of letting them search on to their time limit."""
    proc = subprocess.Popen([sys.executable, "-m", "proassist", "conformant", str(LONG / "domain.pddl"),
                             str(LONG / "problem.pddl"), "--time-limit", "120"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            env={**os.environ, "TMPDIR": str(tmp_path)}, start_new_session=True)
    try:
        wait_for(lambda: len(group_members(proc.pid)) >= 2, timeout=60)
        time.sleep(1.0)
        proc.kill()
        proc.wait()
        wait_for(lambda: not group_members(proc.pid), timeout=10)
    finally:
        if group_members(proc.pid):
            os.killpg(proc.pid, signal.SIGKILL)
