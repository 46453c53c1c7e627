"""Measurement-CVT association by loopy BP (Sec. III-A, eqs. 5-16), batched over vehicles.

Each vehicle's measurements are associated with the base station (the known anchor of LoS
paths) and the CVTs. With lambda(z) = mu_FA f_FA(z) + mu_new f_new(z) the intensity of
measurements that belong to no legacy CVT (f_FA, f_new uniform over the measurement space),
beta = p_d p_R f(z | CVT) / lambda(z) (eq. 12) and the "no legacy CVT" weight of a measurement
is 1. The reflective probability p_R comes from a **visibility model**: coop-slam's memory
(:class:`MemoryVisibility`: ``p_visible_seen`` for a CVT the vehicle associated at the previous
step, f0 = ``p_visible_unseen`` otherwise) or tcse's reflective probability of eq. (34)
(:class:`~tcse_sumo.estimation.tcse.visibility.ReflectiveVisibility`). Where the vehicles
believe each CVT is comes from a **VT view** (the CVT particles' moments, or tcse's fusion
with the reflectors' image points).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np
from scipy.special import ndtr

from ...contract import ClutterConfig
from ..association import bp_association, most_probable_association
from ..gaussian import inv3, predict_measurement, quad_form_sym, vehicle_jacobian, wrap_residual
from .config import AssociationConfig
from .kernels import RadioGeometry, gauss_newton, pad_groups
from .predictor import Prediction
from .state import CvtMap, VehicleBank

__all__ = ["UNASSOCIATED", "BASE_STATION", "Association", "VisibilityModel", "VtView",
           "MemoryVisibility", "cvt_moments", "BpAssociator"]

#: association target of a measurement that belongs to no legacy CVT (clutter or a new VT)
UNASSOCIATED = -1
#: association target of a LoS measurement: the base station *of that measurement's row*
#: (:attr:`Association.station`); CVT rows are >= 0
BASE_STATION = -2

_LOG_2PI = float(np.log(2.0 * np.pi))


@dataclass(frozen=True)
class Association:
    """One step's measurements of tracked vehicles and what they were associated with.

    Attributes
    ----------
    row : (P,) int, bank row of each measurement's vehicle
    z : (P, 3) float, [toa_m, azimuth_world_rad, polar_rad]
    target : (P,) int, :data:`UNASSOCIATED`, :data:`BASE_STATION` or a CVT row
    possible : (P,) float, probability that the measurement is physically possible (its
        range d - b not shorter than the LoS range of its base station)
    station : (P,) int, index into ``RunInfo.base_stations`` of each measurement's base
        station (default: all the first); a row associates only with that station's LoS or
        with CVTs of that station
    """

    row: np.ndarray
    z: np.ndarray
    target: np.ndarray
    possible: np.ndarray
    station: np.ndarray | None = None

    def __post_init__(self) -> None:
        if self.station is None:
            object.__setattr__(self, "station", np.zeros(len(self.row), dtype=np.int64))

    @classmethod
    def empty(cls) -> "Association":
        return cls(np.zeros(0, dtype=np.int64), np.zeros((0, 3)), np.zeros(0, dtype=np.int64),
                   np.zeros(0))

    @property
    def to_base_station(self) -> np.ndarray:
        """(P,) bool: LoS measurements."""
        return self.target == BASE_STATION

    @property
    def to_cvt(self) -> np.ndarray:
        """(P,) bool: measurements of a legacy CVT."""
        return self.target >= 0

    @property
    def associated(self) -> np.ndarray:
        """(P,) bool: measurements of the base station or a CVT."""
        return self.target != UNASSOCIATED

    def subset(self, mask: np.ndarray) -> "Association":
        return Association(self.row[mask], self.z[mask], self.target[mask], self.possible[mask],
                           self.station[mask])


class VisibilityModel(Protocol):
    """p_R of every target for the vehicles at bank ``rows``: (V, 1 + C), the base station
    first (its column serves the LoS of every base station)."""

    def __call__(self, rows: np.ndarray, antenna: np.ndarray, bank: VehicleBank,
                 cvts: CvtMap) -> np.ndarray: ...


class VtView(Protocol):
    """Where the vehicles believe each CVT is: (C, 3) means and (C, 3, 3) covariances."""

    def __call__(self, cvts: CvtMap) -> tuple[np.ndarray, np.ndarray]: ...


def cvt_moments(cvts: CvtMap) -> tuple[np.ndarray, np.ndarray]:
    """The VT view of coop-slam: the CVT particles' moments."""
    return cvts.mean, cvts.cov


