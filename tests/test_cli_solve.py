"""The solve / validate / evaluate commands: contract keys, exit codes, outputs."""

from __future__ import annotations

import json
import os

from click.testing import CliRunner
from conftest import REPO

from proassist.belief.initial import InitialBelief
from proassist.cli import exits, main
from proassist.ground.conformant import ground_conformant
from proassist.pddl.loader import load_conformant

TOY = str(REPO / "tests" / "data" / "toy" / "p.pddl")
SOLVE_KEYS = {"status", "reason", "robot_plan", "human_plan", "unassisted_cost", "human_cost", "decrease_pct",
              "k", "joint_length", "objective", "alpha", "iterations", "time_s", "steps", "valid"}


def run(*args):
    return CliRunner().invoke(main, list(args), catch_exceptions=False)


def test_solve_json_has_the_contract_keys_and_validates(tmp_path):
    r = run("solve", TOY, "--json", "--iterations", "500")
    assert r.exit_code == exits.OK
    rec = json.loads(r.stdout)
    assert SOLVE_KEYS <= rec.keys()
    assert rec["status"] == "found" and rec["valid"] is True
    for st in rec["steps"]:
        assert {"action", "observation", "belief_size", "learned"} <= st.keys()
    assert [st["belief_size"] for st in rec["steps"]] == [2, 3, 3, 1]  # hand-computed in test_search
    path = tmp_path / "joint.json"
    path.write_text(r.stdout)
    v = run("validate", TOY, str(path))
    assert v.exit_code == exits.OK and v.output.startswith("valid")


def test_validate_rejects_a_tampered_joint_plan(tmp_path):
    rec = json.loads(run("solve", TOY, "--json", "--iterations", "500").stdout)
    rec["robot_plan"] = rec["robot_plan"][:-1]  # without the display H cannot trust the wagon
    path = tmp_path / "joint.json"
    path.write_text(json.dumps(rec))
    v = run("validate", TOY, str(path))
    assert v.exit_code == exits.UNSOLVABLE
    assert "(2)" in v.output
    bad = tmp_path / "bad.json"
    bad.write_text("{not json")
    assert run("validate", TOY, str(bad)).exit_code == exits.BAD_INPUT


def test_solve_text_output_and_no_progress_bar_off_a_terminal():
    r = CliRunner().invoke(main, ["solve", TOY, "--iterations", "300"])
    assert r.exit_code == exits.OK
    assert "R's part (4 actions, k = 4)" in r.stdout
    assert "H's cost alone" in r.stdout and "75.0%" in r.stdout
    assert r.stderr == ""


def test_no_assistance_exits_4_with_a_reason():
    r = run("solve", TOY, "--budget", "4", "--exact", "--json")  # the fetch needs k = 4, L = 4 allows 3
    assert r.exit_code == exits.NO_ASSISTANCE
    rec = json.loads(r.stdout)
    assert rec["status"] == "none" and "exhaustive" in rec["reason"] and rec["valid"] is False


def test_bad_input_exits_2_with_a_location(write):
    d = os.path.dirname(TOY)
    prob = write("p.pddl", open(TOY).read().replace("(at medkit b))", "(at medkit b)"))
    r = CliRunner().invoke(main, ["solve", prob, "--robot-domain", os.path.join(d, "robot-domain.pddl"),
                                                  "--human-domain", os.path.join(d, "human-domain.pddl")])
    assert r.exit_code == exits.BAD_INPUT
    assert r.stderr.startswith(prob + ":") and "Traceback" not in r.stderr
    r = CliRunner().invoke(main, ["solve", str(REPO / "README.md")])
    assert r.exit_code == exits.BAD_INPUT and "no robot domain" in r.stderr


def test_dump_problems_writes_readable_conformant_problems(tmp_path):
    out = tmp_path / "dump"
    r = run("solve", TOY, "--iterations", "200", "--dump-problems", str(out))
    assert r.exit_code == exits.OK
    files = sorted(os.listdir(out))
    assert "domain.pddl" in files and len(files) > 5
    # each problem is a valid conformant problem; its belief size is what the planner saw
    for name in files[1:4]:
        ct = ground_conformant(load_conformant(str(out / "domain.pddl"), str(out / name)))
        assert InitialBelief(ct.init).size >= 1


def test_evaluate_replays_a_robot_plan(tmp_path):
    plan = tmp_path / "r.plan"
    plan.write_text("(move hall b)\n(pick medkit b)\n(move b hall)\n(show)\n")
    r = run("evaluate", TOY, "--robot-plan", str(plan), "--json")
    assert r.exit_code == exits.OK
    rec = json.loads(r.stdout)
    assert [s["belief_size"] for s in rec["steps"]] == [2, 3, 3, 1]
    # before the display H cannot plan conformantly (the medkit may be in the wagon)
    assert [s["human_cost"] for s in rec["steps"]] == [4, None, None, 1]
    plan.write_text("(pick medkit b)\n")
    r = run("evaluate", TOY, "--robot-plan", str(plan))
    assert r.exit_code == exits.BAD_INPUT
