"""The four faults a real Conformant-FF binary showed (issue 20), each reproduced
through the fake-binary harness (cff_fakes.py: ``strict_cff`` refuses what the real
binary refused, in front of proassist's compatible mode)."""

from __future__ import annotations

import json
import os
import random
import re
import subprocess

import pytest
from cff_fakes import capturing, compat_wrapper, fake_binary, init_entries, plan_output, printing, strict_cff
from click.testing import CliRunner
from conftest import BENCH, REPO, needs_shared

from proassist.belief.encode import write_conformant
from proassist.belief.initial import InitialBelief
from proassist.belief.update import replay
from proassist.cli import exits, main
from proassist.ground.conformant import ground_conformant
from proassist.ground.macopp import ground_macopp
from proassist.pddl import parse_domain, parse_problem
from proassist.pddl.loader import ConformantModel, load_conformant, load_macopp
from proassist.planners import EXCEEDS_PLANNER, FAILED, SOLVED, Limits, make_planner
from proassist.planners.base import INF
from proassist.planners.cff.dialect import QueryWriter, init_order
from proassist.planners.cff.recipe import LIMITS_SUFFIX, RELEASE_LIMITS
from proassist.runs.solve import human_model
from proassist.validate.joint import JointValidator

USAR = REPO / "pddl" / "usar"
P05 = str(USAR / "p05.pddl")  # H's goal (exists (?m - medkit) (holding ?m)), two medkits
STUDY2 = str(USAR / "study2-obfuscate.pddl")
TOY = str(REPO / "tests" / "data" / "toy" / "p.pddl")


def run(*args):
    return CliRunner().invoke(main, [str(a) for a in args], catch_exceptions=False)


def usar(path=P05):
    m = load_macopp(path)
    inst = ground_macopp(m)
    return m, inst, InitialBelief(inst.human_init).states()


# ------------------------------------------------------------ 1. disjunctive goals
def test_the_harness_refuses_a_disjunctive_goal_like_the_binary(tmp_path):
    """What proassist sent before: p05's goal as it stands, which the binary refuses."""
    m, inst, b0 = usar()
    dom, prob = write_conformant(m.human, m.problem, inst.task, b0)
    (tmp_path / "d.pddl").write_text(dom)
    (tmp_path / "p.pddl").write_text(prob)
    res = subprocess.run([strict_cff(tmp_path), "-o", tmp_path / "d.pddl", "-f", tmp_path / "p.pddl"],
                         capture_output=True, text=True, timeout=60)
    assert res.returncode == 1 and "can't handle disjunctive goals" in res.stdout


def test_a_disjunctive_goal_is_compiled_and_the_goal_action_cut_from_the_plan(tmp_path):
    m, inst, b0 = usar()
    with make_planner("cff", inst.task, Limits(time_s=60), model=human_model(m), binary=strict_cff(tmp_path)) as p, \
            make_planner("native", inst.task) as native:
        r = p.solve(b0)
        optimum = native.solve(b0).cost
    assert r.status == SOLVED, r.message
    assert r.plan and not any("pa-" in a for a in r.plan)
    assert r.cost == len(r.plan)  # unit costs: the goal action's step is not H's
    verdict = JointValidator(m).validate([], list(r.plan), INF, 15)  # the independent validator, on B0 (no bound)
    assert not [x for x in verdict.problems if x.startswith(("(2)", "(3)"))], verdict.problems  # (1): R's goal
    assert verdict.human_cost == r.cost >= optimum


def test_solve_p05_with_the_cff_backend(tmp_path):
    """The run that exited 3 ("can't handle disjunctive goals" on H's unassisted problem)."""
    r = run("solve", P05, "--planner", "cff", "--cff", strict_cff(tmp_path), "--iterations", "3", "--json")
    assert r.exit_code in (exits.OK, exits.NO_ASSISTANCE), r.output
    rec = json.loads(r.stdout)
    assert rec["unassisted_cost"] is not None and not any("pa-" in a for a in rec["human_plan"])
    assert rec["stats"]["planner_limits"] == 0 and rec["stats"]["planner_invalid_plans"] == 0


