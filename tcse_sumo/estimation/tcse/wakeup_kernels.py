"""Compiled kernels of the radio geometrization (Sec. V; issue 14): the window wake-up's
Gauss-Newton fits, its chi^2 gating against the mapped points, and the CWLS of eqs. (44)-(51).

Each kernel is the numpy form it replaces written as one pass over the paths, points or
hypotheses (the numpy form spent most of its time in the overhead of a few dozen small array
operations per call): the same operations in the same order, summed path by path (numpy's
batched matmul and LAPACK calls round differently), so results agree to rounding, not bit for
bit. The numpy forms stay the oracles: :func:`~..filter.kernels.gauss_newton` with
``RadioGeometry.vehicle_lin`` for :func:`gn_fit`, ``_chi2_numpy`` and the numpy following of
a hypothesis (``tests/test_wakeup_kernels.py``) for :func:`chi2_matrix` and
:func:`follow_window`, scipy's ``linear_sum_assignment`` for :func:`lsap`, and
``cwls_position_numpy`` (``tests/oracles.py``) for :func:`cwls_kernel`. Compiled once per
machine (``cache=True``).
"""

from __future__ import annotations

import math

import numba
import numpy as np
from numba import types
from numba.np.linalg import _LAPACK, get_blas_kind

from ..filter.associator_kernels import measure_offset as _measure
from ..filter.associator_kernels import wrap_angle as _wrap
from ..gaussian import inv3_into as _inv3

__all__ = ["gn_fit", "chi2_matrix", "path_chi2", "cwls_kernel", "lsap", "assign_window",
           "follow_window"]


@numba.njit(inline="always", cache=True, nogil=True)
def _path_scratch():
    """Scratch of one path's :func:`_innovation` and its inverse: hv (3, 3), h (3,), jac
    (3, 3), S (3, 3), S^-1 (3, 3), r (3,)."""
    return (np.empty((3, 3)), np.empty(3), np.empty((3, 3)), np.empty((3, 3)),
            np.empty((3, 3)), np.empty(3))


@numba.njit(inline="always", cache=True, nogil=True, error_model="numpy")
def _innovation(x, y, b, h_ant, pt, pcov, R, z, hv, s, r, h, jac):
    """One path towards point ``pt`` (3,) (covariance ``pcov`` (3, 3)) from (x, y, b): the
    vehicle Jacobian into ``hv`` (3, 3), S = R + J C J^T into ``s`` and the wrapped residual
    z - h into ``r`` (eq. 8); ``h`` (3,) and ``jac`` (3, 3) are scratch."""
    _measure(pt[0] - x, pt[1] - y, pt[2] - h_ant, h, jac, hv)
    h[0] += b
    for i in range(3):
        for j in range(3):
            acc = 0.0
            for k in range(3):
                t = 0.0
                for m in range(3):
                    t += jac[i, m] * pcov[m, k]
                acc += t * jac[j, k]
            s[i, j] = R[i, j] + acc
    r[0] = z[0] - h[0]
    r[1] = _wrap(z[1] - h[1])
    r[2] = z[2] - h[2]


