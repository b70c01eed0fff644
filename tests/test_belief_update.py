"""H's belief update after a robot action (macopp-format.md): the four rules
(belief variant, ':observation none', token, fully observable) and ':observe',
each on beliefs computed by hand; an emptied belief is reported with its step."""

from __future__ import annotations

import pytest
from conftest import REPO

from proassist.belief.initial import InitialBelief
from proassist.belief.update import ReplayError, learned, replay, update
from proassist.ground.macopp import FULL, NULL, TOKEN, VARIANT, ground_macopp
from proassist.pddl.loader import load_macopp

TOY = REPO / "tests" / "data" / "toy"


def load(problem: str, robot=None, human=None):
    inst = ground_macopp(load_macopp(problem, robot, human))
    return inst, InitialBelief(inst.human_init).states()


def state(inst, *atoms) -> int:
    s = 0
    for a in atoms:
        s |= 1 << inst.task.fluents.index(f"({a})")
    return s


def atoms(inst, belief) -> set:
    return {frozenset(a[1:-1] for a in inst.task.true_atoms(s)) for s in belief}


def F(*a):
    return frozenset(a)


def robot(inst, name):
    return next(ra for ra in inst.robot if ra.name == name)


def after(inst, belief, names):
    """Run R's actions from I by hand (true state and H's belief), no replay()."""
    s = inst.init_state
    for n in names:
        ra = robot(inst, n)
        assert ra.action.applicable(s)
        s = ra.action.apply(s)
        belief = update(inst, belief, ra, s)
    return belief, s


# ------------------------------------------------------------------ the toy
# True state: robot and human in the hall, the medkit in b. H: the medkit is in a or b.
HALL = ("robot-at hall", "human-at hall")


