"""A progress bar on stderr for long runs, silent when stderr is not a terminal."""

from __future__ import annotations

import contextlib
import sys

import click


@contextlib.contextmanager
def progress_reporter(total: int | None, label: str):
    """Yields a tick(count) callback (or None when there is no terminal)."""
    if not sys.stderr.isatty():
        yield None
        return
    if total is None:  # unknown length: a counter
        last = [0]

        def tick(n):
            if n - last[0] >= 1000:
                last[0] = n
                click.echo(f"\r{label}: {n} nodes", err=True, nl=False)

        yield tick
        click.echo("", err=True)
        return
    with click.progressbar(length=total, label=label, file=sys.stderr) as bar:
        done = [0]

        def tick(n):
            bar.update(n - done[0])
            done[0] = n

        yield tick
