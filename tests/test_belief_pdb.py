"""Projection bounds (belief_pdb.py): which patterns are closed, hand-computed
abstract optima, the cost split between patterns an action changes, tables
that grow from new beliefs, giving up over the cap, and the bound against the
breadth-first optimum over beliefs (an independent oracle)."""

from __future__ import annotations

import pytest
from conftest import BENCH, needs_shared
from helpers import bfs_length, cff_files, ground_texts, grounded

from proassist.ground.task import iter_bits
from proassist.planners.base import INF
from proassist.planners.interface import relevant_mask
from proassist.planners.reference.belief_pdb import PatternBound, ProjectionTable, closed_patterns
from proassist.planners.reference.symmetry import Symmetries


def bench(name: str):
    _, ct, ib = grounded(*cff_files(BENCH / name))
    return ct.task, frozenset(ib.states())


def atoms_of(task, mask: int) -> set:
    return {task.fluents[f] for f in iter_bits(mask)}


@needs_shared
def test_emptyroom_splits_into_its_two_coordinates():
    task, b0 = bench("emptyroom/emptyroom_d4-g2")
    patterns = closed_patterns(task, relevant_mask(task))
    assert sorted(sorted(atoms_of(task, p)) for p in patterns) == [
        ["(x p1)", "(x p2)", "(x p3)", "(x p4)"],
        ["(y p1)", "(y p2)", "(y p3)", "(y p4)"],
    ]


@needs_shared
def test_emptyroom_coordinate_optima_by_hand():
    # x unknown in p1..p4, goal x = p3: three `right` squeeze every world into p4,
    # one `left` brings them to p3 — 4 (squeezing left first costs 3 + 2). From
    # x = p1 alone: right, right. Both coordinates alike, so B0 costs 8: the optimum.
    task, b0 = bench("emptyroom/emptyroom_d4-g2")
    bound = PatternBound(task, relevant_mask(task))
    assert bound(b0) == 8 == bfs_length(task, b0)
    assert [t.value(b0) for t in bound.tables] == [4, 4]
    x1 = next(f for f in range(len(task.fluents)) if task.fluents[f] == "(x p1)")
    corner = frozenset(s for s in b0 if s >> x1 & 1)
    xtable = next(t for t in bound.tables if t.pattern >> x1 & 1)
    assert xtable.value(corner) == 2


@needs_shared
@pytest.mark.parametrize("name", ["emptyroom/emptyroom_d8-g4", "cube/cube_d3-g2", "cube/cube_d5-g3"])
def test_exact_where_the_task_decomposes(name):
    task, b0 = bench(name)
    assert PatternBound(task, relevant_mask(task))(b0) == bfs_length(task, b0)


TWO_GOALS = """(define (domain two) (:predicates (a) (b))
  (:action both :effect (and (a) (b))) (:action justa :effect (a)) (:action justb :effect (b)))"""


def test_an_action_changing_two_patterns_is_paid_once():
    # patterns {a} and {b}; `both` reaches the two goals in one step (optimum 1).
    # Each pattern charging it in full would give 1 + 1 = 2; the first takes the
    # costs of `both` and `justa`, the second finds `both` free.
    task, b0 = ground_texts(TWO_GOALS, "(define (problem t) (:domain two) (:init) (:goal (and (a) (b))))")
    bound = PatternBound(task, relevant_mask(task))
    assert bound(b0) == 1 == bfs_length(task, b0)
    assert [t.value(b0) for t in bound.tables] == [1, 0]
    names = [a.name for a in task.actions]
    assert [t.saturated(len(names)) for t in bound.tables] == [
        [1 if n in ("(both)", "(justa)") else 0 for n in names], [0, 0, 0]]


def test_dead_end_of_a_projection_is_a_dead_end():
    # g needs `broken` false, which nothing makes false; the pattern {g, broken} sees it
    dom = """(define (domain d) (:predicates (broken) (g) (h))
      (:action fix :effect (when (not (broken)) (g))) (:action break :effect (broken))
      (:action other :effect (h)))"""
    task, b0 = ground_texts(dom, "(define (problem d) (:domain d) (:init (broken)) (:goal (and (g) (h))))")
    assert PatternBound(task, relevant_mask(task))(b0) == INF
    assert bfs_length(task, b0) is None


@needs_shared
def test_a_table_grown_from_other_beliefs_gives_the_same_values():
    task, b0 = bench("emptyroom/emptyroom_d8-g4")
    mask = relevant_mask(task)
    beliefs = [b0] + [frozenset(list(sorted(b0))[k::5]) for k in range(5)]
    fresh = [PatternBound(task, mask)(b) for b in beliefs]
    shared = PatternBound(task, mask)
    assert [shared(b) for b in reversed(beliefs)] == list(reversed(fresh))
    assert len(shared.tables[0].dist) > 1


