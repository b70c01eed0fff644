"""Model checks for the MA-COPP Driverlog (pddl/driverlog, docs/driverlog.md).

Every expected number is computed by hand from the problem files; the comments
show the computation. The assistive R plans are scripted model checks (does the
model let R help, and does H's belief move as the contract says), not solver output.
"""

from __future__ import annotations

import dataclasses
import functools
import re
import subprocess
import sys

import pytest
from conftest import DRIVERLOG, REPO, needs_shared

from proassist.belief.initial import InitialBelief
from proassist.belief.update import ReplayError, replay
from proassist.ground.macopp import FULL, TOKEN, ground_macopp
from proassist.ground.task import holds
from proassist.pddl.loader import load_macopp
from proassist.planners import Limits
from proassist.planners.reference.planner import ReferencePlanner
from proassist.validate.conformant import validate_conformant
from proassist.validate.lifted import LiftedModel

DL = REPO / "pddl" / "driverlog"
PROBLEMS = [f"p{i:02d}" for i in range(1, 11)]

# |B0| = product of the sizes of the oneofs in :human-init (all else is known).
B0_SIZE = {
    "p01": 2,  # package1 in {s1 s2}
    "p02": 4,  # package1, package3 in {s1 s2}: 2*2
    "p03": 4,  # package1, package2 in {s0 s2}: 2*2
    "p04": 6,  # package1 in {s0 s2}, package3 in {s0 s1 s2}: 2*3
    "p05": 12,  # package1, package3 in {s0 s2}, package4 in {s0 s1 s2}: 2*2*3
    "p06": 6,  # package2 in {s1 s3 s4}, package3 in {s0 s3}: 3*2
    "p07": 12,  # package1 in {s1 s2 s4}, package3, package5 in {s2 s4}: 3*2*2
    "p08": 12,  # package2 in {s2 s3 s4}, package3, package5 in {s3 s5}: 3*2*2
    "p09": 9,  # package1 in {s3 s5 s6}, package2 in {s4 s8 s9}: 3*3
    "p10": 12,  # package1 in {s4 s6 s9 s10}, package2 in {s1 s6 s8}: 4*3
}

# H's unassisted optimum (plan length; the triangle maps have every two of s0 s1 s2 linked).
UNASSISTED = {
    # H in truck1 at s0; package1 in {s1 s2} must reach s0; truck1 must end at s1.
    # A conformant load must happen at s1 and at s2, then an unload at s0, then
    # the drive to s1: drives s0-s1-s2-s0-s1 (4) + loads 2 + unload 1 = 7.
    "p01": 7,
    # H at s0; package1, package3 in {s1 s2} -> s0; package2 at s1 -> s2; truck1 ends at s2.
    # Visit s1 and s2 (either order), unload package1/3 at s0, end at s2: 4 drives.
    # Loads: package1 and package3 at s1 and at s2 (4), package2 once (1); unloads 3.
    # 4 + 5 + 3 = 12.
    "p02": 12,
    # H at s1; package1, package2 in {s0 s2} -> s1; truck1 ends at s1.
    # Drives s1-s0-s2-s1 (3) + loads 2*2 + unloads 2 = 9.
    "p03": 9,
}


@functools.lru_cache(maxsize=None)
def model(name: str):
    return load_macopp(str(DL / f"{name}.pddl"))


@functools.lru_cache(maxsize=None)
def instance(name: str):
    return ground_macopp(model(name))


@functools.lru_cache(maxsize=None)
def b0(name: str) -> frozenset:
    return InitialBelief(instance(name).human_init).states()


@functools.lru_cache(maxsize=None)
def planner(name: str) -> ReferencePlanner:
    return ReferencePlanner(instance(name).task, Limits(time_s=30))


def post(name: str) -> str:
    """H's post: the one location of the problem marked (in-view ?l)."""
    (loc,) = [a.args[0] for a in model(name).problem.init.facts if a.pred == "in-view"]
    return loc


def run_plan(name: str, state: int, plan) -> int:
    task = instance(name).task
    for step in plan:
        a = task.action_named(step)
        assert a.applicable(state), f"{step} is not applicable in the true state"
        state = a.apply(state)
    return state


def lifted_reaches_goal(name: str, robot_plan, human_plan) -> bool:
    """R's plan then H's plan from I, in the validator's lifted semantics (no bitsets)."""
    m = model(name)
    lm = LiftedModel(m.problem.vocab, {})
    s = frozenset((a.pred, a.args) for a in m.problem.init.facts)
    for domain, plan in ((m.robot, robot_plan), (m.human, human_plan)):
        for step in plan:
            action, args = lm.parse_step(domain, step)
            nxt = lm.apply(action, args, s)
            assert nxt is not None, f"{step} is not applicable"
            s = nxt[0]
    return lm.holds(m.problem.goal, s, {})


