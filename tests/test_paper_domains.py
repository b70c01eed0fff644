"""The paper-style domains (pddl/usar-paper, pddl/driverlog-paper: H's view of a hidden
R action written as its belief version X-belief) against the token-style ones
(pddl/usar, pddl/driverlog: an observation token), on every bundled problem.

What the two styles give is documented in docs/semantics.md, "Two ways to write H's
view of an action": from the same belief, a hidden step gives the same belief in both
where each state allows at most one effect of the step (USAR: at most one item R could
move; Driverlog: one package R could load or unload, one road R could take); where a
state allows several, the belief version lets each of them happen or not on its own.
The tests check that equation step by step (the expected belief is built here from the
token's candidates, not by the belief version's code), the same through the independent
lifted validator, and that along whole plans the paper style's belief always contains
the token style's (equal on p01 of both domains, where no state allows several effects).
Then the answers: the certified optima of both styles at a small budget, and the CI
regression's paper-style runs against their token-style twins.
"""

from __future__ import annotations

import functools
import itertools
import json
import random
import re
import subprocess
import sys

import pytest
from conftest import REPO
from helpers import state_atoms

from proassist.belief.initial import InitialBelief
from proassist.belief.update import replay, update
from proassist.ground.macopp import TOKEN, VARIANT, ground_macopp
from proassist.pddl.loader import load_macopp
from proassist.planners.base import SOLVED, UNSOLVABLE
from proassist.planners.reference.planner import ReferencePlanner
from proassist.runs.config import SolveConfig
from proassist.runs.solve import run_solve
from proassist.search.params import SearchParams
from proassist.validate.joint import JointValidator

PDDL = REPO / "pddl"
DOMAINS = ("usar", "driverlog")
OWN = "robot-domain.pddl"
PROBLEMS = [f"{d}/{p.name}" for d in DOMAINS for p in sorted((PDDL / d).glob("*.pddl"))
            if p.name not in (OWN, "human-domain.pddl")]
WALKS, WALK_LENGTH = 3, 12


def paper(problem: str) -> str:
    domain, name = problem.split("/")
    return f"{domain}-paper/{name}"


@functools.lru_cache(maxsize=None)
def loaded(problem: str):
    """(model, ground instance, B0, R's actions by name)."""
    model = load_macopp(str(PDDL / problem))
    inst = ground_macopp(model)
    return model, inst, InitialBelief(inst.human_init, 10**7).states(), {ra.name: ra for ra in inst.robot}


# --------------------------------------------------------------- the files
def test_the_copies_are_the_generator_output_of_the_token_style_files(tmp_path):
    done = subprocess.run([sys.executable, str(REPO / "scripts" / "gen_paper_problems.py"), str(tmp_path)],
                          timeout=60, capture_output=True)
    assert done.returncode == 0, done.stderr
    for domain in DOMAINS:
        committed = {f.name for f in (PDDL / f"{domain}-paper").glob("*.pddl")}
        generated = {f.name for f in (tmp_path / f"{domain}-paper").glob("*.pddl")}
        token = {f.name for f in (PDDL / domain).glob("*.pddl")}
        assert committed == token and generated == token - {OWN}
        for name in generated:
            text = (PDDL / f"{domain}-paper" / name).read_text()
            assert text == (tmp_path / f"{domain}-paper" / name).read_text()
            first, rest = text.split("\n", 1)
            assert first.startswith(";") and rest == (PDDL / domain / name).read_text()  # H's domain included


@pytest.mark.parametrize("problem", PROBLEMS)
def test_the_two_styles_are_one_instance_but_for_the_hidden_actions(problem):
    _, tok, b0, _ = loaded(problem)
    _, pap, p0, _ = loaded(paper(problem))
    assert tok.task.fluents == pap.task.fluents and tok.init_state == pap.init_state and b0 == p0
    assert [(a.name, a.pre, a.effects) for a in tok.task.actions] == [(a.name, a.pre, a.effects) for a in pap.task.actions]
    assert tok.task.goal == pap.task.goal and tok.robot_goal == pap.robot_goal
    assert [ra.name for ra in tok.robot] == [ra.name for ra in pap.robot]
    for t, p in zip(tok.robot, pap.robot):
        assert (t.action.pre, t.action.effects, t.observe) == (p.action.pre, p.action.effects, p.observe)
        # every token-style action H cannot see has a belief version, the others are alike
        assert (t.view, p.view) == (TOKEN, VARIANT) or t.view == p.view


