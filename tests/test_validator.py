"""The conformant plan validator (validate/conformant.py): plans it must accept,
plans it must reject (inapplicable in one world, goal missed in one world,
unknown action/object, wrong arity or type), and the plan file formats."""

from __future__ import annotations

import re

import pytest
from conftest import BENCH, needs_shared

from proassist.pddl import parse_domain, parse_problem
from proassist.pddl.errors import InputError
from proassist.pddl.loader import load_conformant
from proassist.validate.conformant import read_plan, validate_conformant
from proassist.validate.lifted import PlanSyntaxError

DOMAIN = """
(define (domain sw)
  (:requirements :typing :conditional-effects :negative-preconditions)
  (:types lamp)
  (:predicates (on ?l - lamp) (broken ?l - lamp) (done))
  (:action press :parameters (?l - lamp) :precondition (not (broken ?l)) :effect (on ?l))
  (:action toggle :parameters (?l - lamp)
    :effect (and (when (on ?l) (not (on ?l))) (when (not (on ?l)) (on ?l))))
  (:action finish :precondition (forall (?l - lamp) (on ?l)) :effect (done)))
"""
# 4 worlds: (on l1) and (broken l2) unknown, (on l2) true
PROBLEM = """
(define (problem sw1) (:domain sw) (:objects l1 l2 - lamp)
  (:init (on l2) (unknown (on l1)) (unknown (broken l2)))
  (:goal (done)))
"""


def check(plan, problem=PROBLEM, domain=DOMAIN):
    d = parse_domain(domain)
    return validate_conformant(d, parse_problem(problem, d.vocab), plan)


class TestAccepted:
    def test_conformant_plan(self):
        v = check(["(press l1)", "(finish)"])
        assert v.valid and v.states == 4 and v.cost == 2.0 and v.message == ""

    def test_conditional_effects_in_every_world(self):
        # one toggle cannot work in both worlds of (on l1); press then toggle twice can
        v = check(["(press l1)", "(toggle l1)", "(toggle l1)", "(finish)"])
        assert v.valid and v.cost == 4.0

    def test_empty_plan_when_the_goal_already_holds(self):
        v = check([], PROBLEM.replace("(:goal (done))", "(:goal (on l2))"))
        assert v.valid and v.cost == 0.0

    def test_case_and_spacing_of_steps(self):
        assert check(["(PRESS   L1)", "( finish )"]).valid

    def test_action_costs_are_summed(self):
        domain = DOMAIN.replace(":negative-preconditions)", ":negative-preconditions :action-costs)").replace(
            "(done))\n  (:action press", "(done))\n  (:functions (total-cost) - number)\n  (:action press").replace(
            ":effect (on ?l))", ":effect (and (on ?l) (increase (total-cost) 3)))")
        v = check(["(press l1)", "(finish)"], domain=domain)
        assert v.valid and v.cost == 3.0  # press costs 3, finish 0: the sum, not the length


