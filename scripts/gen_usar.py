#!/usr/bin/env python3
"""Write the graded USAR series pddl/usar/p01.pddl ... p10.pddl (deterministic).

Each problem is one row of SERIES: the rooms, where each item truly lies, where
the wagon starts, H's goal (find a medkit, or clear every room = find all
medkits), R's side goal, and a witness: an assistive R plan, written into the
file as a comment and checked by tests/test_usar_model.py. H always knows the
map, where R and the wagon are and that the wagon is empty; of each item she
only knows that it lies in one of the rooms, so |B0| = rooms ** items.

With --ladder it writes instead the scaling ladder pddl/usar/ladder/rNN-mM.pddl
(docs/search.md, "How the cost grows"): the running example grown to NN rooms
and M medkits, one rung per ROOMS:MEDKITS pair of --rungs. Where the medkits and
the extinguisher lie and where R must bring it are drawn from --seed (each rung
from the seed and its own size, so adding a rung changes no other). H's goal is
to find a medkit; she does not know where any medkit is (a oneof over all rooms
each: |B0| = rooms ** medkits) but does know where the extinguisher lies, which
only R's side goal concerns, so the belief grows with the medkits alone. The
witness: R fetches the extinguisher and m1, shows H the wagon and parks it in
the extinguisher's target room, where H takes m1.

Usage: python3 scripts/gen_usar.py [OUTDIR]   (default: pddl/usar next to this script)
       python3 scripts/gen_usar.py --ladder [--seed 0] [--rungs 8:2,10:2,...] [OUTDIR]
                                            (default: pddl/usar/ladder)
"""

from __future__ import annotations

import argparse
import os
import random
import string
import sys
from dataclasses import dataclass

FIND_ONE, CLEAR_ALL = "find a medkit", "clear every room"
GOALS = {
    FIND_ONE: "(exists (?m - medkit) (holding ?m))",
    CLEAR_ALL: "(forall (?r - room) (cleared ?r))",
}


def in_room(item: str, room: str) -> str:
    """'item is in room': on its floor, or in the wagon standing there."""
    return f"(or (at {item} {room}) (and (in-wagon {item}) (wagon-at {room})))"


@dataclass(frozen=True)
class Spec:
    note: str
    rooms: str  # one letter per room
    medkits: str  # the true room of m1, m2, ...
    gear: tuple  # (name, true room) of the other items
    wagon: str  # "hall" (with R) or the room it stands in
    goal: str  # FIND_ONE or CLEAR_ALL
    side: tuple  # R's side goal, as PDDL conditions (conjoined)
    witness: str


