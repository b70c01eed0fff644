; Copied from pddl/usar/study1-legible.pddl by scripts/gen_paper_problems.py -- edit that file, not this one.
; Figure 2 of the paper (first user study): the running example, but R starts in
; the hallway without its wagon, which stands (empty) in room B beside the medkit
; and the extinguisher, and R ends back in the hallway ("exits the floor").
; Whatever R does to the medkit happens inside rooms, so its help can only be
; recognised through the display action, show-wagon.
(define (problem usar-study1-legible)
  (:domain usar)
  (:objects a b c d e - room
            mk - medkit
            ext - item)
  (:init (robot-at hall) (human-at hall) (wagon-at b)
         (at mk b) (at ext b))
  (:human-init (robot-at hall) (human-at hall) (wagon-at b)
               (oneof (at mk a) (at mk b) (at mk c) (at mk d) (at mk e))
               (oneof (at ext a) (at ext b) (at ext c) (at ext d) (at ext e)))
  (:goal (holding mk))
  (:robot-goal (and (or (at ext e) (and (in-wagon ext) (wagon-at e))) (robot-at hall))))
