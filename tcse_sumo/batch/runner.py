"""``run_batch``: execute a sweep into a batch directory, resumably, and write its summary."""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .executors import Executor, check_workers, make_executor
from .store import BatchStore, atomic_write_text
from .sweep import RunSpec, Sweep, load_sweep
from .worker import INTERRUPTED

__all__ = ["BatchResult", "run_batch", "summary_rows", "write_summary", "plan"]

log = logging.getLogger(__name__)

#: seconds between rewrites of summary.parquet while a batch runs
SUMMARY_EVERY_S = 10.0


@dataclass(frozen=True)
class BatchResult:
    """What :func:`run_batch` did.

    Attributes
    ----------
    out_dir : the batch directory
    planned : runs in the sweep
    complete, failed : runs in each state at the end
    skipped : runs not executed because they were already done when the command started:
        complete, or failed (unless ``retry_failed``)
    executed : runs this command executed (an interrupted run is not counted: it stays
        pending)
    summary : path of ``summary.parquet``
    wall_s : wall-clock time [s]
    executor : description of the executor used
    """

    out_dir: Path
    planned: int
    complete: int
    failed: int
    skipped: int
    executed: int
    summary: Path
    wall_s: float
    executor: str

    @property
    def runs_per_hour(self) -> float:
        return 3600.0 * self.executed / self.wall_s if self.wall_s > 0 else float("nan")


def plan(sweep: Sweep, store: BatchStore, retry_failed: bool = False) -> list[RunSpec]:
    """The runs still to execute: not complete, and not failed unless ``retry_failed``."""
    done = store.complete_ids()
    failed = set() if retry_failed else store.failed_ids()
    return [r for r in sweep.runs if r.run_id not in done and r.run_id not in failed]


def _param_value(value: Any) -> Any:
    if isinstance(value, bool):
        return str(value).lower()
    return value


def summary_rows(sweep: Sweep, records: dict[str, dict[str, Any]]) -> list[dict[str, Any]]:
    """One row per planned run: identity, swept parameters, status, metrics, error."""
    params = [k for k in sweep.param_keys if k not in ("method", "seed")]
    metric_keys: list[str] = []
    for rec in records.values():
        metric_keys += [k for k in (rec.get("metrics") or {}) if k not in metric_keys]
    rows = []
    for spec in sweep.runs:
        rec = records.get(spec.run_id, {})
        row: dict[str, Any] = {
            "run_id": spec.run_id, "experiment": spec.experiment,
            "status": rec.get("status", "pending"), "scenario": spec.scenario_name,
            "method": spec.method, "seed": spec.seed, "seconds": spec.seconds,
            "skip_vehicles": spec.skip_vehicles,
        }
        overrides = dict(spec.overrides)
        for key in params:
            if key in row:  # a run setting swept like a parameter (seconds, skip_vehicles):
                continue    # its column holds the run's value whether or not it was swept
            row[key] = _param_value(spec.params.get(key, overrides.get(key)))
        metrics = rec.get("metrics") or {}
        for key in (k for k in metric_keys if k not in row):
            value = metrics.get(key)
            row[key] = float("nan") if value is None else float(value)
        wall = rec.get("wall_s")
        row["run_wall_s"] = float("nan") if wall is None else float(wall)
        row["error"] = rec.get("error", "") if rec.get("status") == "failed" else ""
        rows.append(row)
    return rows


