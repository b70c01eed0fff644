"""The PDDL front end: errors at exact file:line:col, and every supported
construct parsing to the model of pddl/ast.py (compared with hand-built nodes;
locations are excluded from equality, so only the structure counts)."""

from __future__ import annotations

import pytest
from conftest import BENCH, needs_shared
from helpers import bench_instances, bench_params, cff_files, instance_id, ipc_files

from proassist.pddl import PDDLError, ast, load_domain, parse_domain, parse_problem
from proassist.pddl.diagnostics import Diagnostics
from proassist.pddl.errors import InputError
from proassist.pddl.loader import load_conformant, load_macopp
from proassist.pddl.parser import file_kind
from proassist.pddl.sexpr import parse_sexprs

A, N = ast.Atom, ast.Not


def p(name, *types):
    return ast.Param(name, tuple(types))


def err(fn, *args) -> PDDLError:
    with pytest.raises(PDDLError) as info:
        fn(*args)
    return info.value


def where(e: PDDLError) -> tuple:
    return (e.file, e.line, e.col)


# A small typed domain; line numbers below are counted on this text.
DOMAIN = """\
(define (domain d)
  (:requirements :strips :typing)
  (:types room item)
  (:predicates (at ?i - item ?r - room) (p))
  (:action a :parameters (?i - item ?r - room)
     :precondition (at ?i ?r)
     :effect (not (at ?i ?r))))
"""
#            1234567890123456789012345678901
# line 6:   "     :precondition (at ?i ?r)"  '(' at col 20, 'at' at 21, '?i' at 24, '?r' at 27

PROBLEM = """\
(define (problem q) (:domain d)
  (:objects r1 - room i1 - item)
  (:init (at i1 r1))
  (:goal (p)))
"""
# line 3: "  (:init (at i1 r1))": '(at' at col 10, 'at' 11, 'i1' 14, 'r1' 17


def dom(text=DOMAIN):
    return parse_domain(text, "d.pddl")


def prob(text=PROBLEM, d=None):
    return parse_problem(text, (d or dom()).vocab, "p.pddl")


def strict_dom(text=DOMAIN):
    """As ``--strict`` reads it: argument types outside the declared ones are errors
    (tests/test_lenient_pddl.py checks the default, a warning)."""
    return parse_domain(text, "d.pddl", Diagnostics(strict=True))


def strict_prob(text=PROBLEM, d=None):
    return parse_problem(text, (d or dom()).vocab, "p.pddl", Diagnostics(strict=True))