@numba.njit(cache=True, nogil=True, error_model="numpy")
def gn_fit(start, z, pts, cov, mask, R, h_ant, prior_var, iterations):
    """Iterated Gauss-Newton (eq. 8) of H states (x, y, b) from ``start`` (H, 3), each over its
    paths ``z`` (H, K, 3) to points ``pts`` (H, K, 3) [m] with covariances ``cov`` (H, K, 3, 3)
    [m^2], the paths ``mask`` (H, K) only, under a vague prior N(start, prior_var I): the
    posterior means (H, 3) and covariances (H, 3, 3) (:func:`~..filter.kernels.gauss_newton`
    for one state at a time)."""
    n_h, n_k = z.shape[0], z.shape[1]
    means = np.empty((n_h, 3))
    posts = np.empty((n_h, 3, 3))
    prior = np.zeros((3, 3))
    prior_inv = np.empty((3, 3))
    for i in range(3):
        prior[i, i] = prior_var + 1e-9
    _inv3(prior, prior_inv)
    hv, h3, jac3, s, s_inv, r = _path_scratch()
    info = np.empty((3, 3))
    post = np.empty((3, 3))
    grad = np.empty(3)
    hts = np.empty((3, 3))
    for q in range(n_h):
        m0, m1, m2 = start[q, 0], start[q, 1], start[q, 2]
        x0, x1, x2 = m0, m1, m2
        for i in range(3):
            for j in range(3):
                post[i, j] = prior_var if i == j else 0.0
        for _ in range(iterations):
            info[:] = prior_inv
            grad[:] = 0.0
            d0, d1, d2 = x0 - m0, x1 - m1, x2 - m2
            for k in range(n_k):
                if not mask[q, k]:
                    continue
                _innovation(x0, x1, x2, h_ant, pts[q, k], cov[q, k], R, z[q, k], hv, s, r, h3, jac3)
                for i in range(3):  # the residual about the prior mean
                    r[i] += hv[i, 0] * d0 + hv[i, 1] * d1 + hv[i, 2] * d2
                _inv3(s, s_inv)
                for i in range(3):  # H^T S^-1
                    for j in range(3):
                        hts[i, j] = (hv[0, i] * s_inv[0, j] + hv[1, i] * s_inv[1, j]
                                     + hv[2, i] * s_inv[2, j])
                for i in range(3):  # information and gradient add
                    for j in range(3):
                        info[i, j] += (hts[i, 0] * hv[0, j] + hts[i, 1] * hv[1, j]
                                       + hts[i, 2] * hv[2, j])
                    grad[i] += hts[i, 0] * r[0] + hts[i, 1] * r[1] + hts[i, 2] * r[2]
            _inv3(info, post)
            for i in range(3):
                for j in range(i + 1, 3):
                    v = 0.5 * (post[i, j] + post[j, i])
                    post[i, j], post[j, i] = v, v
            x0 = m0 + post[0, 0] * grad[0] + post[0, 1] * grad[1] + post[0, 2] * grad[2]
            x1 = m1 + post[1, 0] * grad[0] + post[1, 1] * grad[1] + post[1, 2] * grad[2]
            x2 = m2 + post[2, 0] * grad[0] + post[2, 1] * grad[1] + post[2, 2] * grad[2]
        means[q, 0], means[q, 1], means[q, 2] = x0, x1, x2
        posts[q] = post
    return means, posts


@numba.njit(cache=True, nogil=True, error_model="numpy")
def path_chi2(est, z, pts, cov, R, h_ant):
    """chi^2 (K,) of paths ``z`` (K, 3) to points ``pts`` (K, 3) (covariances ``cov``
    (K, 3, 3)) at (x, y, b) ``est`` with the innovation covariance R + J C J^T, and the
    residuals (K, 3) (eq. 8)."""
    n_k = z.shape[0]
    chi2 = np.empty(n_k)
    res = np.empty((n_k, 3))
    hv, h3, jac3, s, s_inv, r = _path_scratch()
    for k in range(n_k):
        _innovation(est[0], est[1], est[2], h_ant, pts[k], cov[k], R, z[k], hv, s, r, h3, jac3)
        _inv3(s, s_inv)
        acc = 0.0
        for i in range(3):
            for j in range(3):
                acc += r[i] * s_inv[i, j] * r[j]
        chi2[k] = acc
        res[k] = r
    return chi2, res


