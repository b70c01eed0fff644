"""A batch: every problem × α × seed of a suite, each run in its own process,
each finished run appended to the results file at once (results.py).

The key of a run is (problem path as given, α, seed); rerunning a batch skips the
keys already in the file, so a crashed or interrupted batch is resumed by running
it again. Every run of one file shares the same settings (the search parameters
other than α and seed, the planner and its limits): a batch refuses to mix others
in, since the report would average over them.
"""

from __future__ import annotations

import contextlib
import dataclasses
import os
from collections import Counter

from ..pddl.errors import InputError
from ..planners.config import PlannerConfig
from ..runs.config import SolveConfig
from ..search.params import SearchParams
from .results import FAILED, ResultsWriter, failure, key_text, latest_per_key, run_key

DOMAIN_FILES = ("robot-domain.pddl", "human-domain.pddl")


def expand_suite(paths) -> list:
    """Problem files in a fixed order: as given, a folder's ``*.pddl`` (but its
    domains) sorted by name; each problem once."""
    problems = []
    for path in paths:
        if os.path.isdir(path):
            names = sorted(n for n in os.listdir(path) if n.endswith(".pddl") and n not in DOMAIN_FILES)
            if not names:
                raise InputError(f"{path}: no problem files (*.pddl other than {' and '.join(DOMAIN_FILES)})")
            problems += [os.path.normpath(os.path.join(path, n)) for n in names]
        elif os.path.isfile(path):
            problems.append(os.path.normpath(path))
        else:
            raise InputError(f"{path}: no such file or folder")
    return list(dict.fromkeys(problems))


def settings_of(config: SolveConfig) -> dict:
    """What every run of a batch shares and its answers depend on (α and seed vary
    per run; the number of planner workers changes no answer)."""
    search = dataclasses.asdict(config.search)
    del search["alpha"], search["seed"]
    if search["query_batch"] == 1:  # Algorithm 1's rounds: left out, so older files keep matching
        del search["query_batch"]
    settings = {"search": search, "planner": config.planner.planner, "exact": config.exact,
                "query_time_limit": config.query_time_limit, "max_belief": config.max_belief}
    planner_options = {k: v for k, v in config.planner.options().items() if k in ("binary", "mode")}
    if config.planner.mode is None:
        planner_options.pop("mode", None)
    if planner_options:  # only when there are some (cff's binary), so older files keep matching
        settings["planner_options"] = planner_options
    if config.strict:  # likewise only when asked for
        settings["strict"] = True
    return settings


def config_of(settings: dict, alpha: float, seed: int, workers: int = 1,
              run_time_limit: float | None = None) -> SolveConfig:
    """The configuration of one run of a batch with these settings (settings_of's inverse)."""
    popts = settings.get("planner_options", {})
    planner = PlannerConfig(settings["planner"], mode=popts.get("mode"), cff=popts.get("binary"), workers=workers)
    return SolveConfig(search=SearchParams(**settings["search"], alpha=alpha, seed=seed), planner=planner,
                       exact=settings["exact"], query_time_limit=settings["query_time_limit"],
                       max_belief=settings["max_belief"], strict=settings.get("strict", False),
                       run_time_limit=run_time_limit)


@dataclasses.dataclass(frozen=True)
class Batch:
    problems: tuple
    alphas: tuple
    seeds: tuple
    settings: dict
    limits: dict = dataclasses.field(default_factory=dict)  # each run's memory_limit and memory_share (GiB, runs)

    def keys(self) -> list:
        return [(p, float(a), int(s)) for p in self.problems for a in self.alphas for s in self.seeds]

    def spec(self, key: tuple) -> dict:
        """What a worker needs for one run; the path is absolute so a worker with
        another working directory (Dask) finds the same file."""
        problem, alpha, seed = key
        return {"problem": problem, "path": os.path.abspath(problem), "alpha": alpha, "seed": seed,
                "settings": self.settings, **self.limits}


