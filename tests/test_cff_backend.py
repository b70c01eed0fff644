"""The Conformant-FF backend (planners/cff.py) against fake binaries: every kind
of answer, timeouts (and nothing left running), crashes, parallel runs, what it
writes, and how the binary is found."""

from __future__ import annotations

import os
import random
import time

import pytest
from cff_dialect import atoms_of, dialect_violations, read_back
from cff_fakes import fake_binary, plan_output, printing, running_with_tag, tag_children
from conftest import BENCH, REPO, needs_shared

from proassist.belief.initial import InitialBelief
from proassist.belief.update import replay
from proassist.ground.conformant import ground_conformant
from proassist.ground.macopp import ground_macopp
from proassist.pddl.errors import InputError
from proassist.pddl.loader import load_conformant, load_macopp
from proassist.planners import FAILED, LIMIT, SOLVED, UNSOLVABLE, Limits, make_planner
from proassist.planners.cff.planner import CffNotFound, cff_binary
from proassist.planners.interface import relevant_mask
from proassist.runs.solve import human_model
from proassist.validate.conformant import validate_conformant

pytestmark = needs_shared  # every test plans on bomb_b5-t1 of the bench
# bomb_b5-t1: five packages, one toilet that clogs; dunk each, flushing in between.
GOOD = []
for i in range(1, 6):
    GOOD += ([] if i == 1 else ["FLUSH TOILET1"]) + [f"DUNK BOMB{i} TOILET1"]
GOOD_GROUND = [f"({step.lower()})" for step in GOOD]


@pytest.fixture(scope="module")
def bomb():
    folder = BENCH / "bt" / "bomb_b5-t1"
    model = load_conformant(str(folder / "domain.pddl"), str(folder / "problem.pddl"))
    ct = ground_conformant(model)
    return model, ct.task, InitialBelief(ct.init).states()


def planner(bomb, binary, time_s=20.0, **options):
    model, task, _ = bomb
    return make_planner("cff", task, Limits(time_s=time_s), model=model, binary=binary, **options)


# ------------------------------------------------------------------ answers
def test_a_plan_is_mapped_to_ground_names_validated_and_cached(bomb, tmp_path):
    model, task, b0 = bomb
    with planner(bomb, printing(tmp_path, plan_output(GOOD))) as p:
        r = p.solve(b0)
        assert r.status == SOLVED and r.cost == 9 and len(r.plan) == 9
        assert r.plan[:3] == ("(dunk bomb1 toilet1)", "(flush toilet1)", "(dunk bomb2 toilet1)")
        assert validate_conformant(model.domain, model.problem, list(r.plan)).valid  # the independent check
        assert p.solve(b0) is r and p.runs == 1 and p.cache_hits == 1


def test_an_invalid_plan_is_reported_counted_and_never_cached(bomb, tmp_path):
    _, _, b0 = bomb
    with planner(bomb, printing(tmp_path, plan_output(GOOD[:-1]))) as p:  # bomb5 never dunked
        r = p.solve(b0)
        assert r.status == FAILED and "invalid plan from Conformant-FF" in r.message
        assert "goal" in r.message and r.stats["invalid_plan"] == 1 and p.invalid_plans == 1
        assert p.solve(b0).status == FAILED and p.runs == 2 and p.invalid_plans == 2
    with planner(bomb, printing(tmp_path, plan_output(["DUNK BOMB1 TOILET1", "DUNK BOMB2 TOILET1"]))) as p:
        r = p.solve(b0)  # the toilet is clogged after the first dunk
        assert r.status == FAILED and "step 2: (dunk bomb2 toilet1) is not applicable" in r.message


def test_a_plan_with_an_unknown_action_fails(bomb, tmp_path):
    _, _, b0 = bomb
    with planner(bomb, printing(tmp_path, plan_output(["DUNK BOMB1 TOILET1", "DEFUSE BOMB2"]))) as p:
        r = p.solve(b0)
        assert r.status == FAILED and "DEFUSE BOMB2" in r.message and p.invalid_plans == 0


def test_proven_unsolvable_is_cached(bomb, tmp_path):
    _, _, b0 = bomb
    out = "\nbest first search space empty! problem proven unsolvable.\n\nstatistics: 0.00 s\n"
    with planner(bomb, printing(tmp_path, out)) as p:
        assert p.solve(b0).status == UNSOLVABLE
        assert p.solve(b0).status == UNSOLVABLE and p.runs == 1