class TestRejected:
    def test_inapplicable_in_one_world(self):
        v = check(["(toggle l1)", "(finish)"])
        # where (on l1) held, toggle turns it off and finish cannot run
        assert not v.valid and v.message.startswith("step 2 (finish) is not applicable in world")
        assert "(on l1)" in v.message.split(":", 1)[1]

    def test_precondition_fails_where_an_unknown_holds(self):
        v = check(["(press l2)", "(press l1)", "(finish)"])
        assert not v.valid and v.message.startswith("step 1 (press l2) is not applicable in world")
        assert "(broken l2)" in v.message

    def test_goal_missed_in_one_world(self):
        problem = "(define (problem sw2) (:domain sw) (:objects l1 - lamp) (:init (unknown (on l1))) (:goal (on l1)))"
        v = check(["(toggle l1)"], problem)
        assert not v.valid and v.states == 2
        # the world named is the one that fails: where (on l1) held
        assert re.fullmatch(r"the goal does not hold at the end in world [12]: \(on l1\)", v.message)

    def test_goal_missed_everywhere(self):
        v = check(["(press l1)"])
        assert not v.valid and v.message.startswith("the goal does not hold at the end in world 1")

    @pytest.mark.parametrize("step,what", [
        ("(jump l1)", "unknown action 'jump'"),
        ("(press l3)", "unknown object 'l3'"),
        ("(press)", "'press' takes 1 argument(s)"),
        ("(press l1 l2)", "'press' takes 1 argument(s)"),
        ("()", "empty action"),
    ])
    def test_bad_steps_are_input_errors(self, step, what):
        with pytest.raises(PlanSyntaxError) as info:
            check(["(press l1)", step])
        assert what in str(info.value) and isinstance(info.value, InputError)

    def test_wrong_type(self):
        domain = DOMAIN.replace("(:types lamp)", "(:types lamp switch)")
        problem = PROBLEM.replace("l1 l2 - lamp)", "l1 l2 - lamp s1 - switch)")
        with pytest.raises(PlanSyntaxError) as info:
            check(["(press s1)"], problem, domain)
        assert "'s1' is not of type lamp" in str(info.value)

    def test_empty_initial_belief(self):
        problem = PROBLEM.replace("(unknown (broken l2))", "(unknown (broken l2)) (or (on l1)) (or (not (on l1)))")
        v = check(["(press l1)", "(finish)"], problem)
        assert not v.valid and v.message == "the initial belief is empty"


@needs_shared
class TestBench:
    """bomb_b5-t1: five bombs, each maybe armed; dunking needs an unclogged toilet."""

    def model(self, dialect):
        folder = BENCH / "bt" / "bomb_b5-t1"
        files = (folder / "domain.pddl", folder / "problem.pddl") if dialect == "cff" else (
            folder / "orig" / "d.pddl", folder / "orig" / "p.pddl")
        return load_conformant(*map(str, files))

    PLAN = [x for i in range(1, 6) for x in (f"(dunk bomb{i} toilet1)", "(flush toilet1)")][:-1]

    @pytest.mark.parametrize("dialect", ["cff", "ipc"])
    def test_dunk_flush_plan(self, dialect):
        m = self.model(dialect)
        v = validate_conformant(m.domain, m.problem, self.PLAN)
        assert v.valid and v.cost == 9 and v.states == 32

    def test_missing_flush(self):
        m = self.model("cff")
        plan = self.PLAN[:3] + self.PLAN[4:]  # dunk 1, flush, dunk 2, dunk 3: the toilet is clogged
        v = validate_conformant(m.domain, m.problem, plan)
        assert not v.valid and v.message.startswith("step 4 (dunk bomb3 toilet1) is not applicable in world 1")

    def test_missing_dunk(self):
        m = self.model("cff")
        plan = self.PLAN[:-1]  # bomb5 never dunked: fails exactly where it was armed
        v = validate_conformant(m.domain, m.problem, plan)
        assert not v.valid and "goal does not hold" in v.message and "(armed bomb5)" in v.message


class TestReadPlan:
    def test_formats(self):
        text = """; a comment
(dunk bomb1 toilet1)
dunk bomb2 toilet1 ; trailing comment

0: (FLUSH TOILET1)
step    1: DUNK BOMB3 TOILET1
        2: flush toilet1
3: (dunk bomb4 toilet1) [1]
"""
        assert read_plan(text) == ["(dunk bomb1 toilet1)", "(dunk bomb2 toilet1)", "(flush toilet1)",
                                   "(dunk bomb3 toilet1)", "(flush toilet1)", "(dunk bomb4 toilet1)"]

    def test_empty_file_is_the_empty_plan(self):
        assert read_plan("") == [] and read_plan("; nothing\n\n") == []

    def test_unclosed_paren(self):
        with pytest.raises(PlanSyntaxError) as info:
            read_plan("(dunk bomb1 toilet1\n")
        assert "unclosed '('" in str(info.value)
