"""LM-cut on one state: hand-computed values (negative goals, an action whose two
conditional effects reach two goals at once, dead ends), and admissibility
against the exact classical distance h* (a backward Dijkstra over the whole
reachable state space, hstar.py) on every explored state of bench instances
from families with conditional effects, negative conditions and disjunctions."""

from __future__ import annotations

import random

import pytest
from conftest import BENCH, needs_shared
from helpers import bfs_length, cff_files, ground_texts, grounded

from proassist.planners.base import INF
from proassist.planners.reference import hstar
from proassist.planners.reference.belief_landmarks import landmark_bound
from proassist.planners.reference.hmax import HMax
from proassist.planners.reference.hstar import HStar
from proassist.planners.reference.lmcut import LMCut

BOMBS = """(define (domain bombs) (:types bomb toilet)
  (:predicates (armed ?b - bomb) (clogged ?t - toilet))
  (:action dunk :parameters (?b - bomb ?t - toilet) :precondition (not (clogged ?t))
    :effect (and (when (armed ?b) (not (armed ?b))) (clogged ?t)))
  (:action flush :parameters (?t - toilet) :effect (not (clogged ?t))))"""
BOMBS_P = """(define (problem b3) (:domain bombs) (:objects b1 b2 b3 - bomb t1 - toilet)
  (:init (armed b1) (armed b2) (armed b3)) (:goal (and (not (armed b1)) (not (armed b2)) (not (armed b3)))))"""

TWO_AT_ONCE = """(define (domain twice) (:predicates (p) (q) (g1) (g2))
  (:action both :effect (and (when (p) (g1)) (when (q) (g2))))
  (:action one :effect (g1)) (:action other :effect (g2))
  (:action spoil :effect (and (not (p)) (not (q)))))"""


def test_negative_goals_count():
    # three armed bombs, each needs its own dunk: h* = 3 + 2 flushes; the relaxation
    # keeps the dunks (one landmark per bomb) and drops the flushes. h_max drops
    # negative goals altogether.
    task, [s] = ground_texts(BOMBS, BOMBS_P)
    assert LMCut(task)(s) == 3
    assert HMax(task)(s) == 0
    assert HStar(task)(s) == 5


def test_operators_of_one_action_share_its_cost():
    # 'both' reaches g1 and g2 through two conditional effects in one step: h* = 1.
    # Pricing each effect on its own would give 2 (checked by hand). 'spoil' keeps p
    # and q from being static, else grounding would make both effects unconditional.
    task, [s] = ground_texts(TWO_AT_ONCE, "(define (problem t) (:domain twice) (:init (p) (q)) (:goal (and (g1) (g2))))")
    assert LMCut(task)(s) == 1 == HStar(task)(s)
    task, [s] = ground_texts(TWO_AT_ONCE, "(define (problem t) (:domain twice) (:init (p)) (:goal (and (g1) (g2))))")
    assert LMCut(task)(s) == 2 == HStar(task)(s)


def test_goal_true_and_dead_end():
    task, [s] = ground_texts(BOMBS, BOMBS_P.replace("(armed b1) (armed b2) (armed b3)", ""))
    assert LMCut(task)(s) == 0
    dead = """(define (domain dead) (:predicates (broken) (g))
      (:action fix :precondition (not (broken)) :effect (g)))"""
    task, [s] = ground_texts(dead, "(define (problem d) (:domain dead) (:init (broken)) (:goal (g)))")
    assert LMCut(task)(s) == INF


def test_disjunctive_goal_takes_the_cheaper_term():
    dom = """(define (domain dg) (:predicates (a) (b) (c))
      (:action ma :effect (a)) (:action mb :effect (b)) (:action mc :precondition (b) :effect (c)))"""
    task, [s] = ground_texts(dom, "(define (problem d) (:domain dg) (:init) (:goal (or (a) (and (b) (c)))))")
    assert LMCut(task)(s) == 1


