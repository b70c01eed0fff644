"""The reference planner (optimal A* over explicit beliefs): hand-computed optima,
an independent breadth-first search over beliefs on tiny bench instances,
unsolvable problems, limits; and on the small bench instances every plan
validates (independent validator, both dialects) and is no longer than
Conformant-FF's (cff-reference.csv). The instances were picked by measuring:
docs/reference-planner.md lists the small ones it does not solve within 60 s."""

from __future__ import annotations

import time

import pytest
from conftest import BENCH, needs_shared
from helpers import bfs_length, cff_files, cff_reference, grounded, ipc_files, state_atoms

from proassist.belief.initial import InitialBelief
from proassist.ground.conformant import ground_conformant
from proassist.ground.task import holds
from proassist.pddl import parse_domain, parse_problem
from proassist.pddl.loader import ConformantModel, load_conformant
from proassist.planners import LIMIT, SOLVED, UNSOLVABLE, Limits, make_planner
from proassist.planners.reference import planner as reference
from proassist.planners.reference.belief_landmarks import landmark_bound
from proassist.planners.reference.hstar import HStar
from proassist.planners.reference.lmcut import LMCut
from proassist.planners.reference.planner import ReferencePlanner
from proassist.validate.conformant import validate_conformant


def task_of(domain: str, problem: str):
    d = parse_domain(domain)
    p = parse_problem(problem, d.vocab)
    ct = ground_conformant(ConformantModel(d, p))
    return d, p, ct.task, InitialBelief(ct.init).states()


def solve(domain, problem, limits=Limits(time_s=30)):
    d, p, task, b0 = task_of(domain, problem)
    result = ReferencePlanner(task, limits).solve(b0)
    if result.status == SOLVED:
        v = validate_conformant(d, p, list(result.plan))
        assert v.valid and v.cost == result.cost, v.message
    return result


# ------------------------------------------------------------- by hand
BOMBS = """(define (domain bombs) (:types bomb toilet)
  (:predicates (armed ?b - bomb) (clogged ?t - toilet))
  (:action dunk :parameters (?b - bomb ?t - toilet) :precondition (not (clogged ?t))
    :effect (and (when (armed ?b) (not (armed ?b))) (clogged ?t)))
  (:action flush :parameters (?t - toilet) :effect (not (clogged ?t))))"""
BOMBS_P = """(define (problem b2) (:domain bombs) (:objects b1 b2 - bomb t1 - toilet)
  (:init (unknown (armed b1)) (unknown (armed b2))) (:goal (and (not (armed b1)) (not (armed b2)))))"""

CORRIDOR = """(define (domain corridor) (:requirements :action-costs) (:types cell) (:constants c1 c2 c3 - cell)
  (:predicates (at ?c - cell)) (:functions (total-cost) - number)
  (:action left :effect (and (when (at c2) (and (not (at c2)) (at c1)))
                             (when (at c3) (and (not (at c3)) (at c2))) (increase (total-cost) LEFT)))
  (:action jump :effect (and (not (at c2)) (not (at c3)) (at c1) (increase (total-cost) 5))))"""
CORRIDOR_P = """(define (problem c) (:domain corridor)
  (:init (unknown (at c1)) (unknown (at c2)) (unknown (at c3)) (oneof (at c1) (at c2) (at c3)))
  (:goal (at c1)))"""


