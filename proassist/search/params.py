"""Search parameters (Algorithm 1 and the secondary search) with their defaults.

The paper fixes only L = 15; the other defaults are ours. A backed-up value lies
in [−1, 1]: a success gives β − ε·J = 1 − 0.01·J (positive while J < 100), a
failure −ε·φ = −1. Legible help is rewarded only at its last step (H's cost stays
put until she sees what R did), so the search must look broadly: C = 8 makes the
exploration term dominate, and m = 20000 iterations reached the certified optimum
on the bundled USAR scenarios and Driverlog p01-p04 for seeds 0-2 (docs/search.md).
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class SearchParams:
    budget: int = 15  # L: R's part must have k < L actions (eq. 6)
    iterations: int = 20000  # m: MCTS iterations
    reward: float = 1.0  # β: reward of a successful node
    failure_cost: float = 100.0  # φ: cost of a failed node
    epsilon: float = 0.01  # ε: weight of the cost in the backed-up value, and UCT's guard
    exploration: float = 8.0  # C: UCT exploration constant
    best_children: int = 1  # n: children kept per node for the secondary search
    ranking: str = "best"  # how the secondary search ranks children: "best" or "mean" (selection.py)
    polish: bool = True  # greedy action elimination on the answer (polish.py)
    guided: bool = True  # expand towards R's side goal first (guidance.py)
    alpha: float = 0.5  # α: weight of k against C_H in J (eq. 3)
    seed: int = 0
    count_observable_only: bool = False  # k counts only steps H observes (the paper's footnote)
    time_limit: float | None = None  # seconds for the whole search (None: no limit)

    def objective(self, k: float, human_cost: float) -> float:
        """J = α·k + (1−α)·C_H (eq. 3)."""
        return self.alpha * k + (1.0 - self.alpha) * human_cost