# ------------------------------------------------------------------ every problem
@needs_shared
def test_committed_problems_are_what_the_generator_writes(tmp_path):
    script = REPO / "scripts" / "gen_driverlog.py"
    done = subprocess.run([sys.executable, str(script), "--ipc", str(DRIVERLOG), "--out", str(tmp_path)],
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == [f"{n}.pddl" for n in PROBLEMS]
    for n in PROBLEMS:
        assert (tmp_path / f"{n}.pddl").read_text() == (DL / f"{n}.pddl").read_text(), n



@pytest.mark.parametrize("name", PROBLEMS)
def test_parses_grounds_and_h_belief_holds_the_truth(name):
    inst = instance(name)
    assert len(b0(name)) == B0_SIZE[name]
    assert inst.init_state in b0(name)  # H is uncertain, not wrong
    assert inst.robot and inst.task.actions


@pytest.mark.parametrize("name", PROBLEMS)
def test_h_perceives_r_fully_at_her_post_and_by_token_elsewhere(name):
    """The perception design (docs/driverlog.md), read off the ground actions' names."""
    here = post(name)
    inst = instance(name)
    for ra in inst.robot:
        kind, *args = ra.name.strip("()").split()
        if kind == "report-location":
            assert ra.view == FULL
            continue
        truck = args[0] if kind.startswith("drive") else args[1]
        assert truck == "truck2" and args[-1] == "driver2", ra.name  # R acts with its own truck only
        touches = here in (args[1:3] if kind.startswith("drive") else args[2:3])
        assert kind.endswith("-seen") == touches, ra.name
        if touches:
            assert ra.view == FULL, ra.name
        else:
            token = "(moving truck2)" if kind.startswith("drive") else "(cargo truck2)"
            assert (ra.view, ra.token) == (TOKEN, token), ra.name
    for a in inst.task.actions:  # H's actions are hers only
        assert re.search(r"\btruck1\b.*\bdriver1\)$", a.name) and "truck2" not in a.name, a.name


# ------------------------------------------------------------------- H alone
@pytest.mark.parametrize("name", sorted(UNASSISTED))
def test_unassisted_optimum_matches_hand_count(name):
    result = planner(name).solve(b0(name))
    assert result.solved and result.cost == UNASSISTED[name]
    m = model(name)
    alone = dataclasses.replace(m.problem, init=m.problem.human_init)
    verdict = validate_conformant(m.human, alone, list(result.plan))
    assert verdict.valid and verdict.cost == UNASSISTED[name], verdict.message


# ------------------------------------------------------- R's intended assistance
SEEN_S0_S2 = "(drive-truck-seen truck2 s0 s2 driver2)"

# (problem, R's plan, |B_k| after it, H's optimal cost from B_k), all by hand.
ASSISTANCE = [
    # Report: B = {package1 at s2} = {I}. H: drive s0-s2, load, drive s2-s0, unload, drive s0-s1 = 5.
    ("p01", ["(report-location package1 s2)"], 1, 5),
    # Deliver to H's post. H sees R leave s0 for s2; the cargo token then tells her that a package
    # was at s2 (nothing else could have been loaded there): package1 is in truck2. She sees R come
    # back and unload it at s0. B = {I}; H: drive s0-s1 = 1.
    ("p01", [SEEN_S0_S2, "(load-truck-unseen package1 truck2 s2 driver2)",
             "(drive-truck-seen truck2 s2 s0 driver2)", "(unload-truck-seen package1 truck2 s0 driver2)"], 1, 1),
    # One report: package3 still in {s1 s2}, 2 states. H's tour is as without help (s0-s1-s2-s0-s2) and
    # package3 still needs loads at s1 and s2: 4 drives + 4 loads + 3 unloads = 11.
    ("p02", ["(report-location package1 s2)"], 2, 11),
    # Two reports: B = {I}. H: drive s0-s1, load package2 and package3, drive s1-s2, unload package2,
    # load package1, drive s2-s0, unload package1 and package3, drive s0-s2: 4 drives + 3 + 3 = 10.
    ("p02", ["(report-location package1 s2)", "(report-location package3 s1)"], 1, 10),
    # R (at s1, unseen) loads package3, drives to s2, loads package1, drives into s0 and unloads both
    # there in H's view. Only two histories leave both in truck2 at s0 (package3 from s1 and package1
    # from s2, or package1 from s1 and package3 from s2); both end in the same state, so B = {I}.
    # H: drive s0-s1, load package2, drive s1-s2, unload package2 = 4.
    ("p02", ["(load-truck-unseen package3 truck2 s1 driver2)", "(drive-truck-unseen truck2 s1 s2 driver2)",
             "(load-truck-unseen package1 truck2 s2 driver2)", "(drive-truck-seen truck2 s2 s0 driver2)",
             "(unload-truck-seen package1 truck2 s0 driver2)", "(unload-truck-seen package3 truck2 s0 driver2)"],
     1, 4),
    # R does all three deliveries (two cargo tokens at s1, one at s2, unload both in view at s0, drive
    # back to s2, a last cargo token). Both packages shown at s0 must have been loaded by the three
    # earlier tokens, which rules out package1 and package3 both at s1 (the token at s2 would have to unload
    # one of them) or both at s2 (only one token there); in the two remaining cases truck2 holds only package2 when it
    # returns to s2, where nothing else is left, so the last token is its unload: B = {I}.
    # H: drive s0-s2 = 1.
    ("p02", ["(load-truck-unseen package2 truck2 s1 driver2)", "(load-truck-unseen package3 truck2 s1 driver2)",
             "(drive-truck-unseen truck2 s1 s2 driver2)", "(load-truck-unseen package1 truck2 s2 driver2)",
             "(drive-truck-seen truck2 s2 s0 driver2)", "(unload-truck-seen package1 truck2 s0 driver2)",
             "(unload-truck-seen package3 truck2 s0 driver2)", "(drive-truck-seen truck2 s0 s2 driver2)",
             "(unload-truck-unseen package2 truck2 s2 driver2)"], 1, 1),
    # One report: package2 still in {s0 s2}, B has 2 states. H: drive s1-s0, load package1 and
    # package2, drive s0-s2, load package2, drive s2-s1, unload both: 3 drives + 3 + 2 = 8.
    ("p03", ["(report-location package1 s0)"], 2, 8),
    # Two reports: B = {I}. H: drive s1-s0, load both, drive s0-s1, unload both = 6.
    ("p03", ["(report-location package1 s0)", "(report-location package2 s0)"], 1, 6),
    # R drives s2-s0 out of view (the only road from s2 that avoids s1), loads twice, drives into s1
    # and unloads both in view. Seeing package1 and then package2 come out of truck2 leaves one
    # state; H's goal (both at s1, truck1 at s1) then holds: H's cost is 0.
    ("p03", ["(drive-truck-unseen truck2 s2 s0 driver2)", "(load-truck-unseen package1 truck2 s0 driver2)",
             "(load-truck-unseen package2 truck2 s0 driver2)", "(drive-truck-seen truck2 s0 s1 driver2)",
             "(unload-truck-seen package1 truck2 s1 driver2)", "(unload-truck-seen package2 truck2 s1 driver2)"],
     1, 0),
]


@pytest.mark.parametrize("name, robot_plan, belief_size, cost", ASSISTANCE)
def test_intended_assistance_makes_h_cheaper(name, robot_plan, belief_size, cost):
    steps = replay(instance(name), b0(name), robot_plan)
    belief, true_state = steps[-1].belief, steps[-1].true_state
    assert len(belief) == belief_size
    result = planner(name).solve(belief)
    assert result.solved and result.cost == cost < UNASSISTED[name]
    # eq. 5: the plan H trusts also works in the true state
    assert holds(instance(name).task.goal, run_plan(name, true_state, result.plan))
    assert lifted_reaches_goal(name, robot_plan, result.plan)


# --------------------------------------------------------------- perception rules
def test_report_filters_h_belief_to_the_reported_fact():
    """A report is fully observable and its precondition is the fact (contract rule 4):
    B1 = {s in B0 | s |= (at package1 s2)}, 2 of p02's 4 states; a second report leaves 1."""
    inst, start = instance("p02"), b0("p02")
    fact = 1 << inst.task.index[("at", ("package1", "s2"))]
    steps = replay(inst, start, ["(report-location package1 s2)", "(report-location package3 s1)"])
    assert steps[0].belief == frozenset(s for s in start if s & fact)
    assert len(steps[0].belief) == 2
    assert steps[1].belief == frozenset({inst.init_state})  # reports change nothing in the world
    with pytest.raises(ReplayError):  # R cannot report what is false
        replay(inst, start, ["(report-location package1 s1)"])


def test_cargo_token_tells_h_a_package_was_where_r_was():
    """The contract's note on tokens: after seeing R drive s0-s2, the token of a load
    leaves H only the states in which a package was at s2 (p01: package1, now in truck2)."""
    inst = instance("p01")
    steps = replay(inst, b0("p01"), [SEEN_S0_S2, "(load-truck-unseen package1 truck2 s2 driver2)"])
    in_r_truck = 1 << inst.task.index[("in", ("package1", "truck2"))]
    assert [len(s.belief) for s in steps] == [2, 1]
    assert all(s & in_r_truck for s in steps[-1].belief)


def test_null_observation_instead_of_tokens_would_make_the_model_inconsistent(write):
    """Why unseen actions emit tokens: with ':observation none' H would keep believing
    package1 is at s1 or s2, and seeing R unload it at her post would empty her belief."""
    text = (DL / "robot-domain.pddl").read_text()
    text = text.replace(":observation (cargo ?truck)", ":observation none")
    write("robot-domain.pddl", text)
    write("human-domain.pddl", (DL / "human-domain.pddl").read_text())
    path = write("p01.pddl", (DL / "p01.pddl").read_text())
    inst = ground_macopp(load_macopp(path))
    plan = ASSISTANCE[1][1]
    with pytest.raises(ReplayError) as err:
        replay(inst, InitialBelief(inst.human_init).states(), plan)
    assert err.value.step == 4
