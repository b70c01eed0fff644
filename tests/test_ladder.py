"""The scaling ladders pddl/usar/ladder and pddl/driverlog/ladder (docs/search.md, "How the
cost grows"): the committed files are what the generators write from seed 0, the generators
are deterministic and do draw from their seed, every rung parses and grounds to the sizes its
name and the model give, a witness on each ladder's smallest rung assists (replayed and
validated), and the smallest rung solves to a validated plan. The larger rungs are left to
scripts/bench_scaling.py: their solves take minutes.
"""

from __future__ import annotations

import functools
import json
import re
import subprocess
import sys
from collections import deque

import pytest
from conftest import REPO

from proassist.belief.initial import InitialBelief
from proassist.ground.macopp import ground_macopp
from proassist.ground.task import holds
from proassist.pddl.loader import HUMAN_DOMAIN_FILE, ROBOT_DOMAIN_FILE, load_macopp
from proassist.runs.evaluate import run_evaluate

USAR = REPO / "pddl" / "usar"
DL = REPO / "pddl" / "driverlog"
DOMAINS = (ROBOT_DOMAIN_FILE, HUMAN_DOMAIN_FILE)
GENERATORS = {"usar": (USAR, "gen_usar.py"), "driverlog": (DL, "gen_driverlog.py")}


def rungs(folder) -> list:
    return sorted(p.stem for p in (folder / "ladder").glob("*.pddl") if p.name not in DOMAINS)


USAR_RUNGS, DL_RUNGS = rungs(USAR), rungs(DL)


@functools.lru_cache(maxsize=None)
def loaded(folder, name: str):
    model = load_macopp(str(folder / "ladder" / f"{name}.pddl"))
    return model, ground_macopp(model)


def objects(model, *types) -> list:
    return [o for o, t in model.problem.objects.items() if t in types]


