"""The report stage: figures (paper Figs. 5-9), tables and ``index.html`` for a run or a batch.

Public API
----------
write_report(source_dir, out_dir) -> ReportResult : the whole report of a single run directory
    (``tcse-sumo run`` output) or a batch directory (``summary.parquet`` + ``runs/``)
ReportResult : ``index`` (Path), ``figures`` (list of PNG and PDF paths), ``tables`` (name ->
    list of row dicts, as written to ``<name>.csv`` next to ``index.html``)

Modules: :mod:`.load` (detecting and gathering runs), :mod:`.digest` (per-run reductions of the
big tables, read once), :mod:`.stats` (means, t confidence intervals, binning, CDFs),
:mod:`.scene` (the map's geometry and reconstructed radio paths), :mod:`.figures` (one
function per figure), :mod:`.tables`, :mod:`.html`, :mod:`.build` (the assembly).
"""

from .build import ReportResult, write_report

__all__ = ["ReportResult", "write_report"]
