"""Exact classical cost-to-goal h*(s), where the state space from s is small.

The classical (fully observable) optimum from each state of a belief is a lower
bound on the belief's conformant optimum, and the strongest one built from single
states. It is computed by exploring every state reachable from s (up to ``cap``)
and running Dijkstra backwards from the goal states over that closed set; every
explored state's value is kept. Beyond the cap, h_max stands in (still admissible).
"""

from __future__ import annotations

import heapq

from ..ground.task import Task, holds
from .hmax import INF, HMax, check_deadline, max_over

DEFAULT_CAP = 200_000


class HStar:
    deadline = None  # perf_counter() time after which a computation raises DeadlineReached

    def __init__(self, task: Task, cap: int = DEFAULT_CAP):
        self.task = task
        self.cap = cap
        self.memo: dict = {}
        self.hmax = HMax(task)
        self.too_large: set = set()

    def __call__(self, s: int) -> float:
        v = self.memo.get(s)
        if v is None:
            if s in self.too_large:
                return self.hmax(s)
            v = self._explore(s)
        return v

    def _explore(self, s0: int) -> float:
        if self.hmax(s0) == INF:
            self.memo[s0] = INF
            return INF
        actions = self.task.actions
        preds: dict = {s0: []}  # state -> [(predecessor, cost)]
        frontier = [s0]
        explored = 0
        while frontier:
            nxt = []
            for s in frontier:
                explored += 1
                if not explored & 255:
                    check_deadline(self.deadline)
                if s in self.memo:  # already known: no need to look beyond it
                    continue
                for a in actions:
                    if a.applicable(s):
                        t = a.apply(s)
                        if t not in preds:
                            preds[t] = []
                            nxt.append(t)
                        preds[t].append((s, a.cost))
                if len(preds) > self.cap:  # its neighbours would be as large: skip them too
                    self.too_large.update(preds)
                    return self.hmax(s0)
            frontier = nxt
        goal = self.task.goal
        dist = {}
        heap = []
        for s in preds:
            d0 = 0.0 if holds(goal, s) else self.memo.get(s)
            if d0 is not None:
                heap.append((d0, s))
        heapq.heapify(heap)
        while heap:
            d, s = heapq.heappop(heap)
            if s in dist:
                continue
            dist[s] = d
            for p, c in preds[s]:
                if p not in dist:
                    heapq.heappush(heap, (d + c, p))
        for s in preds:
            self.memo.setdefault(s, dist.get(s, INF))
        return self.memo[s0]

    def belief(self, belief) -> float:
        return max_over(self, belief)
