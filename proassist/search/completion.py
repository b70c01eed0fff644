"""Completing what R can still do from a node that already helps H — a deviation from
Algorithm 1, with its effect measured in docs/search.md.

Algorithm 1 rewards a node when H's plan from it is cheaper; the steps R still has to
take earn nothing until the last one, and 20,000 iterations rarely string them
together. So from each new node that helps H the search completes, greedily, two
*targets*: R's side goal (from a success that is not valid yet), and the part of H's
goal that R's own actions can achieve, with R's side goal (from every success: R doing
H's work, the help Algorithm 1 rewards only once H sees it). Each step takes the R
action whose true successor is closest to the target by h_add over R's actions (the
first such in action order), while that distance drops, k < L allows and H's belief
stays consistent; the end is evaluated (for H's goal also where it stops short), and
so is the completion with one *revealing* act inserted at its last point where one
applies: an R action that leaves the true state as it is and that H perceives (a
display, a report) — what R does after helping can blur what H learnt (a token of a
pick may also be a drop). Each valid end is a candidate answer, its R plan the node's
path and the completion; the best (least J, then k) competes with the secondary
search's node, each polished (runs/solve.py ``answer``). The tree itself is the same
with or without completions, so no answer gets worse.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ..belief.update import update
from ..ground.macopp import FULL, NULL, GroundInstance
from ..ground.task import Task, iter_bits
from ..planners.base import INF
from ..planners.reference.hmax import HMax
from .evaluation import NodeEvaluator
from .guidance import implied, weakened
from .params import SearchParams
from .tree import Node


@dataclass
class Candidate:
    k: int
    human_cost: float
    path: list = field(default_factory=list)  # R's actions from the root

    def key(self, params: SearchParams) -> tuple:
        return params.objective(self.k, self.human_cost), self.k


def revealing(ra) -> bool:
    """An act with no effect on the true state that H perceives fully or through :observe."""
    return not ra.action.effects and (bool(ra.observe) or ra.view == FULL)


class Target:
    """A goal the completions head for: its terms over R's unary relaxed operators, and
    the additive distance to it, remembered by state."""

    def __init__(self, ops: HMax, terms: list, partial: bool):
        self.ops, self.terms, self.partial = ops, terms, partial
        self.memo: dict = {}

    def __call__(self, s: int) -> float:
        v = self.memo.get(s)
        if v is None:
            v = self.memo[s] = additive(self.ops, self.terms, s)
        return v


def additive(ops: HMax, terms: list, s: int) -> float:
    """h_add of s to the cheapest of ``terms``: the least fixpoint over the operators,
    each operator's sum taken in the same order as the compiled core does."""
    d = [INF] * ops.n
    for f in iter_bits(s):
        d[f] = 0.0
    changed = True
    while changed:
        changed = False
        for cond, add, cost in zip(ops.conds, ops.adds, ops.costs):
            c = cost
            for f in cond:
                c += d[f]
            if c == INF:
                continue
            for g in add:
                if c < d[g]:
                    d[g] = c
                    changed = True
    best = INF
    for term in terms:
        c = 0.0
        for f in term:
            c += d[f]
        best = min(best, c)
    return best


def targets(inst: GroundInstance) -> tuple:
    """(R's unary relaxed operators, R's side goal as terms or None, the help target as
    terms or None). The help target is the positive part of H's goal (one term) that some
    action of R adds, with each term of R's side goal."""
    robot_goal = None if inst.robot_goal is None else implied(inst.robot_goal)  # formulas weakened, as in guidance
    side = None if robot_goal is None else [tuple(iter_bits(pos)) for pos, _ in robot_goal]
    human_goal = implied(inst.task.goal)
    added = 0
    for ra in inst.robot:
        for e in ra.action.effects:
            added |= e.add
    help_terms = None
    if len(human_goal) == 1 and human_goal[0][0] & added:
        mine = human_goal[0][0] & added
        help_terms = ([tuple(iter_bits(mine))] if robot_goal is None
                      else [tuple(iter_bits(mine | pos)) for pos, _ in robot_goal])
    goal = robot_goal if robot_goal is not None else ((0, 0),)
    ops = HMax(Task(inst.task.fluents, inst.task.atoms, [weakened(ra.action) for ra in inst.robot], goal,
                    index=inst.task.index))
    return ops, side, help_terms


class Completer:
    def __init__(self, inst, evaluator: NodeEvaluator, params: SearchParams):
        self.inst, self.evaluator, self.params = inst, evaluator, params
        ops, side, help_terms = targets(inst)
        self.side = None if side is None else Target(ops, side, partial=False)
        self.help = None if help_terms is None else Target(ops, help_terms, partial=True)
        self.best: Candidate | None = None

    def after(self, node: Node) -> None:
        """The completions from a node just evaluated."""
        ev = node.evaluation
        if not ev.success:
            return
        if self.side is not None and not ev.valid:
            self.complete(node, self.side)
        if self.help is not None:
            self.complete(node, self.help)

    def complete(self, node: Node, target: Target) -> None:
        inst, p = self.inst, self.params
        state, belief, depth, k = node.state, node.belief, node.depth, node.k
        acts, states, beliefs = [], [state], [belief]
        h = target(state)
        while h > 0 and depth + 1 < p.budget:
            best, best_state, best_h = None, None, h
            for i, ra in enumerate(inst.robot):
                if not ra.action.applicable(state):
                    continue
                nxt = ra.action.apply(state)
                hn = target(nxt)
                if hn < best_h:
                    best, best_state, best_h = i, nxt, hn
            if best is None:
                break  # stuck: no action brings R closer
            ra = inst.robot[best]
            belief = update(inst, belief, ra, best_state)
            if not belief:
                return
            state, h, depth = best_state, best_h, depth + 1
            k += 0 if (p.count_observable_only and ra.view == NULL and not ra.observe) else 1
            acts.append(best)
            states.append(state)
            beliefs.append(belief)
        if h > 0 and not (target.partial and acts):
            return
        self._offer(node, acts, state, belief, k)
        if depth + 1 >= p.budget:
            return
        for j in range(len(acts), -1, -1):
            found = False
            for i, ra in enumerate(inst.robot):
                if not revealing(ra) or not ra.action.applicable(states[j]):
                    continue
                found = True
                tail = acts[:j] + [i]
                bel = update(inst, beliefs[j], ra, states[j])
                for t in range(j, len(acts)):
                    if not bel:
                        break
                    bel = update(inst, bel, inst.robot[acts[t]], states[t + 1])
                    tail.append(acts[t])
                if bel:
                    self._offer(node, tail, state, bel, k + 1)
            if found:
                break

    def _offer(self, node: Node, tail: list, state: int, belief: frozenset, k: int) -> None:
        ev = self.evaluator.evaluation(state, belief)
        if not ev.valid:
            return
        candidate = Candidate(k, ev.human_cost, node.path() + tail)
        if self.best is None or candidate.key(self.params) < self.best.key(self.params):
            self.best = candidate


def better(tree_node: Node | None, other: Node | None, params: SearchParams) -> Node | None:
    """Whichever end has the least (J, k); the tree's on a tie."""
    if other is None or (tree_node is not None and _key(tree_node, params) <= _key(other, params)):
        return tree_node
    return other


def _key(node: Node, params: SearchParams) -> tuple:
    return params.objective(node.k, node.evaluation.human_cost), node.k
