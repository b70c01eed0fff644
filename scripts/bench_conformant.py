#!/usr/bin/env python3
"""Benchmark: the native planner on every instance of shared/bench/conformant,
one at a time, in both modes, each run a whole process (start Python, parse,
ground, B0's components, start a worker, plan), timed from outside as
Conformant-FF was; then the plan goes to the independent validator in a
process of its own (not timed; its verdict is a column). A table per instance
and a summary side by side with cff-reference.csv. Prints tables, asserts nothing.

    python scripts/bench_conformant.py [--time-limit 60] [--modes satisficing,optimal]
        [--only DOMAIN|INSTANCE[,...]] [--csv OUT.csv] [--vs CHECKOUT]

--vs CHECKOUT runs every instance a second time, right after this checkout's run, with
CHECKOUT's own script and installation (CHECKOUT/.venv), and adds the ratios this/that
of the whole process and of the planner's own seconds: a slowdown check side by side in
one run, so the machine's drift affects both alike.
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import pathlib
import statistics
import subprocess
import sys
import time

REPO = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "tests"))
from conftest import BENCH, HOW_TO_GET_SHARED, SHARED_PLACE  # noqa: E402  (conftest alone knows where shared data lives)

VALIDATOR_TIMEOUT_S = 30.0
PROASSIST = str(pathlib.Path(sys.executable).with_name("proassist"))


def bench() -> pathlib.Path:
    """The bench folder; without the benchmark data, an exit that says how to provide it."""
    if BENCH is None:
        sys.exit(f"{pathlib.Path(sys.argv[0]).name}: benchmark data not found in {SHARED_PLACE}: {HOW_TO_GET_SHARED}")
    return BENCH


def instances(only, hard_only=False):
    cff = load_cff()
    for d in sorted(p for p in bench().iterdir() if p.is_dir()):
        for inst in sorted(p for p in d.iterdir() if p.is_dir()):
            if only and d.name not in only and inst.name not in only:
                continue
            ref = cff.get((d.name, inst.name), {})
            if hard_only and not (ref.get("status") == "solved" and float(ref["seconds"]) >= 1.0):
                continue
            yield d.name, inst


def drive(domain: str, problem: str, mode: str, time_limit: float) -> None:
    """The timed whole process: parse, ground, B0's components, plan; JSON on stdout.
    Mode "reference" runs the reference planner instead (for the cost comparison)."""
    from proassist.planners.config import PlannerConfig
    from proassist.runs.config import ConformantConfig
    from proassist.runs.conformant import run_conformant

    planner = PlannerConfig("reference") if mode == "reference" else PlannerConfig("native", mode=mode)
    rec = run_conformant(domain, problem, ConformantConfig(planner=planner, time_limit=time_limit), validate=False)
    print(json.dumps(rec))


def validate(inst: pathlib.Path, plan: list, max_belief: int, timeout: float) -> str:
    """The independent validator's verdict, in its own process with a time limit."""
    plan_file = pathlib.Path(os.environ.get("TMPDIR", "/tmp")) / f"bench-plan-{os.getpid()}.txt"
    plan_file.write_text("".join(a + "\n" for a in plan))
    cmd = [PROASSIST, "validate-conformant", "--max-belief", str(max_belief),
           str(inst / "domain.pddl"), str(inst / "problem.pddl"), str(plan_file)]
    try:
        rc = subprocess.run(cmd, capture_output=True, timeout=timeout).returncode
    except subprocess.TimeoutExpired:
        return "timeout"
    finally:
        plan_file.unlink(missing_ok=True)
    return {0: "valid", 1: "INVALID", 2: "too-large"}.get(rc, f"rc={rc}")


def run_one(inst: pathlib.Path, mode: str, time_limit: float, max_belief: int, check: bool = True,
            driver: tuple = (sys.executable, __file__)) -> dict:
    cmd = [*driver, "--drive", mode, str(time_limit), str(inst / "domain.pddl"), str(inst / "problem.pddl")]
    env = None
    if driver[1] != __file__:  # another checkout's: its own installation, not a PYTHONPATH meant for this one
        env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    t0 = time.perf_counter()
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=time_limit * 2 + 30, env=env)
    except subprocess.TimeoutExpired:
        return {"status": "timeout", "wall_s": time.perf_counter() - t0}
    wall = time.perf_counter() - t0
    try:
        rec = json.loads(p.stdout)
    except json.JSONDecodeError:
        return {"status": f"error(rc={p.returncode})", "wall_s": wall, "message": p.stderr.strip()[-200:]}
    rec["wall_s"] = wall
    if rec.get("status") == "solved" and check:
        rec["valid"] = validate(inst, rec["plan"], max_belief, VALIDATOR_TIMEOUT_S)
    return rec


