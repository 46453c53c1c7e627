"""Compiled team update (numba): the Gaussian-integration path of eqs. (27)-(28) in one pass.

:func:`gaussian_proposal_update` does for a batch of B states (vehicles or CVTs) what
:func:`~.kernels.proposal_update` does with ``particle_loglik=None`` on padded groups: the
iterated extended-Kalman posterior of every state over its measurements (the proposal), the
draw of the particles from pre-drawn standard normals, the prior, the likelihood of every
particle on the real (state, measurement) pairs and the log-weight normalisation. It is fed
with flat, CSR-grouped arrays (:func:`group_rows`) instead of padded (B, K, ...) groups, so
there is no work on padding and no numpy temporary per step.

It is not bit for bit the numpy version: numpy's batched ``@`` runs through BLAS (fused
multiply-adds, its own summation order), its ``arctan2`` and ``exp`` are SIMD (SVML)
implementations, and its sums over the measurements are pairwise; the loops here round
differently, by about 1e-15 relative. ``tests/test_update_kernels.py`` checks the kernel
against the numpy version (the test oracle) to 1e-12.

:func:`atan2_fast` is Cephes' double-precision arctangent (its rational approximation on
[-0.66, 0.66] with one range reduction), written without branches so that LLVM vectorises the
per-particle loops; it is within 2 ulp of ``numpy.arctan2``, about 4x faster than the scalar
``math.atan2`` of the C library in those loops.

Compiled on first use and cached on disk (numba's ``cache=True``).
"""

from __future__ import annotations

import math

import numba
import numpy as np

from ..gaussian import inv3_into as _inv3  # the adjugate inverse, shared with gaussian.inv3
from ..particles import shifted_exp

__all__ = ["atan2_fast", "group_rows", "gaussian_proposal_update"]

_TWO_PI = 2.0 * math.pi
_INV_TWO_PI = 1.0 / _TWO_PI
# Cephes atan.c: atan(x) = x + x z P(z) / Q(z), z = x^2, |x| <= 0.66
_P0, _P1, _P2, _P3, _P4 = (-8.750608600031904122785e-1, -1.615753718733365076637e1,
                           -7.500855792314704667340e1, -1.228866684490136173410e2,
                           -6.485021904942025371773e1)
_Q0, _Q1, _Q2, _Q3, _Q4 = (2.485846490142306297962e1, 1.650270098316988542046e2,
                           4.328810604912902668951e2, 4.853903996359136964868e2,
                           1.945506571482613964425e2)
_PI_4_LO = 3.061616997868383e-17  # pi/4 - fl(pi/4)

_JIT = dict(cache=True, nogil=True, error_model="numpy")


@numba.njit(inline="always", **_JIT)
def atan2_fast(y: float, x: float) -> float:
    """arctan2(y, x) [rad] in [-pi, pi], branch-free (selects only); 0 at the origin."""
    ax, ay = abs(x), abs(y)
    hi, lo = max(ax, ay), min(ax, ay)
    t = lo / hi if hi > 0.0 else 0.0  # in [0, 1]
    big = t > 0.66
    u = (t - 1.0) / (t + 1.0) if big else t  # atan(t) = pi/4 + atan((t - 1) / (t + 1))
    z = u * u
    p = (((_P0 * z + _P1) * z + _P2) * z + _P3) * z + _P4
    q = ((((z + _Q0) * z + _Q1) * z + _Q2) * z + _Q3) * z + _Q4
    r = u * (z * p / q) + u
    r = r + (0.25 * math.pi + _PI_4_LO) if big else r
    r = 0.5 * math.pi - r if ay > ax else r
    r = math.pi - r if x < 0.0 else r
    return -r if y < 0.0 else r


@numba.njit(inline="always", **_JIT)
def _wrap(a: float) -> float:
    """:func:`~tcse_sumo.estimation.gaussian.wrap_small` of one angle [rad]."""
    return a - _TWO_PI * np.rint(a * _INV_TWO_PI)


@numba.njit(**_JIT)
def group_rows(keys: np.ndarray):
    """The rows of ``keys`` (P,) int >= 0 grouped by key, as :func:`~.kernels.pad_groups`
    orders them (sorted keys, input order within a key).

    Returns
    -------
    unique : (B,) int the sorted distinct keys; order : (P,) int the rows group after group;
    starts : (B + 1,) int, group b is ``order[starts[b]:starts[b + 1]]``
    """
    p = keys.shape[0]
    top = 0
    for i in range(p):
        top = max(top, keys[i] + 1)
    count = np.zeros(top + 1, dtype=np.int64)
    for i in range(p):
        count[keys[i] + 1] += 1
    b = 0
    for k in range(top):
        b += count[k + 1] > 0
    unique = np.empty(b, dtype=np.int64)
    starts = np.empty(b + 1, dtype=np.int64)
    j = 0
    for k in range(top):
        if count[k + 1] > 0:
            unique[j] = k
            starts[j] = count[k]
            j += 1
        count[k + 1] += count[k]  # count[k]: first position of key k
    starts[b] = p
    order = np.empty(p, dtype=np.int64)
    for i in range(p):
        order[count[keys[i]]] = i
        count[keys[i]] += 1
    return unique, order, starts


