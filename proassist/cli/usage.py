"""The ``proassist`` group's handling of click's usage errors."""

from __future__ import annotations

import sys

import click

from .. import signals
from . import exits
from .output import Answer, end


class JsonUsageErrors(click.Group):
    """A group whose usage errors (an option's value that is not a number, a folder
    given for a file, an unknown option) print a JSON object too when the command
    line asks for ``--json``: click reports them before the command, and its guard,
    runs. Otherwise click's own handling, exit 2."""

    def main(self, args=None, prog_name=None, complete_var=None, standalone_mode=True, **extra):
        if not standalone_mode:
            return super().main(args, prog_name, complete_var, standalone_mode, **extra)
        argv = list(sys.argv[1:] if args is None else args)
        as_json = "--json" in argv
        Answer.printed = False
        try:
            with signals.handled():  # from the start: a signal while click reads the options ends the same way
                try:
                    code = super().main(argv, prog_name, complete_var, standalone_mode=False, **extra)
                except click.ClickException as exc:
                    exc.show()
                    end(exc.exit_code, "error", exc.format_message(), as_json, shown="")
                except click.Abort as exc:  # click's form of a KeyboardInterrupt (and of EOF at a prompt)
                    cause = exc.__cause__ or exc.__context__
                    if isinstance(cause, KeyboardInterrupt):
                        end(signals.exit_code(cause), "interrupted", signals.describe(cause), as_json)
                    end(1, "error", "aborted", as_json)
        except KeyboardInterrupt as exc:  # a signal as the command ended, its handlers not yet restored
            end(signals.exit_code(exc), "interrupted", signals.describe(exc), as_json)
        sys.exit(code if isinstance(code, int) else exits.OK)

