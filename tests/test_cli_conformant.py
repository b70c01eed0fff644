"""``proassist conformant`` and ``proassist validate-conformant``: exit codes
0 plan / 1 unsolvable or invalid / 2 bad input / 3 limit, the --json contract
(macopp-format.md), the -o/-f form, and bad input as file:line:col, never a traceback."""

from __future__ import annotations

import json
import re
import subprocess
import sys

import pytest
from click.testing import CliRunner
from conftest import BENCH, needs_shared

from proassist.cli import main
from proassist.planners import DEFAULT_PLANNER

BOMB = BENCH / "bt" / "bomb_b5-t1" if BENCH else None  # read by the tests that need the data only
CONTRACT_KEYS = {"status", "plan", "cost", "belief_size", "time_s", "planner"}


def run(*args):
    try:
        runner = CliRunner(mix_stderr=False)  # click < 8.2
    except TypeError:
        runner = CliRunner()  # click >= 8.2 keeps stderr apart by itself
    return runner.invoke(main, [str(a) for a in args])


def as_json(result) -> dict:
    return json.loads(result.stdout)


class TestConformant:
    @needs_shared
    def test_plan_exit_0_and_json_contract(self):
        r = run("conformant", BOMB / "domain.pddl", BOMB / "problem.pddl", "--json")
        assert r.exit_code == 0, r.output
        rec = as_json(r)
        assert CONTRACT_KEYS <= rec.keys()
        assert rec["status"] == "solved" and rec["planner"] == DEFAULT_PLANNER
        assert rec["belief_size"] == 32 and rec["cost"] == 9 == len(rec["plan"])
        assert all(re.fullmatch(r"\((dunk bomb\d toilet1|flush toilet1)\)", a) for a in rec["plan"])
        assert isinstance(rec["time_s"], (int, float)) and rec["time_s"] >= 0

    @needs_shared
    def test_o_f_form_and_text_output(self):
        r = run("conformant", "-o", BOMB / "domain.pddl", "-f", BOMB / "problem.pddl")
        assert r.exit_code == 0
        assert "plan: 9 steps, cost 9" in r.stdout and f"belief: 32 states; planner: {DEFAULT_PLANNER}" in r.stdout

    @needs_shared
    def test_files_in_the_other_order(self):
        r = run("conformant", BOMB / "problem.pddl", BOMB / "domain.pddl", "--json")
        assert r.exit_code == 0 and as_json(r)["cost"] == 9

    @needs_shared
    def test_ipc_dialect(self):
        r = run("conformant", BOMB / "orig" / "d.pddl", BOMB / "orig" / "p.pddl", "--json")
        assert r.exit_code == 0 and as_json(r)["belief_size"] == 32

    @needs_shared
    def test_unsolvable_exit_1(self):
        d = BENCH / "uts" / "uts_r-01"
        r = run("conformant", d / "domain.pddl", d / "problem.pddl", "--json")
        assert r.exit_code == 1
        rec = as_json(r)
        assert rec["status"] == "unsolvable" and rec["plan"] == [] and rec["cost"] is None

    @needs_shared
    def test_limit_exit_3(self):
        r = run("conformant", BOMB / "domain.pddl", BOMB / "problem.pddl", "--max-expansions", "0", "--json")
        assert r.exit_code == 3 and as_json(r)["status"] == "limit"
        d = BENCH / "bt" / "bomb_b10-t10"
        r = run("conformant", d / "domain.pddl", d / "problem.pddl", "--time-limit", "0.3")
        assert r.exit_code == 3 and "no answer: time limit" in r.stdout

    @needs_shared
    def test_bad_pddl_exit_2_with_location(self, write):
        text = (BOMB / "domain.pddl").read_text()
        assert text.splitlines()[10] == "    (nclogged ?toilet)"
        dom = write("d.pddl", text.replace("(nclogged ?toilet)\n", "(nclogged ?toilet ?bomb)\n", 1))
        r = run("conformant", dom, BOMB / "problem.pddl")
        assert r.exit_code == 2
        assert r.stderr == f"{dom}:11:5: predicate 'nclogged' takes 1 argument(s), found 2\n"
        assert "Traceback" not in r.output

    @needs_shared
    def test_belief_over_the_cap_exit_2(self):
        # the reference planner needs the belief's states listed
        r = run("conformant", BOMB / "domain.pddl", BOMB / "problem.pddl", "--max-belief", "10", "--planner", "reference")
        assert r.exit_code == 2 and "initial belief too large: 32 states exceed the cap of 10" in r.stderr

    @needs_shared
    def test_usage_errors_exit_2(self, tmp_path):
        r = run("conformant", BOMB / "domain.pddl")
        assert r.exit_code == 2 and "give a domain and a problem" in r.stderr
        r = run("conformant", tmp_path / "none.pddl", BOMB / "problem.pddl")
        assert r.exit_code == 2 and "cannot read file" in r.stderr

    def test_macopp_problem_exit_2(self, write):
        r = run("conformant", write("d.pddl", "(define (domain d) (:predicates (p)))"),
                write("p.pddl", "(define (problem q) (:domain d) (:init) (:human-init (p)) (:goal (p)))"))
        assert r.exit_code == 2 and "this is an MA-COPP problem" in r.stderr

    @needs_shared
    def test_plan_out_validates(self, tmp_path):
        plan = tmp_path / "plan.txt"
        r = run("conformant", BOMB / "domain.pddl", BOMB / "problem.pddl", "--plan-out", plan)
        assert r.exit_code == 0 and len(plan.read_text().splitlines()) == 9
        r = run("validate-conformant", BOMB / "domain.pddl", BOMB / "problem.pddl", plan)
        assert r.exit_code == 0 and r.stdout.startswith("valid: 9 steps, cost 9, checked on 32 states")


