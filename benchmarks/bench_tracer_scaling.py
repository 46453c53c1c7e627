"""Scaling of ImageSourceTracer with the size of the city and the number of base stations, on
seeded synthetic irregular cities (tcse_sumo.raytrace.synthetic).

Prints ONE JSON document to stdout (log on stderr). Usage::

    python benchmarks/bench_tracer_scaling.py            # 100, 300, 1000 buildings (~3 min)
    python benchmarks/bench_tracer_scaling.py --quick    # 100 and 300 buildings (~30 s)

Per city size (seed fixed; box and convex-polygon footprints, heights 6-40 m, 40 m blocks with
14 m streets; receivers uniform on the streets at 1.5 m):

1. scene: ``Scene`` construction and its shared caches (surface index, surface samples);
2. transmitter at a street crossing near the centre, 10 m (below most roofs) and 45 m (above
   every roof): order-1 and order-2 tracer construction (warm scene caches), ms per
   ``trace`` call of ``--receivers`` receivers (fresh receivers every call, median over
   ``--calls`` calls and ``--repeat`` repeats), with the detection threshold
   ``--min-gain-db`` (distance culling on) and without (no threshold: every candidate tested);
   tracemalloc peak of construction and of one call (separate, untimed run);
3. on the largest city: ``--transmitters`` base stations (street crossings, 10 m) sharing one
   scene: total order-2 construction and ms per step (every base station traces the
   receivers of the step).

Targets (pass/fail in ``targets``): order-2 tracer built in <= 3 s on the largest city
(1000 buildings), and 100 receivers traced at order 1 in <= 2 ms (threshold on).
The process is pinned to one CPU (``--no-pin`` to disable); BLAS is single-threaded.
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import _common  # noqa: E402  (sets the thread variables before numpy is imported)

import argparse  # noqa: E402
import time  # noqa: E402
import tracemalloc  # noqa: E402

import numpy as np  # noqa: E402

from _common import Stopwatch, emit, log, machine_info, median, summary  # noqa: E402
from tcse_sumo.raytrace import ImageSourceTracer, RadioConfig  # noqa: E402
from tcse_sumo.raytrace.synthetic import synthetic_city  # noqa: E402
from tcse_sumo.scene import Scene  # noqa: E402

SEED = 20240611
TARGET_ORDER2_BUILD_S = 3.0
TARGET_ORDER1_MS = 2.0


def parse_args(argv=None) -> argparse.Namespace:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--quick", action="store_true", help="100 and 300 buildings, fewer repeats")
    p.add_argument("--sizes", nargs="+", type=int, help="buildings per city (default 100 300 "
                   "1000; quick 100 300)")
    p.add_argument("--receivers", type=int, default=100, help="receivers per trace call")
    p.add_argument("--calls", type=int, help="trace calls per repeat (default 20; quick 5)")
    p.add_argument("--repeat", type=int, help="timing repeats, medians reported (default 3; "
                   "quick 1)")
    p.add_argument("--transmitters", nargs="+", type=int, help="base-station counts on the "
                   "largest city (default 1 5 10; quick 1 5)")
    p.add_argument("--min-gain-db", type=float, default=-120.0,
                   help="detection threshold of the culled runs [dB]")
    p.add_argument("--memory-mb", type=float, default=256.0, help="RadioConfig.memory_mb")
    p.add_argument("--no-pin", action="store_true", help="do not pin the process to one CPU")
    p.add_argument("-v", "--verbose", action="store_true")
    a = p.parse_args(argv)
    q = a.quick
    a.sizes = a.sizes or ([100, 300] if q else [100, 300, 1000])
    a.calls = a.calls or (5 if q else 20)
    a.repeat = a.repeat or (1 if q else 3)
    a.transmitters = a.transmitters or ([1, 5] if q else [1, 5, 10])
    return a


def crossings(city, n: int, z: float) -> np.ndarray:
    """(n, 3) street crossings spiralling out from the centre, at height z [m]."""
    c = city.n_side // 2
    cells = sorted(((i, j) for i in range(city.n_side + 1) for j in range(city.n_side + 1)),
                   key=lambda ij: ((ij[0] - c) ** 2 + (ij[1] - c) ** 2, ij))
    picked = cells[: 3 * n: 3] if n > 1 else cells[:1]
    return np.array([[i * city.pitch_m, j * city.pitch_m, z] for i, j in picked]) + city.origin


def timed_build(scene, tx, radio, repeat: int):
    wall, cpu, tracer = [], [], None
    for _ in range(repeat):
        with Stopwatch() as sw:
            tracer = ImageSourceTracer(scene, tx, radio)
        wall.append(sw.wall)
        cpu.append(sw.cpu)
    return tracer, wall, cpu


def ms_per_call(tracers, batches, repeat: int) -> dict:
    """Median ms per call (one call = every tracer traces one batch), wall and process CPU."""
    wall, cpu = [], []
    for _ in range(repeat):
        with Stopwatch() as sw:
            for rx in batches:
                for tr in tracers:
                    tr.trace(rx)
        wall.append(1e3 * sw.wall / len(batches))
        cpu.append(1e3 * sw.cpu / len(batches))
    paths = sum(len(tr.trace(rx)) for rx in batches for tr in tracers)
    return {"ms_per_call": summary(wall), "cpu_ms_per_call": median(cpu),
            "paths_per_call": paths / len(batches)}


def peak_mb(fn) -> tuple[float, object]:
    tracemalloc.start()
    try:
        out = fn()
        return tracemalloc.get_traced_memory()[1] / 2**20, out
    finally:
        tracemalloc.stop()


def bench_city(n_buildings: int, args, rng) -> dict:
    city = synthetic_city(n_buildings, seed=SEED)
    t = time.perf_counter()
    scene = Scene(city.buildings)
    scene_s = time.perf_counter() - t
    t = time.perf_counter()
    scene.surface_index
    scene.surface_samples(1.0)
    cache_s = time.perf_counter() - t
    batches = [city.street_points(args.receivers, rng) for _ in range(args.calls)]
    out = {"buildings": n_buildings, "scene": repr(scene), "scene_s": scene_s,
           "scene_cache_s": cache_s, "transmitters": {}}
    for label, z in (("street_10m", 10.0), ("rooftop_45m", 45.0)):
        tx = crossings(city, 1, z)[0]
        entry: dict = {"tx": tx.tolist()}
        for order in (1, 2):
            for culled in (True, False):
                radio = RadioConfig(max_order=order, ground=True, memory_mb=args.memory_mb,
                                    min_gain_db=args.min_gain_db if culled else None)
                log.info("%d buildings, %s, order %d, threshold %s", n_buildings, label, order,
                         radio.min_gain_db)
                tracer, build, build_cpu = timed_build(scene, tx, radio, args.repeat)
                res = {"construction_s": summary(build), "construction_cpu_s": median(build_cpu),
                       "order1_surfaces": int(tracer.order1.size),
                       "order2_pairs": int(len(tracer.order2))}
                res.update(ms_per_call([tracer], batches, args.repeat))
                res["construction_peak_mb"], tracer = peak_mb(
                    lambda r=radio: ImageSourceTracer(scene, tx, r))
                res["call_peak_mb"], _ = peak_mb(lambda tr=tracer: tr.trace(batches[0]))
                key = f"order{order}_" + ("threshold" if culled else "no_threshold")
                entry[key] = res
        out["transmitters"][label] = entry
    return out, scene, city, batches


def bench_transmitters(scene, city, batches, args) -> dict:
    out = {}
    radio = RadioConfig(max_order=2, ground=True, memory_mb=args.memory_mb,
                        min_gain_db=args.min_gain_db)
    for n in args.transmitters:
        txs = crossings(city, n, 10.0)
        log.info("%d base stations", n)
        with Stopwatch() as sw:
            tracers = [ImageSourceTracer(scene, tx, radio) for tx in txs]
        out[str(n)] = {"construction_total_s": sw.wall, "construction_total_cpu_s": sw.cpu,
                       **ms_per_call(tracers, batches, args.repeat)}
    return out


def main(argv=None) -> int:
    args = parse_args(argv)
    _common.setup_logging(args.verbose)
    pinned = None if args.no_pin else _common.pin_to_one_cpu()
    wall0 = time.perf_counter()
    rng = np.random.default_rng(SEED)
    doc: dict = {
        "benchmark": "bench_tracer_scaling",
        "mode": "quick" if args.quick else "full",
        "machine": machine_info(pinned),
        "settings": {"sizes": args.sizes, "receivers": args.receivers, "calls": args.calls,
                     "repeat": args.repeat, "min_gain_db": args.min_gain_db,
                     "memory_mb": args.memory_mb, "carrier_hz": RadioConfig().carrier_hz,
                     "seed": SEED, "statistic": "median over repeats"},
        "cities": {},
    }
    last = None
    for n in args.sizes:
        entry, scene, city, batches = bench_city(n, args, rng)
        doc["cities"][str(n)] = entry
        last = (n, scene, city, batches)
    n, scene, city, batches = last
    doc["transmitters_on_largest"] = {"buildings": n,
                                      "runs": bench_transmitters(scene, city, batches, args)}
    street = doc["cities"][str(n)]["transmitters"]["street_10m"]
    o2 = street["order2_threshold"]["construction_cpu_s"]
    o1 = street["order1_threshold"]["cpu_ms_per_call"]
    doc["targets"] = {
        "statistic": "process CPU time (one pinned core; wall times are in the entries)",
        "order2_construction_s": {"buildings": n, "value": o2, "target": TARGET_ORDER2_BUILD_S,
                                  "pass": o2 <= TARGET_ORDER2_BUILD_S},
        "order2_construction_cold_s": {
            "buildings": n, "value": o2 + doc["cities"][str(n)]["scene_cache_s"],
            "note": "first tracer of a scene: includes the shared scene caches"},
        "order1_ms_per_call": {"buildings": n, "receivers": args.receivers, "value": o1,
                               "target": TARGET_ORDER1_MS, "pass": o1 <= TARGET_ORDER1_MS},
    }
    doc["total_wall_s"] = time.perf_counter() - wall0
    emit(doc)
    return 0


if __name__ == "__main__":
    sys.exit(main())
