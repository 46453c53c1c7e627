"""Assembling a report: which figures and tables, from which runs, written where.

:func:`write_report` is the only function with side effects beyond reading: it loads the
source (:mod:`.load`), reduces every estimator output's errors table once (:mod:`.digest`),
draws the figures (:mod:`.figures`, PNG + PDF in ``OUT/figures/``), writes the tables as CSV next to
``OUT/index.html`` (:mod:`.html`).
"""

from __future__ import annotations

import logging
import math
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import matplotlib
import numpy as np

from ..errors import InputFileError, TcseError
from ..rundir import MAP_FILE, read_map_json
from .digest import ErrorDigest, digest_errors, map_history
from .figures import (
    STYLE,
    GridCell,
    NoData,
    Series,
    fig_clutter_grid,
    fig_error_vs_index,
    fig_map,
    fig_map_history,
    fig_position_cdf,
    fig_wakeup_cdf,
    linestyle,
    method_color,
    save_figure,
)
from .html import FigureEntry, write_index
from .load import (
    BATCH,
    CLUTTER_KEYS,
    ReportSource,
    RunGroup,
    RunRecord,
    group_runs,
    load_source,
    param_label,
    short_name,
    varying_keys,
)
from .scene import MapScene, load_overlay, load_scene
from .stats import mean_ci
from .tables import Table, grid_table, metric_tables, not_run_table, runs_table, write_csv

__all__ = ["ReportResult", "write_report", "MAX_CURVES"]

log = logging.getLogger(__name__)

#: beyond this many (method, parameters) curves per experiment, curves are per method only
MAX_CURVES = 6
#: the grid's parameters as in the figure's axis labels (matplotlib mathtext)
_MATH_NAMES = {CLUTTER_KEYS[0]: r"$\mu_\mathrm{FA}$", CLUTTER_KEYS[1]: r"$p_d$"}


@dataclass(frozen=True)
class ReportResult:
    """What :func:`write_report` wrote.

    Attributes
    ----------
    index : Path of ``index.html``
    figures : list of Path, every PNG and PDF written
    tables : dict table name -> list of row dicts (the CSV contents; NaN for missing values)
    """

    index: Path
    figures: list[Path]
    tables: dict[str, list[dict[str, Any]]]


def _slug(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9._-]+", "_", text).strip("_") or "x"


class _Emitter:
    """Draws figures, saving them or recording why they were skipped."""

    def __init__(self, fig_dir: Path) -> None:
        self.fig_dir = fig_dir
        self.entries: list[FigureEntry] = []
        self.skipped: list[tuple[str, str]] = []

    def __call__(self, name: str, title: str, caption: str, draw: Callable[[], Any]) -> None:
        try:
            with matplotlib.rc_context(STYLE):
                fig = draw()
                png, pdf = save_figure(fig, self.fig_dir, name)
        except NoData as exc:
            log.info("figure %s skipped: %s", name, exc)
            self.skipped.append((title, str(exc)))
            return
        self.entries.append(FigureEntry(name, title, caption, png, pdf))


def _series(groups: Sequence[RunGroup], item: Callable[[RunRecord], Any]) -> list[Series]:
    """One Series per group: colour by method, line style by the group's rank in its method."""
    methods = [g.method for g in groups]
    rank: dict[str, int] = {}
    out = []
    for g in groups:
        k = rank.get(g.method, 0)
        rank[g.method] = k + 1
        out.append(Series(g.label, method_color(g.method, methods), linestyle(k),
                          tuple(item(r) for r in g.runs)))
    return out


