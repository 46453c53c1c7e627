"""Compiled kernels of the measurement-CVT association (Sec. III-A, eqs. 5-16).

One call associates the measurements of every vehicle of a step: per vehicle, the Gaussian
predictive likelihood of each measurement under each target (the base stations' LoS, then
the CVTs; eqs. (6)-(7), (11)-(12) with a linearised measurement model), the BP messages
(:func:`~tcse_sumo.estimation.association.bp_problem`) and the consistent decision of
eq. (15) (:func:`~tcse_sumo.estimation.association.most_probable_problem`); a second kernel
conditions uncertain vehicles on their LoS rows (the Gauss-Newton update of
:func:`~tcse_sumo.estimation.filter.kernels.gauss_newton` with known anchors, moments only).

The arithmetic is that of the array forms (closed-form 3x3 inverses, the quadratic form over
the six distinct entries, azimuths wrapped by the nearest multiple of 2 pi), one vehicle and
target at a time, so that a step costs microseconds instead of numpy's fixed cost per
operation on tiny arrays. ``tests/test_association_kernels.py`` checks both against the array
forms on random inputs.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from ..association import bp_problem, most_probable_problem

__all__ = ["group_vehicles", "associate_vehicles", "condition_uncertain"]

_LOG_2PI = math.log(2.0 * math.pi)
_TWO_PI = 2.0 * math.pi
_INV_TWO_PI = 1.0 / _TWO_PI
#: association targets written by :func:`associate_vehicles` (as in :mod:`.associator`)
_UNASSOCIATED, _BASE_STATION = -1, -2


@numba.njit(cache=True, nogil=True)
def group_vehicles(rows: np.ndarray, pred_mean: np.ndarray, pred_cov: np.ndarray,
                   antenna_height_m: float):
    """Measurements grouped by their vehicle's bank row (stable: input order within a group),
    and the vehicles' moments.

    Parameters
    ----------
    rows : (P,) int, bank row of each measurement
    pred_mean : (M, 3), pred_cov : (M, 3, 3), the predicted moments of every bank row
    antenna_height_m : [m]

    Returns
    -------
    keys : (V,) int, the sorted distinct rows; starts : (V + 1,) int, group v is
    ``order[starts[v]:starts[v + 1]]``; order : (P,) int; mean : (V, 3), cov : (V, 3, 3),
    antenna : (V, 3) [m], the moments and antenna positions of the groups' vehicles
    """
    p = rows.shape[0]
    n_rows = pred_mean.shape[0]
    count = np.zeros(n_rows + 1, dtype=np.int64)  # a counting sort by row (stable)
    for i in range(p):
        count[rows[i] + 1] += 1
    nv = 0
    for r in range(n_rows):
        nv += count[r + 1] > 0
        count[r + 1] += count[r]
    order = np.empty(p, dtype=np.int64)
    fill = count[:n_rows].copy()
    for i in range(p):
        order[fill[rows[i]]] = i
        fill[rows[i]] += 1
    keys = np.empty(nv, dtype=np.int64)
    starts = np.empty(nv + 1, dtype=np.int64)
    v = 0
    for r in range(n_rows):
        if count[r + 1] > count[r]:
            keys[v] = r
            starts[v] = count[r]
            v += 1
    starts[nv] = p
    mean = np.empty((nv, 3))
    cov = np.empty((nv, 3, 3))
    antenna = np.empty((nv, 3))
    for v in range(nv):
        mean[v] = pred_mean[keys[v]]
        cov[v] = pred_cov[keys[v]]
        antenna[v, 0], antenna[v, 1], antenna[v, 2] = mean[v, 0], mean[v, 1], antenna_height_m
    return keys, starts, order, mean, cov, antenna


@numba.njit(cache=True, nogil=True, inline="always")
def wrap_angle(a: float) -> float:
    """Angle wrapped to [-pi, pi] (``gaussian.wrap_small``; shared by the compiled wake-up)."""
    return a - _TWO_PI * np.rint(a * _INV_TWO_PI)


@numba.njit(cache=True, nogil=True)
def _inv3(a: np.ndarray, out: np.ndarray) -> float:
    """``gaussian.inv3`` of one (3, 3) matrix into ``out``; returns the determinant."""
    a00, a01, a02 = a[0, 0], a[0, 1], a[0, 2]
    a10, a11, a12 = a[1, 0], a[1, 1], a[1, 2]
    a20, a21, a22 = a[2, 0], a[2, 1], a[2, 2]
    c00 = a11 * a22 - a12 * a21
    c01 = a12 * a20 - a10 * a22
    c02 = a10 * a21 - a11 * a20
    det = a00 * c00 + a01 * c01 + a02 * c02
    out[0, 0], out[1, 0], out[2, 0] = c00 / det, c01 / det, c02 / det
    out[0, 1] = (a02 * a21 - a01 * a22) / det
    out[0, 2] = (a01 * a12 - a02 * a11) / det
    out[1, 1] = (a00 * a22 - a02 * a20) / det
    out[1, 2] = (a02 * a10 - a00 * a12) / det
    out[2, 1] = (a01 * a20 - a00 * a21) / det
    out[2, 2] = (a00 * a11 - a01 * a10) / det
    return det


@numba.njit(inline="always", cache=True, nogil=True)
def predict_offset(d0: float, d1: float, d2: float, h: np.ndarray, jac: np.ndarray) -> None:
    """(range, azimuth, polar) of one offset d = VT - antenna into ``h`` (3,) and dh / dd into
    ``jac`` (3, 3) (:func:`~..gaussian.predict_measurement` for one offset; shared by the
    compiled association and wake-up)."""
    rho_h2 = max(d0 * d0 + d1 * d1, 1e-12)
    rho_h = math.sqrt(rho_h2)
    rho2 = rho_h2 + d2 * d2
    rho = math.sqrt(rho2)
    h[0], h[1], h[2] = rho, math.atan2(d1, d0), math.atan2(rho_h, d2)
    jac[0, 0], jac[0, 1], jac[0, 2] = d0 / rho, d1 / rho, d2 / rho
    jac[1, 0], jac[1, 1], jac[1, 2] = -d1 / rho_h2, d0 / rho_h2, 0.0
    jac[2, 0] = d2 * d0 / (rho_h * rho2)
    jac[2, 1] = d2 * d1 / (rho_h * rho2)
    jac[2, 2] = -rho_h / rho2


@numba.njit(cache=True, nogil=True)
def measure_offset(d0: float, d1: float, d2: float, h: np.ndarray, jac: np.ndarray,
             hv: np.ndarray) -> None:
    """:func:`predict_offset` of one offset d = VT - antenna into ``h`` (3,) and ``jac``
    (3, 3), and ``vehicle_jacobian`` (dh / d(x, y, b)) into ``hv`` (3, 3) (shared by the
    compiled wake-up)."""
    predict_offset(d0, d1, d2, h, jac)
    for i in range(3):
        hv[i, 0], hv[i, 1], hv[i, 2] = -jac[i, 0], -jac[i, 1], 0.0
    hv[0, 2] = 1.0


@numba.njit(cache=True, nogil=True)
def _add_sandwich(a: np.ndarray, p: np.ndarray, out: np.ndarray, ap: np.ndarray) -> None:
    """out += a p a^T for (3, 3) matrices (the products as ``(a @ p) @ a.T``; ``ap`` (3, 3)
    scratch)."""
    for i in range(3):
        for j in range(3):
            ap[i, j] = a[i, 0] * p[0, j] + a[i, 1] * p[1, j] + a[i, 2] * p[2, j]
    for i in range(3):
        for j in range(3):
            out[i, j] += ap[i, 0] * a[j, 0] + ap[i, 1] * a[j, 1] + ap[i, 2] * a[j, 2]


#: layout of the float parameters of :func:`associate_vehicles`
PARAMS = ("antenna_height_m", "p_d", "log_lambda", "sigma_toa_m", "tol")


@numba.njit(cache=True, nogil=True)
def associate_vehicles(vehicles, starts, order, z, station, mean, cov, stations, vt_mean, vt_cov,
                       vt_station, p_vis, cand, R, params, max_iter, target_out, zscore_out):
    """BP association of the measurements of ``vehicles`` (eqs. (6)-(15)).

    With B base stations the targets are the B stations' LoS, then the C CVTs; a vehicle's
    targets are those of the stations it hears (in this order), and a measurement of station s
    may take only s's LoS or a CVT of s. f(z | n) = N(z; h(mu_m, mu_n), R + H_m P_m H_m^T +
    J_n P_n J_n^T) (eqs. (6), (11)), beta = p_d p_R f / lambda (eq. (12)), beta0 = 1 - p_d p_R
    (eq. (10)).

    Parameters
    ----------
    vehicles : (U,) int, groups of :func:`group_vehicles` to associate; starts, order : its
        groups
    z : (P, 3) float, [toa_m, azimuth_world_rad, polar_rad]; station : (P,) int
    mean : (U, 3) [x, y, b] [m], cov : (U, 3, 3), the Gaussian of each vehicle
    stations : (B, 3) [m]; vt_mean : (C, 3) [m], vt_cov : (C, 3, 3), vt_station : (C,) int,
        the VT view of the CVTs and their stations
    p_vis : (U, 1 + C) float, p_R of the base stations (column 0) and the CVTs; cand :
        (U, 1 + C) bool, the targets each vehicle may observe
    R : (3, 3) measurement covariance; params : (5,) float, :data:`PARAMS` (antenna height
        [m], p_d, log of the intensity lambda of measurements of no legacy CVT, sigma_d [m],
        BP tolerance); max_iter : BP iteration cap

    Writes, for the vehicles' measurements, ``target_out`` (P,) int (-1: none, -2: the LoS of
    the row's station, else a CVT row) and ``zscore_out`` (P,) float, the standardised margin
    (toa - b - |bs - r| + 3 sigma_d) / sqrt(S_dd) of the row's station's LoS (``ndtr`` of
    it: the probability that the path is physically possible).
    """
    antenna_height_m, p_d, log_lambda, sigma_toa_m, tol = (params[0], params[1], params[2],
                                                           params[3], params[4])
    nb = stations.shape[0]
    n_all = nb + vt_mean.shape[0]
    heard = np.zeros(nb, dtype=np.bool_)
    local = np.empty(n_all, dtype=np.int64)
    h = np.empty(3)
    jac = np.empty((3, 3))
    hv = np.empty((3, 3))
    s_cov = np.empty((3, 3))
    s_inv = np.empty((3, 3))
    ap = np.empty((3, 3))
    # the greedy decision's round cap of the batched form: 1 + the most targets of a vehicle
    width = 0
    for u in range(vehicles.shape[0]):
        v = vehicles[u]
        heard[:] = False
        for i in range(starts[v], starts[v + 1]):
            heard[station[order[i]]] = True
        n = 0
        for j in range(n_all):
            n += heard[j if j < nb else vt_station[j - nb]]
        width = max(width, n)
    for u in range(vehicles.shape[0]):
        v = vehicles[u]
        a, k = starts[v], starts[v + 1] - starts[v]
        heard[:] = False
        for i in range(a, a + k):
            heard[station[order[i]]] = True
        n = 0
        for j in range(n_all):
            if heard[j if j < nb else vt_station[j - nb]]:
                local[n] = j
                n += 1
        beta = np.zeros((n, k))
        beta0 = np.empty(n)
        ax, ay, bias = mean[u, 0], mean[u, 1], mean[u, 2]
        for t in range(n):
            j = local[t]
            col = 0 if j < nb else j - nb + 1  # one p_R column serves every station's LoS
            p_obs = p_d * p_vis[u, col] if cand[u, col] else 0.0
            beta0[t] = max(1.0 - p_obs, 1e-6)  # eq. (10)
            log_p = math.log(max(p_obs, 1e-300))
            s_cov[:, :] = R
            if j < nb:  # a base station: a known anchor
                tst = j
                measure_offset(stations[j, 0] - ax, stations[j, 1] - ay,
                         stations[j, 2] - antenna_height_m, h, jac, hv)
                _add_sandwich(hv, cov[u], s_cov, ap)
            else:
                c = j - nb
                tst = vt_station[c]
                measure_offset(vt_mean[c, 0] - ax, vt_mean[c, 1] - ay,
                         vt_mean[c, 2] - antenna_height_m, h, jac, hv)
                _add_sandwich(hv, cov[u], s_cov, ap)
                _add_sandwich(jac, vt_cov[c], s_cov, ap)
            det = _inv3(s_cov, s_inv)
            log_det = math.log(det)
            for i in range(k):
                m = order[a + i]
                if tst != station[m]:
                    continue  # a row takes only its own station's LoS or CVTs
                r0 = z[m, 0] - (h[0] + bias)
                r1 = wrap_angle(z[m, 1] - h[1])
                r2 = z[m, 2] - h[2]
                if j < nb:  # any path is at least as long as its station's LoS
                    zscore_out[m] = (r0 + 3.0 * sigma_toa_m) / math.sqrt(s_cov[0, 0])
                if not cand[u, col]:
                    continue
                q = (s_inv[0, 0] * r0 * r0 + s_inv[1, 1] * r1 * r1 + s_inv[2, 2] * r2 * r2
                     + 2.0 * (s_inv[0, 1] * r0 * r1 + s_inv[0, 2] * r0 * r2
                              + s_inv[1, 2] * r1 * r2))
                log_f = -0.5 * (q + log_det + 3 * _LOG_2PI)
                beta[t, i] = math.exp(min(log_p + log_f - log_lambda, 700.0))  # eq. (12)
        prob = np.empty((k, n + 1))
        bp_problem(beta, beta0, max_iter, tol, prob)  # eq. (14)
        best = np.empty(k, dtype=np.int64)
        most_probable_problem(prob, width + 1, best)  # eq. (15)
        for i in range(k):
            m = order[a + i]
            if best[i] == 0:
                target_out[m] = _UNASSOCIATED
            else:
                j = local[best[i] - 1]
                target_out[m] = _BASE_STATION if j < nb else j - nb


@numba.njit(cache=True, nogil=True)
def condition_uncertain(starts, order, z, station, target, mean, cov, stations, R,
                        antenna_height_m, std_threshold_m, iterations):
    """The uncertain vehicles with a LoS association, conditioned on their LoS rows
    (Gauss-Newton with known anchors, moments only; as :func:`~.kernels.gauss_newton` with
    the stations as the other party).

    Parameters
    ----------
    starts, order : the groups of :func:`group_vehicles`
    z : (P, 3); station : (P,) int; target : (P,) int, the first pass's targets (-2: LoS)
    mean : (V, 3), cov : (V, 3, 3), the groups' prior moments (x, y, b)
    stations : (B, 3) [m]; R : (3, 3); antenna_height_m [m]
    std_threshold_m : [m], a vehicle is uncertain when sqrt(P_xx + P_yy) exceeds it
    iterations : Gauss-Newton steps

    Returns
    -------
    vehicles : (U,) int, the uncertain groups; post_mean : (U, 3), post_cov : (U, 3, 3)
    (+1e-6 I), antenna : (U, 3) [m] at the conditioned position
    """
    nv = starts.shape[0] - 1
    pick = np.zeros(nv, dtype=np.bool_)
    for v in range(nv):
        if math.sqrt(cov[v, 0, 0] + cov[v, 1, 1]) > std_threshold_m:
            for i in range(starts[v], starts[v + 1]):
                if target[order[i]] == _BASE_STATION:
                    pick[v] = True
    vehicles = np.flatnonzero(pick)
    nu = vehicles.shape[0]
    post_mean = np.empty((nu, 3))
    post_cov = np.empty((nu, 3, 3))
    antenna = np.empty((nu, 3))
    r_inv = np.empty((3, 3))
    _inv3(R, r_inv)
    prior = np.empty((3, 3))
    prior_inv = np.empty((3, 3))
    info = np.empty((3, 3))
    hts = np.empty((3, 3))
    grad = np.empty(3)
    resid = np.empty(3)
    x = np.empty(3)
    h = np.empty(3)
    jac = np.empty((3, 3))
    hv = np.empty((3, 3))
    pc = np.empty((3, 3))
    for u in range(nu):
        v = vehicles[u]
        prior[:, :] = cov[v]
        for i in range(3):
            prior[i, i] += 1e-9
        _inv3(prior, prior_inv)
        x[:] = mean[v]
        pc[:, :] = cov[v]
        for _ in range(iterations):
            info[:, :] = 0.0
            grad[:] = 0.0
            for i in range(starts[v], starts[v + 1]):
                m = order[i]
                if target[m] != _BASE_STATION:
                    continue
                s = station[m]
                measure_offset(stations[s, 0] - x[0], stations[s, 1] - x[1],
                         stations[s, 2] - antenna_height_m, h, jac, hv)
                d0, d1, d2 = x[0] - mean[v, 0], x[1] - mean[v, 1], x[2] - mean[v, 2]
                resid[0] = z[m, 0] - (h[0] + x[2])
                resid[1] = wrap_angle(z[m, 1] - h[1])
                resid[2] = z[m, 2] - h[2]
                for r in range(3):
                    resid[r] += hv[r, 0] * d0 + hv[r, 1] * d1 + hv[r, 2] * d2
                for r in range(3):  # H^T R^-1
                    for c in range(3):
                        hts[r, c] = (hv[0, r] * r_inv[0, c] + hv[1, r] * r_inv[1, c]
                                     + hv[2, r] * r_inv[2, c])
                for r in range(3):  # information adds
                    for c in range(3):
                        info[r, c] += (hts[r, 0] * hv[0, c] + hts[r, 1] * hv[1, c]
                                       + hts[r, 2] * hv[2, c])
                    grad[r] += hts[r, 0] * resid[0] + hts[r, 1] * resid[1] + hts[r, 2] * resid[2]
            for r in range(3):
                for c in range(3):
                    info[r, c] = prior_inv[r, c] + info[r, c]
            _inv3(info, hts)
            for r in range(3):
                for c in range(3):
                    pc[r, c] = 0.5 * (hts[r, c] + hts[c, r])
            for r in range(3):
                x[r] = mean[v, r] + (pc[r, 0] * grad[0] + pc[r, 1] * grad[1] + pc[r, 2] * grad[2])
        post_mean[u] = x
        post_cov[u] = pc
        for i in range(3):
            post_cov[u, i, i] += 1e-6
        antenna[u, 0], antenna[u, 1], antenna[u, 2] = x[0], x[1], antenna_height_m
    return vehicles, post_mean, post_cov, antenna
