"""One batch run in a child process of its own.

A run that hangs, exhausts memory or crashes the interpreter takes only its child
down: the caller kills it at the time limit and records why, and the batch goes
on. The child is a fresh interpreter running ``main`` (not a multiprocessing
fork) so it also works inside Dask workers, whose daemonic processes may not fork
children of their own, and inherits no state from the batch. The spec goes in on
stdin, the result line comes back on stdout.
"""

from __future__ import annotations

import json
import os
import pathlib
import signal
import subprocess
import sys
import threading
import time

from .. import signals, strict_json
from . import provenance
from .results import failure

POLL_S = 0.25  # how often a waiting caller looks at its stop flag
# Results do not depend on string hashing (grounding sorts what it visits;
# tests/test_determinism.py); the seed is pinned anyway so that a dependence
# introduced later would show the same in every run, not as noise between runs.
HASH_SEED = "0"
PARENT_VAR = "PROASSIST_RUN_PARENT"
# The child imports the proassist the batch runs: ``python -m`` would put the working folder
# first, and there a source checkout's proassist/ lacks the built extensions (the child
# then ran the pure-Python search, ten times slower). Its '' entry gives way to the folder
# this package is in, or just goes where that folder is on the path already.
PACKAGE_FOLDER = str(pathlib.Path(__file__).resolve().parents[2])
CHILD = ("import os, sys\n"
         "root = sys.argv[1]\n"
         "if sys.path and sys.path[0] == '':\n"
         "    known = any(os.path.realpath(p) == root for p in sys.path[1:] if p)\n"
         "    sys.path[0:1] = [] if known else [root]\n"
         "from proassist.experiments.isolated import main\n"
         "main()\n")
KILL_GRACE_S = 5.0  # past its time limit, for a run to stop itself and write its timeout line
STOP_WAIT_S = 3.0  # after TERM, for a run to stop its workers, before it is killed


def run_isolated(spec: dict, time_limit: float | None = None, stop: threading.Event | None = None) -> dict | None:
    """The result line of ``spec``, a timeout line, or an error line for a crashed
    child; None when ``stop`` was set before the run finished (the child is stopped).

    The child holds ``time_limit`` itself (its run-wide deadline, runs/deadline.py)
    and ends in a timeout line of its own; one still running KILL_GRACE_S later is
    killed."""
    t0 = time.monotonic()
    spec = {**spec, "run_time_limit": time_limit}
    try:
        with signals.starting_child() as in_child:
            proc = subprocess.Popen([sys.executable, "-c", CHILD, PACKAGE_FOLDER], stdin=subprocess.PIPE,
                                    stdout=subprocess.PIPE, stderr=subprocess.PIPE, preexec_fn=in_child,
                                    env={**os.environ, "PYTHONHASHSEED": HASH_SEED, PARENT_VAR: str(os.getpid())})
    except OSError as exc:  # e.g. too many processes: this run fails, the batch goes on
        return as_line(failure("error", f"could not start the run's process: {exc}"), spec, t0)
    pending_input = json.dumps(spec).encode()
    deadline = None if time_limit is None else t0 + time_limit + KILL_GRACE_S
    try:
        while True:
            wait = POLL_S if deadline is None else max(0.0, min(POLL_S, deadline - time.monotonic()))
            try:
                out, err = proc.communicate(pending_input, timeout=wait)
                break
            except subprocess.TimeoutExpired:
                pending_input = None  # already sent: communicate() may only be given it once
            if stop is not None and stop.is_set():
                return None
            if deadline is not None and time.monotonic() >= deadline:
                line = failure("timeout", f"exceeded the run time limit of {time_limit:g} s (killed)")
                return as_line(line, spec, t0)
    finally:
        _stop(proc)
    if proc.returncode == 0:
        try:
            return as_line(json.loads(out), spec, t0)
        except ValueError:
            pass
    return as_line(failure("error", _crash_reason(proc.returncode, err)), spec, t0)


def _stop(proc: subprocess.Popen) -> None:
    """TERM first, so that the run stops its planner's workers and removes its
    temporary folders; KILL if it has not ended STOP_WAIT_S later."""
    if proc.poll() is not None:
        return
    proc.terminate()
    try:
        proc.communicate(timeout=STOP_WAIT_S)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.communicate()


def as_line(record: dict, spec: dict, t0: float) -> dict:
    """The results-file line of ``spec``'s run that produced ``record`` (started at monotonic ``t0``)."""
    line = {"problem": spec["problem"], "alpha": spec["alpha"], "seed": spec["seed"]}  # the key first
    line.update((k, v) for k, v in record.items() if k not in line)
    line["params"] = spec["settings"]
    line["run"] = {"finished": provenance.now(), "wall_s": round(time.monotonic() - t0, 3),
                   "machine": provenance.machine(), "version": provenance.version()}
    return line


def _crash_reason(code: int, stderr: bytes) -> str:
    if code < 0:
        try:
            name = signal.Signals(-code).name
        except ValueError:
            name = f"signal {-code}"
        why = f"the run's process was killed by {name}" + (" (out of memory?)" if name == "SIGKILL" else "")
    else:
        why = f"the run's process exited with code {code}"
    tail = stderr.decode(errors="replace").strip().splitlines()[-1:] if stderr else []
    return why + (f": {tail[0]}" if tail else "")


def _exit_with_parent() -> None:
    """An orphaned child (its batch was killed) stops within a second instead of
    finishing a run nobody will record. The parent's pid comes from the parent:
    it may have died before this process got to ask for it."""
    parent = int(os.environ.get(PARENT_VAR) or os.getppid())

    def watch():
        while os.getppid() == parent:
            time.sleep(0.5)
        os.kill(os.getpid(), signal.SIGTERM)  # the main thread cleans up (signals.py) ...
        time.sleep(STOP_WAIT_S)
        os._exit(1)  # ... or, stuck, goes anyway

    threading.Thread(target=watch, daemon=True).start()


def main() -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the batch's to handle: it stops us
    _exit_with_parent()
    spec = json.load(sys.stdin)
    result_channel, sys.stdout = sys.stdout, sys.stderr  # nothing else may write into the result

    from ..runs.memory_limit import cap_run
    from .batch import execute  # the search is imported only where it runs

    cap_run(spec.get("memory_limit"), spec.get("memory_share", 1))
    try:
        with signals.handled():  # TERM (the batch stopping us): the run's workers and folders go first
            record = execute(spec)
    except KeyboardInterrupt as exc:
        sys.exit(signals.exit_code(exc))
    result_channel.write(strict_json.dumps(record))
    result_channel.flush()


if __name__ == "__main__":
    main()