@numba.njit(cache=True, nogil=True, error_model="numpy")
def chi2_matrix(est, P, z, station, offset, points, pcov, pstation, stations, R, h_ant,
                side_tol, impossible):
    """(K, L) chi^2 of every window path ``z`` (K, 3) (base station ``station`` (K,), odometry
    ``offset`` (K, 2) to now) against every mapped point ``points`` (L, 3) (covariances
    ``pcov`` (L, 3, 3), base station ``pstation`` (L,) into ``stations`` (S, 3)) from (x, y, b)
    ``est`` now with covariance ``P`` (3, 3): innovation covariance R + J_p C_p J_p^T + H P
    H^T; ``impossible`` for a point of another station or one whose reflection cannot reach
    the antenna (:func:`~.geometrization.reflection_side` with slack ``side_tol``)."""
    n_k, n_l = z.shape[0], points.shape[0]
    out = np.empty((n_k, n_l))
    hv, h3, jac3, s, s_inv, r = _path_scratch()
    pt = np.empty(3)
    hp = np.empty((3, 3))
    for l_ in range(n_l):
        n0 = stations[pstation[l_], 0] - points[l_, 0]  # the plane's normal (eq. 4)
        n1 = stations[pstation[l_], 1] - points[l_, 1]
        n2 = stations[pstation[l_], 2] - points[l_, 2]
        norm = math.sqrt(n0 * n0 + n1 * n1 + n2 * n2)
        for k in range(n_k):
            if station[k] != pstation[l_]:
                out[k, l_] = impossible
                continue
            pt[0] = points[l_, 0] + offset[k, 0]
            pt[1] = points[l_, 1] + offset[k, 1]
            pt[2] = points[l_, 2]
            if norm >= 1e-6:
                mid0 = 0.5 * (stations[pstation[l_], 0] + offset[k, 0] + pt[0])
                mid1 = 0.5 * (stations[pstation[l_], 1] + offset[k, 1] + pt[1])
                mid2 = 0.5 * (stations[pstation[l_], 2] + pt[2])
                side = ((est[0] - mid0) * n0 + (est[1] - mid1) * n1 + (h_ant - mid2) * n2) / norm
                if not side > -side_tol:
                    out[k, l_] = impossible
                    continue
            _innovation(est[0], est[1], est[2], h_ant, pt, pcov[l_], R, z[k], hv, s, r, h3, jac3)
            for i in range(3):  # + H P H^T
                for j in range(3):
                    hp[i, j] = hv[i, 0] * P[0, j] + hv[i, 1] * P[1, j] + hv[i, 2] * P[2, j]
            for i in range(3):
                for j in range(3):
                    s[i, j] += hp[i, 0] * hv[j, 0] + hp[i, 1] * hv[j, 1] + hp[i, 2] * hv[j, 2]
            _inv3(s, s_inv)
            acc = 0.0
            for i in range(3):
                for j in range(3):
                    acc += r[i] * s_inv[i, j] * r[j]
            out[k, l_] = acc
    return out


# -- CWLS (eqs. 44-51) -------------------------------------------------------------------------

@numba.njit(cache=True, nogil=True)
def _equations(z, vts, h_ant, with_height):
    """A theta = q of eqs. (45)-(47) (with a known-height row when ``with_height``)."""
    p = z.shape[0]
    rows = 3 * p - 1 + (1 if with_height else 0)
    a = np.zeros((rows, 4))
    q = np.zeros(rows)
    r1 = vts[0]
    row = 0
    for i in range(1, p):  # TDoA, eq. (45)
        r_p1 = z[i, 0] - z[0, 0]
        rel = vts[i] - r1
        a[row, 0], a[row, 1], a[row, 2], a[row, 3] = rel[0], rel[1], rel[2], r_p1
        q[row] = 0.5 * ((rel[0] * rel[0] + rel[1] * rel[1] + rel[2] * rel[2]) - r_p1 * r_p1)
        row += 1
    for i in range(p):  # horizontal AoA: sin(theta)(x - x_p) - cos(theta)(y - y_p) = 0
        s, c = math.sin(z[i, 1]), math.cos(z[i, 1])
        a[row, 0], a[row, 1] = s, -c
        q[row] = s * (vts[i, 0] - r1[0]) - c * (vts[i, 1] - r1[1])
        row += 1
    for i in range(p):  # polar AoA: chi_z + cos(phi) delta_1 = z_p - z_1 - r_p1 cos(phi)
        cp = math.cos(z[i, 2])
        a[row, 2], a[row, 3] = 1.0, cp
        q[row] = (vts[i, 2] - r1[2]) - (z[i, 0] - z[0, 0]) * cp
        row += 1
    if with_height:  # the antenna height is known: chi_z = h - z_1
        a[row, 2] = 1.0
        q[row] = h_ant - r1[2]
    return a, q


