"""``proassist batch``: every problem × α × seed of a suite, into a results file."""

from __future__ import annotations

import os
import re
import shlex
import sys

import click
from click.core import ParameterSource

from ..experiments.batch import Batch, BatchRun, expand_suite, settings_of
from ..experiments.executors import make_executor
from ..experiments.results import key_text, latest_per_key
from ..config import OptionError, check_value
from ..pddl.errors import InputError
from ..report.html_batch_pages import PageKeeper
from ..runs.config import SolveConfig
from ..search.params import SearchParams
from . import exits
from .guard import guarded
from .options import click_options, config_from
from .progress import progress_reporter
from .warn import echo_warnings

SHOWN_FAILURES = 10
MAX_VALUES = 10_000  # of a list of α or seeds: a range like 0-10^12 is a typo, not a batch


class NumberList(click.ParamType):
    """Comma-separated numbers; integers also as ranges (``0-4``). Each value is
    checked against the Spec of the field it sets (``name`` of ``cls``), as the
    option of that field would check it."""

    name = "LIST"

    def __init__(self, kind, cls, field: str):
        self.kind, self.cls, self.field = kind, cls, field

    def convert(self, value, param, ctx):
        if isinstance(value, tuple):
            return value
        items = []
        for part in str(value).split(","):
            part = part.strip()
            span = re.fullmatch(r"(\d+)-(\d+)", part) if self.kind is int else None
            if span and int(span[2]) - int(span[1]) + len(items) >= MAX_VALUES:
                self.fail(f"{part!r}: more than {MAX_VALUES} values", param, ctx)
            try:
                items += list(range(int(span[1]), int(span[2]) + 1)) if span else [self.kind(part)]
            except ValueError:
                self.fail(f"{part!r} is not a {'number' if self.kind is float else 'whole number'}", param, ctx)
        if not items:
            self.fail("give at least one value", param, ctx)
        for x in items:
            try:
                check_value(self.cls, self.field, x)
            except OptionError as exc:
                self.fail(str(exc).split(": ", 1)[1], param, ctx)
        return tuple(dict.fromkeys(items))


@click.command()
@click.argument("suite", nargs=-1, required=True, type=click.Path(exists=True))
@click.option("--alpha", "alphas", type=NumberList(float, SearchParams, "alpha"), default="0.5", show_default=True,
              help="Values of α in J = α·k + (1−α)·C_H, e.g. 0,0.25,0.5,0.75,1.")
@click.option("--seeds", type=NumberList(int, SearchParams, "seed"), default="0", show_default=True, help="Seeds, e.g. 0,1,2 or 0-9.")
@click_options(SolveConfig, exclude=("alpha", "seed"))
@click.option("--out", "-o", type=click.Path(dir_okay=False), default="results.jsonl", show_default=True,
              help="Results file (JSON lines); runs already in it are skipped.")
@click.option("--jobs", "-j", type=click.IntRange(min=1), default=os.cpu_count() or 1, show_default="cores",
              help="Runs at a time (local executor).")
@click.option("--retry-failed", is_flag=True, help="Rerun the runs recorded as error or timeout.")
@click.option("--executor", type=click.Choice(["local", "dask"]), default="local", show_default=True,
              help="local: a process per run on this machine; dask: on the cluster at --scheduler.")
@click.option("--scheduler", metavar="ADDRESS", help="Dask scheduler, e.g. tcp://10.0.0.5:8786.")
@click.option("--html-dir", type=click.Path(file_okay=False), default=None,
              help="Write each run finished now as a page here (as solve --html); report links to them.")
@guarded
def batch(suite, alphas, seeds, out, jobs, retry_failed, executor, scheduler, html_dir, **opts):
    """Solve every problem of SUITE (files, or folders of problems) for every α and seed.

    Each finished run is appended to --out at once as one JSON line: the keys of
    `solve --json` plus problem, alpha and seed. A crash or Ctrl-C loses no finished
    run; running the same command again does the rest. Search options are those of
    `solve` and apply to every run.

    --run-time-limit and --memory-limit apply to each run: one that reaches its
    time limit stops (or is killed a few seconds later) and is recorded as a
    timeout; the memory is shared among --jobs unless given.

    Exit codes: 0 every run finished (found or none), 5 some runs ended in an error
    or a timeout (their lines say why), 2 bad input, 130/143/129 interrupted (INT,
    TERM, HUP: the runs still going are stopped, the finished ones kept).
    """
    # α and seed vary per run (settings_of leaves them out)
    config = config_from(SolveConfig, opts, alpha=0.0, seed=0)
    settings = settings_of(config)
    problems = tuple(expand_suite(suite))
    pages = _page_keeper(html_dir, out)
    limits = {"memory_limit": config.memory_limit, "memory_share": jobs if executor == "local" else 1}
    runner = make_executor(executor, jobs, scheduler)
    try:
        plan = BatchRun(Batch(problems, alphas, seeds, settings, limits), out, retry_failed)
        if plan.outcome.repaired:
            click.echo(f"warning: {out} ended in a partial line (a write cut short); removed it, its run is redone",
                       err=True)
        with progress_reporter(len(plan.pending), "batch") as tick:
            outcome = plan.run(runner, config.run_time_limit, _command_line(click.get_current_context()), tick, pages)
    finally:
        runner.close()
    echo_warnings(outcome.warnings)
    _summary(outcome, out, plan.results.lines)
    sys.exit(exits.RUNS_FAILED if outcome.failed else exits.OK)


def _page_keeper(folder: str | None, out: str):
    if folder is None:
        return None
    try:
        os.makedirs(folder, exist_ok=True)
    except OSError as exc:
        raise InputError(f"{folder}: cannot make the folder for the pages (--html-dir): {exc.strerror}") from None
    return PageKeeper(folder, out)


def _summary(outcome, out: str, lines: list) -> None:
    counts = ", ".join(f"{s} {n}" for s, n in sorted(outcome.statuses.items()))
    text = f"batch: {outcome.finished} runs done" + (f" ({counts})" if counts else "") + f" → {out}"
    if outcome.skipped:
        text += f"; {outcome.skipped} of {outcome.wanted} were already there"
    if outcome.retried:
        text += f"; {outcome.retried} failed runs rerun"
    click.echo(text, err=True)
    if outcome.failed:
        final = latest_per_key(lines)
        click.echo(f"{len(outcome.failed)} runs failed (--retry-failed reruns them):", err=True)
        for key in outcome.failed[:SHOWN_FAILURES]:
            click.echo(f"  {key_text(key)}: {final[key].get('reason')}", err=True)
        if len(outcome.failed) > SHOWN_FAILURES:
            click.echo(f"  … and {len(outcome.failed) - SHOWN_FAILURES} more (see {out})", err=True)


def _command_line(ctx) -> str:
    """The command in a canonical form: SUITE and every option given explicitly.
    It goes into each line (``run.command``), so a report can say how it was obtained."""
    words = ["proassist", "batch", *ctx.params["suite"]]
    for param in ctx.command.params:
        if not isinstance(param, click.Option) or ctx.get_parameter_source(param.name) != ParameterSource.COMMANDLINE:
            continue
        value = ctx.params[param.name]
        flag = max(param.opts, key=len)
        if param.is_flag:
            words.append(flag)
        elif isinstance(value, tuple):
            words += [flag, ",".join(f"{v:g}" for v in value)]
        else:
            words += [flag, f"{value:g}" if isinstance(value, float) else str(value)]
    return shlex.join(words)
