"""B0: every complete state that satisfies a ground init's constraints.

Free fluents that share no constraint are independent, so the constraint graph
splits into components; each is enumerated alone (backtracking with three-valued
checks) and the belief is their product. Sizes are known before the product is
built, so a belief over the cap is refused without being materialised.
"""

from __future__ import annotations

from ..config import DEFAULT_MAX_BELIEF
from ..ground.grounder import GroundInit
from ..pddl.errors import PDDLError
from .errors import BeliefTooLarge


class InconsistentInit(PDDLError):
    """No state satisfies the init's constraints; located at its section (:init or :human-init)."""

    def __init__(self, message: str, init: GroundInit):
        super().__init__(message, *init.loc)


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


def _literals(dnfs: tuple):
    """[(positive, bit)] when every member is a single literal, else None."""
    out = []
    for d in dnfs:
        if len(d) != 1:
            return None
        pos, neg = d[0]
        m = pos | neg
        if m & (m - 1) or not m:
            return None
        out.append((bool(pos), m))
    return out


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
    def __init__(self, init: GroundInit, cap: int = DEFAULT_MAX_BELIEF):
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
                    raise InconsistentInit("the initial belief is empty: a constraint can never hold", init)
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
                raise InconsistentInit("the initial belief is empty: its constraints contradict each other", init)
            self.components.append(sols)
            size *= len(sols)
        self.size = size

    def _enumerate(self, vars_: list, cons: list) -> list:
        """All assignments of one component: DPLL-style branching with unit
        propagation on constraints whose members are literals."""
        fixed = self.init.fixed
        known = 0
        for _, m in cons:
            known |= m
        comp = 0
        for i in vars_:
            comp |= 1 << i
        # fluents outside the component but inside its constraints are fixed
        base_t, base_f = fixed & known & ~comp, ~fixed & known & ~comp
        literal_cons = [(c[0], _literals(c[1])) for c, _ in cons if _literals(c[1]) is not None]
        other_cons = [c for c, _ in cons if _literals(c[1]) is None]
        oneof_vars = [i for kind, lits in literal_cons if kind == "oneof" for _, bit in lits for i in [bit.bit_length() - 1]]
        order = list(dict.fromkeys([i for i in oneof_vars if comp >> i & 1] + list(vars_)))
        out = []
        cap = self.cap

        watch: dict = {}  # fluent bit -> indices of literal constraints over it
        for ci, (_, lits) in enumerate(literal_cons):
            for _, bit in lits:
                watch.setdefault(bit, []).append(ci)

        def propagate(t: int, f: int, todo):
            """Unit propagation from the constraints in ``todo`` (indices)."""
            todo = list(todo)
            while todo:
                kind, lits = literal_cons[todo.pop()]
                trues, open_ = 0, []
                for positive, bit in lits:
                    if (t if positive else f) & bit:
                        trues += 1
                    elif not (f if positive else t) & bit:
                        open_.append((positive, bit))
                forced = []
                if kind == "or":
                    if trues:
                        continue
                    if not open_:
                        return None
                    if len(open_) == 1:
                        forced = open_
                else:
                    if trues > 1 or (trues == 0 and not open_):
                        return None
                    if trues == 1:
                        forced = [(not positive, bit) for positive, bit in open_]  # the rest are false
                    elif len(open_) == 1:
                        forced = open_
                for positive, bit in forced:
                    if positive:
                        t |= bit
                    else:
                        f |= bit
                    if t & f:
                        return None
                    todo.extend(watch[bit])
            return t, f

        # explicit stack: components may have thousands of fluents
        stack = [(base_t, base_f, range(len(literal_cons)))]
        while stack:
            t, f, todo = stack.pop()
            tf = propagate(t, f, todo)
            if tf is None:
                continue
            t, f = tf
            if not all(_check(c, t, f) for c in other_cons):
                continue
            for i in order:
                bit = 1 << i
                if not (t | f) & bit:
                    stack.append((t, f | bit, watch.get(bit, ())))
                    stack.append((t | bit, f, watch.get(bit, ())))
                    break
            else:
                out.append(t & comp)
                if len(out) > cap:
                    raise BeliefTooLarge(len(out), cap, "initial belief")
        return sorted(out)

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


def initial_belief(init: GroundInit, cap: int = DEFAULT_MAX_BELIEF) -> frozenset:
    return InitialBelief(init, cap).states()
