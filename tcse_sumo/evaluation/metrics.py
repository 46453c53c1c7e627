"""Accuracy of estimates against the simulator's ground truth (``truth/vehicles``)."""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from ..configtools import clean_json
from ..errors import RunFormatError
from ..rundir import TableWriter, read_table, resolve_table, vehicle_codes

__all__ = [
    "ErrorStats", "Metrics", "match_estimates", "compute_metrics", "wakeup_summary", "write_metrics",
    "ERRORS", "write_errors", "read_errors", "summary_row", "path_coverage", "common_rows",
]


@dataclass(frozen=True)
class ErrorStats:
    """Summary of a set of non-negative errors [m]."""

    count: int
    median: float
    mean: float
    p90: float
    rmse: float
    max: float

    @classmethod
    def of(cls, errors: np.ndarray) -> "ErrorStats":
        errors = np.asarray(errors, dtype=float)
        errors = errors[np.isfinite(errors)]
        if errors.size == 0:
            nan = float("nan")
            return cls(0, nan, nan, nan, nan, nan)
        return cls(
            count=int(errors.size),
            median=float(np.median(errors)),
            mean=float(np.mean(errors)),
            p90=float(np.percentile(errors, 90)),
            rmse=float(np.sqrt(np.mean(errors**2))),
            max=float(np.max(errors)),
        )


@dataclass(frozen=True)
class Metrics:
    """What ``tcse-sumo evaluate`` writes to ``metrics.json``.

    Attributes
    ----------
    position_error_m : 2-D position error over every estimated (non-unknown) row
    clock_bias_error_m : |estimated - true| clock bias over the same rows
    coverage : fraction of truth rows (vehicle-steps) that have a position estimate
    rows_by_source : number of estimate rows per source
    position_error_by_source_m : position error per source
    clock_bias_error_by_source_m : clock-bias error per source (``wakeup``: the wake-up
        synchronisation error)
    wakeup : newcomers that entered with no position (source ``unknown`` at their first step):
        how many, how many were woken up, the share woken within 1 s and the median latency
    skip_vehicles : vehicles entering first that were excluded (the paper's convergence point)
    vehicles : vehicles evaluated
    radio_coverage : share of the evaluated vehicle-steps with at least one detected path
        (from ``truth/paths``; NaN when the run has none), and ``by_station`` the share with
        at least one detected path from each base station
    position_error_covered_m, clock_bias_error_covered_m : the errors over those vehicle-steps
        only (the radio estimators cannot do better than dead reckoning elsewhere)
    """

    position_error_m: ErrorStats
    clock_bias_error_m: ErrorStats
    coverage: float
    rows_by_source: dict[str, int]
    position_error_by_source_m: dict[str, ErrorStats]
    clock_bias_error_by_source_m: dict[str, ErrorStats] = field(default_factory=dict)
    wakeup: dict = field(default_factory=dict)
    skip_vehicles: int = 0
    vehicles: int = 0
    radio_coverage: dict = field(default_factory=dict)
    position_error_covered_m: ErrorStats | None = None
    clock_bias_error_covered_m: ErrorStats | None = None
    extra: dict = field(default_factory=dict)

    def to_dict(self) -> dict:
        return asdict(self)


def _step_vehicle_keys(*tables: dict, sort: bool = False):
    """One int64 key per (step, vehicle) row of several tables, comparable across them.

    Parameters
    ----------
    *tables : column dicts with ``step`` and ``vehicle``
    sort : the vehicle codes are the index into the sorted union of the ids (else any
        shared codes: :func:`~tcse_sumo.rundir.vehicle_codes`)

    Returns
    -------
    keys : one (R_i,) int64 per table, step * n_names + vehicle code
    codes : the vehicle codes of each table
    n_names : number of distinct vehicle ids (at least 1)
    """
    codes = vehicle_codes(*(t["vehicle"] for t in tables), sort=sort)
    n = max((int(c.max()) + 1 for c in codes if c.size), default=1)
    return ([np.asarray(t["step"], np.int64) * n + c for t, c in zip(tables, codes)],
            codes, n)


