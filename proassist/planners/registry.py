"""The planner backends and what each can do, in one table: ``make_planner``, the
CLI's ``--planner`` choices and help, and ``--exact``'s certificate read it here."""

from __future__ import annotations

import importlib
from dataclasses import dataclass

from ..ground.formula import has_formulas
from ..ground.instantiate import DNF_CAP
from ..pddl.errors import InputError
from .base import Limits


@dataclass(frozen=True)
class Capabilities:
    optimal: bool  # its costs are optimal, so C_H (and --exact's certificate) is well defined
    beliefs: tuple  # "states": listed beliefs; "product": initial beliefs as independent components
    reads: str  # what the backend is given: the ground task, or PDDL it re-grounds itself
    parallel: bool  # answers a batch of queries at once (solve_many over a process pool)
    # None: it plans with conditions of any size; else why it needs each condition as a small
    # DNF (tasks where one is a Formula, ground/formula.py, are refused with this reason)
    needs_small_dnf: str | None = None


class PlannerUnsupported(InputError):
    """The task has something the chosen planner cannot plan with (exit code 2)."""


@dataclass(frozen=True)
class Backend:
    name: str
    summary: str
    where: str  # "module:Class", imported only when the backend is used
    modes: dict  # mode name -> Capabilities (the first is the default)

    def capabilities(self, mode: str | None = None) -> Capabilities:
        if mode is None:
            return next(iter(self.modes.values()))
        if mode not in self.modes:
            raise ValueError(f"unknown mode {mode!r} for planner {self.name}; choose one of {', '.join(self.modes)}")
        return self.modes[mode]


_TASK = "the ground task"
BACKENDS = {b.name: b for b in (
    Backend("native", "the C++ planner (planner/), a pool of persistent worker processes",
            "proassist.planners.native.planner:NativePlanner",
            {"optimal": Capabilities(True, ("states", "product"), _TASK, True),
             "satisficing": Capabilities(False, ("states", "product"), _TASK, True)}),
    Backend("reference", "the small optimal A* in Python and planner/pyext, the oracle the others are tested against",
            "proassist.planners.reference.planner:ReferencePlanner",
            {"optimal": Capabilities(True, ("states",), _TASK, False, needs_small_dnf=(
                "its heuristics read each precondition, effect condition and goal as a DNF"))}),
    Backend("cff", "a Conformant-FF binary the user supplies (docs/cff-backend.md)",
            "proassist.planners.cff.planner:CffPlanner",
            {"satisficing": Capabilities(False, ("states", "product"), "PDDL in Conformant-FF's dialect", True)}),
)}
PLANNERS = tuple(BACKENDS)
DEFAULT_PLANNER = "native"


def backend(name: str) -> Backend:
    if name not in BACKENDS:
        raise ValueError(f"unknown planner {name!r}; choose one of {', '.join(PLANNERS)}")
    return BACKENDS[name]


def capabilities(name: str, mode: str | None = None) -> Capabilities:
    return backend(name).capabilities(mode)


def check_supported(name: str, task, mode: str | None = None) -> None:
    """PlannerUnsupported unless planner ``name`` can plan with ``task``'s conditions."""
    reason = capabilities(name, mode).needs_small_dnf
    if reason is not None and has_formulas(task):
        raise PlannerUnsupported(
            f"the {name} planner needs conditions with a small DNF ({reason}), but this task has a "
            f"condition whose DNF exceeds {DNF_CAP} terms; use --planner native")


def make_planner(name: str, task, limits: Limits = Limits(), model=None, **options):
    """The planner called ``name`` for ``task``. ``model`` is the lifted conformant
    model the task was ground from (a ``ConformantModel``: H's domain, and the problem
    for objects and goal); only backends that read PDDL (cff) use it."""
    b = backend(name)
    check_supported(name, task, options.get("mode"))
    module, _, cls = b.where.partition(":")
    planner_cls = getattr(importlib.import_module(module), cls)
    if b.capabilities().reads != _TASK:
        return planner_cls(task, limits, model, **options)
    return planner_cls(task, limits, **options)
