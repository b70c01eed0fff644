"""Fuzz the ``proassist`` command line as a hostile user would (issue 23).

Each run takes a valid input of one command (a bench conformant problem, a bundled
MA-COPP problem, a plan, a joint plan JSON, a results file), mutates it — bytes
flipped, tokens edited, the text cut short, huge or tiny numbers, odd unicode, a
folder, a FIFO, a device or a missing path for a file, undefined names, wrong
arities, a contradictory initial state, thousands of extra objects, option values
out of range — and runs the command on it, with a short time limit and a memory cap
of its own; a few valid runs get TERM, HUP or INT while they search. A run fails when
the command:

- prints a Python traceback, or exits 70 (an internal error);
- exits with a code that is not documented (cli/exits.py), or dies by a signal
  (a signal sent must give 128 + its number, unless the run ended before it);
- does not exit within ``--hang-s`` seconds (it is then killed);
- was given ``--json`` and did not print exactly one strict JSON object (with a
  "status" on every exit but 0 and 1, and 3 with a record whose "valid" is null);
- leaves a process of its group running, or a file in its temporary folder.

Runs are deterministic in the seed: run i's input depends on (seed, i) only. The
fuzzer forks itself for each run (after importing proassist once: a run costs its
work, not an interpreter's start) and runs the CLI's own entry point in the child,
with stdout and stderr sent to files, its own TMPDIR and its own process group.

    python scripts/fuzz_cli.py --seed 1 --runs 300 --minutes 2      # the CI's run
    python scripts/fuzz_cli.py --seed 2026 --runs 5000 --minutes 25 --limit-s 1 --keep fails/

Prints a summary (``--json``: as JSON) and exits 1 when any run failed.
"""

from __future__ import annotations

import argparse
import collections
import importlib
import json
import math
import os
import pathlib
import random
import re
import shutil
import signal
import sys
import tempfile
import time
import traceback

REPO = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))  # run from a checkout too

from proassist.cli import exits  # noqa: E402

DOCUMENTED = {v for k, v in vars(exits).items() if k.isupper() and isinstance(v, int)} - {exits.INTERNAL}
SIGNAL_EXITS = {exits.HANGUP, exits.INTERRUPTED, exits.TERMINATED}  # never sent here: no run may end so

CONFORMANT = ["bt/bomb_b5-t1", "blocksworld/ipc08-blocks-2", "uts/uts_k-01", "safe/safe_safe-2",
              "emptyroom/emptyroom_d4-g2"]
LONG = "blocksworld/ipc08-blocks-4"
MACOPP = [REPO / "tests" / "data" / "toy" / "p.pddl", REPO / "pddl" / "usar" / "p01.pddl"]

HOSTILE_NUMBERS = ["inf", "-inf", "nan", "NaN", "-1", "0", "-0", "1e300", "1e-320", "1e308", "-1e308",
                   "99999999999999999999999", "1" + "0" * 400, "0x10", "1_0", "", " ", "abc", "2", "64",
                   "65", "100000", "0.5", "1e-9", "\u0663", "\uff11", "1e", "--1", "+5"]
ODD_TEXT = ["\x00", "é", "\u202e", "\u2028", "\ufeff", "\U0001f600", "e\u0301", "\t", ";", "\n;", "\r",
            "((", "))", "?", "-", ":", "\x1b[2J", "=cmd|' /C calc'!A0", "\\", "\"", "|"]
ODD_NAMES = ["undefined-thing", "?x", "-", "object", "either", "and", "(", "é", "x" * 5000, "1e308", "nan"]
TOKEN = re.compile(r"\s+|;[^\n]*|\(|\)|[^\s();]+")


def shared_bench() -> pathlib.Path:
    """The conformant bench: PROASSIST_SHARED, ../shared of the checkout, or /work/shared."""
    for cand in (os.environ.get("PROASSIST_SHARED"), REPO.parent / "shared", "/work/shared"):
        if cand and (pathlib.Path(cand) / "bench" / "conformant").is_dir():
            return pathlib.Path(cand) / "bench" / "conformant"
    sys.exit("fuzz_cli: the shared bench was not found; set PROASSIST_SHARED")


