"""One MA-COPP run end to end: parse, ground, B0, H's unassisted optimum, R's
search (MCTS + secondary search, or the exact search), the joint plan's replay
and its independent validation — as the record ``proassist solve --json`` prints."""

from __future__ import annotations

import math
import os
import time
from collections import Counter

from ..belief.initial import InitialBelief
from ..belief.update import replay
from ..files import OutputError, make_folder, write_text
from ..ground.macopp import ground_macopp
from ..pddl.loader import ConformantModel
from ..planners import LIMIT, SOLVED, UNSOLVABLE, make_planner
from ..planners.cff.dialect import QueryWriter
from ..planners.registry import check_supported
from ..search.certificate import certificate
from ..search.compiled import CompiledTreeSearch
from ..search.compiled import wanted as compiled_search
from ..search.completion import better
from ..search.evaluation import NodeEvaluator
from ..search.exact import ExactSearch
from ..search.expansion import Expander
from ..search.mcts import UtilityTreeSearch
from ..search.params import SearchParams
from ..search.polish import polish
from ..search.tree import Node
from ..validate.joint import JointValidator
from . import sources
from .belief_record import belief_shares, step_entries
from .config import SolveConfig
from .conformant import InvalidPlanError
from .deadline import RunClock, RunTimeLimit, run_clock, unchecked


class PlannerLimit(RuntimeError):
    """H's unassisted problem could not be solved within the planner's limits, or the
    planner failed on it (``status``: the planner's answer, e.g. limit, exceeds-planner
    or failed)."""

    def __init__(self, message: str, status: str = LIMIT):
        self.status = status
        super().__init__(message)


def human_model(model) -> ConformantModel:
    """H's planning problem at any node, lifted: her domain; objects and goal from the problem."""
    return ConformantModel(model.human, model.problem)


def finite_or_none(x):
    return None if x is None or math.isinf(x) else x


class ProblemDumper:
    """--dump-problems: the conformant PDDL emitted for each evaluated belief, as the
    cff backend writes it; domain.pddl is rewritten whenever a node needs world atoms
    it does not declare yet, so every node file runs with the domain beside it."""

    def __init__(self, folder: str, model, inst):
        make_folder(folder)
        self.folder, self.count = folder, 0
        self.writer = QueryWriter(human_model(model), inst.task)
        self.declared = None  # world predicates domain.pddl declares

    def __call__(self, belief) -> None:
        self.count += 1
        enc = self.writer.belief(belief)
        if self.declared is None or not self.declared.issuperset(enc.world_predicates):
            self.declared = (self.declared or set()) | set(enc.world_predicates)
            _write_atomically(os.path.join(self.folder, "domain.pddl"), self.writer.domain(sorted(self.declared)))
        write_text(os.path.join(self.folder, f"node-{self.count:05d}.pddl"),
                   self.writer.problem(enc, name=f"node-{self.count}"))


def _write_atomically(path: str, text: str) -> None:
    write_text(path + ".tmp", text)
    try:
        os.replace(path + ".tmp", path)
    except OSError as exc:
        raise OutputError(path, exc) from None


