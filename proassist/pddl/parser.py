"""PDDL domains and problems -> the lifted model of ``ast.py``, with every check
that can be made before grounding (names, arities, types).

Accepted: :strips :typing (hierarchy, either) :constants, negative, disjunctive,
existential and universal preconditions, equality, conditional effects (when,
forall, nested when), :action-costs, the MA-COPP keys (:observation, :observe,
X-belief variants with unknown/oneof effects, :human-init, :robot-goal), and
conformant inits in both the Conformant-FF and the IPC dialect.
"""

from __future__ import annotations

from . import ast
from .costs import cost_error
from .diagnostics import Diagnostics
from .errors import PDDLError
from .sexpr import SList, Sym, error_at, parse_file, parse_sexprs
from .vocabulary import ROOT_TYPE, Vocabulary

SUPPORTED_REQUIREMENTS = {
    ":strips", ":typing", ":negative-preconditions", ":negation", ":disjunctive-preconditions",
    ":equality", ":existential-preconditions", ":universal-preconditions",
    ":quantified-preconditions", ":conditional-effects", ":adl", ":action-costs",
    ":non-deterministic", ":conformant",
}
UNSUPPORTED_REQUIREMENTS = {
    ":durative-actions", ":duration-inequalities", ":continuous-effects", ":fluents",
    ":numeric-fluents", ":object-fluents", ":derived-predicates", ":timed-initial-literals",
    ":preferences", ":constraints", ":probabilistic-effects", ":partial-observability",
}
BELIEF_SUFFIX = "-belief"
TOTAL_COST = "total-cost"


def _loc(node) -> tuple:
    return (node.file, node.line, node.col)


def _expect_list(node, what: str) -> SList:
    if not isinstance(node, SList):
        raise error_at(node, f"expected {what}, found '{node}'")
    return node


def _expect_sym(node, what: str) -> Sym:
    if not isinstance(node, Sym):
        raise error_at(node, f"expected {what}, found a parenthesised list")
    return node


def _expect_name(node, what: str) -> Sym:
    sym = _expect_sym(node, what)
    if sym.startswith("?") or sym.startswith(":") or sym in ("-", "(", ")"):
        raise error_at(sym, f"expected {what}, found '{sym}'")
    return sym


def _end_of(lst: SList):
    """A location just inside the end of ``lst`` for 'missing X' errors."""
    return lst[-1] if lst else lst


def _parse_define(exprs: list, file: str, kind: str) -> tuple:
    """Check ``(define (KIND name) ...)``; return (name Sym, sections, define node)."""
    if not exprs:
        raise PDDLError(f"empty file: expected '(define ({kind} NAME) ...)'", file, 1, 1)
    if len(exprs) > 1:
        raise error_at(exprs[1], "unexpected text after the closing ')' of define")
    top = exprs[0]
    if not isinstance(top, SList) or not top or top[0] != "define":
        raise error_at(top, f"expected '(define ({kind} NAME) ...)'")
    if len(top) < 2 or not isinstance(top[1], SList) or len(top[1]) != 2 or top[1][0] != kind:
        at = top[1] if len(top) > 1 else top
        raise error_at(at, f"expected '({kind} NAME)' after define")
    name = _expect_name(top[1][1], f"a {kind} name")
    return name, top[2:], top


def _sections(sections: list, allowed: set, kind: str) -> dict:
    out = {}
    for sec in sections:
        sec = _expect_list(sec, f"a {kind} section such as '(:{sorted(allowed)[0]} ...)'")
        if not sec or not isinstance(sec[0], Sym) or not sec[0].startswith(":"):
            raise error_at(sec, f"expected a section keyword such as ':{sorted(allowed)[0]}'")
        key = sec[0][1:]
        if key not in allowed:
            raise error_at(sec[0], f"unknown {kind} section '{sec[0]}'; expected one of " + ", ".join(":" + a for a in sorted(allowed)))
        if key == "action":
            out.setdefault("action", []).append(sec)
            continue
        if key in out:
            raise error_at(sec[0], f"section '{sec[0]}' given twice")
        out[key] = sec
    return out