# ------------------------------------------------------------------- mutations
def _tokens(text: str) -> list:
    return TOKEN.findall(text)


def _words(toks: list) -> list:
    return [i for i, t in enumerate(toks) if t not in ("(", ")") and not t.isspace() and not t.startswith(";")]


def byte_flip(rng, data: bytes) -> bytes:
    b = bytearray(data)
    for _ in range(rng.randint(1, 4)):
        if b:
            b[rng.randrange(len(b))] ^= 1 << rng.randrange(8)
    return bytes(b)


def token_edit(rng, text: str) -> str:
    toks = _tokens(text)
    words = _words(toks)
    if not words:
        return text + rng.choice(ODD_TEXT)
    for _ in range(rng.randint(1, 3)):
        i = rng.choice(words)
        how = rng.randrange(4)
        if how == 0:
            toks[i] = ""
        elif how == 1:
            toks[i] = toks[i] + " " + toks[i]
        elif how == 2:
            toks[i] = toks[rng.choice(words)]
        else:
            toks[i] = rng.choice(HOSTILE_NUMBERS + ODD_NAMES)
    return "".join(toks)


def paren_edit(rng, text: str) -> str:
    toks = _tokens(text)
    parens = [i for i, t in enumerate(toks) if t in ("(", ")")]
    i = rng.choice(parens) if parens else 0
    toks.insert(i, rng.choice(["(", ")", "()", "(and", "(or)", "(oneof)"]))
    if parens and rng.random() < 0.5:
        toks[rng.choice(parens)] = ""
    return "".join(toks)


def truncate(rng, text: str) -> str:
    return text[:rng.randrange(len(text) + 1)]


def numbers(rng, text: str) -> str:
    """Costs and other numbers made huge, tiny, negative or not numbers at all; a cost
    added to an action where there is none."""
    toks = _tokens(text)
    nums = [i for i, t in enumerate(toks) if re.fullmatch(r"[-+]?[0-9.eE]+", t)]
    if nums and rng.random() < 0.7:
        for i in rng.sample(nums, min(len(nums), rng.randint(1, 3))):
            toks[i] = rng.choice(HOSTILE_NUMBERS[:14])
        return "".join(toks)
    return text.replace(":effect (and", f":effect (and (increase (total-cost) {rng.choice(HOSTILE_NUMBERS[:14])})", 1)


def unicode(rng, text: str) -> str:
    for _ in range(rng.randint(1, 3)):
        at = rng.randrange(len(text) + 1)
        text = text[:at] + rng.choice(ODD_TEXT) + text[at:]
    return text


def undefined_name(rng, text: str) -> str:
    """A name inside an atom replaced by one that nothing declares."""
    toks = _tokens(text)
    inside = [i for i in range(1, len(toks)) if toks[i - 1] == "(" and toks[i] not in ("(", ")")
              and not toks[i].startswith(":") and i + 2 < len(toks)]
    if not inside:
        return text + " (undefined-thing)"
    i = rng.choice(inside)
    j = i + 2 if toks[i + 1].isspace() else i  # its first argument, or the predicate itself
    toks[j if rng.random() < 0.5 else i] = rng.choice(ODD_NAMES)
    return "".join(toks)


def wrong_arity(rng, text: str) -> str:
    """An atom given one argument too many, or one too few."""
    atoms = list(re.finditer(r"\(([a-z][\w-]*)((?: [\w?-]+)+)\)", text))
    if not atoms:
        return text
    m = rng.choice(atoms)
    args = m.group(2).split()
    args = args[:-1] if rng.random() < 0.5 else args + [args[-1]]
    return text[:m.start()] + f"({m.group(1)} {' '.join(args)})" + text[m.end():]


