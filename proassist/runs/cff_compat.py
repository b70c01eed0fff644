"""The Conformant-FF-compatible mode, ``proassist conformant --cff-output -o DOMAIN
-f PROBLEM``: it reads what Conformant-FF reads and prints what it prints, with the
same exit codes, so the cff backend can be run against a real planner process when
the original binary is not at hand (docs/cff-backend.md: a two-line wrapper script).

It plans with the native planner, satisficing by default (like Conformant-FF)
or optimal on request, under proassist's semantics: unlike Conformant-FF, an
action that adds and deletes the same fact leaves it true (docs/cff-backend.md).
Like Conformant-FF it prints everything at the end and reports syntax errors on
stderr with exit status 1. Unlike it, it stops at the command's --time-limit and
then prints nothing on stdout and exits 3 (the backend kills a run at its own
limit first, and reads either as a limit).
"""

from __future__ import annotations

import sys
import time

from ..belief.initial import InitialBelief
from ..ground.conformant import ground_conformant
from ..pddl.errors import InputError
from ..pddl.loader import load_conformant
from ..planners import SOLVED, UNSOLVABLE, Limits, make_planner
from ..planners.cff.output import format_goal_simplified, format_plan, format_unsolvable
from .conformant import PLANNER_GRACE_S
from .deadline import run_clock

GIVE_UP = 3  # a limit or planner failure: no answer printed (Conformant-FF would still be running)


def cff_compatible(domain_path: str, problem_path: str, mode: str = "satisficing",
                   time_limit: float | None = None, strict: bool = False) -> int:
    """Plan and print in Conformant-FF's format; returns the exit status."""
    t0 = time.perf_counter()
    with run_clock(time_limit) as clock:  # the whole run's, like conformant's
        try:
            model = load_conformant(domain_path, problem_path, strict)
            sys.stderr.writelines(f"warning: {w}\n" for w in model.warnings)
            ct = ground_conformant(model)
            init = InitialBelief(ct.init)  # components only; never listed here
        except (InputError, RecursionError) as exc:
            sys.stderr.write(f"{exc if isinstance(exc, InputError) else 'input nested too deeply'}\n")
            return 1
        goal = ct.task.goal
        if goal in ((), ((0, 0),)):  # static facts decided it, as Conformant-FF's simplification does
            sys.stdout.write(format_goal_simplified(bool(goal)))
            return 1
        clock.phase = "the search for a plan"
        clock.check()
        clock.arm(PLANNER_GRACE_S)
        with make_planner("native", ct.task, Limits(time_s=clock.left()), mode=mode, workers=1) as planner:
            result = planner.solve_init(init)
    stats = [f"{time.perf_counter() - t0:7.2f} seconds total (proassist native planner, {mode})",
             f"{init.size:g} states in the initial belief"]
    if result.status == SOLVED:
        sys.stdout.write(format_plan(list(result.plan), stats))
        return 0
    if result.status == UNSOLVABLE:
        sys.stdout.write(format_unsolvable(stats))
        return 0
    sys.stderr.write(f"proassist conformant --cff-output: no answer: {result.status} {result.message}\n")
    return GIVE_UP

