"""A signal that arrives while a child process is being started: it must end the run
(not be printed and dropped by one of Python's at-fork hooks), the child must be
stopped, and the child must start with the signals unblocked and at their defaults
(a blocked mask survives exec). Found by the 5,000-input fuzz (docs/reliability.md)."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap

import pytest
from processes import as_from_a_terminal, signals_as_from_a_terminal
from test_native_pool import task

from proassist import signals
from proassist.planners.cff.process import run_limited
from proassist.planners.native.planner import planner_binary
from proassist.planners.native.taskfile import write_task

# Sends HUP to itself from inside the first at-fork hook that runs in the parent after a
# fork: the moment the fuzz's run 3540 was signalled. Prints what became of the signal.
SIGNAL_IN_FORK_HOOK = textwrap.dedent("""
    import os, signal, sys
    from proassist import signals
    from proassist.planners.native.pool import Pool

    armed = [True]

    def hook():
        if armed[0]:
            armed[0] = False
            os.kill(os.getpid(), signal.SIGHUP)

    os.register_at_fork(after_in_parent=hook)
    pool = None
    try:
        with signals.handled():
            pool = Pool(sys.argv[1], sys.argv[2], 2)
        print("not interrupted")
    except signals.Terminated as exc:
        print("terminated", signal.Signals(exc.signum).name, pool)
""")


def status_masks(pid: int) -> dict:
    """The SigBlk/SigIgn/SigCgt bit masks of /proc/PID/status."""
    with open(f"/proc/{pid}/status") as fh:
        rows = dict(line.split(":", 1) for line in fh if line.startswith("Sig"))
    return {k: int(v, 16) for k, v in rows.items() if k in ("SigBlk", "SigIgn", "SigCgt")}


def bits(*sigs) -> int:
    return sum(1 << (s - 1) for s in sigs)


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
def test_a_signal_during_a_workers_start_ends_the_run_and_leaves_no_worker(tmp_path):
    path = tmp_path / "task.txt"
    write_task(task(), str(path))
    proc = subprocess.run([sys.executable, "-c", SIGNAL_IN_FORK_HOOK, planner_binary(), str(path)],
                          capture_output=True, text=True, timeout=60, start_new_session=True,
                          preexec_fn=as_from_a_terminal)
    assert proc.returncode == 0, proc.stderr
    assert "Exception ignored" not in proc.stderr and "Traceback" not in proc.stderr, proc.stderr
    # the pool's constructor was cut short, so the caller holds none, and its workers are gone
    assert proc.stdout.split() == ["terminated", "SIGHUP", "None"]
    leftover = subprocess.run(["pgrep", "-f", str(path)], capture_output=True, text=True)
    assert leftover.stdout == ""


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
def test_children_start_with_the_handled_signals_unblocked_and_default(tmp_path):
    from proassist.planners.native.pool import Worker

    path = tmp_path / "task.txt"
    write_task(task(), str(path))
    handled = bits(*signals.HANDLED)
    with signals_as_from_a_terminal(), signals.handled():
        assert status_masks(os.getpid())["SigCgt"] & handled == handled  # the parent does catch them
        worker = Worker(planner_binary(), str(path))
        try:
            masks = status_masks(worker.proc.pid)
        finally:
            worker.stop()
        # after the block the parent's own mask is as before
        assert status_masks(os.getpid())["SigBlk"] & handled == 0
    assert masks["SigBlk"] & handled == 0 and masks["SigIgn"] & handled == 0
    # TERM reaches a process that did not install a handler: the default, end it
    with signals_as_from_a_terminal(), signals.handled():
        run = run_limited(["sh", "-c", "kill -TERM $$; sleep 5"], str(tmp_path), 30)
    assert run.returncode == -signal.SIGTERM


def test_a_signal_ignored_by_the_command_stays_ignored_in_its_children(tmp_path):
    """nohup: HUP ignored when the command started is ignored by its workers too."""
    with signals_as_from_a_terminal():
        signal.signal(signal.SIGHUP, signal.SIG_IGN)
        with signals.handled():
            run = run_limited(["sh", "-c", "kill -HUP $$; echo alive"], str(tmp_path), 30)
    assert run.returncode == 0 and run.stdout.strip() == "alive"
