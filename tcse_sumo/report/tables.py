"""The report's tables: one row per method (single run) or per group of seeds (batch).

A :class:`Table` holds plain rows (dicts of str / float, the CSV and ``ReportResult.tables``)
and the columns to show in ``index.html``. In a batch every metric column ``m`` of a group row
comes as ``m`` (the mean over the group's runs), ``m_ci95`` (the half-width of the 95 %
t-distribution confidence interval; NaN with fewer than 2 runs) and ``m_n`` (runs with a
value).
"""

from __future__ import annotations

import csv
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .load import BATCH, NotRun, ReportSource, RunGroup, RunRecord, short_name
from .stats import mean_ci

__all__ = ["Column", "Table", "METRIC_TABLES", "metric_tables", "runs_table", "not_run_table",
           "grid_table", "write_csv", "format_value"]


@dataclass(frozen=True)
class Column:
    """A column shown in the HTML table.

    Attributes
    ----------
    key : str, the row key
    header : str, the column header (units in brackets)
    kind : ``"text"``, ``"int"``, ``"float"``, ``"percent"`` (a share in [0, 1]) or ``"stat"``
        (``key``, ``key_ci95`` and ``key_n`` shown as "mean ± ci")
    fmt : for ``"stat"`` columns, the kind of the mean (``"float"``, ``"int"``, ``"percent"``)
    """

    key: str
    header: str
    kind: str = "float"
    fmt: str = "float"


@dataclass(frozen=True)
class Table:
    """A report table: ``name`` (file stem of its CSV), title, shown columns, rows, a note."""

    name: str
    title: str
    columns: list[Column]
    rows: list[dict[str, Any]]
    note: str = ""
    skipped: str = field(default="")  # why the table has no rows (one line), if it has none


#: name -> (title, columns (key, header, kind), the column that must be positive for a row to
#: be shown, what such rows have: "no run has <it>", "methods without <it> are omitted")
METRIC_TABLES: dict[str, tuple[str, list[tuple[str, str, str]], str, str]] = {
    "position": ("Vehicle positioning error (2-D)", [
        ("position_median_m", "median [m]", "float"), ("position_mean_m", "mean [m]", "float"),
        ("position_p90_m", "p90 [m]", "float"), ("position_rmse_m", "RMSE [m]", "float"),
        ("coverage", "coverage", "percent"), ("vehicles", "vehicles", "int"),
    ], "vehicles", "evaluated vehicles"),
    "sync": ("Vehicle synchronisation error |b \u2212 b\u0302| (clock bias times c)", [
        ("bias_median_m", "median [m]", "float"), ("bias_mean_m", "mean [m]", "float"),
        ("bias_p90_m", "p90 [m]", "float"), ("bias_rmse_m", "RMSE [m]", "float"),
    ], "bias_median_m", "a clock-bias error"),
    "wakeup": ("Wake-up of newcomers without GNSS", [
        ("wakeup_newcomers", "newcomers without GNSS", "int"),
        ("wakeup_woken", "woken up", "int"),
        ("wakeup_success_rate", "woken / newcomers", "percent"),
        ("wakeup_share_1s", "woken within 1 s", "percent"),
        ("wakeup_latency_s", "median latency [s]", "float"),
        ("wakeup_position_median_m", "position error median [m]", "float"),
        ("wakeup_position_mean_m", "position error mean [m]", "float"),
        ("wakeup_position_p90_m", "position error p90 [m]", "float"),
        ("wakeup_sync_median_m", "sync error median [m]", "float"),
        ("wakeup_sync_mean_m", "sync error mean [m]", "float"),
    ], "wakeup_newcomers", "newcomers that lack a GNSS fix"),
    "map": ("Map accuracy at the end of the run", [
        ("cvt_gospa_m", "CVT GOSPA [m]", "float"), ("cvt_gospa_c", "GOSPA c [m]", "float"),
        ("cvt_gospa_p", "GOSPA p", "float"), ("cvt_missed", "CVTs missed", "float"),
        ("cvt_false", "CVTs false", "float"), ("reflectors", "reflectors", "float"),
        ("image_point_error_m", "image point [m]", "float"),
        ("normal_error_deg", "normal angle [deg]", "float"),
        ("offset_error_m", "plane offset [m]", "float"),
        ("edge_error_m", "edge [m]", "float"),
    ], "cvt_gospa_m", "a map (map.json judged against the truth)"),
    "speed": ("Speed of the simulation (and of the estimator, when run in lockstep)", [
        ("estimated", "estimated", "text"),
        ("real_time_factor", "real-time factor", "float"), ("wall_s", "wall time [s]", "float"),
        ("simulated_s", "simulated [s]", "float"),
    ], "simulated_s", "timing (simulation.json)"),
}
#: columns of the per-run table of a batch
_RUN_COLUMNS = [("position_median_m", "median error [m]"), ("position_mean_m", "mean error [m]"),
                ("bias_mean_m", "mean sync error [m]"), ("wakeup_success_rate", "woken share"),
                ("cvt_gospa_m", "CVT GOSPA [m]"), ("image_point_error_m", "image point [m]"),
                ("real_time_factor", "real-time factor")]


