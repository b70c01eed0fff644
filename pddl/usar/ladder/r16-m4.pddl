; USAR ladder, rung r16-m4 (written by scripts/gen_usar.py --ladder --seed 0): the running
; example grown to 16 rooms and 4 medkits; H knows where the extinguisher is, not the
; medkits: |B0| = 16^4 = 65536. H's goal: find a medkit.
; witness (an assistive R plan, checked by the tests): (enter-with-wagon p) (pick ext p) (exit-with-wagon p) (enter-with-wagon l) (pick m1 l) (exit-with-wagon l) (show-wagon) (enter-with-wagon m)
(define (problem usar-r16-m4)
  (:domain usar)
  (:objects a b c d e f g h i j k l m n o p - room  m1 m2 m3 m4 - medkit  ext - item)
  (:init (robot-at hall) (human-at hall) (wagon-at hall)
         (at m1 l) (at m2 i) (at m3 j) (at m4 f) (at ext p))
  (:human-init (robot-at hall) (human-at hall) (wagon-at hall) (at ext p)
               (oneof (at m1 a) (at m1 b) (at m1 c) (at m1 d) (at m1 e) (at m1 f) (at m1 g) (at m1 h) (at m1 i) (at m1 j) (at m1 k) (at m1 l) (at m1 m) (at m1 n) (at m1 o) (at m1 p))
               (oneof (at m2 a) (at m2 b) (at m2 c) (at m2 d) (at m2 e) (at m2 f) (at m2 g) (at m2 h) (at m2 i) (at m2 j) (at m2 k) (at m2 l) (at m2 m) (at m2 n) (at m2 o) (at m2 p))
               (oneof (at m3 a) (at m3 b) (at m3 c) (at m3 d) (at m3 e) (at m3 f) (at m3 g) (at m3 h) (at m3 i) (at m3 j) (at m3 k) (at m3 l) (at m3 m) (at m3 n) (at m3 o) (at m3 p))
               (oneof (at m4 a) (at m4 b) (at m4 c) (at m4 d) (at m4 e) (at m4 f) (at m4 g) (at m4 h) (at m4 i) (at m4 j) (at m4 k) (at m4 l) (at m4 m) (at m4 n) (at m4 o) (at m4 p)))
  (:goal (exists (?m - medkit) (holding ?m)))
  (:robot-goal (or (at ext m) (and (in-wagon ext) (wagon-at m)))))
