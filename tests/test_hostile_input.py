"""The reproductions of issue 23 (a fuzz and a sweep of hostile input): each gives a
documented exit code and a clear message, never exit 70 or a traceback, and
``--json`` prints strict JSON on every exit."""

from __future__ import annotations

import csv
import json
import os
import subprocess
import sys

import pytest
from click.testing import CliRunner

from proassist.cli import exits, main

from conftest import BENCH, REPO, needs_shared

BOMB = BENCH / "bt" / "bomb_b5-t1" if BENCH else None  # read by the tests that need the data only
TOY = str(REPO / "tests" / "data" / "toy" / "p.pddl")
USAR = REPO / "pddl" / "usar"


def run(*args):
    return CliRunner().invoke(main, [str(a) for a in args], catch_exceptions=False)


def strict(text: str):
    """``text`` as JSON, refusing NaN and Infinity as RFC 8259 does."""
    def refuse(name):
        raise AssertionError(f"{name} in JSON output")

    return json.loads(text, parse_constant=refuse)


# ------------------------------------------------------------------ options (D2, D15)
@pytest.mark.parametrize("args, says", [
    (["--time-limit", "1e300"], "--time-limit: must be ≤ 1e+06"),
    (["--time-limit", "inf"], "--time-limit: expected a finite number"),
    (["--time-limit", "0"], "--time-limit: must be > 0"),
    (["--time-limit", "nan"], "--time-limit: expected a finite number"),
    (["--time-limit", "-1"], "--time-limit: must be > 0"),
    (["--memory-limit", "inf"], "--memory-limit: expected a finite number"),
    (["--memory-limit", "1e30"], "--memory-limit: must be ≤ 1.04858e+06"),
    (["--memory-limit", "nan"], "--memory-limit: expected a finite number"),
    (["--memory-limit", "1e-320"], "--memory-limit: must be 0 (none) or at least 0.1"),  # the fuzzer's: exit 70
    (["--max-belief", "-1"], "--max-belief: must be ≥ 1"),
    (["--max-belief", "99999999999999999999999"], "--max-belief: must be ≤ 2.14748e+09"),
    (["--workers", "100000"], "--workers: must be ≤ 64"),
])
@needs_shared
def test_conformant_options_out_of_range_exit_2(args, says):
    r = run("conformant", BOMB / "domain.pddl", BOMB / "problem.pddl", *args)
    assert r.exit_code == exits.BAD_INPUT and says in r.stderr, r.stderr


@pytest.mark.parametrize("args, says", [
    (["--query-time-limit", "1e300"], "--query-time-limit: must be ≤ 1e+06"),
    (["--budget", "3000000000"], "--budget: must be ≤ 2.14748e+09"),
    (["--iterations", "1" + "0" * 400], "--iterations: must be ≤ 2.14748e+09, got 100000000000… (401 digits)"),
    (["--failure-cost", "1e300"], "--failure-cost: must be ≤ 1e+09"),
    (["--epsilon", "-1"], "--epsilon: must be > 0"),
    (["--query-time-limit", "inf"], "--query-time-limit: expected a finite number"),
    (["--alpha", "nan"], "--alpha: expected a finite number"),
    (["--alpha", "inf"], "--alpha: expected a finite number"),
    (["--alpha", "2"], "--alpha: must be ≤ 1"),
    (["--alpha", "-1"], "--alpha: must be ≥ 0"),
    (["--workers", "100000"], "--workers: must be ≤ 64"),
    (["--memory-limit", "nan"], "--memory-limit: expected a finite number"),
    (["--run-time-limit", "-1"], "--run-time-limit: must be > 0"),
])
def test_solve_options_out_of_range_exit_2(args, says):
    r = run("solve", TOY, *args)
    assert r.exit_code == exits.BAD_INPUT and says in r.stderr, r.stderr


@pytest.mark.parametrize("alphas", ["nan", "inf", "0.5,-inf", "1e400"])
def test_batch_alpha_lists_refuse_what_is_not_finite(tmp_path, alphas):
    """D5: a NaN α passed batch's [0, 1] check, and since NaN never equals itself each
    rerun appended the run again; the results file is not even made now."""
    out = tmp_path / "n.jsonl"
    r = run("batch", TOY, "--alpha", alphas, "-m", "50", "--out", out)
    assert r.exit_code == exits.BAD_INPUT and "finite" in r.stderr and not out.exists()


