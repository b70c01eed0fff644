; USAR, robot R's side, in the paper's modelling style (Kulkarni et al., AAAI-21,
; "Domain Setup"): the same world and R actions as pddl/usar/robot-domain.pddl, but
; H's view of an action she cannot fully see is written as that action's belief
; version X-belief (macopp-format.md, rule 1) instead of an observation token.
; Fully observable actions have only their regular definition. docs/usar.md,
; "The paper-style domain", says where the two styles give different beliefs.
(define (domain usar)
  (:requirements :strips :typing :equality :negative-preconditions
                 :disjunctive-preconditions :universal-preconditions :conditional-effects)
  (:types place item - object
          room - place
          medkit - item)
  (:constants hall - place)
  (:predicates
    (robot-at ?p - place)
    (at ?i - item ?r - room)       ; the item lies in the room
    (in-wagon ?i - item)
    (wagon-at ?p - place)          ; in the hallway only while R pulls it
    (cleared ?r - room))           ; vouched free of medkits (H's search or R's word)

  ;; ---- through the hallway: H sees R, and whether the wagon comes along (fully observable)
  (:action enter
    :parameters (?r - room)
    :precondition (and (robot-at hall) (not (wagon-at hall)))
    :effect (and (robot-at ?r) (not (robot-at hall))))
  (:action enter-with-wagon
    :parameters (?r - room)
    :precondition (and (robot-at hall) (wagon-at hall))
    :effect (and (robot-at ?r) (not (robot-at hall)) (wagon-at ?r) (not (wagon-at hall))
                 (forall (?m - medkit) (when (in-wagon ?m) (not (cleared ?r))))))
  (:action exit                    ; leaves the wagon behind if it is in ?r
    :parameters (?r - room)
    :precondition (robot-at ?r)
    :effect (and (robot-at hall) (not (robot-at ?r))))
  (:action exit-with-wagon         ; takes the wagon along (the hallway is never a parking place)
    :parameters (?r - room)
    :precondition (and (robot-at ?r) (wagon-at ?r))
    :effect (and (robot-at hall) (not (robot-at ?r)) (wagon-at hall) (not (wagon-at ?r))))

  ;; ---- work inside a room, out of H's sight
  (:action pick
    :parameters (?i - item ?r - room)
    :precondition (and (robot-at ?r) (wagon-at ?r) (at ?i ?r))
    :effect (and (in-wagon ?i) (not (at ?i ?r))))
  (:action drop
    :parameters (?i - item ?r - room)
    :precondition (and (robot-at ?r) (wagon-at ?r) (in-wagon ?i))
    :effect (and (at ?i ?r) (not (in-wagon ?i))
                 (forall (?m - medkit) (when (= ?m ?i) (not (cleared ?r))))))
  (:action inspect
    :parameters (?r - room)
    :precondition (robot-at ?r)
    :effect (and))

  ;; H's belief versions of the three: she sees R in ?r and nothing of what it
  ;; does there, so all three say the same, and none reads ?i (she does not know
  ;; the item): any item on ?r's floor may now be in the wagon, any item in the
  ;; wagon may now be on the floor, if the wagon is in ?r; or nothing changed.
  ;; Each item's oneof is taken independently, so a state where R could move two
  ;; items also gets "both moved", which no single step of R does (docs/usar.md).
  (:action pick-belief
    :parameters (?i - item ?r - room)
    :precondition (robot-at ?r)
    :effect (forall (?j - item)
              (when (wagon-at ?r)
                (and (when (at ?j ?r) (oneof (and) (and (in-wagon ?j) (not (at ?j ?r)))))
                     (when (in-wagon ?j)
                       (oneof (and) (and (at ?j ?r) (not (in-wagon ?j))
                                         (forall (?m - medkit) (when (= ?m ?j) (not (cleared ?r)))))))))))
  (:action drop-belief
    :parameters (?i - item ?r - room)
    :precondition (robot-at ?r)
    :effect (forall (?j - item)
              (when (wagon-at ?r)
                (and (when (at ?j ?r) (oneof (and) (and (in-wagon ?j) (not (at ?j ?r)))))
                     (when (in-wagon ?j)
                       (oneof (and) (and (at ?j ?r) (not (in-wagon ?j))
                                         (forall (?m - medkit) (when (= ?m ?j) (not (cleared ?r)))))))))))
  (:action inspect-belief
    :parameters (?r - room)
    :precondition (robot-at ?r)
    :effect (forall (?j - item)
              (when (wagon-at ?r)
                (and (when (at ?j ?r) (oneof (and) (and (in-wagon ?j) (not (at ?j ?r)))))
                     (when (in-wagon ?j)
                       (oneof (and) (and (at ?j ?r) (not (in-wagon ?j))
                                         (forall (?m - medkit) (when (= ?m ?j) (not (cleared ?r)))))))))))

  ;; ---- communication in the hallway
  ;; Legible: R displays the wagon and H sees exactly what it holds.
  (:action show-wagon
    :parameters ()
    :precondition (and (robot-at hall) (wagon-at hall))
    :effect (and)
    :observe (forall (?i - item) (in-wagon ?i)))
  ;; A speech act, "room ?r holds no medkit" (neither on its floor nor in the wagon
  ;; standing there). R is sincere, so the claim is the precondition of a fully
  ;; observable action: hearing it, H drops every state in which it is false.
  (:action declare-empty
    :parameters (?r - room)
    :precondition (and (robot-at hall) (not (cleared ?r))
                       (forall (?m - medkit)
                         (and (not (at ?m ?r)) (or (not (in-wagon ?m)) (not (wagon-at ?r))))))
    :effect (cleared ?r)))
