"""The CFF-dialect writer (pddl/writer.py + belief/encode.py): writing a belief and
reading it back with our own parser, grounder and InitialBelief yields exactly
the same set of states (as sets of atoms, static facts included, the writer's
fresh pa-world atoms ignored); and the text keeps to the Conformant-FF dialect."""

from __future__ import annotations

import random

import pytest
from cff_dialect import atoms_of, dialect_violations, read_back
from conftest import BENCH, REPO, needs_shared
from helpers import belief_atoms, cff_files, grounded, ipc_files

from proassist.belief.encode import encode_belief, write_conformant
from proassist.belief.initial import InitialBelief
from proassist.belief.update import replay
from proassist.ground.conformant import ground_conformant
from proassist.ground.macopp import ground_macopp
from proassist.pddl import parse_domain, parse_problem
from proassist.pddl.loader import ConformantModel, load_macopp


def round_trip(domain, problem, task, states):
    dt, pt = write_conformant(domain, problem, task, states)
    assert dialect_violations(dt, pt) == []
    p2, task2, ib2 = read_back(dt, pt)
    states2 = ib2.states()
    assert {atoms_of(task2, s) for s in states2} == belief_atoms(task, states)
    assert len(states2) == len(states)  # one world atom per state at most: no duplicates hide
    return p2


# ------------------------------------------------------- hand-made beliefs
DOMAIN = """
(define (domain w)
  (:requirements :adl :typing :action-costs)
  (:types cell)
  (:constants c0 - cell)
  (:predicates (at ?c - cell) (dirty ?c - cell) (link ?a ?b - cell) (done))
  (:functions (total-cost) - number)
  (:action move :parameters (?a ?b - cell) :precondition (and (at ?a) (link ?a ?b))
    :effect (and (not (at ?a)) (at ?b) (increase (total-cost) 1)))
  (:action clean :parameters (?c - cell)
    :effect (when (at ?c) (and (not (dirty ?c)) (when (dirty c0) (done))
                               (forall (?d - cell) (when (link ?c ?d) (when (dirty ?d) (dirty ?c))))))))
"""
PROBLEM = """
(define (problem w1) (:domain w) (:objects c1 c2 c3 - cell)
  (:init (link c0 c1) (link c1 c2) (link c2 c3) (unknown (at c0)) (unknown (at c1)) (unknown (at c2))
         (unknown (at c3)) (unknown (dirty c0)) (unknown (dirty c1)) (unknown (dirty c2)) (unknown (dirty c3)))
  (:goal (and (done) (forall (?c - cell) (not (dirty ?c))))))
"""


@pytest.fixture(scope="module")
def hand():
    d = parse_domain(DOMAIN)
    p = parse_problem(PROBLEM, d.vocab)
    ct = ground_conformant(ConformantModel(d, p))
    return d, p, ct.task


def states_of(task, *worlds):
    out = []
    for w in worlds:
        s = 0
        for a in w:
            s |= 1 << task.fluents.index(f"({a})")
        out.append(s)
    return frozenset(out)


