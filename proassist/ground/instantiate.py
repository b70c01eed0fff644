"""Lifted formulas and effects + a binding -> ground conditions over fluent indices.

Atoms of static predicates are decided here (they are the same in every state);
atoms that relaxed reachability never makes true are false. What is left becomes
a condition in DNF (see task.py) — or a Formula (formula.py) when its DNF has more
than DNF_CAP terms — or a list of conditional effects.
"""

from __future__ import annotations

import itertools

from ..pddl import ast
from ..pddl.costs import cost_error
from ..pddl.errors import PDDLError
from .formula import Formula, compile_formula, conjoin_formulas
from .nondet import NOTHING, OneOf, Sets, Unknown, When, all_of
from .task import CondEffect

DNF_CAP = 4096
PRODUCT_LOOK = 64  # a conjunction's DNF this large is checked for a size known in advance
FORMULAS = "formulas"  # the key of ground_effects' groups under which formula conditions go


class GroundingContext:
    """What instantiation needs to know about the problem."""

    def __init__(self, vocab, static: dict, index: dict, fvalues: dict):
        self.vocab = vocab
        self.static = static  # pred -> set of arg tuples (true atoms of static predicates)
        self.index = index  # (pred, args) -> fluent index
        self.fvalues = fvalues  # (fname, args) -> number
        self._objects_cache = {}

    def objects_of(self, types: tuple) -> list:
        objs = self._objects_cache.get(types)
        if objs is None:
            objs = self._objects_cache[types] = self.vocab.objects_of(types)
        return objs

    def bindings(self, params: tuple, binding: dict):
        """Every extension of ``binding`` to ``params`` (typed objects)."""
        names = [p.name for p in params]
        for combo in itertools.product(*(self.objects_of(p.types) for p in params)):
            b = dict(binding)
            b.update(zip(names, combo))
            yield b


# ------------------------------------------------------------ ground formulas
# A ground formula is True, False, ("lit", index, positive), ("and", parts) or ("or", parts).


def ground_formula(f, binding: dict, ctx: GroundingContext, positive: bool = True):
    """Instantiate ``f`` (negated when not ``positive``), folding constants."""
    if isinstance(f, ast.Atom):
        key = (f.pred, tuple(binding.get(a, a) for a in f.args))
        truth = None
        if f.pred in ctx.static:
            truth = key[1] in ctx.static[f.pred]
        else:
            idx = ctx.index.get(key)
            if idx is None:
                truth = False  # never reachable: false in every state
            else:
                return ("lit", idx, positive)
        return truth if positive else not truth
    if isinstance(f, ast.Eq):
        same = binding.get(f.left, f.left) == binding.get(f.right, f.right)
        return same if positive else not same
    if isinstance(f, ast.Not):
        return ground_formula(f.arg, binding, ctx, not positive)
    if isinstance(f, (ast.And, ast.Or)):
        conj = isinstance(f, ast.And) == positive
        return _combine(conj, (ground_formula(p, binding, ctx, positive) for p in f.parts))
    if isinstance(f, (ast.Exists, ast.Forall)):
        conj = isinstance(f, ast.Forall) == positive
        return _combine(conj, (ground_formula(f.body, b, ctx, positive) for b in ctx.bindings(f.params, binding)))
    raise TypeError(f"not a formula: {f!r}")


def _combine(conj: bool, parts):
    out = []
    for p in parts:
        if p is True:
            if not conj:
                return True
        elif p is False:
            if conj:
                return False
        else:
            out.append(p)
    if not out:
        return conj
    if len(out) == 1:
        return out[0]
    return ("and" if conj else "or", tuple(out))


class _TooLarge(Exception):
    """The DNF being built has more than DNF_CAP terms."""


def to_dnf(g, where=None) -> tuple:
    """A ground formula as a tuple of (pos, neg) mask pairs (no contradictory terms);
    a PDDLError at ``where`` if that needs more than DNF_CAP terms."""
    try:
        return _dnf_tuple(g)
    except _TooLarge:
        file, line, col = where or ("<grounding>", 0, 0)
        raise PDDLError(f"condition too complex: its DNF exceeds {DNF_CAP} terms", file, line, col) from None


def condition(g):
    """A ground formula as a condition: its DNF if that has at most DNF_CAP terms, else a
    Formula (so nothing is ever expanded past the cap); True/False fold to TRUE/FALSE_DNF."""
    try:
        return _dnf_tuple(g)
    except _TooLarge:
        return _as_condition(compile_formula(g))


