"""Radio geometrization (paper Sec. V): Viterbi reflector decoding and CWLS wake-up positioning.

A newcomer without a position fix measures P paths (ToA with its unknown clock bias, AoA in the
world frame via its odometry heading). Their virtual transmitters are VT_p = r + kappa(d_p - b,
theta_p, phi_p), so the *relative* geometry of any three of them, VT_a - VT_b, does not depend
on the unknown position r: **Viterbi decoding** (eqs. 35-43) matches it against triples of
mapped points (the base station and the CVTs / reflector image points) along the chain of
layers V^(d) = (z_d, z_d+1, z_d+2). The clock bias b enters the recast offsets; it is searched
jointly on a grid (the decoding with the best path probability wins).

With every path linked to a known point, **wake-up positioning and synchronisation** solves the
TDoA (eqs. 44-45) and AoA (eq. 46) equations jointly (eq. 47) by constrained weighted least
squares (eqs. 48-51): theta = (chi, delta_1), chi = r - R_1, subject to |chi| = delta_1, solved
through the Lagrange multiplier eta (the real roots of a polynomial of degree <= 6), the weight
matrix of eq. (49) rebuilt from the current estimate, iterated to convergence.
"""

from __future__ import annotations

from dataclasses import dataclass

import numba
import numpy as np

from ...errors import GeometryError
from ..likelihood import NoiseModel
from .wakeup_kernels import cwls_kernel

__all__ = ["ViterbiResult", "WakeupResult", "viterbi_decode", "cwls_position", "ordered_triples",
           "recast_states", "reflection_side", "horizontal_std"]


@dataclass(frozen=True)
class ViterbiResult:
    """Decoded association of a newcomer's paths.

    Attributes
    ----------
    assignment : (P,) int, index into the candidate points of each measurement (input order)
    bias_m : float, the clock bias of the best decoding (grid value)
    log_prob : float, log-probability of the best state path (eq. 41, up to a constant)
    """

    assignment: np.ndarray
    bias_m: float
    log_prob: float


@dataclass(frozen=True)
class WakeupResult:
    """CWLS solution.

    Attributes
    ----------
    position : (3,) float [m], r = chi + R_1 (eq. 51)
    bias_m : float [m], b = d_1 - |chi| (eq. 51)
    cost : float, the weighted least-squares cost J_LS at the solution
    iterations : int
    residual_rms : float, RMS of the measurement residuals in units of their std (ToA, angles)
    """

    position: np.ndarray
    bias_m: float
    cost: float
    iterations: int
    residual_rms: float


def ordered_triples(n: int) -> np.ndarray:
    """(U, 3) int, all ordered triples of distinct indices < n (eq. (40): rank(q_u) = 3)."""
    if n < 3:
        return np.zeros((0, 3), dtype=np.int64)
    g = np.array(np.meshgrid(np.arange(n), np.arange(n), np.arange(n), indexing="ij"))
    t = g.reshape(3, -1).T
    keep = (t[:, 0] != t[:, 1]) & (t[:, 1] != t[:, 2]) & (t[:, 0] != t[:, 2])
    return t[keep]


def _unit(azimuth: np.ndarray, polar: np.ndarray) -> np.ndarray:
    s = np.sin(polar)
    return np.stack([np.cos(azimuth) * s, np.sin(azimuth) * s, np.cos(polar)], axis=-1)


def viterbi_decode(
    z: np.ndarray, points: np.ndarray, sigma_m: float, bias_grid_m: np.ndarray,
    allowed: np.ndarray | None = None,
) -> ViterbiResult:
    """Viterbi reflector decoding (eqs. 35-43) with the clock bias searched on a grid.

    Parameters
    ----------
    z : (P, 3) float, measurements [toa_m, azimuth_world_rad, polar_rad], P >= 3
    points : (L, 3) float [m], candidate VT positions (base station, CVTs / image points), L >= 3
    sigma_m : std of the relative-geometry mismatch varpi of eq. (37) [m]
    bias_grid_m : (G,) float [m], clock-bias values tried
    allowed : (P, L) bool, the (path, point) pairs the decoding may use (input order of z), or
        None for all; used to find the best assignment *different* from a given one

    Returns
    -------
    ViterbiResult (assignment in the input order of z; ``log_prob`` is -inf when ``allowed``
    leaves no assignment)
    """
    z = np.asarray(z, dtype=float)
    points = np.asarray(points, dtype=float)
    p, n = z.shape[0], points.shape[0]
    if p < 3 or n < 3:
        raise GeometryError(f"Viterbi decoding needs >= 3 paths and >= 3 mapped points, got {p}, {n}")
    order = np.argsort(z[:, 0], kind="stable")  # layers follow increasing ToA
    zs = z[order]
    bias = np.ascontiguousarray(bias_grid_m, dtype=float)
    ok = (np.ones((p, n), dtype=np.bool_) if allowed is None
          else np.ascontiguousarray(np.asarray(allowed, dtype=np.bool_)[order]))
    g, path, log_prob = _viterbi(np.ascontiguousarray(zs[:, 0]), _unit(zs[:, 1], zs[:, 2]),
                                 np.ascontiguousarray(points), ok, bias, 0.5 / sigma_m**2)
    assignment = np.empty(p, dtype=np.int64)
    assignment[order] = path
    return ViterbiResult(assignment, float(bias[g]), float(log_prob))


