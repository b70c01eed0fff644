"""Stage 4: conformant planners for H, behind one interface (interface.py), each
backend a sub-package (reference/, native/, cff/) declared in registry.py."""

from __future__ import annotations

from .base import EXCEEDS_PLANNER, FAILED, LIMIT, SOLVED, UNSOLVABLE, Limits, PlanResult
from .interface import ConformantPlanner
from .registry import DEFAULT_PLANNER, PLANNERS, Capabilities, PlannerUnsupported, capabilities, make_planner

__all__ = [
    "ConformantPlanner", "Limits", "PlanResult", "SOLVED", "UNSOLVABLE", "LIMIT", "FAILED", "EXCEEDS_PLANNER",
    "PLANNERS", "DEFAULT_PLANNER", "Capabilities", "PlannerUnsupported", "capabilities", "make_planner",
]
