"""Conditions whose DNF explodes, kept as formulas (ground/formula.py), against independent facts:
the meaning of the ground formula evaluated directly, the validator's lifted semantics
(validate/lifted.py, validate/joint.py) on the generated circuit domain (tests/circuit.py) and
on a belief variant, the reference planner's optimal costs on the same tasks written as DNFs,
and optimal costs computed by hand."""

from __future__ import annotations

import json
import random
import subprocess
import sys

import circuit
import pytest
from conftest import REPO
from helpers import simulate_ok, state_atoms

from proassist.belief.initial import InitialBelief
from proassist.belief.update import update
from proassist.ground.conformant import ground_conformant
from proassist.ground.formula import Formula, compile_formula, has_formulas
from proassist.ground.instantiate import DNF_CAP, condition, to_dnf
from proassist.ground.macopp import VARIANT, ground_macopp
from proassist.ground.nondet import All, OneOf, When
from proassist.ground.task import FALSE_DNF, TRUE_DNF, CondEffect, GroundAction, Task, holds
from proassist.pddl.errors import PDDLError
from proassist.pddl.loader import load_conformant, load_macopp
from proassist.planners import SOLVED, Limits, PlannerUnsupported, make_planner
from proassist.planners.config import PlannerConfig
from proassist.planners.native.planner import planner_binary
from proassist.planners.native.taskfile import task_lines
from proassist.runs.config import ConformantConfig
from proassist.runs.conformant import run_conformant
from proassist.validate.joint import JointValidator
from proassist.validate.lifted import LiftedModel

PER_BANK, UNKNOWN = 17, 2  # 2^17 = 131,072 DNF terms for arm, 3^2 * 2^15 = 294,912 for fire's effect


# ------------------------------------------------------------------ ground formulas
def random_ground(rng: random.Random, n: int, depth: int):
    """A ground formula as instantiate.py builds them, constants included."""
    r = rng.random()
    if depth == 0 or r < 0.2:
        return ("lit", rng.randrange(n), rng.random() < 0.6)
    if r < 0.25:
        return rng.random() < 0.5
    return (rng.choice(("and", "or")), tuple(random_ground(rng, n, depth - 1) for _ in range(rng.randint(2, 4))))


def meaning(g, s: int) -> bool:
    """What a ground formula says about state s, read off the tuple directly."""
    if g is True or g is False:
        return g
    if g[0] == "lit":
        return bool(s >> g[1] & 1) == g[2]
    parts = [meaning(p, s) for p in g[1]]
    return all(parts) if g[0] == "and" else any(parts)


def as_condition(f):
    """compile_formula's answer as a condition: a Formula, or TRUE/FALSE_DNF for a constant."""
    return TRUE_DNF if f is True else FALSE_DNF if f is False else f


@pytest.mark.parametrize("seed", range(6))
def test_formulas_and_dnfs_hold_where_the_ground_formula_does(seed):
    rng = random.Random(seed)
    n = 7
    for _ in range(40):
        g = random_ground(rng, n, rng.randint(1, 5))
        tree, dnf = as_condition(compile_formula(g)), to_dnf(g)
        for s in range(1 << n):
            assert holds(tree, s) == meaning(g, s) == holds(dnf, s), (g, s)


def _wide(k: int, first: int = 0):
    """(and (or x0 y0) ... (or xk-1 yk-1)) over distinct fluents: a DNF of 2^k terms."""
    return ("and", tuple(("or", (("lit", first + 2 * i, True), ("lit", first + 2 * i + 1, True)))
                         for i in range(k)))


def test_a_condition_is_a_formula_exactly_when_its_dnf_passes_the_cap():
    assert DNF_CAP == 4096
    small = condition(_wide(9))
    assert small.__class__ is tuple and len(small) == 2 ** 9
    wide = condition(_wide(13))  # 8192 terms, read once: known without expanding
    assert isinstance(wide, Formula) and len(wide.nodes()) == 14
    reread = ("and", _wide(13)[1] + (("or", (("lit", 0, True), ("lit", 40, True))),))
    assert isinstance(condition(reread), Formula)  # expanded until the cap is passed
    same = ("and", (("or", (("lit", 0, True), ("lit", 1, True))),) * 14)  # 2^14 products, 2 terms
    assert condition(same) == ((1, 0), (2, 0))
    with pytest.raises(PDDLError, match="exceeds 4096 terms"):
        to_dnf(_wide(13))  # what the grounder still says where it needs a DNF (init constraints)


