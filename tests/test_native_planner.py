"""The native planner against independent facts: the reference planner's
optimal costs (a second implementation), the validator, and plans simulated
here with the ground task's own semantics."""

from __future__ import annotations

import random

import pytest
from conftest import BENCH, needs_shared
from helpers import simulate_ok

from proassist.ground.task import TRUE_DNF, CondEffect, GroundAction, Task, mask_of
from proassist.planners import LIMIT, SOLVED, UNSOLVABLE, Limits, make_planner
from proassist.planners.config import PlannerConfig
from proassist.runs.config import ConformantConfig
from proassist.runs.conformant import run_conformant


def random_task(rng: random.Random, n: int, m: int) -> Task:
    def lits(k):
        pos = neg = 0
        for f in rng.sample(range(n), k):
            if rng.random() < 0.6:
                pos |= 1 << f
            else:
                neg |= 1 << f
        return pos, neg

    actions = []
    for i in range(m):
        pre = tuple(lits(rng.randint(0, 2)) for _ in range(rng.choice((1, 1, 1, 2))))
        effects = []
        for _ in range(rng.randint(1, 3)):
            cp, cn = lits(rng.randint(0, 2))
            add, dele = lits(rng.randint(1, 2))
            effects.append(CondEffect(cp, cn, add, dele))
        actions.append(GroundAction(f"(a{i})", pre, tuple(effects), float(rng.choice((1, 1, 2, 3)))))
    gp, gn = lits(rng.randint(1, 3))
    names = [f"(f{i})" for i in range(n)]
    return Task(names, [(f"f{i}", ()) for i in range(n)], actions, ((gp, gn),), has_costs=True)


def compare_on(task, beliefs, mode="optimal", limits=Limits(time_s=20)):
    """Same status as the reference everywhere; optimal: the same cost; satisficing: no cheaper."""
    with make_planner("reference", task, limits) as ref, \
            make_planner("native", task, limits, mode=mode, workers=1) as nat:
        for b in beliefs:
            r, x = ref.solve(b), nat.solve(b)
            assert r.status in (SOLVED, UNSOLVABLE)
            assert x.status == r.status, (b, r, x)
            if r.solved:
                assert x.cost == r.cost if mode == "optimal" else x.cost >= r.cost, (sorted(b), r.plan, x.plan)
                assert simulate_ok(task, b, x.plan)


@pytest.mark.parametrize("seed", range(6))
def test_optimal_costs_equal_reference_on_random_tasks(seed):
    rng = random.Random(seed)
    task = random_task(rng, n=6, m=8)
    beliefs = [frozenset(rng.sample(range(64), rng.randint(1, 6))) for _ in range(12)]
    compare_on(task, beliefs)


@pytest.mark.parametrize("seed", range(3))
def test_optimal_costs_equal_reference_when_sampling(seed):
    # beliefs above the planner's whole-belief size go through counterexample-guided sampling
    rng = random.Random(100 + seed)
    task = random_task(rng, n=8, m=10)
    beliefs = [frozenset(rng.sample(range(256), rng.randint(40, 120))) for _ in range(4)]
    compare_on(task, beliefs)


@pytest.mark.parametrize("seed", range(4))
def test_satisficing_plans_are_conformant_on_random_tasks(seed):
    rng = random.Random(200 + seed)
    task = random_task(rng, n=7, m=9)
    compare_on(task, [frozenset(rng.sample(range(128), rng.randint(1, 60))) for _ in range(10)], "satisficing")


def test_conditional_effects_read_the_state_before_and_deletes_come_first():
    # a: (when p (not p) (q)), (when q (r)); from {p}: q is added, r is not (q was false before)
    p, q, r = 1, 2, 4
    a = GroundAction("(a)", TRUE_DNF, (CondEffect(p, 0, q, p), CondEffect(q, 0, r, 0)))
    b = GroundAction("(b)", TRUE_DNF, (CondEffect(0, 0, p, p),))  # adds and deletes p: adds win
    task = Task(["(p)", "(q)", "(r)"], [("p", ()), ("q", ()), ("r", ())], [a, b], ((q | p, r),))
    with make_planner("native", task, workers=1) as nat:
        x = nat.solve(frozenset({p}))
    assert x.solved and x.plan == ("(a)", "(b)")  # after a: {q}; b adds p; r never became true


def test_unsolvable_and_limits():
    p = 1
    flip = GroundAction("(flip)", TRUE_DNF, (CondEffect(p, 0, 0, p), CondEffect(0, p, p, 0)))
    task = Task(["(p)", "(q)"], [("p", ()), ("q", ())], [flip], ((p, 0),))
    with make_planner("native", task, workers=1) as nat:
        assert nat.solve(frozenset({0, p})).status == UNSOLVABLE  # flip keeps the two worlds apart
        assert nat.solve(frozenset({0})).plan == ("(flip)",)
    chain = [GroundAction(f"(s{i})", ((1 << i, 0),), (CondEffect(0, 0, 1 << (i + 1), 0),)) for i in range(12)]
    long = Task([f"(f{i})" for i in range(13)], [(f"f{i}", ()) for i in range(13)], chain, ((1 << 12, 0),))
    with make_planner("native", long, Limits(expansions=3), workers=1) as nat:
        res = nat.solve(frozenset({1}))
    assert res.status == LIMIT and "expansions" in res.message


