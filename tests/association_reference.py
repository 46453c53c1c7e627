"""The array (numpy) forms of the association, kept as references for its compiled kernels.

:func:`bp_association` and :func:`most_probable_association` are the batched numpy forms of
:mod:`tcse_sumo.estimation.association`; :func:`reference_associate` is the array form of
:meth:`~tcse_sumo.estimation.filter.associator.BpAssociator.associate` (vehicles padded into
(V, K) blocks, every vehicle against every target at once, the second pass through
:func:`~tcse_sumo.estimation.filter.kernels.gauss_newton`), as it was before
``associator_kernels`` replaced it. ``tests/test_association_kernels.py`` compares them.
"""

from __future__ import annotations

import numpy as np
from scipy.special import ndtr

from tcse_sumo.estimation.filter.associator import BASE_STATION, UNASSOCIATED, Association
from tcse_sumo.estimation.filter.kernels import gauss_newton, pad_groups
from tcse_sumo.estimation.gaussian import (
    inv3, predict_measurement, quad_form_sym, vehicle_jacobian, wrap_residual,
)

_LOG_2PI = float(np.log(2.0 * np.pi))


def bp_association(beta, beta0, max_iter=200, tol=1e-9):
    n, p = beta.shape[-2:]
    lead = beta.shape[:-2]
    if p == 0:
        return np.zeros(lead + (0, n + 1)), 0
    if n == 0:
        return np.ones(lead + (p, 1)), 0
    beta_b = beta.reshape((-1, n, p))
    beta0_b = np.broadcast_to(beta0, lead + (n,)).reshape((-1, n))
    phi_out = np.zeros(beta_b.shape)
    active = np.arange(len(beta_b))
    b, b0 = beta_b, beta0_b[:, :, None]
    nu = np.ones(b.shape)
    it = 0
    for it in range(1, max_iter + 1):
        bn = b * nu
        phi = b / (b0 + bn.sum(axis=-1, keepdims=True) - bn)
        s = phi.sum(axis=-2, keepdims=True)
        nu_new = 1.0 / (1.0 + s - phi)
        delta = np.max(np.abs(nu_new - nu), axis=(-2, -1))
        nu = nu_new
        done = delta < tol
        if done.all() or it == max_iter:
            phi_out[active] = phi
            break
        if done.any():
            phi_out[active[done]] = phi[done]
            keep = ~done
            active, b, b0, nu = active[keep], b[keep], b0[keep], nu[keep]
    phi = phi_out.reshape(beta.shape)
    denom = 1.0 + phi.sum(axis=-2)
    prob = np.empty(lead + (p, n + 1))
    prob[..., 0] = 1.0 / denom
    prob[..., 1:] = np.swapaxes(phi, -1, -2) / denom[..., None]
    return prob, it


def most_probable_association(prob):
    prob = np.array(prob, dtype=float)
    p = prob.shape[-2]
    lead = prob.shape[:-2]
    flat = prob.reshape((-1,) + prob.shape[-2:])
    out = np.zeros(flat.shape[:2], dtype=np.int64)
    if p == 0 or prob.shape[-1] == 1:
        return out.reshape(lead + (p,))
    rows = np.arange(flat.shape[0])[:, None]
    best = np.argmax(flat, axis=-1)
    claimed = best > 0
    keys = (rows * flat.shape[-1] + best)[claimed]
    if keys.size == 0 or np.bincount(keys).max() <= 1:
        return best.reshape(lead + (p,))
    for _ in range(prob.shape[-1]):
        best = np.argmax(flat, axis=-1)
        conf = np.take_along_axis(flat, best[..., None], axis=-1)[..., 0]
        claim = np.where(best > 0, best, -1)
        winner = np.full(flat.shape[:1] + flat.shape[-1:], -1, dtype=np.int64)
        order = np.argsort(conf, axis=-1, kind="stable")
        b_idx = np.broadcast_to(rows, order.shape)
        c_sorted = np.take_along_axis(claim, order, axis=-1)
        ok = c_sorted >= 0
        winner[b_idx[ok], c_sorted[ok]] = order[ok]
        lost = (claim >= 0) & (winner[rows, np.maximum(claim, 0)] != np.arange(p)[None, :])
        if not lost.any():
            break
        flat[np.nonzero(lost)[0], np.nonzero(lost)[1], best[lost]] = -1.0
    out = np.argmax(flat, axis=-1)
    return out.reshape(lead + (p,))


def _target_stations(n_stations, cvts):
    return np.concatenate([np.arange(n_stations, dtype=np.int64), cvts.station])


def _heard_targets(nb, sp, mmask, cvts):
    heard = np.zeros((len(sp), nb), dtype=bool)
    v_idx, k_idx = np.nonzero(mmask)
    heard[v_idx, sp[v_idx, k_idx]] = True
    sel = np.concatenate([heard, heard[:, cvts.station]], axis=1)
    n_sel = sel.sum(axis=1)
    width = max(int(n_sel.max()), 1) if len(sel) else 1
    order = np.argsort(~sel, axis=1, kind="stable")[:, :width]
    valid = np.arange(width)[None, :] < n_sel[:, None]
    tsel = np.where(valid, order, 0)
    los_col = np.where(heard, np.cumsum(heard, axis=1) - 1, 0)
    return tsel, valid, los_col


