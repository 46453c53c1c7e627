"""Compiled kernels of tcse's mapping role (Sec. IV, Sec. VI): reflecting elements, the FTRL
step of several reflectors, the edge radii and the sampling strategy (issue 14).

Each kernel is the numpy form it replaces written as one pass over the elements, reflectors or
particles (the numpy form spent most of its time in the overhead of a few dozen small array
operations per step): the same operations in the same order, summed element by element (numpy
sums pairwise, so results agree to rounding, not always bit for bit; ``tests/test_mapping_kernels.py``
checks every kernel against its numpy reference). Random numbers are drawn by the caller with
the estimator's numpy Generator and handed in. Compiled once per machine (``cache=True``).
"""

from __future__ import annotations

import math

import numba
import numpy as np

from ..gaussian import inv3_into as _inv3

__all__ = ["warm_up", "unique_small", "reflecting_elements_kernel", "ftrl_kernel", "image_points_kernel",
           "plane_frame_kernel", "edge_radii_kernel", "steer_kernel", "fuse_isotropic_rows"]

_TWO_PI = 2.0 * np.pi
_INV_TWO_PI = 1.0 / _TWO_PI  # as gaussian.wrap_small


_WARM = [False]


def warm_up() -> None:
    """Load (or, the first time on a machine, compile) every kernel now, with the argument
    types the mapping role passes, so that the first reflector of a run does not pay it in the
    middle of a step (~10 ms per kernel from numba's cache; once per process)."""
    if _WARM[0]:
        return
    _WARM[0] = True
    one, pos = np.zeros((1, 3)), np.zeros(1, dtype=np.int64)
    reflecting_elements_kernel(one, one + 1.0, one + 2.0)
    ftrl_kernel(pos, one, np.zeros(1), np.zeros(1), one, one, np.ones((1, 6)), one, one)
    image_points_kernel(one, one, one)
    plane_frame_kernel(one, np.zeros(1), 0.0, np.ones(3))
    edge_radii_kernel(np.ones(3), np.zeros(3), 3, 0.5)
    steer_kernel(np.zeros((1, 2, 3)), np.zeros((1, 2)), one, 1.0, 0.5, 0.0, np.zeros((1, 2)),
                 np.zeros((1, 2)))
    fuse_isotropic_rows(one.copy(), np.eye(3)[None].copy(), pos, one, np.ones(1))
    # the compiled kernels tcse reaches later in a run: the reflector association's BP and
    # decision (eqs. 21-22) and the wake-up's Viterbi decoding (eqs. 35-43); ~15-50 ms each
    # when first called, in the middle of a step, otherwise
    from ..association import bp_association, most_probable_association
    from .geometrization import viterbi_decode

    most_probable_association(bp_association(np.ones((1, 2, 2)), np.ones((1, 2)))[0])
    tri = np.array([[0.0, 0.0, 0.0], [10.0, 0.0, 0.0], [0.0, 10.0, 0.0]])
    viterbi_decode(np.array([[10.0, 0.0, 1.5], [15.0, 1.0, 1.5], [20.0, 2.0, 1.5]]), tri, 1.0,
                   np.zeros(1))


def unique_small(a: np.ndarray) -> np.ndarray:
    """np.unique of small non-negative integers (row or reflector indices) (A,) by counting:
    the same sorted values, without np.unique's sort and hash overhead on a few dozen
    elements."""
    if a.size == 0:
        return np.zeros(0, dtype=np.int64)
    return np.flatnonzero(np.bincount(a))