@needs_shared
class TestValidateConformant:
    def test_invalid_plan_exit_1(self, write):
        plan = write("plan.txt", "(dunk bomb1 toilet1)\n(dunk bomb2 toilet1)\n")
        r = run("validate-conformant", BOMB / "domain.pddl", BOMB / "problem.pddl", plan)
        assert r.exit_code == 1 and r.stdout.startswith("invalid: step 2 (dunk bomb2 toilet1) is not applicable")

    def test_cff_style_plan_file(self, write):
        steps = [f"DUNK BOMB{i} TOILET1" for i in range(1, 6)]
        lines = [steps[0]] + [x for s in steps[1:] for x in ("FLUSH TOILET1", s)]
        plan = write("plan.txt", "".join(f"step {k:4d}: {a}\n" for k, a in enumerate(lines)))
        r = run("validate-conformant", BOMB / "domain.pddl", BOMB / "problem.pddl", plan)
        assert r.exit_code == 0, r.output

    @pytest.mark.parametrize("text,what", [("(explode bomb1)\n", "unknown action 'explode'"),
                                           ("(flush toilet9)\n", "unknown object 'toilet9'"),
                                           ("(flush)\n", "takes 1 argument(s)"),
                                           ("(flush toilet1\n", "unclosed '('")])
    def test_bad_plan_exit_2(self, write, text, what):
        r = run("validate-conformant", BOMB / "domain.pddl", BOMB / "problem.pddl", write("plan.txt", text))
        assert r.exit_code == 2 and what in r.stderr

    def test_missing_plan_file_exit_2(self, tmp_path):
        r = run("validate-conformant", BOMB / "domain.pddl", BOMB / "problem.pddl", tmp_path / "none.txt")
        assert r.exit_code == 2 and "none.txt: cannot read file: No such file" in r.stderr


@needs_shared
def test_a_real_process_exits_2_without_traceback(write):
    """The real process: exit status and stderr as a shell sees them."""
    prob = write("p.pddl", (BOMB / "problem.pddl").read_text().replace("(:goal", "(:goal (armed bomb9)) (:foo", 1))
    p = subprocess.run([sys.executable, "-m", "proassist", "conformant", str(BOMB / "domain.pddl"), prob],
                       capture_output=True, text=True, timeout=60)
    assert p.returncode == 2, p.stderr
    assert re.match(rf"^{re.escape(prob)}:\d+:\d+: ", p.stderr) and "Traceback" not in p.stderr


@needs_shared
def test_memory_limit_is_a_limit_exit_3():
    """A search that outgrows --memory-limit answers "memory limit" with exit 3 instead
    of being killed (a real process: the cap is the process's own). ipc08-blocks-4's
    search outgrows 0.1 GiB after about 4,500 expansions (16 s, 2026-12-17)."""
    d = BENCH / "blocksworld" / "ipc08-blocks-4"
    p = subprocess.run([sys.executable, "-m", "proassist", "conformant", str(d / "domain.pddl"),
                        str(d / "problem.pddl"), "--planner", "reference", "--json", "--memory-limit", "0.1",
                        "--time-limit", "120"], capture_output=True, text=True, timeout=200)
    assert p.returncode == 3, p.stderr
    rec = json.loads(p.stdout)
    assert rec["status"] == "limit" and rec["message"] == "memory limit" and rec["time_s"] < 120


@needs_shared
def test_memory_error_outside_a_search_exit_3(monkeypatch):
    def exhausted(*args, **kwargs):
        raise MemoryError

    monkeypatch.setattr("proassist.api.run_conformant", exhausted)
    monkeypatch.setattr("proassist.runs.memory_limit.cap_memory", lambda gib: True)  # not pytest's own
    r = run("conformant", BOMB / "domain.pddl", BOMB / "problem.pddl")
    assert r.exit_code == 3 and "out of memory" in r.stderr and "Traceback" not in r.stderr
    r = run("conformant", BOMB / "domain.pddl", BOMB / "problem.pddl", "--json")  # issue 23, D8: JSON here too
    assert r.exit_code == 3
    assert json.loads(r.stdout) == {"status": "limit", "reason": r.stderr.strip().removeprefix("limit: ")}


@needs_shared
@pytest.mark.parametrize("cap, stored", [([], None), (["--memory-limit", "2"], None), (["--memory-limit", "0"], 2_000_000)])
def test_stored_beliefs_are_limited_only_without_a_memory_cap(monkeypatch, cap, stored):
    """Under a memory cap the cap alone stops a search (ipc08-blocks-4 stopped at the
    proxy of 2·10^6 stored beliefs with 2 GB in use); without one the proxy stays."""
    seen = {}

    def record(problem, config, validate=True, memory_capped=False):
        seen["limits"] = config.limits(memory_capped)
        raise MemoryError  # the end of the run does not matter here

    monkeypatch.setattr("proassist.api.run_conformant", record)
    monkeypatch.setattr("proassist.runs.memory_limit.cap_memory", lambda gib: gib is not None and gib > 0)
    run("conformant", BOMB / "domain.pddl", BOMB / "problem.pddl", *cap)
    assert seen["limits"].max_stored_beliefs == stored