@numba.njit(cache=True, nogil=True)
def _weights(z, theta, sig_toa, sig_az, sig_pol, with_height, height_sigma):
    """Inverse covariance of the equation errors N of eq. (47) (eq. 49), first order."""
    p = z.shape[0]
    delta1 = max(theta[3], 1e-3)
    rows = 3 * p - 1 + (1 if with_height else 0)
    jac = np.zeros((rows, 3 * p))
    delta = np.empty(p)
    for i in range(p):
        delta[i] = max(delta1 + (z[i, 0] - z[0, 0]), 1e-3)  # delta_p ~ r_p1 + delta_1
    for i in range(1, p):  # TDoA rows
        jac[i - 1, i] = delta[i]
        jac[i - 1, 0] = -delta[i]
    base = p - 1
    for i in range(p):  # horizontal AoA rows
        jac[base + i, p + i] = -delta[i] * math.sin(z[i, 2])
    base = 2 * p - 1
    for i in range(p):  # polar rows
        jac[base + i, 2 * p + i] = -delta[i] * math.sin(z[i, 2])
        if i > 0:
            jac[base + i, i] = math.cos(z[i, 2])
            jac[base + i, 0] = -math.cos(z[i, 2])
    var = np.empty(3 * p)
    var[:p], var[p:2 * p], var[2 * p:] = sig_toa**2, sig_az**2, sig_pol**2
    cov = np.zeros((rows, rows))
    for i in range(rows):
        for j in range(rows):
            acc = 0.0
            for e in range(3 * p):
                acc += jac[i, e] * var[e] * jac[j, e]
            cov[i, j] = acc
    if with_height:
        cov[rows - 1, rows - 1] = height_sigma**2
    for i in range(rows):
        cov[i, i] += 1e-9
    return np.ascontiguousarray(np.linalg.inv(cov))


#: LAPACK's dgeev as numba's own ``np.linalg.eigvals`` calls it (an external function, so the
#: kernels calling it stay cacheable; a ctypes pointer would not be)
_RGEEV = _LAPACK().numba_ez_rgeev(types.float64)
_KIND = ord(get_blas_kind(types.float64))
_NO_VECTORS = ord("N")


@numba.njit(cache=True, nogil=True)
def _roots(p):
    """The roots of the real polynomial ``p`` (highest power first) as ``np.roots`` computes
    them (leading and trailing zeros stripped, the eigenvalues of the companion matrix by
    LAPACK's dgeev), as real (R,) and imaginary (R,) parts: numba's ``np.roots`` of a real
    polynomial takes the complex path (zgeev, ~3 times the cost)."""
    nz = np.flatnonzero(p)
    if nz.size == 0:
        return np.zeros(0), np.zeros(0)
    trailing = p.size - nz[-1] - 1
    p = p[nz[0]:nz[-1] + 1]
    n = p.size - 1
    wr = np.zeros(n + trailing)
    wi = np.zeros(n + trailing)
    if n >= 1:
        a = np.zeros((n, n))  # in C order the transpose of the (Fortran) companion matrix
        for j in range(n):
            a[j, 0] = -p[j + 1] / p[0]
        for i in range(1, n):
            a[i - 1, i] = 1.0
        vl = np.empty(1)
        vr = np.empty(1)
        info = _RGEEV(_KIND, _NO_VECTORS, _NO_VECTORS, n, a.ctypes, n, wr.ctypes, wi.ctypes,
                      vl.ctypes, 1, vr.ctypes, 1)
        if info != 0:
            raise np.linalg.LinAlgError("Eigenvalues did not converge")
    return wr, wi


