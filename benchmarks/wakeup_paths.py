"""What paths the newcomers without GNSS have while they wait to be woken up — prints JSON.

    python benchmarks/wakeup_paths.py RUN_DIR [RUN_DIR ...] [--seed 101] [--options K=V,...]
        [--window-s 2] [--record FILE.pkl]

For every run directory (e.g. ``WORK/layout0/run1`` of a ``bench_streets.py --work-dir``)
tcse is run (estimator seed ``--seed``, the benchmark's traffic seed + 100) with the wake-up
recording, at every step, the paths of each vehicle still waiting and the points the wake-up
could decode them to (the base stations and the mapped CVTs: the CVT particle moments, the
filter's VT view and the reflectors' image points). Each path is labelled from
``truth/paths`` (LoS, ground, facade reflection, false alarm) and a reflection counts as
*mapped* when a mapped point of its station is within 1 m of its true VT. Per newcomer, over
the first ``--window-s`` after entry, it reports: whether the map was reliable, the most paths
in one step, whether LoS / ground / a mapped reflection was measured, and the Cramer-Rao
bound of (x, y) at the end of the window from the measured paths with their *true* VTs and
the odometry taken as exact (what the geometry determines at best; paths with a mapped
point only, and all paths); and, over the whole wait, the share whose bound from the mapped
paths since entry reaches 0.5 m (with a reliable map) within 2, 5 and 10 s of entry, against
the share the run actually woke within those times. ``--record`` keeps the recording.
"""

from __future__ import annotations

import argparse
import json
import pickle
import sys
from collections import defaultdict

import _common  # noqa: F401  (thread variables before numpy)

import numpy as np  # noqa: E402

from tcse_sumo import pipeline  # noqa: E402
from tcse_sumo.estimation.tcse import wakeup as wk  # noqa: E402
from tcse_sumo.rundir import read_table  # noqa: E402
from tcse_sumo.rundir.schema import (  # noqa: E402
    ODOMETRY, ODOMETRY_STEM, TRUTH_PATHS, TRUTH_PATHS_STEM, TRUTH_VEHICLES, TRUTH_VEHICLES_STEM,
)

MAPPED_WITHIN_M = 1.0


def record(run_dir: str, seed: int, options: dict | None) -> dict:
    """Run tcse over ``run_dir`` and record, per step, the waiting vehicles' paths and the
    mapped points (see the module doc)."""
    rec = {"steps": {}, "woken": {}}
    original = wk.WakeupInitiator.initialise

    def initialise(self, inp, filt):
        pos = self.positioner
        known = set(filt.bank.ids)
        odo = inp.odometry
        waiting = [i for i, v in enumerate(odo.vehicles.tolist()) if v not in known]
        if waiting and len(inp.measurements):
            world = inp.world_measurements()
            rows = pos._mapped(filt)
            view_mean, view_cov = filt.vt_view(filt.cvts)
            geo = filt.geometry
            ext = [e for e in getattr(filt, "extensions", []) if hasattr(e, "view")]
            images = reliable = None
            if ext:
                v = ext[0].view(filt.cvts)
                images, reliable = v.images[rows], v.reliable[rows]
            rec["steps"][inp.step] = {
                "time_s": inp.time_s, "map_ready": pos.map_ready(filt),
                "stations": geo.stations.copy(),
                "cvt_mean": filt.cvts.mean[rows].copy(), "cvt_cov": filt.cvts.cov[rows].copy(),
                "cvt_station": filt.cvts.station[rows].copy(),
                "view_mean": view_mean[rows].copy(), "view_cov": view_cov[rows].copy(),
                "images": images, "reliable": reliable,
                "vehicles": {odo.vehicles[i]: (world.of_vehicle(i).copy(),
                                               world.stations_of(i).copy()) for i in waiting},
            }
        woken = original(self, inp, filt)
        for v in woken:
            rec["woken"][v] = inp.step
        return woken

    wk.WakeupInitiator.initialise = initialise
    try:
        import tempfile
        with tempfile.TemporaryDirectory() as out:
            pipeline.estimate(run_dir, out, method="tcse", seed=seed, options=options,
                              map_history_s=0, overwrite=True)
    finally:
        wk.WakeupInitiator.initialise = original
    return rec


