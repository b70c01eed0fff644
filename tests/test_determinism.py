"""Same seed, same answer — also across interpreter runs with different string hashing."""

from __future__ import annotations

import json
import os
import subprocess
import sys

from conftest import REPO


def _solve(hashseed: str, planner: str) -> dict:
    env = dict(os.environ, PYTHONHASHSEED=hashseed)
    out = subprocess.run(
        [sys.executable, "-m", "proassist.cli", "solve", str(REPO / "pddl" / "usar" / "study1-legible.pddl"),
         "--iterations", "1500", "--planner", planner, "--json"],
        env=env, capture_output=True, text=True, timeout=300,
    )
    rec = json.loads(out.stdout)
    rec.pop("time_s")
    return rec


def test_solve_is_reproducible_across_hash_seeds():
    for planner in ("reference", "native"):
        assert _solve("1", planner) == _solve("2", planner)
