"""R's utility tree, compiled (planner/src/search/utility_tree.cpp, ``_search``).

``CompiledTreeSearch`` has the interface of ``UtilityTreeSearch`` (mcts.py), which is its
specification: the same tree for the same seed (tests/test_compiled_search.py). The
core owns the tree, H's beliefs, their updates and the nodes' evaluations
(evaluation.py's ``judge``); H's planner is asked through ``NodeEvaluator.answer``, once
per projected belief. The Python search runs where the extension was not built, with
``compiled=False``, or with PROASSIST_PURE_PYTHON=1.
"""

from __future__ import annotations

import os

from ..ground.formula import Formula
from ..ground.macopp import FULL, NULL, TOKEN, VARIANT
from ..ground.nondet import All, OneOf, Sets, Unknown, When
from ..ground.task import actions_bytes, dnf_bytes, state_bytes
from ..planners import FAILED
from .completion import targets
from .evaluation import EMPTY_BELIEF, MISSES_GOAL, NOT_CHEAPER, SIDE_GOAL_OPEN, NodeEvaluator, planner_reason
from .expansion import Expander
from .params import SearchParams
from .polish import replay_evaluated
from .tree import Node

try:
    from . import _search
except ImportError:
    _search = None

VIEWS = {FULL: 0, NULL: 1, TOKEN: 2, VARIANT: 3}


def built() -> bool:
    return _search is not None


def wanted(compiled: bool | None = None, inst=None) -> bool:
    """Whether to run the compiled search: by default where built, not
    PROASSIST_PURE_PYTHON=1 and every condition of the instance ``inst`` a DNF (the core
    reads DNF terms; formulas, ground/formula.py, stay with the Python search);
    ``compiled=True`` insists."""
    if compiled is None:
        return (built() and os.environ.get("PROASSIST_PURE_PYTHON", "") in ("", "0")
                and (inst is None or not has_formula(inst)))
    if compiled and not built():
        raise RuntimeError("the compiled search was not built (pip install . builds it)")
    if compiled and inst is not None and has_formula(inst):
        raise RuntimeError("the compiled search reads DNF conditions only; this instance has a formula")
    return compiled


def has_formula(inst) -> bool:
    """Whether some condition the search reads is a Formula rather than a DNF."""
    def tree(t) -> bool:
        if isinstance(t, When):
            return isinstance(t.cond, Formula) or tree(t.effect)
        return isinstance(t, (OneOf, All)) and any(tree(p) for p in t.parts)

    def action(a) -> bool:
        return isinstance(a.pre, Formula) or any(e.cond is not None for e in a.effects)

    return (isinstance(inst.task.goal, Formula) or isinstance(inst.robot_goal, Formula)
            or any(action(a) for a in inst.task.actions)
            or any(action(ra.action) or isinstance(ra.variant_pre, Formula)
                   or (ra.variant_effect is not None and tree(ra.variant_effect)) for ra in inst.robot))


