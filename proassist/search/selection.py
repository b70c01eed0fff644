"""Child selection rules (pure functions of the tree statistics)."""

from __future__ import annotations

import math

from .tree import Node


def uct(child: Node, iterations: int, c: float, eps: float, loss: float = 0.0) -> float:
    """U/(N+ε) + C·sqrt(ln(iterations)/N), as in the paper; unvisited children first.
    Each leaf of the round still pending below ``child`` counts as a visit of value
    ``loss`` (a virtual loss), so the round's next selection looks elsewhere."""
    visits, u = child.visits, child.utility
    if child.pending:
        visits, u = visits + child.pending, u + child.pending * loss
    if visits == 0:
        return math.inf
    return u / (visits + eps) + c * math.sqrt(math.log(max(iterations, 1)) / visits)


def select_child(node: Node, iterations: int, c: float, eps: float, loss: float = 0.0) -> Node | None:
    """The child with the highest UCT score among those not exhausted and evaluated
    (ties: first expanded)."""
    best, best_score = None, -math.inf
    for child in node.children.values():
        if child.exhausted or child.evaluation is None:
            continue
        score = uct(child, iterations, c, eps, loss)
        if score > best_score:
            best, best_score = child, score
    return best


def utility(node: Node, eps: float) -> float:
    """A node's mean backed-up value, the exploitation term of UCT."""
    return node.utility / (node.visits + eps)


RANKINGS = ("best", "mean")


def best_children(node: Node, n: int, eps: float, rank: str = "best") -> list:
    """The n best children (the secondary search's pruning): by utility, then visits.

    ``rank="mean"`` takes utility as the mean backed-up value (UCT's exploitation
    term); ``"best"`` first takes the highest value of a valid node at or below the
    child, the top score of single-player MCTS (Schadd et al. 2008): evaluations are
    deterministic, so the best valid node below a child is what the child is worth,
    while the mean also counts failures of unrelated descendants.
    """
    if rank == "mean":
        key = lambda ch: (-utility(ch, eps), -ch.visits)
    else:
        key = lambda ch: (-ch.best_valid, -utility(ch, eps), -ch.visits)
    return sorted(node.children.values(), key=key)[:n]
