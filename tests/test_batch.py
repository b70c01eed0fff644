"""proassist batch: the suite, the results file, isolation of runs, resuming."""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time

import pytest
from cff_fakes import compat_wrapper, fake_binary
from click.testing import CliRunner
from conftest import REPO
from processes import PARENT, as_from_a_terminal, live, wait_for
from test_cli_solve import SOLVE_KEYS, TOY

from proassist.cli import exits, main
from proassist.experiments.batch import expand_suite
from proassist.experiments.compare import differences
from proassist.experiments.results import ResultsWriter, read_lines, run_key
from proassist.pddl.errors import InputError

PROASSIST = shutil.which("proassist", path=os.path.dirname(sys.executable)) or shutil.which("proassist")
DRIVERLOG_P01 = str(REPO / "pddl" / "driverlog" / "p01.pddl")
DRIVERLOG_P03 = str(REPO / "pddl" / "driverlog" / "p03.pddl")
LONG = str(REPO / "pddl" / "usar" / "p05.pddl")  # with 10^6 iterations: minutes, a stand-in for a hung run


def batch(*args):
    return CliRunner().invoke(main, ["batch", *args], catch_exceptions=False)


def lines_of(path) -> list:
    return read_lines(str(path))[0]


def keys_of(path) -> list:
    return [run_key(ln) for ln in lines_of(path)]


def start(*args, cwd=None) -> subprocess.Popen:
    return subprocess.Popen([PROASSIST, "batch", *args], cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, preexec_fn=as_from_a_terminal)


def children(pid: int) -> list:
    """Processes whose parent is ``pid`` (the runs of a batch)."""
    return live(PARENT, pid)


def alive(pid: int) -> bool:
    try:
        with open(f"/proc/{pid}/stat") as fh:
            return fh.read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


@pytest.fixture
def toy_folder(tmp_path):
    """A folder with the toy's domains, to put problem files in."""
    folder = tmp_path / "suite"
    folder.mkdir()
    for name in ("robot-domain.pddl", "human-domain.pddl"):
        shutil.copy(os.path.join(os.path.dirname(TOY), name), folder / name)
    return folder


def test_suite_folders_expand_to_their_problems_in_order(toy_folder):
    problems = expand_suite([str(REPO / "pddl" / "driverlog")])
    assert [os.path.basename(p) for p in problems] == [f"p{i:02d}.pddl" for i in range(1, 11)]
    shutil.copy(TOY, toy_folder / "b.pddl")
    shutil.copy(TOY, toy_folder / "a.pddl")
    a, b = str(toy_folder / "a.pddl"), str(toy_folder / "b.pddl")
    assert expand_suite([b, str(toy_folder), a]) == [b, a]  # given order, then the folder's, each once
    with pytest.raises(InputError, match="no such file"):
        expand_suite([str(toy_folder / "missing.pddl")])
    os.remove(a), os.remove(b)
    with pytest.raises(InputError, match="no problem files"):
        expand_suite([str(toy_folder)])


def test_lists_of_alphas_and_seeds_are_checked(tmp_path):
    out = str(tmp_path / "r.jsonl")
    for bad in (["--alpha", "0,1.5"], ["--alpha", "x"], ["--seeds", "1,a"]):
        r = batch(TOY, "--out", out, *bad)
        assert r.exit_code == exits.BAD_INPUT and "Traceback" not in r.output
    r = batch(TOY, "--out", out, "--executor", "dask")
    assert r.exit_code == exits.BAD_INPUT and "--scheduler" in r.stderr
    assert not os.path.exists(out)
    r = batch(TOY, "--out", "/proc/r.jsonl")
    assert r.exit_code == exits.BAD_INPUT and "cannot write the results file" in r.stderr