# ------------------------------------------------------- the R plans we replay
def regression_plans(problem: str) -> list:
    """R's plans in the CI regression's expectations, of either style."""
    plans = []
    with open(REPO / "tests" / "regression" / "expected.jsonl") as fh:
        for line in fh:
            row = json.loads(line)
            if row["problem"] in (f"pddl/{problem}", f"pddl/{paper(problem)}") and row["robot_plan"] not in plans:
                plans.append(row["robot_plan"])
    return plans


def witness_plans(problem: str) -> list:
    """The witness written into a generated USAR problem (scripts/gen_usar.py)."""
    m = re.search(r"^; witness[^:]*: (.*)$", (PDDL / problem).read_text(), re.MULTILINE)
    return [re.findall(r"\([^()]*\)", m.group(1))] if m else []


def random_walks(problem: str) -> list:
    _, inst, _, by_name = loaded(problem)
    rng = random.Random(problem)  # a str seed is hashed with SHA-512: the same walks every run
    walks = []
    for _ in range(WALKS):
        s, walk = inst.init_state, []
        for _ in range(WALK_LENGTH):
            ra = rng.choice([ra for ra in inst.robot if ra.action.applicable(s)])
            walk.append(ra.name)
            s = ra.action.apply(s)
        walks.append(walk)
    return walks


def solve_plans(problem: str) -> list:
    """R's plans that the certified optimum below finds, in either style."""
    return [rec["robot_plan"] for rec in (certified(problem), certified(paper(problem))) if rec["robot_plan"]]


def plans_of(problem: str) -> list:
    return regression_plans(problem) + witness_plans(problem) + random_walks(problem) + solve_plans(problem)


# ------------------------------------------------- the documented equation
def combinations(s: int, changed: list) -> set:
    """s with any subset of the changes (add, delete) applied together."""
    out = set()
    for r in range(len(changed) + 1):
        for subset in itertools.combinations(changed, r):
            add = dele = 0
            for a, d in subset:
                add, dele = add | a, dele | d
            out.add((s & ~dele) | add)
    return out


def expected_paper_update(tok, belief: frozenset, ra) -> frozenset:
    """The belief the paper style should give after the hidden step ``ra`` (docs/semantics.md):
    from each state, the token's successors if they change it in at most one way, else
    every combination of those changes."""
    cands = [tok.robot[i].action for i in tok.by_token[ra.token]]
    out = set()
    for s in belief:
        succ = {a.apply(s) for a in cands if a.applicable(s)}
        changed = [(t & ~s, s & ~t) for t in succ if t != s]
        out |= succ if len(changed) <= 1 else combinations(s, changed)
    return frozenset(out)


@functools.lru_cache(maxsize=None)
def validator(problem: str) -> JointValidator:
    return JointValidator(loaded(problem)[0])


def agrees_with_the_validator(problem: str, belief: frozenset, name: str, true_next: int, got: frozenset) -> bool:
    model, inst, _, _ = loaded(paper(problem))
    v = validator(paper(problem))
    action, args = v.lifted.parse_step(model.robot, name)
    lifted = v.update([state_atoms(inst.task, s) for s in belief], action, args, state_atoms(inst.task, true_next))
    return set(lifted) == {state_atoms(inst.task, s) for s in got}


@pytest.mark.parametrize("problem", PROBLEMS)
def test_each_hidden_step_gives_the_documented_belief(problem):
    """From the token style's belief before each step, both styles' updates: equal where no
    state allows two effects of the step, else the combinations; and the lifted validator
    computes the paper style's update the same way."""
    _, tok, b0, tok_by = loaded(problem)
    _, pap, _, pap_by = loaded(paper(problem))
    hidden = differing = 0
    for plan in plans_of(problem):
        s, b = tok.init_state, b0
        for name in plan:
            t, p = tok_by[name], pap_by[name]
            s = t.action.apply(s)
            got = update(pap, b, p, s)
            if t.view == TOKEN:
                hidden += 1
                assert got == expected_paper_update(tok, b, t), f"{name} after {plan[:plan.index(name)]}"
                assert agrees_with_the_validator(problem, b, name, s, got)
            b = update(tok, b, t, s)
            assert b <= got
            differing += b != got
    assert hidden > 0
    if problem in ("usar/p01.pddl", "driverlog/p01.pddl"):
        # one item / one package on a map with one road out of H's view: never two effects
        assert differing == 0


