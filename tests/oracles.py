"""Brute-force oracles the tests compare the estimators' fast algorithms against.

Exhaustive enumerations, only usable on tiny instances, and the numpy forms of compiled kernels
(the CWLS); they live with the tests, not in the package. Import them as ``from oracles import ...`` (the tests directory is on ``sys.path``).
"""

from __future__ import annotations

import itertools

import numpy as np

__all__ = ["brute_force_association", "viterbi_brute_force", "cwls_position_numpy"]

from tcse_sumo.errors import GeometryError
from tcse_sumo.estimation.tcse.geometrization import WakeupResult, cwls_input


def brute_force_association(beta: np.ndarray, beta0: np.ndarray) -> np.ndarray:
    """Exact marginals p(o_p = n) by enumerating every consistent association (small cases).

    Parameters
    ----------
    beta : (N, P) float >= 0, likelihood ratios of CVT n generating measurement p
    beta0 : (N,) float > 0, weight of CVT n generating no measurement (missed detection)

    Returns
    -------
    (P, N + 1) float, row p: [p(o_p = 0), p(o_p = 1), ..., p(o_p = N)] (as
    :func:`tcse_sumo.estimation.association.bp_association`)
    """
    n, p = beta.shape
    marg = np.zeros((p, n + 1))
    total = 0.0
    # each CVT takes one measurement or none (index p = none), no measurement twice
    for assign in itertools.product(range(p + 1), repeat=n):
        taken = [a for a in assign if a < p]
        if len(taken) != len(set(taken)):
            continue
        w = 1.0
        for cvt, a in enumerate(assign):
            w *= beta[cvt, a] if a < p else beta0[cvt]
        total += w
        owner = np.zeros(p, dtype=np.int64)  # 0: no CVT
        for cvt, a in enumerate(assign):
            if a < p:
                owner[a] = cvt + 1
        marg[np.arange(p), owner] += w
    return marg / total


def viterbi_brute_force_decoding(z: np.ndarray, points: np.ndarray, sigma: float,
                                 grid: np.ndarray, allowed: np.ndarray | None = None):
    """(best log-probability, its assignment (P,), its bias) of eqs. (37)-(41) by enumerating
    every assignment of distinct (allowed) points; the first of the best in grid and
    enumeration order.

    Parameters
    ----------
    z : (P, 3) measurements [toa_m, azimuth_rad, polar_rad]; points : (L, 3) mapped points;
    sigma : emission std [m]; grid : clock-bias values to try [m]; allowed : (P, L) bool,
    which point each path may take (default: all)
    """
    order = np.argsort(z[:, 0], kind="stable")
    zs = z[order]
    ok = None if allowed is None else allowed[order]
    u = np.c_[np.cos(zs[:, 1]) * np.sin(zs[:, 2]), np.sin(zs[:, 1]) * np.sin(zs[:, 2]),
              np.cos(zs[:, 2])]
    best = (-np.inf, None, None)
    for b in grid:
        o = (zs[:, 0] - b)[:, None] * u
        for assign in itertools.permutations(range(len(points)), len(z)):
            if ok is not None and not ok[np.arange(len(z)), list(assign)].all():
                continue
            q = points[list(assign)]
            lp = 0.0
            for d in range(len(z) - 2):
                a, c, e = d, d + 1, d + 2
                qr = np.stack([q[a] - q[c], q[c] - q[e], q[e] - q[a]])
                orl = np.stack([o[a] - o[c], o[c] - o[e], o[e] - o[a]])
                lp += -0.5 * np.sum((qr - orl) ** 2) / sigma**2
            if lp > best[0]:
                out = np.empty(len(z), dtype=np.int64)
                out[order] = assign
                best = (lp, out, b)
    return best


def viterbi_brute_force(z: np.ndarray, points: np.ndarray, sigma: float,
                        grid: np.ndarray) -> float:
    """Best log-probability of eqs. (37)-(41) over every assignment of distinct points
    (:func:`viterbi_brute_force_decoding`)."""
    return viterbi_brute_force_decoding(z, points, sigma, grid)[0]


# -- CWLS (eqs. 44-51), the numpy form of wakeup_kernels.cwls_kernel -------------------------

