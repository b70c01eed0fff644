"""Stage 4: conformant planners for H, behind one interface (interface.py)."""

from __future__ import annotations

from .interface import FAILED, LIMIT, SOLVED, UNSOLVABLE, ConformantPlanner, Limits, PlanResult

PLANNERS = ("reference", "native")
DEFAULT_PLANNER = "native"


def make_planner(name: str, task, limits: Limits = Limits(), **options) -> ConformantPlanner:
    """The planner called ``name`` for ``task``."""
    if name == "reference":
        from .reference import ReferencePlanner

        return ReferencePlanner(task, limits)
    if name == "native":
        from .native import NativePlanner

        return NativePlanner(task, limits, **options)
    raise ValueError(f"unknown planner {name!r}; choose one of {', '.join(PLANNERS)}")


__all__ = [
    "ConformantPlanner", "Limits", "PlanResult", "SOLVED", "UNSOLVABLE", "LIMIT", "FAILED",
    "PLANNERS", "DEFAULT_PLANNER", "make_planner",
]
