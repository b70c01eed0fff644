"""``--html FILE`` of solve, evaluate and validate: the page of the record the
command prints (so the page's figures are those of ``--json``)."""

from __future__ import annotations

import os

import click

from ..files import OutputError
from ..pddl.errors import InputError


def html_option(fn):
    return click.option("--html", "html_path", type=click.Path(dir_okay=False), default=None,
                        help="Also write the run's page to FILE: self-contained HTML (docs/html.md).")(fn)


def check_writable(path: str | None) -> None:
    """Refuse an unwritable FILE before the run, not after it."""
    if path is None:
        return
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder) or not os.access(folder, os.W_OK):
        raise InputError(f"{path}: cannot write the page there (--html): no writable folder {folder}")


def write_page(rec: dict, path: str | None) -> None:
    if path is None:
        return
    from ..report.html_page import write_run_page

    try:
        write_run_page(rec, path)
    except OSError as exc:  # after the answer is printed: an output error, not bad input
        raise OutputError(path, exc) from None
