"""Search parameters (Algorithm 1 and the secondary search) with their defaults.

The paper fixes only L = 15; the other defaults are ours, and docs/search.md says
how they were chosen. A backed-up value lies in [−1, 1]: a success gives
β − ε·J = 1 − 0.01·J (positive while J < 100), a failure −ε·φ = −1. Legible help is
rewarded only at its last step (H's cost stays put until she sees what R did), so
the search must look broadly: C = 8 makes the exploration term dominate.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..config import MAX_SECONDS, check, option
from .selection import RANKINGS


@dataclass(frozen=True)
class SearchParams:
    budget: int = option(15, "L: R's part has k < L actions (eq. 6).", short="-L", low=1)
    iterations: int = option(20000, "m: MCTS iterations.", short="-m", low=1)
    reward: float = option(1.0, "β: reward of a success.", low=0, low_open=True)
    failure_cost: float = option(100.0, "φ: cost of a failure.", low=0)
    epsilon: float = option(0.01, "ε: weight of the cost in the backed-up value (and UCT's guard).",
                            low=0, low_open=True)
    exploration: float = option(8.0, "C: UCT exploration constant.", short="-C", low=0)
    best_children: int = option(1, "n: children kept per node by the secondary search.", short="-n", low=1)
    ranking: str = option("best", "Secondary search: rank children by the best value below them, or the mean.",
                          choices=RANKINGS)
    polish: bool = option(True, "Delete detours from MCTS's answer while J drops (greedy, revalidated).",
                          negation="--no-polish")
    guided: bool = option(True, "Expand first the actions that bring R closest to its side goal (h_max).",
                          negation="--unguided")
    alpha: float = option(0.5, "α in J = α·k + (1−α)·C_H (eq. 3).", low=0, high=1)
    seed: int = option(0, "The generator that picks which untried action to expand.", low=0)
    count_observable_only: bool = option(False, "k counts only the steps H observes (the paper's footnote).")
    time_limit: float | None = option(None, "Seconds for R's search (default: none).", low=0, low_open=True, high=MAX_SECONDS,
                                      optional=True)
    complete: bool = option(True, "Complete R's side goal greedily from the nodes that help H, and take the best "
                            "valid completion as a candidate answer (search/completion.py).", negation="--no-complete")
    query_batch: int = option(1, "Q: H's planner is asked once at least Q beliefs wait (the leaves waiting hold a "
                              "virtual loss), so --workers N can answer Q at once. 1: one at a time, as Algorithm 1; "
                              "the answer depends on Q, never on --workers.", low=1, high=64)

    def __post_init__(self):
        check(self)

    def objective(self, k: float, human_cost: float) -> float:
        """J = α·k + (1−α)·C_H (eq. 3)."""
        return self.alpha * k + (1.0 - self.alpha) * human_cost
