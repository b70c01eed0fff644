"""``proassist solve``: R's assistive behaviour and H's resulting plan."""

from __future__ import annotations

import sys

import click

from .. import api
from ..report.text import solve_text
from ..runs.config import SolveConfig
from ..runs.deadline import cut_short, run_clock
from ..runs.memory_limit import cap_run
from ..runs.records import unfinished
from . import exits
from .guard import guarded
from .html_opt import check_writable, html_option, write_page
from .options import click_options, config_from
from .output import emit, emit_json
from .progress import progress_reporter
from .warn import echo_warnings


@click.command()
@click.argument("problem", type=click.Path(dir_okay=False))
@click.option("--robot-domain", type=click.Path(dir_okay=False), help="Default: robot-domain.pddl next to PROBLEM.")
@click.option("--human-domain", type=click.Path(dir_okay=False), help="Default: human-domain.pddl next to PROBLEM.")
@click_options(SolveConfig)
@click.option("--json", "as_json", is_flag=True, help="One JSON object on stdout (docs/format.md).")
@click.option("--dump-problems", type=click.Path(file_okay=False),
              help="Write the conformant PDDL problem of each evaluated node here.")
@html_option
@guarded
def solve(problem, robot_domain, human_domain, as_json, dump_problems, html_path, **opts):
    """Find R's assistive plan and H's resulting plan for an MA-COPP PROBLEM.

    Exit codes: 0 found, 4 no assistive plan (the reason is printed),
    2 bad input, 3 a limit: H's unassisted problem hit the planner's limit, or
    the run hit --run-time-limit or --memory-limit (a plan found but not validated
    in time is printed with "valid": null), 6 it is past the planner's fixed limits
    (Conformant-FF's ff.h), 7 H's planner failed, 74 an output could not be written.
    """
    config = config_from(SolveConfig, opts)
    check_writable(html_path)
    cap_run(config.memory_limit)
    total = config.search.iterations if not config.exact else None
    with progress_reporter(total, "search") as tick:
        try:
            with run_clock(config.run_time_limit):  # reading the files counts too
                instance = api.load_instance(problem, robot_domain, human_domain, config.strict)
                rec = api.solve(instance, config, progress=tick, dump_problems=dump_problems).record
        except api.LimitReached as exc:
            if as_json:  # every key of the record, empty (the guard would print status and reason only)
                emit_json(unfinished(exc.status, str(exc)))
            raise
    echo_warnings(rec["warnings"])
    emit_json(rec) if as_json else emit(solve_text(rec))
    write_page(rec, html_path)
    if cut_short(rec):
        click.echo(f"limit: the joint plan's validation was {rec['validation']}", err=True)
        sys.exit(exits.LIMIT)
    sys.exit(exits.OK if rec["status"] == "found" else exits.NO_ASSISTANCE)
