"""Human-readable text of a run's record (the CLI's text mode): functions of the
record alone, returning the text; the CLI prints it."""

from __future__ import annotations

from ..runs.deadline import cut_short


def _num(x) -> str:
    if x is None:
        return "-"
    return f"{x:g}" if isinstance(x, float) else str(x)


PAPER_COLUMNS = ("H's cost alone", "H's cost", "decrease", "R's k", "joint length", "iterations", "time")


def paper_row(rec: dict) -> tuple:
    return (
        _num(rec["unassisted_cost"]), _num(rec["human_cost"]),
        f"{rec['decrease_pct']:.1f}%" if rec["decrease_pct"] is not None else "-",
        str(rec["k"]), str(rec["joint_length"]), str(rec["iterations"]), f"{rec['time_s']:.2f} s",
    )


def table_text(header: tuple, rows: list) -> str:
    widths = [max(len(h), *(len(r[i]) for r in rows)) for i, h in enumerate(header)]
    lines = ["  ".join(h.rjust(w) for h, w in zip(header, widths))]
    lines += ["  ".join(c.rjust(w) for c, w in zip(r, widths)) for r in rows]
    return "\n".join(lines)


def solve_text(rec: dict) -> str:
    out = []
    if rec["status"] == "found":
        out.append(f"R's part ({len(rec['robot_plan'])} actions, k = {rec['k']}):")
        for i, st in enumerate(rec["steps"], 1):
            out.append(f"  {i:2d}. {st['action']}")
            out.append(f"      H observes {st['observation']}; |B| = {st['belief_size']}")
            if st["learned"]:
                out.append("      H now knows " + " ".join(st["learned"]))
        out.append(f"H's plan (cost {_num(rec['human_cost'])}):")
        out += [f"  {i:2d}. {a}" for i, a in enumerate(rec["human_plan"], 1)]
    else:
        out.append(f"no assistive plan: {rec['reason']}")
        out.append(f"H's plan alone (cost {_num(rec['unassisted_cost'])}): " + " ".join(rec["human_plan"]))
    out += ["", table_text(PAPER_COLUMNS, [paper_row(rec)]), ""]
    line = f"search: {rec['search']}, planner: {rec['planner']}, α = {rec['alpha']:g}, L = {rec['budget']}, seed {rec['seed']}"
    if rec["objective"] is not None:
        line += f"; objective J = {rec['objective']:g}; " + (
            "joint plan validated" if rec["valid"] else f"joint plan {rec.get('validation') or 'not validated'}")
    out.append(line)
    if "certificate" in rec:
        out.append(rec["certificate"])
    s = rec["stats"]
    out.append(f"nodes {s['nodes']}, evaluations {s['evaluations']}, planner queries {s['planner_queries']} "
               f"(cache hits {s['planner_cache_hits']}, limits {s['planner_limits']}"
               + (f", invalid plans rejected {s['planner_invalid_plans']}" if s.get("planner_invalid_plans") else "")
               + ")")
    return "\n".join(out)


def conformant_text(rec: dict) -> str:
    out = []
    if rec["status"] == "solved":
        n = len(rec["plan"])
        checked = (rec["validation"] if cut_short(rec) else
                   "checked by the planner only: " + rec["message"] if not rec.get("valid") else
                   "validated, " + rec["validation"] if rec.get("validation") else "validated on every state")
        out.append(f"plan: {n} step{'s' if n != 1 else ''}, cost {rec['cost']:g} ({checked})")
        out += [f"  {i:3d}. {a}" for i, a in enumerate(rec["plan"], 1)]
    elif rec["status"] == "limit":
        out.append(f"no answer: {rec['message'] or 'limit reached'}")
    else:
        out.append(f"{rec['status']}: {rec['message']}")
    extra = ", ".join(f"{k} {v}" for k, v in rec["stats"].items() if k != "belief_size")
    out.append(f"belief: {rec['belief_size']} states; planner: {rec['planner']}; "
               f"time: {rec['time_s']:.3f} s" + (f"; {extra}" if extra else ""))
    return "\n".join(out)


def evaluate_text(rec: dict) -> str:
    out = [f"H's cost alone: {rec['unassisted_cost']}"]
    for i, st in enumerate(rec["steps"], 1):
        cost = st["human_cost"] if st["human_cost"] is not None else st["human_status"]
        out.append(f"  {i:2d}. {st['action']}: H observes {st['observation']}; |B| = {st['belief_size']}; "
                   f"H's best cost now {cost}")
        if st["learned"]:
            out.append("      H now knows " + " ".join(st["learned"]))
    out.append(f"H's plan (cost {rec['human_cost']}): " + " ".join(rec["human_plan"]))
    if cut_short(rec):
        out.append(f"joint plan {rec['validation']}")
    else:
        out.append("joint plan valid" if rec["valid"] else "joint plan invalid: " + "; ".join(rec["problems"]))
    return "\n".join(out)


def validate_text(rec: dict) -> str:
    cost = _num(rec["human_cost"])
    figures = (f"k = {rec['k']}, L = {rec['budget']}; H's plan cost {cost}, unassisted {_num(rec['unassisted_cost'])} "
               f"(planned anew, {rec['unassisted_by']})"
               + ("" if rec["objective"] is None else f"; J = {rec['objective']:g} at α = {rec['alpha']:g}"))
    if rec["valid"]:
        return f"valid: R {len(rec['robot_plan'])} actions (|B| after each: {rec['belief_sizes']}); {figures}"
    return "\n".join(["invalid:"] + [f"  {p}" for p in rec["problems"]] + [f"  ({figures})"])