@numba.njit(cache=True, nogil=True)
def _layer_terms(toa: np.ndarray, u: np.ndarray, points: np.ndarray, ok: np.ndarray):
    """The emission of every layer and state as a quadratic in the clock bias b.

    The recast offsets o_p(b) = kappa(d_p - b, theta_p, phi_p) = (d_p - b) u_p make the
    layer's relative geometry O(b) = (o_a - o_b, o_b - o_c, o_c - o_a) = A - b B linear in b,
    so the mismatch of state (i, j, k), varpi^2 = |Q_ijk - O(b)|^2 with Q_ijk =
    (R_i - R_j, R_j - R_k, R_k - R_i) (eq. 37), is c0 + 2 b c1 + b^2 c2 with E = Q - A:
    c0 = |E|^2, c1 = E . B, c2 = |B|^2.

    Returns c0, c1 (D, L, L, L) (NaN: a repeated point or a pair ``ok`` (P, L) forbids) and
    c2 (D,)."""
    p, n = toa.shape[0], points.shape[0]
    n_layers = p - 2
    c0 = np.full((n_layers, n, n, n), np.nan)
    c1 = np.full((n_layers, n, n, n), np.nan)
    c2 = np.zeros(n_layers)
    a = np.empty(9)
    b = np.empty(9)
    for d in range(n_layers):
        for t in range(3):  # pairs (a, b), (b, c), (c, a) of the layer's three paths
            m, m2 = d + t, d + (t + 1) % 3
            for x in range(3):
                a[3 * t + x] = toa[m] * u[m, x] - toa[m2] * u[m2, x]
                b[3 * t + x] = u[m, x] - u[m2, x]
        c2[d] = np.sum(b * b)
        for i in range(n):
            if not ok[d, i]:
                continue
            for j in range(n):
                if j == i or not ok[d + 1, j]:
                    continue
                for k in range(n):
                    if k == i or k == j or not ok[d + 2, k]:
                        continue
                    s0, s1 = 0.0, 0.0
                    for x in range(3):
                        e0 = points[i, x] - points[j, x] - a[x]
                        e1 = points[j, x] - points[k, x] - a[3 + x]
                        e2 = points[k, x] - points[i, x] - a[6 + x]
                        s0 += e0 * e0 + e1 * e1 + e2 * e2
                        s1 += e0 * b[x] + e1 * b[3 + x] + e2 * b[6 + x]
                    c0[d, i, j, k] = s0
                    c1[d, i, j, k] = s1
    return c0, c1, c2