# ------------------------------------------------------------------ the circuit
@pytest.fixture(scope="module")
def circuit_files(tmp_path_factory):
    folder = tmp_path_factory.mktemp("circuit")
    circuit.main([str(folder), str(PER_BANK), str(UNKNOWN)])
    return str(folder / "domain.pddl"), str(folder / "problem.pddl")


@pytest.fixture(scope="module")
def circuit_task(circuit_files):
    model = load_conformant(*circuit_files)
    ct = ground_conformant(model)
    return model, ct, sorted(InitialBelief(ct.init).states())


def test_circuit_conditions_are_small_formulas_and_effects_are_not_split(circuit_task):
    _, ct, b0 = circuit_task
    arm, fire = ct.task.action_named("(arm)"), ct.task.action_named("(fire)")
    assert isinstance(arm.pre, Formula) and len(arm.pre.nodes()) == 3 * PER_BANK + 1  # root, an or and two ands a stage
    (lights,) = [e for e in fire.effects if e.cond is not None]  # one effect, not one per DNF term
    assert len(fire.effects) == 2 and lights.add and len(lights.cond.nodes()) == 3 * PER_BANK + 1
    assert len(b0) == 2 ** (2 * UNKNOWN)
    lines = list(task_lines(ct.task))
    assert lines[0] == "proassist-task 2"
    assert sum(line.startswith(("pre formula", "eff formula")) for line in lines) == 2


def _perturbed(rng, states: list, nfluents: int, n: int) -> list:
    """n states: each a given one with 0 to 3 fluents flipped."""
    out = []
    for _ in range(n):
        s = rng.choice(states)
        for f in rng.sample(range(nfluents), rng.randint(0, 3)):
            s ^= 1 << f
        out.append(s)
    return out


def test_circuit_conditions_and_effects_agree_with_the_validator(circuit_task):
    model, ct, b0 = circuit_task
    task, lifted = ct.task, LiftedModel(model.problem.vocab, model.problem.init.fvalues)
    rng = random.Random(7)
    # B0, states where the banks are good, and near misses of both
    full = [s | sum(1 << task.fluents.index(f"(powered s{i} {ln})") for i in range(1, 2 * PER_BANK + 1)
                    for ln in ("l1", "l2") if f"(powered s{i} {ln})" in task.fluents) for s in b0]
    bypassed = [s | sum(1 << i for i, f in enumerate(task.fluents) if f.startswith("(bypassed")) for s in full]
    states = b0 + full + bypassed + _perturbed(rng, full + bypassed, len(task.fluents), 300)
    seen = {"(arm)": set(), "(fire)": set()}
    for s in states:
        atoms = state_atoms(task, s)
        assert holds(task.goal, s) == lifted.holds(model.problem.goal, atoms, {})
        for a in task.actions:
            action, args = lifted.parse_step(model.domain, a.name)
            expected = lifted.apply(action, args, atoms)
            assert a.applicable(s) == (expected is not None), (a.name, sorted(atoms))
            if expected is not None:
                assert state_atoms(task, a.apply(s)) == expected[0], (a.name, sorted(atoms))
        seen["(arm)"].add(task.action_named("(arm)").applicable(s))
        seen["(fire)"].add(holds(task.action_named("(fire)").effects[1].cond, s))
    assert seen == {"(arm)": {True, False}, "(fire)": {True, False}}  # both outcomes were checked


@pytest.mark.parametrize("mode", ["optimal", "satisficing"])
def test_native_planner_solves_the_circuit_and_the_validator_accepts(circuit_files, circuit_task, mode):
    rec = run_conformant(*circuit_files, ConformantConfig(planner=PlannerConfig("native", mode=mode),
                                                          time_limit=120))
    assert rec["status"] == SOLVED and rec["valid"] is True  # validated on every state of B0
    assert rec["belief_size"] == 2 ** (2 * UNKNOWN)
    if mode == "optimal":
        assert rec["cost"] == circuit.optimal_cost(UNKNOWN)
    _, ct, b0 = circuit_task
    with make_planner("native", ct.task, Limits(time_s=120), mode=mode, workers=1) as p:
        listed = p.solve(frozenset(b0))  # the listed belief, not its components
    assert listed.solved and (listed.cost == circuit.optimal_cost(UNKNOWN) if mode == "optimal" else True)