def contradiction(rng, text: str) -> str:
    """A state no world satisfies: an empty oneof or or, or an atom and its negation."""
    atoms = re.findall(r"\((?!:|and |or |oneof |unknown |not )[a-z][\w-]*(?: [\w-]+)*\)", text)
    atom = rng.choice(atoms) if atoms else "(p)"
    extra = rng.choice(["(oneof)", "(or)", f"(or (not {atom})) (or {atom})", f"(oneof {atom} {atom})",
                        f"(unknown {atom}) (or (not {atom}))"])
    key = rng.choice([k for k in ("(:init", "(:human-init") if k in text] or ["(:init"])
    return text.replace(key, f"{key} {extra}", 1)


def many_objects(rng, text: str) -> str:
    """Thousands of objects more, of a type the file declares."""
    m = re.search(r"\(:objects([^)]*)\)", text)
    if not m:
        return text
    types = re.findall(r"- ([\w-]+)", m.group(1)) or [""]
    t = rng.choice(types)
    n = rng.choice([1000, 3000, 10000, 30000])
    extra = " ".join(f"zz{i}" for i in range(n)) + (f" - {t}" if t else "")
    return text[:m.end(1)] + " " + extra + text[m.end(1):]


TEXT_MUTATIONS = {"token_edit": token_edit, "paren_edit": paren_edit, "truncate": truncate, "numbers": numbers,
                  "unicode": unicode, "undefined_name": undefined_name, "wrong_arity": wrong_arity,
                  "contradiction": contradiction, "many_objects": many_objects}
PATH_MUTATIONS = ["folder", "missing", "fifo", "device", "empty"]


def mutate_file(rng, path: pathlib.Path, how: str, pddl: bool = True) -> str:
    """``path`` mutated in place, or replaced by something that is not a regular file;
    returns the path to give the command."""
    if how == "byte_flip":
        path.write_bytes(byte_flip(rng, path.read_bytes()))
    elif how in TEXT_MUTATIONS:
        text = path.read_text()
        path.write_bytes(TEXT_MUTATIONS[how](rng, text).encode("utf-8", "surrogatepass"))
    elif how == "folder":
        path.unlink()
        path.mkdir()
    elif how == "missing":
        path.unlink()
    elif how == "fifo":
        path.unlink()
        os.mkfifo(path)
    elif how == "device":
        return rng.choice(["/dev/zero", "/dev/null", "/dev/urandom"])
    elif how == "empty":
        path.write_text("")
    return str(path)


FILE_MUTATIONS = ["byte_flip"] + list(TEXT_MUTATIONS) + PATH_MUTATIONS
PLAN_MUTATIONS = ["byte_flip", "token_edit", "paren_edit", "truncate", "unicode", "undefined_name", "wrong_arity",
                  "folder", "missing", "device"]


def mutate_json(rng, path: pathlib.Path) -> str:
    """A joint plan JSON (or a results line) with fields dropped, retyped, made NaN, or lied about."""
    rec = json.loads(path.read_text())
    keys = list(rec)
    how = rng.randrange(7)
    if how == 0 and keys:
        del rec[rng.choice(keys)]
    elif how == 1 and keys:
        rec[rng.choice(keys)] = rng.choice([None, "x", 1e308, -1, [], {}, True, [1, "a"], "\u202e"])
    elif how == 2:
        rec["unassisted_cost"] = rng.choice([100, 0, -5, 1e308, "4"])
    elif how == 3:
        rec[rng.choice(["alpha", "budget", "k", "seed"])] = rng.choice([2, -1, 0.5, 10**30, "0.5", 1.5])
    elif how == 4:
        text = json.dumps(rec).replace(": 0.5", ": NaN", 1).replace(": 4.0", ": Infinity", 1)
        path.write_text(text)
        return "NaN/Infinity"
    elif how == 5:
        for key in ("robot_plan", "human_plan"):
            if isinstance(rec.get(key), list) and rec[key] and rng.random() < 0.5:
                rec[key] = rng.sample(rec[key], len(rec[key])) + rng.choice([[], [rec[key][0]], ["(nothing)"], [7]])
    else:
        path.write_text(truncate(rng, json.dumps(rec)))
        return "truncate"
    path.write_text(json.dumps(rec))
    return ["drop a key", "retype a key", "claimed unassisted_cost", "parameters", "", "plans", ""][how]