class SolveSession:
    """An instance loaded and ground once, H's unassisted optimum known, and a
    planner open: searches can then run (and be re-examined) against it."""

    def __init__(self, problem: str, robot_domain: str | None = None, human_domain: str | None = None,
                 config: SolveConfig = SolveConfig(), dump_dir: str | None = None, clock: RunClock | None = None):
        self.t0 = time.perf_counter()
        self.config = config
        self.clock = clock or RunClock(None)
        self.planner_name = config.planner.planner
        self.clock.phase = "parsing"
        self.model, self.problem = sources.macopp(problem, robot_domain, human_domain, config.strict)
        self.clock.phase = "grounding"
        self.inst = ground_macopp(self.model)
        check_supported(self.planner_name, self.inst.task, config.planner.mode)  # before B0 is listed
        self.clock.phase = "the listing of H's initial belief"
        self.b0 = InitialBelief(self.inst.human_init, config.max_belief).states()
        self.warnings = list(self.model.warnings)  # the front end's, then the run's own
        if self.inst.init_state not in self.b0:
            file, line, col = (self.model.problem.human_init or self.model.problem.init).loc
            self.warnings.append(f"{file}:{line}:{col}: the true initial state is not in H's initial belief "
                                 "(H holds a wrong belief)")
        self.planner = make_planner(self.planner_name, self.inst.task, config.limits, model=human_model(self.model),
                                    **config.planner.options())
        try:
            self.clock.phase = "H's unassisted problem"
            self.alone = self.planner.solve(self.b0)
        except BaseException:  # a time limit or a signal: the workers must not outlive the run
            self.planner.close()
            raise
        if self.alone.status not in (SOLVED, UNSOLVABLE):
            self.planner.close()
            raise PlannerLimit(f"H's unassisted problem: {self.alone.status} ({self.alone.message})",
                               self.alone.status)
        self.unassisted = self.alone.cost if self.alone.solved else math.inf
        dumper = ProblemDumper(dump_dir, self.model, self.inst) if dump_dir else None
        self.evaluator = NodeEvaluator(self.inst, self.planner, self.unassisted, on_query=dumper)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.planner.close()

    def root(self) -> Node:
        return Node(self.inst.init_state, self.b0, 0, 0)

    def expander(self, params: SearchParams) -> Expander:
        return Expander(self.inst, params.budget, params.count_observable_only)

    def mcts(self, params: SearchParams, progress=None, compiled: bool | None = None):
        """Algorithm 1, compiled where built (search/compiled.py); the tree is the search's."""
        search_class = CompiledTreeSearch if compiled_search(compiled, self.inst) else UtilityTreeSearch
        search = search_class(self.expander(params), self.evaluator, params, progress=progress)
        search.run(self.root())
        return search

    def answer(self, search, params: SearchParams) -> Node | None:
        """The secondary search's node on ``search``'s tree and the best valid completion,
        each polished if asked; the better of the two (search/completion.py)."""
        ends = [search.best(params), search.completed()]
        if params.polish:
            ends = [e if e is None else polish(e, search.root, search.expander, self.evaluator, params) for e in ends]
        return better(*ends, params)

    def size(self) -> dict:
        """What a run's time grows with (batch reports plot it)."""
        inst = self.inst
        return {"b0": len(self.b0), "b0_projected": len(self.planner.project(self.b0)),
                "robot_actions": len(inst.robot), "human_actions": len(inst.task.actions),
                "fluents": len(inst.task.fluents)}

    def record(self, best: Node | None, params: SearchParams, search, exact: bool) -> dict:
        """The solve --json record for ``best`` (validated independently)."""
        h = self.planner
        stats = {
            "nodes": search.expander.generated,
            "evaluations": self.evaluator.evaluations,
            "planner_queries": h.queries,
            "planner_cache_hits": h.cache_hits,
            "planner_limits": self.evaluator.planner_limits,
            "planner_invalid_plans": h.invalid_plans,
        }
        rec = {
            "status": "none", "reason": None, "robot_plan": [], "human_plan": list(self.alone.plan),
            "unassisted_cost": finite_or_none(self.unassisted), "human_cost": finite_or_none(self.unassisted),
            "decrease_pct": 0.0, "k": 0, "joint_length": len(self.alone.plan), "objective": None,
            "alpha": params.alpha, "iterations": search.nodes if exact else search.iterations,
            "time_s": None, "steps": [], "valid": False, "budget": params.budget,
            "planner": self.planner_name, "search": "exact" if exact else "mcts", "seed": params.seed,
            "stats": stats, "warnings": list(self.warnings),
            "domain": self.model.domain_name, "size": self.size(),
            "problem": self.problem, "problem_name": self.model.problem.name,
            "unassisted_plan": list(self.alone.plan), "problems": [],
            "belief_shares": belief_shares(self.inst, self.b0, []),
        }
        if exact:
            caps = self.planner.capabilities
            rec["certified"], rec["certificate"] = certificate(search.complete, search.stop_reason, self.planner_name,
                                                               caps.optimal, self.evaluator.planner_limits)
            rec["exhaustive"] = search.complete
        if best is None:
            rec["reason"] = _no_plan_reason(self.inst, self.unassisted, params, exact, search, self.evaluator)
        else:
            self.clock.phase = "the joint plan's validation"
            _fill_joint_plan(rec, self.model, self.inst, self.b0, best, self.unassisted, params,
                             self.config.max_belief)
        rec["time_s"] = round(time.perf_counter() - self.t0, 6)
        return rec


