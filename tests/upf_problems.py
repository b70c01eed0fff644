"""Conformant problems built with unified-planning's Python API, and UPF-only checks of
plans: each initial state of a belief enumerated here from the constraints (no proassist
code), and UPF's own sequential simulator run from it."""

from __future__ import annotations

import itertools
from fractions import Fraction

from unified_planning.model import ContingentProblem, Problem
from unified_planning.model.fluent import get_all_fluent_exp
from unified_planning.model.metrics import MinimizeActionCosts, MinimizeSequentialPlanLength
from unified_planning.shortcuts import (
    BoolType,
    Equals,
    Exists,
    Fluent,
    Forall,
    Iff,
    Implies,
    InstantaneousAction,
    Not,
    Object,
    SequentialSimulator,
    UserType,
    Variable,
)


def bomb(packages: int = 2, constraint: str = "oneof", clogged_unknown: bool = False, flush: bool = True,
         defuse: bool = False, metric=None) -> ContingentProblem:
    """Bomb in the toilet, one toilet: dunking a package disarms it and clogs the toilet;
    ``defuse`` (optional) disarms a package without the toilet. ``constraint``: which
    packages may be armed — "oneof" (exactly one) or "or" (at least one). ``metric``:
    None, "length" or {action name: cost}."""
    package, toilet = UserType("Package"), UserType("Toilet")
    armed = Fluent("armed", BoolType(), p=package)
    clogged = Fluent("clogged", BoolType(), t=toilet)
    dunk = InstantaneousAction("dunk", p=package, t=toilet)
    p, t = dunk.parameters
    dunk.add_precondition(Not(clogged(t)))
    dunk.add_effect(armed(p), False)
    dunk.add_effect(clogged(t), True)
    actions = [dunk]
    if flush:
        a = InstantaneousAction("flush", t=toilet)
        a.add_effect(clogged(a.parameter("t")), False)
        actions.append(a)
    if defuse:
        a = InstantaneousAction("defuse", p=package)
        a.add_effect(armed(a.parameter("p")), False)
        actions.append(a)
    pb = ContingentProblem(f"bomb-{packages}")
    pb.add_fluent(armed, default_initial_value=False)
    pb.add_fluent(clogged, default_initial_value=False)
    pb.add_actions(actions)
    pkgs = [Object(f"p{i}", package) for i in range(1, packages + 1)]
    t1 = Object("t1", toilet)
    pb.add_objects(pkgs + [t1])
    add = pb.add_oneof_initial_constraint if constraint == "oneof" else pb.add_or_initial_constraint
    add([armed(o) for o in pkgs])
    if clogged_unknown:
        pb.add_unknown_initial_constraint(clogged(t1))
    v = Variable("v", package)
    pb.add_goal(Forall(Not(armed(v)), v))
    if metric == "length":
        pb.add_quality_metric(MinimizeSequentialPlanLength())
    elif metric is not None:
        pb.add_quality_metric(MinimizeActionCosts({pb.action(n): c for n, c in metric.items()}))
    return pb


def logistics() -> ContingentProblem:
    """One truck at l1; the package is at l2 or at l3 (oneof) and must reach l1. Loading
    and unloading are conditional (they act on the package only where it is)."""
    location, locatable = UserType("Location"), UserType("Locatable")
    truck, package = UserType("Truck", locatable), UserType("Package", locatable)
    at = Fluent("at", BoolType(), x=locatable, l=location)
    inside = Fluent("in", BoolType(), p=package, t=truck)
    drive = InstantaneousAction("drive", t=truck, src=location, dst=location)
    t, src, dst = drive.parameters
    drive.add_precondition(at(t, src))
    drive.add_precondition(Not(Equals(src, dst)))
    drive.add_effect(at(t, src), False)
    drive.add_effect(at(t, dst), True)
    load = InstantaneousAction("load", p=package, t=truck, l=location)
    p, t, loc = load.parameters
    load.add_precondition(at(t, loc))
    load.add_effect(inside(p, t), True, condition=at(p, loc))
    load.add_effect(at(p, loc), False, condition=at(p, loc))
    unload = InstantaneousAction("unload", p=package, t=truck, l=location)
    p, t, loc = unload.parameters
    unload.add_precondition(at(t, loc))
    unload.add_effect(at(p, loc), True, condition=inside(p, t))
    unload.add_effect(inside(p, t), False, condition=inside(p, t))
    pb = ContingentProblem("logistics")
    pb.add_fluent(at, default_initial_value=False)
    pb.add_fluent(inside, default_initial_value=False)
    pb.add_actions([drive, load, unload])
    l1, l2, l3 = (Object(f"l{i}", location) for i in (1, 2, 3))
    t1, pkg = Object("t1", truck), Object("pkg", package)
    pb.add_objects([l1, l2, l3, t1, pkg])
    pb.set_initial_value(at(t1, l1), True)
    pb.add_oneof_initial_constraint([at(pkg, l2), at(pkg, l3)])
    pb.add_goal(at(pkg, l1))
    return pb