# ---------------------------------------------------------------- syntax
class TestSyntaxErrors:
    def test_unclosed_paren_names_the_opening_one(self):
        e = err(parse_sexprs, "(a (b\n  c)", "f.pddl")
        assert where(e) == ("f.pddl", 2, 5)  # end of the text
        assert "expected ')' to close the '(' opened at 1:1" in e.message

    def test_unmatched_close(self):
        e = err(parse_sexprs, "(a)\n  )", "f.pddl")
        assert where(e) == ("f.pddl", 2, 3) and "')' with no matching '('" in e.message

    def test_comments_and_case_do_not_move_positions(self):
        e = err(parse_domain, DOMAIN.replace("(p))", "(p)) ; (((\n").replace("(at ?i ?r)\n", "(AT ?i)\n"), "d.pddl")
        # the comment ends line 4 and adds a line: the precondition is on line 7
        assert where(e) == ("d.pddl", 7, 20)
        assert e.message == "predicate 'at' takes 2 argument(s), found 1"

    def test_str_is_file_line_col_message(self):
        e = err(parse_sexprs, ")", "x.pddl")
        assert str(e) == "x.pddl:1:1: unexpected ')' with no matching '('"

    def test_empty_file_and_text_after_define(self):
        assert where(err(parse_domain, "  ; nothing\n", "d.pddl")) == ("d.pddl", 1, 1)
        e = err(parse_domain, DOMAIN + "(extra)", "d.pddl")
        assert where(e) == ("d.pddl", 8, 1) and "after the closing ')' of define" in e.message

    def test_define_header(self):
        e = err(parse_domain, "(define (problem x))", "d.pddl")
        assert where(e) == ("d.pddl", 1, 9) and e.message == "expected '(domain NAME)' after define"
        e = err(parse_domain, "(defin (domain x))", "d.pddl")
        assert where(e) == ("d.pddl", 1, 1)

    def test_unknown_section_and_key(self):
        e = err(dom, DOMAIN.replace("(:types", "(:typez"))
        assert where(e) == ("d.pddl", 3, 4) and e.message.startswith("unknown domain section ':typez'")
        e = err(dom, DOMAIN.replace(":effect", ":effects"))
        assert where(e) == ("d.pddl", 7, 6) and e.message.startswith("unknown action key ':effects'")

    def test_duplicate_section_and_key(self):
        e = err(dom, DOMAIN.replace("(:types room item)", "(:types room item) (:types x)"))
        assert where(e) == ("d.pddl", 3, 23) and "given twice" in e.message
        e = err(dom, DOMAIN.replace(":effect (not", ":effect (p) :effect (not"))
        assert where(e) == ("d.pddl", 7, 18) and e.message == "':effect' given twice in action 'a'"

    def test_requirements(self):
        e = err(dom, DOMAIN.replace(":strips", ":durative-actions"))
        assert where(e) == ("d.pddl", 2, 18) and "not supported" in e.message
        e = err(dom, DOMAIN.replace(":strips", ":strip"))
        assert e.message == "unknown requirement ':strip'"

    def test_typed_lists(self):
        e = err(prob, PROBLEM.replace("(:objects r1 - room", "(:objects - room"))
        assert where(e) == ("p.pddl", 2, 13) and e.message == "expected an object before '-'"
        e = err(dom, DOMAIN.replace("(?i - item ?r - room)\n", "(?i - item ?r -)\n"))
        assert where(e) == ("d.pddl", 5, 40) and e.message == "expected a type after '-'"
        e = err(dom, DOMAIN.replace("(p))", "(p x))"))
        assert where(e) == ("d.pddl", 4, 44) and e.message == "expected a variable such as '?x', found 'x'"

    def test_non_utf8_and_missing_files(self, tmp_path):
        f = tmp_path / "bad.pddl"
        f.write_bytes(b"(define (domain d)\xff)")
        e = err(load_domain, str(f))
        assert where(e) == (str(f), 1, 19) and "not UTF-8" in e.message  # the byte 0xff itself
        with pytest.raises(InputError) as info:  # no position to give, and none made up
            load_domain(str(tmp_path / "none.pddl"))
        assert str(info.value) == f"{tmp_path / 'none.pddl'}: cannot read file: No such file or directory"

    def test_nesting_deeper_than_supported_is_an_input_error(self):
        deep = "(and " * 2000 + "(p)" + ")" * 2000
        e = err(dom, DOMAIN.replace("(at ?i ?r)\n", deep + "\n"))
        assert e.file == "d.pddl" and e.line == 6 and "nested" in e.message

    def test_no_number_where_a_number_is_expected(self):
        d = dom(COST_DOMAIN)
        e = err(prob, COST_PROBLEM.replace("(= (len r1) 3)", "(= (len r1) three)"), d)
        assert where(e) == ("p.pddl", 3, 41) and e.message == "expected a number, found 'three'"


