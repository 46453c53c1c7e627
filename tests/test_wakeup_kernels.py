"""The compiled kernels of the radio geometrization (``tcse/wakeup_kernels.py``) against their
numpy forms: the CWLS (``oracles.cwls_position_numpy``), the Gauss-Newton fit
(``filter.kernels.gauss_newton``) and the window's chi^2 gating (the numpy ``_chi2``)."""

from __future__ import annotations

import numpy as np
import pytest
from oracles import cwls_position_numpy

from tcse_sumo.contract import BaseStation, NoiseConfig, RunInfo
from tcse_sumo.errors import GeometryError
from tcse_sumo.estimation.filter.kernels import RadioGeometry, gauss_newton
from tcse_sumo.estimation.gaussian import inv3, predict_measurement, vehicle_jacobian, wrap_residual
from tcse_sumo.estimation.likelihood import NoiseModel
from tcse_sumo.estimation.tcse.geometrization import cwls_position, reflection_side
from tcse_sumo.estimation.tcse.wakeup_kernels import (
    chi2_matrix, follow_window, gn_fit, lsap, path_chi2,
)

HEIGHT = 1.5
NOISE = NoiseModel.from_noise(NoiseConfig())


def _measure(points, rx, bias, rng, scale=1.0):
    d = points - rx
    rho = np.linalg.norm(d, axis=1)
    z = np.c_[rho + bias, np.arctan2(d[:, 1], d[:, 0]), np.arccos(d[:, 2] / rho)]
    return z + scale * rng.standard_normal(z.shape) * [NOISE.sigma_toa_m, NOISE.sigma_azimuth_rad,
                                                        NOISE.sigma_polar_rad]


def _compare_cwls(seed: int) -> int:
    """Compare the compiled CWLS with its numpy form on one random case (with and without the
    known height); returns how many solutions were compared (both raising counts 0)."""
    compared = 0
    rng = np.random.default_rng(seed)
    p = int(rng.integers(3, 6))
    vts = np.c_[rng.uniform(-60, 60, (p, 2)), rng.uniform(-10, 12, p)]
    rx = np.r_[rng.uniform(-30, 30, 2), HEIGHT]
    z = _measure(vts, rx, rng.normal(0, 2), rng, scale=rng.choice([0.0, 1.0, 20.0]))
    order = np.argsort(z[:, 0], kind="stable")
    for height in (HEIGHT, None):
        try:
            ref = cwls_position_numpy(z[order], vts[order], NOISE, antenna_height_m=height)
        except GeometryError:
            with pytest.raises(GeometryError):
                cwls_position(z[order], vts[order], NOISE, antenna_height_m=height)
            continue
        got = cwls_position(z[order], vts[order], NOISE, antenna_height_m=height)
        np.testing.assert_allclose(got.position, ref.position, rtol=1e-7, atol=1e-7)
        assert got.bias_m == pytest.approx(ref.bias_m, rel=1e-7, abs=1e-7)
        assert got.residual_rms == pytest.approx(ref.residual_rms, rel=1e-6, abs=1e-9)
        assert got.iterations == ref.iterations
        compared += 1
    return compared


@pytest.mark.parametrize("seed", range(40))
def test_cwls_kernel_matches_the_numpy_form(seed):
    _compare_cwls(seed)


def test_cwls_comparisons_are_not_vacuous():
    # most of the random cases are solvable: the comparison above is not of errors alone
    assert sum(_compare_cwls(seed) for seed in range(40)) >= 40


def _geometry():
    return RadioGeometry(RunInfo((0.0, 0.0, 8.0), 0.1, HEIGHT))


