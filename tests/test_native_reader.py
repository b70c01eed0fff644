"""The native planner's readers refuse bad input instead of crashing: a task file
is refused with one line "error task line N: ..." and exit status 2; a bad query
is answered "failed reason=protocol" and the worker keeps answering. Each case
here was accepted (or crashed the planner: masks past the fluent count inside
the last 64-bit word) before the readers checked every field."""

from __future__ import annotations

import subprocess

import pytest

from proassist.planners.native.planner import planner_binary

# 66 fluents: two words, the second with 2 bits in use, so the bits past the
# fluent count inside the last word are the ones a loose reader lets through
N = 66
TOP = 1 << (N - 1)


def task_text(cost="1", pre="1 1 0", eff=f"{1:x} 0 {TOP:x} 0", goal=f"1 {TOP:x} 0", fluents=N, extra=""):
    lines = ["proassist-task 1", f"fluents {fluents}"] + [f"fluent (f{i})" for i in range(N)]
    lines += ["actions 1", f"action {cost} (act)", f"pre {pre}", "effects 1", f"eff {eff}", f"goal {goal}", "end"]
    return "\n".join(lines) + "\n" + extra


def run(tmp_path, text: str, stdin: str = "quit\n"):
    path = tmp_path / "task.txt"
    path.write_text(text)
    p = subprocess.run([planner_binary(), str(path)], input=stdin, capture_output=True, text=True, timeout=30)
    return p.returncode, p.stdout.splitlines()


def test_the_valid_task_loads_and_plans(tmp_path):
    rc, out = run(tmp_path, task_text(), "query 1\nstates 1\n1\nend\nquit\n")
    assert rc == 0 and out[0] == f"ready 1 fluents={N} actions=1"
    assert out[1].startswith("result 1 solved cost=1 plan=0 ")


BAD_TASKS = {
    # masks with a bit at or past the fluent count (bit 66 and 127 are in the last word)
    "precondition bit 66": (dict(pre=f"1 {1 << 66:x} 0"), f"line 71: mask '{1 << 66:x}' sets fluent 66"),
    "negative precondition bit 127": (dict(pre=f"1 0 {1 << 127:x}"), "sets fluent 127, but there are 66 fluents"),
    "effect condition past the fluents": (dict(eff=f"{1 << 70:x} 0 1 0"), "sets fluent 70"),
    "add past the fluents": (dict(eff=f"0 0 {(1 << 100) | 1:x} 0"), "sets fluent 100"),
    "delete past the fluents": (dict(eff=f"0 0 1 {1 << 66:x}"), "sets fluent 66"),
    "goal past the fluents": (dict(goal=f"1 {1 << 67:x} 0"), "sets fluent 67"),
    "mask wider than the words": (dict(goal=f"1 {1 << 130:x} 0"), "sets fluent 130"),
    # syntax of masks and counts
    "bad hex digit": (dict(goal="1 1g 0"), "bad hex digit in mask '1g'"),
    "hex prefix": (dict(goal="1 0x1 0"), "bad hex digit in mask '0x1'"),
    "negative term count": (dict(pre="-1 1 0"), "expected a term count (digits), got '-1'"),
    "count with junk": (dict(pre="1x 1 0"), "expected a term count (digits), got '1x'"),
    "huge count": (dict(pre="99999999999999999999 1 0"), "larger than"),
    "fewer masks than terms": (dict(pre="2 1 0"), "expected 2 terms (4 masks), got 2 masks"),
    "more masks than terms": (dict(pre="1 1 0 1"), "expected 1 terms (2 masks), got 3 masks"),
    "missing effect field": (dict(eff="0 0 1"), "expected a hex mask"),
    "extra effect field": (dict(eff="0 0 1 0 0"), "unexpected '0' at the end of the line"),
    "fluent count too large": (dict(fluents=1 << 31), "a fluent count '2147483648' is larger than"),
    "text after end": (dict(extra="end\n"), "unexpected 'end' after 'end'"),
    # costs: plain non-negative decimals, 0 or normal, at most 1e290
    "nan cost": (dict(cost="nan"), "expected a cost (a non-negative decimal number), got 'nan'"),
    "inf cost": (dict(cost="inf"), "got 'inf'"),
    "negative cost": (dict(cost="-1"), "got '-1'"),
    "hex float cost": (dict(cost="0x1p3"), "got '0x1p3'"),
    "cost with junk": (dict(cost="1.5kg"), "got '1.5kg'"),
    "overflowing cost": (dict(cost="1e400"), "is not a finite double"),
    "huge cost": (dict(cost="1e300"), "above the largest allowed cost (1e290)"),
    "subnormal cost": (dict(cost="1e-320"), "below the smallest normal double"),
    "cost underflowing to zero": (dict(cost="1e-400"), "below the smallest normal double"),
}


@pytest.mark.parametrize("case", sorted(BAD_TASKS))
def test_a_bad_task_file_is_refused_in_one_line_with_status_2(tmp_path, case):
    kw, message = BAD_TASKS[case]
    rc, out = run(tmp_path, task_text(**kw))
    assert rc == 2, (rc, out)
    assert len(out) == 1 and out[0].startswith("error task line ") and message in out[0], out


