"""Batches of runs: sweep files, local or Dask execution, atomic and resumable run folders.

- :mod:`.sweep` parses a sweep TOML into :class:`RunSpec` s (the product of its axes);
- :mod:`.store` is the batch directory (complete runs renamed into place atomically);
- :mod:`.worker` executes one run in its own process;
- :mod:`.executors` run them on a local pool or a Dask cluster;
- :mod:`.runner` ties it together: :func:`run_batch` (resume, failures, summary, progress);
- :mod:`.presets` names the shipped sweeps behind ``tcse-sumo reproduce``.
"""

from .executors import DaskExecutor, Executor, LocalExecutor, make_executor
from .runner import BatchResult, plan, run_batch, summary_rows, write_summary
from .store import BatchBusyError, BatchStore
from .sweep import Experiment, RunSpec, Sweep, load_sweep, parse_sweep

__all__ = [
    "BatchResult", "BatchBusyError", "BatchStore", "DaskExecutor", "Executor", "Experiment",
    "LocalExecutor", "RunSpec", "Sweep", "load_sweep", "make_executor", "parse_sweep", "plan",
    "run_batch", "summary_rows", "write_summary",
]
