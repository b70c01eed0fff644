"""Conformant-FF as H's planner: a binary the user supplies, one process a query.

This reproduces the paper's configuration (Conformant-FF run for every MCTS
node). Each query writes H's domain and the belief as a conformant problem in
Conformant-FF's dialect (dialect.py: the belief exactly, atoms in the user's
order, a file's own init as it stands, disjunctive goals compiled) to a private
folder, runs ``BINARY -o D -f P`` with the query's time limit, and reads the
answer (output.py). A query past the binary's fixed limits (limits.py) is
answered ``exceeds-planner``, before the run when the binary's limits are known.
Every plan is run on every state of the queried belief with proassist's ground
semantics before it is used (an initial belief too large to list: on a sample,
and the answer says so); one that fails is answered ``failed`` ("invalid plan
from Conformant-FF") and never cached.

Conformant-FF is satisficing and counts steps: the cost reported is the cost of
its plan (its length in a domain without action costs), not an optimum.

The binary: ``--cff``, else ``$PROASSIST_CFF``, else the one ``proassist cff build``
installed (recipe.py).
"""

from __future__ import annotations

import os
import shutil
import tempfile
import threading
from concurrent.futures import ThreadPoolExecutor

from ...pddl.errors import InputError
from ...pddl.loader import ConformantModel
from ..base import EXCEEDS_PLANNER, FAILED, SOLVED, Limits, PlanResult
from ..interface import ConformantPlanner
from ..plan_check import plan_failure, product_states, sample_states
from . import recipe
from .dialect import QueryWriter
from .limits import BinaryLimits, exceeds
from .output import ground_name, parse_answer
from .process import run_limited

ENV = "PROASSIST_CFF"
SAMPLE_STATES = 2000  # an initial belief too large to list is checked on this many states


class CffNotFound(InputError):
    """No usable Conformant-FF binary: an input error (exit 2), not a crash."""


def cff_binary(path: str | None = None) -> str:
    """The binary to run: ``path`` (--cff), else $PROASSIST_CFF (a bare name is looked up
    on PATH), else the one ``proassist cff build`` installed."""
    given = path or os.environ.get(ENV)
    if not given:
        built = recipe.installed_binary()
        if os.path.isfile(built) and os.access(built, os.X_OK):
            return built
        raise CffNotFound(f"the cff planner needs a Conformant-FF binary: give --cff PATH or set {ENV}, "
                          f"or build one from its source release: proassist cff build PATH/conformant-ff.tgz "
                          f"(installs {built}; third_party/cff/README.md)")
    source = "--cff" if path else ENV
    found = given if os.sep in given else (shutil.which(given) or given)
    if not os.path.exists(found):
        raise CffNotFound(f"{given}: no such file ({source})")
    if os.path.isdir(found) or not os.access(found, os.X_OK):
        raise CffNotFound(f"{given}: not an executable file ({source})")
    return os.path.abspath(found)


class CffPlanner(ConformantPlanner):
    name = "cff"

    def __init__(self, task, limits: Limits = Limits(), model: ConformantModel | None = None,
                 binary: str | None = None, workers: int | None = None):
        if model is None:
            raise ValueError("the cff planner writes PDDL: make_planner('cff', ..., model=ConformantModel(...))")
        super().__init__(task, limits)
        self.binary = cff_binary(binary)
        self.model = model
        self.writer = QueryWriter(model, task)
        self.fixed = BinaryLimits.of(self.binary)
        self.workers = max(1, workers or os.cpu_count() or 1)
        self.runs = 0
        self._lock = threading.Lock()
        self._dir = tempfile.TemporaryDirectory(prefix="proassist-cff-")

    # --- queries ------------------------------------------------------------------
    def _solve(self, belief: frozenset) -> PlanResult:
        return self._query(self.writer.belief(belief), belief)

    def _solve_batch(self, beliefs: list) -> list:
        """Several Conformant-FF processes at once, at most ``workers``."""
        if len(beliefs) <= 1 or self.workers == 1:
            return super()._solve_batch(beliefs)
        with ThreadPoolExecutor(min(self.workers, len(beliefs))) as ex:
            return list(ex.map(self._solve, beliefs))

    def solve_init(self, init) -> PlanResult:
        """``init``, the initial belief of the model's problem file, is written as the
        file gives it where it is in the dialect (dialect.file_init), else from its
        components, never listed; the plan is checked on every state when there are
        at most ``init.cap`` of them, else on a reproducible sample (and the result
        says so)."""
        base, comps = self.project_components(init)
        states = product_states(base, comps, init.cap)
        sampled = states is None
        if sampled:
            states = sample_states(base, comps, SAMPLE_STATES)
        result = self._query(self.writer.file_init() or self.writer.product(base, comps), states)
        if sampled and result.status == SOLVED:
            result.stats["checked_states"] = len(states)
            result.message = (f"plan checked on a sample of {len(states)} of the {init.size} states "
                              "of the initial belief only")
        result.stats.setdefault("belief_size", init.size)
        return result

    def _query(self, enc, states) -> PlanResult:
        size = self.writer.size(enc)
        over = self.fixed.past(size) if self.fixed.recorded else None
        if over:  # its limits are known: no run can succeed
            return PlanResult(EXCEEDS_PLANNER, message=exceeds(over))
        with self._lock:
            self.runs += 1
            n = self.runs
        folder = tempfile.mkdtemp(prefix=f"q{n}-", dir=self._dir.name)
        try:
            domain_text, problem_text = self.writer.texts(enc)
            d, p = os.path.join(folder, "domain.pddl"), os.path.join(folder, "problem.pddl")
            for path, text in ((d, domain_text), (p, problem_text)):
                with open(path, "w") as fh:
                    fh.write(text)
            try:
                run = run_limited([self.binary, "-o", d, "-f", p], folder, self.limits.time_s)
            except OSError as exc:
                return PlanResult(FAILED, message=f"cannot run Conformant-FF ({self.binary}): {exc.strerror}")
        finally:
            shutil.rmtree(folder, ignore_errors=True)
        answer = parse_answer(run.stdout, run.stderr, run.returncode, run.killed)
        stats = {"cff_time_s": round(run.seconds, 6)}
        if answer.status == FAILED:
            why = self.fixed.explain(run.stdout, run.stderr, size)
            if why:
                return PlanResult(EXCEEDS_PLANNER, stats=stats, message=why)
        if answer.status != SOLVED:
            return PlanResult(answer.status, stats=stats, message=answer.message)
        return self._checked(answer.steps, states, stats)

    def _checked(self, steps: tuple, states, stats: dict) -> PlanResult:
        """Conformant-FF's plan in proassist's names (without the goal action,
        dialect.py), trusted only if it works on every state."""
        plan = self.writer.plan(tuple(ground_name(s) for s in steps))
        steps = steps[:len(plan)]
        unknown = [s for s, name in zip(steps, plan) if self.task.action_named(name) is None]
        if unknown:
            return PlanResult(FAILED, stats=stats,
                              message=f"Conformant-FF's plan has an action proassist does not know: {unknown[0]}")
        why = plan_failure(self.task, states, plan)
        if why is not None:
            with self._lock:
                self.invalid_plans += 1
            stats["invalid_plan"] = 1
            return PlanResult(FAILED, stats=stats, message=f"invalid plan from Conformant-FF: {why}")
        cost = sum(self.task.action_named(a).cost for a in plan)
        return PlanResult(SOLVED, plan, float(cost), stats)

    def close(self) -> None:
        self._dir.cleanup()
