"""A short seeded run of scripts/fuzz_planner.py: mutated task files and queries
never crash, hang or confuse the native planner (the long run's counts are in
docs/reliability.md); and the fuzzer itself notices a planner that does."""

from __future__ import annotations

import pathlib
import stat
import sys

import pytest

REPO = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "scripts"))
import fuzz_planner  # noqa: E402

from proassist.planners.native.planner import planner_binary  # noqa: E402

BENCH_SOURCES = ["bt/bomb_b5-t1", "cube/cube_d3-g2", "emptyroom/emptyroom_d4-g2", "ring/ring2_r2",
                 "logistics/logistics_p-p2-2-2"]


@pytest.fixture(scope="module")
def sources():
    # without the benchmark data, bundled MA-COPP problems stand in for the bench ones
    bundled = [REPO / "tests" / "data" / "macopp-toy" / "problem.pddl", REPO / "pddl" / "usar" / "p01.pddl",
               REPO / "pddl" / "driverlog" / "p01.pddl", REPO / "pddl" / "usar" / "running-example.pddl"]
    return fuzz_planner.sources(BENCH_SOURCES, bundled)


def test_two_hundred_mutated_inputs_are_all_answered_or_refused_cleanly(sources, tmp_path):
    s = fuzz_planner.fuzz(seed=0, runs=200, seconds=60, binary=planner_binary(), srcs=sources, keep=str(tmp_path))
    assert s.runs == 200, s.lines()
    assert s.failures == [], "\n".join(s.lines())
    # the run reached both readers and the search, or it proves little
    assert s.refused >= 40 and s.loaded >= 40, s.lines()
    assert s.answers["failed"] >= 10 and s.answers["solved"] + s.answers["unsolvable"] >= 5, s.lines()


def test_same_seed_same_inputs(sources):
    a = fuzz_planner.fuzz(seed=3, runs=15, seconds=60, binary=planner_binary(), srcs=sources)
    b = fuzz_planner.fuzz(seed=3, runs=15, seconds=60, binary=planner_binary(), srcs=sources)
    assert (a.refused, a.loaded, a.answers) == (b.refused, b.loaded, b.answers)


def _fake(tmp_path, body: str) -> str:
    path = tmp_path / "fake-planner"
    path.write_text("#!/bin/sh\n" + body + "\n")
    path.chmod(path.stat().st_mode | stat.S_IXUSR)
    return str(path)


@pytest.mark.parametrize("body, kind", [
    ("kill -SEGV $$", "signal"),
    ("echo 'error bad'; echo more; exit 2", "refusal"),
    ("echo 'ready 1 fluents=1 actions=1'; exit 0", "output"),  # no answers at all
    ("echo oops >&2; exit 2", "stderr"),
    ("exit 7", "status"),
])
def test_the_fuzzer_reports_a_planner_that_misbehaves(sources, tmp_path, body, kind):
    s = fuzz_planner.fuzz(seed=0, runs=3, seconds=30, binary=_fake(tmp_path, body), srcs=sources)
    assert s.failures and {k for _, k, _ in s.failures} == {kind}, s.failures


def test_a_hang_is_reported(sources, tmp_path, monkeypatch):
    monkeypatch.setattr(fuzz_planner, "RUN_WALL_S", 0.5)
    s = fuzz_planner.fuzz(seed=0, runs=1, seconds=30, binary=_fake(tmp_path, "exec sleep 5"), srcs=sources)
    assert [k for _, k, _ in s.failures] == ["hang"]


def test_framing_matches_the_line_protocol():
    replies = fuzz_planner.expected_replies(b"ping\nbogus\n\nquery 4 x\nstates 1\nend\nquery\nquery 5\n1\nquit\nping\n")
    assert replies == ["pong", "error", "result 4", "error"]  # query 5 never ends: the input closes inside it
    # bytes such as \x1d are no space to the planner (C's isspace): they stay inside the ID
    assert fuzz_planner.expected_replies(b"query 1\x1dm\nstates 1\n1\nend\n") == ["result 1\x1dm"]
