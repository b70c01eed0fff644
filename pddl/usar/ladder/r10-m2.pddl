; USAR ladder, rung r10-m2 (written by scripts/gen_usar.py --ladder --seed 0): the running
; example grown to 10 rooms and 2 medkits; H knows where the extinguisher is, not the
; medkits: |B0| = 10^2 = 100. H's goal: find a medkit.
; witness (an assistive R plan, checked by the tests): (enter-with-wagon c) (pick ext c) (exit-with-wagon c) (enter-with-wagon h) (pick m1 h) (exit-with-wagon h) (show-wagon) (enter-with-wagon d)
(define (problem usar-r10-m2)
  (:domain usar)
  (:objects a b c d e f g h i j - room  m1 m2 - medkit  ext - item)
  (:init (robot-at hall) (human-at hall) (wagon-at hall)
         (at m1 h) (at m2 f) (at ext c))
  (:human-init (robot-at hall) (human-at hall) (wagon-at hall) (at ext c)
               (oneof (at m1 a) (at m1 b) (at m1 c) (at m1 d) (at m1 e) (at m1 f) (at m1 g) (at m1 h) (at m1 i) (at m1 j))
               (oneof (at m2 a) (at m2 b) (at m2 c) (at m2 d) (at m2 e) (at m2 f) (at m2 g) (at m2 h) (at m2 i) (at m2 j)))
  (:goal (exists (?m - medkit) (holding ?m)))
  (:robot-goal (or (at ext d) (and (in-wagon ext) (wagon-at d)))))
