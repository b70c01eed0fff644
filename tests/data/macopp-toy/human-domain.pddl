; Toy MA-COPP instance for the native planner's query benchmark (until the USAR
; and Driverlog models land): H must bring two items to the hall and does not
; know in which room each one is.
(define (domain toy-fetch)
  (:requirements :typing :conditional-effects)
  (:types room item)
  (:constants hall - room)
  (:predicates (h-at ?r - room) (robot-at ?r - room) (at ?i - item ?r - room)
               (holding ?i - item) (delivered ?i - item) (connected ?a ?b - room))
  (:action h-move
    :parameters (?a ?b - room)
    :precondition (and (h-at ?a) (connected ?a ?b))
    :effect (and (not (h-at ?a)) (h-at ?b)))
  (:action h-search
    :parameters (?i - item ?r - room)
    :precondition (h-at ?r)
    :effect (when (at ?i ?r) (and (holding ?i) (not (at ?i ?r)))))
  (:action h-deliver
    :parameters (?i - item)
    :precondition (and (h-at hall) (holding ?i))
    :effect (and (delivered ?i) (not (holding ?i)))))
