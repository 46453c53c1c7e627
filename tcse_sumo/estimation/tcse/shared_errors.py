"""The wake-up's solution with the errors its paths share (``[wakeup] errors = "shared"``).

The window decoding (:mod:`.wakeup`) fits (x, y, b) now to every associated path of the window
with independent errors: each path's innovation covariance R + J C J^T (eq. 8 with the point's
covariance C). Two errors are not independent between paths, and counting them as if they were
makes the solution's covariance over-confident in their direction and under-confident across:

- the world azimuth of every path of one step is the measured azimuth plus the odometry heading
  of that step (eq. 8: sigma_azimuth^2 = sigma_theta^2 + sigma_heading^2); the heading error
  is one per step, common to all its paths (to every base station);
- a mapped point (CVT) is wrong by one offset for all the paths of the window that decode to
  it (a CVT seen over 20 steps is not 20 independent estimates of its position).

:func:`shared_error_fit` estimates them with the vehicle as nuisance parameters: one heading
error per step (prior N(0, sigma_heading^2)), one offset per CVT (prior N(0, C)), the paths'
own noise R0 = diag(sigma_toa^2, sigma_theta^2, sigma_polar^2). The marginal covariance of
(x, y, b) is the honest one: the ToA / bearing differences between the paths of one step are
free of the heading error, and the odometry motion still tells a CVT's offset from the
vehicle's (the parallax of the window).
"""

from __future__ import annotations

import numpy as np

from ..gaussian import predict_measurement, vehicle_jacobian, wrap_residual

__all__ = ["shared_error_fit"]

#: prior std of the vehicle state in the fit (vague) [m]
VAGUE_STD_M = 100.0
#: floor of a CVT covariance's eigenvalues in the fit [m^2] (a point reported exact is not)
MIN_POINT_VAR_M2 = 1e-6


def shared_error_fit(geo, est: np.ndarray, z: np.ndarray, pts: np.ndarray, cov: np.ndarray,
                     sid: np.ndarray, pid: np.ndarray, iterations: int = 3,
                     points: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """Gauss-Newton on eq. (8) of (x, y, b) now with per-step heading errors and per-CVT
    offsets as nuisance parameters.

    Parameters
    ----------
    geo : RadioGeometry (antenna height, the noise stds)
    est : (3,) float, the start (x m, y m, b m) now
    z : (K, 3) float, the paths [ToA m, world azimuth rad, polar rad]
    pts : (K, 3) float [m], the point of each path, shifted to now by the odometry
    cov : (K, 3, 3) float [m^2], the points' covariances (those of base stations unused)
    sid : (K,) int, the step (snapshot) of each path
    pid : (K,) int, the mapped point of each path (-1: a base station, known exactly)
    iterations : Gauss-Newton iterations
    points : share the CVT offsets too (False: the heading errors alone; each path then has
        its point's covariance in its own innovation covariance, as in the independent fit)

    Returns
    -------
    mean : (3,) float, (x, y, b) now
    post : (3, 3) float [m^2], its marginal covariance (the nuisance parameters integrated out)
    """
    noise = geo.noise
    sig_theta = noise.sigma_polar_rad  # sigma_azimuth^2 = sigma_theta^2 + sigma_heading^2
    var_heading = max(noise.sigma_azimuth_rad**2 - sig_theta**2, 0.0)
    w = 1.0 / np.array([noise.sigma_toa_m, sig_theta, noise.sigma_polar_rad]) ** 2  # R0^-1
    steps, s_col = np.unique(sid, return_inverse=True)
    if not points:
        pid = np.full(len(z), -1)
    cvts, c_col = np.unique(pid[pid >= 0], return_inverse=True)
    k, n_s, n_c = len(z), len(steps), len(cvts)
    n = 3 + n_s + 3 * n_c
    prior = np.zeros((n, n))  # the prior information
    prior[:3, :3] = np.eye(3) / VAGUE_STD_M**2
    idx_s = 3 + np.arange(n_s)
    if var_heading > 0:
        prior[idx_s, idx_s] = 1.0 / var_heading
    else:  # no heading noise: the heading errors are zero
        prior[idx_s, idx_s] = 1e12
    on_cvt = np.flatnonzero(pid >= 0)
    first = np.zeros(n_c, dtype=np.int64)
    first[c_col[::-1]] = on_cvt[::-1]  # a path of each CVT (they share the covariance)
    for j in range(n_c):
        c = cov[first[j]]
        val, vec = np.linalg.eigh(0.5 * (c + c.T))
        b = 3 + n_s + 3 * j
        prior[b:b + 3, b:b + 3] = (vec / np.maximum(val, MIN_POINT_VAR_M2)) @ vec.T
    theta = np.zeros(n)
    theta[:3] = est
    x0 = np.asarray(est, dtype=float).copy()
    rows = np.arange(k)
    cvt_cols = 3 + n_s + 3 * c_col[:, None] + np.arange(3)  # (Kc, 3)
    post = np.linalg.inv(prior)
    for _ in range(iterations):
        offset = np.zeros((k, 3))
        offset[on_cvt] = theta[cvt_cols]
        ant = np.array([theta[0], theta[1], geo.antenna_height_m])
        h, jac = predict_measurement(pts + offset - ant)
        h[:, 0] += theta[2]
        h[:, 1] += theta[3 + s_col]
        r = wrap_residual(z - h)  # (K, 3)
        J = np.zeros((k, 3, n))
        J[:, :, :3] = vehicle_jacobian(jac)
        J[rows, 1, 3 + s_col] = 1.0
        J[on_cvt[:, None, None], np.arange(3)[None, :, None], cvt_cols[:, None, :]] = jac[on_cvt]
        if points:
            s_inv = np.broadcast_to(np.diag(w), (k, 3, 3))
        else:  # R0 + J C J^T per path (the heading error is a parameter)
            s_inv = np.linalg.inv(np.diag(1.0 / w) + jac @ cov @ np.swapaxes(jac, -1, -2))
        jw = np.einsum("kia,kij->akj", J, s_inv).reshape(n, 3 * k)  # J^T S^-1
        J = J.reshape(3 * k, n)
        info = prior + jw @ J
        dev = theta.copy()
        dev[:3] -= x0
        grad = jw @ r.reshape(-1) - prior @ dev
        try:
            post = np.linalg.inv(info)
        except np.linalg.LinAlgError:
            return np.full(3, np.nan), np.full((3, 3), np.nan)
        theta = theta + post @ grad
    post3 = post[:3, :3]
    return theta[:3].copy(), 0.5 * (post3 + post3.T)