class _TypedListParser:
    """``a b - t c - (either t1 t2) d`` -> [(Sym, types tuple)]."""

    def __init__(self, vocab: Vocabulary | None):
        self.vocab = vocab

    def parse(self, items: list, what: str, variables: bool) -> list:
        what = ("an " if what[0] in "aeiou" else "a ") + what
        out, pending = [], []
        i = 0
        while i < len(items):
            tok = items[i]
            if isinstance(tok, Sym) and tok[0] == "-":
                if not pending:
                    raise error_at(tok, f"expected {what} before '-'")
                if len(tok) > 1:  # '-pos': the type written without a space (published domains do)
                    type_node, i = Sym(tok[1:], tok.file, tok.line, tok.col + 1), i + 1
                elif i + 1 < len(items):
                    type_node, i = items[i + 1], i + 2
                else:
                    raise error_at(tok, "expected a type after '-'")
                types = self.type_ref(type_node)
                out.extend((p, types) for p in pending)
                pending = []
                continue
            sym = _expect_sym(tok, what)
            if variables and not sym.startswith("?"):
                raise error_at(sym, f"expected a variable such as '?x', found '{sym}'")
            if not variables:
                _expect_name(sym, what)
            pending.append(sym)
            i += 1
        out.extend((p, (ROOT_TYPE,)) for p in pending)
        return out

    def type_ref(self, node) -> tuple:
        if isinstance(node, SList):
            if len(node) < 2 or node[0] != "either":
                raise error_at(node, "expected a type name or '(either TYPE ...)'")
            return tuple(self._one_type(t) for t in node[1:])
        return (self._one_type(node),)

    def _one_type(self, node) -> str:
        sym = _expect_name(node, "a type name")
        if self.vocab is not None and sym not in self.vocab.types:
            raise error_at(sym, f"undefined type '{sym}'")
        return str(sym)


# ===================================================================== domain
def parse_domain(text: str, file: str = "<string>", diagnostics: Diagnostics | None = None) -> ast.Domain:
    return _domain_from(parse_sexprs(text, file), file, diagnostics or Diagnostics())


def load_domain(path: str, diagnostics: Diagnostics | None = None) -> ast.Domain:
    return _domain_from(parse_file(path), path, diagnostics or Diagnostics())


