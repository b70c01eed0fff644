"""The one interface every conformant planner for H implements.

A query is a belief (frozenset of states) and limits; the answer a PlanResult
with a status — never just "no plan". Before a query reaches a backend, states
are projected onto the fluents H's task can read (goal, preconditions, effect
conditions): the others never influence what H can do, so the projected belief
has the same conformant plans and costs, is often much smaller, and transposed
beliefs share a cache entry. States that then differ only in goal fluents nothing
reads are merged into one (world_merge.py), with the same effect.
"""

from __future__ import annotations

import math
import time
from abc import ABC, abstractmethod

from ..belief.errors import BeliefTooLarge
from ..ground.formula import condition_mask
from ..ground.task import Task, mask_of
from .base import FAILED, Limits, PlanResult
from .plan_check import product_states
from .registry import Capabilities, capabilities
from .world_merge import WorldMerge, read_mask


def relevant_mask(task: Task) -> int:
    return read_mask(task) | condition_mask(task.goal)


class ConformantPlanner(ABC):
    """Answers: a cheapest (or some) conformant plan for H's task from a belief."""

    name = "abstract"
    mode: str | None = None  # the backend's search mode, where it has several (registry.py)
    workers = 1  # queries it answers at once (solve_many)

    def __init__(self, task: Task, limits: Limits = Limits()):
        self.task = task
        self.limits = limits
        self.mask = relevant_mask(task)
        self.merge = WorldMerge(task)
        self.cache: dict = {}
        self.queries = 0
        self.cache_hits = 0
        self.invalid_plans = 0  # plans the backend returned that failed the check (answered failed)

    @property
    def capabilities(self) -> Capabilities:
        """What this backend, in its mode, declares it can do (registry.py)."""
        return capabilities(self.name, self.mode)

    def project(self, belief) -> frozenset:
        m = self.mask
        return self.merge(s & m for s in belief)

    def solve(self, belief) -> PlanResult:
        """Plan from ``belief``; results are cached by projected belief."""
        self.queries += 1
        key = self.project(belief)
        hit = self.cache.get(key)
        if hit is not None:
            self.cache_hits += 1
            return hit
        t0 = time.perf_counter()
        result = self._solve(key)
        result.stats.setdefault("time_s", time.perf_counter() - t0)
        result.stats.setdefault("belief_size", len(key))
        if result.status != FAILED:  # a crashed backend may do better next time
            self.cache[key] = result
        return result

    def solve_many(self, beliefs: list) -> list:
        """Answer several beliefs; the uncached ones go to ``_solve_batch`` at once
        (backends that can plan in parallel override it)."""
        keys = [self.project(b) for b in beliefs]
        todo = list(dict.fromkeys(k for k in keys if k not in self.cache))
        fresh = dict(zip(todo, self._solve_batch(todo)))
        for k, result in fresh.items():
            result.stats.setdefault("belief_size", len(k))
            if result.status != FAILED:  # a crashed backend may do better next time
                self.cache[k] = result
        self.queries += len(keys)
        self.cache_hits += len(keys) - len(todo)
        return [fresh[k] if k in fresh else self.cache[k] for k in keys]

    def _solve_batch(self, beliefs: list) -> list:
        """Plan from each projected belief (default: one after the other)."""
        out = []
        for b in beliefs:
            t0 = time.perf_counter()
            result = self._solve(b)
            result.stats.setdefault("time_s", time.perf_counter() - t0)
            out.append(result)
        return out

    def project_components(self, init) -> tuple:
        """An ``InitialBelief`` projected and merged like a belief: (base state, [choices
        of each component that still varies]); components that become constant fold into
        the base. The components share no fluent, so merging the choices of each merges
        the states of their product (ring2_r7's 15,309 worlds become 896)."""
        m, merge = self.mask, self.merge
        base = init.init.fixed & ~mask_of(init.init.free) & m
        comps = []
        for comp in init.components:
            choices = sorted(merge(c & m for c in comp))
            if len(choices) == 1:
                base |= choices[0]
            else:
                comps.append(choices)
        return base, comps

    def solve_init(self, init) -> PlanResult:
        """Plan from an initial belief given as an ``InitialBelief`` (constraints).

        The default lists the states of its projected, merged product (BeliefTooLarge
        when they are more than its cap); planners that can work from the constraints
        themselves override this.
        """
        base, comps = self.project_components(init)
        states = product_states(base, comps, init.cap)
        if states is None:
            size = math.prod(map(len, comps))
            raise BeliefTooLarge(size, init.cap, "initial belief" if size == init.size
                                 else f"initial belief ({init.size} states, merged to {size})")
        return self.solve(states)

    @abstractmethod
    def _solve(self, belief: frozenset) -> PlanResult:
        """Plan from a projected belief."""

    def close(self) -> None:
        pass

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
