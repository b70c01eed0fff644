"""Stand-ins for a Conformant-FF binary (small shell scripts, the compatible mode's
wrapper) and a way to see whether any process a test started is still running."""

from __future__ import annotations

import os
import pathlib
import sys
import uuid

TAG = "PROASSIST_TEST_TAG"


def fake_binary(folder: pathlib.Path, script: str, name: str = "cff") -> str:
    """An executable shell script ``name`` in ``folder``."""
    path = folder / name
    path.write_text("#!/bin/sh\n" + script)
    path.chmod(0o755)
    return str(path)


def compat_wrapper(folder: pathlib.Path) -> str:
    """``PATH -o D -f P`` as Conformant-FF's command line, answered by proassist's
    compatible mode in this interpreter (the wrapper docs/cff-backend.md shows). Python
    3.11's safe path keeps the working folder's proassist/ (a checkout's, without the
    built extensions) from replacing the one the tests run."""
    return fake_binary(folder, f'export PYTHONSAFEPATH=1\nexec "{sys.executable}" -m proassist.cli conformant '
                               '--cff-output "$@"\n')


def printing(folder: pathlib.Path, stdout: str = "", stderr: str = "", code: int = 0, name: str = "cff") -> str:
    """A binary that prints ``stdout`` and ``stderr`` and exits with ``code``."""
    (folder / f"{name}.out").write_text(stdout)
    (folder / f"{name}.err").write_text(stderr)
    return fake_binary(folder, f'cat "{folder}/{name}.out"\ncat "{folder}/{name}.err" >&2\nexit {code}\n', name)


def tag_children(monkeypatch) -> str:
    """Mark every process started from now on (they inherit the environment)."""
    tag = uuid.uuid4().hex
    monkeypatch.setenv(TAG, tag)
    return tag


def running_with_tag(tag: str) -> list:
    """Pids of live (not zombie) processes whose environment carries ``tag``."""
    needle = f"{TAG}={tag}".encode()
    out = []
    for d in pathlib.Path("/proc").iterdir():
        if not d.name.isdigit() or int(d.name) == os.getpid():
            continue
        try:
            if needle not in (d / "environ").read_bytes().split(b"\0"):
                continue
            state = (d / "stat").read_text().rsplit(")", 1)[1].split()[0]
        except OSError:  # gone meanwhile, or not ours
            continue
        if state != "Z":
            out.append(int(d.name))
    return out


def plan_output(steps: list) -> str:
    """Conformant-FF's stdout for a found plan, as the issue describes it."""
    lines = ["", "ff: found legal plan as follows", ""]
    lines += [f"{'step' if i == 0 else '    '} {i:4d}: {s}" for i, s in enumerate(steps)]
    return "\n".join(lines + ["", "statistics:    0.00 seconds total time", ""])


def strict_cff(folder: pathlib.Path, parse_stack: int | None = None, max_predicates: int | None = None,
               name: str = "strict-cff") -> str:
    """The compatible mode behind the refusals a real Conformant-FF showed (issue 20):
    a goal with ``or``/``exists`` ("can't handle disjunctive goals", exit 1); with
    ``parse_stack``, a problem of that many :init entries or more ("syntax error", what
    bison's full stack looks like); with ``max_predicates``, a domain declaring more
    ("too many predicates")."""
    path = folder / name
    path.write_text(f"""#!{sys.executable}
import os, re, sys
args = sys.argv[1:]
domain, problem = args[args.index("-o") + 1], args[args.index("-f") + 1]
text = open(problem).read()
goal = text[text.index("(:goal"):]
if re.search(r"\\((or|exists)\\s", goal):
    print("\\nsorry -- this version of cff can't handle disjunctive goals.\\n")
    sys.exit(1)
init, depth, entries = text[text.index("(:init") + 6:text.index("(:goal")], 0, 0
for ch in init:
    depth += ch == "("
    entries += ch == "(" and depth == 1
    depth -= ch == ")"
if {parse_stack!r} is not None and entries >= {parse_stack!r}:
    sys.stderr.write("syntax error in line %d, ')':\\n" % (text[:text.index("(:goal")].count("\\n") - 2))
    sys.exit(1)
decl = open(domain).read()
preds = decl[decl.index("(:predicates"):].split("\\n", 1)[0].count("(") - 1
if {max_predicates!r} is not None and preds > {max_predicates!r}:
    print("\\ntoo many predicates! increase MAX_PREDICATES (currently {max_predicates})\\n")
    sys.exit(1)
os.execv(sys.executable, [sys.executable, "-m", "proassist.cli", "conformant", "--cff-output"] + args)
""")
    path.chmod(0o755)
    return str(path)


def capturing(folder: pathlib.Path, capture: pathlib.Path, then: str | None = None, name: str = "capture") -> str:
    """A binary that keeps each domain/problem pair it is given as ``capture/N/d``,
    ``capture/N/p`` (N = 0, 1, ...), then runs ``then`` on them, or answers "proven
    unsolvable" without one."""
    capture.mkdir(exist_ok=True)
    answer = (f'exec "{then}" "$@"' if then else
              'echo; echo "best first search space empty! problem proven unsolvable."; echo; echo "statistics:"')
    return fake_binary(folder, f"""n=$(ls "{capture}" | wc -l)
mkdir "{capture}/$n" && cp "$2" "{capture}/$n/d" && cp "$4" "{capture}/$n/p"
{answer}
""", name)


def init_entries(problem_text: str) -> list:
    """The top-level entries of a problem's :init, each as one normalised line."""
    from proassist.pddl.sexpr import parse_sexprs

    tree = parse_sexprs(problem_text)
    for sec in tree[0][2:]:
        if sec and sec[0] == ":init":
            items = list(sec[1:])
            if len(items) == 1 and items[0] and items[0][0] == "and":  # the IPC format's (:init (and ...))
                items = list(items[0][1:])
            return [_flat(x) for x in items]
    return []


def _flat(node) -> str:
    return "(" + " ".join(_flat(x) for x in node) + ")" if isinstance(node, list) else str(node)
