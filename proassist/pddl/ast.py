"""The parsed (lifted) model: what a domain or problem file says, nothing more.

Terms are plain strings: ``?x`` is a variable, anything else an object or constant.
Every node that an error may point at keeps its source location in ``loc``
(excluded from equality, so two parses of the same text compare equal).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Union

Loc = tuple  # (file, line, col)
NOLOC: Loc = ("<generated>", 0, 0)


def _loc():
    return field(default=NOLOC, compare=False, repr=False)


# ---------------------------------------------------------------- formulas
@dataclass(frozen=True)
class Atom:
    pred: str
    args: tuple = ()
    loc: Loc = _loc()

    def __str__(self) -> str:
        return "(" + " ".join((self.pred,) + tuple(self.args)) + ")"


@dataclass(frozen=True)
class Eq:
    left: str
    right: str
    loc: Loc = _loc()


@dataclass(frozen=True)
class Not:
    arg: "Formula"
    loc: Loc = _loc()


@dataclass(frozen=True)
class And:
    parts: tuple = ()
    loc: Loc = _loc()


@dataclass(frozen=True)
class Or:
    parts: tuple = ()
    loc: Loc = _loc()


@dataclass(frozen=True)
class Param:
    name: str  # "?x"
    types: tuple  # one type, or several for (either ...)
    loc: Loc = _loc()


@dataclass(frozen=True)
class Exists:
    params: tuple  # of Param
    body: "Formula"
    loc: Loc = _loc()


@dataclass(frozen=True)
class Forall:
    params: tuple
    body: "Formula"
    loc: Loc = _loc()


Formula = Union[Atom, Eq, Not, And, Or, Exists, Forall]
TRUE = And(())


# ----------------------------------------------------------------- effects
@dataclass(frozen=True)
class Add:
    atom: Atom


@dataclass(frozen=True)
class Del:
    atom: Atom


@dataclass(frozen=True)
class EAnd:
    parts: tuple = ()


@dataclass(frozen=True)
class When:
    cond: Formula
    effect: "Effect"


@dataclass(frozen=True)
class EForall:
    params: tuple
    effect: "Effect"


@dataclass(frozen=True)
class Unknown:
    """Belief-variant effect: the atom may now be true or false."""

    atom: Atom


@dataclass(frozen=True)
class OneOf:
    """Belief-variant effect: exactly one of the effects happened."""

    parts: tuple


@dataclass(frozen=True)
class FTerm:
    """A numeric function term such as ``(road-length ?a ?b)``."""

    name: str
    args: tuple = ()
    loc: Loc = _loc()


@dataclass(frozen=True)
class Increase:
    """``(increase (total-cost) amount)``; amount is a number or an FTerm."""

    amount: Union[float, FTerm]


Effect = Union[Add, Del, EAnd, When, EForall, Unknown, OneOf, Increase]


# ----------------------------------------------------------------- domains
@dataclass(frozen=True)
class Predicate:
    name: str
    params: tuple  # of Param
    loc: Loc = _loc()


@dataclass(frozen=True)
class Token:
    """An observation token ``(TOKEN ?p ...)`` emitted by a robot action."""

    name: str
    args: tuple
    loc: Loc = _loc()


NO_OBSERVATION = "none"  # value of Action.observation for ':observation none'


@dataclass(frozen=True)
class Action:
    name: str
    params: tuple  # of Param
    precondition: Formula
    effect: Effect
    observation: Union[None, str, Token] = None  # None: fully observable
    observe: Union[None, Formula] = None  # atoms H sees in the true successor
    loc: Loc = _loc()


@dataclass
class Domain:
    name: str
    requirements: tuple
    types: dict  # type -> parent type ("object" is the root)
    constants: dict  # name -> type
    predicates: dict  # name -> Predicate
    functions: dict  # name -> tuple of Param
    actions: list  # the agent's own actions
    belief_variants: dict  # X -> the action X-belief (H's update rule for X)
    file: str = "<string>"
    loc: Loc = _loc()
    vocab: object = field(default=None, compare=False, repr=False)  # its Vocabulary
    diagnostics: object = field(default=None, compare=False, repr=False)  # the warnings of its load

    def action(self, name: str) -> Action | None:
        for a in self.actions:
            if a.name == name:
                return a
        return None


# ---------------------------------------------------------------- problems
@dataclass
class Init:
    """An initial state or belief in conformant syntax.

    Closed world: an atom not in ``unknown`` and not inside a oneof/or keeps the
    value the facts give it (true if listed in ``facts``, else false).
    """

    facts: list = field(default_factory=list)  # atoms known true
    negated: list = field(default_factory=list)  # atoms known false, (not a)
    unknown: list = field(default_factory=list)  # (unknown a)
    oneofs: list = field(default_factory=list)  # tuples of formulas, exactly one holds
    ors: list = field(default_factory=list)  # tuples of formulas, at least one holds
    fvalues: dict = field(default_factory=dict)  # (fname, args) -> number
    loc: Loc = _loc()

    @property
    def is_complete(self) -> bool:
        """True when this names exactly one state (no uncertainty)."""
        return not (self.unknown or self.oneofs or self.ors)


@dataclass
class Problem:
    name: str
    domain_name: str | None  # None: the file has no (:domain NAME)
    objects: dict  # name -> type
    init: Init
    goal: Formula
    human_init: Init | None = None
    robot_goal: Formula | None = None
    metric: tuple | None = None  # ("minimize", FTerm) or None
    file: str = "<string>"
    loc: Loc = _loc()
    vocab: object = field(default=None, compare=False, repr=False)  # domain(s) + objects
    diagnostics: object = field(default=None, compare=False, repr=False)  # the warnings of its load
