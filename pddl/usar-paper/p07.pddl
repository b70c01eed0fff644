; Copied from pddl/usar/p07.pddl by scripts/gen_paper_problems.py -- edit that file, not this one.
; USAR series, problem 07 (written by scripts/gen_usar.py): two items for R, one of them beside the medkit.
; 6 rooms, 1 medkit(s), 2 other item(s); H's goal: find a medkit; |B0| = 6^3 = 216.
; witness (an assistive R plan, checked by the tests): (enter-with-wagon b) (pick ext b) (exit-with-wagon b) (enter-with-wagon e) (pick m1 e) (pick radio e) (exit-with-wagon e) (show-wagon) (enter-with-wagon f)
(define (problem usar-p07)
  (:domain usar)
  (:objects a b c d e f - room  m1 - medkit  ext radio - item)
  (:init (robot-at hall) (human-at hall) (wagon-at hall)
         (at m1 e) (at ext b) (at radio e))
  (:human-init (robot-at hall) (human-at hall) (wagon-at hall)
               (oneof (at m1 a) (at m1 b) (at m1 c) (at m1 d) (at m1 e) (at m1 f))
               (oneof (at ext a) (at ext b) (at ext c) (at ext d) (at ext e) (at ext f))
               (oneof (at radio a) (at radio b) (at radio c) (at radio d) (at radio e) (at radio f)))
  (:goal (exists (?m - medkit) (holding ?m)))
  (:robot-goal (and (or (at ext f) (and (in-wagon ext) (wagon-at f))) (or (at radio f) (and (in-wagon radio) (wagon-at f))))))