ADMISSIBILITY = ["bt/bomb_b5-t5", "uts/uts_k-04", "dispose/dispose-04-01", "coins/coins_p-08",
                 "emptyroom/emptyroom_d24-g12", "cube/cube_d11-g6", "blocksworld/ipc08-blocks-4",
                 "safe/safe_safe-30", "logistics/logistics_p-p2-2-2", "grid/grid_small_rnd_k2_s1"]


@needs_shared
@pytest.mark.parametrize("name", ADMISSIBILITY)
def test_never_above_the_exact_distance(name):
    folder = BENCH / name
    if not folder.exists():
        pytest.skip(f"{name} not in the bench")
    _, ct, ib = grounded(*cff_files(folder))
    task = ct.task
    exact = HStar(task, cap=200_000, budget=10**7)
    lmcut, keeping = LMCut(task), LMCut(task, keep_ties=True)
    states = sorted(ib.states())[:20]
    for s in states:
        exact(s)
    checked = [t for t in exact.memo if exact.memo[t] < INF][:3000]
    assert checked, "no exact value to compare with"
    over = [t for t in checked if max(lmcut(t), keeping(t)) > exact.memo[t] + 1e-9]
    assert not over
    # and it is not trivial: somewhere it sees more than h_max
    hmax = HMax(task)
    assert any(lmcut(t) > hmax(t) for t in checked) or name.startswith(("emptyroom", "cube", "safe"))


class FromScratch(LMCut):
    """Checks each incremental update of h_max against h_max computed anew."""

    def __init__(self, task, keep_ties):
        super().__init__(task, keep_ties, compiled=False)  # the Python steps are checked
        self.updates = 0

    def _lower(self, dist, pcf, chosen, cost, cheaper):
        super()._lower(dist, pcf, chosen, cost, cheaper)
        fresh, _, _ = self._hmax(self.initial_facts(self.current), cost)
        assert all(a == b or abs(a - b) <= 1e-9 for a, b in zip(dist, fresh))
        for o, p in enumerate(pcf):  # each choice is a precondition of largest h_max
            assert p < 0 or dist[p] == max(dist[q] for q in self.op_pre[o])
            assert p < 0 or o in chosen[p]  # and the operators are filed under it
        assert sum(map(len, chosen)) == sum(p >= 0 for p in pcf)
        self.updates += 1

    def _compute(self, s):
        self.current = s
        return super()._compute(s)


@needs_shared
@pytest.mark.parametrize("keep_ties", [False, True])
@pytest.mark.parametrize("name", ADMISSIBILITY)
def test_incremental_h_max_equals_h_max_anew(name, keep_ties):
    _, ct, ib = grounded(*cff_files(BENCH / name))
    checker = FromScratch(ct.task, keep_ties)
    exact = HStar(ct.task, cap=20_000, budget=10**6)
    for s in sorted(ib.states())[:5]:
        exact(s)
    for t in sorted(exact.memo)[:200]:
        checker(t)
    assert checker.updates > 0


# ------------------------------------------------ the belief's landmark bound
@needs_shared
def test_safe_needs_every_combination():
    # safe-n: one world per right combination, each world's one landmark is trying it
    _, ct, ib = grounded(*cff_files(BENCH / "safe" / "safe_safe-30"))
    b0 = ib.states()
    h = HStar(ct.task)
    assert h.belief(b0) == 1 and landmark_bound(h.lmcut, b0) == 30


@needs_shared
@pytest.mark.parametrize("name", ["dispose/dispose-04-01", "uts/uts_k-04", "safe/safe_safe-10",
                                  "logistics/logistics_p-p2-3-2"])
def test_unit_cost_packing_equals_the_general_partitioning(name):
    """With every action costing the same, the bound counts landmarks disjoint from
    those taken before, compiled (LandmarkCountKernel) or in Python; the general cost
    partitioning must give the same."""
    _, ct, ib = grounded(*cff_files(BENCH / name))
    task = ct.task
    fast, python, general = LMCut(task, compiled=True), LMCut(task, compiled=False), LMCut(task)
    assert fast.uniform_cost == 1 and fast.counter is not None and python.counter is None
    general.uniform_cost = None
    rng = random.Random(7)
    b = frozenset(ib.states())
    seen = 0
    for _ in range(60):
        assert landmark_bound(fast, b) == landmark_bound(python, b) == landmark_bound(general, b)
        seen += landmark_bound(fast, b) > 0
        moves = [a for a in task.actions if all(a.applicable(s) for s in b)]
        if not moves:
            break
        b = frozenset(rng.choice(moves).apply(s) for s in b)
    assert seen


