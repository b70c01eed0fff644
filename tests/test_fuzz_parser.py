"""Mutation fuzzing of the front end: every malformed input ends in InputError.

A deterministic loop (fixed seed) mutates the repository's bundled PDDL files
(every MA-COPP folder under pddl/ and tests/data/) and a few bench files in both
dialects — delete, duplicate or swap symbols, drop or add a parenthesis, replace
a symbol by another symbol, a keyword, a number or a variable, truncate, insert
odd characters or invalid UTF-8, delete, duplicate or swap whole sub-expressions
— and runs each mutant through what the CLI runs: parse, load (MA-COPP or conformant), ground, B0 with a small cap, and
for conformant problems the validator's own B0. Anything that fails must fail
with an ``InputError``; any other exception is a bug in the front end.
"""

from __future__ import annotations

import random
import re
import traceback

from conftest import BENCH, REPO, needs_shared

from proassist.belief.initial import InitialBelief
from proassist.ground.conformant import ground_conformant
from proassist.ground.macopp import ground_macopp
from proassist.pddl.errors import InputError, PDDLError
from proassist.pddl.loader import load_conformant, load_macopp
from proassist.validate.conformant import validate_conformant

SEED = 20261214
MUTANTS = 5200
CAP = 256  # belief cap: mutants may multiply the belief, the test must stay fast

_TOKEN = re.compile(r"\s+|;[^\n]*|\(|\)|[^\s();]+")
ODD_TEXT = ["\x00", "\udcff", "é", "\u2028", "\t", ";", "\n;", "-", "--", "?", "?x", ":", "((", "))", "1e400", "nan"]
KEYWORDS = ["and", "or", "not", "when", "forall", "exists", "oneof", "unknown", "either", "=", "imply",
            "increase", "define", "domain", "problem", ":action", ":parameters", ":precondition",
            ":effect", ":init", ":goal", ":objects", ":types", ":predicates", ":constants",
            ":requirements", ":observation", ":observe", ":human-init", ":robot-goal", "none",
            "total-cost", "object", "-"]


def _macopp_units() -> list:
    """Each file of each MA-COPP folder (robot-domain.pddl, human-domain.pddl, problems)."""
    units = []
    folders = sorted({p.parent for root in (REPO / "pddl", REPO / "tests" / "data")
                      for p in root.glob("**/robot-domain.pddl")})
    for folder in folders:
        files = {"robot": folder / "robot-domain.pddl", "human": folder / "human-domain.pddl"}
        problems = sorted(p for p in folder.glob("*.pddl") if p.name not in ("robot-domain.pddl", "human-domain.pddl"))
        units.append(("macopp", dict(files, problem=problems[0]), "robot"))
        if files["human"].read_text().startswith("; Copied from"):
            continue  # a paper-style folder (scripts/gen_paper_problems.py): only its robot domain is its own
        units.append(("macopp", dict(files, problem=problems[0]), "human"))
        units += [("macopp", dict(files, problem=p), "problem") for p in problems]
    return units


def _units() -> list:
    """(kind, files, the role of the file to mutate)."""
    units = _macopp_units()
    for inst in ("bt/bomb_b5-t1", "uts/uts_k-01", "blocksworld/ipc08-blocks-2", "safe/safe_safe-2",
                 "emptyroom/emptyroom_d4-g2"):
        folder = BENCH / inst
        for role in ("domain", "problem"):
            units.append(("conformant", {"domain": folder / "domain.pddl", "problem": folder / "problem.pddl"}, role))
    for inst, dom, prob in (("bt/bomb_b5-t1", "d.pddl", "p.pddl"), ("blocksworld/ipc08-blocks-2", "domain.pddl", "b2.pddl"),
                            ("dispose/dispose-02-01", "d02_01.pddl", "p02_01.pddl")):
        folder = BENCH / inst / "orig"
        for role in ("domain", "problem"):
            units.append(("conformant", {"domain": folder / dom, "problem": folder / prob}, role))
    return units


def _tokens(text: str) -> list:
    return _TOKEN.findall(text)


def _groups(toks: list) -> list:
    """(start, end) token spans of every balanced parenthesised expression."""
    out, stack = [], []
    for k, t in enumerate(toks):
        if t == "(":
            stack.append(k)
        elif t == ")" and stack:
            out.append((stack.pop(), k + 1))
    return out


