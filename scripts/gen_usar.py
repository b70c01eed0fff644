#!/usr/bin/env python3
"""Write the graded USAR series pddl/usar/p01.pddl ... p10.pddl (deterministic).

Each problem is one row of SERIES: the rooms, where each item truly lies, where
the wagon starts, H's goal (find a medkit, or clear every room = find all
medkits), R's side goal, and a witness: an assistive R plan, written into the
file as a comment and checked by tests/test_usar_model.py. H always knows the
map, where R and the wagon are and that the wagon is empty; of each item she
only knows that it lies in one of the rooms, so |B0| = rooms ** items.

Usage: python3 scripts/gen_usar.py [OUTDIR]   (default: pddl/usar next to this script)
"""

from __future__ import annotations

import os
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


def main(argv: list) -> int:
    out = argv[1] if len(argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "pddl", "usar")
    for n, spec in enumerate(SERIES, 1):
        with open(os.path.join(out, f"p{n:02d}.pddl"), "w") as f:
            f.write(problem_text(n, spec))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
