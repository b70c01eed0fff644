"""The reference conformant planner: optimal A* over explicit belief states.

Small and obviously correct, it is the oracle the faster planners are tested
against. A belief node is the frozenset of its states; an action is applicable
when its precondition holds in every state; the goal must hold in every state.
The heuristic is the largest of three admissible bounds: the exact conformant
costs of small projections of the task, added up under a cost partitioning
(belief_pdb.py), which sees that the worlds must be squeezed together; the
maximum over the belief's states of their exact classical cost h*(s) where that
state space is small, else of max(h_max, LM-cut) (hstar.py, hmax.py, lmcut.py);
and the landmarks LM-cut finds from all the states priced together
(belief_landmarks.py), which sees that different worlds need different actions.
Where the projections alone give the largest bound at a start of more than
SMALL_BELIEF states, the other two are not computed in that search.
Where objects are symmetric (symmetry.py: swaps of two objects, and mirrors, that
map the task onto itself), each new belief is replaced by a representative of its class,
and the plan found over representatives is mapped back to real actions.
The search's tables hold each belief as a compact key, and each action's successors
of states are kept: beliefs share most of their states (belief_space.py, compiled
where pip install built it).
"""

from __future__ import annotations

import heapq
import itertools
import time

from ...ground.task import holds
from ..base import INF, LIMIT, SOLVED, UNSOLVABLE, DeadlineReached, Limits, PlanResult
from ..interface import ConformantPlanner
from ..registry import check_supported
from .belief_landmarks import landmark_bound
from .belief_pdb import PatternBound
from .belief_space import belief_space
from .hmax import HMax
from .hstar import HStar
from .lmcut import LMCut
from .symmetry import Symmetries

# Where the projection bound leads at a start of more states than this, the search goes
# without the per-state bounds (each takes a pass over every state of a belief).
SMALL_BELIEF = 16
# Bytes of belief keys kept with their greedy representatives (symmetry.py): a successor met
# again needs no new one, and the representative is a function of the belief, so the search
# is the same.
REPRESENTATIVES = 1 << 28
# States of the start's successors on which both LM-cut tie rules are tried (_pick_ties).
TIE_STATES = 8192
# (docs/reference-planner.md, "Constants": the measurements behind these values)


def _representatives(sym, space, room: int):
    """successor's key -> (its representative, or None where only its key is at hand;
    the swaps that lead there; the representative's key). Greedy representatives are
    kept by the successor's key, up to ``room`` of them (REPRESENTATIVES); the whole
    group's canonical form costs less than the keep."""
    if sym is None:
        return lambda raw: (None, (), raw)
    if sym.whole_group:
        def canonical(raw):
            rb, swaps = sym.representative(space.belief(raw))
            return rb, swaps, space.key(rb)
        return canonical
    kept: dict = {}  # a successor's key -> (swaps, its representative's key)

    def greedy(raw):
        met = kept.get(raw)
        if met is not None:
            return (None, *met)
        rb, swaps, rk = space.greedy(raw, sym)
        if len(kept) >= room:
            kept.clear()
        met = kept[raw] = (swaps, rk)
        return (rb, *met)
    return greedy


