"""The tables of ``proassist report``: Markdown for people, CSV for scripts."""

from __future__ import annotations

import csv

from ..experiments.aggregate import METRICS, STATUSES

DIGITS = {"decrease_pct": 1, "iterations": 0}  # decimals shown in Markdown (the CSV keeps all)
SIZE_KEYS = ("b0", "b0_projected", "robot_actions", "human_actions", "fluents")
SETTING_NAMES = (  # settings key -> how the paper and `solve --help` name it
    ("budget", "L"), ("iterations", "m"), ("reward", "β"), ("failure_cost", "φ"), ("epsilon", "ε"),
    ("exploration", "C"), ("best_children", "n"), ("ranking", "ranking"), ("polish", "polish"),
    ("guided", "guided expansion"),
    ("count_observable_only", "k counts observable steps only"), ("time_limit", "R's search time limit (s)"),
)


def number(x, digits: int = 2) -> str:
    if x is None:
        return "-"
    r = round(float(x), digits)
    return f"{r:g}" if abs(r) < 1e6 else f"{r:.0f}"


def spread_text(s, digits: int = 2) -> str:
    """'4' when the seeds agree, else 'mean (min–max)'; '-' without finished runs."""
    if s is None:
        return "-"
    low, high = number(s.low, digits), number(s.high, digits)
    return number(s.mean, digits) if low == high else f"{number(s.mean, digits)} ({low}–{high})"


FORMULA_STARTS = ("=", "+", "-", "@", "\t", "\r")  # a spreadsheet runs a cell starting so as a formula


def csv_cell(value):
    """A text cell a spreadsheet shows as text: one that would start a formula gets a
    leading quote (OWASP's advice for CSV injection); numbers are left as they are."""
    if isinstance(value, str) and value.startswith(FORMULA_STARTS):
        return "'" + value
    return value


def md_cell(value) -> str:
    """Text inside one Markdown table cell or heading: line breaks would end the row and
    a bar would split the cell, so they are written as a space and an escaped bar."""
    return " ".join(str(value).splitlines()).replace("|", "\\|")


def write_csv(cells: list, path: str) -> None:
    header = ["domain", "problem", "alpha", "seeds", *STATUSES, *SIZE_KEYS]
    for key, _ in METRICS:
        header += [f"{key}_mean", f"{key}_min", f"{key}_max", f"{key}_std"]
    with open(path, "w", newline="") as fh:
        out = csv.writer(fh)
        out.writerow(header)
        for c in cells:
            row = [c.domain, c.problem, f"{c.alpha:g}", len(c.seeds), *(c.counts.get(s, 0) for s in STATUSES),
                   *((c.size or {}).get(k, "") for k in SIZE_KEYS)]
            for key, _ in METRICS:
                s = c.metrics[key]
                row += ["", "", "", ""] if s is None else [s.mean, s.low, s.high, s.std]
            out.writerow([csv_cell(v) for v in row])


def markdown(cells: list, prov, report_command: str, written: str, figures: list) -> str:
    """The report page. ``written``: when and where the report was made; ``figures``:
    (file stem, title) of the plots next to it."""
    out = ["# Batch results", ""]
    out += _how_obtained(prov, report_command, written)
    by_domain = {}
    for c in cells:
        by_domain.setdefault(c.domain, []).append(c)
    titles = [title for _, title in METRICS]
    for domain, group in by_domain.items():
        out += ["", f"## {md_cell(domain)}", "",
                "| problem | α | found/none/timeout/error | " + " | ".join(titles) + " |",
                "|---|---|---|" + "---|" * len(titles)]
        for c in group:
            counts = "/".join(str(c.counts.get(s, 0)) for s in STATUSES)
            values = [spread_text(c.metrics[key], DIGITS.get(key, 2)) for key, _ in METRICS]
            out.append(f"| {md_cell(c.problem)} | {c.alpha:g} | {counts} | " + " | ".join(values) + " |")
    failures = [ln for c in cells for ln in c.failures]
    if failures:
        out += ["", "## Runs that did not finish", "", "| problem | α | seed | status | reason |", "|---|---|---|---|---|"]
        out += [f"| {md_cell(ln['problem'])} | {float(ln['alpha']):g} | {ln['seed']} | {md_cell(ln['status'])} | "
                f"{md_cell(ln.get('reason', ''))} |" for ln in failures]
    if figures:
        out += ["", "## Figures", ""]
        out += [f"![{title}]({stem}.svg)  \n{title} ([PNG]({stem}.png), [SVG]({stem}.svg))\n"
                for stem, title in figures]
    return "\n".join(out) + "\n"


def _how_obtained(prov, report_command: str, written: str) -> list:
    out = [f"{prov.runs} runs. Each cell is over the seeds of that problem and α whose run finished "
           "(found or none): the mean, and (min–max) when the seeds disagree. A run without an assistive "
           "plan counts as R doing nothing (k = 0, H's cost = her cost alone); J is over the runs that found "
           "a plan. Time is a whole run (parse to validation) in one process; the CSV next to this page "
           "also has the standard deviations and the problem sizes.", ""]
    if prov.commands:
        out.append("Obtained with " + ", then ".join(f"`{md_cell(c)}`" for c in prov.commands) + ".")
    if prov.first:
        when = prov.first if prov.first == prov.last else f"between {prov.first} and {prov.last}"
        out.append(f"Runs finished {when} on {'; '.join(prov.machines) or 'an unrecorded machine'}"
                   f" (proassist {', '.join(prov.versions) or '?'}).")
    out.append(f"This page: `{md_cell(report_command)}`, {written}.")
    for settings in prov.settings:
        out += ["", "Settings shared by the runs: " + settings_text(settings) + "."]
    return out


def caption(prov) -> str:
    """One paragraph under each figure: how its numbers were obtained."""
    parts = [f"{prov.runs} runs of " + (", then ".join(prov.commands) or "proassist batch")]
    if prov.first:
        parts.append(f"finished {prov.first[:16]} to {prov.last[:16]} on {'; '.join(prov.machines)}")
    parts.append(f"proassist {', '.join(prov.versions) or '?'}")
    parts += [settings_text(s) for s in prov.settings]
    return "; ".join(parts) + ". Points: mean over seeds; bars: min–max."


def settings_text(settings: dict | None) -> str:
    if not settings:
        return "not recorded"
    search = settings.get("search", {})
    parts = [f"{label} = {_value(search.get(key))}" for key, label in SETTING_NAMES if key in search]
    parts.append("search: " + ("exact (branch-and-bound)" if settings.get("exact") else "MCTS + secondary search"))
    parts.append(f"H's planner: {settings.get('planner')} ({_value(settings.get('query_time_limit'))} s per query)")
    parts.append(f"|B| cap {settings.get('max_belief')}")
    return ", ".join(parts)


def _value(v) -> str:
    if v is None:
        return "none"
    if isinstance(v, bool):
        return "yes" if v else "no"
    return f"{v:g}" if isinstance(v, float) else str(v)
