"""The paper's full protocol (``reproduce paper --full``) measured on a slice and extrapolated — prints JSON.

    python benchmarks/bench_full_protocol.py [--seed 1] [--workers 2] [--out DIR]

The slice is ``sweeps/paper_full.toml`` with one seed and, in every experiment, each axis
other than ``method`` reduced to its middle value (the robustness grid's middle cell,
false-alarm mean 0.5 and detection probability 0.95, stands for its nine cells): one run per
(experiment, method), 5000 s each, run as ``tcse-sumo batch`` does. Each slice run stands for
``seeds x cells`` runs of the full sweep; the extrapolated cost is the sum over the slice of
that weight x the run's wall time (its ``simulation.json``: simulation with the lockstep
estimator), plus the batch's per-run overhead (evaluation, process start) measured as the
batch's CPU time beyond the runs' own. The target (issue 14): at most 24 h on this 2-core
machine, i.e. 2 workers.

On a shared machine the walls also count the waits for a core (and the overhead, CPU beyond
the walls, then vanishes), so ``full_cpu`` extrapolates the same way from CPU time: each run
process's own (``run.json`` ``cpu_s``: start, imports, simulation, estimation, evaluation),
plus the batch's CPU beyond them per run (process spawn), as if the two workers kept both
cores busy. Without ``cpu_s`` (a tree older than the field) it is left out.

``--out`` keeps the batch directory (resumable: a complete one is only read again).
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import _common  # noqa: E402  (sets the thread variables before numpy is imported)

import argparse  # noqa: E402
import json  # noqa: E402
import math  # noqa: E402
import resource  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
import tomllib  # noqa: E402

from _common import emit, log, machine_info  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
FULL = ROOT / "sweeps" / "paper_full.toml"


def slice_sweep(doc: dict, seed: int) -> tuple[dict, dict[str, int]]:
    """The slice of a sweep document and the weight (full runs per slice run) of each
    experiment."""
    doc = json.loads(json.dumps(doc))  # a deep copy
    vary = doc.get("vary", {})
    seeds = vary.get("seed", {})
    n_seeds = int(seeds.get("count", 1)) if isinstance(seeds, dict) else len(seeds)
    vary["seed"] = {"start": seed, "count": 1}
    doc["sweep"]["name"] = f"{doc['sweep']['name']}-slice"
    weights = {}
    for exp in doc.get("experiment", []):
        cells = 1
        for key, values in exp.get("vary", {}).items():
            if key == "method" or not isinstance(values, list):
                continue
            cells *= len(values)
            exp["vary"][key] = [values[len(values) // 2]]
        weights[exp["name"]] = n_seeds * cells
    return doc, weights


def _toml(doc: dict) -> str:
    import tomli_w

    return tomli_w.dumps(doc)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--out", default=None, help="batch directory to keep (default: temporary)")
    args = p.parse_args(argv)
    _common.setup_logging()
    from tcse_sumo.batch import parse_sweep, run_batch

    full = tomllib.loads(FULL.read_text())
    doc, weights = slice_sweep(full, args.seed)
    sweep = parse_sweep(doc, FULL.parent, where=f"{FULL.name} (slice)", text=_toml(doc))
    with tempfile.TemporaryDirectory(prefix="tcse-full-slice-") as tmp:
        out = Path(args.out) if args.out else Path(tmp) / "batch"
        log.info("slice of %s: %d runs into %s", FULL.name, len(sweep.runs), out)
        c0 = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.perf_counter()
        result = run_batch(sweep, out, workers=args.workers)
        wall = time.perf_counter() - t0
        c1 = resource.getrusage(resource.RUSAGE_CHILDREN)
        runs = []
        for spec in sweep.runs:
            sim = json.loads((out / "runs" / spec.run_id / "simulation.json").read_text())
            record = json.loads((out / "runs" / spec.run_id / "run.json").read_text())
            runs.append({"run": spec.run_id, "experiment": spec.experiment,
                         "method": spec.method, "weight": weights[spec.experiment],
                         "wall_s": sim["wall_s"], "stage_s": sim["stage_s"],
                         "process_cpu_s": record.get("cpu_s")})
    cpu = (c1.ru_utime + c1.ru_stime) - (c0.ru_utime + c0.ru_stime)
    run_s = sum(r["wall_s"] for r in runs)
    # the batch's own cost per run beyond the runs' walls (only when it ran them all here)
    overhead = (max(cpu - run_s, 0.0) / len(runs)
                if runs and int(result.executed) == len(runs) else 0.0)
    n_full = sum(r["weight"] for r in runs)
    total = sum(r["weight"] * (r["wall_s"] + overhead) for r in runs)
    hours_2 = total / 2 / 3600
    full_cpu = None
    if runs and all(r["process_cpu_s"] is not None for r in runs) \
            and int(result.executed) == len(runs):
        spawn = max(cpu - sum(r["process_cpu_s"] for r in runs), 0.0) / len(runs)
        cpu_total = sum(r["weight"] * (r["process_cpu_s"] + spawn) for r in runs)
        full_cpu = {"runs": n_full, "cpu_s": cpu_total, "hours_on_2_cores": cpu_total / 2 / 3600,
                    "speed_up_needed_for_24h": cpu_total / 2 / 3600 / 24.0,
                    "spawn_cpu_s_per_run": spawn}
    emit({
        "benchmark": "full_protocol_slice", "machine": machine_info(),
        "settings": {"sweep": str(FULL.relative_to(ROOT)), "seed": args.seed,
                     "workers": args.workers},
        "slice": {"runs": runs, "batch_wall_s": wall, "batch_cpu_s": cpu,
                  "per_run_overhead_s": overhead},
        "full": {"runs": n_full, "cpu_s": total, "hours_on_2_cores": hours_2,
                 "speed_up_needed_for_24h": hours_2 / 24.0},
        "full_cpu": full_cpu,
        "targets": {"full_protocol_le_24h_on_2_cores": math.isfinite(hours_2) and hours_2 <= 24},
    })
    return 0


if __name__ == "__main__":
    sys.exit(main())
