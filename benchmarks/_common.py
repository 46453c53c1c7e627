"""Shared helpers of the benchmark scripts: thread pinning, timing, statistics, JSON output.

Import this module BEFORE numpy (directly or through tcse_sumo): :func:`single_thread_env`
runs at import time and sets the BLAS / OpenMP thread variables to 1, which only has an effect
before numpy (and its BLAS) is loaded.
"""

from __future__ import annotations

import os

_THREAD_VARS = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS",
                "NUMEXPR_NUM_THREADS", "VECLIB_MAXIMUM_THREADS")


def single_thread_env() -> dict[str, str]:
    """Force single-threaded BLAS / OpenMP (must run before numpy is imported)."""
    for var in _THREAD_VARS:
        os.environ[var] = "1"
    return {var: os.environ[var] for var in _THREAD_VARS}


THREAD_ENV = single_thread_env()

import datetime as _dt  # noqa: E402
import json  # noqa: E402
import logging  # noqa: E402
import platform  # noqa: E402
import statistics  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from importlib import metadata  # noqa: E402

import numpy as np  # noqa: E402

log = logging.getLogger("bench")


def setup_logging(verbose: bool = False) -> None:
    """Log to stderr (stdout carries only the JSON document)."""
    logging.basicConfig(
        level=logging.DEBUG if verbose else logging.INFO, stream=sys.stderr,
        format="%(asctime)s %(name)s %(levelname)s %(message)s", datefmt="%H:%M:%S",
    )
    for noisy in ("trimesh", "tcse_sumo"):
        logging.getLogger(noisy).setLevel(logging.WARNING)


def pin_to_one_cpu() -> int | None:
    """Restrict this process (and threads it starts later) to one CPU; returns it (None: n/a)."""
    if not hasattr(os, "sched_setaffinity"):
        return None
    cpus = sorted(os.sched_getaffinity(0))
    cpu = cpus[-1]
    os.sched_setaffinity(0, {cpu})
    return cpu


def _version(dist: str) -> str | None:
    try:
        return metadata.version(dist)
    except metadata.PackageNotFoundError:
        return None


def _cpu_model() -> str:
    try:
        with open("/proc/cpuinfo") as fh:
            for line in fh:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def _blas_info() -> dict:
    """numpy's BLAS build (and its live thread pools when threadpoolctl is installed)."""
    info: dict = {}
    try:
        blas = np.__config__.CONFIG["Build Dependencies"]["blas"]
        info["numpy_blas"] = f"{blas.get('name')} {blas.get('version')}"
    except Exception:  # noqa: BLE001 - numpy < 2 has no CONFIG
        pass
    try:
        from threadpoolctl import threadpool_info
    except ImportError:
        return info
    info["threadpools"] = [
        {k: d.get(k) for k in ("user_api", "internal_api", "num_threads", "version")}
        for d in threadpool_info()
    ]
    return info


def machine_info(pinned_cpu: int | None = None) -> dict:
    """CPU, core count, affinity, thread settings and the versions that matter."""
    affinity = sorted(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else None
    return {
        "date": _dt.datetime.now().astimezone().isoformat(timespec="seconds"),
        "cpu_model": _cpu_model(),
        "cpu_count": os.cpu_count(),
        "affinity": affinity,
        "pinned_cpu": pinned_cpu,
        "platform": platform.platform(),
        "python": platform.python_version(),
        "load_average_1_5_15min": list(os.getloadavg()) if hasattr(os, "getloadavg") else None,
        "thread_env": THREAD_ENV,
        "blas": _blas_info(),
        "versions": {
            name: _version(name)
            for name in ("numpy", "embreex", "trimesh", "libsumo", "pyarrow", "tcse_sumo")
        },
    }


class Stopwatch:
    """``with Stopwatch() as sw: ...`` -> ``sw.wall`` and ``sw.cpu`` [s]."""

    def __enter__(self) -> "Stopwatch":
        self._w, self._c = time.perf_counter(), time.process_time()
        return self

    def __exit__(self, *exc) -> None:
        self.wall = time.perf_counter() - self._w
        self.cpu = time.process_time() - self._c


def median(values) -> float:
    return float(statistics.median(values))


def summary(values) -> dict:
    """Median, min, max and count of repeated measurements."""
    values = [float(v) for v in values]
    return {"median": median(values), "min": min(values), "max": max(values), "n": len(values)}


def share_hist(counts: np.ndarray, top: int = 5) -> dict[str, float]:
    """Share of items with 0, 1, ..., top-1 and ``top``+ (given per-item counts)."""
    counts = np.asarray(counts, dtype=np.int64)
    n = max(counts.size, 1)
    out = {str(k): float(np.count_nonzero(counts == k)) / n for k in range(top)}
    out[f"{top}+"] = float(np.count_nonzero(counts >= top)) / n
    return out


def hist_dict_shares(hist: dict, top: int = 5) -> dict[str, float]:
    """The same shares from a {count: number of items} mapping (SimulationResult style)."""
    total = max(sum(int(v) for v in hist.values()), 1)
    out = {str(k): 0.0 for k in range(top)}
    out[f"{top}+"] = 0.0
    for k, v in hist.items():
        k = int(k)
        out[str(k) if k < top else f"{top}+"] += int(v) / total
    return out


def rounded(obj, digits: int = 4):
    """Round floats recursively to ``digits`` significant digits (readable JSON)."""
    if isinstance(obj, float):
        if obj == 0 or not np.isfinite(obj):
            return obj
        return float(f"{obj:.{digits}g}")
    if isinstance(obj, dict):
        return {k: rounded(v, digits) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [rounded(v, digits) for v in obj]
    if isinstance(obj, np.generic):
        return rounded(obj.item(), digits)
    return obj


def emit(doc: dict) -> None:
    """Print THE JSON document of a benchmark to stdout."""
    json.dump(rounded(doc), sys.stdout, indent=2)
    sys.stdout.write("\n")
    sys.stdout.flush()
