"""The results file of ``proassist batch``: one JSON line per finished run.

A line holds the keys of ``solve --json`` plus ``problem`` (the path as given),
``alpha`` and ``seed``, which together are the run's key; ``params`` (the
settings shared by every run of the batch) and ``run`` (where, when and how long:
the only part that may differ between two runs of the same key).

Only the batch's parent process writes, one whole line per ``write`` followed by
an fsync, so a crash or a kill loses at most the line being written. A last line
without its newline is such a torn write: readers ignore it, the batch cuts it
off before appending.
"""

from __future__ import annotations

import math
import os
import tempfile

from .. import strict_json
from ..files import read_regular
from ..pddl.errors import InputError
from ..runs.records import unfinished

FAILED = ("error", "timeout")  # statuses of runs that did not finish; --retry-failed reruns them


def run_key(line: dict) -> tuple:
    return (line["problem"], float(line["alpha"]), int(line["seed"]))


NUMBERS = ("unassisted_cost", "human_cost", "decrease_pct", "k", "joint_length", "objective", "iterations",
           "time_s")  # what the report averages: a number or null
MAPPINGS = ("size", "params", "run")  # an object or null
TEXTS = ("reason", "domain")  # a string or null


def line_problem(line) -> str | None:
    """What makes ``line`` (parsed JSON) not a result line the batch and the report can
    use, or None. Lines are read back from a file anyone may have edited, so every
    field they read is checked here once, rather than failing later in a table."""
    if not isinstance(line, dict):
        return "not a JSON object"
    for name in ("problem", "alpha", "seed", "status"):
        if name not in line:
            return f"no {name!r}"
    if not isinstance(line["problem"], str) or not isinstance(line["status"], str):
        return "'problem' and 'status' must be strings"
    if not _number(line["alpha"]) or not 0 <= line["alpha"] <= 1:
        return f"'alpha' must be a number in [0, 1], not {line['alpha']!r}"
    if not _number(line["seed"]) or line["seed"] != int(line["seed"]) or line["seed"] < 0:
        return f"'seed' must be a whole number ≥ 0, not {line['seed']!r}"
    for name in NUMBERS:
        if line.get(name) is not None and not _number(line[name]):
            return f"{name!r} must be a number or null, not {line[name]!r}"
    for names, kind, what in ((MAPPINGS, dict, "an object"), (TEXTS, str, "a string")):
        for name in names:
            if line.get(name) is not None and not isinstance(line[name], kind):
                return f"{name!r} must be {what} or null"
    wall = (line.get("run") or {}).get("wall_s")
    if wall is not None and not _number(wall):
        return "'run.wall_s' must be a number"
    if any(v is not None and not _number(v) for v in (line.get("size") or {}).values()):
        return "the values of 'size' must be numbers"
    return None


def _number(x) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def key_text(key: tuple) -> str:
    return f"{key[0]} α={key[1]:g} seed={key[2]}"


failure = unfinished  # a run that did not finish: every key of the solve record, empty (runs/records.py)


def read_lines(path: str) -> tuple[list, int]:
    """(the result lines of ``path``, byte length of its complete lines).

    A malformed line before the last one is an error (with its line number): the
    batch never writes one, so something else has edited the file."""
    data = read_regular(path)
    lines, end = [], 0
    for number, raw in enumerate(data.split(b"\n"), 1):
        complete = end + len(raw) < len(data)  # followed by a newline
        if not raw.strip():
            end += len(raw) + complete
            continue
        try:
            line = strict_json.loads(raw)
            why = line_problem(line)
        except ValueError as exc:
            why = f"not JSON ({exc})"
        if why is not None:
            if not complete:
                break  # a torn last write: not part of the results
            raise InputError(f"{path}:{number}: not a result line of proassist batch: {why}")
        if not complete:
            break  # valid JSON but no newline yet: treat like any torn write, the run is redone
        lines.append(line)
        end += len(raw) + 1
    return lines, end


def latest_per_key(lines: list) -> dict:
    """key -> line; a later line for the same key replaces an earlier one."""
    return {run_key(line): line for line in lines}


class ResultsWriter:
    """Appends lines to the results file, durably, after repairing a torn last line."""

    def __init__(self, path: str):
        self.path = path
        self.lines, end = read_lines(path) if os.path.exists(path) else ([], 0)
        self.repaired = os.path.exists(path) and os.path.getsize(path) != end
        try:
            if self.repaired:
                os.truncate(path, end)
            os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
            self.fh = open(path, "a")
        except OSError as exc:  # before any run, not after the first one
            raise InputError(f"{path}: cannot write the results file: {exc.strerror}") from None

    def drop(self, keys: set) -> int:
        """Remove the lines of ``keys`` (to rerun them), replacing the file atomically."""
        keep = [line for line in self.lines if run_key(line) not in keys]
        dropped = len(self.lines) - len(keep)
        if dropped:
            folder = os.path.dirname(os.path.abspath(self.path))
            fd, tmp = tempfile.mkstemp(dir=folder, prefix=".results-")
            with os.fdopen(fd, "w") as fh:
                fh.writelines(_text(line) for line in keep)
                fh.flush()
                os.fsync(fh.fileno())
            self.fh.close()
            os.replace(tmp, self.path)
            self.fh = open(self.path, "a")  # the new file, not the replaced one
            self.lines = keep
        return dropped

    def append(self, line: dict) -> None:
        self.fh.write(_text(line))
        self.fh.flush()
        os.fsync(self.fh.fileno())
        self.lines.append(line)

    def close(self) -> None:
        self.fh.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def _text(line: dict) -> str:
    return strict_json.dumps(line, ensure_ascii=False) + "\n"
