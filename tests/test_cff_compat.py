"""The Conformant-FF-compatible mode (proassist-cff, conformant --cff-output) as a
real planner process behind the cff backend, and the backend end to end on the
command line (solve, evaluate, conformant)."""

from __future__ import annotations

import json
import os
import random
import re
import shutil
import subprocess
import sys

import pytest
from click.testing import CliRunner

from cff_fakes import fake_binary, printing, running_with_tag, tag_children
from conftest import BENCH, REPO
from proassist.belief.initial import InitialBelief
from proassist.belief.update import replay
from proassist.cli import exits, main
from proassist.ground.conformant import ground_conformant
from proassist.ground.macopp import ground_macopp
from proassist.pddl.loader import load_conformant, load_macopp
from proassist.planners import LIMIT, SOLVED, UNSOLVABLE, Limits, make_planner
from proassist.report.solve_run import human_model
from proassist.validate.conformant import validate_conformant

PROASSIST_CFF = shutil.which("proassist-cff", path=os.path.dirname(sys.executable)) or shutil.which("proassist-cff")
TOY = str(REPO / "tests" / "data" / "toy" / "p.pddl")
RUNNING = str(REPO / "pddl" / "usar" / "running-example.pddl")

pytestmark = pytest.mark.skipif(PROASSIST_CFF is None, reason="proassist-cff not installed (pip install -e .)")


def bench(name):
    d = BENCH / name
    model = load_conformant(str(d / "domain.pddl"), str(d / "problem.pddl"))
    ct = ground_conformant(model)
    return model, ct.task, InitialBelief(ct.init)


def cff(args, **kw):
    return subprocess.run([PROASSIST_CFF, *args], capture_output=True, text=True, timeout=120, **kw)


# ------------------------------------------------------ the backend driving the real process
def test_initial_beliefs_through_the_compatible_mode():
    model, task, init = bench("bt/bomb_b5-t1")
    with make_planner("cff", task, Limits(time_s=60), model=model, binary=PROASSIST_CFF) as p:
        r = p.solve_init(init)
    assert r.status == SOLVED and r.cost == 9  # 5 dunks, 4 flushes: the only way with one toilet
    assert validate_conformant(model.domain, model.problem, list(r.plan)).valid
    model, task, init = bench("uts/uts_r-01")
    with make_planner("cff", task, Limits(time_s=60), model=model, binary=PROASSIST_CFF) as p:
        assert p.solve_init(init).status == UNSOLVABLE
    with make_planner("reference", task) as ref:  # the oracle agrees
        assert ref.solve_init(init).status == UNSOLVABLE


def test_node_beliefs_through_the_compatible_mode_in_parallel():
    """MA-COPP beliefs after robot steps, and non-product beliefs (world atoms):
    each answer agrees with the optimal reference planner on solvability, and no
    plan is cheaper than the optimum."""
    m = load_macopp(TOY)
    inst = ground_macopp(m)
    b0 = InitialBelief(inst.human_init).states()
    toy = [b0] + [replay(inst, b0, plan)[-1].belief for plan in (["(tidy hall)"], ["(move hall b)", "(pick medkit b)"])]
    model, task, init = bench("blocksworld/ipc06-blocksnormal_p02")
    states = sorted(init.states())
    blocks = [frozenset(random.Random(k).sample(states, k)) for k in (2, 5)]
    for t, mod, beliefs in ((inst.task, human_model(m), toy), (task, model, blocks)):
        with make_planner("cff", t, Limits(time_s=60), model=mod, binary=PROASSIST_CFF, workers=2) as p, \
                make_planner("reference", t) as ref:
            got = p.solve_many(beliefs)
            assert p.invalid_plans == 0
            for b, r in zip(beliefs, got):
                want = ref.solve(b)
                assert r.status == want.status
                if r.solved:
                    assert r.cost >= want.cost


def test_the_cff_output_flag_is_the_same_program(tmp_path):
    wrapper = fake_binary(tmp_path, f'exec "{sys.executable}" -m proassist.cli conformant --cff-output "$@"\n')
    model, task, init = bench("comm/comm_c-01")
    answers = []
    for binary in (wrapper, PROASSIST_CFF):
        with make_planner("cff", task, Limits(time_s=60), model=model, binary=binary) as p:
            answers.append(p.solve_init(init))
    assert answers[0].status == SOLVED and answers[0].plan == answers[1].plan


def test_a_compatible_run_past_the_limit_is_a_limit_and_leaves_nothing_running(monkeypatch):
    model, task, init = bench("dispose/dispose-10-01")  # native satisficing: no plan in 60 s
    tag = tag_children(monkeypatch)
    with make_planner("cff", task, Limits(time_s=1.5), model=model, binary=PROASSIST_CFF) as p:
        r = p.solve_init(init)
        assert os.listdir(p._dir.name) == []  # the query's folder, with the killed run's temporary files
    assert r.status == LIMIT
    assert running_with_tag(tag) == []  # proassist-cff and its native worker, killed as one group


# ------------------------------------------------------ the compatible mode's own behaviour
DOMAIN = """(define (domain d) (:requirements :strips)
  (:predicates (fixed) (never) (flag))
  (:action set :parameters () :precondition (fixed) :effect (flag)))"""


