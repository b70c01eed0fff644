"""Checks on text written for Conformant-FF: the dialect (issue 6, measured on the
original planner), read back with our own parser — on the s-expressions, so a
parser that normalises (flattens a nested when, say) cannot hide a violation."""

from __future__ import annotations

from helpers import state_atoms

from proassist.belief.encode import WORLD_PREFIX
from proassist.belief.initial import InitialBelief
from proassist.ground.conformant import ground_conformant
from proassist.ground.task import mask_of
from proassist.pddl import parse_domain, parse_problem
from proassist.pddl.loader import ConformantModel
from proassist.pddl.sexpr import SList, parse_sexprs

CFF_REQUIREMENTS = {":strips", ":negation", ":equality", ":typing", ":conditional-effects",
                    ":disjunctive-preconditions", ":existential-preconditions", ":universal-preconditions",
                    ":quantified-preconditions", ":adl"}


def _section(tree, key):
    for sec in tree[0][2:]:
        if isinstance(sec, SList) and sec and sec[0] == key:
            return sec
    return None


def _whens_nested(node, inside: bool = False) -> bool:
    if not isinstance(node, SList) or not node:
        return False
    if node[0] == "when":
        return inside or any(_whens_nested(x, True) for x in node[2:])
    return any(_whens_nested(x, inside) for x in node)


def _is_atom(node) -> bool:
    return isinstance(node, SList) and node and node[0] not in ("and", "or", "not", "oneof", "unknown", "when")


def dialect_violations(domain_text: str, problem_text: str) -> list:
    """What in the two texts Conformant-FF would not read (empty: nothing)."""
    bad = []
    dtree, ptree = parse_sexprs(domain_text), parse_sexprs(problem_text)
    reqs = _section(dtree, ":requirements")
    if reqs is None or not set(reqs[1:]) <= CFF_REQUIREMENTS:
        bad.append(f"requirements {reqs}")
    if _section(dtree, ":functions") is not None or "increase" in domain_text or ":action-costs" in domain_text:
        bad.append("action costs")
    for sec in dtree[0][2:]:
        if isinstance(sec, SList) and sec and sec[0] == ":action" and _whens_nested(sec):
            bad.append(f"nested when in {sec[1]}")
    if _section(ptree, ":domain")[1] != dtree[0][1][1]:
        bad.append(f":domain {_section(ptree, ':domain')[1]} is not {dtree[0][1][1]}")
    unknown, grouped = set(), set()
    for item in _section(ptree, ":init")[1:]:
        if not isinstance(item, SList) or item[0] in ("and", "not"):
            bad.append(f"init item {item!r} is not flat")
        elif item[0] == "unknown":
            unknown.add(repr(item[1]))
        elif item[0] == "oneof":
            bad += [f"oneof member {m!r} is not an atom" for m in item[1:] if not _is_atom(m)]
            grouped |= {repr(m) for m in item[1:]}
        elif item[0] == "or":
            for m in item[1:]:
                atom = m[1] if isinstance(m, SList) and m and m[0] == "not" else m
                if not _is_atom(atom):
                    bad.append(f"or member {m!r} is not a literal")
                grouped.add(repr(atom))
        elif not _is_atom(item):
            bad.append(f"init item {item!r}")
    bad += [f"{a} is in a oneof/or but not declared unknown" for a in sorted(grouped - unknown)]
    return bad


def read_back(domain_text: str, problem_text: str):
    """(problem, ground task, InitialBelief) of written text, through our own parser and grounder."""
    d = parse_domain(domain_text, "written-domain.pddl")
    p = parse_problem(problem_text, d.vocab, "written-problem.pddl")
    ct = ground_conformant(ConformantModel(d, p))
    return p, ct.task, InitialBelief(ct.init, 10**7)


def atoms_of(task, state: int) -> frozenset:
    """The state's true atoms, static facts included, the writer's world atoms left out."""
    return frozenset(a for a in state_atoms(task, state) if not a[0].startswith(WORLD_PREFIX))


class ComponentAtoms:
    """A B0 as InitialBelief holds it, in atoms: the always-true atoms (static facts
    included) and, for each component, its choices as atom sets."""

    def __init__(self, task, init: InitialBelief):
        statics = set(task.static_facts)
        self.base = atoms_of(task, init.init.fixed & ~mask_of(init.init.free))
        self.components = [[atoms_of(task, c) - statics for c in comp] for comp in init.components]
        self.spans = [frozenset().union(*comp) for comp in self.components]

    def projection(self, atoms: frozenset) -> set:
        """The belief restricted to ``atoms``, never listed."""
        acc = {self.base & atoms}
        for comp, span in zip(self.components, self.spans):
            if span & atoms:
                parts = {c & atoms for c in comp}
                acc = {a | b for a in acc for b in parts}
        return acc