class TestToy:
    def test_b0(self):
        inst, b0 = load(str(TOY / "p.pddl"))
        assert atoms(inst, b0) == {F(*HALL, "at medkit a"), F(*HALL, "at medkit b")}
        assert inst.init_state == state(inst, *HALL, "at medkit b")

    def test_token_rule(self):
        inst, b0 = load(str(TOY / "p.pddl"))
        assert robot(inst, "(move hall b)").view == TOKEN
        # (busy b) is emitted by move ?x b and pick ?i b; from the hall only (move hall b) applies
        b1, _ = after(inst, b0, ["(move hall b)"])
        assert atoms(inst, b1) == {F("robot-at b", "human-at hall", "at medkit a"),
                                   F("robot-at b", "human-at hall", "at medkit b")}
        # now (busy b): (move b b) applies in both states (no change), (pick medkit b) only where the
        # medkit is in b: H cannot tell a pick from a stay
        b2, true = after(inst, b0, ["(move hall b)", "(pick medkit b)"])
        assert atoms(inst, b2) == {F("robot-at b", "human-at hall", "at medkit a"),
                                   F("robot-at b", "human-at hall", "at medkit b"),
                                   F("robot-at b", "human-at hall", "in-wagon medkit")}
        assert true == state(inst, "robot-at b", "human-at hall", "in-wagon medkit")

    def test_null_rule(self):
        inst, b0 = load(str(TOY / "p.pddl"))
        assert robot(inst, "(drop medkit b)").view == NULL
        b2, _ = after(inst, b0, ["(move hall b)", "(pick medkit b)"])
        b3, true = after(inst, b0, ["(move hall b)", "(pick medkit b)", "(drop medkit b)"])
        assert b3 == b2 and true & state(inst, "at medkit b")  # the truth changed, H's belief did not

    def test_full_rule_with_observe(self):
        inst, b0 = load(str(TOY / "p.pddl"))
        show = robot(inst, "(show)")
        assert show.view == FULL and show.observe == state(inst, "in-wagon medkit")
        plan = ["(move hall b)", "(pick medkit b)", "(move b hall)"]
        b3, _ = after(inst, b0, plan)
        assert atoms(inst, b3) == {F(*HALL, "at medkit a"), F(*HALL, "at medkit b"), F(*HALL, "in-wagon medkit")}
        b4, _ = after(inst, b0, plan + ["(show)"])
        # H sees (in-wagon medkit) true in the true successor: the other two states go
        assert atoms(inst, b4) == {F(*HALL, "in-wagon medkit")}
        assert learned(b3, b4, inst.task.fluents) == ["(in-wagon medkit)", "(not (at medkit a))",
                                                      "(not (at medkit b))"]

    def test_observe_of_a_false_atom(self):
        inst, b0 = load(str(TOY / "p.pddl"))
        b1, _ = after(inst, b0, ["(show)"])  # the wagon is empty, as H believed: nothing learned
        assert b1 == b0 and learned(b0, b1, inst.task.fluents) == []

    def test_variant_rule(self):
        inst, b0 = load(str(TOY / "p.pddl"))
        tidy = robot(inst, "(tidy hall)")
        assert tidy.view == VARIANT
        b1, true = after(inst, b0, ["(tidy hall)"])
        # (unknown (at medkit hall)) branches every state: true or false
        assert atoms(inst, b1) == {F(*HALL, "at medkit a"), F(*HALL, "at medkit a", "at medkit hall"),
                                   F(*HALL, "at medkit b"), F(*HALL, "at medkit b", "at medkit hall")}
        assert true == inst.init_state  # tidy changes nothing in the true state

    def test_replay_reports_observations_and_beliefs(self):
        inst, b0 = load(str(TOY / "p.pddl"))
        steps = replay(inst, b0, ["(move hall b)", "(tidy b)"])
        assert [s.observation for s in steps] == ["(busy b)", "(tidy b) (as H believes it)"]
        assert len(steps[0].belief) == 2 and len(steps[1].belief) == 4
        steps = replay(inst, b0, ["(show)"])
        assert steps[0].observation == "(show); sees (not (in-wagon medkit))"

    def test_emptied_belief_is_reported_with_its_step(self, tmp_path):
        # truth: the medkit is already in the wagon; H is sure it is in a room
        p = tmp_path / "p.pddl"
        p.write_text("(define (problem wrong) (:domain toy) (:objects a b - room)"
                     " (:init (robot-at hall) (human-at hall) (in-wagon medkit))"
                     " (:human-init (robot-at hall) (human-at hall) (oneof (at medkit a) (at medkit b)))"
                     " (:goal (has medkit)))")
        inst, b0 = load(str(p), str(TOY / "robot-domain.pddl"), str(TOY / "human-domain.pddl"))
        with pytest.raises(ReplayError) as info:
            replay(inst, b0, ["(tidy hall)", "(move hall a)", "(move a hall)", "(show)"])
        assert info.value.step == 4
        assert str(info.value) == "step 4: H's belief became empty after (show): the model is inconsistent here"

    def test_replay_errors(self):
        inst, b0 = load(str(TOY / "p.pddl"))
        with pytest.raises(ReplayError) as info:
            replay(inst, b0, ["(move hall a)", "(pick medkit a)"])  # the medkit is in b
        assert info.value.step == 2 and "not applicable in the true state" in str(info.value)
        with pytest.raises(ReplayError) as info:
            replay(inst, b0, ["(fly hall)"])
        assert info.value.step == 1 and "is not a ground robot action" in str(info.value)


# ------------------------------------------------------- a richer instance
ROBOT = """
(define (domain boxes-r)
  (:types box)
  (:predicates (full ?b - box) (open ?b - box) (lit) (near ?b - box))
  (:action light :precondition (not (lit)) :effect (lit))
  (:action goto :parameters (?b - box)
    :effect (and (near ?b) (forall (?c - box) (when (not (= ?c ?b)) (not (near ?c)))))
    :observation (moved))
  (:action open :parameters (?b - box) :precondition (near ?b) :effect (open ?b) :observation (moved))
  (:action peek :parameters (?b - box) :precondition (near ?b) :effect (and) :observation none :observe (full ?b))
  (:action shake :parameters (?b - box) :precondition (near ?b) :effect (and))
  (:action shake-belief :parameters (?b - box) :precondition (lit)
    :effect (and (when (full ?b) (open ?b)) (oneof (full ?b) (and (not (full ?b)) (near ?b)))))
  (:action reset :effect (and))
  (:action reset-belief :effect (forall (?c - box) (unknown (open ?c)))))
"""
HUMAN = """
(define (domain boxes-h)
  (:types box)
  (:predicates (full ?b - box) (open ?b - box) (lit))
  (:action take :parameters (?b - box) :precondition (and (open ?b) (full ?b)) :effect (lit)))
"""
PROBLEM = """
(define (problem boxes) (:domain boxes-h)
  (:objects b1 b2 - box)
  (:init (full b2) (near b1))
  (:human-init (near b1) (unknown (full b1)) (unknown (full b2)) (unknown (lit)))
  (:goal (lit)))
"""