def test_batch_seed_ranges_are_bounded(tmp_path):
    r = run("batch", TOY, "--seeds", "0-100000000000", "--out", tmp_path / "r.jsonl")
    assert r.exit_code == exits.BAD_INPUT and "more than 10000 values" in r.stderr


# -------------------------------------------------------------- strict JSON (D4, D8)
def test_a_cost_that_would_overflow_is_refused_where_it_is_written(write):
    """D4: a cost of 1e308 made a two-step plan cost inf, printed "cost": Infinity (and
    the native planner took the overflow for a dead end)."""
    dom = write("d.pddl", "(define (domain d) (:requirements :action-costs) (:predicates (p) (q))\n"
                " (:functions (total-cost))\n"
                " (:action a :effect (and (p) (increase (total-cost) 1e308)))\n"
                " (:action b :precondition (p) :effect (and (q) (increase (total-cost) 1e308))))")
    prob = write("p.pddl", "(define (problem x) (:domain d) (:init) (:goal (q)) (:metric minimize (total-cost)))")
    r = run("conformant", dom, prob, "--json")
    col = open(dom).read().splitlines()[2].index("1e308") + 1
    assert r.exit_code == exits.BAD_INPUT
    assert r.stderr.startswith(f"{dom}:3:{col}: action costs must be at most 1e290")
    assert strict(r.stdout) == {"status": "error", "reason": r.stderr.strip()}
    ok = run("conformant", write("d2.pddl", open(dom).read().replace("1e308", "1e15")), prob, "--json",
             "--planner", "reference")
    assert ok.exit_code == exits.OK and strict(ok.stdout)["cost"] == 2e15  # the two actions, exactly


def test_solve_json_on_a_limit_is_an_object_with_the_reason():
    """D8: `solve --json` printed nothing when H's unassisted problem hit the limit."""
    r = run("solve", USAR / "p09.pddl", "--json", "--query-time-limit", "0.001")
    assert r.exit_code == exits.LIMIT
    rec = strict(r.stdout)
    assert rec["status"] == "limit" and "H's unassisted problem: limit" in rec["reason"]
    assert rec["robot_plan"] == [] and rec["valid"] is False  # every key of the record, empty


def test_bad_input_under_json_is_a_json_object(write):
    r = run("solve", write("p.pddl", "(define (problem"), "--json",
            "--robot-domain", USAR / "robot-domain.pddl", "--human-domain", USAR / "human-domain.pddl")
    assert r.exit_code == exits.BAD_INPUT and strict(r.stdout)["status"] == "error"


# ------------------------------------------------------------------ I/O errors (D10)
@needs_shared
def test_plan_out_to_a_full_device_exits_74_and_the_plan_is_printed():
    r = run("conformant", BOMB / "domain.pddl", BOMB / "problem.pddl", "--json", "--plan-out", "/dev/full")
    assert r.exit_code == exits.IO_ERROR and "/dev/full: cannot write: No space left on device" in r.stderr
    assert len(strict(r.stdout)["plan"]) == 9  # the plan was not lost with the file


@needs_shared
def test_outputs_through_a_file_exit_74(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("")
    r = run("conformant", BOMB / "domain.pddl", BOMB / "problem.pddl", "--plan-out", blocker / "x.plan")
    assert r.exit_code == exits.IO_ERROR and "Not a directory" in r.stderr and "(dunk bomb1 toilet1)" in r.stdout
    r = run("solve", TOY, "-m", "50", "--dump-problems", blocker / "dump")
    assert r.exit_code == exits.IO_ERROR and "Not a directory" in r.stderr
    r = run("solve", TOY, "-m", "50", "--dump-problems", "/dev/full")
    assert r.exit_code == exits.IO_ERROR and "/dev/full: cannot write: it exists and is not a folder" in r.stderr


@needs_shared
@pytest.mark.skipif(os.geteuid() == 0, reason="root writes into read-only folders")
def test_outputs_into_a_read_only_folder_exit_74(tmp_path, results_file):
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o555)
    r = run("report", results_file, "--out", ro / "rep")
    assert r.exit_code == exits.IO_ERROR and "Permission denied" in r.stderr
    r = run("conformant", BOMB / "domain.pddl", BOMB / "problem.pddl", "--plan-out", ro / "x.plan")
    assert r.exit_code == exits.IO_ERROR and "(dunk bomb1 toilet1)" in r.stdout


