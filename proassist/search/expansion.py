"""Children of a node: R's applicable actions, the true successor, H's new belief."""

from __future__ import annotations

from ..belief.update import update
from ..ground.macopp import NULL, GroundInstance
from .tree import Node


class Expander:
    def __init__(self, inst: GroundInstance, budget: int, count_observable_only: bool):
        self.inst = inst
        self.budget = budget
        self.count_observable_only = count_observable_only
        self.generated = 0

    def applicable(self, node: Node) -> list:
        """Robot actions to try below ``node`` (none at depth L-1: k < L, eq. 6)."""
        if node.depth + 1 >= self.budget or not node.belief:
            return []
        s = node.state
        return [i for i, ra in enumerate(self.inst.robot) if ra.action.applicable(s)]

    def child(self, node: Node, i: int) -> Node:
        ra = self.inst.robot[i]
        nxt = ra.action.apply(node.state)
        belief = update(self.inst, node.belief, ra, nxt)
        self.generated += 1
        step = 0 if (self.count_observable_only and ra.view == NULL and not ra.observe) else 1
        return Node(nxt, belief, node.depth + 1, node.k + step, parent=node, action=i)

    @staticmethod
    def same(a: Node, b: Node) -> bool:
        return a.state == b.state and a.belief == b.belief

    @staticmethod
    def dominated(child: Node, by: Node) -> bool:
        """``child`` can do no better than ``by`` (same true state, no smaller k,
        and H knows no more: a superset belief). Sound when the true state is in
        ``by``'s belief: then every conformant plan of a belief works in the true
        state, C_H only grows with the belief, and every belief update is monotone,
        so each descendant of ``child`` is matched by one of ``by`` with smaller k."""
        return (child.state == by.state and child.k >= by.k and by.state in by.belief
                and by.belief <= child.belief)