def _associate(self, meas_row, z, bank, cvts, prediction, station):
    geo = self.geometry
    nb = geo.n_stations
    multi = nb > 1
    if multi:
        rows, (zp, sp), mmask, inverse, slot = pad_groups(
            meas_row, [z, np.asarray(station, dtype=float)])
        sp = sp.astype(np.int64)
    else:
        rows, (zp,), mmask, inverse, slot = pad_groups(meas_row, [z])
    mu, cov = prediction.mean[rows], prediction.cov[rows]
    vt_mean, vt_cov = self.vt_view(cvts)
    targets = np.concatenate([geo.stations, vt_mean])
    tcov = np.concatenate([np.zeros((nb, 3, 3)), vt_cov])
    ant = np.concatenate([mu[:, :2], np.full((len(rows), 1), geo.antenna_height_m)], axis=1)
    p_vis = self.visibility(rows, ant, bank, cvts)
    cand = self.candidates(rows, bank, cvts)
    if multi:
        p_vis, cand = (np.concatenate([np.repeat(a[:, :1], nb, axis=1), a[:, 1:]], axis=1)
                       for a in (p_vis, cand))
        tsel, tvalid, los_col = _heard_targets(nb, sp, mmask, cvts)
        tgt, tgt_cov = targets[tsel], tcov[tsel]
        p_vis = np.take_along_axis(p_vis, tsel, axis=1)
        cand = np.take_along_axis(cand, tsel, axis=1) & tvalid
    else:
        tgt, tgt_cov = targets[None], tcov[None]
    hz, jac = predict_measurement(tgt - ant[:, None])
    hz[..., 0] += mu[:, None, 2]
    hv = vehicle_jacobian(jac)
    s_cov = (geo.R + hv @ cov[:, None] @ np.swapaxes(hv, -1, -2)
             + jac @ tgt_cov @ np.swapaxes(jac, -1, -2))
    resid = wrap_residual(zp[:, None, :, :] - hz[:, :, None, :])
    s_inv, s_det = inv3(s_cov)
    log_f = -0.5 * (quad_form_sym(resid[..., 0], resid[..., 1], resid[..., 2],
                                  s_inv[:, :, None])
                    + np.log(s_det)[..., None] + 3 * _LOG_2PI)
    p_obs = np.where(cand, self.p_d * p_vis, 0.0)
    log_beta = np.log(np.maximum(p_obs, 1e-300))[..., None] + log_f - self.log_lambda
    beta = np.exp(np.minimum(log_beta, 700.0))
    allowed = cand[..., None] & mmask[:, None, :]
    if multi:
        tst = _target_stations(nb, cvts)[tsel]
        allowed &= tst[:, :, None] == sp[:, None, :]
    beta = beta * allowed
    beta0 = np.maximum(1.0 - p_obs, 1e-6)
    prob, _ = bp_association(beta, beta0)
    best = most_probable_association(prob)[inverse, slot]
    if multi:
        best = np.where(best >= 1, tsel[inverse, np.maximum(best - 1, 0)] + 1, 0)
    target = np.full(len(meas_row), UNASSOCIATED, dtype=np.int64)
    target[(best >= 1) & (best <= nb)] = BASE_STATION
    has_cvt = best >= nb + 1
    target[has_cvt] = best[has_cvt] - nb - 1
    if multi:
        col = np.take_along_axis(los_col, sp, axis=1)
        los_resid = np.take_along_axis(resid[..., 0], col[:, None, :], axis=1)[:, 0]
        los_var = np.take_along_axis(s_cov[..., 0, 0], col, axis=1)
        margin = los_resid + 3.0 * geo.noise.sigma_toa_m
        possible = ndtr(margin / np.sqrt(los_var))[inverse, slot]
    else:
        margin = resid[:, 0, :, 0] + 3.0 * geo.noise.sigma_toa_m
        possible = ndtr(margin / np.sqrt(s_cov[:, 0, 0, 0])[:, None])[inverse, slot]
    return target, possible


def reference_associate(self, row, z, bank, cvts, prediction, station=None):
    """The array form of ``BpAssociator.associate`` (``self`` a BpAssociator)."""
    if station is None:
        station = np.zeros(len(row), dtype=np.int64)
    target, possible = _associate(self, row, z, bank, cvts, prediction, station)
    assoc = Association(row, z, target, possible, station)
    geo = self.geometry
    m_row = assoc.row
    std = np.sqrt(np.trace(prediction.cov[:, :2, :2], axis1=1, axis2=2))
    unsure = (std[m_row] > self.config.reassociate_std_m) & assoc.to_base_station
    if not unsure.any():
        return assoc
    if geo.n_stations > 1:
        rows, (zp, sp), mask, _, _ = pad_groups(
            m_row[unsure], [z[unsure], assoc.station[unsure].astype(float)])
        los = geo.stations[sp.astype(np.int64)]
    else:
        rows, (zp,), mask, _, _ = pad_groups(m_row[unsure], [z[unsure]])
        los = np.broadcast_to(geo.bs, zp.shape).copy()
    lin = geo.vehicle_lin(los, np.zeros(zp.shape[:2] + (3, 3)))
    mean, cov, _, _ = gauss_newton(prediction.mean[rows], prediction.cov[rows], zp, mask, lin,
                                   iterations=self.los_iterations)
    conditioned = prediction.with_moments(rows, mean, cov + 1e-6 * np.eye(3))
    redo = bank.row_mask(rows)[m_row]
    t2, p2 = _associate(self, m_row[redo], z[redo], bank, cvts, conditioned, assoc.station[redo])
    target, possible = assoc.target.copy(), assoc.possible.copy()
    target[redo], possible[redo] = t2, p2
    return Association(m_row, z, target, possible, assoc.station)
