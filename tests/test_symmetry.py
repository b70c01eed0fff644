"""Object swaps and mirrors that map H's task onto itself (planners/symmetry.py,
colour_refinement.py), and the reference planner's search over one belief per class
of symmetric ones."""

from __future__ import annotations

import random

import pytest
from conftest import BENCH, needs_shared
from helpers import bfs_length, cff_files, ground_texts, grounded, reachable_beliefs

from proassist.ground.task import iter_bits
from proassist.pddl.loader import load_conformant
from proassist.planners import SOLVED, Limits
from proassist.planners.reference import symmetry
from proassist.planners.reference.planner import ReferencePlanner
from proassist.planners.reference.symmetry import Symmetries
from proassist.validate.conformant import validate_conformant

VISIT = """(define (domain visit) (:requirements :strips)
  (:predicates (visited ?x) (link ?x ?y))
  (:action visit :parameters (?x) :effect (visited ?x)))"""


def visit_problem(goal: str, init: str = "") -> str:
    return f"""(define (problem p) (:domain visit) (:objects a b c)
      (:init {init}) (:goal (and {goal})))"""


def renamed_state(task, s: int, mapping: dict) -> int:
    """The state with its objects renamed by ``mapping``, computed from the atoms' names."""
    out = 0
    for i in iter_bits(s):
        pred, args = task.atoms[i]
        out |= 1 << task.index[(pred, tuple(mapping.get(x, x) for x in args))]
    return out


class TestWhichSwapsAreSymmetries:
    def test_the_goal_decides(self):
        task, _ = ground_texts(VISIT, visit_problem("(visited a) (visited b)"))
        assert Symmetries(task).classes == [["a", "b"]]  # c is not in the goal

    def test_a_static_fact_breaks_a_swap(self):
        task, _ = ground_texts(VISIT, visit_problem("(visited a) (visited b)", "(link a c)"))
        assert not Symmetries(task)

    def test_all_alike(self):
        task, _ = ground_texts(VISIT, visit_problem("(visited a) (visited b) (visited c)"))
        assert Symmetries(task).classes == [["a", "b", "c"]]

    @needs_shared
    def test_bench_classes(self):
        """uts_k: every node of a complete graph is alike; bomb_b10-t5: the packages,
        and the toilets; blocks: the goal names a tower, nothing is alike."""
        cases = {"uts/uts_k-03": [6], "bt/bomb_b10-t5": [5, 10], "blocksworld/ipc08-blocks-4": []}
        for inst, sizes in cases.items():
            _, ct, _ = grounded(*cff_files(BENCH / inst))
            assert sorted(map(len, Symmetries(ct.task).classes)) == sizes, inst

    @needs_shared
    def test_uts_k_every_swap_of_nodes(self):
        _, ct, _ = grounded(*cff_files(BENCH / "uts" / "uts_k-03"))
        swaps = Symmetries(ct.task).swaps
        assert len(swaps) == 15
        assert {frozenset(s.objects) for s in swaps} == {
            frozenset((f"n{i}", f"n{j}")) for i in range(1, 7) for j in range(i + 1, 7)}


@needs_shared
class TestMirrors:
    def test_a_grid_mirrored_along_the_diagonal_of_robot_and_trash(self):
        """dispose-06-01: the robot starts on p3-3, the trash is on p2-2; nothing else is
        alike, so the one symmetry is p_i-j <-> p_j-i."""
        _, ct, _ = grounded(*cff_files(BENCH / "dispose" / "dispose-06-01"))
        sym = Symmetries(ct.task)
        assert sym.classes == [] and len(sym.mirrors) == 1
        expected = {f"p{i}-{j}": f"p{j}-{i}" for i in range(1, 7) for j in range(1, 7) if i != j}
        assert sym.swaps[sym.mirrors[0]].mapping == expected

    def test_a_line_reversed(self):
        _, ct, _ = grounded(*cff_files(BENCH / "uts" / "uts_l-08"))
        sym = Symmetries(ct.task)
        assert [sym.swaps[k].mapping for k in sym.mirrors] == [{f"n{k}": f"n{17 - k}" for k in range(1, 17)}]

    def test_cities_exchanged_with_their_places_and_trucks(self):
        """logistics_p-p4-3-3: three cities alike, each with a truck and four places;
        the mirrors are two exchanges of cities, beside the swaps of alike packages."""
        _, ct, _ = grounded(*cff_files(BENCH / "logistics" / "logistics_p-p4-3-3"))
        sym = Symmetries(ct.task)
        cities = [sorted(o for o in sym.swaps[k].mapping if o.startswith("c")) for k in sym.mirrors]
        assert cities == [["c0", "c1"], ["c1", "c2"]]
        for k in sym.mirrors:  # a city's truck and places go with it
            m = sym.swaps[k].mapping
            x, y = sorted(o[1:] for o in m if o.startswith("c"))
            assert m[f"t{x}"] == f"t{y}" and all(m[m[o]] == o for o in m)
            assert {m[f"l{x}{i}"][:2] for i in range(4)} == {f"l{y}"}

    def test_none_where_nothing_is_symmetric(self):
        for inst in ("blocksworld/ipc08-blocks-4", "grid/grid_small_rnd_k3_s2"):
            _, ct, _ = grounded(*cff_files(BENCH / inst))
            assert Symmetries(ct.task).mirrors == [], inst


