"""Time and memory limits that hold for a whole run (issue 23: D6, D7, D17): parsing,
grounding, listing beliefs and the final validation count, not only the planner's
search; a validation cut short leaves the plan printed and marked unchecked."""

from __future__ import annotations

import json
import subprocess
import sys
import time

import pytest
from click.testing import CliRunner

from proassist.cli import exits, main
from proassist.experiments.results import read_lines

from conftest import BENCH, REPO, needs_shared

BOMB = BENCH / "bt" / "bomb_b5-t1" if BENCH else None  # read by the tests that need the data only
TOY = str(REPO / "tests" / "data" / "toy" / "p.pddl")
LONG_SOLVE = str(REPO / "pddl" / "usar" / "p05.pddl")  # with 10^6 iterations: minutes


def run(*args):
    return CliRunner().invoke(main, [str(a) for a in args], catch_exceptions=False)


def proassist(*args, timeout=120):
    t0 = time.monotonic()
    p = subprocess.run([sys.executable, "-m", "proassist", *map(str, args)], capture_output=True, text=True,
                       timeout=timeout)
    return p, time.monotonic() - t0


def many_objects(tmp_path, n: int = 2000) -> str:
    """bomb_b5-t1 with n more bombs and n more toilets: 4·10^6 ground dunks, minutes of grounding."""
    text = (BOMB / "problem.pddl").read_text()
    text = text.replace("toilet1 - toilet)", "toilet1 " + " ".join(f"t{i}" for i in range(n)) + " - toilet "
                        + " ".join(f"x{i}" for i in range(n)) + " - bomb)")
    text = text.replace("(nclogged toilet1)", "(nclogged toilet1) " + " ".join(f"(nclogged t{i})" for i in range(n)))
    path = tmp_path / "big.pddl"
    path.write_text(text)
    return str(path)


@needs_shared
def test_conformant_time_limit_covers_grounding(tmp_path):
    """D7: --time-limit 5 took 78 s on a problem with a few thousand extra objects."""
    p, wall = proassist("conformant", BOMB / "domain.pddl", many_objects(tmp_path), "--time-limit", "3", "--json")
    assert p.returncode == exits.LIMIT, p.stderr
    rec = json.loads(p.stdout)
    assert rec == {"status": "limit", "reason": "the run time limit of 3 s was reached during grounding"}
    assert wall < 3 + 15  # the interpreter's start and exit on a loaded machine; not the minutes of grounding


def _slow(*args, **kwargs):
    while True:  # a check that would never finish
        time.sleep(0.01)


@needs_shared
def test_a_conformant_plan_whose_check_is_cut_short_is_printed_unchecked(monkeypatch):
    """D17: after the search, the check ran on past 300 s and 4.3 GB, and the user got nothing."""
    monkeypatch.setattr("proassist.runs.conformant.validate_conformant", _slow)
    t0 = time.monotonic()
    r = run("conformant", BOMB / "domain.pddl", BOMB / "problem.pddl", "--time-limit", "2", "--json")
    assert time.monotonic() - t0 < 10
    assert r.exit_code == exits.LIMIT
    rec = json.loads(r.stdout)
    assert rec["status"] == "solved" and len(rec["plan"]) == 9 and rec["valid"] is None
    assert rec["validation"] == "not finished within the run time limit of 2 s: the plan is unchecked"
    text = run("conformant", BOMB / "domain.pddl", BOMB / "problem.pddl", "--time-limit", "2")
    assert text.exit_code == exits.LIMIT and "the plan is unchecked" in text.stdout and "(flush toilet1)" in text.stdout


@needs_shared
def test_a_conformant_check_that_runs_out_of_memory_leaves_the_plan_unchecked(monkeypatch):
    def exhausted(*args, **kwargs):
        raise MemoryError

    monkeypatch.setattr("proassist.runs.conformant.validate_conformant", exhausted)
    r = run("conformant", BOMB / "domain.pddl", BOMB / "problem.pddl", "--json")
    rec = json.loads(r.stdout)
    assert r.exit_code == exits.LIMIT and rec["valid"] is None and "out of memory" in rec["validation"]


def test_solve_run_time_limit_stops_the_search_with_a_limit():
    p, wall = proassist("solve", LONG_SOLVE, "-m", "1000000", "--run-time-limit", "2", "--json")
    assert p.returncode == exits.LIMIT, p.stderr
    rec = json.loads(p.stdout)
    assert rec["status"] == "limit" and rec["reason"] == "the run time limit of 2 s was reached during R's search"
    assert wall < 2 + 15


