#!/usr/bin/env python3
"""Seeded mutation fuzzer for the native planner's task files and queries.

Valid task files and queries are written by proassist itself (taskfile.write_task,
the pool's query bodies) from bundled MA-COPP problems (H's task, B0 listed) and
small conformant bench problems (B0 as components). Each run mutates a task file,
a query or both (tokens replaced by edge values, masks given bits at and past the
fluent count, counts off by one, lines dropped, doubled or swapped, bytes flipped,
the text cut short), runs ``proassist-planner`` on it with the query, ``ping`` and
``quit`` on stdin, and checks what came back:

- no death by a signal, no exit status other than 0, 2 or 3, no hang (a wall
  bound per run), nothing on stderr (an ASan/UBSan build reports there);
- a refused task file: one line ``error ...`` and status 2 (3: out of memory);
- a loaded one: ``ready``, then one well-formed ``result`` line per query and ``pong``.

    python scripts/fuzz_planner.py --seed 0 --runs 3000 --minutes 20 [--binary PATH]
        [--keep DIR] [--no-rlimit]

Same seed, same inputs. Exit status 1 if any run failed (the inputs are kept in
--keep DIR, one folder per failure), else 0. Prints counts as it ends.
"""

from __future__ import annotations

import argparse
import collections
import os
import pathlib
import random
import re
import resource
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field

REPO = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "tests"))

QUERY_OPTIONS = "mode={mode} time=2 expansions=20000 memory_mb=512"
RUN_WALL_S = 20.0  # a run's wall bound: its query is limited to 2 s, loading to what is left
MEMORY_BYTES = 2 << 30  # address-space cap of each run (not under --no-rlimit: ASan needs more)
# an ID is any run of bytes C's isspace does not stop at (\x1c-\x1f, say, are inside one)
RESULT = re.compile(r"^result [^ \t\n\v\f\r]+ (solved cost=[0-9.e+-]+ plan=[0-9,]*|unsolvable|limit|failed)( |$)")
EDGE_TOKENS = ["", "-1", "0", "1", "2", "-0", "+1", "1x", "x", "0x1", "1e-320", "1e-400", "1e308", "1e400", "nan",
               "inf", "-inf", "4294967296", "2147483647", "2147483648", "9223372036854775807",
               "99999999999999999999999", "1.5", ".", "e5", "ff", "FF", "f" * 40, "\x00", "é", "end"]


def sources(bench_names=None, macopp=None) -> list:
    """(name, task text, [query bodies]) written by proassist: the bundled MA-COPP
    problems' H tasks with B0 listed, and bench problems with B0 as components."""
    from conftest import BENCH
    from proassist.belief.initial import InitialBelief
    from proassist.ground.conformant import ground_conformant
    from proassist.ground.macopp import ground_macopp
    from proassist.pddl.loader import load_conformant, load_macopp
    from proassist.planners.native.planner import product_body, states_body
    from proassist.planners.native.taskfile import task_lines

    out = []
    if BENCH is None:  # a checkout without the benchmark data: the bundled problems only
        bench_names = []
    elif bench_names is None:
        bench_names = ["bt/bomb_b5-t1", "bt/bomb_b10-t5", "blocksworld/ipc06-blocksnormal_p01", "coins/coins_p-01",
                       "comm/comm_c-01", "cube/cube_d3-g2", "dispose/dispose-02-01", "emptyroom/emptyroom_d4-g2",
                       "logistics/logistics_p-p2-2-2", "ring/ring2_r2", "safe/safe_safe-5", "uts/uts_k-01"]
    for name in bench_names:
        folder = BENCH / name
        if not (folder / "domain.pddl").is_file():
            continue
        g = ground_conformant(load_conformant(str(folder / "domain.pddl"), str(folder / "problem.pddl")))
        init = InitialBelief(g.init)
        base = g.init.fixed & ~sum(1 << i for i in g.init.free)
        bodies = [product_body(base, init.components)]
        if init.size <= 64:
            bodies.append(states_body(init.states()))
        out.append((name, "\n".join(task_lines(g.task)) + "\n", bodies))
    if macopp is None:
        macopp = [REPO / "pddl" / "usar" / "p01.pddl", REPO / "pddl" / "driverlog" / "p01.pddl",
                  REPO / "tests" / "data" / "macopp-toy" / "problem.pddl"]
    for problem in macopp:
        inst = ground_macopp(load_macopp(str(problem)))
        b0 = InitialBelief(inst.human_init).states()
        out.append((str(problem.relative_to(REPO)), "\n".join(task_lines(inst.task)) + "\n", [states_body(b0)]))
    return out


# ------------------------------------------------------------------ mutations
def _fluents(text: str) -> int:
    m = re.search(r"^fluents (\d+)$", text, re.M)
    return int(m.group(1)) if m else 64


