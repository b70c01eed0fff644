#!/usr/bin/env python3
"""Copy the problems and H's domain of pddl/usar and pddl/driverlog into the
paper-style folders pddl/usar-paper and pddl/driverlog-paper (deterministic).

The paper-style folders differ from the token-style ones only in
robot-domain.pddl (docs/semantics.md, "Two ways to write H's view of an action").
`proassist solve` and `batch` find the domains next to a problem, so each folder
needs its own copy of the problems and of the human domain; this script writes
them, each with a first line naming its source, so that they cannot drift
(tests/test_paper_domains.py checks the committed files are its output).

Usage: python3 scripts/gen_paper_problems.py [PDDL_DIR]   (default: pddl/ next to this script)
"""

from __future__ import annotations

import pathlib
import sys

FOLDERS = (("usar", "usar-paper"), ("driverlog", "driverlog-paper"))
OWN = "robot-domain.pddl"  # the one file each paper-style folder writes by hand


def header(source: str) -> str:
    return f"; Copied from pddl/{source} by scripts/gen_paper_problems.py -- edit that file, not this one.\n"


def copies(src: pathlib.Path, name: str) -> dict:
    """file name -> text for one paper-style folder, from its token-style folder ``src``."""
    out = {}
    for f in sorted(src.glob("*.pddl")):
        if f.name != OWN:
            out[f.name] = header(f"{name}/{f.name}") + f.read_text()
    return out


def main(argv: list) -> int:
    root = pathlib.Path(argv[1]) if len(argv) > 1 else pathlib.Path(__file__).resolve().parent.parent / "pddl"
    source = pathlib.Path(__file__).resolve().parent.parent / "pddl"
    for token, paper in FOLDERS:
        dest = root / paper
        dest.mkdir(parents=True, exist_ok=True)
        wanted = copies(source / token, token)
        for stale in dest.glob("*.pddl"):
            if stale.name != OWN and stale.name not in wanted:
                stale.unlink()
        for name, text in wanted.items():
            (dest / name).write_text(text)
        print(f"wrote {len(wanted)} files to {dest}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