@numba.njit(cache=True, nogil=True)
def reflecting_elements_kernel(cvt: np.ndarray, vehicle: np.ndarray, bs: np.ndarray):
    """Reflecting elements of A paths (Sec. IV-A, Fig. 3); see
    :func:`~.reflectors.reflecting_elements`.

    Parameters
    ----------
    cvt, vehicle, bs : (A, 3) float [m], the VT, the antenna and the base station of each path

    Returns
    -------
    points : (A, 3) [m] (NaN where the plane is not crossed between VT and vehicle);
    theta, phi : (A,) [rad], angles of the normal kappa^-1(x_bs - r_n)
    """
    a = cvt.shape[0]
    points = np.empty((a, 3))
    theta = np.empty(a)
    phi = np.empty(a)
    for i in range(a):
        n0, n1, n2 = bs[i, 0] - cvt[i, 0], bs[i, 1] - cvt[i, 1], bs[i, 2] - cvt[i, 2]
        norm = math.sqrt(n0 * n0 + n1 * n1 + n2 * n2)
        n0, n1, n2 = n0 / norm, n1 / norm, n2 / norm
        d0, d1, d2 = (vehicle[i, 0] - cvt[i, 0], vehicle[i, 1] - cvt[i, 1],
                      vehicle[i, 2] - cvt[i, 2])
        denom = d0 * n0 + d1 * n1 + d2 * n2
        # the bisector plane through the midpoint: (mid - cvt) . n
        num = ((0.5 * (bs[i, 0] + cvt[i, 0]) - cvt[i, 0]) * n0
               + (0.5 * (bs[i, 1] + cvt[i, 1]) - cvt[i, 1]) * n1
               + (0.5 * (bs[i, 2] + cvt[i, 2]) - cvt[i, 2]) * n2)
        t = num / denom if abs(denom) > 1e-9 else np.nan
        if not (t > 0.0 and t < 1.0):  # the reflection lies between VT and vehicle
            t = np.nan
        points[i, 0] = cvt[i, 0] + t * d0
        points[i, 1] = cvt[i, 1] + t * d1
        points[i, 2] = cvt[i, 2] + t * d2
        theta[i] = math.atan2(n1, n0)
        phi[i] = math.acos(min(max(n2, -1.0), 1.0))
    return points, theta, phi


@numba.njit(cache=True, nogil=True)
def ftrl_kernel(pos: np.ndarray, points: np.ndarray, theta_bar: np.ndarray,
                phi_bar: np.ndarray, w: np.ndarray, anchor: np.ndarray, rates: np.ndarray,
                z: np.ndarray, n_acc: np.ndarray):
    """One FTRL-Proximal step (eqs. 29-30) of K reflectors on A reflecting elements; see
    :func:`~.reflectors.learn_many`.

    Parameters
    ----------
    pos : (A,) int, the reflector (0..K-1) of each element; points : (A, 3) [m];
        theta_bar, phi_bar : (A,) [rad], the elements' normal angles
    w : (K, 3) (theta [rad], phi [rad], delta [m]); anchor : (K, 3) [m]; rates : (K, 6) the
        learning rates alpha (theta, phi, d) and l_beta, the element gate [m] and lambda_ref
        (:attr:`~.reflectors.Reflector.rates`); z, n_acc : (K, 3) FTRL state

    Returns
    -------
    z, n_acc, w : (K, 3) the new state (unchanged for a reflector without a usable element);
    count : (K,) int, its usable elements; ok : (A,) bool, the usable elements
    """
    k_n, a_n = w.shape[0], points.shape[0]
    alpha, l_beta, gate, lam = rates[:, :3], rates[:, 3], rates[:, 4], rates[:, 5]
    normal = np.empty((k_n, 3))
    for k in range(k_n):
        sp, cp = math.sin(w[k, 1]), math.cos(w[k, 1])
        st, ct = math.sin(w[k, 0]), math.cos(w[k, 0])
        normal[k, 0], normal[k, 1], normal[k, 2] = sp * ct, sp * st, cp
    sums = np.zeros((k_n, 6))  # sum r p (3), sum r, sum of the two angle residuals
    count = np.zeros(k_n, dtype=np.int64)
    ok = np.zeros(a_n, dtype=np.bool_)
    for i in range(a_n):
        k = pos[i]
        p0, p1, p2 = points[i, 0], points[i, 1], points[i, 2]
        if not (np.isfinite(p0) and np.isfinite(p1) and np.isfinite(p2)):
            continue
        p0, p1, p2 = p0 - anchor[k, 0], p1 - anchor[k, 1], p2 - anchor[k, 2]
        r = p0 * normal[k, 0] + p1 * normal[k, 1] + p2 * normal[k, 2] + w[k, 2]
        if not abs(r) < gate[k]:  # eq. (29) on the elements near the plane
            continue
        ok[i] = True
        count[k] += 1
        sums[k, 0] += r * p0
        sums[k, 1] += r * p1
        sums[k, 2] += r * p2
        sums[k, 3] += r
        sums[k, 4] += (w[k, 0] - theta_bar[i] + np.pi) % _TWO_PI - np.pi  # wrap_angle
        sums[k, 5] += w[k, 1] - phi_bar[i]
    z_new, n_new, w_new = z.copy(), n_acc.copy(), w.copy()
    g = np.empty(3)
    for k in range(k_n):
        if count[k] == 0:
            continue
        h = float(count[k])
        sp, cp = math.sin(w[k, 1]), math.cos(w[k, 1])
        st, ct = math.sin(w[k, 0]), math.cos(w[k, 0])
        # d r / d theta = p . dn/dtheta, so sum r (p . dn) = (sum r p) . dn
        g[0] = (sums[k, 0] * (-sp * st) + sums[k, 1] * (sp * ct)
                + 2.0 * lam[k] * sums[k, 4]) / h
        g[1] = (sums[k, 0] * (cp * ct) + sums[k, 1] * (cp * st) + sums[k, 2] * (-sp)
                + 2.0 * lam[k] * sums[k, 5]) / h
        g[2] = sums[k, 3] / h  # dJ/dw of eq. (29)
        for c in range(3):  # FTRL-Proximal, per coordinate (eq. 30)
            sigma = (math.sqrt(n_acc[k, c] + g[c] ** 2) - math.sqrt(n_acc[k, c])) / alpha[k, c]
            z_new[k, c] = z[k, c] + g[c] - sigma * w[k, c]
            n_new[k, c] = n_acc[k, c] + g[c] ** 2
            w_new[k, c] = -alpha[k, c] / (l_beta[k] + math.sqrt(n_new[k, c])) * z_new[k, c]
    return z_new, n_new, w_new, count, ok


