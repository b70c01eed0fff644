"""``proassist solve``: R's assistive behaviour and H's resulting plan."""

from __future__ import annotations

import json
import sys

import click

from .. import api
from ..planners import EXCEEDS_PLANNER
from ..report.text import solve_text
from ..runs.config import SolveConfig
from . import exits
from .guard import guarded
from .html_opt import check_writable, html_option, write_page
from .options import click_options, config_from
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
    2 bad input, 3 H's unassisted problem hit the planner's limit,
    6 it is past the planner's fixed limits (Conformant-FF's ff.h).
    """
    config = config_from(SolveConfig, opts)
    check_writable(html_path)
    total = config.search.iterations if not config.exact else None
    with progress_reporter(total, "search") as tick:
        try:
            instance = api.load_instance(problem, robot_domain, human_domain, config.strict)
            rec = api.solve(instance, config, progress=tick, dump_problems=dump_problems).record
        except api.LimitReached as exc:
            beyond = exc.status == EXCEEDS_PLANNER
            click.echo(f"{'error' if beyond else 'limit'}: {exc}", err=True)
            sys.exit(exits.EXCEEDS_PLANNER if beyond else exits.LIMIT)
    echo_warnings(rec["warnings"])
    click.echo(json.dumps(rec) if as_json else solve_text(rec))
    write_page(rec, html_path)
    sys.exit(exits.OK if rec["status"] == "found" else exits.NO_ASSISTANCE)