def generate(which: str, out, *flags) -> dict:
    """Run a generator's --ladder into ``out``: file name -> bytes (links as their target)."""
    script = REPO / "scripts" / GENERATORS[which][1]
    argv = [str(out)] if which == "usar" else ["--out", str(out)]
    done = subprocess.run([sys.executable, str(script), "--ladder", *flags, *argv],
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    return {p.name: str(p.readlink()) if p.is_symlink() else p.read_bytes() for p in out.iterdir()}


def test_both_ladders_have_the_default_rungs():
    assert USAR_RUNGS == ["r08-m2", "r10-m2", "r12-m3", "r14-m3", "r16-m4"]
    assert DL_RUNGS == ["l12-p2", "l14-p2", "l16-p3", "l18-p3", "l20-p3"]


# ------------------------------------------------------------------ the generators
@pytest.mark.parametrize("which", GENERATORS)
def test_committed_ladder_is_the_generator_output_and_deterministic(tmp_path, which):
    folder = GENERATORS[which][0] / "ladder"
    first, again = generate(which, tmp_path / "a"), generate(which, tmp_path / "b", "--seed", "0")
    assert first == again
    committed = {p.name: str(p.readlink()) if p.is_symlink() else p.read_bytes() for p in folder.iterdir()}
    assert first == committed
    # the domains beside the rungs are links to the series' own, so solve finds them by default
    for name in DOMAINS:
        assert committed[name] == f"../{name}"
        assert (folder / name).read_bytes() == (folder.parent / name).read_bytes()


@pytest.mark.parametrize("which", GENERATORS)
def test_another_seed_draws_other_instances(tmp_path, which):
    zero, one = generate(which, tmp_path / "a"), generate(which, tmp_path / "b", "--seed", "1")
    assert zero.keys() == one.keys()
    assert all(zero[n] != one[n] for n in zero if n not in DOMAINS)


@pytest.mark.parametrize("which, rungs", [("usar", "5:2,6:1"), ("driverlog", "6:1,7:2")])
def test_rungs_flag_picks_the_sizes(tmp_path, which, rungs):
    names = set(generate(which, tmp_path, "--rungs", rungs)) - set(DOMAINS)
    expected = {"usar": {"r05-m2.pddl", "r06-m1.pddl"}, "driverlog": {"l6-p1.pddl", "l7-p2.pddl"}}
    assert names == expected[which]


@pytest.mark.parametrize("which", GENERATORS)
def test_bad_rungs_are_refused_with_usage(tmp_path, which):
    script = REPO / "scripts" / GENERATORS[which][1]
    done = subprocess.run([sys.executable, str(script), "--ladder", "--rungs", "8:x"],
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 2 and "Traceback" not in done.stderr and "8:x" in done.stderr


# ------------------------------------------------------------------ every rung: parse, ground, sizes
@pytest.mark.parametrize("name", USAR_RUNGS)
def test_usar_rung_grounds_to_its_size(name):
    model, inst = loaded(USAR, name)
    n, m = map(int, re.fullmatch(r"r(\d+)-m(\d)", name).groups())
    assert (len(objects(model, "room")), len(objects(model, "medkit")), objects(model, "item")) == (n, m, ["ext"])
    # as tests/test_usar_model.py: R per room enter, enter-with-wagon, exit, exit-with-wagon,
    # inspect, declare-empty and a pick and drop per item (m medkits and ext), plus
    # show-wagon; H per room walk-in, walk-out, search and a take per medkit
    assert len(inst.robot) == n * (6 + 2 * (m + 1)) + 1
    assert len(inst.task.actions) == n * (3 + m)
    # one oneof over all rooms per medkit; the extinguisher's room is known
    belief = InitialBelief(inst.human_init)
    assert belief.size == n ** m
    if belief.size <= 3000:  # listing 16^4 states would take longer than this file may
        states = belief.states()
        assert inst.init_state in states
        assert len(states) == n ** m  # listed, not only counted
    assert not holds(inst.task.goal, inst.init_state)


def _roads(model) -> set:
    return {a.args for a in model.problem.init.facts if a.pred == "link"}


@pytest.mark.parametrize("name", DL_RUNGS)
def test_driverlog_rung_grounds_to_its_size(name):
    model, inst = loaded(DL, name)
    n, p = map(int, re.fullmatch(r"l(\d+)-p(\d)", name).groups())
    locations = objects(model, "location")
    assert len(locations) == n and len(objects(model, "obj")) == p
    # the roads: two ways each, n - 1 (a tree) plus n // 2, and every location reachable
    roads = _roads(model)
    assert all((b, a) in roads for a, b in roads)
    assert len(roads) == 2 * (n - 1 + n // 2)
    seen, todo = {locations[0]}, deque([locations[0]])
    while todo:
        here = todo.popleft()
        for a, b in roads:
            if a == here and b not in seen:
                seen.add(b)
                todo.append(b)
    assert seen == set(locations)
    # three candidate locations per package, the true one among them
    belief = InitialBelief(inst.human_init)
    assert belief.size == 3 ** p
    assert inst.init_state in belief.states()
    assert inst.robot and inst.task.actions
    assert not holds(inst.task.goal, inst.init_state)


# ------------------------------------------------------------------ the smallest rungs: R can help
def _witness(name: str) -> list:
    text = (USAR / "ladder" / f"{name}.pddl").read_text()
    return re.findall(r"\([^()]*\)", re.search(r"^; witness[^:]*: (.*)$", text, re.MULTILINE).group(1))


def test_smallest_usar_rung_witness_assists():
    name = USAR_RUNGS[0]
    model, _ = loaded(USAR, name)
    n = len(objects(model, "room"))
    out = run_evaluate(str(USAR / "ladder" / f"{name}.pddl"), _witness(name))
    # unassisted, every medkit may lie in the last room: walk into, search and leave
    # every room but the last, then walk in and search it: 3n - 1
    assert out["unassisted_cost"] == 3 * n - 1
    # after the witness m1 is in the wagon H saw, standing in a room: walk in, take it
    assert out["human_cost"] == 2
    assert out["valid"], out["problems"]


def test_smallest_driverlog_rung_reports_assist():
    name = DL_RUNGS[0]
    model, _ = loaded(DL, name)
    true_at = {a.args[0]: a.args[1] for a in model.problem.init.facts if a.pred == "at"}
    reports = [f"(report-location {p} {true_at[p]})" for p in objects(model, "obj")]
    out = run_evaluate(str(DL / "ladder" / f"{name}.pddl"), reports)
    assert out["unassisted_cost"] is not None
    # told where every package is, H no longer visits the other candidates
    assert out["human_cost"] < out["unassisted_cost"]
    assert out["valid"], out["problems"]


def test_smallest_rung_solves_to_a_validated_plan():
    # few iterations keep this fast; the benchmark runs the defaults
    problem = str(DL / "ladder" / f"{DL_RUNGS[0]}.pddl")
    done = subprocess.run([sys.executable, "-m", "proassist", "solve", problem, "--json", "--seed", "0",
                           "--iterations", "200"], capture_output=True, text=True, timeout=120, cwd=REPO)
    assert done.returncode == 0, done.stderr
    record = json.loads(done.stdout)
    assert record["status"] == "found" and record["valid"]
    assert record["human_cost"] < record["unassisted_cost"]
    # the validator, run again on the answer outside the search, agrees
    again = run_evaluate(problem, record["robot_plan"])
    assert again["valid"], again["problems"]
    assert (again["unassisted_cost"], again["human_cost"]) == (record["unassisted_cost"], record["human_cost"])


# ------------------------------------------------------------------ the benchmark's table
def test_bench_scaling_reports_a_solve_and_a_run_killed_at_its_limit():
    script = REPO / "scripts" / "bench_scaling.py"
    small, large = USAR / "p01.pddl", USAR / "ladder" / f"{USAR_RUNGS[-1]}.pddl"
    done = subprocess.run([sys.executable, str(script), str(small), str(large), "--run-time-limit", "3"],
                          capture_output=True, text=True, timeout=120, cwd=REPO)
    assert done.returncode == 0, done.stderr
    rows = [[cell.strip() for cell in re.split(r"(?<!\\)\|", line)[1:-1]]  # \| is a pipe inside a cell
            for line in done.stdout.splitlines() if line.startswith("| ")]
    head, p01, killed = rows[0], dict(zip(rows[0], rows[1])), dict(zip(rows[0], rows[2]))
    assert head[0] == "instance" and "commit" in done.stdout and "load average" in done.stdout
    # p01 at the defaults, seed 0 (docs/search.md's speed table): J 2, k 2, 3 rooms, 1 medkit
    assert (p01["J"], p01["k"], p01["validated"]) == ("2", "2", "yes")
    assert (p01["rooms / locations"], p01["medkits / packages"], p01["\\|B0\\|"]) == ("3", "1", "3")
    assert int(p01["nodes"]) > 0 and int(p01["planner queries"]) > 0 and int(p01["peak MiB"]) > 0
    assert killed["wall s"] == "> 3 (killed)" and killed["J"] == "–"
    assert killed["\\|B0\\|"] == str(16 ** 4)
