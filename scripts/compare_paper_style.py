#!/usr/bin/env python3
"""Compare the paper-style domains (pddl/usar-paper, pddl/driverlog-paper) with the
token-style ones on every bundled problem; prints the tables of docs/semantics.md,
"Two ways to write H's view of an action".

  python3 scripts/compare_paper_style.py beliefs [--walks 20] [--length 12] [PROBLEM ...]
      random walks of R from I (seeded by the problem's name), replayed in both styles:
      R's hidden steps, those after which the two beliefs differ when both start from the
      token style's belief, and the largest |B_paper| / |B_token| with each style on its own
  python3 scripts/compare_paper_style.py solve [-L 4] [--alpha 0.5] [PROBLEM ...]
      the certified optimum (solve --exact) of both styles: J*, k, R's plan, time

PROBLEM is a token-style problem named as usar/p01.pddl (default: every bundled one).
"""

from __future__ import annotations

import argparse
import pathlib
import random
import sys
import time

from proassist.belief.initial import InitialBelief
from proassist.belief.update import update
from proassist.ground.macopp import TOKEN, ground_macopp
from proassist.pddl.loader import load_macopp
from proassist.runs.config import SolveConfig
from proassist.runs.solve import run_solve
from proassist.search.params import SearchParams

PDDL = pathlib.Path(__file__).resolve().parent.parent / "pddl"
DOMAINS = ("usar", "driverlog")


def problems() -> list:
    return [f"{d}/{p.name}" for d in DOMAINS for p in sorted((PDDL / d).glob("*.pddl"))
            if p.name not in ("robot-domain.pddl", "human-domain.pddl")]


def paper(problem: str) -> str:
    domain, name = problem.split("/")
    return f"{domain}-paper/{name}"


def instance(problem: str):
    inst = ground_macopp(load_macopp(str(PDDL / problem)))
    return inst, InitialBelief(inst.human_init, 10**7).states(), {ra.name: ra for ra in inst.robot}


def beliefs(names: list, walks: int, length: int) -> None:
    print("| problem | hidden steps | differ from the same belief | largest \\|B_paper\\| / \\|B_token\\| |")
    print("|---|---|---|---|")
    for problem in names:
        tok, b0, tok_by = instance(problem)
        pap, _, pap_by = instance(paper(problem))
        rng = random.Random(problem)
        hidden = differ = 0
        ratio = 1.0
        for _ in range(walks):
            s, bt, bp = tok.init_state, b0, b0
            for _ in range(length):
                t = rng.choice([ra for ra in tok.robot if ra.action.applicable(s)])
                s = t.action.apply(s)
                if t.view == TOKEN:
                    hidden += 1
                    differ += update(pap, bt, pap_by[t.name], s) != update(tok, bt, t, s)
                bt, bp = update(tok, bt, t, s), update(pap, bp, pap_by[t.name], s)
                ratio = max(ratio, len(bp) / len(bt))
        print(f"| {problem} | {hidden} | {differ} | {ratio:.2f} |", flush=True)


def solve(names: list, budget: int, alpha: float) -> None:
    config = SolveConfig(search=SearchParams(budget=budget, alpha=alpha), exact=True)
    print(f"L = {budget}, alpha = {alpha}, planner {config.planner.planner}")
    print("| problem | token: J*, k | paper: J*, k | same plan | time token / paper |")
    print("|---|---|---|---|---|")
    for problem in names:
        recs = []
        for p in (problem, paper(problem)):
            t0 = time.perf_counter()
            rec = run_solve(str(PDDL / p), config=config)
            recs.append((rec, time.perf_counter() - t0))
        (t, tt), (p, tp) = recs
        cell = lambda r: f"{r['objective']}, {r['k']}" if r["status"] == "found" else "none"  # noqa: E731
        print(f"| {problem} | {cell(t)} | {cell(p)} | {'yes' if t['robot_plan'] == p['robot_plan'] else 'no'} "
              f"| {tt:.1f} / {tp:.1f} s |", flush=True)


def main(argv: list) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="what", required=True)
    b = sub.add_parser("beliefs")
    b.add_argument("--walks", type=int, default=20)
    b.add_argument("--length", type=int, default=12)
    s = sub.add_parser("solve")
    s.add_argument("-L", type=int, default=4)
    s.add_argument("--alpha", type=float, default=0.5)
    for p in (b, s):
        p.add_argument("problems", nargs="*")
    args = ap.parse_args(argv[1:])
    names = args.problems or problems()
    if args.what == "beliefs":
        beliefs(names, args.walks, args.length)
    else:
        solve(names, args.L, args.alpha)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
