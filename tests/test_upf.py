"""The proassist engine for unified-planning against independent facts: hand-computed
optima, and every plan run by UPF's own simulator from each initial state of the belief
(enumerated in upf_problems.py from the constraints, without proassist code)."""

from __future__ import annotations

import itertools
import random
import subprocess
import sys
import time
from fractions import Fraction

import pytest

pytest.importorskip("unified_planning", reason="unified-planning is not installed: pip install '.[upf]'")

import unified_planning as up  # noqa: E402
from conftest import REPO  # noqa: E402
from unified_planning.engines import PlanGenerationResultStatus as Status  # noqa: E402
from unified_planning.engines import ValidationResultStatus  # noqa: E402
from unified_planning.engines.results import FailedValidationReason  # noqa: E402
from unified_planning.exceptions import (  # noqa: E402
    UPNoSuitableEngineAvailableException,
    UPProblemDefinitionError,
    UPUsageError,
)
from unified_planning.model import ContingentProblem, SensingAction  # noqa: E402
from unified_planning.plans import ActionInstance, SequentialPlan  # noqa: E402
from unified_planning.shortcuts import (  # noqa: E402
    BoolType,
    Fluent,
    InstantaneousAction,
    IntType,
    Not,
    Object,
    OneshotPlanner,
    PlanValidator,
    UserType,
    get_environment,
)
from upf_problems import (  # noqa: E402
    bomb,
    conformant,
    initial_states,
    lamps,
    logistics,
    plan_cost,
    skeleton,
    world,
)

import proassist.upf  # noqa: E402
from proassist.planners import FAILED, LIMIT, SOLVED, UNSOLVABLE, PlanResult  # noqa: E402
from proassist.upf.convert import convert  # noqa: E402
from proassist.upf.engine import result_status  # noqa: E402

proassist.upf.register()
get_environment().credits_stream = None


def solve(pb, **params):
    with OneshotPlanner(name="proassist", params=params) as planner:
        return planner.solve(pb)


def validate(pb, actions):
    with PlanValidator(name="proassist") as v:
        return v.validate(pb, SequentialPlan(list(actions)))


# ------------------------------------------------------------------ solving
SOLVED_CASES = [
    (bomb(), 2, 3),  # dunk, flush, dunk: two dunks, and the toilet clogs after the first
    (bomb(3, "or", clogged_unknown=True), 14, 6),  # 7 arming patterns x clogged or not: flush before each dunk
    (logistics(), 2, 6),  # drive to l2, load, drive to l3, load, drive to l1, unload
    (lamps(), 4, 3),  # copy l1, copy l2 (only copy makes seen true), finish
    (lamps(all_off=True), 4, 2),  # all off, finish (finish alone fails where a lamp is on)
    (world(bomb(), initial_states(bomb())[0]), 1, 1),  # classical: p2 is armed, dunk it
]


def test_every_declared_feature_is_exercised():
    costs = bomb(defuse=True, metric={"dunk": 1, "flush": Fraction(1, 2), "defuse": 5})
    used = set().union(*(pb.kind.features for pb in [c[0] for c in SOLVED_CASES] + [costs, bomb(metric="length")]))
    used |= _hidden_without_values().kind.features
    declared = proassist.upf.engine.ProassistEngine.supported_kind().features
    # UPF 1.3 never sets this one: its kind computation looks for fluent expressions in the
    # set of static fluents (lamps' copy reads the static 'on' and is counted as a fluent read)
    assert set(declared) - used == {"STATIC_FLUENTS_IN_BOOLEAN_ASSIGNMENTS"}


@pytest.mark.parametrize("pb, worlds, optimum", SOLVED_CASES)
def test_optimal_plans_reach_the_goal_in_every_initial_state(pb, worlds, optimum):
    res = solve(pb)
    assert res.status == Status.SOLVED_OPTIMALLY and res.engine_name == "proassist"
    assert len(initial_states(pb)) == worlds == int(res.metrics["belief_size"])
    assert len(res.plan.actions) == optimum
    assert conformant(pb, res.plan.actions)
    assert all(isinstance(ai, ActionInstance) and ai.action in pb.actions for ai in res.plan.actions)


