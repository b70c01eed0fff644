"""Persistent planner processes speaking the native line protocol over pipes.

A Worker is one ``proassist-planner TASKFILE`` process: it loads the task once
and answers queries one at a time. The pool hands queries to idle workers and
waits on all their pipes at once. It never hangs: a worker that does not answer
by its query's deadline is killed and restarted (answer: limit), one that dies
is restarted (answer: failed).
"""

from __future__ import annotations

import ctypes
import os
import selectors
import signal
import subprocess
import sys
import time

from ... import signals

READY_TIMEOUT_S = 30.0


class WorkerError(Exception):
    """The worker died, or spoke out of protocol."""


def _parent_death_signal():
    """A function for Popen's preexec_fn that has the kernel KILL the child when its
    parent dies (Linux's PR_SET_PDEATHSIG), so a worker busy on a query does not run
    on for its whole time limit after its parent was killed with SIGKILL, where no
    cleanup could stop it. None elsewhere. libc is loaded here, before any fork."""
    if not sys.platform.startswith("linux"):
        return None
    try:
        prctl = ctypes.CDLL(None, use_errno=True).prctl
    except (OSError, AttributeError):
        return None
    pr_set_pdeathsig = 1

    def set_signal():
        prctl(pr_set_pdeathsig, signal.SIGKILL)

    return set_signal


die_with_parent = _parent_death_signal()


class WorkerTimeout(Exception):
    """The worker did not answer in time (it has been killed)."""


class Worker:
    def __init__(self, binary: str, task_path: str):
        self.binary, self.task_path = binary, task_path
        self.proc: subprocess.Popen | None = None
        self._buf = b""
        self.restarts = -1
        self.start()

    def start(self) -> None:
        self.stop()
        self.restarts += 1
        self._buf = b""
        try:
            with signals.starting_child(die_with_parent) as in_child:
                self.proc = subprocess.Popen(
                    [self.binary, self.task_path], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                    stderr=subprocess.DEVNULL, bufsize=0, preexec_fn=in_child,
                )
            line = self.read_line(time.monotonic() + READY_TIMEOUT_S)
        except BaseException:  # a signal as it starts: the caller never gets this worker to stop
            self.stop()
            raise
        if not line.startswith("ready "):
            self.stop()
            raise WorkerError(f"planner did not start: {line}")

    def stop(self) -> None:
        p, self.proc = self.proc, None
        if p is None:
            return
        if p.poll() is None:
            p.kill()
        p.wait()
        for fh in (p.stdin, p.stdout):
            try:
                fh.close()
            except OSError:
                pass

    def fileno(self) -> int:
        return self.proc.stdout.fileno()

    def send(self, text: str) -> None:
        if self.proc is None:  # an earlier restart failed: try once more
            try:
                self.start()
            except WorkerTimeout as exc:
                raise WorkerError("planner did not start in time") from exc
        try:
            self.proc.stdin.write(text.encode())
            self.proc.stdin.flush()
        except (BrokenPipeError, OSError) as exc:
            raise WorkerError(f"planner exited (status {self.proc.poll()})") from exc

    def take_line(self) -> str | None:
        """A complete line already read, if any."""
        i = self._buf.find(b"\n")
        if i < 0:
            return None
        line, self._buf = self._buf[:i], self._buf[i + 1:]
        return line.decode(errors="replace")

    def feed(self) -> None:
        """Read what the pipe has (call when it is readable)."""
        chunk = os.read(self.fileno(), 1 << 16)
        if not chunk:
            raise WorkerError(f"planner exited (status {self.proc.wait()})")
        self._buf += chunk

    def read_line(self, deadline: float) -> str:
        with selectors.DefaultSelector() as sel:
            sel.register(self.fileno(), selectors.EVENT_READ)
            while True:
                line = self.take_line()
                if line is not None:
                    return line
                left = deadline - time.monotonic()
                if left <= 0 or not sel.select(left):
                    raise WorkerTimeout()
                self.feed()


class Pool:
    """N workers for one task; ``run`` answers a batch of queries in parallel."""

    def __init__(self, binary: str, task_path: str, size: int):
        self.workers: list = []
        try:
            for _ in range(max(1, size)):
                self.workers.append(Worker(binary, task_path))
        except BaseException:  # stop the ones already started: the caller gets no pool to close
            self.close()
            raise

    def run(self, queries: list) -> list:
        """queries: [(text, timeout_s)] -> per query, the result line or a WorkerError/WorkerTimeout."""
        answers: list = [None] * len(queries)
        pending = list(range(len(queries)))[::-1]
        busy: dict = {}  # worker index -> (query index, deadline)
        sel = selectors.DefaultSelector()
        try:
            while pending or busy:
                for w, worker in enumerate(self.workers):
                    if w in busy or not pending:
                        continue
                    q = pending.pop()
                    text, timeout = queries[q]
                    try:
                        worker.send(text)
                    except WorkerError as exc:
                        answers[q] = exc
                        self._restart(worker)
                        continue
                    busy[w] = (q, time.monotonic() + timeout)
                    sel.register(worker.fileno(), selectors.EVENT_READ, w)
                if not busy:
                    continue
                wait = max(0.0, min(d for _, d in busy.values()) - time.monotonic())
                for key, _ in sel.select(wait):
                    w = key.data
                    worker = self.workers[w]
                    q, _ = busy[w]
                    try:
                        worker.feed()
                        line = worker.take_line()
                    except WorkerError as exc:
                        line = exc
                    if line is None:
                        continue
                    sel.unregister(worker.fileno())
                    del busy[w]
                    answers[q] = line
                    if isinstance(line, WorkerError):
                        self._restart(worker)
                now = time.monotonic()
                for w, (q, deadline) in list(busy.items()):
                    if now >= deadline:
                        worker = self.workers[w]
                        sel.unregister(worker.fileno())
                        del busy[w]
                        answers[q] = WorkerTimeout()
                        self._restart(worker)
        finally:
            sel.close()
        return answers

    @staticmethod
    def _restart(worker: Worker) -> None:
        try:
            worker.start()
        except (WorkerError, WorkerTimeout, OSError):
            worker.stop()  # the next query on it fails fast and tries again

    def close(self) -> None:
        for w in self.workers:
            if w.proc is not None and w.proc.poll() is None:
                try:
                    w.send("quit\n")
                except WorkerError:
                    pass
            w.stop()

    @property
    def restarts(self) -> int:
        return sum(w.restarts for w in self.workers)