def test_goal_simplified(bomb, tmp_path):
    model, task, b0 = bomb
    done = frozenset(_run(task, s, GOOD_GROUND) for s in b0)  # every bomb defused
    true = printing(tmp_path, "\nff: goal can be simplified to TRUE. The empty plan solves it\n", code=1)
    with planner(bomb, true) as p:
        r = p.solve(done)
        assert r.status == SOLVED and r.plan == () and r.cost == 0
        r = p.solve(b0)  # not true there: the empty plan is checked like any other
        assert r.status == FAILED and "invalid plan" in r.message
    false = printing(tmp_path, "\nff: goal can be simplified to FALSE. No plan will solve it\n", code=1, name="f")
    with planner(bomb, false) as p:
        assert p.solve(b0).status == UNSOLVABLE


def _run(task, s, plan):
    for name in plan:
        s = task.action_named(name).apply(s)
    return s


def test_a_syntax_error_is_a_failure_with_the_message(bomb, tmp_path):
    _, _, b0 = bomb
    binary = printing(tmp_path, "ff: parsing domain file\n", "syntax error in line 3, 'ONEOF':\nbad init\n", code=1)
    with planner(bomb, binary) as p:
        r = p.solve(b0)
        assert r.status == FAILED and "syntax error in line 3" in r.message
        p.solve(b0)
        assert p.runs == 2  # failures are not cached: a flaky binary may do better next time


@pytest.mark.parametrize("stdout,code,words", [
    ("", 0, "printed nothing"),
    ("%%% garbage %%%\n", 0, "unrecognised output"),
    ("ff: found legal plan as follows\n\nstep    0: DUNK BOMB1 TOILET1\n", 0, "ends inside the plan"),
    ("", 3, "exit status 3"),
])
def test_garbage_and_empty_outputs_fail(bomb, tmp_path, stdout, code, words):
    _, _, b0 = bomb
    with planner(bomb, printing(tmp_path, stdout, code=code)) as p:
        r = p.solve(b0)
        assert r.status == FAILED and words in r.message


def test_a_crash_fails(bomb, tmp_path):
    _, _, b0 = bomb
    with planner(bomb, fake_binary(tmp_path, "kill -SEGV $$\n")) as p:
        r = p.solve(b0)
        assert r.status == FAILED and "signal 11" in r.message


def test_a_binary_the_system_cannot_run_fails(bomb, tmp_path):
    _, _, b0 = bomb
    path = tmp_path / "not-a-program"
    path.write_bytes(b"\x00\x01 not an executable format")
    path.chmod(0o755)
    with planner(bomb, str(path)) as p:
        r = p.solve(b0)
        assert r.status == FAILED and "cannot run Conformant-FF" in r.message


def test_a_timeout_is_a_limit_and_kills_the_whole_group(bomb, tmp_path, monkeypatch):
    _, _, b0 = bomb
    tag = tag_children(monkeypatch)
    binary = fake_binary(tmp_path, "sleep 60 &\nsleep 60\n")  # a child of its own, too
    with planner(bomb, binary, time_s=0.5) as p:
        t0 = time.monotonic()
        r = p.solve(b0)
        assert r.status == LIMIT and "time limit" in r.message
        assert time.monotonic() - t0 < 10  # a bound against hanging, not a speed target
        assert running_with_tag(tag) == []
        p.solve(b0)
        assert p.runs == 1  # a limit is an answer (cached), like the other planners' limits


