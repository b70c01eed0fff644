#!/usr/bin/env python3
"""Write the MA-COPP Driverlog problems pddl/driverlog/pNN.pddl from the IPC-2002 maps.

Each problem keeps one IPC pfile's map (locations on roads, `link`) and its
names; the scenario on top is the table PROBLEMS below: H (driver1) drives
truck1 and stays at her post, truck1's pfile location; R (driver2) drives
truck2 from truck2's pfile location; a few packages, some of whose locations H
only knows as a oneof. Package positions and goals, and the goal for truck1,
come from the pfile unless the table overrides them (pfile1's packages start
at their goals). Footpaths and the drivers' goals are left out: H and R never
leave their trucks (docs/driverlog.md).
Deterministic: same pfiles in, same bytes out.

    python3 scripts/gen_driverlog.py [--ipc DIR] [--out DIR]

DIR defaults: $DRIVERLOG_IPC or /work/shared/data/driverlog-ipc2002, and pddl/driverlog.
"""

from __future__ import annotations

import argparse
import os
import pathlib
import sys

REPO = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))

from proassist.pddl import InputError, ast, load_domain, load_problem  # noqa: E402

DEFAULT_IPC = "/work/shared/data/driverlog-ipc2002"
H_DRIVER, H_TRUCK, R_DRIVER, R_TRUCK = "driver1", "truck1", "driver2", "truck2"


def pkg(name, candidates=None, at=None, goal=None):
    """A package: ``candidates`` are H's oneof locations (None: she knows where it
    is); ``at``/``goal`` override the pfile's initial location and goal."""
    return {"name": name, "candidates": candidates, "at": at, "goal": goal}


# robot_goal: R's side goal (:robot-goal), as (object, location) pairs.
PROBLEMS = {
    "p01": dict(pfile=1, packages=[pkg("package1", ("s1", "s2"), at="s2", goal="s0")]),
    "p02": dict(pfile=2, packages=[pkg("package1", ("s1", "s2")), pkg("package2"), pkg("package3", ("s1", "s2"))]),
    "p03": dict(pfile=3, packages=[pkg("package1", ("s0", "s2")), pkg("package2", ("s0", "s2"))]),
    "p04": dict(pfile=4, packages=[pkg("package1", ("s0", "s2")), pkg("package3", ("s0", "s1", "s2")), pkg("package4")]),
    "p05": dict(
        pfile=5,
        packages=[
            pkg("package1", ("s0", "s2")), pkg("package2"), pkg("package3", ("s0", "s2")),
            pkg("package4", ("s0", "s1", "s2")),
        ],
    ),
    "p06": dict(pfile=9, packages=[pkg("package1"), pkg("package2", ("s1", "s3", "s4")), pkg("package3", ("s0", "s3"))]),
    "p07": dict(
        pfile=10,
        packages=[pkg("package1", ("s1", "s2", "s4")), pkg("package3", ("s2", "s4")), pkg("package5", ("s2", "s4"))],
    ),
    "p08": dict(
        pfile=11,
        packages=[pkg("package2", ("s2", "s3", "s4")), pkg("package3", ("s3", "s5")), pkg("package5", ("s3", "s5"))],
        robot_goal=[("truck2", "s4")],
    ),
    "p09": dict(pfile=12, packages=[pkg("package1", ("s3", "s5", "s6")), pkg("package2", ("s4", "s8", "s9"))]),
    "p10": dict(pfile=13, packages=[pkg("package1", ("s4", "s6", "s9", "s10")), pkg("package2", ("s1", "s6", "s8"))]),
}


def ipc_facts(pfile: pathlib.Path, domain) -> tuple:
    prob = load_problem(str(pfile), domain.vocab)
    init = {(a.pred, a.args) for a in prob.init.facts}
    goal = {}
    parts = prob.goal.parts if isinstance(prob.goal, ast.And) else (prob.goal,)
    for g in parts:
        goal[g.args[0]] = g.args[1]
    return prob, init, goal


def where(init: set, obj: str) -> str:
    locs = [args[1] for pred, args in init if pred == "at" and args[0] == obj]
    if len(locs) != 1:
        raise SystemExit(f"{obj}: expected one initial location in the pfile, found {locs}")
    return locs[0]


