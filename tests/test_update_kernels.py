"""The compiled filter kernels against their numpy versions, the oracles: the team update
(filter/update_kernels.py), the particles' moments and normalisation (particles.py) and the
odometry prediction (filter/predictor.py).

The numpy version is :func:`~tcse_sumo.estimation.filter.kernels.proposal_update` on padded
groups with the Gaussian-marginal likelihood (``particle_loglik=None``), i.e. the team update
as it was before the kernel; the kernel must give the same particles and log-weights to
~1e-12 (it rounds differently: loops instead of BLAS, pairwise sums and SVML functions).
"""

from __future__ import annotations

import numba
import numpy as np
import pytest

from tcse_sumo.contract import NoiseConfig, RunInfo
from tcse_sumo.estimation.filter.associator import BASE_STATION, Association, cvt_moments
from tcse_sumo.estimation.filter.config import UpdateConfig
from tcse_sumo.estimation.filter.kernels import RadioGeometry, pad_groups, proposal_update
from tcse_sumo.estimation.filter.predictor import Prediction, predict_odometry
from tcse_sumo.estimation.filter.state import CvtMap, VehicleBank
from tcse_sumo.estimation.filter.update_kernels import (
    atan2_fast, gaussian_proposal_update, group_rows,
)
from tcse_sumo.estimation.filter.updater import TeamUpdater
from tcse_sumo.estimation.gaussian import predict_measurement
from tcse_sumo.estimation.particles import (
    _mean_cov_numpy, exp_nonpositive, mean_cov_rows, normalize_log_weights, normalize_rows,
    weighted_mean, weighted_mean_cov,
)

H = 1.5
BS = np.array([0.0, 0.0, 10.0])
GEO = RadioGeometry(RunInfo(base_station=tuple(BS), slot_s=0.1, antenna_height_m=H))


@numba.njit
def _atan2_many(y, x):
    out = np.empty(y.shape)
    for i in range(y.size):
        out[i] = atan2_fast(y[i], x[i])
    return out


def test_atan2_fast_matches_numpy():
    rng = np.random.default_rng(0)
    y = rng.standard_normal(200_000) * np.exp(3 * rng.standard_normal(200_000))
    x = rng.standard_normal(200_000) * np.exp(3 * rng.standard_normal(200_000))
    edge = np.array([0.0, 1.0, -1.0, 1e-300, -1e-300, 1e300, 0.66, -0.66])
    y, x = np.concatenate([y, np.repeat(edge, 8)]), np.concatenate([x, np.tile(edge, 8)])
    ref = np.arctan2(y, x)
    got = _atan2_many(y, x)
    ok = ~((y == 0) & (x == 0))  # at the origin: 0 (numpy: +-0 or +-pi by the zeros' signs)
    np.testing.assert_allclose(got[ok], ref[ok], rtol=5e-16, atol=5e-16)
    assert np.all(got[~ok] == 0.0)


def test_group_rows_orders_as_pad_groups():
    rng = np.random.default_rng(1)
    for _ in range(20):
        keys = rng.integers(0, 12, size=rng.integers(1, 40))
        unique, order, starts = group_rows(keys)
        ref_keys, _, mask, inverse, slot = pad_groups(keys, [np.zeros((len(keys), 1))])
        np.testing.assert_array_equal(unique, ref_keys)
        for b in range(len(unique)):
            rows = order[starts[b]:starts[b + 1]]
            np.testing.assert_array_equal(rows, np.flatnonzero(keys == unique[b]))
            np.testing.assert_array_equal(inverse[rows], b)
            np.testing.assert_array_equal(slot[rows], np.arange(len(rows)))


