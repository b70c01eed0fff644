"""The Conformant-FF-compatible mode (``proassist conformant --cff-output``) as a
real planner process behind the cff backend — run through a two-line wrapper
script, as a user would (docs/cff-backend.md) — and the backend end to end on the
command line (solve, evaluate, conformant)."""

from __future__ import annotations

import json
import os
import random
import re
import subprocess

import pytest
from cff_fakes import compat_wrapper, printing, running_with_tag, tag_children
from click.testing import CliRunner
from conftest import BENCH, REPO, needs_shared

from proassist.belief.initial import InitialBelief
from proassist.belief.update import replay
from proassist.cli import exits, main
from proassist.ground.conformant import ground_conformant
from proassist.ground.macopp import ground_macopp
from proassist.pddl.loader import load_conformant, load_macopp
from proassist.planners import LIMIT, SOLVED, UNSOLVABLE, Limits, make_planner
from proassist.runs.solve import human_model
from proassist.validate.conformant import validate_conformant

TOY = str(REPO / "tests" / "data" / "toy" / "p.pddl")
RUNNING = str(REPO / "pddl" / "usar" / "running-example.pddl")


@pytest.fixture(scope="module")
def compat(tmp_path_factory):
    """An executable that is Conformant-FF to the backend: this interpreter's proassist."""
    return compat_wrapper(tmp_path_factory.mktemp("compat"))


def bench(name):
    d = BENCH / name
    model = load_conformant(str(d / "domain.pddl"), str(d / "problem.pddl"))
    ct = ground_conformant(model)
    return model, ct.task, InitialBelief(ct.init)


def cff(binary, args):
    return subprocess.run([binary, *args], capture_output=True, text=True, timeout=120)


# ------------------------------------------------------ the backend driving the real process
@needs_shared
def test_initial_beliefs_through_the_compatible_mode(compat):
    model, task, init = bench("bt/bomb_b5-t1")
    with make_planner("cff", task, Limits(time_s=60), model=model, binary=compat) as p:
        r = p.solve_init(init)
    assert r.status == SOLVED and r.cost == 9  # 5 dunks, 4 flushes: the only way with one toilet
    assert validate_conformant(model.domain, model.problem, list(r.plan)).valid
    model, task, init = bench("uts/uts_r-01")
    with make_planner("cff", task, Limits(time_s=60), model=model, binary=compat) as p:
        assert p.solve_init(init).status == UNSOLVABLE
    with make_planner("reference", task) as ref:  # the oracle agrees
        assert ref.solve_init(init).status == UNSOLVABLE


@needs_shared
def test_node_beliefs_through_the_compatible_mode_in_parallel(compat):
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
        with make_planner("cff", t, Limits(time_s=60), model=mod, binary=compat, workers=2) as p, \
                make_planner("reference", t) as ref:
            got = p.solve_many(beliefs)
            assert p.invalid_plans == 0
            for b, r in zip(beliefs, got):
                want = ref.solve(b)
                assert r.status == want.status
                if r.solved:
                    assert r.cost >= want.cost


@needs_shared
def test_a_compatible_run_past_the_limit_is_a_limit_and_leaves_nothing_running(compat, monkeypatch):
    model, task, init = bench("dispose/dispose-10-01")  # native satisficing: no plan in 60 s
    tag = tag_children(monkeypatch)
    with make_planner("cff", task, Limits(time_s=1.5), model=model, binary=compat) as p:
        r = p.solve_init(init)
        assert os.listdir(p._dir.name) == []  # the query's folder, with the killed run's temporary files
    assert r.status == LIMIT
    assert running_with_tag(tag) == []  # the wrapper, proassist and its native worker: killed as one group


# ------------------------------------------------------ the compatible mode's own behaviour
DOMAIN = """(define (domain d) (:requirements :strips)
  (:predicates (fixed) (never) (flag))
  (:action set :parameters () :precondition (fixed) :effect (flag)))"""


