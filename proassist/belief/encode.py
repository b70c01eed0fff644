"""A belief (explicit set of states) -> conformant init constraints, exactly.

Fluents with one value across the belief become facts (or are left out: closed
world); the others are unknown. The unknown fluents split into components the
belief is a product of; each component is written as plain unknowns (all
combinations occur), a oneof (exactly-one-true), blocking clauses (few
combinations missing), or — in general — one fresh 0-ary "world" atom per
combination under a oneof, with clauses tying each world to its values. Reading
the result back gives exactly the same states (tests check it).

The order of what is written is stable: atoms are listed by ``order`` (a rank per
atom text, e.g. the user's init's order: planners/cff/dialect.py), unranked atoms
after the ranked ones by fluent index (the sorted ground atoms); components by
their first atom; world atoms by their states' bit patterns.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ..ground.task import Task, iter_bits
from ..pddl import ast
from ..pddl.writer import write_domain, write_problem
from .update import known

BLOCKING_LIMIT = 64  # at most this many missing combinations are written as clauses
WORLD_PREFIX = "pa-world"


@dataclass
class EncodedBelief:
    known: list  # atom texts true in every state (static facts included)
    unknown: list  # atom texts declared unknown
    oneofs: list = field(default_factory=list)  # lists of atom texts
    ors: list = field(default_factory=list)  # clauses: lists of (atom text, positive)
    world_predicates: list = field(default_factory=list)  # fresh 0-ary predicate names


def encode_belief(states, task: Task, order: dict | None = None) -> EncodedBelief:
    states = list(states)
    if not states:
        raise ValueError("cannot encode an empty belief")
    return encode_product(0, [states], task, order)


def encode_product(base: int, components: list, task: Task, order: dict | None = None) -> EncodedBelief:
    """The belief of every ``base | c1 | ... | cn`` with ci one of ``components[i]``
    (InitialBelief's form; the components' fluents are disjoint and off in base),
    written without listing it: each component is encoded on its own. ``order``:
    atom text -> rank, the order atoms are written in (module doc)."""
    n = len(task.fluents)
    everything = (1 << n) - 1
    always, unknown_by_comp = base, []
    for choices in components:
        t, f = known(choices, n)
        always |= t
        unknown_by_comp.append((choices, everything & ~(t | f)))
    rank = order or {}
    unranked = len(rank)

    def key(i: int):
        return (rank.get(task.fluents[i], unranked), i)

    static = ["(" + " ".join((p,) + args) + ")" for p, args in task.static_facts]
    static.sort(key=lambda a: rank.get(a, unranked))  # stable: unranked ones keep their order
    enc = EncodedBelief(known=static + [task.fluents[i] for i in sorted(iter_bits(always), key=key)], unknown=[])
    parts = [(choices, sorted(comp, key=key)) for choices, unknown_mask in unknown_by_comp if unknown_mask
             for comp in _components(choices, list(iter_bits(unknown_mask)))]
    parts.sort(key=lambda part: key(part[1][0]))
    for k, (choices, comp) in enumerate(parts):
        _encode_component(enc, task, choices, comp, k)
    return enc


def _project(states, mask: int) -> set:
    return {s & mask for s in states}


def _components(states, var: list) -> list:
    """Finest split of the unknown fluents such that the belief is their product."""
    parent = {v: v for v in var}

    def find(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    singles = {v: len(_project(states, 1 << v)) for v in var}
    for i, a in enumerate(var):
        for b in var[i + 1:]:
            if len(_project(states, (1 << a) | (1 << b))) < singles[a] * singles[b]:
                parent[find(a)] = find(b)
    groups: dict = {}
    for v in var:
        groups.setdefault(find(v), []).append(v)
    comps = list(groups.values())
    product = 1
    for c in comps:
        product *= len(_project(states, _mask(c)))
    if product != len(set(_project(states, _mask(var)))):
        comps = [var]  # pairwise independence was not enough: one component
    return comps


def _mask(bits) -> int:
    m = 0
    for b in bits:
        m |= 1 << b
    return m


def _encode_component(enc: EncodedBelief, task: Task, states, comp: list, k: int) -> None:
    m = _mask(comp)
    combos = sorted(_project(states, m))
    names = [task.fluents[i] for i in comp]
    enc.unknown.extend(names)
    total = 1 << len(comp)
    if len(combos) == total:
        return
    if all(bin(c).count("1") == 1 for c in combos) and len(combos) == len(comp):
        enc.oneofs.append(names)
        return
    if len(comp) <= 16 and total - len(combos) <= BLOCKING_LIMIT:
        present = set(combos)
        for c in range(total):
            assignment = _spread(c, comp)
            if assignment not in present:  # forbid this combination
                enc.ors.append([(task.fluents[i], not (assignment >> i & 1)) for i in comp])
        return
    worlds = [f"{WORLD_PREFIX}{k}-{j}" for j in range(len(combos))]
    enc.world_predicates.extend(worlds)
    enc.unknown.extend(f"({w})" for w in worlds)
    enc.oneofs.append([f"({w})" for w in worlds])
    for w, c in zip(worlds, combos):
        for i in comp:
            enc.ors.append([(f"({w})", False), (task.fluents[i], bool(c >> i & 1))])


def _spread(c: int, comp: list) -> int:
    """The j-th bit of c placed at fluent comp[j]."""
    out = 0
    for j, i in enumerate(comp):
        if c >> j & 1:
            out |= 1 << i
    return out


def write_conformant(domain: ast.Domain, problem: ast.Problem, task: Task, states, name: str = None) -> tuple:
    """(domain text, problem text) of H's conformant problem from ``states``,
    in Conformant-FF's dialect; ``problem`` supplies objects and H's goal."""
    return write_encoded(domain, problem, encode_belief(states, task), name)


def write_encoded(domain: ast.Domain, problem: ast.Problem, enc: EncodedBelief, name: str = None) -> tuple:
    """(domain text, problem text) for an already encoded belief."""
    vocab = problem.vocab
    objects = {o: t for o, t in vocab.objects.items() if o not in domain.constants}
    dom = write_domain(domain, vocab, tuple(enc.world_predicates))
    prob = write_problem(name or problem.name, domain.name, objects, enc.known, enc.unknown,
                         enc.oneofs, enc.ors, problem.goal)
    return dom, prob