class TestByHand:
    def test_two_bombs_one_toilet(self):
        # both bombs need a dunk (either may be armed) and the toilet a flush in between: 3
        r = solve(BOMBS, BOMBS_P)
        assert r.status == SOLVED and r.cost == 3 and len(r.plan) == 3
        assert r.plan[1] == "(flush t1)" and {r.plan[0], r.plan[2]} == {"(dunk b1 t1)", "(dunk b2 t1)"}

    def test_two_toilets_save_the_flush(self):
        r = solve(BOMBS, BOMBS_P.replace("t1 - toilet", "t1 t2 - toilet"))
        assert r.status == SOLVED and r.cost == 2

    def test_conditional_effects_localise_the_robot(self):
        # from c3 two lefts reach c1; each left moves every world at once
        r = solve(CORRIDOR.replace("LEFT", "1"), CORRIDOR_P)
        assert r.status == SOLVED and r.plan == ("(left)", "(left)") and r.cost == 2

    def test_action_costs_choose_the_cheaper_plan(self):
        # left costs 3: two lefts cost 6, one jump 5
        r = solve(CORRIDOR.replace("LEFT", "3"), CORRIDOR_P)
        assert r.status == SOLVED and r.plan == ("(jump)",) and r.cost == 5
        # left costs 2.4: 4.8 < 5
        r = solve(CORRIDOR.replace("LEFT", "2.4"), CORRIDOR_P)
        assert r.plan == ("(left)", "(left)") and r.cost == pytest.approx(4.8)

    def test_goal_already_true(self):
        r = solve(CORRIDOR.replace("LEFT", "1"), CORRIDOR_P.replace("(unknown (at c2)) (unknown (at c3)) (oneof (at c1) (at c2) (at c3))", "(at c1)"))
        assert r.status == SOLVED and r.plan == () and r.cost == 0

    def test_unsolvable_though_every_world_is_solvable(self):
        # one action for each world, none applicable in both, nothing tells them apart
        dom = """(define (domain split) (:predicates (p) (g))
          (:action a :precondition (p) :effect (g)) (:action b :precondition (not (p)) :effect (g)))"""
        r = solve(dom, "(define (problem s) (:domain split) (:init (unknown (p))) (:goal (g)))")
        assert r.status == UNSOLVABLE and r.message == "a projection of the task has no conformant plan"
        # (the projection onto {p, g} is the whole task); the search proves it too
        _, _, task, b0 = task_of(dom, "(define (problem s) (:domain split) (:init (unknown (p))) (:goal (g)))")
        r = ReferencePlanner(task, Limits(time_s=30), heuristic="hmax").solve(b0)
        assert r.status == UNSOLVABLE and r.message == "search space exhausted"

    def test_unsolvable_from_a_dead_world(self):
        dom = """(define (domain dead) (:predicates (broken) (g))
          (:action fix :precondition (not (broken)) :effect (g)))"""
        r = solve(dom, "(define (problem s) (:domain dead) (:init (unknown (broken))) (:goal (g)))")
        assert r.status == UNSOLVABLE and r.message == "goal unreachable from some state"

    def test_limits(self):
        d, p, task, b0 = task_of(CORRIDOR.replace("LEFT", "1"), CORRIDOR_P)
        r = ReferencePlanner(task, Limits(expansions=0)).solve(b0)
        assert r.status == LIMIT and r.message == "expansion limit"
        r = ReferencePlanner(task, Limits(max_stored_beliefs=0)).solve(b0)
        assert r.status == LIMIT and r.message == "belief limit (0 stored)"

    def test_results_are_cached_by_projected_belief(self):
        d, p, task, b0 = task_of(BOMBS, BOMBS_P)
        planner = make_planner("reference", task, Limits(time_s=10))
        first = planner.solve(b0)
        assert planner.solve(set(b0)) is first and planner.cache_hits == 1 and planner.queries == 2


@needs_shared
def test_time_limit_is_kept_while_h_star_explores():
    """bomb_b10-t10: h* alone needs minutes here (its B0 states reach large spaces)."""
    _, ct, ib = grounded(*cff_files(BENCH / "bt" / "bomb_b10-t10"))
    t0 = time.perf_counter()
    r = ReferencePlanner(ct.task, Limits(time_s=0.5)).solve(ib.states())
    assert r.status == LIMIT and r.message == "time limit"
    assert time.perf_counter() - t0 < 10  # a generous bound: before the fix it ran for minutes


# ------------------------------------------- an independent optimum: BFS
BFS_INSTANCES = ["bt/bomb_b5-t5", "blocksworld/ipc08-blocks-2", "coins/coins_p-01", "comm/comm_c-01",
                 "ring/ring2_r2", "safe/safe_safe-5", "uts/uts_k-02", "uts/uts_r-02", "dispose/dispose-02-01",
                 "emptyroom/emptyroom_d4-g2", "cube/cube_d3-g2", "logistics/logistics_p-p2-2-2"]


@needs_shared
@pytest.mark.parametrize("inst", BFS_INSTANCES)
def test_optimum_equals_breadth_first_search(inst):
    model, ct, ib = grounded(*cff_files(BENCH / inst))
    r = ReferencePlanner(ct.task, Limits(time_s=30)).solve(ib.states())
    expected = bfs_length(ct.task, ib.states())
    if expected is None:
        assert r.status == UNSOLVABLE
    else:
        assert r.status == SOLVED and len(r.plan) == r.cost == expected


