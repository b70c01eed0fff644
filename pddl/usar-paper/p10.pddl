; Copied from pddl/usar/p10.pddl by scripts/gen_paper_problems.py -- edit that file, not this one.
; USAR series, problem 10 (written by scripts/gen_usar.py): seven rooms, clear every room; R takes the medkit to the casualty in g.
; 7 rooms, 1 medkit(s), 2 other item(s); H's goal: clear every room; |B0| = 7^3 = 343.
; witness (an assistive R plan, checked by the tests): (enter d) (pick m1 d) (exit-with-wagon d) (declare-empty a) (declare-empty b) (declare-empty c) (declare-empty d) (declare-empty e) (declare-empty f) (enter-with-wagon g) (drop m1 g) (exit g)
(define (problem usar-p10)
  (:domain usar)
  (:objects a b c d e f g - room  m1 - medkit  ext radio - item)
  (:init (robot-at hall) (human-at hall) (wagon-at d)
         (at m1 d) (at ext a) (at radio g))
  (:human-init (robot-at hall) (human-at hall) (wagon-at d)
               (oneof (at m1 a) (at m1 b) (at m1 c) (at m1 d) (at m1 e) (at m1 f) (at m1 g))
               (oneof (at ext a) (at ext b) (at ext c) (at ext d) (at ext e) (at ext f) (at ext g))
               (oneof (at radio a) (at radio b) (at radio c) (at radio d) (at radio e) (at radio f) (at radio g)))
  (:goal (forall (?r - room) (cleared ?r)))
  (:robot-goal (and (exists (?m - medkit) (at ?m g)) (robot-at hall))))