def _as_condition(f):
    """A Formula, or TRUE/FALSE_DNF for a formula that folded to a constant."""
    return ((0, 0),) if f is True else () if f is False else f


def _known_too_large(g) -> bool:
    """Whether no fluent occurs twice in ``g`` and its DNF has more than DNF_CAP terms,
    which then is known without building it: over disjoint fluents no term absorbs or
    contradicts another, so an and has the product of its parts' term counts and an or
    their sum. (Other formulas are expanded until the cap is passed.)"""
    size, _, once = _terms_bound(g)
    return once and size > DNF_CAP


def _terms_bound(g) -> tuple:
    """(the DNF's term count if no fluent occurs twice, else a bound, capped at DNF_CAP + 1;
    the fluents read; whether none occurs twice)."""
    if g is True or g is False:
        return int(g), 0, True
    if g[0] == "lit":
        return 1, 1 << g[1], True
    conj = g[0] == "and"
    size, read, once = int(conj), 0, True
    for p in g[1]:
        n, m, o = _terms_bound(p)
        once = once and o and not read & m
        read |= m
        size = min(size * n if conj else size + n, DNF_CAP + 1)
    return size, read, once


def _dnf_tuple(g) -> tuple:
    terms = _dnf(g)
    terms = sorted(set(terms), key=lambda t: (bin(t[0] | t[1]).count("1"), t))
    kept = []
    for pos, neg in terms:  # absorption: drop terms implied by a smaller one
        if not any((p & pos) == p and (n & neg) == n for p, n in kept):
            kept.append((pos, neg))
    if len(kept) > DNF_CAP:
        raise _TooLarge
    return tuple(kept)


def _dnf(g) -> list:
    """The terms (duplicates possible); _TooLarge as soon as a conjunction's distinct
    terms, or a disjunction's terms, exceed the cap."""
    if g is True:
        return [(0, 0)]
    if g is False:
        return []
    kind = g[0]
    if kind == "lit":
        bit = 1 << g[1]
        return [(bit, 0)] if g[2] else [(0, bit)]
    if kind == "or":
        out = []
        for p in g[1]:
            out.extend(_dnf(p))
            if len(out) > DNF_CAP and len(set(out)) > DNF_CAP:
                raise _TooLarge
        return out
    acc = [(0, 0)]
    looked = False
    for p in g[1]:
        nxt = set()
        for pos2, neg2 in _dnf(p):
            for pos1, neg1 in acc:
                pos, neg = pos1 | pos2, neg1 | neg2
                if not pos & neg:
                    nxt.add((pos, neg))
            if len(nxt) > DNF_CAP:
                raise _TooLarge
        acc = list(nxt)
        if not acc:
            return []
        if len(acc) > PRODUCT_LOOK and not looked:  # growing: is the end known already?
            looked = True
            if _known_too_large(g):
                raise _TooLarge
    return acc


def condition_of(f, binding: dict, ctx: GroundingContext):
    """A lifted formula under ``binding`` as a condition (DNF or Formula)."""
    return condition(ground_formula(f, binding, ctx))


def conjoin(a, b):
    """a and b, conditions (DNF or Formula)."""
    if a.__class__ is Formula or b.__class__ is Formula:
        if a == ((0, 0),):
            return b
        return a if b == ((0, 0),) else _as_condition(conjoin_formulas(a, b))
    out = []
    for p1, n1 in a:
        for p2, n2 in b:
            if not (p1 | p2) & (n1 | n2):
                out.append((p1 | p2, n1 | n2))
    return tuple(dict.fromkeys(out))


# ------------------------------------------------------------ ground effects
def ground_effects(eff, binding: dict, ctx: GroundingContext, action: ast.Action) -> tuple:
    """Deterministic effect -> (tuple of CondEffect, cost)."""
    groups: dict = {}  # a DNF term -> [adds, deletes]; FORMULAS -> {a Formula -> [adds, deletes]}
    cost = [0.0]
    _collect(eff, binding, ctx, ((0, 0),), groups, cost, action, top=True)
    problem = cost_error(cost[0], f"{cost[0]!r}, the sum of its increases")
    if problem:  # each increase was in range, their sum is not
        raise PDDLError(f"action '{action.name}' with {_binding_text(binding)}: {problem}", *action.loc)
    formulas = groups.pop(FORMULAS, None)
    effects = tuple(
        CondEffect(pos, neg, add, dele) for (pos, neg), (add, dele) in sorted(groups.items()) if add or dele
    )
    if formulas:  # one effect per formula condition, never split into its DNF's terms; in grounding order
        effects += tuple(CondEffect(0, 0, add, dele, f) for f, (add, dele) in formulas.items() if add or dele)
    return effects, cost[0]


