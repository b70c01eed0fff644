; Copied from pddl/usar/p05.pddl by scripts/gen_paper_problems.py -- edit that file, not this one.
; USAR series, problem 05 (written by scripts/gen_usar.py): two medkits, H needs one: the running example with a second kit.
; 5 rooms, 2 medkit(s), 1 other item(s); H's goal: find a medkit; |B0| = 5^3 = 125.
; witness (an assistive R plan, checked by the tests): (enter-with-wagon b) (pick ext b) (pick m1 b) (exit-with-wagon b) (show-wagon) (enter-with-wagon e)
(define (problem usar-p05)
  (:domain usar)
  (:objects a b c d e - room  m1 m2 - medkit  ext - item)
  (:init (robot-at hall) (human-at hall) (wagon-at hall)
         (at m1 b) (at m2 d) (at ext b))
  (:human-init (robot-at hall) (human-at hall) (wagon-at hall)
               (oneof (at m1 a) (at m1 b) (at m1 c) (at m1 d) (at m1 e))
               (oneof (at m2 a) (at m2 b) (at m2 c) (at m2 d) (at m2 e))
               (oneof (at ext a) (at ext b) (at ext c) (at ext d) (at ext e)))
  (:goal (exists (?m - medkit) (holding ?m)))
  (:robot-goal (or (at ext e) (and (in-wagon ext) (wagon-at e)))))
