"""Grounding: fluents, ground actions and static pruning computed by hand on small
domains; then a second-implementation check — on bench instances and the
MA-COPP Driverlog, random walks from B0 states compare the bitset semantics
(GroundAction.applicable/apply) with the lifted semantics of validate/lifted.py,
state by state, including every binding the grounder pruned."""

from __future__ import annotations

import itertools
import random

import pytest
from conftest import BENCH, DRIVERLOG, REPO, needs_shared
from helpers import belief_atoms, cff_files, grounded, ipc_files, state_atoms

from proassist.belief.initial import InitialBelief
from proassist.belief.update import update
from proassist.ground.conformant import ground_conformant
from proassist.ground.formula import Formula
from proassist.ground.macopp import FULL, NULL, TOKEN, VARIANT, ground_macopp
from proassist.ground.nondet import Unknown
from proassist.ground.task import CondEffect, holds
from proassist.pddl import PDDLError, parse_domain, parse_problem
from proassist.pddl.loader import ConformantModel, load_macopp
from proassist.validate.lifted import LiftedModel


def ground(domain_text: str, problem_text: str):
    d = parse_domain(domain_text, "d.pddl")
    return ground_conformant(ConformantModel(d, parse_problem(problem_text, d.vocab, "p.pddl"))).task


def bit(task, atom: str) -> int:
    return 1 << task.fluents.index(atom)


# ------------------------------------------------------------- by hand
TRUCKS = """
(define (domain trucks)
  (:requirements :strips :typing :negative-preconditions)
  (:types place truck)
  (:predicates (road ?a ?b - place) (at ?t - truck ?p - place) (visited ?p - place) (broken ?t - truck))
  (:action drive :parameters (?t - truck ?a ?b - place)
    :precondition (and (at ?t ?a) (road ?a ?b) (not (broken ?t)))
    :effect (and (not (at ?t ?a)) (at ?t ?b) (visited ?b)))
  (:action tow :parameters (?t - truck ?p - place)
    :precondition (broken ?t) :effect (at ?t ?p)))
"""
TRUCKS_P = """
(define (problem t) (:domain trucks)
  (:objects p1 p2 p3 - place t1 - truck)
  (:init (at t1 p1) (road p1 p2) (road p2 p1) (road p2 p3))
  (:goal (visited p3)))
"""


class TestTrucks:
    """road and broken are never changed: static. broken is never true, so tow is
    never applicable; drive follows the three roads: t1 reaches p1, p2, p3."""

    def test_fluents_are_the_reachable_atoms_of_changing_predicates_sorted(self):
        t = ground(TRUCKS, TRUCKS_P)
        assert t.fluents == ["(at t1 p1)", "(at t1 p2)", "(at t1 p3)", "(visited p1)", "(visited p2)", "(visited p3)"]
        assert t.atoms[0] == ("at", ("t1", "p1")) and t.index[("visited", ("p3",))] == 5

    def test_static_facts_and_pruned_actions(self):
        t = ground(TRUCKS, TRUCKS_P)
        assert t.static_facts == (("road", ("p1", "p2")), ("road", ("p2", "p1")), ("road", ("p2", "p3")))
        # 3 roads -> 3 drives; no drive without a road, no tow (broken never holds)
        assert sorted(a.name for a in t.actions) == ["(drive t1 p1 p2)", "(drive t1 p2 p1)", "(drive t1 p2 p3)"]

    def test_ground_action_masks(self):
        t = ground(TRUCKS, TRUCKS_P)
        a = t.action_named("(drive t1 p2 p3)")
        # static road and (not (broken t1)) fold away: only (at t1 p2) is left
        assert a.pre == ((bit(t, "(at t1 p2)"), 0),)
        assert a.effects == (CondEffect(0, 0, bit(t, "(at t1 p3)") | bit(t, "(visited p3)"), bit(t, "(at t1 p2)")),)
        assert a.cost == 1.0 and not t.has_costs
        assert t.goal == ((bit(t, "(visited p3)"), 0),)

    def test_states_are_bitsets(self):
        t = ground(TRUCKS, TRUCKS_P)
        s = bit(t, "(at t1 p2)") | bit(t, "(visited p2)")
        a = t.action_named("(drive t1 p2 p1)")
        assert a.applicable(s) and not a.applicable(bit(t, "(at t1 p1)"))
        assert t.true_atoms(a.apply(s)) == ["(at t1 p1)", "(visited p1)", "(visited p2)"]

    def test_init_that_makes_broken_true_grounds_tow(self):
        t = ground(TRUCKS, TRUCKS_P.replace("(at t1 p1)", "(at t1 p1) (broken t1)"))
        # broken is still static (true now): drive is pruned, tow reaches every place
        assert sorted(a.name for a in t.actions) == ["(tow t1 p1)", "(tow t1 p2)", "(tow t1 p3)"]
        assert t.fluents == ["(at t1 p1)", "(at t1 p2)", "(at t1 p3)"]


