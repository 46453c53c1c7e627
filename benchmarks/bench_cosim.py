"""The whole simulator side (what ``tcse-sumo simulate`` does): ``pipeline.simulate`` on the
shipped scenarios, max_order 1 and 2, chunked (``[cosim] chunk_steps = 50``) and per-step
lockstep (``chunk_steps = 1``), with pass/fail of the real-time targets.

Prints ONE JSON document to stdout (log on stderr). Usage::

    python benchmarks/bench_cosim.py            # full (~3-4 min on 2 cores)
    python benchmarks/bench_cosim.py --quick    # smoke check (a few seconds)

Runs (each writes a parquet run directory to a temp dir that is deleted afterwards); all runs
of one repeat are made round-robin, so every ratio compares runs measured side by side:

* ``paper_road``, ``--paper-seconds`` (600; quick 30) simulated s, max_order 1 and 2, each with
  ``chunk_steps`` 50 (shipped) and 1 (true per-step lockstep);
* ``urban_grid`` as shipped (~83 vehicles in steady state) and ``urban_grid_100``: the same with
  SUMO ``--scale 1.2`` (``sumo.extra_args``; ~100 vehicles in steady state), ``--urban-seconds``
  (300; quick 30) simulated s from t = 0 (warm-up included), max_order 1 and 2. urban_grid_100
  is also run for only the first ``--window-start`` s (120; quick 15): the same seed gives the
  same traffic, so the difference of the two runs is the cost of the steady-state window
  [window-start, urban-seconds] alone (stage by stage), free of the warm-up ramp and of setup.

Reported per run (medians over ``--repeat``): real-time factor (simulated s / wall s, wall
including scene loading, tracer construction and SUMO start, as ``simulate`` reports it), the
same on the process CPU time (robust against other processes on the machine; SUMO runs in
process through libsumo, so it is included), the loop-only factor (simulated s / sum of stage
times), ms per step split into sumo, raytrace,
measurements, io and other (wall minus stages: setup and per-chunk bookkeeping), vehicles,
vehicle-steps, mean vehicles per step and the share of positions with 0..5+ paths.

Targets (pass/fail in ``targets``):

* paper_road, shipped settings (max_order 1, chunk 50), 600 s: real-time factor >= 200 on ONE
  core: the process is pinned to one CPU (``--no-pin`` to disable) and BLAS/OpenMP are forced
  single-threaded (OMP_NUM_THREADS=1 etc. set in ``_common`` before numpy is imported);
* urban_grid_100 (max_order 1 as shipped), the ~100-vehicle steady-state window: >= 20.
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import _common  # noqa: E402  (sets the thread variables before numpy is imported)

import argparse  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402

from _common import emit, hist_dict_shares, log, machine_info, median, summary  # noqa: E402
from tcse_sumo.pipeline import STAGES, simulate  # noqa: E402
from tcse_sumo.scenario import load_scenario, with_overrides  # noqa: E402

TARGET_PAPER_RTF = 200.0
TARGET_URBAN100_RTF = 20.0
URBAN_SCALE = 1.2  # SUMO --scale giving ~100 vehicles in urban_grid after the 120 s ramp (seed 1)


def parse_args(argv=None) -> argparse.Namespace:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--quick", action="store_true", help="short runs, 1 repeat (smoke check)")
    p.add_argument("--seconds", type=float,
                   help="simulated seconds of every run (overrides the two below)")
    p.add_argument("--paper-seconds", type=float, help="paper_road seconds (600; quick 30)")
    p.add_argument("--urban-seconds", type=float, help="urban_grid seconds (300; quick 30)")
    p.add_argument("--window-start", type=float,
                   help="urban_grid steady-state window start [s] (120; quick 15)")
    p.add_argument("--repeat", type=int, help="repeats, medians reported (3; quick 1)")
    p.add_argument("--urban-scale", type=float, default=URBAN_SCALE,
                   help="SUMO --scale of the urban_grid_100 variant")
    p.add_argument("--orders", nargs="+", type=int, default=[1, 2])
    p.add_argument("--seed", type=int, default=None, help="master seed (default: scenario's)")
    p.add_argument("--no-lockstep", action="store_true", help="skip the chunk_steps = 1 runs")
    p.add_argument("--no-pin", action="store_true", help="do not pin the process to one CPU")
    p.add_argument("-v", "--verbose", action="store_true")
    a = p.parse_args(argv)
    q = a.quick
    a.paper_seconds = a.seconds or a.paper_seconds or (30.0 if q else 600.0)
    a.urban_seconds = a.seconds or a.urban_seconds or (30.0 if q else 300.0)
    a.window_start = a.window_start or (15.0 if q else 120.0)
    a.repeat = a.repeat or (1 if q else 3)
    if a.window_start >= a.urban_seconds:
        p.error("--window-start must be below the urban_grid seconds")
    return a


def make_runs(args) -> list[dict]:
    """Every (label, config, seconds) to simulate in one repeat."""
    runs = []
    paper = load_scenario("paper_road")
    for order in args.orders:
        for chunk in ([50] if args.no_lockstep else [50, 1]):
            cfg = with_overrides(paper, {"radio.max_order": order, "cosim.chunk_steps": chunk})
            runs.append({"label": f"paper_road/order{order}/chunk{chunk}", "group": "paper_road",
                         "order": order, "chunk_steps": chunk, "config": cfg,
                         "seconds": args.paper_seconds})
    urban = load_scenario("urban_grid")
    variants = {
        "urban_grid": ({}, "as shipped"),
        "urban_grid_100": ({"sumo.extra_args": ["--scale", repr(args.urban_scale)]},
                           f"SUMO --scale {args.urban_scale}"),
    }
    for variant, (extra, how) in variants.items():
        for order in args.orders:
            cfg = with_overrides(urban, {"radio.max_order": order, **extra})
            parts = [(args.urban_seconds, "full")]
            if variant == "urban_grid_100":  # the steady-state window of the target
                parts.append((args.window_start, "head"))
            for seconds, part in parts:
                runs.append({"label": f"{variant}/order{order}/{part}", "group": variant,
                             "how": how, "order": order, "chunk_steps": cfg.cosim.chunk_steps,
                             "config": cfg, "seconds": seconds, "part": part})
    return runs


def run_once(run: dict, seed) -> dict:
    """One simulate() into a temp dir; adds the CPU seconds of the call (``cpu_s``)."""
    with tempfile.TemporaryDirectory(prefix="tcse-bench-") as tmp:
        cpu0 = time.process_time()
        result, _ = simulate(run["config"], Path(tmp) / "run", seconds=run["seconds"], seed=seed)
        cpu = time.process_time() - cpu0
    d = result.to_dict()
    d.pop("run_dir")
    d["cpu_s"] = cpu
    return d


def summarise(run: dict, results: list[dict]) -> dict:
    """Medians over repeats of one run."""
    first = results[0]
    steps = first["steps"]
    stage_sum = [sum(r["stage_s"][s] for s in STAGES) for r in results]
    ms = {s: 1e3 * median([r["stage_s"][s] for r in results]) / steps
          for s in STAGES if s != "estimator"}
    ms["other"] = 1e3 * median([r["wall_s"] - t for r, t in zip(results, stage_sum)]) / steps
    ms["total"] = 1e3 * median([r["wall_s"] for r in results]) / steps
    deterministic = all(r["vehicle_steps"] == first["vehicle_steps"]
                        and r["paths_per_position"] == first["paths_per_position"]
                        for r in results)
    return {
        "order": run["order"],
        "chunk_steps": run["chunk_steps"],
        "simulated_s": first["simulated_s"],
        "steps": steps,
        "real_time_factor": summary([r["real_time_factor"] for r in results]),
        "cpu_real_time_factor": median([r["simulated_s"] / r["cpu_s"] for r in results]),
        "loop_real_time_factor": median([first["simulated_s"] / t for t in stage_sum]),
        "wall_s": summary([r["wall_s"] for r in results]),
        "cpu_over_wall": median([r["cpu_s"] / r["wall_s"] for r in results]),
        "ms_per_step": ms,
        "vehicles": first["vehicles"],
        "vehicle_steps": first["vehicle_steps"],
        "mean_vehicles_per_step": first["vehicle_steps"] / max(steps, 1),
        "mean_paths_per_vehicle_step": sum(first["paths_by_kind"].values())
        / max(first["vehicle_steps"], 1),
        "paths_per_position_share": hist_dict_shares(first["paths_per_position"]),
        "paths_by_kind": first["paths_by_kind"],
        "deterministic_over_repeats": deterministic,
    }


def window(full: list[dict], head: list[dict], t0: float, t1: float) -> dict:
    """Cost of the simulated window [t0, t1] = full run minus head run (same seed), medians."""
    steps = full[0]["steps"] - head[0]["steps"]
    sim_s = full[0]["simulated_s"] - head[0]["simulated_s"]
    vs = full[0]["vehicle_steps"] - head[0]["vehicle_steps"]
    walls = [f["wall_s"] - h["wall_s"] for f, h in zip(full, head)]
    ms = {s: 1e3 * median([f["stage_s"][s] - h["stage_s"][s] for f, h in zip(full, head)])
          / steps for s in STAGES if s != "estimator"}
    ms["other"] = 1e3 * median([
        (f["wall_s"] - sum(f["stage_s"].values())) - (h["wall_s"] - sum(h["stage_s"].values()))
        for f, h in zip(full, head)]) / steps
    ms["total"] = 1e3 * median(walls) / steps
    hist = {int(k): v - int(head[0]["paths_per_position"].get(k, 0))
            for k, v in full[0]["paths_per_position"].items()}
    paths = sum(full[0]["paths_by_kind"].values()) - sum(head[0]["paths_by_kind"].values())
    return {
        "window_s": [t0, t1],
        "steps": steps,
        "mean_vehicles_per_step": vs / max(steps, 1),
        "real_time_factor": summary([sim_s / w for w in walls]),
        "cpu_real_time_factor": median([sim_s / (f["cpu_s"] - h["cpu_s"])
                                        for f, h in zip(full, head)]),
        "ms_per_step": ms,
        "us_per_vehicle_step": 1e3 * ms["total"] / max(vs / max(steps, 1), 1e-9),
        "mean_paths_per_vehicle_step": paths / max(vs, 1),
        "paths_per_position_share": hist_dict_shares(hist),
    }


def main(argv=None) -> int:
    args = parse_args(argv)
    _common.setup_logging(args.verbose)
    pinned = None if args.no_pin else _common.pin_to_one_cpu()
    runs = make_runs(args)
    wall0 = time.perf_counter()

    # first simulate() of a process pays one-time costs (lazy imports, first SUMO start)
    cold = run_once({"config": load_scenario("paper_road"), "seconds": 10.0}, args.seed)
    log.info("cold 10 s paper_road run: simulate wall %.2f s", cold["wall_s"])

    results: dict[str, list[dict]] = {r["label"]: [] for r in runs}
    for rep in range(args.repeat):
        for run in runs:  # round-robin: every repeat measures all runs side by side
            t = time.perf_counter()
            results[run["label"]].append(run_once(run, args.seed))
            log.info("repeat %d/%d %-32s %6.2f s wall, RTF %.1f", rep + 1, args.repeat,
                     run["label"], time.perf_counter() - t,
                     results[run["label"]][-1]["real_time_factor"])

    doc: dict = {
        "benchmark": "bench_cosim",
        "mode": "quick" if args.quick else "full",
        "machine": machine_info(pinned),
        "settings": {
            "repeat": args.repeat, "paper_seconds": args.paper_seconds,
            "urban_seconds": args.urban_seconds, "window_start_s": args.window_start,
            "urban_100_sumo_scale": args.urban_scale, "format": "parquet",
            "seed": "scenario seed (1)" if args.seed is None else args.seed,
            "estimator": "none (tcse-sumo simulate)", "statistic": "median over repeats",
        },
        "cold_first_run": {"what": "first simulate() in the process, paper_road 10 s "
                                   "(one-time costs; not part of any run below)",
                           "wall_s": cold["wall_s"], "real_time_factor": cold["real_time_factor"]},
        "runs": {},
    }
    by_label = {r["label"]: r for r in runs}
    for label, run in by_label.items():
        if run.get("part") == "head":
            continue
        key = label[:-len("/full")] if label.endswith("/full") else label
        entry = summarise(run, results[label])
        head_label = key + "/head"
        if run.get("part") == "full":
            entry["how"] = run["how"]
        if head_label in results:
            entry["steady_state_window"] = window(results[label], results[head_label],
                                                  args.window_start, args.urban_seconds)
        doc["runs"][key] = entry

    # chunking gain, side by side
    gains = {}
    for order in args.orders:
        a = doc["runs"].get(f"paper_road/order{order}/chunk50")
        b = doc["runs"].get(f"paper_road/order{order}/chunk1")
        if a and b:
            gains[f"order{order}"] = {
                "rtf_chunk50": a["real_time_factor"]["median"],
                "rtf_chunk1": b["real_time_factor"]["median"],
                "speedup": a["real_time_factor"]["median"] / b["real_time_factor"]["median"],
                "ms_per_step_chunk50": a["ms_per_step"],
                "ms_per_step_chunk1": b["ms_per_step"],
            }
    doc["chunking_gain_paper_road"] = gains

    targets = {}
    pr = doc["runs"].get("paper_road/order1/chunk50")
    if pr:
        v = pr["real_time_factor"]["median"]
        targets["paper_road_one_core_200x"] = {
            "what": f"paper_road max_order 1, chunk 50, {args.paper_seconds:.0f} s, "
                    "simulate() wall incl. setup, one pinned CPU, single-threaded BLAS",
            "value": v, "target": TARGET_PAPER_RTF, "pass": v >= TARGET_PAPER_RTF,
            "cpu_time_value": pr["cpu_real_time_factor"],
            "loop_only_value": pr["loop_real_time_factor"],
        }
    ug = doc["runs"].get("urban_grid_100/order1")
    if ug:
        w = ug["steady_state_window"]
        v = w["real_time_factor"]["median"]
        targets["urban_grid_100_vehicles_20x"] = {
            "what": f"urban_grid_100 max_order 1, window {w['window_s']} s "
                    f"({w['mean_vehicles_per_step']:.1f} vehicles/step)",
            "value": v, "target": TARGET_URBAN100_RTF, "pass": v >= TARGET_URBAN100_RTF,
            "cpu_time_value": w["cpu_real_time_factor"],
            "whole_run_incl_warmup_value": ug["real_time_factor"]["median"],
        }
    doc["targets"] = targets
    doc["summary"] = {
        key: {
            "rtf": e["real_time_factor"]["median"],
            "rtf_cpu": e["cpu_real_time_factor"],
            "ms_per_step": {k: v for k, v in e["ms_per_step"].items()},
            "vehicles": e["vehicles"],
            "vehicle_steps": e["vehicle_steps"],
            "veh_per_step": e["mean_vehicles_per_step"],
            "paths_per_vehicle_step": e["mean_paths_per_vehicle_step"],
            "paths_per_position_share": e["paths_per_position_share"],
            **({"window": {
                "s": e["steady_state_window"]["window_s"],
                "veh_per_step": e["steady_state_window"]["mean_vehicles_per_step"],
                "rtf": e["steady_state_window"]["real_time_factor"]["median"],
                "rtf_cpu": e["steady_state_window"]["cpu_real_time_factor"],
                "ms_per_step": e["steady_state_window"]["ms_per_step"],
                "paths_per_position_share": e["steady_state_window"]["paths_per_position_share"],
            }} if "steady_state_window" in e else {}),
        }
        for key, e in doc["runs"].items()
    }
    doc["summary"]["targets"] = {k: {"value": t["value"], "cpu_time_value": t["cpu_time_value"],
                                     "target": t["target"], "pass": t["pass"]}
                                 for k, t in targets.items()}
    if args.quick:
        doc["targets_note"] = "quick mode: short runs, targets are indicative only"
    doc["total_wall_s"] = time.perf_counter() - wall0
    emit(doc)
    return 0


if __name__ == "__main__":
    sys.exit(main())
