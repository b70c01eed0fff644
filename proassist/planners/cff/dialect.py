"""What Conformant-FF is given for a query, and what its plan means for H.

H's domain and the queried belief are written in Conformant-FF's dialect
(pddl/writer.py; the belief exactly, belief/encode.py) with three adaptations
the real binary needs (issue 20, docs/cff-backend.md):

- **Order.** Conformant-FF's search depends on the order of the atoms in the
  init (uts_l-05: 45 steps with oneof members sorted by name, 29 in the file's
  order). Atoms are written in the order of the user's init (``init_order``);
  atoms it does not mention come after, by name.
- **The file's own init.** A query for the initial belief of a problem file is
  written with the file's constraints as they stand (``file_init``) when they are
  in the dialect already: compact, and exactly what the user would give the binary.
- **Disjunctive goals.** Conformant-FF rejects a goal whose DNF has several
  disjuncts ("can't handle disjunctive goals", e.g. ``(exists (?m - medkit)
  (holding ?m))`` with two medkits). Such a goal becomes a fresh 0-ary goal atom
  and one extra action, applicable once, whose conditional effects make the atom
  true in every world where some disjunct holds; objects the disjuncts name are
  declared as the domain's constants. The action is cut from the returned plan
  (``plan``), so neither it nor its cost is H's.
"""

from __future__ import annotations

from dataclasses import dataclass

from ...belief.encode import EncodedBelief, encode_belief, encode_product
from ...ground.task import Task, iter_bits
from ...pddl import ast
from ...pddl.loader import ConformantModel
from ...pddl.walk import formula_atoms
from ...pddl.writer import write_domain, write_problem


def _atoms(f) -> list:
    """The atom texts of an init member: a literal's atom, or — inside anything larger
    (the IPC format allows formulas in a oneof) — its atoms by name."""
    if isinstance(f, ast.Not):
        f = f.arg
    if isinstance(f, ast.Atom):
        return [str(f)]
    return sorted(str(ast.Atom(p, args)) for p, args in formula_atoms(f))


def init_order(init: ast.Init) -> dict:
    """Atom text -> rank: first mention in the oneofs (members in the file's order),
    then the or-clauses, the unknown declarations, the facts. The oneofs come first
    because their members' order is what Conformant-FF's search is sensitive to."""
    seen: list = []
    for group in list(init.oneofs) + list(init.ors):
        for f in group:
            seen += _atoms(f)
    seen += [str(a) for a in init.unknown] + [str(a) for a in init.facts]
    return {a: i for i, a in enumerate(dict.fromkeys(seen))}


def file_init(init: ast.Init) -> EncodedBelief | None:
    """``init`` as Conformant-FF takes it, unchanged, when it is in the dialect already
    (oneof members atoms, or-clauses of literals); else None. Atoms of a oneof or
    clause that are not declared unknown are declared; ``(not a)`` of an atom that
    is certain is the closed world's default and left out; numeric values are
    dropped like the domain's costs."""
    uncertain = [str(a) for a in init.unknown]
    oneofs, ors = [], []
    for group in init.oneofs:
        if not all(isinstance(f, ast.Atom) for f in group):
            return None
        oneofs.append([str(f) for f in group])
    for group in init.ors:
        clause = []
        for f in group:
            atom, positive = (f.arg, False) if isinstance(f, ast.Not) else (f, True)
            if not isinstance(atom, ast.Atom):
                return None
            clause.append((str(atom), positive))
        ors.append(clause)
    grouped = [a for g in oneofs for a in g] + [a for c in ors for a, _ in c]
    unknown = list(dict.fromkeys(uncertain + grouped))
    free = set(unknown)
    if any(str(a) in free for a in list(init.negated) + list(init.facts)):
        return None  # a literal that constrains an uncertain atom: the encoding says it exactly
    return EncodedBelief(known=[str(a) for a in init.facts], unknown=unknown, oneofs=oneofs, ors=ors)


def _fresh(name: str, taken: set) -> str:
    """``name``, or ``name-2``, ``name-3``... : one nothing else is called (Conformant-FF
    upper-cases every name, so case does not distinguish)."""
    k, out = 1, name
    while out.upper() in taken:
        k += 1
        out = f"{name}-{k}"
    return out


