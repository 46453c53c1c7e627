"""Compiled set-up of Embree segment queries (numba): one pass instead of numpy's six.

:func:`segment_rays` turns segments into the float32 rays :meth:`Scene.occluded` gives Embree,
with the same floating-point operations in the same order as the array expressions it
replaces (so the same rays, bit for bit; ``tests/test_scene.py`` checks it).
"""

from __future__ import annotations

import math

import numba
import numpy as np

__all__ = ["segment_rays"]


@numba.njit(cache=True, nogil=True)
def segment_rays(start: np.ndarray, end: np.ndarray, origin: np.ndarray, eps: float):
    """Rays of the open segments start -> end, shortened by ``eps`` at both ends.

    Parameters
    ----------
    start, end : (N, 3) float [m]; origin : (3,) float [m], subtracted before the float32
        conversion; eps : float [m], end clearance

    Returns
    -------
    live : (N,) bool, segments longer than 2 eps (the others are never blocked)
    origins : (L, 3) float32 [m], start - origin + eps * unit of the live segments
    units : (L, 3) float32, their directions
    dists : (L,) float32 [m], their lengths - 2 eps
    """
    n = start.shape[0]
    live = np.zeros(n, dtype=np.bool_)
    length = np.empty(n)
    count = 0
    two_eps = 2.0 * eps
    for i in range(n):
        dx = end[i, 0] - start[i, 0]
        dy = end[i, 1] - start[i, 1]
        dz = end[i, 2] - start[i, 2]
        length[i] = math.sqrt(dx * dx + dy * dy + dz * dz)
        if length[i] > two_eps:
            live[i] = True
            count += 1
    origins = np.empty((count, 3), dtype=np.float32)
    units = np.empty((count, 3), dtype=np.float32)
    dists = np.empty(count, dtype=np.float32)
    k = 0
    for i in range(n):
        if not live[i]:
            continue
        for j in range(3):
            u = (end[i, j] - start[i, j]) / length[i]
            origins[k, j] = np.float32((start[i, j] - origin[j]) + eps * u)
            units[k, j] = np.float32(u)
        dists[k] = np.float32(length[i] - two_eps)
        k += 1
    return live, origins, units, dists
