"""Where runs execute: a local pool of run processes, or a Dask distributed cluster.

Both submit the same function, :func:`~tcse_sumo.batch.worker.run_isolated`, which starts one
fresh process per run; so the same seeds give identical metrics whichever executor runs them.
"""

from __future__ import annotations

import logging
from collections.abc import Iterable, Iterator
from concurrent.futures import ThreadPoolExecutor, as_completed
from typing import Any

from ..errors import ConfigError, DependencyError
from .sweep import RunSpec
from .worker import run_isolated

__all__ = ["Executor", "LocalExecutor", "DaskExecutor", "make_executor"]

log = logging.getLogger(__name__)

#: how long to try reaching a Dask scheduler [s]
CONNECT_TIMEOUT_S = 20.0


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
        if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
            raise ConfigError(f"workers must be an integer >= 1, got {workers!r}")
        self.workers = workers
        self.description = f"local pool, {workers} worker process(es)"

    def run(self, specs: Iterable[RunSpec], batch_dir: str) -> Iterator[dict[str, Any]]:
        # threads only wait: each run is its own process (run_isolated)
        with ThreadPoolExecutor(max_workers=self.workers, thread_name_prefix="tcse-run") as pool:
            futures = [pool.submit(run_isolated, s.to_json(), batch_dir) for s in specs]
            try:
                for fut in as_completed(futures):
                    yield fut.result()
            finally:
                for fut in futures:
                    fut.cancel()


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
            self._cluster = LocalCluster(n_workers=workers, threads_per_worker=1,
                                         processes=True, dashboard_address=None)
            self._client = Client(self._cluster)
            self.description = f"Dask LocalCluster, {workers} worker(s)"
        else:
            try:
                self._client = Client(scheduler, timeout=f"{CONNECT_TIMEOUT_S}s")
            except (OSError, TimeoutError) as exc:
                raise ConfigError(f"cannot reach the Dask scheduler {scheduler!r}: {exc}") from None
            self.description = f"Dask scheduler {scheduler}"

    def run(self, specs: Iterable[RunSpec], batch_dir: str) -> Iterator[dict[str, Any]]:
        from dask.distributed import as_completed as dask_completed

        futures = [self._client.submit(run_isolated, s.to_json(), batch_dir, pure=False,
                                       key=f"tcse-run-{s.run_id}") for s in specs]
        if not futures:
            return
        try:
            for fut in dask_completed(futures):
                yield fut.result()
        finally:
            for fut in futures:
                fut.cancel()

    def close(self) -> None:
        self._client.close()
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
