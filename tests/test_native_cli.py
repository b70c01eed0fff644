"""`proassist conformant` with the native planner: the contract's JSON keys,
exit codes, and beliefs too large to list."""

from __future__ import annotations

import json

from click.testing import CliRunner
from conftest import BENCH, needs_shared

from proassist.cli import main

pytestmark = needs_shared  # every test runs an instance of the bench


def run(*args):
    return CliRunner().invoke(main, ["conformant", *args])


def files(name):
    return [str(BENCH / name / "domain.pddl"), str(BENCH / name / "problem.pddl")]


def test_native_is_the_default_and_its_plan_is_validated():
    res = run(*files("bt/bomb_b5-t1"), "--json")
    assert res.exit_code == 0, res.output
    rec = json.loads(res.output)
    assert {"status", "plan", "cost", "belief_size", "time_s", "planner"} <= set(rec)
    assert rec["planner"] == "native" and rec["status"] == "solved" and rec["valid"] is True
    assert rec["cost"] == 9 and rec["belief_size"] == 32


def test_satisficing_mode_on_a_belief_beyond_the_listing_cap():
    res = run(*files("bt/bomb_b20-t5"), "--mode", "satisficing", "--max-belief", "1000", "--json")
    assert res.exit_code == 0, res.output
    rec = json.loads(res.output)
    assert rec["belief_size"] == 2**20 and rec["valid"] is True
    assert rec["validation"].startswith("factored check: 21 worlds of 1048576")  # one per bomb, and one
    assert len(rec["plan"]) >= 35  # 20 dunks, and a flush before each toilet's reuse: 20 + 15


def test_a_plan_too_large_even_for_the_factored_check_is_marked_unvalidated():
    res = run(*files("bt/bomb_b20-t5"), "--mode", "satisficing", "--max-belief", "10", "--json")
    assert res.exit_code == 0, res.output
    rec = json.loads(res.output)
    assert rec["valid"] is None and "not validated independently" in rec["message"]
    plain = run(*files("bt/bomb_b20-t5"), "--mode", "satisficing", "--max-belief", "10")
    assert "checked by the planner only" in plain.output


def test_unsolvable_and_limit_exit_codes():
    assert run(*files("uts/uts_r-01")).exit_code == 1
    assert run(*files("bt/bomb_b20-t1"), "--max-expansions", "2", "--max-belief", "10").exit_code == 3
