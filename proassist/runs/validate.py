"""``proassist validate`` as a record: the independent validator's verdict on a
joint plan, with H's belief along R's part (replayed by the search's own
update, for the page only: the verdict never reads it).

The joint plan's JSON is not trusted: only its robot_plan and human_plan are
taken from it (and L and α as defaults). Everything condition 4 compares is
computed here: H's cost of her plan and k by the lifted validator
(validate/joint.py), and H's optimal cost alone by planning her unassisted
problem anew with an optimal planner — by default the reference planner, a second
implementation beside the native planner the search asks. That planner's plan is
itself checked by the lifted validator (conformant from B0, and its cost), so
what is trusted is one claim only: that no cheaper plan exists.
"""

from __future__ import annotations

import math

from ..belief.initial import InitialBelief
from ..belief.update import ReplayError, replay
from ..config import OptionError, check_value
from ..ground.macopp import ground_macopp
from ..pddl.errors import InputError
from ..planners import FAILED, SOLVED, UNSOLVABLE, make_planner
from ..search.params import SearchParams
from ..validate.joint import JointValidator
from ..validate.lifted import PlanSyntaxError
from . import sources
from .belief_record import belief_shares, step_entries
from .config import JointValidateConfig
from .deadline import run_clock
from .solve import PlannerLimit, human_model

CARRIED = ("seed", "planner", "search", "unassisted_plan")  # shown as given


def run_validate(problem, given: dict, config: JointValidateConfig = JointValidateConfig(), robot_domain=None,
                 human_domain=None, source: str = "the joint plan") -> dict:
    """``given``: the joint plan's JSON (robot_plan and human_plan at least), read
    from ``source`` (named in its errors)."""
    with run_clock(config.time_limit) as clock:  # the CLI's, if it started one before reading the files
        model, problem = sources.macopp(problem, robot_domain, human_domain)
        robot, human = _plans(given, source)
        budget = config.budget or _given(given, "budget", SearchParams.budget, source)
        alpha = config.alpha if config.alpha is not None else _given(given, "alpha", SearchParams.alpha, source)
        validator = JointValidator(model, config.max_belief)
        clock.phase = "grounding"
        inst = ground_macopp(model)
        clock.phase = "the listing of H's initial belief"
        b0 = InitialBelief(inst.human_init, config.max_belief).states()
        clock.phase = "H's unassisted problem"
        unassisted = unassisted_optimum(model, inst, b0, validator, config)
        clock.phase = "the joint plan's validation"
        k = _k(validator, robot, given.get("k"), config.count_observable_only)
        v = validator.validate(robot, human, unassisted, budget, k)
        clock.phase = "the replay of R's part"
        try:
            replayed = replay(inst, b0, robot)
        except ReplayError as exc:  # the verdict says why; the page shows the steps before it
            replayed = replay(inst, b0, robot[:exc.step - 1])
    rec = {key: given[key] for key in CARRIED if key in given}
    cost = v.human_cost
    rec.update({
        "status": "valid" if v.valid else "invalid", "valid": v.valid, "problems": v.problems,
        "robot_plan": robot, "human_plan": human, "k": k, "budget": budget, "alpha": alpha,
        "unassisted_cost": unassisted, "human_cost": cost,
        "objective": None if cost is None else alpha * k + (1 - alpha) * cost,
        "unassisted_by": config.planner.planner, "notes": _notes(given, unassisted, k),
        "belief_sizes": v.belief_sizes, "problem": problem, "domain": model.problem.domain_name,
        "problem_name": model.problem.name,
        "steps": step_entries(inst, b0, replayed), "belief_shares": belief_shares(inst, b0, replayed),
        "warnings": list(model.warnings),
    })
    if cost is not None and 0 < unassisted < math.inf:
        rec["decrease_pct"] = round(100.0 * (unassisted - cost) / unassisted, 4)
    return rec


def unassisted_optimum(model, inst, b0, validator: JointValidator, config: JointValidateConfig) -> float:
    """H's optimal cost without R (math.inf when she has no plan), from ``config``'s
    planner; PlannerLimit when it gives no answer, or (FAILED) when its plan fails the
    lifted check (then its cost proves nothing)."""
    with make_planner(config.planner.planner, inst.task, config.limits, model=human_model(model),
                      **config.planner.options()) as h:
        alone = h.solve(b0)
    if alone.status == UNSOLVABLE:
        return math.inf
    if alone.status != SOLVED:
        raise PlannerLimit(f"H's unassisted problem: {alone.status} ({alone.message}); "
                           "without her optimal cost alone condition 4 cannot be checked", alone.status)
    v = validator.alone(list(alone.plan))
    if not v.valid:
        raise PlannerLimit(f"the {config.planner.planner} planner's unassisted plan fails the check: {v.message}",
                           FAILED)
    return v.cost


def _k(validator: JointValidator, robot: list, claimed, observable_only: bool | None) -> int:
    """k by the rule asked for, or (None) by the rule whose count the JSON's k is."""
    try:
        observed = validator.observed_steps(robot)
    except PlanSyntaxError:  # not a plan of this instance: the verdict says so
        return len(robot)
    if observable_only is None:
        observable_only = claimed == observed != len(robot)
    return observed if observable_only else len(robot)


def _notes(given: dict, unassisted: float, k: int) -> list:
    """Where the JSON's own figures disagree with the computed ones (they are ignored)."""
    notes = []
    claimed = given.get("unassisted_cost")
    if claimed is not None and claimed != (None if math.isinf(unassisted) else unassisted):
        notes.append(f"the JSON's unassisted_cost {claimed} is not H's optimal cost alone, {unassisted:g} "
                     "(computed; the JSON's is ignored)")
    if given.get("k") is not None and given["k"] != k:
        notes.append(f"the JSON's k = {given['k']} is not the k of its robot_plan, {k}")
    return notes


def _plans(given, source: str) -> tuple:
    try:
        robot, human = given["robot_plan"], given["human_plan"]
        if not all(isinstance(p, list) and all(isinstance(a, str) for a in p) for p in (robot, human)):
            raise TypeError("robot_plan and human_plan must be lists of actions")
    except (KeyError, TypeError) as exc:
        raise InputError(f"{source}: not a joint plan JSON with robot_plan and human_plan ({exc})") from None
    return list(robot), list(human)


def _given(given: dict, name: str, default, source: str):
    """``given[name]`` checked as the search parameter of that name is, or ``default`` when absent."""
    value = given.get(name)
    if value is None:
        return default
    try:
        check_value(SearchParams, name, value)
    except OptionError as exc:
        raise InputError(f"{source}: {name!r}: {str(exc).split(': ', 1)[1]}") from None
    return value