def mutate_results(rng, path: pathlib.Path) -> str:
    lines = path.read_text().splitlines()
    i = rng.randrange(len(lines))
    line = pathlib.Path(str(path) + ".line")
    line.write_text(lines[i])
    how = mutate_json(rng, line) if rng.random() < 0.7 else f"bytes: {rng.choice(['byte_flip', 'unicode'])}"
    if how.startswith("bytes"):
        mutate_file(rng, line, how.split(": ")[1])
    lines[i] = line.read_bytes().decode("utf-8", "replace").replace("\n", " ")
    line.unlink()
    if rng.random() < 0.3:
        lines.insert(rng.randrange(len(lines) + 1), rng.choice(["", "{}", "[]", "null", "{\"problem\": \"x\"}"]))
    path.write_text("\n".join(lines) + "\n")
    return how


# ------------------------------------------------------------------ the cases
OPTIONS = {  # the numeric options of each command, which the option mutation tries
    "conformant": ["--time-limit", "--memory-limit", "--max-belief", "--max-expansions", "--workers"],
    "validate-conformant": ["--max-belief"],
    "solve": ["--iterations", "--alpha", "--budget", "--epsilon", "--failure-cost", "--query-time-limit",
              "--run-time-limit", "--memory-limit", "--max-belief", "--seed", "--workers"],
    "evaluate": ["--query-time-limit", "--run-time-limit", "--memory-limit", "--max-belief", "--budget"],
    "validate": ["--alpha", "--budget", "--time-limit", "--memory-limit", "--max-belief"],
    "batch": ["--alpha", "--seeds", "--jobs", "--iterations", "--run-time-limit", "--memory-limit"],
}


class Base:
    """The valid inputs the mutations start from, made once by running the CLI."""

    def __init__(self, root: pathlib.Path, bench: pathlib.Path, limit_s: float, memory_gib: float):
        self.root, self.limit, self.memory = root, limit_s, memory_gib
        self.conformant = [bench / name for name in CONFORMANT]
        self.long = bench / LONG  # searched until the time limit: for the signal cases
        self.plans, self.joint = {}, {}
        for folder in self.conformant:
            plan = root / f"{folder.name}.plan"
            self._must(["conformant", str(folder / "domain.pddl"), str(folder / "problem.pddl"),
                        "--plan-out", str(plan)])
            self.plans[folder] = plan.read_text()
        for problem in MACOPP:
            out = self._must(["solve", str(problem), "--json", "-m", "200"])
            self.joint[problem] = out
        self.results = root / "results.jsonl"
        self._must(["batch", str(MACOPP[0]), "--seeds", "0,1", "-m", "100", "--alpha", "0,1", "--out",
                    str(self.results)])

    def _must(self, argv: list) -> str:
        folder = pathlib.Path(tempfile.mkdtemp(dir=self.root))
        r = run_child(argv, folder, hang_s=300)
        if r["exit"] != 0:
            sys.exit(f"fuzz_cli: the base run {argv} failed: exit {r['exit']}: {r['stderr'][-2000:]}")
        return r["stdout"]

    def limits(self, command: str) -> list:
        lim, mem = f"{self.limit:g}", f"{self.memory:g}"
        return {"conformant": ["--time-limit", lim, "--memory-limit", mem],
                "validate-conformant": [],
                "solve": ["-m", "100", "--query-time-limit", lim, "--run-time-limit", lim, "--memory-limit", mem],
                "evaluate": ["--query-time-limit", lim, "--run-time-limit", lim, "--memory-limit", mem],
                "validate": ["--time-limit", lim, "--memory-limit", mem],
                "batch": ["-m", "50", "--run-time-limit", lim, "--memory-limit", mem, "--jobs", "1"],
                "report": []}[command]


