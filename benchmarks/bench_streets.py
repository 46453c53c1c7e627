"""Estimators over a seeded family of generated streets, paired — prints JSON.

    python benchmarks/bench_streets.py [--layouts 20] [--layout-seed 1] [--seeds 1,2]
        [--seconds 600] [--workers 2] [--variant NAME=METHOD[:KEY=VALUE,...]] ...
        [--base-stations 1,1] [--order2-probability 0] [--rotate] [--utm]

Each layout is drawn by :func:`tcse_sumo.layouts.sample_street` from one master generator
(``--layout-seed``), written as a scenario, simulated once per traffic seed, and every variant
is run on the same run with the same estimator seed (the traffic seed + 100), so variants are
compared on identical measurements and random streams. Per (layout, seed) and variant it
reports the median error, the late median (rows after half the run), the p90, the mean
clock-bias error, and the wake-up of newcomers without GNSS: the share woken within 2 s, the
median latency, the quantiles of the error at the first wake-up and the share more than 3 m
off; and how soon the geometry allows it: the share that measured 3 paths in one step within
2 s of entry (the most a wake-up from 3 paths can reach) and the share woken within 2 s of
that moment. The summary gives, per variant, averages over the runs, pooled wake-up quantiles, and
against the first variant (the reference) the runs in which the late median is at most the
reference's.

Default variants: ``coop-slam`` and ``tcse``. ``--rotate`` turns each street by a random
angle and ``--utm`` places it at UTM-sized coordinates (x ~ 6.5e5, y ~ 5.5e6 m).
"""

from __future__ import annotations

import argparse
import json
import logging
import os
import sys
import tempfile
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import _common  # noqa: E402,F401  (sets the BLAS / OpenMP thread variables before numpy)

import numpy as np  # noqa: E402

from _wakeup import first_with_paths, pool_wakeups, wakeups  # noqa: E402
from bench_paired import parse_variant  # noqa: E402
from tcse_sumo import pipeline  # noqa: E402
from tcse_sumo.evaluation import common_rows, read_errors  # noqa: E402
from tcse_sumo.layouts import StreetRanges, sample_street, write_street  # noqa: E402
from tcse_sumo.scenario import load_scenario  # noqa: E402

def simulate(job: tuple) -> str:
    toml, seconds, seed, run_dir = job
    if os.path.isfile(os.path.join(run_dir, "simulation.json")):
        return run_dir  # complete (--work-dir): reused
    pipeline.simulate(load_scenario(toml), run_dir, seconds=seconds, seed=seed, overwrite=True)
    return run_dir


def estimate(job: tuple) -> dict:
    run_dir, out_dir, method, options, seed, seconds = job
    variant = {"method": method, "options": options or {}, "seed": seed}
    stamp = Path(out_dir, "bench_variant.json")  # what the estimate in out_dir was run with
    if (os.path.isfile(os.path.join(out_dir, "metrics.json")) and stamp.is_file()
            and json.loads(stamp.read_text()) == variant):  # complete (--work-dir): reused
        m = pipeline.evaluate(run_dir, out_dir)
        steps = json.loads(Path(out_dir, "estimator.json").read_text()).get("steps")
    else:
        steps = pipeline.estimate(run_dir, out_dir, method=method, seed=seed,
                                  options=options or None, map_history_s=0,
                                  overwrite=True).steps
        m = pipeline.evaluate(run_dir, out_dir)
        stamp.write_text(json.dumps(variant))
    errors = read_errors(out_dir)
    late = errors["time_s"] > seconds / 2
    cov = m.position_error_covered_m
    return {"median_m": m.position_error_m.median, "p90_m": m.position_error_m.p90,
            "mean_m": m.position_error_m.mean,
            "late_median_m": float(np.nanmedian(errors["error_m"][late])) if late.any()
            else float("nan"),
            "covered_median_m": cov.median if cov else float("nan"),
            "clock_bias_mean_m": m.clock_bias_error_m.mean,
            "radio_coverage": (m.radio_coverage or {}).get("covered_share"),
            "steps": steps, "wakeup": wakeups(errors, first_with_paths(run_dir))}


