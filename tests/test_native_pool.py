"""The worker pool never hangs: a crash is answered "failed", a worker that
does not stop is killed and answered "limit", and both are restarted; answers
are deterministic and parallel batches equal one-at-a-time answers."""

from __future__ import annotations

import pytest

from proassist.ground.task import TRUE_DNF, CondEffect, GroundAction, Task
from proassist.planners import FAILED, LIMIT, SOLVED, Limits, make_planner
from proassist.planners.native.planner import NativePlanner, planner_binary
from proassist.planners.native.pool import Pool, Worker, WorkerError, WorkerTimeout

# three switches to turn on, each only where a sensor fluent allows it
N = 6


def task() -> Task:
    acts = []
    for i in range(3):
        acts.append(GroundAction(f"(on {i})", TRUE_DNF, (CondEffect(0, 0, 1 << i, 0),)))
        acts.append(GroundAction(f"(reset {i})", TRUE_DNF, (CondEffect(1 << (3 + i), 0, 0, 1 << (3 + i)),)))
    goal = ((0b111, 0b111000),)
    return Task([f"(f{i})" for i in range(N)], [(f"f{i}", ()) for i in range(N)], acts, goal)


class Hooked(NativePlanner):
    """Sends the planner's test hook (debug=crash|hang) with the next query."""

    hook = ""

    def _query(self, body):
        text, timeout = super()._query(body)
        if self.hook:
            text = text.replace(" mode=", f" debug={self.hook} mode=", 1)
            self.hook = ""
        return text, timeout


def test_a_crash_that_repeats_is_reported_failed_and_the_worker_restarted():
    with Hooked(task(), Limits(time_s=5), workers=1) as p:
        p.hook = "crash"  # in the query's text, so its retry crashes too
        res = p.solve(frozenset({0b1000}))
        assert res.status == FAILED and "on a retry too" in res.message
        assert p.pool.restarts == 2
        again = p.solve(frozenset({0b1000}))  # not cached: a failure may be transient
        assert again.status == SOLVED and again.cost == 4


class CrashOnce(NativePlanner):
    """Its worker dies on the first query it is sent, as a worker killed from outside would."""

    crashed = False

    def _ask(self, queries):
        run = self.pool.run

        def first_crashes(qs):
            if not self.crashed:
                self.crashed = True
                qs = [(qs[0][0].replace(" mode=", " debug=crash mode=", 1), qs[0][1])] + qs[1:]
            return run(qs)

        self.pool.run = first_crashes
        try:
            return super()._ask(queries)
        finally:
            self.pool.run = run


def test_a_query_whose_worker_died_once_is_asked_again_and_answered():
    with CrashOnce(task(), Limits(time_s=5), workers=1) as p:
        res = p.solve(frozenset({0b1000}))
        assert p.crashed and p.pool.restarts == 1
        assert res.status == SOLVED and res.cost == 4  # (reset 0) for the sensor that is on, and (on 0..2)


def test_a_worker_that_does_not_stop_is_killed_and_answered_limit():
    with Hooked(task(), Limits(time_s=0.2), workers=1) as p:
        p.hook = "hang"
        res = p.solve(frozenset({0b0}))
        assert res.status == LIMIT and "restarted" in res.message
        assert p.pool.restarts == 1
        assert p.solve(frozenset({0b1})).status == SOLVED  # another belief: the limit answer is cached


def test_parallel_batch_equals_one_at_a_time_and_is_deterministic():
    beliefs = [frozenset({s, s ^ 0b111000}) for s in range(0, 64, 3)]
    with make_planner("native", task(), workers=2) as par:
        batch = par.solve_many(beliefs)
        distinct = len({par.project(b) for b in beliefs})
        assert par.cache_hits == len(beliefs) - distinct
        assert [r.plan for r in par.solve_many(beliefs)] == [r.plan for r in batch]
        assert par.cache_hits == 2 * len(beliefs) - distinct
    with make_planner("native", task(), workers=1) as one:
        single = [one.solve(b) for b in beliefs]
    assert [(r.status, r.plan, r.cost) for r in batch] == [(r.status, r.plan, r.cost) for r in single]


def test_bad_task_file_and_protocol_errors(tmp_path):
    bad = tmp_path / "task.txt"
    bad.write_text("proassist-task 1\nfluents 1\nfluent (p)\nactions x\n")
    with pytest.raises(WorkerError, match="task line 4"):
        Worker(planner_binary(), str(bad))
    bad.write_text("proassist-task 3\n")
    with pytest.raises(WorkerError, match="version"):
        Worker(planner_binary(), str(bad))
    good = tmp_path / "good.txt"
    from proassist.planners.native.taskfile import write_task

    write_task(task(), str(good))
    pool = Pool(planner_binary(), str(good), 1)
    try:
        out = pool.run([("query 7 mode=fast\nstates 1\n0\nend\n", 5.0),
                        ("query 8 mode=optimal\nstates 1\nzz\nend\n", 5.0),
                        ("query 9 mode=optimal time=5\nstates 1\n0\nend\n", 5.0)])
        assert out[0].startswith("result 7 failed reason=protocol")
        assert out[1].startswith("result 8 failed reason=protocol")
        assert out[2].startswith("result 9 solved cost=3 ")
    finally:
        pool.close()


def test_timeout_backstop_at_pool_level(tmp_path):
    from proassist.planners.native.taskfile import write_task

    path = tmp_path / "t.txt"
    write_task(task(), str(path))
    pool = Pool(planner_binary(), str(path), 2)
    try:
        out = pool.run([("query 1 debug=hang\nstates 1\n0\nend\n", 0.3),
                        ("query 2 debug=crash\nstates 1\n0\nend\n", 5.0),
                        ("query 3 time=5\nstates 1\n0\nend\n", 5.0)])
        assert isinstance(out[0], WorkerTimeout) and isinstance(out[1], WorkerError)
        assert out[2].startswith("result 3 solved")
        assert pool.restarts == 2
    finally:
        pool.close()
