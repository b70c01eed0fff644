"""The ``proassist`` command line."""

from __future__ import annotations

import click

from .. import __version__
from .batch_cmd import batch
from .guard import JsonUsageErrors
from .conformant_cmd import conformant
from .joint_cmds import evaluate, validate
from .report_cmd import report
from .solve_cmd import solve
from .validate_cmd import validate_conformant


@click.group(cls=JsonUsageErrors, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(__version__, prog_name="proassist")
def main():
    """Planning for proactive assistance (MA-COPP) and conformant planning.

    Exit codes: 0 success, 1 unsolvable / invalid plan, 2 bad input,
    3 limit reached, 4 no assistive plan, 5 failed runs (batch), 70 internal error,
    130 interrupted.
    """


main.add_command(conformant)
main.add_command(solve)
main.add_command(validate)
main.add_command(evaluate)
main.add_command(validate_conformant)
main.add_command(batch)
main.add_command(report)