def load_cff():
    with open(bench() / "cff-reference.csv") as fh:
        return {(r["domain"], r["instance"]): r for r in csv.DictReader(fh)}


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if argv[:1] == ["--drive"]:
        drive(argv[3], argv[4], argv[1], float(argv[2]))
        return 0
    if argv[:1] == ["--compare"]:
        compare(argv[1], argv[2])
        return 0
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--time-limit", type=float, default=60.0)
    ap.add_argument("--modes", default="satisficing,optimal")
    ap.add_argument("--only", default="")
    ap.add_argument("--max-belief", type=int, default=1_000_000,
                    help="validator's cap (larger beliefs: the planner's own exact check only)")
    ap.add_argument("--csv", help="also write the per-instance rows here")
    ap.add_argument("--hard", action="store_true",
                    help="only the instances Conformant-FF solves in >= 1 s (the timing target)")
    ap.add_argument("--no-validate", action="store_true", help="skip the validator (timing reruns)")
    ap.add_argument("--vs", metavar="CHECKOUT", help="also run each instance with CHECKOUT's script and .venv")
    args = ap.parse_args(argv)
    baseline = None
    if args.vs:
        base = pathlib.Path(args.vs).resolve()
        baseline = (str(base / ".venv" / "bin" / "python"), str(base / "scripts" / "bench_conformant.py"))
        if not all(pathlib.Path(f).is_file() for f in baseline):
            ap.error(f"--vs {args.vs}: expected a checkout with scripts/bench_conformant.py and its .venv")
    modes = args.modes.split(",")
    only = set(filter(None, args.only.split(",")))
    cff = load_cff()
    rows = []
    print(f"# {time.strftime('%Y-%m-%d %H:%M %Z')}, {os.cpu_count()} cores, limit {args.time_limit:g} s")
    hdr = f"{'domain':11} {'instance':26} {'belief':>9} | {'CFF':>10} {'len':>4} {'s':>7}"
    for m in modes:
        hdr += f" | {m[:5]:>10} {'len':>4} {'s':>7} {'plan_s':>7} {'validator':>9}"
        if baseline:
            hdr += f" | {'vs':>10} {'s':>7} {'plan_s':>7} {'s/vs':>5} {'plan/vs':>7}"
    print(hdr)
    for dom, inst in instances(only, args.hard):
        ref = cff.get((dom, inst.name), {})
        row = {"domain": dom, "instance": inst.name, "cff_status": ref.get("status", ""),
               "cff_len": ref.get("plan_length", ""), "cff_s": ref.get("seconds", "")}
        line = ""
        for m in modes:
            rec = run_one(inst, m, args.time_limit, args.max_belief, not args.no_validate)
            st = rec.get("status")
            n = len(rec.get("plan") or []) if st == "solved" else ""
            plan_s = (rec.get("stats") or {}).get("planner_time_s", "")
            row.update({f"{m}_status": st, f"{m}_len": n, f"{m}_cost": rec.get("cost") if st == "solved" else "", f"{m}_s": round(rec["wall_s"], 3),
                        f"{m}_plan_s": plan_s, f"{m}_valid": rec.get("valid"), "belief": rec.get("belief_size", "")})
            ps = f"{plan_s:7.3f}" if isinstance(plan_s, float) else f"{'':7}"
            line += f" | {st:>10} {n!s:>4} {rec['wall_s']:7.3f} {ps} {str(rec.get('valid') or ''):>9}"
            if baseline:
                line += side_by_side(row, m, rec, run_one(inst, m, args.time_limit, args.max_belief, False, baseline))
        b = row.get("belief", "")
        bs = f"{b:.1e}" if isinstance(b, int) and b >= 10**6 else str(b)
        print(f"{dom:11} {inst.name:26} {bs:>9} | {row['cff_status']:>10} {row['cff_len']:>4} "
              f"{float(row['cff_s'] or 0):7.3f}{line}", flush=True)
        rows.append(row)
    summarize(rows, modes)
    if baseline:
        summarize_vs(rows, modes)
    if args.csv:
        with open(args.csv, "w", newline="") as fh:
            w = csv.DictWriter(fh, fieldnames=sorted({k for r in rows for k in r}))
            w.writeheader()
            w.writerows(rows)
    return 0


def side_by_side(row: dict, mode: str, ours: dict, theirs: dict) -> str:
    """The baseline's columns of ``row`` and of the printed line, with the ratios ours/theirs."""
    plan_s = (theirs.get("stats") or {}).get("planner_time_s")
    ours_plan = (ours.get("stats") or {}).get("planner_time_s")
    row.update({f"{mode}_vs_status": theirs.get("status"), f"{mode}_vs_s": round(theirs["wall_s"], 3),
                f"{mode}_vs_plan_s": plan_s if plan_s is not None else ""})
    ratio = ours["wall_s"] / theirs["wall_s"]
    plan_ratio = ours_plan / plan_s if isinstance(ours_plan, float) and plan_s else None
    row[f"{mode}_ratio"] = round(ratio, 3)
    row[f"{mode}_plan_ratio"] = round(plan_ratio, 3) if plan_ratio is not None else ""
    ps = f"{plan_s:7.3f}" if isinstance(plan_s, float) else f"{'':7}"
    pr = f"{plan_ratio:7.2f}" if plan_ratio is not None else f"{'':7}"
    return f" | {str(theirs.get('status')):>10} {theirs['wall_s']:7.3f} {ps} {ratio:5.2f} {pr}"


