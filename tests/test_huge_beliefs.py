"""Initial beliefs of 10^10 states and more (33 unknown atoms that actions read,
beside a oneof over 4 bombs): the native planner's counterexample-guided sampling
carries them to a plan, checked exactly without listing the belief (case splitting,
planner/src/case_split.hpp), and the independent validator confirms every plan
(its factored check). It used to stop with "check limit" within a second: the
first sample plan's checks depended on 2^33 combinations. A limit, when one is
reached, is the one the user set. The case-splitting check is also compared with
trying every combination on random tasks (the `debug=split` test hook)."""

from __future__ import annotations

import json
import random
import time

import pytest
from click.testing import CliRunner
from test_native_planner import random_task, simulate_ok

from proassist.belief.initial import InitialBelief
from proassist.cli import main
from proassist.ground.conformant import ground_conformant
from proassist.ground.grounder import GroundInit
from proassist.ground.task import mask_of
from proassist.pddl.loader import load_conformant
from proassist.planners import Limits, make_planner
from proassist.planners.native.planner import NativePlanner

CELLS = 34  # c0 ... c33: 33 cells whose atom is unknown, so |B0| = 4 * 2^33


def corridor(shape: str, n: int = CELLS, sand: bool = True) -> tuple:
    """A corridor c0 ... c(n-1) to a toilet where one of 4 bombs (a oneof) is armed;
    dunking clogs it, flushing unclogs it. "slip": each cell but the last may be
    slippery (unknown), a move from a slippery cell does nothing, sanding the cell
    one stands on makes it safe. "dusty": each may be dusty (unknown); leaving a
    dusty cell dirties the shoes, and the toilet is entered with clean ones (wipe)."""
    last = f"c{n - 1}"
    if shape == "slip":
        # the condition repeats the precondition (at ?a), as domains often do: then where the
        # robot is after step t depends, by relevance alone, on every cell before it
        move = "(when (and (at ?a) (not (slippery ?a))) (and (at ?b) (not (at ?a))))"
        extra = "(:action sand :parameters (?c - cell) :precondition (at ?c) :effect (not (slippery ?c)))" if sand else ""
        ready, preds, unknown = f"(at {last})", "(slippery ?c - cell)", "slippery"
    else:
        move = "(and (at ?b) (not (at ?a)) (when (dusty ?a) (dirty-shoes)))"
        extra = "(:action wipe :parameters () :effect (not (dirty-shoes)))"
        ready, preds, unknown = f"(and (at {last}) (not (dirty-shoes)))", "(dusty ?c - cell) (dirty-shoes)", "dusty"
    domain = f"""(define (domain corridor-{shape})
 (:requirements :typing :conditional-effects :negative-preconditions)
 (:types cell bomb)
 (:constants {last} - cell)
 (:predicates (at ?c - cell) (next ?a ?b - cell) (armed ?x - bomb) (clogged) {preds})
 (:action move :parameters (?a ?b - cell) :precondition (and (at ?a) (next ?a ?b)) :effect {move})
 (:action dunk :parameters (?x - bomb) :precondition (and {ready} (not (clogged)))
   :effect (and (clogged) (when (armed ?x) (not (armed ?x)))))
 (:action flush :parameters () :effect (not (clogged)))
 {extra})
"""
    cells = " ".join(f"c{i}" for i in range(n - 1))
    problem = f"""(define (problem corridor-{shape}-{n}) (:domain corridor-{shape})
 (:objects {cells} - cell b0 b1 b2 b3 - bomb)
 (:init (at c0) {" ".join(f"(next c{i} c{i + 1})" for i in range(n - 1))}
  (oneof (armed b0) (armed b1) (armed b2) (armed b3))
  {" ".join(f"(unknown ({unknown} c{i}))" for i in range(n - 1))})
 (:goal (and (not (armed b0)) (not (armed b1)) (not (armed b2)) (not (armed b3)))))
"""
    return domain, problem


def conformant(tmp_path, domain, problem, *options):
    (tmp_path / "d.pddl").write_text(domain)
    (tmp_path / "p.pddl").write_text(problem)
    try:
        runner = CliRunner(mix_stderr=False)  # click < 8.2
    except TypeError:
        runner = CliRunner()
    t0 = time.monotonic()
    r = runner.invoke(main, ["conformant", str(tmp_path / "d.pddl"), str(tmp_path / "p.pddl"), "--json", *options])
    return r, time.monotonic() - t0


# Optimal costs by hand: 33 moves and 4 dunks with 3 flushes between them, and
# a sanding of each of the 33 cells left (any may be slippery) or one wipe before
# the toilet (any cell passed may be dusty).
OPTIMUM = {"slip": 33 + 33 + 4 + 3, "dusty": 33 + 1 + 4 + 3}


@pytest.mark.parametrize("mode", ["optimal", "satisficing"])
@pytest.mark.parametrize("shape", ["slip", "dusty"])
def test_a_belief_of_3e10_states_is_solved_and_the_validator_confirms_the_plan(tmp_path, shape, mode):
    r, _ = conformant(tmp_path, *corridor(shape), "--mode", mode, "--time-limit", "60")
    assert r.exit_code == 0, r.output
    rec = json.loads(r.stdout)
    assert rec["belief_size"] == 4 * 2**33 and rec["status"] == "solved"
    assert rec["valid"] is True and rec["validation"].startswith("factored check: ")
    if mode == "optimal":
        assert rec["cost"] == OPTIMUM[shape]
    else:
        assert rec["cost"] >= OPTIMUM[shape]