def _pairs(rng, n_states, vehicle_side):
    """Random states with 1-9 measurements each from the truth plus noise."""
    keys = rng.permutation(np.repeat(np.arange(n_states), rng.integers(1, 10, n_states)))
    p = len(keys)
    truth = rng.uniform(-40, 40, (n_states, 3))
    truth[:, 2] = rng.uniform(-5, 12, n_states) if not vehicle_side else rng.uniform(-3, 3,
                                                                                  n_states)
    other = rng.uniform(-60, 60, (p, 3))
    other[:, 2] = rng.uniform(0, 12, p) if vehicle_side else rng.uniform(-3, 3, p)
    a = rng.standard_normal((p, 3, 3)) * rng.uniform(0.01, 1.0, (p, 1, 1))
    other_cov = a @ np.swapaxes(a, -1, -2)
    other_cov[rng.random(p) < 0.3] = 0.0  # base stations: known exactly
    if vehicle_side:
        ant = np.concatenate([truth[keys, :2], np.full((p, 1), H)], axis=1)
        z, _ = predict_measurement(other - ant, False)
        z[:, 0] += truth[keys, 2]
    else:
        ant = np.concatenate([other[:, :2], np.full((p, 1), H)], axis=1)
        z, _ = predict_measurement(truth[keys] - ant, False)
        z[:, 0] += other[:, 2]
    z += rng.standard_normal((p, 3)) * [0.3, 0.02, 0.02]
    mean = truth + rng.standard_normal((n_states, 3)) * 1.5
    c = rng.standard_normal((n_states, 3, 3)) * rng.uniform(0.2, 2.0, (n_states, 1, 1))
    cov = c @ np.swapaxes(c, -1, -2) + 0.05 * np.eye(3)
    return keys, z, other, other_cov, mean, cov


@pytest.mark.parametrize("vehicle_side", [True, False])
@pytest.mark.parametrize("iterations,weight", [(1, 1.0), (2, 1.0), (3, 0.5)])
def test_kernel_matches_the_numpy_proposal_update(vehicle_side, iterations, weight):
    rng = np.random.default_rng(10 + iterations)
    for _ in range(5):
        keys, z, other, other_cov, mean_all, cov_all = _pairs(rng, 7, vehicle_side)
        rows, (zp, om, oc), mask, _, _ = pad_groups(keys, [z, other, other_cov])
        lin = (GEO.vehicle_lin if vehicle_side else GEO.cvt_lin)(om, oc)
        n = 64
        x_ref, lw_ref = proposal_update(mean_all[rows], cov_all[rows], zp, mask, lin, n,
                                        np.random.default_rng(3), inflation=1.3,
                                        iterations=iterations, evidence_weight=weight)
        unique, order, starts = group_rows(keys)
        eps = np.random.default_rng(3).standard_normal((len(unique), n, 3))
        x, lw = np.full((len(mean_all), n, 3), np.nan), np.full((len(mean_all), n), np.nan)
        gaussian_proposal_update(x, lw, unique, mean_all, cov_all, np.zeros(len(unique)),
                                 starts, order, z, np.arange(len(z)), other, other_cov,
                                 vehicle_side, H, GEO.R, iterations, weight, 1.3, eps)
        x, lw = x[unique], lw[unique]
        np.testing.assert_allclose(x, x_ref, rtol=0, atol=1e-12 * max(1, np.abs(x_ref).max()))
        np.testing.assert_allclose(lw, lw_ref, rtol=1e-12, atol=1e-12 * np.abs(lw_ref).max())


def _reference_update(config, geo, rng, bank, cvts, prediction, assoc, vt_view):
    """The Gaussian-integration team update in numpy on padded groups (the code the kernel
    replaced; its oracle)."""
    row, z, target = assoc.row, assoc.z, assoc.target
    is_bs = assoc.to_base_station
    t_mean = geo.stations[assoc.station]
    t_cov = np.zeros((len(row), 3, 3))
    vt_mean, vt_cov = vt_view(cvts)
    t_mean[~is_bs] = vt_mean[target[~is_bs]]
    t_cov[~is_bs] = vt_cov[target[~is_bs]]
    rows, (zp, tm, tc), mask, _, _ = pad_groups(row, [z, t_mean, t_cov])
    x, lw = proposal_update(prediction.mean[rows], prediction.cov[rows], zp, mask,
                            geo.vehicle_lin(tm, tc), bank.n_particles, rng,
                            inflation=config.proposal_inflation,
                            iterations=config.gauss_newton_iterations)
    bank.x[rows], bank.logw[rows] = x, lw
    cv = assoc.to_cvt & bank.row_mask(row[is_bs])[row]
    v_mean, v_cov = prediction.mean[row], prediction.cov[row]
    keys, (zp, vm, vc), mask, _, _ = pad_groups(target[cv], [z[cv], v_mean[cv], v_cov[cv]])
    steps_since = np.maximum(prediction.step - cvts.last_seen[keys], 1)
    prior_cov = cvts.cov[keys] + (config.cvt_process_std_m**2 * steps_since)[:, None,
                                                                              None] * np.eye(3)
    x, lw = proposal_update(cvts.mean[keys], prior_cov, zp, mask, geo.cvt_lin(vm, vc),
                            cvts.n_particles, rng, inflation=config.proposal_inflation,
                            iterations=1, evidence_weight=config.cvt_evidence_weight)
    cvts.x[keys], cvts.logw[keys] = x, lw


