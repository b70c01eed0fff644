"""The compiled utility tree (search/compiled.py, planner/src/search) against its
specification, the Python search (search/mcts.py): the same seed must give the same
tree — every node's true state, belief, k, statistics and children in the same order —
the same secondary-search answers and the same joint plans."""

from __future__ import annotations

import dataclasses

import pytest
from conftest import REPO

from proassist.runs.config import SolveConfig
from proassist.runs.solve import SolveSession, run_solve
from proassist.search import compiled
from proassist.search.params import SearchParams

pytestmark = pytest.mark.skipif(not compiled.built(), reason="the compiled search was not built (pip install .)")

USAR = REPO / "pddl" / "usar"
DRIVERLOG = REPO / "pddl" / "driverlog"

# An R action H sees only through her own rule for it (a belief variant with when, oneof
# and unknown), beside token and fully observable ones: the four views of the contract.
ROBOT = """
(define (domain rumor)
  (:requirements :strips :typing :conditional-effects)
  (:types room)
  (:constants hall - room)
  (:predicates (robot-at ?r - room) (key-in ?r - room) (open ?r - room) (told ?r - room) (tidy ?r - room))
  (:action move :parameters (?a ?b - room) :precondition (and (robot-at ?a) (not (= ?a ?b)))
    :effect (and (not (robot-at ?a)) (robot-at ?b)) :observation (busy))
  (:action unlock :parameters (?r - room) :precondition (and (robot-at ?r) (key-in ?r))
    :effect (open ?r) :observation (busy))
  (:action tell :parameters (?r - room) :precondition (robot-at hall) :effect (told ?r))
  (:action tell-belief :parameters (?r - room) :precondition (and)
    :effect (and (told ?r) (when (not (key-in ?r)) (oneof (open ?r) (tidy ?r))) (unknown (tidy hall))))
  (:action peek :parameters (?r - room) :precondition (robot-at ?r) :effect (and) :observation none
    :observe (key-in ?r)))
"""
HUMAN = """
(define (domain rumor)
  (:requirements :strips :typing :conditional-effects)
  (:types room)
  (:constants hall - room)
  (:predicates (human-at ?r - room) (key-in ?r - room) (open ?r - room) (done))
  (:action go :parameters (?a ?b - room) :precondition (and (human-at ?a) (not (= ?a ?b)))
    :effect (and (not (human-at ?a)) (human-at ?b)))
  (:action try :parameters (?r - room) :precondition (human-at ?r)
    :effect (when (key-in ?r) (open ?r)))
  (:action enter :parameters (?r - room) :precondition (and (human-at ?r) (open ?r)) :effect (done)))
"""
PROBLEM = """
(define (problem rumor) (:domain rumor)
  (:objects a b c - room)
  (:init (robot-at hall) (human-at hall) (key-in b))
  (:human-init (robot-at hall) (human-at hall) (oneof (key-in a) (key-in b) (key-in c)))
  (:goal (done))
  {robot_goal})
"""


@pytest.fixture
def rumor(write):
    def make(robot_goal=""):
        write("robot-domain.pddl", ROBOT)
        write("human-domain.pddl", HUMAN)
        return write("p.pddl", PROBLEM.format(robot_goal=robot_goal))
    return make


def walk_pairs(a, b, where="root"):
    """Both trees node by node, children in the order they were expanded."""
    yield where, a, b
    assert list(a.children) == list(b.children), f"{where}: children {list(a.children)} != {list(b.children)}"
    for action in a.children:
        yield from walk_pairs(a.children[action], b.children[action], f"{where}/{action}")


def same_tree(session: SolveSession, params: SearchParams) -> tuple:
    python = session.mcts(params, compiled=False)
    generated = session.expander(params).generated
    made = session.mcts(params, compiled=True)
    assert made.iterations == python.iterations
    nodes = 0
    for where, p, c in walk_pairs(python.root, made.tree()):
        nodes += 1
        assert (p.state, p.belief, p.depth, p.k) == (c.state, c.belief, c.depth, c.k), where
        assert (p.visits, p.utility, p.best_valid, p.exhausted) == (c.visits, c.utility, c.best_valid, c.exhausted), where
        if p.evaluation is not None:
            assert (p.evaluation.success, p.evaluation.valid, p.evaluation.human_cost) == \
                (c.evaluation.success, c.evaluation.valid, c.evaluation.human_cost), where
    for n in (1, 2, 3):
        for ranking in ("best", "mean"):
            q = dataclasses.replace(params, best_children=n, ranking=ranking)
            pb, cb = python.best(q), made.best(q)
            assert (pb is None) == (cb is None)
            if pb is not None:
                assert (pb.path(), pb.k, pb.evaluation.human_cost) == (cb.path(), cb.k, cb.evaluation.human_cost)
    pc, cc = python.completed(), made.completed()  # the best valid completion (completion.py)
    assert (pc is None) == (cc is None)
    if pc is not None:
        assert (pc.path(), pc.k, pc.evaluation.human_cost) == (cc.path(), cc.k, cc.evaluation.human_cost)
        assert pc.evaluation.valid
    assert sorted(python.failure_reasons()) == sorted(made.failure_reasons())
    return python, made, nodes, generated