# --------------------------------------------------------- the bench
SOLVED_FAST = [  # each solved in about 2 s or less when measured (docs/reference-planner.md)
    "blocksworld/ipc06-blocksnormal_p01", "blocksworld/ipc06-blocksnormal_p02", "blocksworld/ipc08-blocks-3",
    "bt/bomb_b5-t1", "bt/bomb_b10-t1", "bt/bomb_b10-t5", "coins/coins_p-03", "coins/coins_p-05",
    "comm/comm_c-03", "cube/cube_d5-g3", "dispose/dispose-03-01", "emptyroom/emptyroom_d12-g6",
    "grid/grid_small_rnd_k2_s1", "logistics/logistics_p-p2-2-4", "logistics/logistics_p-p2-3-2",
    "logistics/logistics_p-p3-2-2", "logistics/logistics_p-p4-2-2", "ring/ring2_r6", "safe/safe_safe-10",
    "uts/uts_k-01", "uts/uts_l-03",
    # since the landmark bound (belief_landmarks.py): 1-3 s where 60 s did not suffice before
    "safe/safe_safe-100", "dispose/dispose-05-01", "coins/coins_p-08",
    # since the projection bounds (belief_pdb.py): under 1 s where 60 s did not suffice before
    "cube/cube_d11-g6", "emptyroom/emptyroom-d32-g16",
]


@needs_shared
@pytest.mark.parametrize("inst", SOLVED_FAST)
def test_small_bench_instance_solved_validated_and_no_longer_than_cff(inst):
    folder = BENCH / inst
    model, ct, ib = grounded(*cff_files(folder))
    assert ib.size <= 10**4
    r = ReferencePlanner(ct.task, Limits(time_s=30)).solve(ib.states())
    assert r.status == SOLVED and r.cost == len(r.plan)
    for files in (cff_files(folder), ipc_files(folder)):  # the validator reads the files itself
        m = load_conformant(*files)
        v = validate_conformant(m.domain, m.problem, list(r.plan))
        assert v.valid and v.cost == r.cost and v.states == ib.size, v.message
    status, cff_length = cff_reference()[inst]
    if status == "solved":
        assert len(r.plan) <= cff_length


@needs_shared
@pytest.mark.parametrize("inst", ["uts/uts_r-01", "uts/uts_r-02"])
def test_unsolvable_where_cff_says_so(inst):
    model, ct, ib = grounded(*cff_files(BENCH / inst))
    assert cff_reference()[inst][0] == "unsolvable"
    assert ReferencePlanner(ct.task, Limits(time_s=30)).solve(ib.states()).status == UNSOLVABLE


def _cycle(atoms) -> bool:
    """Does the on-relation (ignoring (on x x) atoms) have a cycle?"""
    on = {args[0]: args[1] for pred, args in atoms if pred == "on" and args[0] != args[1]}
    for x in on:
        seen, y = set(), x
        while y in on and y not in seen:
            seen.add(y)
            y = on[y]
        if y in seen:
            return True
    return False


def _reaches_goal(task, s) -> bool:
    seen, frontier = {s}, [s]
    while frontier:
        nxt = []
        for u in frontier:
            if holds(task.goal, u):
                return True
            for a in task.actions:
                if a.applicable(u):
                    v = a.apply(u)
                    if v not in seen:
                        seen.add(v)
                        nxt.append(v)
        frontier = nxt
    return False


@needs_shared
@pytest.mark.parametrize("dialect", ["cff", "ipc"])
def test_blocks5_is_unsolvable_because_b0_has_cyclic_towers(dialect):
    """ipc08-blocks-5 forbids 2- and 5-cycles of 'on' but not 3- and 4-cycles: 54 of the
    1674 B0 states are cyclic; no block of a cycle is ever clear, so the goal tower
    cannot be built from them, and no conformant plan exists."""
    folder = BENCH / "blocksworld" / "ipc08-blocks-5"
    model, ct, ib = grounded(*(cff_files(folder) if dialect == "cff" else ipc_files(folder)))
    task, states = ct.task, sorted(ib.states())
    cyclic = [s for s in states if _cycle(state_atoms(task, s))]
    assert len(states) == 1674 and len(cyclic) == 54
    assert not any(_reaches_goal(task, s) for s in cyclic)  # exhaustive search from each
    h = HStar(task, cap=200_000, budget=10**9)  # exact classical distance: finite from every acyclic state
    assert all(h(s) < float("inf") for s in states if s not in set(cyclic))
    assert not h.too_large and h.budget > 0  # every value was exact (no stand-in)
    r = ReferencePlanner(task, Limits(time_s=30)).solve(states)
    assert r.status == UNSOLVABLE