@needs_shared
def test_stdout_on_a_full_disk_exits_74_without_a_traceback():
    for args in (["--json"], []):
        with open("/dev/full", "w") as full:
            p = subprocess.run([sys.executable, "-m", "proassist", "conformant", str(BOMB / "domain.pddl"),
                                str(BOMB / "problem.pddl"), *args], stdout=full, stderr=subprocess.PIPE, text=True)
        assert p.returncode == exits.IO_ERROR
        assert p.stderr == "error: standard output: cannot write: No space left on device\n"


# --------------------------------------------------------- devices and FIFOs (D12)
def test_a_device_as_the_results_file_is_refused_without_reading_it():
    r = run("batch", TOY, "--out", "/dev/zero")
    assert r.exit_code == exits.BAD_INPUT and "/dev/zero: not a regular file" in r.stderr


@needs_shared
def test_a_fifo_as_a_problem_is_refused_not_waited_on(tmp_path):
    fifo = tmp_path / "p.pddl"
    os.mkfifo(fifo)
    p = subprocess.run([sys.executable, "-m", "proassist", "conformant", str(BOMB / "domain.pddl"), str(fifo)],
                       capture_output=True, text=True, timeout=60)
    assert p.returncode == exits.BAD_INPUT and "not a regular file" in p.stderr


# ------------------------------------------------------------ results lines (D11)
@pytest.fixture(scope="module")
def results_file(tmp_path_factory):
    out = tmp_path_factory.mktemp("results") / "r.jsonl"
    assert run("batch", TOY, "--seeds", "0,1", "-m", "200", "--out", out).exit_code == exits.OK
    return out


@pytest.mark.parametrize("line, why", [
    ('{"problem": "x"}', "no 'alpha'"),
    ('{"problem": "x", "alpha": "0.5", "seed": 0, "status": "found"}', "'alpha' must be a number in [0, 1]"),
    ('{"problem": "x", "alpha": 0.5, "seed": 1.5, "status": "found"}', "'seed' must be a whole number"),
    ('{"problem": "x", "alpha": NaN, "seed": 0, "status": "found"}', "not JSON (NaN is not JSON)"),
    ('{"problem": "x", "alpha": 0.5, "seed": 0, "status": "found", "k": "3"}', "'k' must be a number or null"),
    ('{"problem": "x", "alpha": 0.5, "seed": 0, "status": "found", "size": [1]}', "'size' must be an object"),
    ('{"problem": 7, "alpha": 0.5, "seed": 0, "status": "found"}', "'problem' and 'status' must be strings"),
    ('[1, 2]', "not a JSON object"),
])
def test_malformed_result_lines_exit_2_with_file_and_line(tmp_path, results_file, line, why):
    path = tmp_path / "r.jsonl"
    good = results_file.read_text()
    path.write_text(good + line + "\n" + good)
    where = f"{path}:{good.count(chr(10)) + 1}: not a result line of proassist batch: {why}"
    for r in (run("report", path, "--out", tmp_path / "rep"), run("batch", TOY, "-m", "200", "--out", path)):
        assert r.exit_code == exits.BAD_INPUT and where in r.stderr, r.stderr


# ------------------------------------------------------------- locations (D13)
def test_an_empty_initial_belief_points_at_its_section(write):
    dom = write("d.pddl", "(define (domain d) (:predicates (a) (b)) (:action x :effect (a)))")
    prob = write("p.pddl", "(define (problem q) (:domain d)\n  (:init (unknown (a)) (unknown (b))\n"
                 "    (oneof (a) (b)) (or (not (a))) (or (not (b))))\n  (:goal (a)))")
    r = run("conformant", dom, prob)
    assert r.exit_code == exits.BAD_INPUT
    assert r.stderr == f"{prob}:2:3: the initial belief is empty: its constraints contradict each other\n"


