"""City-scale simulator side: the ``city`` scenario, a rooftop base station, coverage — prints JSON.

    python benchmarks/bench_city.py [--quick] [--seconds 120] [--no-pin]

Each case runs ``pipeline.simulate`` (what ``tcse-sumo simulate`` does: SUMO, tracing of every
base station, measurements, Parquet I/O; no estimator) in a fresh child process pinned to one
CPU, so its peak resident memory (``ru_maxrss``) is its own:

* ``city``: the shipped city scenario (several base stations), ``--seconds`` simulated s;
* ``urban_grid_rooftop``: ``urban_grid`` with its base station raised to 40 m (above every
  roof), the case that exhausted memory before the tracer worked within a budget;
* ``urban_grid``: as shipped (one base station), for its coverage;
* ``urban_grid_placed``: ``urban_grid`` with the base stations ``tcse-sumo place-bs
  urban_grid --spacing 150 --height 10`` places (13), for the coverage of a network.

Reported per case: real-time factor (simulated s / wall s, setup included), ms per step per
stage and SUMO's share of the wall time (the floor), peak RSS, vehicles per step, the share of
vehicle-steps with 0, 1, 2, 3 and 4+ paths (all base stations) and per base station.
On ``city`` also the tracer alone: construction of one order-2 tracer per base station and
the time of one order-1 trace of 100 receivers (vehicle positions of the run).

Every case runs twice in fresh processes with empty caches of their own: ``cold`` (the scene
loaded, the tracers' pre-computation made, numba compiling the kernels: a first run) and then
warm (everything from the on-disk caches, as every later run); the warm run's figures are the
case's, the cold one's wall time and real-time factor are under ``cold``.

Targets (``targets``, warm runs): city >= 20x real time on one core with peak RSS <= 2 GB; rooftop
urban_grid >= 20x; one order-2 city tracer built in <= 3 s; 100 receivers at order 1 in <= 2 ms;
city coverage >= 80% of vehicle-steps with >= 1 path and >= 50% with >= 3.
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import _common  # noqa: E402  (sets the thread variables before numpy is imported)

import argparse  # noqa: E402
import json  # noqa: E402
import os  # noqa: E402
import resource  # noqa: E402
import shutil  # noqa: E402
import subprocess  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402

from _common import emit, log, machine_info, median, pin_to_one_cpu  # noqa: E402

CASES = ("city", "urban_grid_rooftop", "urban_grid", "urban_grid_placed")
ROOFTOP_Z_M = 40.0


def case_config(name: str):
    from tcse_sumo.scenario import load_scenario, with_overrides

    if name == "urban_grid_rooftop":
        config = load_scenario("urban_grid")
        x, y, _ = config.base_station.position
        return with_overrides(config, {"base_station.position": [x, y, ROOFTOP_Z_M]})
    if name == "urban_grid_placed":
        import dataclasses

        from tcse_sumo.contract import BaseStation
        from tcse_sumo.placement import PlacementConfig, place_for_scenario

        config = load_scenario("urban_grid")
        placed = place_for_scenario(config, PlacementConfig(spacing_m=150.0, height_m=10.0),
                                    with_coverage=False)
        stations = tuple(BaseStation(i, tuple(p)) for i, p in zip(placed.ids, placed.positions))
        return dataclasses.replace(config, base_station=None, base_stations=stations)
    return load_scenario(name)


def tracer_timings(config, run_dir: Path, repeat: int) -> dict:
    """Order-2 construction per base station; order-1 trace of 100 receivers."""
    import dataclasses

    import numpy as np

    from tcse_sumo.pipeline import build_scene
    from tcse_sumo.raytrace import ImageSourceTracer
    from tcse_sumo.rundir import TRUTH_VEHICLES, read_table

    scene = build_scene(config)
    info = config.run_info()
    order2 = dataclasses.replace(config.radio, max_order=2)
    build_s = []
    for pos in info.station_positions:
        t = time.perf_counter()
        ImageSourceTracer(scene, pos, order2)
        build_s.append(time.perf_counter() - t)
    truth = read_table(run_dir / "truth/vehicles", TRUTH_VEHICLES)
    rx = np.c_[truth["x"], truth["y"], truth["z"]]
    rng = np.random.default_rng(0)
    rx = rx[rng.choice(len(rx), size=min(100, len(rx)), replace=False)]
    order1 = dataclasses.replace(config.radio, max_order=1)
    tracers = [ImageSourceTracer(scene, pos, order1) for pos in info.station_positions]
    per_call = []
    for _ in range(repeat):
        t = time.perf_counter()
        tracers[0].trace(rx)
        per_call.append(time.perf_counter() - t)
    all_stations = []
    for _ in range(repeat):
        t = time.perf_counter()
        for tr in tracers:
            tr.trace(rx)
        all_stations.append(time.perf_counter() - t)
    return {"surfaces": len(scene.surfaces.ids), "base_stations": len(tracers),
            "order2_build_s": build_s, "order2_build_s_max": max(build_s),
            "order1_100rx_ms": 1e3 * median(per_call),
            "order1_100rx_all_stations_ms": 1e3 * median(all_stations)}


def child(name: str, seconds: float, pin: bool, with_tracer: bool) -> dict:
    """One case in this process (the parent reads its JSON from stdout)."""
    cpu = pin_to_one_cpu() if pin else None
    from tcse_sumo.pipeline import simulate

    config = case_config(name)
    with tempfile.TemporaryDirectory(prefix="tcse-city-") as tmp:
        t0, c0 = time.perf_counter(), time.process_time()
        sim, _ = simulate(config, Path(tmp) / "run", seconds=seconds)
        wall, cpu_s = time.perf_counter() - t0, time.process_time() - c0
        d = sim.to_dict()
        out = {
            "pinned_cpu": cpu, "seconds": seconds, "wall_s": wall, "cpu_s": cpu_s,
            "real_time_factor": seconds / wall, "real_time_factor_cpu": seconds / cpu_s,
            "ms_per_step": d["ms_per_step"],
            # the wall time outside the stepping loop: start-up (scene, tracers, SUMO), the
            # run identity, closing the files
            "setup_s": wall - sum(d["stage_s"].values()),
            # the loop alone (the real-time factor of a long run)
            "steady_real_time_factor": 1e3 * d["simulated_s"] / max(d["steps"], 1)
            / max(sum(d["ms_per_step"].values()), 1e-9),
            "sumo_share_of_wall": d["stage_s"]["sumo"] / wall,
            "vehicles": d["vehicles"], "vehicles_per_step": d["vehicle_steps"] / max(d["steps"], 1),
            "coverage": d["coverage"],
            "covered_by_station": {b: c / max(d["vehicle_steps"], 1)
                                   for b, c in d["covered_by_station"].items()},
            "peak_rss_mb_before_tracer_timings":
                resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0,
        }
        if with_tracer:
            out["tracer"] = tracer_timings(config, Path(tmp) / "run", repeat=20)
    out["peak_rss_mb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    return out


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--quick", action="store_true", help="20 s per case")
    p.add_argument("--seconds", type=float, default=120.0)
    p.add_argument("--cases", nargs="+", default=list(CASES), choices=CASES)
    p.add_argument("--no-pin", action="store_true")
    p.add_argument("--child", help=argparse.SUPPRESS)
    p.add_argument("--no-tracer", action="store_true", help=argparse.SUPPRESS)
    args = p.parse_args(argv)
    seconds = 20.0 if args.quick else args.seconds
    if args.child:
        print(json.dumps(child(args.child, seconds, not args.no_pin,
                               args.child == "city" and not args.no_tracer)))
        return 0
    _common.setup_logging()
    results = {}
    with tempfile.TemporaryDirectory(prefix="tcse-city-cache-") as cache:
        # every case twice with its own empty caches: cold (the scene built, the tracers'
        # pre-computation made, numba compiling the kernels) then warm (all from the caches,
        # as every later run of the same scenario)
        env = {**os.environ, "TCSE_SUMO_CACHE_DIR": str(Path(cache) / "tcse"),
               "NUMBA_CACHE_DIR": str(Path(cache) / "numba")}
        for name in args.cases:
            runs = []
            for phase in ("cold", "warm"):
                log.info("case %s, %g s, %s caches", name, seconds, phase)
                cmd = [sys.executable, __file__, "--child", name, "--seconds", str(seconds)]
                if args.no_pin:
                    cmd.append("--no-pin")
                if phase == "cold":
                    cmd.append("--no-tracer")
                done = subprocess.run(cmd, capture_output=True, text=True, env=env)
                if done.returncode:
                    runs.append({"error": done.stderr.strip().splitlines()[-1:]})
                    break
                runs.append(json.loads(done.stdout.strip().splitlines()[-1]))
            if "error" in runs[-1]:
                results[name] = runs[-1]
                continue
            cold, warm = runs
            results[name] = {**warm, "cold": {k: cold[k] for k in (
                "wall_s", "cpu_s", "real_time_factor", "real_time_factor_cpu", "setup_s")}}
            shutil.rmtree(Path(cache) / "tcse", ignore_errors=True)
            shutil.rmtree(Path(cache) / "numba", ignore_errors=True)
    city = results.get("city", {})
    roof = results.get("urban_grid_rooftop", {})
    tracer = city.get("tracer", {})
    cov = city.get("coverage", {})
    targets = {
        "city_rtf_ge_20": city.get("real_time_factor", 0) >= 20,
        "city_peak_rss_le_2GB": 0 < city.get("peak_rss_mb", 1e9) <= 2048,
        "rooftop_rtf_ge_20": roof.get("real_time_factor", 0) >= 20,
        "city_order2_build_le_3s": 0 < tracer.get("order2_build_s_max", 1e9) <= 3.0,
        "city_100rx_order1_le_2ms": 0 < tracer.get("order1_100rx_ms", 1e9) <= 2.0,
        "city_coverage_1plus_ge_80pct": bool(cov) and 1 - cov.get("0", 1) >= 0.8,
        "city_coverage_3plus_ge_50pct": bool(cov) and cov.get("3", 0) + cov.get("4+", 0) >= 0.5,
    }
    emit({"benchmark": "city", "machine": machine_info(), "settings": vars(args),
          "cases": results, "targets": targets})
    return 0


if __name__ == "__main__":
    sys.exit(main())
