"""The Python API: what the command line does, as functions (docs/api.md).

Load an MA-COPP instance or a conformant problem from files or from PDDL text; solve
it, replay (evaluate) or validate a joint plan; plan and check conformant problems.
Each function returns a result with the fields of the JSON contract (docs/format.md)
and the whole record in ``record``. Options come as the run configurations the CLI's
options are generated from, so the defaults are the command line's and every value is
checked the same way (an out-of-range value raises ``OptionError``, an ``InputError``).
Bad input raises ``InputError`` (``PDDLError`` carries file, line and column).

This module and the names ``proassist`` exports are the public surface; the
sub-packages are the implementation and may change.
"""

from __future__ import annotations

import contextlib
import dataclasses
import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, fields

from . import strict_json
from .pddl.loader import ConformantModel, MacoppModel, conformant_from_texts, load_conformant, load_macopp
from .pddl.loader import macopp_from_texts as _macopp_from_texts
from .planners.base import LIMIT
from .runs.config import ConformantConfig, EvaluateConfig, JointValidateConfig, SolveConfig, ValidateConfig
from .runs.conformant import run_conformant
from .runs.deadline import RunTimeLimit
from .runs.evaluate import run_evaluate
from .runs.solve import PlannerLimit, run_solve
from .runs.validate import run_validate
from .search.params import SearchParams
from .validate.conformant import validate_conformant

Instance = MacoppModel  # robot, human (the two domains), problem, source
ConformantProblem = ConformantModel  # domain, problem, source


def load_instance(problem: str | os.PathLike, robot_domain: str | os.PathLike | None = None,
                  human_domain: str | os.PathLike | None = None, strict: bool = False) -> Instance:
    """An MA-COPP instance from its files; the domains default to robot-domain.pddl and
    human-domain.pddl next to the problem, as on the command line. What the front end
    read with a warning is in ``.warnings``; ``strict`` makes argument types that the
    predicates do not declare errors (the CLI's --strict)."""
    return load_macopp(os.fspath(problem), _path(robot_domain), _path(human_domain), strict)


def instance_from_strings(problem: str, robot_domain: str, human_domain: str, strict: bool = False) -> Instance:
    """An MA-COPP instance from PDDL text (errors name "<problem>", "<robot-domain>" or
    "<human-domain>" with line and column)."""
    return _macopp_from_texts(problem, robot_domain, human_domain, strict)


def load_conformant_problem(domain: str | os.PathLike, problem: str | os.PathLike,
                            strict: bool = False) -> ConformantProblem:
    return load_conformant(os.fspath(domain), os.fspath(problem), strict)


def conformant_from_strings(domain: str, problem: str, strict: bool = False) -> ConformantProblem:
    return conformant_from_texts(domain, problem, strict)


@dataclass(frozen=True)
class _Result:
    record: dict = field(repr=False, compare=False)

    @classmethod
    def _of(cls, record: dict):
        names = {f.name for f in fields(cls)} - {"record"}
        return cls(record=record, **{n: record.get(n) for n in names})

    def to_json(self) -> str:
        """The record as the CLI's ``--json`` prints it."""
        return strict_json.dumps(self.record)


@dataclass(frozen=True)
class SolveResult(_Result):
    """``proassist solve --json``'s keys. ``status`` is "found" or "none" (``reason``
    says why); every found joint plan has been validated independently."""

    status: str = ""
    reason: str | None = None
    robot_plan: list = field(default_factory=list)
    human_plan: list = field(default_factory=list)
    unassisted_cost: float | None = None
    human_cost: float | None = None
    decrease_pct: float | None = None
    k: int = 0
    joint_length: int = 0
    objective: float | None = None
    alpha: float = 0.5
    iterations: int = 0
    time_s: float = 0.0
    steps: list = field(default_factory=list)
    valid: bool = False

    @property
    def found(self) -> bool:
        return self.status == "found"


@dataclass(frozen=True)
class EvaluateResult(_Result):
    """H's belief and best cost after each of R's steps, her final plan, and the joint
    plan's validity (``problems`` says why not)."""

    robot_plan: list = field(default_factory=list)
    steps: list = field(default_factory=list)
    unassisted_cost: float | None = None
    human_plan: list = field(default_factory=list)
    human_cost: float | None = None
    valid: bool = False
    problems: list = field(default_factory=list)


@dataclass(frozen=True)
class Validation(_Result):
    """The independent validator's verdict on a joint plan; ``unassisted_cost`` is H's
    optimal cost alone as planned anew (inf: she has none), ``objective`` J at ``alpha``."""

    valid: bool = False
    problems: list = field(default_factory=list)
    human_cost: float | None = None
    unassisted_cost: float | None = None
    k: int = 0
    objective: float | None = None
    alpha: float | None = None