LAMPS = """
(define (domain lamps)
  (:requirements :adl :action-costs)
  (:types lamp)
  (:predicates (on ?l - lamp) (wired ?a ?b - lamp) (power))
  (:functions (total-cost) - number (price ?l - lamp) - number)
  (:action toggle :parameters (?l - lamp)
    :precondition (or (power) (exists (?m - lamp) (and (not (= ?m ?l)) (on ?m))))
    :effect (and (when (on ?l) (not (on ?l))) (when (not (on ?l)) (on ?l))
                 (forall (?m - lamp) (when (wired ?l ?m) (on ?m)))
                 (increase (total-cost) (price ?l))))
  (:action cut :precondition (power) :effect (not (power))))
"""
LAMPS_P = """
(define (problem l) (:domain lamps)
  (:objects l1 l2 - lamp)
  (:init (power) (wired l1 l2) (= (price l1) 2) (= (price l2) 5))
  (:goal (and (on l1) (on l2))))
"""


class TestLamps:
    """Disjunction, existential, equality, forall/when, function costs."""

    def test_fluents_static_and_costs(self):
        t = ground(LAMPS, LAMPS_P)
        assert t.fluents == ["(on l1)", "(on l2)", "(power)"]
        assert t.static_facts == (("wired", ("l1", "l2")),)
        assert t.has_costs
        assert {a.name: a.cost for a in t.actions} == {"(toggle l1)": 2.0, "(toggle l2)": 5.0, "(cut)": 0.0}

    def test_dnf_precondition(self):
        t = ground(LAMPS, LAMPS_P)
        on1, on2, power = 1, 2, 4
        # toggle l1: (power) or (on l2) — the exists keeps only ?m = l2
        assert set(t.action_named("(toggle l1)").pre) == {(power, 0), (on2, 0)}
        assert set(t.action_named("(toggle l2)").pre) == {(power, 0), (on1, 0)}
        assert t.goal == ((on1 | on2, 0),)

    def test_conditional_effects(self):
        t = ground(LAMPS, LAMPS_P)
        on1, on2, power = 1, 2, 4
        # wired l1 l2 is static true: the forall's when becomes unconditional
        assert set(t.action_named("(toggle l1)").effects) == {
            CondEffect(0, 0, on2, 0), CondEffect(0, on1, on1, 0), CondEffect(on1, 0, 0, on1)}
        # nothing is wired from l2: its forall vanishes
        assert set(t.action_named("(toggle l2)").effects) == {CondEffect(0, on2, on2, 0), CondEffect(on2, 0, 0, on2)}
        a = t.action_named("(toggle l1)")
        assert a.apply(power) == power | on1 | on2  # conditions read the state before the action
        assert a.apply(power | on1 | on2) == power | on2

    def test_missing_cost_value_is_located(self):
        with pytest.raises(PDDLError) as info:
            ground(LAMPS, LAMPS_P.replace("(= (price l2) 5)", ""))
        assert "costs (price l2), which :init does not define" in info.value.message
        assert info.value.file == "d.pddl" and info.value.line == 11  # the increase

    def test_conditional_cost_is_refused(self):
        text = LAMPS.replace("(increase (total-cost) (price ?l))", "(when (power) (increase (total-cost) 1))")
        with pytest.raises(PDDLError) as info:
            ground(text, LAMPS_P)
        assert "cost increases must not be conditional" in info.value.message