def _weights(z, vts, theta, noise, height_sigma_m: float | None) -> np.ndarray:
    """Inverse covariance of the equation errors N of eq. (47) (eq. 49), first order."""
    p = z.shape[0]
    delta1 = max(float(theta[3]), 1e-3)
    r_p1 = z[:, 0] - z[0, 0]
    delta = np.maximum(delta1 + r_p1, 1e-3)  # delta_p ~ r_p1 + delta_1
    sin_phi = np.sin(z[:, 2])
    rows = 3 * p - 1 + (height_sigma_m is not None)
    # error sources: ToA (P), azimuth (P), polar (P)
    jac = np.zeros((rows, 3 * p))
    # TDoA rows p = 2..P: d e / d d_p = delta_p, d e / d d_1 = -delta_p
    for i in range(1, p):
        jac[i - 1, i] = delta[i]
        jac[i - 1, 0] = -delta[i]
    # horizontal AoA rows p = 1..P: d e / d theta_p = -delta_p sin(phi_p)
    base = p - 1
    for i in range(p):
        jac[base + i, p + i] = -delta[i] * sin_phi[i]
    # polar rows: d e / d phi_p = -delta_p sin(phi_p), d e / d d_p = cos(phi_p) (p >= 2)
    base = 2 * p - 1
    for i in range(p):
        jac[base + i, 2 * p + i] = -delta[i] * sin_phi[i]
        if i > 0:
            jac[base + i, i] = np.cos(z[i, 2])
            jac[base + i, 0] = -np.cos(z[i, 2])
    sig = np.concatenate([np.full(p, noise.sigma_toa_m), np.full(p, noise.sigma_azimuth_rad),
                          np.full(p, noise.sigma_polar_rad)])
    cov = (jac * sig**2) @ jac.T
    if height_sigma_m is not None:
        cov[-1, -1] = height_sigma_m**2
    cov += 1e-9 * np.eye(rows)
    return np.linalg.inv(cov)


def _equations(z, vts, antenna_height_m):
    """A theta = q of eqs. (45)-(47) (with a known-height row when the height is given)."""
    p = z.shape[0]
    r1 = vts[0]
    rel = vts - r1  # R_p - R_1
    r_p1 = z[:, 0] - z[0, 0]
    a_rows, q_rows = [], []
    for i in range(1, p):  # TDoA, eq. (45): (R_p - R_1).chi + r_p1 delta_1 = (|R_p - R_1|^2 - r_p1^2)/2
        a_rows.append([*rel[i], r_p1[i]])
        q_rows.append(0.5 * (rel[i] @ rel[i] - r_p1[i] ** 2))
    s, c = np.sin(z[:, 1]), np.cos(z[:, 1])
    for i in range(p):  # horizontal AoA: sin(theta)(x - x_p) - cos(theta)(y - y_p) = 0
        a_rows.append([s[i], -c[i], 0.0, 0.0])
        q_rows.append(s[i] * rel[i, 0] - c[i] * rel[i, 1])
    for i in range(p):  # polar AoA: chi_z + cos(phi) delta_1 = z_p - z_1 - r_p1 cos(phi)
        cp = np.cos(z[i, 2])
        a_rows.append([0.0, 0.0, 1.0, cp])
        q_rows.append(rel[i, 2] - r_p1[i] * cp)
    if antenna_height_m is not None:  # the antenna height is known: chi_z = h - z_1
        a_rows.append([0.0, 0.0, 1.0, 0.0])
        q_rows.append(antenna_height_m - r1[2])
    return np.asarray(a_rows), np.asarray(q_rows)


