"""A command's answer on stdout, printed once (so that an error after it does not
append a second JSON object). A stdout that cannot be written (a full disk, a
closed pipe) is an OutputError, exit 74, never a traceback. Commands print their
answer before writing any file they were asked for (files.write_text), so a file
that fails loses no answer."""

from __future__ import annotations

import os
import sys

import click

from .. import strict_json
from ..files import OutputError


class Answer:
    """Whether the command's answer reached stdout (the guard then adds nothing)."""

    printed = False


def emit(text: str) -> None:
    try:
        click.echo(text)
    except OSError as exc:
        _silence_stdout()
        raise OutputError("standard output", exc) from None
    Answer.printed = True


def emit_json(record: dict) -> None:
    emit(strict_json.dumps(record))


def emit_json_if_possible(record: dict) -> None:
    """``record`` as JSON, unless stdout itself is gone (the message on stderr is then all there is)."""
    try:
        emit_json(record)
    except OutputError:
        pass


def end(code: int, status: str, reason: str, as_json: bool, shown: str | None = None):
    """Exit ``code`` without an answer: ``shown`` on stderr (the reason itself by
    default; "" when it is printed already) and, under ``--json``, unless the answer
    is out already, ``{"status": status, "reason": reason}`` on stdout."""
    text = reason if shown is None else shown
    if text:
        click.echo(text, err=True)
    if as_json and not Answer.printed:
        emit_json_if_possible({"status": status, "reason": reason})
    sys.exit(code)


def _silence_stdout() -> None:
    """Point stdout at /dev/null so that the interpreter's flush at exit, which would
    fail the same way, adds no second error."""
    try:
        fd = os.open(os.devnull, os.O_WRONLY)
        os.dup2(fd, sys.stdout.fileno())
        os.close(fd)
    except (OSError, ValueError, AttributeError):  # not a real file (a test's capture)
        pass