@needs_shared
def test_over_the_cap_a_pattern_counts_zero():
    task, b0 = bench("emptyroom/emptyroom_d8-g4")
    mask = relevant_mask(task)
    small = PatternBound(task, mask, cap=5)
    assert small(b0) == 0 and all(t.given_up for t in small.tables)
    p = closed_patterns(task, mask)[0]
    assert ProjectionTable(task, p, [a.cost for a in task.actions], cap=5).value(b0) == 0


@needs_shared
def test_a_table_on_trial_gives_up_on_state_checks():
    """safe-10: one pattern, the whole task; 10 actions on beliefs of up to 10 states."""
    task, b0 = bench("safe/safe_safe-10")
    p = closed_patterns(task, relevant_mask(task))[0]
    costs = [a.cost for a in task.actions]
    assert ProjectionTable(task, p, costs).value(b0) == 10  # one try per combination
    trial = ProjectionTable(task, p, costs)
    trial.max_checks = 10 * 10 * 5  # five beliefs of B0's size
    assert trial.value(b0) == 0 and trial.given_up
    assert trial.checks > trial.max_checks >= trial.checks - 10 * 10


@needs_shared
def test_images_of_a_given_up_pattern_are_not_tried_again(monkeypatch):
    """uts_k-05: B0 (a world at each node) is fixed by every swap of nodes, so the
    closure of visited(n2) overflows as that of visited(n1) does; with the symmetries
    only one of them is explored, and the bound (no table left) is the same."""
    task, b0 = bench("uts/uts_k-05")
    b0 = frozenset(s & relevant_mask(task) for s in b0)
    explored = []
    original = ProjectionTable._explore

    def counting(self, root, deadline):
        explored.append(self.pattern)
        return original(self, root, deadline)

    monkeypatch.setattr(ProjectionTable, "_explore", counting)
    plain = PatternBound(task, relevant_mask(task))
    assert plain(b0) == 0 and plain.tables == []
    tried_plain, explored[:] = list(explored), []
    with_sym = PatternBound(task, relevant_mask(task))
    with_sym.symmetries = Symmetries(task).generators()
    assert with_sym(b0) == 0 and with_sym.tables == []
    assert len(explored) == 1 < len(tried_plain)


BFS_INSTANCES = ["bt/bomb_b5-t5", "coins/coins_p-01", "comm/comm_c-01", "safe/safe_safe-5",
                 "uts/uts_k-02", "dispose/dispose-02-01", "emptyroom/emptyroom_d4-g2",
                 "logistics/logistics_p-p2-2-2", "blocksworld/ipc08-blocks-2", "grid/grid_small_rnd_k2_s1"]


@needs_shared
@pytest.mark.parametrize("name", BFS_INSTANCES)
def test_never_above_the_breadth_first_optimum(name):
    """On B0 and on beliefs one or two steps from it (unit costs)."""
    task, b0 = bench(name)
    bound = PatternBound(task, relevant_mask(task))
    layer = [b0]
    for _ in range(3):
        nxt = []
        for b in layer:
            optimum = bfs_length(task, b)
            h = bound(b)
            assert optimum is None or h <= optimum  # a dead end may get any value
            nxt.extend(frozenset(a.apply(s) for s in b) for a in task.actions
                       if all(a.applicable(s) for s in b))
        layer = sorted(set(nxt), key=sorted)[:6]


@needs_shared
@pytest.mark.parametrize("name", ["comm/comm_c-03", "logistics/logistics_p-p2-2-2", "emptyroom/emptyroom_d8-g4"])
def test_saturated_costs_keep_every_value(name):
    """Rebuilt from scratch under its saturated costs, a table gives the values it
    had at full costs on every belief explored, and the costs left over never go
    negative."""
    task, b0 = bench(name)
    mask = relevant_mask(task)
    full = [int(a.cost) for a in task.actions]
    for p in closed_patterns(task, mask):
        t = ProjectionTable(task, p, full)
        t.value(b0)
        need = t.saturated(len(full))
        assert all(0 <= n <= c for n, c in zip(need, full))
        again = ProjectionTable(task, p, need)
        assert all(again.value(b) == v for b, v in list(t.dist.items())[:300])


@needs_shared
def test_comm_gets_the_stage_advances_once():
    # comm_c-08: nine packets, each needs obtain, certify, request-copy, obtain,
    # certify at its own stage (5 each, whether or not it is noisy), and the stages
    # advance 8 times: 53. Split evenly, the advances would count 8/9 per pattern
    # and the sum would be 49 (measured).
    task, b0 = bench("comm/comm_c-08")
    bound = PatternBound(task, relevant_mask(task))
    assert bound(b0) == 53
    assert sorted(t.value(b0) for t in bound.tables) == [5] * 8 + [13]
