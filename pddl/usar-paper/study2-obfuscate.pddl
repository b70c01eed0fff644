; Copied from pddl/usar/study2-obfuscate.pddl by scripts/gen_paper_problems.py -- edit that file, not this one.
; Figure 3 of the paper (second user study): H must find all medkits, i.e. clear
; every room. A room is cleared once H has searched it (taking every medkit in
; it) or R has declared it free of medkits. Two medkits exist, both in room B
; beside R's wagon (Fig. 3a: R only enters B); H does not know where they are.
; R's own goal: leave a medkit on the floor of room E (for the casualty there)
; and be back in the hallway. R may keep the other medkit: a medkit in the wagon
; R pulls out of the room is off the floor (see docs/usar.md).
(define (problem usar-study2-obfuscate)
  (:domain usar)
  (:objects a b c d e - room
            m1 m2 - medkit)
  (:init (robot-at hall) (human-at hall) (wagon-at b)
         (at m1 b) (at m2 b))
  (:human-init (robot-at hall) (human-at hall) (wagon-at b)
               (oneof (at m1 a) (at m1 b) (at m1 c) (at m1 d) (at m1 e))
               (oneof (at m2 a) (at m2 b) (at m2 c) (at m2 d) (at m2 e)))
  (:goal (forall (?r - room) (cleared ?r)))
  (:robot-goal (and (exists (?m - medkit) (at ?m e)) (robot-at hall))))