# ------------------------------------------------------ undefined names
class TestUndefined:
    def test_predicate(self):
        e = err(dom, DOMAIN.replace("(at ?i ?r)\n", "(att ?i ?r)\n"))
        assert where(e) == ("d.pddl", 6, 21) and e.message == "undefined predicate 'att'"

    def test_variable(self):
        e = err(dom, DOMAIN.replace("(at ?i ?r)\n", "(at ?i ?x)\n"))
        assert where(e) == ("d.pddl", 6, 27) and e.message == "undefined variable '?x'"

    def test_quantified_variable_is_scoped(self):
        text = DOMAIN.replace("(at ?i ?r)\n", "(and (exists (?j - item) (at ?j ?r)) (at ?j ?r))\n")
        e = err(dom, text)
        assert where(e) == ("d.pddl", 6, 61) and e.message == "undefined variable '?j'"

    def test_object_in_domain(self):
        e = err(dom, DOMAIN.replace("(at ?i ?r)\n", "(at ?i hall)\n"))
        assert where(e) == ("d.pddl", 6, 27) and e.message == "undefined object or constant 'hall'"

    def test_type_in_parameters(self):
        e = err(dom, DOMAIN.replace(":parameters (?i - item", ":parameters (?i - itme"))
        assert where(e) == ("d.pddl", 5, 32) and e.message == "undefined type 'itme'"

    def test_type_of_object(self):
        e = err(prob, PROBLEM.replace("r1 - room", "r1 - rooms"))
        assert where(e) == ("p.pddl", 2, 18) and e.message == "undefined type 'rooms'"

    def test_object_in_init_and_goal(self):
        e = err(prob, PROBLEM.replace("(at i1 r1)", "(at i2 r1)"))
        assert where(e) == ("p.pddl", 3, 14) and e.message == "undefined object or constant 'i2'"
        e = err(prob, PROBLEM.replace("(:goal (p))", "(:goal (at i1 r9))"))
        assert where(e) == ("p.pddl", 4, 17) and "'r9'" in e.message

    def test_predicate_in_init(self):
        e = err(prob, PROBLEM.replace("(at i1 r1)", "(in i1 r1)"))
        assert where(e) == ("p.pddl", 3, 11) and e.message == "undefined predicate 'in'"

    def test_variable_in_init(self):
        e = err(prob, PROBLEM.replace("(at i1 r1)", "(at ?i r1)"))
        assert where(e) == ("p.pddl", 3, 14) and e.message == "undefined variable '?i'"

    def test_function(self):
        d = dom(COST_DOMAIN)
        e = err(prob, COST_PROBLEM.replace("(= (len r1) 3)", "(= (size r1) 3)"), d)
        assert where(e) == ("p.pddl", 3, 33) and e.message == "undefined function 'size'"
        e = err(dom, COST_DOMAIN.replace("(len ?r)))", "(size ?r)))"))
        assert e.message == "undefined function 'size'"


