"""Role cost of one estimator under two source trees, interleaved on the same run — prints JSON.

    python benchmarks/bench_role_pairs.py --trees /work/main,. [--scenario paper_road]
        [--seconds 120] [--seed 1] [--set gnss.until_s=150] [--method tcse] [--repeats 3]

For a shared machine: the scenario is simulated once (with this tree), then the method runs
offline over it ``--repeats`` times per tree, the trees alternating, each run in its own
process (``PYTHONPATH=<tree>``, pinned to one CPU, single-threaded BLAS), so that both see the
same load. Per run: CPU ms per step of every role (``Estimator.role_seconds()`` on
``time.process_time``) and of the whole step, the filter's wake-up / relock counters and a
SHA-256 digest of the estimates (equal digests: bit-identical estimates). The estimator seed
is 7, as in the golden runs.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import _common  # noqa: F401  (single-threaded BLAS before numpy)

import numpy as np  # noqa: E402

from _common import emit, machine_info, pin_to_one_cpu  # noqa: E402


def _one(run_dir: Path, method: str) -> dict:
    """The method offline over ``run_dir`` in this process (the tree on sys.path)."""
    from tcse_sumo.estimation import make_estimator
    from tcse_sumo.estimation.filter.timing import RoleTimer
    from tcse_sumo.pipeline import seed_generators
    from tcse_sumo.rundir import load_run

    pin_to_one_cpu()
    run = load_run(run_dir)
    warm = make_estimator(method, run.info, np.random.default_rng(0), None)
    for i, inp in enumerate(run.iter_steps()):  # first calls (imports, compiled kernels)
        if i == 20:
            break
        warm.step(inp)
    _, rng = seed_generators(7)
    est = make_estimator(method, run.info, rng, None)
    est.filter.timings = RoleTimer(clock=time.process_time)
    digest = hashlib.sha256()
    c0, n = time.process_time(), 0
    for inp in run.iter_steps():
        out = est.step(inp)
        for col in (out.x, out.y, out.clock_bias_m):
            digest.update(np.ascontiguousarray(col, dtype=float).tobytes())
        digest.update("|".join(map(str, out.vehicles.tolist() + out.source.tolist())).encode())
        n += 1
    cpu = time.process_time() - c0
    import tcse_sumo

    return {"tree": str(Path(tcse_sumo.__file__).parents[1]), "steps": n,
            "step_cpu_ms": 1e3 * cpu / n,
            "roles_cpu_ms": {k: 1e3 * v / n for k, v in est.role_seconds().items()},
            "stats": {k: v for k, v in est.filter.stats.items()
                      if "wake" in k or "relock" in k},
            "estimates_digest": digest.hexdigest(), "load": list(os.getloadavg())}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--trees", default="", help="two source trees, comma-separated")
    ap.add_argument("--scenario", default="paper_road")
    ap.add_argument("--seconds", type=float, default=120.0)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--set", action="append", default=[], metavar="SECTION.KEY=VALUE")
    ap.add_argument("--method", default="tcse")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--child", default="", help=argparse.SUPPRESS)  # a run directory
    args = ap.parse_args()
    if args.child:
        print(json.dumps(_one(Path(args.child), args.method)))
        return
    from bench_estimators import parse_value
    from tcse_sumo import pipeline
    from tcse_sumo.scenario import load_scenario, with_overrides

    overrides = {k: parse_value(v) for k, _, v in (item.partition("=") for item in args.set)}
    config = load_scenario(args.scenario)
    if overrides:
        config = with_overrides(config, overrides)
    trees = [str(Path(t).resolve()) for t in args.trees.split(",") if t]
    runs = []
    with tempfile.TemporaryDirectory() as tmp:
        pipeline.simulate(config, Path(tmp) / "run", seconds=args.seconds, seed=args.seed)
        for _ in range(args.repeats):
            for tree in trees:
                env = dict(os.environ, PYTHONPATH=tree)
                out = subprocess.run([sys.executable, __file__, "--child", f"{tmp}/run",
                                      "--method", args.method], env=env, check=True,
                                     capture_output=True, text=True).stdout
                runs.append(json.loads(out.strip().splitlines()[-1]))
    emit({"benchmark": "role-pairs", "machine": machine_info(None),
          "settings": vars(args), "overrides": overrides, "runs": runs,
          "identical": len({r["estimates_digest"] for r in runs}) == 1})


if __name__ == "__main__":
    main()
