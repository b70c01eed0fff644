; Copied from pddl/usar/p08.pddl by scripts/gen_paper_problems.py -- edit that file, not this one.
; USAR series, problem 08 (written by scripts/gen_usar.py): clear every room; R takes the medkit to the casualty in f.
; 6 rooms, 1 medkit(s), 1 other item(s); H's goal: clear every room; |B0| = 6^2 = 36.
; witness (an assistive R plan, checked by the tests): (enter b) (pick m1 b) (exit-with-wagon b) (declare-empty a) (declare-empty b) (declare-empty c) (declare-empty d) (declare-empty e) (enter-with-wagon f) (drop m1 f) (exit f)
(define (problem usar-p08)
  (:domain usar)
  (:objects a b c d e f - room  m1 - medkit  ext - item)
  (:init (robot-at hall) (human-at hall) (wagon-at b)
         (at m1 b) (at ext d))
  (:human-init (robot-at hall) (human-at hall) (wagon-at b)
               (oneof (at m1 a) (at m1 b) (at m1 c) (at m1 d) (at m1 e) (at m1 f))
               (oneof (at ext a) (at ext b) (at ext c) (at ext d) (at ext e) (at ext f)))
  (:goal (forall (?r - room) (cleared ?r)))
  (:robot-goal (and (exists (?m - medkit) (at ?m f)) (robot-at hall))))