def common_rows(tables: list[dict]) -> list[np.ndarray]:
    """The (step, vehicle) rows that every one of several error tables estimated.

    Methods that estimate different vehicle-steps (one leaves newcomers ``unknown``, another
    wakes them up) are compared on the rows they all estimated.

    Parameters
    ----------
    tables : error tables (``read_errors``), each with ``step``, ``vehicle``, ``error_m``

    Returns
    -------
    one (R_i,) bool mask per table: its rows with a finite error whose (step, vehicle) has a
    finite error in every table
    """
    if not tables:
        return []
    keys, _, _ = _step_vehicle_keys(*tables)
    finite = [np.isfinite(np.asarray(t["error_m"], float)) for t in tables]
    shared = keys[0][finite[0]]
    for k, f in zip(keys[1:], finite[1:]):
        shared = np.intersect1d(shared, k[f])
    return [f & np.isin(k, shared) for k, f in zip(keys, finite)]


def match_estimates(truth: dict, est: dict) -> dict[str, np.ndarray]:
    """Join estimates to truth rows on (step, vehicle).

    Parameters
    ----------
    truth : columns of ``truth/vehicles`` (step, vehicle, x, y, clock_bias_m, ...)
    est : columns of ``estimates`` (step, vehicle, x, y, clock_bias_m, source)

    Returns
    -------
    dict with, per truth row (R,): ``step``, ``vehicle``, ``vehicle_index`` (order of entry),
    ``error_m`` (2-D, NaN if not estimated), ``bias_error_m``, ``source`` ("" if no row)
    """
    t_step = np.asarray(truth["step"], dtype=np.int64)
    t_vehicle = np.asarray(truth["vehicle"]).astype(str)
    e_vehicle = np.asarray(est["vehicle"]).astype(str)
    (t_key, e_key), (t_code, _), n_names = _step_vehicle_keys(truth, est, sort=True)
    order = np.argsort(e_key, kind="stable")
    e_sorted = e_key[order]
    dup = np.flatnonzero(e_sorted[1:] == e_sorted[:-1])
    if dup.size:
        row = order[dup[0]]
        raise RunFormatError(
            f"estimates: duplicate (step, vehicle) = ({est['step'][row]}, {e_vehicle[row]!r})"
        )
    # one padding row (NaN estimate) stands for "no estimate"
    e_x = np.append(np.asarray(est["x"], dtype=float)[order], np.nan)
    e_y = np.append(np.asarray(est["y"], dtype=float)[order], np.nan)
    e_b = np.append(np.asarray(est["clock_bias_m"], dtype=float)[order], np.nan)
    e_src = np.append(np.asarray(est["source"]).astype(str)[order], "")
    pos = np.searchsorted(e_sorted, t_key)
    found = pos < e_sorted.size
    found[found] = e_sorted[pos[found]] == t_key[found]
    pos = np.where(found, pos, e_sorted.size)
    error = np.hypot(e_x[pos] - np.asarray(truth["x"], float), e_y[pos] - np.asarray(truth["y"], float))
    bias_error = np.abs(e_b[pos] - np.asarray(truth["clock_bias_m"], dtype=float))
    source = e_src[pos]
    # vehicle index f_V: the order in which vehicles first appear in truth (ties by id)
    by_step = np.lexsort((t_code, t_step))
    codes_in_order, first = np.unique(t_code[by_step], return_index=True)
    entry_rank = np.empty(n_names, dtype=np.int64)
    entry_rank[codes_in_order[np.lexsort((codes_in_order, first))]] = np.arange(codes_in_order.size)
    vehicle_index = entry_rank[t_code]
    return {
        "step": np.asarray(truth["step"], dtype=np.int64),
        "vehicle": t_vehicle,
        "vehicle_index": vehicle_index,
        "error_m": error,
        "bias_error_m": bias_error,
        "source": source,
        "time_s": np.asarray(truth["time_s"], dtype=float) if "time_s" in truth else
        t_step.astype(float),
    }