def _domain_from(exprs: list, file: str, diag: Diagnostics) -> ast.Domain:
    name, sections, top = _parse_define(exprs, file, "domain")
    secs = _sections(
        sections, {"requirements", "types", "constants", "predicates", "functions", "action"}, "domain"
    )
    vocab = Vocabulary()
    reqs = _requirements(secs.get("requirements"))
    if "types" in secs:
        _declare_types(secs["types"], vocab)
    if "constants" in secs:
        for sym, types in _TypedListParser(vocab).parse(secs["constants"][1:], "constant", False):
            if len(types) != 1:
                raise error_at(sym, "a constant must have exactly one type, not (either ...)")
            if sym in vocab.objects:
                raise error_at(sym, f"constant '{sym}' declared twice")
            vocab.objects[str(sym)] = types[0]
            vocab.where[("object", str(sym))] = _loc(sym)
    if "predicates" in secs:
        for decl in secs["predicates"][1:]:
            decl = _expect_list(decl, "a predicate declaration '(NAME ?x ...)'")
            if not decl:
                raise error_at(decl, "expected a predicate name")
            pname = _expect_name(decl[0], "a predicate name")
            if pname in vocab.predicates:
                raise error_at(pname, f"predicate '{pname}' declared twice")
            params = _params(decl[1:], vocab)
            vocab.predicates[str(pname)] = ast.Predicate(str(pname), params, _loc(pname))
    if "functions" in secs:
        _declare_functions(secs["functions"], vocab)
    actions: list = []
    for sec in secs.get("action", []):
        actions.append(_action(sec, vocab, diag))
    seen = {}
    for a in actions:
        if a.name in seen:
            raise PDDLError(f"action '{a.name}' defined twice", *a.loc)
        seen[a.name] = a
    own, variants = [], {}
    for a in actions:
        if a.name.endswith(BELIEF_SUFFIX) and len(a.name) > len(BELIEF_SUFFIX):
            base = seen.get(a.name[: -len(BELIEF_SUFFIX)])
            if base is None:
                raise PDDLError(
                    f"belief variant '{a.name}' names no action '{a.name[: -len(BELIEF_SUFFIX)]}'", *a.loc
                )
            if tuple(p.types for p in base.params) != tuple(p.types for p in a.params):
                raise PDDLError(
                    f"belief variant '{a.name}' must have the same parameter list as '{base.name}'", *a.loc
                )
            if a.observation is not None or a.observe is not None:
                raise PDDLError(f"belief variant '{a.name}' cannot have :observation or :observe", *a.loc)
            variants[base.name] = a
        else:
            if _has_nondeterminism(a.effect):
                raise PDDLError(
                    f"action '{a.name}': unknown/oneof effects are only allowed in belief "
                    f"variants (an action named '{a.name}{BELIEF_SUFFIX}')",
                    *a.loc,
                )
            own.append(a)
    return ast.Domain(
        name=str(name),
        requirements=reqs,
        types=vocab.types,
        constants=vocab.objects,
        predicates=vocab.predicates,
        functions=vocab.functions,
        actions=own,
        belief_variants=variants,
        file=file,
        loc=_loc(top),
        vocab=vocab,
        diagnostics=diag,
    )


def _requirements(sec) -> tuple:
    if sec is None:
        return ()
    out = []
    for r in sec[1:]:
        r = _expect_sym(r, "a requirement such as ':strips'")
        if r in UNSUPPORTED_REQUIREMENTS:
            raise error_at(r, f"requirement '{r}' is not supported by proassist")
        if r not in SUPPORTED_REQUIREMENTS:
            raise error_at(r, f"unknown requirement '{r}'")
        out.append(str(r))
    return tuple(out)


def _declare_types(sec: SList, vocab: Vocabulary) -> None:
    declared = _TypedListParser(None).parse(sec[1:], "type name", False)
    for sym, parents in declared:
        if len(parents) != 1:
            raise error_at(sym, "a type's parent must be one type, not (either ...)")
        if sym == ROOT_TYPE:
            continue
        if sym in vocab.types and vocab.types[sym] != parents[0]:
            raise error_at(sym, f"type '{sym}' declared twice with different parents")
        vocab.types[str(sym)] = parents[0]
        vocab.where[("type", str(sym))] = _loc(sym)
    for sym, parents in declared:  # parents used but not declared are subtypes of object
        vocab.types.setdefault(parents[0], ROOT_TYPE)
    for t in list(vocab.types):
        if t != ROOT_TYPE and not vocab.is_subtype(t, ROOT_TYPE):
            chain = []
            while t not in chain:  # t's ancestors loop: report a type on the loop itself
                chain.append(t)
                t = vocab.types[t]
            loc = vocab.where.get(("type", t), ("<domain>", 0, 0))
            raise PDDLError(f"type '{t}' is its own ancestor (cycle in :types)", *loc)


def _declare_functions(sec: SList, vocab: Vocabulary) -> None:
    items = sec[1:]
    i = 0
    while i < len(items):
        decl = items[i]
        if isinstance(decl, Sym) and decl[0] == "-":  # '- number' (or '-number') after a declaration
            given = decl[1:] or (items[i + 1] if i + 1 < len(items) else None)
            if given != "number":
                raise error_at(decl, "expected 'number' after '-' in :functions")
            i += 1 if len(decl) > 1 else 2
            continue
        decl = _expect_list(decl, "a function declaration '(NAME ?x ...)'")
        if not decl:
            raise error_at(decl, "expected a function name")
        fname = _expect_name(decl[0], "a function name")
        vocab.functions[str(fname)] = _params(decl[1:], vocab)
        i += 1


