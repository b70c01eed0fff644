"""B0: every complete state of a conformant init (closed world).

Hand-computed beliefs for unknown / oneof / or / IPC oneof-over-formulas; on the
bench, both dialects of every instance give the same B0 (same size for all,
same states up to 10^4) and agree with the independent backtracking enumerator
of validate/lifted.py; the cap refuses large beliefs with a clear message.
"""

from __future__ import annotations

import pytest
from conftest import needs_shared
from helpers import belief_atoms, bench_instances, bench_params, cff_files, grounded, instance_id, ipc_files

from proassist.belief.errors import BeliefTooLarge
from proassist.belief.initial import InconsistentInit, InitialBelief
from proassist.ground.conformant import ground_conformant
from proassist.pddl import PDDLError, parse_domain, parse_problem
from proassist.pddl.errors import InputError
from proassist.pddl.loader import ConformantModel
from proassist.validate.lifted import LiftedModel, enumerate_init

SMALL = 10**4
DOMAIN = """(define (domain x) (:types obj) (:constants o1 o2 - obj)
  (:predicates (a) (b) (c) (d) (x) (y) (z) (at ?o - obj) (red ?o - obj))
  (:action touch :effect (and (not (a)) (not (b)) (not (c)) (not (d)) (not (x)) (not (y)) (not (z))
                              (forall (?o - obj) (and (not (at ?o)) (not (red ?o)))))))"""


def b0(init: str, cap: int = 10**6):
    """B0 of ``init`` as a set of frozensets of atom texts (closed world)."""
    d = parse_domain(DOMAIN)
    p = parse_problem(f"(define (problem q) (:domain x) (:init {init}) (:goal (a)))", d.vocab)
    ct = ground_conformant(ConformantModel(d, p))
    ib = InitialBelief(ct.init, cap)
    return ib, {frozenset(ct.task.true_atoms(s)) for s in ib.states()}


def S(*atoms):
    return frozenset(f"({a})" for a in atoms)


class TestByHand:
    def test_complete_init_is_one_state(self):
        ib, states = b0("(a) (at o1)")
        assert states == {S("a", "at o1")} and ib.size == 1

    def test_unknown(self):
        _, states = b0("(a) (unknown (b)) (unknown (c))")
        assert states == {S("a"), S("a", "b"), S("a", "c"), S("a", "b", "c")}

    def test_oneof_of_atoms(self):
        _, states = b0("(unknown (a)) (unknown (b)) (unknown (c)) (oneof (a) (b) (c))")
        assert states == {S("a"), S("b"), S("c")}

    def test_or_clause(self):
        _, states = b0("(unknown (a)) (unknown (b)) (or (a) (b))")
        assert states == {S("a"), S("b"), S("a", "b")}

    def test_or_with_negative_literals(self):
        # (or (not a) (not b)): everything but {a, b}
        _, states = b0("(unknown (a)) (unknown (b)) (or (not (a)) (not (b)))")
        assert states == {S(), S("a"), S("b")}

    def test_oneof_with_or_and_unknown(self):
        # x free; exactly one of a, b; a implies x:  {a x}, {b}, {b x}
        _, states = b0("(unknown (x)) (unknown (a)) (unknown (b)) (oneof (a) (b)) (or (not (a)) (x))")
        assert states == {S("a", "x"), S("b"), S("b", "x")}

    def test_ipc_oneof_over_formulas(self):
        # exactly one of (a and b), c — over the open atoms a, b, c:
        # {a b} (c false), and c with a, b not both true: {c} {a c} {b c}
        _, states = b0("(and (oneof (and (a) (b)) (c)))")
        assert states == {S("a", "b"), S("c"), S("a", "c"), S("b", "c")}

    def test_ipc_oneof_over_literals_and_negation(self):
        # (not a) fixes a even though a occurs in the oneof; so b holds
        _, states = b0("(and (not (a)) (oneof (a) (b)) (d))")
        assert states == {S("b", "d")}
        # a negative member: exactly one of (not a), b
        _, states = b0("(and (oneof (not (a)) (b)))")
        assert states == {S(), S("a", "b")}

    def test_ipc_or_over_formulas(self):
        # at least one of (a and b), (not c): all 8 states but {c} {a c} {b c}
        _, states = b0("(and (or (and (a) (b)) (not (c))))")
        assert states == {S(), S("a"), S("b"), S("a", "b"), S("a", "b", "c")}

    def test_lifted_atoms_and_facts_combine(self):
        _, states = b0("(and (red o1) (oneof (at o1) (at o2)))")
        assert states == {S("red o1", "at o1"), S("red o1", "at o2")}

    def test_independent_groups_multiply(self):
        ib, states = b0("(unknown (x)) (unknown (a)) (unknown (b)) (unknown (c)) (oneof (a) (b) (c))"
                        " (unknown (at o1)) (unknown (at o2)) (unknown (y)) (oneof (at o1) (at o2) (y))"
                        " (unknown (z))")
        assert ib.size == len(states) == 3 * 3 * 2 * 2
        assert sorted(len(c) for c in ib.components) == [2, 2, 3, 3]

    def test_empty_belief_is_an_input_error(self):
        with pytest.raises(InconsistentInit) as info:
            b0("(unknown (a)) (unknown (b)) (oneof (a) (b)) (or (not (a))) (or (not (b)))")
        assert isinstance(info.value, InputError) and "the initial belief is empty" in str(info.value)

    def test_oneof_with_only_known_members_is_decided_at_once(self):
        with pytest.raises(InconsistentInit):
            b0("(and (a) (b) (oneof (a) (b)))")  # both true: not exactly one
        _, states = b0("(and (a) (oneof (a) (b)))")
        assert states == {S("a")}

    def test_fact_and_its_negation(self):
        with pytest.raises(PDDLError) as info:
            b0("(and (a) (not (a)))")
        assert "says both (a) and (not (a))" in info.value.message

    def test_cap(self):
        init = " ".join(f"(unknown ({p}))" for p in "abcdx")
        ib, states = b0(init, cap=32)
        assert len(states) == 32
        with pytest.raises(BeliefTooLarge) as info:
            b0(init, cap=31)
        assert str(info.value) == "initial belief too large: 32 states exceed the cap of 31 (raise it with --max-belief)"
        assert info.value.size == 32 and isinstance(info.value, InputError)