@numba.njit(cache=True, nogil=True)
def _cost(a, q, w, t):
    r = a @ t - q
    return r @ (w @ r)


@numba.njit(cache=True, nogil=True)
def _cholesky_inv(m):
    """The inverse L^-1 of the lower Cholesky factor of the symmetric positive-definite ``m``
    (n, n) (LinAlgError when it is not positive definite, as LAPACK's)."""
    n = m.shape[0]
    low = np.zeros((n, n))
    for j in range(n):
        d = m[j, j]
        for k in range(j):
            d -= low[j, k] * low[j, k]
        if not d > 0:
            raise np.linalg.LinAlgError("Matrix is not positive definite.")
        low[j, j] = math.sqrt(d)
        for i in range(j + 1, n):
            v = m[i, j]
            for k in range(j):
                v -= low[i, k] * low[j, k]
            low[i, j] = v / low[j, j]
    inv = np.zeros((n, n))
    for c in range(n):  # forward substitution of L X = I, column by column
        for i in range(c, n):
            v = 1.0 if i == c else 0.0
            for k in range(c, i):
                v -= low[i, k] * inv[k, c]
            inv[i, c] = v / low[i, i]
    return inv


@numba.njit(cache=True, nogil=True)
def _lu_solve(mat, rhs):
    """x = mat^-1 rhs and det(mat) by Gaussian elimination with partial pivoting (LAPACK's
    getrf pivot choice); x is NaN when a pivot is 0 (det 0)."""
    n = mat.shape[0]
    a = mat.copy()
    x = rhs.copy()
    det = 1.0
    for k in range(n):
        p, big = k, abs(a[k, k])
        for i in range(k + 1, n):
            if abs(a[i, k]) > big:
                p, big = i, abs(a[i, k])
        if p != k:
            for j in range(n):
                a[k, j], a[p, j] = a[p, j], a[k, j]
            x[k], x[p] = x[p], x[k]
            det = -det
        det *= a[k, k]
        if a[k, k] == 0.0:
            x[:] = np.nan
            return x, 0.0
        for i in range(k + 1, n):
            f = a[i, k] / a[k, k]
            for j in range(k + 1, n):
                a[i, j] -= f * a[k, j]
            x[i] -= f * x[k]
    for i in range(n - 1, -1, -1):
        v = x[i]
        for j in range(i + 1, n):
            v -= a[i, j] * x[j]
        x[i] = v / a[i, i]
    return x, det