# ------------------------------------------------------ arity and types
class TestArityAndTypes:
    def test_arity_in_precondition_effect_init_goal(self):
        e = err(dom, DOMAIN.replace("(at ?i ?r)\n", "(at ?i)\n"))
        assert where(e) == ("d.pddl", 6, 20) and e.message == "predicate 'at' takes 2 argument(s), found 1"
        e = err(dom, DOMAIN.replace("(not (at ?i ?r))", "(not (at ?i ?r ?r))"))
        assert where(e) == ("d.pddl", 7, 19) and "found 3" in e.message
        e = err(prob, PROBLEM.replace("(at i1 r1)", "(at i1)"))
        assert where(e) == ("p.pddl", 3, 10) and "found 1" in e.message
        e = err(prob, PROBLEM.replace("(:goal (p))", "(:goal (p r1))"))
        assert where(e) == ("p.pddl", 4, 10) and e.message == "predicate 'p' takes 0 argument(s), found 1"

    def test_function_arity(self):
        e = err(dom, COST_DOMAIN.replace("(len ?r)))", "(len)))"))
        assert e.message == "function 'len' takes 1 argument(s), found 0"
        d = dom(COST_DOMAIN)
        e = err(prob, COST_PROBLEM.replace("(= (len r1) 3)", "(= (len r1 r1) 3)"), d)
        assert where(e) == ("p.pddl", 3, 32) and e.message == "function 'len' takes 1 argument(s), found 2"

    def test_type_mismatch_in_domain(self):
        e = err(strict_dom, DOMAIN.replace("(at ?i ?r)\n", "(at ?r ?i)\n"))
        assert where(e) == ("d.pddl", 6, 24)
        assert e.message == "type mismatch: '?r' is of type room but argument ?i of 'at' needs item"

    def test_type_mismatch_of_function_argument_in_domain(self):
        e = err(strict_dom, COST_DOMAIN.replace("(len ?r)))", "(len ?i)))"))
        assert "type mismatch" in e.message and "'?i'" in e.message and "'len'" in e.message

    def test_type_mismatch_in_init(self):
        e = err(strict_prob, PROBLEM.replace("(at i1 r1)", "(at r1 r1)"))
        assert where(e) == ("p.pddl", 3, 14)
        assert e.message == "type mismatch: object 'r1' is of type room but argument ?i of 'at' needs item"

    def test_supertype_object_in_init_is_a_mismatch(self):
        text = DOMAIN.replace("(:types room item)", "(:types room item - thing)")
        d = dom(text)
        e = err(strict_prob, PROBLEM.replace("i1 - item", "i1 - thing"), d)
        assert where(e) == ("p.pddl", 3, 14)
        assert e.message == "type mismatch: object 'i1' is of type thing but argument ?i of 'at' needs item"

    def test_type_mismatch_of_function_argument_in_init(self):
        d = dom(COST_DOMAIN)
        e = err(strict_prob, COST_PROBLEM.replace("(= (len r1) 3)", "(= (len i1) 3)"), d)
        assert where(e) == ("p.pddl", 3, 37) and "type mismatch" in e.message

    def test_type_cycle_names_a_type_on_the_cycle(self):
        e = err(dom, DOMAIN.replace("(:types room item)", "(:types room - place place - area area - place)"))
        assert "cycle in :types" in e.message
        assert e.message.split("'")[1] in ("place", "area")

    def test_duplicates(self):
        e = err(dom, DOMAIN.replace("(p))", "(p) (p))"))
        assert where(e) == ("d.pddl", 4, 46) and e.message == "predicate 'p' declared twice"
        e = err(dom, DOMAIN.replace("(?i - item ?r - room)", "(?i - item ?i - room)"))
        assert where(e) == ("d.pddl", 5, 37) and e.message == "parameter '?i' declared twice"
        e = err(prob, PROBLEM.replace("i1 - item", "r1 - item"))
        assert where(e) == ("p.pddl", 2, 23) and e.message == "object 'r1' declared twice"
        e = err(dom, DOMAIN.replace("(not (at ?i ?r))))", "(not (at ?i ?r)))\n  (:action a :effect (p)))"))
        assert where(e) == ("d.pddl", 8, 12) and e.message == "action 'a' defined twice"


# ------------------------------------------------------ belief variants
ROBOT = """\
(define (domain r)
  (:types room)
  (:predicates (robot-at ?r - room) (seen ?r - room))
  (:action look :parameters (?r - room) :precondition (robot-at ?r) :effect (seen ?r))
  (:action look-belief :parameters (?x - room) :effect (unknown (seen ?x))))
"""


