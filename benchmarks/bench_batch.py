"""Batch execution: throughput of 1 vs 2 workers, executor equivalence, kill -9 and resume.

Prints ONE JSON document to stdout (log on stderr). Usage::

    python benchmarks/bench_batch.py            # ~4-6 min on 2 cores
    python benchmarks/bench_batch.py --quick    # smoke check

Measured on a sweep of equal runs (``--runs`` coop-slam runs of ``--seconds`` simulated s on
paper_road, differing only in their seed):

* **scaling**: the whole batch with the local pool at 1 and at 2 workers, one after the other
  (each a fresh batch directory); throughput = runs / wall s; target: 2 workers >= 1.8x.
  Measure on an otherwise idle machine: the other core is the second worker.
* **executors**: the same sweep on a Dask LocalCluster (2 workers); its per-run metrics and
  estimates must equal the pool's, bit for bit.
* **kill and resume**: ``--kills`` trials; each starts ``tcse-sumo batch`` on a fresh
  directory, kills it with SIGKILL at a uniformly random moment of its expected duration, and
  resumes with the same command until done (killing again at random while runs remain, up to 5
  kills per trial). Kills alternate between the batch process alone (its running run process
  is orphaned and finishes on its own) and its whole process group (the run is killed mid-write).
  Every trial must end with every planned run complete exactly once (one folder per run, no
  partial left, summary rows = planned) and with metrics equal to the uninterrupted batch.
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import emit, log, machine_info, rounded, setup_logging  # noqa: E402

import argparse  # noqa: E402
import json  # noqa: E402
import os  # noqa: E402
import shutil  # noqa: E402
import signal  # noqa: E402
import subprocess  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402
import pyarrow.parquet as pq  # noqa: E402

from tcse_sumo.batch import BatchStore, load_sweep, run_batch  # noqa: E402

_TIMING = ("run_wall_s", "real_time_factor", "wall_s")


def _results(summary: Path) -> dict[str, dict]:
    rows = pq.read_table(summary).to_pylist()
    return {r["run_id"]: {k: (None if isinstance(v, float) and v != v else v)
                          for k, v in r.items()
                          if k not in _TIMING and not k.startswith("ms_per_step")}
            for r in rows}


def _sweep_text(runs: int, seconds: float) -> str:
    return f"""
[sweep]
name = "bench-batch"
scenario = "paper_road"
seconds = {seconds}
skip_vehicles = 5
keep_tables = false