def mutate_token(rng: random.Random, tok: str, nfluents: int) -> str:
    words = max(1, (nfluents + 63) // 64)
    r = rng.random()
    if re.fullmatch(r"[0-9a-f]+", tok) and r < 0.45:  # a mask: a bit at or past the fluent count
        bit = rng.choice([nfluents, nfluents + 1, 64 * words - 1, 64 * words, 64 * words + rng.randrange(200),
                          rng.randrange(max(1, nfluents))])
        return format(int(tok, 16) | (1 << bit), "x")
    if r < 0.6 and tok.isdigit():  # a count off by one or by a lot
        return str(max(0, int(tok) + rng.choice([-1, 1, 2, 1000, -int(tok)])))
    if r < 0.85:
        return rng.choice(EDGE_TOKENS)
    chars = list(tok) or ["0"]
    chars[rng.randrange(len(chars))] = chr(rng.choice([0x30 + rng.randrange(10), 0x61 + rng.randrange(26), 0x20,
                                                       0x0, 0x7f, 0xe9, rng.randrange(1, 0x80)]))
    return "".join(chars)


STRUCTURE = ("pre ", "eff ", "goal ", "action ", "effects ", "actions ", "fluents ", "proassist-task", "end",
             "states ", "product ", "base ", "comp ", "query ")


def _pick_line(rng: random.Random, lines: list) -> int:
    """Mostly a line with masks, counts or costs (not a fluent's name or a listed state)."""
    structural = [i for i, ln in enumerate(lines) if ln.startswith(STRUCTURE)]
    if structural and rng.random() < 0.8:
        return rng.choice(structural)
    return rng.randrange(len(lines))


def mutate(rng: random.Random, text: str, nfluents: int) -> str:
    """One to four mutations of ``text``."""
    for _ in range(rng.randint(1, 4)):
        lines = text.split("\n")
        op = rng.random()
        i = _pick_line(rng, lines)
        if op < 0.6:
            toks = lines[i].split(" ")
            # the keyword stays (mostly), so the reader gets as far as the field
            j = rng.randrange(1, len(toks)) if len(toks) > 1 and rng.random() < 0.9 else 0
            toks[j] = mutate_token(rng, toks[j], nfluents)
            lines[i] = " ".join(toks)
        elif op < 0.7:
            del lines[i]
        elif op < 0.77:
            lines.insert(i, lines[rng.randrange(len(lines))])
        elif op < 0.84:
            j = rng.randrange(len(lines))
            lines[i], lines[j] = lines[j], lines[i]
        elif op < 0.9:
            lines[i] += " " + rng.choice(EDGE_TOKENS)
        else:
            data = bytearray("\n".join(lines).encode(errors="surrogateescape"))
            if not data:
                continue
            k = rng.randrange(len(data))
            if op < 0.95:
                data[k] = rng.randrange(256)
            else:
                data = data[:k]
            text = data.decode(errors="replace")
            continue
        text = "\n".join(lines)
    return text


# ------------------------------------------------------------------ runs
@dataclass
class Summary:
    runs: int = 0
    task_mutated: int = 0
    query_mutated: int = 0
    refused: int = 0
    loaded: int = 0
    answers: collections.Counter = field(default_factory=collections.Counter)
    failures: list = field(default_factory=list)  # (run, kind, detail)
    seconds: float = 0.0

    def kinds(self) -> collections.Counter:
        """Failures by kind; deaths by signal by their number."""
        return collections.Counter(k if k != "signal" else f"signal {d.split()[-1]}" for _, k, d in self.failures)

    def lines(self) -> list:
        out = [f"runs {self.runs} in {self.seconds:.0f} s: task file mutated in {self.task_mutated}, "
               f"query mutated in {self.query_mutated}",
               f"task files refused (status 2, one 'error' line) {self.refused}, loaded {self.loaded}",
               "answers: " + ", ".join(f"{k} {v}" for k, v in sorted(self.answers.items())),
               f"failures: {len(self.failures)}" + "".join(f", {k} {n}" for k, n in sorted(self.kinds().items()))]
        out += [f"  run {r}: {kind}: {detail}" for r, kind, detail in self.failures[:20]]
        return out


def _limit_memory():
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_BYTES, MEMORY_BYTES))


_SPACE = re.compile(rb"[ \t\n\v\f\r]+")


def expected_replies(stdin: bytes) -> list:
    """What the line protocol answers to ``stdin``, line by line as the planner
    frames it: "result ID" per query read up to its "end", "pong" per ping, "error"
    per other command; nothing after "quit" or inside a query the input cuts off."""
    out = []
    lines = stdin.split(b"\n")
    if lines and lines[-1] == b"":
        lines.pop()
    i = 0
    while i < len(lines):
        words = _SPACE.split(lines[i].strip(b" \t\n\v\f\r"))
        i += 1
        cmd = words[0] if words else b""
        if not cmd:
            continue
        if cmd == b"quit":
            break
        if cmd == b"ping":
            out.append("pong")
        elif cmd == b"query" and len(words) > 1:
            while i < len(lines) and lines[i] != b"end":
                i += 1
            if i == len(lines):
                break
            i += 1
            out.append("result " + words[1].decode(errors="replace"))
        else:
            out.append("error")
    return out