def _map_figures(source: ReportSource, emit: _Emitter, notes: list[str]) -> None:
    """Fig. 5/6a: one map per method that has one (a batch: its first run with a map,
    preferring runs where newcomers without GNSS were woken up: the map then shows their radio
    paths)."""
    def has_map(r: RunRecord) -> bool:
        if not (r.est_dir / MAP_FILE).is_file():
            return False
        doc = read_map_json(r.est_dir)
        return bool(doc["cvts"] or doc["surfaces"])

    def woke(r: RunRecord) -> bool:
        woken = r.row.get("wakeup_woken", math.nan)
        return math.isfinite(woken) and woken > 0

    chosen: dict[str, RunRecord] = {}
    for r in sorted(source.runs, key=lambda r: (not woke(r), r.run_id)):
        if r.method not in chosen and has_map(r):
            chosen[r.method] = r
    if not chosen:  # no estimator mapped anything: the scene with trajectories only
        chosen = {source.runs[0].method: source.runs[0]}
    scenes: dict[Path, MapScene] = {}
    for method, r in chosen.items():
        title = f"Map of {method}"
        name = f"fig5_map_{_slug(method)}"
        try:
            if r.run_dir not in scenes:
                matched = [m["surface"] for m in
                           ((r.metrics.get("extra") or {}).get("map") or {}).get("reflectors", [])]
                scenes[r.run_dir] = load_scene(r.run_dir, matched)
                notes.extend(f"Map ({r.run_id}): {n}." for n in scenes[r.run_dir].notes)
            overlay = load_overlay(scenes[r.run_dir], r)
        except TcseError as exc:
            emit.skipped.append((title, f"cannot read run {r.run_id}: {exc}"))
            continue
        where = f"run {r.run_id}" if source.kind == BATCH else f"output {r.est_dir.name}/"
        sub = "" if overlay.has_map else " (no map: scene and trajectories only)"
        caption = (f"Top view of {where}{sub}, framed on where vehicles received paths: roads, "
                   f"buildings, the facades that reflected detected paths, the base station, "
                   f"true virtual transmitters vs estimated CVTs, estimated reflectors (plane, "
                   f"edge extent and points, image point), true (solid) and estimated (dotted) "
                   f"trajectories of {len(overlay.trajectories)} vehicles"
                   + (" that received paths (one colour each, named in the legend)"
                      if scenes[r.run_dir].covered.any() else ""))
        if overlay.wakeups:
            caption += (f", and the true and reconstructed radio paths of "
                        f"{len(overlay.wakeups)} newcomer(s) at their wake-up (zoomed on the "
                        f"right)")
        what = "map and trajectories" if overlay.has_map else "trajectories (no map)"
        emit(name, title + (f" ({r.run_id})" if source.kind == BATCH else ""), caption + ".",
             lambda s=scenes[r.run_dir], o=overlay, t=f"{method}: {what} ({r.run_id})":
             fig_map(s, o, t))


def _curve_figures(source: ReportSource, runs: Sequence[RunRecord], suffix: str,
                   digests: dict[Path, ErrorDigest | None], emit: _Emitter,
                   n_bins: int) -> None:
    """Figs. 6b, 7, 8a-c for the runs of one experiment."""
    groups, pooled = group_runs(runs, source.param_keys, max_groups=MAX_CURVES)
    tag = f" [{suffix.strip('_')}]" if suffix else ""
    pool_note = f" Pooled over {', '.join(pooled)}." if pooled else ""
    skip = max(r.skip_vehicles for r in runs)
    errs = _series(groups, lambda r: digests.get(r.est_dir))
    hist = _series(groups, lambda r: map_history(r.metrics))
    emit(f"fig6b_map_vs_vehicles{suffix}", "Map accuracy vs vehicles" + tag,
         "Mean image-point error of the mapped reflectors and GOSPA of the CVT map at each "
         "map snapshot, against the number of vehicles the estimator had seen (paper Fig. 6b)."
         + pool_note, lambda: fig_map_history(hist))
    emit(f"fig7_wakeup_cdf{suffix}", "Wake-up errors" + tag,
         "CDF of the position error and of the synchronisation (clock-bias) error at the step a "
         f"newcomer without GNSS was woken up (paper Fig. 7); vehicles from index {skip + 1}."
         + pool_note, lambda: fig_wakeup_cdf(errs))
    for quantity, letter, what, title in (
            ("position", "a", "2-D position", "Position error vs vehicle index"),
            ("sync", "b", "synchronisation (clock-bias)",
             "Synchronisation error vs vehicle index")):
        emit(f"fig8{letter}_{quantity}_vs_vehicle_index{suffix}", title + tag,
             f"Mean {what} error of each vehicle over its steps, averaged over bins of vehicle "
             f"index (order of entry; paper Fig. 8{letter})."
             + (f" The first {skip} vehicles, left out of the metrics, are shaded."
                if skip else "") + pool_note,
             lambda q=quantity: fig_error_vs_index(errs, q, skip, n_bins))
    emit(f"fig8c_position_cdf{suffix}", "Position error CDF" + tag,
         f"Empirical CDF of the 2-D position error over every estimated vehicle-step from "
         f"vehicle index {skip + 1} (paper Fig. 8c)." + pool_note,
         lambda: fig_position_cdf(errs))