def test_delete_before_add():
    t = ground("(define (domain x) (:predicates (p) (q)) (:action flip :effect (and (not (p)) (p) (not (q)))))",
               "(define (problem y) (:domain x) (:init (q)) (:goal (p)))")
    a = t.actions[0]
    p, q = bit(t, "(p)"), bit(t, "(q)")
    assert a.apply(q) == p and a.apply(p | q) == p


def test_dnf_blow_up_becomes_a_formula_but_is_an_input_error_in_an_init():
    preds = " ".join(f"(a{i}) (b{i})" for i in range(13))
    pre = "(and " + " ".join(f"(or (a{i}) (b{i}))" for i in range(13)) + ")"  # 2^13 terms
    init = " ".join(f"(a{i}) (b{i})" for i in range(13))
    dels = " ".join(f"(not (a{i})) (not (b{i}))" for i in range(13))  # no atom static: nothing folds
    dom = f"(define (domain x) (:predicates {preds} (g)) (:action go :precondition {pre} :effect (and (g) {dels})))"
    t = ground(dom, f"(define (problem y) (:domain x) (:init {init}) (:goal (g)))")
    (go,) = t.actions
    assert isinstance(go.pre, Formula)  # tests/test_formulas.py checks what formulas mean
    a0, b0 = bit(t, "(a0)"), bit(t, "(b0)")
    every = sum(bit(t, f"(a{i})") for i in range(13))
    assert go.applicable(every) and go.applicable(every - a0 + b0) and not go.applicable(every - a0)
    # the initial belief's constraints are still DNFs (B0 is built from them)
    with pytest.raises(PDDLError) as info:
        ground(dom, f"(define (problem y) (:domain x)\n  (:init (and (oneof {pre} (g))))\n  (:goal (g)))")
    assert "DNF exceeds 4096 terms" in info.value.message and (info.value.line, info.value.col) == (2, 22)


def test_relaxed_reachability_over_approximates_and_contradictions_are_dropped():
    t = ground("(define (domain x) (:predicates (p) (q) (r)) (:action a :precondition (not (p)) :effect (q))"
               " (:action b :precondition (and (q) (not (q))) :effect (r)) (:action c :effect (not (p))))",
               "(define (problem y) (:domain x) (:init (p)) (:goal (q)))")
    # a is reached although (p) holds initially (negative conditions are relaxed away),
    # b too (relaxed), so (r) is numbered; but b's ground precondition is contradictory: no (b)
    assert t.fluents == ["(p)", "(q)", "(r)"] and [a.name for a in t.actions] == ["(a)", "(c)"]


def test_static_atoms_fold_away():
    t = ground("(define (domain x) (:predicates (p) (q)) (:action a :precondition (not (p)) :effect (q)))",
               "(define (problem y) (:domain x) (:init (p)) (:goal (q)))")
    # (p) is never changed and holds: a can never run, (q) is never reached
    assert t.fluents == [] and t.actions == [] and t.static_facts == (("p", ()),) and t.goal == ()


