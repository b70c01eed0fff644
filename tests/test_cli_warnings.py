"""Warnings of the front end on the command line: on stderr as 'warning: ...' once per
cause, in --json under "warnings", and --strict's exit 2 with file:line:col, for every
command that reads PDDL (conformant, validate-conformant, solve, evaluate, validate, batch)."""

from __future__ import annotations

import json
import os
import shutil

import pytest
from conftest import REPO
from test_cli_conformant import run
from test_lenient_pddl import CORRIDORS, ROOMS_P

from proassist.cli import exits
from proassist.pddl.loader import load_conformant, load_macopp

TOY = REPO / "tests" / "data" / "toy"


def stderr_warnings(result) -> list:
    return [ln[len("warning: "):] for ln in result.stderr.splitlines() if ln.startswith("warning: ")]


@pytest.fixture
def corridors(tmp_path):
    (tmp_path / "d.pddl").write_text(CORRIDORS)
    (tmp_path / "p.pddl").write_text(ROOMS_P)
    return str(tmp_path / "d.pddl"), str(tmp_path / "p.pddl")


@pytest.fixture
def lenient_toy(tmp_path):
    """The toy MA-COPP instance with (human-at ?r) declared over items in both domains
    while every use passes a room: read as written, the answers must be the toy's."""
    folder = tmp_path / "toy"
    folder.mkdir()
    for name in ("robot-domain.pddl", "human-domain.pddl"):
        text = (TOY / name).read_text()
        assert "(human-at ?r - room)" in text
        (folder / name).write_text(text.replace("(human-at ?r - room)", "(human-at ?r - item)"))
    shutil.copy(TOY / "p.pddl", folder / "p.pddl")
    return str(folder / "p.pddl")


class TestConformantCommands:
    def test_conformant_json_and_stderr(self, corridors):
        r = run("conformant", *corridors, "--json")
        assert r.exit_code == exits.OK, r.output
        rec = json.loads(r.stdout)
        expected = load_conformant(*corridors).warnings
        assert len(expected) == 6 and rec["warnings"] == expected
        assert stderr_warnings(r) == expected
        assert rec["plan"] == ["(move r1 r2)", "(move r2 r3)"] and rec["valid"] is True

    def test_conformant_text_output_warns_too(self, corridors):
        r = run("conformant", *corridors)
        assert r.exit_code == exits.OK and "plan: 2 steps" in r.stdout
        assert stderr_warnings(r) == load_conformant(*corridors).warnings

    def test_strict_is_bad_input_at_the_position(self, corridors):
        for args in (("conformant", *corridors, "--json"), ("conformant", *corridors, "--cff-output")):
            r = run(*args, "--strict")
            # --json: the error as its one JSON object (issue 23); Conformant-FF's format: nothing on stdout
            assert r.stdout == ("" if "--cff-output" in args else
                                json.dumps({"status": "error", "reason": r.stderr.strip()}) + "\n")
            assert f"{corridors[0]}:6:40: type mismatch: '?from' is of type room but argument ?l1 of 'neq' " \
                   "needs location" in r.stderr and "Traceback" not in r.stderr
            assert r.exit_code == (exits.BAD_INPUT if "--json" in args else 1)  # Conformant-FF's syntax error

    def test_cff_output_plans_and_warns_on_stderr(self, corridors):
        r = run("conformant", "-o", corridors[0], "-f", corridors[1], "--cff-output")
        assert r.exit_code == 0 and "move r1 r2" in r.stdout.lower()
        assert stderr_warnings(r) == load_conformant(*corridors).warnings

    def test_validate_conformant(self, corridors, tmp_path):
        plan = tmp_path / "plan.txt"
        plan.write_text("(move r1 r2)\n(move r2 r3)\n")
        r = run("validate-conformant", *corridors, plan)
        assert r.exit_code == exits.OK and r.stdout.startswith("valid")
        assert stderr_warnings(r) == load_conformant(*corridors).warnings
        assert run("validate-conformant", *corridors, plan, "--strict").exit_code == exits.BAD_INPUT

    def test_missing_domain_section(self, corridors, tmp_path):
        problem = tmp_path / "nodomain.pddl"
        problem.write_text(ROOMS_P.replace(" (:domain corridors)", ""))
        r = run("conformant", corridors[0], problem, "--json")
        rec = json.loads(r.stdout)
        assert rec["status"] == "solved" and len(rec["warnings"]) == 7  # the six of the types, and this
        assert rec["warnings"][3] == (f"{problem}:1:1: the problem has no '(:domain NAME)' section; "
                                      "the domain given is 'corridors'; read with it")
        assert stderr_warnings(r) == rec["warnings"]


