#!/usr/bin/env python3
"""How the cost of ``solve`` grows with the instance (docs/search.md, "How the cost grows").

One ``proassist solve PROBLEM --json --seed 0`` per problem (default: the ladders
pddl/usar/ladder and pddl/driverlog/ladder, written by scripts/gen_usar.py and
scripts/gen_driverlog.py with --ladder), one at a time, each in a subprocess of
its own with the default parameters; options after ``--`` are handed to every
solve. A run still going after --run-time-limit seconds is killed with its
planner processes and reported as "> N s". Peak memory is the run's whole
process tree (solve and the planner processes it starts): the largest sum of
resident sizes seen by polling /proc every --poll seconds, and never less than
the largest single process's peak, which the kernel reports when the run is
reaped (os.wait4's ru_maxrss covers the run and the children it waited for).
Prints a Markdown table headed by the date, the commit and the load average.

  python scripts/bench_scaling.py [PROBLEM ...] [--run-time-limit 300] [-- --alpha 0.25 --workers 2]
"""

from __future__ import annotations

import argparse
import json
import os
import pathlib
import signal
import subprocess
import sys
import tempfile
import time

from proassist.belief.initial import InitialBelief
from proassist.experiments import provenance
from proassist.ground.macopp import ground_macopp
from proassist.pddl.loader import HUMAN_DOMAIN_FILE, ROBOT_DOMAIN_FILE, load_macopp

REPO = pathlib.Path(__file__).resolve().parent.parent
LADDERS = (REPO / "pddl" / "usar" / "ladder", REPO / "pddl" / "driverlog" / "ladder")
PLACE_TYPES = ("room", "location")  # what the ladders grow: USAR's rooms, Driverlog's locations
ITEM_TYPES = ("medkit", "obj")  # what H must find or fetch: USAR's medkits, Driverlog's packages
PAGE_KIB = os.sysconf("SC_PAGE_SIZE") // 1024
DOMAIN_FILES = (ROBOT_DOMAIN_FILE, HUMAN_DOMAIN_FILE)


def ladder_problems() -> list:
    return [str(p) for d in LADDERS for p in sorted(d.glob("*.pddl")) if p.name not in DOMAIN_FILES]


def sizes(path: str) -> dict:
    """The instance's size figures, computed here so that a run that times out has them too."""
    model = load_macopp(path)
    inst = ground_macopp(model)
    types = list(model.problem.objects.values())
    return {"places": sum(t in PLACE_TYPES for t in types), "items": sum(t in ITEM_TYPES for t in types),
                  "b0": InitialBelief(inst.human_init).size, "robot_actions": len(inst.robot)}


# ------------------------------------------------------------------ one solve in a subprocess
def _children() -> dict:
    """Parent pid -> child pids of every process now in /proc."""
    out: dict = {}
    for entry in os.scandir("/proc"):
        if entry.name.isdigit():
            try:
                with open(f"/proc/{entry.name}/stat") as fh:
                    ppid = int(fh.read().rsplit(")", 1)[1].split()[1])
            except (OSError, ValueError, IndexError):  # the process ended while we looked
                continue
            out.setdefault(ppid, []).append(int(entry.name))
    return out


def _tree(root: int) -> list:
    children, todo, out = _children(), [root], []
    while todo:
        pid = todo.pop()
        out.append(pid)
        todo += children.get(pid, [])
    return out


def _rss_kib(pid: int) -> int:
    try:
        with open(f"/proc/{pid}/statm") as fh:
            return int(fh.read().split()[1]) * PAGE_KIB
    except (OSError, ValueError, IndexError):
        return 0


def _kill(pids: list) -> None:
    for pid in pids:
        try:
            os.kill(pid, signal.SIGKILL)
        except OSError:  # already gone
            pass


