"""JSON as RFC 8259 has it, in and out: Python's json module writes ``Infinity`` and
``NaN`` (which no other JSON reader takes) and reads them back. Everything proassist
prints with ``--json`` or writes to a results file goes through ``dumps``; every JSON
it reads, through ``loads``.

A number that is not finite is written as ``null``: an infinite cost (a sum of
action costs that overflows a double, or H's cost when she has no plan) and an
undefined value alike. The keys that can hold one are documented with them
(docs/reliability.md, "JSON on every exit").
"""

from __future__ import annotations

import json
import math


def finite(value):
    """``value`` with every float that is not finite replaced by None, at any depth."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {k: finite(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [finite(v) for v in value]
    return value


def dumps(value, **kwargs) -> str:
    return json.dumps(finite(value), allow_nan=False, **kwargs)


def _refuse(name: str):
    raise ValueError(f"{name} is not JSON")


def loads(text):
    """Like json.loads, but ``NaN``, ``Infinity`` and ``-Infinity`` are errors (ValueError)."""
    return json.loads(text, parse_constant=_refuse)
