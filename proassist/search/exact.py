"""Certified optimum (``--exact``): every robot action sequence of length < L,
breadth first, with duplicate detection on (true state, belief) and
branch-and-bound on J.

J = α·k + (1−α)·C_H ≥ α·k, so once a valid node with objective J* is known, a
node with α·k ≥ J* can neither win itself nor lead to a winner (k only grows):
it is neither evaluated nor expanded. A (state, belief) pair met again with no
smaller k repeats a subtree already searched and is dropped, and so is a child
its parent dominates (Expander.dominated). When the search
runs to the end, the best node found is optimal among all R plans with k < L.
"""

from __future__ import annotations

import time

from .evaluation import NodeEvaluator
from .expansion import Expander
from .params import SearchParams
from .tree import Node


class ExactSearch:
    def __init__(self, expander: Expander, evaluator: NodeEvaluator, params: SearchParams,
                 max_nodes: int = 2_000_000, progress=None):
        self.expander = expander
        self.evaluator = evaluator
        self.params = params
        self.max_nodes = max_nodes
        self.progress = progress
        self.nodes = 0
        self.complete = False  # True when every sequence was covered: the optimum is certified
        self.stop_reason = ""

    def run(self, root: Node) -> Node | None:
        p = self.params
        deadline = time.perf_counter() + p.time_limit if p.time_limit else None
        best, best_key = None, None
        seen = {(root.state, root.belief): root.k}
        frontier = [root]
        while frontier:
            nxt = []
            for node in frontier:
                if deadline is not None and time.perf_counter() > deadline:
                    self.stop_reason = "time limit"
                    return best
                bound = best_key[0] if best_key else None
                if node is not root and (bound is None or p.alpha * node.k < bound):
                    node.evaluation = self.evaluator.evaluate(node.state, node.belief)
                    ev = node.evaluation
                    if ev.valid:
                        key = (p.objective(node.k, ev.human_cost), node.k, self.nodes)
                        if best_key is None or key < best_key:
                            best, best_key = node, key
                for i in self.expander.applicable(node):
                    child = self.expander.child(node, i)
                    if best_key is not None and p.alpha * child.k >= best_key[0]:
                        continue
                    key = (child.state, child.belief)
                    if seen.get(key, float("inf")) <= child.k or Expander.dominated(child, node):
                        continue
                    seen[key] = child.k  # no child links: finished levels can be freed
                    nxt.append(child)
                    self.nodes += 1
                    if self.nodes > self.max_nodes:
                        self.stop_reason = f"node limit ({self.max_nodes})"
                        return best
                if self.progress is not None:
                    self.progress(self.nodes)
            frontier = nxt
        self.complete = True
        return best
