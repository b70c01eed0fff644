"""The report's figures, as PNG and SVG. Built on matplotlib's object API
(``Figure`` without pyplot), so no display or GUI backend is ever involved, and
saved without timestamps so the same results give the same files."""

from __future__ import annotations

import os
import textwrap
from collections import defaultdict

from ..experiments.aggregate import FINISHED

FIGURES = (
    ("h_cost_vs_alpha", "H's cost in the joint plan vs α"),
    ("r_length_vs_alpha", "R's length k vs α"),
    ("time_vs_size", "Time per run vs problem size"),
)


def write_plots(cells: list, folder: str, caption: str) -> list:
    """Write every figure as ``<stem>.png`` and ``<stem>.svg``; returns (stem, title) pairs.
    ``caption`` (how the results were obtained) is printed under each figure."""
    import matplotlib

    matplotlib.rcParams["svg.hashsalt"] = "proassist"  # stable element ids in the SVG
    matplotlib.rcParams["svg.fonttype"] = "none"  # text stays text (smaller, searchable)
    makers = {"h_cost_vs_alpha": lambda: _vs_alpha(cells, "human_cost", "H's cost C_H(π) in the joint plan"),
              "r_length_vs_alpha": lambda: _vs_alpha(cells, "k", "R's part: k actions"),
              "time_vs_size": lambda: _time_vs_size(cells)}
    for stem, title in FIGURES:
        fig = makers[stem]()
        fig.suptitle(title)
        fig.text(0.01, 0.0, textwrap.fill(caption, int(fig.get_figwidth() * 22)), fontsize=6, va="top", ha="left",
                 color="0.3")
        for ext, metadata in (("png", {"Software": None}), ("svg", {"Date": None})):
            fig.savefig(os.path.join(folder, f"{stem}.{ext}"), dpi=120, bbox_inches="tight", metadata=metadata)
    return list(FIGURES)


def _by_domain(cells: list) -> dict:
    groups = defaultdict(list)
    for c in cells:
        groups[c.domain].append(c)
    return groups


def _figure(panels: int):
    from matplotlib.figure import Figure

    fig = Figure(figsize=(5.5 * panels, 4.6), layout="constrained")
    return fig, [fig.add_subplot(1, panels, i + 1) for i in range(panels)]


def _vs_alpha(cells: list, key: str, ylabel: str):
    """One panel per domain, one line per problem: the mean over seeds, bars min–max."""
    domains = _by_domain([c for c in cells if c.metrics[key] is not None])  # no panel for runs that all failed
    fig, axes = _figure(len(domains) or 1)
    markers = "osD^v<>phX*"
    for ax, (domain, group) in zip(axes, domains.items()):
        problems = defaultdict(list)
        for c in group:
            problems[c.problem].append(c)
        colors = _colors(len(problems))
        for i, (problem, series) in enumerate(problems.items()):
            pts = [(c.alpha, c.metrics[key]) for c in series if c.metrics[key] is not None]
            if not pts:
                continue
            xs, ss = [a for a, _ in pts], [s for _, s in pts]
            ax.errorbar(xs, [s.mean for s in ss], yerr=[[s.mean - s.low for s in ss], [s.high - s.mean for s in ss]],
                        marker=markers[i % len(markers)], markersize=4, linewidth=1, capsize=2, color=colors[i],
                        label=os.path.splitext(os.path.basename(problem))[0])
        ax.set_title(domain)
        ax.set_xlabel("α (weight of k in J = α·k + (1−α)·C_H)")
        ax.set_ylabel(ylabel)
        ax.set_xticks(sorted({c.alpha for c in group}))
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=5, frameon=False)
    return fig


def _time_vs_size(cells: list):
    """Per problem, the mean time of its finished runs (all α and seeds), bars min–max;
    runs killed at the time limit as crosses at the time they were killed."""
    from ..experiments.aggregate import spread

    fig, axes = _figure(2)
    sizes = (("robot_actions", "ground R actions (R's branching)"), ("b0_projected", "|B0| on H's fluents"))
    colors = _colors(len(_by_domain(cells)))
    for color, (domain, group) in zip(colors, _by_domain(cells).items()):
        per_problem = defaultdict(list)
        for c in group:
            per_problem[c.problem].extend(c.lines)
        for ax, (size_key, label) in zip(axes, sizes):
            xs, ss, killed = [], [], []
            for problem, lines in per_problem.items():
                size = next((ln["size"].get(size_key) for ln in lines if ln.get("size")), None)
                s = spread(ln.get("time_s") for ln in lines if ln["status"] in FINISHED)
                if size is None:
                    continue
                if s is not None:
                    xs.append(size)
                    ss.append(s)
                killed += [(size, ln["run"]["wall_s"]) for ln in lines
                           if ln["status"] == "timeout" and (ln.get("run") or {}).get("wall_s")]
            if xs:
                ax.errorbar(xs, [s.mean for s in ss], yerr=[[s.mean - s.low for s in ss], [s.high - s.mean for s in ss]],
                            fmt="o", markersize=4, capsize=2, color=color, label=domain)
            if killed:
                ax.plot([x for x, _ in killed], [t for _, t in killed], "x", color=color, markersize=6,
                        label=f"{domain}: killed at the run time limit")
            ax.set_xlabel(label)
    from matplotlib.ticker import NullFormatter

    axes[1].set_xscale("log")  # beliefs grow exponentially with the unknowns
    for ax in axes:
        ax.set_yscale("log")
        for axis in (ax.xaxis, ax.yaxis):
            axis.set_minor_formatter(NullFormatter())  # labels on narrow log ranges would collide
        ax.set_ylabel("time per run (s)")
        ax.grid(alpha=0.3, which="both")
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7)
    return fig


def _colors(n: int) -> list:
    from matplotlib import colormaps

    cmap = colormaps["tab10" if n <= 10 else "tab20"]
    return [cmap(i % cmap.N) for i in range(n)]
