"""Single-player MCTS building the utility tree (Algorithm 1 of the paper).

Each iteration selects a node by UCT, expands one untried robot action (chosen
with the seeded generator), evaluates the child when its depth is below L, and
backs up reward − ε·cost. A child is dropped when the tree already holds a node
with the same true state and belief at no larger k (a transposition: it would
only repeat that subtree), or when its parent dominates it (Expander.dominated).
A subtree with nothing left to expand is marked exhausted and skipped; when the
whole tree is exhausted the search stops early.
"""

from __future__ import annotations

import random
import time

from ..belief.update import update
from .completion import Completer
from .evaluation import NodeEvaluator
from .expansion import Expander
from .guidance import side_goal_distance
from .params import SearchParams
from .polish import replay_evaluated
from .secondary import best_node
from .selection import select_child
from .tree import Node


class UtilityTreeSearch:
    def __init__(self, expander: Expander, evaluator: NodeEvaluator, params: SearchParams, progress=None):
        self.expander = expander
        self.evaluator = evaluator
        self.params = params
        self.rng = random.Random(params.seed)
        self.progress = progress  # callable(iteration) or None
        self.iterations = 0
        self.table: dict = {}  # (state, belief) -> smallest k in the tree
        self.side_goal_h = side_goal_distance(expander.inst) if params.guided else None
        self.completer = Completer(expander.inst, evaluator, params) if params.complete else None
        self.root = None
        self.met: dict = {}  # the evaluations met, one per (true state, projected belief)
        self.speculate = evaluator.asks_ahead(params.query_batch)
        self.speculated: set = set()
        self.round: list = []  # the beliefs the round asks about, in order, each once

    def value(self, node: Node) -> float:
        """reward − ε·cost for an evaluated node (lines 14-21)."""
        p, ev = self.params, node.evaluation
        if ev.success:
            return p.reward - p.epsilon * p.objective(node.k, ev.human_cost)
        return -p.epsilon * p.failure_cost

    def run(self, root: Node) -> Node:
        p = self.params
        self.root = root
        self.table[(root.state, root.belief)] = root.k
        self.evaluator.known = set()
        deadline = time.perf_counter() + p.time_limit if p.time_limit else None
        it = 0
        while it < p.iterations:
            waiting, done = [], it
            # a round: iterations until Q beliefs wait for H's planner; a leaf whose belief
            # was answered is evaluated at once, the others wait for the round's batch
            while it < p.iterations and len(self.round) < p.query_batch:
                if root.exhausted or (deadline is not None and time.perf_counter() > deadline):
                    break
                node = self._select(root, it + 1)
                if node is None:  # only the round's waiting leaves are left to descend to
                    break
                it = self.iterations = it + 1
                child = self._expand(node)
                if child is None:
                    self._mark_exhausted(node)
                elif not self._gather(child.belief):  # answered already: no need to wait
                    self._evaluate(child)
                else:
                    waiting.append(child)
                    self._pend(child, 1)
                if self.progress is not None:
                    self.progress(it)
            if it == done:
                break
            with self.evaluator.keeping_failures():
                self._ask()
                for child in waiting:
                    self._pend(child, -1)
                    self._evaluate(child)
        return root

    def _evaluate(self, child: Node) -> None:
        child.evaluation = ev = self.evaluator.evaluate(child.state, child.belief)
        self.met[id(ev)] = ev  # the evaluator keeps one object a key
        if self.completer is not None:
            self.completer.after(child)
        self._backpropagate(child, self.value(child))

    def failure_reasons(self) -> list:
        """Why the nodes this search evaluated are not valid ends, one reason a
        (true state, projected belief)."""
        return [ev.reason for ev in self.met.values() if not ev.valid]

    def best(self, params: SearchParams) -> Node | None:
        """The secondary search's node on this tree (secondary.py)."""
        return best_node(self.root, params)

    def completed(self) -> Node | None:
        """The end of the best valid completion (completion.py), or None."""
        best = self.completer.best if self.completer is not None else None
        return None if best is None else replay_evaluated(self.expander, self.evaluator, self.root, best.path)

    def _untried(self, node: Node) -> list:
        if node.untried is None:
            node.untried = self.expander.applicable(node)
        return node.untried

    def _select(self, node: Node, it: int) -> Node | None:
        loss = -self.params.epsilon * self.params.failure_cost  # a failure's value
        while not self._untried(node):
            nxt = select_child(node, it, self.params.exploration, self.params.epsilon, loss)
            if nxt is None:
                return None if node.pending else node
            node = nxt
        return node

    @staticmethod
    def _pend(node: Node, d: int) -> None:
        while node is not None:
            node.pending += d
            node = node.parent

    def _pick(self, node: Node, untried: list) -> int:
        """The untried action to expand: at random, or — with a side goal and
        guided expansion — one whose true successor is closest to R's side goal."""
        if self.side_goal_h is None:
            return untried.pop(self.rng.randrange(len(untried)))
        if node.untried_h is None:  # once per node, kept aligned with ``untried``
            robot = self.expander.inst.robot
            node.untried_h = [self.side_goal_h(robot[i].action.apply(node.state)) for i in untried]
        dist = node.untried_h
        best = min(dist)
        ties = [j for j, d in enumerate(dist) if d == best]
        j = ties[self.rng.randrange(len(ties))]
        dist.pop(j)
        return untried.pop(j)

    def _ask_children(self, node: Node, untried: list) -> None:
        self.speculated.add(id(node))
        inst = self.expander.inst
        for i in untried:
            self._gather(update(inst, node.belief, inst.robot[i], inst.robot[i].action.apply(node.state)))

    def _gather(self, belief: frozenset) -> bool:
        """Whether H's planner has to be asked about ``belief`` (projected) for this search:
        then it is in the round's batch."""
        if not belief:
            return False
        pb = self.evaluator.planner.project(belief)
        if pb in self.evaluator.known:
            return False
        if pb not in self.round:
            self.round.append(pb)
        return True

    def _ask(self) -> None:
        """H's planner on the round's beliefs at once: its waiting leaves' and those of the
        children of the nodes it expanded first."""
        batch, self.round = self.round, []
        if batch:
            self.evaluator.answer_many(batch)

    def _expand(self, node: Node) -> Node | None:
        untried = self._untried(node)
        if self.speculate and id(node) not in self.speculated:
            self._ask_children(node, untried)
        while untried:
            i = self._pick(node, untried)
            child = self.expander.child(node, i)
            key = (child.state, child.belief)
            if self.table.get(key, float("inf")) <= child.k or Expander.dominated(child, node):
                continue
            self.table[key] = child.k
            node.children[i] = child
            child.exhausted = not self._untried(child)  # a leaf: depth L-1, dead end or empty belief
            return child
        return None

    @staticmethod
    def _backpropagate(node: Node, value: float) -> None:
        valid = node.evaluation.valid
        while node is not None:
            node.visits += 1
            node.utility += value
            if valid and value > node.best_valid:
                node.best_valid = value
            node = node.parent

    def _mark_exhausted(self, node: Node) -> None:
        while node is not None:
            if self._untried(node) or any(not c.exhausted for c in node.children.values()):
                return
            node.exhausted = True
            node = node.parent