def test_team_update_matches_the_numpy_reference():
    """A whole team update (vehicles with LoS and reflections, vehicles without LoS, CVTs seen
    by several vehicles) against the numpy reference, from the same generator state."""
    rng = np.random.default_rng(20)
    states = np.array([[20.0, -2.0, 1.5], [0.0, 2.0, -1.0], [-20.0, -1.0, 0.5],
                       [35.0, 1.0, 0.0]])
    vts = np.array([[0.0, 30.0, 10.0], [0.0, -24.0, 10.0], [60.0, 0.0, 10.0],
                    [-50.0, 5.0, 10.0]])
    bank = VehicleBank(100)
    bank.add([f"v{i}" for i in range(4)], states[:, None] + rng.standard_normal((4, 100, 3)))
    cvts = CvtMap(80)
    for v in vts:
        cvts.add(v + 0.5 * rng.standard_normal((80, 3)), 0, None, 10)
    rows, z, target = [], [], []
    for r, s in enumerate(states):
        for t in ([BASE_STATION] if r != 3 else []) + list(rng.permutation(4)[:3]):
            ant = np.array([s[0], s[1], H])
            zz, _ = predict_measurement((BS if t == BASE_STATION else vts[t]) - ant, False)
            zz[0] += s[2]
            rows.append(r), z.append(zz + rng.standard_normal(3) * [0.3, 0.01, 0.01])
            target.append(t)
    perm = rng.permutation(len(rows))  # interleaved vehicles, as the association gives them
    assoc = Association(np.array(rows)[perm], np.array(z)[perm], np.array(target)[perm],
                        np.ones(len(rows)))
    mean, cov = bank.moments()
    prediction = Prediction(3, np.arange(4), np.arange(4), mean, cov)
    config = UpdateConfig()
    out = []
    for fn in (_reference_update, None):
        b, c = VehicleBank(100), CvtMap(80)
        b.add(bank.ids, bank.x.copy())
        for v in cvts.x:
            c.add(v.copy(), 0, None, 10)
        g = np.random.default_rng(5)
        if fn is None:
            TeamUpdater(config, GEO, g).update(b, c, prediction, assoc, cvt_moments)
        else:
            fn(config, GEO, g, b, c, prediction, assoc, cvt_moments)
        out.append((b.x, b.logw, c.x, c.logw, g.random()))
    (bx0, bw0, cx0, cw0, u0), (bx1, bw1, cx1, cw1, u1) = out
    assert u0 == u1  # the same random numbers drawn
    np.testing.assert_allclose(bx1, bx0, rtol=0, atol=1e-11)
    np.testing.assert_allclose(bw1, bw0, rtol=0, atol=1e-10)
    np.testing.assert_allclose(cx1, cx0, rtol=0, atol=1e-11)
    np.testing.assert_allclose(cw1, cw0, rtol=0, atol=1e-10)
    assert not np.allclose(cx1, cvts.x)  # the CVTs were updated


# -- the compiled moments, normalisation and prediction against numpy ---------------------------