def format_value(value: Any, kind: str = "float") -> str:
    """A value for a reader: 3 significant digits (2 for ``kind="ci"``, a confidence interval
    half-width), thousands separators, an en dash for missing numbers; ``kind="text"``: the
    string, floats without trailing zeros."""
    if kind == "text":
        if isinstance(value, float):
            return f"{value:g}"
        return "" if value is None else str(value)
    try:
        v = float(value)
    except (TypeError, ValueError):
        return "" if value is None else str(value)
    if not math.isfinite(v):
        return "\u2013"
    if kind == "int" and v == round(v):
        return f"{int(round(v)):,}"
    if kind == "percent":
        return f"{100.0 * v:.3g} %"
    a = abs(v)
    if a == 0:
        return "0"
    if a >= 1000:
        return f"{v:,.0f}"
    if a >= 100:
        return f"{v:.1f}"
    if kind == "ci":
        return f"{v:.2g}" if 1e-3 <= a < 100 else f"{v:.2e}" if a < 1e-3 else f"{v:,.0f}"
    if kind == "ci_percent":
        return f"{100.0 * v:.2g} %"
    if a >= 1e-3:
        return f"{v:.3g}"
    return f"{v:.2e}"


#: the ``estimated`` cell of the speed table, and what it means (the table's note)
_TIMING = {True: ("in lockstep", "in lockstep: the real-time factor, wall time and ms/step "
                                 "include the estimator"),
           False: ("offline", "offline: the simulator's stages only (an offline estimate is "
                              "not timed with the simulation)")}


def _timing(runs: Sequence[RunRecord]) -> str:
    """``in lockstep``, ``offline`` or both (a group mixing them)."""
    return ", ".join(_TIMING[k][0] for k in dict.fromkeys(r.lockstep for r in runs))


def _speed_note(groups: Sequence[RunGroup]) -> str:
    kinds = dict.fromkeys(r.lockstep for g in groups for r in g.runs)
    return "Outputs estimated " + "; outputs estimated ".join(_TIMING[k][1] for k in kinds) + "."


def _param_column(key: str) -> Column:
    """A swept parameter's column, headed by its short name (``μ_FA``; the CSV keeps the key)."""
    return Column(key, short_name(key), "text")


def _stat_cells(runs: Sequence[RunRecord], key: str) -> dict[str, float]:
    values = np.array([r.row.get(key, math.nan) for r in runs], dtype=float)
    mean, half, n = mean_ci(values)
    return {key: float(mean), f"{key}_ci95": float(half), f"{key}_n": int(n)}


def _seeds(runs: Sequence[RunRecord]) -> str:
    seeds = sorted({r.seed for r in runs if r.seed is not None})
    return " ".join(str(s) for s in seeds)


def _key_columns(source: ReportSource, groups: Sequence[RunGroup]) -> tuple[list[Column], list]:
    """The identifying columns of group rows and the parameter keys among them."""
    cols = []
    if source.kind == BATCH and len({g.experiment for g in groups}) > 1:
        cols.append(Column("experiment", "experiment", "text"))
    cols.append(Column("method", "method", "text"))
    keys = list(dict.fromkeys(k for g in groups for k in g.params))
    cols += [_param_column(k) for k in keys]
    if source.kind == BATCH:
        cols += [Column("n_runs", "runs", "int"), Column("seeds", "seeds", "text")]
    elif any(r.method != r.est_dir.name for g in groups for r in g.runs):
        cols.append(Column("output", "output directory", "text"))
    return cols, keys


def _group_row(source: ReportSource, group: RunGroup, keys: Sequence[str]) -> dict[str, Any]:
    row: dict[str, Any] = {"experiment": group.experiment, "method": group.method}
    row.update({k: group.params.get(k) for k in keys})
    if source.kind == BATCH:
        row["n_runs"] = len(group.runs)
        row["seeds"] = _seeds(group.runs)
    else:
        row["output"] = group.runs[0].est_dir.name
    return row