@numba.njit(cache=True, nogil=True)
def image_points_kernel(w: np.ndarray, anchor: np.ndarray, bs: np.ndarray) -> np.ndarray:
    """Image points R_l of eq. (4): S base stations mirrored about L planes; see
    :func:`~.reflectors.image_points`.

    Parameters
    ----------
    w : (L, 3) (theta [rad], phi [rad], delta [m]) of the planes n . (x - anchor) + delta = 0;
        anchor : (L, 3) [m]; bs : (S, 3) [m]

    Returns
    -------
    (S, L, 3) [m]
    """
    n_l, n_s = w.shape[0], bs.shape[0]
    out = np.empty((n_s, n_l, 3))
    for l in range(n_l):
        sp, cp = math.sin(w[l, 1]), math.cos(w[l, 1])
        n0, n1, n2 = sp * math.cos(w[l, 0]), sp * math.sin(w[l, 0]), cp  # plane_normal
        d = w[l, 2] - (n0 * anchor[l, 0] + n1 * anchor[l, 1] + n2 * anchor[l, 2])
        for s in range(n_s):
            signed = bs[s, 0] * n0 + bs[s, 1] * n1 + bs[s, 2] * n2 + d
            out[s, l, 0] = bs[s, 0] - 2.0 * signed * n0
            out[s, l, 1] = bs[s, 1] - 2.0 * signed * n1
            out[s, l, 2] = bs[s, 2] - 2.0 * signed * n2
    return out


@numba.njit(cache=True, nogil=True)
def plane_frame_kernel(points: np.ndarray, along: np.ndarray, offset: float,
                       normal: np.ndarray):
    """H points projected onto a plane, relative to their centre (:meth:`~.reflectors.
    Reflector.estimate_edge`): ``proj = points - (along + offset) n``, ``centre =
    proj.mean(axis=0)``, ``rel = proj - centre``, the numpy form's operations in its order
    (numpy's mean over the rows sums them one by one, as here: bit-identical).

    Parameters
    ----------
    points : (H, 3) [m]; along : (H,) points @ n [m] (numpy's, BLAS-summed, handed in);
        offset : the plane's d [m]; normal : (3,) n

    Returns
    -------
    rel : (H, 3) [m], centre : (3,) [m]
    """
    h = points.shape[0]
    rel = np.empty((h, 3))
    centre = np.zeros(3)
    for i in range(h):
        signed = along[i] + offset
        for j in range(3):
            rel[i, j] = points[i, j] - signed * normal[j]
            centre[j] += rel[i, j]
    for j in range(3):
        centre[j] = centre[j] / h
    for i in range(h):
        for j in range(3):
            rel[i, j] -= centre[j]
    return rel, centre