def _params(items: list, vocab: Vocabulary) -> tuple:
    out, seen = [], set()
    for sym, types in _TypedListParser(vocab).parse(items, "parameter", True):
        if sym in seen:
            raise error_at(sym, f"parameter '{sym}' declared twice")
        seen.add(sym)
        out.append(ast.Param(str(sym), types, _loc(sym)))
    return tuple(out)


_ACTION_KEYS = (":parameters", ":precondition", ":effect", ":observation", ":observe")


def _action(sec: SList, vocab: Vocabulary, diag: Diagnostics) -> ast.Action:
    if len(sec) < 2:
        raise error_at(sec, "expected an action name after ':action'")
    name = _expect_name(sec[1], "an action name")
    fields = {}
    i = 2
    while i < len(sec):
        key = _expect_sym(sec[i], "an action key such as ':effect'")
        if key not in _ACTION_KEYS:
            raise error_at(key, f"unknown action key '{key}'; expected one of " + ", ".join(_ACTION_KEYS))
        if key in fields:
            raise error_at(key, f"'{key}' given twice in action '{name}'")
        if i + 1 >= len(sec):
            raise error_at(key, f"expected a value after '{key}'")
        fields[key] = sec[i + 1]
        i += 2
    params = ()
    if ":parameters" in fields:
        params = _params(_expect_list(fields[":parameters"], "a parameter list '(?x - type ...)'"), vocab)
    scope = {p.name: p.types for p in params}
    fp = _FormulaParser(vocab, diag)
    pre = ast.TRUE
    if ":precondition" in fields and not _is_empty(fields[":precondition"]):
        pre = fp.formula(fields[":precondition"], scope)
    effect = ast.EAnd(())
    if ":effect" in fields:
        effect = fp.effect(fields[":effect"], scope)
    observation = None
    if ":observation" in fields:
        obs = fields[":observation"]
        if isinstance(obs, Sym):
            if obs != ast.NO_OBSERVATION:
                raise error_at(obs, "expected 'none' or a token '(TOKEN ?p ...)' after :observation")
            observation = ast.NO_OBSERVATION
        else:
            if not obs:
                raise error_at(obs, "expected a token name in :observation")
            tname = _expect_name(obs[0], "a token name")
            observation = ast.Token(str(tname), tuple(fp.term(t, scope) for t in obs[1:]), _loc(obs))
    observe = None
    if ":observe" in fields:
        observe = fp.observe(fields[":observe"], scope)
    return ast.Action(str(name), params, pre, effect, observation, observe, _loc(name))


def _is_empty(node) -> bool:
    return isinstance(node, SList) and (len(node) == 0 or (len(node) == 1 and node[0] == "and"))


def _has_nondeterminism(eff) -> bool:
    if isinstance(eff, (ast.Unknown, ast.OneOf)):
        return True
    if isinstance(eff, ast.EAnd):
        return any(_has_nondeterminism(e) for e in eff.parts)
    if isinstance(eff, (ast.When, ast.EForall)):
        return _has_nondeterminism(eff.effect)
    return False


