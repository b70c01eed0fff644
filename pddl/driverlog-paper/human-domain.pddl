; Copied from pddl/driverlog/human-domain.pddl by scripts/gen_paper_problems.py -- edit that file, not this one.
; Driverlog for MA-COPP: H's side (docs/driverlog.md).
; IPC-2002 Driverlog (STRIPS, typed) with these changes: every action names the
; acting driver, who must be H's (static (human ?d)); loading is conditional --
; "load it if it is here" -- so that H can plan conformantly while she does
; not know where a package is; H stays in the truck she drives (no board,
; disembark or walk: see docs/driverlog.md for why) and loads and unloads it
; herself. Costs: plan length.
(define (domain driverlog)
  (:requirements :typing :conditional-effects)
  (:types location locatable - object
          driver truck obj - locatable)
  (:predicates
    (at ?obj - locatable ?loc - location)
    (in ?obj1 - obj ?obj - truck)
    (driving ?d - driver ?v - truck)
    (link ?x ?y - location)
    (human ?d - driver))         ; static: H's driver

  (:action load-truck
    :parameters (?obj - obj ?truck - truck ?loc - location ?driver - driver)
    :precondition (and (human ?driver) (driving ?driver ?truck) (at ?truck ?loc))
    :effect (when (at ?obj ?loc) (and (not (at ?obj ?loc)) (in ?obj ?truck))))

  (:action unload-truck
    :parameters (?obj - obj ?truck - truck ?loc - location ?driver - driver)
    :precondition (and (human ?driver) (driving ?driver ?truck) (at ?truck ?loc) (in ?obj ?truck))
    :effect (and (not (in ?obj ?truck)) (at ?obj ?loc)))

  (:action drive-truck
    :parameters (?truck - truck ?loc-from - location ?loc-to - location ?driver - driver)
    :precondition (and (human ?driver) (at ?truck ?loc-from) (driving ?driver ?truck)
                       (link ?loc-from ?loc-to))
    :effect (and (not (at ?truck ?loc-from)) (at ?truck ?loc-to))))
