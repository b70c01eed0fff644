"""Options defined once: a dataclass field carries its default, its help text and the
values it may take. The run configurations (search/params.py, planners/config.py,
runs/config.py) are built from such fields; the CLI generates its options from them
(cli/options.py) and the Python API constructs the same dataclasses, so every
default lives in one place and every value is checked the same way, wherever it
comes from (``check``, called by each configuration's ``__post_init__``).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

from .pddl.errors import InputError


# Without a Spec's own high: whole numbers are read as C ints by the compiled search
# and the planner; a real number beyond MAX_REAL is a typo, and in the search's
# arithmetic would overflow to inf and NaN.
MAX_WHOLE = 2**31 - 1
MAX_REAL = 1e9
MAX_SECONDS = 1e6  # every time limit (~11.6 days): the planner's waits cannot be longer
MAX_GIB = 2.0**20  # a memory limit (1 PiB), beyond any address space in use
MIN_GIB = 0.1  # below it the interpreter and its imports fail before any run (all commands run at 0.1)


class OptionError(InputError):
    """An option's value outside what it may take (exit 2)."""


@dataclass(frozen=True)
class Spec:
    """What an option may take and how the command line spells it."""

    help: str
    flag: str | None = None  # "--budget" (default: the field's name with dashes)
    short: str | None = None  # "-L"
    low: float | None = None  # the smallest value allowed
    high: float | None = None
    low_open: bool = False  # low itself is not allowed
    nonzero_low: float | None = None  # a value other than 0 (which means "none") must be at least this
    choices: tuple | None = None
    optional: bool = False  # None is allowed (and means "none" / "the default")
    negation: str | None = None  # a boolean's off switch ("--no-polish"); without one, a flag
    metavar: str | None = None
    cli: bool = True  # has a command-line option


def option(default, help: str, **spec):
    """A dataclass field with ``Spec(help, **spec)`` as its metadata."""
    meta = {"option": Spec(help, **spec)}
    if isinstance(default, (list, dict, set)):
        return field(default_factory=lambda: type(default)(default), metadata=meta)
    if dataclasses.is_dataclass(default):
        return field(default_factory=lambda: default, metadata=meta)
    return field(default=default, metadata=meta)


def spec_of(f: dataclasses.Field) -> Spec | None:
    return f.metadata.get("option")


def flag_of(f: dataclasses.Field) -> str:
    s = spec_of(f)
    return (s.flag if s and s.flag else "--" + f.name.replace("_", "-"))


def check(obj) -> None:
    """Every option field of the dataclass ``obj`` within what its Spec allows."""
    hints = {f.name: f.type for f in dataclasses.fields(obj)}
    for f in dataclasses.fields(obj):
        s = spec_of(f)
        if s is None:
            continue
        value = getattr(obj, f.name)
        where = flag_of(f)
        if value is None:
            if not s.optional:
                raise OptionError(f"{where}: a value is required")
            continue
        if s.choices is not None:
            if value not in s.choices:
                raise OptionError(f"{where}: {value!r} is not one of {', '.join(map(str, s.choices))}")
            continue
        kind = _kind(hints[f.name])
        if kind is bool:
            if not isinstance(value, bool):
                raise OptionError(f"{where}: expected true or false, got {value!r}")
            continue
        if kind in (int, float):
            _check_number(where, value, kind, s)


def check_value(cls, name: str, value) -> None:
    """``value`` within what the Spec of ``cls``'s field ``name`` allows (OptionError
    otherwise): for values given apart from a configuration, such as batch's lists."""
    f = next(f for f in dataclasses.fields(cls) if f.name == name)
    _check_number(flag_of(f), value, _kind(f.type), spec_of(f))


def _kind(hint) -> type | None:
    text = hint if isinstance(hint, str) else getattr(hint, "__name__", str(hint))
    for name, kind in (("bool", bool), ("int", int), ("float", float)):
        if text.split("|")[0].strip() == name:
            return kind
    return None


def _check_number(where: str, value, kind: type, s: Spec) -> None:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise OptionError(f"{where}: expected a number, got {value!r}")
    if kind is int and not (isinstance(value, int) or float(value).is_integer()):
        raise OptionError(f"{where}: expected a whole number, got {value!r}")
    if isinstance(value, float) and not math.isfinite(value):
        raise OptionError(f"{where}: expected a finite number, got {value!r}")
    if s.low is not None and (value < s.low or (s.low_open and value == s.low)):
        raise OptionError(f"{where}: must be {'>' if s.low_open else '≥'} {s.low:g}, got {_shown(value)}")
    if s.nonzero_low is not None and value != 0 and value < s.nonzero_low:
        raise OptionError(f"{where}: must be 0 (none) or at least {s.nonzero_low:g}, got {_shown(value)}")
    high = s.high if s.high is not None else MAX_WHOLE if kind is int else MAX_REAL
    if value > high:
        raise OptionError(f"{where}: must be ≤ {high:g}, got {_shown(value)}")


def _shown(value) -> str:
    return f"{value:g}" if isinstance(value, float) or abs(value) < 1e300 else f"{str(value)[:12]}… ({len(str(value))} digits)"


# The cap on listing a belief's states, shared by the planners' side and the
# independent validator (which imports nothing else of the pipeline).
DEFAULT_MAX_BELIEF = 1_000_000