def _by_key(table: dict, cols: tuple[str, ...]):
    keys = list(zip(*(np.asarray(table[c]).tolist() for c in cols)))
    out = defaultdict(list)
    for i, k in enumerate(keys):
        out[k].append(i)
    return out


def label_paths(run_dir: str, rec: dict) -> dict:
    """(step, vehicle) -> list of (kind, true VT (3,), distance of the nearest mapped point of
    its station [m]) for each recorded measurement, in its order; kind ``clutter`` when no
    detected truth path matches."""
    tp = read_table(f"{run_dir}/{TRUTH_PATHS_STEM}", TRUTH_PATHS)
    det = np.asarray(tp["detected"]) == 1
    tp = {k: np.asarray(v)[det] for k, v in tp.items()}
    station_col = tp.get("base_station")
    index = _by_key(tp, ("step", "vehicle"))
    tv = read_table(f"{run_dir}/{TRUTH_VEHICLES_STEM}", TRUTH_VEHICLES)
    heading = dict(zip(zip(np.asarray(tv["step"]).tolist(), np.asarray(tv["vehicle"]).tolist()),
                       np.asarray(tv["heading_rad"]).tolist()))
    out = {}
    for step, s in rec["steps"].items():
        pts = np.concatenate([s["stations"], s["view_mean"]])
        pst = np.concatenate([np.arange(len(s["stations"])), s["cvt_station"]])
        for vid, (z, st) in s["vehicles"].items():
            rows = index.get((step, vid), [])
            labels = []
            for p in range(len(z)):
                if rows:
                    d = np.abs(tp["toa_m"][rows] - z[p, 0])
                    # ToA carries the clock bias: match on the angles (noise ~1 deg)
                    az = tp["azimuth_rad"][rows] + heading[(step, vid)]  # body -> world
                    ang = np.hypot(np.angle(np.exp(1j * (az - z[p, 1]))),
                                   tp["polar_rad"][rows] - z[p, 2])
                    score = (d / 0.2) ** 2 + (ang / 0.025) ** 2
                    j = rows[int(np.argmin(score))]
                    ok = score.min() < 100.0
                else:
                    ok = False
                if not ok:
                    labels.append(("clutter", np.full(3, np.nan), np.inf))
                    continue
                vt = np.array([tp["vt_x"][j], tp["vt_y"][j], tp["vt_z"][j]])
                kind = str(tp["kind"][j])
                if kind == "reflection" and str(tp["surface"][j]).lower().startswith("ground"):
                    kind = "ground"
                stn = int(station_col[j]) if station_col is not None else int(st[p])
                mine = pts[pst == stn]
                dist = float(np.min(np.linalg.norm(mine - vt, axis=1))) if len(mine) else np.inf
                labels.append((kind, vt, dist))
            out[(step, vid)] = labels
    return out


def crb_xy(vts: list[np.ndarray], antennas: list[np.ndarray],
           sig: np.ndarray) -> float:
    """Largest horizontal std [m] of the Cramer-Rao bound of (x, y, b) now from paths
    (ToA, world azimuth, polar) to known VTs measured at antenna positions given relative to
    now (exact odometry): J = sum_p H_p^T R^-1 H_p."""
    if not vts:
        return np.inf
    vt = np.asarray(vts)
    ant = np.asarray(antennas)
    d = vt - ant
    rho2 = d[:, 0] ** 2 + d[:, 1] ** 2
    rng = np.sqrt(rho2 + d[:, 2] ** 2)
    rho = np.sqrt(rho2)
    # derivatives wrt the vehicle (x, y) (= minus those wrt the VT) and b
    h = np.zeros((len(vt), 3, 3))
    h[:, 0, 0], h[:, 0, 1], h[:, 0, 2] = -d[:, 0] / rng, -d[:, 1] / rng, 1.0
    h[:, 1, 0], h[:, 1, 1] = d[:, 1] / rho2, -d[:, 0] / rho2
    # polar = atan2(rho, dz): d/d(x) = (dz / rng^2) * d rho / dx, d rho / dx = -d_x / rho
    h[:, 2, 0] = -d[:, 2] / rng**2 * d[:, 0] / rho
    h[:, 2, 1] = -d[:, 2] / rng**2 * d[:, 1] / rho
    info = np.einsum("pki,k,pkj->ij", h, 1.0 / sig**2, h) + 1e-12 * np.eye(3)
    try:
        cov = np.linalg.inv(info)
    except np.linalg.LinAlgError:
        return np.inf
    return float(np.sqrt(max(np.linalg.eigvalsh(cov[:2, :2])[-1], 0.0)))