def test_a_torn_last_line_is_cut_off_and_garbage_elsewhere_is_an_error(tmp_path):
    path = tmp_path / "r.jsonl"
    with ResultsWriter(str(path)) as w:
        for seed in (0, 1):
            w.append({"problem": "x.pddl", "alpha": 0.5, "seed": seed, "status": "found"})
    whole = path.read_bytes()
    path.write_bytes(whole + b'{"problem": "x.pddl", "alpha": 0.5, "se')
    assert [k for k in map(run_key, read_lines(str(path))[0])] == [("x.pddl", 0.5, 0), ("x.pddl", 0.5, 1)]
    with ResultsWriter(str(path)) as w:
        assert w.repaired and path.read_bytes() == whole
    path.write_bytes(whole.replace(b"\n", b"\nnot json\n", 1))
    with pytest.raises(InputError, match=r"r\.jsonl:2: not a result line"):
        read_lines(str(path))


def test_every_run_is_a_line_with_the_solve_keys_and_the_same_answer_as_solve(tmp_path):
    out = tmp_path / "r.jsonl"
    r = batch(TOY, DRIVERLOG_P01, "--alpha", "0,1", "--seeds", "0,1", "-m", "300", "--out", str(out), "-j", "2")
    assert r.exit_code == exits.OK, r.output
    assert "8 runs done (found 8)" in r.stderr
    lines = lines_of(out)
    assert sorted(keys_of(out)) == sorted((p, a, s) for p in (TOY, DRIVERLOG_P01) for a in (0.0, 1.0) for s in (0, 1))
    for ln in lines:
        assert SOLVE_KEYS | {"problem", "params", "run"} <= ln.keys()
        assert ln["valid"] and ln["params"]["search"]["iterations"] == 300
        if ln["problem"] == TOY:  # the only help (test_search): fetch and show, J = 1 + 3α
            assert ln["k"] == 4 and ln["objective"] == pytest.approx(1 + 3 * ln["alpha"])
    # the same run through `proassist solve` gives the same record (under another hash seed than the batch's)
    solo = subprocess.run([PROASSIST, "solve", DRIVERLOG_P01, "--alpha", "1", "--seed", "1", "-m", "300", "--json"],
                          capture_output=True, text=True, env={**os.environ, "PYTHONHASHSEED": "7"})
    rec = {"problem": DRIVERLOG_P01, **json.loads(solo.stdout)}
    mine = [ln for ln in lines if run_key(ln) == (DRIVERLOG_P01, 1.0, 1)]
    assert differences(mine, [rec], ignore=("time_s", "run", "params")) == []
    before = out.read_bytes()
    again = batch(TOY, DRIVERLOG_P01, "--alpha", "0,1", "--seeds", "0,1", "-m", "300", "--out", str(out))
    assert again.exit_code == exits.OK and "0 runs done" in again.stderr and "8 of 8 were already there" in again.stderr
    assert out.read_bytes() == before


def test_the_cff_planner_gets_its_binary_in_every_run(tmp_path):
    out = tmp_path / "r.jsonl"
    r = batch(TOY, "--planner", "cff", "--cff", str(tmp_path / "missing"), "--out", str(out))
    assert r.exit_code == exits.BAD_INPUT and "no such file (--cff)" in r.stderr and not out.exists()
    r = batch(TOY, "--cff", str(tmp_path / "missing"), "--out", str(out))
    assert r.exit_code == exits.BAD_INPUT and "add --planner cff" in r.stderr
    calls = tmp_path / "calls"
    # proassist's Conformant-FF stand-in, counting its calls (one process per query)
    binary = fake_binary(tmp_path, f'echo >> "{calls}"\nexec "{compat_wrapper(tmp_path)}" "$@"\n', "counting-cff")
    r = batch(TOY, "--alpha", "1", "-m", "300", "--planner", "cff", "--cff", binary, "--out", str(out))
    assert r.exit_code == exits.OK, r.stderr
    (ln,) = lines_of(out)
    assert ln["params"]["planner_options"] == {"binary": binary} and ln["planner"] == "cff"
    assert 0 < calls.read_text().count("\n") <= ln["stats"]["planner_queries"]  # H's plans came from it
    assert ln["valid"] and (ln["k"], ln["objective"]) == (4, pytest.approx(4.0))  # J = 1 + 3α (the toy's optimum)