def test_reference_planner_refuses_formulas_early_and_says_why(circuit_files, circuit_task):
    _, ct, _ = circuit_task
    with pytest.raises(PlannerUnsupported, match="needs conditions with a small DNF.*use --planner native"):
        make_planner("reference", ct.task)
    p = subprocess.run([sys.executable, "-m", "proassist", "conformant", *circuit_files, "--planner", "reference"],
                       capture_output=True, text=True, cwd=REPO)
    assert p.returncode == 2 and "use --planner native" in p.stderr and "Traceback" not in p.stderr


def test_cli_solves_the_circuit_with_the_native_planner(circuit_files):
    p = subprocess.run([sys.executable, "-m", "proassist", "conformant", *circuit_files, "--json"],
                       capture_output=True, text=True, cwd=REPO)
    out = json.loads(p.stdout)
    assert p.returncode == 0 and out["valid"] is True and out["cost"] == circuit.optimal_cost(UNKNOWN)


# ------------------------------------------------- the native planner's relaxations
def _pair(rng: random.Random, n: int, m: int) -> tuple:
    """A random task with formula conditions, and the same task with their DNFs (effects
    split one per term, as grounding splits them)."""
    def cond():
        g = random_ground(rng, n, rng.randint(1, 3))
        return as_condition(compile_formula(g)), to_dnf(g)

    def lits():
        pos = neg = 0
        for f in rng.sample(range(n), rng.randint(1, 2)):
            if rng.random() < 0.6:
                pos |= 1 << f
            else:
                neg |= 1 << f
        return pos, neg

    tree_actions, dnf_actions = [], []
    for i in range(m):
        (tree_pre, dnf_pre), tree_effs, dnf_effs = cond(), [], []
        for _ in range(rng.randint(1, 3)):
            add, dele = lits()
            if rng.random() < 0.4:
                tree_effs.append(CondEffect(0, 0, add, dele))
                dnf_effs.append(CondEffect(0, 0, add, dele))
                continue
            tree_c, dnf_c = cond()
            if isinstance(tree_c, Formula):
                tree_effs.append(CondEffect(0, 0, add, dele, tree_c))
            elif tree_c:
                tree_effs.append(CondEffect(0, 0, add, dele))
            dnf_effs += [CondEffect(p, q, add, dele) for p, q in dnf_c]
        cost = float(rng.choice((1, 1, 2, 3)))
        tree_actions.append(GroundAction(f"(a{i})", tree_pre, tuple(tree_effs), cost))
        dnf_actions.append(GroundAction(f"(a{i})", dnf_pre, tuple(dnf_effs), cost))
    tree_goal, dnf_goal = cond()
    names, atoms = [f"(f{i})" for i in range(n)], [(f"f{i}", ()) for i in range(n)]
    return (Task(names, atoms, tree_actions, tree_goal, has_costs=True),
            Task(names, atoms, dnf_actions, dnf_goal, has_costs=True))


@pytest.mark.parametrize("seed", range(8))
def test_native_optimal_costs_with_formulas_equal_the_reference_on_the_dnfs(seed):
    rng = random.Random(300 + seed)
    tree, dnf = _pair(rng, n=6, m=8)
    if not has_formulas(tree):
        pytest.skip("no formula drawn")
    beliefs = [frozenset(rng.sample(range(64), rng.randint(1, 6))) for _ in range(8)]
    beliefs += [frozenset(rng.sample(range(64), rng.randint(33, 50)))]  # sampled, then checked
    lim = Limits(time_s=20)
    with make_planner("reference", dnf, lim) as ref, \
            make_planner("native", tree, lim, mode="optimal", workers=1) as opt, \
            make_planner("native", tree, lim, mode="satisficing", workers=1) as sat:
        for b in beliefs:
            r, x, y = ref.solve(b), opt.solve(b), sat.solve(b)
            assert x.status == r.status == y.status, (sorted(b), r, x, y)
            if r.solved:
                assert x.cost == r.cost, (sorted(b), r.plan, x.plan)
                assert y.cost >= r.cost
                for plan in (x.plan, y.plan):
                    assert simulate_ok(tree, b, plan) and simulate_ok(dnf, b, plan)


# ------------------------------------------------------------------ task files
def _ask(task_text: str, tmp_path, body: str) -> list:
    path = tmp_path / "task.txt"
    path.write_text(task_text)
    p = subprocess.run([planner_binary(), str(path)], input=f"query 1 mode=optimal\n{body}end\nquit\n",
                       capture_output=True, text=True, timeout=30)
    return p.stdout.splitlines()