def test_human_init_that_contradicts_itself_points_at_human_init(write):
    folder = os.path.dirname(TOY)
    text = open(TOY).read().replace("(oneof (at medkit a) (at medkit b))",
                                    "(oneof (at medkit a) (at medkit b)) (or (not (at medkit a)))\n"
                                    "   (or (not (at medkit b)))")
    r = run("solve", write("p.pddl", text), "--robot-domain", os.path.join(folder, "robot-domain.pddl"),
            "--human-domain", os.path.join(folder, "human-domain.pddl"))
    line = text[:text.index("(:human-init")].count("\n") + 1
    assert r.exit_code == exits.BAD_INPUT and f"p.pddl:{line}:3: the initial belief is empty" in r.stderr


@needs_shared
def test_unreadable_files_get_no_made_up_position(tmp_path):
    r = run("conformant", BOMB / "domain.pddl", tmp_path / "none.pddl")
    assert r.exit_code == exits.BAD_INPUT
    assert r.stderr == f"error: {tmp_path / 'none.pddl'}: cannot read file: No such file or directory\n"
    r = run("conformant", BOMB / "domain.pddl", tmp_path)
    assert r.exit_code == exits.BAD_INPUT and ":0:0:" not in r.stderr


# ----------------------------------------------------- names in the report (D14)
def test_report_quotes_formulas_in_csv_and_keeps_markdown_rows_whole(tmp_path, monkeypatch):
    for name in ("robot-domain.pddl", "human-domain.pddl"):
        (tmp_path / name).write_text((REPO / "tests" / "data" / "toy" / name).read_text())
    hostile = '=HYPERLINK("evil","y")\nsecond | line.pddl'  # given relative: the run's key as is
    (tmp_path / hostile).write_text(open(TOY).read())
    monkeypatch.chdir(tmp_path)
    assert run("batch", hostile, "-m", "200", "--out", "r.jsonl").exit_code == exits.OK
    r = run("report", "r.jsonl", "--out", "rep")
    assert r.exit_code == exits.OK, r.stderr
    with open(tmp_path / "rep" / "results.csv", newline="") as fh:
        row = list(csv.DictReader(fh))[0]
    assert row["problem"] == "'" + hostile  # a spreadsheet shows it as text
    page = (tmp_path / "rep" / "report.md").read_text()
    rows = [ln for ln in page.splitlines() if ln.startswith("| ") and "HYPERLINK" in ln]
    assert len(rows) == 1 and "second \\| line.pddl" in rows[0]
    assert rows[0].count(" | ") == page.splitlines()[page.splitlines().index(rows[0]) - 2].count(" | ")


# -------------------------------------------- validate trusts nothing given (D16)
ALONE = ["(go hall a)", "(search medkit a)", "(go a b)", "(search medkit b)"]  # H's optimum alone: 4


@pytest.mark.parametrize("claimed", [{}, {"unassisted_cost": 100}, {"unassisted_cost": 4.5, "k": 0}])
def test_validate_plans_h_alone_anew_instead_of_reading_it(tmp_path, claimed):
    """D16: with no unassisted_cost in the JSON, condition 4 was skipped, and any value
    given was trusted. Here R does nothing and H follows her own optimal plan: her cost
    (4) is not below her cost alone (4, hand-computed: both rooms must be searched)."""
    path = tmp_path / "joint.json"
    path.write_text(json.dumps({"robot_plan": [], "human_plan": ALONE, **claimed}))
    r = run("validate", TOY, path, "--json")
    assert r.exit_code == exits.UNSOLVABLE, r.stderr
    rec = strict(r.stdout)
    assert rec["valid"] is False and rec["unassisted_cost"] == 4 and rec["human_cost"] == 4
    assert any(p.startswith("(4) C_H = 4 is not below the unassisted cost 4") for p in rec["problems"])
    if "unassisted_cost" in claimed:
        assert f"the JSON's unassisted_cost {claimed['unassisted_cost']} is not H's optimal cost alone" in r.stderr


