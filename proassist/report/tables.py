"""Human-readable output of runs (the CLI's text mode)."""

from __future__ import annotations

import click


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


def print_table(header: tuple, rows: list) -> None:
    widths = [max(len(h), *(len(r[i]) for r in rows)) for i, h in enumerate(header)]
    click.echo("  ".join(h.rjust(w) for h, w in zip(header, widths)))
    for r in rows:
        click.echo("  ".join(c.rjust(w) for c, w in zip(r, widths)))


def print_solve(rec: dict) -> None:
    if rec["status"] == "found":
        click.echo(f"R's part ({len(rec['robot_plan'])} actions, k = {rec['k']}):")
        for i, st in enumerate(rec["steps"], 1):
            click.echo(f"  {i:2d}. {st['action']}")
            click.echo(f"      H observes {st['observation']}; |B| = {st['belief_size']}")
            if st["learned"]:
                click.echo("      H now knows " + " ".join(st["learned"]))
        click.echo(f"H's plan (cost {_num(rec['human_cost'])}):")
        for i, a in enumerate(rec["human_plan"], 1):
            click.echo(f"  {i:2d}. {a}")
    else:
        click.echo(f"no assistive plan: {rec['reason']}")
        click.echo(f"H's plan alone (cost {_num(rec['unassisted_cost'])}): " + " ".join(rec["human_plan"]))
    click.echo("")
    print_table(PAPER_COLUMNS, [paper_row(rec)])
    click.echo("")
    line = f"search: {rec['search']}, planner: {rec['planner']}, α = {rec['alpha']:g}, L = {rec['budget']}, seed {rec['seed']}"
    if rec["objective"] is not None:
        line += f"; objective J = {rec['objective']:g}; joint plan validated"
    if rec.get("certified"):
        line += " (certified optimal)"
    click.echo(line)
    s = rec["stats"]
    click.echo(f"nodes {s['nodes']}, evaluations {s['evaluations']}, planner queries {s['planner_queries']} "
               f"(cache hits {s['planner_cache_hits']}, limits {s['planner_limits']}"
               + (f", invalid plans rejected {s['planner_invalid_plans']}" if s.get("planner_invalid_plans") else "")
               + ")")
