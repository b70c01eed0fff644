"""B0: every complete state that satisfies a ground init's constraints.

Free fluents that share no constraint are independent, so the constraint graph
splits into components; each is enumerated alone (backtracking with three-valued
checks) and the belief is their product. Sizes are known before the product is
built, so a belief over the cap is refused without being materialised.
"""

from __future__ import annotations

from ..ground.grounder import GroundInit
from ..pddl.errors import BeliefTooLarge, InputError

DEFAULT_CAP = 1_000_000


class InconsistentInit(InputError):
    pass


def _dnf_vars(dnf: tuple) -> int:
    m = 0
    for pos, neg in dnf:
        m |= pos | neg
    return m


def _dnf_value(dnf: tuple, t: int, f: int):
    """True/False/None of a DNF under a partial assignment (t: known true, f: known false)."""
    undecided = False
    for pos, neg in dnf:
        if pos & f or neg & t:
            continue
        if pos & ~t or neg & ~f:
            undecided = True
            continue
        return True
    return None if undecided else False


def _check(constraint, t: int, f: int) -> bool:
    """False when the constraint is already violated under the partial assignment."""
    kind, dnfs = constraint
    trues = undecided = 0
    for d in dnfs:
        v = _dnf_value(d, t, f)
        if v is True:
            trues += 1
            if kind == "or":
                return True
        elif v is None:
            undecided += 1
    if kind == "or":
        return undecided > 0
    return trues <= 1 and trues + undecided >= 1


class InitialBelief:
    def __init__(self, init: GroundInit, cap: int = DEFAULT_CAP):
        self.init = init
        self.cap = cap
        free = 0
        for i in init.free:
            free |= 1 << i
        parent = {i: i for i in init.free}

        def find(x):
            while parent[x] != x:
                parent[x] = parent[parent[x]]
                x = parent[x]
            return x

        cons_vars = []
        for c in init.constraints:
            m = 0
            for d in c[1]:
                m |= _dnf_vars(d)
            if not m & free:  # over fixed fluents only: decide it once, now
                if not _check(c, init.fixed & m, ~init.fixed & m):
                    raise InconsistentInit("the initial belief is empty: a constraint can never hold")
                continue
            bits = [i for i in init.free if m >> i & 1]
            for a, b in zip(bits, bits[1:]):
                parent[find(a)] = find(b)
            cons_vars.append((c, m & free, m))
        groups: dict = {}
        for i in init.free:
            groups.setdefault(find(i), []).append(i)
        self.components = []  # list of lists of partial states (ints over the component's fluents)
        size = 1
        for root in sorted(groups):
            vars_ = groups[root]
            vmask = 0
            for i in vars_:
                vmask |= 1 << i
            cons = [(c, m) for c, fm, m in cons_vars if fm & vmask]
            sols = self._enumerate(vars_, cons)
            if not sols:
                raise InconsistentInit("the initial belief is empty: its constraints contradict each other")
            self.components.append(sols)
            size *= len(sols)
        self.size = size

    def _enumerate(self, vars_: list, cons: list) -> list:
        fixed = self.init.fixed
        known = 0
        for c, m in cons:
            known |= m
        order = vars_
        out = []
        # fluents outside the component but inside its constraints are fixed
        base_t = fixed & known
        base_f = ~fixed & known
        for i in vars_:
            base_f &= ~(1 << i)
        by_var = {i: [c for c, m in cons if m >> i & 1] for i in vars_}
        cap = self.cap

        def rec(k: int, t: int, f: int):
            if k == len(order):
                if all(_check(c, t, f) for c, _ in cons):
                    out.append(t & ~fixed)
                    if len(out) > cap:
                        raise BeliefTooLarge(len(out), cap, "initial belief")
                return
            bit = 1 << order[k]
            for val in (False, True):
                t2, f2 = (t | bit, f) if val else (t, f | bit)
                if all(_check(c, t2, f2) for c in by_var[order[k]]):
                    rec(k + 1, t2, f2)

        rec(0, base_t, base_f)
        return out

    def states(self) -> frozenset:
        if self.size > self.cap:
            raise BeliefTooLarge(self.size, self.cap, "initial belief")
        acc = [self.init.fixed & ~self._free_mask()]
        for comp in self.components:
            acc = [s | c for s in acc for c in comp]
        return frozenset(acc)

    def _free_mask(self) -> int:
        m = 0
        for i in self.init.free:
            m |= 1 << i
        return m


def initial_belief(init: GroundInit, cap: int = DEFAULT_CAP) -> frozenset:
    return InitialBelief(init, cap).states()
