"""Turn every failure into a message and a documented exit code, never a traceback;
with ``--json``, also into one JSON object on stdout (docs/reliability.md, "JSON on
every exit"): ``{"status": "error" | "limit" | "failed" | "interrupted", "reason": ...}``."""

from __future__ import annotations

import functools
import os
import sys
import traceback

import click

from .. import signals
from ..api import LimitReached
from ..files import OutputError
from ..pddl.errors import InputError
from ..planners.base import FAILED, LIMIT
from ..runs.deadline import RunTimeLimit
from . import exits
from .output import Answer, emit_json


class JsonUsageErrors(click.Group):
    """A group whose usage errors (an option's value that is not a number, a folder
    given for a file, an unknown option) print a JSON object too when the command
    line asks for ``--json``: click reports them before the command, and its guard,
    runs. Otherwise click's own handling, exit 2."""

    def main(self, args=None, prog_name=None, complete_var=None, standalone_mode=True, **extra):
        if not standalone_mode:
            return super().main(args, prog_name, complete_var, standalone_mode, **extra)
        argv = list(sys.argv[1:] if args is None else args)
        Answer.printed = False
        try:
            code = super().main(argv, prog_name, complete_var, standalone_mode=False, **extra)
        except click.ClickException as exc:
            exc.show()
            if "--json" in argv and not Answer.printed:
                _json_or_nothing({"status": "error", "reason": exc.format_message()})
            sys.exit(exc.exit_code)
        except click.Abort:
            click.echo("Aborted!", err=True)
            sys.exit(1)
        sys.exit(code if isinstance(code, int) else exits.OK)


def guarded(fn):
    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        as_json = bool(kwargs.get("as_json"))
        Answer.printed = False
        with signals.handled():
            try:
                return fn(*args, **kwargs)
            except (click.exceptions.Exit, click.ClickException, SystemExit):
                raise
            except InputError as exc:
                _end(exits.BAD_INPUT, "error", str(exc), as_json, prefix=not _located(exc))
            except KeyboardInterrupt as exc:  # Ctrl-C, TERM, HUP (signals.py)
                _end(signals.exit_code(exc), "interrupted", f"interrupted ({exc or 'SIGINT'})", as_json)
            except (RunTimeLimit, LimitReached) as exc:  # no answer within the limits (or H's planner failed)
                failed = getattr(exc, "status", LIMIT) == FAILED
                _end(exits.PLANNER_FAILED if failed else exits.LIMIT, "failed" if failed else "limit", str(exc),
                     as_json)
            except MemoryError:  # outside a planner's search, which answers it as a limit itself
                _end(exits.LIMIT, "limit", "out of memory (raise --memory-limit, or give the run more memory)",
                     as_json)
            except OutputError as exc:
                _end(exits.IO_ERROR, "error", str(exc), as_json and exc.where != "standard output")
            except RecursionError:
                _end(exits.BAD_INPUT, "error", "input nested too deeply to process", as_json)
            except OSError as exc:  # an I/O failure no stage turned into a message of its own
                where = f"{exc.filename}: " if exc.filename else ""
                _end(exits.IO_ERROR, "error", f"{where}{exc.strerror or exc}", as_json)
            except Exception as exc:  # a bug: say so; PROASSIST_DEBUG=1 prints the trace
                if os.environ.get("PROASSIST_DEBUG"):
                    traceback.print_exc()
                _end(exits.INTERNAL, "error", f"internal error: {type(exc).__name__}: {exc} "
                     "(set PROASSIST_DEBUG=1 for the trace; please report it)", as_json, prefix=False)

    return wrapper


PREFIXES = {"error": "error: ", "failed": "error: ", "limit": "limit: ", "interrupted": ""}


def _end(code: int, status: str, message: str, as_json: bool, prefix: bool = True):
    click.echo((PREFIXES[status] if prefix else "") + message, err=True)
    if as_json and not Answer.printed:
        _json_or_nothing({"status": status, "reason": message})
    sys.exit(code)


def _json_or_nothing(record: dict) -> None:
    try:
        emit_json(record)
    except OutputError:
        pass  # stdout itself is gone: the message on stderr is all there is


def _located(exc) -> bool:
    return getattr(exc, "line", 0) > 0 and hasattr(exc, "file")

