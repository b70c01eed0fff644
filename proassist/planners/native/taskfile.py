"""The ground task in the native planner's file format, version 1 or 2.

Line based, masks as lower-case hex (bit i = fluent i), documented in
docs/native-planner.md::

    proassist-task 1
    fluents N
    fluent (at p1 s0)                  N lines, index order
    actions M                          in name order (action_order)
    action COST (name arg ...)         then, for each action:
    pre K POS NEG ... (K pairs)        precondition DNF
    effects E
    eff CPOS CNEG ADD DEL              E lines: condition, adds, deletes
    goal K POS NEG ...
    end

Version 2 also allows a condition given as a formula (ground/formula.py): ``pre formula
N NODE...``, ``eff formula ADD DEL N NODE...``, ``goal formula N NODE...``, the N nodes
in postfix order, each ``and POS NEG K`` or ``or POS NEG K`` (its literals, and the K
nodes before it not yet taken as kids). Version 1 is written when no condition is a
formula, so those files stay as they were.
"""

from __future__ import annotations

from ...ground.formula import Formula, has_formulas
from ...ground.task import Task
from ...pddl.costs import cost_error

FORMAT_VERSION = 1
FORMULA_VERSION = 2


def hexmask(m: int) -> str:
    return format(m, "x")


def _dnf(dnf: tuple) -> str:
    return " ".join([str(len(dnf))] + [f"{hexmask(p)} {hexmask(n)}" for p, n in dnf])


def _nodes(f: Formula) -> str:
    nodes = f.nodes()
    return " ".join([str(len(nodes))] + [
        f"{'and' if conj else 'or'} {hexmask(pos)} {hexmask(neg)} {len(kids)}" for conj, pos, neg, kids in nodes])


def _condition(cond) -> str:
    return f"formula {_nodes(cond)}" if cond.__class__ is Formula else _dnf(cond)


def _effect(e) -> str:
    if e.cond is not None:
        return f"eff formula {hexmask(e.add)} {hexmask(e.delete)} {_nodes(e.cond)}"
    return f"eff {hexmask(e.cond_pos)} {hexmask(e.cond_neg)} {hexmask(e.add)} {hexmask(e.delete)}"


def action_order(task: Task) -> list:
    """Indices of the task's actions sorted by name: the file's numbering, so the
    planner's answers (its tie-breaking) do not depend on the grounder's order."""
    return sorted(range(len(task.actions)), key=lambda i: task.actions[i].name)


def task_lines(task: Task):
    yield f"proassist-task {FORMULA_VERSION if has_formulas(task) else FORMAT_VERSION}"
    yield f"fluents {len(task.fluents)}"
    for f in task.fluents:
        yield f"fluent {f}"
    yield f"actions {len(task.actions)}"
    for a in (task.actions[i] for i in action_order(task)):
        problem = cost_error(a.cost)
        if problem:  # the grounder refuses such costs; a task built by hand may not
            raise ValueError(f"{a.name}: {problem}")
        yield f"action {a.cost!r} {a.name}"
        yield f"pre {_condition(a.pre)}"
        yield f"effects {len(a.effects)}"
        for e in a.effects:
            yield _effect(e)
    yield f"goal {_condition(task.goal)}"
    yield "end"


def write_task(task: Task, path: str) -> None:
    with open(path, "w") as fh:
        for line in task_lines(task):
            fh.write(line + "\n")
