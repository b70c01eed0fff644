"""Evaluating a node: H's best response from its belief (lines 11-19 of Algorithm 1).

Success (line 14) needs a conformant plan from the belief, cheaper than H's
unassisted optimum (eq. 4), that reaches G_H when run from the true state (eq. 5).
A success is also *valid* when R's side goal holds in the true state: only valid
nodes can end a joint plan. The reward follows line 14, so help for H pays off in
the tree even before R has done its own task. Evaluations are cached by (true
state, projected belief): transposed nodes cost nothing.
"""

from __future__ import annotations

import math

from ..ground.macopp import GroundInstance
from ..ground.task import holds
from ..planners import ConformantPlanner
from .tree import Evaluation


class NodeEvaluator:
    def __init__(self, inst: GroundInstance, planner: ConformantPlanner, unassisted_cost: float, on_query=None):
        self.inst = inst
        self.planner = planner
        self.unassisted = unassisted_cost
        self.on_query = on_query  # called with each belief sent to the planner (e.g. --dump-problems)
        self.cache: dict = {}
        self.evaluations = 0
        self.planner_limits = 0  # queries answered "limit" or "failed"

    def evaluate(self, state: int, belief: frozenset) -> Evaluation:
        self.evaluations += 1
        key = (state, self.planner.project(belief))
        hit = self.cache.get(key)
        if hit is None:
            hit = self.cache[key] = self._evaluate(state, belief)
        return hit

    def _evaluate(self, state: int, belief: frozenset) -> Evaluation:
        if not belief:
            return Evaluation(False, math.inf, reason="H's belief is empty (inconsistent model)")
        if self.on_query is not None:
            self.on_query(belief)
        r = self.planner.solve(belief)
        if not r.solved:
            if r.status != "unsolvable":
                self.planner_limits += 1
            return Evaluation(False, math.inf, reason=f"H's planner: {r.status} {r.message}".strip())
        if not r.cost < self.unassisted:
            return Evaluation(False, r.cost, r.plan, "H's plan is not cheaper than without help")
        if not self.reaches_goal(state, r.plan):
            return Evaluation(False, r.cost, r.plan, "H's plan does not reach her goal in the true state")
        goal = self.inst.robot_goal
        if goal is not None and not holds(goal, state):
            return Evaluation(True, r.cost, r.plan, "R's side goal does not hold")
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
