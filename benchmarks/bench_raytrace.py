"""Ray-tracing throughput of ImageSourceTracer on the shipped scenarios (receivers = real SUMO
vehicle positions), Embree segment-query rate vs trimesh's pure-Python intersector, and the
per-step cost (excluding SUMO) of urban_grid with 100 vehicles.

Prints ONE JSON document to stdout (log on stderr). Usage::

    python benchmarks/bench_raytrace.py            # full (~2-3 min on 2 cores)
    python benchmarks/bench_raytrace.py --quick    # smoke check (a few seconds)

What it does, per scenario (paper_road, urban_grid):

1. SUMO (TrafficSimulation, libsumo, the scenario's seed) runs ``--warmup`` s (discarded), then
   ``--seconds`` s whose vehicle states are collected (antenna positions per step).
2. For max_order 1 and 2 (ground on, as shipped): tracer construction time (transmitter-only
   pre-computation), then side by side in every repeat

   * lockstep: ``tracer.trace(positions of one step)`` for every step;
   * chunked:  ``tracer.trace(positions of chunk_steps steps)`` (what the pipeline does,
     ``[cosim] chunk_steps = 50``);

   reporting medians over ``--repeat`` of paths/s, vehicle-steps/s, ms/step, and (from the
   traced paths, identical for both batchings, checked) vehicles/step, paths per vehicle-step and
   the share of positions with 0, 1, 2, 3, 4, 5+ paths; plus a sweep of the cost per position
   over the number of positions per ``trace`` call (``--sweep-sizes``).
3. ``Scene.occluded`` (Embree) on ``--segments`` random segments in the scene's bounding box, and
   side by side trimesh's ``RayMeshIntersector`` (pure Python + rtree) on the first
   ``--trimesh-segments`` of them: ``intersects_any`` (infinite rays, as asked) and the
   segment-equivalent first hit (``intersects_id`` with locations, hit closer than the segment
   end), which is checked against Embree.
4. urban_grid with exactly ``--vehicles`` vehicles per step: each collected step's vehicles,
   padded (seeded) with vehicle positions drawn from other collected steps (or cut), traced and
   measured (MeasurementModel) lockstep and chunked: the simulator cost per step excluding SUMO
   and the run-directory writing.

The process is pinned to one CPU (``--no-pin`` to disable) and BLAS/OpenMP are single-threaded
(set in ``_common`` before numpy is imported).
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import _common  # noqa: E402  (sets the thread variables before numpy is imported)

import argparse  # noqa: E402
import dataclasses  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

from _common import Stopwatch, emit, log, machine_info, median, share_hist, summary  # noqa: E402
from tcse_sumo.measurements import MeasurementModel  # noqa: E402
from tcse_sumo.pipeline import build_scene  # noqa: E402
from tcse_sumo.raytrace import KIND_NAMES, ImageSourceTracer  # noqa: E402
from tcse_sumo.scenario import load_scenario  # noqa: E402
from tcse_sumo.traffic import TrafficSimulation  # noqa: E402
from tcse_sumo.traffic.states import VehicleStates  # noqa: E402

SEED = 20240611
WARMUP_S = {"paper_road": 20.0, "urban_grid": 120.0}


def parse_args(argv=None) -> argparse.Namespace:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--quick", action="store_true", help="tiny sizes, 1 repeat (smoke check)")
    p.add_argument("--seconds", type=float, help="simulated seconds collected after warm-up "
                   "(default 120; quick 5)")
    p.add_argument("--warmup", type=float, help="warm-up seconds for every scenario (default "
                   "paper_road 20, urban_grid 120; quick 10 / 60)")
    p.add_argument("--repeat", type=int, help="timing repeats, medians reported (default 5; "
                   "quick 1)")
    p.add_argument("--chunk-steps", type=int, default=50, help="steps per chunked trace call")
    p.add_argument("--segments", type=int, help="segments for the Embree rate (default 1e6; "
                   "quick 1e5)")
    p.add_argument("--trimesh-segments", type=int, help="segments for trimesh's pure-Python "
                   "intersector (default 5000; quick 500)")
    p.add_argument("--vehicles", type=int, default=100, help="vehicles per step for the "
                   "urban_grid fixed-load section")
    p.add_argument("--sweep-sizes", nargs="+", type=int,
                   default=[8, 100, 500, 1000, 2000, 4000, 8000],
                   help="positions per trace call for the batch-size sweep")
    p.add_argument("--sweep-positions", type=int, help="positions traced per sweep size "
                   "(default 16000; quick 2000)")
    p.add_argument("--scenarios", nargs="+", default=["paper_road", "urban_grid"])
    p.add_argument("--orders", nargs="+", type=int, default=[1, 2])
    p.add_argument("--no-pin", action="store_true", help="do not pin the process to one CPU")
    p.add_argument("-v", "--verbose", action="store_true")
    a = p.parse_args(argv)
    q = a.quick
    a.seconds = a.seconds if a.seconds is not None else (5.0 if q else 120.0)
    a.repeat = a.repeat if a.repeat is not None else (1 if q else 5)
    a.sweep_positions = a.sweep_positions or (2000 if q else 16000)
    a.segments = a.segments if a.segments is not None else (100_000 if q else 1_000_000)
    a.trimesh_segments = (a.trimesh_segments if a.trimesh_segments is not None
                          else (500 if q else 5000))
    return a


# -- SUMO ------------------------------------------------------------------------------------

def collect_states(config, warmup_s: float, seconds: float) -> tuple[list[VehicleStates], dict]:
    """Vehicle states of ``seconds`` simulated after ``warmup_s`` (libsumo, scenario seed)."""
    slot = config.time.slot_s
    n_warm = int(round(warmup_s / slot))
    n_keep = int(round(seconds / slot))
    states: list[VehicleStates] = []
    with TrafficSimulation(config.sumo, slot, config.vehicles.antenna_height_m,
                           config.scenario.seed) as traffic:
        with Stopwatch() as sw_warm:
            for _ in range(n_warm):
                traffic.step()
        with Stopwatch() as sw:
            for _ in range(n_keep):
                states.append(traffic.step())
    counts = np.array([len(s) for s in states])
    info = {
        "warmup_s": warmup_s,
        "collected_s": seconds,
        "steps": n_keep,
        "vehicles_per_step": {"mean": float(counts.mean()), "min": int(counts.min()),
                              "max": int(counts.max())},
        "distinct_vehicles": len({v for s in states for v in s.ids}),
        "sumo_ms_per_step": 1e3 * sw.wall / max(n_keep, 1),
        "sumo_warmup_wall_s": sw_warm.wall,
    }
    return states, info


# -- tracing ---------------------------------------------------------------------------------

def path_stats(rx_index: np.ndarray, kind: np.ndarray, n_positions: int, n_steps: int) -> dict:
    """Path statistics of traced paths (rx_index over all ``n_positions`` positions)."""
    per_pos = np.bincount(rx_index, minlength=n_positions)
    kinds, counts = np.unique(kind, return_counts=True)
    return {
        "vehicle_steps": n_positions,
        "mean_vehicles_per_step": n_positions / max(n_steps, 1),
        "paths": int(rx_index.size),
        "mean_paths_per_vehicle_step": rx_index.size / max(n_positions, 1),
        "paths_per_position_share": share_hist(per_pos),
        "paths_by_kind": {KIND_NAMES[k]: int(c) for k, c in zip(kinds, counts)},
    }


def bench_tracer(scene, config, order: int, states, args) -> dict:
    radio = dataclasses.replace(config.radio, max_order=order, ground=True)
    tx = np.asarray(config.base_station.position, dtype=float)
    build_s = []
    for _ in range(max(args.repeat, 1)):
        t = time.perf_counter()
        tracer = ImageSourceTracer(scene, tx, radio)
        build_s.append(time.perf_counter() - t)
    per_step = [np.asarray(s.positions, dtype=float).reshape(-1, 3) for s in states]
    cs = args.chunk_steps
    chunks = [np.concatenate(per_step[i:i + cs]).reshape(-1, 3)
              for i in range(0, len(per_step), cs)]
    n_pos = sum(len(p) for p in per_step)
    n_steps = len(per_step)

    # consistency + statistics (untimed)
    chunk_paths = [tracer.trace(c) for c in chunks]
    n_paths_chunked = sum(len(p) for p in chunk_paths)
    n_paths_lockstep = sum(len(tracer.trace(p)) for p in per_step)
    all_rx, off = [], 0
    for c, p in zip(chunks, chunk_paths):
        all_rx.append(p.rx_index + off)
        off += len(c)
    rx_all = np.concatenate(all_rx) if all_rx else np.zeros(0, np.int64)
    kind_all = np.concatenate([p.kind for p in chunk_paths]) if chunk_paths else np.zeros(0, int)
    stats = path_stats(rx_all, kind_all, n_pos, n_steps)

    lock_s, chunk_s, lock_cpu, chunk_cpu = [], [], [], []
    for _ in range(args.repeat):  # side by side, alternating
        with Stopwatch() as sw:
            for p in per_step:
                tracer.trace(p)
        lock_s.append(sw.wall)
        lock_cpu.append(sw.cpu)
        with Stopwatch() as sw:
            for c in chunks:
                tracer.trace(c)
        chunk_s.append(sw.wall)
        chunk_cpu.append(sw.cpu)

    def rates(times, cpu) -> dict:
        w = median(times)
        return {
            "wall_s": summary(times),
            "cpu_s_median": median(cpu),
            "ms_per_step": 1e3 * w / n_steps,
            "us_per_vehicle_step": 1e6 * w / max(n_pos, 1),
            "vehicle_steps_per_s": n_pos / w,
            "paths_per_s": n_paths_chunked / w,
            "paths_per_cpu_s": n_paths_chunked / median(cpu),
            "steps_per_s": n_steps / w,
        }

    lock, chunk = rates(lock_s, lock_cpu), rates(chunk_s, chunk_cpu)
    return {
        "order": order,
        "ground": True,
        "order1_surfaces": int(tracer.order1.size),
        "order2_pairs": int(len(tracer.order2)),
        "construction_s": summary(build_s),
        **stats,
        "lockstep": lock,
        f"chunked_{cs}": chunk,
        "chunked_speedup": median(lock_s) / median(chunk_s),
        "lockstep_and_chunked_paths_equal": n_paths_lockstep == n_paths_chunked,
    }


def bench_batch_sizes(scene, config, order: int, states, args) -> dict:
    """Chunked cost per position vs positions per trace call (consecutive collected positions,
    ``--sweep-positions`` of them per size, side by side in every repeat)."""
    radio = dataclasses.replace(config.radio, max_order=order, ground=True)
    tracer = ImageSourceTracer(scene, np.asarray(config.base_station.position), radio)
    pos = np.concatenate([s.positions for s in states]).reshape(-1, 3)
    sizes = [n for n in args.sweep_sizes if n <= len(pos)]
    times: dict[int, list[float]] = {n: [] for n in sizes}
    used = {n: min(len(pos) // n, max(args.sweep_positions // n, 1)) * n for n in sizes}
    for _ in range(args.repeat):
        for n in sizes:
            t = time.perf_counter()
            for i in range(0, used[n], n):
                tracer.trace(pos[i:i + n])
            times[n].append(time.perf_counter() - t)
    us = {str(n): 1e6 * median(times[n]) / used[n] for n in sizes}
    best = min(us, key=us.get) if us else None
    return {"us_per_position": us, "fastest_batch": int(best) if best else None}


# -- Embree vs trimesh -----------------------------------------------------------------------

def random_segments(scene, n: int, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """Segments between uniform points of the scene's bounding box (+10 m margin in x, y;
    z from 0.5 m to 1.2 x the tallest building)."""
    lo, hi = scene.bounds
    lo = lo - np.array([10.0, 10.0, 0.0])
    hi = hi + np.array([10.0, 10.0, 0.0])
    lo[2], hi[2] = 0.5, 1.2 * max(hi[2], 1.0)
    start = rng.uniform(lo, hi, size=(n, 3))
    end = rng.uniform(lo, hi, size=(n, 3))
    return start, end


def bench_segments(scene, args, rng) -> dict:
    import trimesh

    start, end = random_segments(scene, args.segments, rng)
    emb_s = []
    blocked = None
    for _ in range(args.repeat):
        t = time.perf_counter()
        blocked = scene.occluded(start, end)
        emb_s.append(time.perf_counter() - t)
    m = min(args.trimesh_segments, args.segments)
    s_small, e_small = start[:m], end[:m]
    emb_small_s = []
    for _ in range(args.repeat):
        t = time.perf_counter()
        blocked_small = scene.occluded(s_small, e_small)
        emb_small_s.append(time.perf_counter() - t)

    # trimesh's pure-Python intersector, same mesh (world frame), same segments
    delta = e_small - s_small
    length = np.linalg.norm(delta, axis=1)
    unit = delta / length[:, None]
    eps = 1e-4
    origins = s_small + eps * unit
    t = time.perf_counter()
    inter = trimesh.ray.ray_triangle.RayMeshIntersector(scene.mesh)
    inter.intersects_any(origins[:2], unit[:2])  # builds the rtree of triangles
    tree_s = time.perf_counter() - t
    any_s, seg_s = [], []
    tri_blocked = None
    for _ in range(args.repeat):
        t = time.perf_counter()
        inter.intersects_any(origins, unit)
        any_s.append(time.perf_counter() - t)
        t = time.perf_counter()
        tri, ray, loc = inter.intersects_id(origins, unit, multiple_hits=False,
                                            return_locations=True)
        dist = np.einsum("ij,ij->i", loc - origins[ray], unit[ray])
        tri_blocked = np.zeros(m, dtype=bool)
        tri_blocked[ray[dist < length[ray] - 2 * eps]] = True
        seg_s.append(time.perf_counter() - t)
    emb_rate = args.segments / median(emb_s)
    emb_small_rate = m / median(emb_small_s)
    any_rate = m / median(any_s)
    seg_rate = m / median(seg_s)
    return {
        "triangles": int(len(scene.mesh.faces)),
        "embree": {
            "segments": args.segments,
            "blocked_share": float(blocked.mean()),
            "wall_s": summary(emb_s),
            "segments_per_s": emb_rate,
            "same_small_batch": {"segments": m, "wall_s": summary(emb_small_s),
                                 "segments_per_s": emb_small_rate},
        },
        "trimesh_ray_triangle": {
            "segments": m,
            "rtree_build_s": tree_s,
            "intersects_any": {"wall_s": summary(any_s), "rays_per_s": any_rate},
            "segment_first_hit": {"wall_s": summary(seg_s), "segments_per_s": seg_rate,
                                  "agreement_with_embree": float(
                                      np.mean(tri_blocked == blocked_small))},
        },
        "speed_ratio_embree_vs_intersects_any": emb_rate / any_rate,
        "speed_ratio_same_batch_vs_intersects_any": emb_small_rate / any_rate,
        "speed_ratio_embree_vs_segment_first_hit": emb_rate / seg_rate,
    }


# -- fixed load: urban_grid with N vehicles --------------------------------------------------

def fixed_load_states(states: list[VehicleStates], n: int, rng) -> list[VehicleStates]:
    """Every step with exactly ``n`` vehicles: its own (cut to n) plus padding drawn from the
    vehicles of other collected steps (ids ``pad<j>``, stable per padding slot)."""
    pool_pos = np.concatenate([s.positions for s in states])
    pool_speed = np.concatenate([s.speed_mps for s in states])
    pool_heading = np.concatenate([s.heading_rad for s in states])
    out = []
    for s in states:
        k = min(len(s), n)
        pad = n - k
        pick = rng.integers(0, len(pool_pos), size=pad)
        out.append(VehicleStates(
            step=s.step, time_s=s.time_s,
            ids=tuple(s.ids[:k]) + tuple(f"pad{j}" for j in range(pad)),
            positions=np.concatenate([s.positions[:k], pool_pos[pick]]),
            speed_mps=np.concatenate([s.speed_mps[:k], pool_speed[pick]]),
            heading_rad=np.concatenate([s.heading_rad[:k], pool_heading[pick]]),
        ))
    return out


def bench_fixed_load(scene, config, states, order: int, args) -> dict:
    radio = dataclasses.replace(config.radio, max_order=order, ground=True)
    tracer = ImageSourceTracer(scene, np.asarray(config.base_station.position), radio)
    cs = args.chunk_steps
    groups = {"lockstep": [[s] for s in states],
              f"chunked_{cs}": [states[i:i + cs] for i in range(0, len(states), cs)]}
    times: dict[str, dict[str, list[float]]] = {
        g: {"raytrace": [], "measurements": [], "cpu": []} for g in groups}
    n_paths = 0
    for _ in range(args.repeat):
        for g, chunks in groups.items():  # side by side
            model = MeasurementModel(config.noise, config.clutter, config.gnss,
                                     config.time.slot_s, np.random.default_rng(SEED))
            rt = ms = 0.0
            n_paths = 0
            cpu0 = time.process_time()
            for chunk in chunks:
                t0 = time.perf_counter()
                pos = np.concatenate([st.positions for st in chunk]).reshape(-1, 3)
                paths = tracer.trace(pos)
                t1 = time.perf_counter()
                model.measure(chunk, paths)
                t2 = time.perf_counter()
                rt += t1 - t0
                ms += t2 - t1
                n_paths += len(paths)
            times[g]["cpu"].append(time.process_time() - cpu0)
            times[g]["raytrace"].append(rt)
            times[g]["measurements"].append(ms)
    n_steps = len(states)
    out = {"order": order, "paths_per_vehicle_step": n_paths / (n_steps * args.vehicles)}
    for g in groups:
        rt = median(times[g]["raytrace"])
        ms = median(times[g]["measurements"])
        tot = median([a + b for a, b in zip(times[g]["raytrace"], times[g]["measurements"])])
        out[g] = {
            "ms_per_step": {"raytrace": 1e3 * rt / n_steps, "measurements": 1e3 * ms / n_steps,
                            "total": 1e3 * tot / n_steps},
            "real_time_factor_excl_sumo_and_io": n_steps * config.time.slot_s / tot,
            "cpu_real_time_factor_excl_sumo_and_io":
                n_steps * config.time.slot_s / median(times[g]["cpu"]),
        }
    return out


def make_summary(doc: dict, args) -> dict:
    """The key figures (what benchmarks/README.md quotes)."""
    out: dict = {}
    ck = f"chunked_{args.chunk_steps}"
    for name, e in doc["scenarios"].items():
        sc: dict = {"veh_per_step": e["traffic"]["vehicles_per_step"]["mean"],
                    "sumo_ms_per_step": e["traffic"]["sumo_ms_per_step"]}
        for order, o in e["orders"].items():
            sc[f"order{order}"] = {
                "construction_s": o["construction_s"]["median"],
                "paths_per_vehicle_step": o["mean_paths_per_vehicle_step"],
                "paths_per_position_share": o["paths_per_position_share"],
                "lockstep": {k: o["lockstep"][k] for k in
                             ("ms_per_step", "paths_per_s", "vehicle_steps_per_s")},
                ck: {k: o[ck][k] for k in ("ms_per_step", "paths_per_s", "vehicle_steps_per_s")},
                "chunked_speedup": o["chunked_speedup"],
                "us_per_position_by_batch": o["batch_size_sweep"]["us_per_position"],
            }
        q = e["segment_queries"]
        sc["segments"] = {
            "embree_per_s": q["embree"]["segments_per_s"],
            "trimesh_intersects_any_per_s": q["trimesh_ray_triangle"]["intersects_any"]["rays_per_s"],
            "ratio": q["speed_ratio_embree_vs_intersects_any"],
            "ratio_same_batch": q["speed_ratio_same_batch_vs_intersects_any"],
            "agreement": q["trimesh_ray_triangle"]["segment_first_hit"]["agreement_with_embree"],
        }
        fixed = e.get(f"fixed_{args.vehicles}_vehicles")
        if fixed:
            sc[f"fixed_{args.vehicles}_vehicles"] = {
                f"order{order}": {g: {"ms_per_step": f[g]["ms_per_step"],
                                      "rtf_excl_sumo_io": f[g]["real_time_factor_excl_sumo_and_io"],
                                      "rtf_cpu_excl_sumo_io":
                                          f[g]["cpu_real_time_factor_excl_sumo_and_io"]}
                                  for g in ("lockstep", ck)}
                for order, f in fixed["orders"].items()
            }
        out[name] = sc
    return out


def main(argv=None) -> int:
    args = parse_args(argv)
    _common.setup_logging(args.verbose)
    pinned = None if args.no_pin else _common.pin_to_one_cpu()
    doc: dict = {
        "benchmark": "bench_raytrace",
        "mode": "quick" if args.quick else "full",
        "machine": machine_info(pinned),
        "settings": {"seconds": args.seconds, "repeat": args.repeat,
                     "chunk_steps": args.chunk_steps, "segments": args.segments,
                     "trimesh_segments": args.trimesh_segments, "seed": SEED,
                     "statistic": "median over repeats"},
        "scenarios": {},
    }
    wall0 = time.perf_counter()
    rng = np.random.default_rng(SEED)
    for name in args.scenarios:
        config = load_scenario(name)
        warm = args.warmup if args.warmup is not None else (
            min(WARMUP_S.get(name, 60.0), 60.0 if name == "urban_grid" else 10.0)
            if args.quick else WARMUP_S.get(name, 60.0))
        log.info("%s: SUMO %.0f s warm-up + %.0f s", name, warm, args.seconds)
        states, traffic = collect_states(config, warm, args.seconds)
        load_s = []
        for _ in range(args.repeat):
            t = time.perf_counter()
            scene = build_scene(config)
            load_s.append(time.perf_counter() - t)
        entry: dict = {"traffic": traffic, "scene": repr(scene),
                       "scene_load_s": summary(load_s), "orders": {}}
        for order in args.orders:
            log.info("%s: tracing, max_order %d", name, order)
            entry["orders"][str(order)] = bench_tracer(scene, config, order, states, args)
            entry["orders"][str(order)]["batch_size_sweep"] = bench_batch_sizes(
                scene, config, order, states, args)
        log.info("%s: Embree vs trimesh segment queries", name)
        entry["segment_queries"] = bench_segments(scene, args, rng)
        if name == "urban_grid":
            fixed = fixed_load_states(states, args.vehicles, np.random.default_rng(SEED))
            real = np.array([min(len(s), args.vehicles) for s in states])
            entry[f"fixed_{args.vehicles}_vehicles"] = {
                "how": f"each collected step's vehicles (cut to {args.vehicles}) padded with "
                       "vehicle positions drawn from other collected steps",
                "real_vehicle_share": float(real.sum() / (len(states) * args.vehicles)),
                "orders": {},
            }
            for order in args.orders:
                log.info("%s: %d vehicles per step, max_order %d", name, args.vehicles, order)
                entry[f"fixed_{args.vehicles}_vehicles"]["orders"][str(order)] = \
                    bench_fixed_load(scene, config, fixed, order, args)
        doc["scenarios"][name] = entry
    doc["summary"] = make_summary(doc, args)
    doc["total_wall_s"] = time.perf_counter() - wall0
    emit(doc)
    return 0


if __name__ == "__main__":
    sys.exit(main())