class ReferencePlanner(ConformantPlanner):
    name = "reference"
    patterns_suffice = False

    def __init__(self, task, limits: Limits = Limits(), heuristic: str = "hstar",
                 symmetry: bool = True):
        check_supported(self.name, task)  # before any heuristic reads the conditions
        super().__init__(task, limits)
        self.h = HStar(task) if heuristic == "hstar" else HMax(task)
        self.lmcut = self.h.lmcut if heuristic == "hstar" else None
        self.patterns = PatternBound(task, self.mask) if heuristic == "hstar" else None
        self.use_symmetry = symmetry
        self._symmetries = None  # found on the first search: a planner may never be asked
        self._ties_picked = False  # see _pick_ties
        self.space = belief_space(task, self.mask, self.merge)

    def heuristic(self, b) -> float:
        if self.patterns is None:
            return self.h.belief(b)
        v = self.patterns(b)  # the cheapest of the three: a dead end it finds costs nothing more
        if v == INF or self.patterns_suffice:
            return v
        v = max(v, self.h.belief(b))
        if v == INF:
            return v
        return max(v, landmark_bound(self.lmcut, b, self.h.deadline))

    def _solve(self, start: frozenset) -> PlanResult:
        deadline = time.perf_counter() + self.limits.time_s if self.limits.time_s else None
        self.h.deadline = deadline  # h* may explore large state spaces: it must stop in time too
        if self.patterns is not None:
            self.patterns.deadline = deadline
        self.expanded = 0
        try:
            return self._search(start, deadline)
        except DeadlineReached:
            return PlanResult(LIMIT, stats={"expanded": self.expanded}, message="time limit")
        except MemoryError:  # the search's structures are gone with its frame (runs/memory_limit.py)
            return PlanResult(LIMIT, stats={"expanded": self.expanded}, message="memory limit")

    def _search(self, start: frozenset, deadline) -> PlanResult:
        task, lim = self.task, self.limits
        goal, actions = task.goal, task.actions
        self.patterns_suffice = False
        if self.use_symmetry and self._symmetries is None:
            self._symmetries = Symmetries(task)
            if self.patterns is not None:  # before its first call: it prepares then
                self.patterns.symmetries = self._symmetries.generators()
        h0 = self.heuristic(start)
        if self.patterns is not None and 0 < h0 < INF:
            # any one of the bounds keeps A* optimal (see SMALL_BELIEF)
            self.patterns_suffice = self.patterns(start) >= h0 and len(start) > SMALL_BELIEF
        if self.lmcut is not None and not self._ties_picked and not self.patterns_suffice:
            self._ties_picked = True  # on the first search that uses the landmark bound
            if self._pick_ties(start):
                h0 = self.heuristic(start)  # no smaller: the rule kept gives the larger bound
        if h0 == INF:
            if self.h.belief(start) == INF:
                why = "goal unreachable from some state"
            else:
                why = "a projection of the task has no conformant plan"
            return PlanResult(UNSOLVABLE, stats={"expanded": 0}, message=why)
        sym = self._symmetries or None  # no swap at all: the plain search, at no cost
        space = self.space  # g, hval, parent and the heap hold beliefs by key
        space.begin()
        represent = _representatives(sym, space, max(1, REPRESENTATIVES // (4 * len(start) + 100)))
        k0 = space.key(start)
        g = {k0: 0.0}
        hval = {k0: h0}  # also of the dead-end beliefs, which are never stored in g
        parent = {k0: None}
        # ties on f go to the smaller h, then to the newest belief: on a plateau of equal f
        # the search goes on from where it just was, instead of breadth-first over the
        # plateau (comm_c-08: 53 beliefs expanded; oldest-first had not finished after 17,000)
        tie = itertools.count()
        heap = [(h0, h0, -next(tie), 0.0, k0)]  # (f, h, newest first, g, belief key)
        expanded = 0
        while heap:
            _, _, _, g_here, key = heapq.heappop(heap)
            if g_here > g[key]:
                continue  # stale entry: b was reached more cheaply since
            if all(holds(goal, s) for s in space.belief(key)):
                return PlanResult(SOLVED, self._plan(parent, key, sym), g_here, {"expanded": expanded})
            expanded += 1
            self.expanded = expanded
            if lim.expansions is not None and expanded > lim.expansions:
                return PlanResult(LIMIT, stats={"expanded": expanded}, message="expansion limit")
            if deadline is not None and time.perf_counter() > deadline:
                return PlanResult(LIMIT, stats={"expanded": expanded}, message="time limit")
            if lim.max_stored_beliefs is not None and len(g) > lim.max_stored_beliefs:
                return PlanResult(LIMIT, stats={"expanded": expanded},
                                  message=f"belief limit ({lim.max_stored_beliefs:,} stored)")
            images = {}  # successors several actions lead to get one representative and key
            for ai, raw in space.successors(key):
                rep = images.get(raw)
                if rep is None:  # one belief per class of symmetric ones (symmetry.py)
                    rep = images[raw] = represent(raw)
                succ, swaps, succ_key = rep  # succ None: decoded below if its bound is not known
                g_succ = g_here + actions[ai].cost
                if g_succ < g.get(succ_key, INF):
                    if deadline is not None and time.perf_counter() > deadline:
                        return PlanResult(LIMIT, stats={"expanded": expanded}, message="time limit")
                    h_succ = hval.get(succ_key)
                    if h_succ is None:
                        h_succ = hval[succ_key] = self.heuristic(space.belief(succ_key) if succ is None else succ)
                    if h_succ == INF:
                        continue
                    g[succ_key] = g_succ
                    parent[succ_key] = (key, ai, swaps)
                    heapq.heappush(heap, (g_succ + h_succ, h_succ, -next(tie), g_succ, succ_key))
        return PlanResult(UNSOLVABLE, stats={"expanded": expanded}, message="search space exhausted")

    def _pick_ties(self, start) -> bool:
        """LM-cut's rule on ties (lmcut.py) changes its cuts, and with them the
        landmark bound, the better way round depending on the domain (B0: uts_l-08 46
        keeping the old choice against 37, dispose-06-01 70 against 72): both are tried
        on the start belief, then on its first successors (TIE_STATES) if they tie,
        and the larger kept.
        Whether the rule changed."""
        deadline, space = self.h.deadline, self.space
        other = LMCut(self.task, keep_ties=not self.lmcut.keep_ties)
        mine, theirs = (landmark_bound(lm, start, deadline) for lm in (self.lmcut, other))
        if mine == theirs:  # (the successors that are the start itself would add alike)
            after, room = [], TIE_STATES
            for _, k in space.successors(space.key(start)):
                b = space.belief(k)
                if len(b) > room:
                    break
                room -= len(b)
                after.append(b)
            mine, theirs = (sum(landmark_bound(lm, b, deadline) for b in after) for lm in (self.lmcut, other))
        if theirs > mine:
            self.h.lmcut = self.lmcut = other
        return theirs > mine

    def _plan(self, parent: dict, b, sym) -> tuple:
        steps = []
        while parent[b] is not None:
            b, ai, swaps = parent[b]
            steps.append((ai, swaps))
        steps.reverse()
        if sym is None:
            return tuple(self.task.actions[ai].name for ai, _ in steps)
        return sym.unfold(steps)

