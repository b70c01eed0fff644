"""Ground an MA-COPP instance: H's task, R's actions with H's view of each, the
true initial state, H's initial belief, R's side goal (docs/format.md)."""

from __future__ import annotations

from dataclasses import dataclass, field

from ..pddl import ast
from ..pddl.errors import PDDLError
from ..pddl.loader import MacoppModel
from ..pddl.walk import declares_costs, variables
from .grounder import Grounding, GroundInit, bind_variant, make_schemas
from .instantiate import condition_of, ground_formula, ground_nondet
from .task import GroundAction, Task, mask_of

FULL, NULL, TOKEN, VARIANT = "full", "none", "token", "variant"


@dataclass
class RobotAction:
    """A ground R action and how H perceives it (the rules 1-4 of the contract).

    ``observe`` is the mask of fluents H sees in the true successor (``:observe``).
    """

    action: GroundAction
    view: str  # FULL, NULL, TOKEN or VARIANT
    token: str | None = None
    variant_pre: object = None  # a condition (DNF or Formula) filtering H's belief
    variant_effect: object | None = None  # H's effect tree (nondet.py)
    observe: int = 0

    @property
    def name(self) -> str:
        return self.action.name


@dataclass
class GroundInstance:
    task: Task  # H's actions and goal G_H over the shared fluents
    robot: list  # of RobotAction
    init_state: int  # the true initial state I
    human_init: GroundInit  # H's initial belief B0, as constraints
    robot_goal: object  # a condition (DNF or Formula), or None
    robot_has_costs: bool = False
    by_token: dict = field(default_factory=dict)  # ground token -> robot action indices

    def __post_init__(self):
        if not self.by_token:
            for i, ra in enumerate(self.robot):
                if ra.view == TOKEN:
                    self.by_token.setdefault(ra.token, []).append(i)


def ground_macopp(model: MacoppModel) -> GroundInstance:
    r, h, p = model.robot, model.human, model.problem
    actions = [("r", a) for a in r.actions] + [("h", a) for a in h.actions]
    variants = {("r", name): v for name, v in r.belief_variants.items()}
    inits = [p.init] + ([p.human_init] if p.human_init is not None else [])
    fvalues = dict(p.init.fvalues)
    g = Grounding(p.vocab, make_schemas(actions, variants), inits, fvalues)
    h_unit = not declares_costs(h)
    human = [ga for a in h.actions for _, ga in g.actions(("h", a.name), h_unit)]
    task = Task(g.fluents, g.atoms, human, g.condition(p.goal), g.static_facts, not h_unit, g.index)
    robot = []
    r_unit = not declares_costs(r)
    for a in r.actions:
        variant = r.belief_variants.get(a.name)
        bound = bind_variant(variant, a) if variant is not None else None
        views = _VariantViews(bound, g) if bound is not None else None
        for args, ga in g.actions(("r", a.name), r_unit):
            b = dict(zip((q.name for q in a.params), args))
            robot.append(_perceived(a, ga, b, views, g))
    true_init = g.init(p.init)
    state = true_init.fixed
    human_init = g.init(p.human_init) if p.human_init is not None else true_init
    robot_goal = g.condition(p.robot_goal) if p.robot_goal is not None else None
    return GroundInstance(task, robot, state, human_init, robot_goal, not r_unit)


class _VariantViews:
    """A belief variant ground per binding of the parameters it reads: a variant that
    ignores what H cannot see (which item, which road) is ground once for all of them."""

    def __init__(self, variant: ast.Action, g: Grounding):
        self.variant, self.g = variant, g
        read = variables((variant.precondition, variant.effect))
        self.read = tuple(q.name for q in variant.params if q.name in read)
        self.memo = {}

    def __call__(self, b: dict) -> tuple:
        key = tuple(b[n] for n in self.read)
        if key not in self.memo:
            v, ctx = self.variant, self.g.ctx
            self.memo[key] = (condition_of(v.precondition, b, ctx), ground_nondet(v.effect, b, ctx))
        return self.memo[key]


def _perceived(a: ast.Action, ga: GroundAction, b: dict, variant, g: Grounding) -> RobotAction:
    observe = 0
    if a.observe is not None:
        observe = mask_of(_observed(ground_formula(a.observe, b, g.ctx), a))
    if variant is not None:
        pre, effect = variant(b)
        return RobotAction(ga, VARIANT, variant_pre=pre, variant_effect=effect, observe=observe)
    if a.observation == ast.NO_OBSERVATION:
        return RobotAction(ga, NULL, observe=observe)
    if isinstance(a.observation, ast.Token):
        t = a.observation
        token = "(" + " ".join((t.name,) + tuple(b.get(x, x) for x in t.args)) + ")"
        return RobotAction(ga, TOKEN, token=token, observe=observe)
    return RobotAction(ga, FULL, observe=observe)


def _observed(g, a: ast.Action) -> list:
    """Fluent indices of a ground :observe conjunction (constants carry no news)."""
    if g is True or g is False:
        return []
    if g[0] == "lit":
        return [g[1]]
    if g[0] == "and":
        out = []
        for p in g[1]:
            out.extend(_observed(p, a))
        return out
    raise PDDLError(f"action '{a.name}': :observe must be a conjunction of atoms", *a.loc)
