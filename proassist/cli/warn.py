"""The front end's warnings on stderr (docs/pddl-frontend.md, read with a warning)."""

from __future__ import annotations

import click


def echo_warnings(warnings) -> None:
    """Each ``file:line:col: message`` once, as ``warning: ...``."""
    for w in dict.fromkeys(warnings):
        click.echo(f"warning: {w}", err=True)