def test_the_goal_action_is_applied_once_and_its_names_are_fresh():
    m, inst, _ = usar()
    w = QueryWriter(human_model(m), inst.task)
    text = w.domain()
    assert "(:action pa-reach-goal" in text and "(not (pa-goal-done))" in text
    assert re.search(r"\(:constants hall - place m1 - medkit m2 - medkit\)", text)
    assert w.plan(("(walk-in a)", "(pa-reach-goal)", "(walk-out a)")) == ("(walk-in a)",)
    assert w.plan(("(walk-in a)",)) == ("(walk-in a)",)
    human = parse_domain(open(USAR / "human-domain.pddl").read().replace("(:action take", "(:action PA-Reach-Goal"),
                         "h.pddl")
    assert QueryWriter(ConformantModel(human, m.problem), inst.task).goal.action == "pa-reach-goal-2"
    m1, inst1, _ = usar(str(USAR / "p01.pddl"))
    assert QueryWriter(human_model(m1), inst1.task).goal is None  # one medkit: the goal is written as it is


# ------------------------------------------------------------ 2. the order of oneof members
@needs_shared
def test_a_problem_files_own_init_reaches_cff_as_written(tmp_path):
    """uts_l-05: the oneof's members were sorted by name (n1 n10 n2 ...), which made
    the real binary's plan 45 steps instead of 29."""
    d = BENCH / "uts" / "uts_l-05"
    capture = tmp_path / "sent"
    binary = capturing(tmp_path, capture, then=compat_wrapper(tmp_path))
    r = run("conformant", d / "domain.pddl", d / "problem.pddl", "--planner", "cff", "--cff", binary, "--json")
    rec = json.loads(r.stdout)
    assert r.exit_code == 0 and rec["status"] == SOLVED and rec["valid"] is True
    sent = (capture / "0" / "p").read_text()
    assert init_entries(sent) == init_entries((d / "problem.pddl").read_text())  # the same entries, in order
    assert "(oneof (at n1) (at n2) (at n3) (at n4) (at n5) (at n6) (at n7) (at n8) (at n9) (at n10))" in sent


def _reordered_p05(tmp_path):
    """p05 with each oneof of :human-init written in reverse name order."""
    text = open(P05).read()
    for item in ("m1", "m2", "ext"):
        rooms = " ".join(f"(at {item} {r})" for r in "abcde")
        text = text.replace(f"(oneof {rooms})", "(oneof " + " ".join(f"(at {item} {r})" for r in "edcba") + ")")
    for name in ("robot-domain.pddl", "human-domain.pddl"):
        (tmp_path / name).write_text((USAR / name).read_text())
    path = tmp_path / "p05-reversed.pddl"
    path.write_text(text)
    return str(path)


def test_beliefs_the_search_builds_follow_the_users_order(tmp_path):
    m, inst, b0 = usar(_reordered_p05(tmp_path))
    order = init_order(m.problem.human_init)
    beliefs = [b0] + [replay(inst, b0, plan)[-1].belief for plan in
                      (["(enter-with-wagon b)"], ["(enter-with-wagon b)", "(pick ext b)"])]
    capture = tmp_path / "sent"
    with make_planner("cff", inst.task, Limits(time_s=20), model=human_model(m),
                      binary=capturing(tmp_path, capture)) as p:
        for b in beliefs:
            p.solve(b)
        again = QueryWriter(human_model(m), inst.task)
        assert again.texts(again.belief(b0)) == p.writer.texts(p.writer.belief(b0))  # stable
    sent = [(capture / str(k) / "p").read_text() for k in range(len(os.listdir(capture)))]
    for kit in ("m1", "m2"):  # (ext's position is nothing H's task reads: projected away)
        assert "(oneof " + " ".join(f"(at {kit} {r})" for r in "edcba") + ")" in sent[0]
    for text in sent:
        for line in re.findall(r"\(oneof .*\)", text):
            ranks = [order[a] for a in re.findall(r"\([^()]*\)", line[len("(oneof"):]) if a in order]
            assert ranks == sorted(ranks), line
        unknown = [order[a] for a in re.findall(r"\(unknown (\([^()]*\))\)", text) if a in order]
        assert unknown == sorted(unknown)


