"""One batch run, executed in its own process.

libsumo holds one simulation per process, and a fresh process per run also gives every run
the same single-threaded numerical environment whichever executor started it: that is why
both executors (the local pool and Dask) call :func:`run_isolated`, which starts
``python -m tcse_sumo.batch.worker`` for the run and returns its record. The child runs
:func:`execute_run`: simulate + estimate in lockstep + evaluate into a private folder, then
rename it into ``runs/`` (see :mod:`tcse_sumo.batch.store`).
"""

from __future__ import annotations

import argparse
import datetime as dt
import json
import logging
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
import traceback
from pathlib import Path
from typing import Any

from .. import __version__
from ..configtools import clean_json
from .store import BatchStore, atomic_write_text
from .sweep import RunSpec

__all__ = ["THREAD_ENV", "INTERRUPTED", "execute_run", "run_isolated", "interrupt_runs",
           "failure_record"]

log = logging.getLogger(__name__)

#: environment of every run process: single-threaded BLAS / OpenMP (one run per core, and
#: bit-identical results whichever machine or executor runs it)
THREAD_ENV = {var: "1" for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS",
                                    "NUMEXPR_NUM_THREADS", "VECLIB_MAXIMUM_THREADS")}

#: status of a record whose run process was interrupted (SIGINT/SIGTERM): not a failure, no
#: failure record written, the run stays pending
INTERRUPTED = "interrupted"
_INTERRUPTED = (-signal.SIGINT, -signal.SIGTERM)


def _code_path() -> str:
    """The run process's PYTHONPATH: this tcse_sumo's tree first, so that it runs the code the
    batch runs (whatever the current directory or the installed package)."""
    rest = os.environ.get("PYTHONPATH")
    return os.pathsep.join([str(Path(__file__).resolve().parents[2]), *([rest] if rest else [])])


#: tables dropped from a run folder when the sweep says ``keep_tables = false``
_BULKY = ("measurements", "odometry", "truth/paths")


def _now() -> str:
    return dt.datetime.now(dt.timezone.utc).isoformat(timespec="seconds")


def _identity(spec: RunSpec, status: str) -> dict[str, Any]:
    """The fields a run's record (``run.json`` or ``failed/<run_id>.json``) starts with."""
    return {
        "run_id": spec.run_id, "experiment": spec.experiment, "status": status,
        "params": dict(spec.params), "method": spec.method, "seed": spec.seed,
        "seconds": spec.seconds, "skip_vehicles": spec.skip_vehicles,
        "scenario": spec.scenario_name,
    }


def _provenance(started: str, wall_s: float, cpu_s: float) -> dict[str, Any]:
    """Where and when a record was made (``wall_s`` in s; ``cpu_s``: the CPU seconds of the run
    process so far, its start and imports included, what the run cost on a shared machine,
    where ``wall_s`` also counts the waits for a core; NaN in a record the batch writes for a
    run process that failed or timed out)."""
    return {"started_utc": started, "wall_s": wall_s, "cpu_s": cpu_s,
            "host": socket.gethostname(), "pid": os.getpid(), "tcse_sumo_version": __version__}


def failure_record(spec: RunSpec, error: str, tb: str = "", log_tail: str = "",
                   started: str | None = None, wall_s: float = float("nan"),
                   cpu_s: float = float("nan")) -> dict[str, Any]:
    """The ``failed/<run_id>.json`` document of a run (``wall_s``: time until it failed [s];
    ``cpu_s``: the run process's CPU seconds, NaN when the batch writes it for the process)."""
    return {**_identity(spec, "failed"), "error": error, "traceback": tb, "log_tail": log_tail,
            **_provenance(started or _now(), wall_s, cpu_s)}


