; Copied from pddl/usar/p02.pddl by scripts/gen_paper_problems.py -- edit that file, not this one.
; USAR series, problem 02 (written by scripts/gen_usar.py): R brings the extinguisher from a to b.
; 3 rooms, 1 medkit(s), 1 other item(s); H's goal: find a medkit; |B0| = 3^2 = 9.
; witness (an assistive R plan, checked by the tests): (declare-empty a) (enter-with-wagon a) (pick ext a) (exit-with-wagon a) (declare-empty b) (enter-with-wagon b)
(define (problem usar-p02)
  (:domain usar)
  (:objects a b c - room  m1 - medkit  ext - item)
  (:init (robot-at hall) (human-at hall) (wagon-at hall)
         (at m1 c) (at ext a))
  (:human-init (robot-at hall) (human-at hall) (wagon-at hall)
               (oneof (at m1 a) (at m1 b) (at m1 c))
               (oneof (at ext a) (at ext b) (at ext c)))
  (:goal (exists (?m - medkit) (holding ?m)))
  (:robot-goal (or (at ext b) (and (in-wagon ext) (wagon-at b)))))
