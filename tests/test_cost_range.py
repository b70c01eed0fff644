"""Action costs are 0 or normal doubles up to 1e290 (proassist/pddl/costs.py), and
the parser, the grounder, the task file and the native planner agree on it: a
cost outside the range is a located input error (exit 2), never an internal error
(the planner refusing to start) or an answer with inf or NaN in its JSON."""

from __future__ import annotations

import json
import math
import re
import subprocess
import sys

import pytest
from click.testing import CliRunner

from proassist.cli import main
from proassist.ground.task import TRUE_DNF, CondEffect, GroundAction, Task
from proassist.pddl.costs import MAX_COST, MIN_COST, cost_error
from proassist.planners.native.planner import planner_binary
from proassist.planners.native.taskfile import write_task

DOMAIN = """(define (domain c)
 (:requirements :action-costs)
 (:predicates (p) (q))
 (:functions (total-cost) (price))
 (:action a :parameters () :effect (and (p) (increase (total-cost) {a})))
 (:action b :parameters () :precondition (p) :effect (and (q) (increase (total-cost) {b}))))
"""
PROBLEM = "(define (problem c1) (:domain c) (:init (= (price) {price})) (:goal (q)) (:metric minimize (total-cost)))\n"
COL_A = DOMAIN.splitlines()[4].index("{a}") + 1  # where action a's amount starts


def conformant(tmp_path, a="1", b="1", price="1"):
    d, p = tmp_path / "d.pddl", tmp_path / "p.pddl"
    d.write_text(DOMAIN.replace("{a}", a).replace("{b}", b))
    p.write_text(PROBLEM.replace("{price}", price))
    try:
        runner = CliRunner(mix_stderr=False)  # click < 8.2
    except TypeError:
        runner = CliRunner()
    return runner.invoke(main, ["conformant", str(d), str(p), "--json"]), str(d), str(p)


@pytest.mark.parametrize("amount, message", [
    ("1e-320", "action costs must be 0 or at least 2.2250738585072014e-308"),  # subnormal
    ("4e-324", "action costs must be 0 or at least"),  # the smallest subnormal
    ("1e308", "action costs must be at most 1e290"),
    ("1e291", "action costs must be at most 1e290"),
    ("-1", "action costs must not be negative"),
    ("1e-400", "'1e-400' is too close to 0 for a double"),  # would be read as 0
])
def test_a_literal_cost_out_of_range_is_a_located_input_error(tmp_path, amount, message):
    r, d, _ = conformant(tmp_path, a=amount)
    assert r.exit_code == 2, r.output
    assert r.stderr.startswith(f"{d}:5:{COL_A}: ") and message in r.stderr, r.stderr
    assert json.loads(r.stdout) == {"status": "error", "reason": r.stderr.strip()}  # --json: one object


@pytest.mark.parametrize("price, message", [
    ("1e-320", "action 'a': action costs must be 0 or at least"),
    ("-5", "action 'a': action costs must not be negative, found (price) = -5.0 in :init"),
    ("1e300", "action 'a': action costs must be at most 1e290"),
])
def test_a_function_value_out_of_range_is_refused_where_it_is_used_as_a_cost(tmp_path, price, message):
    r, d, _ = conformant(tmp_path, a="(price)", price=price)
    assert r.exit_code == 2, r.output
    assert r.stderr.startswith(f"{d}:5:{COL_A}: ") and message in r.stderr, r.stderr


def test_increases_that_add_up_past_the_range_are_refused_at_the_action(tmp_path):
    r, d, _ = conformant(tmp_path, a="1e290) (increase (total-cost) 1e290")
    assert r.exit_code == 2, r.output
    assert re.match(rf"{re.escape(d)}:5:\d+: action 'a' with no parameters: action costs must be at most 1e290, "
                    r"found 2e\+290, the sum of its increases", r.stderr.replace(" (so that sums of costs stay "
                                                                               "finite)", "")), r.stderr


@pytest.mark.parametrize("a, b", [("2.2250738585072014e-308", "1"), ("1e290", "1e290"), ("0", "0"), ("-0", "0.5")])
def test_costs_at_the_edges_plan_and_the_json_stays_finite(tmp_path, a, b):
    r, _, _ = conformant(tmp_path, a=a, b=b)
    assert r.exit_code == 0, r.output
    rec = json.loads(r.stdout, parse_constant=lambda c: pytest.fail(f"{c} in the JSON"))
    assert rec["status"] == "solved" and rec["valid"] is True and rec["plan"] == ["(a)", "(b)"]
    assert rec["cost"] == float(a) + float(b) and math.isfinite(rec["cost"])


def test_the_task_file_and_the_planner_apply_the_same_rule(tmp_path):
    """Every cost the writer accepts, the planner reads back exactly; the writer
    refuses the doubles just outside the range, and so does the planner's reader."""
    inside = [0.0, MIN_COST, 1.5, 3e-300, MAX_COST, math.nextafter(MAX_COST, 0)]
    outside = [math.nextafter(MIN_COST, 0), 5e-324, math.nextafter(MAX_COST, math.inf), math.inf, -1.0, math.nan]
    for cost in inside + outside:
        assert (cost_error(cost) is None) == (cost in inside), cost
    for cost in inside:
        task = Task(["(p)"], [("p", ())], [GroundAction("(a)", TRUE_DNF, (CondEffect(0, 0, 1, 0),), cost)], ((1, 0),))
        path = tmp_path / "t.txt"
        write_task(task, str(path))
        p = subprocess.run([planner_binary(), str(path)], input="query 1\nstates 1\n0\nend\nquit\n",
                           capture_output=True, text=True, timeout=30)
        assert p.returncode == 0, p.stdout
        assert float(p.stdout.splitlines()[1].split("cost=")[1].split()[0]) == cost
    for cost in outside:
        task = Task(["(p)"], [("p", ())], [GroundAction("(a)", TRUE_DNF, (), cost)], ((1, 0),))
        with pytest.raises(ValueError, match="action costs must"):
            write_task(task, str(tmp_path / "bad.txt"))
        (tmp_path / "bad.txt").write_text(f"proassist-task 1\nfluents 1\nfluent (p)\nactions 1\naction {cost!r} (a)\n"
                                          "pre 1 0 0\neffects 0\ngoal 1 1 0\nend\n")
        p = subprocess.run([planner_binary(), str(tmp_path / "bad.txt")], input="quit\n", capture_output=True,
                           text=True, timeout=30)
        assert p.returncode == 2 and p.stdout.startswith("error task line 5: "), (cost, p.stdout)


def test_the_cli_in_its_own_process_exits_2_not_70(tmp_path):
    d, p = tmp_path / "d.pddl", tmp_path / "p.pddl"
    d.write_text(DOMAIN.replace("{a}", "1e-320").replace("{b}", "1"))
    p.write_text(PROBLEM.replace("{price}", "1"))
    r = subprocess.run([sys.executable, "-m", "proassist", "conformant", str(d), str(p), "--json"],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and f"{d}:5:{COL_A}: " in r.stderr, r.stderr
    assert json.loads(r.stdout)["status"] == "error"
