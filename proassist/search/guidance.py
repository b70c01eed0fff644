"""Which untried action MCTS expands first, when R has a side goal.

Algorithm 1 expands "one untried action"; the paper does not say which. Without
guidance the choice is uniform. With a side goal, a node is valid only once R's
own task is done, often many steps deep; ordering the untried actions by the h_max
distance of their true successor to R's side goal (R's actions as a classical
task, ties broken by the seeded generator) is a progressive bias that gets the
tree there without changing what is rewarded.
"""

from __future__ import annotations

from ..ground.formula import Formula
from ..ground.macopp import GroundInstance
from ..ground.task import CondEffect, GroundAction, Task
from ..planners.reference.hmax import HMax


def side_goal_distance(inst: GroundInstance):
    """h_max(s) to R's side goal over R's actions, or None without a side goal."""
    if inst.robot_goal is None:
        return None
    task = Task(inst.task.fluents, inst.task.atoms, [weakened(ra.action) for ra in inst.robot],
                implied(inst.robot_goal), index=inst.task.index)
    return HMax(task)


def implied(cond):
    """A formula condition as the conjunction of the literals it implies (HMax reads DNFs):
    a weaker condition, so h_max stays a lower bound."""
    return (cond.implied(),) if cond.__class__ is Formula else cond


def weakened(a: GroundAction) -> GroundAction:
    if a.pre.__class__ is not Formula and all(e.cond is None for e in a.effects):
        return a
    effects = tuple(e if e.cond is None else CondEffect(*e.cond.implied(), e.add, e.delete) for e in a.effects)
    return GroundAction(a.name, implied(a.pre), effects, a.cost)