# fluents a, b, c; (go) needs (or a (and b (not c))) and, when (or (and a b) c), adds the goal g
V2 = """proassist-task 2
fluents 4
fluent (a)
fluent (b)
fluent (c)
fluent (g)
actions 2
action 1.0 (go)
pre formula 2 and 2 4 0 or 1 0 1
effects 1
eff formula 8 0 2 and 3 0 0 or 4 0 1
action 5.0 (make-g)
pre 1 0 0
effects 1
eff 0 0 8 0
goal 1 8 0
end
"""


@pytest.mark.parametrize("states, answer", [
    ("1", "cost=5 plan=1"),  # {a}: go applies, its effect's condition does not hold
    ("3", "cost=1 plan=0"),  # {a, b}: both hold
    ("5", "cost=1 plan=0"),  # {a, c}: both hold (through c)
    ("2", "cost=5 plan=1"),  # {b}: go applies (b, not c), no effect
    ("6", "cost=5 plan=1"),  # {b, c}: go does not apply
    ("3 5", "cost=1 plan=0"),
    ("3 1", "cost=5 plan=1"),
])
def test_a_hand_written_version_2_task_file_is_read_and_answered(tmp_path, states, answer):
    hexes = states.split()
    lines = _ask(V2, tmp_path, f"states {len(hexes)}\n" + "".join(h + "\n" for h in hexes))
    assert lines[0].startswith("ready 1 fluents=4 actions=2")
    assert lines[1].startswith(f"result 1 solved {answer} ")


def test_version_1_files_are_still_read_and_formulas_need_version_2(tmp_path):
    v1 = "proassist-task 1\nfluents 1\nfluent (p)\nactions 1\naction 1 (set)\npre 1 0 0\neffects 1\n" \
         "eff 0 0 1 0\ngoal 1 1 0\nend\n"
    assert _ask(v1, tmp_path, "states 1\n0\n")[1].startswith("result 1 solved cost=1 plan=0")
    assert "formula condition in a version 1" in _ask(V2.replace("task 2", "task 1"), tmp_path, "")[0]
    assert "more kids than nodes" in _ask(V2.replace("or 1 0 1", "or 1 0 3"), tmp_path, "")[0]
    assert "one tree" in _ask(V2.replace("or 1 0 1", "or 1 0 0"), tmp_path, "")[0]
    assert "version (this planner reads 1 and 2)" in _ask(V2.replace("task 2", "task 3"), tmp_path, "")[0]


# ------------------------------------------------------------------ a belief variant
ROBOT = """(define (domain circuit-robot)
  (:requirements :adl)
  (:types stage line)
  (:predicates (live ?i - stage ?l - line) (powered ?i - stage ?l - line) (certified) (lit))
  (:action r-power :parameters (?i - stage ?l - line)
    :precondition (not (powered ?i ?l)) :effect (powered ?i ?l) :observation (noise))
  (:action r-check :parameters ()
    :effect (when (forall (?i - stage) (exists (?l - line) (and (live ?i ?l) (powered ?i ?l)))) (certified)))
  (:action r-check-belief :parameters ()
    :effect (and (when (forall (?i - stage) (exists (?l - line) (and (live ?i ?l) (powered ?i ?l))))
                       (certified))
                 (when (exists (?i - stage) (forall (?l - line) (not (and (live ?i ?l) (powered ?i ?l)))))
                       (oneof (certified) (not (certified)))))))
"""
HUMAN = """(define (domain circuit-human)
  (:requirements :adl)
  (:types stage line)
  (:predicates (live ?i - stage ?l - line) (powered ?i - stage ?l - line) (certified) (lit))
  (:action h-power :parameters (?i - stage ?l - line)
    :precondition (not (powered ?i ?l)) :effect (powered ?i ?l))
  (:action h-light
    :precondition (or (certified) (forall (?i - stage) (exists (?l - line) (and (live ?i ?l) (powered ?i ?l)))))
    :effect (lit)))
"""
STAGES = 13  # 2^13 = 8192 DNF terms


