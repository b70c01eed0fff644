"""The files a user names. Reading: regular files only; a device or a FIFO is
refused before it is opened: /dev/zero would be read into memory forever, a FIFO
nobody writes to would block the run before any limit could stop it. Writing: a
failure (a full disk, a read-only folder, a path through a file) is an
OutputError naming the path, which the CLI exits 74 on (cli/exits.py)."""

from __future__ import annotations

import os
import stat

from .pddl.errors import InputError


def read_regular(path: str, what: str = "file") -> bytes:
    """The bytes of the regular file ``path`` (InputError otherwise, naming ``what``)."""
    try:
        mode = os.stat(path).st_mode
        if stat.S_ISDIR(mode):
            raise InputError(f"{path}: a folder, not a {what}")
        if not stat.S_ISREG(mode):
            raise InputError(f"{path}: not a regular file (a device, FIFO or socket); give a {what}")
        with open(path, "rb") as fh:
            return fh.read()
    except OSError as exc:
        raise InputError(f"{path}: cannot read file: {exc.strerror}") from None


def read_text(path: str, what: str = "file") -> str:
    """``path`` as UTF-8 text, line ends read as Python's text mode reads them."""
    data = read_regular(path, what)
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        col = exc.start - (data.rfind(b"\n", 0, exc.start) + 1) + 1
        raise NotText(path, line, col, exc.reason) from None
    return text.replace("\r\n", "\n").replace("\r", "\n")


class NotText(InputError):
    """Bytes that are not UTF-8, from a line and column (in bytes) of the file on."""

    def __init__(self, file: str, line: int, col: int, reason: str):
        self.message = f"file is not UTF-8 text ({reason})"
        self.file, self.line, self.col = file, line, col
        super().__init__(f"{file}:{line}:{col}: {self.message}")


class OutputError(Exception):
    """``where`` (a path, or "standard output") could not be written."""

    def __init__(self, where: str, exc: OSError | str):
        self.where = where
        why = exc if isinstance(exc, str) else exc.strerror or str(exc)
        super().__init__(f"{where}: cannot write: {why}")


def write_text(path: str, text: str) -> None:
    """``text`` into ``path``, the whole write checked (a full device fails at the flush)."""
    try:
        with open(path, "w") as fh:
            fh.write(text)
    except OSError as exc:
        raise OutputError(path, exc) from None


def make_folder(path: str) -> None:
    """``path`` as a folder (made with its parents if missing)."""
    if os.path.exists(path) and not os.path.isdir(path):
        raise OutputError(path, "it exists and is not a folder")
    try:
        os.makedirs(path, exist_ok=True)
    except OSError as exc:
        raise OutputError(path, exc) from None