def test_other_settings_are_refused_for_an_existing_file(tmp_path):
    out = str(tmp_path / "r.jsonl")
    assert batch(TOY, "-m", "200", "--out", out).exit_code == exits.OK
    r = batch(TOY, "-m", "300", "--seeds", "1", "--out", out)
    assert r.exit_code == exits.BAD_INPUT
    assert "search.iterations: 200 in the file, 300 now" in r.stderr
    assert len(lines_of(out)) == 1


def test_runs_import_the_batchs_proassist_not_the_working_folders(tmp_path, monkeypatch):
    """A run's process imports the package the batch runs: a source checkout's proassist/
    in the working folder (where pip install built nothing) must not take its place."""
    decoy = tmp_path / "proassist"
    decoy.mkdir()
    (decoy / "__init__.py").write_text("raise ImportError('the working folder\\'s proassist')\n")
    monkeypatch.chdir(tmp_path)
    out = tmp_path / "r.jsonl"
    r = batch(str(TOY), "-m", "200", "--out", str(out))
    assert r.exit_code == exits.OK, r.stderr
    (ln,) = lines_of(out)
    assert ln["status"] == "found" and ln["valid"], ln


def test_rounds_of_queries_are_a_setting_of_the_file(tmp_path):
    """--query-batch changes answers, so it is one of a file's settings; its default is
    left out of them, so files written before it existed still match."""
    out = str(tmp_path / "r.jsonl")
    assert batch(TOY, "-m", "200", "--out", out).exit_code == exits.OK
    assert "query_batch" not in lines_of(out)[0]["params"]["search"]
    r = batch(TOY, "-m", "200", "--query-batch", "2", "--seeds", "1", "--out", out)
    assert r.exit_code == exits.BAD_INPUT and "query_batch" in r.stderr
    other = str(tmp_path / "q.jsonl")
    assert batch(TOY, "-m", "200", "--query-batch", "2", "--out", other).exit_code == exits.OK
    assert lines_of(other)[0]["params"]["search"]["query_batch"] == 2


def test_bad_input_is_an_error_line_and_retry_failed_reruns_it(tmp_path, toy_folder):
    good, broken = toy_folder / "good.pddl", toy_folder / "broken.pddl"
    shutil.copy(TOY, good)
    broken.write_text(open(TOY).read().replace("(at medkit b))", "(at medkit b)"))
    out = str(tmp_path / "r.jsonl")
    args = [str(toy_folder), "--seeds", "0,1", "-m", "200", "--out", out]
    r = batch(*args)
    assert r.exit_code == exits.RUNS_FAILED
    status = {run_key(ln): (ln["status"], ln["reason"]) for ln in lines_of(out)}
    for seed in (0, 1):
        st, reason = status[(str(broken), 0.5, seed)]
        assert st == "error" and reason.startswith(f"{broken}:") and "expected ')'" in reason
        assert status[(str(good), 0.5, seed)][0] == "found"
    assert "2 runs failed" in r.stderr and "Traceback" not in r.stderr
    shutil.copy(TOY, broken)  # fixed
    assert batch(*args).exit_code == exits.RUNS_FAILED  # failures are not retried unless asked
    assert len(lines_of(out)) == 4
    r = batch(*args, "--retry-failed")
    assert r.exit_code == exits.OK and "2 failed runs rerun" in r.stderr
    final = lines_of(out)
    assert sorted(keys_of(out)) == sorted(status) and all(ln["status"] == "found" for ln in final)