def _grid(source: ReportSource, emit: _Emitter) -> list[Table]:
    """Fig. 9 and its table, per experiment that sweeps mu_FA and/or p_d."""
    title = "Robustness to false alarms and missed detections (paper Fig. 9)"
    if source.kind != BATCH:
        emit.skipped.append((title, "a single run has no \u03bc_FA \u00d7 p_d grid (report a "
                                    "batch that sweeps clutter.false_alarm_mean and/or "
                                    "clutter.detection_probability)"))
        return []
    keys = [k for k in CLUTTER_KEYS if k in source.param_keys]
    tables = []
    experiments = source.experiments
    for exp in experiments:
        runs = [r for r in source.runs if r.experiment == exp]
        grid_keys = varying_keys(runs, keys)
        if not grid_keys:
            continue
        groups, _ = group_runs(runs, source.param_keys)
        short = [_MATH_NAMES.get(k, short_name(k)) for k in grid_keys]
        cells, rows = [], []
        for g in groups:
            others = {k: v for k, v in g.params.items() if k not in CLUTTER_KEYS}
            panel = g.method + (f" ({param_label(others)})" if others else "")
            values = np.array([r.row.get("position_median_m", math.nan) for r in g.runs])
            fa, pd = (g.params.get(k) for k in CLUTTER_KEYS)
            cells.append(GridCell(panel, fa, pd, values))
            mean, half, n = mean_ci(values)
            rows.append({"experiment": exp, "panel": panel, **{k: g.params.get(k)
                                                                for k in grid_keys},
                         "n_runs": len(g.runs), "position_median_m": float(mean),
                         "position_median_m_ci95": float(half), "position_median_m_n": int(n)})
        suffix = f"_{_slug(exp)}" if len(experiments) > 1 and exp else ""
        tag = f" [{exp}]" if suffix else ""
        emit(f"fig9_clutter_grid{suffix}", title + tag,
             "Median 2-D position error of each run (after skip_vehicles) over the swept "
             f"{' and '.join(grid_keys)}, mean over seeds; error bars: the 95% t confidence "
             "interval from 3 seeds on, the range of the seeds with 2.",
             lambda c=cells, t="Median position error over " + " \u00d7 ".join(short) + tag:
             fig_clutter_grid(c, t))
        tables.append(grid_table(f"grid{suffix}", f"Median position error over the grid{tag}",
                                 rows, grid_keys))
    if not tables:
        emit.skipped.append((title, "the batch sweeps neither clutter.false_alarm_mean nor "
                                    "clutter.detection_probability"))
    return tables


