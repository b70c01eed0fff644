#!/usr/bin/env python3
"""Print parse and grounding times of the IPC-2002 Driverlog problems pfile1..20.

For each problem: parse time (domain + problem into the lifted model), grounding
time (relaxed reachability, static pruning, ground actions, init), the number of
fluents and of ground actions. Times are the best of --repeat runs, wall clock;
the grounding's CPU time is shown too, since the machine may be shared. The
issue's target is grounding pfile20 in at most 1 s.

    python3 scripts/bench_grounding.py [--data DIR] [--repeat N] [PROBLEM ...]

DIR defaults to $PROASSIST_DRIVERLOG, else /work/shared/data/driverlog-ipc2002.
"""

from __future__ import annotations

import argparse
import os
import pathlib
import re
import sys
import time

REPO = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))

from proassist.ground.conformant import ground_conformant  # noqa: E402
from proassist.pddl.errors import InputError  # noqa: E402
from proassist.pddl.loader import load_conformant  # noqa: E402

DEFAULT_DATA = "/work/shared/data/driverlog-ipc2002"
TARGET_S = 1.0  # grounding pfile20 (issue 2)
COLUMNS = ("problem", "parse s", "ground s", "ground CPU s", "fluents", "ground actions")


def best_of(repeat: int, fn):
    """(smallest wall time, smallest CPU time, last result) of ``repeat`` calls."""
    wall = cpu = float("inf")
    result = None
    for _ in range(repeat):
        t0, c0 = time.perf_counter(), time.process_time()
        result = fn()
        wall = min(wall, time.perf_counter() - t0)
        cpu = min(cpu, time.process_time() - c0)
    return wall, cpu, result


def row(domain: pathlib.Path, problem: pathlib.Path, repeat: int) -> tuple:
    parse_s, _, model = best_of(repeat, lambda: load_conformant(str(domain), str(problem)))
    ground_s, ground_cpu, ct = best_of(repeat, lambda: ground_conformant(model))
    return problem.stem, parse_s, ground_s, ground_cpu, len(ct.task.fluents), len(ct.task.actions)


def _number(path: pathlib.Path) -> int:
    m = re.search(r"(\d+)$", path.stem)
    return int(m.group(1)) if m else 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("problems", nargs="*", help="problem files (default: DIR/pfile1..20.pddl)")
    ap.add_argument("--data", default=os.environ.get("PROASSIST_DRIVERLOG", DEFAULT_DATA),
                    help="folder with domain.pddl and pfileN.pddl")
    ap.add_argument("--repeat", type=int, default=3, help="runs per measurement; the best is shown")
    args = ap.parse_args(argv)
    data = pathlib.Path(args.data)
    domain = data / "domain.pddl"
    if not domain.is_file():
        print(f"error: {domain}: no such file (give the folder with --data)", file=sys.stderr)
        return 2
    # a bare name such as pfile20.pddl is looked up in DIR
    problems = [pathlib.Path(p) if os.path.exists(p) else data / p for p in args.problems]
    problems = problems or sorted(data.glob("pfile*.pddl"), key=_number)
    print("| " + " | ".join(COLUMNS) + " |")
    print("|" + "---|" * len(COLUMNS))
    last = None
    for p in problems:
        try:
            name, parse_s, ground_s, ground_cpu, fluents, actions = row(domain, p, args.repeat)
        except InputError as exc:
            print(f"error: {exc}", file=sys.stderr)
            return 2
        print(f"| {name} | {parse_s:.3f} | {ground_s:.3f} | {ground_cpu:.3f} | {fluents} | {actions} |", flush=True)
        last = (name, ground_s)
    if last and last[0] == "pfile20":
        verdict = "meets" if last[1] <= TARGET_S else "misses"
        print(f"\npfile20 grounds in {last[1]:.3f} s: {verdict} the target of {TARGET_S:g} s.")
    return 0


if __name__ == "__main__":
    sys.exit(main())