COMMANDS = [("conformant", 30), ("solve", 22), ("validate-conformant", 10), ("evaluate", 10), ("validate", 12),
            ("batch", 6), ("report", 4), ("options", 6), ("signal", 4)]
SIGNALS = (signal.SIGTERM, signal.SIGHUP, signal.SIGINT)


def signal_case(rng, base: Base, folder: pathlib.Path) -> dict:
    """A valid run that is still searching when TERM, HUP or INT is sent to the command
    alone (as ``kill PID`` does), after 0.1 to 1.5 s: it must exit 128 + the signal's
    number (or have finished before it), its workers gone, its temporary folder empty."""
    command = rng.choice(["conformant", "solve", "batch"])
    lim = f"{base.limit:g}"
    if command == "conformant":
        argv = ["conformant", str(base.long / "domain.pddl"), str(base.long / "problem.pddl"), "--time-limit", lim,
                "--workers", str(rng.choice([1, 2]))]
    elif command == "solve":
        argv = ["solve", str(REPO / "pddl" / "usar" / "p05.pddl"), "-m", "1000000", "--run-time-limit", lim]
    else:
        argv = ["batch", str(REPO / "pddl" / "usar" / "p05.pddl"), "-m", "1000000", "--seeds", "0-3", "--jobs", "2",
                "--run-time-limit", lim, "--out", str(folder / "r.jsonl")]
    as_json = command != "batch" and rng.random() < 0.5
    sig = rng.choice(SIGNALS)
    return {"command": command, "mutation": f"signal: {sig.name}", "kind": f"signal {sig.name}",
            "argv": argv + (["--json"] if as_json else []), "json": as_json,
            "signal": (int(sig), round(rng.uniform(0.1, 1.5), 3))}


def make_case(rng, base: Base, folder: pathlib.Path) -> dict:
    """The command line of one run, its files in ``folder``; what was mutated."""
    command = rng.choices([c for c, _ in COMMANDS], [w for _, w in COMMANDS])[0]
    if command == "signal":
        return signal_case(rng, base, folder)
    option_only = command == "options"
    if option_only:
        command = rng.choice(list(OPTIONS))
    json_flag = command not in ("batch", "report", "validate-conformant") and rng.random() < 0.6
    if command in ("conformant", "validate-conformant"):
        src = rng.choice(base.conformant)
        files = {"domain": src / "domain.pddl", "problem": src / "problem.pddl"}
        if command == "validate-conformant":
            files["plan"] = None
    else:
        src = rng.choice(MACOPP)
        files = {"problem": src, "robot-domain": src.parent / "robot-domain.pddl",
                 "human-domain": src.parent / "human-domain.pddl"}
        if command == "evaluate":
            files["robot-plan"] = None
        if command == "validate":
            files["joint"] = None
        if command == "report":
            files = {"results": None}
    paths = {}
    for role, path in files.items():
        dest = folder / (role + ".pddl" if path else role)
        if role == "plan":
            dest.write_text(base.plans[src])
        elif role == "robot-plan":
            dest.write_text("".join(a + "\n" for a in json.loads(base.joint[src])["robot_plan"]))
        elif role == "joint":
            dest.write_text(base.joint[src])
        elif role == "results":
            shutil.copy(base.results, dest)
        else:
            shutil.copy(path, dest)
        paths[role] = dest
    mutation = "options"
    if not option_only:
        role = rng.choice(list(paths))
        if role == "joint":
            mutation = f"joint JSON: {mutate_json(rng, paths[role])}" if rng.random() < 0.7 else None
        elif role == "results":
            mutation = f"results line: {mutate_results(rng, paths[role])}"
        else:
            mutation = None
        if mutation is None:
            kinds = PLAN_MUTATIONS if role in ("plan", "robot-plan", "joint") else FILE_MUTATIONS
            how = rng.choice(kinds)
            paths[role] = mutate_file(rng, paths[role], how)
            mutation = f"{role}: {how}"
    p = {k: str(v) for k, v in paths.items()}
    argv = {
        "conformant": lambda: ["conformant", p["domain"], p["problem"]]
        + (["--plan-out", str(folder / "out.plan")] if rng.random() < 0.3 else []),
        "validate-conformant": lambda: ["validate-conformant", p["domain"], p["problem"], p["plan"]],
        "solve": lambda: ["solve", p["problem"], "--robot-domain", p["robot-domain"], "--human-domain",
                          p["human-domain"]],
        "evaluate": lambda: ["evaluate", p["problem"], "--robot-plan", p["robot-plan"], "--robot-domain",
                             p["robot-domain"], "--human-domain", p["human-domain"]],
        "validate": lambda: ["validate", p["problem"], p["joint"], "--robot-domain", p["robot-domain"],
                             "--human-domain", p["human-domain"]],
        "batch": lambda: ["batch", p["problem"], "--robot-domain", p["robot-domain"], "--human-domain",
                          p["human-domain"], "--out", str(folder / "r.jsonl")],
        "report": lambda: ["report", p["results"], "--out", str(folder / "rep")],
    }[command]()
    argv += base.limits(command) + (["--json"] if json_flag else [])
    if option_only or (OPTIONS.get(command) and rng.random() < 0.1):
        for _ in range(rng.randint(1, 2)):
            argv += [rng.choice(OPTIONS[command]), rng.choice(HOSTILE_NUMBERS)]
        mutation = "options" if option_only else mutation + " + options"
    kind = mutation.split(" + ")[0]
    kind = kind.split(": ")[-1] if not kind.startswith(("joint", "results")) else kind.split(": ")[0]
    return {"command": command, "mutation": mutation, "kind": kind, "argv": argv, "json": json_flag}


