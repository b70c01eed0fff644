"""Worlds of a belief that differ only in goal fluents nothing reads are one world."""

from __future__ import annotations

from ..ground.formula import condition_mask
from ..ground.task import Task


def read_mask(task: Task) -> int:
    """The fluents some precondition or effect condition reads."""
    m = 0
    for a in task.actions:
        m |= condition_mask(a.pre)
        for e in a.effects:
            m |= e.cond_pos | e.cond_neg
            if e.cond is not None:
                m |= e.cond.mask
    return m


class WorldMerge:
    """Merges the states of a belief that differ only in goal fluents nothing reads.

    No precondition and no effect condition reads such a fluent, so two states that
    agree on every other fluent run through any plan alike, and each of those fluents
    ends with the value the last effect on it gave, in both, or else with its value
    at the start. With one conjunctive goal, a plan reaches it from both exactly when
    it reaches it from one state that holds a positive goal fluent where both do and a
    negated one where either does: the belief with that state instead has the same
    conformant plans at the same costs. uts's visited nodes, dispose's disposed
    objects, comm's and ring's goal atoms are such fluents.
    """

    def __init__(self, task: Task):
        pos = neg = 0
        # a disjunctive goal (a DNF of several terms, a formula) may be reached by different disjuncts
        if task.goal.__class__ is tuple and len(task.goal) == 1:
            read = read_mask(task)
            pos, neg = task.goal[0]
            pos, neg = pos & ~read & ~neg, neg & ~read & ~pos
        self.all_true, self.any_true = pos, neg
        self.free = pos | neg

    def __call__(self, states) -> frozenset:
        free = self.free
        if not free:
            return frozenset(states)
        all_true, any_true = self.all_true, self.any_true
        merged = {}
        for s in states:
            core = s & ~free
            m = merged.get(core)
            merged[core] = s if m is None else core | (m & s & all_true) | ((m | s) & any_true)
        return frozenset(merged.values())