def test_action_costs_are_minimised_not_the_length():
    # dunk 1, flush 1/2, defuse 5: dunk+flush+dunk costs 2.5 in three steps; the two-step
    # plans cost 6 (dunk+defuse) or 10 (defuse twice)
    pb = bomb(defuse=True, metric={"dunk": 1, "flush": Fraction(1, 2), "defuse": 5})
    res = solve(pb)
    assert res.status == Status.SOLVED_OPTIMALLY
    assert plan_cost(pb, res.plan.actions) == Fraction(5, 2) and len(res.plan.actions) == 3
    assert float(res.metrics["cost"]) == 2.5
    assert conformant(pb, res.plan.actions)
    # with the plan length as the metric, two steps suffice
    short = solve(bomb(defuse=True, metric="length"))
    assert short.status == Status.SOLVED_OPTIMALLY and len(short.plan.actions) == 2


def test_satisficing_mode_gives_a_conformant_plan():
    pb = logistics()
    res = solve(pb, mode="satisficing")
    assert res.status == Status.SOLVED_SATISFICING
    assert conformant(pb, res.plan.actions) and len(res.plan.actions) >= 6


def test_an_unsolvable_problem_is_proven_so():
    # without flush the toilet takes one package; the other may be the armed one
    res = solve(bomb(flush=False))
    assert res.status == Status.UNSOLVABLE_PROVEN and res.plan is None


def test_a_timeout_stops_the_search():
    # 40 packages, one of them armed, the toilet maybe clogged: an optimal plan of 80 steps
    # that A* takes far longer than a second to find, behind a grounding of milliseconds
    t0 = time.perf_counter()
    with OneshotPlanner(name="proassist") as planner:
        res = planner.solve(bomb(40, "oneof", clogged_unknown=True), timeout=1)
    assert res.status == Status.TIMEOUT and res.plan is None
    assert time.perf_counter() - t0 < 15


def test_unknown_parameters_and_modes_are_refused_with_a_message():
    with pytest.raises(UPUsageError, match="mode"):
        OneshotPlanner(name="proassist", params={"mode": "fast"})
    with pytest.raises(UPUsageError, match="'mode' only"):
        OneshotPlanner(name="proassist", params={"timeout": 3})


def test_planner_answers_map_to_upf_statuses():
    assert result_status(PlanResult(SOLVED, ("(a)",), 1.0), "optimal") == Status.SOLVED_OPTIMALLY
    assert result_status(PlanResult(SOLVED, ("(a)",), 1.0), "satisficing") == Status.SOLVED_SATISFICING
    assert result_status(PlanResult(UNSOLVABLE, message="exhausted"), "optimal") == Status.UNSOLVABLE_PROVEN
    assert result_status(PlanResult(LIMIT, message="time limit"), "optimal") == Status.TIMEOUT
    assert result_status(PlanResult(LIMIT, message="time limit (worker did not stop; restarted)"),
                         "optimal") == Status.TIMEOUT
    assert result_status(PlanResult(LIMIT, message="memory limit"), "optimal") == Status.MEMOUT
    assert result_status(PlanResult(LIMIT, message="beliefs limit"), "optimal") == Status.MEMOUT
    assert result_status(PlanResult(LIMIT, message="check limit"), "optimal") == Status.UNSOLVABLE_INCOMPLETELY
    assert result_status(PlanResult(FAILED, message="planner worker failed"), "optimal") == Status.INTERNAL_ERROR


# ----------------------------------------------------------------- refusals
def _with_sensing():
    pb = bomb()
    package = pb.user_type("Package")
    look = SensingAction("look", p=package)
    look.add_observed_fluent(pb.fluent("armed")(look.parameter("p")))
    pb.add_action(look)
    return pb


def _with_numbers():
    pb = bomb()
    count = Fluent("dunked", IntType(0, 10))
    pb.add_fluent(count, default_initial_value=0)
    pb.action("dunk").add_increase_effect(count, 1)
    return pb


def test_problems_outside_the_kind_are_refused_by_upfs_kind_check():
    pb = _with_numbers()
    assert not proassist.upf.engine.ProassistEngine.supports(pb.kind)
    assert proassist.upf.engine.ProassistEngine.supports(bomb().kind)
    with pytest.raises(UPNoSuitableEngineAvailableException) as exc:
        OneshotPlanner(problem_kind=pb.kind)
    row = next(line for line in str(exc.value).splitlines() if "proassist" in line)
    header = next(line for line in str(exc.value).splitlines() if "Engine" in line)
    cells = dict(zip([c.strip() for c in header.split("|")], [c.strip() for c in row.split("|")]))
    assert cells["INT_FLUENTS"] == "False" and cells["CONTINGENT"] == "True"


