#!/usr/bin/env python3
"""Print a digest of the native planner's task file (taskfile.task_lines) for every bench
instance and every MA-COPP problem under pddl/: run it against two versions of proassist
(PYTHONPATH=OTHER_CHECKOUT python3 scripts/task_digests.py) and diff the outputs to see
that a change leaves every task file byte for byte as it was.

    python3 scripts/task_digests.py [--bench DIR] [--pddl DIR]
"""

from __future__ import annotations

import argparse
import hashlib
import pathlib
import sys

REPO = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "tests"))
from conftest import BENCH  # noqa: E402  (the one place that knows where shared data lives)

from proassist.ground.conformant import ground_conformant  # noqa: E402
from proassist.ground.macopp import ground_macopp  # noqa: E402
from proassist.pddl.loader import load_conformant, load_macopp  # noqa: E402
from proassist.planners.native.taskfile import task_lines  # noqa: E402


def digest(task) -> str:
    return hashlib.sha256("\n".join(task_lines(task)).encode()).hexdigest()[:16]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bench", default=str(BENCH))
    ap.add_argument("--pddl", default=str(REPO / "pddl"))
    args = ap.parse_args(argv)
    for folder in sorted(p.parent for p in pathlib.Path(args.bench).glob("*/*/domain.pddl")):
        task = ground_conformant(load_conformant(str(folder / "domain.pddl"), str(folder / "problem.pddl"))).task
        print(f"{folder.parent.name}/{folder.name} {digest(task)}", flush=True)
    for problem in sorted(pathlib.Path(args.pddl).glob("*/*.pddl")):
        if "domain" not in problem.name:
            print(f"{problem.parent.name}/{problem.name} {digest(ground_macopp(load_macopp(str(problem))).task)}",
                  flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
