"""Is a plan conformant for a belief? The ground semantics of ground/task.py,
applied to the whole belief at once (states that merge are simulated once).

Used on answers from backends proassist does not control (Conformant-FF):
a plan is trusted only after it has run from every state of the queried belief.
"""

from __future__ import annotations

import random

from ..ground.task import Task, holds


def plan_failure(task: Task, belief, plan: tuple) -> str | None:
    """None when ``plan`` is applicable in every state of ``belief`` and reaches
    the goal in every one; else why not (the first failing step)."""
    states = set(belief)
    for k, name in enumerate(plan, 1):
        a = task.action_named(name)
        if a is None:
            return f"step {k}: {name} is not an action of the task"
        if not all(a.applicable(s) for s in states):
            return f"step {k}: {name} is not applicable in every state of the belief"
        states = {a.apply(s) for s in states}
    if not all(holds(task.goal, s) for s in states):
        return "the goal does not hold in every state of the belief at the end"
    return None


def product_states(base: int, components: list, cap: int) -> frozenset | None:
    """The states ``base | one choice per component``, or None if more than ``cap``."""
    size = 1
    for choices in components:
        size *= len(choices)
        if size > cap:
            return None
    acc = [base]
    for choices in components:
        acc = [s | c for s in acc for c in choices]
    return frozenset(acc)


def sample_states(base: int, components: list, n: int, seed: int = 0) -> frozenset:
    """``n`` random states of the product (reproducibly), and the all-first-choices state."""
    rng = random.Random(seed)
    out = {base | sum(ch[0] for ch in components)}
    for _ in range(n):
        out.add(base | sum(rng.choice(ch) for ch in components))
    return frozenset(out)
