"""Parsed model -> ground task: static predicates compiled away, reachable atoms
numbered (sorted, so numbering is reproducible), actions and inits ground.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ..pddl import ast
from ..pddl.errors import PDDLError
from ..pddl.walk import effect_predicates, formula_atoms
from .instantiate import GroundingContext, condition_of, ground_effects, ground_formula, to_dnf
from .reachability import Reachability, Schema
from .task import GroundAction


@dataclass
class GroundInit:
    """An initial state or belief over the fluents, still as constraints.

    Fluents outside ``free`` have the value ``fixed`` gives them; ``constraints``
    are ("oneof", dnfs) — exactly one holds — or ("or", dnfs) — at least one holds.
    """

    fixed: int
    free: tuple
    constraints: tuple
    loc: ast.Loc = field(default=ast.NOLOC, compare=False, repr=False)  # the :init or :human-init section


def _uncertain_atoms(init: ast.Init) -> set:
    out = {(a.pred, a.args) for a in init.unknown}
    for group in list(init.oneofs) + list(init.ors):
        for f in group:
            formula_atoms(f, out)
    return out


class Grounding:
    """Reachable atoms and action bindings of a set of schemas over some inits."""

    def __init__(self, vocab, schemas: list, inits: list, fvalues: dict):
        self.vocab = vocab
        modified: set = set()
        for s in schemas:
            for eff in s.effects:
                effect_predicates(eff, modified)
        uncertain = set()
        for init in inits:
            uncertain |= {pred for pred, _ in _uncertain_atoms(init)}
        facts = [{(a.pred, a.args) for a in init.facts} for init in inits]
        static = {}
        for pred in vocab.predicates:
            if pred in modified or pred in uncertain:
                continue
            per_init = [frozenset(args for p, args in f if p == pred) for f in facts]
            if all(x == per_init[0] for x in per_init):  # H's belief agrees with the truth
                static[pred] = set(per_init[0]) if per_init else set()
        self.static = static
        for s in schemas:
            s.fluent_preds = {a.pred for a in s.mandatory if a.pred not in static}
        initial = set()
        for init, f in zip(inits, facts):
            initial |= f
            initial |= _uncertain_atoms(init)
        initial = {a for a in initial if a[0] not in static}
        reach = Reachability(vocab, schemas, static, initial)
        reach.run()
        atoms = sorted((p, args) for p, tuples in reach.reach.items() for args in tuples)
        self.atoms = atoms
        self.fluents = ["(" + " ".join((p,) + args) + ")" for p, args in atoms]
        self.index = {a: i for i, a in enumerate(atoms)}
        # sorted: discovery order follows set iteration, which depends on string hashing
        self.bindings = {k: sorted(v) for k, v in reach.bindings.items()}
        self.schemas = {s.key: s for s in schemas}
        self.ctx = GroundingContext(vocab, static, self.index, fvalues)

    @property
    def static_facts(self) -> tuple:
        return tuple(sorted((p, args) for p, tuples in self.static.items() for args in tuples))

    # ------------------------------------------------------------ actions
    def actions(self, key, unit_cost: bool) -> list:
        """Ground actions of one schema (bindings whose precondition can hold)."""
        s = self.schemas[key]
        out = []
        for args in self.bindings[key]:
            b = dict(zip(s.names, args))
            pre = condition_of(s.action.precondition, b, self.ctx)
            if not pre:
                continue
            effects, cost = ground_effects(s.action.effect, b, self.ctx, s.action)
            name = "(" + " ".join((s.action.name,) + args) + ")"
            out.append((args, GroundAction(name, pre, effects, 1.0 if unit_cost else cost)))
        return out

    def condition(self, f):
        return condition_of(f, {}, self.ctx)

    # --------------------------------------------------------------- inits
    def init(self, init: ast.Init) -> GroundInit:
        free = set()
        for a in _uncertain_atoms(init):
            if a in self.index:
                free.add(self.index[a])
        fixed = 0
        constraints = []
        negated = {(a.pred, a.args) for a in init.negated}
        for a in init.facts:
            key = (a.pred, a.args)
            if key in negated:
                raise PDDLError(f"the initial state says both {a} and (not {a})", *a.loc)
            if key[0] in self.static:
                continue
            i = self.index[key]
            if i in free:
                constraints.append(("or", (((1 << i, 0),),)))
            else:
                fixed |= 1 << i
        for a in init.negated:
            i = self.index.get((a.pred, a.args))
            if i is not None and i in free:
                constraints.append(("or", (((0, 1 << i),),)))
            elif a.pred in self.static and a.args in self.static[a.pred]:
                raise PDDLError(f"the initial state says (not {a}) but {a} holds", *a.loc)
        for kind, groups in (("oneof", init.oneofs), ("or", init.ors)):
            for group in groups:
                dnfs = tuple(to_dnf(ground_formula(f, {}, self.ctx), f.loc) for f in group)
                constraints.append((kind, dnfs))
        return GroundInit(fixed, tuple(sorted(free)), tuple(constraints), init.loc)


def make_schemas(actions: list, variants: dict) -> list:
    """Schemas keyed by (role, action name); a robot action carries its belief
    variant's effect so that atoms only H's update can make true are reached."""
    out = []
    for role, action in actions:
        extra = ()
        v = variants.get((role, action.name))
        if v is not None:
            extra = (bind_variant(v, action).effect,)
        out.append(Schema((role, action.name), action, extra))
    return out


def bind_variant(variant: ast.Action, base: ast.Action) -> ast.Action:
    """The variant with its parameters renamed to the base action's (bound by position)."""
    mapping = {v.name: b.name for v, b in zip(variant.params, base.params)}
    if all(k == v for k, v in mapping.items()):
        return variant
    return ast.Action(
        variant.name,
        base.params,
        _subst(variant.precondition, mapping),
        _subst(variant.effect, mapping),
        loc=variant.loc,
    )