def test_a_run_over_its_time_limit_is_killed_and_recorded(tmp_path):
    out = str(tmp_path / "r.jsonl")
    t0 = time.monotonic()
    r = batch(LONG, "-m", "1000000", "--run-time-limit", "1", "--out", out)
    assert time.monotonic() - t0 < 20
    assert r.exit_code == exits.RUNS_FAILED
    (ln,) = lines_of(out)
    assert ln["status"] == "timeout" and "run time limit of 1 s" in ln["reason"] and 1 <= ln["run"]["wall_s"] < 10


def test_a_crashed_run_is_recorded_and_the_batch_goes_on(tmp_path):
    out = str(tmp_path / "r.jsonl")
    proc = start(LONG, "--seeds", "0,1", "-m", "1000000", "--out", out, "-j", "1")
    try:
        victim = wait_for(lambda: children(proc.pid))[0]
        os.kill(victim, signal.SIGKILL)  # as the kernel's OOM killer would
        second = wait_for(lambda: [c for c in children(proc.pid) if c != victim])[0]
        os.kill(second, signal.SIGKILL)
        _, err = proc.communicate(timeout=60)
    finally:
        proc.kill()
    assert proc.returncode == exits.RUNS_FAILED
    lines = lines_of(out)
    assert sorted(keys_of(out)) == [(LONG, 0.5, 0), (LONG, 0.5, 1)]
    assert all(ln["status"] == "error" and "killed by SIGKILL" in ln["reason"] for ln in lines)


def test_the_runs_of_a_killed_batch_stop_too(tmp_path):
    proc = start(LONG, "--seeds", "0,1", "-m", "1000000", "--out", str(tmp_path / "r.jsonl"), "-j", "2")
    try:
        runs = wait_for(lambda: len(children(proc.pid)) == 2 and children(proc.pid))
    finally:
        proc.kill()
        proc.communicate()
    wait_for(lambda: not any(alive(pid) for pid in runs), timeout=10)


SWEEP = ["--alpha", "0,1", "--seeds", "0-7", "-m", "300", "-j", "2"]
SWEEP_RUNS = 48  # enough that a loaded machine does not finish them before the kill


def _kill_midway(out, sig):
    """Start the sweep's batch, stop it with ``sig`` once 5 runs are in ``out``."""
    proc = start(TOY, DRIVERLOG_P01, DRIVERLOG_P03, *SWEEP, "--out", str(out))
    try:
        wait_for(lambda: out.exists() and out.read_bytes().count(b"\n") >= 5)
        os.kill(proc.pid, sig)
        _, err = proc.communicate(timeout=30)
    finally:
        proc.kill()
    return proc.returncode, err


@pytest.mark.parametrize("sig", [signal.SIGKILL, signal.SIGINT])
def test_a_batch_killed_midway_completes_on_rerun_with_every_run_once(tmp_path, sig):
    out = tmp_path / "r.jsonl"
    code, err = _kill_midway(out, sig)
    if sig == signal.SIGINT:
        assert code == exits.INTERRUPTED and "interrupted" in err and "Traceback" not in err
    else:
        assert code == -signal.SIGKILL
    kept = out.read_bytes()
    done = kept.count(b"\n")
    assert 5 <= done < SWEEP_RUNS
    out.write_bytes(kept + b'{"problem": "' + TOY.encode() + b'", "alpha"')  # as if killed while writing
    proc = start(TOY, DRIVERLOG_P01, DRIVERLOG_P03, *SWEEP, "--out", str(out))
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == exits.OK, err
    assert "ended in a partial line" in err and f"{SWEEP_RUNS - done} runs done" in err
    final = out.read_bytes()
    assert final.startswith(kept)  # nothing finished before the kill was lost or rewritten
    keys = keys_of(out)
    expected = {(p, a, s) for p in (TOY, DRIVERLOG_P01, DRIVERLOG_P03) for a in (0.0, 1.0) for s in range(8)}
    assert len(keys) == SWEEP_RUNS and set(keys) == expected
    assert all(ln["status"] == "found" and ln["valid"] for ln in lines_of(out))
