"""``report --out DIR``'s index.html: the Markdown report's tables as HTML, its
figures inline (the SVGs written beside it), and per run a link to the page
``batch --html-dir`` kept for it."""

from __future__ import annotations

import os
import re
import urllib.parse

from ..experiments.aggregate import METRICS, STATUSES
from ..experiments.results import run_key
from .html_style import document, esc
from .sweep_tables import DIGITS, _how_obtained, spread_text


def write_index(cells: list, prov, results: str, out: str, report_command: str, written: str,
                figures: list) -> str:
    path = os.path.join(out, "index.html")
    with open(path, "w", encoding="utf-8") as fh:
        fh.write(index_page(cells, prov, _pages(cells, results, out), report_command, written,
                            [(stem, title, _svg(os.path.join(out, f"{stem}.svg"))) for stem, title in figures]))
    return path


def index_page(cells: list, prov, pages: dict, report_command: str, written: str, figures: list) -> str:
    """``pages``: run key -> href of its page; ``figures``: (stem, title, inline SVG)."""
    out = ["<h1>Batch results</h1>"]
    out += [f"<p class=\"small\">{_inline_code(p)}</p>" for p in _how_obtained(prov, report_command, written) if p]
    by_domain = {}
    for c in cells:
        by_domain.setdefault(c.domain, []).append(c)
    head = ("<tr><th>problem</th><th class=\"num\">α</th><th>found/none/timeout/error</th>"
            + "".join(f"<th class=\"num\">{esc(title)}</th>" for _, title in METRICS) + "<th>runs</th></tr>")
    for domain, group in by_domain.items():
        rows = []
        for c in group:
            counts = "/".join(str(c.counts.get(s, 0)) for s in STATUSES)
            values = "".join(f"<td class=\"num\">{esc(spread_text(c.metrics[key], DIGITS.get(key, 2)))}</td>"
                             for key, _ in METRICS)
            rows.append(f"<tr><td><code>{esc(c.problem)}</code></td><td class=\"num\">{c.alpha:g}</td>"
                        f"<td>{counts}</td>{values}<td>{_run_links(c, pages)}</td></tr>")
        out.append(f"<h2>{esc(domain)}</h2><div class=\"scroll\"><table class=\"results\"><thead>{head}</thead>"
                   f"<tbody>{''.join(rows)}</tbody></table></div>")
    failures = [ln for c in cells for ln in c.failures]
    if failures:
        rows = "".join(f"<tr><td><code>{esc(ln['problem'])}</code></td><td>{float(ln['alpha']):g}</td>"
                       f"<td>{esc(ln['seed'])}</td><td>{esc(ln['status'])}</td><td>{esc(ln.get('reason', ''))}</td></tr>"
                       for ln in failures)
        out.append("<h2>Runs that did not finish</h2><div class=\"scroll\"><table><thead><tr><th>problem</th>"
                   f"<th>α</th><th>seed</th><th>status</th><th>reason</th></tr></thead><tbody>{rows}</tbody>"
                   "</table></div>")
    if figures:
        out.append("<h2>Figures</h2>")
        out += [f"<figure>{svg}<figcaption>{esc(title)} (<a href=\"{esc(stem)}.png\">PNG</a>, "
                f"<a href=\"{esc(stem)}.svg\">SVG</a>)</figcaption></figure>" for stem, title, svg in figures]
    return document("Batch results · proassist", "\n".join(out))


def _run_links(cell, pages: dict) -> str:
    links = [f"<a href=\"{esc(pages[run_key(ln)])}\">seed {esc(ln['seed'])}</a>"
             for ln in cell.lines if run_key(ln) in pages]
    return " · ".join(links) if links else "<span class=\"muted\">-</span>"


def _pages(cells: list, results: str, out: str) -> dict:
    """run key -> the href of its page, for the lines whose page is still there."""
    base = os.path.dirname(os.path.abspath(results))
    pages = {}
    for c in cells:
        for ln in c.lines:
            page = (ln.get("run") or {}).get("page")
            if not isinstance(page, str):
                continue
            target = os.path.join(base, page)
            if os.path.isfile(target):
                href = os.path.relpath(target, os.path.abspath(out)).replace(os.sep, "/")
                pages[run_key(ln)] = urllib.parse.quote(href)
    return pages


def _svg(path: str) -> str:
    """A figure's SVG file as an element of the page (without its XML prolog and doctype)."""
    with open(path, encoding="utf-8") as fh:
        text = fh.read()
    return text[text.index("<svg"):]


def _inline_code(markdown_text: str) -> str:
    return re.sub(r"`([^`]*)`", r"<code>\1</code>", esc(markdown_text))
