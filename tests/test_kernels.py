"""The compiled heuristics (planner/pyext) against their specification, the Python
code of lmcut.py, hmax.py and hstar.py (the compiled beliefs and successors of
belief_space.py: test_belief_space.py; the landmark count: test_lmcut.py): on the states
of random walks over bench instances from every family with conditional effects,
negative conditions or disjunctions, LM-cut gives the same value and the same landmarks,
in the same order, under both rules on ties, h_max the same value, and h*'s exploration
the same values, overflows and work; the reference planner finds the same optima and
expands the same beliefs with either. pip install builds them, so a missing build fails here rather
than being skipped."""

from __future__ import annotations

import time

import pytest
from conftest import BENCH, needs_shared
from helpers import cff_files, ground_texts, grounded, reachable_beliefs

from proassist.planners import Limits
from proassist.planners.base import INF, DeadlineReached
from proassist.planners.reference import kernels
from proassist.planners.reference.belief_space import BeliefSpace, CompiledBeliefSpace
from proassist.planners.reference.hmax import HMax
from proassist.planners.reference.hstar import HStar
from proassist.planners.reference.lmcut import LMCut
from proassist.planners.reference.planner import ReferencePlanner

FAMILIES = ["bt/bomb_b5-t5", "uts/uts_k-04", "dispose/dispose-04-01", "coins/coins_p-08",
            "emptyroom/emptyroom_d24-g12", "cube/cube_d11-g6", "blocksworld/ipc08-blocks-4",
            "safe/safe_safe-30", "logistics/logistics_p-p2-2-2", "logistics/logistics_p-p4-3-3",
            "grid/grid_small_rnd_k2_s1", "grid/grid_small_rnd_k3_s2", "comm/comm_c-08",
            "bt/bomb_b10-t10", "uts/uts_l-08"]


def landmarks(lm: LMCut, s: int) -> list:
    return [lm.landmark_actions[k] for k in lm.landmarks(s)]


def walk_states(name: str, n: int = 600) -> tuple:
    _, ct, ib = grounded(*cff_files(BENCH / name))
    states = set(ib.states())
    for b in reachable_beliefs(ct.task, ib.states(), 60, seed=3):
        states.update(b)
        if len(states) > n:
            break
    return ct.task, sorted(states)[:n]


def test_built():
    assert kernels.built()


@needs_shared
@pytest.mark.parametrize("keep_ties", [False, True])
@pytest.mark.parametrize("name", FAMILIES)
def test_lmcut_same_values_and_cuts_as_the_python_code(name, keep_ties):
    task, states = walk_states(name)
    compiled, python = LMCut(task, keep_ties, compiled=True), LMCut(task, keep_ties, compiled=False)
    assert compiled.kernel is not None and python.kernel is None
    positive = 0
    for s in states:
        v = python(s)
        assert compiled(s) == v, s
        assert landmarks(compiled, s) == landmarks(python, s), s
        positive += 0 < v < INF
    assert positive  # the comparison saw real cuts


@needs_shared
@pytest.mark.parametrize("name", FAMILIES)
def test_hmax_same_values_as_the_python_code(name):
    task, states = walk_states(name)
    compiled, python = HMax(task, compiled=True), HMax(task, compiled=False)
    assert compiled.kernel is not None and python.kernel is None
    values = [python(s) for s in states]
    assert [compiled(s) for s in states] == values
    assert any(0 < v < INF for v in values)


@needs_shared
@pytest.mark.parametrize("cap, budget", [(5_000, 2_000_000), (40, 10**9)])
@pytest.mark.parametrize("name", FAMILIES)
def test_hstar_same_values_and_work_as_the_python_code(name, cap, budget):
    """The compiled exploration meets the same states and spends the same work: the
    same values, states given up on (overflows), and budget left, whether the spaces fit
    the cap or not."""
    task, states = walk_states(name, 150)
    compiled, python = (HStar(task, cap, budget, compiled=c) for c in (True, False))
    assert compiled.kernel is not None and python.kernel is None
    assert [compiled(s) for s in states] == [python(s) for s in states]
    assert compiled.memo == python.memo and compiled.too_large == python.too_large
    assert (compiled.budget, compiled.overflows) == (python.budget, python.overflows)
    assert python.memo or python.overflows  # explored, or given up on


@needs_shared
def test_hstar_exploration_stops_at_the_deadline():
    task, states = walk_states("bt/bomb_b10-t10", 1)  # a space of thousands of states
    h = HStar(task, compiled=True)
    h.deadline = time.perf_counter() - 1
    with pytest.raises(DeadlineReached):
        h(states[0])


def test_dead_end_has_no_cuts():
    task, [s] = ground_texts(
        """(define (domain d) (:predicates (p) (g)) (:action a :precondition (p) :effect (g)))""",
        """(define (problem q) (:domain d) (:init) (:goal (g)))""")
    for compiled in (True, False):
        lm = LMCut(task, compiled=compiled)
        assert lm(s) == INF and lm.landmarks(s) == ()
        assert HMax(task, compiled=compiled)(s) == INF


@needs_shared
@pytest.mark.parametrize("name", ["uts/uts_k-04", "logistics/logistics_p-p2-3-3", "dispose/dispose-04-01",
                                  "grid/grid_small_rnd_k2_s1", "blocksworld/ipc08-blocks-3"])
def test_reference_planner_the_same_with_either(name, monkeypatch):
    _, ct, ib = grounded(*cff_files(BENCH / name))
    results = []
    for pure in ("1", "0"):
        monkeypatch.setenv("PROASSIST_PURE_PYTHON", pure)
        p = ReferencePlanner(ct.task, Limits(time_s=60))
        assert (p.lmcut.kernel is None) == (p.h.hmax.kernel is None) == (p.h.kernel is None) == (pure == "1")
        assert isinstance(p.space, CompiledBeliefSpace) == (pure == "0")
        r = p.solve(frozenset(ib.states()))
        results.append((r.status, r.cost, r.stats["expanded"]))
    assert results[0] == results[1] and results[0][0] == "solved"


def test_without_the_build_the_python_code_runs(monkeypatch):
    task, [s] = ground_texts(
        """(define (domain d) (:predicates (p) (g)) (:action a :precondition (p) :effect (g))
           (:action b :effect (p)))""",
        """(define (problem q) (:domain d) (:init) (:goal (g)))""")
    monkeypatch.setattr(kernels, "_kernels", None)
    lm, hm = LMCut(task), HMax(task)
    assert lm.kernel is None and hm.kernel is None
    assert isinstance(ReferencePlanner(task).space, BeliefSpace)
    assert lm(s) == 2 and hm(s) == 2
    with pytest.raises(RuntimeError, match="not built"):
        LMCut(task, compiled=True)
