"""A generated circuit-like conformant domain whose conditions have exponential DNFs.

A circuit has stages in two banks, each stage two lines (l1, l2). ``arm`` needs every
stage of bank 1 to have a line that is live, powered and not burnt; ``fire`` lights
the lamp when every stage of bank 2 has a live powered line or is bypassed. Both are
and-of-or-of-and trees over fluents: with h stages in a bank the DNF has 2^h (bank 2,
with bypasses: up to 3^h) terms, while the tree has 2h + 1 nodes. Powering a dead
line burns it. In a few stages of each bank H does not know which line is live
(``oneof``), so a conformant plan powers both lines there (or bypasses a bank-2 stage,
which costs 1 instead of 2); every other line is live and powered from the start.

    python tests/circuit.py OUTDIR [STAGES_PER_BANK] [UNKNOWN_PER_BANK]

writes OUTDIR/domain.pddl and OUTDIR/problem.pddl.
"""

from __future__ import annotations

import pathlib
import sys

DOMAIN = """(define (domain circuit)
  (:requirements :adl)
  (:types stage line)
  (:predicates (live ?i - stage ?l - line) (powered ?i - stage ?l - line) (burnt ?i - stage ?l - line)
               (bank1 ?i - stage) (bank2 ?i - stage) (bypassable ?i - stage) (bypassed ?i - stage)
               (armed) (lit))
  (:action power
    :parameters (?i - stage ?l - line)
    :precondition (not (powered ?i ?l))
    :effect (and (powered ?i ?l) (when (not (live ?i ?l)) (burnt ?i ?l))))
  (:action bypass
    :parameters (?i - stage)
    :precondition (and (bypassable ?i) (not (bypassed ?i)))
    :effect (bypassed ?i))
  (:action arm
    :precondition (forall (?i - stage)
                    (or (not (bank1 ?i))
                        (exists (?l - line) (and (live ?i ?l) (powered ?i ?l) (not (burnt ?i ?l))))))
    :effect (armed))
  (:action fire
    :precondition (armed)
    :effect (and (not (armed))
                 (when (forall (?i - stage)
                         (imply (bank2 ?i)
                                (or (bypassed ?i) (exists (?l - line) (and (live ?i ?l) (powered ?i ?l))))))
                       (lit))))
)
"""


def stages(per_bank: int) -> tuple:
    """(bank 1's stages, bank 2's)."""
    return ([f"s{i}" for i in range(1, per_bank + 1)],
            [f"s{i}" for i in range(per_bank + 1, 2 * per_bank + 1)])


def problem(per_bank: int, unknown: int) -> str:
    """The first ``unknown`` stages of each bank have one live line H cannot name, the
    bank-2 ones are bypassable; the others have both lines live and powered."""
    bank1, bank2 = stages(per_bank)
    init = [f"(bank1 {s})" for s in bank1] + [f"(bank2 {s})" for s in bank2]
    for bank in (bank1, bank2):
        for k, s in enumerate(bank):
            if k < unknown:
                init.append(f"(oneof (live {s} l1) (live {s} l2))")
            else:
                init += [f"(live {s} {ln})" for ln in ("l1", "l2")] + [f"(powered {s} {ln})" for ln in ("l1", "l2")]
    init += [f"(bypassable {s})" for s in bank2[:unknown]]
    objects = " ".join(bank1 + bank2)
    return (f"(define (problem circuit-{per_bank}-{unknown}) (:domain circuit)\n"
            f"  (:objects {objects} - stage l1 l2 - line)\n"
            "  (:init\n    " + "\n    ".join(init) + ")\n"
            "  (:goal (lit)))\n")


def optimal_cost(unknown: int) -> int:
    """By hand: both lines of each unknown bank-1 stage (2 each: which one is live differs
    between worlds, and only powering it makes the stage good), a bypass of each unknown
    bank-2 stage (1, cheaper than its two lines), then arm and fire."""
    return 2 * unknown + unknown + 2


def main(argv: list) -> int:
    out = pathlib.Path(argv[0])
    per_bank = int(argv[1]) if len(argv) > 1 else 17
    unknown = int(argv[2]) if len(argv) > 2 else 2
    out.mkdir(parents=True, exist_ok=True)
    (out / "domain.pddl").write_text(DOMAIN)
    (out / "problem.pddl").write_text(problem(per_bank, unknown))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