# -------------------------------------------------------------------- one run
def run_child(argv: list, folder: pathlib.Path, hang_s: float, send: tuple | None = None) -> dict:
    """``proassist ARGV`` in a forked child: its exit code (negative: killed by that
    signal; None: killed after hang_s), stdout, stderr, and what it left behind.
    ``send``: (signal, seconds) to send that signal to the child alone after so long."""
    out, err, tmp = folder / "stdout", folder / "stderr", folder / "tmp"
    tmp.mkdir()
    sys.stdout.flush()
    sys.stderr.flush()
    pid = os.fork()
    if pid == 0:
        _child(argv, out, err, tmp)
    t0 = time.monotonic()
    status, pause = None, 0.002
    while status is None:
        done, st = os.waitpid(pid, os.WNOHANG)
        if done:
            status = os.waitstatus_to_exitcode(st)
            break
        if send and time.monotonic() - t0 >= send[1]:
            os.kill(pid, send[0])
            send = None
        if time.monotonic() - t0 > hang_s:
            os.killpg(pid, signal.SIGKILL)
            os.waitpid(pid, 0)
            break
        time.sleep(pause)
        pause = min(pause * 1.5, 0.05)
    wall = time.monotonic() - t0
    left = _group_members(pid)
    if left:
        os.killpg(pid, signal.SIGKILL)
    return {"exit": status, "wall": wall, "stdout": out.read_text(errors="replace"),
            "stderr": err.read_text(errors="replace"), "left_running": len(left),
            "left_files": sorted(os.listdir(tmp))}


