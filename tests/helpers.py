"""Helpers several test files share: the bench instances in both dialects,
B0 as sets of atoms, tasks from PDDL text, the CFF reference figures, a breadth-first optimum,
beliefs along random walks."""

from __future__ import annotations

import csv
import functools
import pathlib
import random

import pytest
from conftest import BENCH, needs_shared

from proassist.belief.initial import InitialBelief
from proassist.ground.conformant import ground_conformant
from proassist.ground.task import holds, iter_bits
from proassist.pddl import file_kind, parse_domain, parse_problem
from proassist.pddl.loader import ConformantModel, load_conformant


def bench_instances() -> list:
    """Every bench instance folder, sorted (``domain/instance``); none without the benchmark data."""
    return sorted(p.parent for p in BENCH.glob("*/*/domain.pddl")) if BENCH else []


def bench_params(values: list) -> list:
    """``values`` (drawn from the bench) to parametrize over; without the benchmark data,
    a single parameter that is skipped and says why, instead of an empty parametrization."""
    return values if BENCH else [pytest.param(None, marks=needs_shared, id="no-benchmark-data")]


def instance_id(folder: pathlib.Path) -> str:
    return f"{folder.parent.name}/{folder.name}"


def cff_files(folder: pathlib.Path) -> tuple:
    return str(folder / "domain.pddl"), str(folder / "problem.pddl")


def ipc_files(folder: pathlib.Path) -> tuple:
    """The original IPC-format domain and problem; their file names vary, the contents tell."""
    kinds = {}
    for f in sorted((folder / "orig").glob("*.pddl")):
        kinds.setdefault(file_kind(str(f)), str(f))
    return kinds["domain"], kinds["problem"]


@functools.lru_cache(maxsize=None)
def grounded(domain: str, problem: str):
    """(model, ConformantTask, InitialBelief with no practical cap) of two files, cached."""
    model = load_conformant(domain, problem)
    ct = ground_conformant(model)
    return model, ct, InitialBelief(ct.init, 10**30)


def ground_texts(domain: str, problem: str):
    """(ground task, B0's states sorted) of a domain and a problem given as text."""
    d = parse_domain(domain)
    ct = ground_conformant(ConformantModel(d, parse_problem(problem, d.vocab)))
    return ct.task, sorted(InitialBelief(ct.init).states())


def state_atoms(task, s: int) -> frozenset:
    """A ground state as a set of (pred, args) atoms, static facts included."""
    return frozenset(task.atoms[i] for i in iter_bits(s)) | frozenset(task.static_facts)


def belief_atoms(task, states) -> set:
    return {state_atoms(task, s) for s in states}


@functools.lru_cache(maxsize=None)
def cff_reference() -> dict:
    """instance -> (status, plan length or None), from cff-reference.csv."""
    out = {}
    with open(BENCH / "cff-reference.csv") as fh:
        for row in csv.DictReader(fh):
            length = int(row["plan_length"]) if row["plan_length"] else None
            out[f"{row['domain']}/{row['instance']}"] = (row["status"], length)
    return out


def simulate_ok(task, belief, plan) -> bool:
    """Is plan applicable from, and does it reach the goal in, every state (Python semantics)?"""
    by_name = {a.name: a for a in task.actions}
    for s in belief:
        for name in plan:
            a = by_name[name]
            if not a.applicable(s):
                return False
            s = a.apply(s)
        if not holds(task.goal, s):
            return False
    return True


def bfs_length(task, b0, max_beliefs=200_000):
    """Shortest conformant plan length by breadth-first search over beliefs (no heuristic)."""
    start = frozenset(b0)
    seen, frontier, depth = {start}, [start], 0
    while frontier:
        nxt = []
        for b in frontier:
            if all(holds(task.goal, s) for s in b):
                return depth
            for a in task.actions:
                if all(a.applicable(s) for s in b):
                    nb = frozenset(a.apply(s) for s in b)
                    if nb not in seen:
                        seen.add(nb)
                        nxt.append(nb)
        assert len(seen) < max_beliefs, "too large for the BFS oracle"
        frontier, depth = nxt, depth + 1
    return None


def reachable_beliefs(task, b0, n: int, seed: int) -> list:
    """Beliefs along random walks from b0 (applicable actions only)."""
    rng, out = random.Random(seed), []
    b = frozenset(b0)
    while len(out) < n:
        acts = [a for a in task.actions if all(a.applicable(s) for s in b)]
        if not acts or rng.random() < 0.1:
            b = frozenset(b0)
            continue
        a = rng.choice(acts)
        b = frozenset(a.apply(s) for s in b)
        out.append(b)
    return out
