"""Evaluating a node: H's best response from its belief (lines 11-19 of Algorithm 1).

Success (line 14) needs a conformant plan from the belief, cheaper than H's
unassisted optimum (eq. 4), that reaches G_H when run from the true state (eq. 5).
A success is also *valid* when R's side goal holds in the true state: only valid
nodes can end a joint plan. The reward follows line 14, so help for H pays off in
the tree even before R has done its own task. Evaluations are cached by (true
state, projected belief): transposed nodes cost nothing; H's planner is asked once
per projected belief (``answer``).
"""

from __future__ import annotations

import contextlib
import math

from ..ground.macopp import GroundInstance
from ..ground.task import holds
from ..planners import FAILED, SOLVED, UNSOLVABLE, ConformantPlanner, PlanResult
from .tree import Evaluation

EMPTY_BELIEF = "H's belief is empty (inconsistent model)"
NOT_CHEAPER = "H's plan is not cheaper than without help"
MISSES_GOAL = "H's plan does not reach her goal in the true state"
SIDE_GOAL_OPEN = "R's side goal does not hold"


def planner_reason(r: PlanResult) -> str:
    return f"H's planner: {r.status} {r.message}".strip()


class NodeEvaluator:
    def __init__(self, inst: GroundInstance, planner: ConformantPlanner, unassisted_cost: float, on_query=None):
        self.inst = inst
        self.planner = planner
        self.unassisted = unassisted_cost
        self.on_query = on_query  # called with each belief sent to the planner (e.g. --dump-problems)
        self.cache: dict = {}  # (true state, projected belief) -> Evaluation
        self.answers: dict = {}  # projected belief -> the planner's answer (failures are asked again)
        # the projected beliefs answered (not failures) since MCTS began: what its rounds need
        # not wait for, whatever an earlier search on this evaluator asked
        self.known: set = set()
        # failures kept while MCTS's round that met them lasts (keeping_failures), asked again after it
        self.failed: dict | None = None
        self.evaluations = 0
        self.planner_limits = 0  # planner answers "limit" or "failed"

    def evaluate(self, state: int, belief: frozenset) -> Evaluation:
        """A node's evaluation, counted as one (the record's "evaluations")."""
        self.evaluations += 1
        return self.evaluation(state, belief)

    def evaluation(self, state: int, belief: frozenset) -> Evaluation:
        key = (state, self.planner.project(belief))
        hit = self.cache.get(key)
        if hit is None:
            hit = self.cache[key] = self.judge(state, belief, key[1])
        elif key[1] in self.answers:
            self.known.add(key[1])
        return hit

    def answer(self, projected: frozenset) -> PlanResult:
        """H's planner on a projected belief, asked once per belief."""
        return self.answer_many([projected])[0]

    def answer_many(self, projecteds: list) -> list:
        """H's planner on several projected beliefs; those not answered yet go to the
        planner at once (a pool of planner processes answers them in parallel)."""
        failed = self.failed if self.failed is not None else {}
        todo = list(dict.fromkeys(b for b in projecteds if b not in self.answers and b not in failed))
        if todo:
            if self.on_query is not None:
                for b in todo:
                    self.on_query(b)
            fresh = dict(zip(todo, self.planner.solve_many(todo)))
            for b, r in fresh.items():
                if r.status not in (SOLVED, UNSOLVABLE):
                    self.planner_limits += 1
                if r.status != FAILED:  # a crashed backend may do better next time
                    self.answers[b] = r
                else:
                    failed[b] = r
        self.known.update(b for b in projecteds if b in self.answers)
        return [self.answers[b] if b in self.answers else failed[b] for b in projecteds]

    @contextlib.contextmanager
    def keeping_failures(self):
        """A failed answer met in the block is not asked again in it (it is after it)."""
        self.failed = {}
        try:
            yield
        finally:
            self.failed = None

    @property
    def parallel(self) -> bool:
        """Whether the planner answers several queries at once (worth asking in batches)."""
        return self.planner.workers > 1 and self.planner.capabilities.parallel

    def asks_ahead(self, query_batch: int) -> bool:
        """Whether MCTS asks about a node's children before its first expansion: where the
        planner answers several queries at once, or rounds gather Q > 1 of them."""
        return self.parallel or query_batch > 1

    def judge(self, state: int, belief: frozenset, projected: frozenset) -> Evaluation:
        if not belief:
            return Evaluation(False, math.inf, reason=EMPTY_BELIEF)
        r = self.answer(projected)
        if not r.solved:
            return Evaluation(False, math.inf, reason=planner_reason(r))
        if not r.cost < self.unassisted:
            return Evaluation(False, r.cost, r.plan, NOT_CHEAPER)
        if not self.reaches_goal(state, r.plan):
            return Evaluation(False, r.cost, r.plan, MISSES_GOAL)
        goal = self.inst.robot_goal
        if goal is not None and not holds(goal, state):
            return Evaluation(True, r.cost, r.plan, SIDE_GOAL_OPEN)
        return Evaluation(True, r.cost, r.plan, valid=True)

    def reaches_goal(self, state: int, plan: tuple) -> bool:
        task = self.inst.task
        s = state
        for name in plan:
            a = task.action_named(name)
            if a is None or not a.applicable(s):
                return False
            s = a.apply(s)
        return holds(task.goal, s)

