; Driverlog for MA-COPP: R's side in the paper's modelling style (Kulkarni et al.,
; AAAI-21, "Domain Setup"): the same world and R actions as
; pddl/driverlog/robot-domain.pddl, but H's view of an action she cannot see is
; written as its belief version X-belief (macopp-format.md, rule 1) instead of an
; observation token. H watches from her post, the one location marked
; (in-view ?l); the *-seen actions and report-location happen in her view or her
; hearing and have only their regular definition. docs/driverlog.md, "The
; paper-style domain", says where the two styles give different beliefs.
(define (domain driverlog)
  (:requirements :typing :equality :negative-preconditions :disjunctive-preconditions
                 :existential-preconditions :universal-preconditions :conditional-effects)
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
    :effect (and (not (at ?truck ?loc-from)) (at ?truck ?loc-to)))

  (:action load-truck-seen
    :parameters (?obj - obj ?truck - truck ?loc - location ?driver - driver)
    :precondition (and (robot ?driver) (driving ?driver ?truck) (at ?truck ?loc) (at ?obj ?loc)
                       (in-view ?loc))
    :effect (and (not (at ?obj ?loc)) (in ?obj ?truck)))

  (:action load-truck-unseen
    :parameters (?obj - obj ?truck - truck ?loc - location ?driver - driver)
    :precondition (and (robot ?driver) (driving ?driver ?truck) (at ?truck ?loc) (at ?obj ?loc)
                       (not (in-view ?loc)))
    :effect (and (not (at ?obj ?loc)) (in ?obj ?truck)))

  (:action unload-truck-seen
    :parameters (?obj - obj ?truck - truck ?loc - location ?driver - driver)
    :precondition (and (robot ?driver) (driving ?driver ?truck) (at ?truck ?loc) (in ?obj ?truck)
                       (in-view ?loc))
    :effect (and (not (in ?obj ?truck)) (at ?obj ?loc)))

  (:action unload-truck-unseen
    :parameters (?obj - obj ?truck - truck ?loc - location ?driver - driver)
    :precondition (and (robot ?driver) (driving ?driver ?truck) (at ?truck ?loc) (in ?obj ?truck)
                       (not (in-view ?loc)))
    :effect (and (not (in ?obj ?truck)) (at ?obj ?loc)))

  (:action report-location
    :parameters (?obj - obj ?loc - location)
    :precondition (at ?obj ?loc)
    :effect (and))

  ;; ---- H's belief versions of the actions out of her view. They read only the
  ;; truck: H sees neither the roads nor the cargo. R's driver is named by the
  ;; static (robot ?d) (driving ?d ?truck), as in every candidate.
  ;; Drive: "R drove ?truck along some road that avoids her post". Where the truck
  ;; has one such road, it took it; where it has several, each is taken or not on
  ;; its own (docs/driverlog.md: the belief then also holds the truck staying, or
  ;; at the ends of several roads at once).
  (:action drive-truck-unseen-belief
    :parameters (?truck - truck ?loc-from - location ?loc-to - location ?driver - driver)
    :precondition (and (exists (?d - driver) (and (robot ?d) (driving ?d ?truck)))
                       (exists (?l ?l2 - location)
                         (and (at ?truck ?l) (link ?l ?l2) (not (in-view ?l)) (not (in-view ?l2))
                              (forall (?l3 - location) (or (= ?l3 ?l) (not (at ?truck ?l3)))))))
    :effect (forall (?l ?l2 - location)
              (when (and (at ?truck ?l) (link ?l ?l2) (not (in-view ?l)) (not (in-view ?l2)))
                (and (when (forall (?l3 - location) (or (= ?l3 ?l2) (not (link ?l ?l3)) (in-view ?l3)))
                       (and (not (at ?truck ?l)) (at ?truck ?l2)))
                     (when (exists (?l3 - location) (and (not (= ?l3 ?l2)) (link ?l ?l3) (not (in-view ?l3))))
                       (oneof (and) (and (not (at ?truck ?l)) (at ?truck ?l2))))))))

  ;; Load and unload: "R loaded or unloaded something where it is, out of her
  ;; view"; the two say the same. Where one package can be moved, it was; where
  ;; several can, each may or may not have been (docs/driverlog.md).
  (:action load-truck-unseen-belief
    :parameters (?obj - obj ?truck - truck ?loc - location ?driver - driver)
    :precondition (and (exists (?d - driver) (and (robot ?d) (driving ?d ?truck)))
                       (exists (?l - location ?o - obj)
                         (and (at ?truck ?l) (not (in-view ?l)) (or (at ?o ?l) (in ?o ?truck))
                              (forall (?l3 - location) (or (= ?l3 ?l) (not (at ?truck ?l3)))))))
    :effect (forall (?l - location ?o - obj)
              (when (and (at ?truck ?l) (not (in-view ?l)))
                (and (when (and (at ?o ?l) (forall (?o2 - obj) (or (= ?o2 ?o) (and (not (at ?o2 ?l)) (not (in ?o2 ?truck))))))
                       (and (not (at ?o ?l)) (in ?o ?truck)))
                     (when (and (in ?o ?truck) (forall (?o2 - obj) (or (= ?o2 ?o) (and (not (at ?o2 ?l)) (not (in ?o2 ?truck))))))
                       (and (not (in ?o ?truck)) (at ?o ?l)))
                     (when (and (at ?o ?l) (exists (?o2 - obj) (and (not (= ?o2 ?o)) (or (at ?o2 ?l) (in ?o2 ?truck)))))
                       (oneof (and) (and (not (at ?o ?l)) (in ?o ?truck))))
                     (when (and (in ?o ?truck) (exists (?o2 - obj) (and (not (= ?o2 ?o)) (or (at ?o2 ?l) (in ?o2 ?truck)))))
                       (oneof (and) (and (not (in ?o ?truck)) (at ?o ?l))))))))
  (:action unload-truck-unseen-belief
    :parameters (?obj - obj ?truck - truck ?loc - location ?driver - driver)
    :precondition (and (exists (?d - driver) (and (robot ?d) (driving ?d ?truck)))
                       (exists (?l - location ?o - obj)
                         (and (at ?truck ?l) (not (in-view ?l)) (or (at ?o ?l) (in ?o ?truck))
                              (forall (?l3 - location) (or (= ?l3 ?l) (not (at ?truck ?l3)))))))
    :effect (forall (?l - location ?o - obj)
              (when (and (at ?truck ?l) (not (in-view ?l)))
                (and (when (and (at ?o ?l) (forall (?o2 - obj) (or (= ?o2 ?o) (and (not (at ?o2 ?l)) (not (in ?o2 ?truck))))))
                       (and (not (at ?o ?l)) (in ?o ?truck)))
                     (when (and (in ?o ?truck) (forall (?o2 - obj) (or (= ?o2 ?o) (and (not (at ?o2 ?l)) (not (in ?o2 ?truck))))))
                       (and (not (in ?o ?truck)) (at ?o ?l)))
                     (when (and (at ?o ?l) (exists (?o2 - obj) (and (not (= ?o2 ?o)) (or (at ?o2 ?l) (in ?o2 ?truck)))))
                       (oneof (and) (and (not (at ?o ?l)) (in ?o ?truck))))
                     (when (and (in ?o ?truck) (exists (?o2 - obj) (and (not (= ?o2 ?o)) (or (at ?o2 ?l) (in ?o2 ?truck)))))
                       (oneof (and) (and (not (in ?o ?truck)) (at ?o ?l)))))))))