@pytest.mark.parametrize("make, reason", [
    (_with_numbers, "problem features outside proassist's kind: BOUNDED_TYPES, INCREASE_EFFECTS, INT_FLUENTS"),
    (_with_sensing, "sensing actions (look)"),
])
def test_the_named_engine_refuses_with_the_reason(make, reason):
    res = solve(make())
    assert res.status == Status.UNSUPPORTED_PROBLEM and res.plan is None
    assert reason in res.log_messages[0].message
    with OneshotPlanner(name="proassist") as planner:
        planner.error_on_failed_checks = True
        with pytest.raises(UPUsageError, match=reason.replace("(", r"\(").replace(")", r"\)")):
            planner.solve(make())
    with PlanValidator(name="proassist") as v:
        assert v.validate(make(), SequentialPlan([])).status == ValidationResultStatus.UNKNOWN


def test_fluents_without_initial_value_are_refused_unless_hidden():
    pb = bomb()
    pb.add_fluent(Fluent("lit", BoolType()))  # no default, no value, in no constraint
    res = solve(pb)
    assert res.status == Status.UNSUPPORTED_PROBLEM
    assert "lit has no initial value" in res.log_messages[0].message
    hidden = _hidden_without_values()  # hidden fluents need none: the constraint decides
    assert "UNDEFINED_INITIAL_SYMBOLIC" in hidden.kind.features
    res = solve(hidden)
    assert res.status == Status.SOLVED_OPTIMALLY and conformant(hidden, res.plan.actions)


def _hidden_without_values():
    """bomb() with no default for 'armed': only the oneof gives it values."""
    src = bomb()
    out = skeleton(src, ContingentProblem, "hidden")
    out.set_initial_value(src.fluent("clogged")(src.object("t1")), False)
    out.add_oneof_initial_constraint(src.oneof_constraints[0])
    return out


def test_contradictory_initial_constraints_are_a_definition_error():
    pb = bomb()  # exactly one package armed, and neither may be
    armed = pb.fluent("armed")
    for o in ("p1", "p2"):
        pb.add_or_initial_constraint([Not(armed(pb.object(o)))])
    assert initial_states(pb) == []
    with pytest.raises(UPProblemDefinitionError, match="initial belief is empty"):
        solve(pb)
    res = validate(pb, [])
    assert res.status == ValidationResultStatus.INVALID and "initial belief is empty" in res.log_messages[0].message


# -------------------------------------------------------------------- names
def test_names_pddl_cannot_hold_are_mapped_and_back():
    # the type 'Package' and the fluent 'package' meet when lower-cased; 'and' and 'object'
    # are PDDL words; 'drop-belief' beside 'drop' would be a belief variant; 'P 1' has a space
    pkg_t = UserType("Package")
    obj_t = UserType("object")
    package = Fluent("package", BoolType(), x=pkg_t)
    held = Fluent("Held", BoolType(), x=pkg_t, o=obj_t)
    drop = InstantaneousAction("drop", x=pkg_t, o=obj_t)
    x, o = drop.parameters
    drop.add_precondition(package(x))
    drop.add_effect(held(x, o), True)
    drop2 = InstantaneousAction("drop-belief", x=pkg_t)
    drop2.add_effect(package(drop2.parameter("x")), True)
    act_and = InstantaneousAction("and", x=pkg_t)
    act_and.add_effect(package(act_and.parameter("x")), True)
    pb = ContingentProblem("Odd Names!")
    pb.add_fluent(package, default_initial_value=False)
    pb.add_fluent(held, default_initial_value=False)
    pb.add_actions([drop, drop2, act_and])
    p1, p_1, box = Object("P 1", pkg_t), Object("p_1", pkg_t), Object("Box", obj_t)
    pb.add_objects([p1, p_1, box])
    pb.add_oneof_initial_constraint([package(p1), package(p_1)])
    pb.add_goal(held(p1, box))
    pb.add_goal(held(p_1, box))
    conv = convert(pb)
    pddl = [n for _, n in conv.names.items()]
    assert len(set(pddl)) == len(pddl)  # one PDDL name each
    assert not set(pddl) & {"and", "object", "drop-belief"}
    assert conv.model.domain.belief_variants == {}
    res = solve(pb)
    # both packages must be made 'package' (which one is, is unknown) and then dropped
    assert res.status == Status.SOLVED_OPTIMALLY and len(res.plan.actions) == 4
    assert conformant(pb, res.plan.actions)
    assert {ai.actual_parameters[0].object() for ai in res.plan.actions if ai.action is drop} == {p1, p_1}
    bad = validate(pb, [ActionInstance(drop, (p1, box))])  # messages speak UPF's names
    assert bad.status == ValidationResultStatus.INVALID
    assert "(drop P 1 Box) is not applicable" in bad.log_messages[0].message