SERIES = (
    Spec("the smallest instance: one medkit, no side goal",
         "abc", "b", (), "hall", FIND_ONE, (),
         "(declare-empty a) (declare-empty c)"),
    Spec("R brings the extinguisher from a to b",
         "abc", "c", (("ext", "a"),), "hall", FIND_ONE, (in_room("ext", "b"),),
         "(declare-empty a) (enter-with-wagon a) (pick ext a) (exit-with-wagon a) "
         "(declare-empty b) (enter-with-wagon b)"),
    Spec("the wagon stands in c; medkit and extinguisher share room b",
         "abcd", "b", (("ext", "b"),), "c", FIND_ONE, (in_room("ext", "d"), "(robot-at hall)"),
         "(enter c) (exit-with-wagon c) (enter-with-wagon b) (pick ext b) (pick m1 b) "
         "(exit-with-wagon b) (show-wagon) (enter-with-wagon d) (exit d)"),
    Spec("two medkits, clear every room, no side goal",
         "abcd", "ac", (), "hall", CLEAR_ALL, (),
         "(declare-empty b) (declare-empty d)"),
    Spec("two medkits, H needs one: the running example with a second kit",
         "abcde", "bd", (("ext", "b"),), "hall", FIND_ONE, (in_room("ext", "e"),),
         "(enter-with-wagon b) (pick ext b) (pick m1 b) (exit-with-wagon b) (show-wagon) "
         "(enter-with-wagon e)"),
    Spec("clear every room; the extinguisher goes onto the floor of e",
         "abcde", "aa", (("ext", "c"),), "d", CLEAR_ALL, ("(at ext e)", "(robot-at hall)"),
         "(declare-empty b) (declare-empty c) (declare-empty d) (declare-empty e) (enter d) "
         "(exit-with-wagon d) (enter-with-wagon c) (pick ext c) (exit-with-wagon c) "
         "(enter-with-wagon e) (drop ext e) (exit e)"),
    Spec("two items for R, one of them beside the medkit",
         "abcdef", "e", (("ext", "b"), ("radio", "e")), "hall", FIND_ONE,
         (in_room("ext", "f"), in_room("radio", "f")),
         "(enter-with-wagon b) (pick ext b) (exit-with-wagon b) (enter-with-wagon e) (pick m1 e) "
         "(pick radio e) (exit-with-wagon e) (show-wagon) (enter-with-wagon f)"),
    Spec("clear every room; R takes the medkit to the casualty in f",
         "abcdef", "b", (("ext", "d"),), "b", CLEAR_ALL,
         ("(exists (?m - medkit) (at ?m f))", "(robot-at hall)"),
         "(enter b) (pick m1 b) (exit-with-wagon b) (declare-empty a) (declare-empty b) "
         "(declare-empty c) (declare-empty d) (declare-empty e) (enter-with-wagon f) (drop m1 f) "
         "(exit f)"),
    Spec("seven rooms, R's two items in different rooms",
         "abcdefg", "c", (("ext", "c"), ("radio", "f")), "hall", FIND_ONE,
         (in_room("ext", "g"), in_room("radio", "g")),
         "(enter-with-wagon c) (pick m1 c) (pick ext c) (exit-with-wagon c) (enter-with-wagon f) "
         "(pick radio f) (exit-with-wagon f) (show-wagon) (enter-with-wagon g)"),
    Spec("seven rooms, clear every room; R takes the medkit to the casualty in g",
         "abcdefg", "d", (("ext", "a"), ("radio", "g")), "d", CLEAR_ALL,
         ("(exists (?m - medkit) (at ?m g))", "(robot-at hall)"),
         "(enter d) (pick m1 d) (exit-with-wagon d) (declare-empty a) (declare-empty b) "
         "(declare-empty c) (declare-empty d) (declare-empty e) (declare-empty f) "
         "(enter-with-wagon g) (drop m1 g) (exit g)"),
)


def problem_text(n: int, s: Spec) -> str:
    rooms = list(s.rooms)
    medkits = [f"m{i}" for i in range(1, len(s.medkits) + 1)]
    items = list(zip(medkits, s.medkits)) + list(s.gear)
    known = f"(robot-at hall) (human-at hall) (wagon-at {s.wagon})"
    objects = [" ".join(rooms) + " - room", " ".join(medkits) + " - medkit"]
    if s.gear:
        objects.append(" ".join(g for g, _ in s.gear) + " - item")
    oneofs = ["(oneof " + " ".join(f"(at {i} {r})" for r in rooms) + ")" for i, _ in items]
    lines = [
        f"; USAR series, problem {n:02d} (written by scripts/gen_usar.py): {s.note}.",
        f"; {len(rooms)} rooms, {len(medkits)} medkit(s), {len(s.gear)} other item(s); "
        f"H's goal: {s.goal}; |B0| = {len(rooms)}^{len(items)} = {len(rooms) ** len(items)}.",
        f"; witness (an assistive R plan, checked by the tests): {s.witness}",
        f"(define (problem usar-p{n:02d})",
        "  (:domain usar)",
        f"  (:objects {'  '.join(objects)})",
        f"  (:init {known}",
        "         " + " ".join(f"(at {i} {r})" for i, r in items) + ")",
        f"  (:human-init {known}",
        *(f"               {o}" for o in oneofs[:-1]),
        f"               {oneofs[-1]})",
    ]
    goal = f"  (:goal {GOALS[s.goal]})"
    if not s.side:
        return "\n".join(lines + [goal + ")"]) + "\n"
    side = s.side[0] if len(s.side) == 1 else "(and " + " ".join(s.side) + ")"
    return "\n".join(lines + [goal, f"  (:robot-goal {side}))"]) + "\n"


LADDER_RUNGS = "8:2,10:2,12:3,14:3,16:4"
DOMAINS = ("robot-domain.pddl", "human-domain.pddl")