def _collect(eff, binding, ctx, cond, groups, cost, action, top):
    if isinstance(eff, ast.EAnd):
        for e in eff.parts:
            _collect(e, binding, ctx, cond, groups, cost, action, top)
    elif isinstance(eff, (ast.Add, ast.Del)):
        key = (eff.atom.pred, tuple(binding.get(a, a) for a in eff.atom.args))
        idx = ctx.index.get(key)
        if idx is None:
            return  # deleting an atom that is never true / adding under an impossible condition
        if cond.__class__ is Formula:
            slot = groups.setdefault(FORMULAS, {}).setdefault(cond, [0, 0])
            slot[0 if isinstance(eff, ast.Add) else 1] |= 1 << idx
            return
        for term in cond:
            slot = groups.setdefault(term, [0, 0])
            slot[0 if isinstance(eff, ast.Add) else 1] |= 1 << idx
    elif isinstance(eff, ast.When):
        c = conjoin(cond, condition_of(eff.cond, binding, ctx))
        if c:
            _collect(eff.effect, binding, ctx, c, groups, cost, action, False)
    elif isinstance(eff, ast.EForall):
        for b in ctx.bindings(eff.params, binding):
            _collect(eff.effect, b, ctx, cond, groups, cost, action, top)
    elif isinstance(eff, ast.Increase):
        if not top:
            raise PDDLError(
                f"action '{action.name}': cost increases must not be conditional", *action.loc
            )
        cost[0] += cost_value(eff.amount, binding, ctx, action)
    else:
        raise PDDLError(f"action '{action.name}': unexpected effect {type(eff).__name__}", *action.loc)


def cost_value(amount, binding, ctx, action) -> float:
    if isinstance(amount, ast.FTerm):
        key = (amount.name, tuple(binding.get(a, a) for a in amount.args))
        if key not in ctx.fvalues:
            raise PDDLError(
                f"action '{action.name}' costs ({' '.join((key[0],) + key[1])}), which :init does not define",
                *amount.loc,
            )
        value = float(ctx.fvalues[key])
        problem = cost_error(value, f"({' '.join((key[0],) + key[1])}) = {value!r} in :init")
        if problem:
            raise PDDLError(f"action '{action.name}': {problem}", *amount.loc)
        return value
    return float(amount)


def _binding_text(binding: dict) -> str:
    return ", ".join(f"{k} = {v}" for k, v in binding.items()) or "no parameters"


# ------------------------------------------- nondeterministic (belief) effects
# H's effect trees of belief variants (nondet.py).


def ground_nondet(eff, binding: dict, ctx: GroundingContext):
    if isinstance(eff, ast.EAnd):
        parts = [ground_nondet(e, binding, ctx) for e in eff.parts]
        return all_of(parts)
    if isinstance(eff, (ast.Add, ast.Del)):
        key = (eff.atom.pred, tuple(binding.get(a, a) for a in eff.atom.args))
        idx = ctx.index.get(key)
        if idx is None:
            return NOTHING
        return Sets(1 << idx, 0) if isinstance(eff, ast.Add) else Sets(0, 1 << idx)
    if isinstance(eff, ast.Unknown):
        key = (eff.atom.pred, tuple(binding.get(a, a) for a in eff.atom.args))
        idx = ctx.index.get(key)
        return NOTHING if idx is None else Unknown(1 << idx)
    if isinstance(eff, ast.OneOf):
        return OneOf(tuple(ground_nondet(e, binding, ctx) for e in eff.parts))
    if isinstance(eff, ast.When):
        cond = condition_of(eff.cond, binding, ctx)
        if cond == ():
            return NOTHING
        return When(cond, ground_nondet(eff.effect, binding, ctx))
    if isinstance(eff, ast.EForall):
        return all_of([ground_nondet(eff.effect, b, ctx) for b in ctx.bindings(eff.params, binding)])
    if isinstance(eff, ast.Increase):
        return NOTHING  # costs of R's actions do not enter H's belief
    raise TypeError(f"not an effect: {eff!r}")