@numba.njit(inline="always", **_JIT)
def _measurement(d0, d1, d2, jac):
    """Range, azimuth, polar of the offset d = VT - antenna and, into ``jac`` (3, 3), their
    Jacobian wrt d (as :func:`~..gaussian.predict_measurement`)."""
    rho_h2 = max(d0 * d0 + d1 * d1, 1e-12)
    rho_h = math.sqrt(rho_h2)
    rho2 = rho_h2 + d2 * d2
    rho = math.sqrt(rho2)
    jac[0, 0], jac[0, 1], jac[0, 2] = d0 / rho, d1 / rho, d2 / rho
    jac[1, 0], jac[1, 1], jac[1, 2] = -d1 / rho_h2, d0 / rho_h2, 0.0
    jac[2, 0] = d2 * d0 / (rho_h * rho2)
    jac[2, 1] = d2 * d1 / (rho_h * rho2)
    jac[2, 2] = -rho_h / rho2
    return rho, math.atan2(d1, d0), math.atan2(rho_h, d2)


@numba.njit(inline="always", **_JIT)
def _add_loglik(ll, c0, c1, c2, xs, sign, sign_z, bias0, bias, z, si):
    """ll (N,) += the log-likelihood -0.5 r^T S^-1 r of measurement ``z`` (3,) for N states
    ``xs`` (3, N) whose offsets are d = (c0 + sign x, c1 + sign y, c2 + sign_z z) [m], whose range
    bias is ``bias0 + bias`` (N,) [m]; ``si`` (6,) the diagonal and upper entries of S^-1."""
    z0, z1, z2 = z[0], z[1], z[2]
    a00, a11, a22, a01, a02, a12 = si[0], si[1], si[2], si[3], si[4], si[5]
    for k in range(ll.shape[0]):
        d0, d1, d2 = c0 + sign * xs[0, k], c1 + sign * xs[1, k], c2 + sign_z * xs[2, k]
        rho_h2 = max(d0 * d0 + d1 * d1, 1e-12)
        rho_h = math.sqrt(rho_h2)
        r0 = z0 - (math.sqrt(rho_h2 + d2 * d2) + (bias0 + bias[k]))
        r1 = _wrap(z1 - atan2_fast(d1, d0))
        r2 = z2 - atan2_fast(rho_h, d2)
        ll[k] += -0.5 * (a00 * r0 * r0 + a11 * r1 * r1 + a22 * r2 * r2
                         + 2.0 * (a01 * r0 * r1 + a02 * r0 * r2 + a12 * r1 * r2))