CASES = [(USAR / "running-example.pddl", 3000), (USAR / "study1-legible.pddl", 2000), (USAR / "p01.pddl", 2000),
         (USAR / "p04.pddl", 1500), (DRIVERLOG / "p02.pddl", 1500), (DRIVERLOG / "p04.pddl", 1500),
         # the paper's style: belief variants with forall, when and oneof (docs/semantics.md)
         (REPO / "pddl" / "usar-paper" / "running-example.pddl", 1500), (REPO / "pddl" / "driverlog-paper" / "p02.pddl", 1000)]


@pytest.mark.parametrize("path, m", CASES, ids=lambda x: f"{x.parent.name}/{x.name}" if hasattr(x, "name") else str(x))
@pytest.mark.parametrize("seed", [0, 3])
def test_same_tree_as_the_python_search(path, m, seed):
    with SolveSession(str(path)) as s:
        python, made, nodes, _ = same_tree(s, SearchParams(iterations=m, seed=seed))
        assert nodes > 100  # a tree worth comparing


@pytest.mark.parametrize("variation", [dict(guided=False), dict(count_observable_only=True), dict(budget=4),
                                       dict(exploration=0.5, epsilon=0.1, alpha=0.9), dict(query_batch=2),
                                       dict(query_batch=5, guided=False)])
def test_same_tree_with_other_parameters(variation):
    with SolveSession(str(USAR / "running-example.pddl")) as s:
        same_tree(s, SearchParams(iterations=1500, seed=1, **variation))


@pytest.mark.parametrize("path, m", [CASES[1], CASES[4], CASES[6]], ids=lambda x: getattr(x, "stem", str(x)))
@pytest.mark.parametrize("q", [2, 4])
def test_same_tree_with_rounds_of_queries(path, m, q):
    """Rounds that gather Q beliefs under a virtual loss (--query-batch) grow the same
    tree in both searches."""
    with SolveSession(str(path)) as s:
        _, _, nodes, _ = same_tree(s, SearchParams(iterations=m, seed=1, query_batch=q))
        assert nodes > 100


@pytest.mark.parametrize("robot_goal", ["", "(:robot-goal (told c))"])
@pytest.mark.parametrize("q", [1, 3])
def test_same_tree_with_belief_variants_and_observations(rumor, robot_goal, q):
    with SolveSession(rumor(robot_goal)) as s:
        for seed in range(3):
            _, _, nodes, _ = same_tree(s, SearchParams(iterations=400, seed=seed, query_batch=q))
            assert nodes > 20


def test_random_numbers_are_pythons():
    # the largest seed the options take (2^31 - 1) too
    for seed in (0, 1, 2**31 - 1):
        with SolveSession(str(USAR / "p01.pddl")) as s:
            same_tree(s, SearchParams(iterations=300, seed=seed, guided=False))


@pytest.mark.parametrize("name", ["running-example", "p03"])
def test_same_joint_plan_and_record(name, monkeypatch):
    config = SolveConfig(search=SearchParams(iterations=4000))
    made = run_solve(str(USAR / f"{name}.pddl"), config=config)
    monkeypatch.setenv("PROASSIST_PURE_PYTHON", "1")
    python = run_solve(str(USAR / f"{name}.pddl"), config=config)
    for key in ("status", "robot_plan", "human_plan", "k", "objective", "iterations", "stats", "valid"):
        assert made[key] == python[key], key


def test_pure_python_is_chosen_by_the_environment(monkeypatch):
    monkeypatch.setenv("PROASSIST_PURE_PYTHON", "1")
    assert not compiled.wanted()
    monkeypatch.setenv("PROASSIST_PURE_PYTHON", "0")
    assert compiled.wanted()
    monkeypatch.setattr(compiled, "_search", None)
    assert not compiled.wanted()
    with pytest.raises(RuntimeError):
        compiled.wanted(True)