def _child(argv, out, err, tmp):
    code = 70
    try:
        os.setpgid(0, 0)
        for fd, path, flags in ((0, os.devnull, os.O_RDONLY), (1, out, os.O_WRONLY | os.O_CREAT),
                                (2, err, os.O_WRONLY | os.O_CREAT)):
            os.dup2(os.open(path, flags, 0o600), fd)
        # the streams over those descriptors (under pytest, sys.stdout is its capture)
        sys.stdin = open(0, encoding="utf-8", closefd=False)
        sys.stdout = open(1, "w", encoding="utf-8", closefd=False)
        sys.stderr = open(2, "w", encoding="utf-8", errors="backslashreplace", closefd=False)
        for s in (signal.SIGTERM, signal.SIGHUP):
            signal.signal(s, signal.SIG_DFL)
        signal.signal(signal.SIGINT, signal.default_int_handler)
        os.environ["TMPDIR"] = str(tmp)
        tempfile.tempdir = None
        from proassist.cli import main
        main.main(args=argv, prog_name="proassist", standalone_mode=True)
        code = 0
    except SystemExit as exc:
        code = exc.code if isinstance(exc.code, int) else 0 if exc.code is None else 1
    except BaseException:
        traceback.print_exc()
    finally:
        for stream in (sys.stdout, sys.stderr):
            try:
                stream.flush()
            except BaseException:
                pass
        os._exit(code)


def _group_members(pgid: int) -> list:
    """Live processes of process group ``pgid`` (zombies count as gone)."""
    found = []
    for name in os.listdir("/proc"):
        if name.isdigit():
            try:
                with open(f"/proc/{name}/stat") as fh:
                    fields = fh.read().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[2]) == pgid and fields[0] != "Z":
                found.append(int(name))
    return found


def failures_of(case: dict, r: dict) -> list:
    """What is wrong with how the command ended (empty: it held)."""
    bad = []
    sent = case["signal"][0] if case.get("signal") else None
    if r["exit"] is None:
        bad.append("hang")
    elif r["exit"] < 0:
        bad.append(f"killed by {signal.Signals(-r['exit']).name}")
    elif r["exit"] == exits.INTERNAL:
        bad.append("exit 70")
    elif r["exit"] not in DOCUMENTED or (r["exit"] in SIGNAL_EXITS and (sent is None or r["exit"] != 128 + sent)):
        bad.append(f"undocumented exit {r['exit']}" if r["exit"] not in DOCUMENTED else
                   f"exit {r['exit']} without its signal")
    if "Traceback (most recent call last)" in r["stderr"]:
        bad.append("traceback")
    if r["exit"] == exits.BAD_INPUT and not r["stderr"].strip():
        bad.append("exit 2 without a message")
    if case["json"] and r["exit"] is not None and r["exit"] >= 0:
        try:
            rec = json.loads(r["stdout"], parse_constant=_no_constant)
            if not isinstance(rec, dict):
                bad.append("--json: not an object")
            elif r["exit"] not in (exits.OK, exits.UNSOLVABLE) and "status" not in rec and not (
                    r["exit"] == exits.LIMIT and rec.get("valid", False) is None):  # evaluate's record, unchecked
                bad.append(f"--json: no status on exit {r['exit']}")
        except ValueError as exc:
            bad.append(f"--json: not strict JSON ({exc})")
    if r["left_running"]:
        bad.append(f"{r['left_running']} processes left running")
    if r["left_files"]:
        bad.append(f"left in TMPDIR: {', '.join(r['left_files'][:3])}")
    return bad


def _no_constant(name):
    raise ValueError(f"{name} is not JSON")