def wakeup_summary(m: dict[str, np.ndarray], keep: np.ndarray) -> dict:
    """Newcomers with no position at entry: how many were woken up, and how fast.

    Parameters
    ----------
    m : output of :func:`match_estimates` (``vehicle_index``, ``step``, ``source``,
        ``time_s``); keep : (R,) bool rows to consider
    """
    # each vehicle's rows in step order (the vehicle index stands for the id: the summary
    # does not depend on the order of the vehicles)
    order = np.lexsort((m["step"], m["vehicle_index"]))
    order = order[keep[order]]
    veh, src, t = m["vehicle_index"][order], m["source"][order], m["time_s"][order]
    if veh.size == 0:
        return {"newcomers_without_fix": 0}
    starts = np.flatnonzero(np.r_[True, veh[1:] != veh[:-1]])
    ends = np.r_[starts[1:], veh.size]
    latencies, blind = [], 0
    for a, b in zip(starts, ends):
        if src[a] not in ("unknown", "wakeup"):
            continue  # positioned at entry (GNSS)
        blind += 1
        woke = np.flatnonzero(src[a:b] == "wakeup")
        latencies.append(t[a + woke[0]] - t[a] if woke.size else np.inf)
    if not blind:
        return {"newcomers_without_fix": 0}
    lat = np.asarray(latencies, dtype=float)
    done = np.isfinite(lat)
    return {
        "newcomers_without_fix": int(blind),
        "woken_up": int(done.sum()),
        "share_woken_within_1s": float(np.mean(lat <= 1.0 + 1e-9)),
        "latency_s_median": float(np.median(lat[done])) if done.any() else float("nan"),
    }


def path_coverage(truth: dict, paths: dict, station_ids: tuple[str, ...]
                  ) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """Which vehicle-steps received a detected path, from any and from each base station.

    Parameters
    ----------
    truth : columns of ``truth/vehicles`` (step, vehicle), R rows
    paths : columns of ``truth/paths`` (step, vehicle, kind, detected, and ``base_station``
        when the run has several)
    station_ids : the run's base stations (``RunInfo.station_ids``)

    Returns
    -------
    covered : (R,) bool, at least one detected traced path (false alarms do not count)
    by_station : {id: (R,) bool}, at least one detected traced path from that base station
    """
    (t_key, p_key), _, _ = _step_vehicle_keys(truth, paths)
    real = (np.asarray(paths["detected"]) == 1) & (_text(paths["kind"]) != "clutter")
    # the truth row of every real path (-1: none): one search instead of np.isin per station
    order = np.argsort(t_key, kind="stable")
    sorted_keys = t_key[order]
    pos = np.searchsorted(sorted_keys, p_key[real])
    hit = pos < len(sorted_keys)
    hit[hit] = sorted_keys[pos[hit]] == p_key[real][hit]
    row = np.full(len(p_key), -1, dtype=np.int64)
    row[np.flatnonzero(real)[hit]] = order[pos[hit]]

    def heard(mask: np.ndarray | None) -> np.ndarray:
        out = np.zeros(len(t_key), dtype=bool)
        rows = row if mask is None else row[mask]
        out[rows[rows >= 0]] = True
        return out

    covered = heard(None)
    if "base_station" not in paths and len(station_ids) == 1:  # every path from the one
        return covered, {station_ids[0]: covered.copy()}
    station = (_text(paths["base_station"]) if "base_station" in paths
               else np.full(p_key.size, station_ids[0]))
    return covered, {b: heard(station == b) for b in station_ids}


def _text(values) -> np.ndarray:
    """A column of strings as an array whose ``==`` compares them (object arrays of str as
    they are: converting a million of them to fixed-width text costs more than comparing)."""
    arr = np.asarray(values)
    return arr if arr.dtype.kind in "OU" else arr.astype(str)


