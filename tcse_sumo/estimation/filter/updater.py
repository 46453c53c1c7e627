"""The team update (Sec. III-D, eqs. 27-28): vehicles and the CVTs they observed, jointly.

Both parties use the other's *predicted* distribution: each vehicle particle integrates the
likelihood over the associated CVT (eq. 28) and each CVT particle over the observing vehicle
(eq. 27), either over the other's Gaussian marginal (``integration = "gaussian"``) or over a
random batch of its particles (``"batch"``, the paper's stochastic batches). CVTs learn only
from vehicles anchored by their LoS at this step. A GNSS fix after entry is a likelihood on the
position (:func:`gnss_update`).

The Gaussian integration runs as one compiled pass per side
(:func:`~.update_kernels.gaussian_proposal_update`); the batch integration in numpy on padded
groups (:func:`~.kernels.proposal_update`).
"""

from __future__ import annotations

import numpy as np

from .associator import Association, VtView
from .config import UpdateConfig
from .kernels import RadioGeometry, batch_loglik, pad_groups, proposal_update
from .predictor import Prediction
from .update_kernels import gaussian_proposal_update, group_rows
from .state import CvtMap, VehicleBank

__all__ = ["gnss_update", "TeamUpdater"]


def gnss_update(bank: VehicleBank, rows: np.ndarray, gnss_xy: np.ndarray, sigma_m: float) -> None:
    """log w += log N(fix; (x, y), sigma^2 I) for the particles of bank ``rows`` (K,) int
    (distinct) with fixes ``gnss_xy`` (K, 2) [m]."""
    if len(rows) == 0:
        return
    d2 = np.sum((bank.x[rows, :, :2] - gnss_xy[:, None, :]) ** 2, axis=2)
    bank.logw[rows] += -0.5 * d2 / sigma_m**2