def newcomer_table(run_dir: str, rec: dict, window_s: float) -> list[dict]:
    """One row per newcomer that waited (see the module doc)."""
    from tcse_sumo.rundir import read_run_info

    info = read_run_info(run_dir)
    aoa, head = np.deg2rad(info.noise.sigma_aoa_deg), np.deg2rad(info.noise.sigma_heading_deg)
    sig = np.array([info.noise.sigma_toa_m, np.hypot(aoa, head), aoa])
    h_ant = info.antenna_height_m
    tv = read_table(f"{run_dir}/{TRUTH_VEHICLES_STEM}", TRUTH_VEHICLES)
    tv_index = _by_key(tv, ("step", "vehicle"))
    odo = read_table(f"{run_dir}/{ODOMETRY_STEM}", ODOMETRY)
    first_step = {}
    for k, (s, v) in enumerate(zip(np.asarray(odo["step"]).tolist(),
                                   np.asarray(odo["vehicle"]).tolist())):
        first_step.setdefault(v, s)
    labels = label_paths(run_dir, rec)
    per_vehicle = defaultdict(list)
    for step, s in sorted(rec["steps"].items()):
        for vid in s["vehicles"]:
            per_vehicle[vid].append(step)
    slot = info.slot_s
    rows = []
    for vid, steps in per_vehicle.items():
        if first_step.get(vid) != steps[0]:
            continue  # a vehicle that was tracked first (GNSS) and lost: not a newcomer
        t0 = steps[0]
        win = [k for k in steps if (k - t0) * slot <= window_s + 1e-9]
        end = win[-1]
        e = tv_index[(end, vid)][0]
        now = np.array([tv["x"][e], tv["y"][e]])
        counts, kinds = [], set()
        mapped_refl, refl = set(), set()
        vts_all, ant_all, vts_map, ant_map = [], [], [], []
        ready = False
        for k in win:
            s = rec["steps"][k]
            ready |= s["map_ready"]
            lab = labels[(k, vid)]
            counts.append(len(lab))
            i = tv_index[(k, vid)][0]
            ant = np.array([tv["x"][i] - now[0], tv["y"][i] - now[1], h_ant])
            for kind, vt, dist in lab:
                kinds.add(kind)
                if kind == "clutter":
                    continue
                vts_all.append(vt - np.r_[now, 0.0])
                ant_all.append(ant)
                mapped = kind == "los" or dist <= MAPPED_WITHIN_M
                if kind == "reflection":
                    key = tuple(np.round(vt, 1))
                    refl.add(key)
                    if mapped:
                        mapped_refl.add(key)
                if mapped:
                    vts_map.append(vt - np.r_[now, 0.0])
                    ant_map.append(ant)
        # how soon the geometry determines (x, y) to 0.5 m at all: the CRB of the mapped
        # paths from entry on (true VTs), at the current position, once the map is reliable
        # (every 0.5 s; until the vehicle was woken, when the recording stops)
        crb_after = None
        vts, ants = [], []
        for k in steps:
            i = tv_index[(k, vid)][0]
            pos = np.array([tv["x"][i], tv["y"][i], h_ant])
            for kind, vt, dist in labels[(k, vid)]:
                if kind != "clutter" and (kind == "los" or dist <= MAPPED_WITHIN_M):
                    vts.append(vt)
                    ants.append(pos)
            if ((k - t0) % 5 == 0 or k == steps[-1]) and vts and rec["steps"][k]["map_ready"]:
                here = pos * [1.0, 1.0, 0.0]
                if crb_xy(list(np.asarray(vts) - here), list(np.asarray(ants) - here), sig) <= 0.5:
                    crb_after = (k - t0) * slot
                    break
        woke = rec["woken"].get(vid)
        rows.append({
            "crb_0.5m_after_s": crb_after,
            "vehicle": vid, "map_ready": bool(ready), "max_paths": int(max(counts)),
            "los": "los" in kinds, "ground": "ground" in kinds,
            "reflections": len(refl), "mapped_reflections": len(mapped_refl),
            "crb_all_m": crb_xy(vts_all, ant_all, sig),
            "crb_mapped_m": crb_xy(vts_map, ant_map, sig),
            "woken_after_s": (woke - t0) * slot if woke is not None else None,
        })
    return rows