def test_without_sanding_the_huge_belief_is_proved_unsolvable(tmp_path):
    # a state with c0 slippery never leaves c0: the check finds such a state and the
    # sample holding it has no plan
    r, _ = conformant(tmp_path, *corridor("slip", sand=False), "--time-limit", "60")
    assert r.exit_code == 1, r.output
    assert json.loads(r.stdout)["status"] == "unsolvable"


def slide(n: int = CELLS) -> tuple:
    """A row of n cells; the robot starts in one of the first 4 (a oneof) and must reach the
    last; any cell but the last may be slippery (unknown), and a move right ("right": every
    cell's move at once, conditional on being there) does nothing from a slippery cell;
    "sand" makes any cell safe from anywhere."""
    cells = [f"c{i}" for i in range(n)]
    domain = """(define (domain slide) (:requirements :typing :conditional-effects)
 (:types cell) (:predicates (at ?c - cell) (slippery ?c - cell) (next ?a ?b - cell))
 (:action right :parameters () :effect (forall (?a ?b - cell)
   (when (and (next ?a ?b) (at ?a) (not (slippery ?a))) (and (at ?b) (not (at ?a))))))
 (:action sand :parameters (?c - cell) :effect (not (slippery ?c))))
"""
    problem = f"""(define (problem slide-{n}) (:domain slide) (:objects {" ".join(cells)} - cell)
 (:init {" ".join(f"(next c{i} c{i + 1})" for i in range(n - 1))} (oneof (at c0) (at c1) (at c2) (at c3))
  {" ".join(f"(unknown (slippery c{i}))" for i in range(n - 1))})
 (:goal (at c{n - 1})))
"""
    return domain, problem


def test_a_limit_reached_on_a_huge_belief_is_the_users_time_limit(tmp_path):
    # every move reads every cell, and any of 33 cells can be sanded at any time: A* on
    # max-over-states h_max orders the sandings every way and cannot finish; it must use
    # the 4 s it was given and say that time ran out
    domain, problem = slide()
    r, wall = conformant(tmp_path, domain, problem, "--time-limit", "4")
    assert r.exit_code == 3, r.output
    rec = json.loads(r.stdout)
    assert rec["status"] == "limit" and rec["message"] == "time limit", rec
    # the 4 s cover reading and grounding too (the run's limit), the planner gets the rest:
    # most of it, not the second the check used to give up after
    assert rec["stats"]["planner_time_s"] >= 3.0 and wall < 4 * 1.1 + 10


class Split(NativePlanner):
    """Decides every group of checks by case splitting (the planner's debug=split hook)."""

    def _query(self, body):
        text, timeout = super()._query(body)
        return text.replace(" mode=", " debug=split mode=", 1), timeout


@pytest.mark.parametrize("seed", range(8))
def test_case_splitting_agrees_with_trying_every_combination(seed):
    # 7 unknown atoms and a oneof over 3: 384 states, listed for the reference planner and for
    # simulating every plan; the native planner gets the components, and checks its sample
    # plans by enumeration (the default at this size) or by case splitting
    rng = random.Random(900 + seed)
    n = 14
    task = random_task(rng, n=n, m=12)
    free = sorted(rng.sample(range(n), 10))
    cons = (("oneof", tuple(((1 << f, 0),) for f in free[:3])),)
    init = InitialBelief(GroundInit(fixed=rng.getrandbits(n), free=tuple(free), constraints=cons))
    states = init.states()
    assert len(states) == 3 * 2**7
    for mode in ("optimal", "satisficing"):
        lim = Limits(time_s=20)
        with make_planner("reference", task, lim) as ref, make_planner("native", task, lim, mode=mode, workers=1) as nat, \
                Split(task, lim, mode=mode, workers=1) as split:
            r, x, y = ref.solve(states), nat.solve_init(init), split.solve_init(init)
            assert x.status == y.status and x.status in ("solved", "unsolvable"), (x, y)
            assert r.status in (x.status, "limit"), (r, x)  # the reference may run out of time
            if x.solved:
                assert simulate_ok(task, states, x.plan) and simulate_ok(task, states, y.plan)
                if mode == "optimal":
                    assert x.cost == y.cost and (not r.solved or r.cost == x.cost)


def test_a_plan_the_validator_cannot_factor_holds_on_sampled_states(tmp_path):
    # the slide's satisficing plan: every move reads every cell, so the validator's factored
    # check would need all 4 * 2^33 worlds and leaves the plan to the planner's own check. Run
    # it here, with the ground task's Python semantics, from every start with no slippery cell,
    # one, all, and 2,000 random states of B0
    domain, problem = slide()
    (tmp_path / "d.pddl").write_text(domain)
    (tmp_path / "p.pddl").write_text(problem)
    ct = ground_conformant(load_conformant(str(tmp_path / "d.pddl"), str(tmp_path / "p.pddl")))
    init = InitialBelief(ct.init)
    assert init.size == 4 * 2**33
    with make_planner("native", ct.task, Limits(time_s=60), mode="satisficing", workers=1) as nat:
        res = nat.solve_init(init)
    assert res.solved
    base = init.init.fixed & ~mask_of(init.init.free)
    comps = init.components  # the oneof over the start first, then one per cell
    starts = next(c for c in comps if len(c) == 4)
    cells = [c for c in comps if len(c) == 2]
    slippery = [max(c) for c in cells]
    states = {base | s for s in starts} | {base | s | m for s in starts for m in slippery}
    states |= {base | s | sum(slippery) for s in starts}
    rng = random.Random(11)
    for _ in range(2000):
        states.add(base | rng.choice(starts) | sum(rng.choice(c) for c in cells))
    assert simulate_ok(ct.task, states, res.plan)