@needs_shared
@pytest.mark.parametrize("inst", ["emptyroom/emptyroom_d16-g8", "emptyroom/emptyroom-d32-g16",
                                  "cube/cube_d11-g6", "cube/cube-d15-g7"])
def test_room_and_cube_optima_in_closed_form(inst):
    """A position unknown in 1..d on each axis, goal k: the cheapest way is to squeeze
    every world against the nearer wall of k's (d - 1 moves) and walk to k, so
    d - 1 + min(k - 1, d - k) per axis, the axes independent."""
    model, ct, ib = grounded(*cff_files(BENCH / inst))
    task = ct.task
    [(pos, neg)] = task.goal
    goal = [task.atoms[f] for f in range(len(task.atoms)) if pos >> f & 1]  # ("x", ("p8",)), ...
    d = sum(1 for pred, _ in task.atoms if pred == "x")
    optimum = sum(d - 1 + min(int(k[1:]) - 1, d - int(k[1:])) for _, (k,) in goal)
    assert len(goal) == (2 if inst.startswith("emptyroom") else 3)
    r = ReferencePlanner(task, Limits(time_s=30)).solve(ib.states())
    assert r.status == SOLVED and r.cost == optimum


@needs_shared
def test_comm_c08_optimum_by_hand():
    """Nine packets, each noisy or not: whichever it is, a packet needs obtain, certify,
    request-copy, obtain, certify at its own stage (5 actions), and the stages must
    advance 8 times to reach the last packet's: 53 is a lower bound, and Conformant-FF's
    plan has 53 steps (cff-reference.csv)."""
    inst = "comm/comm_c-08"
    model, ct, ib = grounded(*cff_files(BENCH / inst))
    assert cff_reference()[inst] == ("solved", 53)
    r = ReferencePlanner(ct.task, Limits(time_s=60)).solve(ib.states())
    assert r.status == SOLVED and r.cost == 53
    v = validate_conformant(model.domain, model.problem, list(r.plan))
    assert v.valid and v.states == 512


@needs_shared
@pytest.mark.parametrize("inst", ["uts/uts_l-05", "dispose/dispose-04-01"])
def test_lmcut_tie_rule_is_the_one_with_the_larger_landmark_bound_at_the_start(inst):
    """uts_l's landmark bound at B0 is larger when LM-cut keeps its choices on ties,
    dispose's when it takes the highest-numbered precondition; the planner keeps
    whichever is larger, computed here by separate LM-cut instances."""
    _, ct, ib = grounded(*cff_files(BENCH / inst))
    p = ReferencePlanner(ct.task, Limits(expansions=0))
    b0 = p.project(ib.states())
    kept, highest = (landmark_bound(LMCut(ct.task, keep_ties=k), b0) for k in (True, False))
    assert kept != highest
    p.solve(b0)
    assert p.lmcut.keep_ties == (kept > highest) and p.h.lmcut is p.lmcut


@needs_shared
def test_lmcut_tie_rule_on_a_tie_at_the_start_is_decided_by_its_first_successors(monkeypatch):
    """logistics_p-p3-2-2's landmark bound at B0 is the same under both tie rules. Summed
    over B0's successors, keeping the choices gives more (separate LM-cut instances,
    here), but the first two successors tie as well: with room for their states only
    (TIE_STATES), the rule stays LM-cut's default."""
    _, ct, ib = grounded(*cff_files(BENCH / "logistics/logistics_p-p3-2-2"))
    probe = ReferencePlanner(ct.task)
    b0 = probe.project(ib.states())
    space = probe.space
    space.begin()
    after = [space.belief(k) for _, k in space.successors(space.key(b0))]
    rules = [LMCut(ct.task, keep_ties=k) for k in (True, False)]
    assert len({landmark_bound(lm, b0) for lm in rules}) == 1
    kept, highest = ([landmark_bound(lm, b) for b in after] for lm in rules)
    assert sum(kept) > sum(highest) and kept[:2] == highest[:2]
    for room, rule in ((sum(map(len, after)), True), (len(after[0]) + len(after[1]), False)):
        monkeypatch.setattr(reference, "TIE_STATES", room)
        p = ReferencePlanner(ct.task, Limits(expansions=0))
        p.solve(b0)
        assert p.lmcut.keep_ties is rule
