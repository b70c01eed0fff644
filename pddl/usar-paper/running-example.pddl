; Copied from pddl/usar/running-example.pddl by scripts/gen_paper_problems.py -- edit that file, not this one.
; The paper's running example (Figure 1). H, in the hallway, must find a medkit;
; R's own, non-urgent goal is to bring the fire extinguisher to room E. R starts
; in the hallway pulling its empty wagon; the medkit and the extinguisher lie in
; room B. H knows the map, where R and the wagon are and that the wagon is empty,
; but not where the two items are (a oneof over the rooms for each: |B0| = 25).
(define (problem usar-running-example)
  (:domain usar)
  (:objects a b c d e - room
            mk - medkit
            ext - item)
  (:init (robot-at hall) (human-at hall) (wagon-at hall)
         (at mk b) (at ext b))
  (:human-init (robot-at hall) (human-at hall) (wagon-at hall)
               (oneof (at mk a) (at mk b) (at mk c) (at mk d) (at mk e))
               (oneof (at ext a) (at ext b) (at ext c) (at ext d) (at ext e)))
  (:goal (holding mk))
  ; "the extinguisher is in room E": on its floor or in the wagon standing there
  (:robot-goal (or (at ext e) (and (in-wagon ext) (wagon-at e)))))
