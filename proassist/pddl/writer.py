"""Write domains and conformant problems in Conformant-FF's input dialect.

The dialect (measured on the original planner): requirements only among
:strips :negation :equality :typing :conditional-effects :disjunctive-preconditions
:existential-preconditions :universal-preconditions :quantified-preconditions :adl;
no nested ``when`` (flattened here); no action costs (CFF counts steps); the init is
a flat list of atoms, ``(unknown a)``, ``(oneof atoms)`` and ``(or literals)``,
with every oneof/or atom declared unknown.
"""

from __future__ import annotations

from . import ast

CFF_REQUIREMENTS = (":strips", ":typing", ":negation", ":equality", ":conditional-effects",
                    ":disjunctive-preconditions", ":quantified-preconditions")


def _params(params: tuple) -> str:
    out = []
    for p in params:
        t = p.types[0] if len(p.types) == 1 else "(either " + " ".join(p.types) + ")"
        out.append(f"{p.name} - {t}")
    return " ".join(out)


def formula(f) -> str:
    if isinstance(f, ast.Atom):
        return str(f)
    if isinstance(f, ast.Eq):
        return f"(= {f.left} {f.right})"
    if isinstance(f, ast.Not):
        return f"(not {formula(f.arg)})"
    if isinstance(f, ast.And):
        return "(and" + "".join(" " + formula(p) for p in f.parts) + ")"
    if isinstance(f, ast.Or):
        return "(or" + "".join(" " + formula(p) for p in f.parts) + ")"
    if isinstance(f, (ast.Exists, ast.Forall)):
        kw = "exists" if isinstance(f, ast.Exists) else "forall"
        return f"({kw} ({_params(f.params)}) {formula(f.body)})"
    raise TypeError(f)


def _flatten(eff, params: tuple, conds: tuple, out: list) -> list:
    """Effects as (forall params, conditions, literal) triples: no nested when."""
    if isinstance(eff, ast.EAnd):
        for e in eff.parts:
            _flatten(e, params, conds, out)
    elif isinstance(eff, ast.When):
        _flatten(eff.effect, params, conds + (eff.cond,), out)
    elif isinstance(eff, ast.EForall):
        _flatten(eff.effect, params + eff.params, conds, out)
    elif isinstance(eff, ast.Add):
        out.append((params, conds, str(eff.atom)))
    elif isinstance(eff, ast.Del):
        out.append((params, conds, f"(not {eff.atom})"))
    elif isinstance(eff, ast.Increase):
        pass  # Conformant-FF has no action costs: it counts steps
    else:
        raise ValueError(f"{type(eff).__name__} effects cannot be written for Conformant-FF")
    return out


def effect(eff) -> str:
    groups: dict = {}
    for params, conds, lit in _flatten(eff, (), (), []):
        groups.setdefault((params, conds), []).append(lit)
    items = []
    for (params, conds), lits in groups.items():
        body = lits[0] if len(lits) == 1 else "(and " + " ".join(lits) + ")"
        if conds:
            cond = formula(conds[0]) if len(conds) == 1 else "(and " + " ".join(formula(c) for c in conds) + ")"
            body = f"(when {cond} {body})"
        if params:
            body = f"(forall ({_params(params)}) {body})"
        items.append(body)
    return items[0] if len(items) == 1 else "(and" + "".join("\n      " + i for i in items) + ")"


def write_domain(domain: ast.Domain, vocab=None, extra_predicates: tuple = (), constants: dict | None = None,
                 actions: tuple = ()) -> str:
    """``domain``'s actions in the CFF dialect. ``vocab`` (default: the domain's)
    supplies types and predicates — an MA-COPP instance's merged vocabulary
    declares the robot's too; ``extra_predicates`` are 0-ary names a written
    problem needs (see belief encoding); ``constants`` (name -> type) and
    ``actions`` (PDDL texts) are declared after the domain's own."""
    vocab = vocab or domain.vocab
    lines = [f"(define (domain {domain.name})", "  (:requirements " + " ".join(CFF_REQUIREMENTS) + ")"]
    types = [(t, p) for t, p in vocab.types.items() if t != "object"]
    if types:
        lines.append("  (:types " + " ".join(f"{t} - {p}" for t, p in types) + ")")
    consts = dict(domain.constants, **(constants or {}))
    if consts:
        lines.append("  (:constants " + " ".join(f"{o} - {t}" for o, t in consts.items()) + ")")
    preds = [f"({p.name}{' ' if p.params else ''}{_params(p.params)})" for p in vocab.predicates.values()]
    preds += [f"({name})" for name in extra_predicates]
    lines.append("  (:predicates " + " ".join(preds) + ")")
    for a in domain.actions:
        lines.append(f"  (:action {a.name}")
        lines.append(f"    :parameters ({_params(a.params)})")
        if not (isinstance(a.precondition, ast.And) and not a.precondition.parts):
            lines.append(f"    :precondition {formula(a.precondition)}")
        lines.append(f"    :effect {effect(a.effect)})")
    lines += list(actions)
    lines.append(")")
    return "\n".join(lines) + "\n"


def _lit(atom: str, positive: bool) -> str:
    return atom if positive else f"(not {atom})"


def write_problem(name: str, domain_name: str, objects: dict, known: list, unknown: list,
                  oneofs: list, ors: list, goal) -> str:
    """A conformant problem. ``ors`` are clauses of (atom text, positive) literals;
    ``oneofs`` lists of atom texts; ``goal`` an ast formula or a formula text."""
    lines = [f"(define (problem {name})", f"  (:domain {domain_name})"]
    if objects:
        lines.append("  (:objects " + " ".join(f"{o} - {t}" for o, t in objects.items()) + ")")
    lines.append("  (:init")
    lines += [f"    {a}" for a in known]
    lines += [f"    (unknown {a})" for a in unknown]
    lines += ["    (oneof " + " ".join(g) + ")" for g in oneofs]
    lines += ["    (or " + " ".join(_lit(a, s) for a, s in c) + ")" for c in ors]
    lines.append("  )")
    goal_text = goal if isinstance(goal, str) else formula(goal)
    lines.append(f"  (:goal {goal_text}))")
    return "\n".join(lines) + "\n"
