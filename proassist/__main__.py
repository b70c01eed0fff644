"""`python -m proassist` is the `proassist` command."""

from .cli import main

main()
