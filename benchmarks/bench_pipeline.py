"""The cost outside the estimator's roles under several source trees, interleaved — prints JSON.

    python benchmarks/bench_pipeline.py --trees /work/main,. [--scenario paper_road]
        [--methods dead-reckoning,tcse] [--seconds 1000] [--seed 1] [--skip-vehicles 300]
        [--repeats 3]

For a shared machine: every run is ``tcse-sumo run`` (simulate, estimate in lockstep,
evaluate) in its own process (``PYTHONPATH=<tree>``, pinned to one CPU, single-threaded BLAS),
the trees alternating within each repeat, so that they see the same load. Everything is CPU
time: the stage timers of ``simulation.json`` run on ``time.process_time`` in these processes
(sumo, raytrace, measurements, estimator, io; the estimator stage of ``dead-reckoning`` is the
per-step pipeline every method pays: building the step's inputs and writing its estimates),
next to the imports a batch run process pays (``tcse_sumo.batch.worker`` and the pipeline), the
evaluation (``pipeline.evaluate``) and the whole process. Per run also the SHA-256 of every
output file but ``scenario.toml`` and ``simulation.json`` (paths and timings): equal digests
across trees are bit-identical outputs.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import _common  # noqa: F401  (single-threaded BLAS before numpy)

from _common import emit, machine_info, pin_to_one_cpu  # noqa: E402

#: files whose content depends on the tree's path or on timings
_VARYING = ("scenario.toml", "simulation.json")


def _one(args: argparse.Namespace) -> dict:
    """One ``tcse-sumo run`` in this process (the tree on sys.path), in CPU seconds."""
    pin_to_one_cpu()
    c0 = time.process_time()
    import tcse_sumo.batch.worker  # noqa: F401  (what a batch run process imports)
    import tcse_sumo.pipeline as pipeline
    from tcse_sumo.scenario import load_scenario

    imports = time.process_time() - c0
    time.perf_counter = time.process_time  # the stage timers in CPU seconds
    spent: dict[str, float] = {}
    evaluate = pipeline.evaluate

    def timed_evaluate(*a, **k):
        t = time.process_time()
        try:
            return evaluate(*a, **k)
        finally:
            spent["evaluate"] = spent.get("evaluate", 0.0) + time.process_time() - t

    pipeline.evaluate = timed_evaluate
    with tempfile.TemporaryDirectory(prefix="tcse-bench-pipeline-") as tmp:
        out = Path(tmp) / "run"
        t = time.process_time()
        pipeline.run_scenario(load_scenario(args.scenario), out, method=args.methods,
                              seconds=args.seconds, seed=args.seed,
                              skip_vehicles=args.skip_vehicles)
        run_cpu = time.process_time() - t
        sim = json.loads((out / "simulation.json").read_text())
        digests = {str(p.relative_to(out)): hashlib.sha256(p.read_bytes()).hexdigest()
                   for p in sorted(out.rglob("*")) if p.is_file() and p.name not in _VARYING}
    import tcse_sumo

    steps = max(sim["steps"], 1)
    return {"tree": str(Path(tcse_sumo.__file__).parents[1]), "method": args.methods,
            "steps": sim["steps"], "vehicle_steps": sim["vehicle_steps"],
            "stage_ms_per_step": {k: 1e3 * v / steps for k, v in sim["stage_s"].items()},
            "simulate_cpu_s": sim["wall_s"], "evaluate_cpu_s": spent.get("evaluate", 0.0),
            "imports_cpu_s": imports, "run_cpu_s": run_cpu,
            "process_cpu_s": time.process_time(), "files": digests,
            "load": list(os.getloadavg())}


def _summary(runs: list[dict]) -> dict:
    """Medians per (method, tree)."""
    out: dict = {}
    for r in runs:
        out.setdefault(r["method"], {}).setdefault(r["tree"], []).append(r)
    med = statistics.median
    return {method: {tree: {
        "repeats": len(rs),
        "stage_ms_per_step": {k: med(r["stage_ms_per_step"][k] for r in rs)
                              for k in rs[0]["stage_ms_per_step"]},
        "simulate_cpu_s": med(r["simulate_cpu_s"] for r in rs),
        "evaluate_cpu_s": med(r["evaluate_cpu_s"] for r in rs),
        "imports_cpu_s": med(r["imports_cpu_s"] for r in rs),
        "process_cpu_s": med(r["process_cpu_s"] for r in rs),
        # what a batch run costs beyond its simulation.json wall time (evaluation, imports,
        # the rest of the process)
        "beyond_simulation_cpu_s": med(r["process_cpu_s"] - r["simulate_cpu_s"] for r in rs),
    } for tree, rs in trees.items()} for method, trees in out.items()}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--trees", default=".", help="source trees, comma-separated")
    ap.add_argument("--scenario", default="paper_road")
    ap.add_argument("--methods", default="dead-reckoning,tcse")
    ap.add_argument("--seconds", type=float, default=1000.0)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--skip-vehicles", type=int, default=300)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.child:  # --methods is one method here
        print(json.dumps(_one(args)))
        return
    trees = [str(Path(t).resolve()) for t in args.trees.split(",") if t]
    runs = []
    for _ in range(args.repeats):
        for method in args.methods.split(","):
            for tree in trees:
                env = dict(os.environ, PYTHONPATH=tree)
                cmd = [sys.executable, __file__, "--child", "--methods", method,
                       "--scenario", args.scenario, "--seconds", str(args.seconds),
                       "--seed", str(args.seed), "--skip-vehicles", str(args.skip_vehicles)]
                out = subprocess.run(cmd, env=env, check=True, capture_output=True,
                                     text=True).stdout
                runs.append(json.loads(out.strip().splitlines()[-1]))
    identical = {m: len({json.dumps(r["files"], sort_keys=True) for r in runs
                         if r["method"] == m}) == 1 for m in args.methods.split(",")}
    emit({"benchmark": "pipeline", "machine": machine_info(None), "settings": vars(args),
          "summary": _summary(runs), "identical_files": identical, "runs": runs})


if __name__ == "__main__":
    main()
