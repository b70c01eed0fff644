"""Warnings of one load: what the front end reads leniently, said once per cause.

A collector belongs to one load (``loader.load_conformant`` / ``load_macopp`` make a
fresh one), so nothing carries over between runs in one process. A cause is a key
naming what is wrong independently of where (a predicate's argument used with a
type it does not declare, a problem's missing ``:domain``); its message points at
the first place it occurs and counts the others, so a domain that misuses one
predicate in twenty actions gives one warning, not twenty.
"""

from __future__ import annotations

from .errors import PDDLError


class Diagnostics:
    """Warnings collected while reading; ``strict`` turns the ones that have a strict
    reading (``lenient``) into errors, as ``--strict`` asks."""

    def __init__(self, strict: bool = False):
        self.strict = strict
        self._first: dict = {}  # cause -> "file:line:col: message", in the order met
        self._again: dict = {}  # cause -> times met after the first

    def warn(self, cause, message: str, loc: tuple) -> None:
        if cause in self._first:
            self._again[cause] = self._again.get(cause, 0) + 1
            return
        file, line, col = loc
        self._first[cause] = f"{file}:{line}:{col}: {message}"

    def lenient(self, cause, message: str, loc: tuple) -> None:
        """Something read although a strict reader would refuse it: an error under
        ``strict``, else a warning saying so."""
        if self.strict:
            raise PDDLError(message, *loc)
        self.warn(cause, message + " (read as written; --strict refuses it)", loc)

    @property
    def warnings(self) -> list:
        out = []
        for cause, text in self._first.items():
            n = self._again.get(cause, 0)
            out.append(text + (f" [and {n} more place{'s' if n > 1 else ''} like it]" if n else ""))
        return out
