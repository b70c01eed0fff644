"""The CFF-dialect writer on every instance of the conformant bench (extends
tests/test_writer.py, which round-trips a sample of instances and subsets):

- every B0 written from its components (``encode_product``, what the cff backend
  sends for an initial belief — never listed), re-read with our parser, is the same
  belief, compared component by component without listing it;
- every B0 of at most LISTED states, written from its listed states
  (``write_conformant``, what the backend sends at a search node), re-read, is the
  same set of states;
- both texts keep to Conformant-FF's dialect."""

from __future__ import annotations

import pytest
from cff_dialect import ComponentAtoms, atoms_of, dialect_violations, read_back
from conftest import BENCH, needs_shared
from helpers import bench_instances, bench_params, cff_files, grounded, instance_id

from proassist.belief.encode import encode_belief, encode_product, write_conformant, write_encoded
from proassist.ground.task import mask_of

pytestmark = needs_shared  # every test reads the bench
INSTANCES = [instance_id(f) for f in bench_instances()]
LISTED = 2000
# Our reader's B0 enumeration takes seconds per thousand world clauses (blocksworld's
# beliefs are no product: one world atom per state, a clause per world and fluent);
# larger encodings are checked for the dialect only, and only to this size.
REREAD_CLAUSES = 1000
DIALECT_CLAUSES = 10_000


def test_the_bench_is_all_there():
    assert len(INSTANCES) == 122  # bench/conformant/README.md


@pytest.mark.parametrize("inst", bench_params(INSTANCES))
def test_b0_written_from_components_reads_back_the_same(inst):
    model, ct, ib = grounded(*cff_files(BENCH / inst))
    task = ct.task
    base = ib.init.fixed & ~mask_of(ib.init.free)
    enc = encode_product(base, ib.components, task)
    if len(enc.ors) > DIALECT_CLAUSES:
        pytest.skip(f"{len(enc.ors)} clauses: too large to check in the test budget")
    dt, pt = write_encoded(model.domain, model.problem, enc)
    assert dialect_violations(dt, pt) == []
    if len(enc.ors) > REREAD_CLAUSES:
        return
    _, task2, ib2 = read_back(dt, pt)
    assert ib2.size == ib.size
    for comp in ib2.components:  # world atoms never tell apart two states that are the same
        assert len({atoms_of(task2, c) for c in comp}) == len(comp)
    before, after = ComponentAtoms(task, ib), ComponentAtoms(task2, ib2)
    for span in before.spans:
        assert after.projection(span) == before.projection(span)
    every = frozenset(task.atoms) | frozenset(task2.atoms) | set(task.static_facts) | set(task2.static_facts)
    rest = every - frozenset().union(*before.spans)
    assert after.projection(rest) == before.projection(rest)
    # same size, same projections on a partition of the atoms: the same belief


@pytest.mark.parametrize("inst", bench_params(INSTANCES))
def test_listed_b0_reads_back_the_same(inst):
    model, ct, ib = grounded(*cff_files(BENCH / inst))
    task = ct.task
    if ib.size > LISTED:
        pytest.skip(f"{ib.size} states: compared from its components above")
    states = ib.states()
    enc = encode_belief(states, task)
    if len(enc.ors) > REREAD_CLAUSES:
        pytest.skip(f"{len(enc.ors)} clauses: too large to re-read in the test budget")
    dt, pt = write_conformant(model.domain, model.problem, task, states)
    assert dialect_violations(dt, pt) == []
    _, task2, ib2 = read_back(dt, pt)
    again = ib2.states()
    assert len(again) == len(states)
    assert {atoms_of(task2, s) for s in again} == {atoms_of(task, s) for s in states}