def run_solve(path: str, solve_args: list, time_limit: float, poll_s: float) -> dict:
    """{'record' (or None), 'exit', 'timed_out', 'wall_s', 'peak_kib', 'stderr'} of one solve."""
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        start = time.monotonic()
        # a session of its own: the planner processes are killed with the run at the limit
        proc = subprocess.Popen([sys.executable, "-m", "proassist", "solve", path, "--json", "--seed", "0",
                                 *solve_args], stdin=subprocess.DEVNULL, stdout=out, stderr=err,
                                start_new_session=True)
        deadline, peak, timed_out = start + time_limit, 0, False
        while True:
            pid, status, usage = os.wait4(proc.pid, os.WNOHANG)
            if pid:
                break
            tree = _tree(proc.pid)
            peak = max(peak, sum(_rss_kib(p) for p in tree))
            if time.monotonic() >= deadline:
                timed_out = True
                _kill(tree)  # by pid too: a planner in a session of its own (cff) is not in the group
                os.killpg(proc.pid, signal.SIGKILL)
                pid, status, usage = os.wait4(proc.pid, 0)
                break
            time.sleep(poll_s)
        wall = time.monotonic() - start
        proc.returncode = os.waitstatus_to_exitcode(status)  # reaped here: Popen must not wait again
        out.seek(0)
        err.seek(0)
        text, errors = out.read().decode(errors="replace"), err.read().decode(errors="replace")
    record = None
    if not timed_out:
        try:
            record = json.loads(text)
        except ValueError:
            pass
    return {"record": record, "exit": proc.returncode, "timed_out": timed_out, "wall_s": wall,
            "peak_kib": max(peak, usage.ru_maxrss), "stderr": errors.strip()}


# ------------------------------------------------------------------ tables
def _num(x, fmt="{}") -> str:
    return "–" if x is None else fmt.format(x)


HEADER = ("instance", "rooms / locations", "medkits / packages", "\\|B0\\|", "R actions", "wall s", "iterations",
          "iterations/s", "nodes", "planner queries", "peak MiB", "J", "k", "validated")


def solve_row(name: str, size: dict, run: dict, time_limit: float) -> list:
    head = [name, size["places"], size["items"], size["b0"], size["robot_actions"]]
    peak = f"{run['peak_kib'] / 1024:.0f}"
    r = run["record"]
    if run["timed_out"]:
        return head + [f"> {time_limit:g} (killed)", "–", "–", "–", "–", peak, "–", "–", "–"]
    if r is None:  # a refusal or a limit (cli/exits.py): the reason is the last line solve printed
        last = run["stderr"].splitlines()[-1] if run["stderr"] else ""
        return head + [f"{run['wall_s']:.1f}", "–", "–", "–", "–", peak, f"none (exit {run['exit']}: {last})", "–",
                       "–"]
    s, found = r["stats"], r["status"] == "found"
    # iterations/s over R's search alone (time_s), as docs/search.md's speed table
    rate = f"{r['iterations'] / r['time_s']:.0f}" if r["time_s"] else "–"
    return head + [f"{run['wall_s']:.1f}", r["iterations"], rate, s["nodes"], s["planner_queries"], peak,
                   _num(r["objective"], "{:g}") if found else r["status"], r["k"] if found else "–",
                   "yes" if r.get("valid") else "no"]


def bench_solve(problems: list, solve_args: list, time_limit: float, poll_s: float) -> None:
    print("| " + " | ".join(HEADER) + " |")
    print("|" + "---|" * len(HEADER))
    for path in problems:
        size = sizes(path)
        run = run_solve(path, solve_args, time_limit, poll_s)
        print("| " + " | ".join(map(str, solve_row(_name(path), size, run, time_limit))) + " |", flush=True)


def header(argv: list) -> str:
    """When, on which commit and how busy the machine was: the table's figures depend on all three."""
    commit = subprocess.run(["git", "-C", str(REPO), "describe", "--always", "--dirty"],
                            capture_output=True, text=True).stdout.strip() or "unknown"
    when = time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())
    return f"{provenance.stamp(argv)}\n\n{when}, commit {commit}, load average {_load()} (1, 5, 15 min) at the start.\n"


def _load() -> str:
    return " ".join(f"{x:.2f}" for x in os.getloadavg())


def _name(path: str) -> str:
    p = pathlib.Path(path)
    return f"{p.parent.parent.name}/{p.stem}" if p.parent.name == "ladder" else p.stem


def main(argv: list) -> int:
    own, solve_args = (argv[:argv.index("--")], argv[argv.index("--") + 1:]) if "--" in argv else (argv, [])
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("problems", nargs="*", help="MA-COPP problems (default: every rung of both ladders)")
    ap.add_argument("--run-time-limit", type=float, default=300.0, help="seconds per run (default 300)")
    ap.add_argument("--poll", type=float, default=0.1, help="seconds between /proc samples of the memory")
    args = ap.parse_args(own)
    problems = [p for p in args.problems if pathlib.Path(p).name not in DOMAIN_FILES] or ladder_problems()
    print(header(sys.argv))
    bench_solve(problems, solve_args, args.run_time_limit, args.poll)
    print(f"\nload average {_load()} at the end.")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
