#!/usr/bin/env python3
"""J of MCTS at the default parameters per seed, with and without completions
(search/completion.py), against the certified optimum where docs/search.md has one.

  python scripts/search_quality.py [--seeds 0-4] [ROW ...]
  python scripts/search_quality.py --query-batch 1,2 [ROW ...]

A ROW is PROBLEM@ALPHA (default: the rows of issue 19's targets). Prints a Markdown table.
With --query-batch the columns are the values of Q given (completions on) instead.
"""

from __future__ import annotations

import argparse
import sys
import time

from proassist.experiments import provenance
from proassist.runs.config import SolveConfig
from proassist.runs.solve import SolveSession
from proassist.search.params import SearchParams

ROWS = ["pddl/usar/p03.pddl@0.5", "pddl/usar/p07.pddl@0.5", "pddl/usar/p09.pddl@0.5",
        "pddl/driverlog/p05.pddl@0.25", "pddl/driverlog/p05.pddl@0.5"]


def seeds_of(text: str) -> list:
    lo, _, hi = text.partition("-")
    return list(range(int(lo), int(hi) + 1)) if hi else [int(s) for s in text.split(",")]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("rows", nargs="*", default=ROWS)
    ap.add_argument("--seeds", default="0-4")
    ap.add_argument("--query-batch", help="values of Q to compare, e.g. 1,2 (default: completions off and on)")
    args = ap.parse_args()
    seeds = seeds_of(args.seeds)
    if args.query_batch:
        columns = {f"Q = {q}": {"query_batch": int(q)} for q in args.query_batch.split(",")}
    else:
        columns = {"completions off": {"complete": False}, "default (completions on)": {}}
    print(provenance.stamp(sys.argv))
    print("| problem | α | " + " | ".join(f"J per seed, {c}" for c in columns) + " | s per seed, each column |")
    print("|---|---|" + "---|" * (len(columns) + 1))
    for row in args.rows:
        path, _, alpha = row.partition("@")
        cells, times = [], []
        for changes in columns.values():
            js = []
            t0 = time.perf_counter()
            for seed in seeds:
                params = SearchParams(alpha=float(alpha), seed=seed, **changes)
                with SolveSession(path, config=SolveConfig(search=params)) as s:
                    best = s.answer(s.mcts(params), params)
                js.append(None if best is None else params.objective(best.k, best.evaluation.human_cost))
            times.append(f"{(time.perf_counter() - t0) / len(seeds):.1f}")
            cells.append(", ".join("none" if j is None else f"{j:g}" for j in js))
        print(f"| {path} | {alpha} | {' | '.join(cells)} | {', '.join(times)} |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