def _constrained_solve(a: np.ndarray, q: np.ndarray, w: np.ndarray) -> np.ndarray:
    """min (A t - q)^T W (A t - q) s.t. t^T Sigma t = 0, Sigma = diag(1, 1, 1, -1) (eq. 50).

    Lagrange: (A^T W A + eta Sigma) t = A^T W q; with M = L L^T and L^-1 Sigma L^-T = Q Lam Q^T,
    t(eta) = L^-T Q (I + eta Lam)^-1 Q^T L^-1 A^T W q, and the constraint is a rational function
    of eta whose numerator is a polynomial of degree <= 6; every real root is a candidate.
    """
    sigma = np.diag([1.0, 1.0, 1.0, -1.0])
    m = a.T @ w @ a + 1e-12 * np.eye(4)
    rhs = a.T @ w @ q
    low = np.linalg.cholesky(m)
    linv = np.linalg.inv(low)
    lam, qmat = np.linalg.eigh(linv @ sigma @ linv.T)
    bmat = linv.T @ qmat
    c = qmat.T @ linv @ rhs
    g = bmat.T @ sigma @ bmat
    # p_i(eta) = prod_{k != i} (1 + eta lam_k): coefficients, highest power first (4, 4)
    pmat = np.zeros((4, 4))
    for i in range(4):
        coef = np.ones(1)
        for k in range(4):
            if k != i:
                coef = np.convolve(coef, [lam[k], 1.0])
        pmat[i] = coef
    # numerator sum_ij g_ij c_i c_j p_i p_j: the anti-diagonal sums of P^T (g c c^T) P
    outer = pmat.T @ (g * np.outer(c, c)) @ pmat  # (4, 4), entry (a, b) pairs powers a + b
    flipped = outer[:, ::-1]
    poly = np.array([np.trace(flipped, offset=k) for k in range(3, -4, -1)])
    roots = np.roots(poly) if np.any(np.abs(poly) > 0) else np.zeros(0)
    cands = [np.linalg.solve(m, rhs)]  # the unconstrained solution as a fallback
    for eta in roots[np.abs(roots.imag) < 1e-6 * np.maximum(1.0, np.abs(roots.real))].real:
        mat = m + eta * sigma
        if abs(np.linalg.det(mat)) < 1e-12 * abs(np.linalg.det(m)):
            continue
        cands.append(np.linalg.solve(mat, rhs))

    def cost(t):
        r = a @ t - q
        return float(r @ w @ r)

    def violation(t):
        return abs(t[:3] @ t[:3] - t[3] ** 2) / max(t[3] ** 2, 1.0)

    feasible = [t for t in cands if t[3] > 0 and violation(t) < 1e-3]
    pool = feasible or [t for t in cands if t[3] > 0] or cands
    return min(pool, key=cost)


def cwls_position_numpy(
    z: np.ndarray, vts: np.ndarray, noise, antenna_height_m: float | None = None,
    max_iter: int = 10, tol_m: float = 1e-4, height_sigma_m: float = 0.01,
) -> WakeupResult:
    """Wake-up positioning and synchronisation by separate constrained WLS (eqs. 44-51): the
    numpy form of :func:`tcse_sumo.estimation.tcse.geometrization.cwls_position` (which runs
    compiled, ``wakeup_kernels.cwls_kernel``), kept as its test oracle.
    Arguments, result and errors as that function's.
    """
    z, vts = cwls_input(z, vts)
    a, q = _equations(z, vts, antenna_height_m)
    hs = height_sigma_m if antenna_height_m is not None else None
    w = np.eye(len(q))  # step 0: W = I
    theta = None
    it = 0
    try:
        for it in range(1, max_iter + 1):
            new = _constrained_solve(a, q, w)  # steps 1-2
            if theta is not None and np.linalg.norm(new[:3] - theta[:3]) < tol_m:
                theta = new
                break
            theta = new
            w = _weights(z, vts, theta, noise, hs)  # step 3: eq. (49)
    except np.linalg.LinAlgError as exc:
        raise GeometryError(f"wake-up system is singular ({exc}); the paths' VTs are degenerate")
    chi = theta[:3]
    position = chi + vts[0]
    bias = float(z[0, 0] - np.linalg.norm(chi))  # eq. (51)
    # residuals of the original measurements at the solution, in units of their std
    d = vts - position
    rng = np.linalg.norm(d, axis=1)
    az = np.arctan2(d[:, 1], d[:, 0])
    pol = np.arccos(np.clip(d[:, 2] / np.maximum(rng, 1e-9), -1, 1))
    res = np.concatenate([
        (z[:, 0] - rng - bias) / noise.sigma_toa_m,
        np.angle(np.exp(1j * (z[:, 1] - az))) / noise.sigma_azimuth_rad,
        (z[:, 2] - pol) / noise.sigma_polar_rad,
    ])
    r = a @ theta - q
    return WakeupResult(position, bias, float(r @ w @ r), it, float(np.sqrt(np.mean(res**2))))
