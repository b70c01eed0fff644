"""The reference planner's beliefs and successors (planners/belief_space.py): the
compiled BeliefSpaceKernel against the Python code, and both against the definition
(an action applies where its precondition holds in every state; its successor is the
set of the states' projected successors, merged), on random walks over instances with
merged goal fluents (uts, dispose), disjunctive preconditions and symmetries; and the
compiled greedy representative against Symmetries._greedy."""

from __future__ import annotations

import pytest
from conftest import BENCH, needs_shared
from helpers import cff_files, ground_texts, grounded, reachable_beliefs

from proassist.ground.task import holds
from proassist.planners.interface import relevant_mask
from proassist.planners.reference import belief_space
from proassist.planners.reference.belief_space import BeliefSpace, CompiledBeliefSpace
from proassist.planners.reference.symmetry import Symmetries
from proassist.planners.world_merge import WorldMerge

INSTANCES = ["uts/uts_k-04", "dispose/dispose-04-01", "logistics/logistics_p-p2-3-3", "bt/bomb_b5-t5",
             "blocksworld/ipc08-blocks-3", "safe/safe_safe-10", "comm/comm_c-08", "grid/grid_small_rnd_k2_s1"]

# an `or` precondition (a DNF of two terms) and a goal fluent nothing reads (v), whose
# worlds are merged
OR_DOMAIN = """(define (domain d) (:requirements :disjunctive-preconditions)
  (:predicates (p) (q) (r) (v))
  (:action a :precondition (or (p) (q)) :effect (and (r) (when (p) (v))))
  (:action b :precondition (r) :effect (v))
  (:action c :effect (when (q) (not (q))))
  (:action d :effect (when (q) (and (p) (not (q))))))"""
OR_PROBLEM = """(define (problem x) (:domain d)
  (:init (oneof (p) (q)) (unknown (v))) (:goal (and (v) (r))))"""


def spaces(task):
    mask, merge = relevant_mask(task), WorldMerge(task)
    return (BeliefSpace(task, mask, merge),
            CompiledBeliefSpace(belief_space.kernel_class("BeliefSpaceKernel", True), task, mask, merge))


def walks(task, start, n=120, seed=5) -> list:
    mask, merge = relevant_mask(task), WorldMerge(task)
    beliefs = [start] + reachable_beliefs(task, start, n, seed)
    return list(dict.fromkeys(merge(s & mask for s in b) for b in beliefs))


def by_definition(task, b) -> list:
    mask, merge = relevant_mask(task), WorldMerge(task)
    out = []
    for ai, a in enumerate(task.actions):
        if all(holds(a.pre, s) for s in b):
            nb = merge(a.apply(s) & mask for s in b)
            if nb != b:
                out.append((ai, nb))
    return out


def check_successors(task, beliefs):
    for space in spaces(task):
        keys = [space.key(b) for b in beliefs]
        assert [space.belief(k) for k in keys] == beliefs
        assert len(set(keys)) == len(beliefs)  # distinct beliefs, distinct keys
        for b, k in zip(beliefs, keys):
            got = [(ai, space.belief(nk)) for ai, nk in space.successors(k)]
            assert got == by_definition(task, b), (type(space).__name__, sorted(b))
            assert all(space.key(nb) == nk for (_, nb), (_, nk) in zip(got, space.successors(k)))


@needs_shared
@pytest.mark.parametrize("inst", INSTANCES)
def test_successors_and_keys_as_defined_either_way(inst):
    _, ct, ib = grounded(*cff_files(BENCH / inst))
    check_successors(ct.task, walks(ct.task, frozenset(ib.states())))


def test_disjunctive_precondition_and_merged_worlds():
    task, b0 = ground_texts(OR_DOMAIN, OR_PROBLEM)
    assert any(len(a.pre) == 2 for a in task.actions) and WorldMerge(task).free
    beliefs = walks(task, frozenset(b0), 30)
    check_successors(task, beliefs)

    def atoms(b):
        return {frozenset(task.true_atoms(s)) for s in b}

    def succ(space, b, name):
        return {task.actions[ai].name: space.belief(k) for ai, k in space.successors(space.key(b))}.get(name)

    start = beliefs[0]  # by hand: (unknown (v)) is merged away, p or q
    assert atoms(start) == {frozenset({"(p)"}), frozenset({"(q)"})}
    for space in spaces(task):
        assert succ(space, start, "(b)") is None  # r holds in no world
        assert atoms(succ(space, start, "(c)")) == {frozenset({"(p)"}), frozenset()}
        after_a = succ(space, start, "(a)")  # (or p q) holds in both worlds
        assert atoms(after_a) == {frozenset({"(p)", "(r)", "(v)"}), frozenset({"(q)", "(r)"})}
        # d makes both worlds p, r: they differ only in v, which holds in one, so it goes
        assert atoms(succ(space, after_a, "(d)")) == {frozenset({"(p)", "(r)"})}


@needs_shared
@pytest.mark.parametrize("inst", ["uts/uts_k-04", "uts/uts_k-05", "bt/bomb_b5-t5", "safe/safe_safe-10",
                                  "logistics/logistics_p-p4-3-3", "bt/bomb_b10-t10"])
def test_compiled_greedy_representative_is_the_python_one(inst):
    _, ct, ib = grounded(*cff_files(BENCH / inst))
    sym = Symmetries(ct.task)
    assert sym and not sym.whole_group
    python, compiled = spaces(ct.task)
    for b in walks(ct.task, frozenset(ib.states()), 150, seed=7):
        rb, swaps = sym.representative(b)
        none, cswaps, rk = compiled.greedy(compiled.key(b), sym)
        assert none is None and compiled.belief(rk) == rb and list(cswaps) == list(swaps)
        assert python.greedy(python.key(b), sym)[:2] == (rb, swaps)


@needs_shared
def test_kept_successors_and_states_start_again_alike(monkeypatch):
    """With room for one kept successor, and every state forgotten at each new search,
    both spaces still give the definition's successors; keys of a forgotten numbering
    are refused, never misread."""
    monkeypatch.setattr(belief_space, "SUCCESSORS", 1)
    monkeypatch.setattr(belief_space, "STATES", 0)
    _, ct, ib = grounded(*cff_files(BENCH / "uts/uts_k-04"))
    beliefs = walks(ct.task, frozenset(ib.states()), 40)
    check_successors(ct.task, beliefs)
    _, compiled = spaces(ct.task)
    k = compiled.key(beliefs[3])
    compiled.begin()
    assert compiled.size() == 0
    with pytest.raises(ValueError, match="not numbered"):
        compiled.successors(k)
    assert compiled.belief(compiled.key(beliefs[3])) == beliefs[3]


def test_bad_arguments_are_python_errors():
    _, compiled = spaces(ground_texts(OR_DOMAIN, OR_PROBLEM)[0])
    for bad in (b"\x80", b"ab\x00", b"\xff" * 5 + b"\x01"):  # open, repeated, over 32 bits
        with pytest.raises(ValueError, match="not a belief key"):
            compiled.belief(bad)
    with pytest.raises(ValueError, match="not numbered"):
        compiled.belief(b"abc")  # 97, 195, 294
    with pytest.raises(TypeError):
        compiled.key(["not a state"])
    with pytest.raises(OverflowError):
        compiled.key([-1])
