; Driverlog for MA-COPP: R's side (docs/driverlog.md).
; Modified from IPC-2002 Driverlog (STRIPS, typed). R is a driver who stays in
; its truck and knows where every package is. H watches from her post, the one
; location marked (in-view ?l); she stays there while R acts. How H perceives
; each action (macopp-format.md, "three ways for H to perceive them"):
;   *-seen    at her post (for drives: from or to it) -> fully observable
;   *-unseen  elsewhere -> a token naming only R's truck and the kind of
;             activity, (moving ?truck) or (cargo ?truck)
;   report-location  a radio message H hears -> fully observable; its
;             precondition is the fact reported, so hearing it tells her that fact
(define (domain driverlog)
  (:requirements :typing :negative-preconditions :disjunctive-preconditions)
  (:types location locatable - object
          driver truck obj - locatable)
  (:predicates
    (at ?obj - locatable ?loc - location)
    (in ?obj1 - obj ?obj - truck)
    (driving ?d - driver ?v - truck)
    (link ?x ?y - location)
    (robot ?d - driver)          ; static: R's driver
    (in-view ?loc - location))   ; static: H's post

  (:action drive-truck-seen
    :parameters (?truck - truck ?loc-from - location ?loc-to - location ?driver - driver)
    :precondition (and (robot ?driver) (driving ?driver ?truck) (at ?truck ?loc-from)
                       (link ?loc-from ?loc-to) (or (in-view ?loc-from) (in-view ?loc-to)))
    :effect (and (not (at ?truck ?loc-from)) (at ?truck ?loc-to)))

  (:action drive-truck-unseen
    :parameters (?truck - truck ?loc-from - location ?loc-to - location ?driver - driver)
    :precondition (and (robot ?driver) (driving ?driver ?truck) (at ?truck ?loc-from)
                       (link ?loc-from ?loc-to) (not (in-view ?loc-from)) (not (in-view ?loc-to)))
    :effect (and (not (at ?truck ?loc-from)) (at ?truck ?loc-to))
    :observation (moving ?truck))

  (:action load-truck-seen
    :parameters (?obj - obj ?truck - truck ?loc - location ?driver - driver)
    :precondition (and (robot ?driver) (driving ?driver ?truck) (at ?truck ?loc) (at ?obj ?loc)
                       (in-view ?loc))
    :effect (and (not (at ?obj ?loc)) (in ?obj ?truck)))

  (:action load-truck-unseen
    :parameters (?obj - obj ?truck - truck ?loc - location ?driver - driver)
    :precondition (and (robot ?driver) (driving ?driver ?truck) (at ?truck ?loc) (at ?obj ?loc)
                       (not (in-view ?loc)))
    :effect (and (not (at ?obj ?loc)) (in ?obj ?truck))
    :observation (cargo ?truck))

  (:action unload-truck-seen
    :parameters (?obj - obj ?truck - truck ?loc - location ?driver - driver)
    :precondition (and (robot ?driver) (driving ?driver ?truck) (at ?truck ?loc) (in ?obj ?truck)
                       (in-view ?loc))
    :effect (and (not (in ?obj ?truck)) (at ?obj ?loc)))

  (:action unload-truck-unseen
    :parameters (?obj - obj ?truck - truck ?loc - location ?driver - driver)
    :precondition (and (robot ?driver) (driving ?driver ?truck) (at ?truck ?loc) (in ?obj ?truck)
                       (not (in-view ?loc)))
    :effect (and (not (in ?obj ?truck)) (at ?obj ?loc))
    :observation (cargo ?truck))

  (:action report-location
    :parameters (?obj - obj ?loc - location)
    :precondition (at ?obj ?loc)
    :effect (and)))