def _facts(source: ReportSource, per_run: int) -> list[tuple[str, str]]:
    statuses: dict[str, int] = {}
    for n in source.not_run:
        statuses[n.status] = statuses.get(n.status, 0) + 1
    if source.kind == BATCH:
        complete = len({r.run_id for r in source.runs})
        runs = f"{complete} complete of {source.planned} planned"
        if statuses:
            runs += " (" + ", ".join(f"{v} {k}" for k, v in sorted(statuses.items())) + ")"
    else:
        runs = f"1 run, {len(source.runs)} estimator output(s)"
    facts = [("source", str(source.path)),
             ("kind", "batch" if source.kind == BATCH else "single run"),
             ("runs", runs),
             ("methods", ", ".join(dict.fromkeys(r.method for r in source.runs)))]
    if source.kind == BATCH:
        facts.append(("experiments", ", ".join(e or "(unnamed)" for e in source.experiments)))
        if source.param_keys:
            facts.append(("swept parameters", ", ".join(source.param_keys)))
    seeds = sorted({r.seed for r in source.runs if r.seed is not None})
    if seeds:
        facts.append(("seeds", " ".join(map(str, seeds))))
    simulated = sorted({r.row.get("simulated_s") for r in source.runs
                        if math.isfinite(r.row.get("simulated_s", math.nan))})
    if simulated:
        facts.append(("simulated time", ", ".join(f"{s:g} s" for s in simulated)))
    facts.append(("skip_vehicles", ", ".join(map(str, source.skip_vehicles)) +
                  " (the first vehicles to enter, excluded from metrics, tables and CDFs)"))
    stats = (f"position-error CDFs from at most {per_run:,} randomly sampled vehicle-steps "
             "per run")
    if source.kind == BATCH:
        stats = ("tables: mean \u00b1 half-width of the 95% t-distribution confidence "
                 "interval over the runs of a row (seeds); " + stats)
    facts.append(("statistics", stats))
    return facts


def write_report(source_dir: str | Path, out_dir: str | Path, max_points: int = 200_000,
                 n_bins: int = 40) -> ReportResult:
    """Write the report of a run directory or a batch directory.

    Parameters
    ----------
    source_dir : a single run (``tcse-sumo run`` output) or a batch (``summary.parquet``)
    out_dir : report directory (created): ``index.html``, the tables as ``<name>.csv`` next
        to it, the figures as ``figures/<name>.png`` and ``.pdf``
    max_points : position errors kept for the CDFs: at most ``max_points / runs`` (but at
        least 10 000, at most ``max_points``) random vehicle-steps per run
    n_bins : bins of the vehicle-index axis (Fig. 8a/b)

    Returns
    -------
    ReportResult

    Raises
    ------
    InputFileError
        ``source_dir`` is neither a run nor a batch directory, or a file in it is unreadable,
        or ``out_dir`` cannot be created
    """
    source = load_source(source_dir)
    out_dir = Path(out_dir)
    fig_dir = out_dir / "figures"
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
    except OSError as exc:  # a file of that name, no permission, ...
        raise InputFileError(f"{out_dir}: cannot be used as the report directory: "
                             f"{exc.strerror or exc}") from None
    per_run = min(max_points, max(10_000, max_points // max(1, len(source.runs))))
    digests = {r.est_dir: digest_errors(r.est_dir, r.skip_vehicles, per_run)
               for r in source.runs}
    emit, notes = _Emitter(fig_dir), []
    grid_tables: list[Table] = []
    if source.runs:
        _map_figures(source, emit, notes)
        experiments = source.experiments
        for exp in experiments:
            suffix = f"_{_slug(exp)}" if len(experiments) > 1 and exp else ""
            _curve_figures(source, [r for r in source.runs if r.experiment == exp], suffix,
                           digests, emit, n_bins)
        grid_tables = _grid(source, emit)
    else:
        emit.skipped.append(("All figures", "the batch has no complete run"))
    groups, _ = group_runs(source.runs, source.param_keys)
    tables = metric_tables(source, groups) + grid_tables
    if source.kind == BATCH:
        tables += [runs_table(source), not_run_table(source.not_run, source.param_keys)]
    written = [(t, write_csv(out_dir / f"{t.name}.csv", t.rows) if t.rows else None)
               for t in tables]
    title = ("TCSE report: batch " if source.kind == BATCH else "TCSE report: run ") + \
        source.path.name
    index = write_index(out_dir, title, _facts(source, per_run), emit.entries,
                        emit.skipped, written, notes)
    log.info("report of %s: %d figures, %d tables -> %s", source.path, len(emit.entries),
             len(tables), index)
    figures = [p for e in emit.entries for p in (e.png, e.pdf)]
    return ReportResult(index, figures, {t.name: t.rows for t in tables})
