"""What every planner backend shares: the answer's statuses and type, the limits
of a query, and the deadline its heuristics check."""

from __future__ import annotations

import time
from dataclasses import dataclass, field

SOLVED, UNSOLVABLE, LIMIT, FAILED = "solved", "unsolvable", "limit", "failed"
# the query is larger than the backend can take at all (Conformant-FF's fixed arrays, ff.h):
# no limit given to proassist would change that, so it is not "limit"
EXCEEDS_PLANNER = "exceeds-planner"
INF = float("inf")


@dataclass(frozen=True)
class Limits:
    time_s: float = 60.0
    expansions: int | None = None
    max_stored_beliefs: int | None = 2_000_000  # stored belief nodes, a proxy for memory


@dataclass
class PlanResult:
    status: str  # SOLVED, UNSOLVABLE, LIMIT (time/expansions/memory), EXCEEDS_PLANNER or FAILED (backend error)
    plan: tuple = ()  # ground action names, lower case
    cost: float = INF
    stats: dict = field(default_factory=dict)
    message: str = ""

    @property
    def solved(self) -> bool:
        return self.status == SOLVED


class DeadlineReached(Exception):
    """A heuristic computation ran past the caller's deadline (``h.deadline``)."""


def check_deadline(deadline) -> None:
    if deadline is not None and time.perf_counter() > deadline:
        raise DeadlineReached
