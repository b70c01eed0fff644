; Copied from pddl/usar/p09.pddl by scripts/gen_paper_problems.py -- edit that file, not this one.
; USAR series, problem 09 (written by scripts/gen_usar.py): seven rooms, R's two items in different rooms.
; 7 rooms, 1 medkit(s), 2 other item(s); H's goal: find a medkit; |B0| = 7^3 = 343.
; witness (an assistive R plan, checked by the tests): (enter-with-wagon c) (pick m1 c) (pick ext c) (exit-with-wagon c) (enter-with-wagon f) (pick radio f) (exit-with-wagon f) (show-wagon) (enter-with-wagon g)
(define (problem usar-p09)
  (:domain usar)
  (:objects a b c d e f g - room  m1 - medkit  ext radio - item)
  (:init (robot-at hall) (human-at hall) (wagon-at hall)
         (at m1 c) (at ext c) (at radio f))
  (:human-init (robot-at hall) (human-at hall) (wagon-at hall)
               (oneof (at m1 a) (at m1 b) (at m1 c) (at m1 d) (at m1 e) (at m1 f) (at m1 g))
               (oneof (at ext a) (at ext b) (at ext c) (at ext d) (at ext e) (at ext f) (at ext g))
               (oneof (at radio a) (at radio b) (at radio c) (at radio d) (at radio e) (at radio f) (at radio g)))
  (:goal (exists (?m - medkit) (holding ?m)))
  (:robot-goal (and (or (at ext g) (and (in-wagon ext) (wagon-at g))) (or (at radio g) (and (in-wagon radio) (wagon-at g))))))
