"""The native conformant planner: ``proassist-planner`` (planner/, C++17) run as
a pool of persistent worker processes, each loaded once with the task.

Queries go out in the line protocol of docs/native-planner.md. Modes:
``optimal`` (A* on max-over-states h_max: optimal costs, the default, so C_H is
well defined) and ``satisficing`` (greedy search on FF relaxed plans). Results
are cached by projected belief in this process (interface.py).
"""

from __future__ import annotations

import os
import pathlib
import shutil
import sysconfig
import tempfile

from ...belief.initial import InitialBelief
from ..base import FAILED, LIMIT, SOLVED, UNSOLVABLE, Limits, PlanResult
from ..interface import ConformantPlanner
from ..registry import backend
from .pool import Pool, WorkerError, WorkerTimeout
from .taskfile import action_order, hexmask, write_task

BINARY = "proassist-planner"
MODES = tuple(backend("native").modes)
GRACE_S = 2.0  # the worker enforces the limit itself; the parent waits this much longer
NO_LIMIT_S = 1e6  # "no time limit" for the parent's wait: select() refuses much longer timeouts


class PlannerNotBuilt(RuntimeError):
    pass


def planner_binary() -> str:
    """The installed binary: $PROASSIST_PLANNER, else proassist/_bin (pip install puts it there)."""
    env = os.environ.get("PROASSIST_PLANNER")
    cands = [env] if env else []
    here = pathlib.Path(__file__).resolve().parents[2]  # proassist/
    cands += [here / "_bin" / BINARY, pathlib.Path(sysconfig.get_paths()["platlib"]) / "proassist" / "_bin" / BINARY]
    for c in cands:
        if c and os.access(c, os.X_OK):
            return str(c)
    found = shutil.which(BINARY)
    if found:
        return found
    raise PlannerNotBuilt(f"{BINARY} not found (looked in {', '.join(map(str, cands))}); "
                          "reinstall proassist with 'pip install .' to build it")


def _limit_options(mode: str, lim: Limits) -> str:
    parts = [f"mode={mode}", f"time={lim.time_s or 0:g}"]
    if lim.expansions is not None:
        parts.append(f"expansions={lim.expansions}")
    if lim.max_stored_beliefs is not None:
        parts.append(f"beliefs={lim.max_stored_beliefs}")
    return " ".join(parts)


def parse_result(line: str, names: list) -> PlanResult:
    """One 'result ID STATUS key=value ...' line -> PlanResult (plan as action names)."""
    words = line.split()
    if len(words) < 3 or words[0] != "result":
        return PlanResult(FAILED, message=f"unexpected planner output: {line[:200]}")
    status = words[2]
    fields = {}
    for w in words[3:]:
        k, _, v = w.partition("=")
        fields[k] = v
    if "message" in fields:
        fields["message"] = line.split("message=", 1)[1]
    stats = {k: int(fields[k]) for k in ("expanded", "generated", "iterations", "sample") if k in fields}
    if "time" in fields:
        stats["planner_time_s"] = float(fields["time"])
    if status == SOLVED:
        plan = tuple(names[int(i)] for i in fields.get("plan", "").split(",") if i)
        return PlanResult(SOLVED, plan, float(fields["cost"]), stats)
    if status in (UNSOLVABLE, LIMIT):
        reason = fields.get("reason", "")
        msg = f"{reason} limit" if status == LIMIT and reason else reason
        return PlanResult(status, stats=stats, message=msg)
    return PlanResult(FAILED, stats=stats, message=fields.get("message", fields.get("reason", "planner failed")))


def states_body(belief) -> str:
    """The body of a query on an explicit belief (its states sorted)."""
    states = sorted(belief)
    return f"states {len(states)}\n" + "".join(hexmask(s) + "\n" for s in states)


def product_body(base: int, choices: list) -> str:
    """The body of a query on a product belief: ``base`` with one choice from each
    component; a component's mask is the union of its choices."""
    lines = [f"product {len(choices)}", f"base {hexmask(base)}"]
    for ch in choices:
        mask = 0
        for c in ch:
            mask |= c
        lines.append(f"comp {hexmask(mask)} {len(ch)} " + " ".join(map(hexmask, ch)))
    return "\n".join(lines) + "\n"


class NativePlanner(ConformantPlanner):
    name = "native"

    def __init__(self, task, limits: Limits = Limits(), mode: str = "optimal", workers: int | None = None):
        if mode not in MODES:
            raise ValueError(f"unknown mode {mode!r}; choose one of {', '.join(MODES)}")
        super().__init__(task, limits)
        self.mode = mode
        self._dir = tempfile.TemporaryDirectory(prefix="proassist-native-")
        path = os.path.join(self._dir.name, "task.txt")
        write_task(task, path)
        self._names = [task.actions[i].name for i in action_order(task)]
        self._next_id = 0
        self.workers = max(1, workers or os.cpu_count() or 1)
        self.pool = Pool(planner_binary(), path, self.workers)

    # --- queries ------------------------------------------------------------------
    def _query(self, body: str) -> tuple:
        self._next_id += 1
        text = f"query {self._next_id} {_limit_options(self.mode, self.limits)}\n{body}end\n"
        timeout = (self.limits.time_s or NO_LIMIT_S) * 1.1 + GRACE_S
        return text, timeout

    def _ask(self, queries: list) -> list:
        """The pool's replies; a query whose worker died is asked once more, on the
        restarted worker: a crash that does not repeat was not the query's to answer
        for (and the answer is the same either way)."""
        replies = self.pool.run(queries)
        again = [i for i, r in enumerate(replies) if isinstance(r, WorkerError)]
        for i, reply in zip(again, self.pool.run([queries[i] for i in again]) if again else ()):
            replies[i] = reply if not isinstance(reply, WorkerError) else WorkerError(f"{reply}, on a retry too")
        return replies

    def _answer(self, reply) -> PlanResult:
        if isinstance(reply, WorkerTimeout):
            return PlanResult(LIMIT, message="time limit (worker did not stop; restarted)")
        if isinstance(reply, WorkerError):
            return PlanResult(FAILED, message=f"planner worker failed: {reply} (restarted)")
        return parse_result(reply, self._names)

    def _solve(self, belief: frozenset) -> PlanResult:
        return self._answer(self._ask([self._query(states_body(belief))])[0])

    def _solve_batch(self, beliefs: list) -> list:
        """In parallel over the pool."""
        return [self._answer(r) for r in self._ask([self._query(states_body(b)) for b in beliefs])]

    def solve_init(self, init: InitialBelief) -> PlanResult:
        """Plan from the initial belief given as independent components; never listed here."""
        base, choices = self.project_components(init)
        result = self._answer(self._ask([self._query(product_body(base, choices))])[0])
        result.stats.setdefault("belief_size", init.size)
        return result

    def close(self) -> None:
        self.pool.close()
        self._dir.cleanup()
