"""The ``proassist`` group's handling of click's usage errors."""

from __future__ import annotations

import sys

import click

from . import exits
from .output import Answer, emit_json_if_possible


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
                emit_json_if_possible({"status": "error", "reason": exc.format_message()})
            sys.exit(exc.exit_code)
        except click.Abort:
            click.echo("Aborted!", err=True)
            sys.exit(1)
        sys.exit(code if isinstance(code, int) else exits.OK)
