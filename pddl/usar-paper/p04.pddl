; Copied from pddl/usar/p04.pddl by scripts/gen_paper_problems.py -- edit that file, not this one.
; USAR series, problem 04 (written by scripts/gen_usar.py): two medkits, clear every room, no side goal.
; 4 rooms, 2 medkit(s), 0 other item(s); H's goal: clear every room; |B0| = 4^2 = 16.
; witness (an assistive R plan, checked by the tests): (declare-empty b) (declare-empty d)
(define (problem usar-p04)
  (:domain usar)
  (:objects a b c d - room  m1 m2 - medkit)
  (:init (robot-at hall) (human-at hall) (wagon-at hall)
         (at m1 a) (at m2 c))
  (:human-init (robot-at hall) (human-at hall) (wagon-at hall)
               (oneof (at m1 a) (at m1 b) (at m1 c) (at m1 d))
               (oneof (at m2 a) (at m2 b) (at m2 c) (at m2 d)))
  (:goal (forall (?r - room) (cleared ?r))))