class _FormulaParser:
    """Formulas and effects over a vocabulary, with variables from ``scope``."""

    def __init__(self, vocab: Vocabulary, diag: Diagnostics):
        self.vocab = vocab
        self.diag = diag

    # ------------------------------------------------------------- terms
    def term(self, node, scope: dict) -> str:
        sym = _expect_sym(node, "a variable or object name")
        if sym.startswith("?"):
            if sym not in scope:
                raise error_at(sym, f"undefined variable '{sym}'")
        elif sym not in self.vocab.objects:
            raise error_at(sym, f"undefined object or constant '{sym}'")
        return str(sym)

    def _term_types(self, t: str, scope: dict) -> tuple:
        return scope[t] if t.startswith("?") else (self.vocab.objects[t],)

    def arguments(self, node: SList, name: str, params: tuple, scope: dict, kind: str) -> tuple:
        """The terms of ``(name t1 ...)``, checked against ``params`` (arity, then types)."""
        args = tuple(self.term(a, scope) for a in node[1:])
        if len(args) != len(params):
            raise error_at(node, f"{kind} '{name}' takes {len(params)} argument(s), found {len(args)}")
        for arg, src, param in zip(args, node[1:], params):
            self.check_type(arg, src, param, name, scope, kind)
        return args

    def check_type(self, arg: str, src, param: ast.Param, name: str, scope: dict, kind: str) -> None:
        """A term no object of the declared type can bind is read as written: the atom
        is the tuple of what the term binds (docs/pddl-frontend.md, argument types)."""
        have = self._term_types(arg, scope)
        if not self.vocab.compatible(have, param.types):
            self._mismatch(f"'{arg}' is of type {'/'.join(have)}", have, src, param, name, kind)

    def _mismatch(self, what: str, have: tuple, src, param: ast.Param, name: str, kind: str) -> None:
        self.diag.lenient(
            ("argument type", kind, name, param.name, have, src.file),
            f"type mismatch: {what} but argument {param.name} of '{name}' needs {'/'.join(param.types)}",
            _loc(src),
        )

    def atom(self, node, scope: dict) -> ast.Atom:
        node = _expect_list(node, "an atom '(PREDICATE ...)'")
        if not node:
            raise error_at(node, "expected a predicate name, found '()'")
        pname = _expect_name(node[0], "a predicate name")
        pred = self.vocab.predicates.get(pname)
        if pred is None:
            raise error_at(pname, f"undefined predicate '{pname}'")
        args = self.arguments(node, str(pname), pred.params, scope, "predicate")
        return ast.Atom(str(pname), args, _loc(node))

    # ---------------------------------------------------------- formulas
    def formula(self, node, scope: dict):
        node = _expect_list(node, "a formula in parentheses")
        if not node:
            raise error_at(node, "expected a formula, found '()'")
        head = node[0]
        if isinstance(head, SList):
            raise error_at(head, "expected a predicate name or a connective, found a list")
        if head == "and":
            return ast.And(tuple(self.formula(f, scope) for f in node[1:]), _loc(node))
        if head == "or":
            return ast.Or(tuple(self.formula(f, scope) for f in node[1:]), _loc(node))
        if head == "not":
            if len(node) != 2:
                raise error_at(node, "expected exactly one formula inside (not ...)")
            return ast.Not(self.formula(node[1], scope), _loc(node))
        if head == "imply":
            if len(node) != 3:
                raise error_at(node, "expected '(imply A B)'")
            a, b = self.formula(node[1], scope), self.formula(node[2], scope)
            return ast.Or((ast.Not(a, _loc(node)), b), _loc(node))
        if head in ("exists", "forall"):
            if len(node) != 3:
                raise error_at(node, f"expected '({head} (?x - type ...) FORMULA)'")
            params = _params(_expect_list(node[1], "a parameter list"), self.vocab)
            inner = dict(scope)
            inner.update({p.name: p.types for p in params})
            body = self.formula(node[2], inner)
            cls = ast.Exists if head == "exists" else ast.Forall
            return cls(params, body, _loc(node))
        if head == "=":
            if len(node) != 3:
                raise error_at(node, "expected '(= A B)' with two terms")
            if isinstance(node[1], SList) or isinstance(node[2], SList):
                raise error_at(node, "numeric comparisons are not supported; '=' compares two objects")
            return ast.Eq(self.term(node[1], scope), self.term(node[2], scope), _loc(node))
        if head in ("when", "oneof", "unknown", "increase"):
            raise error_at(head, f"'{head}' is an effect, not a formula")
        return self.atom(node, scope)

    # ----------------------------------------------------------- effects
    def effect(self, node, scope: dict):
        node = _expect_list(node, "an effect in parentheses")
        if not node:
            return ast.EAnd(())
        head = node[0]
        if isinstance(head, SList):
            raise error_at(head, "expected a predicate name or an effect keyword, found a list")
        if head == "and":
            return ast.EAnd(tuple(self.effect(e, scope) for e in node[1:]))
        if head == "not":
            if len(node) != 2:
                raise error_at(node, "expected exactly one atom inside (not ...)")
            return ast.Del(self.atom(node[1], scope))
        if head == "when":
            if len(node) != 3:
                raise error_at(node, "expected '(when CONDITION EFFECT)'")
            return ast.When(self.formula(node[1], scope), self.effect(node[2], scope))
        if head == "forall":
            if len(node) != 3:
                raise error_at(node, "expected '(forall (?x - type ...) EFFECT)'")
            params = _params(_expect_list(node[1], "a parameter list"), self.vocab)
            inner = dict(scope)
            inner.update({p.name: p.types for p in params})
            return ast.EForall(params, self.effect(node[2], inner))
        if head == "unknown":
            if len(node) != 2:
                raise error_at(node, "expected '(unknown ATOM)'")
            return ast.Unknown(self.atom(node[1], scope))
        if head == "oneof":
            if len(node) < 2:
                raise error_at(node, "expected at least one effect in (oneof ...)")
            return ast.OneOf(tuple(self.effect(e, scope) for e in node[1:]))
        if head == "increase":
            return self._increase(node, scope)
        if head in ("or", "exists", "imply", "="):
            raise error_at(head, f"'{head}' is not allowed in an effect")
        return ast.Add(self.atom(node, scope))

    def _increase(self, node, scope: dict):
        if len(node) != 3 or not isinstance(node[1], SList) or len(node[1]) != 1 or node[1][0] != TOTAL_COST:
            raise error_at(node, "expected '(increase (total-cost) AMOUNT)'; other numeric effects are not supported")
        amount = node[2]
        if isinstance(amount, Sym):
            value = _number(amount)
            problem = cost_error(value, str(amount))
            if problem:
                raise error_at(amount, problem)
            return ast.Increase(value)
        amount = _expect_list(amount, "a number or a function term")
        if not amount:
            raise error_at(amount, "expected a function term '(NAME ...)'")
        fname = _expect_name(amount[0], "a function name")
        params = self.vocab.functions.get(fname)
        if params is None:
            raise error_at(fname, f"undefined function '{fname}'")
        args = self.arguments(amount, str(fname), params, scope, "function")
        return ast.Increase(ast.FTerm(str(fname), args, _loc(amount)))

    def observe(self, node, scope: dict):
        """``:observe`` takes a conjunction of atoms; forall is allowed."""
        node = _expect_list(node, "a conjunction of atoms after :observe")
        if node and node[0] == "and":
            return ast.And(tuple(self.observe(n, scope) for n in node[1:]), _loc(node))
        if node and node[0] == "forall":
            if len(node) != 3:
                raise error_at(node, "expected '(forall (?x - type ...) ATOMS)'")
            params = _params(_expect_list(node[1], "a parameter list"), self.vocab)
            inner = dict(scope)
            inner.update({p.name: p.types for p in params})
            return ast.Forall(params, self.observe(node[2], inner), _loc(node))
        if node and node[0] in ("not", "or", "exists", "imply", "when", "="):
            raise error_at(node[0], f"':observe' takes atoms (and, forall), not '{node[0]}'")
        return self.atom(node, scope)