@pytest.mark.parametrize("problem", PROBLEMS)
def test_along_a_plan_the_paper_belief_holds_the_token_belief(problem):
    """Each style from its own belief: the paper style's H is never surer than the token
    style's, also after the step where they part (every update is monotone in the belief)."""
    _, tok, b0, tok_by = loaded(problem)
    _, pap, _, pap_by = loaded(paper(problem))
    for plan in plans_of(problem):
        s, bt, bp = tok.init_state, b0, b0
        for name in plan:
            s = tok_by[name].action.apply(s)
            bt, bp = update(tok, bt, tok_by[name], s), update(pap, bp, pap_by[name], s)
            assert bt <= bp
            assert bt == bp or problem not in ("usar/p01.pddl", "driverlog/p01.pddl")


# ------------------------------------------------------------ solve answers
EXACT = SolveConfig(search=SearchParams(budget=4, alpha=0.5), exact=True)  # k <= 3: each optimum in seconds


@functools.lru_cache(maxsize=None)
def certified(problem: str) -> dict:
    rec = run_solve(str(PDDL / problem), config=EXACT)
    assert rec.get("certified"), f"{problem}: the exact search did not finish"
    return rec


@pytest.mark.parametrize("problem", PROBLEMS)
def test_the_certified_optimum_is_the_same_in_both_styles(problem):
    """J* of the paper style can only be larger (its H is never surer, so no R plan is worth
    more to her); on the bundled problems at this budget it is the same, and so are k and the plan."""
    tok, pap = certified(problem), certified(paper(problem))
    fields = ("status", "valid", "unassisted_cost", "human_cost", "k", "objective", "robot_plan")
    assert {f: pap[f] for f in fields} == {f: tok[f] for f in fields}


def objective(problem: str, robot_plan: list, alpha: float) -> float:
    """J of R's plan for ``problem``'s own H: α·k + (1−α)·C_H, C_H from the reference planner
    (not the native one the runs used); infinite where H has no conformant plan."""
    _, inst, b0, _ = loaded(problem)
    steps = replay(inst, b0, robot_plan)
    result = reference_planner(problem).solve(steps[-1].belief)
    assert result.status in (SOLVED, UNSOLVABLE)
    return alpha * len(robot_plan) + (1 - alpha) * result.cost


@functools.lru_cache(maxsize=None)
def reference_planner(problem: str) -> ReferencePlanner:
    return ReferencePlanner(loaded(problem)[1].task)


def test_the_regression_expects_the_token_results_where_the_styles_agree():
    """Each paper-style run of tests/regression/expected.jsonl against its token-style twin:
    the same results, or R plans that tie for both styles' H, or a paper-style optimum that is
    worse because the token style's answer is worth less to the paper style's H."""
    with open(REPO / "tests" / "regression" / "expected.jsonl") as fh:
        rows = [json.loads(line) for line in fh if line.strip()]
    twins = {(r["problem"], r["alpha"], r["seed"]): r for r in rows}
    fields = ("status", "valid", "unassisted_cost", "human_cost", "k", "objective", "robot_plan")
    kinds = []
    for row in rows:
        if "-paper/" not in row["problem"]:
            continue
        twin = twins[(row["problem"].replace("-paper/", "/"), row["alpha"], row["seed"])]
        assert (row["status"], row["valid"], row["unassisted_cost"]) == (twin["status"], twin["valid"], twin["unassisted_cost"])
        if all(row[f] == twin[f] for f in fields):
            kinds.append("same")
            continue
        token, paper_problem = twin["problem"].removeprefix("pddl/"), row["problem"].removeprefix("pddl/")
        paper_plan_for_token = objective(token, row["robot_plan"], row["alpha"])
        token_plan_for_paper = objective(paper_problem, twin["robot_plan"], row["alpha"])
        if (row["objective"], row["k"], row["human_cost"]) == (twin["objective"], twin["k"], twin["human_cost"]):
            kinds.append("tie")
            assert paper_plan_for_token == twin["objective"] and token_plan_for_paper == row["objective"]
        else:
            kinds.append("worse")
            assert row["objective"] > twin["objective"] and token_plan_for_paper > twin["objective"]
    assert kinds, "the regression has no paper-style runs"