class TestBeliefVariants:
    def test_variant_is_split_from_the_robot_actions(self):
        d = parse_domain(ROBOT, "r.pddl")
        assert [a.name for a in d.actions] == ["look"]
        v = d.belief_variants["look"]
        assert v.name == "look-belief" and v.effect == ast.Unknown(A("seen", ("?x",)))
        assert v.precondition == ast.TRUE

    def test_oneof_and_when_in_variant(self):
        text = ROBOT.replace("(unknown (seen ?x))", "(when (robot-at ?x) (oneof (seen ?x) (and)))")
        v = parse_domain(text, "r.pddl").belief_variants["look"]
        assert v.effect == ast.When(A("robot-at", ("?x",)), ast.OneOf((ast.Add(A("seen", ("?x",))), ast.EAnd(()))))

    def test_variant_without_base_action(self):
        e = err(parse_domain, ROBOT.replace("(:action look-belief", "(:action peek-belief"), "r.pddl")
        assert where(e) == ("r.pddl", 5, 12) and e.message == "belief variant 'peek-belief' names no action 'peek'"

    def test_variant_with_other_parameters(self):
        text = ROBOT.replace("(:types room)", "(:types room other)").replace("(?x - room)", "(?x - other)")
        e = err(parse_domain, text.replace("(unknown (seen ?x))", "(and)"), "r.pddl")
        assert where(e) == ("r.pddl", 5, 12) and "same parameter list as 'look'" in e.message

    def test_variant_cannot_observe(self):
        e = err(parse_domain, ROBOT.replace(":effect (unknown", ":observation none :effect (unknown"), "r.pddl")
        assert "cannot have :observation or :observe" in e.message

    def test_nondeterminism_only_in_variants(self):
        e = err(parse_domain, ROBOT.replace(":effect (seen ?r)", ":effect (unknown (seen ?r))"), "r.pddl")
        assert where(e) == ("r.pddl", 4, 12) and "only allowed in belief variants" in e.message

    def test_observation_keys(self):
        text = ROBOT.replace(":effect (seen ?r))", ":effect (seen ?r) :observation (busy ?r) :observe (forall (?q - room) (seen ?q)))")
        a = parse_domain(text, "r.pddl").actions[0]
        assert a.observation == ast.Token("busy", ("?r",))
        assert a.observe == ast.Forall((p("?q", "room"),), A("seen", ("?q",)))
        a = parse_domain(ROBOT.replace(":effect (seen ?r))", ":effect (seen ?r) :observation none)"), "r.pddl").actions[0]
        assert a.observation == ast.NO_OBSERVATION

    def test_bad_observation_values(self):
        e = err(parse_domain, ROBOT.replace(":effect (seen ?r))", ":effect (seen ?r) :observation all)"), "r.pddl")
        assert where(e) == ("r.pddl", 4, 100) and "expected 'none' or a token" in e.message
        e = err(parse_domain, ROBOT.replace(":effect (seen ?r))", ":effect (seen ?r) :observe (not (seen ?r)))"), "r.pddl")
        assert "':observe' takes atoms (and, forall), not 'not'" == e.message
        e = err(parse_domain, ROBOT.replace(":effect (seen ?r))", ":effect (seen ?r) :observation (busy ?z))"), "r.pddl")
        assert e.message == "undefined variable '?z'"


# ------------------------------------------------------ MA-COPP loader
HUMAN = """\
(define (domain h)
  (:types room)
  (:predicates (seen ?r - room) (done))
  (:action finish :precondition (forall (?r - room) (seen ?r)) :effect (done)))
"""
MPROB = """\
(define (problem m) (:domain h)
  (:objects r1 r2 - room)
  (:init (robot-at r1))
  (:human-init (robot-at r1) (unknown (seen r2)))
  (:goal (done)))
"""


class TestMacoppLoader:
    def files(self, write, robot=ROBOT, human=HUMAN, problem=MPROB):
        write("robot-domain.pddl", robot)
        write("human-domain.pddl", human)
        return write("p.pddl", problem)

    def test_loads_and_merges_vocabularies(self, write):
        m = load_macopp(self.files(write))
        assert set(m.problem.vocab.predicates) == {"robot-at", "seen", "done"}
        assert m.problem.human_init.unknown == [A("seen", ("r2",))]
        assert m.problem.init.facts == [A("robot-at", ("r1",))]

    def test_non_atomic_init_is_rejected(self, write):
        for bad in ("(unknown (seen r1))", "(oneof (seen r1) (seen r2))", "(or (seen r1) (seen r2))", "(not (seen r1))"):
            path = self.files(write, problem=MPROB.replace("(:init (robot-at r1))", f"(:init (robot-at r1) {bad})"))
            e = err(load_macopp, path)
            assert where(e) == (path, 3, 3) and "the :init of an MA-COPP problem is the true state" in e.message

    def test_mismatched_shared_predicate(self, write):
        robot = ROBOT.replace("(seen ?r - room))", "(seen ?r - room) (done ?r - room))")
        e = err(load_macopp, self.files(write, robot=robot))
        assert e.file.endswith("human-domain.pddl") and (e.line, e.col) == (3, 34)
        assert e.message.startswith("predicate 'done' is declared as (done) here but as (done ?r - room) at ")
        assert "robot-domain.pddl:3:55; both domains must declare shared predicates alike" in e.message

    def test_shared_predicate_with_other_type(self, write):
        human = HUMAN.replace("(:types room)", "(:types room place)").replace("?r - room", "?r - place")
        e = err(load_macopp, self.files(write, human=human))
        assert "predicate 'seen'" in e.message and "both domains must declare shared predicates alike" in e.message

    def test_conflicting_type_parent(self, write):
        human = HUMAN.replace("(:types room)", "(:types room - place)")
        robot = ROBOT.replace("(:types room)", "(:types room - area)")
        e = err(load_macopp, self.files(write, robot=robot, human=human))
        assert "type 'room' has parent 'place' here but 'area'" in e.message

    def test_human_domain_may_not_observe_or_have_variants(self, write):
        e = err(load_macopp, self.files(write, human=HUMAN.replace(":effect (done)", ":effect (done) :observation none")))
        assert "belong in the robot domain" in e.message and e.file.endswith("human-domain.pddl")
        human = HUMAN.replace("(done)))", "(done))\n  (:action finish-belief :effect (done)))")
        e = err(load_macopp, self.files(write, human=human))
        assert "'finish-belief': belief variants belong in the robot domain" == e.message

    def test_missing_domain_files(self, tmp_path):
        (tmp_path / "p.pddl").write_text(MPROB)
        with pytest.raises(InputError) as info:
            load_macopp(str(tmp_path / "p.pddl"))
        assert "no robot domain here (give one with --robot-domain)" in str(info.value)

    def test_conformant_loader_refuses_macopp_problems(self, write):
        d = write("h.pddl", HUMAN.replace("(seen ?r - room)", "(seen ?r - room) (robot-at ?r - room)"))
        e = err(load_conformant, d, write("p.pddl", MPROB))
        assert "this is an MA-COPP problem" in e.message

    def test_robot_goal(self, write):
        m = load_macopp(self.files(write, problem=MPROB.replace("(:goal (done))", "(:goal (done)) (:robot-goal (robot-at r2))")))
        assert m.problem.robot_goal == A("robot-at", ("r2",))