@numba.njit(cache=True, nogil=True)
def edge_radii_kernel(rad: np.ndarray, ang: np.ndarray, directions: int, quantile: float
                      ) -> np.ndarray:
    """The edge radius in each of V directions (eq. 32 as :meth:`~.reflectors.Reflector.
    estimate_edge` reads it): the ``quantile`` of the distances from the centre of the
    elements in a cone of half the sector around the direction (the whole sector where fewer
    than 3 fall in the cone).

    Parameters
    ----------
    rad : (H,) [m], ang : (H,) [rad] the elements' distances and directions from their
        centre in the plane (numpy's arctan2 is several times faster than a compiled loop's)
    directions : V; quantile : in [0, 1]

    Returns
    -------
    (V,) [m] (0 where no element falls in the sector): np.quantile's linear interpolation
    between the two order statistics around ``quantile`` (found by partial sorting)
    """
    h = rad.size
    width = _TWO_PI / directions
    # an element can only be within half a sector of its own sector's direction and the two
    # next to it, so only those three are tested (with the same test as a scan of all): per
    # element and candidate, 1 in the sector, 2 also in its narrow cone; then the distances
    # of each direction's cone and sector packed one direction after the other (in element
    # order), so memory is O(H), not O(V H)
    flags = np.zeros((h, 3), dtype=np.int8)
    n_narrow = np.zeros(directions, dtype=np.int64)
    n_wide = np.zeros(directions, dtype=np.int64)
    for i in range(h):
        k0 = min(int(math.floor((ang[i] + np.pi) / width)), directions - 1)
        for dk in range(-1, 2):
            k = (k0 + dk) % directions
            x = ang[i] - (-np.pi + (k + 0.5) * width)
            off = abs(x - _TWO_PI * np.rint(x * _INV_TWO_PI))  # wrap_small
            if off <= width / 2:
                flags[i, dk + 1] = 1
                n_wide[k] += 1
                if off <= width / 4:
                    flags[i, dk + 1] = 2
                    n_narrow[k] += 1
    # the direction's values: its narrow cone's where it holds at least 3, else its sector's
    use_narrow = n_narrow >= 3
    size = np.where(use_narrow, n_narrow, n_wide)
    start = np.zeros(directions + 1, dtype=np.int64)
    for k in range(directions):
        start[k + 1] = start[k] + size[k]
    vals_all = np.empty(start[directions])
    fill = start[:directions].copy()
    for i in range(h):
        k0 = min(int(math.floor((ang[i] + np.pi) / width)), directions - 1)
        for dk in range(-1, 2):
            f = flags[i, dk + 1]
            if f == 0:
                continue
            k = (k0 + dk) % directions
            if f == 2 or not use_narrow[k]:
                vals_all[fill[k]] = rad[i]
                fill[k] += 1
    radii = np.zeros(directions)
    for k in range(directions):
        m = size[k]
        if m:
            vals = vals_all[start[k]:start[k + 1]]
            q = quantile * (m - 1)
            lo = int(math.floor(q))
            part = np.partition(vals, lo)
            v_lo = part[lo]
            v_hi = v_lo
            if lo + 1 < m:  # the next order statistic: the least of those above
                v_hi = part[lo + 1]
                for i in range(lo + 2, m):
                    v_hi = min(v_hi, part[i])
            radii[k] = v_lo + (v_hi - v_lo) * (q - lo)
    return radii