def _macopp_problem() -> str:
    known = [f"(live s{i} l1) (live s{i} l2) (powered s{i} l1) (powered s{i} l2)" for i in range(3, STAGES + 1)]
    objects = " ".join(f"s{i}" for i in range(1, STAGES + 1))
    return (f"(define (problem circuit-m) (:domain circuit-robot)\n  (:objects {objects} - stage l1 l2 - line)\n"
            f"  (:init (live s1 l1) (live s2 l2) {' '.join(known)})\n"
            f"  (:human-init (oneof (live s1 l1) (live s1 l2)) (oneof (live s2 l1) (live s2 l2)) {' '.join(known)})\n"
            "  (:goal (lit)))\n")


def _whens(tree) -> list:
    if isinstance(tree, When):
        return [tree] + _whens(tree.effect)
    if isinstance(tree, (All, OneOf)):
        return [w for p in tree.parts for w in _whens(p)]
    return []


def test_belief_variant_with_a_formula_condition_updates_as_the_validator_says(write):
    problem = write("problem.pddl", _macopp_problem())
    write("robot-domain.pddl", ROBOT)
    write("human-domain.pddl", HUMAN)
    model = load_macopp(problem)
    inst = ground_macopp(model)
    check = next(ra for ra in inst.robot if ra.name == "(r-check)")
    assert check.view == VARIANT and any(isinstance(w.cond, Formula) for w in _whens(check.variant_effect))
    assert isinstance(check.action.effects[0].cond, Formula)  # the real action's, too
    assert isinstance(inst.task.action_named("(h-light)").pre, Formula)
    validator, task = JointValidator(model), inst.task
    rng = random.Random(3)
    b0 = sorted(InitialBelief(inst.human_init).states())
    assert len(b0) == 4
    beliefs = [b0]
    for _ in range(30):  # beliefs after R powered some lines
        b = rng.choice(beliefs)
        moves = [r for r in inst.robot if r.name.startswith("(r-power") and all(r.action.applicable(s) for s in b)]
        if moves:
            ra = rng.choice(moves)
            beliefs.append(sorted({ra.action.apply(s) for s in b}))
    outcomes = set()
    for b in beliefs:
        true_next = check.action.apply(b[0])
        ours = {state_atoms(task, s) for s in update(inst, frozenset(b), check, true_next)}
        theirs = validator.update([state_atoms(task, s) for s in b], model.robot.action("r-check"), (),
                                  state_atoms(task, true_next))
        assert ours == set(theirs)
        outcomes.add(len(ours) > len(b))  # some states keep both values of (certified)
    assert outcomes == {True, False}


def test_solve_with_formula_conditions_and_a_formula_side_goal(write):
    # R's side goal is the big condition itself: the side-goal guidance weakens it for h_max
    big = "(forall (?i - stage) (exists (?l - line) (and (live ?i ?l) (powered ?i ?l))))"
    problem = write("problem.pddl", _macopp_problem().replace("(:goal (lit))", f"(:goal (lit)) (:robot-goal {big})"))
    write("robot-domain.pddl", ROBOT)
    write("human-domain.pddl", HUMAN)
    p = subprocess.run([sys.executable, "-m", "proassist", "solve", problem, "-m", "300", "--json"],
                       capture_output=True, text=True, cwd=REPO, timeout=600)
    out = json.loads(p.stdout)
    # without help H powers the four lines of s1, s2 and lights (5); the joint plan was
    # checked by the joint validator (lifted semantics), side goal included
    assert p.returncode == 0 and out["valid"] is True and out["unassisted_cost"] == 5
    assert out["human_cost"] < 5


# ------------------------------------------------------------------ what exists today
def test_bench_tasks_have_no_formulas_so_their_task_files_stay_version_1():
    from helpers import bench_instances, cff_files, grounded

    for folder in bench_instances()[::6]:
        _, ct, _ = grounded(*cff_files(folder))
        assert not has_formulas(ct.task), folder
        assert next(task_lines(ct.task)) == "proassist-task 1"
    for problem in sorted((REPO / "pddl").glob("*/*.pddl")):
        if "domain" in problem.name:
            continue
        inst = ground_macopp(load_macopp(str(problem)))
        assert not has_formulas(inst.task) and next(task_lines(inst.task)) == "proassist-task 1", problem
        robot = Task(inst.task.fluents, inst.task.atoms, [ra.action for ra in inst.robot],
                     inst.robot_goal or TRUE_DNF)
        variants = [ra.variant_pre for ra in inst.robot] + [w.cond for ra in inst.robot
                                                             for w in _whens(ra.variant_effect)]
        assert not has_formulas(robot) and not any(isinstance(c, Formula) for c in variants), problem