@needs_shared
def test_uts_cuts_without_the_start_that_needs_a_travel_first():
    """uts_k-02 (four nodes, all joined): from the world at n1, LM-cut's cut for
    visiting y is {start(y), travel(., y)}, but start(y) visits y only after a travel
    into y, so the landmark is the travels into y. With the worlds' {start(x)} the
    bound at B0 is 4 + 4 = 8, by hand; the optimum is 10 (Conformant-FF's length)."""
    _, ct, ib = grounded(*cff_files(BENCH / "uts" / "uts_k-02"))
    task = ct.task
    lmcut = LMCut(task)
    names = [a.name for a in task.actions]
    at_n1 = next(s for s in ib.states() if s >> task.fluents.index("(at n1)") & 1)
    found = {frozenset(names[a] for a in lmcut.landmark_actions[k]) for k in lmcut.landmarks(at_n1)}
    travels_into = {y: frozenset(f"(travel {x} {y})" for x in ("n1", "n2", "n3", "n4") if x != y)
                    for y in ("n2", "n3", "n4")}
    assert found == {frozenset({"(start n1)"}), *travels_into.values()}
    assert lmcut(at_n1) == 4  # LM-cut's own value keeps the whole cuts
    # every world's cuts so when LM-cut keeps its choices on ties (the other rule has
    # one world cut differently, for 7)
    assert landmark_bound(LMCut(task, keep_ties=True), frozenset(ib.states())) == 8


BFS_INSTANCES = ["bt/bomb_b5-t5", "coins/coins_p-01", "comm/comm_c-01", "safe/safe_safe-5",
                 "uts/uts_k-02", "dispose/dispose-02-01", "emptyroom/emptyroom_d4-g2",
                 "logistics/logistics_p-p2-2-2", "blocksworld/ipc08-blocks-2"]


@needs_shared
@pytest.mark.parametrize("name", BFS_INSTANCES)
def test_landmark_bound_never_exceeds_the_breadth_first_optimum(name):
    """On B0 and on every belief one or two steps from it (unit costs)."""
    _, ct, ib = grounded(*cff_files(BENCH / name))
    task = ct.task
    lmcut = LMCut(task)
    layer = [frozenset(ib.states())]
    for _ in range(3):
        nxt = []
        for b in layer:
            optimum = bfs_length(task, b)
            bound = landmark_bound(lmcut, b)
            assert (optimum is None and bound <= INF) or bound <= optimum
            nxt.extend(frozenset(a.apply(s) for s in b) for a in task.actions
                       if all(a.applicable(s) for s in b))
        layer = sorted(set(nxt), key=sorted)[:6]


@needs_shared
def test_h_star_falls_back_once_its_budget_is_spent(monkeypatch):
    # bomb_b10-t10: each state's space overflows the cap; with no budget left
    # HStar answers max(h_max, LM-cut) at once, which is exact here (one dunk per armed bomb)
    _, ct, ib = grounded(*cff_files(BENCH / "bt" / "bomb_b10-t10"))
    b0 = ib.states()
    spent = HStar(ct.task, budget=0)
    assert spent.belief(b0) == 10 and not spent.memo  # nothing explored, nothing claimed exact
    exploring = HStar(ct.task, cap=50, budget=10**6)  # given up after MAX_OVERFLOWS overflows
    assert exploring.belief(b0) == 10 and exploring.overflows == hstar.MAX_OVERFLOWS and exploring.budget == 0
    monkeypatch.setattr(hstar, "MAX_OVERFLOWS", 10**6)
    exploring = HStar(ct.task, cap=50, budget=10**6)  # each overflow spends only its own work
    assert exploring.belief(b0) == 10 and exploring.overflows > 2 and 0 < exploring.budget < 10**6
