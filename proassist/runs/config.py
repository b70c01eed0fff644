"""The configuration of each kind of run, every default defined once.

``SolveConfig`` (solve, batch), ``EvaluateConfig`` (evaluate) and ``ConformantConfig``
(conformant) are built from the stages' own sections — ``SearchParams`` (R's search)
and ``PlannerConfig`` (H's planner) — and the run's limits. The CLI generates its
options from these classes (cli/options.py) and the Python API constructs them, so
both resolve the same defaults and check values the same way.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ..config import DEFAULT_MAX_BELIEF, MAX_GIB, MAX_SECONDS, MIN_GIB, OptionError, check, option
from ..planners import Limits
from ..planners.config import PlannerConfig
from ..search.params import SearchParams

QUERY_TIME_S = 10.0  # one of H's queries during R's search or a replay
CONFORMANT_TIME_S = 60.0  # a conformant problem on its own: its single query has the whole run
JOINT_CHECK_TIME_S = 300.0  # validate's one query, H's unassisted problem: the reference planner is slower
JOINT_CHECK_PLANNER = "reference"  # not the native planner the search asks by default: a second implementation


def _max_belief():
    return option(DEFAULT_MAX_BELIEF, "List at most this many states of a belief (larger initial beliefs are "
                  "given to the planner as constraints where it takes them).", low=1)


def _memory_limit():
    return option(None, "Cap the run's memory at GIB GiB (default: 3/4 of the physical memory, shared among a "
                  "batch's --jobs); a run that "
                  "reaches it ends in a memory limit, exit 3. 0: no cap (the reference planner then stops at 2·10^6 "
                  "stored beliefs instead).", low=0, nonzero_low=MIN_GIB, high=MAX_GIB, optional=True,
                  metavar="GIB")


@dataclass(frozen=True, kw_only=True)
class _Checked:
    def __post_init__(self):
        check(self)


@dataclass(frozen=True, kw_only=True)
class ReadConfig(_Checked):
    """How the PDDL files are read: every run reads some (docs/pddl-frontend.md)."""

    strict: bool = option(False, "Refuse an argument whose type the predicate or function does not declare "
                          "(by default it is read as written, with a warning).")


@dataclass(frozen=True, kw_only=True)
class QueryRunConfig(ReadConfig):
    """A run that asks H's planner about many beliefs (solve, batch, evaluate)."""

    planner: PlannerConfig = field(default_factory=PlannerConfig)
    query_time_limit: float = option(QUERY_TIME_S, "Seconds per conformant query.", low=0, low_open=True,
                                     high=MAX_SECONDS)
    max_belief: int = _max_belief()
    run_time_limit: float | None = option(
        None, "Seconds for the whole run: reading, grounding, H's unassisted plan, R's search or the replay, and "
        "the final validation (default: none). A run that reaches it stops with no answer, exit 3; one whose "
        "validation alone is cut short prints its plan marked unchecked (\"valid\": null), exit 3.",
        low=0, low_open=True, high=MAX_SECONDS, optional=True)
    memory_limit: float | None = _memory_limit()

    @property
    def limits(self) -> Limits:
        return Limits(time_s=self.query_time_limit)


@dataclass(frozen=True, kw_only=True)
class SolveConfig(QueryRunConfig):
    search: SearchParams = field(default_factory=SearchParams)
    exact: bool = option(False, "Exhaustive search with branch-and-bound (small instances): the certified "
                         "optimum with an optimal planner (docs/search.md).")


@dataclass(frozen=True, kw_only=True)
class EvaluateConfig(QueryRunConfig):
    budget: int = option(SearchParams.budget, "L: the joint plan is valid only with k < L (eq. 6).", short="-L", low=1)


@dataclass(frozen=True, kw_only=True)
class ValidateConfig(ReadConfig):
    max_belief: int = _max_belief()


@dataclass(frozen=True, kw_only=True)
class JointValidateConfig(ReadConfig):
    """``proassist validate``: a joint plan checked without trusting its record."""

    planner: PlannerConfig = field(default_factory=lambda: PlannerConfig(JOINT_CHECK_PLANNER))
    time_limit: float = option(JOINT_CHECK_TIME_S, "Seconds for the whole check: reading, grounding, planning H's "
                               "unassisted problem anew (its optimal cost is condition 4's bound) and the "
                               "validation; a check that reaches it gives no verdict, exit 3.", low=0, low_open=True,
                               high=MAX_SECONDS)
    max_belief: int = _max_belief()
    memory_limit: float | None = _memory_limit()
    budget: int | None = option(None, "L (default: the JSON's 'budget', else 15).", short="-L", low=1,
                                optional=True)
    alpha: float | None = option(None, "α of the reported J = α·k + (1−α)·C_H (default: the JSON's 'alpha', "
                                 "else 0.5).", low=0, high=1, optional=True)
    count_observable_only: bool | None = option(
        None, "k counts only the steps H observes (default: when the JSON's k is that count).", optional=True,
        negation="--count-every-step")

    def __post_init__(self):
        super().__post_init__()
        if not self.planner.capabilities.optimal:
            raise OptionError(f"--planner {self.planner.planner}: condition 4 needs H's optimal cost alone; "
                              "give an optimal planner (reference, or native)")

    @property
    def limits(self) -> Limits:
        return Limits(time_s=self.time_limit)


@dataclass(frozen=True, kw_only=True)
class ConformantConfig(ReadConfig):
    planner: PlannerConfig = field(default_factory=PlannerConfig)
    time_limit: float = option(
        CONFORMANT_TIME_S, "Seconds for the whole run: reading, grounding, the search (given what is left) and "
        "the plan's validation; a plan whose validation cannot finish in the time left is printed unchecked "
        "(\"valid\": null), exit 3.", low=0, low_open=True, high=MAX_SECONDS)
    max_expansions: int | None = option(None, "Stop after this many expanded beliefs.", low=0, optional=True)
    max_belief: int = _max_belief()
    memory_limit: float | None = _memory_limit()

    def limits(self, memory_capped: bool) -> Limits:
        # under a real memory cap, stored beliefs need no proxy limit
        return Limits(time_s=self.time_limit, expansions=self.max_expansions,
                      max_stored_beliefs=None if memory_capped else Limits.max_stored_beliefs)