def _number(sym: Sym) -> float:
    try:
        value = float(sym)
    except ValueError:
        raise error_at(sym, f"expected a number, found '{sym}'") from None
    if value != value or value in (float("inf"), float("-inf")):
        raise error_at(sym, f"expected a finite number, found '{sym}'")
    if value == 0 and cost_error(0.0, str(sym)):  # too small for a double: it would be read as 0
        raise error_at(sym, f"'{sym}' is too close to 0 for a double (it would be read as 0)")
    return value


# ==================================================================== problem
_PROBLEM_SECTIONS = {"domain", "requirements", "objects", "init", "human-init", "goal", "robot-goal", "metric"}


def parse_problem(text: str, vocab: Vocabulary, file: str = "<string>", diagnostics: Diagnostics | None = None,
                  domain_names: tuple = ()) -> ast.Problem:
    """``domain_names``: the names of the domains given with it, which the problem's
    ``:domain`` should name (a warning if it does not)."""
    return _problem_from(parse_sexprs(text, file), vocab, file, diagnostics or Diagnostics(), domain_names)


def load_problem(path: str, vocab: Vocabulary, diagnostics: Diagnostics | None = None,
                 domain_names: tuple = ()) -> ast.Problem:
    return _problem_from(parse_file(path), vocab, path, diagnostics or Diagnostics(), domain_names)


