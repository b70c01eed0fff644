; USAR, robot R's side (MA-COPP, Kulkarni et al., AAAI-21, running example).
; A floor of rooms around one hallway. H (the commander) stands in the hallway:
; she sees what happens there and nothing inside the rooms. How H perceives each
; R action (macopp-format.md, rules 1-4 and :observe) is noted at the action;
; docs/usar.md gives the reasons.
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

  ;; ---- work inside a room: H only learns "R is busy in ?r". All three actions
  ;; carry that token, so it tells H how many steps R spent there, not what it did:
  ;; inspect (a no-op) is always a candidate.
  (:action pick
    :parameters (?i - item ?r - room)
    :precondition (and (robot-at ?r) (wagon-at ?r) (at ?i ?r))
    :effect (and (in-wagon ?i) (not (at ?i ?r)))
    :observation (busy ?r))
  (:action drop
    :parameters (?i - item ?r - room)
    :precondition (and (robot-at ?r) (wagon-at ?r) (in-wagon ?i))
    :effect (and (at ?i ?r) (not (in-wagon ?i))
                 (forall (?m - medkit) (when (= ?m ?i) (not (cleared ?r)))))
    :observation (busy ?r))
  (:action inspect
    :parameters (?r - room)
    :precondition (robot-at ?r)
    :effect (and)
    :observation (busy ?r))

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