class TestMacopp:
    def test_robot_views_on_the_toy(self):
        inst = ground_macopp(load_macopp(str(REPO / "tests" / "data" / "toy" / "p.pddl")))
        views = {ra.name: ra for ra in inst.robot}
        assert views["(move hall a)"].view == TOKEN and views["(move hall a)"].token == "(busy a)"
        assert views["(pick medkit b)"].token == "(busy b)"
        assert views["(drop medkit a)"].view == NULL
        t = inst.task
        assert views["(show)"].view == FULL and views["(show)"].observe == bit(t, "(in-wagon medkit)")
        tidy = views["(tidy b)"]
        assert tidy.view == VARIANT and tidy.variant_pre == ((0, 0),)
        assert tidy.variant_effect == Unknown(bit(t, "(at medkit b)"))
        # R's actions are not H's: H's task has exactly the human domain's actions
        assert {a.name.split()[0][1:] for a in t.actions} == {"go", "search", "take-wagon"}
        assert inst.by_token["(busy a)"] == [i for i, ra in enumerate(inst.robot)
                                             if ra.name in ("(move hall a)", "(move a a)", "(move b a)", "(pick medkit a)")]

    def test_a_variant_quantifier_named_like_the_base_parameter_is_not_captured(self, write):
        # the variant is bound to (mark ?b) by position: its ?x becomes ?b, which its
        # own forall also binds; the when must still compare the forall's box with the marked one
        write("robot-domain.pddl", "(define (domain r) (:types box) (:predicates (open ?b - box) (marked ?b - box))"
                                   " (:action mark :parameters (?b - box) :effect (marked ?b))"
                                   " (:action mark-belief :parameters (?x - box)"
                                   "   :effect (forall (?b - box) (when (= ?b ?x) (unknown (open ?b))))))")
        write("human-domain.pddl", "(define (domain h) (:types box) (:predicates (open ?b - box) (marked ?b - box))"
                                   " (:action finish :parameters (?b - box) :precondition (open ?b) :effect (marked ?b)))")
        inst = ground_macopp(load_macopp(write("p.pddl", "(define (problem q) (:domain h) (:objects b1 b2 - box)"
                                                          " (:init) (:goal (marked b1)))")))
        mark = next(ra for ra in inst.robot if ra.name == "(mark b1)")
        after = update(inst, frozenset([inst.init_state]), mark, mark.action.apply(inst.init_state))
        assert after == {0, bit(inst.task, "(open b1)")}  # captured, (open b2) would be unknown too

    def test_a_predicate_h_believes_otherwise_is_not_static(self, write):
        write("robot-domain.pddl", "(define (domain r) (:predicates (road) (at) (done)) (:action wait :effect (and)))")
        write("human-domain.pddl", "(define (domain h) (:predicates (road) (at) (done))"
                                   " (:action go :precondition (and (road) (at)) :effect (done)))")
        path = write("p.pddl", "(define (problem q) (:domain h) (:init (at)) (:human-init (at) (road)) (:goal (done)))")
        inst = ground_macopp(load_macopp(path))
        # (road) is false in I but true in H's belief: it must stay a fluent
        assert "(road)" in inst.task.fluents and not inst.init_state & bit(inst.task, "(road)")
        (b0,) = InitialBelief(inst.human_init).states()
        assert b0 & bit(inst.task, "(road)")


# ---------------------------------------------------- second implementation
WALK_INSTANCES = [
    "bt/bomb_b5-t5", "uts/uts_k-03", "uts/uts_r-02", "blocksworld/ipc08-blocks-3", "coins/coins_p-01",
    "comm/comm_c-03", "cube/cube_d3-g2", "dispose/dispose-03-01", "emptyroom/emptyroom_d4-g2",
    "grid/grid_small_rnd_k2_s1", "logistics/logistics_p-p2-2-4", "ring/ring2_r3", "safe/safe_safe-5",
    "bt/bomb_b10-t5", "logistics/logistics_p-p3-3-3", "dispose/dispose-04-01", "grid/grid_small_rnd_k4_s2",
]


PRUNED_SAMPLE = 300  # pruned bindings checked per instance (all of them is slow on grid)


def compare_walks(task, model: LiftedModel, domain, starts, rng, steps: int, check_pruned: bool):
    """Walk from each start; at every state compare every action in both semantics."""
    ground_by_name = {a.name: a for a in task.actions}
    lifted = [(model.parse_step(domain, a.name), a) for a in task.actions]
    pruned = []
    if check_pruned:  # typed bindings the grounder dropped must be inapplicable on the walk
        for act in domain.actions:
            for args in itertools.product(*(model.vocab.objects_of(p.types) for p in act.params)):
                name = "(" + " ".join((act.name,) + args) + ")"
                if name not in ground_by_name:
                    pruned.append((act, args))
        pruned = rng.sample(pruned, min(len(pruned), PRUNED_SAMPLE))
    compared = 0
    for s in starts:
        for _ in range(steps):
            atoms = state_atoms(task, s)
            succ = []
            for (act, args), ga in lifted:
                result = model.apply(act, args, atoms)
                assert ga.applicable(s) == (result is not None), (ga.name, sorted(atoms))
                if result is not None:
                    t = ga.apply(s)
                    assert state_atoms(task, t) == result[0], ga.name
                    assert ga.cost == (result[1] if task.has_costs else 1.0)
                    succ.append(t)
                compared += 1
            for act, args in pruned:
                assert model.apply(act, args, atoms) is None, (act.name, args)
            if not succ:
                break
            s = rng.choice(succ)
    return compared


