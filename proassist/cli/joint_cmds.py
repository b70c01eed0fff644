"""``proassist validate`` (a joint plan) and ``proassist evaluate`` (a given R plan)."""

from __future__ import annotations

import sys

import click

from .. import api, strict_json
from ..files import read_text
from ..pddl.errors import InputError
from ..planners.config import PlannerConfig
from ..report.text import evaluate_text, validate_text
from ..runs.config import JOINT_CHECK_PLANNER, EvaluateConfig, JointValidateConfig
from ..runs.deadline import cut_short, run_clock
from ..runs.memory_limit import cap_run
from ..validate.conformant import read_plan
from . import exits
from .guard import guarded
from .html_opt import check_writable, html_option, write_page
from .options import click_options, config_from
from .output import emit, emit_json
from .warn import echo_warnings

OPTIMAL_PLANNERS = ("reference", "native")


@click.command()
@click.argument("problem", type=click.Path(dir_okay=False))
@click.argument("joint_plan", type=click.Path(dir_okay=False))
@click.option("--robot-domain", type=click.Path(dir_okay=False))
@click.option("--human-domain", type=click.Path(dir_okay=False))
@click.option("--planner", "planner_name", type=click.Choice(OPTIMAL_PLANNERS), default=JOINT_CHECK_PLANNER,
              show_default=True, help="The optimal planner that plans H's unassisted problem anew (condition 4).")
@click_options(JointValidateConfig, exclude=("planner", "mode", "workers", "cff"))
@click.option("--json", "as_json", is_flag=True, help="The verdict and H's belief along R's part as one JSON object.")
@html_option
@guarded
def validate(problem, joint_plan, robot_domain, human_domain, planner_name, as_json, html_path, **opts):
    """Check a joint plan (the JSON 'solve --json' writes) against the four
    validity conditions of docs/format.md, with code independent of the search.

    Only its robot_plan and human_plan are taken from the JSON (and L and α as
    defaults): H's cost alone, condition 4's bound, is planned anew by an optimal
    planner whose plan the validator checks (what is trusted: that no cheaper one
    exists); k and J are computed. Exit codes: 0 valid, 1 invalid, 2 bad input,
    3 H's unassisted problem hit the time or memory limit, 7 the planner failed.
    """
    planner = PlannerConfig(planner_name, mode="optimal" if planner_name == "native" else None)
    config = config_from(JointValidateConfig, opts, planner=planner)
    check_writable(html_path)
    cap_run(config.memory_limit)
    try:
        given = strict_json.loads(read_text(joint_plan, "joint plan JSON"))
    except ValueError as exc:
        raise InputError(f"{joint_plan}: not JSON ({exc})") from None
    if not isinstance(given, dict):
        raise InputError(f"{joint_plan}: not a joint plan JSON object")
    with run_clock(config.time_limit):  # reading the files counts too
        instance = api.load_instance(problem, robot_domain, human_domain, config.strict)
        echo_warnings(instance.warnings)
        rec = api.validate_joint_plan(instance, given, config=config, source=joint_plan).record
    for note in rec["notes"]:
        click.echo(f"note: {note}", err=True)
    emit_json(rec) if as_json else emit(validate_text(rec))
    write_page(rec, html_path)
    sys.exit(exits.OK if rec["valid"] else exits.UNSOLVABLE)


@click.command()
@click.argument("problem", type=click.Path(dir_okay=False))
@click.option("--robot-plan", "plan_file", required=True, type=click.Path(dir_okay=False),
              help="R's actions, one a line ('(act a b)').")
@click.option("--robot-domain", type=click.Path(dir_okay=False))
@click.option("--human-domain", type=click.Path(dir_okay=False))
@click_options(EvaluateConfig)
@click.option("--json", "as_json", is_flag=True)
@html_option
@guarded
def evaluate(problem, plan_file, robot_domain, human_domain, as_json, html_path, **opts):
    """Replay R's plan: H's belief after each step, her best plan and cost from it.

    Exit codes: 0 the joint plan is valid, 1 it is not, 2 bad input, 3 a limit
    (H's unassisted problem, --run-time-limit, --memory-limit; a validation cut
    short leaves "valid": null), 7 H's planner failed.
    """
    config = config_from(EvaluateConfig, opts)
    check_writable(html_path)
    cap_run(config.memory_limit)
    plan = read_plan(read_text(plan_file, "robot plan"))
    with run_clock(config.run_time_limit):  # reading the files counts too
        out = api.evaluate(api.load_instance(problem, robot_domain, human_domain, config.strict), plan,
                           config).record
    echo_warnings(out["warnings"])
    emit_json(out) if as_json else emit(evaluate_text(out))
    write_page(out, html_path)
    sys.exit(exits.LIMIT if cut_short(out) else exits.OK if out["valid"] else exits.UNSOLVABLE)