def compute_metrics(truth: dict, est: dict, skip_vehicles: int = 0,
                    matched: dict | None = None, covered: np.ndarray | None = None,
                    covered_by_station: dict[str, np.ndarray] | None = None) -> Metrics:
    """Position and clock-bias error statistics of ``est`` against ``truth``.

    Parameters
    ----------
    truth, est : column dicts (see :func:`match_estimates`)
    skip_vehicles : exclude the first vehicles to enter (e.g. 300, the paper's convergence point)
    matched : ``match_estimates(truth, est)`` when the caller already has it
    covered, covered_by_station : :func:`path_coverage` of the truth rows (None: the run has
        no ``truth/paths``; the covered statistics are left out)
    """
    m = match_estimates(truth, est) if matched is None else matched
    keep = m["vehicle_index"] >= skip_vehicles
    radio: dict = {}
    err_cov = bias_cov = None
    if covered is not None:
        cov = np.asarray(covered, dtype=bool)[keep]
        radio = {"covered_share": float(cov.mean()) if cov.size else float("nan"),
                 "by_station": {b: float(np.asarray(c, bool)[keep].mean()) if cov.size
                                else float("nan")
                                for b, c in (covered_by_station or {}).items()}}
        err_cov = ErrorStats.of(m["error_m"][keep][cov])
        bias_cov = ErrorStats.of(m["bias_error_m"][keep][cov])
    err = m["error_m"][keep]
    bias = m["bias_error_m"][keep]
    source = m["source"][keep]
    estimated = np.isfinite(err)
    named = source[source != ""]
    (codes,) = vehicle_codes(named, sort=True)  # hashed: np.unique sorts every row
    sources = named[np.unique(codes, return_index=True)[1]]  # in code order: sorted
    counts = np.bincount(codes, minlength=len(sources))
    return Metrics(
        position_error_m=ErrorStats.of(err),
        clock_bias_error_m=ErrorStats.of(bias),
        coverage=float(estimated.mean()) if err.size else float("nan"),
        rows_by_source={str(s): int(c) for s, c in zip(sources, counts)},
        position_error_by_source_m={
            str(s): ErrorStats.of(err[source == s]) for s in sources if s != "unknown"
        },
        clock_bias_error_by_source_m={
            str(s): ErrorStats.of(bias[source == s]) for s in sources if s != "unknown"
        },
        wakeup=wakeup_summary(m, keep),
        skip_vehicles=int(skip_vehicles),
        vehicles=int(np.unique(m["vehicle_index"][keep]).size),  # one index per vehicle
        radio_coverage=radio,
        position_error_covered_m=err_cov,
        clock_bias_error_covered_m=bias_cov,
    )


#: ``errors.*``: one row per truth row (vehicle-step); errors NaN where nothing was estimated
ERRORS = {
    "step": "int", "time_s": "float", "vehicle": "str", "vehicle_index": "int",
    "error_m": "float_or_nan", "bias_error_m": "float_or_nan", "source": "str",
}
ERRORS_STEM = "errors"


def write_errors(out_dir: str | Path, matched: dict, fmt: str = "parquet") -> Path:
    """Write ``out_dir/errors.*`` from :func:`match_estimates` (rows without estimate get
    source ``none``)."""
    cols = {k: matched[k] for k in ERRORS}
    cols["source"] = np.where(matched["source"] == "", "none", matched["source"])
    with TableWriter(Path(out_dir) / ERRORS_STEM, ERRORS, fmt) as writer:
        writer.append(cols)
    return writer.path


def read_errors(out_dir: str | Path) -> dict[str, np.ndarray]:
    """Read ``out_dir/errors.*`` (written by ``evaluate``)."""
    return read_table(resolve_table(Path(out_dir) / ERRORS_STEM), ERRORS)


def write_metrics(path: Path, metrics: Metrics) -> None:
    """Write ``metrics.json`` (NaN and infinities written as null, in lists too: strict JSON)."""
    text = json.dumps(clean_json(metrics.to_dict()), indent=2, allow_nan=False)
    Path(path).write_text(text + "\n")


