"""Compiled inner loops of the tracer (numba), where numpy's temporaries cost more than the maths.

:func:`order1_in_cells` fuses, for a block of receivers, what the array version does in five
passes over (receiver, candidate) pairs: the candidates of the receiver's grid cell, the length
limit, the reflecting side, the reflection point and the inside test. It performs the same
floating-point operations in the same order as the array version (left-to-right dot products,
the same divisions), so it returns bit for bit the same pairs and points;
``tests/test_raytrace_kernels.py`` checks that against the array code.

Compiled on first use and cached on disk (numba's ``cache=True``: next to this file, or in the
user's cache folder when that is not writable).
"""

from __future__ import annotations

import numba
import numpy as np

__all__ = ["order1_in_cells", "cell_pair_counts"]


@numba.njit(cache=True, nogil=True)
def cell_pair_counts(rx_xy: np.ndarray, origin: np.ndarray, cell: float, nx: int, ny: int,
                     indptr: np.ndarray) -> np.ndarray:
    """(N,) int: candidates in each receiver's grid cell (0 off the grid).

    rx_xy : (N, 2) float [m]; origin : (2,) float [m]; cell : float [m]; nx, ny : grid shape;
    indptr : (nx * ny + 1,) int, CSR row pointers of the cells
    """
    n = rx_xy.shape[0]
    out = np.zeros(n, dtype=np.int64)
    for i in range(n):
        qx = np.floor((rx_xy[i, 0] - origin[0]) / cell)
        qy = np.floor((rx_xy[i, 1] - origin[1]) / cell)
        if qx >= 0 and qx < nx and qy >= 0 and qy < ny:
            k = np.int64(qx) * ny + np.int64(qy)
            out[i] = indptr[k + 1] - indptr[k]
    return out


@numba.njit(cache=True, nogil=True)
def order1_in_cells(rx: np.ndarray, lo: int, hi: int, capacity: int,
                    origin: np.ndarray, cell: float, nx: int, ny: int,
                    indptr: np.ndarray, indices: np.ndarray,
                    images: np.ndarray, max_len: np.ndarray, cand_surface: np.ndarray,
                    normals: np.ndarray, offsets: np.ndarray,
                    sphere_centre: np.ndarray, sphere_radius: np.ndarray,
                    tri_start: np.ndarray, tri_a: np.ndarray, tri_v0: np.ndarray,
                    tri_v1: np.ndarray, d00: np.ndarray, d01: np.ndarray, d11: np.ndarray,
                    denom: np.ndarray, side_eps: float, inside_tol: float):
    """First-order reflections of receivers ``lo:hi`` off the candidates of their grid cell.

    Parameters
    ----------
    rx : (N, 3) float [m], receivers; rows lo:hi are traced
    capacity : int, at least the number of (receiver, cell candidate) pairs of rows lo:hi
    origin, cell, nx, ny, indptr, indices : the grid of the reflection wedges (CSR; the
        candidates of a cell in increasing order)
    images : (C, 3) float [m], the candidates' images of the transmitter (eq. (4));
        max_len : (C,) float [m], their length limits; cand_surface : (C,) int, their surfaces
    normals : (S, 3) float, offsets : (S,) float [m], the surface planes n.x + d = 0
    sphere_centre : (S, 3) float [m], sphere_radius : (S,) float [m], bounding spheres
    tri_start : (S + 1,) int, tri_a, tri_v0, tri_v1 : (T, 3) float [m], d00, d01, d11, denom :
        (T,) float, the barycentric set-up of the surfaces' triangles
    side_eps : float [m], a receiver this close to the plane is not on the reflecting side
    inside_tol : float, barycentric tolerance of the inside test

    Returns
    -------
    ri : (K,) int, receiver rows; ci : (K,) int, candidates; points : (K, 3) float [m], the
    reflection points; receiver-major, candidates in cell order within a receiver
    """
    ri = np.empty(capacity, dtype=np.int64)
    ci = np.empty(capacity, dtype=np.int64)
    pts = np.empty((capacity, 3))
    k = 0
    for i in range(lo, hi):
        x, y, z = rx[i, 0], rx[i, 1], rx[i, 2]
        qx = np.floor((x - origin[0]) / cell)
        qy = np.floor((y - origin[1]) / cell)
        if not (qx >= 0 and qx < nx and qy >= 0 and qy < ny):
            continue
        cell_k = np.int64(qx) * ny + np.int64(qy)
        for j in range(indptr[cell_k], indptr[cell_k + 1]):
            c = indices[j]
            # within the length limit: |image - rx| is the unfolded length
            dx = x - images[c, 0]
            dy = y - images[c, 1]
            dz = z - images[c, 2]
            if not (dx * dx + dy * dy + dz * dz <= max_len[c] ** 2):
                continue
            s = cand_surface[c]
            nxs, nys, nzs = normals[s, 0], normals[s, 1], normals[s, 2]
            # receiver on the reflecting side
            if not (nxs * x + nys * y + nzs * z + offsets[s] > side_eps):
                continue
            # reflection point: where image -> receiver crosses the plane
            s0 = images[c, 0] * nxs + images[c, 1] * nys + images[c, 2] * nzs + offsets[s]
            s1 = x * nxs + y * nys + z * nzs + offsets[s]
            den = s0 - s1
            if not (abs(den) > 1e-12):
                continue
            t = s0 / den
            px = images[c, 0] + t * (x - images[c, 0])
            py = images[c, 1] + t * (y - images[c, 1])
            pz = images[c, 2] + t * (z - images[c, 2])
            # inside the surface: bounding sphere, then any of its triangles
            ex = px - sphere_centre[s, 0]
            ey = py - sphere_centre[s, 1]
            ez = pz - sphere_centre[s, 2]
            if not (ex * ex + ey * ey + ez * ez <= sphere_radius[s] ** 2):
                continue
            inside = False
            for tri in range(tri_start[s], tri_start[s + 1]):
                wx = px - tri_a[tri, 0]
                wy = py - tri_a[tri, 1]
                wz = pz - tri_a[tri, 2]
                d20 = wx * tri_v0[tri, 0] + wy * tri_v0[tri, 1] + wz * tri_v0[tri, 2]
                d21 = wx * tri_v1[tri, 0] + wy * tri_v1[tri, 1] + wz * tri_v1[tri, 2]
                v = (d11[tri] * d20 - d01[tri] * d21) / denom[tri]
                w = (d00[tri] * d21 - d01[tri] * d20) / denom[tri]
                if v >= -inside_tol and w >= -inside_tol and v + w <= 1.0 + inside_tol:
                    inside = True
                    break
            if not inside:
                continue
            ri[k] = i
            ci[k] = c
            pts[k, 0] = px
            pts[k, 1] = py
            pts[k, 2] = pz
            k += 1
    return ri[:k], ci[:k], pts[:k]
