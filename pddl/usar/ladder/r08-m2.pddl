; USAR ladder, rung r08-m2 (written by scripts/gen_usar.py --ladder --seed 0): the running
; example grown to 8 rooms and 2 medkits; H knows where the extinguisher is, not the
; medkits: |B0| = 8^2 = 64. H's goal: find a medkit.
; witness (an assistive R plan, checked by the tests): (enter-with-wagon b) (pick ext b) (pick m1 b) (exit-with-wagon b) (show-wagon) (enter-with-wagon c)
(define (problem usar-r08-m2)
  (:domain usar)
  (:objects a b c d e f g h - room  m1 m2 - medkit  ext - item)
  (:init (robot-at hall) (human-at hall) (wagon-at hall)
         (at m1 b) (at m2 g) (at ext b))
  (:human-init (robot-at hall) (human-at hall) (wagon-at hall) (at ext b)
               (oneof (at m1 a) (at m1 b) (at m1 c) (at m1 d) (at m1 e) (at m1 f) (at m1 g) (at m1 h))
               (oneof (at m2 a) (at m2 b) (at m2 c) (at m2 d) (at m2 e) (at m2 f) (at m2 g) (at m2 h)))
  (:goal (exists (?m - medkit) (holding ?m)))
  (:robot-goal (or (at ext c) (and (in-wagon ext) (wagon-at c)))))