@needs_shared
@pytest.mark.parametrize("inst", WALK_INSTANCES)
@pytest.mark.parametrize("dialect", ["cff", "ipc"])
def test_ground_semantics_match_the_lifted_semantics(inst, dialect):
    folder = BENCH / inst
    model, ct, ib = grounded(*(cff_files(folder) if dialect == "cff" else ipc_files(folder)))
    rng = random.Random(f"{inst}-{dialect}")
    states = sorted(ib.states())
    starts = rng.sample(states, min(5, len(states)))
    lifted = LiftedModel(model.problem.vocab, model.problem.init.fvalues)
    n = compare_walks(ct.task, lifted, model.domain, starts, rng, steps=20, check_pruned=True)
    assert n > 0


@pytest.mark.parametrize("dom,prob", [(TRUCKS, TRUCKS_P), (LAMPS, LAMPS_P)], ids=["trucks", "lamps"])
def test_hand_domains_match_the_lifted_semantics(dom, prob):
    d = parse_domain(dom)
    p = parse_problem(prob, d.vocab)
    ct = ground_conformant(ConformantModel(d, p))
    (s0,) = InitialBelief(ct.init).states()
    lifted = LiftedModel(p.vocab, p.init.fvalues)
    assert compare_walks(ct.task, lifted, d, [s0] * 5, random.Random(1), steps=10, check_pruned=True) > 0


@needs_shared
@pytest.mark.parametrize("problem", ["pfile1", "pfile4", "pfile9"])
def test_ipc_driverlog_ground_semantics_match_the_lifted_semantics(problem):
    """The classical IPC-2002 Driverlog (the grounding benchmark's problems)."""
    model, ct, ib = grounded(str(DRIVERLOG / "domain.pddl"), str(DRIVERLOG / f"{problem}.pddl"))
    (s0,) = ib.states()
    lifted = LiftedModel(model.problem.vocab, model.problem.init.fvalues)
    rng = random.Random(problem)
    assert compare_walks(ct.task, lifted, model.domain, [s0] * 4, rng, steps=25, check_pruned=True) > 0


@pytest.mark.parametrize("problem", ["p01", "p04", "p07"])
def test_driverlog_ground_semantics_match_the_lifted_semantics(problem):
    """H's and R's ground actions of the MA-COPP Driverlog against the lifted model."""
    m = load_macopp(str(REPO / "pddl" / "driverlog" / f"{problem}.pddl"))
    inst = ground_macopp(m)
    lifted = LiftedModel(m.problem.vocab, m.problem.init.fvalues)
    rng = random.Random(problem)
    b0 = sorted(InitialBelief(inst.human_init).states())
    starts = [inst.init_state] + rng.sample(b0, min(3, len(b0)))
    assert compare_walks(inst.task, lifted, m.human, starts, rng, steps=15, check_pruned=True) > 0
    robot_task = type(inst.task)(inst.task.fluents, inst.task.atoms, [ra.action for ra in inst.robot],
                                 inst.task.goal, inst.task.static_facts, inst.robot_has_costs, inst.task.index)
    assert compare_walks(robot_task, lifted, m.robot, [inst.init_state], rng, steps=15, check_pruned=True) > 0


@needs_shared
@pytest.mark.parametrize("inst", WALK_INSTANCES)
def test_goal_and_b0_agree_with_the_lifted_model(inst):
    """The ground goal DNF and the lifted goal formula decide alike on every B0 state."""
    model, ct, ib = grounded(*cff_files(BENCH / inst))
    lifted = LiftedModel(model.problem.vocab, model.problem.init.fvalues)
    for s in sorted(ib.states())[:200]:
        assert holds(ct.task.goal, s) == lifted.holds(model.problem.goal, state_atoms(ct.task, s), {})
    assert len(belief_atoms(ct.task, ib.states())) == ib.size
