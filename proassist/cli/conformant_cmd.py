"""``proassist conformant``: H's conformant planning problem on its own."""

from __future__ import annotations

import json
import sys

import click

from .. import api
from ..pddl import file_kind
from ..pddl.errors import InputError
from ..planners import EXCEEDS_PLANNER, FAILED, LIMIT, SOLVED
from ..report.text import conformant_text
from ..runs.cff_compat import cff_compatible
from ..runs.config import ConformantConfig
from . import exits
from .guard import guarded
from .memory_limit import cap_memory, default_gib
from .options import click_options, config_from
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

    Exit codes: 0 plan, 1 unsolvable, 2 bad input, 3 limit reached,
    6 past the planner's fixed limits (Conformant-FF's ff.h)
    (with --cff-output, Conformant-FF's: see docs/cff-backend.md).
    """
    config = config_from(ConformantConfig, opts)
    domain, problem = _files(files, domain_opt, problem_opt)
    capped = cap_memory(default_gib() if config.memory_limit is None else config.memory_limit)
    if cff_output:
        sys.exit(cff_compatible(domain, problem, config.planner.mode or "satisficing", config.time_limit,
                                config.strict))
    rec = api.plan_conformant(api.load_conformant_problem(domain, problem, config.strict), config,
                              memory_capped=capped).record
    echo_warnings(rec["warnings"])
    if plan_out and rec["status"] == SOLVED:
        with open(plan_out, "w") as fh:
            fh.write("".join(a + "\n" for a in rec["plan"]))
    click.echo(json.dumps(rec) if as_json else conformant_text(rec))
    status = rec["status"]
    sys.exit(exits.OK if status == SOLVED else exits.LIMIT if status in (LIMIT, FAILED)
             else exits.EXCEEDS_PLANNER if status == EXCEEDS_PLANNER else exits.UNSOLVABLE)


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