@numba.njit(**_JIT)
def gaussian_proposal_update(x_out, logw_out, states, prior_mean, prior_cov, walk_var, starts,
                             pairs, z, other, other_mean, other_cov, vehicle_side,
                             antenna_height_m, r_cov, iterations, evidence_weight, inflation,
                             eps):
    """Particle update of B states with the extended-Kalman proposal (eqs. 27-28), in place.

    Parameters
    ----------
    x_out : (M, N, 3), logw_out : (M, N) the particle sets; rows ``states`` are replaced by
        the updated particles and their normalised log-weights
    states : (B,) int, the rows updated
    prior_mean : (M, 3), prior_cov : (M, 3, 3), the prior moments of every row; walk_var :
        (B,) a variance added to the diagonal of each updated row's prior covariance [m^2]
    starts : (B + 1,) int, pairs : (P',) int, state b's measurements are the pairs
        ``pairs[starts[b]:starts[b + 1]]`` (:func:`group_rows`)
    z : (P, 3) measurements [m, rad, rad]; other : (P,) int, the row of every pair's other
        party in other_mean (T, 3), other_cov (T, 3, 3), its Gaussian (vehicle states: the VT
        position; CVT states: the vehicle's (x, y, b)) [m], [m^2]
    vehicle_side : the states are vehicles (x, y, b) [m] (else VT positions [m])
    antenna_height_m : float; r_cov : (3, 3) the measurement covariance R of eq. (8)
    iterations : Gauss-Newton iterations; evidence_weight : exponent on the likelihood
    inflation : std inflation of the proposal
    eps : (B, N, 3) standard normals (the proposal draw)
    """
    nb, n = eps.shape[0], eps.shape[1]
    a = np.empty((3, 3))
    prior_inv = np.empty((3, 3))
    info = np.empty((3, 3))
    post = np.empty((3, 3))
    jac = np.empty((3, 3))
    hs = np.zeros((3, 3))  # the Jacobian wrt the state
    ho = np.zeros((3, 3))  # ... wrt the other party
    tmp = np.empty((3, 3))
    s = np.empty((3, 3))
    si = np.empty((3, 3))
    hts = np.empty((3, 3))
    grad = np.empty(3)
    x_lin = np.empty(3)
    post_mean = np.empty(3)
    s_inv = np.empty((z.shape[0], 6))  # upper triangles at the last linearisation
    xs = np.empty((3, n))  # this state's particles, component-major (vectorised loops)
    acc = np.empty(n)
    ll = np.empty(n)
    log_q = np.empty(n)
    zero = np.zeros(n)
    mean = np.empty(3)
    cov = np.empty((3, 3))
    for b in range(nb):
        row = states[b]
        for i in range(3):
            mean[i] = prior_mean[row, i]
            for j in range(3):
                cov[i, j] = prior_cov[row, i, j] + (walk_var[b] if i == j else 0.0)
                a[i, j] = cov[i, j] + (1e-9 if i == j else 0.0)
        _inv3(a, prior_inv)
        m0, m1, m2 = mean[0], mean[1], mean[2]
        x_lin[0], x_lin[1], x_lin[2] = m0, m1, m2
        post[:, :] = cov
        post_mean[:] = mean
        for _ in range(iterations):  # iterated extended Kalman (gauss_newton)
            info[:, :] = 0.0
            grad[:] = 0.0
            dx0, dx1, dx2 = x_lin[0] - m0, x_lin[1] - m1, x_lin[2] - m2
            for q in range(starts[b], starts[b + 1]):
                p, o = pairs[q], other[pairs[q]]
                if vehicle_side:
                    h0, h1, h2 = _measurement(other_mean[o, 0] - x_lin[0],
                                              other_mean[o, 1] - x_lin[1],
                                              other_mean[o, 2] - antenna_height_m, jac)
                    h0 += x_lin[2]
                else:
                    h0, h1, h2 = _measurement(x_lin[0] - other_mean[o, 0],
                                              x_lin[1] - other_mean[o, 1],
                                              x_lin[2] - antenna_height_m, jac)
                    h0 += other_mean[o, 2]
                for i in range(3):  # vehicle_jacobian: d(h)/d(x, y, b) = (-jac_x, -jac_y, e_0)
                    hv0, hv1, hv2 = -jac[i, 0], -jac[i, 1], 1.0 if i == 0 else 0.0
                    if vehicle_side:
                        hs[i, 0], hs[i, 1], hs[i, 2] = hv0, hv1, hv2
                        ho[i, 0], ho[i, 1], ho[i, 2] = jac[i, 0], jac[i, 1], jac[i, 2]
                    else:
                        ho[i, 0], ho[i, 1], ho[i, 2] = hv0, hv1, hv2
                        hs[i, 0], hs[i, 1], hs[i, 2] = jac[i, 0], jac[i, 1], jac[i, 2]
                # S = R + H_o P_o H_o^T
                for i in range(3):
                    for j in range(3):
                        tmp[i, j] = (ho[i, 0] * other_cov[o, 0, j] + ho[i, 1] * other_cov[o, 1, j]
                                     + ho[i, 2] * other_cov[o, 2, j])
                for i in range(3):
                    for j in range(3):
                        s[i, j] = r_cov[i, j] + (tmp[i, 0] * ho[j, 0] + tmp[i, 1] * ho[j, 1]
                                                 + tmp[i, 2] * ho[j, 2])
                _inv3(s, si)
                for i in range(3):
                    for j in range(3):
                        si[i, j] *= evidence_weight
                # linearised residual: wrap(z - h) + H dx
                r0 = z[p, 0] - h0 + (hs[0, 0] * dx0 + hs[0, 1] * dx1 + hs[0, 2] * dx2)
                r1 = _wrap(z[p, 1] - h1) + (hs[1, 0] * dx0 + hs[1, 1] * dx1 + hs[1, 2] * dx2)
                r2 = z[p, 2] - h2 + (hs[2, 0] * dx0 + hs[2, 1] * dx1 + hs[2, 2] * dx2)
                for i in range(3):  # H^T S^-1
                    for j in range(3):
                        hts[i, j] = hs[0, i] * si[0, j] + hs[1, i] * si[1, j] + hs[2, i] * si[2, j]
                for i in range(3):  # information and gradient add up over the measurements
                    for j in range(3):
                        info[i, j] += (hts[i, 0] * hs[0, j] + hts[i, 1] * hs[1, j]
                                       + hts[i, 2] * hs[2, j])
                    grad[i] += hts[i, 0] * r0 + hts[i, 1] * r1 + hts[i, 2] * r2
                s_inv[p, 0], s_inv[p, 1], s_inv[p, 2] = si[0, 0], si[1, 1], si[2, 2]
                s_inv[p, 3], s_inv[p, 4], s_inv[p, 5] = si[0, 1], si[0, 2], si[1, 2]
            for i in range(3):
                for j in range(3):
                    info[i, j] += prior_inv[i, j]
            _inv3(info, post)
            for i in range(3):
                for j in range(i + 1, 3):
                    sym = 0.5 * (post[i, j] + post[j, i])
                    post[i, j], post[j, i] = sym, sym
            for i in range(3):
                post_mean[i] = mean[i] + (post[i, 0] * grad[0] + post[i, 1] * grad[1]
                                             + post[i, 2] * grad[2])
            x_lin[0], x_lin[1], x_lin[2] = post_mean[0], post_mean[1], post_mean[2]
        # the proposal: N(post_mean, inflation^2 post_cov), through its Cholesky factor (chol3)
        f2 = inflation * inflation
        c00 = math.sqrt(max(f2 * post[0, 0] + 1e-10, 1e-300))
        c10 = f2 * post[1, 0] / c00
        c20 = f2 * post[2, 0] / c00
        c11 = math.sqrt(max(f2 * post[1, 1] + 1e-10 - c10 * c10, 1e-300))
        c21 = (f2 * post[2, 1] - c20 * c10) / c11
        c22 = math.sqrt(max(f2 * post[2, 2] + 1e-10 - c20 * c20 - c21 * c21, 1e-300))
        log_det = math.log(c00) + math.log(c11) + math.log(c22)
        pi00, pi11, pi22 = prior_inv[0, 0], prior_inv[1, 1], prior_inv[2, 2]
        pi01, pi02, pi12 = prior_inv[0, 1], prior_inv[0, 2], prior_inv[1, 2]
        pi10, pi20, pi21 = prior_inv[1, 0], prior_inv[2, 0], prior_inv[2, 1]
        for k in range(n):
            e0, e1, e2 = eps[b, k, 0], eps[b, k, 1], eps[b, k, 2]
            v0 = post_mean[0] + e0 * c00
            v1 = post_mean[1] + (e0 * c10 + e1 * c11)
            v2 = post_mean[2] + (e0 * c20 + e1 * c21 + e2 * c22)
            xs[0, k], xs[1, k], xs[2, k] = v0, v1, v2
            g0, g1, g2 = v0 - m0, v1 - m1, v2 - m2
            prior = -0.5 * ((g0 * pi00 + g1 * pi10 + g2 * pi20) * g0
                            + (g0 * pi01 + g1 * pi11 + g2 * pi21) * g1
                            + (g0 * pi02 + g1 * pi12 + g2 * pi22) * g2)
            log_q[k] = -0.5 * (e0 * e0 + e1 * e1 + e2 * e2) - log_det
            acc[k] = prior  # w ~ prior x likelihood / q
        # the likelihood of every particle on the state's real measurements (the innovation
        # covariance of the linearisation point serves all particles)
        ll[:] = 0.0
        for q in range(starts[b], starts[b + 1]):
            p, o = pairs[q], other[pairs[q]]
            if vehicle_side:  # d = VT - antenna, the bias adds to the range
                _add_loglik(ll, other_mean[o, 0], other_mean[o, 1],
                            other_mean[o, 2] - antenna_height_m, xs, -1.0, 0.0, 0.0, xs[2], z[p],
                            s_inv[p])
            else:
                _add_loglik(ll, -other_mean[o, 0], -other_mean[o, 1], -antenna_height_m, xs,
                            1.0, 1.0, other_mean[o, 2], zero, z[p], s_inv[p])
        for k in range(n):
            acc[k] = acc[k] + ll[k] - log_q[k]
        top = shifted_exp(acc, ll)
        total = 0.0
        for k in range(n):
            total += ll[k]
        norm = math.log(total) + top
        for k in range(n):
            logw_out[row, k] = acc[k] - norm
            x_out[row, k, 0], x_out[row, k, 1], x_out[row, k, 2] = xs[0, k], xs[1, k], xs[2, k]