def add_common(run_dir: str, results: dict, seconds: float) -> None:
    """Per variant, the error over the (step, vehicle) rows that every variant estimated
    (``common_*``): a method that leaves newcomers unknown is not credited for skipping them."""
    tables = [read_errors(f"{run_dir}-{name}") for name in results]
    for name, table, mask in zip(results, tables, common_rows(tables)):
        err = table["error_m"][mask]
        late = table["time_s"][mask] > seconds / 2
        results[name].update({
            "common_rows": int(mask.sum()),
            "common_median_m": float(np.median(err)) if err.size else float("nan"),
            "common_late_median_m": float(np.median(err[late])) if late.any() else float("nan"),
            "common_p90_m": float(np.percentile(err, 90)) if err.size else float("nan"),
            "common_mean_m": float(np.mean(err)) if err.size else float("nan")})


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--layouts", type=int, default=20)
    ap.add_argument("--layout-seed", type=int, default=1)
    ap.add_argument("--seeds", default="1,2", help="traffic seeds per layout")
    ap.add_argument("--seconds", type=float, default=600.0)
    ap.add_argument("--workers", type=int, default=min(2, os.cpu_count() or 1))
    ap.add_argument("--variant", action="append", default=[], metavar="NAME=METHOD[:K=V,...]")
    ap.add_argument("--base-stations", default="1,1", help="lo,hi base stations per street")
    ap.add_argument("--order2-probability", type=float, default=0.0)
    ap.add_argument("--ground-probability", type=float, default=0.5)
    ap.add_argument("--rotate", action="store_true")
    ap.add_argument("--utm", action="store_true")
    ap.add_argument("--work-dir", default=None,
                    help="where the layouts, runs and estimates go (default: a new temporary "
                         "folder); the runs and the estimates of the same variant (method, "
                         "options, seed) already complete there are reused, so an interrupted "
                         "benchmark resumes with the same arguments")
    ap.add_argument("--gnss-until", type=float, default=None,
                    help="newcomers get GNSS until this time [s] (default: 2/3 of the run)")
    args = ap.parse_args(argv)
    _common.setup_logging()
    variants = [parse_variant(v) for v in (args.variant or ["coop-slam=coop-slam", "tcse=tcse"])]
    seeds = [int(s) for s in args.seeds.split(",") if s]
    lo, hi = (int(v) for v in args.base_stations.split(","))
    ranges = StreetRanges(base_stations=(lo, hi), order2_probability=args.order2_probability,
                          ground_probability=args.ground_probability)
    gnss_until = args.gnss_until if args.gnss_until is not None else 2 * args.seconds / 3
    master = np.random.default_rng(args.layout_seed)
    tmp = args.work_dir or tempfile.mkdtemp(prefix="bench_streets_")
    logging.getLogger("bench").info("work directory %s", tmp)
    layouts, tomls = [], []
    for i in range(args.layouts):
        layout = sample_street(master, ranges, duration_s=args.seconds + 60)
        if args.rotate or args.utm:
            layout = layout.moved(float(master.uniform(0, 360)) if args.rotate else None,
                                  (6.5e5 + master.uniform(0, 1000), 5.5e6 + master.uniform(0, 1000))
                                  if args.utm else None)
        tomls.append(str(write_street(layout, f"{tmp}/layout{i}", name=f"street{i}",
                                      gnss_until_s=gnss_until)))
        layouts.append({"index": i, "seed": layout.seed, "road_length_m": layout.road_length_m,
                        "buildings": len(layout.buildings),
                        "base_stations": len(layout.base_stations), "ground": layout.ground,
                        "max_order": layout.max_order, "rotation_deg": layout.rotation_deg})
    with ProcessPoolExecutor(args.workers) as pool:
        sims = [(t, args.seconds, s, f"{tmp}/layout{i}/run{s}") for i, t in enumerate(tomls)
                for s in seeds]
        runs = list(pool.map(simulate, sims))
        jobs = [(run, f"{run}-{name}", method, opts, s + 100, args.seconds)
                for run, (_, _, s, _) in zip(runs, sims) for name, method, opts in variants]
        results = list(pool.map(estimate, jobs))
    rows, k = [], 0
    for i, _ in enumerate(tomls):
        for s in seeds:
            rows.append({"layout": i, "seed": s,
                         "variants": {name: results[k + j] for j, (name, _, _) in
                                      enumerate(variants)}})
            k += len(variants)
    for row, (_, _, _, run) in zip(rows, sims):  # the same vehicle-steps for every variant
        add_common(run, row["variants"], args.seconds)
    ref = variants[0][0]
    summary = {}
    for name, _, _ in variants:
        mine = [r["variants"][name] for r in rows]
        base = [r["variants"][ref] for r in rows]

        def avg(key, rows=mine):
            vals = [v[key] for v in rows if v[key] is not None and np.isfinite(v[key])]
            return float(np.mean(vals)) if vals else float("nan")

        summary[name] = {
            "runs": len(mine),
            **{f"avg_{key}": avg(key) for key in ("median_m", "late_median_m", "p90_m",
                                                  "mean_m", "clock_bias_mean_m",
                                                  "covered_median_m", "common_median_m",
                                                  "common_late_median_m", "common_p90_m",
                                                  "common_mean_m")},
            f"runs_late_median_at_most_{ref}": int(sum(
                v["late_median_m"] <= b["late_median_m"] + 1e-12 for v, b in zip(mine, base))),
            f"runs_common_late_median_at_most_{ref}": int(sum(
                v["common_late_median_m"] <= b["common_late_median_m"] + 1e-12
                for v, b in zip(mine, base))),
            **pool_wakeups([v["wakeup"] for v in mine]),
        }
    json.dump({"benchmark": "streets", "machine": _common.machine_info(),
               "settings": {**vars(args), "variants": [v[0] for v in variants]},
               "layouts": layouts, "runs": rows, "summary": summary},
              sys.stdout, indent=1, default=float)
    print()


if __name__ == "__main__":
    main()