class TestHandMade:
    def test_single_state_is_all_facts(self, hand):
        d, p, task = hand
        states = states_of(task, ("at c1", "dirty c2"))
        enc = encode_belief(states, task)
        assert enc.unknown == [] and enc.oneofs == [] and enc.ors == []
        assert set(enc.known) == {"(link c0 c1)", "(link c1 c2)", "(link c2 c3)", "(at c1)", "(dirty c2)"}
        round_trip(d, p, task, states)

    def test_product_of_unknowns(self, hand):
        d, p, task = hand
        states = states_of(task, ("at c1",), ("at c1", "dirty c0"), ("at c1", "dirty c3"), ("at c1", "dirty c0", "dirty c3"))
        enc = encode_belief(states, task)
        assert sorted(enc.unknown) == ["(dirty c0)", "(dirty c3)"] and enc.oneofs == enc.ors == []
        round_trip(d, p, task, states)

    def test_exactly_one(self, hand):
        d, p, task = hand
        states = states_of(task, ("at c0",), ("at c1",), ("at c2",), ("at c3",))
        enc = encode_belief(states, task)
        assert enc.oneofs == [["(at c0)", "(at c1)", "(at c2)", "(at c3)"]] and enc.ors == []
        round_trip(d, p, task, states)

    def test_blocking_clauses(self, hand):
        d, p, task = hand
        all_but_one = [w for w in itertools_product(["dirty c1", "dirty c2", "dirty c3"]) if len(w) != 3]
        states = states_of(task, *all_but_one)
        enc = encode_belief(states, task)
        assert enc.ors == [[("(dirty c1)", False), ("(dirty c2)", False), ("(dirty c3)", False)]]
        round_trip(d, p, task, states)

    def test_world_atoms_for_arbitrary_sets(self, hand):
        d, p, task = hand
        cells = ["at c0", "at c1", "at c2", "at c3", "dirty c0", "dirty c1", "dirty c2", "dirty c3"]
        rng = random.Random(7)
        worlds = [tuple(a for a in cells if rng.random() < 0.5) for _ in range(6)]
        states = states_of(task, *worlds)
        enc = encode_belief(states, task)
        assert enc.world_predicates  # 2^8 - 6 missing combinations: too many to block
        p2 = round_trip(d, p, task, states)
        assert p2.goal == p.goal

    def test_independent_components_are_split(self, hand):
        d, p, task = hand
        # (at ·) exactly one of c0, c1 times (dirty c2, dirty c3) not both: 2 * 3 states
        worlds = [(a,) + x for a in ("at c0", "at c1") for x in ((), ("dirty c2",), ("dirty c3",))]
        states = states_of(task, *worlds)
        enc = encode_belief(states, task)
        assert enc.oneofs == [["(at c0)", "(at c1)"]]
        assert enc.ors == [[("(dirty c2)", False), ("(dirty c3)", False)]]
        round_trip(d, p, task, states)

    def test_nested_when_and_costs_are_flattened_away(self, hand):
        d, p, task = hand
        b0 = InitialBelief(ground_conformant(ConformantModel(d, p)).init).states()  # every atom open
        dt, pt = write_conformant(d, p, task, b0)
        assert dialect_violations(dt, pt) == []
        d2 = parse_domain(dt)
        # same ground behaviour: apply every action to every state of a belief, both ways
        t2 = ground_conformant(ConformantModel(d2, parse_problem(pt, d2.vocab))).task
        rng = random.Random(3)
        for _ in range(50):
            atoms = [a for a in task.atoms if rng.random() < 0.4]
            s1 = sum(1 << task.index[a] for a in atoms)
            s2 = sum(1 << t2.index[a] for a in atoms)
            for a in task.actions:
                b = t2.action_named(a.name)
                assert b is not None and a.applicable(s1) == b.applicable(s2)
                if a.applicable(s1):
                    assert set(task.true_atoms(a.apply(s1))) == set(t2.true_atoms(b.apply(s2)))

    def test_empty_belief_cannot_be_written(self, hand):
        d, p, task = hand
        with pytest.raises(ValueError):
            encode_belief(frozenset(), task)


def itertools_product(atoms):
    out = [()]
    for a in atoms:
        out += [o + (a,) for o in out]
    return out


# ---------------------------------------------------------------- the bench
FULL_B0 = ["bt/bomb_b5-t1", "bt/bomb_b10-t1", "coins/coins_p-08", "comm/comm_c-05", "cube/cube_d5-g3",
           "dispose/dispose-03-01", "emptyroom/emptyroom_d12-g6", "grid/grid_small_rnd_k3_s2",
           "logistics/logistics_p-p3-3-3", "ring/ring2_r4", "safe/safe_safe-30", "uts/uts_l-05",
           "blocksworld/ipc08-blocks-3"]


@needs_shared
@pytest.mark.parametrize("inst", FULL_B0)
def test_bench_b0_round_trip(inst):
    model, ct, ib = grounded(*cff_files(BENCH / inst))
    round_trip(model.domain, model.problem, ct.task, ib.states())


@needs_shared
@pytest.mark.parametrize("inst", FULL_B0 + ["blocksworld/ipc08-blocks-5", "ring/ring2_r6"])
@pytest.mark.parametrize("size", [1, 2, 7, 40])
def test_bench_random_subsets_round_trip(inst, size):
    model, ct, ib = grounded(*cff_files(BENCH / inst))
    states = sorted(ib.states())
    subset = frozenset(random.Random(f"{inst}/{size}").sample(states, min(size, len(states))))
    round_trip(model.domain, model.problem, ct.task, subset)


@needs_shared
@pytest.mark.parametrize("inst", ["dispose/dispose-02-01", "blocksworld/ipc08-blocks-2", "ring/ring2_r3"])
def test_writing_from_the_ipc_dialect(inst):
    """The IPC originals' (and ...)/(not ...)/formula oneofs come out in the CFF dialect."""
    model, ct, ib = grounded(*ipc_files(BENCH / inst))
    round_trip(model.domain, model.problem, ct.task, ib.states())


def test_macopp_belief_after_robot_steps():
    """What 'solve --dump-problems' writes: H's domain, the merged vocabulary, B_k."""
    m = load_macopp(str(REPO / "tests" / "data" / "toy" / "p.pddl"))
    inst = ground_macopp(m)
    b0 = InitialBelief(inst.human_init).states()
    for plan in ([], ["(tidy hall)"], ["(move hall b)", "(pick medkit b)"]):
        states = replay(inst, b0, plan)[-1].belief if plan else b0
        round_trip(m.human, m.problem, inst.task, states)
