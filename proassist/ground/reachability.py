"""Relaxed reachability: which atoms can ever be true, which action bindings can fire.

Semi-naive evaluation: each newly reached atom seeds a join over the positive
atoms of the top-level precondition conjunction of every schema that mentions its
predicate; the rest of the precondition is checked relaxed (negative fluent
literals assumed satisfiable, static atoms and equality decided exactly).
Conditions that are not monotone in the join (disjunctions, quantifiers,
effect conditions) are parked and re-checked whenever the frontier empties.
"""

from __future__ import annotations

import itertools
from collections import defaultdict, deque

from ..pddl import ast
from ..pddl.walk import variables


class Schema:
    """One lifted action prepared for the join."""

    def __init__(self, key, action: ast.Action, extra_effects: tuple):
        self.key = key
        self.action = action
        self.params = action.params
        self.names = tuple(p.name for p in action.params)
        self.effects = (action.effect,) + extra_effects  # belief-variant effects also add atoms
        # a variant that ignores some parameters fires once per binding of the others
        # (what it cannot make true then is parked with that binding and retried)
        self.extra = [(eff, tuple(n for n in self.names if n in variables(eff))) for eff in extra_effects]
        self.extra_fired = set()
        mandatory, pure = [], True
        for lit in _top_conjuncts(action.precondition):
            if isinstance(lit, ast.Atom):
                mandatory.append(lit)
            elif isinstance(lit, ast.Not) and isinstance(lit.arg, ast.Atom):
                pass  # relaxed: always satisfiable for fluents; decided exactly for statics
            elif isinstance(lit, (ast.Eq,)) or (isinstance(lit, ast.Not) and isinstance(lit.arg, ast.Eq)):
                pass
            else:
                pure = False
        self.mandatory = mandatory
        self.pure = pure  # failing the filter is then final
        self.fluent_preds = None  # set by the grounder once static predicates are known


def _top_conjuncts(f):
    if isinstance(f, ast.And):
        for p in f.parts:
            yield from _top_conjuncts(p)
    else:
        yield f