# Bench instances the reference planner solves within a few seconds
SMALL = ["bt/bomb_b5-t1", "bt/bomb_b5-t5", "ring/ring2_r3", "safe/safe_safe-5", "uts/uts_k-02",
         "uts/uts_r-01", "cube/cube_d3-g2", "logistics/logistics_p-p2-2-2", "comm/comm_c-01", "coins/coins_p-01",
         "grid/grid_small_rnd_k2_s1", "blocksworld/ipc06-blocksnormal_p01", "dispose/dispose-02-01",
         "emptyroom/emptyroom_d4-g2"]


def _files(name):
    return str(BENCH / name / "domain.pddl"), str(BENCH / name / "problem.pddl")


@needs_shared
@pytest.mark.parametrize("name", SMALL)
def test_bench_optimal_costs_equal_reference(name):
    ref = run_conformant(*_files(name), ConformantConfig(planner=PlannerConfig("reference"), time_limit=30))
    nat = run_conformant(*_files(name), ConformantConfig(planner=PlannerConfig("native", mode="optimal"), time_limit=30))
    # (validated inside)
    assert nat["status"] == ref["status"]
    assert nat["cost"] == ref["cost"]


# Product beliefs (the initial belief as components): plans checked by relevance, then by the validator
PRODUCT = ["bt/bomb_b10-t5", "comm/comm_c-05", "coins/coins_p-08", "dispose/dispose-03-01",
           "logistics/logistics_p-p2-3-3", "ring/ring2_r4", "grid/grid_small_rnd_k3_s2", "cube/cube_d5-g3"]


@needs_shared
@pytest.mark.parametrize("name", PRODUCT)
def test_bench_satisficing_plans_pass_the_validator(name):
    rec = run_conformant(*_files(name), ConformantConfig(planner=PlannerConfig("native", mode="satisficing"), time_limit=30))
    assert rec["status"] == SOLVED and rec["valid"] is True  # run_conformant raises on an invalid plan


@pytest.mark.parametrize("seed", range(4))
def test_product_beliefs_match_the_listed_belief(seed):
    # B0 as constraints (components, never listed by the native side) against the reference on B0's states
    from proassist.belief.initial import InitialBelief
    from proassist.ground.grounder import GroundInit

    rng = random.Random(300 + seed)
    task = random_task(rng, n=9, m=10)
    free = rng.sample(range(9), 7)
    groups = [free[:3], free[3:5], free[5:]]
    cons = tuple(("oneof", tuple(((1 << f, 0),) for f in g)) for g in groups[:2])
    init = InitialBelief(GroundInit(fixed=rng.getrandbits(9), free=tuple(sorted(free)), constraints=cons))
    lim = Limits(time_s=20)
    with make_planner("reference", task, lim) as ref, make_planner("native", task, lim, workers=1) as nat:
        r, x = ref.solve(init.states()), nat.solve_init(init)
        assert x.status == r.status
        if r.solved:
            assert x.cost == r.cost and simulate_ok(task, init.states(), x.plan)


@needs_shared
def test_adds_win_so_emptyroom_d8_g4_is_solvable():
    # Conformant-FF calls it unsolvable (its "add and delete the same fact" rule); with adds
    # winning there is a plan. Checked on all 65025 states with the ground task's semantics
    # (the lifted validator takes minutes on this belief).
    from proassist.belief.initial import InitialBelief
    from proassist.ground.conformant import ground_conformant
    from proassist.pddl.loader import load_conformant

    ct = ground_conformant(load_conformant(*_files("emptyroom/emptyroom_d8-g4")))
    init = InitialBelief(ct.init)
    with make_planner("native", ct.task, Limits(time_s=30), mode="satisficing", workers=1) as nat:
        res = nat.solve_init(init)
    assert res.solved and simulate_ok(ct.task, init.states(), res.plan)


LARGE = ["bt/bomb_b50-t1", "ring/ring-15", "comm/comm_c-18", "coins/coins_p-18"]


@needs_shared
@pytest.mark.parametrize("name", LARGE)
def test_plans_for_beliefs_too_large_to_list_hold_on_sampled_states(name):
    # beyond the validator's reach: the plan is run, with the ground task's Python semantics,
    # from random states of B0 (one random choice per component)
    from proassist.belief.initial import InitialBelief
    from proassist.ground.conformant import ground_conformant
    from proassist.pddl.loader import load_conformant

    ct = ground_conformant(load_conformant(*_files(name)))
    init = InitialBelief(ct.init)
    assert init.size > 10**6
    with make_planner("native", ct.task, Limits(time_s=30), mode="satisficing", workers=1) as nat:
        res = nat.solve_init(init)
    assert res.solved
    rng = random.Random(7)
    base = init.init.fixed & ~mask_of(init.init.free)
    sample = set()
    for _ in range(300):
        s = base
        for comp in init.components:
            s |= rng.choice(comp)
        sample.add(s)
    assert simulate_ok(ct.task, sample, res.plan)
