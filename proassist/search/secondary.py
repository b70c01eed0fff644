"""The secondary search on the utility tree: keep the n best children of every
node (utility, then visits) and return the valid node with the least J (eq. 3)."""

from __future__ import annotations

from .params import SearchParams
from .selection import best_children
from .tree import Node


def best_node(root: Node, params: SearchParams) -> Node | None:
    best, best_key = None, None
    order = 0
    stack = [root]
    while stack:
        node = stack.pop(0)
        order += 1
        ev = node.evaluation
        if node is not root and ev is not None and ev.valid:
            key = (params.objective(node.k, ev.human_cost), node.k, order)
            if best_key is None or key < best_key:
                best, best_key = node, key
        stack.extend(best_children(node, params.best_children, params.epsilon, params.ranking))
    return best