def problem_text(name: str, spec: dict, ipc: pathlib.Path, domain) -> str:
    pfile = ipc / f"pfile{spec['pfile']}.pddl"
    prob, init, goal = ipc_facts(pfile, domain)
    on_road = {x for pred, args in init if pred == "link" for x in args}
    locations = [o for o, t in prob.objects.items() if t == "location" and o in on_road]
    post = where(init, H_TRUCK)
    r_at = where(init, R_TRUCK)
    roads = sorted(args for pred, args in init if pred == "link")
    static = [f"(human {H_DRIVER})", f"(robot {R_DRIVER})", f"(in-view {post})"]
    static += [f"(link {a} {b})" for a, b in roads]
    common = static + [
        f"(driving {H_DRIVER} {H_TRUCK})", f"(at {H_TRUCK} {post})",
        f"(driving {R_DRIVER} {R_TRUCK})", f"(at {R_TRUCK} {r_at})",
    ]
    true_pk, belief_pk, goals = [], [], []
    for p in spec["packages"]:
        at = p["at"] or where(init, p["name"])
        true_pk.append(f"(at {p['name']} {at})")
        if p["candidates"] is None:
            belief_pk.append(f"(at {p['name']} {at})")
        else:
            if at not in p["candidates"]:
                raise SystemExit(f"{name}: {p['name']} is at {at}, outside H's candidates {p['candidates']}")
            belief_pk.append("(oneof " + " ".join(f"(at {p['name']} {c})" for c in p["candidates"]) + ")")
        target = p["goal"] or goal.get(p["name"])
        if target is None:
            raise SystemExit(f"{name}: pfile{spec['pfile']} gives {p['name']} no goal; set one in the table")
        goals.append(f"(at {p['name']} {target})")
    if H_TRUCK in goal:
        goals.append(f"(at {H_TRUCK} {goal[H_TRUCK]})")
    robot_goal = [f"(at {o} {loc})" for o, loc in spec.get("robot_goal", ())]
    objects = [
        f"{H_DRIVER} {R_DRIVER} - driver",
        f"{H_TRUCK} {R_TRUCK} - truck",
        " ".join(p["name"] for p in spec["packages"]) + " - obj",
        " ".join(locations) + " - location",
    ]
    candidates = {p["name"]: p["candidates"] for p in spec["packages"] if p["candidates"]}
    lines = [
        f"; {name}: MA-COPP Driverlog on the map of IPC-2002 Driverlog pfile{spec['pfile']} ({prob.name}),",
        "; written by scripts/gen_driverlog.py -- edit the script, not this file.",
        f"; H ({H_DRIVER} in {H_TRUCK}) at her post {post}; R ({R_DRIVER} in {R_TRUCK}) at {r_at}.",
        "; H does not know where "
        + ", ".join(f"{n} is (one of {' '.join(c)})" for n, c in candidates.items())
        + ".",
        f"(define (problem driverlog-{name})",
        "  (:domain driverlog)",
        "  (:objects",
        *[f"    {o}" for o in objects],
        "  )",
        "  (:init",
        *[f"    {f}" for f in common + true_pk],
        "  )",
        "  (:human-init",
        *[f"    {f}" for f in common + belief_pk],
        "  )",
        "  (:goal (and",
        *[f"    {g}" for g in goals],
        "  ))",
        *(["  (:robot-goal (and " + " ".join(robot_goal) + "))"] if robot_goal else []),
        ")",
    ]
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--ipc", default=os.environ.get("DRIVERLOG_IPC", DEFAULT_IPC), help="IPC-2002 Driverlog folder")
    ap.add_argument("--out", default=str(REPO / "pddl" / "driverlog"), help="output folder")
    args = ap.parse_args(argv)
    ipc = pathlib.Path(args.ipc)
    if not (ipc / "domain.pddl").is_file():
        print(f"{ipc}: no IPC Driverlog domain.pddl here (give the folder with --ipc)", file=sys.stderr)
        return 2
    out = pathlib.Path(args.out)
    try:
        domain = load_domain(str(ipc / "domain.pddl"))
        texts = {name: problem_text(name, spec, ipc, domain) for name, spec in PROBLEMS.items()}
    except InputError as err:
        print(err, file=sys.stderr)
        return 2
    out.mkdir(parents=True, exist_ok=True)
    for name, text in texts.items():
        (out / f"{name}.pddl").write_text(text)
        print(f"wrote {out / name}.pddl")
    return 0


if __name__ == "__main__":
    sys.exit(main())
