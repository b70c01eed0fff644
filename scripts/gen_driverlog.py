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

With --ladder it writes instead the scaling ladder pddl/driverlog/ladder/lNN-pP.pddl
(docs/search.md, "How the cost grows"), one rung per LOCATIONS:PACKAGES pair of
--rungs, on road maps drawn from --seed (each rung from the seed and its own
size): a random tree over the locations plus half as many roads again, H's post
and R's start, and per package three candidate locations away from the post
(one of them true, H knows only the three) and a goal elsewhere; truck1 ends
at the post. |B0| = 3 ** packages, so the rungs grow by the map.

    python3 scripts/gen_driverlog.py [--ipc DIR] [--out DIR]
    python3 scripts/gen_driverlog.py --ladder [--seed 0] [--rungs 12:2,14:2,...] [--out DIR]

DIR defaults: $DRIVERLOG_IPC or /work/shared/data/driverlog-ipc2002, and pddl/driverlog
(with --ladder pddl/driverlog/ladder).
"""

from __future__ import annotations

import argparse
import os
import pathlib
import random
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
    packages, goals = [], []
    for p in spec["packages"]:
        at = p["at"] or where(init, p["name"])
        if p["candidates"] is not None and at not in p["candidates"]:
            raise SystemExit(f"{name}: {p['name']} is at {at}, outside H's candidates {p['candidates']}")
        packages.append((p["name"], at, p["candidates"]))
        target = p["goal"] or goal.get(p["name"])
        if target is None:
            raise SystemExit(f"{name}: pfile{spec['pfile']} gives {p['name']} no goal; set one in the table")
        goals.append(f"(at {p['name']} {target})")
    if H_TRUCK in goal:
        goals.append(f"(at {H_TRUCK} {goal[H_TRUCK]})")
    return render(name, f"on the map of IPC-2002 Driverlog pfile{spec['pfile']} ({prob.name}),",
                  "scripts/gen_driverlog.py", locations, sorted(args for pred, args in init if pred == "link"),
                  where(init, H_TRUCK), where(init, R_TRUCK), packages, goals, spec.get("robot_goal", ()))


def render(name: str, origin: str, generator: str, locations: list, roads: list, post: str, r_at: str,
           packages: list, goals: list, robot_goal=()) -> str:
    """The problem file: ``roads`` are (from, to) pairs, ``packages`` (name, true location, H's
    candidate locations or None if she knows it), ``goals`` PDDL atoms, ``robot_goal`` (object,
    location) pairs."""
    static = [f"(human {H_DRIVER})", f"(robot {R_DRIVER})", f"(in-view {post})"]
    static += [f"(link {a} {b})" for a, b in roads]
    common = static + [
        f"(driving {H_DRIVER} {H_TRUCK})", f"(at {H_TRUCK} {post})",
        f"(driving {R_DRIVER} {R_TRUCK})", f"(at {R_TRUCK} {r_at})",
    ]
    true_pk = [f"(at {n} {at})" for n, at, _ in packages]
    belief_pk = [f"(at {n} {at})" if c is None else "(oneof " + " ".join(f"(at {n} {x})" for x in c) + ")"
                 for n, at, c in packages]
    robot_goal = [f"(at {o} {loc})" for o, loc in robot_goal]
    objects = [
        f"{H_DRIVER} {R_DRIVER} - driver",
        f"{H_TRUCK} {R_TRUCK} - truck",
        " ".join(n for n, _, _ in packages) + " - obj",
        " ".join(locations) + " - location",
    ]
    lines = [
        f"; {name}: MA-COPP Driverlog {origin}",
        f"; written by {generator} -- edit the script, not this file.",
        f"; H ({H_DRIVER} in {H_TRUCK}) at her post {post}; R ({R_DRIVER} in {R_TRUCK}) at {r_at}.",
        "; H does not know where "
        + ", ".join(f"{n} is (one of {' '.join(c)})" for n, _, c in packages if c)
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


LADDER_RUNGS = "12:2,14:2,16:3,18:3,20:3"
CANDIDATES = 3  # H's candidate locations per package
DOMAINS = ("robot-domain.pddl", "human-domain.pddl")


def rung_text(n: int, packages: int, seed: int) -> str:
    rng = random.Random(f"driverlog-ladder:{seed}:{n}:{packages}")
    locs = [f"s{i}" for i in range(n)]
    edges = {frozenset((locs[i], locs[rng.randrange(i)])) for i in range(1, n)}  # connected
    while len(edges) < n - 1 + n // 2:
        edges.add(frozenset(rng.sample(locs, 2)))
    roads = sorted((a, b) for e in edges for a in e for b in e if a != b)
    post = rng.choice(locs)
    r_at = rng.choice([x for x in locs if x != post])
    away = [x for x in locs if x != post]
    pk, goals = [], []
    for i in range(1, packages + 1):
        candidates = sorted(rng.sample(away, CANDIDATES), key=locs.index)
        pk.append((f"package{i}", rng.choice(candidates), tuple(candidates)))
        goals.append(f"(at package{i} {rng.choice([x for x in away if x not in candidates])})")
    goals.append(f"(at {H_TRUCK} {post})")
    return render(f"l{n}-p{packages}", f"on a road map of {n} locations drawn from seed {seed},",
                  "scripts/gen_driverlog.py --ladder", locs, roads, post, r_at, pk, goals)


def parse_rungs(text: str) -> list:
    """'12:2,14:3' -> [(12, 2), (14, 3)]."""
    try:
        rungs = [tuple(int(x) for x in part.split(":")) for part in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected LOCATIONS:PACKAGES,... (for example {LADDER_RUNGS}), got {text!r}")
    for rung in rungs:
        if len(rung) != 2 or rung[0] < CANDIDATES + 2 or rung[1] < 1:
            raise argparse.ArgumentTypeError(f"{':'.join(map(str, rung))}: at least {CANDIDATES + 2} locations "
                                             "and one package")
    return rungs


def write_ladder(out: pathlib.Path, rungs: list, seed: int) -> None:
    out.mkdir(parents=True, exist_ok=True)
    for n, packages in rungs:
        (out / f"l{n}-p{packages}.pddl").write_text(rung_text(n, packages, seed))
    for name in DOMAINS:  # the series' domains, so that solve finds them next to the rungs
        if os.path.lexists(out / name):
            (out / name).unlink()
        (out / name).symlink_to(pathlib.Path("..") / name)
    print(f"wrote {len(rungs)} rungs to {out}")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--ipc", default=os.environ.get("DRIVERLOG_IPC", DEFAULT_IPC), help="IPC-2002 Driverlog folder")
    ap.add_argument("--out", help="output folder (default: pddl/driverlog, with --ladder pddl/driverlog/ladder)")
    ap.add_argument("--ladder", action="store_true", help="write the scaling ladder instead of p01-p10")
    ap.add_argument("--seed", type=int, default=0, help="with --ladder: the road maps and packages (default 0)")
    ap.add_argument("--rungs", type=parse_rungs, default=parse_rungs(LADDER_RUNGS),
                    help=f"with --ladder: LOCATIONS:PACKAGES pairs (default {LADDER_RUNGS})")
    args = ap.parse_args(argv)
    if args.ladder:
        write_ladder(pathlib.Path(args.out or REPO / "pddl" / "driverlog" / "ladder"), args.rungs, args.seed)
        return 0
    ipc = pathlib.Path(args.ipc)
    if not (ipc / "domain.pddl").is_file():
        print(f"{ipc}: no IPC Driverlog domain.pddl here (give the folder with --ipc)", file=sys.stderr)
        return 2
    out = pathlib.Path(args.out or REPO / "pddl" / "driverlog")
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
