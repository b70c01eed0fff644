"""``proassist validate-conformant``: check a plan on every state of the belief."""

from __future__ import annotations

import sys

import click

from .. import api
from ..files import read_text
from ..runs.config import ValidateConfig
from ..validate.conformant import read_plan
from . import exits
from .guard import guarded
from .options import click_options, config_from
from .output import emit
from .warn import echo_warnings


@click.command("validate-conformant")
@click.argument("domain", type=click.Path(dir_okay=False))
@click.argument("problem", type=click.Path(dir_okay=False))
@click.argument("planfile", type=click.Path(dir_okay=False))
@click_options(ValidateConfig)
@guarded
def validate_conformant(domain, problem, planfile, **opts):
    """Validate PLANFILE as a conformant plan for DOMAIN PROBLEM.

    PLANFILE: one action a line, '(act a b)' or 'act a b', 'N:' prefixes and
    ';' comments allowed. Exit codes: 0 valid, 1 invalid, 2 bad input.
    """
    config = config_from(ValidateConfig, opts)
    problem = api.load_conformant_problem(domain, problem, config.strict)
    echo_warnings(problem.warnings)
    plan = read_plan(read_text(planfile, "plan"))
    verdict = api.validate_conformant_plan(problem, plan, config)
    if verdict.valid:
        how = verdict.message or f"checked on {verdict.states} states"
        emit(f"valid: {len(plan)} steps, cost {verdict.cost:g}, {how}")
        sys.exit(exits.OK)
    emit(f"invalid: {verdict.message}")
    sys.exit(exits.UNSOLVABLE)