@pytest.fixture
def boxes(write):
    write("robot-domain.pddl", ROBOT)
    write("human-domain.pddl", HUMAN)
    return load(write("p.pddl", PROBLEM))


def subsets(*xs):
    out = [()]
    for x in xs:
        out += [o + (x,) for o in out]
    return out


class TestBoxes:
    """B0 = {near b1} with full b1, full b2, lit each unknown: 8 states."""

    def test_b0(self, boxes):
        inst, b0 = boxes
        assert atoms(inst, b0) == {F("near b1", *x) for x in subsets("full b1", "full b2", "lit")}

    def test_full_rule_drops_states_where_the_action_cannot_run(self, boxes):
        inst, b0 = boxes
        light = robot(inst, "(light)")
        assert light.view == FULL
        b1 = update(inst, b0, light, light.action.apply(inst.init_state))
        # (light) needs (not (lit)): the 4 lit states go, the others become lit
        assert atoms(inst, b1) == {F("near b1", "lit", *x) for x in subsets("full b1", "full b2")}

    def test_token_rule_mixes_every_candidate(self, boxes):
        inst, b0 = boxes
        goto = robot(inst, "(goto b2)")
        assert goto.token == "(moved)"
        assert {inst.robot[i].name for i in inst.by_token["(moved)"]} == {"(goto b1)", "(goto b2)", "(open b1)", "(open b2)"}
        b1 = update(inst, b0, goto, goto.action.apply(inst.init_state))
        # from each state: goto b1 (no change), goto b2 (near moves), open b1 (near b1 holds); open b2 cannot run
        expected = set()
        for x in subsets("full b1", "full b2", "lit"):
            expected |= {F("near b1", *x), F("near b2", *x), F("near b1", "open b1", *x)}
        assert atoms(inst, b1) == expected and len(expected) == 24

    def test_null_rule_with_observe(self, boxes):
        inst, b0 = boxes
        peek = robot(inst, "(peek b1)")
        assert peek.view == NULL and peek.observe == state(inst, "full b1")
        true_next = peek.action.apply(inst.init_state)  # (full b1) is false in the truth
        b1 = update(inst, b0, peek, true_next)
        assert atoms(inst, b1) == {F("near b1", *x) for x in subsets("full b2", "lit")}
        b1 = update(inst, b0, peek, true_next | state(inst, "full b1"))  # had it been true
        assert atoms(inst, b1) == {F("near b1", "full b1", *x) for x in subsets("full b2", "lit")}

    def test_variant_rule_with_precondition_when_and_oneof(self, boxes):
        inst, b0 = boxes
        shake = robot(inst, "(shake b1)")
        assert shake.view == VARIANT
        b1 = update(inst, b0, shake, shake.action.apply(inst.init_state))
        # the variant's precondition (lit) keeps 4 states; the when reads the state before:
        #   full b1:     -> {open b1, full b1} or {open b1}          (oneof: stays full / empties)
        #   not full b1: -> {full b1} or {}
        expected = set()
        for f2 in subsets("full b2"):
            base = ("near b1", "lit") + f2
            expected |= {F(*base, "open b1", "full b1"), F(*base, "open b1"), F(*base, "full b1"), F(*base)}
        assert atoms(inst, b1) == expected and len(expected) == 8

    def test_variant_rule_with_forall_unknown(self, boxes):
        inst, b0 = boxes
        reset = robot(inst, "(reset)")
        one = frozenset([state(inst, "near b1", "open b2")])
        b1 = update(inst, one, reset, reset.action.apply(inst.init_state))
        assert atoms(inst, b1) == {F("near b1", *x) for x in subsets("open b1", "open b2")}

    def test_variant_emptying_the_belief(self, boxes, write):
        inst, b0 = boxes
        shake = robot(inst, "(shake b1)")
        unlit = frozenset(s for s in b0 if not s & state(inst, "lit"))
        assert update(inst, unlit, shake, inst.init_state) == frozenset()

    def test_full_rule_emptying_the_belief_in_replay(self, write):
        write("robot-domain.pddl", ROBOT)
        write("human-domain.pddl", HUMAN)
        inst, b0 = load(write("p.pddl", PROBLEM.replace("(unknown (lit))", "(lit)")))
        # H is sure the light is on; R switches it on: no state of her belief allows (light)
        with pytest.raises(ReplayError) as info:
            replay(inst, b0, ["(goto b1)", "(light)"])
        assert info.value.step == 2 and "became empty after (light)" in str(info.value)
