"""What ``solve --exact`` certifies with each planner (search/certificate.py): the
exhaustive search's J is the optimum only with an optimal planner whose every query
was answered."""

from __future__ import annotations

import json

from cff_fakes import compat_wrapper, fake_binary
from click.testing import CliRunner
from conftest import REPO

from proassist.cli import main

TOY = str(REPO / "tests" / "data" / "toy" / "p.pddl")


def run(*args):
    return CliRunner().invoke(main, [str(a) for a in args], catch_exceptions=False)


def test_exact_with_a_satisficing_planner_is_exhaustive_but_not_certified(tmp_path):
    r = run("solve", TOY, "--exact", "--planner", "cff", "--cff", compat_wrapper(tmp_path), "--json")
    rec = json.loads(r.stdout)
    assert rec["exhaustive"] is True and rec["certified"] is False
    assert "cff" in rec["certificate"] and "not optimal" in rec["certificate"]
    text = run("solve", TOY, "--exact", "--planner", "cff", "--cff", compat_wrapper(tmp_path)).stdout
    assert "certified optimal" not in text.replace("not certified", "") and "not optimal" in text
    for planner in ("reference", "native"):
        rec = json.loads(run("solve", TOY, "--exact", "--planner", planner, "--json").stdout)
        assert rec["certified"] is True and rec["exhaustive"] is True and planner in rec["certificate"]


def test_exact_with_unanswered_queries_is_not_certified(tmp_path):
    """A node whose query got no answer counted as failed: it might have been the best."""
    good = compat_wrapper(tmp_path)
    # answers H's unassisted problem (the first query), then nonsense for every node
    mixed = fake_binary(tmp_path, f'if [ -e "{tmp_path}/once" ]; then echo "%% nonsense %%"; exit 0; fi\n'
                                  f'touch "{tmp_path}/once"\nexec "{good}" "$@"\n', name="mixed")
    rec = json.loads(run("solve", TOY, "--exact", "--planner", "cff", "--cff", mixed, "--json").stdout)
    assert rec["exhaustive"] is True and rec["certified"] is False
    assert rec["stats"]["planner_limits"] > 0 and "got no answer" in rec["certificate"]