def test_weighted_mean_cov_matches_numpy():
    rng = np.random.default_rng(30)
    x = rng.standard_normal((4, 5, 120, 3)) * [3.0, 1.0, 0.2] + [100.0, -50.0, 3.0]
    logw = rng.standard_normal((4, 5, 120)) * 3.0
    logw[0, 0, :60] = -np.inf  # half the particles without weight
    mean, cov = weighted_mean_cov(x, logw)
    ref_mean, ref_cov = _mean_cov_numpy(x, logw)
    np.testing.assert_allclose(mean, ref_mean, rtol=1e-13, atol=1e-12)
    np.testing.assert_allclose(cov, ref_cov, rtol=1e-12, atol=1e-13)
    np.testing.assert_array_equal(weighted_mean(x, logw), mean)
    m2, c2 = weighted_mean_cov(x[..., :2], logw)  # D != 3: numpy
    np.testing.assert_allclose(c2, ref_cov[..., :2, :2], rtol=1e-12, atol=1e-13)


def test_mean_cov_rows_is_weighted_mean_cov_of_the_rows_bit_for_bit():
    """CvtMap.refresh's in-place kernel: the rows' moments (+ jitter I) as the copying form
    gives them, the other rows untouched (a row of -inf weights included)."""
    rng = np.random.default_rng(8)
    x = rng.normal(size=(15, 120, 3)) * 4.0
    logw = rng.normal(size=(15, 120)) * 3.0
    logw[4] = -np.inf
    rows = np.array([0, 4, 7, 14])
    mean, cov = rng.normal(size=(15, 3)), rng.normal(size=(15, 3, 3))
    want_mean, want_cov = mean.copy(), cov.copy()
    m, c = weighted_mean_cov(x[rows], logw[rows])
    want_mean[rows], want_cov[rows] = m, c + 1e-8 * np.eye(3)
    mean_cov_rows(x, logw, rows, mean, cov, 1e-8)
    np.testing.assert_array_equal(mean, want_mean)
    np.testing.assert_array_equal(cov, want_cov)


def test_normalize_rows_matches_numpy_and_gives_the_ess():
    rng = np.random.default_rng(31)
    logw = rng.standard_normal((6, 120)) * 4.0 - 30.0
    rows = np.array([4, 1, 2])
    ref = normalize_log_weights(logw[rows])
    out = logw.copy()
    ess = normalize_rows(out, rows)
    np.testing.assert_allclose(out[rows], ref, rtol=0, atol=1e-12)
    np.testing.assert_array_equal(np.delete(out, rows, axis=0), np.delete(logw, rows, axis=0))
    np.testing.assert_allclose(ess, 1.0 / np.sum(np.exp(2.0 * ref), axis=1), rtol=1e-12)


def test_predict_odometry_matches_the_numpy_formula():
    rng = np.random.default_rng(32)
    x = rng.standard_normal((5, 50, 3)) * 10
    speed, heading = rng.uniform(0, 15, 3), rng.uniform(-np.pi, np.pi, 3)
    rows = np.array([3, 0, 4])
    noise = NoiseConfig(sigma_speed_mps=0.3, sigma_heading_deg=2.0)
    out = x.copy()
    predict_odometry(out, speed, heading, 0.1, noise, np.random.default_rng(7), rows)
    g = np.random.default_rng(7)
    v = speed[:, None] + g.standard_normal((3, 50)) * noise.sigma_speed_mps
    h = heading[:, None] + g.standard_normal((3, 50)) * np.deg2rad(noise.sigma_heading_deg)
    ref = x.copy()
    ref[rows, :, 0] += 0.1 * v * np.cos(h)
    ref[rows, :, 1] += 0.1 * v * np.sin(h)
    np.testing.assert_allclose(out, ref, rtol=0, atol=1e-12)


@numba.njit
def _exp_in_place(x):
    exp_nonpositive(x)


def test_exp_nonpositive_matches_numpy():
    rng = np.random.default_rng(33)
    x = np.concatenate([-rng.random(100_000) * 708.0, -rng.random(1000) * 1e-3,
                        [0.0, -0.0, -1e-300, -707.99, -708.0]])
    y = x.copy()
    _exp_in_place(y)
    np.testing.assert_allclose(y, np.exp(x), rtol=5e-16, atol=0)
    y = np.array([-708.5, -745.0, -1e4, -np.inf])  # subnormal or zero: 0
    _exp_in_place(y)
    assert np.all(y == 0.0)
