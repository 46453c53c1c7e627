"""Per-run reductions of the big tables, each read once: what the figures need and no more.

:func:`digest_errors` reads an estimator output's ``errors.*`` (one row per vehicle-step, up to
millions of rows in a long run) a single time and keeps per-vehicle means, a bounded random
sample of the position errors for the CDFs and the wake-up rows. :func:`map_history` extracts
the map-quality curve from an already parsed ``metrics.json``.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import RunFormatError
from ..evaluation import ERRORS
from ..rundir import read_table

__all__ = ["ErrorDigest", "MapHistory", "digest_errors", "map_history", "ERRORS_STEM"]

log = logging.getLogger(__name__)

ERRORS_STEM = "errors"
#: the columns of errors.* the report reads (not ``vehicle``, ``step``, ``time_s``)
_COLUMNS = {k: ERRORS[k] for k in ("vehicle_index", "error_m", "bias_error_m", "source")}


@dataclass(frozen=True)
class ErrorDigest:
    """The errors of one estimator output, reduced.

    Attributes
    ----------
    vehicle_index : (V,) int, 0-based order of entry of the vehicles with at least one
        estimated row (all vehicles, ``skip_vehicles`` included)
    position_mean_m : (V,) float [m], mean 2-D position error of each vehicle over its steps
    bias_mean_m : (V,) float [m], mean clock-bias (synchronisation) error of each vehicle
    cdf_position_m : (K,) float [m], position errors of the estimated rows of vehicles
        ``>= skip_vehicles``, a uniform random sample of at most ``max_points`` of them
    cdf_rows : int, the number of rows ``cdf_position_m`` stands for (K <= cdf_rows)
    wakeup_position_m, wakeup_sync_m : (W,) float [m], position and synchronisation error at
        the steps where a newcomer without GNSS was woken up (vehicles ``>= skip_vehicles``)
    skip_vehicles : int
    """

    vehicle_index: np.ndarray
    position_mean_m: np.ndarray
    bias_mean_m: np.ndarray
    cdf_position_m: np.ndarray
    cdf_rows: int
    wakeup_position_m: np.ndarray
    wakeup_sync_m: np.ndarray
    skip_vehicles: int

    @property
    def cdf_weight(self) -> float:
        """Rows represented by each sample of ``cdf_position_m``."""
        return self.cdf_rows / self.cdf_position_m.size if self.cdf_position_m.size else 0.0


@dataclass(frozen=True)
class MapHistory:
    """Map quality at each snapshot of ``map_history.jsonl`` (from ``metrics.json``).

    Attributes
    ----------
    vehicles_seen : (S,) int, distinct vehicles seen by the estimator at the snapshot
    image_point_error_m : (S,) float [m], mean image-point error of the mapped reflectors
        (NaN before any reflector)
    gospa_m : (S,) float [m], GOSPA of the CVT map
    gospa_c, gospa_p : float, the GOSPA cut-off [m] and order of the snapshots (NaN if none)
    """

    vehicles_seen: np.ndarray
    image_point_error_m: np.ndarray
    gospa_m: np.ndarray
    gospa_c: float
    gospa_p: float


def _float(value: Any) -> float:
    try:
        return math.nan if value is None else float(value)
    except (TypeError, ValueError):
        return math.nan


def digest_errors(est_dir: str | Path, skip_vehicles: int, max_points: int = 200_000,
                  seed: int = 0) -> ErrorDigest | None:
    """Read ``est_dir/errors.*`` once and reduce it.

    Parameters
    ----------
    est_dir : an evaluated estimator output
    skip_vehicles : vehicles with ``vehicle_index < skip_vehicles`` are left out of the CDF
        sample and the wake-up errors (as they are out of ``metrics.json``)
    max_points : cap on the CDF sample (a uniform random subsample beyond it)
    seed : seed of the subsampling generator (the report is reproducible)

    Returns
    -------
    ErrorDigest, or None when the output has no ``errors`` table (evaluated by an older
    version); a malformed table is an error
    """
    stem = Path(est_dir) / ERRORS_STEM
    try:
        table = read_table(stem, _COLUMNS)
    except RunFormatError:
        if not any(Path(f"{stem}.{ext}").is_file() for ext in ("parquet", "csv")):
            log.warning("%s: no errors table; its figures are skipped", est_dir)
            return None
        raise
    index = table["vehicle_index"]
    err, bias, source = table["error_m"], table["bias_error_m"], table["source"].astype(str)
    ok = np.isfinite(err)
    n_veh = int(index.max()) + 1 if index.size else 0
    count = np.bincount(index[ok], minlength=n_veh)
    pos_sum = np.bincount(index[ok], weights=err[ok], minlength=n_veh)
    ok_b = np.isfinite(bias)
    bias_count = np.bincount(index[ok_b], minlength=n_veh)
    bias_sum = np.bincount(index[ok_b], weights=bias[ok_b], minlength=n_veh)
    seen = np.flatnonzero(count > 0)
    with np.errstate(invalid="ignore", divide="ignore"):
        pos_mean = pos_sum[seen] / count[seen]
        bias_mean = np.where(bias_count[seen] > 0, bias_sum[seen] / bias_count[seen], np.nan)
    kept = index >= skip_vehicles
    cdf = err[kept & ok]
    rows = int(cdf.size)
    if rows > max_points:
        rng = np.random.default_rng(seed)
        cdf = cdf[np.sort(rng.choice(rows, size=max_points, replace=False))]
    wake = kept & (source == "wakeup")
    return ErrorDigest(
        vehicle_index=seen.astype(np.int64),
        position_mean_m=pos_mean,
        bias_mean_m=bias_mean,
        cdf_position_m=np.asarray(cdf, dtype=float),
        cdf_rows=rows,
        wakeup_position_m=err[wake & ok],
        wakeup_sync_m=bias[wake & np.isfinite(bias)],
        skip_vehicles=int(skip_vehicles),
    )


def map_history(metrics: Mapping[str, Any]) -> MapHistory | None:
    """The map-quality curve of ``metrics.json`` (``extra.map_history``), None if it has none."""
    snaps = (metrics.get("extra") or {}).get("map_history") or []
    if not snaps:
        return None
    seen = np.array([int(s.get("vehicles_seen", 0)) for s in snaps], dtype=np.int64)
    image = np.array([_float(s.get("image_point_error_m_mean")) for s in snaps])
    gospa = [s.get("cvt_gospa") or {} for s in snaps]
    cs = {g.get("c") for g in gospa if g.get("c") is not None}
    ps = {g.get("p") for g in gospa if g.get("p") is not None}
    order = np.argsort(seen, kind="stable")
    return MapHistory(
        vehicles_seen=seen[order],
        image_point_error_m=image[order],
        gospa_m=np.array([_float(g.get("gospa")) for g in gospa])[order],
        gospa_c=_float(cs.pop()) if len(cs) == 1 else math.nan,
        gospa_p=_float(ps.pop()) if len(ps) == 1 else math.nan,
    )
