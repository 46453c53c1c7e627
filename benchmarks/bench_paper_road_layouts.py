"""paper_road building layouts side by side (same traffic and estimator seeds) — prints JSON.

    python benchmarks/bench_paper_road_layouts.py [--scenarios paper_road,paper_road_all10]
        [--cases 3:7,1:11,2:11] [--seconds 300] [--gnss-until 150] [--skip-vehicles 50]
        [--reflection-seconds 120] [--method tcse] [--workers 1]

For every scenario (a layout of the same road) and every case ``TRAFFIC_SEED:ESTIMATOR_SEED``
it simulates ``--seconds`` with ``gnss.until_s = --gnss-until`` (newcomers after it get no GNSS
fix), runs the estimator and reports:

- per building, the detected first-order reflections off it in ``truth/paths`` over the first
  ``--reflection-seconds`` (path rows: one per vehicle and step);
- the median / mean 2-D error and the mean clock-bias error over every row and after the first
  ``--skip-vehicles`` vehicles;
- the wake-up of newcomers without GNSS (``_wakeup.wakeups``: woken, share within 2 s,
  first wake-up error q50 / q90, share > 3 m off);
- the reflectors mapped, the true buildings they are matched to (``metrics.json``
  ``extra.map.reflectors``), and how many of those have an image point within 1 m;
- per scenario, averages over the cases, pooled wake-up figures, and the cases in which its
  median is below the first scenario's (same traffic and estimator seeds).

paper_road's traffic is deterministic (constant speed, no dawdling): the traffic seed changes
the measurement noise and clock biases, not the vehicles, so the reflection counts are the same
for every seed.

Case ``3:7`` is the golden ``seed3-wakeup`` case (``golden_runs.py``: paper_road seed 3, 300 s,
no GNSS after 150 s, estimator seed 7, ``map_history_s = 0``); its all-rows median on
paper_road equals the golden reference's ``median_m``.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
from collections import Counter
from concurrent.futures import ProcessPoolExecutor

import _common  # noqa: E402,F401  (sets the BLAS / OpenMP thread variables before numpy)

import numpy as np  # noqa: E402

from _wakeup import first_with_paths, wakeups  # noqa: E402
from tcse_sumo import pipeline  # noqa: E402
from tcse_sumo.evaluation import read_errors  # noqa: E402
from tcse_sumo.scenario import load_scenario, with_overrides  # noqa: E402

IMAGE_OK_M = 1.0


def reflections_per_building(run_dir: str, seconds: float) -> dict[str, int]:
    """Building id -> detected first-order reflections in ``truth/paths`` in the first
    ``seconds`` of the run."""
    from tcse_sumo.rundir import TRUTH_PATHS, read_table
    from tcse_sumo.rundir.schema import TRUTH_PATHS_STEM
    t = read_table(os.path.join(run_dir, TRUTH_PATHS_STEM), TRUTH_PATHS)
    step = np.asarray(t["step"])
    keep = ((np.asarray(t["kind"]).astype(str) == "reflection") & (np.asarray(t["detected"]) > 0)
            & (step - step.min() < round(seconds / 0.1)))
    return dict(sorted(Counter(str(s).split("/", 1)[0]
                               for s in np.asarray(t["surface"])[keep]).items()))


def job(args: tuple) -> dict:
    scenario, seed, est_seed, seconds, gnss_until, skip, refl_s, method, tmp = args
    config = with_overrides(load_scenario(scenario), {"gnss.until_s": gnss_until})
    run = f"{tmp}/{scenario}-{seed}"
    est = f"{run}-{method}-{est_seed}"
    if not os.path.isdir(run):
        pipeline.simulate(config, run, seconds=seconds, seed=seed)
    pipeline.estimate(run, est, method=method, seed=est_seed, map_history_s=0)
    every = pipeline.evaluate(run, est)
    after = pipeline.evaluate(run, est, skip_vehicles=skip)
    wake = wakeups(read_errors(est), first_with_paths(run))
    refl = (every.extra.get("map") or {}).get("reflectors", [])
    buildings = sorted({r["surface"].split("/", 1)[0] for r in refl})
    good = sorted({r["surface"].split("/", 1)[0] for r in refl
                   if r["image_point_error_m"] <= IMAGE_OK_M})
    return {
        "scenario": scenario, "seed": seed, "estimator_seed": est_seed,
        "reflections_per_building": reflections_per_building(run, refl_s),
        "median_m": every.position_error_m.median, "mean_m": every.position_error_m.mean,
        "clock_bias_mean_m": every.clock_bias_error_m.mean,
        f"after{skip}_median_m": after.position_error_m.median,
        f"after{skip}_mean_m": after.position_error_m.mean,
        f"after{skip}_clock_bias_mean_m": after.clock_bias_error_m.mean,
        "wakeup": wake,
        "reflectors": len(refl), "reflector_buildings": buildings,
        f"reflector_buildings_image_within_{IMAGE_OK_M:g}m": good,
        "reflectors_detail": [{k: r[k] for k in ("id", "surface", "image_point_error_m",
                                                 "normal_error_deg")} for r in refl],
    }


def summarise(rows: list[dict], scenarios: list[str], skip: int) -> dict:
    """Per scenario: averages over its runs, pooled wake-up figures (every newcomer of every
    run), and against the first scenario the runs (same seeds) with the lower median."""
    ref = {(r["seed"], r["estimator_seed"]): r for r in rows if r["scenario"] == scenarios[0]}
    out = {}
    for sc in scenarios:
        mine = [r for r in rows if r["scenario"] == sc]
        keys = ("median_m", "mean_m", "clock_bias_mean_m", f"after{skip}_median_m",
                f"after{skip}_mean_m", f"after{skip}_clock_bias_mean_m", "reflectors")
        row = {f"avg_{k}": float(np.mean([r[k] for r in mine])) for k in keys}
        row["avg_reflector_buildings"] = float(np.mean([len(r["reflector_buildings"])
                                                        for r in mine]))
        row["min_reflector_buildings"] = min(len(r["reflector_buildings"]) for r in mine)
        newcomers = sum(r["wakeup"]["newcomers"] for r in mine)
        first = np.concatenate([r["wakeup"].get("_first_errors", []) for r in mine])
        row["wakeup"] = {
            "newcomers": newcomers, "woken": sum(r["wakeup"]["woken"] for r in mine),
            "share_within_2s": sum(r["wakeup"].get("share_within_2s", 0.0)
                                   * r["wakeup"]["newcomers"] for r in mine) / max(newcomers, 1),
            "avg_latency_s_median": float(np.mean([r["wakeup"].get("latency_s_median", np.nan)
                                                   for r in mine])),
            **({f"error_m_q{q}": float(np.percentile(first, q)) for q in (50, 90)}
               if first.size else {}),
            "share_off_3m": float(np.mean(first > 3.0)) if first.size else float("nan")}
        for k in ("median_m", f"after{skip}_median_m", f"after{skip}_mean_m"):
            pairs = [(r[k], ref[(r["seed"], r["estimator_seed"])][k]) for r in mine]
            row[f"runs_{k}_below_{scenarios[0]}"] = sum(a < b for a, b in pairs)
        row["runs"] = len(mine)
        out[sc] = row
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenarios", default="paper_road,paper_road_all10")
    ap.add_argument("--cases", default="3:7,1:11,2:11", help="TRAFFIC_SEED:ESTIMATOR_SEED,...")
    ap.add_argument("--seconds", type=float, default=300.0)
    ap.add_argument("--gnss-until", type=float, default=150.0)
    ap.add_argument("--skip-vehicles", type=int, default=50)
    ap.add_argument("--reflection-seconds", type=float, default=120.0)
    ap.add_argument("--method", default="tcse")
    ap.add_argument("--workers", type=int, default=1)
    args = ap.parse_args()
    _common.setup_logging()
    cases = [tuple(int(v) for v in c.split(":")) for c in args.cases.split(",") if c]
    scenarios = [s for s in args.scenarios.split(",") if s]
    with tempfile.TemporaryDirectory() as tmp, ProcessPoolExecutor(args.workers) as pool:
        jobs = [(sc, s, e, args.seconds, args.gnss_until, args.skip_vehicles,
                 args.reflection_seconds, args.method, tmp) for s, e in cases for sc in scenarios]
        rows = list(pool.map(job, jobs))
    out = {"scenarios": scenarios, "cases": cases, "seconds": args.seconds,
           "gnss_until_s": args.gnss_until, "skip_vehicles": args.skip_vehicles,
           "reflection_seconds": args.reflection_seconds, "method": args.method,
           "summary": summarise(rows, scenarios, args.skip_vehicles), "runs": rows}
    for r in rows:
        r["wakeup"].pop("_first_errors", None)
    for r in rows:
        w = r["wakeup"]
        print(f"{r['scenario']} seed {r['seed']}/{r['estimator_seed']}: median "
              f"{r['median_m']:.4f} m, mean {r['mean_m']:.3f} m, bias {r['clock_bias_mean_m']:.3f}"
              f" m, woken {w.get('woken')}/{w.get('newcomers')}, within 2 s "
              f"{w.get('share_within_2s', float('nan')):.3f}, reflectors {r['reflectors']} on "
              f"{len(r['reflector_buildings'])} buildings", file=sys.stderr)
    for sc, row in out["summary"].items():
        print(f"{sc}: {json.dumps(row)}", file=sys.stderr)
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
