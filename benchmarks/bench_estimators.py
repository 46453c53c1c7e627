"""Accuracy and speed of the estimators side by side on one simulated run (prints JSON).

    python benchmarks/bench_estimators.py [--scenario paper_road] [--seconds 900]
        [--skip-vehicles 300] [--seed 1] [--methods dead-reckoning,channel-slam,coop-slam]
        [--set clutter.false_alarm_mean=1 --set clutter.detection_probability=0.9]
        [--option deletion.policy=paper]   # an option table.key of the methods that have it

Simulates the scenario once (same seed for every method), runs every estimator offline over
the same run directory and evaluates it after the first ``--skip-vehicles`` vehicles (the
paper's convergence point: 300). Reports the position and clock-bias error statistics, the
estimator's ms per step, its real-time factor, and the coop-slam gain over each baseline.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time

import _common  # noqa: E402,F401  (sets the BLAS / OpenMP thread variables before numpy)

from tcse_sumo import pipeline  # noqa: E402
from tcse_sumo.configtools import nest_dotted  # noqa: E402
from tcse_sumo.scenario import load_scenario, with_overrides  # noqa: E402


def parse_value(text: str):
    for cast in (int, float):
        try:
            return cast(text)
        except ValueError:
            pass
    return {"true": True, "false": False}.get(text.lower(), text)


def accepts(method: str, options: dict) -> bool:
    """Whether ``method``'s config dataclass has every top-level option key or table (e.g. the
    ``wakeup`` table: tcse only)."""
    import dataclasses

    from tcse_sumo.estimation import ESTIMATORS

    cls = ESTIMATORS[method].config_class
    if not options or cls is None:
        return False
    return set(options) <= {f.name for f in dataclasses.fields(cls)}


def option_fields(method: str) -> set[str]:
    """The top-level option keys and tables of ``method`` (none for a method without options)."""
    import dataclasses

    from tcse_sumo.estimation import ESTIMATORS

    cls = ESTIMATORS[method].config_class
    return {f.name for f in dataclasses.fields(cls)} if cls is not None else set()


def check_options(options: dict, methods: list[str]) -> None:
    """An ``--option`` key that none of ``methods`` has is an error naming it (not dropped)."""
    from tcse_sumo.estimation import check_method

    known: set[str] = set()
    for method in methods:
        check_method(method, "--methods")
        known |= option_fields(method)
    unknown = sorted(set(options) - known)
    if unknown:
        raise SystemExit(f"bench_estimators: --option {unknown[0]!r}: no method of --methods "
                         f"({', '.join(methods)}) has this option; known: {sorted(known)}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default="paper_road")
    ap.add_argument("--seconds", type=float, default=900.0)
    ap.add_argument("--skip-vehicles", type=int, default=300)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--methods", default="dead-reckoning,channel-slam,coop-slam")
    ap.add_argument("--set", action="append", default=[], metavar="SECTION.KEY=VALUE")
    ap.add_argument("--option", action="append", default=[], metavar="[TABLE.]KEY=VALUE",
                    help="an estimator option ([estimator.<method>], dotted into its "
                         "per-component tables), given to every method that has it")
    ap.add_argument("--quick", action="store_true", help="60 s, no vehicles skipped")
    args = ap.parse_args()
    if args.quick:
        args.seconds, args.skip_vehicles = 60.0, 0
    overrides = {}
    for item in args.set:
        key, _, value = item.partition("=")
        overrides[key] = parse_value(value)
    options = nest_dotted({key: parse_value(value) for key, _, value in
                           (item.partition("=") for item in args.option)}, "--option")
    check_options(options, args.methods.split(","))
    config = load_scenario(args.scenario)
    if overrides:
        config = with_overrides(config, overrides)
    out: dict = {"scenario": args.scenario, "seconds": args.seconds, "seed": args.seed,
                 "skip_vehicles": args.skip_vehicles, "overrides": overrides,
                 "options": options, "methods": {}}
    with tempfile.TemporaryDirectory() as tmp:
        sim, _ = pipeline.simulate(config, f"{tmp}/run", seconds=args.seconds, seed=args.seed)
        out["vehicles"] = sim.vehicles
        out["steps"] = sim.steps
        for method in args.methods.split(","):
            t0 = time.perf_counter()
            opts = options if accepts(method, options) else None
            res = pipeline.estimate(f"{tmp}/run", f"{tmp}/{method}", method=method,
                                    seed=args.seed, options=opts)
            wall = time.perf_counter() - t0
            m = pipeline.evaluate(f"{tmp}/run", f"{tmp}/{method}", skip_vehicles=args.skip_vehicles)
            out["methods"][method] = {
                "position_error_m": m.position_error_m.__dict__,
                "clock_bias_error_m": m.clock_bias_error_m.__dict__,
                "coverage": m.coverage,
                "position_error_by_source_m": {k: v.__dict__ for k, v in
                                               m.position_error_by_source_m.items()},
                "clock_bias_error_by_source_m": {k: v.__dict__ for k, v in
                                                 m.clock_bias_error_by_source_m.items()},
                "wakeup": m.wakeup,
                "map": {k: v for k, v in m.extra.get("map", {}).items()},
                "ms_per_step": 1e3 * wall / max(res.steps, 1),
                "real_time_factor": sim.simulated_s / wall,
            }
            print(f"{method}: median {m.position_error_m.median:.3f} m, "
                  f"{1e3 * wall / max(res.steps, 1):.2f} ms/step", file=sys.stderr)
    methods = out["methods"]
    if "coop-slam" in methods:
        base = methods["coop-slam"]["position_error_m"]["median"]
        out["coop_slam_gain"] = {
            name: 1.0 - base / v["position_error_m"]["median"]
            for name, v in methods.items() if name != "coop-slam"
        }
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