def execute_run(spec: RunSpec, batch_dir: str | Path) -> dict[str, Any]:
    """Execute one run in this process and commit it; never raises for a failing run.

    Returns
    -------
    the run's record: ``run.json`` (status ``complete``) or the failure record (``failed``);
    ``committed`` is False when another process had already completed the run
    """
    from ..evaluation import summary_row
    from ..pipeline import run_scenario

    store = BatchStore(batch_dir)
    if (store.runs_dir / spec.run_id / "run.json").is_file():
        return {**store.read_record(spec.run_id), "committed": False}
    partial = store.new_partial(spec.run_id)
    handler = logging.FileHandler(partial / "log.txt", encoding="utf-8")
    handler.setFormatter(logging.Formatter("%(asctime)s %(levelname)s %(name)s: %(message)s"))
    root = logging.getLogger()
    root.addHandler(handler)
    old_level = root.level
    root.setLevel(logging.INFO)
    started, t0 = _now(), time.perf_counter()
    try:
        log.info("run %s: %s", spec.run_id, json.dumps(spec.to_json()))
        config = spec.config()
        # the partial folder is this run's own (it holds log.txt): written in place, it is
        # renamed into runs/ when complete (BatchStore.commit)
        result = run_scenario(config, partial, method=spec.method, seconds=spec.seconds,
                              seed=spec.seed, skip_vehicles=spec.skip_vehicles, staged=False)
        import tomli_w

        (partial / "config.toml").write_text(tomli_w.dumps(config.to_dict()), encoding="utf-8")
        if not spec.keep_tables:
            for stem in _BULKY:
                for ext in ("parquet", "csv"):
                    (partial / f"{stem}.{ext}").unlink(missing_ok=True)
        simulation = result.simulation.to_dict()
        simulation.pop("run_dir", None)
        record = {
            **_identity(spec, "complete"), "overrides": dict(spec.overrides),
            "simulation": simulation,
            "metrics": summary_row(result.metrics.to_dict(), simulation),
            **_provenance(started, time.perf_counter() - t0, time.process_time()),
        }
        log.info("run %s complete in %.1f s", spec.run_id, record["wall_s"])
        handler.flush()
        atomic_write_text(partial / "run.json", json.dumps(clean_json(record), indent=1) + "\n")
        root.removeHandler(handler)
        handler.close()
        committed = store.commit(partial, spec.run_id)
        return {**record, "committed": committed}
    except Exception as exc:  # noqa: BLE001 - a failing run is recorded, the batch goes on
        tb = traceback.format_exc()
        log.error("run %s failed: %s", spec.run_id, exc)
        handler.flush()
        try:
            tail = "".join((partial / "log.txt").read_text(encoding="utf-8").splitlines(True)[-40:])
        except OSError:
            tail = ""
        record = failure_record(spec, f"{type(exc).__name__}: {exc}", tb, tail, started,
                                time.perf_counter() - t0, time.process_time())
        return store.record_failure(spec.run_id, record)
    finally:
        root.removeHandler(handler)
        handler.close()
        root.setLevel(old_level)
        if partial.exists():
            shutil.rmtree(partial, ignore_errors=True)


#: run processes started by this process and still running: Popen -> batch directory
_LIVE: dict[subprocess.Popen, str] = {}
_LIVE_LOCK = threading.Lock()


def _run_process(cmd: list[str], payload: str, env: dict[str, str],
                 timeout: float | None, batch_dir: str) -> tuple[int, str, str]:
    """Run one run process to its end; returns (exit code, stdout, stderr).

    The process is registered for :func:`interrupt_runs` while it runs; on a timeout it is
    killed and :class:`subprocess.TimeoutExpired` raised (as :func:`subprocess.run` does).
    """
    proc = subprocess.Popen(cmd, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=env)
    with _LIVE_LOCK:
        _LIVE[proc] = str(batch_dir)
    try:
        try:
            out, err = proc.communicate(payload, timeout=timeout)
        except BaseException:  # the timeout, or this thread's process being interrupted
            proc.kill()
            proc.communicate()
            raise
        return proc.returncode, out or "", err or ""
    finally:
        with _LIVE_LOCK:
            _LIVE.pop(proc, None)