def _mutate(text: str, rng: random.Random, symbols: list) -> str:
    toks = _tokens(text)
    syms = [k for k, t in enumerate(toks) if not t.isspace() and not t.startswith(";") and t not in "()"]
    groups = _groups(toks)
    op = rng.randrange(12)
    if op <= 2 and syms:
        i = rng.choice(syms)
        if op == 0:  # delete a symbol
            del toks[i]
        elif op == 1:  # duplicate a symbol
            toks.insert(i, toks[i] + " ")
        else:  # swap two symbols
            j = rng.choice(syms)
            toks[i], toks[j] = toks[j], toks[i]
    elif op == 3:  # drop a parenthesis
        parens = [k for k, t in enumerate(toks) if t in "()"]
        if parens:
            del toks[rng.choice(parens)]
    elif op == 4:  # add a parenthesis
        toks.insert(rng.randrange(len(toks) + 1), rng.choice("()"))
    elif op == 5 and syms:  # replace a symbol with another symbol of the files or a keyword
        toks[rng.choice(syms)] = rng.choice(symbols if rng.random() < 0.7 else KEYWORDS)
    elif op == 6 and syms:  # replace a symbol with a number or a variable
        toks[rng.choice(syms)] = rng.choice(
            [str(rng.randint(-3, 99)), "0.5", "-1", "?" + rng.choice(symbols).lstrip("?:"), "?zz"])
    elif op == 7 and text:  # truncate
        return text[: rng.randrange(len(text))]
    elif op == 8:  # odd characters somewhere
        pos = rng.randrange(len(text) + 1)
        return text[:pos] + rng.choice(ODD_TEXT) + text[pos:]
    elif op >= 9 and groups:  # delete, duplicate or swap whole sub-expressions
        a, b = rng.choice(groups)
        if op == 9:
            del toks[a:b]
        elif op == 10:
            toks[b:b] = [" "] + toks[a:b]
        else:
            c, d = rng.choice(groups)
            if d <= a or b <= c:  # disjoint: swap them
                (a, b), (c, d) = sorted(((a, b), (c, d)))
                toks = toks[:a] + toks[c:d] + toks[b:c] + toks[a:b] + toks[d:]
    return "".join(toks)


def _run(kind: str, paths: dict) -> None:
    """What the CLI does with the files, up to B0."""
    if kind == "macopp":
        inst = ground_macopp(load_macopp(paths["problem"], paths["robot"], paths["human"]))
        InitialBelief(inst.human_init, CAP).states()
    else:
        model = load_conformant(paths["domain"], paths["problem"])
        ct = ground_conformant(model)
        InitialBelief(ct.init, CAP).states()
        validate_conformant(model.domain, model.problem, [], CAP)


@needs_shared
def test_every_malformed_input_ends_in_input_error(tmp_path):
    rng = random.Random(SEED)
    units = _units()
    texts = {}
    for _, files, _ in units:
        for p in files.values():
            texts.setdefault(p, p.read_text())
    symbols = sorted({t for text in texts.values() for t in _tokens(text)
                      if not t.isspace() and not t.startswith(";") and t not in "()"})
    crashes, rejected, accepted = [], 0, 0
    for n in range(MUTANTS):
        kind, files, role = units[n % len(units)]
        original = texts[files[role]]
        mutant = original
        for _ in range(rng.choice((1, 1, 2, 3))):
            mutant = _mutate(mutant, rng, symbols)
        # only the mutant is written (the other files are read where they are), each to a
        # fresh name: rewriting a file in place costs milliseconds on ext4
        target = tmp_path / f"{n}-{files[role].name}"
        target.write_text(mutant, encoding="utf-8", errors="surrogateescape")
        paths = {r: str(target if r == role else p) for r, p in files.items()}
        try:
            _run(kind, paths)
            accepted += 1
        except PDDLError as exc:
            rejected += 1
            assert re.match(r"^.+:\d+:\d+: \S", str(exc)), str(exc)
        except InputError:
            rejected += 1
        except Exception:  # noqa: BLE001 - this is what the test looks for
            crashes.append((n, files[role].name, mutant, traceback.format_exc(limit=-3)))
        target.unlink()
    assert not crashes, "\n\n".join(f"mutant {n} of {name}:\n{tb}" for n, name, _, tb in crashes[:5])
    assert rejected + accepted == MUTANTS >= 5000
    # the mutations must really break files (else the test proves nothing) and
    # leave some intact enough to reach grounding and B0
    assert rejected > MUTANTS // 2 and accepted > MUTANTS // 20, (rejected, accepted)
