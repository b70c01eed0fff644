"""``proassist cff build``: Conformant-FF from the user's copy of its source release
(the recipe: planners/cff/recipe.py, third_party/cff/README.md)."""

from __future__ import annotations

import sys

import click

from ..planners.cff import recipe
from . import exits
from .guard import guarded


@click.group()
def cff():
    """The Conformant-FF binary for --planner cff."""


@cff.command()
@click.argument("source", type=click.Path(exists=False))
@click.option("--install-dir", type=click.Path(file_okay=False), default=None,
              help=f"Where to install ff (default: {recipe.install_dir()}, where --planner cff looks).")
@click.option("--limit", "limits", multiple=True, metavar="NAME=N",
              help="Override one of the raised limits: " + ", ".join(f"{k}={v}" for k, v in recipe.LIMITS.items())
                   + " (third_party/cff/README.md).")
@guarded
def build(source, install_dir, limits):
    """Build Conformant-FF from SOURCE (conformant-ff.tgz or its unpacked folder) and install it.

    Exit codes: 0 installed, 1 the build failed (its log is kept and named),
    2 a tool is missing or SOURCE is not the expected release.
    """
    try:
        chosen = dict(recipe.parse_limit(x) for x in limits)
        target = recipe.run(source, install_dir, chosen, echo=click.echo)
    except (recipe.RecipeError, ValueError) as exc:
        click.echo(f"error: {exc}", err=True)
        sys.exit(exits.BAD_INPUT)
    except recipe.BuildFailed as exc:
        click.echo(f"error: {exc}", err=True)
        sys.exit(exits.UNSOLVABLE)
    click.echo(f"installed {target}")
    if install_dir is not None:
        click.echo(f"(not the default location: use --cff {target} or PROASSIST_CFF={target})")
    else:
        click.echo("--planner cff now uses it when neither --cff nor PROASSIST_CFF names another binary")