@numba.njit(cache=True, nogil=True)
def _constrained_solve(a, q, w):
    """min (A t - q)^T W (A t - q) s.t. t^T Sigma t = 0, Sigma = diag(1, 1, 1, -1) (eq. 50),
    through the Lagrange multiplier (the real roots of a polynomial of degree <= 6; see
    ``_constrained_solve`` in ``tests/oracles.py``, the numpy form)."""
    sigma = np.diag(np.array([1.0, 1.0, 1.0, -1.0]))
    aw = np.ascontiguousarray(a.T) @ w
    m = aw @ a + 1e-12 * np.eye(4)
    rhs = aw @ q
    linv = _cholesky_inv(m)
    linv_t = np.ascontiguousarray(linv.T)
    lam, qmat = np.linalg.eigh(linv @ sigma @ linv_t)
    qmat = np.ascontiguousarray(qmat)
    bmat = linv_t @ qmat
    c = np.ascontiguousarray(qmat.T) @ (linv @ rhs)
    g = np.ascontiguousarray(bmat.T) @ sigma @ bmat
    pmat = np.zeros((4, 4))  # p_i(eta) = prod_{k != i} (1 + eta lam_k), highest power first
    for i in range(4):
        coef = np.zeros(4)
        coef[0] = 1.0
        n = 1
        for k in range(4):
            if k != i:  # coef = np.convolve(coef, [lam_k, 1])
                nxt = np.zeros(4)
                for j in range(n + 1):
                    v = coef[j] * lam[k] if j < n else 0.0
                    if j >= 1:
                        v += coef[j - 1]
                    nxt[j] = v
                coef = nxt
                n += 1
        pmat[i] = coef
    gcc = np.empty((4, 4))
    for i in range(4):
        for j in range(4):
            gcc[i, j] = g[i, j] * c[i] * c[j]
    outer = np.ascontiguousarray(pmat.T) @ gcc @ pmat  # entry (a, b) pairs powers (3 - a) + (3 - b)
    poly = np.zeros(7)
    for t in range(7):
        for i in range(4):
            if 0 <= t - i < 4:
                poly[t] += outer[i, t - i]
    best, det_m = _lu_solve(m, rhs)  # the unconstrained solution as a fallback
    det_m = abs(det_m)
    best_rank, best_cost = _rank(best), _cost(a, q, w, best)
    if np.any(np.abs(poly) > 0):
        re, im = _roots(poly)
        for e in range(re.shape[0]):
            if not abs(im[e]) < 1e-6 * max(1.0, abs(re[e])):
                continue
            t, det = _lu_solve(m + re[e] * sigma, rhs)
            if abs(det) < 1e-12 * det_m:
                continue
            rank, cost = _rank(t), _cost(a, q, w, t)
            if rank < best_rank or (rank == best_rank and cost < best_cost):
                best, best_rank, best_cost = t, rank, cost
    return best


@numba.njit(cache=True, nogil=True)
def _rank(t):
    """0: feasible (delta_1 > 0, |chi| = delta_1 to 1e-3), 1: delta_1 > 0, 2: neither (the
    pools of the numpy form, tried in that order)."""
    if t[3] > 0:
        viol = abs(t[0] * t[0] + t[1] * t[1] + t[2] * t[2] - t[3] ** 2) / max(t[3] ** 2, 1.0)
        return 0 if viol < 1e-3 else 1
    return 2


@numba.njit(cache=True, nogil=True)
def cwls_kernel(z, vts, sig_toa, sig_az, sig_pol, h_ant, with_height, height_sigma,
                max_iter, tol_m):
    """The CWLS iterations of :func:`~.geometrization.cwls_position` (eqs. 44-51): theta (4,),
    the cost at the solution, the iterations, the residual RMS in measurement stds and the
    clock bias [m] (eq. 51)."""
    a, q = _equations(z, vts, h_ant, with_height)
    w = np.eye(q.shape[0])  # step 0: W = I
    theta = np.zeros(4)
    it = 0
    for it in range(1, max_iter + 1):
        new = _constrained_solve(a, q, w)  # steps 1-2
        if it > 1 and math.sqrt((new[0] - theta[0])**2 + (new[1] - theta[1])**2
                                + (new[2] - theta[2])**2) < tol_m:
            theta = new
            break
        theta = new
        w = _weights(z, theta, sig_toa, sig_az, sig_pol, with_height, height_sigma)  # eq. (49)
    p = z.shape[0]
    chi_norm = math.sqrt(theta[0]**2 + theta[1]**2 + theta[2]**2)
    bias = z[0, 0] - chi_norm  # eq. (51)
    acc = 0.0
    for i in range(p):  # residuals of the measurements at the solution, in stds
        d0 = vts[i, 0] - (theta[0] + vts[0, 0])
        d1 = vts[i, 1] - (theta[1] + vts[0, 1])
        d2 = vts[i, 2] - (theta[2] + vts[0, 2])
        rng = math.sqrt(d0 * d0 + d1 * d1 + d2 * d2)
        daz = z[i, 1] - math.atan2(d1, d0)
        pol = math.acos(min(max(d2 / max(rng, 1e-9), -1.0), 1.0))
        e0 = (z[i, 0] - rng - bias) / sig_toa
        e1 = math.atan2(math.sin(daz), math.cos(daz)) / sig_az
        e2 = (z[i, 2] - pol) / sig_pol
        acc += e0 * e0 + e1 * e1 + e2 * e2
    return theta, _cost(a, q, w, theta), it, math.sqrt(acc / (3 * p)), bias


