"""Affinity propagation clustering (Frey & Dueck 2007, the paper's ref. [49]) for CVT establishment."""

from __future__ import annotations

import numpy as np

__all__ = ["affinity_propagation"]


def affinity_propagation(
    points: np.ndarray, preference: float, damping: float = 0.5, max_iter: int = 200,
    convergence_iter: int = 15,
) -> np.ndarray:
    """Cluster points by exchanging responsibilities and availabilities.

    Parameters
    ----------
    points : (K, D) float
    preference : self-similarity s(k, k) (negative squared distance scale): the larger, the
        more clusters; similarities are s(i, k) = -|x_i - x_k|^2
    damping : message damping in [0.5, 1)
    max_iter : iteration cap
    convergence_iter : stop when the exemplars are unchanged for this many iterations

    Returns
    -------
    (K,) int, the exemplar index of every point (points with the same exemplar form a cluster)
    """
    k = points.shape[0]
    if k == 0:
        return np.zeros(0, dtype=np.int64)
    if k == 1:
        return np.zeros(1, dtype=np.int64)
    diff = points[:, None, :] - points[None, :, :]
    s = -np.einsum("ijd,ijd->ij", diff, diff)
    np.fill_diagonal(s, preference)
    # a tiny deterministic tie-breaker keeps degenerate (equal-distance) cases from oscillating
    s = s + 1e-12 * np.abs(s).max() * np.arange(k)[None, :] / k
    r = np.zeros((k, k))
    a = np.zeros((k, k))
    rows = np.arange(k)
    last = None
    stable = 0
    for _ in range(max_iter):
        # responsibilities: r(i,k) = s(i,k) - max_{k' != k} (a(i,k') + s(i,k'))
        as_ = a + s
        first = np.argmax(as_, axis=1)
        max1 = as_[rows, first]
        as_[rows, first] = -np.inf
        max2 = np.max(as_, axis=1)
        r_new = s - max1[:, None]
        r_new[rows, first] = s[rows, first] - max2
        r = damping * r + (1 - damping) * r_new
        # availabilities: a(i,k) = min(0, r(k,k) + sum_{i' not in {i,k}} max(0, r(i',k)))
        rp = np.maximum(r, 0)
        rp[rows, rows] = r[rows, rows]
        col = rp.sum(axis=0)
        a_new = col[None, :] - rp
        diag = a_new[rows, rows].copy()
        a_new = np.minimum(a_new, 0)
        a_new[rows, rows] = diag
        a = damping * a + (1 - damping) * a_new
        exemplars = np.flatnonzero(np.diag(a + r) > 0)
        key = tuple(exemplars.tolist())
        stable = stable + 1 if key == last else 0
        last = key
        if stable >= convergence_iter and exemplars.size:
            break
    exemplars = np.flatnonzero(np.diag(a + r) > 0)
    if exemplars.size == 0:
        return np.full(k, int(np.argmax(np.diag(a + r))), dtype=np.int64)
    labels = exemplars[np.argmax(s[:, exemplars], axis=1)]
    labels[exemplars] = exemplars
    return labels.astype(np.int64)
