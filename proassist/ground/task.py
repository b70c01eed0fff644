"""The ground task: fluents numbered, states as bitsets (Python ints).

A state is an int whose bit i is fluent i. A condition in disjunctive normal
form is a tuple of ``(pos, neg)`` mask pairs: it holds in s when some pair has
``s & pos == pos`` and ``s & neg == 0``. ``TRUE_DNF`` is the empty conjunction.
A condition whose DNF would be too large is a ``Formula`` instead (formula.py);
``holds`` reads either.
Conditional effects read the state before the action; deletes apply before adds.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from .formula import Formula

TRUE_DNF = ((0, 0),)
FALSE_DNF = ()


def holds(cond, s: int) -> bool:
    if cond.__class__ is Formula:
        return cond.holds(s)
    for pos, neg in cond:
        if s & pos == pos and not s & neg:
            return True
    return False


@dataclass(frozen=True, slots=True)
class CondEffect:
    cond_pos: int
    cond_neg: int
    add: int
    delete: int
    cond: Formula | None = None  # if set, the condition (cond_pos and cond_neg are 0)


@dataclass(slots=True)
class GroundAction:
    name: str  # "(load-truck p1 t1 s0)"
    pre: tuple | Formula  # DNF, or a Formula
    effects: tuple  # of CondEffect
    cost: float = 1.0

    def applicable(self, s: int) -> bool:
        return holds(self.pre, s)

    def apply(self, s: int) -> int:
        """Γ(s, a) for a state where the action is applicable."""
        add = dele = 0
        for e in self.effects:
            if s & e.cond_pos == e.cond_pos and not s & e.cond_neg and (e.cond is None or e.cond.holds(s)):
                add |= e.add
                dele |= e.delete
        return (s & ~dele) | add


@dataclass
class Task:
    """One agent's actions over the shared fluents, and a goal.

    ``static_facts`` are the atoms that are true in every state and never change;
    grounding compiles them away, writers put them back.
    """

    fluents: list  # index -> atom text "(at p1 s0)"
    atoms: list  # index -> (pred, args)
    actions: list  # of GroundAction
    goal: tuple | Formula  # DNF, or a Formula
    static_facts: tuple = ()  # atoms (pred, args)
    has_costs: bool = False
    index: dict = field(default_factory=dict)  # (pred, args) -> fluent index

    def __post_init__(self):
        if not self.index:
            self.index = {a: i for i, a in enumerate(self.atoms)}

    def action_named(self, name: str) -> GroundAction | None:
        i = self.action_index.get(name)
        return None if i is None else self.actions[i]

    @property
    def action_index(self) -> dict:
        """name -> index in ``actions``."""
        if not hasattr(self, "_index_of"):
            self._index_of = {a.name: i for i, a in enumerate(self.actions)}
        return self._index_of

    def true_atoms(self, s: int) -> list:
        return [self.fluents[i] for i in iter_bits(s)]


def iter_bits(mask: int):
    while mask:
        low = mask & -mask
        yield low.bit_length() - 1
        mask ^= low


def mask_of(indices) -> int:
    m = 0
    for i in indices:
        m |= 1 << i
    return m


def state_bytes(x: int, n: int) -> bytes:
    """A state or mask as the compiled code reads it: n little-endian bytes."""
    return x.to_bytes(n, "little")


def dnf_bytes(dnf: tuple, n: int) -> list:
    return [(state_bytes(p, n), state_bytes(q, n)) for p, q in dnf]


def actions_bytes(actions: list, n: int) -> list:
    """Ground actions as the compiled code reads them: [(precondition [(pos, neg)],
    effects [(cond_pos, cond_neg, add, delete)])], every mask as bytes."""
    b = state_bytes
    return [(dnf_bytes(a.pre, n), [(b(e.cond_pos, n), b(e.cond_neg, n), b(e.add, n), b(e.delete, n))
                                   for e in a.effects]) for a in actions]
