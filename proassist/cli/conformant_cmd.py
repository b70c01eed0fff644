"""``proassist conformant``: H's conformant planning problem on its own."""

from __future__ import annotations

import json
import sys

import click

from ..pddl import file_kind
from ..pddl.errors import InputError
from ..planners import DEFAULT_PLANNER, FAILED, LIMIT, PLANNERS, SOLVED, Limits
from ..report.cff_compat import cff_compatible
from ..report.conformant_run import run_conformant
from . import exits
from .guard import guarded
from .memory_limit import cap_memory, default_gib
from .planner_opts import cff_option, planner_options


@click.command()
@click.argument("files", nargs=-1, type=click.Path(dir_okay=False))
@click.option("-o", "domain_opt", type=click.Path(dir_okay=False), help="Domain file (Conformant-FF style).")
@click.option("-f", "problem_opt", type=click.Path(dir_okay=False), help="Problem file (Conformant-FF style).")
@click.option("--planner", type=click.Choice(PLANNERS), default=DEFAULT_PLANNER, show_default=True)
@cff_option
@click.option("--mode", type=click.Choice(("optimal", "satisficing")), default=None,
              help="native planner: optimal costs (A*, the default) or a fast plan (greedy, FF heuristic; "
                   "the default with --cff-output).")
@click.option("--workers", type=int, default=1, show_default=True, help="native planner: worker processes.")
@click.option("--time-limit", type=float, default=60.0, show_default=True, help="Seconds for the search.")
@click.option("--max-expansions", type=int, default=None, help="Stop after this many expanded beliefs.")
@click.option("--max-belief", type=int, default=1_000_000, show_default=True,
              help="List at most this many initial states (reference planner, validator); the native "
                   "planner takes larger beliefs as constraints, and its plan is then checked by its own "
                   "exact check only.")
@click.option("--memory-limit", type=float, default=None, metavar="GIB",
              help="Cap the process's memory at GIB GiB (default: 3/4 of the physical memory); a search "
                   "that reaches it ends in a memory limit, exit 3. 0: no cap (the reference planner "
                   "then stops at 2·10^6 stored beliefs instead).")
@click.option("--json", "as_json", is_flag=True, help="One JSON object on stdout.")
@click.option("--plan-out", type=click.Path(dir_okay=False), help="Also write the plan here, one action a line.")
@click.option("--cff-output", is_flag=True,
              help="Behave like Conformant-FF: its output format and exit codes (0 plan or proven unsolvable, "
                   "1 goal simplified or syntax error); native planner, satisficing unless --mode optimal.")
@guarded
def conformant(files, domain_opt, problem_opt, planner, cff, mode, workers, time_limit, max_expansions, max_belief,
               memory_limit, as_json, plan_out, cff_output):
    """Find a conformant plan: DOMAIN PROBLEM, or -o DOMAIN -f PROBLEM.

    Exit codes: 0 plan, 1 unsolvable, 2 bad input, 3 limit reached
    (with --cff-output, Conformant-FF's: see docs/cff-backend.md).
    """
    domain, problem = _files(files, domain_opt, problem_opt)
    capped = cap_memory(default_gib() if memory_limit is None else memory_limit)
    if cff_output:
        sys.exit(cff_compatible(domain, problem, mode or "satisficing", time_limit))
    # under a real cap, stored beliefs need no proxy limit (a compact one holds 4 bytes a state)
    limits = Limits(time_s=time_limit, expansions=max_expansions,
                    max_beliefs=None if capped else Limits.max_beliefs)
    options = planner_options(planner, cff, mode=mode or "optimal", workers=workers)
    rec = run_conformant(domain, problem, planner, limits, max_belief, **options)
    if plan_out and rec["status"] == SOLVED:
        with open(plan_out, "w") as fh:
            fh.write("".join(a + "\n" for a in rec["plan"]))
    if as_json:
        click.echo(json.dumps(rec))
    else:
        _print(rec)
    status = rec["status"]
    sys.exit(exits.OK if status == SOLVED else exits.LIMIT if status in (LIMIT, FAILED) else exits.UNSOLVABLE)


def _files(files, domain_opt, problem_opt):
    given = list(files)
    domain, problem = domain_opt, problem_opt
    if domain is None and given:
        domain = given.pop(0)
    if problem is None and given:
        problem = given.pop(0)
    if given or domain is None or problem is None:
        raise InputError("give a domain and a problem: 'proassist conformant DOMAIN PROBLEM' or '-o DOMAIN -f PROBLEM'")
    if file_kind(domain) == "problem" and file_kind(problem) == "domain":
        domain, problem = problem, domain  # given the other way round; the contents tell
    return domain, problem


def _print(rec: dict) -> None:
    if rec["status"] == SOLVED:
        n = len(rec["plan"])
        checked = ("checked by the planner only: " + rec["message"] if not rec.get("valid") else
                   "validated, " + rec["validation"] if rec.get("validation") else "validated on every state")
        click.echo(f"plan: {n} step{'s' if n != 1 else ''}, cost {rec['cost']:g} ({checked})")
        for i, a in enumerate(rec["plan"], 1):
            click.echo(f"  {i:3d}. {a}")
    elif rec["status"] == LIMIT:
        click.echo(f"no answer: {rec['message'] or 'limit reached'}")
    else:
        click.echo(f"{rec['status']}: {rec['message']}")
    extra = ", ".join(f"{k} {v}" for k, v in rec["stats"].items() if k != "belief_size")
    click.echo(f"belief: {rec['belief_size']} states; planner: {rec['planner']}; "
               f"time: {rec['time_s']:.3f} s" + (f"; {extra}" if extra else ""))
