#!/usr/bin/env python3
"""Benchmark: conformant problems whose initial belief has 10^10 to 10^11 states
(tests/test_huge_beliefs.py: the corridors, a oneof over 4 bombs and n-1 cells whose
atom is unknown; the slide, 4 possible starts and n-1 possibly slippery cells), each also
with the unknown atoms made known false (|B0| = 4),
through ``proassist conformant --json`` in a process of its own, timed from outside.
Prints a table (docs/native-planner.md, "Huge initial beliefs"); asserts nothing.

    python scripts/bench_huge_beliefs.py [--cells 34,36] [--time-limit 60]
        [--proassist PATH]   (another installation's proassist, e.g. an older commit's)
"""

from __future__ import annotations

import argparse
import json
import pathlib
import re
import subprocess
import sys
import tempfile
import time

REPO = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "tests"))
from test_huge_beliefs import corridor, slide  # noqa: E402  (the domains the tests check)


def run(proassist: str, domain: str, problem: str, mode: str, time_limit: float) -> tuple:
    with tempfile.TemporaryDirectory(prefix="huge-belief-") as d:
        dp, pp = pathlib.Path(d, "domain.pddl"), pathlib.Path(d, "problem.pddl")
        dp.write_text(domain)
        pp.write_text(problem)
        t0 = time.perf_counter()
        p = subprocess.run([proassist, "conformant", str(dp), str(pp), "--mode", mode, "--time-limit",
                            str(time_limit), "--json"], capture_output=True, text=True, timeout=time_limit * 3 + 60)
        wall = time.perf_counter() - t0
    try:
        return json.loads(p.stdout), wall
    except json.JSONDecodeError:
        return {"status": f"exit {p.returncode}", "message": p.stderr.strip()[-120:]}, wall


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cells", default="34,36")
    ap.add_argument("--time-limit", type=float, default=60.0)
    ap.add_argument("--proassist", default=str(pathlib.Path(sys.executable).with_name("proassist")))
    args = ap.parse_args(argv)
    print(f"# {time.strftime('%Y-%m-%d %H:%M %Z')}, {args.proassist}, limit {args.time_limit:g} s")
    print(f"{'shape':6} {'cells':>5} {'belief':>8} {'mode':11} | {'status':>10} {'cost':>5} {'wall s':>7} "
          f"{'plan s':>7} {'rounds':>6} {'sample':>6} | validation")
    for shape in ("slip", "dusty", "slide"):
        for n in map(int, args.cells.split(",")):
            domain, problem = slide(n) if shape == "slide" else corridor(shape, n)
            known = re.sub(r"\(unknown \((slippery|dusty) c\d+\)\)", "", problem)  # those atoms false
            for variant, prob in (("", problem), ("known", known)):
                for mode in ("optimal", "satisficing"):
                    rec, wall = run(args.proassist, domain, prob, mode, args.time_limit)
                    st = rec.get("stats") or {}
                    size = rec.get("belief_size", "")
                    bs = f"{size:.1e}" if isinstance(size, int) and size > 10**6 else str(size)
                    cost = f"{rec['cost']:g}" if rec.get("cost") is not None else ""
                    plan_s = f"{st['planner_time_s']:7.3f}" if "planner_time_s" in st else f"{'':7}"
                    check = rec.get("validation") or rec.get("message") or ""
                    print(f"{shape:6} {n:>5} {bs:>8} {mode[:5] + (' ' + variant if variant else ''):11} | "
                          f"{rec.get('status', ''):>10} {cost:>5} {wall:7.3f} {plan_s} {st.get('iterations', ''):>6} "
                          f"{st.get('sample', ''):>6} | {check[:70]}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