def check_run(binary: str, task_text: str, stdin: str, rlimit: bool) -> tuple:
    """Run once; (None or (kind, detail), first stdout line, result statuses)."""
    data = stdin.encode(errors="surrogateescape")
    with tempfile.TemporaryDirectory(prefix="fuzz-planner-") as d:
        path = os.path.join(d, "task.txt")
        with open(path, "w", errors="surrogateescape") as fh:
            fh.write(task_text)
        try:
            p = subprocess.run([binary, path], input=data, capture_output=True,
                               timeout=RUN_WALL_S, preexec_fn=_limit_memory if rlimit else None)
        except subprocess.TimeoutExpired:
            return ("hang", f"no exit within {RUN_WALL_S:g} s"), "", []
    # lines as the protocol has them: split at "\n" only (str.splitlines also splits at \x1c-\x1e, \x85, ...)
    out = p.stdout.decode(errors="replace").split("\n")
    if out and out[-1] == "":
        out.pop()
    first = out[0] if out else ""
    if p.returncode < 0:
        return ("signal", f"killed by signal {-p.returncode}"), first, []
    if p.stderr:
        return ("stderr", p.stderr.decode(errors="replace")[:300]), first, []
    if p.returncode not in (0, 2, 3):
        return ("status", f"exit status {p.returncode}"), first, []
    if first.startswith("error "):
        if len(out) != 1 or p.returncode not in (2, 3):
            return ("refusal", f"status {p.returncode}, {len(out)} lines"), first, []
        return None, first, []
    if p.returncode != 0 or not first.startswith("ready 1 "):
        return ("start", f"status {p.returncode}, first line {first[:100]!r}"), first, []
    statuses = []
    expected = expected_replies(data)
    if len(out) - 1 != len(expected):
        return ("output", f"{len(out) - 1} replies to {len(expected)} commands"), first, statuses
    for line, want in zip(out[1:], expected):
        if want == "error":
            ok = line == "error expected 'query ID ...', 'ping' or 'quit'"
        elif want == "pong":
            ok = line == "pong"
        else:
            m = RESULT.match(line)
            ok = m is not None and line.startswith(want + " ")
            if m:
                statuses.append(m.group(1).split()[0])
        if not ok:
            return ("output", f"{line[:200]!r} where {want!r} was due"), first, statuses
    return None, first, statuses


def fuzz(seed: int, runs: int, seconds: float, binary: str, srcs: list, keep: str | None = None,
         rlimit: bool = True, progress=None) -> Summary:
    s = Summary()
    t0 = time.monotonic()
    for run in range(runs):
        if time.monotonic() - t0 > seconds:
            break
        rng = random.Random(f"{seed}:{run}")
        name, task, bodies = srcs[rng.randrange(len(srcs))]
        body = rng.choice(bodies)
        mode = rng.choice(["optimal", "satisficing"])
        query = f"query 1 {QUERY_OPTIONS.format(mode=mode)}\n{body}end\n"
        n = _fluents(task)
        what = rng.random()
        if what < 0.55:
            task = mutate(rng, task, n)
            s.task_mutated += 1
        if what >= 0.45:
            query = mutate(rng, query, n)
            s.query_mutated += 1
        stdin = query + "ping\nquit\n"
        failure, first, statuses = check_run(binary, task, stdin, rlimit)
        s.runs += 1
        if first.startswith("error "):
            s.refused += 1
        elif first.startswith("ready "):
            s.loaded += 1
        s.answers.update(statuses)
        if failure:
            s.failures.append((run, failure[0], f"{name}: {failure[1]}"))
            if keep:
                k = pathlib.Path(keep) / f"run-{seed}-{run}"
                k.mkdir(parents=True, exist_ok=True)
                (k / "task.txt").write_text(task, errors="surrogateescape")
                (k / "stdin.txt").write_text(stdin, errors="surrogateescape")
                (k / "failure.txt").write_text(f"{failure[0]}: {failure[1]}\n")
        if progress and s.runs % 250 == 0:
            progress(f"{s.runs} runs, {len(s.failures)} failures, {time.monotonic() - t0:.0f} s")
    s.seconds = time.monotonic() - t0
    return s


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--runs", type=int, default=1000)
    ap.add_argument("--minutes", type=float, default=10.0, help="stop starting runs after this long")
    ap.add_argument("--binary", help="the planner to fuzz (default: the installed proassist-planner)")
    ap.add_argument("--keep", help="write each failing run's inputs into a folder here")
    ap.add_argument("--no-rlimit", action="store_true", help="no address-space cap (for ASan builds)")
    args = ap.parse_args(argv)
    from proassist.planners.native.planner import planner_binary

    binary = args.binary or planner_binary()
    srcs = sources()
    print(f"# fuzz_planner seed {args.seed}, {len(srcs)} sources, binary {binary}", flush=True)
    s = fuzz(args.seed, args.runs, args.minutes * 60, binary, srcs, args.keep, not args.no_rlimit,
             progress=lambda m: print("# " + m, flush=True))
    print("\n".join(s.lines()))
    return 1 if s.failures else 0


if __name__ == "__main__":
    sys.exit(main())
