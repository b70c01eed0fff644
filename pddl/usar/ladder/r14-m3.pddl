; USAR ladder, rung r14-m3 (written by scripts/gen_usar.py --ladder --seed 0): the running
; example grown to 14 rooms and 3 medkits; H knows where the extinguisher is, not the
; medkits: |B0| = 14^3 = 2744. H's goal: find a medkit.
; witness (an assistive R plan, checked by the tests): (enter-with-wagon f) (pick ext f) (exit-with-wagon f) (enter-with-wagon c) (pick m1 c) (exit-with-wagon c) (show-wagon) (enter-with-wagon l)
(define (problem usar-r14-m3)
  (:domain usar)
  (:objects a b c d e f g h i j k l m n - room  m1 m2 m3 - medkit  ext - item)
  (:init (robot-at hall) (human-at hall) (wagon-at hall)
         (at m1 c) (at m2 h) (at m3 b) (at ext f))
  (:human-init (robot-at hall) (human-at hall) (wagon-at hall) (at ext f)
               (oneof (at m1 a) (at m1 b) (at m1 c) (at m1 d) (at m1 e) (at m1 f) (at m1 g) (at m1 h) (at m1 i) (at m1 j) (at m1 k) (at m1 l) (at m1 m) (at m1 n))
               (oneof (at m2 a) (at m2 b) (at m2 c) (at m2 d) (at m2 e) (at m2 f) (at m2 g) (at m2 h) (at m2 i) (at m2 j) (at m2 k) (at m2 l) (at m2 m) (at m2 n))
               (oneof (at m3 a) (at m3 b) (at m3 c) (at m3 d) (at m3 e) (at m3 f) (at m3 g) (at m3 h) (at m3 i) (at m3 j) (at m3 k) (at m3 l) (at m3 m) (at m3 n)))
  (:goal (exists (?m - medkit) (holding ?m)))
  (:robot-goal (or (at ext l) (and (in-wagon ext) (wagon-at l)))))