class Reachability:
    def __init__(self, vocab, schemas: list, static: dict, initial_atoms: set):
        self.vocab = vocab
        self.static = static
        self.schemas = schemas
        self.reach = defaultdict(set)  # pred -> set of arg tuples
        self.by_arg = defaultdict(list)  # (pred, position, object) -> list of arg tuples
        self.bindings = {s.key: {} for s in schemas}  # key -> {args tuple: None}, insertion-ordered
        self.queue = deque()
        self.parked_bindings = []  # (schema, args) whose relaxed precondition failed
        self.parked_effects = []  # (binding dict, effect) whose condition failed
        self.allowed = {}
        for s in schemas:
            for p in s.params:
                if p.types not in self.allowed:
                    self.allowed[p.types] = set(vocab.objects_of(p.types))
        self.triggers = defaultdict(list)  # pred -> [(schema, position in mandatory)]
        for s in schemas:
            for k, a in enumerate(s.mandatory):
                if a.pred not in static:
                    self.triggers[a.pred].append((s, k))
        for pred, tuples in static.items():
            for args in tuples:
                for i, o in enumerate(args):
                    self.by_arg[(pred, i, o)].append(args)
        for atom in sorted(initial_atoms):
            self._add(atom)

    # ---------------------------------------------------------------- atoms
    def _add(self, atom) -> None:
        pred, args = atom
        if pred in self.static or args in self.reach[pred]:
            return
        self.reach[pred].add(args)
        for i, o in enumerate(args):
            self.by_arg[(pred, i, o)].append(args)
        self.queue.append(atom)

    def _tuples(self, pred: str) -> set:
        return self.static[pred] if pred in self.static else self.reach[pred]

    # ----------------------------------------------------------------- main
    def run(self) -> None:
        for s in self.schemas:
            if not s.fluent_preds:
                self._join(s, s.mandatory, {})
        while True:
            while self.queue:
                pred, args = self.queue.popleft()
                for s, k in self.triggers.get(pred, ()):
                    b = _unify(s.mandatory[k], args, {})
                    if b is not None:
                        self._join(s, s.mandatory[:k] + s.mandatory[k + 1 :], b)
            if not self._retry_parked():
                return

    def _retry_parked(self) -> bool:
        before = len(self.queue)
        bindings, self.parked_bindings = self.parked_bindings, []
        for s, args in bindings:
            self._consider(s, args)
        effects, self.parked_effects = self.parked_effects, []
        for b, eff in effects:
            self._fire(eff, b)
        return len(self.queue) > before

    def _join(self, s: Schema, atoms: list, binding: dict) -> None:
        if not atoms:
            self._complete(s, binding)
            return
        # most-bound atom first keeps the candidate lists short
        best, best_score = 0, -1
        for i, a in enumerate(atoms):
            score = sum(1 for t in a.args if not t.startswith("?") or t in binding)
            if score > best_score:
                best, best_score = i, score
        atom = atoms[best]
        rest = atoms[:best] + atoms[best + 1 :]
        cands = None
        for i, t in enumerate(atom.args):
            o = binding.get(t) if t.startswith("?") else t
            if o is None:
                continue
            lst = self.by_arg.get((atom.pred, i, o), ())
            if cands is None or len(lst) < len(cands):
                cands = lst
        if cands is None:
            cands = self._tuples(atom.pred)
        for args in list(cands):
            b = _unify(atom, args, binding)
            if b is not None:
                self._join(s, rest, b)

    def _complete(self, s: Schema, binding: dict) -> None:
        free = [p for p in s.params if p.name not in binding]
        for p in s.params:
            if p.name in binding and binding[p.name] not in self.allowed[p.types]:
                return
        choices = [sorted(self.allowed[p.types]) for p in free]
        for combo in itertools.product(*choices):
            b = dict(binding)
            b.update(zip((p.name for p in free), combo))
            self._consider(s, tuple(b[n] for n in s.names))

    def _consider(self, s: Schema, args: tuple) -> None:
        found = self.bindings[s.key]
        if args in found:
            return
        b = dict(zip(s.names, args))
        if not self.relaxed(s.action.precondition, b, True):
            if not s.pure:
                self.parked_bindings.append((s, args))
            return
        found[args] = None
        self._fire(s.action.effect, b)
        for i, (eff, read) in enumerate(s.extra):
            key = (i,) + tuple(b[n] for n in read)
            if key not in s.extra_fired:
                s.extra_fired.add(key)
                self._fire(eff, b)

    def _fire(self, eff, b: dict) -> None:
        if isinstance(eff, (ast.Add, ast.Unknown)):
            self._add((eff.atom.pred, tuple(b.get(a, a) for a in eff.atom.args)))
        elif isinstance(eff, (ast.EAnd, ast.OneOf)):
            for e in eff.parts:
                self._fire(e, b)
        elif isinstance(eff, ast.When):
            if self.relaxed(eff.cond, b, True):
                self._fire(eff.effect, b)
            else:
                self.parked_effects.append((b, eff))
        elif isinstance(eff, ast.EForall):
            names = [p.name for p in eff.params]
            for combo in itertools.product(*(sorted(self.allowed_for(p.types)) for p in eff.params)):
                bb = dict(b)
                bb.update(zip(names, combo))
                self._fire(eff.effect, bb)

    def allowed_for(self, types: tuple) -> set:
        if types not in self.allowed:
            self.allowed[types] = set(self.vocab.objects_of(types))
        return self.allowed[types]

    # -------------------------------------------------- relaxed evaluation
    def relaxed(self, f, b: dict, positive: bool) -> bool:
        if isinstance(f, ast.Atom):
            args = tuple(b.get(a, a) for a in f.args)
            if f.pred in self.static:
                return (args in self.static[f.pred]) == positive
            return args in self.reach[f.pred] if positive else True
        if isinstance(f, ast.Eq):
            return (b.get(f.left, f.left) == b.get(f.right, f.right)) == positive
        if isinstance(f, ast.Not):
            return self.relaxed(f.arg, b, not positive)
        if isinstance(f, (ast.And, ast.Or)):
            conj = isinstance(f, ast.And) == positive
            test = all if conj else any
            return test(self.relaxed(p, b, positive) for p in f.parts)
        if isinstance(f, (ast.Exists, ast.Forall)):
            conj = isinstance(f, ast.Forall) == positive
            test = all if conj else any
            names = [p.name for p in f.params]

            def sub():
                for combo in itertools.product(*(sorted(self.allowed_for(p.types)) for p in f.params)):
                    bb = dict(b)
                    bb.update(zip(names, combo))
                    yield self.relaxed(f.body, bb, positive)

            return test(sub())
        raise TypeError(f"not a formula: {f!r}")


def _unify(atom: ast.Atom, args: tuple, binding: dict):
    b = binding
    copied = False
    for t, o in zip(atom.args, args):
        if t.startswith("?"):
            cur = b.get(t)
            if cur is None:
                if not copied:
                    b = dict(b)
                    copied = True
                b[t] = o
            elif cur != o:
                return None
        elif t != o:
            return None
    return b
