; Copied from pddl/driverlog/p01.pddl by scripts/gen_paper_problems.py -- edit that file, not this one.
; p01: MA-COPP Driverlog on the map of IPC-2002 Driverlog pfile1 (dlog-2-2-2),
; written by scripts/gen_driverlog.py -- edit the script, not this file.
; H (driver1 in truck1) at her post s0; R (driver2 in truck2) at s0.
; H does not know where package1 is (one of s1 s2).
(define (problem driverlog-p01)
  (:domain driverlog)
  (:objects
    driver1 driver2 - driver
    truck1 truck2 - truck
    package1 - obj
    s0 s1 s2 - location
  )
  (:init
    (human driver1)
    (robot driver2)
    (in-view s0)
    (link s0 s1)
    (link s0 s2)
    (link s1 s0)
    (link s1 s2)
    (link s2 s0)
    (link s2 s1)
    (driving driver1 truck1)
    (at truck1 s0)
    (driving driver2 truck2)
    (at truck2 s0)
    (at package1 s2)
  )
  (:human-init
    (human driver1)
    (robot driver2)
    (in-view s0)
    (link s0 s1)
    (link s0 s2)
    (link s1 s0)
    (link s1 s2)
    (link s2 s0)
    (link s2 s1)
    (driving driver1 truck1)
    (at truck1 s0)
    (driving driver2 truck2)
    (at truck2 s0)
    (oneof (at package1 s1) (at package1 s2))
  )
  (:goal (and
    (at package1 s0)
    (at truck1 s1)
  ))
)