def summarise(rows: list[dict]) -> dict:
    n = len(rows)
    if not n:
        return {"newcomers": 0}

    def share(f):
        return float(np.mean([bool(f(r)) for r in rows]))

    crb_m = np.array([r["crb_mapped_m"] for r in rows])
    crb_a = np.array([r["crb_all_m"] for r in rows])
    ready = [r for r in rows if r["map_ready"]]
    return {
        "newcomers": n,
        "map_ready": share(lambda r: r["map_ready"]),
        "los": share(lambda r: r["los"]),
        "ground": share(lambda r: r["ground"]),
        "max_paths_per_step": {str(k): share(lambda r, k=k: r["max_paths"] == k)
                               for k in range(0, 6)},
        "reflections_seen": {str(k): share(lambda r, k=k: min(r["reflections"], 3) == k)
                             for k in range(4)},
        "mapped_reflections_seen": {str(k): share(lambda r, k=k: min(r["mapped_reflections"], 3)
                                                  == k) for k in range(4)},
        "crb_mapped_m": {f"q{q}": float(np.percentile(crb_m, q)) for q in (50, 90)},
        "crb_mapped_le_0.5m": float(np.mean(crb_m <= 0.5)),
        "crb_mapped_le_0.25m": float(np.mean(crb_m <= 0.25)),
        "crb_all_m": {f"q{q}": float(np.percentile(crb_a, q)) for q in (50, 90)},
        "crb_all_le_0.5m": float(np.mean(crb_a <= 0.5)),
        "map_ready_and_crb_mapped_le_0.5m": float(np.mean(
            [r["map_ready"] and r["crb_mapped_m"] <= 0.5 for r in rows])),
        "ready_newcomers": len(ready),
        **{f"crb_mapped_le_0.5m_within_{t}s": share(
            lambda r, t=t: r["crb_0.5m_after_s"] is not None and r["crb_0.5m_after_s"] <= t)
           for t in (2, 5, 10)},
        **{f"woken_within_{t}s": share(
            lambda r, t=t: r["woken_after_s"] is not None and r["woken_after_s"] <= t)
           for t in (2, 5, 10)},
    }


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--seed", type=int, default=101)
    ap.add_argument("--options", default="", help="tcse options K=V,... (bench syntax)")
    ap.add_argument("--window-s", type=float, default=2.0)
    ap.add_argument("--record", default=None, help="keep the recordings in this pickle")
    ap.add_argument("--load", default=None, help="use the recordings of this pickle (no run)")
    args = ap.parse_args(argv)
    options = None
    if args.options:
        from bench_paired import parse_variant
        options = parse_variant(f"x=tcse:{args.options}")[2]
    out, recs, all_rows = {}, {}, []
    loaded = {}
    if args.load:
        with open(args.load, "rb") as f:
            loaded = pickle.load(f)
    for run in args.runs:
        rec = loaded[run] if run in loaded else record(run, args.seed, options)
        rows = newcomer_table(run, rec, args.window_s)
        recs[run] = rec
        all_rows += rows
        out[run] = summarise(rows)
    out["pooled"] = summarise(all_rows)
    if args.record:
        with open(args.record, "wb") as f:
            pickle.dump(recs, f)
    json.dump(out, sys.stdout, indent=1, default=float)
    print()


if __name__ == "__main__":
    main()