def write_summary(path: Path, rows: list[dict[str, Any]]) -> Path:
    """Write ``summary.parquet`` atomically (numeric parameter columns as float64)."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    columns: dict[str, list] = {}
    for row in rows:
        for key in row:
            columns.setdefault(key, [])
    for key in columns:
        values = [row.get(key) for row in rows]
        if all(v is None or (isinstance(v, (int, float)) and not isinstance(v, bool))
               for v in values):
            columns[key] = [float("nan") if v is None else float(v) for v in values] \
                if key not in ("seed", "skip_vehicles") else [int(v) for v in values]
        else:
            columns[key] = ["" if v is None else str(v) for v in values]
    table = pa.table(columns) if columns else pa.table({"run_id": pa.array([], pa.string())})
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp")
    pq.write_table(table, tmp)
    tmp.replace(path)
    return path


def run_batch(
    sweep: Sweep | str | Path,
    out_dir: str | Path,
    workers: int = 1,
    scheduler: str | None = None,
    cluster: str | None = None,
    retry_failed: bool = False,
    progress: bool = False,
    executor: Executor | None = None,
) -> BatchResult:
    """Execute every run of a sweep that is not complete yet; resumable and failure-isolated.

    Parameters
    ----------
    sweep : a :class:`Sweep` or a sweep TOML path
    out_dir : the batch directory (created)
    workers : run processes at a time (local pool, or the LocalCluster's workers)
    scheduler : a Dask scheduler address (``tcp://HOST:PORT``) to run on instead
    cluster : ``"local"`` to start a Dask LocalCluster for the batch
    retry_failed : execute failed runs again (otherwise they are skipped)
    progress : show a progress bar over runs (with ETA)
    executor : an executor to use instead of building one from the arguments above
    """
    if not isinstance(sweep, Sweep):
        sweep = load_sweep(sweep)
    if executor is None and scheduler is None:
        check_workers(workers)  # also when nothing is left to run: a bad value is an error
    store = BatchStore(out_dir)
    t0 = time.perf_counter()
    store.lock()
    try:
        removed = store.clean_partial()
        if removed:
            log.info("removed %d partial run(s) left by a killed batch", removed)
        stale = store.clean_stale_failures()
        if stale:
            log.info("removed %d failure record(s) of runs completed since", stale)
        if sweep.text:
            atomic_write_text(store.root / "sweep.toml", sweep.text)
        todo = plan(sweep, store, retry_failed)
        planned_ids = {r.run_id for r in sweep.runs}
        # failed runs to retry keep their failure record until their new result arrives
        records = {rid: store.read_record(rid)
                   for rid in (store.complete_ids() | store.failed_ids()) & planned_ids}
        skipped = len(sweep.runs) - len(todo)
        write_summary(store.summary_path, summary_rows(sweep, records))
        log.info("%s: %d runs planned, %d already done, %d to run", sweep.name,
                 len(sweep.runs), skipped, len(todo))
        own = executor is None
        if todo and own:
            executor = make_executor(workers, scheduler, cluster)
        bar = None
        if progress:
            from tqdm import tqdm

            bar = tqdm(total=len(sweep.runs), initial=skipped, unit="run", desc=sweep.name,
                       dynamic_ncols=True)
        executed, last_write = 0, time.monotonic()
        waiting = {r.run_id for r in todo}  # a retried run's old failure is not counted
        try:
            if todo:
                for record in executor.run(todo, str(store.root)):
                    if record.get("status") == INTERRUPTED:
                        continue  # stays as it was (pending, or failed when retried)
                    records[record["run_id"]] = record
                    waiting.discard(record["run_id"])
                    executed += 1
                    if record.get("status") == "failed":
                        log.warning("run %s failed: %s", record["run_id"], record.get("error"))
                    if bar is not None:
                        n_failed = sum(r.get("status") == "failed"
                                       for rid, r in records.items() if rid not in waiting)
                        bar.set_postfix(failed=n_failed, refresh=False)
                        bar.update(1)
                    if time.monotonic() - last_write > SUMMARY_EVERY_S:
                        write_summary(store.summary_path, summary_rows(sweep, records))
                        last_write = time.monotonic()
        finally:
            if bar is not None:
                bar.close()
            if own and executor is not None:
                executor.close()
            write_summary(store.summary_path, summary_rows(sweep, records))
            # runs on other hosts may still be writing (Dask tasks outlive an interrupt)
            store.clean_partial(other_hosts=False)
    finally:
        store.unlock()
    statuses = [records.get(r.run_id, {}).get("status") for r in sweep.runs]
    return BatchResult(
        out_dir=store.root, planned=len(sweep.runs), complete=statuses.count("complete"),
        failed=statuses.count("failed"), skipped=skipped, executed=executed,
        summary=store.summary_path, wall_s=time.perf_counter() - t0,
        executor=executor.description if executor is not None else "none (nothing to run)",
    )
