"""What the front end reads although a strict reader would not (docs/pddl-frontend.md,
"Accepted with a warning"): types written '-pos' without a space, a problem whose
:domain is missing or names another domain, and arguments whose type the predicate
does not declare. Each construct on small domains written here, the warnings at their
exact positions and once per cause, --strict's errors, and the grounding of the lenient
reading against the validator's independent semantics (validate/lifted.py)."""

from __future__ import annotations

import random

import pytest
from conftest import BENCH, needs_shared
from helpers import bench_instances, bfs_length, cff_files, instance_id, ipc_files
from test_grounding import compare_walks

from proassist.belief.initial import InitialBelief
from proassist.ground.conformant import ground_conformant
from proassist.pddl import PDDLError, parse_domain, parse_problem
from proassist.pddl.diagnostics import Diagnostics
from proassist.pddl.loader import ConformantModel, load_conformant, load_macopp
from proassist.planners import SOLVED, UNSOLVABLE, Limits, make_planner
from proassist.validate.conformant import validate_conformant
from proassist.validate.lifted import LiftedModel, enumerate_init

STRICT = " (read as written; --strict refuses it)"


def load(domain: str, problem: str, strict: bool = False) -> ConformantModel:
    """As load_conformant does it, from texts: one collector for both files."""
    diag = Diagnostics(strict)
    d = parse_domain(domain, "d.pddl", diag)
    return ConformantModel(d, parse_problem(problem, d.vocab, "p.pddl", diag, (d.name,)), diag.warnings)


def raises(fn, *args) -> PDDLError:
    with pytest.raises(PDDLError) as info:
        fn(*args)
    return info.value


# ------------------------------------------------------------ '-type' without a space
SPACED = """\
(define (domain grid)
  (:requirements :typing :action-costs)
  (:types pos cell - place item)
  (:constants home - pos)
  (:predicates (at ?p - pos) (adj ?i ?j - pos) (holds ?x - (either item cell)))
  (:functions (total-cost) - number (step ?p - pos) - number)
  (:action go :parameters (?i - pos ?j - pos)
    :precondition (and (at ?i) (adj ?i ?j) (forall (?x - item) (holds ?x)))
    :effect (and (not (at ?i)) (at ?j) (increase (total-cost) (step ?j)))))
"""
SPACED_P = """\
(define (problem g1) (:domain grid)
  (:objects a b - pos c - cell k - item)
  (:init (at home) (adj home a) (adj a b) (holds k) (= (step a) 2) (= (step b) -1.5))
  (:goal (exists (?p - pos) (and (at ?p) (adj a ?p)))))
"""


def unspaced(text: str) -> str:
    return text.replace(" - ", " -")


class TestDashTypes:
    def test_unspaced_types_read_as_the_spaced_ones_everywhere(self):
        """Parameters, :types, :constants, :objects, :functions (also '-number'),
        (either ...) after a bare '-', and quantifiers."""
        text = unspaced(SPACED)
        assert "(?i -pos ?j -pos)" in text and "-(either item cell)" in text and "-number" in text
        assert "(?x -item)" in text and "cell -place" in text and "home -pos" in text
        d, d_ref = parse_domain(text), parse_domain(SPACED)
        assert d == d_ref and d.types == d_ref.types and d.predicates == d_ref.predicates
        p, p_ref = parse_problem(unspaced(SPACED_P), d.vocab), parse_problem(SPACED_P, d_ref.vocab)
        assert p == p_ref and p.objects == {"a": "pos", "b": "pos", "c": "cell", "k": "item"}
        assert p.init.fvalues[("step", ("b",))] == -1.5  # a negative number is no typed list
        assert d.diagnostics.warnings == [] and p.diagnostics.warnings == []

    def test_the_mixed_form_of_the_published_files(self):
        d = parse_domain(SPACED.replace("(?i - pos ?j - pos)", "(?i -pos ?j - pos)"))
        assert [(x.name, x.types) for x in d.action("go").params] == [("?i", ("pos",)), ("?j", ("pos",))]

    def test_errors_point_into_the_token(self):
        text = SPACED.replace("(?i - pos ?j - pos)", "(?i -pso ?j - pos)")
        e = raises(parse_domain, text, "d.pddl")
        assert (e.line, e.col, e.message) == (7, 32, "undefined type 'pso'")  # the 'p' after '-'
        e = raises(parse_domain, SPACED.replace("(?i - pos ?j - pos)", "(-pos ?j - pos)"), "d.pddl")
        assert (e.line, e.col, e.message) == (7, 28, "expected a parameter before '-'")
        e = raises(parse_domain, SPACED.replace("(step ?p - pos) - number", "(step ?p - pos) -num"), "d.pddl")
        assert (e.line, e.message) == (6, "expected 'number' after '-' in :functions")

    @pytest.mark.parametrize("folder", bench_instances(), ids=instance_id)
    def test_every_bench_instance_unspaced_reads_the_same(self, folder):
        for domain_file, problem_file in (cff_files(folder), ipc_files(folder)):
            dom_text, prob_text = open(domain_file).read(), open(problem_file).read()
            d_ref, d = parse_domain(dom_text), parse_domain(unspaced(dom_text))
            assert d == d_ref
            assert parse_problem(unspaced(prob_text), d.vocab) == parse_problem(prob_text, d_ref.vocab)


