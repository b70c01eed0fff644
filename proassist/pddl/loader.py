"""The two kinds of input: a conformant problem (domain + problem) and an
MA-COPP instance (robot domain + human domain + problem, docs/format.md), from
files or from PDDL text."""

from __future__ import annotations

import os
from dataclasses import dataclass, field

from . import ast
from .diagnostics import Diagnostics
from .errors import InputError, PDDLError
from .parser import load_domain, load_problem, parse_domain, parse_problem
from .sexpr import parse_file, parse_sexprs

ROBOT_DOMAIN_FILE = "robot-domain.pddl"
HUMAN_DOMAIN_FILE = "human-domain.pddl"


@dataclass
class ConformantModel:
    domain: ast.Domain
    problem: ast.Problem
    warnings: list = field(default_factory=list)  # of its load, "file:line:col: message"
    source: str = "<given>"  # the problem's file, as a record names it


@dataclass
class MacoppModel:
    robot: ast.Domain
    human: ast.Domain
    problem: ast.Problem
    warnings: list = field(default_factory=list)
    source: str = "<given>"

    @property
    def domain_name(self) -> str:
        """The domain a run is filed under (solve's "domain"): the problem's ``:domain``
        if it names one of the two, else H's domain's name (her problem is the one solved)."""
        named = self.problem.domain_name
        return named if named in (self.robot.name, self.human.name) else self.human.name


def _macopp_sections(exprs: list):
    """The :human-init/:robot-goal section of a problem, if it has one."""
    if exprs and isinstance(exprs[0], list):
        for sec in exprs[0][2:]:
            if isinstance(sec, list) and sec and sec[0] in (":human-init", ":robot-goal"):
                return sec
    return None


def load_conformant(domain_path: str, problem_path: str, strict: bool = False) -> ConformantModel:
    """``strict``: argument types as declared are errors, not warnings (``--strict``)."""
    diag = Diagnostics(strict)
    domain = load_domain(domain_path, diag)
    _not_macopp(parse_file(problem_path))
    problem = load_problem(problem_path, domain.vocab, diag, (domain.name,))
    return ConformantModel(domain, problem, diag.warnings, problem_path)


def conformant_from_texts(domain: str, problem: str, strict: bool = False) -> ConformantModel:
    """A conformant problem given as PDDL text (errors are located in "<domain>"/"<problem>")."""
    diag = Diagnostics(strict)
    d = parse_domain(domain, "<domain>", diag)
    _not_macopp(parse_sexprs(problem, "<problem>"))
    return ConformantModel(d, parse_problem(problem, d.vocab, "<problem>", diag, (d.name,)), diag.warnings,
                           "<problem>")


def _not_macopp(exprs: list) -> None:
    sec = _macopp_sections(exprs)
    if sec is not None:  # before the names are checked: the robot's would be missing
        raise PDDLError(f"this is an MA-COPP problem ({sec[0]}); use 'proassist solve'", sec.file, sec.line, sec.col)


def find_domains(problem_path: str, robot: str | None, human: str | None) -> tuple:
    folder = os.path.dirname(os.path.abspath(problem_path))
    robot = robot or os.path.join(folder, ROBOT_DOMAIN_FILE)
    human = human or os.path.join(folder, HUMAN_DOMAIN_FILE)
    for path, what, flag in ((robot, "robot", "--robot-domain"), (human, "human", "--human-domain")):
        if not os.path.exists(path):
            raise InputError(f"{path}: no {what} domain here (give one with {flag})")
    return robot, human


def load_macopp(problem_path: str, robot_domain: str | None = None, human_domain: str | None = None,
                strict: bool = False) -> MacoppModel:
    robot_path, human_path = find_domains(problem_path, robot_domain, human_domain)
    diag = Diagnostics(strict)
    return _macopp(load_domain(robot_path, diag), load_domain(human_path, diag), diag, problem_path,
                   lambda vocab, names: load_problem(problem_path, vocab, diag, names))


def macopp_from_texts(problem: str, robot_domain: str, human_domain: str, strict: bool = False) -> MacoppModel:
    """An MA-COPP instance given as PDDL text (errors are located in "<problem>",
    "<robot-domain>" and "<human-domain>")."""
    diag = Diagnostics(strict)
    return _macopp(parse_domain(robot_domain, "<robot-domain>", diag), parse_domain(human_domain, "<human-domain>", diag),
                   diag, "<problem>", lambda vocab, names: parse_problem(problem, vocab, "<problem>", diag, names))


def _macopp(robot: ast.Domain, human: ast.Domain, diag: Diagnostics, source: str, read_problem) -> MacoppModel:
    for a in human.actions:
        if a.observation is not None or a.observe is not None:
            raise PDDLError(f"human action '{a.name}': :observation/:observe belong in the robot domain", *a.loc)
    if human.belief_variants:
        v = next(iter(human.belief_variants.values()))
        raise PDDLError(f"'{v.name}': belief variants belong in the robot domain", *v.loc)
    vocab = robot.vocab.merge(human.vocab)
    problem = read_problem(vocab, (robot.name, human.name))
    if not problem.init.is_complete or problem.init.negated:
        raise PDDLError(
            "the :init of an MA-COPP problem is the true state (atoms only); "
            "put H's uncertainty in :human-init",
            *problem.init.loc,
        )
    return MacoppModel(robot, human, problem, diag.warnings, source)
