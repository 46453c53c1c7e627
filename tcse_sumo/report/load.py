"""Gathering what a report is made of: one run directory or a batch directory.

A *single run* is what ``tcse-sumo run`` writes (``scenario.toml``, ``truth/``,
``simulation.json`` and one or more estimator outputs, i.e. subdirectories holding
``metrics.json``). A *batch* is what ``tcse_sumo.batch`` writes: ``summary.parquet`` (one row per
planned run), ``runs/<run_id>/`` (complete runs: ``run.json`` plus the single-run layout) and
``failed/<run_id>.json``.

:func:`load_source` turns either into a :class:`ReportSource`: one :class:`RunRecord` per
estimator output (small documents only: ``metrics.json``, ``simulation.json``, ``run.json``;
the big tables are read later, once, by :mod:`tcse_sumo.report.digest`), the runs that did not
complete, and the swept parameters. :func:`group_runs` groups records into the curves and table
rows of the report.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import pyarrow as pa
import pyarrow.parquet as pq

from ..configtools import load_json, load_toml
from ..errors import InputFileError
from ..evaluation import summary_row
from ..rundir import SCENARIO_FILE, check_run_outputs

__all__ = [
    "SINGLE",
    "BATCH",
    "CLUTTER_KEYS",
    "RunRecord",
    "NotRun",
    "ReportSource",
    "RunGroup",
    "load_source",
    "group_runs",
    "varying_keys",
    "param_label",
    "short_name",
    "format_param",
]

log = logging.getLogger(__name__)

SINGLE = "run"
BATCH = "batch"
SUMMARY_FILE = "summary.parquet"
RUN_JSON = "run.json"
METRICS_FILE = "metrics.json"
SIMULATION_FILE = "simulation.json"
#: the output of the estimator run in lockstep with the simulation (``tcse-sumo run``, batches)
LOCKSTEP_DIR = "estimate"
#: the dotted keys of the paper's Fig. 9 grid: mu_FA and p_d
CLUTTER_KEYS = ("clutter.false_alarm_mean", "clutter.detection_probability")
#: columns of summary.parquet that are neither swept parameters nor metrics
_ID_COLUMNS = ("run_id", "experiment", "status", "scenario", "method", "seed", "error")
#: summary columns that are run settings; parameters of the report when they vary
_RUN_SETTINGS = ("seconds", "skip_vehicles")
#: short names of well-known parameters in labels
_SHORT = {"clutter.false_alarm_mean": "\u03bc_FA", "clutter.detection_probability": "p_d",
          "gnss.until_s": "GNSS until [s]", "sumo.scale": "traffic scale",
          "seconds": "duration [s]"}


@dataclass(frozen=True)
class RunRecord:
    """One estimator output of one complete run.

    Attributes
    ----------
    run_id : str, the batch's run id, or the run directory's name for a single run
    experiment : str, the batch experiment ("" for a single run)
    method : str, the estimation method (from ``metrics.json``/``estimator.json`` ``method``,
        the batch's ``run.json``, else the output directory's name)
    seed : int or None, the master seed
    params : dict dotted key -> value, the swept parameters of the run (batch only)
    run_dir : Path, the run directory (``scenario.toml``, ``truth/``)
    est_dir : Path, the estimator output (``errors.*``, ``metrics.json``, ``map.json``)
    skip_vehicles : int, first vehicles excluded from the metrics (and the report's figures)
    row : dict of float, :func:`~tcse_sumo.evaluation.summary_row` of the run (the tables' columns)
    metrics : dict, the parsed ``metrics.json``
    lockstep : bool, estimated in lockstep with the simulation (the output ``estimate`` of a
        run whose ``simulation.json`` timed an estimator stage): ``row`` then has the real-time
        factor, wall time and estimator stage; an output estimated offline has the simulator's
        stages only
    """

    run_id: str
    experiment: str
    method: str
    seed: int | None
    params: Mapping[str, Any]
    run_dir: Path
    est_dir: Path
    skip_vehicles: int
    row: Mapping[str, float]
    metrics: Mapping[str, Any] = field(repr=False)
    lockstep: bool = True


@dataclass(frozen=True)
class NotRun:
    """A planned batch run that is not in the report (failed, pending or without output)."""

    run_id: str
    experiment: str
    method: str
    seed: int | None
    params: Mapping[str, Any]
    status: str
    error: str


@dataclass(frozen=True)
class ReportSource:
    """Everything :func:`load_source` found.

    Attributes
    ----------
    path : Path, the directory given
    kind : :data:`SINGLE` or :data:`BATCH`
    runs : tuple of RunRecord, sorted by (experiment, method, run_id)
    not_run : tuple of NotRun (batch only)
    param_keys : tuple of str, the swept dotted keys (batch only), in summary column order
    planned : int, runs planned (batch) or estimator outputs found (single run)
    """

    path: Path
    kind: str
    runs: tuple[RunRecord, ...]
    not_run: tuple[NotRun, ...] = ()
    param_keys: tuple[str, ...] = ()
    planned: int = 0

    @property
    def experiments(self) -> list[str]:
        """Experiments with at least one complete run, in order of appearance."""
        return list(dict.fromkeys(r.experiment for r in self.runs))

    @property
    def skip_vehicles(self) -> list[int]:
        """Distinct ``skip_vehicles`` values of the runs, sorted."""
        return sorted({r.skip_vehicles for r in self.runs})


@dataclass(frozen=True)
class RunGroup:
    """Runs that differ only in their seed: one curve of a figure or one row of a table.

    Attributes
    ----------
    label : str, for legends (method, then the varying parameters)
    experiment, method : str
    params : dict dotted key -> value, the parameters shared by the runs (varying ones only)
    runs : tuple of RunRecord
    """

    label: str
    experiment: str
    method: str
    params: Mapping[str, Any]
    runs: tuple[RunRecord, ...]


# ---------------------------------------------------------------------------------------------
# small documents
# ---------------------------------------------------------------------------------------------


def _optional_json(path: Path) -> dict:
    """A JSON object, or {} when the file does not exist."""
    if not path.is_file():
        return {}
    doc = load_json(path)
    if not isinstance(doc, dict):
        raise InputFileError(f"{path}: must be a JSON object, got {type(doc).__name__}")
    return doc


def _offline_timing(simulation: Mapping[str, Any]) -> dict[str, Any]:
    """``simulation.json`` for an output estimated offline: the simulator's stages only (the
    real-time factor, wall time and estimator stage belong to the lockstep estimator)."""
    out = {k: v for k, v in simulation.items() if k not in ("real_time_factor", "wall_s")}
    out["ms_per_step"] = {k: v for k, v in (simulation.get("ms_per_step") or {}).items()
                          if k != "estimator"}
    return out


def _is_lockstep(est_dir: Path, simulation: Mapping[str, Any]) -> bool:
    """Whether an output was estimated in lockstep: it is ``estimate/`` and the simulation timed
    an estimator stage (``simulate`` alone records 0 ms for it)."""
    if est_dir.name != LOCKSTEP_DIR:
        return False
    ms = (simulation.get("ms_per_step") or {}).get("estimator")
    return not isinstance(ms, (int, float)) or ms > 0


def _estimator_dirs(run_dir: Path) -> list[Path]:
    """Subdirectories of a run directory holding ``metrics.json``, sorted ("estimate" first)."""
    dirs = [p for p in run_dir.iterdir() if p.is_dir() and (p / METRICS_FILE).is_file()]
    return sorted(dirs, key=lambda p: (p.name != LOCKSTEP_DIR, p.name))


def _method_of(est_dir: Path, metrics: Mapping[str, Any], default: str | None) -> str:
    """The method of an estimator output: a ``method`` field, else ``default``, else its name."""
    for doc in (metrics, _optional_json(est_dir / "estimator.json")):
        if isinstance(doc.get("method"), str) and doc["method"]:
            return doc["method"]
    return default or est_dir.name


def _records_of_run(run_dir: Path, run_id: str, experiment: str, run_doc: Mapping[str, Any],
                    seed: int | None, params: Mapping[str, Any]) -> list[RunRecord]:
    """One record per estimator output of one run directory."""
    simulation = _optional_json(run_dir / SIMULATION_FILE) or dict(run_doc.get("simulation") or {})
    records = []
    for est_dir in _estimator_dirs(run_dir):
        lockstep = _is_lockstep(est_dir, simulation)
        timing = simulation if lockstep else _offline_timing(simulation)
        metrics = load_json(est_dir / METRICS_FILE)
        if not isinstance(metrics, dict):
            raise InputFileError(f"{est_dir / METRICS_FILE}: must be a JSON object")
        # the batch's method belongs to its lockstep output "estimate"
        default = run_doc.get("method") if est_dir.name == LOCKSTEP_DIR else None
        skip = metrics.get("skip_vehicles", run_doc.get("skip_vehicles", 0))
        records.append(RunRecord(
            run_id=run_id, experiment=experiment, method=_method_of(est_dir, metrics, default),
            seed=seed, params=dict(params), run_dir=run_dir, est_dir=est_dir,
            skip_vehicles=int(skip or 0), row=summary_row(metrics, timing), metrics=metrics,
            lockstep=lockstep,
        ))
    return records


def _scenario_seed(run_dir: Path) -> int | None:
    seed = (load_toml(run_dir / SCENARIO_FILE).get("scenario") or {}).get("seed")
    return int(seed) if isinstance(seed, int) and not isinstance(seed, bool) else None


# ---------------------------------------------------------------------------------------------
# the two kinds of source
# ---------------------------------------------------------------------------------------------


def _load_single(path: Path) -> ReportSource:
    if not _estimator_dirs(path):
        raise InputFileError(
            f"{path}: run directory has no estimator output (a subdirectory holding "
            f"{METRICS_FILE}); run `tcse-sumo evaluate {path} EST_DIR` first")
    check_run_outputs(path, _estimator_dirs(path))  # complete, and its estimates of it
    runs = _records_of_run(path, path.name, "", {}, _scenario_seed(path), {})
    methods = [r.method for r in runs]
    if len(set(methods)) < len(methods):  # e.g. two outputs both claiming "tcse"
        runs = [r if methods.count(r.method) == 1 else
                replace(r, method=f"{r.method} ({r.est_dir.name})") for r in runs]
    return ReportSource(path, SINGLE, tuple(runs), planned=len(runs))


def _summary_rows(path: Path) -> tuple[list[dict[str, Any]], list[str]]:
    file = path / SUMMARY_FILE
    try:
        table = pq.read_table(file)
    except (pa.ArrowException, OSError) as exc:
        raise InputFileError(f"{file}: not a readable Parquet file: {exc}") from None
    missing = [c for c in ("run_id", "status", "method") if c not in table.column_names]
    if missing:
        raise InputFileError(f"{file}: missing column(s) {missing}; columns present: "
                             f"{table.column_names}")
    rows = table.to_pylist()
    keys = [c for c in table.column_names if "." in c and c not in _ID_COLUMNS]
    # run settings swept like parameters (a column always, a parameter when it varies)
    keys += [c for c in _RUN_SETTINGS if c in table.column_names
             and len({repr(_clean(r.get(c))) for r in rows}) > 1]
    return rows, keys


def _clean(value: Any) -> Any:
    """None for missing parameter values (null, NaN or "": how summary.parquet stores them)."""
    if value is None or value == "" or (isinstance(value, float) and math.isnan(value)):
        return None
    return value


def _failure_message(path: Path, run_id: str, row: Mapping[str, Any]) -> str:
    doc = _optional_json(path / "failed" / f"{run_id}.json")
    for value in (doc.get("error"), row.get("error"), doc.get("message")):
        if isinstance(value, str) and value.strip():
            return value.strip()
    return "(no error message recorded)"


def _load_batch(path: Path) -> ReportSource:
    rows, keys = _summary_rows(path)
    runs: list[RunRecord] = []
    not_run: list[NotRun] = []
    for row in rows:
        run_id = str(row["run_id"])
        experiment = str(row.get("experiment") or "")
        seed = None if _clean(row.get("seed")) is None else int(row["seed"])
        params = {k: row[k] for k in keys if _clean(row.get(k)) is not None}
        status = str(row.get("status") or "")
        common = dict(run_id=run_id, experiment=experiment, method=str(row["method"]),
                      seed=seed, params=params)
        run_dir = path / "runs" / run_id
        if status != "complete" and (run_dir / RUN_JSON).is_file():
            # summary.parquet is rewritten every few seconds while a batch runs and not at all
            # after a kill: a folder under runs/ is complete whatever the summary says
            log.info("%s: run %s is %r in %s but complete in %s", path, run_id, status,
                     SUMMARY_FILE, run_dir)
            status = "complete"
        if status != "complete":
            error = _failure_message(path, run_id, row) if status == "failed" else ""
            not_run.append(NotRun(**common, status=status or "unknown", error=error))
            continue
        if not run_dir.is_dir():
            log.warning("%s: run %s is complete in %s but %s is missing", path, run_id,
                        SUMMARY_FILE, run_dir)
            not_run.append(NotRun(**common, status="missing",
                                  error=f"{run_dir} does not exist"))
            continue
        run_doc = _optional_json(run_dir / RUN_JSON)
        found = _records_of_run(run_dir, run_id, experiment,
                                {"method": row["method"], **run_doc}, seed, params)
        if not found:
            not_run.append(NotRun(**common, status="missing",
                                  error=f"{run_dir}: no estimator output with {METRICS_FILE}"))
        runs.extend(found)
    if not rows:
        raise InputFileError(f"{path / SUMMARY_FILE}: batch summary has no rows")
    runs.sort(key=lambda r: (r.experiment, r.method, r.run_id))
    return ReportSource(path, BATCH, tuple(runs), tuple(not_run), tuple(keys), len(rows))


def load_source(path: str | Path) -> ReportSource:
    """Detect and gather a single run directory or a batch directory.

    Parameters
    ----------
    path : a run directory (``scenario.toml`` and at least one subdirectory holding
        ``metrics.json``) or a batch directory (``summary.parquet``)

    Returns
    -------
    ReportSource

    Raises
    ------
    InputFileError
        the directory is missing, is neither kind, has no evaluated estimator output, or one of
        its documents is unreadable (the message names the directory or file)
    """
    path = Path(path)
    if not path.is_dir():
        raise InputFileError(f"{path}: report source not found (expected a run directory or a "
                             f"batch directory)")
    if (path / SUMMARY_FILE).is_file():
        return _load_batch(path)
    if (path / SCENARIO_FILE).is_file():
        return _load_single(path)
    raise InputFileError(
        f"{path}: neither a run directory ({SCENARIO_FILE} plus an estimator output holding "
        f"{METRICS_FILE}) nor a batch directory ({SUMMARY_FILE})")


# ---------------------------------------------------------------------------------------------
# grouping
# ---------------------------------------------------------------------------------------------


def format_param(value: Any) -> str:
    """A parameter value for labels: numbers without trailing zeros."""
    if isinstance(value, float):
        return f"{value:g}"
    return str(value)


def short_name(key: str) -> str:
    """The name of a parameter in labels: ``μ_FA`` for ``clutter.false_alarm_mean``, ..."""
    return _SHORT.get(key, key)


def param_label(params: Mapping[str, Any]) -> str:
    """``"μ_FA=0.5, p_d=0.9"`` for labels ("" when empty)."""
    return ", ".join(f"{short_name(k)}={format_param(v)}" for k, v in params.items())


def varying_keys(runs: Sequence[RunRecord], keys: Sequence[str]) -> list[str]:
    """The parameter keys taking more than one value among ``runs`` (in ``keys`` order)."""
    out = []
    for key in keys:
        values = {repr(r.params.get(key)) for r in runs}
        if len(values) > 1:
            out.append(key)
    return out


def _sort_value(value: Any) -> tuple:
    return (0, float(value), "") if isinstance(value, (int, float)) else (1, 0.0, str(value))


def group_runs(runs: Sequence[RunRecord], keys: Sequence[str],
               max_groups: int | None = None) -> tuple[list[RunGroup], list[str]]:
    """Group runs that differ only in their seed (per experiment, method and the parameters
    that vary within the experiment).

    Parameters
    ----------
    runs : records (any experiments)
    keys : the swept parameter keys to consider
    max_groups : when grouping by the varying parameters gives more groups than this, the
        parameters are pooled and the groups are per (experiment, method) only

    Returns
    -------
    groups : list of RunGroup, sorted by experiment, method and parameter values
    pooled : list of str, the varying keys pooled for ``max_groups`` (in ``keys`` order)
    """
    by_exp: dict[str, list[RunRecord]] = {}
    for r in runs:
        by_exp.setdefault(r.experiment, []).append(r)
    split = {e: varying_keys(rs, keys) for e, rs in by_exp.items()}

    def build(split_keys: Mapping[str, list[str]]) -> list[RunGroup]:
        buckets: dict[tuple, list[RunRecord]] = {}
        for r in runs:
            kp = tuple((k, r.params.get(k)) for k in split_keys[r.experiment])
            buckets.setdefault((r.experiment, r.method, kp), []).append(r)
        several = len(by_exp) > 1
        groups = []
        for (exp, method, kp), members in buckets.items():
            params = dict(kp)
            text = ", ".join(t for t in (param_label(params), exp if several else "") if t)
            label = f"{method} ({text})" if text else method
            groups.append(RunGroup(label, exp, method, params, tuple(members)))
        groups.sort(key=lambda g: (g.experiment, g.method,
                                   tuple(_sort_value(v) for v in g.params.values())))
        return groups

    groups = build(split)
    if max_groups is not None and len(groups) > max_groups:
        pooled = [k for k in keys if any(k in ks for ks in split.values())]
        return build({e: [] for e in by_exp}), pooled
    return groups, []