# ------------------------------------------------------------------- :domain
TINY = "(define (domain tiny) (:predicates (p)) (:action a :effect (p)))"


class TestDomainName:
    def test_missing_domain_section_is_a_located_warning(self):
        m = load(TINY, "(define (problem q)\n  (:init) (:goal (p)))")
        assert m.problem.domain_name is None
        assert m.warnings == ["p.pddl:1:1: the problem has no '(:domain NAME)' section; "
                              "the domain given is 'tiny'; read with it"]

    def test_another_name_is_a_warning_at_the_name(self):
        m = load(TINY, "(define (problem q)\n  (:domain tinny) (:init) (:goal (p)))")
        assert m.problem.domain_name == "tinny"
        assert m.warnings == ["p.pddl:2:12: the problem names domain 'tinny' but the domain given is 'tiny'; "
                              "read with it"]
        assert load(TINY, "(define (problem q) (:domain tiny) (:init) (:goal (p)))").warnings == []

    def test_strict_does_not_refuse_the_name(self):
        assert len(load(TINY, "(define (problem q) (:init) (:goal (p)))", strict=True).warnings) == 1

    @pytest.mark.parametrize("named,warns,filed_under", [
        (None, "has no '(:domain NAME)' section", "h"), ("r", None, "r"), ("h", None, "h"),
        ("x", "names domain 'x'", "h")])
    def test_macopp_problems_name_either_domain(self, write, named, warns, filed_under):
        shared = "(:predicates (p) (q))"
        robot = write("robot-domain.pddl", f"(define (domain r) {shared} (:action ra :effect (q)))")
        write("human-domain.pddl", f"(define (domain h) {shared} (:action ha :effect (p)))")
        section = f"(:domain {named})" if named else ""
        problem = robot.replace("robot-domain.pddl", "p.pddl")
        write("p.pddl", f"(define (problem m) {section} (:init (q)) (:goal (p)))")
        m = load_macopp(problem)
        assert m.domain_name == filed_under
        if warns is None:
            assert m.warnings == []
        else:
            (w,) = m.warnings
            assert w.startswith(f"{problem}:1:") and warns in w
            assert w.endswith("the domains given are 'r' and 'h'; read with them")


# ------------------------------------------------------------ argument types
# neq and visited are declared over locations and used with rooms (siblings): the
# construct of the published file the issue names. Line numbers are counted below.
CORRIDORS = """\
(define (domain corridors)
  (:requirements :strips :typing)
  (:types room location - object)
  (:predicates (neq ?l1 ?l2 - location) (at ?r - room) (visited ?l - location))
  (:action move :parameters (?from ?to - room)
    :precondition (and (at ?from) (neq ?from ?to))
    :effect (and (not (at ?from)) (at ?to) (visited ?to)))
  (:action jump :parameters (?from ?to - room)
    :precondition (and (at ?from) (neq ?to ?from) (visited ?from))
    :effect (and (not (at ?from)) (at ?to))))
"""
# line 6: "    :precondition (and (at ?from) (neq ?from ?to))": '?from' of neq at col 40, '?to' at 46
# line 7: "    :effect (and (not (at ?from)) (at ?to) (visited ?to)))": '?to' of visited at col 53
ROOMS_P = """\
(define (problem c1) (:domain corridors)
  (:objects r1 r2 r3 - room l1 l2 - location)
  (:init (at r1) (neq r1 r2) (neq r2 r1) (neq r2 r3) (neq r3 r2) (neq l1 l2) (neq l2 l1))
  (:goal (visited r3)))
"""
# line 3: '(neq r1 r2)': 'r1' at col 23, 'r2' at 26;  line 4: 'r3' of (visited r3) at col 19
LOCATIONS_P = ROOMS_P.replace("(neq r1 r2) (neq r2 r1) (neq r2 r3) (neq r3 r2) ", "")
MOVES = ["(move r1 r2)", "(move r2 r1)", "(move r2 r3)", "(move r3 r2)"]
JUMPS = ["(jump r1 r2)", "(jump r2 r1)", "(jump r2 r3)", "(jump r3 r2)"]