def _problem_from(exprs: list, domain_vocab: Vocabulary, file: str, diag: Diagnostics,
                  domain_names: tuple) -> ast.Problem:
    name, sections, top = _parse_define(exprs, file, "problem")
    secs = _sections(sections, _PROBLEM_SECTIONS, "problem")
    domain_name = _domain_name(secs.get("domain"), top, diag, domain_names)
    _requirements(secs.get("requirements"))
    vocab = domain_vocab.copy()
    objects = {}
    if "objects" in secs:
        for sym, types in _TypedListParser(vocab).parse(secs["objects"][1:], "object", False):
            if len(types) != 1:
                raise error_at(sym, "an object must have exactly one type, not (either ...)")
            if sym in objects:
                raise error_at(sym, f"object '{sym}' declared twice")
            if sym in vocab.objects and vocab.objects[sym] != types[0]:
                raise error_at(sym, f"object '{sym}' is a domain constant of type '{vocab.objects[sym]}'")
            objects[str(sym)] = types[0]
            vocab.objects[str(sym)] = types[0]
    fp = _GroundParser(vocab, diag)
    if "init" not in secs:
        raise error_at(top, "expected an '(:init ...)' section")
    init = fp.init(secs["init"])
    human_init = fp.init(secs["human-init"]) if "human-init" in secs else None
    if "goal" not in secs:
        raise error_at(top, "expected a '(:goal ...)' section")
    goal = fp.section_formula(secs["goal"], "goal")
    robot_goal = fp.section_formula(secs["robot-goal"], "robot-goal") if "robot-goal" in secs else None
    metric = None
    if "metric" in secs:
        m = secs["metric"]
        if len(m) != 3 or m[1] not in ("minimize", "maximize") or not isinstance(m[2], SList):
            raise error_at(m, "expected '(:metric minimize (total-cost))'")
        if m[1] != "minimize" or len(m[2]) != 1 or m[2][0] != TOTAL_COST:
            raise error_at(m, "only '(:metric minimize (total-cost))' is supported")
        metric = ("minimize", ast.FTerm(TOTAL_COST))
    return ast.Problem(
        name=str(name),
        domain_name=domain_name,
        objects=objects,
        init=init,
        goal=goal,
        human_init=human_init,
        robot_goal=robot_goal,
        metric=metric,
        file=file,
        loc=_loc(top),
        vocab=vocab,
        diagnostics=diag,
    )