def test_a_missing_or_truncated_task_file_is_refused(tmp_path):
    text = task_text()
    for cut in (0, 20, len(text) // 2, len(text) - 4):
        rc, out = run(tmp_path, text[:cut])
        assert rc == 2 and len(out) == 1 and out[0].startswith("error "), (cut, out)
    p = subprocess.run([planner_binary(), str(tmp_path / "none.txt")], input="quit\n", capture_output=True, text=True)
    assert p.returncode == 2 and p.stdout == f"error cannot open '{tmp_path / 'none.txt'}'\n"


def test_without_fluents_every_mask_is_zero(tmp_path):
    text = "proassist-task 1\nfluents 0\nactions 1\naction 1 (a)\npre 1 0 0\neffects 0\ngoal 1 {} 0\nend\n"
    rc, out = run(tmp_path, text.format("0"), "query 1\nstates 1\n0\nend\nquit\n")
    assert rc == 0 and out[1].startswith("result 1 solved cost=0 plan= "), out
    rc, out = run(tmp_path, text.format("1"))
    assert rc == 2 and out == ["error task line 7: mask '1' sets fluent 0, but there are 0 fluents"]


def test_costs_at_the_edges_of_the_range_are_read_exactly(tmp_path):
    for cost, expect in (("0", 0.0), ("2.2250738585072014e-308", 2.2250738585072014e-308), ("1e290", 1e290),
                         ("1E+2", 100.0), ("5.", 5.0), (".5", 0.5)):
        rc, out = run(tmp_path, task_text(cost=cost), "query 1\nstates 1\n1\nend\nquit\n")
        assert rc == 0, (cost, out)
        assert float(out[1].split("cost=")[1].split()[0]) == expect


BAD_QUERIES = {
    "state bit 66": ("query 7\nstates 1\n" + f"{1 << 66:x}\nend\n", "sets fluent 66"),
    "state bit 127": ("query 7\nstates 1\n" + f"{1 << 127:x}\nend\n", "sets fluent 127"),
    "state not hex": ("query 7\nstates 1\nxyz\nend\n", "bad hex digit"),
    "two masks on a state line": ("query 7\nstates 1\n1 1\nend\n", "one hex state a line"),
    "blank state line": ("query 7\nstates 1\n\nend\n", "one hex state a line"),
    "more states than announced": ("query 7\nstates 1\n1\n1\nend\n", "expected 'end'"),
    "fewer states than announced": ("query 7\nstates 3\n1\nend\n", "fewer states than announced"),
    "count with junk": ("query 7\nstates 1x\n1\nend\n", "got '1x'"),
    "negative count": ("query 7\nstates -1\n1\nend\n", "got '-1'"),
    "base past the fluents": ("query 7\nproduct 0\n" + f"base {1 << 66:x}\nend\n", "sets fluent 66"),
    "component mask past the fluents": ("query 7\nproduct 1\nbase 0\n" + f"comp {1 << 70:x} 1 0\nend\n", "fluent 70"),
    "choice outside its component": ("query 7\nproduct 1\nbase 0\ncomp 1 2 0 2\nend\n", "outside its component"),
    "overlapping components": ("query 7\nproduct 2\nbase 0\ncomp 3 2 1 2\ncomp 2 2 0 2\nend\n", "components overlap"),
    "too few choices": ("query 7\nproduct 1\nbase 0\ncomp 3 3 1 2\nend\n", "announces 3 choices and has 2"),
    "no choices": ("query 7\nproduct 1\nbase 0\ncomp 3 0\nend\n", "without choices"),
    "infinite time": ("query 7 time=inf\nstates 1\n1\nend\n", "expected a time"),
    "nan time": ("query 7 time=nan\nstates 1\n1\nend\n", "expected a time"),
    "negative time": ("query 7 time=-1\nstates 1\n1\nend\n", "expected a time"),
    "time past a double": ("query 7 time=1e999\nstates 1\n1\nend\n", "not a finite double"),
    "expansions with junk": ("query 7 expansions=5x\nstates 1\n1\nend\n", "got '5x'"),
    "memory past its bound": ("query 7 memory_mb=99999999999999\nstates 1\n1\nend\n", "larger than"),
    "unknown debug hook": ("query 7 debug=explode\nstates 1\n1\nend\n", "unknown debug value"),
}


@pytest.mark.parametrize("case", sorted(BAD_QUERIES))
def test_a_bad_query_is_answered_failed_and_the_stream_stays_in_step(tmp_path, case):
    query, message = BAD_QUERIES[case]
    rc, out = run(tmp_path, task_text(), query + "ping\nquery 8\nstates 1\n1\nend\nquit\n")
    assert rc == 0, out
    assert out[1].startswith("result 7 failed reason=protocol message=") and message in out[1], out
    assert out[2] == "pong" and out[3].startswith("result 8 solved cost=1 plan=0 "), out


def test_huge_limits_mean_no_limit(tmp_path):
    rc, out = run(tmp_path, task_text(), "query 1 time=1e300 expansions=4611686018427387904 beliefs=10000000000000\n"
                                         "states 1\n1\nend\nquit\n")
    assert rc == 0 and out[1].startswith("result 1 solved "), out