@numba.njit(cache=True, nogil=True)
def steer_kernel(x: np.ndarray, logw: np.ndarray, images: np.ndarray, sigma_m: float,
                 alpha: float, p_mutation: float, u_partner: np.ndarray,
                 u_mutation: np.ndarray):
    """Weight update (eq. 23) and crossover / mutation (eq. 24) of B CVTs' particles; see
    :func:`~.sampling.steer_particles`.

    Parameters
    ----------
    x : (B, N, 3) [m], logw : (B, N); images : (B, 3) [m]; sigma_m [m]; alpha, p_mutation :
        alpha_C and p_M of eq. (24); u_partner, u_mutation : (B, N) uniform draws in [0, 1)
        (the partner's rank among the high-weighted particles, the mutation test)

    Returns
    -------
    x : (B, N, 3), logw : (B, N) normalised
    """
    b_n, nc = logw.shape
    x_out = x.copy()
    lw_out = np.empty((b_n, nc))
    inv = 0.5 / sigma_m**2
    lw = np.empty(nc)
    w = np.empty(nc)
    for b in range(b_n):
        m = -np.inf
        for i in range(nc):
            d0 = x[b, i, 0] - images[b, 0]
            d1 = x[b, i, 1] - images[b, 1]
            d2 = x[b, i, 2] - images[b, 2]
            lw[i] = logw[b, i] - (d0 * d0 + d1 * d1 + d2 * d2) * inv  # eq. (23)
            m = max(m, lw[i])
        if not np.isfinite(m):
            m = 0.0
        total = 0.0
        for i in range(nc):  # normalised (max-shifted log-sum-exp)
            w[i] = math.exp(lw[i] - m)
            total += w[i]
        lse = math.log(total) + m
        s2 = 0.0
        for i in range(nc):
            lw[i] -= lse
            w[i] /= total
            s2 += w[i] * w[i]
        n_eff = min(max(int(math.floor(1.0 / s2)), 1), nc - 1)  # step 1
        order = np.argsort(-lw)  # step 2: by descending weight
        high = 0.0
        for j in range(n_eff):
            high += w[order[j]]
            lw_out[b, order[j]] = lw[order[j]]
        high_mean = math.log(high / n_eff)
        for j in range(n_eff, nc):  # step 3, eq. (24): the lower-weighted particles
            i = order[j]
            partner = order[int(u_partner[b, i] * n_eff)]  # a higher-weighted one
            mutate = u_mutation[b, i] <= p_mutation
            for c in range(3):
                xh, xi = x[b, partner, c], x[b, i, c]
                if mutate:
                    x_out[b, i, c] = alpha * (2.0 * xh - xi) + (1.0 - alpha) * xh
                else:
                    x_out[b, i, c] = alpha * xi + (1.0 - alpha) * xh
            lw_out[b, i] = high_mean
        # normalised again: the weights sum to high + (N - n_eff) high / n_eff
        lse = math.log(high + (nc - n_eff) * (high / n_eff))
        for i in range(nc):
            lw_out[b, i] -= lse
    return x_out, lw_out


@numba.njit(inline="always", cache=True, nogil=True)
def _dot3(a, i, x):
    """Row ``i`` of the 3x3 ``a`` times the 3-vector ``x``, summed as numpy's
    ``einsum("kij,kj->ki")`` sums it on this machine's two-lane SIMD loop: (0 + 2) + 1."""
    return (a[i, 0] * x[0] + a[i, 2] * x[2]) + a[i, 1] * x[1]


@numba.njit(cache=True, nogil=True, error_model="numpy")
def fuse_isotropic_rows(mean: np.ndarray, cov: np.ndarray, rows: np.ndarray, point: np.ndarray,
                        var: np.ndarray) -> None:
    """:func:`~..gaussian.fuse_isotropic` of rows ``rows`` (K,) of ``mean`` (C, 3) [m] and
    ``cov`` (C, 3, 3) [m^2] with ``point`` (K, 3) [m] of per-axis variance ``var`` (K,) [m^2],
    in place: the product of N(mean, cov) and N(point, var I), in information form (the same
    operations in the same order as the numpy form; ``tests/test_mapping_kernels.py`` checks it
    against :func:`~..gaussian.fuse_isotropic`)."""
    a = np.empty((3, 3))
    info = np.empty((3, 3))
    post = np.empty((3, 3))
    rhs = np.empty(3)
    for k in range(rows.size):
        r = rows[k]
        for i in range(3):
            for j in range(3):
                a[i, j] = cov[r, i, j] + (1e-12 if i == j else 0.0)
        _inv3(a, info)
        for i in range(3):
            for j in range(3):
                a[i, j] = info[i, j] + ((1.0 if i == j else 0.0) / var[k])  # information adds
        _inv3(a, post)
        for i in range(3):
            rhs[i] = _dot3(info, i, mean[r]) + point[k, i] / var[k]
        for i in range(3):
            for j in range(3):
                cov[r, i, j] = 0.5 * (post[i, j] + post[j, i])
        for i in range(3):
            mean[r, i] = _dot3(cov[r], i, rhs)
