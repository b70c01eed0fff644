"""``proassist conformant``: H's conformant planning problem on its own."""

from __future__ import annotations

import sys

import click

from .. import api
from ..files import write_text
from ..pddl import file_kind
from ..pddl.errors import InputError
from ..planners import EXCEEDS_PLANNER, FAILED, LIMIT, SOLVED, UNSOLVABLE
from ..report.text import conformant_text
from ..runs.cff_compat import cff_compatible
from ..runs.config import ConformantConfig
from ..runs.deadline import cut_short, run_clock
from ..runs.memory_limit import cap_run
from . import exits
from .guard import guarded
from .options import click_options, config_from
from .output import emit, emit_json
from .warn import echo_warnings


@click.command()
@click.argument("files", nargs=-1, type=click.Path(dir_okay=False))
@click.option("-o", "domain_opt", type=click.Path(dir_okay=False), help="Domain file (Conformant-FF style).")
@click.option("-f", "problem_opt", type=click.Path(dir_okay=False), help="Problem file (Conformant-FF style).")
@click_options(ConformantConfig)
@click.option("--json", "as_json", is_flag=True, help="One JSON object on stdout.")
@click.option("--plan-out", type=click.Path(dir_okay=False), help="Also write the plan here, one action a line.")
@click.option("--cff-output", is_flag=True,
              help="Behave like Conformant-FF: its output format and exit codes (0 plan or proven unsolvable, "
                   "1 goal simplified or syntax error); native planner, satisficing unless --mode optimal.")
@guarded
def conformant(files, domain_opt, problem_opt, as_json, plan_out, cff_output, **opts):
    """Find a conformant plan: DOMAIN PROBLEM, or -o DOMAIN -f PROBLEM.

    Exit codes: 0 plan, 1 unsolvable, 2 bad input, 3 limit reached (also: a plan
    printed unchecked, its validation cut short), 6 past the planner's fixed limits
    (Conformant-FF's ff.h), 7 H's planner failed, 74 an output could not be written
    (with --cff-output, Conformant-FF's: see docs/cff-backend.md).
    """
    config = config_from(ConformantConfig, opts)
    domain, problem = _files(files, domain_opt, problem_opt)
    capped = cap_run(config.memory_limit)
    if cff_output:
        sys.exit(cff_compatible(domain, problem, config.planner.mode or "satisficing", config.time_limit,
                                config.strict))
    with run_clock(config.time_limit):  # reading the files counts too
        rec = api.plan_conformant(api.load_conformant_problem(domain, problem, config.strict), config,
                                  memory_capped=capped).record
    echo_warnings(rec["warnings"])
    emit_json(rec) if as_json else emit(conformant_text(rec))
    status = rec["status"]
    if status == SOLVED and plan_out:  # after the answer is printed: a file that fails loses no plan
        write_text(plan_out, "".join(a + "\n" for a in rec["plan"]))
    if status == FAILED:
        click.echo(f"error: H's planner failed: {rec['message']}", err=True)
    sys.exit(EXITS.get(status, exits.LIMIT) if not cut_short(rec) else exits.LIMIT)


EXITS = {SOLVED: exits.OK, UNSOLVABLE: exits.UNSOLVABLE, LIMIT: exits.LIMIT, FAILED: exits.PLANNER_FAILED,
         EXCEEDS_PLANNER: exits.EXCEEDS_PLANNER}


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

