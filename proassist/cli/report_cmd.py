"""``proassist report``: tables and figures from a batch's results file."""

from __future__ import annotations

import os
import shlex

import click

from ..experiments import provenance
from ..experiments.aggregate import aggregate, provenance_of
from ..experiments.results import read_lines
from ..files import make_folder, write_text
from ..pddl.errors import InputError
from ..report.html_index import write_index
from ..report.plots import write_plots
from ..report.sweep_tables import caption, markdown, write_csv
from .guard import guarded
from .output import emit


@click.command()
@click.argument("results", type=click.Path(exists=True, dir_okay=False))
@click.option("--out", "-o", type=click.Path(file_okay=False), required=True,
              help="Folder for report.md, index.html, results.csv and the figures (PNG and SVG).")
@guarded
def report(results, out):
    """Tables (Markdown, CSV, and HTML in index.html) and plots of a `proassist batch` RESULTS file.

    Per problem and α, over the seeds: H's cost alone and in the joint plan, the
    decrease, R's k, the joint length, J, iterations and time (mean and min–max),
    and how many runs found a plan, found none, timed out or failed. Figures: H's
    cost vs α, R's length vs α, time vs problem size. Each says how it was obtained.
    index.html links each run to its page where `batch --html-dir` wrote one.
    """
    lines, end = read_lines(results)
    if os.path.getsize(results) != end:
        click.echo(f"warning: {results} ends in a partial line (a batch was killed while writing); ignored",
                   err=True)
    if not lines:
        raise InputError(f"{results}: no runs in the file")
    cells, prov = aggregate(lines), provenance_of(lines)
    make_folder(out)
    write_csv(cells, os.path.join(out, "results.csv"))
    figures = write_plots(cells, out, caption(prov))
    written = f"{provenance.now()} on {provenance.machine()}"
    command = shlex.join(["proassist", "report", results, "--out", out])
    page = markdown(cells, prov, command, written, figures)
    write_text(os.path.join(out, "report.md"), page)
    write_index(cells, prov, results, out, command, written, figures)
    emit(f"{os.path.join(out, 'report.md')}, index.html, results.csv and {len(figures)} figures (PNG, SVG) "
               f"from {prov.runs} runs")
