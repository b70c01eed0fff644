"""The CLI fuzzer (scripts/fuzz_cli.py): a short seeded run in which no input may
give a traceback, exit 70, an undocumented exit, a hang, JSON that is not JSON or
anything left behind; and the fuzzer's own checks, on runs that break each rule."""

from __future__ import annotations

import importlib.util
import random

import pytest

from conftest import REPO, needs_shared

spec = importlib.util.spec_from_file_location("fuzz_cli", REPO / "scripts" / "fuzz_cli.py")
fuzz_cli = importlib.util.module_from_spec(spec)
spec.loader.exec_module(fuzz_cli)

RUNS = 300


@pytest.fixture(scope="module")
def short_run():
    return fuzz_cli.fuzz(seed=0, runs=RUNS, minutes=2.0, limit_s=2.0, memory_gib=1.0, hang_s=30.0)


@needs_shared
def test_a_short_fuzz_run_finds_nothing(short_run):
    assert short_run["failures"] == 0, short_run["failed"][:5]
    assert short_run["runs"] >= 150  # the minutes' bound may cut a loaded machine's run short, not to nothing
    assert set(short_run["by_command"]) >= {"conformant", "solve", "validate", "evaluate", "validate-conformant"}
    exits = short_run["by_exit"]
    assert exits["2"] >= short_run["runs"] // 2 and exits["0"] >= 10  # mostly refused, some still answered


def test_the_same_seed_gives_the_same_inputs(tmp_path):
    class Base:  # what make_case reads of the base inputs, without running anything
        conformant = [tmp_path]
        long, limit = tmp_path, 1.0
        plans = {tmp_path: "(a)\n"}
        results = tmp_path / "results.jsonl"
        joint = {p: '{"robot_plan": ["(a)"], "human_plan": ["(b)"], "alpha": 0.5}' for p in fuzz_cli.MACOPP}

        def limits(self, command):
            return ["--time-limit", "1"]

    for name in ("domain.pddl", "problem.pddl"):
        (tmp_path / name).write_text("(define (problem p) (:domain d) (:objects a b - t) (:init (p a)) (:goal (p b)))")
    Base.results.write_text('{"problem": "x", "alpha": 0.5, "seed": 0, "status": "found"}\n')

    calls = []

    def cases(seed):
        out = []
        calls.append(seed)
        for i in range(40):
            folder = tmp_path / f"{len(calls)}-{i}"
            folder.mkdir()
            case = fuzz_cli.make_case(random.Random(f"{seed}:{i}"), Base(), folder)
            files = sorted((p.name, p.read_bytes() if p.is_file() else p.is_dir()) for p in folder.iterdir())
            out.append((case["mutation"], [a.replace(str(folder), "RUN") for a in case["argv"]], files))
        return out

    assert cases(7) == cases(7) and cases(7) != cases(8)


def ended(code, stdout="", stderr="", left_running=0, left_files=()):
    return {"exit": code, "wall": 0.1, "stdout": stdout, "stderr": stderr, "left_running": left_running,
            "left_files": list(left_files)}


@pytest.mark.parametrize("result, why", [
    (ended(70, stderr="internal error: KeyError"), "exit 70"),
    (ended(2, stderr="Traceback (most recent call last):\n  ..."), "traceback"),
    (ended(None), "hang"),
    (ended(-11), "killed by SIGSEGV"),
    (ended(9, stderr="x"), "undocumented exit 9"),
    (ended(143, stderr="x"), "exit 143 without its signal"),  # no signal was sent
    (ended(2), "exit 2 without a message"),
    (ended(0, stdout='{"cost": Infinity}'), "--json: not strict JSON"),
    (ended(0, stdout='{"a": 1}\n{"a": 2}'), "--json: not strict JSON"),
    (ended(3, stdout='{"reason": "x"}'), "--json: no status on exit 3"),
    (ended(0, stdout="{}", left_running=2), "2 processes left running"),
    (ended(0, stdout="{}", left_files=["proassist-native-x"]), "left in TMPDIR: proassist-native-x"),
])
def test_each_rule_is_a_failure(result, why):
    found = fuzz_cli.failures_of({"json": True}, result)
    assert any(f.startswith(why) for f in found), found


def test_a_run_that_holds_is_not_a_failure():
    term = {"json": False, "signal": (15, 0.5)}
    assert fuzz_cli.failures_of(term, ended(143, "", "interrupted (SIGTERM)")) == []
    assert fuzz_cli.failures_of(term, ended(0, "", "")) == []  # it finished first
    assert fuzz_cli.failures_of(term, ended(130, "", "x")) == ["exit 130 without its signal"]
    assert fuzz_cli.failures_of({"json": True}, ended(2, '{"status": "error", "reason": "x"}', "p.pddl:1:2: x")) == []
    assert fuzz_cli.failures_of({"json": False}, ended(3, "", "limit: x")) == []
    unchecked = '{"valid": null, "validation": "not finished within ..."}'  # evaluate's record has no status
    assert fuzz_cli.failures_of({"json": True}, ended(3, unchecked, "")) == []


def test_the_child_reports_a_hang_and_a_crash(tmp_path, monkeypatch):
    """Through run_child itself: a command that never ends is killed after hang_s, one
    that raises prints its traceback, and both are failures."""
    import click

    @click.command("sleep-forever")
    def forever():
        import time
        while True:
            time.sleep(0.05)

    @click.command("crash")
    def crash():
        raise KeyError("boom")

    from proassist.cli import main
    monkeypatch.setitem(main.commands, "sleep-forever", forever)
    monkeypatch.setitem(main.commands, "crash", crash)
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    hung = fuzz_cli.run_child(["sleep-forever"], tmp_path / "a", hang_s=1.0)
    assert hung["exit"] is None and "hang" in fuzz_cli.failures_of({"json": False}, hung)
    crashed = fuzz_cli.run_child(["crash"], tmp_path / "b", hang_s=30.0)
    assert crashed["exit"] == 70 and "traceback" in fuzz_cli.failures_of({"json": False}, crashed)