class TestMacoppCommands:
    def test_solve_reads_as_written_and_answers_as_the_toy(self, lenient_toy):
        r = run("solve", lenient_toy, "--json", "--iterations", "300")
        assert r.exit_code == exits.OK, r.output
        rec = json.loads(r.stdout)
        toy = json.loads(run("solve", TOY / "p.pddl", "--json", "--iterations", "300").stdout)
        for key in ("status", "robot_plan", "human_plan", "unassisted_cost", "human_cost", "objective", "domain"):
            assert rec[key] == toy[key], key
        folder = os.path.dirname(lenient_toy)
        assert rec["warnings"] == load_macopp(lenient_toy).warnings == [
            f"{folder}/human-domain.pddl:6:66: type mismatch: '?a' is of type room but argument ?r of 'human-at' "
            "needs item (read as written; --strict refuses it) [and 4 more places like it]",
            f"{lenient_toy}:3:36: type mismatch: object 'hall' is of type room but argument ?r of 'human-at' "
            "needs item (read as written; --strict refuses it) [and 1 more place like it]",
        ] and toy["warnings"] == []
        assert stderr_warnings(r) == rec["warnings"]
        assert rec["domain"] == "toy"  # the problem's :domain names the robot's domain

    def test_solve_strict(self, lenient_toy):
        r = run("solve", lenient_toy, "--json", "--strict")
        assert r.exit_code == exits.BAD_INPUT
        assert json.loads(r.stdout) == {"status": "error", "reason": r.stderr.strip()}  # issue 23: JSON on every exit
        assert "human-domain.pddl:6:66: type mismatch" in r.stderr

    def test_solve_without_domain_section_is_filed_under_hs_domain(self, tmp_path):
        folder = tmp_path / "toy"
        shutil.copytree(TOY, folder)
        problem = folder / "p.pddl"
        problem.write_text(problem.read_text().replace(" (:domain toy)", ""))
        rec = json.loads(run("solve", problem, "--json", "--iterations", "300").stdout)
        assert rec["status"] == "found" and rec["domain"] == "toy-h"
        assert rec["warnings"] == [f"{problem}:1:1: the problem has no '(:domain NAME)' section; "
                                   "the domains given are 'toy' and 'toy-h'; read with them"]

    def test_evaluate_and_validate(self, lenient_toy, tmp_path):
        expected = load_macopp(lenient_toy).warnings
        plan = tmp_path / "r.txt"
        plan.write_text("(move hall b)\n(pick medkit b)\n(move b hall)\n(show)\n")
        r = run("evaluate", lenient_toy, "--robot-plan", plan, "--json")
        assert r.exit_code == exits.OK, r.output
        out = json.loads(r.stdout)
        assert out["valid"] and out["human_cost"] == 1 and out["warnings"] == expected
        assert stderr_warnings(r) == expected
        assert run("evaluate", lenient_toy, "--robot-plan", plan, "--strict").exit_code == exits.BAD_INPUT
        joint = tmp_path / "joint.json"
        joint.write_text(json.dumps({"robot_plan": plan.read_text().split("\n")[:4],
                                     "human_plan": ["(take-wagon medkit)"], "unassisted_cost": 4}))
        r = run("validate", lenient_toy, joint)
        assert r.exit_code == exits.OK and r.stdout.startswith("valid")
        assert stderr_warnings(r) == expected
        assert run("validate", lenient_toy, joint, "--strict").exit_code == exits.BAD_INPUT


class TestBatch:
    def test_lines_carry_the_warnings_and_stderr_says_each_once(self, lenient_toy, tmp_path):
        out = tmp_path / "r.jsonl"
        r = run("batch", lenient_toy, "--seeds", "0,1", "--iterations", "100", "--out", out, "--jobs", "1")
        assert r.exit_code == exits.OK, r.output
        lines = [json.loads(ln) for ln in out.read_text().splitlines()]
        expected = load_macopp(lenient_toy).warnings
        assert len(lines) == 2 and all(ln["warnings"] == expected for ln in lines)
        assert "strict" not in lines[0]["params"]  # files of batches without --strict keep matching
        assert stderr_warnings(r) == expected

    def test_strict_runs_are_errors_and_a_setting(self, lenient_toy, tmp_path):
        out = tmp_path / "r.jsonl"
        r = run("batch", lenient_toy, "--iterations", "100", "--out", out, "--strict", "--jobs", "1")
        assert r.exit_code == exits.RUNS_FAILED
        (line,) = [json.loads(ln) for ln in out.read_text().splitlines()]
        assert line["status"] == "error" and line["params"]["strict"] is True
        assert "human-domain.pddl:6:66: type mismatch" in line["reason"]
        assert "--strict" in line["run"]["command"]


def test_solves_own_warning_is_located_at_the_human_init(tmp_path):
    folder = tmp_path / "toy"
    shutil.copytree(TOY, folder)
    problem = folder / "p.pddl"
    text = problem.read_text()
    assert "(oneof (at medkit a) (at medkit b))" in text  # the truth, (at medkit b), is among them
    problem.write_text(text.replace("(oneof (at medkit a) (at medkit b))", "(at medkit a)"))
    r = run("solve", problem, "--json", "--iterations", "100")
    rec = json.loads(r.stdout)
    assert rec["warnings"] == [f"{problem}:4:3: the true initial state is not in H's initial belief "
                               "(H holds a wrong belief)"]
    assert stderr_warnings(r) == rec["warnings"]