def test_a_joint_plan_whose_validation_is_cut_short_is_printed_unchecked(monkeypatch):
    monkeypatch.setattr("proassist.runs.solve.JointValidator.validate", _slow)
    r = run("solve", TOY, "-m", "300", "--run-time-limit", "3", "--json")
    assert r.exit_code == exits.LIMIT
    rec = json.loads(r.stdout)
    assert rec["status"] == "found" and rec["valid"] is None and len(rec["robot_plan"]) == 4
    assert rec["human_cost"] == 1 and rec["validation"].startswith("not finished within the run time limit of 3 s")


def test_evaluate_run_time_limit_and_its_unchecked_validation(monkeypatch, tmp_path):
    plan = tmp_path / "r.plan"
    plan.write_text("(move hall b)\n(pick medkit b)\n(move b hall)\n(show)\n")
    monkeypatch.setattr("proassist.runs.evaluate.JointValidator.validate", _slow)
    r = run("evaluate", TOY, "--robot-plan", plan, "--run-time-limit", "3", "--json")
    assert r.exit_code == exits.LIMIT
    rec = json.loads(r.stdout)
    assert rec["valid"] is None and rec["human_cost"] == 1 and "the plan is unchecked" in rec["validation"]


def huge_belief(tmp_path, unknowns: int = 28) -> str:
    """The toy with 2^unknowns states in H's initial belief (unknown atoms nothing reads)."""
    folder = REPO / "tests" / "data" / "toy"
    human = (folder / "human-domain.pddl").read_text()
    human = human.replace("(:predicates", "(:predicates (noise ?r - room)", 1)
    robot = (folder / "robot-domain.pddl").read_text().replace("(:predicates", "(:predicates (noise ?r - room)", 1)
    problem = (folder / "p.pddl").read_text()
    rooms = " ".join(f"n{i}" for i in range(unknowns))
    problem = problem.replace("(:objects a b - room)", f"(:objects a b {rooms} - room)")
    problem = problem.replace("(oneof (at medkit a) (at medkit b))", "(oneof (at medkit a) (at medkit b)) "
                              + " ".join(f"(unknown (noise n{i}))" for i in range(unknowns)))
    for name, text in (("robot-domain.pddl", robot), ("human-domain.pddl", human), ("p.pddl", problem)):
        (tmp_path / name).write_text(text)
    return str(tmp_path / "p.pddl")


def test_solve_memory_limit_ends_a_huge_belief_in_a_limit(tmp_path):
    """D6: a 2^60 belief with --max-belief raised reached 6 GiB in 15 s; solve had no cap."""
    problem = huge_belief(tmp_path)
    p, wall = proassist("solve", problem, "--max-belief", "2000000000", "--memory-limit", "0.5", "--json",
                        timeout=300)
    assert p.returncode == exits.LIMIT, p.stderr[-2000:]
    assert json.loads(p.stdout) == {"status": "limit", "reason": p.stderr.strip().removeprefix("limit: ")}
    assert "out of memory" in p.stderr and "Traceback" not in p.stderr


def test_batch_caps_each_run(tmp_path):
    problem = huge_belief(tmp_path)
    out = tmp_path / "r.jsonl"
    p, _ = proassist("batch", problem, "--max-belief", "2000000000", "--memory-limit", "0.5", "--out", out,
                     timeout=300)
    assert p.returncode == exits.RUNS_FAILED, p.stderr
    (line,) = read_lines(str(out))[0]
    assert line["status"] == "error" and line["reason"] == "out of memory"


@pytest.mark.parametrize("command", ["solve", "batch"])
def test_the_limits_are_options_of_solve_and_batch(command):
    r = run(command, "--help")
    assert "--run-time-limit" in r.stdout and "--memory-limit" in r.stdout


def test_validate_time_limit_covers_grounding(tmp_path):
    """Found by scripts/fuzz_cli.py: validate's --time-limit bounded only H's planner,
    so 30,000 more rooms kept it grounding for as long as anyone waited."""
    folder = REPO / "tests" / "data" / "toy"
    for name in ("robot-domain.pddl", "human-domain.pddl"):
        (tmp_path / name).write_text((folder / name).read_text())
    rooms = " ".join(f"z{i}" for i in range(30000))
    (tmp_path / "p.pddl").write_text((folder / "p.pddl").read_text().replace("(:objects a b - room)",
                                                                           f"(:objects a b {rooms} - room)"))
    joint = tmp_path / "j.json"
    joint.write_text(json.dumps({"robot_plan": [], "human_plan": []}))
    p, wall = proassist("validate", tmp_path / "p.pddl", joint, "--time-limit", "2", "--json")
    assert p.returncode == exits.LIMIT, p.stderr
    assert json.loads(p.stdout) == {"status": "limit",
                                    "reason": "the run time limit of 2 s was reached during grounding"}
    assert wall < 2 + 15
