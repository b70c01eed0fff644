"""The one error type for bad input, so the CLI can map it to exit code 2."""

from __future__ import annotations


class InputError(Exception):
    """Anything wrong with what the user gave us (files, plans, options)."""

    exit_code = 2


class PDDLError(InputError):
    """A syntax or semantic error at a position in a PDDL file.

    ``str(err)`` is ``file:line:col: message`` so editors can jump to it; an error
    without a true position (line 0: generated text, a whole file) is not given a
    fake one: ``file: message``, or the message alone when there is no file either.
    """

    def __init__(self, message: str, file: str = "<string>", line: int = 0, col: int = 0):
        self.message = message
        self.file = file
        self.line = line
        self.col = col
        super().__init__(str(self))

    @property
    def located(self) -> bool:
        return self.line > 0

    def __str__(self) -> str:
        if self.located:
            return f"{self.file}:{self.line}:{self.col}: {self.message}"
        return self.message if self.file.startswith("<") else f"{self.file}: {self.message}"

