"""h_max (Bonet & Geffner 2001) on one state, conditional effects included.

Admissible for the classical task from a state; the maximum over a belief's
states is admissible for the conformant task, since a conformant plan is a plan
from each of its states. Negative conditions are relaxed away.
"""

from __future__ import annotations

from ..ground.task import Task, iter_bits

INF = float("inf")


class HMax:
    def __init__(self, task: Task):
        self.n = len(task.fluents)
        self.ops = []
        for a in task.actions:
            pre = [list(iter_bits(pos)) for pos, _ in a.pre]
            effs = [(list(iter_bits(e.cond_pos)), list(iter_bits(e.add))) for e in a.effects if e.add]
            if effs:
                self.ops.append((pre, effs, a.cost))
        self.goal = [list(iter_bits(pos)) for pos, _ in task.goal]
        self.memo: dict = {}

    def __call__(self, s: int) -> float:
        v = self.memo.get(s)
        if v is None:
            v = self.memo[s] = self._compute(s)
        return v

    def _compute(self, s: int) -> float:
        cost = [INF] * self.n
        for i in iter_bits(s):
            cost[i] = 0.0
        changed = True
        while changed:
            changed = False
            for pre, effs, c in self.ops:
                pc = min((max((cost[f] for f in term), default=0.0) for term in pre), default=INF)
                if pc == INF:
                    continue
                for cond, adds in effs:
                    cc = max(pc, max((cost[f] for f in cond), default=0.0)) + c
                    if cc == INF:
                        continue
                    for f in adds:
                        if cc < cost[f]:
                            cost[f] = cc
                            changed = True
        return min((max((cost[f] for f in term), default=0.0) for term in self.goal), default=INF)

    def belief(self, belief) -> float:
        return max((self(s) for s in belief), default=0.0)
