"""Median position error over the false-alarm x detection grid (paper Fig. 9) — prints JSON.

    python benchmarks/bench_robustness.py [--methods coop-slam,tcse] [--seconds 600]
        [--skip-vehicles 300] [--fa 0,0.5,1] [--pd 1,0.95,0.9] [--option KEY=VALUE]

Every cell simulates paper_road with the same seed and runs every method on it.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile

import _common  # noqa: E402,F401  (sets the BLAS / OpenMP thread variables before numpy)

from tcse_sumo import pipeline  # noqa: E402
from tcse_sumo.scenario import load_scenario, with_overrides  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--methods", default="coop-slam,tcse")
    ap.add_argument("--seconds", type=float, default=600.0)
    ap.add_argument("--skip-vehicles", type=int, default=300)
    ap.add_argument("--fa", default="0,0.5,1")
    ap.add_argument("--pd", default="1,0.95,0.9")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--option", action="append", default=[], metavar="KEY=VALUE",
                    help="an estimator option, given to every method that has it")
    args = ap.parse_args()
    from bench_estimators import accepts, parse_value

    options = {}
    for item in args.option:
        key, _, value = item.partition("=")
        options[key] = parse_value(value)
    if args.quick:
        args.seconds, args.skip_vehicles, args.fa, args.pd = 40.0, 0, "0,1", "1,0.9"
    cells = []
    for fa in (float(v) for v in args.fa.split(",")):
        for pd in (float(v) for v in args.pd.split(",")):
            config = with_overrides(load_scenario("paper_road"), {
                "clutter.false_alarm_mean": fa, "clutter.detection_probability": pd})
            cell = {"false_alarm_mean": fa, "detection_probability": pd, "methods": {}}
            with tempfile.TemporaryDirectory() as tmp:
                pipeline.simulate(config, f"{tmp}/run", seconds=args.seconds, seed=args.seed)
                for method in args.methods.split(","):
                    pipeline.estimate(f"{tmp}/run", f"{tmp}/{method}", method=method,
                                      seed=args.seed,
                                      options=options if accepts(method, options) else None)
                    m = pipeline.evaluate(f"{tmp}/run", f"{tmp}/{method}",
                                          skip_vehicles=args.skip_vehicles)
                    cell["methods"][method] = {
                        "median_m": m.position_error_m.median, "mean_m": m.position_error_m.mean,
                        "p90_m": m.position_error_m.p90,
                        "clock_bias_mean_m": m.clock_bias_error_m.mean,
                    }
                    print(f"mu_FA {fa} p_d {pd} {method}: median {m.position_error_m.median:.3f} m",
                          file=sys.stderr)
            cells.append(cell)
    print(json.dumps({"scenario": "paper_road", "seconds": args.seconds, "seed": args.seed,
                      "skip_vehicles": args.skip_vehicles, "options": options, "cells": cells},
                     indent=2))


if __name__ == "__main__":
    main()
