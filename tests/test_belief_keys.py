"""The reference planner's compact storage: beliefs as packed state numbers
(planners/belief_keys.py), bounded memos of functions of states (planners/memo.py) and
the kept successors (planners/belief_space.py)."""

from __future__ import annotations

import itertools

import pytest
from conftest import BENCH, needs_shared
from helpers import bfs_length, cff_files, grounded, reachable_beliefs

from proassist.planners import SOLVED, Limits
from proassist.planners.reference import belief_space
from proassist.planners.reference import planner as reference
from proassist.planners.reference.belief_keys import BeliefKeys
from proassist.planners.reference.memo import StateMemo
from proassist.planners.reference.planner import ReferencePlanner
from proassist.planners.reference.symmetry import Symmetries


@needs_shared
@pytest.mark.parametrize("inst", ["blocksworld/ipc08-blocks-3", "uts/uts_k-04", "dispose/dispose-03-01"])
def test_keys_are_equal_exactly_for_equal_beliefs_and_give_the_belief_back(inst):
    _, ct, ib = grounded(*cff_files(BENCH / inst))
    beliefs = reachable_beliefs(ct.task, ib.states(), 150, seed=2)
    keys = BeliefKeys()
    keyed = [keys.key(b) for b in beliefs]
    assert [keys.belief(k) for k in keyed] == beliefs
    for (b1, k1), (b2, k2) in itertools.combinations(zip(beliefs, keyed), 2):
        assert (k1 == k2) == (b1 == b2)
    assert len(set(keyed)) == len(set(beliefs)) < len(beliefs)  # the walks do meet beliefs again
    assert len(keys.states) == len(set().union(*beliefs))  # each state numbered once


def test_state_memo_is_the_function_and_starts_again_at_its_limit():
    calls = []

    def square(s):
        calls.append(s)
        return s * s

    memo = StateMemo(square, limit=3)
    assert [memo[s] for s in (2, 3, 2, 4, 3)] == [4, 9, 4, 16, 9]
    assert calls == [2, 3, 4]  # each computed once while kept
    assert memo[5] == 25 and len(memo) == 1  # the fourth state: it started again
    assert [memo[s] for s in (2, 5)] == [4, 25] and calls == [2, 3, 4, 5, 2]


@needs_shared
@pytest.mark.parametrize("pure", ["1", "0"])
@pytest.mark.parametrize("inst", ["blocksworld/ipc08-blocks-2", "uts/uts_k-02", "dispose/dispose-02-01"])
def test_optimum_does_not_depend_on_the_kept_successors(inst, pure, monkeypatch):
    """States' successors are kept up to SUCCESSORS (belief_space.py); with room for one
    only, the planner still finds the breadth-first optimum, compiled or not."""
    monkeypatch.setattr(belief_space, "SUCCESSORS", 1)
    monkeypatch.setenv("PROASSIST_PURE_PYTHON", pure)
    _, ct, ib = grounded(*cff_files(BENCH / inst))
    r = ReferencePlanner(ct.task, Limits(time_s=30)).solve(ib.states())
    assert r.status == SOLVED and r.cost == bfs_length(ct.task, ib.states())


@needs_shared
@pytest.mark.parametrize("inst", ["uts/uts_k-04", "bt/bomb_b5-t5", "safe/safe_safe-10"])
def test_kept_representatives_change_nothing(inst, monkeypatch):
    """A successor met again takes its greedy representative from REPRESENTATIVES' keep;
    the representative is a function of the belief, so with room for one only the
    search expands the same beliefs and finds the same plan."""
    _, ct, ib = grounded(*cff_files(BENCH / inst))
    assert not Symmetries(ct.task).whole_group  # the greedy representatives, which are kept
    runs = []
    for room in (reference.REPRESENTATIVES, 1):
        monkeypatch.setattr(reference, "REPRESENTATIVES", room)
        r = ReferencePlanner(ct.task, Limits(time_s=60)).solve(ib.states())
        runs.append((r.status, r.cost, r.plan, r.stats["expanded"]))
    assert runs[0] == runs[1] and runs[0][0] == SOLVED
