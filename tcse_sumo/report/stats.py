"""Statistics shared by the report's figures and tables (pure functions on arrays)."""

from __future__ import annotations

import numpy as np
from scipy import stats

__all__ = ["mean_ci", "bin_edges", "binned_mean", "weighted_quantiles", "interp_on_grid",
           "common_grid"]


def mean_ci(values: np.ndarray, level: float = 0.95) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Mean over runs and the half-width of its t-distribution confidence interval.

    Parameters
    ----------
    values : (R,) or (R, B) float, one row per run; NaN entries are ignored
    level : confidence level of the interval

    Returns
    -------
    mean : (B,) float (or a 0-d array), NaN where no run has a value
    half : (B,) float, ``t_{(1+level)/2, n-1} s / sqrt(n)``; NaN where fewer than 2 runs
    n : (B,) int, runs with a value
    """
    values = np.asarray(values, dtype=float)
    finite = np.isfinite(values)
    n = finite.sum(axis=0)
    with np.errstate(invalid="ignore", divide="ignore"):
        total = np.where(finite, values, 0.0).sum(axis=0)
        mean = np.where(n > 0, total / np.maximum(n, 1), np.nan)
        dev = np.where(finite, values - mean, 0.0)
        var = (dev**2).sum(axis=0) / np.maximum(n - 1, 1)
        t = stats.t.ppf(0.5 + level / 2.0, np.maximum(n - 1, 1))
        half = np.where(n >= 2, t * np.sqrt(var / np.maximum(n, 1)), np.nan)
    return mean, half, n


def bin_edges(max_index: int, n_bins: int = 40) -> np.ndarray:
    """Integer bin edges [0, w, 2w, ...] covering vehicle indices 0..max_index.

    Returns
    -------
    (B + 1,) int, width ``w = ceil((max_index + 1) / n_bins)`` (at least 1)
    """
    width = max(1, int(np.ceil((max_index + 1) / n_bins)))
    return np.arange(0, max_index + width + 1, width, dtype=np.int64)


def binned_mean(index: np.ndarray, values: np.ndarray, edges: np.ndarray) -> np.ndarray:
    """Mean of ``values`` per bin of ``index``.

    Parameters
    ----------
    index : (V,) int, e.g. vehicle indices
    values : (V,) float (NaN ignored)
    edges : (B + 1,) increasing bin edges, bins ``[edges[i], edges[i+1])``

    Returns
    -------
    (B,) float, NaN for empty bins
    """
    index, values = np.asarray(index), np.asarray(values, dtype=float)
    ok = np.isfinite(values)
    b = np.searchsorted(edges, index[ok], side="right") - 1
    inside = (b >= 0) & (b < len(edges) - 1)
    nb = len(edges) - 1
    count = np.bincount(b[inside], minlength=nb)
    total = np.bincount(b[inside], weights=values[ok][inside], minlength=nb)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(count > 0, total / np.maximum(count, 1), np.nan)


def weighted_quantiles(samples: list[np.ndarray], weights: list[float],
                       n_points: int = 2001) -> tuple[np.ndarray, np.ndarray]:
    """The pooled empirical CDF of weighted samples, evaluated at ``n_points`` probabilities.

    Each sample array stands for ``weight`` rows per element (a subsample of a run's rows), so
    pooled runs count by their true sizes.

    Returns
    -------
    values : (P,) float, quantiles (sorted); empty when there is no finite sample
    probs : (P,) float in [0, 1]
    """
    vals = [np.asarray(s, dtype=float) for s in samples]
    w = [np.full(v.size, float(wt)) for v, wt in zip(vals, weights)]
    if not vals:
        return np.zeros(0), np.zeros(0)
    v, w = np.concatenate(vals), np.concatenate(w)
    ok = np.isfinite(v) & (w > 0)
    v, w = v[ok], w[ok]
    if v.size == 0:
        return np.zeros(0), np.zeros(0)
    order = np.argsort(v, kind="stable")
    v, cum = v[order], np.cumsum(w[order])
    cum /= cum[-1]
    if v.size <= n_points:
        return v, cum
    probs = np.linspace(0.0, 1.0, n_points)
    pos = np.minimum(np.searchsorted(cum, probs, side="left"), v.size - 1)
    return v[pos], probs


def common_grid(xs: list[np.ndarray], max_points: int = 200) -> np.ndarray:
    """The sorted union of the x values of several curves, thinned to at most ``max_points``."""
    if not xs:
        return np.zeros(0)
    grid = np.unique(np.concatenate([np.asarray(x, dtype=float) for x in xs]))
    if grid.size > max_points:
        grid = np.linspace(grid[0], grid[-1], max_points)
    return grid


def interp_on_grid(x: np.ndarray, y: np.ndarray, grid: np.ndarray) -> np.ndarray:
    """Linear interpolation of a curve (NaN values dropped) on ``grid``, NaN outside its range.

    Returns
    -------
    (G,) float
    """
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    ok = np.isfinite(x) & np.isfinite(y)
    out = np.full(len(grid), np.nan)
    if not ok.any():
        return out
    x, y = x[ok], y[ok]
    inside = (grid >= x.min()) & (grid <= x.max())
    out[inside] = np.interp(grid[inside], x, y)
    return out