@numba.njit(cache=True, nogil=True)
def _emissions(c0: np.ndarray, c1: np.ndarray, c2: np.ndarray, bias: float, scale: float,
               out: np.ndarray) -> None:
    """Log emissions (D, L, L, L) into ``out`` at clock bias ``bias``: -varpi^2 / (2 sigma^2)
    (eq. 37, Gaussian in varpi; ``scale`` = 1 / (2 sigma^2)), -inf for the states of NaN
    terms (:func:`_layer_terms`)."""
    flat0, flat1, res = c0.reshape(-1), c1.reshape(-1), out.reshape(-1)
    per_layer = flat0.size // c2.shape[0]
    for s in range(flat0.size):
        if np.isnan(flat0[s]):
            res[s] = -np.inf
        else:
            v = flat0[s] + 2.0 * bias * flat1[s] + bias * bias * c2[s // per_layer]
            res[s] = -scale * max(v, 0.0)


@numba.njit(cache=True, nogil=True)
def _viterbi_forward(log_b: np.ndarray, back: np.ndarray, store: bool) -> tuple[float, int]:
    """The Viterbi recursion (eqs. 39-43) of one bias value over the log emissions ``log_b``
    (D, L, L, L) of the layers' states (i, j, k) (-inf: a state the decoding may not use);
    the back pointers (D-1, L, L, L) into ``back`` when ``store``. Returns the best final
    log-probability and its flat (j, k, l) state (C order; the first maximiser).

    delta^(d+1)(j, k, l) = max_{i != l} delta^(d)(i, j, k) + log b(V^(d+1)): the transition
    only forbids i = l, so the best i is the first maximiser over all i unless that is l, and
    then the first maximiser over i != l (eq. 43); states are initialised with the uniform
    prior of eq. (40)."""
    n_layers, n = log_b.shape[0], log_b.shape[1]
    neg = -np.inf
    cube = log_b[0].copy()
    new = np.empty((n, n, n))
    for d in range(1, n_layers):
        for j in range(n):
            for k in range(n):
                i1, v1 = 0, cube[0, j, k]  # first maximiser over i
                for i in range(1, n):
                    if cube[i, j, k] > v1:
                        i1, v1 = i, cube[i, j, k]
                i2 = 0  # first maximiser over i != i1 (i1's value masked to -inf)
                v2 = cube[0, j, k] if i1 != 0 else neg
                for i in range(1, n):
                    c = cube[i, j, k] if i != i1 else neg
                    if c > v2:
                        i2, v2 = i, c
                for l_ in range(n):
                    clash = l_ == i1
                    new[j, k, l_] = (v2 if clash else v1) + log_b[d, j, k, l_]
                    if store:
                        back[d - 1, j, k, l_] = i2 if clash else i1
        cube, new = new, cube
    best, state = neg, 0
    flat = cube.ravel()
    for s in range(flat.size):
        if flat[s] > best:
            best, state = flat[s], s
    return best, state


@numba.njit(cache=True, nogil=True)
def _lower_envelope(a: np.ndarray, m: np.ndarray, x: np.ndarray) -> np.ndarray:
    """(X,) min over lines s of a_s + m_s x at every ``x`` (X,) (lines with a NaN intercept
    left out; +inf without lines): the lower hull of the lines by decreasing slope, walked in
    the order of x."""
    keep = np.flatnonzero(~np.isnan(a))
    out = np.full(x.shape[0], np.inf)
    if keep.size == 0:
        return out
    order = keep[np.argsort(-m[keep], kind="mergesort")]
    hull = np.empty(order.size, dtype=np.int64)
    h = 0
    for s in order:
        if h > 0 and m[hull[h - 1]] == m[s]:  # parallel: the lower one
            if a[s] >= a[hull[h - 1]]:
                continue
            h -= 1
        while h >= 2:  # the middle line is nowhere the lowest
            l1, l2 = hull[h - 2], hull[h - 1]
            if (a[s] - a[l1]) * (m[l1] - m[l2]) <= (a[l2] - a[l1]) * (m[l1] - m[s]):
                h -= 1
            else:
                break
        hull[h] = s
        h += 1
    ptr = 0
    for g in np.argsort(x, kind="mergesort"):
        while ptr + 1 < h and (a[hull[ptr + 1]] + m[hull[ptr + 1]] * x[g]
                               <= a[hull[ptr]] + m[hull[ptr]] * x[g]):
            ptr += 1
        out[g] = a[hull[ptr]] + m[hull[ptr]] * x[g]
    return out


@numba.njit(cache=True, nogil=True)
def _viterbi(toa: np.ndarray, u: np.ndarray, points: np.ndarray, ok: np.ndarray,
             bias: np.ndarray, scale: float) -> tuple[int, np.ndarray, float]:
    """The best decoding over the bias grid: paths in ToA order (``toa`` (P,), arrival
    directions ``u`` (P, 3)), ``points`` (L, 3), allowed pairs ``ok`` (P, L), the bias grid
    (G,) and ``scale`` = 1 / (2 sigma^2). Returns the bias index, the point of every path
    (P,) in ToA order and the log-probability.

    The first bias value with the best final log-probability wins. A value whose bound, the
    sum of its layers' best emissions (never below its decoding's log-probability), cannot
    beat the best so far is skipped without its recursion; the values are tried in the order
    of their bounds. A layer's best emission at b is -scale max(c2 b^2 + min_s (c0_s + 2 b
    c1_s), 0) (:func:`_layer_terms`; one curvature c2 for all states), the lower envelope of
    one line per state evaluated at every grid value, so the bound costs O(U log U + G) per
    layer instead of O(G U); a slack of 1e-9 of the terms' size covers its rounding."""
    n = points.shape[0]
    n_layers = toa.shape[0] - 2
    c0, c1, c2 = _layer_terms(toa, u, points, ok)
    log_b = np.empty((n_layers, n, n, n))
    n_bias = bias.shape[0]
    bound = np.zeros(n_bias)
    for d in range(n_layers):
        a, m = c0[d].ravel(), 2.0 * c1[d].ravel()
        if np.all(np.isnan(a)):  # no state allowed: no decoding at any bias
            bound[:] = -np.inf
            break
        env = _lower_envelope(a, m, bias)
        size = (np.nanmax(np.abs(a)) + np.abs(bias).max() * np.nanmax(np.abs(m))
                + np.abs(bias).max() ** 2 * c2[d])
        slack = 1e-9 * scale * size + 1e-12  # far above the rounding (~1e-16 of the size)
        for g in range(n_bias):
            bound[g] += -scale * max(env[g] + bias[g] * bias[g] * c2[d], 0.0) + slack
    back = np.zeros((max(n_layers - 1, 0), n, n, n), dtype=np.int64)
    best, best_g = -np.inf, 0
    for g in np.argsort(-bound, kind="mergesort"):
        if bound[g] < best or (bound[g] == best and g > best_g):
            continue  # cannot beat the best (ties go to the first bias value)
        _emissions(c0, c1, c2, bias[g], scale, log_b)
        value, _ = _viterbi_forward(log_b, back, False)
        if value > best or (value == best and g < best_g):
            best, best_g = value, g
    _emissions(c0, c1, c2, bias[best_g], scale, log_b)
    best, state = _viterbi_forward(log_b, back, True)
    path = np.empty(n_layers + 2, dtype=np.int64)  # step 3: q_D*, then step 4: backtracking
    path[n_layers - 1] = state // (n * n)
    path[n_layers] = (state // n) % n
    path[n_layers + 1] = state % n
    for d in range(n_layers - 2, -1, -1):
        path[d] = back[d, path[d + 1], path[d + 2], path[d + 3]]
    return best_g, path, best


def cwls_input(z: np.ndarray, vts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The CWLS's paths (P, 3) and VTs (P, 3) as contiguous float arrays, or GeometryError
    naming what is wrong (fewer than 3 paths, a VT per path missing, non-finite values)."""
    z = np.ascontiguousarray(z, dtype=float)
    vts = np.ascontiguousarray(vts, dtype=float)
    if z.ndim != 2 or z.shape[0] < 3 or vts.shape != (z.shape[0], 3):
        raise GeometryError("wake-up needs >= 3 paths (P, 3) with a VT (P, 3) each, got paths "
                            f"{z.shape} and VTs {vts.shape}")
    if not (np.all(np.isfinite(z)) and np.all(np.isfinite(vts))):
        raise GeometryError("wake-up got non-finite measurements or VTs")
    return z, vts


def cwls_position(
    z: np.ndarray, vts: np.ndarray, noise: NoiseModel, antenna_height_m: float | None = None,
    max_iter: int = 10, tol_m: float = 1e-4, height_sigma_m: float = 0.01,
) -> WakeupResult:
    """Wake-up positioning and synchronisation by separate constrained WLS (eqs. 44-51).

    The TDoA (eq. 45), AoA (eq. 46) and known-height rows stacked (eq. 47); the constraint
    |chi| = delta_1 through the Lagrange multiplier eta (the real roots of a polynomial of
    degree <= 6, eq. 50); the weights of eq. (49) rebuilt from the estimate, iterated
    (compiled: :func:`~.wakeup_kernels.cwls_kernel`; its numpy form, the test oracle, is
    ``tests/oracles.py: cwls_position_numpy``).

    Parameters
    ----------
    z : (P, 3) float, [toa_m, azimuth_world_rad, polar_rad], P >= 3 (the first row is the
        reference path of eq. 44; pass the shortest ToA first for the best conditioning)
    vts : (P, 3) float [m], the decoded virtual transmitter of each path
    noise : NoiseModel
    antenna_height_m : the known antenna height (adds the row chi_z = h - z_1), or None
    max_iter, tol_m : iterations of step 3 (W rebuilt by eq. 49) and convergence on chi

    Returns
    -------
    WakeupResult

    Raises
    ------
    GeometryError
        fewer than 3 paths, non-finite input, or a singular system
    """
    z, vts = cwls_input(z, vts)
    try:
        theta, cost, it, rms, bias = cwls_kernel(
            z, vts, noise.sigma_toa_m, noise.sigma_azimuth_rad, noise.sigma_polar_rad,
            0.0 if antenna_height_m is None else float(antenna_height_m),
            antenna_height_m is not None, height_sigma_m, max_iter, tol_m)
    except (np.linalg.LinAlgError, ZeroDivisionError) as exc:
        raise GeometryError(f"wake-up system is singular ({exc}); the paths' VTs are degenerate")
    return WakeupResult(theta[:3] + vts[0], float(bias), float(cost), int(it), float(rms))


def recast_states(z: np.ndarray, points: np.ndarray, antenna_height_m: float,
                  min_cos: float = 0.02) -> np.ndarray:
    """(x, y, b) of the vehicle from each path alone, given the point it decoded to.

    A path recast from its point R (eq. 2 inverted, r = R - kappa(d - b, theta, phi)) leaves
    the range delta = d - b unknown; the known antenna height fixes it along the arrival
    direction: delta = (R_z - h) / cos(phi). Then r = R - delta u(theta, phi) and b = d - delta.

    Parameters
    ----------
    z : (..., 3) float, [toa_m, azimuth_world_rad, polar_rad]
    points : (..., 3) float [m], the decoded point of each path (broadcast with z)
    antenna_height_m : float [m]
    min_cos : paths closer to horizontal than this (|cos phi| < min_cos) give no range

    Returns
    -------
    (..., 3) float, [x, y, b]; NaN where the path gives no range or a negative one (a point
    above the antenna seen from below, or the reverse: the path cannot come from it)
    """
    z = np.asarray(z, dtype=float)
    points = np.asarray(points, dtype=float)
    cos_phi = np.cos(z[..., 2])
    with np.errstate(divide="ignore", invalid="ignore"):  # cos(phi) = (R_z - h) / delta (eq. 46)
        delta = (points[..., 2] - antenna_height_m) / cos_phi
    bad = (np.abs(cos_phi) < min_cos) | ~(delta > 0)
    u = _unit(z[..., 1], z[..., 2])
    out = np.empty(np.broadcast_shapes(z.shape, points.shape))
    out[..., :2] = points[..., :2] - delta[..., None] * u[..., :2]  # eq. (2) inverted
    out[..., 2] = z[..., 0] - delta  # d = delta + b (eq. 44)
    out[bad] = np.nan
    return out


def reflection_side(points: np.ndarray, station_xyz: np.ndarray, antenna: np.ndarray,
                    tol_m: float = 0.0) -> np.ndarray:
    """Whether an antenna can receive the path of a point at all (the image geometry of eq. 4).

    A CVT of station s that is the image R of s in a reflecting plane (eq. 4) lies behind that
    plane, the perpendicular bisector of s and R; its path reaches only antennas on s's side:
    (a - (s + R) / 2) . (s - R) / |s - R| > -tol_m. The station itself (R = s) passes, and so
    does the ground image for any antenna above ground.

    Parameters
    ----------
    points : (..., 3) float [m], the points (images) R
    station_xyz : (..., 3) float [m], the station s of each point (broadcast)
    antenna : (..., 3) float [m], antenna positions (broadcast)
    tol_m : slack [m] (the point's and the antenna's own uncertainty)

    Returns
    -------
    (...,) bool
    """
    # R = (I - 2 n n^T) s - 2 d n (eq. 4): the plane's normal is along s - R, through the midpoint
    n = np.asarray(station_xyz, dtype=float) - np.asarray(points, dtype=float)
    norm = np.linalg.norm(n, axis=-1)
    mid = 0.5 * (np.asarray(station_xyz, dtype=float) + np.asarray(points, dtype=float))
    with np.errstate(divide="ignore", invalid="ignore"):
        side = np.sum((np.asarray(antenna, dtype=float) - mid) * n, axis=-1) / norm
    return (norm < 1e-6) | (side > -tol_m)


def horizontal_std(cov: np.ndarray) -> np.ndarray:
    """(...,) the largest horizontal std [m] of (..., 3, 3) covariances of (x, y, b): the
    square root of the largest eigenvalue of the (x, y) block (closed form of a 2 x 2)."""
    a, b, c = cov[..., 0, 0], cov[..., 0, 1], cov[..., 1, 1]
    lam = 0.5 * (a + c) + np.sqrt(0.25 * (a - c) ** 2 + b * b)
    return np.sqrt(np.maximum(lam, 0.0))
