"""Stage 4: conformant planners for H, behind one interface (interface.py)."""

from __future__ import annotations

from .interface import FAILED, LIMIT, SOLVED, UNSOLVABLE, ConformantPlanner, Limits, PlanResult

PLANNERS = ("reference", "native", "cff")
DEFAULT_PLANNER = "native"


def make_planner(name: str, task, limits: Limits = Limits(), model=None, **options) -> ConformantPlanner:
    """The planner called ``name`` for ``task``. ``model`` is the lifted conformant
    model the task was ground from (a ``ConformantModel``: H's domain, and the problem
    for objects and goal); only planners that write PDDL (cff) use it."""
    if name == "reference":
        from .reference import ReferencePlanner

        return ReferencePlanner(task, limits)
    if name == "native":
        from .native import NativePlanner

        return NativePlanner(task, limits, **options)
    if name == "cff":
        from .cff import CffPlanner

        return CffPlanner(task, limits, model, **options)
    raise ValueError(f"unknown planner {name!r}; choose one of {', '.join(PLANNERS)}")


__all__ = [
    "ConformantPlanner", "Limits", "PlanResult", "SOLVED", "UNSOLVABLE", "LIMIT", "FAILED",
    "PLANNERS", "DEFAULT_PLANNER", "make_planner",
]
