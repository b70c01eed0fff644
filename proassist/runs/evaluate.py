"""Replay a given R plan: H's belief after each step and her best plan from it."""

from __future__ import annotations

from ..belief.initial import InitialBelief
from ..belief.update import ReplayError, replay
from ..ground.macopp import ground_macopp
from ..pddl.errors import InputError
from ..planners import SOLVED, UNSOLVABLE, make_planner
from ..validate.joint import JointValidator
from . import sources
from .belief_record import belief_shares, step_entries
from .config import EvaluateConfig
from .deadline import RunTimeLimit, run_clock, unchecked
from .solve import PlannerLimit, finite_or_none, human_model


def run_evaluate(problem: str, robot_plan: list, robot_domain=None, human_domain=None,
                 config: EvaluateConfig = EvaluateConfig()) -> dict:
    """``config.run_time_limit`` covers the whole replay (deadline.py); its final
    validation cut short leaves ``"valid": null``. PlannerLimit when H's unassisted
    problem gets no answer: without her cost alone eq. 4 cannot be checked."""
    with run_clock(config.run_time_limit) as clock:
        return _evaluate(problem, robot_plan, robot_domain, human_domain, config, clock)


def _evaluate(problem, robot_plan, robot_domain, human_domain, config: EvaluateConfig, clock) -> dict:
    clock.phase = "parsing"
    model, problem = sources.macopp(problem, robot_domain, human_domain, config.strict)
    clock.phase = "grounding"
    inst = ground_macopp(model)
    b0 = InitialBelief(inst.human_init, config.max_belief).states()
    try:
        steps = replay(inst, b0, robot_plan)
    except ReplayError as exc:
        raise InputError(f"robot plan: {exc}") from None
    out = {"robot_plan": robot_plan, "steps": step_entries(inst, b0, steps), "k": len(robot_plan),
           "budget": config.budget, "planner": config.planner.planner, "problem": problem,
           "problem_name": model.problem.name, "domain": model.domain_name,
           "belief_shares": belief_shares(inst, b0, steps), "warnings": list(model.warnings)}
    clock.phase = "the replay"
    with make_planner(config.planner.planner, inst.task, config.limits, model=human_model(model),
                      **config.planner.options()) as h:
        alone = h.solve(b0)
        if alone.status not in (SOLVED, UNSOLVABLE):
            raise PlannerLimit(f"H's unassisted problem: {alone.status} ({alone.message})", alone.status)
        out["unassisted_cost"] = finite_or_none(alone.cost)
        out["unassisted_plan"] = list(alone.plan)
        for st, entry in zip(steps, out["steps"]):
            r = h.solve(st.belief)
            entry.update({"human_status": r.status, "human_cost": finite_or_none(r.cost) if r.solved else None})
        final = h.solve(steps[-1].belief if steps else b0)
    out["human_status"] = final.status
    out["human_plan"] = list(final.plan)
    out["human_cost"] = finite_or_none(final.cost) if final.solved else None
    if not final.solved:
        out["valid"] = False
        out["problems"] = [f"H has no conformant plan from her final belief ({final.status})"]
        return out
    clock.phase = "the joint plan's validation"
    try:
        v = JointValidator(model, config.max_belief).validate(robot_plan, list(final.plan), alone.cost,
                                                             config.budget)
    except (RunTimeLimit, MemoryError) as exc:
        out.update(valid=None, problems=[], validation=unchecked(exc))
        return out
    out["valid"] = v.valid
    out["problems"] = v.problems
    if out["unassisted_cost"] is not None and out["human_cost"] is not None:
        out["decrease_pct"] = round(100.0 * (alone.cost - final.cost) / alone.cost, 4) if alone.cost else 0.0
    return out