def mismatch(where: str, term: str, typ: str, arg: str, pred: str, needs: str, more: int = 0) -> str:
    extra = f" [and {more} more place{'s' if more > 1 else ''} like it]" if more else ""
    return (f"{where}: type mismatch: {term} is of type {typ} but argument {arg} of '{pred}' needs {needs}"
            + STRICT + extra)


class TestArgumentTypes:
    def test_warned_once_per_cause_at_the_first_place(self):
        m = load(CORRIDORS, ROOMS_P)
        assert m.warnings == [
            mismatch("d.pddl:6:40", "'?from'", "room", "?l1", "neq", "location", 1),  # again in jump, as ?to
            mismatch("d.pddl:6:46", "'?to'", "room", "?l2", "neq", "location", 1),
            mismatch("d.pddl:7:53", "'?to'", "room", "?l", "visited", "location", 1),  # jump's (visited ?from)
            mismatch("p.pddl:3:23", "object 'r1'", "room", "?l1", "neq", "location", 3),
            mismatch("p.pddl:3:26", "object 'r2'", "room", "?l2", "neq", "location", 3),
            mismatch("p.pddl:4:19", "object 'r3'", "room", "?l", "visited", "location"),
        ]

    def test_strict_refuses_the_first_one(self):
        e = raises(load, CORRIDORS, ROOMS_P, True)
        assert str(e) == ("d.pddl:6:40: type mismatch: '?from' is of type room but argument ?l1 of 'neq' "
                          "needs location")
        d = parse_domain(CORRIDORS)
        e = raises(parse_problem, ROOMS_P, d.vocab, "p.pddl", Diagnostics(strict=True))
        assert (e.line, e.col) == (3, 23)

    def test_functions_and_supertypes_too(self):
        text = CORRIDORS.replace("(:predicates", "(:functions (len ?l - location))\n  (:predicates").replace(
            "(visited ?to)))", "(visited ?to) (increase (total-cost) (len ?to))))", 1)
        m = load(text, ROOMS_P.replace("(:init", "(:init (= (len r3) 1) (= (len r2) 1) (= (len r1) 1)"))
        assert sum("of 'len' needs location" in w for w in m.warnings) == 2  # the domain's and the init's
        # an object of a supertype is no object of the declared type: warned likewise
        text = CORRIDORS.replace("(:types room location - object)", "(:types room location - place)")
        m = load(text, ROOMS_P.replace("l1 l2 - location", "l1 l2 - location x - place").replace(
            "(at r1)", "(at r1) (neq x r1)"))
        assert any("object 'x' is of type place but argument ?l1 of 'neq'" in w for w in m.warnings)

    def test_grounded_over_the_actions_parameters(self):
        """The atom is the tuple the action binds; the init's atoms of the declared
        types are static facts no room action can use."""
        ct = ground_conformant(load(CORRIDORS, ROOMS_P))
        assert sorted(a.name for a in ct.task.actions) == sorted(MOVES + JUMPS)
        assert ct.task.fluents == ["(at r1)", "(at r2)", "(at r3)", "(visited r1)", "(visited r2)", "(visited r3)"]
        assert sorted(args for p, args in ct.task.static_facts if p == "neq") == [
            ("l1", "l2"), ("l2", "l1"), ("r1", "r2"), ("r2", "r1"), ("r2", "r3"), ("r3", "r2")]

    def test_with_only_the_declared_types_in_init_no_room_action_exists(self):
        m = load(CORRIDORS, LOCATIONS_P)
        ct = ground_conformant(m)
        assert ct.task.actions == [] and not ct.task.goal  # (visited r3) can never hold
        lifted = LiftedModel(m.problem.vocab, m.problem.init.fvalues)
        (s0,) = enumerate_init(lifted, m.problem.init)
        act = m.domain.action("move")
        for args in [("r1", "r2"), ("r1", "r3"), ("r2", "r3")]:
            assert lifted.apply(act, args, s0) is None  # the validator agrees: never applicable
        with make_planner("reference", ct.task, Limits(time_s=10), model=m) as planner:
            assert planner.solve_init(InitialBelief(ct.init)).status == UNSOLVABLE

    @pytest.mark.parametrize("problem", [ROOMS_P, LOCATIONS_P], ids=["rooms", "locations"])
    def test_ground_semantics_match_the_validators(self, problem):
        m = load(CORRIDORS, problem)
        ct = ground_conformant(m)
        (s0,) = InitialBelief(ct.init).states()
        lifted = LiftedModel(m.problem.vocab, m.problem.init.fvalues)
        # every typed binding the grounder dropped is inapplicable in the validator too
        compare_walks(ct.task, lifted, m.domain, [s0] * 4, random.Random(7), steps=8, check_pruned=True)

    def test_optimum_and_validation_agree(self):
        m = load(CORRIDORS, ROOMS_P)
        ct = ground_conformant(m)
        b0 = InitialBelief(ct.init).states()
        assert bfs_length(ct.task, b0) == 2
        with make_planner("reference", ct.task, Limits(time_s=10), model=m) as planner:
            result = planner.solve_init(InitialBelief(ct.init))
        assert result.status == SOLVED and list(result.plan) == ["(move r1 r2)", "(move r2 r3)"]
        assert validate_conformant(m.domain, m.problem, list(result.plan)).valid
        assert not validate_conformant(m.domain, m.problem, ["(move r1 r3)"]).valid  # no (neq r1 r3)
        assert not validate_conformant(m.domain, m.problem, ["(jump r1 r2)"]).valid  # r1 not visited

    def test_uncertain_atoms_of_other_types_in_the_init(self):
        problem = ROOMS_P.replace("(:init (at r1)", "(:init (oneof (at r1) (at r3)) (unknown (visited r2))"
                                  " (or (visited r1) (not (visited r2)))")
        m = load(CORRIDORS, problem)
        assert any("object 'r2' is of type room but argument ?l of 'visited'" in w for w in m.warnings)
        ct = ground_conformant(m)
        b0 = {frozenset(ct.task.atoms[i] for i in range(len(ct.task.atoms)) if s >> i & 1)
              for s in InitialBelief(ct.init).states()}
        lifted = LiftedModel(m.problem.vocab, m.problem.init.fvalues)
        statics = set(ct.task.static_facts)
        assert b0 == {s - statics for s in enumerate_init(lifted, m.problem.init)} and len(b0) == 6

    @needs_shared
    @pytest.mark.parametrize("dialect", ["cff", "ipc"])
    def test_a_bench_domain_redeclared_with_a_sibling_type_grounds_the_same(self, dialect):
        """coins declares (dec_f ?f ?g - floor); declared over pos (a sibling) every use
        is a mismatch, and the ground task and B0 are those of the original."""
        folder = BENCH / "coins" / "coins_p-01"
        dom_file, prob_file = cff_files(folder) if dialect == "cff" else ipc_files(folder)
        dom_text, prob_text = open(dom_file).read(), open(prob_file).read()
        assert "(dec_f ?f ?g - floor)" in dom_text
        m = load(dom_text.replace("(dec_f ?f ?g - floor)", "(dec_f ?f ?g - pos)"), prob_text)
        assert {w.split(": ", 1)[0].split(":")[0] for w in m.warnings} == {"d.pddl", "p.pddl"}
        assert all("of 'dec_f' needs pos" in w for w in m.warnings)
        original_ct, ct = ground_conformant(load_conformant(dom_file, prob_file)), ground_conformant(m)
        original, task = original_ct.task, ct.task
        assert InitialBelief(ct.init).states() == InitialBelief(original_ct.init).states()
        assert task.fluents == original.fluents and task.static_facts == original.static_facts
        assert [(a.name, a.pre, a.effects, a.cost) for a in task.actions] == \
               [(a.name, a.pre, a.effects, a.cost) for a in original.actions]
        assert task.goal == original.goal