def interrupt_runs(batch_dir: str, sig: int = signal.SIGINT) -> int:
    """Send ``sig`` to the run processes this process started for ``batch_dir`` and that still
    run (they exit without a record: status ``interrupted``); returns how many."""
    with _LIVE_LOCK:
        procs = [p for p, d in _LIVE.items() if d == str(batch_dir)]
    sent = 0
    for proc in procs:
        if proc.poll() is None:
            try:
                proc.send_signal(sig)
                sent += 1
            except ProcessLookupError:
                pass
    return sent


def run_isolated(spec_doc: dict[str, Any], batch_dir: str) -> dict[str, Any]:
    """Execute one run in a fresh Python process and return its record.

    Parameters
    ----------
    spec_doc : :meth:`RunSpec.to_json` of the run
    batch_dir : the batch directory (on a cluster: a path every worker sees)

    A child that dies without a record (crash, kill, timeout) is recorded as failed here,
    unless it was interrupted (exit by SIGINT or SIGTERM: status ``interrupted``, nothing
    recorded) or the run is complete on disk anyway (its ``run.json`` is returned).
    """
    spec = RunSpec.from_json(spec_doc)
    store = BatchStore(batch_dir)
    env = {**os.environ, **THREAD_ENV, "PYTHONPATH": _code_path()}
    started, t0 = _now(), time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="tcse-run-") as tmp:
        record_path = Path(tmp) / "record.json"
        # -P: not the current directory first (a tcse_sumo folder there would run instead)
        cmd = [sys.executable, "-P", "-m", "tcse_sumo.batch.worker", "--record",
               str(record_path)]
        payload = json.dumps({"spec": spec_doc, "batch_dir": str(batch_dir)})
        try:
            returncode, stdout, stderr = _run_process(cmd, payload, env, spec.timeout_s or None,
                                                      str(batch_dir))
        except subprocess.TimeoutExpired:
            record = failure_record(spec, f"timed out after {spec.timeout_s:g} s "
                                    "(run_timeout_s)", started=started,
                                    wall_s=time.perf_counter() - t0)
            return store.record_failure(spec.run_id, record)
        if record_path.is_file():
            return json.loads(record_path.read_text(encoding="utf-8"))
        if returncode in _INTERRUPTED:
            # Ctrl-C (the terminal signals the whole process group) or a polite stop: not the
            # run's fault, so no failure record; the run stays pending for the next batch
            log.warning("run %s interrupted (exit code %d)", spec.run_id, returncode)
            if (store.runs_dir / spec.run_id / "run.json").is_file():
                return {**store.read_record(spec.run_id), "committed": False}
            return {"run_id": spec.run_id, "experiment": spec.experiment,
                    "status": INTERRUPTED, "returncode": returncode}
        tail = "\n".join((stderr + stdout).splitlines()[-40:])
        record = failure_record(spec, f"run process exited with code {returncode} and no "
                                "record", log_tail=tail, started=started,
                                wall_s=time.perf_counter() - t0)
        return store.record_failure(spec.run_id, record)


def main(argv: list[str] | None = None) -> int:
    """Entry of the run process: reads ``{"spec", "batch_dir"}`` JSON from stdin."""
    p = argparse.ArgumentParser(prog="python -m tcse_sumo.batch.worker")
    p.add_argument("--record", type=Path, required=True, help="where to write the run's record")
    args = p.parse_args(argv)
    # the batch stops its run processes with SIGINT (:func:`interrupt_runs`); a batch started
    # as a shell's background job hands them SIGINT ignored, so take it back
    signal.signal(signal.SIGINT, signal.default_int_handler)
    logging.basicConfig(level=logging.WARNING, format="%(levelname)s %(name)s: %(message)s")
    doc = json.loads(sys.stdin.read())
    record = execute_run(RunSpec.from_json(doc["spec"]), doc["batch_dir"])
    atomic_write_text(args.record, json.dumps(clean_json(record)) + "\n")
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
