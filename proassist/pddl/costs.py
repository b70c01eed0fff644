"""Which numbers can be action costs: 0, or a normal double from the smallest
normal one (about 2.2e-308) to 1e290.

Below that range a double is subnormal (1e-320 keeps 3 significant digits, 1e-400
becomes 0): the cost read would not be the cost written. Above it, sums could
overflow: any sum of fewer than 10^18 costs of at most 1e290 (more actions than a
plan or a relaxed plan can hold) stays below 1e308, so plan costs, heuristic
values and the JSON never become inf. The parser, the grounder (function values,
an action's summed increases), the native planner's task file and its reader
(planner/src/fields.hpp) all apply this one rule.
"""

from __future__ import annotations

import math
import re
import sys

MIN_COST = sys.float_info.min
MAX_COST = 1e290
_NONZERO_MANTISSA = re.compile(r"^[^eE]*[1-9]")


def cost_error(value: float, text: str | None = None) -> str | None:
    """Why ``value`` (read from ``text``, if given) cannot be an action cost; None if it can."""
    if math.isnan(value) or value < 0:
        return f"action costs must not be negative, found {text or repr(value)}"
    if value > MAX_COST:  # also inf
        return f"action costs must be at most 1e290 (so that sums of costs stay finite), found {text or repr(value)}"
    underflows = value == 0 and text is not None and _NONZERO_MANTISSA.match(text)
    if underflows or 0 < value < MIN_COST:
        return (f"action costs must be 0 or at least {MIN_COST!r} (the smallest normal double; "
                f"smaller ones lose their digits), found {text or repr(value)}")
    return None