def test_goal_simplified_and_syntax_errors_like_conformant_ff(tmp_path):
    d = tmp_path / "d.pddl"
    d.write_text(DOMAIN)
    for goal, line in (("(fixed)", "ff: goal can be simplified to TRUE. The empty plan solves it"),
                       ("(never)", "ff: goal can be simplified to FALSE. No plan will solve it")):
        p = tmp_path / "p.pddl"
        p.write_text(f"(define (problem p) (:domain d) (:init (fixed)) (:goal {goal}))")
        res = cff(["-o", str(d), "-f", str(p)])
        assert res.returncode == 1 and line in res.stdout.splitlines()
    p.write_text("(define (problem p) (:domain d) (:init (fixed)) (:goal (flag)))")
    res = cff(["-p", str(tmp_path), "-o", "d.pddl", "-f", "p.pddl"])
    assert res.returncode == 0 and "step    0: SET" in res.stdout.splitlines()
    p.write_text("(define (problem p) (:domain d) (:init (fixed) (:goal (flag)))")
    res = cff(["-o", str(d), "-f", str(p)])
    assert res.returncode == 1 and res.stdout == "" and "p.pddl:1:" in res.stderr


def test_optimal_on_request():
    d = BENCH / "comm" / "comm_c-01"
    res = cff(["--optimal", "-o", str(d / "domain.pddl"), "-f", str(d / "problem.pddl")])
    steps = [ln for ln in res.stdout.splitlines() if re.match(r"^(step)? +\d+: [A-Z]", ln)]
    model, task, init = bench("comm/comm_c-01")
    with make_planner("reference", task) as ref:
        assert res.returncode == 0 and len(steps) == ref.solve_init(init).cost


# ------------------------------------------------------ the command line end to end
def run(*args, env=None):
    return CliRunner(env=env).invoke(main, list(args), catch_exceptions=False)


def test_solve_the_running_example_with_the_cff_backend():
    r = run("solve", RUNNING, "--planner", "cff", "--cff", PROASSIST_CFF, "--iterations", "30", "--json")
    assert r.exit_code in (exits.OK, exits.NO_ASSISTANCE), r.output
    rec = json.loads(r.stdout)
    assert rec["planner"] == "cff" and rec["stats"]["planner_invalid_plans"] == 0
    m = load_macopp(RUNNING)
    with make_planner("reference", ground_macopp(m).task) as ref:  # satisficing: never below the optimum
        inst = ground_macopp(m)
        optimum = ref.solve(InitialBelief(inst.human_init).states()).cost
    assert rec["unassisted_cost"] >= optimum and len(rec["human_plan"]) == rec["unassisted_cost"]


def test_solve_finds_and_validates_a_joint_plan_with_the_cff_backend(tmp_path):
    r = run("solve", TOY, "--planner", "cff", "--cff", PROASSIST_CFF, "--iterations", "100", "--json")
    assert r.exit_code == exits.OK, r.output
    rec = json.loads(r.stdout)
    assert rec["status"] == "found" and rec["valid"] is True
    path = tmp_path / "joint.json"
    path.write_text(r.stdout)
    assert run("validate", TOY, str(path)).exit_code == exits.OK  # the independent validator


def test_evaluate_and_conformant_with_the_cff_backend(tmp_path, monkeypatch):
    plan = tmp_path / "r.plan"
    plan.write_text("(move hall b)\n(pick medkit b)\n(move b hall)\n(show)\n")
    r = run("evaluate", TOY, "--robot-plan", str(plan), "--planner", "cff", "--cff", PROASSIST_CFF, "--json")
    assert r.exit_code == exits.OK, r.output
    out = json.loads(r.stdout)
    assert out["human_plan"] == ["(take-wagon medkit)"] and out["valid"]
    monkeypatch.setenv("PROASSIST_CFF", PROASSIST_CFF)  # the binary from the environment
    d = BENCH / "bt" / "bomb_b5-t1"
    r = run("conformant", str(d / "domain.pddl"), str(d / "problem.pddl"), "--planner", "cff", "--json")
    rec = json.loads(r.stdout)
    assert r.exit_code == 0 and rec["planner"] == "cff" and rec["valid"] is True and rec["cost"] == 9


def test_a_broken_binary_or_none_is_a_clear_error(tmp_path, monkeypatch):
    monkeypatch.delenv("PROASSIST_CFF", raising=False)
    r = run("solve", TOY, "--planner", "cff")
    assert r.exit_code == exits.BAD_INPUT and "--cff PATH or set PROASSIST_CFF" in r.stderr
    r = run("solve", TOY, "--planner", "cff", "--cff", str(tmp_path / "nope"))
    assert r.exit_code == exits.BAD_INPUT and "no such file" in r.stderr
    r = run("solve", TOY, "--cff", PROASSIST_CFF)
    assert r.exit_code == exits.BAD_INPUT and "--planner cff" in r.stderr
    garbage = printing(tmp_path, "%% not a planner %%\n")
    r = run("solve", TOY, "--planner", "cff", "--cff", garbage)
    assert r.exit_code == exits.LIMIT and "unrecognised output" in r.stderr  # H's problem got no answer