def summary_row(metrics: dict, simulation: dict | None = None) -> dict[str, float]:
    """One flat row of scalars from a ``metrics.json`` (and ``simulation.json``) document.

    This is the row of ``summary.parquet`` in a batch and of the report's tables. Missing
    quantities are NaN, so rows of different methods share the columns.

    Columns
    -------
    position_{median,mean,p90,rmse}_m, bias_{median,mean,p90,rmse}_m : error statistics
    position_covered_{median,mean,p90}_m, bias_covered_{median,mean,p90}_m : the same over the
    vehicle-steps with at least one detected path; radio_coverage : their share
    coverage, vehicles, skip_vehicles
    wakeup_newcomers, wakeup_woken, wakeup_success_rate, wakeup_share_1s, wakeup_latency_s,
    wakeup_{position,sync}_{median,mean,p90}_m : wake-up of newcomers without GNSS
    image_point_error_m, normal_error_deg, offset_error_m, edge_error_m, reflectors : the
    reflector map at the end; cvt_gospa_m, cvt_gospa_c, cvt_gospa_p, cvt_missed, cvt_false
    real_time_factor, wall_s, simulated_s, ms_per_step_<stage> : speed (when ``simulation``)
    """
    nan = float("nan")

    def num(value) -> float:
        return nan if value is None else float(value)

    row: dict[str, float] = {}
    for prefix, key in (("position", "position_error_m"), ("bias", "clock_bias_error_m")):
        stats = metrics.get(key) or {}
        for stat in ("median", "mean", "p90", "rmse"):
            row[f"{prefix}_{stat}_m"] = num(stats.get(stat))
    for prefix, key in (("position_covered", "position_error_covered_m"),
                        ("bias_covered", "clock_bias_error_covered_m")):
        stats = metrics.get(key) or {}
        for stat in ("median", "mean", "p90"):
            row[f"{prefix}_{stat}_m"] = num(stats.get(stat))
    row["radio_coverage"] = num((metrics.get("radio_coverage") or {}).get("covered_share"))
    row["coverage"] = num(metrics.get("coverage"))
    row["vehicles"] = num(metrics.get("vehicles"))
    row["skip_vehicles"] = num(metrics.get("skip_vehicles"))
    wake = metrics.get("wakeup") or {}
    row["wakeup_newcomers"] = num(wake.get("newcomers_without_fix", 0))
    row["wakeup_woken"] = num(wake.get("woken_up", 0))
    row["wakeup_share_1s"] = num(wake.get("share_woken_within_1s"))
    row["wakeup_latency_s"] = num(wake.get("latency_s_median"))
    newcomers = row["wakeup_newcomers"]
    row["wakeup_success_rate"] = row["wakeup_woken"] / newcomers if newcomers > 0 else nan
    for name, key in (("position", "position_error_by_source_m"),
                      ("sync", "clock_bias_error_by_source_m")):
        stats = (metrics.get(key) or {}).get("wakeup") or {}
        for stat in ("median", "mean", "p90"):
            row[f"wakeup_{name}_{stat}_m"] = num(stats.get(stat))
    mp = (metrics.get("extra") or {}).get("map") or {}
    row["image_point_error_m"] = num(mp.get("image_point_error_m_mean"))
    row["normal_error_deg"] = num(mp.get("normal_error_deg_mean"))
    row["offset_error_m"] = num(mp.get("offset_error_m_mean"))
    row["edge_error_m"] = num(mp.get("edge_error_m_mean"))
    row["reflectors"] = float(len(mp.get("reflectors", []))) if mp else nan
    gospa_doc = mp.get("cvt_gospa") or {}
    row["cvt_gospa_m"] = num(gospa_doc.get("gospa"))
    row["cvt_gospa_c"] = num(gospa_doc.get("c"))
    row["cvt_gospa_p"] = num(gospa_doc.get("p"))
    row["cvt_missed"] = num(gospa_doc.get("missed"))
    row["cvt_false"] = num(gospa_doc.get("false"))
    if simulation is not None:
        row["real_time_factor"] = num(simulation.get("real_time_factor"))
        row["wall_s"] = num(simulation.get("wall_s"))
        row["simulated_s"] = num(simulation.get("simulated_s"))
        for stage, ms in (simulation.get("ms_per_step") or {}).items():
            row[f"ms_per_step_{stage}"] = num(ms)
    return row