# -- the window's association and refit (RadioPositioner.score_window) -------------------------

@numba.njit(cache=True, nogil=True)
def _augmenting_path(cost, u, v, path, row4col, spc, i, sr, sc, remaining):
    """One shortest augmenting path of :func:`lsap` from row ``i`` (Crouse's algorithm as
    scipy's ``rectangular_lsap.cpp``): the sink column (-1: infeasible) and its cost."""
    nc = cost.shape[1]
    min_val = 0.0
    num_remaining = nc
    for it in range(nc):
        remaining[it] = nc - it - 1
    sr[:] = False
    sc[:] = False
    spc[:] = np.inf
    sink = -1
    while sink == -1:
        index = -1
        lowest = np.inf
        sr[i] = True
        for it in range(num_remaining):
            j = remaining[it]
            r = min_val + cost[i, j] - u[i] - v[j]
            if r < spc[j]:
                path[j] = i
                spc[j] = r
            if spc[j] < lowest or (spc[j] == lowest and row4col[j] == -1):
                lowest = spc[j]
                index = it
        min_val = lowest
        if min_val == np.inf:
            return -1, min_val
        j = remaining[index]
        if row4col[j] == -1:
            sink = j
        else:
            i = row4col[j]
        sc[j] = True
        num_remaining -= 1
        remaining[index] = remaining[num_remaining]
    return sink, min_val


@numba.njit(cache=True, nogil=True)
def lsap(cost):
    """(R,) the column of every row of the optimal one-to-one assignment of ``cost`` (R, C)
    (-1: a row left without one when R > C): ``scipy.optimize.linear_sum_assignment``'s
    algorithm and tie-breaking (the shortest augmenting path of its ``rectangular_lsap.cpp``),
    so the same assignment."""
    nr0, nc0 = cost.shape
    out = np.full(nr0, -1, dtype=np.int64)
    if nr0 == 0 or nc0 == 0:
        return out
    transpose = nc0 < nr0
    c = np.ascontiguousarray(cost.T) if transpose else cost
    nr, nc = c.shape
    u = np.zeros(nr)
    v = np.zeros(nc)
    spc = np.empty(nc)
    path = np.full(nc, -1, dtype=np.int64)
    col4row = np.full(nr, -1, dtype=np.int64)
    row4col = np.full(nc, -1, dtype=np.int64)
    sr = np.zeros(nr, dtype=np.bool_)
    sc = np.zeros(nc, dtype=np.bool_)
    remaining = np.empty(nc, dtype=np.int64)
    for cur in range(nr):
        sink, min_val = _augmenting_path(c, u, v, path, row4col, spc, cur, sr, sc, remaining)
        if sink < 0:
            return out
        u[cur] += min_val
        for i in range(nr):
            if sr[i] and i != cur:
                u[i] += min_val - spc[col4row[i]]
        for j in range(nc):
            if sc[j]:
                v[j] -= min_val - spc[j]
        j = sink
        while True:
            i = path[j]
            row4col[j] = i
            col4row[i], j = j, col4row[i]
            if i == cur:
                break
    if transpose:
        for j in range(nr):  # rows of the transposed matrix are the columns
            out[col4row[j]] = j
    else:
        out[:] = col4row
    return out


