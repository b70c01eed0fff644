"""Conformant-FF's fixed limits: which a binary has, whether a query is past them,
and its messages about them.

The release sizes its arrays at compile time (``ff.h``) and its problem grammar is
right-recursive, so bison's parse stack (``YYMAXDEPTH``) bounds the number of :init
entries. A query past one of them is not a time or memory limit — no option of
proassist changes it — so it gets its own status, ``exceeds-planner`` (exit 6).
A binary built by the recipe records its limits beside it (recipe.py); for any
other, the release's are assumed.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from .dialect import QuerySize
from .recipe import RELEASE_LIMITS, read_limits

# Conformant-FF's own words when an array is full: "increase MAX_PLAN_LENGTH! currently 500",
# "too many U edges! increase MAX_UEDGES (now 110)", "too many constants!", bison's "memory exhausted"
MESSAGE = re.compile(r"too many|increase MAX_|memory exhausted", re.I)
REBUILD = "rebuild it with larger ones: proassist cff build (third_party/cff/README.md)"


@dataclass(frozen=True)
class BinaryLimits:
    values: dict  # name -> value, the names of recipe.RELEASE_LIMITS
    recorded: bool  # True: written by the recipe beside the binary; False: the release's, assumed

    @classmethod
    def of(cls, binary: str) -> BinaryLimits:
        recorded = read_limits(binary)
        return cls(recorded or dict(RELEASE_LIMITS), recorded is not None)

    def past(self, size: QuerySize) -> str | None:
        """What in ``size`` is beyond these limits, or None."""
        v, over = self.values, []
        if size.predicates > v["MAX_PREDICATES"]:
            over.append(f"{size.predicates:,} predicates (MAX_PREDICATES {v['MAX_PREDICATES']:,})")
        if size.init_items >= v["YYMAXDEPTH"]:
            over.append(f"{size.init_items:,} :init entries (parse stack YYMAXDEPTH {v['YYMAXDEPTH']:,})")
        return "; ".join(over) or None

    def explain(self, stdout: str, stderr: str, size: QuerySize) -> str | None:
        """Why a failed run failed on a fixed limit, or None if nothing says so: the
        binary's own message, or a syntax error on a query past the parse stack or the
        predicate table (the release reports those as syntax errors)."""
        for line in (stdout + "\n" + stderr).splitlines():
            if MESSAGE.search(line):
                return exceeds(f"Conformant-FF says {line.strip()!r}")
        over = self.past(size)
        if over and "syntax error" in (stdout + stderr).lower():
            whose = "its" if self.recorded else "the 2008 release's"
            return exceeds(f"its syntax error comes from a query past {whose} limits: {over}")
        return None


def exceeds(what: str) -> str:
    return f"the query exceeds Conformant-FF's fixed limits ({what}); {REBUILD}"
