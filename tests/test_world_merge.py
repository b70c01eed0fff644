"""Merging the worlds of a belief that differ only in goal fluents nothing reads
(planners/world_merge.py): which fluents qualify, hand-computed merges, and
along random walks the merged belief allows the same actions and reaches the
goal at the same steps as the belief itself; the breadth-first optimum from the
merged B0 is the one from B0; the merged product of B0's components is the merged
B0; a B0 over the cap is solved once merged."""

from __future__ import annotations

import random

import pytest
from conftest import BENCH, needs_shared
from helpers import bfs_length, cff_files, cff_reference, ground_texts, grounded

from proassist.belief.errors import BeliefTooLarge
from proassist.belief.initial import InitialBelief
from proassist.ground.task import holds
from proassist.planners import SOLVED, Limits
from proassist.planners.plan_check import product_states
from proassist.planners.reference.planner import ReferencePlanner
from proassist.planners.world_merge import WorldMerge
from proassist.validate.conformant import validate_conformant

BOMBS = """(define (domain bombs) (:types bomb toilet)
  (:predicates (armed ?b - bomb) (clogged ?t - toilet) (done ?b - bomb))
  (:action dunk :parameters (?b - bomb ?t - toilet) :precondition (not (clogged ?t))
    :effect (and (when (armed ?b) (not (armed ?b))) (done ?b) (clogged ?t)))
  (:action flush :parameters (?t - toilet) :effect (not (clogged ?t))))"""


def bombs_problem(goal: str, init: str = "(unknown (armed b1)) (unknown (armed b2))") -> str:
    return f"""(define (problem b2) (:domain bombs) (:objects b1 b2 - bomb t1 - toilet)
      (:init {init}) (:goal {goal}))"""


def fluents(task, mask: int) -> set:
    return {task.fluents[i] for i in range(len(task.fluents)) if mask >> i & 1}


class TestWhichFluentsMerge:
    def test_goal_fluents_no_condition_reads(self):
        task, _ = ground_texts(BOMBS, bombs_problem("(and (not (armed b1)) (not (armed b2)) (done b1))"))
        m = WorldMerge(task)
        # armed is read by dunk's effect condition: it stays; done is read by nothing
        assert fluents(task, m.all_true) == {"(done b1)"} and m.any_true == 0

    def test_negated_goal_fluents_merge_by_either(self):
        task, b0 = ground_texts(BOMBS, bombs_problem(
            "(and (not (done b1)) (not (done b2)))", "(unknown (done b1)) (unknown (done b2))"))
        m = WorldMerge(task)
        assert fluents(task, m.any_true) == {"(done b1)", "(done b2)"}
        merged = m(b0)  # four worlds, one core: each done held somewhere, so in the one world
        assert len(b0) == 4 and len(merged) == 1
        assert fluents(task, next(iter(merged))) == {"(done b1)", "(done b2)"}

    def test_positive_goal_fluents_merge_by_both(self):
        task, b0 = ground_texts(BOMBS, bombs_problem(
            "(and (done b1) (done b2))", "(unknown (done b1)) (unknown (done b2)) (unknown (clogged t1))"))
        merged = WorldMerge(task)(b0)
        # clogged is read (dunk's precondition): two cores, and done held in all their worlds in none
        assert len(b0) == 8 and len(merged) == 2
        assert all(fluents(task, s) <= {"(clogged t1)"} for s in merged)

    def test_a_disjunctive_goal_merges_nothing(self):
        task, b0 = ground_texts(BOMBS, bombs_problem(
            "(or (done b1) (done b2))", "(unknown (done b1)) (unknown (done b2))"))
        m = WorldMerge(task)
        assert m.free == 0 and m(b0) == frozenset(b0)


# ------------------------------------ the merged belief behaves like the belief
MERGING = ["bt/bomb_b5-t1", "bt/bomb_b5-t5", "coins/coins_p-01", "comm/comm_c-03", "uts/uts_k-02",
           "uts/uts_l-03", "dispose/dispose-02-01", "safe/safe_safe-5", "ring/ring2_r2"]


