"""Parallel evaluation: with several planner workers, a node's children are asked about
together (speculation, search/mcts.py and the compiled core), so the batches go to the
pool at once — and the answer must not depend on the number of workers."""

from __future__ import annotations

import pytest
from cff_fakes import compat_wrapper
from conftest import REPO

from proassist.planners.config import PlannerConfig
from proassist.runs.config import SolveConfig
from proassist.runs.solve import SolveSession, run_solve
from proassist.search.params import SearchParams

USAR = REPO / "pddl" / "usar"
DRIVERLOG = REPO / "pddl" / "driverlog"
SAME = ("status", "robot_plan", "human_plan", "k", "objective", "iterations", "valid", "unassisted_cost")


def _answer(path, planner: PlannerConfig, m: int, q: int = 1) -> dict:
    rec = run_solve(str(path), config=SolveConfig(search=SearchParams(iterations=m, query_batch=q), planner=planner))
    return {**{k: rec[k] for k in SAME}, "nodes": rec["stats"]["nodes"], "evaluations": rec["stats"]["evaluations"]}


@pytest.mark.parametrize("path, m", [(USAR / "running-example.pddl", 3000), (DRIVERLOG / "p02.pddl", 2000)],
                         ids=["running-example", "driverlog-p02"])
def test_same_answer_for_every_number_of_native_workers(path, m):
    one = _answer(path, PlannerConfig("native", workers=1), m)
    for workers in (2, 3):
        assert _answer(path, PlannerConfig("native", workers=workers), m) == one


@pytest.mark.parametrize("q", [2, 4])
def test_rounds_give_the_same_answer_for_every_number_of_workers(q):
    one = _answer(USAR / "running-example.pddl", PlannerConfig("native", workers=1), 3000, q)
    assert one["status"] == "found"
    for workers in (2, 3):
        assert _answer(USAR / "running-example.pddl", PlannerConfig("native", workers=workers), 3000, q) == one


def _batches(monkeypatch, session) -> list:
    sizes = []
    solve_many = session.planner.solve_many
    monkeypatch.setattr(session.planner, "solve_many", lambda beliefs: sizes.append(len(beliefs)) or solve_many(beliefs))
    return sizes


@pytest.mark.parametrize("compiled", [True, False])
def test_rounds_hand_the_pool_q_beliefs_at_once(compiled, monkeypatch):
    """With --query-batch Q a round ends once Q beliefs wait, so the pool gets them
    together, even from one worker's point of view (the answer must not depend on it).
    Only a round cut short (its waiting leaves are all that is left to select, or the
    search ends) asks fewer."""
    with SolveSession(str(USAR / "p01.pddl")) as s:
        sizes = _batches(monkeypatch, s)
        search = s.mcts(SearchParams(iterations=2000, query_batch=3), compiled=compiled)
    assert search.iterations == 2000 and len(sizes) > 10
    assert sum(n >= 3 for n in sizes) >= 0.8 * len(sizes), sizes


@pytest.mark.parametrize("compiled", [True, False])
def test_rounds_do_not_depend_on_an_earlier_search(compiled):
    """What a round waits for is what this search has asked, not what the session's
    caches hold from an earlier search: the same parameters give the same tree again."""
    params = SearchParams(iterations=1500, query_batch=3, seed=2)

    def tree(search):
        root = search.tree() if compiled else search.root
        return [(n.state, n.visits, n.utility) for n in root.walk()]

    with SolveSession(str(USAR / "study1-legible.pddl")) as s:
        first = tree(s.mcts(params, compiled=compiled))
        again = tree(s.mcts(params, compiled=compiled))
    assert len(first) > 100 and first == again


@pytest.mark.parametrize("compiled", [True, False])
def test_children_go_to_the_pool_together(compiled, monkeypatch):
    with SolveSession(str(USAR / "p01.pddl"), config=SolveConfig(planner=PlannerConfig(workers=2))) as s:
        sizes = _batches(monkeypatch, s)
        s.mcts(SearchParams(iterations=500), compiled=compiled)
    assert max(sizes) > 1  # batches, not one query at a time


def test_one_worker_asks_one_belief_at_a_time(monkeypatch):
    with SolveSession(str(USAR / "p01.pddl")) as s:
        sizes = _batches(monkeypatch, s)
        s.mcts(SearchParams(iterations=500))
    assert set(sizes) == {1}


@pytest.mark.parametrize("q", [1, 2])
def test_same_answer_with_two_conformant_ff_processes(tmp_path, q):
    """Conformant-FF's backend through proassist's compatible mode as the binary (a
    process a query, as with the real one): two workers give the same joint plan, with
    one node's children asked ahead (Q = 1) and with rounds of two queries."""
    cff = compat_wrapper(tmp_path)
    one = _answer(USAR / "p01.pddl", PlannerConfig("cff", cff=cff, workers=1), 100, q)
    two = _answer(USAR / "p01.pddl", PlannerConfig("cff", cff=cff, workers=2), 100, q)
    assert one == two and one["status"] == "found"