def run_solve(problem: str, robot_domain: str | None = None, human_domain: str | None = None,
              config: SolveConfig = SolveConfig(), dump_dir: str | None = None, progress=None) -> dict:
    """``config.run_time_limit`` covers everything (deadline.py): reached before the
    answer, RunTimeLimit; during its validation, the plan is recorded unchecked."""
    params, exact = config.search, config.exact
    with run_clock(config.run_time_limit) as clock, \
            SolveSession(problem, robot_domain, human_domain, config, dump_dir, clock) as s:
        clock.phase = "R's search"
        if exact:
            search = ExactSearch(s.expander(params), s.evaluator, params, progress=progress)
            best = search.run(s.root())
        else:
            search = s.mcts(params, progress)
            best = s.answer(search, params)
        return s.record(best, params, search, exact)


def _fill_joint_plan(record, model, inst, b0, best: Node, unassisted, params, max_belief: int) -> None:
    """The found plan into ``record``, validated independently; when a limit cuts the
    validation short, with the search's own figures and ``"valid": null``."""
    robot_plan = [inst.robot[i].name for i in best.path()]
    ev = best.evaluation
    record.update({"status": "found", "robot_plan": robot_plan, "human_plan": list(ev.human_plan), "k": best.k,
                   "joint_length": len(robot_plan) + len(ev.human_plan), "valid": None})
    _costs(record, ev.human_cost, best.k, unassisted, params)
    try:
        verdict = JointValidator(model, max_belief).validate(robot_plan, list(ev.human_plan), unassisted,
                                                             params.budget, best.k)
        replayed = replay(inst, b0, robot_plan)
        steps, shares = step_entries(inst, b0, replayed), belief_shares(inst, b0, replayed)
    except (RunTimeLimit, MemoryError) as exc:
        record["validation"] = unchecked(exc)
        return
    if not verdict.valid:
        raise InvalidPlanError("the search returned an invalid joint plan: " + "; ".join(verdict.problems))
    record.update({"steps": steps, "belief_shares": shares, "valid": True})
    _costs(record, verdict.human_cost, best.k, unassisted, params)


def _costs(record, human_cost: float, k: int, unassisted: float, params) -> None:
    record.update({
        "human_cost": human_cost, "objective": params.objective(k, human_cost),
        "decrease_pct": (100.0 if math.isinf(unassisted)
                         else round(100.0 * (unassisted - human_cost) / unassisted, 4)),
    })


def _no_plan_reason(inst, unassisted, params, exact, search, evaluator) -> str:
    if unassisted == 0:
        return "H needs no help: her unassisted cost is 0"
    if params.budget <= 1:
        return f"budget L = {params.budget} too small: k < L allows no robot action"
    if not any(ra.action.applicable(inst.init_state) for ra in inst.robot):
        return "R has no action applicable in the initial state"
    if exact:
        if search.complete:
            return f"no robot plan with k < L = {params.budget} makes H's plan cheaper and valid (exhaustive search)"
        return f"no assistive plan found before the {search.stop_reason} (search incomplete)"
    reasons = Counter(search.failure_reasons())
    common = "; ".join(f"{r} ({n})" for r, n in reasons.most_common(3))
    return (f"no assistive node found in {search.iterations} iterations"
            + (f"; evaluated nodes failed because: {common}" if common else ""))