def lamps(all_off: bool = False) -> ContingentProblem:
    """Two lamps, each on or off (unknown); ``copy`` sets seen(l) to on(l), ``finish`` needs
    "if some lamp is on, something was seen"; the goal: done, and seen(l) iff on(l) for
    every lamp. ``all_off`` (optional) switches every lamp off."""
    lamp = UserType("Lamp")
    on, seen, done = Fluent("on", BoolType(), l=lamp), Fluent("seen", BoolType(), l=lamp), Fluent("done")
    copy = InstantaneousAction("copy", l=lamp)
    copy.add_effect(seen(copy.parameter("l")), on(copy.parameter("l")))
    v, w = Variable("v", lamp), Variable("w", lamp)
    finish = InstantaneousAction("finish")
    finish.add_precondition(Implies(Not(Forall(Not(on(v)), v)), Exists(seen(w), w)))
    finish.add_effect(done, True)
    actions = [copy, finish]
    if all_off:
        off = InstantaneousAction("all_off")
        off.add_effect(on(v), False, forall=[v])
        actions.append(off)
    pb = ContingentProblem("lamps")
    pb.add_fluent(on)
    pb.add_fluent(seen, default_initial_value=False)
    pb.add_fluent(done, default_initial_value=False)
    pb.add_actions(actions)
    l1, l2 = Object("l1", lamp), Object("l2", lamp)
    pb.add_objects([l1, l2])
    for o in (l1, l2):
        pb.add_unknown_initial_constraint(on(o))
    pb.add_goal(done)
    pb.add_goal(Forall(Iff(seen(v), on(v)), v))
    return pb


# ------------------------------------------------------------------ UPF-only checks
def _fluents_in(e) -> set:
    return {e} if e.is_fluent_exp() else set().union(*(_fluents_in(a) for a in e.args))


def _holds(e, values: dict) -> bool:
    if e.is_fluent_exp():
        return values[e]
    if e.is_not():
        return not _holds(e.arg(0), values)
    raise ValueError(f"not a literal: {e}")  # the test problems' constraints are over literals


def initial_states(pb) -> list:
    """Every initial state of ``pb``'s belief as {ground fluent: bool}: hidden fluents (those
    its constraints mention) take every combination their oneof/or constraints allow."""
    oneofs, ors = list(getattr(pb, "oneof_constraints", ())), list(getattr(pb, "or_constraints", ()))
    hidden = sorted(set().union(set(), *(_fluents_in(e) for c in oneofs + ors for e in c)), key=str)
    base = {fe: pb.initial_value(fe).bool_constant_value()
            for f in pb.fluents for fe in get_all_fluent_exp(pb, f) if fe not in hidden}
    out = []
    for values in itertools.product((False, True), repeat=len(hidden)):
        s = dict(zip(hidden, values))
        if all(sum(_holds(e, s) for e in c) == 1 for c in oneofs) and all(any(_holds(e, s) for e in c) for c in ors):
            out.append({**base, **s})
    return out


def skeleton(pb, cls=Problem, name: str = "") -> Problem:
    """A ``cls`` problem with ``pb``'s fluents (without their defaults), objects, actions and
    goals, and no initial values."""
    out = cls(name or f"{pb.name}-world", pb.environment)
    for f in pb.fluents:
        out.add_fluent(f)
    out.add_objects(pb.all_objects)
    out.add_actions(pb.actions)
    for g in pb.goals:
        out.add_goal(g)
    return out


def world(pb, state: dict) -> Problem:
    """The classical problem of ``pb`` from one initial state."""
    out = skeleton(pb)
    for fe, v in state.items():
        out.set_initial_value(fe, v)
    return out


def reaches_goal(pb, state: dict, actions) -> bool:
    """UPF's simulator: is every action applicable in turn from ``state``, and the goal reached?"""
    with SequentialSimulator(problem=world(pb, state), name="sequential_simulator") as sim:
        s = sim.get_initial_state()
        for ai in actions:
            if not sim.is_applicable(s, ai):
                return False
            s = sim.apply(s, ai)
        return sim.is_goal(s)


def conformant(pb, actions) -> bool:
    """A plan for every initial state of the belief (UPF's simulator on each)."""
    states = initial_states(pb)
    assert states, "an empty belief makes every plan conformant: a broken test problem"
    return all(reaches_goal(pb, s, actions) for s in states)


def plan_cost(pb, actions) -> Fraction:
    """The plan's value for ``pb``'s metric: the sum of action costs, or its length."""
    metrics = list(pb.quality_metrics)
    if metrics and isinstance(metrics[0], MinimizeActionCosts):
        return sum((Fraction(metrics[0].get_action_cost(ai.action).constant_value()) for ai in actions), Fraction(0))
    return Fraction(len(actions))