class MemoryVisibility:
    """coop-slam's p_R: ``p_seen`` for the base station and for CVTs the vehicle associated at
    the previous step, ``p_unseen`` (f0 of eq. 34 without a map) for the others."""

    def __init__(self, p_seen: float, p_unseen: float) -> None:
        self.p_seen, self.p_unseen = p_seen, p_unseen

    def __call__(self, rows: np.ndarray, antenna: np.ndarray, bank: VehicleBank,
                 cvts: CvtMap) -> np.ndarray:
        p_vis = np.full(1 + len(cvts), self.p_unseen)[None].repeat(len(rows), 0)
        p_vis[:, 0] = self.p_seen  # the base station: LoS expected
        if len(cvts):
            col_of = {int(c): j for j, c in enumerate(cvts.ids)}
            for i, r in enumerate(rows):
                cols = [col_of[c] for c in bank.seen[r] if c in col_of]
                if cols:
                    p_vis[i, 1 + np.asarray(cols)] = self.p_seen
        return p_vis


class BpAssociator:
    """Associates every vehicle's measurements at once (eqs. 5-16).

    Parameters
    ----------
    config : AssociationConfig
    geometry : RadioGeometry
    clutter : the run's clutter settings (mu_FA, p_d, the ToA range of f_FA)
    visibility : VisibilityModel; vt_view : VtView
    share : CVTs are common to all vehicles (False: each vehicle sees only its own)
    los_iterations : Gauss-Newton iterations of the LoS conditioning of uncertain vehicles
    """

    def __init__(self, config: AssociationConfig, geometry: RadioGeometry,
                 clutter: ClutterConfig, visibility: VisibilityModel, vt_view: VtView,
                 share: bool = True, los_iterations: int = 2) -> None:
        self.config, self.geometry, self.los_iterations = config, geometry, los_iterations
        self.visibility, self.vt_view, self.share = visibility, vt_view, share
        volume = clutter.toa_max_m * 2.0 * np.pi * np.pi  # f_FA = f_new = 1 / volume
        self.log_lambda = float(np.log(
            (clutter.false_alarm_mean + config.new_vt_intensity) / volume))
        self.p_d = float(clutter.detection_probability)

    def candidates(self, rows: np.ndarray, bank: VehicleBank, cvts: CvtMap) -> np.ndarray:
        """(V, 1 + C) bool: which targets (the base stations' LoS, then CVTs) each vehicle may
        observe. Which station's targets a *measurement* may take is
        :meth:`station_compatible`."""
        mask = np.ones((len(rows), 1 + len(cvts)), dtype=bool)
        if not self.share and len(cvts):
            owners = np.array([bank.ids[r] for r in rows], dtype=object)
            mask[:, 1:] = cvts.owner[None, :] == owners[:, None]
        return mask

    @staticmethod
    def target_stations(n_stations: int, cvts: CvtMap) -> np.ndarray:
        """(B + C,) int: the base station of every target, the B stations' LoS first."""
        return np.concatenate([np.arange(n_stations, dtype=np.int64), cvts.station])

    def station_compatible(self, station: np.ndarray, cvts: CvtMap) -> np.ndarray:
        """(..., B + C) bool: a measurement of base station ``station`` (...) int may be the
        LoS of that station or a path of a CVT of that station, nothing else (a VT is the
        image of one transmitter)."""
        return self.target_stations(self.geometry.n_stations, cvts) == station[..., None]

    def associate(self, row: np.ndarray, z: np.ndarray, bank: VehicleBank, cvts: CvtMap,
                  prediction: Prediction, station: np.ndarray | None = None) -> Association:
        """BP association of measurements ``z`` (P, 3) of bank rows ``row`` (P,) from base
        stations ``station`` (P,) int (default: all the first), then a second pass for
        uncertain vehicles conditioned on their LoS (:meth:`reassociate_uncertain`)."""
        if station is None:
            station = np.zeros(len(row), dtype=np.int64)
        target, possible = self._associate(row, z, bank, cvts, prediction, station)
        return self.reassociate_uncertain(Association(row, z, target, possible, station), bank,
                                          cvts, prediction)

    def _associate(self, meas_row: np.ndarray, z: np.ndarray, bank: VehicleBank, cvts: CvtMap,
                   prediction: Prediction, station: np.ndarray | None = None
                   ) -> tuple[np.ndarray, np.ndarray]:
        """The likelihoods of eqs. (7) and (12) integrated over the vehicle's and the CVT's
        uncertainty (eqs. (6), (11)) with Gaussian marginals and a linearised measurement
        model: f(z | n) = N(z; h(mu_m, mu_n), R + H_m P_m H_m^T + J_n P_n J_n^T).

        With B base stations the targets are the B stations' LoS, then the CVTs (N = B + C);
        a measurement of station s may take only s's LoS or CVTs of s
        (:meth:`station_compatible`).

        Returns target (P,) and possible (P,) as :class:`Association`.
        """
        geo = self.geometry
        nb = geo.n_stations
        multi = nb > 1
        if multi:
            rows, (zp, sp), mmask, inverse, slot = pad_groups(
                meas_row, [z, np.asarray(station, dtype=float)])  # (V, K, 3), (V, K)
            sp = sp.astype(np.int64)  # padding: station 0, masked out by mmask
        else:
            rows, (zp,), mmask, inverse, slot = pad_groups(meas_row, [z])  # (V, K, 3)
        mu, cov = prediction.mean[rows], prediction.cov[rows]
        vt_mean, vt_cov = self.vt_view(cvts)
        targets = np.concatenate([geo.stations, vt_mean])  # (N, 3), the stations first
        tcov = np.concatenate([np.zeros((nb, 3, 3)), vt_cov])
        ant = np.concatenate([mu[:, :2], np.full((len(rows), 1), geo.antenna_height_m)], axis=1)
        p_vis = self.visibility(rows, ant, bank, cvts)
        cand = self.candidates(rows, bank, cvts)
        if multi:
            # the base-station column serves every station's LoS; each vehicle's targets are
            # only those of the stations it hears (the others could take none of its rows)
            p_vis, cand = (np.concatenate([np.repeat(a[:, :1], nb, axis=1), a[:, 1:]], axis=1)
                           for a in (p_vis, cand))
            tsel, tvalid, los_col = self._heard_targets(sp, mmask, cvts)  # (V, N_h)
            tgt, tgt_cov = targets[tsel], tcov[tsel]  # (V, N_h, 3), (V, N_h, 3, 3)
            p_vis = np.take_along_axis(p_vis, tsel, axis=1)
            cand = np.take_along_axis(cand, tsel, axis=1) & tvalid
        else:
            tgt, tgt_cov = targets[None], tcov[None]
        hz, jac = predict_measurement(tgt - ant[:, None])  # (V, N, 3), (V, N, 3, 3)
        hz[..., 0] += mu[:, None, 2]
        hv = vehicle_jacobian(jac)
        s_cov = (geo.R + hv @ cov[:, None] @ np.swapaxes(hv, -1, -2)
                 + jac @ tgt_cov @ np.swapaxes(jac, -1, -2))  # (V, N, 3, 3)
        resid = wrap_residual(zp[:, None, :, :] - hz[:, :, None, :])  # (V, N, K, 3)
        s_inv, s_det = inv3(s_cov)  # (V, N, 3, 3)
        log_f = -0.5 * (quad_form_sym(resid[..., 0], resid[..., 1], resid[..., 2],
                                      s_inv[:, :, None])
                        + np.log(s_det)[..., None] + 3 * _LOG_2PI)  # (V, N, K)
        p_obs = np.where(cand, self.p_d * p_vis, 0.0)
        log_beta = np.log(np.maximum(p_obs, 1e-300))[..., None] + log_f - self.log_lambda
        beta = np.exp(np.minimum(log_beta, 700.0))  # eq. (12)
        allowed = cand[..., None] & mmask[:, None, :]
        if multi:  # a row takes only its own station's LoS or CVTs
            tst = self.target_stations(nb, cvts)[tsel]  # (V, N_h)
            allowed &= tst[:, :, None] == sp[:, None, :]  # (V, N_h, K)
        beta = beta * allowed
        beta0 = np.maximum(1.0 - p_obs, 1e-6)  # eq. (10)
        prob, _ = bp_association(beta, beta0)  # eq. (14), (V, K, N + 1)
        best = most_probable_association(prob)[inverse, slot]  # eq. (15)
        if multi:  # local target columns -> global targets (0: none)
            best = np.where(best >= 1, tsel[inverse, np.maximum(best - 1, 0)] + 1, 0)
        target = np.full(len(meas_row), UNASSOCIATED, dtype=np.int64)
        target[(best >= 1) & (best <= nb)] = BASE_STATION  # the LoS of the row's station
        has_cvt = best >= nb + 1
        target[has_cvt] = best[has_cvt] - nb - 1
        # any path is at least as long as its station's LoS: P(toa - b - |bs - r| > -3 sigma_d)
        if multi:
            col = np.take_along_axis(los_col, sp, axis=1)  # (V, K) the row's LoS column
            los_resid = np.take_along_axis(resid[..., 0], col[:, None, :], axis=1)[:, 0]
            los_var = np.take_along_axis(s_cov[..., 0, 0], col, axis=1)  # (V, K)
            margin = los_resid + 3.0 * geo.noise.sigma_toa_m
            possible = ndtr(margin / np.sqrt(los_var))[inverse, slot]
        else:
            margin = resid[:, 0, :, 0] + 3.0 * geo.noise.sigma_toa_m
            possible = ndtr(margin / np.sqrt(s_cov[:, 0, 0, 0])[:, None])[inverse, slot]
        return target, possible

    def _heard_targets(self, sp: np.ndarray, mmask: np.ndarray, cvts: CvtMap
                       ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Each vehicle's targets when there are several base stations: the LoS of the
        stations its rows come from, then those stations' CVTs, in the global target order.

        Parameters
        ----------
        sp : (V, K) int, the station of each padded row; mmask : (V, K) bool, real rows

        Returns
        -------
        tsel : (V, N_h) int, global target index of each local column (padding: 0)
        valid : (V, N_h) bool, the real columns
        los_col : (V, B) int, the local column of each station's LoS (0 where not heard)
        """
        nb = self.geometry.n_stations
        heard = np.zeros((len(sp), nb), dtype=bool)
        v_idx, k_idx = np.nonzero(mmask)
        heard[v_idx, sp[v_idx, k_idx]] = True
        sel = np.concatenate([heard, heard[:, cvts.station]], axis=1)  # (V, B + C)
        n_sel = sel.sum(axis=1)
        width = max(int(n_sel.max()), 1) if len(sel) else 1
        order = np.argsort(~sel, axis=1, kind="stable")[:, :width]  # selected first, in order
        valid = np.arange(width)[None, :] < n_sel[:, None]
        tsel = np.where(valid, order, 0)
        los_col = np.where(heard, np.cumsum(heard, axis=1) - 1, 0)
        return tsel, valid, los_col

    def reassociate_uncertain(self, assoc: Association, bank: VehicleBank, cvts: CvtMap,
                              prediction: Prediction) -> Association:
        """Second association pass for uncertain vehicles (e.g. newcomers with a 5 m GNSS prior).

        Their LoS (the known base station of each LoS row) is unambiguous; conditioning their
        Gaussian on it (:func:`~.kernels.gauss_newton`, moments only) collapses the position along the line
        of sight, and associating again with those moments resolves which CVT each reflection
        belongs to. The particle update itself (eq. 28) then starts from the predicted prior
        with the final association, so nothing is counted twice.
        """
        geo = self.geometry
        m_row, z = assoc.row, assoc.z
        std = np.sqrt(np.trace(prediction.cov[:, :2, :2], axis1=1, axis2=2))
        unsure = (std[m_row] > self.config.reassociate_std_m) & assoc.to_base_station
        if not unsure.any():
            return assoc
        if geo.n_stations > 1:
            rows, (zp, sp), mask, _, _ = pad_groups(
                m_row[unsure], [z[unsure], assoc.station[unsure].astype(float)])
            los = geo.stations[sp.astype(np.int64)]  # (V, K, 3), each row its station
        else:
            rows, (zp,), mask, _, _ = pad_groups(m_row[unsure], [z[unsure]])
            los = np.broadcast_to(geo.bs, zp.shape).copy()
        lin = geo.vehicle_lin(los, np.zeros(zp.shape[:2] + (3, 3)))
        mean, cov, _, _ = gauss_newton(prediction.mean[rows], prediction.cov[rows], zp, mask, lin,
                                       iterations=self.los_iterations)
        conditioned = prediction.with_moments(rows, mean, cov + 1e-6 * np.eye(3))
        redo = bank.row_mask(rows)[m_row]
        t2, p2 = self._associate(m_row[redo], z[redo], bank, cvts, conditioned,
                                 assoc.station[redo])
        target, possible = assoc.target.copy(), assoc.possible.copy()
        target[redo], possible[redo] = t2, p2
        return Association(m_row, z, target, possible, assoc.station)
