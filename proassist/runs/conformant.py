"""One conformant run end to end: parse, ground, B0, plan, validate — as a record
with the keys of ``proassist conformant --json`` (docs/format.md)."""

from __future__ import annotations

import time
from dataclasses import replace

from ..belief.errors import BeliefTooLarge
from ..belief.initial import InitialBelief
from ..ground.conformant import ground_conformant
from ..planners import SOLVED, make_planner
from ..planners.registry import check_supported
from ..validate.conformant import validate_conformant
from . import sources
from .config import ConformantConfig
from .deadline import RunTimeLimit, run_clock, unchecked

PLANNER_GRACE_S = 1.0  # past the deadline, for a planner told the time left to answer with its own limit


class InvalidPlanError(RuntimeError):
    """A planner returned a plan the validator rejects: a bug, never printed as a plan."""


def run_conformant(domain_path, problem_path: str | None = None, config: ConformantConfig = ConformantConfig(),
                   validate: bool = True, memory_capped: bool = False) -> dict:
    """``domain_path`` and ``problem_path`` are files, or ``domain_path`` is a
    ConformantModel; ``validate=False`` leaves the plan to the caller (benchmarks validate apart);
    ``memory_capped``: the process runs under a memory cap (runs/memory_limit.py), so the
    planner needs no proxy limit on stored beliefs.

    ``config.time_limit`` is the whole run's (deadline.py): the planner is given what
    parsing and grounding left of it, and the validation what the planner left; a
    validation that cannot finish in that time leaves the plan unchecked
    (``"valid": null``, ``"validation"`` says why). RunTimeLimit when the limit
    is reached before the planner answers."""
    with run_clock(config.time_limit) as clock:
        t0 = time.perf_counter()
        planner, max_belief = config.planner.planner, config.max_belief
        clock.phase = "parsing"
        model, _ = sources.conformant(domain_path, problem_path, config.strict)
        clock.phase = "grounding"
        ct = ground_conformant(model)
        check_supported(planner, ct.task, config.planner.mode)  # before B0: a refusal needs no belief
        init = InitialBelief(ct.init, max_belief)  # components only: B0 is listed where a planner needs it
        clock.phase = "the search for a plan"
        clock.check()
        clock.arm(PLANNER_GRACE_S)  # the planner, given the time left, stops itself and says what it did
        limits = replace(config.limits(memory_capped), time_s=clock.left())
        with make_planner(planner, ct.task, limits, model=model, **config.planner.options()) as p:
            result = p.solve_init(init)
        record = {
            "status": result.status,
            "plan": list(result.plan),
            "cost": result.cost if result.status == SOLVED else None,
            "belief_size": init.size,
            "time_s": None,
            "planner": planner,
            "message": result.message,
            "stats": {k: v for k, v in result.stats.items() if k != "time_s"},
            "warnings": list(model.warnings),
        }
        if result.status == SOLVED and not validate:  # the caller validates separately (benchmarks)
            record["valid"] = None
        elif result.status == SOLVED:
            _validate(record, model, list(result.plan), max_belief, planner, result.message, clock)
        record["time_s"] = round(time.perf_counter() - t0, 6)
        return record


def _validate(record: dict, model, plan: list, max_belief: int, planner: str, planner_message: str,
              clock) -> None:
    """The independent check of a found plan, within the run's time and memory."""
    clock.phase = "the plan's validation"
    clock.arm()  # no grace again: nothing but the alarm stops the check
    try:
        verdict = validate_conformant(model.domain, model.problem, plan, max_belief)
    except BeliefTooLarge as exc:  # even the factored check needs more worlds than allowed
        record["valid"] = None
        record["message"] = (f"not validated independently: {exc}; "
                             + (planner_message or "checked by the planner's own plan check"))
        return
    except (RunTimeLimit, MemoryError) as exc:
        record["valid"] = None
        record["validation"] = unchecked(exc)
        return
    finally:
        clock.disarm()
    if not verdict.valid:
        raise InvalidPlanError(f"{planner} returned an invalid plan: {verdict.message}")
    record["valid"] = True
    record["cost"] = verdict.cost
    if verdict.message:
        record["validation"] = verdict.message
