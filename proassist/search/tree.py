"""The utility tree: nodes hold (true state, H's belief, depth) and MCTS statistics."""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass
class Evaluation:
    """H's best response at a node (Algorithm 1, line 14) and whether the node is
    a valid end of R's part (also R's side goal)."""

    success: bool  # plan exists, cheaper than unassisted, reaches G_H in the true state
    human_cost: float  # C_H of H's plan (inf without one)
    human_plan: tuple = ()
    reason: str = ""  # why not a success (or, for a success, why not valid)
    valid: bool = False  # success and R's side goal holds


@dataclass(eq=False)
class Node:
    state: int  # the true state
    belief: frozenset  # H's belief
    depth: int  # number of R actions from the root
    k: int  # R's length as the objective counts it (all steps, or observed ones)
    parent: "Node | None" = None
    action: int | None = None  # index of the robot action that led here
    children: dict = field(default_factory=dict)  # robot action index -> Node
    untried: list | None = None  # robot action indices not expanded yet (None: not computed)
    untried_h: list | None = None  # guided expansion: h_max to R's side goal after each untried action
    visits: int = 0
    pending: int = 0  # leaves of this round at or below this node, not backed up yet (a virtual loss each)
    utility: float = 0.0  # sum of backed-up values
    best_valid: float = float("-inf")  # the highest value of a valid node at or below this one
    evaluation: Evaluation | None = None
    exhausted: bool = False  # nothing below can be expanded any more

    def path(self) -> list:
        """Robot action indices from the root to this node."""
        out, n = [], self
        while n.parent is not None:
            out.append(n.action)
            n = n.parent
        return out[::-1]

    def walk(self):
        stack = [self]
        while stack:
            n = stack.pop()
            yield n
            stack.extend(reversed(list(n.children.values())))
