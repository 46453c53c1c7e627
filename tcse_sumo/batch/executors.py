"""Where runs execute: a local pool of run processes, or a Dask distributed cluster.

Both submit the same function, :func:`~tcse_sumo.batch.worker.run_isolated`, which starts one
fresh process per run; so the same seeds give identical metrics whichever executor runs them.
"""

from __future__ import annotations

import logging
import traceback
import uuid
from collections.abc import Iterable, Iterator
from concurrent.futures import ThreadPoolExecutor, as_completed
from typing import Any

from ..errors import ConfigError, DependencyError
from .store import BatchStore
from .sweep import RunSpec
from .worker import failure_record, interrupt_runs, run_isolated

__all__ = ["Executor", "LocalExecutor", "DaskExecutor", "make_executor", "check_workers"]

log = logging.getLogger(__name__)

#: how long to try reaching a Dask scheduler [s]
CONNECT_TIMEOUT_S = 20.0


def check_workers(workers: object) -> int:
    """``workers`` (``--workers``) as a positive int, else a ConfigError naming the value."""
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise ConfigError(f"--workers (workers) must be an integer >= 1, got {workers!r}")
    return workers


def _lost(spec: RunSpec, batch_dir: str, exc: BaseException) -> dict[str, Any]:
    """The record of a run whose task raised instead of returning a record (the run process
    could not be started, a Dask worker was lost, ...): recorded as failed, the batch goes on."""
    tb = "".join(traceback.format_exception(type(exc), exc, exc.__traceback__))
    log.error("run %s: its task raised %s: %s", spec.run_id, type(exc).__name__, exc)
    record = failure_record(spec, f"the run's task raised {type(exc).__name__}: {exc}", tb)
    return BatchStore(batch_dir).record_failure(spec.run_id, record)


class Executor:
    """Runs specs and yields their records as they finish (in completion order)."""

    description = "executor"

    def run(self, specs: Iterable[RunSpec], batch_dir: str) -> Iterator[dict[str, Any]]:
        raise NotImplementedError

    def close(self) -> None:
        """Release the executor's resources."""

    def __enter__(self) -> "Executor":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


class LocalExecutor(Executor):
    """``workers`` run processes at a time on this machine."""

    def __init__(self, workers: int = 1) -> None:
        self.workers = check_workers(workers)
        self.description = f"local pool, {workers} worker process(es)"

    def run(self, specs: Iterable[RunSpec], batch_dir: str) -> Iterator[dict[str, Any]]:
        # threads only wait: each run is its own process (run_isolated)
        with ThreadPoolExecutor(max_workers=self.workers, thread_name_prefix="tcse-run") as pool:
            futures = {pool.submit(run_isolated, s.to_json(), batch_dir): s for s in specs}
            finished = False
            try:
                for fut in as_completed(futures):
                    try:
                        record = fut.result()
                    except Exception as exc:  # noqa: BLE001 - isolate it like a failed run
                        record = _lost(futures[fut], batch_dir, exc)
                    yield record
                finished = True
            finally:
                for fut in futures:
                    fut.cancel()
                if not finished:  # Ctrl-C, or the caller stopped: stop the running runs too,
                    # rather than wait for them (they stay pending: no failure record)
                    n = interrupt_runs(batch_dir)
                    if n:
                        log.warning("interrupting %d running run process(es)", n)


class DaskExecutor(Executor):
    """A Dask distributed cluster: an existing scheduler (``tcp://HOST:PORT``), or a
    ``LocalCluster`` of ``workers`` single-threaded worker processes started for the batch.

    The batch directory must be visible at the same path on every worker (a shared file
    system); each Dask task starts one run process there.
    """

    def __init__(self, scheduler: str | None = None, workers: int = 1) -> None:
        try:
            from dask.distributed import Client, LocalCluster
        except ImportError:
            raise DependencyError(
                "the Dask executor needs dask[distributed]: pip install 'tcse_sumo[dask]'"
            ) from None
        self._cluster = None
        if scheduler is None:
            check_workers(workers)  # a LocalCluster of 0 workers would wait forever
            self._cluster = LocalCluster(n_workers=workers, threads_per_worker=1,
                                         processes=True, dashboard_address=None)
            self._client = Client(self._cluster)
            self.description = f"Dask LocalCluster, {workers} worker(s)"
        else:
            try:
                self._client = Client(scheduler, timeout=f"{CONNECT_TIMEOUT_S}s")
            except (OSError, TimeoutError, ValueError) as exc:  # ValueError: a bad address
                raise ConfigError(f"--scheduler {scheduler!r}: cannot reach the Dask "
                                  f"scheduler: {exc}") from None
            self.description = f"Dask scheduler {scheduler}"

    def run(self, specs: Iterable[RunSpec], batch_dir: str) -> Iterator[dict[str, Any]]:
        from dask.distributed import as_completed as dask_completed

        # keys unique per submission: a scheduler shared by several batches (or clients) of
        # the same sweep must not hand one batch the task (and the directory) of another
        token = uuid.uuid4().hex[:12]
        futures = {self._client.submit(run_isolated, s.to_json(), batch_dir, pure=False,
                                       key=f"tcse-run-{s.run_id}-{token}"): s for s in specs}
        if not futures:
            return
        try:
            for fut in dask_completed(list(futures)):
                try:
                    record = fut.result()
                except Exception as exc:  # noqa: BLE001 - e.g. KilledWorker: isolate it
                    record = _lost(futures[fut], batch_dir, exc)
                yield record
        finally:
            for fut in futures:
                fut.cancel()
            futures.clear()

    def close(self) -> None:
        """Close the client, then the LocalCluster (if the batch started one) in any case."""
        try:
            self._client.close()
        finally:
            if self._cluster is not None:
                self._cluster.close()


def make_executor(workers: int = 1, scheduler: str | None = None,
                  cluster: str | None = None) -> Executor:
    """The executor of ``tcse-sumo batch``: local pool (default), ``--scheduler ADDRESS`` or
    ``--cluster local``."""
    if scheduler is not None and cluster is not None:
        raise ConfigError("give either --scheduler or --cluster, not both")
    if cluster is not None:
        if cluster != "local":
            raise ConfigError(f"--cluster must be 'local', got {cluster!r}")
        return DaskExecutor(None, workers)
    if scheduler is not None:
        return DaskExecutor(scheduler)
    return LocalExecutor(workers)
