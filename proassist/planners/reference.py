"""The reference conformant planner: optimal A* over explicit belief states.

Small and obviously correct, it is the oracle the faster planners are tested
against. A belief node is the frozenset of its states; an action is applicable
when its precondition holds in every state; the goal must hold in every state.
The heuristic is the maximum over the belief's states of their exact classical
cost h*(s) where that state space is small, else of h_max (both admissible, see
hstar.py and hmax.py).
"""

from __future__ import annotations

import heapq
import itertools
import time

from ..ground.task import holds
from .hmax import INF, DeadlineReached, HMax
from .hstar import HStar
from .interface import LIMIT, SOLVED, UNSOLVABLE, ConformantPlanner, Limits, PlanResult


class ReferencePlanner(ConformantPlanner):
    name = "reference"
    optimal = True

    def __init__(self, task, limits: Limits = Limits(), heuristic: str = "hstar"):
        super().__init__(task, limits)
        self.h = HStar(task) if heuristic == "hstar" else HMax(task)

    def _solve(self, start: frozenset) -> PlanResult:
        deadline = time.perf_counter() + self.limits.time_s if self.limits.time_s else None
        self.h.deadline = deadline  # h* may explore large state spaces: it must stop in time too
        self.expanded = 0
        try:
            return self._search(start, deadline)
        except DeadlineReached:
            return PlanResult(LIMIT, stats={"expanded": self.expanded}, message="time limit")

    def _search(self, start: frozenset, deadline) -> PlanResult:
        task, lim = self.task, self.limits
        goal, mask = task.goal, self.mask
        h0 = self.h.belief(start)
        if h0 == INF:
            return PlanResult(UNSOLVABLE, stats={"expanded": 0}, message="goal unreachable from some state")
        g = {start: 0.0}
        parent = {start: None}
        tie = itertools.count()
        heap = [(h0, h0, next(tie), start)]
        expanded = 0
        while heap:
            f, _, _, b = heapq.heappop(heap)
            gb = g[b]
            if gb + self.h.belief(b) < f - 1e-9:
                continue  # stale entry
            if all(holds(goal, s) for s in b):
                return PlanResult(SOLVED, self._plan(parent, b), gb, {"expanded": expanded})
            expanded += 1
            self.expanded = expanded
            if lim.expansions is not None and expanded > lim.expansions:
                return PlanResult(LIMIT, stats={"expanded": expanded}, message="expansion limit")
            if deadline is not None and time.perf_counter() > deadline:
                return PlanResult(LIMIT, stats={"expanded": expanded}, message="time limit")
            if lim.max_beliefs is not None and len(g) > lim.max_beliefs:
                return PlanResult(LIMIT, stats={"expanded": expanded}, message="memory limit")
            for a in task.actions:
                if not all(a.applicable(s) for s in b):
                    continue
                nb = frozenset(a.apply(s) & mask for s in b)  # stay projected (interface.py)
                ng = gb + a.cost
                if ng < g.get(nb, INF):
                    if deadline is not None and time.perf_counter() > deadline:
                        return PlanResult(LIMIT, stats={"expanded": expanded}, message="time limit")
                    hv = self.h.belief(nb)
                    if hv == INF:
                        continue
                    g[nb] = ng
                    parent[nb] = (b, a.name)
                    heapq.heappush(heap, (ng + hv, hv, next(tie), nb))
        return PlanResult(UNSOLVABLE, stats={"expanded": expanded}, message="search space exhausted")

    @staticmethod
    def _plan(parent: dict, b) -> tuple:
        out = []
        while parent[b] is not None:
            b, name = parent[b]
            out.append(name)
        return tuple(reversed(out))