@needs_shared
@pytest.mark.parametrize("inst", ["uts/uts_k-03", "logistics/logistics_p-p4-2-2", "bt/bomb_b10-t5",
                                  "dispose/dispose-04-01", "uts/uts_l-05", "logistics/logistics_p-p4-3-3"])
def test_swap_on_bitsets_is_the_renaming_of_atoms(inst):
    _, ct, ib = grounded(*cff_files(BENCH / inst))
    rng = random.Random(7)
    states = list(ib.states())[:20] + [rng.getrandbits(len(ct.task.fluents)) for _ in range(20)]
    for sw in Symmetries(ct.task).swaps:
        for s in states:
            assert sw.state(s) == renamed_state(ct.task, s, sw.mapping)


@needs_shared
@pytest.mark.parametrize("inst", ["uts/uts_k-02", "uts/uts_k-04", "logistics/logistics_p-p3-3-3",
                                  "uts/uts_l-05", "logistics/logistics_p-p4-3-3"])
def test_representative_is_an_image_of_the_belief(inst):
    _, ct, ib = grounded(*cff_files(BENCH / inst))
    sym = Symmetries(ct.task)
    for b in reachable_beliefs(ct.task, ib.states(), 60, seed=3):
        rep, applied = sym.representative(b)
        image = set(b)
        for k in applied:
            image = {renamed_state(ct.task, s, sym.swaps[k].mapping) for s in image}
        assert image == set(rep)


@needs_shared
@pytest.mark.parametrize("inst", ["uts/uts_k-02", "logistics/logistics_p-p3-3-3", "dispose/dispose-04-01"])
def test_small_groups_give_one_representative_per_class(inst):
    """Up to WHOLE_GROUP elements the representative is canonical: any swap of the
    belief has the same one."""
    _, ct, ib = grounded(*cff_files(BENCH / inst))
    sym = Symmetries(ct.task)
    for b in reachable_beliefs(ct.task, ib.states(), 40, seed=5):
        rep = sym.representative(b)[0]
        for sw in sym.swaps:
            assert sym.representative(frozenset(map(sw.state, b)))[0] == rep


@needs_shared
@pytest.mark.parametrize("inst", ["uts/uts_k-02", "uts/uts_k-03", "coins/coins_p-01",
                                  "logistics/logistics_p-p2-2-4", "bt/bomb_b5-t5", "safe/safe_safe-5",
                                  "uts/uts_l-03", "dispose/dispose-03-01"])
def test_search_with_symmetries_keeps_the_optimum_and_plans_validate(inst):
    folder = BENCH / inst
    _, ct, ib = grounded(*cff_files(folder))
    assert Symmetries(ct.task)
    with_sym = ReferencePlanner(ct.task, Limits(time_s=30)).solve(ib.states())
    without = ReferencePlanner(ct.task, Limits(time_s=30), symmetry=False).solve(ib.states())
    assert with_sym.status == without.status == SOLVED
    assert with_sym.cost == without.cost
    if inst in ("uts/uts_k-02", "coins/coins_p-01", "bt/bomb_b5-t5", "safe/safe_safe-5", "uts/uts_l-03"):
        assert with_sym.cost == bfs_length(ct.task, ib.states())
    m = load_conformant(*cff_files(folder))
    v = validate_conformant(m.domain, m.problem, list(with_sym.plan))  # real actions, mapped back
    assert v.valid and v.cost == with_sym.cost, v.message


@needs_shared
def test_uts_k_04_needs_fewer_expansions_with_symmetries():
    """uts_k-04 (8 alike nodes): Conformant-FF's length is 22 (8 starts, 14 travels),
    the planner proves nothing shorter exists; without symmetries it did not finish
    in 60 s (65,000 expansions)."""
    _, ct, ib = grounded(*cff_files(BENCH / "uts" / "uts_k-04"))
    limits = Limits(time_s=60, expansions=5000)
    r = ReferencePlanner(ct.task, limits).solve(ib.states())
    assert r.status == SOLVED and r.cost == 22
    assert ReferencePlanner(ct.task, limits, symmetry=False).solve(ib.states()).status != SOLVED


@needs_shared
def test_representatives_do_not_depend_on_the_kept_images(monkeypatch):
    """Each swap keeps its images of states up to a share of IMAGES, then starts again;
    with room for one image only, every representative is the same."""
    _, ct, ib = grounded(*cff_files(BENCH / "uts" / "uts_k-04"))
    beliefs = reachable_beliefs(ct.task, ib.states(), 60, seed=11)
    roomy = Symmetries(ct.task)
    monkeypatch.setattr(symmetry, "IMAGES", 1)
    cramped = Symmetries(ct.task)
    assert [cramped.representative(b) for b in beliefs] == [roomy.representative(b) for b in beliefs]
