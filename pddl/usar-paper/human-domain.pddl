; Copied from pddl/usar/human-domain.pddl by scripts/gen_paper_problems.py -- edit that file, not this one.
; USAR, commander H's side: plain conformant PDDL (Conformant-FF readable). H starts
; in the hallway, knows the map but not where the items are, and plans a conformant
; plan from her belief. Cost: plan length.
(define (domain usar)
  (:requirements :strips :typing :conditional-effects)
  (:types place item - object
          room - place
          medkit - item)
  (:constants hall - place)
  (:predicates
    (human-at ?p - place)
    (holding ?m - medkit)
    (at ?i - item ?r - room)
    (in-wagon ?i - item)
    (wagon-at ?p - place)
    (cleared ?r - room))

  (:action walk-in
    :parameters (?r - room)
    :precondition (human-at hall)
    :effect (and (human-at ?r) (not (human-at hall))))
  (:action walk-out
    :parameters (?r - room)
    :precondition (human-at ?r)
    :effect (and (human-at hall) (not (human-at ?r))))
  ;; Searching a room clears it: H takes every medkit in it, on the floor or in
  ;; the wagon if the wagon stands there.
  (:action search
    :parameters (?r - room)
    :precondition (human-at ?r)
    :effect (and (cleared ?r)
                 (forall (?m - medkit)
                   (and (when (at ?m ?r) (and (holding ?m) (not (at ?m ?r))))
                        (when (and (in-wagon ?m) (wagon-at ?r))
                              (and (holding ?m) (not (in-wagon ?m))))))))
  ;; Taking a medkit she knows to be in the wagon standing in her room.
  (:action take
    :parameters (?m - medkit ?r - room)
    :precondition (and (human-at ?r) (wagon-at ?r) (in-wagon ?m))
    :effect (and (holding ?m) (not (in-wagon ?m)))))
