"""What ``solve --exact`` certifies, for the planner it ran with (docs/search.md).

The exact search covers every R plan with k < L (duplicates and branch-and-bound are
pruned soundly), so its J is the optimum over R's plans *of the C_H the planner
reports*. That is the optimum of J only when the planner's costs are optimal
(``Capabilities.optimal`` in planners/registry.py: the native planner's optimal mode,
the reference planner; not Conformant-FF) and every query got an answer — a node
whose query ended in a limit or a failure counted as a failed node, and might have
been the best.
"""

from __future__ import annotations


def certificate(exhaustive: bool, stop_reason: str, planner: str, optimal: bool, unanswered: int) -> tuple:
    """(certified, what holds): ``exhaustive`` whether every R plan with k < L was
    covered (else ``stop_reason``); ``optimal`` whether ``planner``'s costs are optimal;
    ``unanswered`` the queries that ended in a limit, failure or the planner's fixed limits."""
    if not exhaustive:
        return False, f"not certified: the exact search stopped at its {stop_reason} before covering every R plan"
    if unanswered:
        return False, (f"not certified: every R plan with k < L was covered, but {unanswered} of H's planner "
                       "queries got no answer (a limit or a failure) and counted as failed nodes")
    if not optimal:
        return False, (f"not certified: every R plan with k < L was covered, but H's costs come from {planner}, "
                       "which is not optimal: J is the best over its plans, not the optimum of J")
    return True, f"certified optimal: every R plan with k < L covered, H's costs optimal ({planner})"