@dataclass(frozen=True)
class GoalAction:
    """A disjunctive goal compiled into a goal atom and the one action that sets it."""

    action: str  # the extra action's name
    goal_atom: str  # 0-ary predicate: the new goal
    done_atom: str  # 0-ary predicate: the action was applied (it applies once)
    constants: dict  # objects the disjuncts name -> type, declared in the domain
    text: str  # the action in PDDL

    @property
    def predicates(self) -> tuple:
        return (self.goal_atom, self.done_atom)


def compile_goal(task: Task, domain: ast.Domain, vocab) -> GoalAction | None:
    """The goal action for ``task``'s goal when its DNF has more than one disjunct."""
    if len(task.goal) < 2:
        return None
    preds = {p.upper() for p in vocab.predicates}
    goal_atom = _fresh("pa-goal", preds)
    done_atom = _fresh("pa-goal-done", preds | {goal_atom.upper()})
    action = _fresh("pa-reach-goal", {a.name.upper() for a in domain.actions})
    constants, effects = {}, [f"({done_atom})"]
    for pos, neg in task.goal:
        lits = [task.fluents[i] for i in iter_bits(pos)] + [f"(not {task.fluents[i]})" for i in iter_bits(neg)]
        for i in iter_bits(pos | neg):
            for o in task.atoms[i][1]:
                if o not in domain.constants:
                    constants[o] = vocab.objects[o]
        if not lits:  # a disjunct that always holds
            effects.append(f"({goal_atom})")
        else:
            cond = lits[0] if len(lits) == 1 else "(and " + " ".join(lits) + ")"
            effects.append(f"(when {cond} ({goal_atom}))")
    text = (f"  (:action {action}\n    :parameters ()\n    :precondition (not ({done_atom}))\n"
            "    :effect (and" + "".join("\n      " + e for e in effects) + "))")
    return GoalAction(action, goal_atom, done_atom, constants, text)


@dataclass(frozen=True)
class QuerySize:
    """What Conformant-FF's fixed limits bound (limits.py)."""

    predicates: int  # declared in the domain: H's, the world atoms, the goal action's
    init_items: int  # the problem's :init entries: its parser keeps one per entry on its stack


class QueryWriter:
    """H's domain and problems for ``model`` (H's domain; objects, goal and — as the
    user's order and the file's own init — the problem's init or :human-init) and
    ``task``, its ground task, in Conformant-FF's dialect."""

    def __init__(self, model: ConformantModel, task: Task):
        self.model, self.task = model, task
        problem = model.problem
        self.source = problem.human_init if problem.human_init is not None else problem.init
        self.order = init_order(self.source)
        self.goal = compile_goal(task, model.domain, problem.vocab)

    def belief(self, states) -> EncodedBelief:
        return encode_belief(states, self.task, self.order)

    def product(self, base: int, components: list) -> EncodedBelief:
        return encode_product(base, components, self.task, self.order)

    def file_init(self) -> EncodedBelief | None:
        return file_init(self.source)

    def domain(self, world_predicates=()) -> str:
        extra = tuple(world_predicates) + (self.goal.predicates if self.goal else ())
        return write_domain(self.model.domain, self.model.problem.vocab, extra,
                            constants=self.goal.constants if self.goal else None,
                            actions=(self.goal.text,) if self.goal else ())

    def problem(self, enc: EncodedBelief, name: str | None = None) -> str:
        p, d = self.model.problem, self.model.domain
        hidden = set(d.constants) | set(self.goal.constants if self.goal else ())
        objects = {o: t for o, t in p.vocab.objects.items() if o not in hidden}
        goal = f"({self.goal.goal_atom})" if self.goal else p.goal
        return write_problem(name or p.name, d.name, objects, enc.known, enc.unknown, enc.oneofs, enc.ors, goal)

    def texts(self, enc: EncodedBelief, name: str | None = None) -> tuple:
        """(domain text, problem text) for an encoded belief."""
        return self.domain(enc.world_predicates), self.problem(enc, name)

    def size(self, enc: EncodedBelief) -> QuerySize:
        preds = len(self.model.problem.vocab.predicates) + len(enc.world_predicates)
        preds += len(self.goal.predicates) if self.goal else 0
        return QuerySize(preds, len(enc.known) + len(enc.unknown) + len(enc.oneofs) + len(enc.ors))

    def plan(self, plan: tuple) -> tuple:
        """H's plan from Conformant-FF's (ground names): the steps before the goal
        action, after which the goal held in every world."""
        if self.goal is None:
            return plan
        step = f"({self.goal.action})"
        return plan[:plan.index(step)] if step in plan else plan