# ------------------------------------------------------ supported features
FEATURES = """\
(define (domain f)
  (:requirements :adl :typing :equality)
  (:types room corridor - place item vehicle - movable car - vehicle)
  (:constants hall - room)
  (:predicates (at ?x - movable ?p - place) (link ?a ?b - place) (free ?x - (either place vehicle)) (lit))
  (:action go
    :parameters (?v - vehicle ?from ?to - place)
    :precondition (and (at ?v ?from) (not (= ?from ?to)) (or (link ?from ?to) (link ?to ?from))
                       (exists (?c - car) (at ?c ?from)) (forall (?i - item) (not (at ?i ?to)))
                       (imply (lit) (free ?to)))
    :effect (and (not (at ?v ?from)) (at ?v ?to)
                 (forall (?i - item) (when (at ?i ?from) (and (not (at ?i ?from)) (at ?i ?to)
                                                            (when (lit) (free ?v)))))))
  (:action switch :effect (lit))
  (:action noop :parameters () :precondition () :effect (and)))
"""


class TestFeatures:
    def test_typing_hierarchy_and_either(self):
        d = parse_domain(FEATURES)
        assert d.types == {"object": None, "room": "place", "corridor": "place", "place": "object",
                           "item": "movable", "vehicle": "movable", "movable": "object", "car": "vehicle"}
        assert d.constants == {"hall": "room"}
        assert d.predicates["free"].params == (p("?x", "place", "vehicle"),)
        assert d.predicates["link"].params == (p("?a", "place"), p("?b", "place"))
        v = d.vocab
        assert v.is_subtype("car", "movable") and not v.is_subtype("movable", "car")
        pr = parse_problem("(define (problem x) (:domain f) (:objects c1 - car r1 - room i1 - item t - corridor)"
                           " (:init (free c1) (free r1) (free hall)) (:goal (lit)))", v)
        assert pr.vocab.objects_of(("place", "vehicle")) == ["hall", "c1", "r1", "t"]
        assert pr.vocab.objects_of(("movable",)) == ["c1", "i1"]
        assert err(parse_problem, "(define (problem x) (:domain f) (:objects i1 - item) (:init (free i1)) (:goal (lit)))",
                   v, "<string>", Diagnostics(strict=True)).message.startswith(
            "type mismatch: object 'i1' is of type item but argument ?x of 'free' needs place/vehicle")

    def test_preconditions(self):
        go = parse_domain(FEATURES).action("go")
        assert go.params == (p("?v", "vehicle"), p("?from", "place"), p("?to", "place"))
        assert go.precondition == ast.And((
            A("at", ("?v", "?from")),
            N(ast.Eq("?from", "?to")),
            ast.Or((A("link", ("?from", "?to")), A("link", ("?to", "?from")))),
            ast.Exists((p("?c", "car"),), A("at", ("?c", "?from"))),
            ast.Forall((p("?i", "item"),), N(A("at", ("?i", "?to")))),
            ast.Or((N(A("lit")), A("free", ("?to",)))),  # imply a b == (or (not a) b)
        ))

    def test_conditional_effects_forall_nested_when(self):
        go = parse_domain(FEATURES).action("go")
        inner = ast.EAnd((ast.Del(A("at", ("?i", "?from"))), ast.Add(A("at", ("?i", "?to"))),
                          ast.When(A("lit"), ast.Add(A("free", ("?v",))))))
        assert go.effect == ast.EAnd((
            ast.Del(A("at", ("?v", "?from"))), ast.Add(A("at", ("?v", "?to"))),
            ast.EForall((p("?i", "item"),), ast.When(A("at", ("?i", "?from")), inner)),
        ))

    def test_actions_without_parameters_or_precondition(self):
        d = parse_domain(FEATURES)
        sw, noop = d.action("switch"), d.action("noop")
        assert sw.params == () and sw.precondition == ast.TRUE and sw.effect == ast.Add(A("lit"))
        assert noop.params == () and noop.precondition == ast.TRUE and noop.effect == ast.EAnd(())

    def test_action_costs_with_numbers_and_function_terms(self):
        d = parse_domain(COST_DOMAIN)
        assert d.functions["len"] == (p("?r", "room"),)
        assert d.action("walk").effect == ast.EAnd((ast.Add(A("p")), ast.Increase(ast.FTerm("len", ("?r",)))))
        assert d.action("jump").effect == ast.EAnd((ast.Add(A("p")), ast.Increase(2.5)))
        pr = parse_problem(COST_PROBLEM, d.vocab)
        assert pr.init.fvalues == {("len", ("r1",)): 3.0, ("total-cost", ()): 0.0}
        assert pr.metric == ("minimize", ast.FTerm("total-cost"))

    def test_negative_and_conditional_costs_are_refused(self):
        e = err(parse_domain, COST_DOMAIN.replace("(increase (total-cost) 2.5)", "(increase (total-cost) -1)"))
        assert e.message == "action costs must not be negative, found -1"
        e = err(parse_domain, COST_DOMAIN.replace("(increase (total-cost) 2.5)", "(increase (other) 2)"))
        assert "other numeric effects are not supported" in e.message

    def test_cff_dialect_init(self):
        d = parse_domain(BLOCKS_LIKE)
        pr = parse_problem(CFF_INIT, d.vocab)
        i = pr.init
        assert i.facts == [A("lit", ())] and i.negated == []
        assert i.unknown == [A("on", ("a",)), A("on", ("b",)), A("on", ("c",))]
        assert i.oneofs == [(A("on", ("a",)), A("on", ("b",)))]
        assert i.ors == [(N(A("on", ("a",))), N(A("on", ("c",))))]

    def test_ipc_dialect_init(self):
        d = parse_domain(BLOCKS_LIKE)
        pr = parse_problem(IPC_INIT, d.vocab)
        i = pr.init
        assert i.facts == [A("lit", ())] and i.negated == [A("on", ("c",))] and i.unknown == []
        assert i.oneofs == [(A("on", ("a",)), ast.And((A("on", ("b",)), A("on", ("c",)))))]
        assert i.ors == [(N(A("on", ("a",))), A("on", ("b",)))]

    def test_and_inside_a_flat_init_is_refused(self):
        d = parse_domain(BLOCKS_LIKE)
        e = err(parse_problem, IPC_INIT.replace("(:init (and", "(:init (lit) (and"), d.vocab, "p.pddl")
        assert where(e) == ("p.pddl", 1, 46) and "only allowed as its single element" in e.message

    def test_file_kind(self, write):
        assert file_kind(write("a.pddl", DOMAIN)) == "domain"
        assert file_kind(write("b.pddl", PROBLEM)) == "problem"
        assert "expected '(define (domain NAME)" in err(file_kind, write("c.pddl", "(foo)")).message

    def test_two_parses_compare_equal(self):
        assert parse_domain(FEATURES, "a") == parse_domain(FEATURES.replace("\n", "\n\n"), "a")


