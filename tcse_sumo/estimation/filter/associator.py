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
from itertools import chain
from typing import Protocol

import numpy as np
from scipy.special import ndtr

from ...contract import ClutterConfig
from .associator_kernels import associate_vehicles, condition_uncertain, group_vehicles
from .config import AssociationConfig
from .kernels import RadioGeometry
from .predictor import Prediction
from .state import CvtMap, VehicleBank

__all__ = ["UNASSOCIATED", "BASE_STATION", "Association", "VisibilityModel", "VtView",
           "MemoryVisibility", "cvt_moments", "BpAssociator"]

#: association target of a measurement that belongs to no legacy CVT (clutter or a new VT)
UNASSOCIATED = -1
#: association target of a LoS measurement: the base station *of that measurement's row*
#: (:attr:`Association.station`); CVT rows are >= 0
BASE_STATION = -2
#: loopy BP's iteration cap and tolerance on the messages (eqs. 13-14)
BP_MAX_ITER, BP_TOL = 200, 1e-9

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

    #: p_R does not depend on where the vehicles are (the associator may reuse it for the
    #: second pass of uncertain vehicles)
    uses_antenna = False

    def __call__(self, rows: np.ndarray, antenna: np.ndarray, bank: VehicleBank,
                 cvts: CvtMap) -> np.ndarray:
        n_cvt = len(cvts)
        p_vis = np.full((len(rows), 1 + n_cvt), self.p_unseen)
        p_vis[:, 0] = self.p_seen  # the base station: LoS expected
        if n_cvt:
            seen = [bank.seen[r] for r in rows.tolist()]
            ids = np.fromiter(chain.from_iterable(seen), dtype=np.int64)
            if ids.size:
                # CVT ids are never reused and rows keep their order: cvts.ids is ascending
                col = np.searchsorted(cvts.ids, ids)
                np.minimum(col, n_cvt - 1, out=col)
                live = cvts.ids[col] == ids  # CVTs deleted since are left out
                vi = np.repeat(np.arange(len(rows)), [len(s) for s in seen])
                p_vis[vi[live], 1 + col[live]] = self.p_seen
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
        self.max_iter = BP_MAX_ITER
        # associator_kernels.PARAMS
        self.params = np.array([geometry.antenna_height_m, self.p_d, self.log_lambda,
                                geometry.noise.sigma_toa_m, BP_TOL])

    def candidates(self, rows: np.ndarray, bank: VehicleBank, cvts: CvtMap) -> np.ndarray:
        """(V, 1 + C) bool: which targets (the base stations' LoS, then CVTs) each vehicle may
        observe (a measurement of station s may take only s's LoS or CVTs of s)."""
        mask = np.ones((len(rows), 1 + len(cvts)), dtype=bool)
        if not self.share and len(cvts):
            owners = np.array([bank.ids[r] for r in rows], dtype=object)
            mask[:, 1:] = cvts.owner[None, :] == owners[:, None]
        return mask

    def associate(self, row: np.ndarray, z: np.ndarray, bank: VehicleBank, cvts: CvtMap,
                  prediction: Prediction, station: np.ndarray | None = None) -> Association:
        """BP association of measurements ``z`` (P, 3) of bank rows ``row`` (P,) from base
        stations ``station`` (P,) int (default: all the first), then a second pass for
        uncertain vehicles conditioned on their LoS.

        The likelihoods of eqs. (7) and (12) are integrated over the vehicle's and the CVT's
        uncertainty (eqs. (6), (11)) with Gaussian marginals and a linearised measurement
        model: f(z | n) = N(z; h(mu_m, mu_n), R + H_m P_m H_m^T + J_n P_n J_n^T). With B base
        stations the targets are the B stations' LoS, then the CVTs; a measurement of station
        s may take only s's LoS or CVTs of s (a VT is the image of one transmitter). All
        vehicles go through one compiled pass
        (:func:`~.associator_kernels.associate_vehicles`), the uncertain ones again.

        Second pass: the LoS of an uncertain vehicle (e.g. a newcomer with a 5 m GNSS prior;
        position std above ``reassociate_std_m``) is unambiguous; conditioning its Gaussian on
        it (:func:`~.associator_kernels.condition_uncertain`, the Gauss-Newton update of
        :func:`~.kernels.gauss_newton`, moments only) collapses the position along the line of
        sight, and associating again with those moments resolves which CVT each reflection
        belongs to. The particle update itself (eq. 28) then starts from the predicted prior
        with the final association, so nothing is counted twice.
        """
        row = np.asarray(row, dtype=np.int64)
        station = (np.zeros(len(row), dtype=np.int64) if station is None
                   else np.asarray(station, dtype=np.int64))
        z = np.ascontiguousarray(z, dtype=float)
        target = np.full(len(row), UNASSOCIATED, dtype=np.int64)
        zscore = np.zeros(len(row))
        if len(row) == 0:
            return Association(row, z, target, zscore, station)
        geo = self.geometry
        keys, starts, order, mean, cov, ant = group_vehicles(row, prediction.mean,
                                                             prediction.cov, self.params[0])
        vt_mean, vt_cov = self.vt_view(cvts)
        vt = (np.ascontiguousarray(vt_mean, dtype=float), np.ascontiguousarray(vt_cov, dtype=float),
              cvts.station)

        def run(vehicles, mean, cov, ant, p_vis=None):
            rows = keys[vehicles]
            if p_vis is None:
                p_vis = np.asarray(self.visibility(rows, ant, bank, cvts), dtype=float,
                                   order="C")
            cand = np.ascontiguousarray(self.candidates(rows, bank, cvts))
            associate_vehicles(vehicles, starts, order, z, station, mean, cov, geo.stations,
                               *vt, p_vis, cand, geo.R, self.params, self.max_iter, target,
                               zscore)
            return p_vis

        p_vis = run(np.arange(len(keys)), mean, cov, ant)
        unsure, c_mean, c_cov, c_ant = condition_uncertain(
            starts, order, z, station, target, mean, cov, geo.stations, geo.R, self.params[0],
            self.config.reassociate_std_m, self.los_iterations)
        if len(unsure):
            reuse = not getattr(self.visibility, "uses_antenna", True)
            run(unsure, c_mean, c_cov, c_ant, p_vis[unsure] if reuse else None)
        return Association(row, z, target, ndtr(zscore), station)
