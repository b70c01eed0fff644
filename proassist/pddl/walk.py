"""Read-only walks over the syntax tree that several stages need (the grounder and
the independent validator alike: reading the parsed model is not the semantics
the validator must not share)."""

from __future__ import annotations

import dataclasses

from . import ast


def formula_atoms(f, out: set | None = None) -> set:
    """Every (pred, args) inside a ground formula (atoms, negations, and/or)."""
    out = set() if out is None else out
    if isinstance(f, ast.Atom):
        out.add((f.pred, f.args))
    elif isinstance(f, ast.Not):
        formula_atoms(f.arg, out)
    elif isinstance(f, (ast.And, ast.Or)):
        for p in f.parts:
            formula_atoms(p, out)
    return out


def is_propositional(f) -> bool:
    """Built from atoms with not/and/or only (no quantifier, no equality)."""
    if isinstance(f, ast.Atom):
        return True
    if isinstance(f, ast.Not):
        return is_propositional(f.arg)
    return isinstance(f, (ast.And, ast.Or)) and all(is_propositional(p) for p in f.parts)


def effect_predicates(eff, out: set | None = None) -> set:
    """The predicates an effect may change."""
    out = set() if out is None else out
    if isinstance(eff, (ast.Add, ast.Del, ast.Unknown)):
        out.add(eff.atom.pred)
    elif isinstance(eff, (ast.EAnd, ast.OneOf)):
        for e in eff.parts:
            effect_predicates(e, out)
    elif isinstance(eff, (ast.When, ast.EForall)):
        effect_predicates(eff.effect, out)
    return out


def _increases(eff) -> bool:
    if isinstance(eff, ast.Increase):
        return True
    if isinstance(eff, (ast.EAnd, ast.OneOf)):
        return any(_increases(e) for e in eff.parts)
    if isinstance(eff, (ast.When, ast.EForall)):
        return _increases(eff.effect)
    return False


def declares_costs(domain: ast.Domain) -> bool:
    """The contract: costs are :action-costs where the domain declares them (the
    requirement, or an action that increases total-cost), else plan length."""
    return ":action-costs" in domain.requirements or any(_increases(a.effect) for a in domain.actions)


def variables(x, out: set | None = None) -> set:
    """Every variable name in a formula or effect, bound ones included (callers use
    it as a safe superset of what a formula reads)."""
    out = set() if out is None else out
    if isinstance(x, str):
        if x.startswith("?"):
            out.add(x)
    elif isinstance(x, tuple):
        for y in x:
            variables(y, out)
    elif dataclasses.is_dataclass(x):
        for f in dataclasses.fields(x):
            if f.name != "loc":
                variables(getattr(x, f.name), out)
    return out

