; Copied from pddl/usar/p06.pddl by scripts/gen_paper_problems.py -- edit that file, not this one.
; USAR series, problem 06 (written by scripts/gen_usar.py): clear every room; the extinguisher goes onto the floor of e.
; 5 rooms, 2 medkit(s), 1 other item(s); H's goal: clear every room; |B0| = 5^3 = 125.
; witness (an assistive R plan, checked by the tests): (declare-empty b) (declare-empty c) (declare-empty d) (declare-empty e) (enter d) (exit-with-wagon d) (enter-with-wagon c) (pick ext c) (exit-with-wagon c) (enter-with-wagon e) (drop ext e) (exit e)
(define (problem usar-p06)
  (:domain usar)
  (:objects a b c d e - room  m1 m2 - medkit  ext - item)
  (:init (robot-at hall) (human-at hall) (wagon-at d)
         (at m1 a) (at m2 a) (at ext c))
  (:human-init (robot-at hall) (human-at hall) (wagon-at d)
               (oneof (at m1 a) (at m1 b) (at m1 c) (at m1 d) (at m1 e))
               (oneof (at m2 a) (at m2 b) (at m2 c) (at m2 d) (at m2 e))
               (oneof (at ext a) (at ext b) (at ext c) (at ext d) (at ext e)))
  (:goal (forall (?r - room) (cleared ?r)))
  (:robot-goal (and (at ext e) (robot-at hall))))