# ------------------------------------------------------------ 3. past Conformant-FF's limits
@needs_shared
def test_a_files_compact_init_is_passed_through(tmp_path):
    """ipc08-blocks-5: its B0 (1,674 states, no product) was re-encoded into 2.9 MB of
    world atoms, past the parse stack; the file's own init is what the binary reads."""
    d = BENCH / "blocksworld" / "ipc08-blocks-5"
    capture = tmp_path / "sent"
    strict = strict_cff(tmp_path, parse_stack=RELEASE_LIMITS["YYMAXDEPTH"], max_predicates=RELEASE_LIMITS["MAX_PREDICATES"])
    r = run("conformant", d / "domain.pddl", d / "problem.pddl", "--planner", "cff",
            "--cff", capturing(tmp_path, capture, then=strict), "--json")
    rec = json.loads(r.stdout)
    sent = (capture / "0" / "p").read_text()
    assert "pa-world" not in sent and init_entries(sent) == init_entries((d / "problem.pddl").read_text())
    native = json.loads(run("conformant", d / "domain.pddl", d / "problem.pddl", "--mode", "satisficing",
                            "--json").stdout)
    assert rec["status"] == native["status"]  # the compatible mode plans with the native planner


@needs_shared
def test_an_init_in_the_ipc_format_is_passed_through_too(tmp_path):
    d = BENCH / "blocksworld" / "ipc06-blocksnormal_p02"
    capture = tmp_path / "sent"
    r = run("conformant", d / "orig" / "domain.pddl", d / "orig" / "p02.pddl", "--planner", "cff",
            "--cff", capturing(tmp_path, capture, then=compat_wrapper(tmp_path)), "--json")
    assert r.exit_code == 0 and json.loads(r.stdout)["valid"] is True
    sent = (capture / "0" / "p").read_text()
    orig = init_entries((d / "orig" / "p02.pddl").read_text())
    assert "pa-world" not in sent and [e for e in init_entries(sent) if not e.startswith("(unknown")] == orig


@pytest.fixture(scope="module")
def blocks():
    if BENCH is None:
        pytest.skip(needs_shared.kwargs["reason"])
    d = BENCH / "blocksworld" / "ipc08-blocks-5"
    model = load_conformant(str(d / "domain.pddl"), str(d / "problem.pddl"))
    ct = ground_conformant(model)
    states = sorted(InitialBelief(ct.init).states())  # 1,674, no product: 63,650 :init entries as a listed belief
    return model, ct.task, frozenset(states), frozenset(random.Random(0).sample(states, 3))


def cff_planner(blocks, binary):
    model, task, _, _ = blocks
    return make_planner("cff", task, Limits(time_s=60), model=model, binary=binary)


def test_a_syntax_error_on_a_query_past_the_releases_limits_is_exceeds_planner(blocks, tmp_path):
    _, _, big, small = blocks
    binary = printing(tmp_path, "", "syntax error in line 9985, 'OR':\n", code=1)
    with cff_planner(blocks, binary) as p:
        r = p.solve(big)
        assert r.status == EXCEEDS_PLANNER and "YYMAXDEPTH 10,000" in r.message and "proassist cff build" in r.message
        p.solve(big)
        assert p.runs == 1  # an answer, cached: no run can do better
        assert p.solve(small).status == FAILED  # a syntax error on a small query is the binary's own failure


@pytest.mark.parametrize("said", ["too many predicates!", "increase MAX_PLAN_LENGTH! currently 500",
                                  "too many U edges! increase MAX_UEDGES (now 110)"])
def test_the_binarys_own_words_about_its_limits_are_exceeds_planner(blocks, tmp_path, said):
    _, _, _, small = blocks
    with cff_planner(blocks, printing(tmp_path, f"\n{said}\n\n", code=1)) as p:
        r = p.solve(small)
    assert r.status == EXCEEDS_PLANNER and said in r.message