class TeamUpdater:
    """Updates vehicles (eq. 28) and CVTs (eq. 27) from one step's associations."""

    def __init__(self, config: UpdateConfig, geometry: RadioGeometry, rng: np.random.Generator
                 ) -> None:
        self.config, self.geometry, self.rng = config, geometry, rng

    def _loglik(self, z, other, other_logw, vehicle_side: bool):
        return batch_loglik(self.geometry, z, other, other_logw, vehicle_side,
                            self.config.batch_size, self.rng)

    def update(self, bank: VehicleBank, cvts: CvtMap, prediction: Prediction,
               assoc: Association, vt_view: VtView) -> None:
        """Joint update from the step's associations (UNASSOCIATED rows are left out)."""
        if not assoc.associated.all():
            assoc = assoc.subset(assoc.associated)
        if len(assoc.row) == 0:
            return
        if self.config.integration == "batch":
            self._update_batch(bank, cvts, prediction, assoc, vt_view)
            return
        cfg, geo = self.config, self.geometry
        row, z, target, is_bs = assoc.row, assoc.z, assoc.target, assoc.to_base_station
        # the other party of every pair, as predicted (before this update): a CVT, or after
        # the C CVTs, the base station (known exactly)
        vt_mean, vt_cov = vt_view(cvts)
        n_cvt = len(vt_mean)
        t_mean = np.concatenate([vt_mean, geo.stations])
        t_cov = np.concatenate([vt_cov, np.zeros((geo.n_stations, 3, 3))])
        other = np.where(is_bs, n_cvt + assoc.station, target)
        # eq. (28): vehicles
        rows, order, starts = group_rows(row)
        eps = self.rng.standard_normal((len(rows), bank.n_particles, 3))
        gaussian_proposal_update(bank.x, bank.logw, rows, prediction.mean, prediction.cov,
                                 np.zeros(len(rows)), starts, order, z, other, t_mean, t_cov,
                                 True, geo.antenna_height_m, geo.R, cfg.gauss_newton_iterations,
                                 1.0, cfg.proposal_inflation, eps)
        # eq. (27): CVTs, from vehicles anchored by their LoS at this step
        cv = np.flatnonzero(~is_bs & bank.row_mask(row[is_bs])[row])
        if len(cv) == 0:
            return
        keys, order, starts = group_rows(target[cv])
        eps = self.rng.standard_normal((len(keys), cvts.n_particles, 3))
        gaussian_proposal_update(cvts.x, cvts.logw, keys, cvts.mean, cvts.cov,
                                 self._cvt_walk(cvts, keys, prediction.step), starts, cv[order],
                                 z, row, prediction.mean, prediction.cov, False,
                                 geo.antenna_height_m, geo.R, 1, cfg.cvt_evidence_weight,
                                 cfg.proposal_inflation, eps)

    def _cvt_walk(self, cvts: CvtMap, keys: np.ndarray, step: int) -> np.ndarray:
        """(B,) variance [m^2] added to the prior covariance of CVTs ``keys``: a small random
        walk since they were last seen keeps CVTs adaptable (their early estimates come from
        poorly localised vehicles; without it the first, biased information never fades)."""
        return self.config.cvt_process_std_m**2 * np.maximum(step - cvts.last_seen[keys], 1)

    def _update_batch(self, bank: VehicleBank, cvts: CvtMap, prediction: Prediction,
                      assoc: Association, vt_view: VtView) -> None:
        """The stochastic-batch integration (numpy, padded groups): each particle integrates
        over a random batch of the other party's particles."""
        cfg, geo = self.config, self.geometry
        row, z, target = assoc.row, assoc.z, assoc.target
        is_bs = assoc.to_base_station
        los = geo.stations[assoc.station]  # (P, 3), each row's base station (a copy)
        t_mean = los.copy()
        t_cov = np.zeros((len(row), 3, 3))
        vt_mean, vt_cov = vt_view(cvts)
        t_mean[~is_bs] = vt_mean[target[~is_bs]]
        t_cov[~is_bs] = vt_cov[target[~is_bs]]
        v_mean, v_cov = prediction.mean[row], prediction.cov[row]
        # the particles of the other party, as predicted (before this update)
        v_parts, v_logw = bank.x[row].copy(), bank.logw[row].copy()
        nc = cvts.n_particles
        t_parts = np.broadcast_to(los[:, None, :], (len(row), nc, 3)).copy()
        t_logw = np.full((len(row), nc), -np.log(nc))
        t_parts[~is_bs] = cvts.x[target[~is_bs]]
        t_logw[~is_bs] = cvts.logw[target[~is_bs]]
        # eq. (28): vehicles
        rows, padded, mask, _, _ = pad_groups(row, [z, t_mean, t_cov, t_parts, t_logw])
        zp, tm, tc = padded[:3]
        loglik = self._loglik(zp, padded[3], padded[4], True)
        x, lw = proposal_update(prediction.mean[rows], prediction.cov[rows], zp, mask,
                                geo.vehicle_lin(tm, tc), bank.n_particles, self.rng,
                                inflation=cfg.proposal_inflation,
                                iterations=cfg.gauss_newton_iterations, particle_loglik=loglik)
        bank.x[rows], bank.logw[rows] = x, lw
        # eq. (27): CVTs, from vehicles anchored by their LoS at this step
        cv = assoc.to_cvt & bank.row_mask(row[is_bs])[row]
        if not cv.any():
            return
        keys, padded, mask, _, _ = pad_groups(
            target[cv], [z[cv], v_mean[cv], v_cov[cv], v_parts[cv], v_logw[cv]])
        zp, vm, vc = padded[:3]
        loglik = self._loglik(zp, padded[3], padded[4], False)
        walk = self._cvt_walk(cvts, keys, prediction.step)
        prior_cov = cvts.cov[keys] + walk[:, None, None] * np.eye(3)
        x, lw = proposal_update(cvts.mean[keys], prior_cov, zp, mask, geo.cvt_lin(vm, vc),
                                cvts.n_particles, self.rng,
                                inflation=cfg.proposal_inflation, iterations=1,
                                evidence_weight=cfg.cvt_evidence_weight, particle_loglik=loglik)
        cvts.x[keys], cvts.logw[keys] = x, lw
