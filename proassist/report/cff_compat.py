"""A Conformant-FF-compatible mode: ``proassist-cff -o DOMAIN -f PROBLEM`` (and
``proassist conformant --cff-output``) read what Conformant-FF reads and print
what it prints, with the same exit codes, so the cff backend can be run against
a real planner process when the original binary is not at hand.

It plans with the native planner, satisficing by default (like Conformant-FF)
or optimal on request, under proassist's semantics: unlike Conformant-FF, an
action that adds and deletes the same fact leaves it true (docs/cff-backend.md).
Like Conformant-FF it prints everything at the end, has no time limit unless
given one, and reports syntax errors on stderr with exit status 1.
"""

from __future__ import annotations

import argparse
import os
import sys
import time

from ..belief.initial import InitialBelief
from ..ground.conformant import ground_conformant
from ..pddl.errors import InputError
from ..pddl.loader import load_conformant
from ..planners import SOLVED, UNSOLVABLE, Limits, make_planner
from ..planners.cff_output import format_goal_simplified, format_plan, format_unsolvable

GIVE_UP = 3  # a limit or planner failure: no answer printed (Conformant-FF would still be running)


def cff_compatible(domain_path: str, problem_path: str, mode: str = "satisficing",
                   time_limit: float | None = None) -> int:
    """Plan and print in Conformant-FF's format; returns the exit status."""
    t0 = time.perf_counter()
    try:
        ct = ground_conformant(load_conformant(domain_path, problem_path))
        init = InitialBelief(ct.init)  # components only; never listed here
    except (InputError, RecursionError) as exc:
        sys.stderr.write(f"{exc if isinstance(exc, InputError) else 'input nested too deeply'}\n")
        return 1
    goal = ct.task.goal
    if not goal or (0, 0) in goal:  # static facts decided it, as Conformant-FF's simplification does
        sys.stdout.write(format_goal_simplified(bool(goal)))
        return 1
    with make_planner("native", ct.task, Limits(time_s=time_limit), mode=mode, workers=1) as planner:
        result = planner.solve_init(init)
    stats = [f"{time.perf_counter() - t0:7.2f} seconds total (proassist native planner, {mode})",
             f"{init.size:g} states in the initial belief"]
    if result.status == SOLVED:
        sys.stdout.write(format_plan(list(result.plan), stats))
        return 0
    if result.status == UNSOLVABLE:
        sys.stdout.write(format_unsolvable(stats))
        return 0
    sys.stderr.write(f"proassist-cff: no answer: {result.status} {result.message}\n")
    return GIVE_UP


def main(argv: list | None = None) -> None:
    """The ``proassist-cff`` console script: Conformant-FF's command line. (Here, not
    in cli/, so that it starts without loading click and the search: it runs once
    for every query.)"""
    ap = argparse.ArgumentParser(prog="proassist-cff", description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("-o", dest="domain", required=True, metavar="DOMAIN", help="operator (domain) file")
    ap.add_argument("-f", dest="problem", required=True, metavar="PROBLEM", help="fact (problem) file")
    ap.add_argument("-p", dest="path", default="", metavar="DIR", help="folder the two files are in")
    ap.add_argument("--optimal", action="store_true", help="optimal plans (A*) instead of satisficing ones")
    ap.add_argument("--time-limit", type=float, default=None, metavar="S", help="give up after S seconds")
    args = ap.parse_args(argv)
    domain, problem = (os.path.join(args.path, f) for f in (args.domain, args.problem))
    try:
        code = cff_compatible(domain, problem, "optimal" if args.optimal else "satisficing", args.time_limit)
    except KeyboardInterrupt:
        code = 130  # the statuses of cli/exits.py
    except Exception as exc:  # a bug: a message and the internal-error status, never a trace
        sys.stderr.write(f"proassist-cff: internal error: {type(exc).__name__}: {exc}\n")
        code = 70
    sys.stdout.flush()
    sys.exit(code)


if __name__ == "__main__":
    main()