# Below this many planner seconds a ratio of planner times is mostly the clock's noise.
PLAN_RATIO_FLOOR_S = 0.05


def summarize_vs(rows: list, modes: list) -> None:
    for m in modes:
        same = [r for r in rows if r.get(f"{m}_status") == r.get(f"{m}_vs_status")]
        print(f"{m} vs the baseline: same status on {len(same)} of {len(rows)}"
              f"{'' if len(same) == len(rows) else ' — differ: ' + str([r['instance'] for r in rows if r not in same])}")
        ratios = [r[f"{m}_ratio"] for r in same]
        if ratios:
            print(f"  whole process ours/baseline: median {statistics.median(ratios):.3f}, "
                  f"max {max(ratios):.3f}; above 1.10: {[r['instance'] for r in same if r[f'{m}_ratio'] > 1.10]}")
        timed = [r for r in same if isinstance(r.get(f"{m}_vs_plan_s"), float)
                 and r[f"{m}_vs_plan_s"] >= PLAN_RATIO_FLOOR_S and r.get(f"{m}_plan_ratio") != ""]
        if timed:
            pr = [r[f"{m}_plan_ratio"] for r in timed]
            print(f"  planner seconds ours/baseline, on the {len(timed)} with >= {PLAN_RATIO_FLOOR_S} s: median "
                  f"{statistics.median(pr):.3f}, max {max(pr):.3f}; above 1.10: "
                  f"{[r['instance'] for r in timed if r[f'{m}_plan_ratio'] > 1.10]}")


def compare(optimal_csv: str, reference_csv: str) -> None:
    """Native optimal costs against the reference planner's, where both finished
    (the CSVs of a --modes optimal and a --modes reference run)."""
    def read(path):
        with open(path) as fh:
            return {(r["domain"], r["instance"]): r for r in csv.DictReader(fh)}

    opt, ref = read(optimal_csv), read(reference_csv)
    both = [k for k in opt if k in ref and opt[k]["optimal_status"] in ("solved", "unsolvable")
            and ref[k]["reference_status"] in ("solved", "unsolvable")]
    differ = [k for k in both if (opt[k]["optimal_status"], opt[k]["optimal_cost"])
              != (ref[k]["reference_status"], ref[k]["reference_cost"])]
    print(f"both finished: {len(both)}; same status and cost: {len(both) - len(differ)}; differ: {differ}")
    only_native = [k for k in opt if opt[k]["optimal_status"] == "solved" and k in ref
                   and ref[k]["reference_status"] != "solved"]
    print(f"optimal solved by native only: {len(only_native)}; "
          f"by the reference only: {sum(1 for k in ref if ref[k]['reference_status'] == 'solved' and k in opt and opt[k]['optimal_status'] != 'solved')}")


def summarize(rows: list, modes: list) -> None:
    print()
    print(f"solved: Conformant-FF {sum(r['cff_status'] == 'solved' for r in rows)} of {len(rows)}", end="")
    for m in modes:
        print(f"; native {m} {sum(r.get(f'{m}_status') == 'solved' for r in rows)}", end="")
    print()
    for m in (m for m in modes if m != "reference"):
        hard = [r for r in rows if r["cff_status"] == "solved" and float(r["cff_s"]) >= 1.0]
        both = [r for r in hard if r.get(f"{m}_status") == "solved"]
        print(f"{m}: of the {len(hard)} instances Conformant-FF solves in >= 1 s, native solves {len(both)}")
        if not both:
            continue
        cff_med = statistics.median(float(r["cff_s"]) for r in hard)
        nat_med = statistics.median(r[f"{m}_s"] if r.get(f"{m}_status") == "solved" else float("inf")
                                    for r in hard)
        ratios = [r[f"{m}_s"] / float(r["cff_s"]) for r in both]
        longer = [r["instance"] for r in both if int(r[f"{m}_len"]) > int(r["cff_len"])]
        print(f"  median whole-process time: CFF {cff_med:.3f} s, native {nat_med:.3f} s "
              f"(ratio {nat_med / cff_med:.3f}); median per-instance ratio {statistics.median(ratios):.3f}")
        print(f"  plans longer than CFF's: {len(longer)} {longer}")
    if "optimal" in modes:
        solved = [r for r in rows if r.get("optimal_status") == "solved"]
        print(f"optimal: {len(solved)} instances proved optimal (A* with an admissible heuristic)")


if __name__ == "__main__":
    sys.exit(main())