# ------------------------------------------------------------------ what it writes
def test_it_runs_binary_dash_o_domain_dash_f_problem_in_the_dialect(tmp_path):
    """Queries from H's beliefs in the toy MA-COPP instance and from non-product
    beliefs (world atoms): the files handed over keep to the dialect and read back
    as the queried belief (projected on what H's task reads)."""
    capture = tmp_path / "capture"
    capture.mkdir()
    binary = fake_binary(tmp_path, f"""
[ "$#" = 4 ] && [ "$1" = -o ] && [ "$3" = -f ] && [ -f "$2" ] && [ -f "$4" ] || {{ echo "bad args $*" >&2; exit 9; }}
n=$(ls "{capture}" | wc -l)
mkdir "{capture}/$n" && cp "$2" "{capture}/$n/d" && cp "$4" "{capture}/$n/p" && echo "$2" > "{capture}/$n/where"
echo; echo "best first search space empty! problem proven unsolvable."; echo; echo "statistics: 0 s"
""")
    m = load_macopp(str(REPO / "tests" / "data" / "toy" / "p.pddl"))
    inst = ground_macopp(m)
    b0 = InitialBelief(inst.human_init).states()
    beliefs = [b0] + [replay(inst, b0, plan)[-1].belief for plan in (["(tidy hall)"], ["(move hall b)"])]
    sent = _capture(make_planner("cff", inst.task, Limits(time_s=20), model=human_model(m), binary=binary),
                    beliefs, capture)
    bw = BENCH / "blocksworld" / "ipc06-blocksnormal_p02"
    model = load_conformant(str(bw / "domain.pddl"), str(bw / "problem.pddl"))
    ct = ground_conformant(model)
    states = sorted(InitialBelief(ct.init).states())
    subsets = [frozenset(random.Random(k).sample(states, k)) for k in (3, 7)]
    sent += _capture(make_planner("cff", ct.task, Limits(time_s=20), model=model, binary=binary), subsets, capture)
    assert any("pa-world" in p for _, _, p, _ in sent)  # the world-atom encoding was exercised
    assert "(:domain toy-h)" in sent[0][2]  # H's domain's name, not the robot's that p.pddl names
    for task, belief, problem_text, domain_text in sent:
        assert dialect_violations(domain_text, problem_text) == []
        _, task2, ib2 = read_back(domain_text, problem_text)
        mask = relevant_mask(task)
        want = {atoms_of(task, s & mask) for s in belief}
        assert {atoms_of(task2, s) for s in ib2.states()} == want


def _capture(p, beliefs, capture) -> list:
    out = []
    with p:
        before = len(list(capture.iterdir()))
        beliefs = list(dict.fromkeys(p.project(b) for b in beliefs))  # one run each
        for b in beliefs:
            assert p.solve(b).status == UNSOLVABLE
        for k, b in zip(range(before, before + len(beliefs)), beliefs):
            d = capture / str(k)
            assert not os.path.exists((d / "where").read_text().strip())  # private folder removed
            out.append((p.task, b, (d / "p").read_text(), (d / "d").read_text()))
    return out


# ------------------------------------------------------------------ parallel runs
def test_solve_many_runs_at_most_workers_processes_at_once(bomb, tmp_path):
    _, _, b0 = bomb
    states = sorted(b0)
    beliefs = [frozenset(states[:k]) for k in (4, 8, 16)]
    runs = tmp_path / "runs"
    runs.mkdir()
    binary = fake_binary(tmp_path, f"""
touch "{runs}/now.$$"; sleep 0.6; ls "{runs}" | grep -c '^now' >> "{tmp_path}/counts"; rm "{runs}/now.$$"
echo; echo "best first search space empty! problem proven unsolvable."; echo; echo "statistics:"
""")
    for workers in (2, 1):
        (tmp_path / "counts").write_text("")
        with planner(bomb, binary, workers=workers) as p:
            rs = p.solve_many(beliefs + [beliefs[0]])
            assert [r.status for r in rs] == [UNSOLVABLE] * 4 and rs[3] is rs[0]
            assert p.runs == 3 and p.queries == 4 and p.cache_hits == 1
        assert max(int(x) for x in (tmp_path / "counts").read_text().split()) == workers


# ------------------------------------------------------------------ finding the binary
def test_binary_resolution(bomb, tmp_path, monkeypatch):
    monkeypatch.delenv("PROASSIST_CFF", raising=False)
    with pytest.raises(CffNotFound, match="--cff PATH or set PROASSIST_CFF"):
        cff_binary(None)
    with pytest.raises(CffNotFound, match="no such file"):
        cff_binary(str(tmp_path / "missing"))
    with pytest.raises(CffNotFound, match="not an executable"):
        cff_binary(str(tmp_path))
    plain = tmp_path / "plain"
    plain.write_text("echo\n")
    with pytest.raises(CffNotFound, match="not an executable"):
        cff_binary(str(plain))
    assert issubclass(CffNotFound, InputError)  # exit 2 on the command line
    good = fake_binary(tmp_path, "exit 0\n", name="my-cff")
    monkeypatch.setenv("PROASSIST_CFF", good)
    assert cff_binary(None) == good
    monkeypatch.setenv("PATH", str(tmp_path), prepend=":")
    assert cff_binary("my-cff") == good
    model, task, _ = bomb
    with pytest.raises(ValueError, match="model"):
        make_planner("cff", task, binary=good)