class CompiledTreeSearch:
    def __init__(self, expander: Expander, evaluator: NodeEvaluator, params: SearchParams, progress=None):
        self.expander = expander
        self.evaluator = evaluator
        self.params = params
        self.progress = progress
        self.iterations = 0
        self.answers: list = []  # H's planner's answers, by the id the core knows them by
        self.core = _search.UtilityTreeCore(*_instance(expander, evaluator, params))
        self.root = None

    def run(self, root: Node) -> Node:
        index = self.expander.inst.task.action_index

        def ask(projecteds):
            out = []
            for r in self.evaluator.answer_many(projecteds):
                self.answers.append(r)
                plan = [index.get(name, -1) for name in r.plan] if r.solved else []
                out.append((r.solved, r.cost, plan, len(self.answers) - 1, r.status != FAILED))
            return out

        self.root = root
        self.iterations = self.core.run(root.state, root.belief, ask, self.progress)
        stats = self.core.stats()
        self.expander.generated += stats["generated"]
        self.evaluator.evaluations += stats["evaluations"]
        return root

    def failure_reasons(self) -> list:
        texts = {1: EMPTY_BELIEF, 3: NOT_CHEAPER, 4: MISSES_GOAL, 5: SIDE_GOAL_OPEN}
        return [planner_reason(self.answers[a]) if code == 2 else texts[code] for code, a in self.core.reasons()]

    def completed(self) -> Node | None:
        """The end of the best valid completion (completion.py), or None."""
        completion = self.core.completion()
        return None if completion is None else replay_evaluated(self.expander, self.evaluator, self.root,
                                                                completion[2])

    def best(self, params: SearchParams) -> Node | None:
        """The secondary search's node (secondary.py) with its path back to the root."""
        i = self.core.best(params.best_children, params.ranking == "mean")
        if i < 0:
            return None
        chain = []
        while i > 0:
            chain.append(i)
            i = self.core.node(i)[0]
        node = self.root
        for i in reversed(chain):
            node = self._node(i, node)
        return node

    def tree(self) -> Node:
        """The whole tree as Python nodes, statistics included (for tests)."""
        root = self.root
        self._fill(0, root)
        stack = [(0, root)]
        while stack:
            i, node = stack.pop()
            for c in self.core.node(i)[11]:
                child = self._node(c, node)
                self._fill(c, child)
                node.children[child.action] = child
                stack.append((c, child))
        return root

    def _node(self, i: int, parent: Node) -> Node:
        _, action, state, belief, depth, k, *_ = self.core.node(i)
        node = Node(state, self.core.belief(belief), depth, k, parent=parent, action=action)
        node.evaluation = self.evaluator.evaluation(state, node.belief)  # the planner's answer is known
        return node

    def _fill(self, i: int, node: Node) -> None:
        _, _, _, _, _, _, visits, utility, best_valid, _, exhausted, _ = self.core.node(i)
        node.visits, node.utility, node.best_valid, node.exhausted = visits, utility, best_valid, exhausted


def _instance(expander: Expander, evaluator: NodeEvaluator, params: SearchParams) -> tuple:
    """The core's constructor arguments: R's actions and how H perceives each, the
    planner's projection and world merge, the guidance's operators, the parameters."""
    inst = expander.inst
    n = (len(inst.task.fluents) + 7) // 8

    def raw(x: int) -> bytes:
        return state_bytes(x, n)

    def dnf(d) -> list:
        return dnf_bytes(d, n)

    def effect(t):
        if isinstance(t, Sets):
            return (0, raw(t.add), raw(t.delete))
        if isinstance(t, Unknown):
            return (1, raw(t.mask))
        if isinstance(t, When):
            return (2, dnf(t.cond), effect(t.effect))
        if isinstance(t, (OneOf, All)):
            return (3 if isinstance(t, OneOf) else 4, [effect(p) for p in t.parts])
        raise TypeError(f"not an effect tree: {t!r}")

    tokens = {tok: k for k, tok in enumerate(inst.by_token)}
    actions = actions_bytes([ra.action for ra in inst.robot], n)
    views = []
    for ra in inst.robot:
        variant = ra.view == VARIANT
        views.append((VIEWS[ra.view], tokens.get(ra.token, -1), raw(ra.observe) if ra.observe else None,
                      dnf(ra.variant_pre) if variant else None, effect(ra.variant_effect) if variant else None))
    planner = evaluator.planner
    merge = planner.merge
    masks = (raw(planner.mask), raw(merge.free), raw(merge.all_true), raw(merge.any_true))
    ops, side_terms, help_terms = targets(inst)
    side = (ops.conds, ops.adds, ops.costs, side_terms, help_terms, ops.n)
    task = inst.task
    goal = inst.robot_goal
    human = (actions_bytes(task.actions, n), dnf(task.goal), None if goal is None else dnf(goal), evaluator.unassisted)
    p = params
    numbers = (p.budget, p.iterations, p.reward, p.failure_cost, p.epsilon, p.exploration, p.alpha,
               p.count_observable_only, p.seed, p.time_limit or 0.0, evaluator.asks_ahead(p.query_batch),
               p.complete, p.guided, p.query_batch)
    return n, actions, views, masks, side, human, numbers