def execute(spec: dict) -> dict:
    """One run (in the worker process): the solve record, a timeout record for a run
    that reached its time limit, or an error record for bad input, a planner limit or
    a bug — never an exception (but a signal's, which stops the run)."""
    from ..runs.deadline import RunTimeLimit
    from ..runs.solve import PlannerLimit, run_solve

    try:
        return run_solve(spec["path"], config=config_of(spec["settings"], spec["alpha"], spec["seed"],
                                                        spec.get("workers", 1), spec.get("run_time_limit")))
    except RunTimeLimit as exc:
        return failure("timeout", str(exc))
    except PlannerLimit as exc:  # "H's unassisted problem: STATUS (why)"
        return failure("error", f"limit: {exc}")
    except InputError as exc:
        return failure("error", str(exc))
    except RecursionError:
        return failure("error", "input nested too deeply to process")
    except MemoryError:
        return failure("error", "out of memory")
    except Exception as exc:  # a bug: recorded with the run, the batch goes on
        return failure("error", f"internal error: {type(exc).__name__}: {exc}")


@dataclasses.dataclass
class Outcome:
    wanted: int  # runs in the batch
    skipped: int  # already in the file
    repaired: bool  # a torn last line was cut off
    retried: int = 0  # failed lines dropped to be rerun
    statuses: Counter = dataclasses.field(default_factory=Counter)  # of the runs done now
    failed: list = dataclasses.field(default_factory=list)  # keys whose line is an error or timeout
    warnings: dict = dataclasses.field(default_factory=dict)  # of the runs done now, each once (as keys)

    @property
    def finished(self) -> int:
        return sum(self.statuses.values())


class BatchRun:
    """A batch against its results file: opening it repairs a torn last line,
    checks the settings and works out which runs are still to do."""

    def __init__(self, batch: Batch, out: str, retry_failed: bool = False):
        self.batch, self.results = batch, ResultsWriter(out)
        try:
            _check_settings(self.results.lines, batch.settings, out)
        except InputError:
            self.results.close()
            raise
        self.wanted = batch.keys()
        done = latest_per_key(self.results.lines)
        retried = 0
        if retry_failed:
            retried = self.results.drop({k for k in self.wanted if k in done and done[k]["status"] in FAILED})
            done = latest_per_key(self.results.lines)
        self.pending = [k for k in self.wanted if k not in done]
        self.outcome = Outcome(len(self.wanted), len(self.wanted) - len(self.pending), self.results.repaired,
                               retried)

    def run(self, executor, time_limit: float | None = None, command: str | None = None, tick=None,
            on_line=None) -> Outcome:
        """Run the pending keys on ``executor``, appending each line as it comes;
        ``on_line(line)`` just before (it may add to ``line["run"]``), ``tick(n)``
        after the n-th finished run."""
        outcome = self.outcome
        with self.results, contextlib.closing(
                executor.run([self.batch.spec(k) for k in self.pending], time_limit)) as finished:
            for line in finished:
                if command:
                    line["run"]["command"] = command
                if on_line:
                    on_line(line)
                self.results.append(line)
                outcome.statuses[line["status"]] += 1
                outcome.warnings.update(dict.fromkeys(line.get("warnings", ())))
                if tick:
                    tick(outcome.finished)
        final = latest_per_key(self.results.lines)
        outcome.failed = [k for k in self.wanted if final[k]["status"] in FAILED]
        return outcome


def run_batch(batch: Batch, out: str, executor, time_limit: float | None = None, retry_failed: bool = False,
              command: str | None = None) -> Outcome:
    return BatchRun(batch, out, retry_failed).run(executor, time_limit, command)


def _check_settings(lines: list, settings: dict, out: str) -> None:
    for line in lines:
        theirs = line.get("params")
        if theirs == settings:
            continue
        diff = _differing(theirs or {}, settings)
        raise InputError(
            f"{out}: {key_text(run_key(line))} was run with other settings ({diff}); "
            "write to another --out, or give the same options")


def _differing(theirs: dict, ours: dict, prefix: str = "") -> str:
    out = []
    for name in sorted(set(theirs) | set(ours)):
        a, b = theirs.get(name), ours.get(name)
        if isinstance(a, dict) and isinstance(b, dict):
            inner = _differing(a, b, prefix + name + ".")
            out += [inner] if inner else []
        elif a != b:
            out.append(f"{prefix}{name}: {a!r} in the file, {b!r} now")
    return "; ".join(out)