def metric_tables(source: ReportSource, groups: Sequence[RunGroup]) -> list[Table]:
    """The metric tables of :data:`METRIC_TABLES` (and ms per step by stage).

    Parameters
    ----------
    source : the report source (its kind decides between plain values and mean ± CI)
    groups : the rows, from :func:`~tcse_sumo.report.load.group_runs`

    Returns
    -------
    list of Table (a table whose rows all lack its defining column has ``skipped`` set)
    """
    key_cols, keys = _key_columns(source, groups)
    batch = source.kind == BATCH
    stages = list(dict.fromkeys(k for g in groups for r in g.runs for k in r.row
                                if k.startswith("ms_per_step_")))
    out = []
    for name, (title, spec, needed, why) in METRIC_TABLES.items():
        spec = list(spec)
        if name == "speed":
            spec += [(k, f"ms/step {k[len('ms_per_step_'):]}", "float") for k in stages]
        rows = []
        for g in groups:
            present = [r.row.get(needed, math.nan) for r in g.runs]
            if not any(math.isfinite(v) and v > 0 for v in present):
                continue
            row = _group_row(source, g, keys)
            for key, _, kind in spec:
                if key == "estimated":
                    row[key] = _timing(g.runs)
                elif batch and kind != "text":
                    row.update(_stat_cells(g.runs, key))
                else:
                    row[key] = float(g.runs[0].row.get(key, math.nan))
            rows.append(row)
        shown = key_cols + [Column(k, h, "stat", kind) if batch and kind != "text"
                            else Column(k, h, kind) for k, h, kind in spec]
        notes = []
        if name == "speed" and rows:
            notes.append(_speed_note(groups))
        if rows and len(rows) < len(groups):
            notes.append(f"{'Rows' if batch else 'Methods'} without {why} are omitted.")
        note = " ".join(notes)
        out.append(Table(name, title, shown, rows, note, "" if rows else f"no run has {why}"))
    return out


def runs_table(source: ReportSource) -> Table:
    """One row per complete run of a batch (its main metrics)."""
    keys = list(source.param_keys)
    cols = [Column("run_id", "run", "text"), Column("experiment", "experiment", "text"),
            Column("method", "method", "text"), Column("seed", "seed", "int")]
    cols += [_param_column(k) for k in keys]
    cols += [Column(k, h, "percent" if k == "wakeup_success_rate" else "float")
             for k, h in _RUN_COLUMNS]
    rows = []
    for r in source.runs:
        row = {"run_id": r.run_id, "experiment": r.experiment, "method": r.method,
               "seed": r.seed, "skip_vehicles": r.skip_vehicles}
        row.update({k: r.params.get(k) for k in keys})
        row.update({k: float(r.row.get(k, math.nan)) for k, _ in _RUN_COLUMNS})
        rows.append(row)
    return Table("runs", "Complete runs", cols, rows, "",
                 "" if rows else "no complete run")


def not_run_table(runs: Sequence[NotRun], keys: Sequence[str]) -> Table:
    """Planned runs that are not in the report (failed, pending, missing output)."""
    cols = [Column("run_id", "run", "text"), Column("experiment", "experiment", "text"),
            Column("method", "method", "text"), Column("seed", "seed", "int")]
    cols += [_param_column(k) for k in keys]
    cols += [Column("status", "status", "text"), Column("error", "error", "text")]
    rows = [{"run_id": r.run_id, "experiment": r.experiment, "method": r.method, "seed": r.seed,
             **{k: r.params.get(k) for k in keys}, "status": r.status, "error": r.error}
            for r in runs]
    return Table("not_run", "Runs not in the report (failed, pending or missing)", cols, rows,
                 "", "" if rows else "every planned run completed")


def grid_table(name: str, title: str, rows: list[dict[str, Any]], keys: Sequence[str]) -> Table:
    """The Fig. 9 grid as a table; ``rows`` carry panel, the grid keys and the median stats."""
    cols = [Column("panel", "method", "text")] + [_param_column(k) for k in keys]
    cols += [Column("n_runs", "runs", "int"),
             Column("position_median_m", "median position error [m]", "stat")]
    return Table(name, title, cols, rows)


def write_csv(path: str | Path, rows: Sequence[Mapping[str, Any]]) -> Path:
    """Write rows (dicts) as CSV, columns in order of first appearance; NaN/None empty."""
    path = Path(path)
    header = list(dict.fromkeys(k for r in rows for k in r))

    def cell(v: Any) -> Any:
        if v is None or (isinstance(v, float) and not math.isfinite(v)):
            return ""
        return v

    with path.open("w", newline="", encoding="utf-8") as fh:
        writer = csv.writer(fh)
        writer.writerow(header)
        for r in rows:
            writer.writerow([cell(r.get(k)) for k in header])
    return path