def test_goal_simplified_and_syntax_errors_like_conformant_ff(compat, tmp_path):
    d = tmp_path / "d.pddl"
    d.write_text(DOMAIN)
    p = tmp_path / "p.pddl"
    for goal, line in (("(fixed)", "ff: goal can be simplified to TRUE. The empty plan solves it"),
                       ("(never)", "ff: goal can be simplified to FALSE. No plan will solve it")):
        p.write_text(f"(define (problem p) (:domain d) (:init (fixed)) (:goal {goal}))")
        res = cff(compat, ["-o", str(d), "-f", str(p)])
        assert res.returncode == 1 and line in res.stdout.splitlines()
    p.write_text("(define (problem p) (:domain d) (:init (fixed)) (:goal (flag)))")
    res = cff(compat, ["-o", str(d), "-f", str(p)])
    assert res.returncode == 0 and "step    0: SET" in res.stdout.splitlines()
    p.write_text("(define (problem p) (:domain d) (:init (fixed) (:goal (flag)))")
    res = cff(compat, ["-o", str(d), "-f", str(p)])
    assert res.returncode == 1 and res.stdout == "" and "p.pddl:1:" in res.stderr


@needs_shared
def test_optimal_on_request(compat):
    d = BENCH / "comm" / "comm_c-01"
    res = cff(compat, ["--mode", "optimal", "-o", str(d / "domain.pddl"), "-f", str(d / "problem.pddl")])
    steps = [ln for ln in res.stdout.splitlines() if re.match(r"^(step)? +\d+: [A-Z]", ln)]
    model, task, init = bench("comm/comm_c-01")
    with make_planner("reference", task) as ref:
        assert res.returncode == 0 and len(steps) == ref.solve_init(init).cost


# ------------------------------------------------------ the command line end to end
def run(*args):
    return CliRunner().invoke(main, list(args), catch_exceptions=False)


def test_solve_the_running_example_with_the_cff_backend(compat, tmp_path):
    """The paper's configuration end to end. 300 iterations (seed 0), enough since the
    completions (search/completion.py; before them 1000 were needed): about 120
    Conformant-FF runs."""
    r = run("solve", RUNNING, "--planner", "cff", "--cff", compat, "--iterations", "300", "--json")
    assert r.exit_code == exits.OK, r.output
    rec = json.loads(r.stdout)
    assert rec["planner"] == "cff" and rec["status"] == "found" and rec["valid"] is True
    assert rec["stats"]["planner_invalid_plans"] == 0 and rec["stats"]["planner_limits"] == 0
    path = tmp_path / "joint.json"
    path.write_text(r.stdout)
    assert run("validate", RUNNING, str(path)).exit_code == exits.OK  # the independent validator
    inst = ground_macopp(load_macopp(RUNNING))
    with make_planner("reference", inst.task) as ref:  # satisficing: never below the optimum
        optimum = ref.solve(InitialBelief(inst.human_init).states()).cost
    assert rec["unassisted_cost"] >= optimum


@needs_shared
def test_evaluate_and_conformant_with_the_cff_backend(compat, tmp_path, monkeypatch):
    plan = tmp_path / "r.plan"
    plan.write_text("(move hall b)\n(pick medkit b)\n(move b hall)\n(show)\n")
    r = run("evaluate", TOY, "--robot-plan", str(plan), "--planner", "cff", "--cff", compat, "--json")
    assert r.exit_code == exits.OK, r.output
    out = json.loads(r.stdout)
    assert out["human_plan"] == ["(take-wagon medkit)"] and out["valid"]
    monkeypatch.setenv("PROASSIST_CFF", compat)  # the binary from the environment
    d = BENCH / "bt" / "bomb_b5-t1"
    r = run("conformant", str(d / "domain.pddl"), str(d / "problem.pddl"), "--planner", "cff", "--json")
    rec = json.loads(r.stdout)
    assert r.exit_code == 0 and rec["planner"] == "cff" and rec["valid"] is True and rec["cost"] == 9


def test_a_broken_binary_or_none_is_a_clear_error(compat, tmp_path, monkeypatch):
    monkeypatch.delenv("PROASSIST_CFF", raising=False)
    r = run("solve", TOY, "--planner", "cff")
    assert r.exit_code == exits.BAD_INPUT and "--cff PATH or set PROASSIST_CFF" in r.stderr
    r = run("solve", TOY, "--planner", "cff", "--cff", str(tmp_path / "nope"))
    assert r.exit_code == exits.BAD_INPUT and "no such file" in r.stderr
    r = run("solve", TOY, "--cff", compat)
    assert r.exit_code == exits.BAD_INPUT and "--planner cff" in r.stderr
    garbage = printing(tmp_path, "%% not a planner %%\n")
    r = run("solve", TOY, "--planner", "cff", "--cff", garbage)
    # H's problem got no answer: the planner failed (exit 7 since issue 23, D15; it was a "limit")
    assert r.exit_code == exits.PLANNER_FAILED and "unrecognised output" in r.stderr
