"""PDDL text -> nested lists of symbols, each carrying its file position.

PDDL is case-insensitive, so symbols are lower-cased here, once.
"""

from __future__ import annotations

import re

from .. import files  # a module reference: files imports pddl.errors, which runs pddl/__init__ first
from .errors import PDDLError

_TOKEN = re.compile(r"\s+|;[^\n]*|\(|\)|[^\s();]+")
# Real PDDL nests a dozen levels; the recursive stages after parsing (formulas,
# grounding, validation) must stay far below Python's recursion limit.
MAX_DEPTH = 100


class Sym(str):
    """A symbol with the position where it starts."""

    __slots__ = ("file", "line", "col")

    def __new__(cls, text: str, file: str, line: int, col: int):
        obj = super().__new__(cls, text)
        obj.file, obj.line, obj.col = file, line, col
        return obj


class SList(list):
    """A parenthesised list with the position of its '('."""

    __slots__ = ("file", "line", "col")

    def __init__(self, file: str, line: int, col: int):
        super().__init__()
        self.file, self.line, self.col = file, line, col


def error_at(node, message: str) -> PDDLError:
    """A PDDLError located at a Sym or SList."""
    return PDDLError(message, node.file, node.line, node.col)


def parse_sexprs(text: str, file: str = "<string>") -> list:
    """Read every top-level expression of ``text``."""
    top = SList(file, 1, 1)
    stack = [top]
    line, line_start = 1, 0
    pos = 0
    n = len(text)
    while pos < n:
        m = _TOKEN.match(text, pos)
        if m is None:  # only possible for characters the regex cannot take
            raise PDDLError(f"unexpected character {text[pos]!r}", file, line, pos - line_start + 1)
        tok = m.group()
        col = pos - line_start + 1
        if tok == "(":
            if len(stack) > MAX_DEPTH:
                raise PDDLError(f"expressions nested more than {MAX_DEPTH} levels deep are not supported",
                                file, line, col)
            lst = SList(file, line, col)
            stack[-1].append(lst)
            stack.append(lst)
        elif tok == ")":
            if len(stack) == 1:
                raise PDDLError("unexpected ')' with no matching '('", file, line, col)
            stack.pop()
        elif tok[0].isspace():
            nl = tok.count("\n")
            if nl:
                line += nl
                line_start = pos + tok.rfind("\n") + 1
        elif tok[0] != ";":
            stack[-1].append(Sym(tok.lower(), file, line, col))
        pos = m.end()
    if len(stack) > 1:
        opened = stack[-1]
        raise PDDLError(
            f"unexpected end of file: expected ')' to close the '(' opened at "
            f"{opened.line}:{opened.col}",
            file,
            line,
            n - line_start + 1,
        )
    return list(top)


def parse_file(path: str) -> list:
    try:
        text = files.read_text(path, "PDDL file")
    except files.NotText as exc:  # a PDDL error, at the first byte that is not UTF-8
        raise PDDLError(exc.message, path, exc.line, exc.col) from None
    return parse_sexprs(text, path)