def _domain_name(dsec, top: SList, diag: Diagnostics, given: tuple) -> str | None:
    """The problem's ``:domain``, None if it has none. The domains given with the
    problem are what it is read with, so a missing or other name is only a warning
    (the IPC ring problems name 'ring-d-N' for the domain 'ring'; some published
    files have no ``:domain``)."""
    given = tuple(dict.fromkeys(given))
    names = " and ".join(f"'{n}'" for n in given)
    if len(given) > 1:
        read_with = f"the domains given are {names}; read with them"
    elif given:
        read_with = f"the domain given is {names}; read with it"
    else:
        read_with = "read with the domain given"
    if dsec is None:
        diag.warn(("domain", "missing"), f"the problem has no '(:domain NAME)' section; {read_with}", _loc(top))
        return None
    if len(dsec) != 2:
        raise error_at(dsec, "expected '(:domain NAME)'")
    name = _expect_name(dsec[1], "a domain name")
    if given and name not in given:
        diag.warn(("domain", "name"), f"the problem names domain '{name}' but {read_with}", _loc(name))
    return str(name)


class _GroundParser(_FormulaParser):
    """Inits and goals: ground, so arguments must be objects of fitting types."""

    def check_type(self, arg: str, src, param: ast.Param, name: str, scope: dict, kind: str) -> None:
        if arg.startswith("?"):  # a quantified variable of a goal
            super().check_type(arg, src, param, name, scope, kind)
            return
        have = self.vocab.objects[arg]
        if not self.vocab.fits(have, param.types):  # an object has one type: it must be a subtype
            self._mismatch(f"object '{arg}' is of type {have}", (have,), src, param, name, kind)

    def section_formula(self, sec: SList, what: str):
        if len(sec) != 2:
            raise error_at(sec, f"expected exactly one formula in (:{what} ...)")
        return self.formula(sec[1], {})

    def init(self, sec: SList) -> ast.Init:
        items = list(sec[1:])
        if len(items) == 1 and isinstance(items[0], SList) and items[0] and items[0][0] == "and":
            items = list(items[0][1:])  # IPC conformant dialect: (:init (and ...))
        init = ast.Init(loc=_loc(sec))
        for item in items:
            item = _expect_list(item, "an init element such as '(PREDICATE ...)'")
            head = item[0] if item else None
            if head == "unknown":
                if len(item) != 2:
                    raise error_at(item, "expected '(unknown ATOM)'")
                init.unknown.append(self.atom(item[1], {}))
            elif head == "oneof":
                if len(item) < 2:
                    raise error_at(item, "expected at least one formula in (oneof ...)")
                init.oneofs.append(tuple(self.formula(f, {}) for f in item[1:]))
            elif head == "or":
                if len(item) < 2:
                    raise error_at(item, "expected at least one formula in (or ...)")
                init.ors.append(tuple(self.formula(f, {}) for f in item[1:]))
            elif head == "not":
                if len(item) != 2:
                    raise error_at(item, "expected '(not ATOM)'")
                init.negated.append(self.atom(item[1], {}))
            elif head == "=":
                self._fvalue(item, init)
            elif head == "and":
                raise error_at(item, "'(and ...)' in :init is only allowed as its single element")
            else:
                init.facts.append(self.atom(item, {}))
        return init

    def _fvalue(self, item: SList, init: ast.Init) -> None:
        if len(item) != 3 or not isinstance(item[1], SList) or not item[1] or not isinstance(item[2], Sym):
            raise error_at(item, "expected '(= (FUNCTION ARGS) NUMBER)'")
        fname = _expect_name(item[1][0], "a function name")
        params = () if fname == TOTAL_COST else self.vocab.functions.get(fname)
        if params is None:
            raise error_at(fname, f"undefined function '{fname}'")
        args = self.arguments(item[1], str(fname), params, {}, "function")
        init.fvalues[(str(fname), args)] = _number(item[2])


# ============================================================ file detection
def file_kind(path: str) -> str:
    """'domain' or 'problem', from what the file defines (names need not tell)."""
    exprs = parse_file(path)
    if exprs and isinstance(exprs[0], SList) and len(exprs[0]) > 1 and isinstance(exprs[0][1], SList):
        head = exprs[0][1][0] if exprs[0][1] else None
        if head in ("domain", "problem"):
            return str(head)
    raise PDDLError("expected '(define (domain NAME) ...)' or '(define (problem NAME) ...)'", path, 1, 1)
