"""How coop-slam's cost per step grows with the number of vehicles (and CVTs) — prints JSON.

    python benchmarks/bench_coop_scaling.py [--scales 1,2,4] [--seconds 120]

paper_road with SUMO's ``--scale`` multiplying the traffic (8, 16, 32 vehicles on the road);
each run is simulated once and coop-slam runs offline on it, single-threaded.
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time

import _common  # noqa: E402,F401  (sets the BLAS / OpenMP thread variables before numpy)

import numpy as np  # noqa: E402

from tcse_sumo import pipeline  # noqa: E402
from tcse_sumo.estimation import make_estimator  # noqa: E402
from tcse_sumo.rundir import load_run  # noqa: E402
from tcse_sumo.scenario import load_scenario, with_overrides  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scales", default="1,2,4")
    ap.add_argument("--seconds", type=float, default=120.0)
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    if args.quick:
        args.scales, args.seconds = "1,2", 30.0
    rows = []
    for scale in (float(s) for s in args.scales.split(",")):
        config = with_overrides(load_scenario("paper_road"),
                                {"sumo.extra_args": ["--scale", str(scale)]})
        with tempfile.TemporaryDirectory() as tmp:
            sim, _ = pipeline.simulate(config, f"{tmp}/run", seconds=args.seconds, seed=1)
            run = load_run(f"{tmp}/run")
            est = make_estimator("coop-slam", run.info, np.random.default_rng(1))
            steps = list(run.iter_steps())
            half = len(steps) // 2
            for inp in steps[:half]:  # warm up: the map forms
                est.step(inp)
            t0 = time.perf_counter()
            for inp in steps[half:]:
                est.step(inp)
            wall = time.perf_counter() - t0
            rows.append({
                "scale": scale,
                "vehicles_per_step": sim.vehicle_steps / sim.steps,
                "cvts": len(est.cvts),
                "ms_per_step": 1e3 * wall / (len(steps) - half),
                "real_time_factor": (len(steps) - half) * run.info.slot_s / wall,
            })
    print(json.dumps({"scenario": "paper_road", "seconds": args.seconds, "runs": rows}, indent=2))


if __name__ == "__main__":
    main()
