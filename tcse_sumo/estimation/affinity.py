"""Affinity propagation clustering (Frey & Dueck 2007, the paper's ref. [49]) for CVT establishment."""

from __future__ import annotations

import numba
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
    a, r = _iterate(s, float(damping), int(max_iter), int(convergence_iter))
    exemplars = np.flatnonzero(np.diag(a + r) > 0)
    if exemplars.size == 0:
        return np.full(k, int(np.argmax(np.diag(a + r))), dtype=np.int64)
    labels = exemplars[np.argmax(s[:, exemplars], axis=1)]
    labels[exemplars] = exemplars
    return labels.astype(np.int64)


@numba.njit(cache=True, nogil=True)
def _iterate(s: np.ndarray, damping: float, max_iter: int, convergence_iter: int):
    """The message passing of :func:`affinity_propagation` on similarities ``s`` (K, K):
    availabilities and responsibilities (K, K) at the end.

    One compiled pass per message instead of numpy's dozen (K, K) temporaries per iteration;
    the same operations in the same order (column sums accumulated row by row), so the same
    messages bit for bit as the array form
    (``tests/test_affinity.py`` checks the labels against it).
    """
    k = s.shape[0]
    r = np.zeros((k, k))
    a = np.zeros((k, k))
    keep = 1.0 - damping
    last = np.full(k, False)
    stable = 0
    col = np.empty(k)
    for it in range(max_iter):
        # responsibilities: r(i,k) = s(i,k) - max_{k' != k} (a(i,k') + s(i,k'))
        for i in range(k):
            # the largest (its first index) and the largest of the others, in one pass
            first = 0
            max1 = a[i, 0] + s[i, 0]
            max2 = -np.inf
            for j in range(1, k):
                v = a[i, j] + s[i, j]
                if v > max1:
                    max2 = max1
                    max1 = v
                    first = j
                elif v > max2:
                    max2 = v
            for j in range(k):
                r_new = s[i, j] - (max2 if j == first else max1)
                r[i, j] = damping * r[i, j] + keep * r_new
        # availabilities: a(i,k) = min(0, r(k,k) + sum_{i' not in {i,k}} max(0, r(i',k)))
        for j in range(k):
            col[j] = 0.0
        for i in range(k):
            for j in range(k):
                rp = r[i, j] if i == j else max(r[i, j], 0.0)
                col[j] = col[j] + rp if i else rp
        for i in range(k):
            for j in range(k):
                rp = r[i, j] if i == j else max(r[i, j], 0.0)
                a_new = col[j] - rp
                if i != j:
                    a_new = min(a_new, 0.0)
                a[i, j] = damping * a[i, j] + keep * a_new
        exemplars = np.empty(k, dtype=np.bool_)
        any_ex = False
        for i in range(k):
            exemplars[i] = a[i, i] + r[i, i] > 0
            any_ex = any_ex or exemplars[i]
        stable = stable + 1 if (it > 0 and np.array_equal(exemplars, last)) else 0
        last = exemplars
        if stable >= convergence_iter and any_ex:
            break
    return a, r