# --------------------------------------------------------------- validation
def test_the_validator_accepts_the_plan_and_rejects_broken_ones():
    pb = bomb(defuse=True, metric={"dunk": 1, "flush": 1, "defuse": 5})
    plan = solve(pb).plan.actions
    ok = validate(pb, plan)
    assert ok.status == ValidationResultStatus.VALID
    assert list(ok.metric_evaluations.values()) == [plan_cost(pb, plan)] == [3]
    short = validate(pb, plan[:-1])  # one package may still be armed
    assert short.status == ValidationResultStatus.INVALID
    assert short.reason == FailedValidationReason.UNSATISFIED_GOALS
    assert not conformant(pb, plan[:-1])
    no_flush = [plan[0], plan[2]]  # the second dunk finds the toilet clogged
    bad = validate(pb, no_flush)
    assert bad.reason == FailedValidationReason.INAPPLICABLE_ACTION and bad.inapplicable_action is no_flush[1]
    second = no_flush[1].actual_parameters[0].object().name
    assert f"step 2 (dunk {second} t1) is not applicable" in bad.log_messages[0].message
    assert not conformant(pb, no_flush)


def test_the_validator_agrees_with_upfs_simulator_on_random_plans():
    pb = bomb(3, "or", clogged_unknown=True, defuse=True)
    objs = {t: [o for o in pb.all_objects if o.type.name == t] for t in ("Package", "Toilet")}
    ground = [ActionInstance(a, combo) for a in pb.actions
              for combo in itertools.product(*(objs[p.type.name] for p in a.parameters))]
    rng = random.Random(7)
    verdicts = []
    for _ in range(60):
        plan = [rng.choice(ground) for _ in range(rng.randint(0, 6))]
        got = validate(pb, plan).status == ValidationResultStatus.VALID
        assert got == conformant(pb, plan), plan
        verdicts.append(got)
    assert True in verdicts and False in verdicts  # both answers were exercised


def test_beliefs_past_the_listing_cap(monkeypatch):
    big, small = bomb(3, "or", clogged_unknown=True), bomb(2, "oneof", clogged_unknown=True)
    plans = {pb.name: solve(pb).plan.actions for pb in (big, small)}
    monkeypatch.setattr(proassist.upf.engine, "MAX_BELIEF", 3)
    # 'or' over three packages: one component of 7 states, over the cap
    res = solve(big)
    assert res.status == Status.MEMOUT and "over 3 states" in res.log_messages[0].message
    assert validate(big, plans[big.name]).status == ValidationResultStatus.UNKNOWN
    # two components of 2 states each: the product (4) is over the cap, the factored check is not
    res = solve(small)
    assert res.status == Status.SOLVED_OPTIMALLY and conformant(small, res.plan.actions)
    ok = validate(small, plans[small.name])
    assert ok.status == ValidationResultStatus.VALID and "factored check" in ok.log_messages[0].message


def test_a_plan_with_another_problems_action_is_invalid():
    pb, other = bomb(), bomb()
    stranger = ActionInstance(other.action("flush"), (other.object("t1"),))
    res = validate(pb, [stranger])
    assert res.status == ValidationResultStatus.INVALID and res.inapplicable_action is stranger


# ------------------------------------------------------------- registration
def test_register_is_idempotent_and_an_ini_file_registers_too(tmp_path):
    before = list(get_environment().factory.engines)
    assert proassist.upf.register() == "proassist"
    assert get_environment().factory.engines == before
    ini = tmp_path / "up.ini"
    ini.write_text("[engine proassist]\nmodule_name: proassist.upf.engine\nclass_name: ProassistEngine\n")
    env = up.environment.Environment()
    env.factory.configure_from_file(str(ini))
    assert "proassist" in env.factory.engines


def test_nothing_else_in_proassist_imports_unified_planning():
    code = ("import importlib, pkgutil, sys, proassist\n"
            "names = [m.name for m in pkgutil.walk_packages(proassist.__path__, 'proassist.')\n"
            "         if not m.name.startswith('proassist.upf') and not m.name.endswith('__main__')]\n"
            "for name in names:\n"
            "    importlib.import_module(name)\n"
            "print(len(names) > 50, 'unified_planning' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=REPO, check=True)
    assert out.stdout.split() == ["True", "False"]  # every other module imported, UPF not
