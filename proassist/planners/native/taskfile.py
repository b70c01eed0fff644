"""The ground task in the native planner's file format, version 1.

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
"""

from __future__ import annotations

from ...ground.task import Task
from ...pddl.costs import cost_error

FORMAT_VERSION = 1


def hexmask(m: int) -> str:
    return format(m, "x")


def _dnf(dnf: tuple) -> str:
    return " ".join([str(len(dnf))] + [f"{hexmask(p)} {hexmask(n)}" for p, n in dnf])


def action_order(task: Task) -> list:
    """Indices of the task's actions sorted by name: the file's numbering, so the
    planner's answers (its tie-breaking) do not depend on the grounder's order."""
    return sorted(range(len(task.actions)), key=lambda i: task.actions[i].name)


def task_lines(task: Task):
    yield f"proassist-task {FORMAT_VERSION}"
    yield f"fluents {len(task.fluents)}"
    for f in task.fluents:
        yield f"fluent {f}"
    yield f"actions {len(task.actions)}"
    for a in (task.actions[i] for i in action_order(task)):
        problem = cost_error(a.cost)
        if problem:  # the grounder refuses such costs; a task built by hand may not
            raise ValueError(f"{a.name}: {problem}")
        yield f"action {a.cost!r} {a.name}"
        yield f"pre {_dnf(a.pre)}"
        yield f"effects {len(a.effects)}"
        for e in a.effects:
            yield f"eff {hexmask(e.cond_pos)} {hexmask(e.cond_neg)} {hexmask(e.add)} {hexmask(e.delete)}"
    yield f"goal {_dnf(task.goal)}"
    yield "end"


def write_task(task: Task, path: str) -> None:
    with open(path, "w") as fh:
        for line in task_lines(task):
            fh.write(line + "\n")