def _subst(x, m: dict):
    """Rename free variables in a formula or effect (quantifiers shadow)."""
    if isinstance(x, ast.Atom):
        return ast.Atom(x.pred, tuple(m.get(a, a) for a in x.args), x.loc)
    if isinstance(x, ast.Eq):
        return ast.Eq(m.get(x.left, x.left), m.get(x.right, x.right), x.loc)
    if isinstance(x, ast.Not):
        return ast.Not(_subst(x.arg, m), x.loc)
    if isinstance(x, (ast.And, ast.Or)):
        return type(x)(tuple(_subst(p, m) for p in x.parts), x.loc)
    if isinstance(x, (ast.Exists, ast.Forall)):
        params, inner = _scope(x.params, m)
        return type(x)(params, _subst(x.body, inner), x.loc)
    if isinstance(x, (ast.Add, ast.Del, ast.Unknown)):
        return type(x)(_subst(x.atom, m))
    if isinstance(x, (ast.EAnd, ast.OneOf)):
        return type(x)(tuple(_subst(p, m) for p in x.parts))
    if isinstance(x, ast.When):
        return ast.When(_subst(x.cond, m), _subst(x.effect, m))
    if isinstance(x, ast.EForall):
        params, inner = _scope(x.params, m)
        return ast.EForall(params, _subst(x.effect, inner))
    if isinstance(x, ast.Increase):
        if isinstance(x.amount, ast.FTerm):
            return ast.Increase(ast.FTerm(x.amount.name, tuple(m.get(a, a) for a in x.amount.args), x.amount.loc))
        return x
    return x


def _scope(params: tuple, m: dict) -> tuple:
    """A quantifier's variables and the renaming inside it: they shadow the outer
    names, and one that a renamed variable would become is renamed itself, so that
    (forall (?b) (= ?b ?x)) with ?x -> ?b does not turn into (= ?b ?b)."""
    inner = {k: v for k, v in m.items() if k not in {p.name for p in params}}
    out = []
    for p in params:
        fresh = p.name
        while fresh in inner.values():
            fresh += ";"  # a comment starts at ';', so no parsed name contains one
        if fresh != p.name:
            inner[p.name] = fresh
            p = ast.Param(fresh, p.types, p.loc)
        out.append(p)
    return tuple(out), inner
