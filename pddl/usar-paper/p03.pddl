; Copied from pddl/usar/p03.pddl by scripts/gen_paper_problems.py -- edit that file, not this one.
; USAR series, problem 03 (written by scripts/gen_usar.py): the wagon stands in c; medkit and extinguisher share room b.
; 4 rooms, 1 medkit(s), 1 other item(s); H's goal: find a medkit; |B0| = 4^2 = 16.
; witness (an assistive R plan, checked by the tests): (enter c) (exit-with-wagon c) (enter-with-wagon b) (pick ext b) (pick m1 b) (exit-with-wagon b) (show-wagon) (enter-with-wagon d) (exit d)
(define (problem usar-p03)
  (:domain usar)
  (:objects a b c d - room  m1 - medkit  ext - item)
  (:init (robot-at hall) (human-at hall) (wagon-at c)
         (at m1 b) (at ext b))
  (:human-init (robot-at hall) (human-at hall) (wagon-at c)
               (oneof (at m1 a) (at m1 b) (at m1 c) (at m1 d))
               (oneof (at ext a) (at ext b) (at ext c) (at ext d)))
  (:goal (exists (?m - medkit) (holding ?m)))
  (:robot-goal (and (or (at ext d) (and (in-wagon ext) (wagon-at d))) (robot-at hall))))