@pytest.mark.parametrize("seed", range(10))
def test_gn_fit_matches_gauss_newton(seed):
    rng = np.random.default_rng(seed)
    geo = _geometry()
    n_h, k = 3, int(rng.integers(2, 8))
    pts = np.concatenate([rng.uniform(-60, 60, (n_h, k, 2)), rng.uniform(-10, 12, (n_h, k, 1))],
                         axis=2)
    a = rng.normal(0, 0.1, (n_h, k, 3, 3))
    cov = a @ np.swapaxes(a, -1, -2)
    rx = np.r_[rng.uniform(-30, 30, 2), HEIGHT]
    z = np.stack([_measure(pts[h], rx, 1.0, rng) for h in range(n_h)])
    mask = rng.random((n_h, k)) < 0.8
    mask[:, :2] = True
    start = np.c_[rx[:2] + rng.normal(0, 2, (n_h, 2)), rng.normal(1, 2, n_h)]
    for it in (1, 3, 5):
        ref_m, ref_p, _, _ = gauss_newton(start, np.eye(3)[None].repeat(n_h, 0) * 1e4, z, mask,
                                          geo.vehicle_lin(pts, cov), it)
        got_m, got_p = gn_fit(start, z, pts, cov, mask, geo.R, HEIGHT, 1e4, it)
        np.testing.assert_allclose(got_m, ref_m, rtol=1e-9, atol=1e-9)
        np.testing.assert_allclose(got_p, ref_p, rtol=1e-7, atol=1e-12)
    chi2, res = path_chi2(start[0], z[0], pts[0], cov[0], geo.R, HEIGHT)
    h, _, S = geo.vehicle_lin(pts[:1], cov[:1])(start[:1, None])
    r = wrap_residual(z[0] - h[0, 0])
    np.testing.assert_allclose(res, r, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(chi2, np.einsum("ki,kij,kj->k", r, inv3(S[0, 0])[0], r),
                               rtol=1e-9)


def _chi2_numpy(geo, points, pcov, pstation, z, station, offset, est, P, tol, impossible):
    """The numpy form of the window's gating (``RadioPositioner._chi2`` before compiling)."""
    pts = points[None] + np.concatenate([offset, np.zeros((len(z), 1))], axis=1)[:, None]
    ant = np.array([est[0], est[1], geo.antenna_height_m])
    hz, jac = predict_measurement(pts - ant)
    hz[..., 0] += est[2]
    hv = vehicle_jacobian(jac)
    S = geo.R + jac @ pcov[None] @ np.swapaxes(jac, -1, -2) + hv @ P @ np.swapaxes(hv, -1, -2)
    s_inv, _ = inv3(S)
    r = wrap_residual(z[:, None, :] - hz)
    chi2 = np.einsum("kli,klij,klj->kl", r, s_inv, r)
    stn = geo.stations[pstation]
    ok = (station[:, None] == pstation[None]) & reflection_side(
        pts, stn[None] + (pts - points[None]), ant, tol)
    return np.where(ok, chi2, impossible)


@pytest.mark.parametrize("seed", range(10))
def test_chi2_matrix_matches_the_numpy_form(seed):
    rng = np.random.default_rng(seed)
    geo = RadioGeometry(RunInfo(None, 0.1, HEIGHT, base_stations=(
        BaseStation("a", (0.0, 0.0, 8.0)), BaseStation("b", (50.0, 20.0, 9.0)))))
    n_l, k = int(rng.integers(2, 9)), int(rng.integers(1, 12))
    pstation = rng.integers(0, 2, n_l)
    points = np.c_[rng.uniform(-60, 60, (n_l, 2)), rng.uniform(-10, 12, n_l)]
    points[:2] = geo.stations[:2]
    pstation[:2] = [0, 1]
    a = rng.normal(0, 0.1, (n_l, 3, 3))
    pcov = a @ np.swapaxes(a, -1, -2)
    pcov[:2] = 0.0
    z = np.c_[rng.uniform(20, 80, k), rng.uniform(-np.pi, np.pi, k), rng.uniform(0.5, 2.5, k)]
    station = rng.integers(0, 2, k)
    offset = rng.normal(0, 5, (k, 2))
    est = np.r_[rng.uniform(-30, 30, 2), rng.normal(0, 2)]
    b = rng.normal(0, 0.5, (3, 3))
    P = b @ b.T
    ref = _chi2_numpy(geo, points, pcov, pstation, z, station, offset, est, P, 1.0, 1e12)
    got = chi2_matrix(est, P, z, station, offset, points, pcov, pstation, geo.stations, geo.R,
                      HEIGHT, 1.0, 1e12)
    np.testing.assert_array_equal(got >= 1e12, ref >= 1e12)
    np.testing.assert_allclose(got, ref, rtol=1e-9)


@pytest.mark.parametrize("seed", range(60))
def test_lsap_matches_scipy(seed):
    """The same assignment as scipy's, ties and impossible pairs included."""
    from scipy.optimize import linear_sum_assignment

    rng = np.random.default_rng(seed)
    r, c = int(rng.integers(1, 7)), int(rng.integers(1, 7))
    cost = (rng.integers(0, 4, (r, c)).astype(float) if seed % 3 == 0
            else rng.exponential(5.0, (r, c)))
    cost[rng.random((r, c)) < 0.3] = 1e12
    rows, cols = linear_sum_assignment(cost)
    ref = np.full(r, -1)
    ref[rows] = cols
    np.testing.assert_array_equal(lsap(cost), ref)


def _assign_numpy(chi2, sid, gate):
    """The numpy form of :func:`assign_window` (``RadioPositioner._assign`` before compiling)."""
    from scipy.optimize import linear_sum_assignment

    idx = np.argmin(chi2, axis=1)
    for i in np.unique(sid):
        rows = np.flatnonzero(sid == i)
        if len(rows) > 1 and len(np.unique(idx[rows])) < len(rows):
            r, c = linear_sum_assignment(chi2[rows])
            idx[rows] = -1
            idx[rows[r]] = c
    best = chi2[np.arange(len(idx)), np.maximum(idx, 0)]
    return np.where((idx >= 0) & (best < gate), idx, -1)


def _follow_numpy(geo, points, pcov, pstation, z, station, offset, sid, rows, assignment, start,
                  rounds=2, gate=16.3, tol=1.0, impossible=1e12):
    """The numpy form of :func:`follow_window` (``RadioPositioner.score_window`` before
    compiling): gauss_newton fits, :func:`_chi2_numpy`, :func:`_assign_numpy`."""
    pts_all = points[None] + np.concatenate([offset, np.zeros((len(z), 1))], axis=1)[:, None]

    def fit(est, zz, pts, cov, iterations):
        lin = geo.vehicle_lin(pts[None], cov[None])
        mean, post, _, _ = gauss_newton(est[None], np.eye(3)[None] * 1e4, zz[None],
                                        np.ones((1, len(zz)), dtype=bool), lin, iterations)
        return mean[0], post[0]

    est, P = fit(start, z[rows], pts_all[rows, assignment], pcov[assignment], 5)
    idx = np.full(len(z), -1)
    idx[rows] = assignment
    for _ in range(rounds):
        chi2 = _chi2_numpy(geo, points, pcov, pstation, z, station, offset, est, P, tol,
                           impossible)
        if np.any(chi2[rows, assignment] >= impossible):
            return False, est, P, idx
        chi2[rows] = impossible
        chi2[rows, assignment] = 0.0
        idx = _assign_numpy(chi2, sid, gate)
        use = np.flatnonzero(idx >= 0)
        est, P = fit(est, z[use], pts_all[use, idx[use]], pcov[idx[use]], 3)
    return True, est, P, idx


def _compare_follow(seed: int) -> bool:
    """A vehicle driving past a station and its images, paths of several steps (some
    unmapped, some clutter), a reference snapshot's decoded paths: the same association, and
    the same solution to rounding. Returns whether the hypothesis was followed (the solutions
    compared)."""
    rng = np.random.default_rng(seed)
    geo = _geometry()
    n_l = int(rng.integers(3, 8))
    points = np.c_[rng.uniform(-60, 60, (n_l, 2)), rng.uniform(-8, 10, n_l)]
    points[0] = geo.stations[0]
    pstation = np.zeros(n_l, dtype=np.int64)
    pcov = np.tile(np.eye(3) * 0.05, (n_l, 1, 1))
    pcov[0] = 0.0
    steps = int(rng.integers(2, 12))
    move = np.array([1.0, 0.2])
    rx0 = np.r_[rng.uniform(-20, 20, 2), HEIGHT]
    zs, sids, offs = [], [], []
    for k in range(steps):
        seen = rng.choice(n_l, size=int(rng.integers(1, min(n_l, 4) + 1)), replace=False)
        z = _measure(points[seen], rx0 + np.r_[move * k, 0.0], 0.7, rng)
        if rng.random() < 0.2:  # a path of no mapped point
            z = np.r_[z, [[rng.uniform(20, 80), rng.uniform(-3, 3), rng.uniform(0.5, 2.5)]]]
        zs.append(z)
        sids.append(np.full(len(z), k))
        offs.append(np.tile(move * (steps - 1 - k), (len(z), 1)))
    z, sid, offset = np.concatenate(zs), np.concatenate(sids), np.concatenate(offs)
    station = np.zeros(len(z), dtype=np.int64)
    ref = int(rng.integers(0, steps))
    rows = np.flatnonzero(sid == ref)[:1]
    assignment = np.array([0])
    start = np.r_[rx0[:2] + move * (steps - 1) + rng.normal(0, 0.5, 2), 0.7]
    ref_out = _follow_numpy(geo, points, pcov, pstation, z, station, offset, sid, rows,
                            assignment, start)
    got = follow_window(start, z, station, offset, sid, rows, assignment, points, pcov,
                        pstation, geo.stations, geo.R, HEIGHT, 1.0, 1e12, 16.3, 2)
    assert got[0] == ref_out[0]
    if got[0]:
        np.testing.assert_array_equal(got[3], ref_out[3])
        # to rounding, amplified by the conditioning (a vague solution moves more)
        scale = np.sqrt(np.max(np.diag(ref_out[2])))
        np.testing.assert_allclose(got[1], ref_out[1], rtol=0, atol=1e-8 * (1 + scale**2))
        np.testing.assert_allclose(got[2], ref_out[2], rtol=1e-6, atol=1e-12)
    return bool(got[0])


@pytest.mark.parametrize("seed", range(20))
def test_follow_window_matches_the_numpy_form(seed):
    _compare_follow(seed)


def test_follow_window_comparisons_are_not_vacuous():
    # most random windows keep their hypothesis: the solutions above are compared
    assert sum(_compare_follow(seed) for seed in range(20)) >= 10
