"""Names a file may use: types, objects, predicates, functions — and their checks.

A domain defines a vocabulary; an MA-COPP instance merges the robot's and the
human's (they must agree on every shared predicate), then adds the problem's objects.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from .errors import PDDLError

ROOT_TYPE = "object"


@dataclass
class Vocabulary:
    types: dict = field(default_factory=lambda: {ROOT_TYPE: None})  # type -> parent
    objects: dict = field(default_factory=dict)  # name -> type
    predicates: dict = field(default_factory=dict)  # name -> Predicate
    functions: dict = field(default_factory=dict)  # name -> params
    where: dict = field(default_factory=dict)  # ("type"|"object", name) -> loc

    def copy(self) -> "Vocabulary":
        return Vocabulary(
            dict(self.types), dict(self.objects), dict(self.predicates), dict(self.functions), dict(self.where)
        )

    # --------------------------------------------------------------- types
    def is_subtype(self, t: str, sup: str) -> bool:
        for _ in range(len(self.types) + 1):
            if t is None:
                return False
            if t == sup:
                return True
            t = self.types.get(t)
        return False

    def compatible(self, have: tuple, want: tuple) -> bool:
        """Could some object have one of the types ``have`` and one of ``want``?"""
        return any(self.is_subtype(h, w) or self.is_subtype(w, h) for h in have for w in want)

    def fits(self, obj_type: str, want: tuple) -> bool:
        return any(self.is_subtype(obj_type, w) for w in want)

    def objects_of(self, types: tuple) -> list:
        """All objects of (a subtype of) one of ``types``, in declaration order."""
        return [o for o, t in self.objects.items() if self.fits(t, types)]

    # ------------------------------------------------------------- merging
    def merge(self, other: "Vocabulary") -> "Vocabulary":
        """Union of two vocabularies; shared names must mean the same in both."""
        out = self.copy()
        for t, parent in other.types.items():
            mine = out.types.get(t)
            if t in out.types and None not in (mine, parent) and mine != parent:
                raise _located(
                    other.where.get(("type", t)),
                    f"type '{t}' has parent '{parent}' here but '{mine}' in the other domain",
                )
            if mine is None:
                out.types[t] = parent
        for o, t in other.objects.items():
            if o in out.objects and out.objects[o] != t:
                raise _located(
                    other.where.get(("object", o)),
                    f"constant '{o}' is of type '{t}' here but '{out.objects[o]}' in the other domain",
                )
            out.objects[o] = t
        for name, pred in other.predicates.items():
            mine = out.predicates.get(name)
            if mine is None:
                out.predicates[name] = pred
            elif tuple(p.types for p in mine.params) != tuple(p.types for p in pred.params):
                raise _located(
                    pred.loc,
                    f"predicate '{name}' is declared as {signature(pred)} here but as "
                    f"{signature(mine)} at {mine.loc[0]}:{mine.loc[1]}:{mine.loc[2]}; "
                    "both domains must declare shared predicates alike",
                )
        for name, params in other.functions.items():
            out.functions.setdefault(name, params)
        for key, loc in other.where.items():
            out.where.setdefault(key, loc)
        return out


def _located(loc, message: str) -> PDDLError:
    file, line, col = loc or ("<domain>", 0, 0)
    return PDDLError(message, file, line, col)


def signature(pred) -> str:
    parts = [pred.name]
    for p in pred.params:
        t = p.types[0] if len(p.types) == 1 else "(either " + " ".join(p.types) + ")"
        parts.append(f"{p.name} - {t}")
    return "(" + " ".join(parts) + ")"
