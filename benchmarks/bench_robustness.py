"""Position error over the false-alarm x detection grid (paper Fig. 9) — prints JSON.

    python benchmarks/bench_robustness.py [--seconds 600] [--skip-vehicles 300] [--fa 0,0.5,1]
        [--pd 1,0.95,0.9] [--seeds 1] [--estimator-seeds 1,2] [--workers 2]
        [--variant NAME=METHOD[:KEY=VALUE,...]] ...

Every cell simulates paper_road once per traffic seed and runs every variant (default
coop-slam, tcse, tcse-replace) with every estimator seed on it (``bench_paired.run_pairs``);
per cell it reports each variant's averages over the (traffic, estimator) seed pairs and its
paired difference to the first variant.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor

import _common  # noqa: E402,F401  (sets the BLAS / OpenMP thread variables before numpy)

from bench_paired import parse_variant_args, run_pairs, variant_args  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=600.0)
    ap.add_argument("--skip-vehicles", type=int, default=300)
    ap.add_argument("--fa", default="0,0.5,1")
    ap.add_argument("--pd", default="1,0.95,0.9")
    ap.add_argument("--quick", action="store_true", help="40 s, 2 x 2 cells, nothing skipped")
    variant_args(ap)
    ap.set_defaults(seeds="1", estimator_seeds="1,2")
    args = ap.parse_args()
    if args.quick:
        args.seconds, args.skip_vehicles, args.fa, args.pd = 40.0, 0, "0,1", "1,0.9"
    seeds, est_seeds, variants = parse_variant_args(args)
    out: dict = {"scenario": "paper_road", "seconds": args.seconds,
                 "skip_vehicles": args.skip_vehicles, "seeds": seeds,
                 "estimator_seeds": est_seeds,
                 "variants": {n: {"method": m, "options": o} for n, m, o in variants},
                 "cells": []}
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp, ProcessPoolExecutor(args.workers) as pool:
        for fa in (float(v) for v in args.fa.split(",")):
            for pd in (float(v) for v in args.pd.split(",")):
                res = run_pairs(pool, tmp, {"clutter.false_alarm_mean": fa,
                                            "clutter.detection_probability": pd},
                                args.seconds, args.skip_vehicles, seeds, est_seeds, variants)
                out["cells"].append({"false_alarm_mean": fa, "detection_probability": pd, **res})
                print(f"mu_FA {fa} p_d {pd}: " + ", ".join(
                    f"{n} {r['avg_median_m']:.4f} m" for n, r in res["summary"].items()),
                    file=sys.stderr)
    out["wall_s"] = time.perf_counter() - t0
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