def conformant_actions(task, belief) -> list:
    return [a for a in task.actions if all(a.applicable(s) for s in belief)]


@needs_shared
@pytest.mark.parametrize("inst", MERGING)
def test_random_walks_see_the_same_actions_and_goal(inst):
    _, ct, ib = grounded(*cff_files(BENCH / inst))
    task, merge = ct.task, WorldMerge(ct.task)
    assert merge.free, "an instance chosen to have fluents that merge"
    rng = random.Random(inst)
    for _ in range(30):
        b = ib.states()
        m = merge(b)
        for _ in range(40):
            acts = conformant_actions(task, b)
            assert [a.name for a in conformant_actions(task, m)] == [a.name for a in acts]
            assert all(holds(task.goal, s) for s in b) == all(holds(task.goal, s) for s in m)
            if not acts:
                break
            a = rng.choice(acts)
            b = frozenset(a.apply(s) for s in b)
            m = merge(a.apply(s) for s in m)  # merging again after a step changes nothing either
            assert merge(b) == m


@needs_shared
@pytest.mark.parametrize("inst", ["ring/ring2_r2", "ring/ring2_r3"])
def test_breadth_first_optimum_from_the_merged_belief(inst):
    _, ct, ib = grounded(*cff_files(BENCH / inst))
    b0 = ib.states()
    merged = WorldMerge(ct.task)(b0)
    assert len(merged) < len(b0)
    assert bfs_length(ct.task, merged) == bfs_length(ct.task, b0)


@needs_shared
@pytest.mark.parametrize("inst", ["bt/bomb_b10-t5", "comm/comm_c-05", "coins/coins_p-08", "uts/uts_k-03"])
def test_merged_components_give_the_merged_belief(inst):
    _, ct, ib = grounded(*cff_files(BENCH / inst))
    p = ReferencePlanner(ct.task)
    base, comps = p.project_components(ib)
    assert product_states(base, comps, 10**6) == p.project(ib.states())


@needs_shared
def test_a_belief_over_the_cap_is_solved_once_merged():
    """ring2_r7: 15,309 worlds, 896 once merged (which windows are locked matters only
    at the end); the plan is validated on all of them and no longer than Conformant-FF's."""
    model, ct, _ = grounded(*cff_files(BENCH / "ring" / "ring2_r7"))
    init = InitialBelief(ct.init, 10_000)
    with pytest.raises(BeliefTooLarge):
        init.states()
    r = ReferencePlanner(ct.task, Limits(time_s=60)).solve_init(init)
    assert r.status == SOLVED and r.stats["belief_size"] == 896
    v = validate_conformant(model.domain, model.problem, list(r.plan), 10**5)
    assert v.valid and v.cost == r.cost <= cff_reference()["ring/ring2_r7"][1]


@needs_shared
def test_over_the_cap_even_merged_says_so():
    _, ct, _ = grounded(*cff_files(BENCH / "ring" / "ring2_r7"))
    with pytest.raises(BeliefTooLarge, match=r"initial belief \(15309 states, merged to 896\) too large: "
                                             r"896 states exceed the cap of 100"):
        ReferencePlanner(ct.task).solve_init(InitialBelief(ct.init, 100))


@needs_shared
def test_uts_k05_is_solved_once_meeting_worlds_merge():
    """uts_k-05 (10 nodes, a complete graph): 10 starts, then 18 travels gather the
    worlds at one node and tour from there — Conformant-FF's 28. Merged, the worlds that
    met are one, and the search needs 529 expansions (measured); without merging,
    37,103 in 300 s did not reach the goal (docs/reference-planner.md)."""
    model, ct, ib = grounded(*cff_files(BENCH / "uts" / "uts_k-05"))
    r = ReferencePlanner(ct.task, Limits(time_s=60, expansions=2_000)).solve(ib.states())
    assert r.status == SOLVED and r.cost == cff_reference()["uts/uts_k-05"][1] == 28
    v = validate_conformant(model.domain, model.problem, list(r.plan))
    assert v.valid and v.cost == 28
