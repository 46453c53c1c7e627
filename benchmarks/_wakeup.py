"""Wake-up figures shared by the benchmarks: per newcomer without GNSS, the latency to its
first ``wakeup`` row and the error there, and how soon the geometry allows a wake-up at all."""

from __future__ import annotations

import os

import numpy as np

WAKE_WITHIN_S = 2.0
WAKE_OFF_M = 3.0
#: paths in one step that make a newcomer's position determinable at all (LoS and two mapped
#: reflections); the benchmark reports how soon newcomers first have them
READY_PATHS = 3


def first_with_paths(run_dir: str, n: int = READY_PATHS) -> dict[str, float]:
    """Vehicle id -> the first time [s] it measured at least ``n`` paths in one step."""
    from tcse_sumo.rundir import MEASUREMENTS, read_table
    from tcse_sumo.rundir.schema import MEASUREMENTS_STEM

    table = read_table(os.path.join(run_dir, MEASUREMENTS_STEM), MEASUREMENTS)
    veh = np.asarray(table["vehicle"]).astype(str)
    step, t = np.asarray(table["step"]), np.asarray(table["time_s"], float)
    keys, first, counts = np.unique(np.char.add(np.char.add(veh, "|"), step.astype(str)),
                                    return_index=True, return_counts=True)
    out: dict[str, float] = {}
    for i in first[counts >= n]:
        out[veh[i]] = min(out.get(veh[i], np.inf), t[i])
    return out


def wakeups(errors: dict, ready: dict[str, float] | None = None) -> dict:
    """Newcomers without GNSS at entry: latency to the first ``wakeup`` row and its error.

    With ``ready`` (vehicle -> first time with ``READY_PATHS`` paths) also the share that had
    that many paths within 2 s of entry (the most the wake-up can reach with that rule) and
    the share woken within 2 s of that time."""
    order = np.lexsort((errors["step"], errors["vehicle"]))
    veh, src = errors["vehicle"][order], errors["source"][order]
    t, err = errors["time_s"][order], errors["error_m"][order]
    starts = np.flatnonzero(np.r_[True, veh[1:] != veh[:-1]])
    ends = np.r_[starts[1:], veh.size]
    lat, first_err, ready_lat, after_ready = [], [], [], []
    for a, b in zip(starts, ends):
        if src[a] not in ("unknown", "wakeup"):
            continue
        woke = np.flatnonzero(src[a:b] == "wakeup")
        if woke.size:
            lat.append(t[a + woke[0]] - t[a])
            first_err.append(err[a + woke[0]])
        else:
            lat.append(np.inf)
        if ready is not None:
            r = ready.get(str(veh[a]), np.inf) - t[a]
            ready_lat.append(max(r, 0.0))
            after_ready.append(lat[-1] - max(r, 0.0) if np.isfinite(r) else np.inf)
    lat = np.asarray(lat, float)
    first_err = np.asarray(first_err, float)
    out = {"newcomers": int(lat.size), "woken": int(np.isfinite(lat).sum())}
    if lat.size:
        out["share_within_2s"] = float(np.mean(lat <= WAKE_WITHIN_S + 1e-9))
        if ready is not None:
            out[f"share_{READY_PATHS}_paths_within_2s"] = float(
                np.mean(np.asarray(ready_lat) <= WAKE_WITHIN_S + 1e-9))
            out[f"share_within_2s_of_{READY_PATHS}_paths"] = float(
                np.mean(np.asarray(after_ready) <= WAKE_WITHIN_S + 1e-9))
        out["latency_s_median"] = float(np.median(lat[np.isfinite(lat)])) if first_err.size \
            else float("nan")
    if first_err.size:
        out.update({f"error_m_q{q}": float(np.percentile(first_err, q)) for q in (50, 90)})
        out["share_off_3m"] = float(np.mean(first_err > WAKE_OFF_M))
        out["_first_errors"] = first_err.tolist()
    return out




def pool_wakeups(runs: list[dict]) -> dict:
    """The wake-up figures of several runs (:func:`wakeups` results) pooled: counts summed,
    shares weighted by newcomers, error quantiles over every first wake-up (``_first_errors``
    is consumed)."""
    errs = np.concatenate([np.asarray(w.pop("_first_errors", []), float) for w in runs]) \
        if runs else np.zeros(0)
    wake = [w for w in runs if w["newcomers"]]
    shares = ["share_within_2s", f"share_{READY_PATHS}_paths_within_2s",
              f"share_within_2s_of_{READY_PATHS}_paths"]
    return {
        "wakeup_newcomers": int(sum(w["newcomers"] for w in wake)),
        "wakeup_woken": int(sum(w["woken"] for w in wake)),
        **{f"wakeup_{key}": float(np.average([w[key] for w in wake],
                                             weights=[w["newcomers"] for w in wake]))
           if wake and all(key in w for w in wake) else float("nan") for key in shares},
        "wakeup_error_m": {f"q{q}": float(np.percentile(errs, q)) for q in (50, 90, 99)}
        if errs.size else {},
        "wakeup_share_off_3m": float(np.mean(errs > WAKE_OFF_M)) if errs.size else float("nan"),
    }
