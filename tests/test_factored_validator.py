"""The factored conformant validator (validate/factored.py): on beliefs far too large to
list it accepts hand-written plans and rejects broken ones, and on small beliefs it
agrees with simulating every state, on planners' plans and on mutations of them."""

from __future__ import annotations

import random

import pytest
from conftest import BENCH, needs_shared
from helpers import cff_files
from test_validator import DOMAIN, PROBLEM, check

from proassist.pddl.loader import load_conformant
from proassist.planners.config import PlannerConfig
from proassist.runs.config import ConformantConfig
from proassist.runs.conformant import run_conformant
from proassist.validate.conformant import validate_conformant
from proassist.validate.factored import factor_init
from proassist.validate.lifted import LiftedModel, enumerate_init


def bomb(n: int, toilets: int = 1):
    return load_conformant(*cff_files(BENCH / "bt" / f"bomb_b{n}-t{toilets}"))


def dunk_all(n: int, skip=(), flush_skip=()) -> list:
    """Dunk bomb i into toilet1, flushing between dunks: 2n-1 steps."""
    plan = []
    for i in range(1, n + 1):
        if i > 1 and i not in flush_skip:
            plan.append("(flush toilet1)")
        if i not in skip:
            plan.append(f"(dunk bomb{i} toilet1)")
    return plan


class TestLargeBeliefs:
    @needs_shared
    def test_bomb_factors_into_one_component_per_bomb(self):
        m = bomb(100)
        fact = factor_init(LiftedModel(m.problem.vocab, {}), m.problem.init, 10)
        assert len(fact.atoms) == 100 and all(len(s) == 2 for s in fact.solutions)
        assert fact.size == 2 ** 100 and ("nclogged", ("toilet1",)) in fact.base

    @needs_shared
    def test_accepts_the_dunk_and_flush_plan_on_2_to_the_100_states(self):
        m = bomb(100)
        v = validate_conformant(m.domain, m.problem, dunk_all(100))
        assert v.valid and v.cost == 199 and v.states == 2 ** 100
        assert v.message.startswith("factored check: 101 worlds")

    @needs_shared
    def test_rejects_a_plan_that_forgets_one_bomb(self):
        m = bomb(100)
        v = validate_conformant(m.domain, m.problem, dunk_all(100, skip={37}))
        assert not v.valid and "goal does not hold" in v.message and "(armed bomb37)" in v.message

    @needs_shared
    def test_rejects_a_plan_that_forgets_a_flush(self):
        m = bomb(100)
        v = validate_conformant(m.domain, m.problem, dunk_all(100, flush_skip={60}))
        # after the 59th dunk the toilet is clogged in every world: the 60th dunk fails
        assert not v.valid and "step 118 (dunk bomb60 toilet1) is not applicable" in v.message

    def test_cost_is_the_maximum_over_the_worlds(self):
        # the toggle domain of test_validator, with a conditional cost: 3 when l1 was on
        domain = DOMAIN.replace(":negative-preconditions)", ":negative-preconditions :action-costs)").replace(
            "(done))\n  (:action press", "(done))\n  (:functions (total-cost) - number)\n  (:action press").replace(
            ":effect (on ?l))", ":effect (and (on ?l) (when (on ?l) (increase (total-cost) 3))))")
        plan = ["(press l1)", "(finish)"]
        full = check(plan, domain=domain)
        from proassist.pddl import parse_domain, parse_problem

        d = parse_domain(domain)
        fact = validate_conformant(d, parse_problem(PROBLEM, d.vocab), plan, method="factored")
        assert full.valid and fact.valid and full.cost == fact.cost == 3.0


# one small instance per family: oneofs, ors, unknowns, conditional effects
AGREEMENT = ["blocksworld/ipc06-blocksnormal_p02", "bt/bomb_b10-t5", "coins/coins_p-03", "comm/comm_c-03",
             "dispose/dispose-03-01", "emptyroom/emptyroom_d12-g6", "grid/grid_small_rnd_k2_s1",
             "logistics/logistics_p-p2-2-2", "ring/ring2_r3", "safe/safe_safe-10", "uts/uts_k-02"]


def mutations(plan: list, rng: random.Random, n: int = 8) -> list:
    out = [plan]
    for _ in range(n):
        p = list(plan)
        i = rng.randrange(len(p))
        if rng.random() < 0.5:
            del p[i]
        elif i + 1 < len(p):
            p[i], p[i + 1] = p[i + 1], p[i]
        out.append(p)
    return out


@needs_shared
@pytest.mark.parametrize("name", AGREEMENT)
def test_factored_agrees_with_every_state(name):
    dom, prob = cff_files(BENCH / name)
    rec = run_conformant(dom, prob, ConformantConfig(planner=PlannerConfig(mode="satisficing"), time_limit=20), validate=False)
    assert rec["status"] == "solved"
    m = load_conformant(dom, prob)
    verdicts = []
    for plan in mutations(rec["plan"], random.Random(name)):
        full = validate_conformant(m.domain, m.problem, plan, method="full")
        fact = validate_conformant(m.domain, m.problem, plan, method="factored")
        assert (fact.valid, fact.cost) == (full.valid, full.cost), plan
        verdicts.append(full.valid)
    assert verdicts[0]  # the planner's plan; the mutants are mostly invalid


@needs_shared
@pytest.mark.parametrize("name", AGREEMENT[:6])
def test_compiled_apply_agrees_with_the_effect_semantics(name):
    """LiftedModel.apply flattens each ground action's effect once; it must give the same
    successor and cost as evaluating the effect tree (effect_outcomes) in every state."""
    dom, prob = cff_files(BENCH / name)
    rec = run_conformant(dom, prob, ConformantConfig(planner=PlannerConfig(mode="satisficing"), time_limit=20), validate=False)
    m = load_conformant(dom, prob)
    model = LiftedModel(m.problem.vocab, m.problem.init.fvalues)
    states = enumerate_init(model, m.problem.init, 10_000)
    steps = [model.parse_step(m.domain, s) for s in rec["plan"]]
    checked = 0
    for s in states[:50]:
        for action, args in steps:
            b = dict(zip((p.name for p in action.params), args))
            got = model.apply(action, args, s)
            if got is None:
                break
            assert [got] == model.successors(action.effect, s, b)
            s = got[0]
            checked += 1
    assert checked >= len(steps)
