"""Ground conditions too large for DNF: and/or trees over literals (negation normal form).

A condition is a DNF tuple (task.py) when its DNF has at most DNF_CAP terms, and a
``Formula`` otherwise: a condition such as ``(and (or a1 b1) ... (or a20 b20))`` has a
DNF of 2^20 terms but a tree of 21 nodes. A node is ``(conj, pos, neg, kids)``: an
and-node (``conj``) holds when every fluent of ``pos`` is true, every fluent of ``neg``
false and every kid holds; an or-node when some fluent of ``pos`` is true, some fluent
of ``neg`` false or some kid holds. Literals sit in their parent's masks, so a kid is
always of the other kind, and a literal-only and-node is one DNF term
(docs/pddl-frontend.md, "How conditions are represented").
"""

from __future__ import annotations

AND, OR = True, False


class Formula:
    """A ground condition as an and/or tree; equal trees are equal formulas."""

    __slots__ = ("root", "mask", "_hash")

    def __init__(self, root: tuple):
        self.root = root
        self.mask = _reads(root)  # every fluent the formula reads
        self._hash = hash(root)

    def holds(self, s: int) -> bool:
        return _holds(self.root, s)

    def nodes(self) -> list:
        """The nodes in postfix order (kids before their parent, the root last)."""
        out = []
        _postfix(self.root, out)
        return out

    def implied(self) -> tuple:
        """(pos, neg): the literals every state where the formula holds has."""
        conj, pos, neg, _ = self.root
        return (pos, neg) if conj else (0, 0)

    def __eq__(self, other) -> bool:
        return isinstance(other, Formula) and self._hash == other._hash and self.root == other.root

    def __hash__(self) -> int:
        return self._hash

    def __repr__(self) -> str:
        return f"Formula({len(self.nodes())} nodes, reads {bin(self.mask).count('1')} fluents)"


def _holds(node: tuple, s: int) -> bool:
    conj, pos, neg, kids = node
    if conj:
        if s & pos != pos or s & neg:
            return False
        for k in kids:
            if not _holds(k, s):
                return False
        return True
    if s & pos or neg & ~s:
        return True
    for k in kids:
        if _holds(k, s):
            return True
    return False


def _reads(node: tuple) -> int:
    m = node[1] | node[2]
    for k in node[3]:
        m |= _reads(k)
    return m


def _postfix(node: tuple, out: list) -> None:
    for k in node[3]:
        _postfix(k, out)
    out.append(node)


# ------------------------------------------------------------ construction
def compile_formula(g) -> bool | Formula:
    """A ground formula (instantiate.py: True, False, ("lit", i, positive), ("and", parts),
    ("or", parts)) as a Formula, or a constant where it folds to one."""
    node = _node(g)
    return node if isinstance(node, bool) else Formula(node)


def _node(g):
    if g is True or g is False:
        return g
    if g[0] == "lit":
        bit = 1 << g[1]
        return (AND, bit, 0, ()) if g[2] else (AND, 0, bit, ())
    conj = g[0] == "and"
    pos = neg = 0
    kids = []
    for part in _flat(g, g[0]):
        if part is True or part is False:
            if part is conj:
                continue
            return part
        if part[0] == "lit":
            if part[2]:
                pos |= 1 << part[1]
            else:
                neg |= 1 << part[1]
            continue
        k = _node(part)
        if k is (not conj):  # a false part decides an and, a true part an or
            return not conj
        if k is conj:
            continue
        if k[0] == conj:  # a part that folded into the same kind: merge it
            pos |= k[1]
            neg |= k[2]
            kids.extend(k[3])
        elif not k[3] and bin(k[1] | k[2]).count("1") == 1:  # one literal
            pos |= k[1]
            neg |= k[2]
        else:
            kids.append(k)
    if pos & neg:  # p and not p / p or not p
        return not conj
    kids = tuple(dict.fromkeys(kids))
    if not kids and not (pos | neg):
        return conj
    if len(kids) == 1 and not (pos | neg):
        return kids[0]
    return (conj, pos, neg, kids)


def _flat(g, kind: str):
    """The parts of nested ``kind`` nodes, in order."""
    for part in g[1]:
        if part is not True and part is not False and part[0] == kind:
            yield from _flat(part, kind)
        else:
            yield part


def ground_of(cond) -> object:
    """A condition (DNF tuple or Formula) back as a ground formula."""
    if isinstance(cond, Formula):
        return _ground_node(cond.root)
    terms = [_ground_node((AND, pos, neg, ())) for pos, neg in cond]
    if not terms:
        return False
    return terms[0] if len(terms) == 1 else ("or", tuple(terms))


def _ground_node(node: tuple):
    conj, pos, neg, kids = node
    parts = [("lit", i, True) for i in _bits(pos)] + [("lit", i, False) for i in _bits(neg)]
    parts += [_ground_node(k) for k in kids]
    if not parts:
        return conj
    return parts[0] if len(parts) == 1 else ("and" if conj else "or", tuple(parts))


def _bits(mask: int):
    while mask:
        low = mask & -mask
        yield low.bit_length() - 1
        mask ^= low


def conjoin_formulas(a, b) -> bool | Formula:
    """a and b, where either is a Formula (the other may be a DNF)."""
    return compile_formula(("and", (ground_of(a), ground_of(b))))


# ------------------------------------------------------------ what readers need
def condition_mask(cond) -> int:
    """The fluents a condition (DNF tuple or Formula) reads."""
    if isinstance(cond, Formula):
        return cond.mask
    m = 0
    for pos, neg in cond:
        m |= pos | neg
    return m


def has_formulas(task) -> bool:
    """Whether any condition of the task (goal, a precondition, an effect condition) is a Formula."""
    if isinstance(task.goal, Formula):
        return True
    return any(isinstance(a.pre, Formula) or any(e.cond is not None for e in a.effects) for a in task.actions)
