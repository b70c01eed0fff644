"""Completions (search/completion.py): the answers they add are valid, reach optima
computed by hand where the tree alone does not, and never change the tree."""

from __future__ import annotations

import pytest
from conftest import REPO

from proassist.runs.config import SolveConfig
from proassist.runs.solve import SolveSession, run_solve
from proassist.search.completion import revealing, targets
from proassist.search.params import SearchParams

USAR = REPO / "pddl" / "usar"
DRIVERLOG = REPO / "pddl" / "driverlog"


def _j(path, **search) -> float | None:
    rec = run_solve(str(path), config=SolveConfig(search=SearchParams(**search)))
    assert rec["status"] == "none" or rec["valid"]  # every printed plan went through the validator
    return rec["objective"]


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_the_running_example_reaches_its_optimum_from_a_small_tree(seed):
    # J = 4 (k = 6, C_H = 2) is the certified optimum at α = 0.5 (docs/usar.md works it out:
    # fetch both items, show the wagon, leave the extinguisher in E); 100 iterations of the
    # tree alone find no valid plan, the side goal's completion from a helping node does
    assert _j(USAR / "running-example.pddl", iterations=100, seed=seed, complete=False) is None
    assert _j(USAR / "running-example.pddl", iterations=100, seed=seed) == 4.0


def test_r_doing_hs_work_reaches_the_hand_computed_optimum():
    # Driverlog p03 at α = 0: R fetches both packages and unloads them at H's post, so H
    # has nothing left to do (k = 6, C_H = 0, docs/driverlog.md): J = 0
    assert _j(DRIVERLOG / "p03.pddl", iterations=200, seed=1, alpha=0.0, complete=False) == 4.0
    assert _j(DRIVERLOG / "p03.pddl", iterations=200, seed=1, alpha=0.0) == 0.0


@pytest.mark.parametrize("compiled", [True, False])
def test_completions_change_no_node_of_the_tree(compiled):
    with SolveSession(str(USAR / "p02.pddl")) as s:
        trees = []
        for complete in (False, True):
            search = s.mcts(SearchParams(iterations=600, complete=complete), compiled=compiled)
            root = search.tree() if compiled else search.root
            trees.append([(n.state, n.belief, n.k, n.visits, n.utility) for n in root.walk()])
        assert trees[0] == trees[1]


@pytest.mark.parametrize("path, alpha", [(USAR / "p02.pddl", 0.5), (USAR / "p04.pddl", 0.25),
                                         (DRIVERLOG / "p02.pddl", 0.25), (DRIVERLOG / "p04.pddl", 0.5)])
def test_an_answer_never_gets_worse(path, alpha):
    without = _j(path, iterations=1500, alpha=alpha, complete=False)
    with_ = _j(path, iterations=1500, alpha=alpha)
    assert with_ is not None and (without is None or with_ <= without)


def test_the_targets_and_the_revealing_acts():
    with SolveSession(str(USAR / "running-example.pddl")) as s:
        inst = s.inst
        _, side, help_terms = targets(inst)
        assert side is not None and help_terms is None  # R cannot hold a medkit for H
        shown = [ra.name for ra in inst.robot if revealing(ra)]
        assert shown == ["(show-wagon)"]  # inspect leaves the state as it is, but H sees only a token
    with SolveSession(str(DRIVERLOG / "p03.pddl")) as s:
        _, side, help_terms = targets(s.inst)
        fluents = s.inst.task.fluents
        assert side is None and {fluents[i] for i in help_terms[0]} == {"(at package1 s1)", "(at package2 s1)"}
        assert all(ra.name.startswith("(report-location") for ra in s.inst.robot if revealing(ra))
