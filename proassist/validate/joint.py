"""Joint-plan validation (docs/format.md, "What a joint plan must satisfy"), on the
lifted semantics of lifted.py — no grounding, bitsets or search code involved.

H's belief is tracked here by a second implementation of the contract's four
perception rules and ``:observe``, enumerating candidate groundings directly.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field

from ..config import DEFAULT_MAX_BELIEF
from ..pddl import ast
from ..pddl.loader import MacoppModel
from .conformant import Verdict, plan_cost, simulate
from .lifted import LiftedModel, PlanSyntaxError, enumerate_init


@dataclass
class JointVerdict:
    valid: bool
    problems: list = field(default_factory=list)  # one line per violated condition
    human_cost: float | None = None
    belief_sizes: list = field(default_factory=list)  # |B_t| after each R step


class JointValidator:
    def __init__(self, model: MacoppModel, cap: int = DEFAULT_MAX_BELIEF):
        self.m = model
        p = model.problem
        self.lifted = LiftedModel(p.vocab, p.init.fvalues)
        self.cap = cap

    # ------------------------------------------------------------- beliefs
    def initial_belief(self) -> list:
        p = self.m.problem
        return enumerate_init(self.lifted, p.human_init if p.human_init is not None else p.init, self.cap)

    def true_initial(self) -> frozenset:
        (state,) = enumerate_init(self.lifted, self.m.problem.init, 1)
        return state

    def _token(self, action: ast.Action, args: tuple):
        b = dict(zip((q.name for q in action.params), args))
        t = action.observation
        return (t.name,) + tuple(b.get(x, x) for x in t.args)

    def _groundings(self, action: ast.Action):
        objs = [self.lifted.vocab.objects_of(q.types) for q in action.params]
        return itertools.product(*objs)

    def update(self, belief: list, action: ast.Action, args: tuple, true_next: frozenset) -> list:
        lm, robot = self.lifted, self.m.robot
        variant = robot.belief_variants.get(action.name)
        out = set()
        if variant is not None:  # rule 1: H's own update operator, bound by position
            b = dict(zip((q.name for q in variant.params), args))
            for s in belief:
                if lm.holds(variant.precondition, s, b):
                    out.update(t for t, _ in lm.successors(variant.effect, s, b))
        elif action.observation == ast.NO_OBSERVATION:  # rule 2
            out = set(belief)
        elif isinstance(action.observation, ast.Token):  # rule 3
            token = self._token(action, args)
            for other in robot.actions:
                if not isinstance(other.observation, ast.Token) or other.observation.name != token[0]:
                    continue
                for cand in self._groundings(other):
                    if self._token(other, cand) != token:
                        continue
                    for s in belief:
                        r = lm.apply(other, cand, s)
                        if r is not None:
                            out.add(r[0])
        else:  # rule 4: fully observable
            for s in belief:
                r = lm.apply(action, args, s)
                if r is not None:
                    out.add(r[0])
        if action.observe is not None:
            b = dict(zip((q.name for q in action.params), args))
            atoms = self._observed_atoms(action.observe, b)
            seen = {a for a in atoms if a in true_next}
            out = {s for s in out if {a for a in atoms if a in s} == seen}
        return sorted(out, key=sorted)

    def _observed_atoms(self, f, b: dict) -> list:
        if isinstance(f, ast.Atom):
            return [LiftedModel._atom(f, b)]
        if isinstance(f, ast.And):
            return [a for p in f.parts for a in self._observed_atoms(p, b)]
        if isinstance(f, ast.Forall):
            return [a for bb in self.lifted._ext(f.params, b) for a in self._observed_atoms(f.body, bb)]
        raise TypeError(f)

    # ---------------------------------------------------------- validation
    def observed_steps(self, robot_plan: list) -> int:
        """R's steps H perceives at all (the footnote's k): all but those without a
        belief variant, with ``:observation none`` and no ``:observe``."""
        steps = [self.lifted.parse_step(self.m.robot, a)[0] for a in robot_plan]
        return sum(not (a.name not in self.m.robot.belief_variants and a.observation == ast.NO_OBSERVATION
                        and a.observe is None) for a in steps)

    def alone(self, human_plan: list):
        """H's plan without R, checked like condition 2 from B0: the Verdict, its
        ``cost`` H's cost of it (how ``validate`` checks the plan behind the
        unassisted cost it is given)."""
        try:
            v = simulate(self.lifted, self.m.human, self.initial_belief(), human_plan, self.m.problem.goal)
        except PlanSyntaxError as exc:
            return Verdict(False, message=f"not a plan of this instance: {exc}")
        if v.valid:
            v.cost = plan_cost(self.m.human, human_plan, v.cost)
        return v

    def validate(self, robot_plan: list, human_plan: list, unassisted_cost: float,
                 budget: int, k: int | None = None) -> JointVerdict:
        """``unassisted_cost``: H's optimal cost alone (math.inf when she has no plan);
        condition 4 is always checked against it."""
        if unassisted_cost is None:  # it once meant "skip condition 4": never again
            raise TypeError("the unassisted cost must be a number (inf: H has no plan alone)")
        v = JointVerdict(True)
        lm = self.lifted
        try:
            r_steps = [lm.parse_step(self.m.robot, a) for a in robot_plan]
            for a in human_plan:
                lm.parse_step(self.m.human, a)
        except PlanSyntaxError as exc:
            return JointVerdict(False, [f"not a plan of this instance: {exc}"])
        state, belief = self.true_initial(), self.initial_belief()
        for t, (action, args) in enumerate(r_steps, 1):
            nxt = lm.apply(action, args, state)
            if nxt is None:  # condition 1
                return JointVerdict(False, [f"(1) R's step {t} {robot_plan[t - 1]} is not applicable in the true state"])
            state = nxt[0]
            belief = self.update(belief, action, args, state)
            v.belief_sizes.append(len(belief))
            if not belief:
                return JointVerdict(False, [f"H's belief becomes empty at step {t}: the model is inconsistent there"])
        rg = self.m.problem.robot_goal
        if rg is not None and not lm.holds(rg, state, {}):
            v.problems.append("(1) R's side goal does not hold after R's part")
        goal = self.m.problem.goal
        conformant = simulate(lm, self.m.human, belief, human_plan, goal)
        if not conformant.valid:  # condition 2
            v.problems.append(f"(2) H's plan is not conformant for her belief B_k: {conformant.message}")
        real = simulate(lm, self.m.human, [state], human_plan, goal)
        if not real.valid:  # condition 3
            v.problems.append(f"(3) H's plan does not reach G_H from the true state: {real.message}")
        cost = plan_cost(self.m.human, human_plan, real.cost if real.valid else conformant.cost)
        v.human_cost = cost
        if not cost < unassisted_cost:  # condition 4
            v.problems.append(f"(4) C_H = {cost:g} is not below the unassisted cost {unassisted_cost:g}")
        length = len(robot_plan) if k is None else k
        if not length < budget:
            v.problems.append(f"(4) k = {length} is not below L = {budget}")
        v.valid = not v.problems
        return v