@numba.njit(cache=True, nogil=True)
def assign_window(chi2, sid, gate):
    """(K,) the point of each window path (-1: none within chi^2 ``gate``), one to one within
    each snapshot ``sid`` (K,) (sorted): the nearest point, an optimal assignment
    (:func:`lsap`) where two paths of a snapshot want one."""
    n_k = chi2.shape[0]
    idx = np.empty(n_k, dtype=np.int64)
    for k in range(n_k):
        idx[k] = np.argmin(chi2[k])
    start = 0
    while start < n_k:
        end = start
        while end < n_k and sid[end] == sid[start]:
            end += 1
        clash = False
        for a in range(start, end):
            for b in range(a + 1, end):
                clash = clash or idx[a] == idx[b]
        if clash:
            cols = lsap(np.ascontiguousarray(chi2[start:end]))
            for a in range(start, end):
                idx[a] = cols[a - start]
        start = end
    for k in range(n_k):
        if idx[k] >= 0 and not chi2[k, idx[k]] < gate:
            idx[k] = -1
    return idx


@numba.njit(cache=True, nogil=True)
def _refit(est, z, offset, points, pcov, idx, R, h_ant, iterations):
    """:func:`gn_fit` of (x, y, b) from ``est`` over the paths with a point (``idx`` >= 0)."""
    use = np.flatnonzero(idx >= 0)
    n = use.shape[0]
    zz = np.empty((1, n, 3))
    pts = np.empty((1, n, 3))
    cov = np.empty((1, n, 3, 3))
    for j in range(n):
        k, l_ = use[j], idx[use[j]]
        zz[0, j] = z[k]
        pts[0, j, 0] = points[l_, 0] + offset[k, 0]
        pts[0, j, 1] = points[l_, 1] + offset[k, 1]
        pts[0, j, 2] = points[l_, 2] + 0.0
        cov[0, j] = pcov[l_]
    mean, post = gn_fit(est.reshape(1, 3), zz, pts, cov, np.ones((1, n), dtype=np.bool_), R,
                        h_ant, 1e4, iterations)
    return mean[0], post[0]


@numba.njit(cache=True, nogil=True)
def follow_window(start, z, station, offset, sid, ref_rows, ref_points, points, pcov, pstation,
                  stations, R, h_ant, side_tol, impossible, gate, rounds):
    """One hypothesis followed through the window (``RadioPositioner.score_window``): the
    reference paths ``ref_rows`` (R,) on points ``ref_points`` (R,), (x, y, b) fitted to them
    from ``start`` (5 iterations), then ``rounds`` times every other path associated
    (:func:`chi2_matrix` with the solution's covariance, :func:`assign_window`) and the fit
    repeated over all associated paths (3 iterations). Returns whether the reference's own
    reflections can reach the solutions, (x, y, b) (3,), its covariance (3, 3) and the point
    of every path (K,) (-1: none)."""
    n_k = z.shape[0]
    idx = np.full(n_k, -1, dtype=np.int64)
    for j in range(ref_rows.shape[0]):
        idx[ref_rows[j]] = ref_points[j]
    est, P = _refit(start, z, offset, points, pcov, idx, R, h_ant, 5)
    for _ in range(rounds):
        chi2 = chi2_matrix(est, P, z, station, offset, points, pcov, pstation, stations, R,
                           h_ant, side_tol, impossible)
        for j in range(ref_rows.shape[0]):
            if chi2[ref_rows[j], ref_points[j]] >= impossible:
                return False, est, P, idx
        for j in range(ref_rows.shape[0]):  # the decoded paths keep their points
            chi2[ref_rows[j]] = impossible
        for j in range(ref_rows.shape[0]):
            chi2[ref_rows[j], ref_points[j]] = 0.0
        idx = assign_window(chi2, sid, gate)
        est, P = _refit(est, z, offset, points, pcov, idx, R, h_ant, 3)
    return True, est, P, idx