[vary]
method = ["coop-slam"]
seed = {{ start = 1, count = {runs} }}
"""


def _batch_cmd(sweep: Path, out: Path, workers: int) -> list[str]:
    return [sys.executable, "-m", "tcse_sumo.cli", "batch", str(sweep), "--out", str(out),
            "--workers", str(workers), "--no-progress"]


def _wait_orphans(out: Path, timeout_s: float = 300.0) -> None:
    """Wait until no run process of a killed batch is still writing into ``out``."""
    store = BatchStore(out)
    deadline = time.monotonic() + timeout_s
    while store.live_partials() and time.monotonic() < deadline:
        time.sleep(0.2)


def kill_trial(sweep: Path, out: Path, expected_s: float, rng: np.random.Generator,
               group: bool, workers: int) -> dict:
    kills = 0
    while True:
        proc = subprocess.Popen(_batch_cmd(sweep, out, workers), start_new_session=True,
                                stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if kills < 5:
            delay = float(rng.uniform(0.3, 0.8 * expected_s))
            try:
                proc.wait(timeout=delay)
            except subprocess.TimeoutExpired:
                if group:
                    os.killpg(proc.pid, signal.SIGKILL)
                else:
                    os.kill(proc.pid, signal.SIGKILL)
                proc.wait()
                kills += 1
                continue
        else:
            proc.wait()
        if proc.returncode != 0:
            raise RuntimeError(f"resumed batch failed ({proc.returncode}): {proc.stderr.read()}")
        break
    _wait_orphans(out)
    planned = sorted(r.run_id for r in load_sweep(sweep).runs)
    folders = sorted(p.name for p in (out / "runs").iterdir())
    partial = sorted(p.name for p in (out / ".partial").iterdir()) if (out / ".partial").is_dir() else []
    rows = pq.read_table(out / "summary.parquet").to_pylist()
    return {
        "kills": kills, "mode": "process group" if group else "batch process only",
        "every_run_once": folders == planned and len(set(folders)) == len(folders),
        "complete_records": sum((out / "runs" / f / "run.json").is_file() for f in folders),
        "partial_left": len(partial), "summary_rows": len(rows),
        "summary_all_complete": all(r["status"] == "complete" for r in rows),
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", type=int, default=8, help="equal runs in the sweep")
    ap.add_argument("--seconds", type=float, default=120.0, help="simulated s per run")
    ap.add_argument("--kills", type=int, default=6, help="kill-and-resume trials")
    ap.add_argument("--seed", type=int, default=7, help="seed of the kill times")
    ap.add_argument("--quick", action="store_true", help="4 runs of 20 s, 2 kill trials")
    ap.add_argument("-v", "--verbose", action="store_true")
    args = ap.parse_args()
    setup_logging(args.verbose)
    if args.quick:
        args.runs, args.seconds, args.kills = 4, 20.0, 2
    tmp = Path(tempfile.mkdtemp(prefix="bench-batch-"))
    try:
        sweep_path = tmp / "sweep.toml"
        sweep_path.write_text(_sweep_text(args.runs, args.seconds))
        sweep = load_sweep(sweep_path)
        walls = {}
        for workers in (1, 2):
            log.info("scaling: %d run(s) with %d worker(s)", args.runs, workers)
            t0 = time.perf_counter()
            res = run_batch(sweep, tmp / f"pool{workers}", workers=workers)
            walls[workers] = time.perf_counter() - t0
            if res.complete != args.runs:
                raise RuntimeError(f"pool{workers}: only {res.complete} runs complete")
        log.info("executors: Dask LocalCluster, 2 workers")
        t0 = time.perf_counter()
        run_batch(sweep, tmp / "dask", workers=2, cluster="local")
        dask_wall = time.perf_counter() - t0
        ref = _results(tmp / "pool2" / "summary.parquet")
        same_1_2 = _results(tmp / "pool1" / "summary.parquet") == ref
        same_dask = _results(tmp / "dask" / "summary.parquet") == ref
        same_estimates = all(
            pq.read_table(tmp / "pool2" / f"runs/{rid}/estimate/estimates.parquet").equals(
                pq.read_table(tmp / "dask" / f"runs/{rid}/estimate/estimates.parquet"))
            for rid in ref)
        rng = np.random.default_rng(args.seed)
        trials = []
        for k in range(args.kills):
            out = tmp / f"kill{k}"
            log.info("kill trial %d", k)
            trial = kill_trial(sweep_path, out, walls[2], rng, group=bool(k % 2), workers=2)
            trial["metrics_equal_uninterrupted"] = _results(out / "summary.parquet") == ref
            trials.append(trial)
            shutil.rmtree(out, ignore_errors=True)
        throughput = {w: args.runs / walls[w] for w in walls}
        ratio = throughput[2] / throughput[1]
        doc = {
            "benchmark": "bench_batch",
            "machine": machine_info(),
            "sweep": {"runs": args.runs, "seconds_per_run": args.seconds, "method": "coop-slam",
                      "scenario": "paper_road"},
            "scaling": {"wall_s": {"1": walls[1], "2": walls[2]},
                        "runs_per_min": {str(w): 60 * t for w, t in throughput.items()},
                        "ratio_2_over_1": ratio},
            "executors": {"dask_localcluster_wall_s": dask_wall,
                          "pool1_equals_pool2": same_1_2, "dask_equals_pool": same_dask,
                          "estimates_bit_identical": same_estimates},
            "kill_resume": trials,
            "targets": {
                "2 workers >= 1.8x throughput of 1": ratio >= 1.8,
                "Dask LocalCluster metrics == process pool": same_dask and same_estimates,
                "killed + resumed: every run complete exactly once": all(
                    t["every_run_once"] and t["partial_left"] == 0
                    and t["summary_rows"] == args.runs and t["summary_all_complete"]
                    and t["metrics_equal_uninterrupted"] for t in trials),
            },
        }
        emit(rounded(doc))
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
