; Copied from pddl/usar/p01.pddl by scripts/gen_paper_problems.py -- edit that file, not this one.
; USAR series, problem 01 (written by scripts/gen_usar.py): the smallest instance: one medkit, no side goal.
; 3 rooms, 1 medkit(s), 0 other item(s); H's goal: find a medkit; |B0| = 3^1 = 3.
; witness (an assistive R plan, checked by the tests): (declare-empty a) (declare-empty c)
(define (problem usar-p01)
  (:domain usar)
  (:objects a b c - room  m1 - medkit)
  (:init (robot-at hall) (human-at hall) (wagon-at hall)
         (at m1 b))
  (:human-init (robot-at hall) (human-at hall) (wagon-at hall)
               (oneof (at m1 a) (at m1 b) (at m1 c)))
  (:goal (exists (?m - medkit) (holding ?m))))