def test_known_limits_refuse_a_query_before_running(blocks, tmp_path):
    _, _, big, small = blocks
    runs = tmp_path / "runs"
    binary = fake_binary(tmp_path, f'echo run >> "{runs}"\necho "{plan_output([])}"\n', name="ff")
    limits = dict(RELEASE_LIMITS, YYMAXDEPTH=500)
    (tmp_path / ("ff" + LIMITS_SUFFIX)).write_text(json.dumps({"limits": limits}))
    with cff_planner(blocks, binary) as p:
        r = p.solve(big)
        assert r.status == EXCEEDS_PLANNER and "parse stack YYMAXDEPTH 500" in r.message
        assert not runs.exists()
        p.solve(small)
        assert runs.read_text().count("run") == 1


@needs_shared
def test_exceeds_planner_on_the_command_line_is_exit_6_not_a_limit(tmp_path):
    binary = printing(tmp_path, "\ntoo many predicates!\n\n", code=1)
    d = BENCH / "bt" / "bomb_b5-t1"
    r = run("conformant", d / "domain.pddl", d / "problem.pddl", "--planner", "cff", "--cff", binary, "--json")
    assert r.exit_code == exits.EXCEEDS_PLANNER and json.loads(r.stdout)["status"] == "exceeds-planner"
    r = run("solve", TOY, "--planner", "cff", "--cff", binary)
    assert r.exit_code == exits.EXCEEDS_PLANNER and "exceeds Conformant-FF's fixed limits" in r.stderr
    slow = fake_binary(tmp_path, "sleep 30\n", name="slow")
    r = run("conformant", d / "domain.pddl", d / "problem.pddl", "--planner", "cff", "--cff", slow,
            "--time-limit", "0.5", "--json")
    assert r.exit_code == exits.LIMIT and json.loads(r.stdout)["status"] == "limit"  # a real limit stays 3


# ------------------------------------------------------------ 4. --dump-problems with world atoms
def test_every_dumped_problem_runs_with_the_domain_beside_it(tmp_path):
    dump = tmp_path / "dump"
    r = run("solve", STUDY2, "--iterations", "300", "--dump-problems", dump, "--json")  # 143 dumps, 44 with worlds
    assert r.exit_code in (exits.OK, exits.NO_ASSISTANCE), r.output
    domain_text = (dump / "domain.pddl").read_text()
    domain = parse_domain(domain_text, str(dump / "domain.pddl"))
    nodes = sorted(dump.glob("node-*.pddl"))
    worlds = [n for n in nodes if "pa-world" in n.read_text()]
    assert len(nodes) > 100 and worlds  # world atoms occur, late as well as early
    assert worlds[-1].name > nodes[len(nodes) // 2].name
    for n in nodes:  # each reads back with the domain beside it (undeclared predicates would not)
        parse_problem(n.read_text(), domain.vocab, str(n))
    strict = strict_cff(tmp_path)
    for n in worlds[-2:]:  # and runs, as Conformant-FF would be run on it
        res = subprocess.run([strict, "-o", dump / "domain.pddl", "-f", n], capture_output=True,
                             text=True, timeout=120)
        assert res.returncode == 0 and ("found legal plan" in res.stdout or "unsolvable" in res.stdout), res.stderr
    r = run("conformant", dump / "domain.pddl", worlds[-1], "--json")
    assert r.exit_code in (exits.OK, exits.UNSOLVABLE), r.output


def test_dumps_of_a_disjunctive_goal_are_in_the_dialect_cff_takes(tmp_path):
    dump = tmp_path / "dump"
    assert run("solve", P05, "--iterations", "20", "--dump-problems", dump).exit_code in (exits.OK, exits.NO_ASSISTANCE)
    node = sorted(dump.glob("node-*.pddl"))[0]
    res = subprocess.run([strict_cff(tmp_path), "-o", dump / "domain.pddl", "-f", node],
                         capture_output=True, text=True, timeout=120)
    assert res.returncode == 0 and "PA-REACH-GOAL" in res.stdout