COST_DOMAIN = """\
(define (domain c)
  (:requirements :typing :action-costs)
  (:types room item)
  (:predicates (p))
  (:functions (total-cost) - number (len ?r - room) - number)
  (:action jump :effect (and (p) (increase (total-cost) 2.5)))
  (:action walk :parameters (?i - item ?r - room) :effect (and (p) (increase (total-cost) (len ?r)))))
"""
COST_PROBLEM = """\
(define (problem q) (:domain c)
  (:objects r1 - room i1 - item)
  (:init (= (total-cost) 0) (= (len r1) 3))
  (:goal (p))
  (:metric minimize (total-cost)))
"""
# line 3: "  (:init (= (total-cost) 0) (= (len r1) 3))": '(len' at 32, 'len' 33, 'r1' 37, '3' 41

BLOCKS_LIKE = "(define (domain b) (:types blk) (:constants a b c - blk) (:predicates (on ?x - blk) (lit)))"
CFF_INIT = ("(define (problem q) (:domain b) (:init (lit) (unknown (on a)) (unknown (on b)) (unknown (on c))"
            " (oneof (on a) (on b)) (or (not (on a)) (not (on c)))) (:goal (lit)))")
IPC_INIT = ("(define (problem q) (:domain b) (:init (and (lit) (not (on c)) (oneof (on a) (and (on b) (on c)))"
            " (or (not (on a)) (on b)))) (:goal (lit)))")


