"""Estimator variants compared over many (traffic seed, estimator seed) pairs — prints JSON.

    python benchmarks/bench_paired.py [--seconds 300] [--skip-vehicles 50] [--seeds 1,2,3,4]
        [--estimator-seeds 11,12,13] [--workers 2] [--set SECTION.KEY=VALUE]
        [--variant NAME=METHOD[:KEY=VALUE,...]] ...

One run of a particle filter is a sample: on paper_road the median error of the same 300 s
simulated run moves between 0.084 and 0.140 m with the estimator's seed alone. This script
simulates each traffic seed once and runs every variant with every estimator seed on it, so
variants are compared on identical measurements *and* identical random streams per pair.
It reports per pair and, per variant, the averages over pairs of the median / mean / p90 2-D
error and of the mean clock-bias error, and against the first variant (the reference) the
average paired difference and the number of pairs in which the variant's median is lower.

Default variants: ``coop-slam``, ``tcse`` and ``tcse-replace`` (tcse with the paper's literal
image-point substitution, ``[feedback] image_point_fusion = "replace"``). Variant options are
dotted into the method's per-component tables: ``tcse-3=tcse:wakeup.min_paths=3``.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor

import _common  # noqa: E402,F401  (sets the BLAS / OpenMP thread variables before numpy)

import numpy as np  # noqa: E402

from _wakeup import first_with_paths, pool_wakeups, wakeups  # noqa: E402
from tcse_sumo import pipeline  # noqa: E402
from tcse_sumo.evaluation import read_errors  # noqa: E402
from tcse_sumo.scenario import load_scenario, with_overrides  # noqa: E402

DEFAULT_VARIANTS = ["coop-slam=coop-slam", "tcse=tcse",
                    "tcse-replace=tcse:feedback.image_point_fusion=replace"]


def parse_variant(text: str) -> tuple[str, str, dict]:
    """``NAME=METHOD[:KEY=VALUE,...]`` -> (name, method, options)."""
    from bench_estimators import parse_value

    name, _, rest = text.partition("=")
    method, _, opts = rest.partition(":")
    if not name or not method:
        raise SystemExit(f"--variant {text!r}: expected NAME=METHOD[:KEY=VALUE,...]")
    from tcse_sumo.configtools import nest_dotted

    options = nest_dotted({key: parse_value(value) for key, _, value in
                           (item.partition("=") for item in filter(None, opts.split(",")))},
                          f"--variant {text!r}")
    return name, method, options


def simulate(job: tuple) -> str:
    overrides, seconds, seed, run_dir = job
    config = load_scenario("paper_road")
    if overrides:
        config = with_overrides(config, overrides)
    pipeline.simulate(config, run_dir, seconds=seconds, seed=seed)
    return run_dir


def estimate(job: tuple) -> dict:
    run_dir, out_dir, method, options, seed, skip = job
    t0 = time.process_time()
    res = pipeline.estimate(run_dir, out_dir, method=method, seed=seed, options=options or None,
                            map_history_s=0)
    cpu = time.process_time() - t0
    m = pipeline.evaluate(run_dir, out_dir, skip_vehicles=skip)
    errors = read_errors(out_dir)
    kept = errors["vehicle_index"] >= skip
    mp = m.extra.get("map") or {}  # the estimated map at the end (NaN without one)
    return {"median_m": m.position_error_m.median, "mean_m": m.position_error_m.mean,
            "p90_m": m.position_error_m.p90, "clock_bias_mean_m": m.clock_bias_error_m.mean,
            "cpu_ms_per_step": 1e3 * cpu / max(res.steps, 1),
            **{f"map_{k}": float(mp.get(f"{k}_mean", float("nan")) or float("nan"))
               for k in ("image_point_error_m", "normal_error_deg", "offset_error_m")},
            "map_reflectors": float(len(mp.get("reflectors", []))) if mp else float("nan"),
            "wakeup": wakeups(errors, first_with_paths(run_dir)),
            "_errors": (errors["error_m"][kept], np.abs(errors["bias_error_m"][kept]))}


def run_pairs(pool, tmp: str, overrides: dict, seconds: float, skip: int, seeds: list[int],
              est_seeds: list[int], variants: list[tuple[str, str, dict]]) -> dict:
    """Simulate every traffic seed once, run every variant with every estimator seed on it.

    Returns ``{"pairs": [...], "summary": {variant: averages and paired differences}}``.
    """
    tmp = tempfile.mkdtemp(dir=tmp)  # one folder per call
    runs = list(pool.map(simulate, [(overrides, seconds, s, f"{tmp}/run{s}") for s in seeds]))
    keys = [(s, e, n) for s in seeds for e in est_seeds for n, _, _ in variants]
    jobs = [(run, f"{tmp}/est-{s}-{e}-{n}", m, o, e, skip)
            for run, s in zip(runs, seeds) for e in est_seeds for n, m, o in variants]
    results = dict(zip(keys, pool.map(estimate, jobs)))
    pooled = {n: [results[k].pop("_errors") for k in keys if k[2] == n] for n, _, _ in variants}
    pairs = [{"seed": s, "estimator_seed": e,
              "variants": {n: results[(s, e, n)] for n, _, _ in variants}}
             for s in seeds for e in est_seeds]
    ref = variants[0][0]
    summary = {}
    for name, _, _ in variants:
        rows = [p["variants"][name] for p in pairs]
        base = [p["variants"][ref] for p in pairs]
        summary[name] = {
            **{f"avg_{k}": sum(r[k] for r in rows) / len(rows) for k in rows[0]
               if k != "wakeup"},
            f"avg_median_minus_{ref}_m": sum(r["median_m"] - b["median_m"]
                                             for r, b in zip(rows, base)) / len(rows),
            f"pairs_median_below_{ref}": sum(r["median_m"] < b["median_m"]
                                             for r, b in zip(rows, base)),
            "pairs": len(rows),
            # the CDF of Fig. 8c: quantiles of every kept error of every pair together
            "pooled_quantiles": pooled_quantiles(pooled[name]),
            **pool_wakeups([dict(r["wakeup"]) for r in rows]),
        }
        for r in rows:
            r["wakeup"].pop("_first_errors", None)
    return {"pairs": pairs, "summary": summary}


QUANTILES = (10, 25, 50, 75, 90, 95, 99)


def pooled_quantiles(errors: list[tuple[np.ndarray, np.ndarray]]) -> dict:
    """Quantiles [m] of the pooled 2-D and |clock-bias| errors of several runs (NaN skipped)."""
    pos = np.concatenate([e[0] for e in errors])
    bias = np.concatenate([e[1] for e in errors])
    return {"position_m": {f"q{q}": float(np.nanpercentile(pos, q)) for q in QUANTILES},
            "clock_bias_m": {f"q{q}": float(np.nanpercentile(bias, q)) for q in QUANTILES}}


def variant_args(ap: argparse.ArgumentParser) -> None:
    """The options shared with ``bench_robustness.py``."""
    ap.add_argument("--seeds", default="1,2,3,4", help="traffic (simulation) seeds")
    ap.add_argument("--estimator-seeds", default="11,12,13")
    ap.add_argument("--workers", type=int, default=min(2, os.cpu_count() or 1))
    ap.add_argument("--variant", action="append", default=[], metavar="NAME=METHOD[:K=V,...]",
                    help="an estimator and its options (repeat; the first is the reference)")


def parse_variant_args(args) -> tuple[list[int], list[int], list[tuple[str, str, dict]]]:
    return ([int(s) for s in args.seeds.split(",")],
            [int(s) for s in args.estimator_seeds.split(",")],
            [parse_variant(v) for v in (args.variant or DEFAULT_VARIANTS)])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=300.0)
    ap.add_argument("--skip-vehicles", type=int, default=50)
    ap.add_argument("--set", action="append", default=[], metavar="SECTION.KEY=VALUE")
    variant_args(ap)
    args = ap.parse_args()
    from bench_estimators import parse_value

    overrides = {k: parse_value(v) for k, _, v in (s.partition("=") for s in args.set)}
    seeds, est_seeds, variants = parse_variant_args(args)
    out: dict = {"scenario": "paper_road", "seconds": args.seconds,
                 "skip_vehicles": args.skip_vehicles, "overrides": overrides,
                 "seeds": seeds, "estimator_seeds": est_seeds,
                 "variants": {n: {"method": m, "options": o} for n, m, o in variants}}
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp, ProcessPoolExecutor(args.workers) as pool:
        out.update(run_pairs(pool, tmp, overrides, args.seconds, args.skip_vehicles, seeds,
                             est_seeds, variants))
    out["wall_s"] = time.perf_counter() - t0
    for name, row in out["summary"].items():
        print(f"{name}: median {row['avg_median_m']:.4f} m, mean {row['avg_mean_m']:.3f} m, "
              f"clock bias {row['avg_clock_bias_mean_m']:.3f} m", file=sys.stderr)
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