# ------------------------------------------------------------------ the loop
def fuzz(seed: int, runs: int, minutes: float, limit_s: float, memory_gib: float, hang_s: float,
         keep: pathlib.Path | None = None, log=None) -> dict:
    bench = shared_bench()
    root = pathlib.Path(tempfile.mkdtemp(prefix="proassist-fuzz-"))
    counts = {"runs": 0, "failures": 0, "by_command": collections.Counter(), "by_exit": collections.Counter(),
              "by_mutation": collections.Counter(), "json_checked": 0, "failed": [], "slowest_s": 0.0}
    from proassist.cli import main as cli
    for name in cli.list_commands(None):  # imported once here, not in every child
        cli.get_command(None, name)
    for module in ("matplotlib.figure", "matplotlib.backends.backend_svg", "matplotlib.backends.backend_agg"):
        try:  # what report imports when it draws (seconds in each child otherwise)
            importlib.import_module(module)
        except ImportError:
            pass
    t0 = time.monotonic()
    try:
        base = Base(root, bench, limit_s, memory_gib)
        for i in range(runs):
            if time.monotonic() - t0 > minutes * 60:
                break
            rng = random.Random(f"{seed}:{i}")
            folder = root / f"run-{i}"
            folder.mkdir()
            case = make_case(rng, base, folder)
            r = run_child(case["argv"], folder, hang_s, case.get("signal"))
            bad = failures_of(case, r)
            counts["runs"] += 1
            counts["by_command"][case["command"]] += 1
            counts["by_exit"]["hang" if r["exit"] is None else str(r["exit"])] += 1
            counts["by_mutation"][case["kind"]] += 1
            counts["json_checked"] += case["json"]
            counts["slowest_s"] = max(counts["slowest_s"], round(r["wall"], 2))
            if bad:
                counts["failures"] += 1
                shown = [a.replace(str(folder), "RUN") for a in case["argv"]]
                counts["failed"].append({"run": i, "why": bad, "mutation": case["mutation"], "exit": r["exit"],
                                         "argv": shown, "stderr": r["stderr"][-800:]})
                if log:
                    print(f"run {i} ({case['mutation']}, exit {r['exit']}): {'; '.join(bad)}: "
                          f"{' '.join(shown)[:300]}\n  stderr: {r['stderr'][-300:]!r}", file=log, flush=True)
                if keep:
                    shutil.copytree(folder, keep / f"run-{i}", symlinks=True,
                                    ignore=lambda d, names: [n for n in names if not os.path.isfile(
                                        os.path.join(d, n)) and not os.path.isdir(os.path.join(d, n))])
                    (keep / f"run-{i}" / "argv.json").write_text(json.dumps(case["argv"]))
            _remove(folder)
    finally:
        _remove(root)
    counts["seconds"] = round(time.monotonic() - t0, 1)
    return counts


def _remove(path: pathlib.Path) -> None:
    for p in path.rglob("*"):  # a mutated folder may have lost its permissions
        if p.is_dir() and not p.is_symlink():
            os.chmod(p, 0o700)
    shutil.rmtree(path, ignore_errors=True)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--runs", type=int, default=300, help="at most this many runs (default 300)")
    ap.add_argument("--minutes", type=float, default=2.0, help="and at most this long (default 2)")
    ap.add_argument("--limit-s", type=float, default=2.0, help="each run's time limits (default 2 s)")
    ap.add_argument("--memory-gib", type=float, default=1.0, help="each run's --memory-limit (default 1 GiB)")
    ap.add_argument("--hang-s", type=float, default=60.0, help="a run still going after this is a hang")
    ap.add_argument("--keep", type=pathlib.Path, help="copy each failed run's files here")
    ap.add_argument("--json", action="store_true", help="the summary as JSON")
    a = ap.parse_args(argv)
    if not (math.isfinite(a.minutes) and a.minutes > 0 and a.runs > 0):
        ap.error("--runs and --minutes must be positive")
    if a.keep:
        a.keep.mkdir(parents=True, exist_ok=True)
    counts = fuzz(a.seed, a.runs, a.minutes, a.limit_s, a.memory_gib, a.hang_s, a.keep, log=sys.stderr)
    if a.json:
        print(json.dumps(counts, indent=1, sort_keys=True))
    else:
        print(f"{counts['runs']} runs in {counts['seconds']} s (seed {a.seed}), {counts['failures']} failed")
        for key in ("by_command", "by_exit", "by_mutation"):
            print(f"{key}: " + ", ".join(f"{k} {v}" for k, v in sorted(counts[key].items())))
    return 1 if counts["failures"] else 0


if __name__ == "__main__":
    sys.exit(main())