# ------------------------------------------------------ the bench, both dialects
@needs_shared
@pytest.mark.parametrize("folder", bench_params(bench_instances()), ids=instance_id)
def test_bench_instance_parses_in_both_dialects(folder):
    cff = load_conformant(*cff_files(folder))
    ipc = load_conformant(*ipc_files(folder))
    assert {a.name for a in cff.domain.actions} == {a.name for a in ipc.domain.actions}
    assert cff.problem.objects.keys() | cff.domain.constants.keys() == ipc.problem.objects.keys() | ipc.domain.constants.keys()
    # the CFF dialect as the bench README describes it: flat, every oneof/or atom declared unknown
    init = cff.problem.init
    assert not init.negated
    unknown = set(init.unknown)
    for group in init.oneofs + init.ors:
        for f in group:
            assert (f.arg if isinstance(f, ast.Not) else f) in unknown
    assert cff.domain.name == cff.problem.domain_name


@needs_shared
def test_only_the_ring_originals_name_another_domain():
    """Noteworthy (docs/pddl-frontend.md): the IPC ring problems say (:domain ring-d-N)
    for a domain called ring; read with the domain given, with a warning that points at
    the name. No other bench file, in either dialect, gives a warning."""
    odd, warned = [], {}
    for folder in bench_instances():
        for dialect, files in (("cff", cff_files(folder)), ("ipc", ipc_files(folder))):
            m = load_conformant(*files)
            if m.warnings:
                warned[(instance_id(folder), dialect)] = m.warnings
            if dialect == "ipc" and m.domain.name != m.problem.domain_name:
                odd.append(instance_id(folder))
    assert odd == [f"ring/ring-{n}" for n in (10, 15, 20, 25, 30, 35)]
    assert sorted(warned) == [(f"ring/ring-{n}", "ipc") for n in (10, 15, 20, 25, 30, 35)]
    for (name, _), (w,) in warned.items():
        n = name.split("-")[1]
        assert w.endswith(f"p.pddl:3:12: the problem names domain 'ring-d-{n}' but the domain given is 'ring'; read with it")


@needs_shared
def test_bench_is_all_there():
    assert len(bench_instances()) == 122 and (BENCH / "cff-reference.csv").exists()
