"""H's nondeterministic effects: the ground effect trees of belief variants
(docs/format.md, rule 1), ``unknown`` and ``oneof`` besides ordinary effects.

``outcomes(s)`` is every (add, delete) pair the tree may produce in state s;
conditions read s, as for deterministic effects (task.py).
"""

from __future__ import annotations

from dataclasses import dataclass

from .task import holds


@dataclass(frozen=True, slots=True)
class Sets:
    """Ordinary effects: these bits added, those deleted."""

    add: int
    delete: int

    def outcomes(self, s: int) -> list:
        return [(self.add, self.delete)]


NOTHING = Sets(0, 0)


@dataclass(frozen=True, slots=True)
class Unknown:
    """(unknown a): a may now be true or false."""

    mask: int

    def outcomes(self, s: int) -> list:
        return [(self.mask, 0), (0, self.mask)]


@dataclass(frozen=True, slots=True)
class When:
    cond: object  # a condition: DNF or Formula
    effect: object

    def outcomes(self, s: int) -> list:
        return self.effect.outcomes(s) if holds(self.cond, s) else [(0, 0)]


@dataclass(frozen=True, slots=True)
class OneOf:
    """Exactly one of the parts happened."""

    parts: tuple

    def outcomes(self, s: int) -> list:
        return [o for part in self.parts for o in part.outcomes(s)]


@dataclass(frozen=True, slots=True)
class All:
    """Every part happened: each combination of their outcomes."""

    parts: tuple

    def outcomes(self, s: int) -> list:
        acc = [(0, 0)]
        for part in self.parts:
            outs = part.outcomes(s)  # once per part, not once per combination so far
            if len(outs) == 1:  # most parts: a when whose condition fails, or a plain effect
                (a2, d2), = outs
                if a2 or d2:
                    acc = [(a1 | a2, d1 | d2) for a1, d1 in acc]
            else:
                acc = [(a1 | a2, d1 | d2) for a1, d1 in acc for a2, d2 in outs]
        return list(dict.fromkeys(acc))


def all_of(parts: list):
    """The conjunction of ground effect trees, with the ordinary parts folded into one."""
    add = dele = 0
    rest = []
    for p in parts:
        if isinstance(p, Sets):
            add |= p.add
            dele |= p.delete
        elif isinstance(p, All):
            rest.extend(p.parts)
        else:
            rest.append(p)
    if not rest:
        return Sets(add, dele)
    if add or dele:
        rest.insert(0, Sets(add, dele))
    return rest[0] if len(rest) == 1 else All(tuple(rest))