@needs_shared
def test_huge_beliefs_are_sized_without_being_built():
    # bomb_b100-t1: 100 independent (oneof (armed b) (narmed b)) groups -> 2^100 states
    folder = [f for f in bench_instances() if f.name == "bomb_b100-t1"][0]
    _, ct, _ = grounded(*cff_files(folder))
    ib = InitialBelief(ct.init, cap=10**6)
    assert ib.size == 2**100 and len(ib.components) == 100
    with pytest.raises(BeliefTooLarge) as info:
        ib.states()
    assert f"{2**100} states exceed the cap of 1000000" in str(info.value)


@needs_shared
def test_a_component_over_the_cap_stops_enumeration():
    # blocks-5: the on/clear/holding constraints tie every fluent into one component of 1674 states
    folder = [f for f in bench_instances() if f.name == "ipc08-blocks-5"][0]
    _, ct, ib = grounded(*cff_files(folder))
    assert ib.size == 1674 and len(ib.components) == 1
    with pytest.raises(BeliefTooLarge):
        InitialBelief(ct.init, cap=1000)


# ------------------------------------------------------------ the bench
@needs_shared
@pytest.mark.parametrize("folder", bench_params(bench_instances()), ids=instance_id)
def test_both_dialects_give_the_same_b0(folder):
    _, ct_c, ib_c = grounded(*cff_files(folder))
    _, ct_i, ib_i = grounded(*ipc_files(folder))
    assert ib_c.size == ib_i.size
    if ib_c.size <= SMALL:
        assert belief_atoms(ct_c.task, ib_c.states()) == belief_atoms(ct_i.task, ib_i.states())


def _small(folder) -> bool:
    return grounded(*cff_files(folder))[2].size <= 2000


@needs_shared
@pytest.mark.parametrize("folder", bench_params([f for f in bench_instances() if _small(f)]), ids=instance_id)
def test_b0_agrees_with_the_lifted_enumerator(folder):
    """The validator's enumerator shares nothing with grounding or InitialBelief."""
    for files in (cff_files(folder), ipc_files(folder)):
        model, ct, ib = grounded(*files)
        lifted = enumerate_init(LiftedModel(model.problem.vocab, model.problem.init.fvalues), model.problem.init)
        assert set(lifted) == belief_atoms(ct.task, ib.states())


@needs_shared
def test_sizes_of_some_bench_beliefs_by_hand():
    """Sizes counted by hand from the IPC problem files (orig/)."""
    sizes = {f.name: grounded(*cff_files(f))[2].size for f in bench_instances()}
    assert sizes["bomb_b5-t1"] == 2**5  # 5 bombs, each armed or not
    assert sizes["cube_d3-g2"] == 3**3  # (oneof (x p1) (x p2) (x p3)), the same for y and z
    assert sizes["safe_safe-10"] == 10  # (oneof (right-combination c1) ... (right-combination c10))
    assert sizes["uts_k-04"] == 8  # (oneof (at n1) ... (at n8))
    # exactly one (pos w_i) of 3; per window (or (not locked) closed): 3 of the 4 (closed, locked) pairs
    assert sizes["ring2_r3"] == 3 * 3**3
