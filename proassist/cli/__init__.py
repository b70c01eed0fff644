"""The ``proassist`` command line."""

from __future__ import annotations

import importlib

import click

from .. import __version__
from .usage import JsonUsageErrors

# name -> (module, function): a command's module is imported only when it runs, so
# `proassist solve` does not pay for batch's executors or report's figures
COMMANDS = {
    "conformant": ("conformant_cmd", "conformant"),
    "solve": ("solve_cmd", "solve"),
    "validate": ("joint_cmds", "validate"),
    "evaluate": ("joint_cmds", "evaluate"),
    "validate-conformant": ("validate_cmd", "validate_conformant"),
    "batch": ("batch_cmd", "batch"),
    "report": ("report_cmd", "report"),
    "cff": ("cff_cmd", "cff"),
}


class LazyGroup(JsonUsageErrors):
    def list_commands(self, ctx) -> list:
        return list(COMMANDS) + sorted(set(self.commands) - set(COMMANDS))

    def get_command(self, ctx, name: str):
        if name in self.commands:
            return self.commands[name]
        if name not in COMMANDS:
            return None
        module, function = COMMANDS[name]
        return getattr(importlib.import_module(f".{module}", __name__), function)


@click.group(cls=LazyGroup, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(__version__, prog_name="proassist")
def main():
    """Planning for proactive assistance (MA-COPP) and conformant planning.

    Exit codes: 0 success, 1 unsolvable / invalid plan, 2 bad input,
    3 limit reached, 4 no assistive plan, 5 failed runs (batch), 6 past the
    planner's fixed limits (Conformant-FF), 7 H's planner failed, 70 internal
    error, 74 an output could not be written, 129 hangup (SIGHUP), 130
    interrupted (SIGINT), 143 terminated (SIGTERM).
    """
