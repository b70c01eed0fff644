"""Turn every failure into a message and a documented exit code, never a traceback;
with ``--json``, also into one JSON object on stdout (docs/reliability.md, "JSON on
every exit"): ``{"status": "error" | "limit" | "failed" | "interrupted", "reason": ...}``."""

from __future__ import annotations

import functools
import os
import traceback

import click

from .. import signals
from ..api import LimitReached
from ..files import OutputError
from ..pddl.errors import InputError
from ..planners.base import EXCEEDS_PLANNER, FAILED, LIMIT
from ..runs.deadline import RunTimeLimit
from . import exits
from .output import Answer, end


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
                _end(signals.exit_code(exc), "interrupted", signals.describe(exc), as_json)
            except (RunTimeLimit, LimitReached) as exc:  # no answer within the limits (or from H's planner)
                code, status = ENDS.get(getattr(exc, "status", LIMIT), (exits.LIMIT, "limit"))
                _end(code, status, str(exc), as_json)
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


# how a run that got no answer from H's planner ends, by the planner's status
ENDS = {FAILED: (exits.PLANNER_FAILED, "failed"), EXCEEDS_PLANNER: (exits.EXCEEDS_PLANNER, EXCEEDS_PLANNER)}
PREFIXES = {"error": "error: ", "failed": "error: ", EXCEEDS_PLANNER: "error: ", "limit": "limit: ",
            "interrupted": ""}


def _end(code: int, status: str, message: str, as_json: bool, prefix: bool = True):
    end(code, status, message, as_json, shown=(PREFIXES[status] if prefix else "") + message)


def _located(exc) -> bool:
    return getattr(exc, "line", 0) > 0 and hasattr(exc, "file")