def rung_text(rooms: int, medkits: int, seed: int) -> str:
    rng = random.Random(f"usar-ladder:{seed}:{rooms}:{medkits}")
    names = list(string.ascii_lowercase[:rooms])
    kits = [f"m{i}" for i in range(1, medkits + 1)]
    kit_at = [rng.choice(names) for _ in kits]
    ext_at = rng.choice(names)
    target = rng.choice([r for r in names if r != ext_at])
    witness = [f"(enter-with-wagon {ext_at})", f"(pick ext {ext_at})"]
    if kit_at[0] != ext_at:
        witness += [f"(exit-with-wagon {ext_at})", f"(enter-with-wagon {kit_at[0]})"]
    witness += [f"(pick m1 {kit_at[0]})", f"(exit-with-wagon {kit_at[0]})", "(show-wagon)",
                f"(enter-with-wagon {target})"]
    known = "(robot-at hall) (human-at hall) (wagon-at hall)"
    oneofs = ["(oneof " + " ".join(f"(at {k} {r})" for r in names) + ")" for k in kits]
    name = f"r{rooms:02d}-m{medkits}"
    lines = [
        f"; USAR ladder, rung {name} (written by scripts/gen_usar.py --ladder --seed {seed}): the running",
        f"; example grown to {rooms} rooms and {medkits} medkits; H knows where the extinguisher is, not the",
        f"; medkits: |B0| = {rooms}^{medkits} = {rooms ** medkits}. H's goal: {FIND_ONE}.",
        f"; witness (an assistive R plan, checked by the tests): {' '.join(witness)}",
        f"(define (problem usar-{name})",
        "  (:domain usar)",
        f"  (:objects {' '.join(names)} - room  {' '.join(kits)} - medkit  ext - item)",
        f"  (:init {known}",
        "         " + " ".join(f"(at {k} {r})" for k, r in zip(kits, kit_at)) + f" (at ext {ext_at}))",
        f"  (:human-init {known} (at ext {ext_at})",
        *(f"               {o}" for o in oneofs[:-1]),
        f"               {oneofs[-1]})",
        f"  (:goal {GOALS[FIND_ONE]})",
        f"  (:robot-goal {in_room('ext', target)}))",
    ]
    return "\n".join(lines) + "\n"


def parse_rungs(text: str) -> list:
    """'8:2,10:3' -> [(8, 2), (10, 3)]; rooms are named a, b, ... so at most 26."""
    try:
        rungs = [tuple(int(x) for x in part.split(":")) for part in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected ROOMS:MEDKITS,... (for example {LADDER_RUNGS}), got {text!r}")
    for rung in rungs:
        if len(rung) != 2 or not (2 <= rung[0] <= 26 and 1 <= rung[1]):
            raise argparse.ArgumentTypeError(f"{':'.join(map(str, rung))}: rooms 2-26, at least one medkit")
    return rungs


def write_ladder(out: str, rungs: list, seed: int) -> None:
    os.makedirs(out, exist_ok=True)
    for rooms, medkits in rungs:
        with open(os.path.join(out, f"r{rooms:02d}-m{medkits}.pddl"), "w") as f:
            f.write(rung_text(rooms, medkits, seed))
    link_domains(out)


def link_domains(out: str) -> None:
    """The series' domains, linked next to the rungs so that solve finds them by default."""
    for name in DOMAINS:
        link = os.path.join(out, name)
        if os.path.lexists(link):
            os.remove(link)
        os.symlink(os.path.join("..", name), link)


def main(argv: list) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out", nargs="?", help="output folder (default: pddl/usar, with --ladder pddl/usar/ladder)")
    ap.add_argument("--ladder", action="store_true", help="write the scaling ladder instead of p01-p10")
    ap.add_argument("--seed", type=int, default=0, help="with --ladder: where the items lie (default 0)")
    ap.add_argument("--rungs", type=parse_rungs, default=parse_rungs(LADDER_RUNGS),
                    help=f"with --ladder: ROOMS:MEDKITS pairs (default {LADDER_RUNGS})")
    args = ap.parse_args(argv[1:])
    usar = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "pddl", "usar")
    if args.ladder:
        write_ladder(args.out or os.path.join(usar, "ladder"), args.rungs, args.seed)
        return 0
    out = args.out or usar
    for n, spec in enumerate(SERIES, 1):
        with open(os.path.join(out, f"p{n:02d}.pddl"), "w") as f:
            f.write(problem_text(n, spec))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
