"""``index.html``: the figures (PNG linking to PDF), the tables and why anything is missing.

Every string from the runs (ids, methods, parameter values, error messages) is HTML-escaped;
links are relative to the report directory, so the report can be moved or served as is. Tables
sit in a horizontally scrolling box, so a wide one is never cut off.
"""

from __future__ import annotations

import html
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from urllib.parse import quote

from .tables import Table, format_value

__all__ = ["FigureEntry", "render_index", "write_index"]

_CSS = """
body { font-family: system-ui, -apple-system, "Segoe UI", sans-serif; margin: 2em auto;
       max-width: 1250px; color: #222; line-height: 1.4; padding: 0 1em; }
h1 { font-size: 1.5em; } h2 { font-size: 1.2em; margin-top: 2em; border-bottom: 1px solid #ccc; }
figure { margin: 1.5em 0; } figure img { max-width: 100%; border: 1px solid #eee; }
figcaption { font-size: 0.9em; color: #444; margin-top: 0.3em; }
div.wide { overflow-x: auto; max-width: 100%; margin: 0.5em 0 1em; }
table { border-collapse: collapse; font-size: 0.85em; }
th, td { border: 1px solid #ccc; padding: 3px 7px; text-align: right; white-space: nowrap; }
th { background: #f2f2f2; } td.text { text-align: left; white-space: normal; }
.note { font-size: 0.9em; color: #555; } .skip { color: #8a5a00; }
dl.facts { display: grid; grid-template-columns: max-content auto; gap: 2px 1em; }
dl.facts dt { font-weight: 600; } dl.facts dd { margin: 0; }
"""


@dataclass(frozen=True)
class FigureEntry:
    """A written figure: ``name``, title, caption and its PNG and PDF paths (absolute)."""

    name: str
    title: str
    caption: str
    png: Path
    pdf: Path


def _e(text: object) -> str:
    return html.escape(str(text), quote=True)


def _href(path: Path, root: Path) -> str:
    return quote(path.relative_to(root).as_posix())


def _cell(row: dict, col) -> tuple[str, str]:
    """(text, css class) of one table cell."""
    value = row.get(col.key)
    if col.kind == "stat":
        mean = format_value(value, col.fmt)  # an "int" mean that is not whole: a float
        half = row.get(f"{col.key}_ci95")
        n, n_runs = row.get(f"{col.key}_n"), row.get("n_runs")
        text = mean
        if half is not None and half > 0 and format_value(half) != "\u2013" \
                and mean != "\u2013":
            ci = "ci_percent" if col.fmt == "percent" else "ci"
            text += f" \u00b1 {format_value(half, ci)}"
        if n is not None and n_runs is not None and 0 < n < n_runs:
            text += f" (n={n})"
        return text, "num"
    if col.kind == "text":
        return format_value(value, "text"), "text"
    return format_value(value, col.kind), "num"


def _table_html(table: Table, csv_href: str | None) -> str:
    parts = [f"<h3>{_e(table.title)}</h3>"]
    if not table.rows:
        parts.append(f'<p class="skip">No table: {_e(table.skipped)}.</p>')
        return "\n".join(parts)
    head = "".join(f"<th>{_e(c.header)}</th>" for c in table.columns)
    body = []
    for row in table.rows:
        cells = [_cell(row, c) for c in table.columns]
        body.append("<tr>" + "".join(f'<td class="{k}">{_e(t)}</td>' for t, k in cells)
                    + "</tr>")
    parts.append(f'<div class="wide"><table><thead><tr>{head}</tr></thead><tbody>\n'
                 + "\n".join(body) + "\n</tbody></table></div>")
    extra = [table.note] if table.note else []
    if csv_href:
        extra.append(f'CSV: <a href="{csv_href}">{_e(csv_href)}</a>')
    if extra:
        parts.append('<p class="note">' + " ".join(
            e if e.startswith("CSV") else _e(e) for e in extra) + "</p>")
    return "\n".join(parts)


def render_index(root: Path, title: str, facts: Sequence[tuple[str, str]],
                 figures: Sequence[FigureEntry], skipped: Sequence[tuple[str, str]],
                 tables: Sequence[tuple[Table, Path | None]], notes: Sequence[str] = ()) -> str:
    """The text of ``index.html``.

    Parameters
    ----------
    root : the report directory (links are relative to it)
    title : page title
    facts : (label, value) pairs stated at the top (source, runs, skip_vehicles, ...)
    figures : written figures, in order
    skipped : (figure title, one-line reason) of figures not drawn
    tables : (Table, its CSV path or None), in order
    notes : further one-line remarks (e.g. what the map could not draw)
    """
    out = ["<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">',
           f"<title>{_e(title)}</title><style>{_CSS}</style></head><body>",
           f"<h1>{_e(title)}</h1>", '<dl class="facts">']
    out += [f"<dt>{_e(k)}</dt><dd>{_e(v)}</dd>" for k, v in facts]
    out.append("</dl>")
    out += [f'<p class="note">{_e(n)}</p>' for n in notes]
    out.append("<h2>Figures</h2>")
    for f in figures:
        png, pdf = _href(f.png, root), _href(f.pdf, root)
        out.append(f'<figure id="{_e(f.name)}"><a href="{pdf}"><img src="{png}" '
                   f'alt="{_e(f.title)}"></a><figcaption><b>{_e(f.title)}.</b> '
                   f'{_e(f.caption)} [<a href="{pdf}">PDF</a>, <a href="{png}">PNG</a>]'
                   f"</figcaption></figure>")
    if skipped:
        out.append("<h3>Figures not drawn</h3><ul>")
        out += [f'<li class="skip"><b>{_e(t)}</b>: {_e(r)}.</li>' for t, r in skipped]
        out.append("</ul>")
    out.append("<h2>Tables</h2>")
    for table, csv_path in tables:
        out.append(_table_html(table, None if csv_path is None else _href(csv_path, root)))
    out.append("</body></html>")
    return "\n".join(out) + "\n"


def write_index(root: Path, *args, **kwargs) -> Path:
    """Write ``root/index.html`` (arguments as :func:`render_index`); returns its path."""
    path = Path(root) / "index.html"
    path.write_text(render_index(Path(root), *args, **kwargs), encoding="utf-8")
    return path