def test_validate_computes_j_at_the_alpha_asked_for(tmp_path):
    path = tmp_path / "joint.json"
    path.write_text(json.dumps({"robot_plan": ["(move hall b)", "(pick medkit b)", "(move b hall)", "(show)"],
                                "human_plan": ["(take-wagon medkit)"], "objective": 0, "alpha": 0.5}))
    r = run("validate", TOY, path, "--json", "--alpha", "0.25")
    assert r.exit_code == exits.OK, r.stderr
    rec = strict(r.stdout)
    assert (rec["k"], rec["human_cost"], rec["unassisted_cost"]) == (4, 1, 4)
    assert rec["objective"] == 0.25 * 4 + 0.75 * 1  # the JSON's objective (0) is not carried over
    bad = run("validate", TOY, path, "--alpha", "nan")
    assert bad.exit_code == exits.BAD_INPUT and "--alpha: expected a finite number" in bad.stderr


# ---------------------------------------------------- a planner that fails (D15)
@needs_shared
def test_a_worker_that_dies_on_every_try_is_a_planner_failure_not_a_limit(monkeypatch):
    """D15: a conformant run whose worker died ended as a "limit" (exit 3), unretried.
    Now the query is asked once more, and a crash that repeats is exit 7 with its cause."""
    from proassist.planners.native.pool import Pool, WorkerError

    asked = []

    def dies(self, queries):
        asked.append(len(queries))
        return [WorkerError("worker exited with status -9")] * len(queries)

    monkeypatch.setattr(Pool, "run", dies)
    r = run("conformant", BOMB / "domain.pddl", BOMB / "problem.pddl", "--json")
    assert asked == [1, 1]  # the query, and its one retry
    assert r.exit_code == exits.PLANNER_FAILED and "H's planner failed" in r.stderr
    rec = strict(r.stdout)
    assert rec["status"] == "failed" and "status -9, on a retry too" in rec["message"]


@needs_shared
def test_report_takes_lines_without_the_optional_fields(tmp_path, results_file):
    """Found by scripts/fuzz_cli.py: a results line without time_s (a field the line
    check lets be absent) made `report` exit 70 in its figures; a failed run without a
    reason did the same in its tables."""
    lines = [json.loads(ln) for ln in results_file.read_text().splitlines()]
    lines[1]["status"] = "error"  # a failed run, whose reason the tables show
    for ln in lines:
        for optional in ("time_s", "reason", "domain", "run", "size", "params"):
            ln.pop(optional, None)
    path = tmp_path / "r.jsonl"
    path.write_text("".join(json.dumps(ln) + "\n" for ln in lines))
    r = run("report", path, "--out", tmp_path / "rep")
    assert r.exit_code == exits.OK, r.stderr
    assert (tmp_path / "rep" / "report.md").read_text().count("| error |") == 1


def test_a_signal_as_the_command_ends_is_an_interrupted_exit_not_a_traceback(monkeypatch):
    """Found by scripts/fuzz_cli.py: a HUP that arrived while the command's signal
    handlers were being put back (the run over) escaped as a traceback."""
    import contextlib
    import signal

    from proassist import signals

    @contextlib.contextmanager
    def rings_at_the_end():
        try:
            yield
        finally:
            raise signals.Terminated(signal.SIGHUP)

    monkeypatch.setattr(signals, "handled", rings_at_the_end)
    r = run("solve", "--help", "--json")
    assert r.exit_code == exits.HANGUP and r.stderr.endswith("interrupted (SIGHUP)\n")
    assert strict(r.stdout.splitlines()[-1]) == {"status": "interrupted", "reason": "interrupted (SIGHUP)"}


def test_signal_handling_resolves_the_temporary_folder_first(monkeypatch):
    """Found by scripts/fuzz_cli.py: a TERM to a batch run just as tempfile probed its
    folder (a file it creates and removes) left that file behind. The probe now runs
    once, with the signals held back, before they raise."""
    import tempfile

    from proassist import signals

    monkeypatch.setattr(tempfile, "tempdir", None)
    with signals.handled():
        assert tempfile.tempdir is not None