@dataclass(frozen=True)
class ConformantResult(_Result):
    """``proassist conformant --json``'s keys: ``status`` "solved", "unsolvable" or "limit"."""

    status: str = ""
    plan: list = field(default_factory=list)
    cost: float | None = None
    belief_size: int = 0
    time_s: float = 0.0
    planner: str = ""

    @property
    def solved(self) -> bool:
        return self.status == "solved"


class LimitReached(RuntimeError):
    """No answer within the limits: H's unassisted problem got none from the planner
    (``status``: the planner's answer, "limit", "exceeds-planner", or "failed" when the
    planner failed), or the run reached its time limit (``run_time_limit``; for
    conformant problems, ``time_limit``)."""

    def __init__(self, message: str, status: str = LIMIT):
        self.status = status
        super().__init__(message)


@contextlib.contextmanager
def _limited():
    """The runs' own limit exceptions as LimitReached (RunTimeLimit is a BaseException
    inside the run so that nothing there swallows it; here the run is over)."""
    try:
        yield
    except PlannerLimit as exc:
        raise LimitReached(str(exc), exc.status) from None
    except RunTimeLimit as exc:
        raise LimitReached(str(exc)) from None


def solve(instance: Instance | str | os.PathLike, config: SolveConfig | None = None, *,
          search: SearchParams | None = None, progress=None, dump_problems: str | None = None) -> SolveResult:
    """R's assistive plan and H's resulting plan (MCTS and the secondary search, or the
    exact search with ``config.exact``). ``search`` replaces ``config.search``;
    ``progress(iteration)`` is called as the search goes; ``dump_problems`` names a
    folder for the conformant problem of every belief H's planner is asked about."""
    config = config or SolveConfig()
    if search is not None:
        config = dataclasses.replace(config, search=search)
    with _limited():
        return SolveResult._of(run_solve(_instance(instance), config=config, dump_dir=dump_problems,
                                         progress=progress))


def evaluate(instance: Instance | str | os.PathLike, robot_plan: Sequence[str],
             config: EvaluateConfig | None = None) -> EvaluateResult:
    """Replay R's plan ("(name arg ...)" each): H's belief after every step and her best
    plan from it."""
    with _limited():
        return EvaluateResult._of(run_evaluate(_instance(instance), list(robot_plan),
                                               config=config or EvaluateConfig()))


def validate_joint_plan(instance: Instance | str | os.PathLike, joint_plan: Mapping | SolveResult,
                        budget: int | None = None, config: JointValidateConfig | None = None,
                        source: str = "the joint plan") -> Validation:
    """Check a joint plan (a ``SolveResult`` or a mapping with robot_plan and human_plan)
    against the four validity conditions, with code independent of the search: H's
    cost alone is planned anew by ``config.planner`` (an optimal one; the mapping's
    ``unassisted_cost`` is not trusted), k and J are computed. ``budget`` replaces
    ``config.budget``; ``source`` names the mapping in errors. LimitReached when H's
    unassisted problem gets no answer."""
    given = dict(joint_plan.record if isinstance(joint_plan, SolveResult) else joint_plan)
    config = config or JointValidateConfig()
    if budget is not None:
        config = dataclasses.replace(config, budget=budget)
    with _limited():
        return Validation._of(run_validate(_instance(instance), given, config, source=source))


def plan_conformant(problem: ConformantProblem, config: ConformantConfig | None = None, *,
         memory_capped: bool = False) -> ConformantResult:
    """A conformant plan for H's problem on its own (validated independently).
    ``memory_capped``: the process runs under a memory cap (the CLI's --memory-limit),
    so the planner needs no proxy limit on stored beliefs."""
    with _limited():
        return ConformantResult._of(run_conformant(problem, config=config or ConformantConfig(),
                                                   memory_capped=memory_capped))


def validate_conformant_plan(problem: ConformantProblem, plan: Sequence[str], config: ValidateConfig | None = None):
    """The independent validator on a conformant plan: a verdict with ``valid``, ``cost``,
    ``message`` and ``states`` (checked on every state of the initial belief, or on the
    worlds a factored check needs)."""
    config = config or ValidateConfig()
    return validate_conformant(problem.domain, problem.problem, list(plan), config.max_belief)


def _instance(instance):
    return instance if isinstance(instance, MacoppModel) else load_macopp(os.fspath(instance))


def _path(p):
    return None if p is None else os.fspath(p)
