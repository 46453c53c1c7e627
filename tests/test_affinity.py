"""Affinity propagation (CVT establishment): the compiled message passing gives the messages
of the array form (written out here as the reference) bit for bit, and the clusters of
separated blobs."""

from __future__ import annotations

import numpy as np
import pytest

from tcse_sumo.estimation.affinity import _iterate, affinity_propagation


def reference_messages(s, damping, max_iter, convergence_iter):
    """Frey & Dueck's updates as numpy array expressions (the form the kernel replaced)."""
    k = s.shape[0]
    r, a = np.zeros((k, k)), np.zeros((k, k))
    rows = np.arange(k)
    last, stable = None, 0
    for _ in range(max_iter):
        as_ = a + s
        first = np.argmax(as_, axis=1)
        max1 = as_[rows, first]
        as_[rows, first] = -np.inf
        max2 = np.max(as_, axis=1)
        r_new = s - max1[:, None]
        r_new[rows, first] = s[rows, first] - max2
        r = damping * r + (1 - damping) * r_new
        rp = np.maximum(r, 0)
        rp[rows, rows] = r[rows, rows]
        a_new = rp.sum(axis=0)[None, :] - rp
        diag = a_new[rows, rows].copy()
        a_new = np.minimum(a_new, 0)
        a_new[rows, rows] = diag
        a = damping * a + (1 - damping) * a_new
        key = tuple(np.flatnonzero(np.diag(a + r) > 0).tolist())
        stable = stable + 1 if key == last else 0
        last = key
        if stable >= convergence_iter and key:
            break
    return a, r


@pytest.mark.parametrize("seed", range(6))
def test_messages_equal_the_array_form(seed):
    rng = np.random.default_rng(seed)
    k = int(rng.integers(2, 120))
    pts = rng.normal(0.0, rng.uniform(0.5, 20.0), (k, 3))
    if seed % 2:
        pts[: k // 3] = pts[0]  # duplicates: ties everywhere
    d = pts[:, None] - pts[None]
    s = -np.einsum("ijd,ijd->ij", d, d)
    np.fill_diagonal(s, -4.0)
    s = s + 1e-12 * np.abs(s).max() * np.arange(k)[None, :] / k
    damping = (0.5, 0.7, 0.9)[seed % 3]
    a, r = _iterate(s, damping, 200, 15)
    a0, r0 = reference_messages(s, damping, 200, 15)
    np.testing.assert_array_equal(a, a0)
    np.testing.assert_array_equal(r, r0)


def test_separated_blobs_become_clusters():
    rng = np.random.default_rng(0)
    centres = np.array([[0.0, 0.0, 0.0], [40.0, 0.0, 5.0], [0.0, 40.0, 10.0]])
    pts = np.concatenate([c + rng.normal(0.0, 0.3, (20, 3)) for c in centres])
    labels = affinity_propagation(pts, preference=-9.0)
    assert len(np.unique(labels)) == 3
    for b in range(3):
        assert len(np.unique(labels[20 * b: 20 * (b + 1)])) == 1
    assert affinity_propagation(np.zeros((0, 3)), -1.0).shape == (0,)
    assert affinity_propagation(np.ones((1, 3)), -1.0).tolist() == [0]
