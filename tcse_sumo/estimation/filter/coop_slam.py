"""Cooperative SLAM over common virtual transmitters (paper Secs. II and III): ``coop-slam``.

Per vehicle, N_V particles over (x, y, b) (2-D position and the constant clock bias; the
antenna height is known). Per common virtual transmitter (CVT), N_C particles over its 3-D
position. :class:`CoopSlamFilter` runs one step as a pipeline of roles, each in its module:

1. vehicles that left are dropped; newcomers with a GNSS fix start from it (the eq. 26
   prior); further vehicle initiators (tcse's wake-up) may start the others;
2. :mod:`.predictor`: the vehicle particles move with the noisy odometry (eq. 26);
3. :mod:`.associator`: each vehicle's measurements are associated with the base stations'
   LoS and the CVTs by loopy BP (eqs. 5-16), a row of station s only with s's LoS and CVTs;
   implausible unassociated measurements are false alarms (delta_FA), the others of LoS-anchored vehicles are recast as VTs (eq. 2) into the buffer;
4. :mod:`.updater`: the team update of vehicles and observed CVTs (eqs. 27-28);
5. :mod:`.resampler`: regularised resampling of degenerate particle sets;
6. map extensions (tcse's reflector learning) see the step's associations;
7. :mod:`.recovery`: vehicles that lost their LoS are re-spread;
8. every ``[initiation] every_steps``: :mod:`.initiator` establishes CVTs from VT clusters
   (affinity propagation) and :mod:`.deleter` merges and discards CVTs.

``channel-slam`` (:class:`ChannelSlam`) is the same pipeline with no sharing: every VT
cluster and CVT belongs to the one vehicle that observed it and is dropped when that vehicle
leaves; only the base stations (known) are common. Both take any number of base stations
(one clock bias per vehicle: the network is synchronised; every CVT belongs to one station).
"""

from __future__ import annotations

import dataclasses
from collections import Counter
from collections.abc import Sequence
from typing import Protocol

import numpy as np

from ...contract import RunInfo, StepInput
from ..base import Estimator, MapEstimate, StepEstimate
from .associator import (
    Association, BpAssociator, MemoryVisibility, VisibilityModel, VtView, cvt_moments,
)
from .config import CoopSlamConfig
from .deleter import CvtDeleter
from .initiator import CvtInitiator
from .kernels import RadioGeometry
from .predictor import OdometryPredictor, Prediction
from .recovery import LostVehicleRecovery
from .resampler import Resampler
from .state import CvtMap, VehicleBank, VtBuffer
from .timing import RoleTimer
from .updater import TeamUpdater, gnss_update

__all__ = ["VehicleInitiator", "MapExtension", "CoopSlamFilter", "CoopSlam", "ChannelSlam"]


class VehicleInitiator(Protocol):
    """Starts vehicles that have no state and no GNSS fix (e.g. tcse's wake-up).

    ``initialise`` adds the vehicles it positions to ``filt.bank`` and returns their ids."""

    def initialise(self, inp: StepInput, filt: "CoopSlamFilter") -> set[str]: ...


class MapExtension(Protocol):
    """Sees every step's associations after the team update (e.g. tcse's reflector map)."""

    def after_update(self, filt: "CoopSlamFilter", prediction: Prediction,
                     assoc: Association) -> None: ...


class CoopSlamFilter:
    """The cooperative particle filter as a pipeline of roles over three state containers.

    Parameters
    ----------
    info : the run's contract settings
    rng : the only source of randomness
    config : CoopSlamConfig
    share : CVTs are common to all vehicles (False: ``channel-slam``)
    visibility : the association's visibility model (default: coop-slam's memory)
    vt_view : where vehicles believe each CVT is (default: the CVT particles' moments)
    vehicle_initiators : start vehicles without a fix (default: none, they stay unknown)
    extensions : see each step's associations after the update

    Attributes
    ----------
    bank : VehicleBank; cvts : CvtMap; buffer : VtBuffer
    stats : Counter of association and map events
    timings : RoleTimer, wall-clock seconds per role (:data:`.timing.ROLES`)
    """

    def __init__(self, info: RunInfo, rng: np.random.Generator, config: CoopSlamConfig, *,
                 share: bool = True, visibility: VisibilityModel | None = None,
                 vt_view: VtView | None = None,
                 vehicle_initiators: Sequence[VehicleInitiator] = (),
                 extensions: Sequence[MapExtension] = ()) -> None:
        self.info, self.rng, self.config, self.share = info, rng, config, share
        self.geometry = RadioGeometry(info)
        self.bank = VehicleBank(config.n_vehicle_particles)
        self.cvts = CvtMap(config.n_cvt_particles)
        self.buffer = VtBuffer()
        a = config.association
        self.vt_view = vt_view or cvt_moments
        self.predictor = OdometryPredictor(info.slot_s, info.noise, rng)
        self.associator = BpAssociator(
            a, self.geometry, info.clutter,
            visibility or MemoryVisibility(a.p_visible_seen, a.p_visible_unseen), self.vt_view,
            share, los_iterations=config.update.gauss_newton_iterations)
        self.updater = TeamUpdater(config.update, self.geometry, rng)
        self.resampler = Resampler(config.resampling, rng)
        self.initiator = CvtInitiator(config.initiation, self.geometry, info.slot_s, rng, share)
        self.deleter = CvtDeleter(config.deletion, info.slot_s, rng, share)
        self.recovery = LostVehicleRecovery(config.recovery, rng)
        self.vehicle_initiators = list(vehicle_initiators)
        self.extensions = list(extensions)
        self._first_step: int | None = None  # the clock of periodic work starts here
        self.stats: Counter = Counter()
        self.timings = RoleTimer()

    # -- vehicles entering and leaving ---------------------------------------------------------

    def _drop_departed(self, present: set[str]) -> None:
        bank = self.bank
        keep = np.array([v in present for v in bank.ids], dtype=bool)
        if keep.all():
            return
        gone = [v for v, k in zip(bank.ids, keep) if not k]
        bank.keep(keep)
        if not self.share and len(self.cvts):  # a vehicle's own CVTs and VTs leave with it
            self.cvts.keep(~np.isin(self.cvts.owner, gone))
            self.buffer.keep(~np.isin(self.buffer.vehicle, gone))

    def _initialise_with_gnss(self, inp: StepInput) -> None:
        """Newcomers with a GNSS fix: particles around it (std sigma_G) and a clock bias from
        its prior (std sigma_clock)."""
        odo = inp.odometry
        known = set(self.bank.ids)
        has_fix = np.all(np.isfinite(odo.gnss_xy), axis=1)
        new = [i for i, v in enumerate(odo.vehicles) if v not in known and has_fix[i]]
        if not new:
            return
        nv, noise, k = self.bank.n_particles, self.info.noise, len(new)
        parts = np.empty((k, nv, 3))
        parts[:, :, :2] = odo.gnss_xy[new][:, None, :] + self.rng.standard_normal(
            (k, nv, 2)) * noise.sigma_gnss_m
        parts[:, :, 2] = self.rng.standard_normal((k, nv)) * noise.sigma_clock_m
        self.bank.add([odo.vehicles[i] for i in new], parts)

    # -- the step ----------------------------------------------------------------------------

    def _associate(self, inp: StepInput, prediction: Prediction
                   ) -> tuple[Association, dict[int, set[int]]]:
        """Associates the measurements of tracked vehicles, updates their LoS bookkeeping and
        buffers the VTs of new paths.

        Returns
        -------
        the associated measurements, and the CVT ids each bank row associated now
        """
        meas = inp.measurements
        if len(meas) == 0:
            return Association.empty(), {}
        world = inp.world_measurements()
        m_row = prediction.odometry_row_of[world.odometry_row]
        use = m_row >= 0  # vehicles with no state are not positioned yet
        m_row, z, station = m_row[use], world.z[use], world.base_station[use]
        if len(m_row) == 0:
            return Association.empty(), {}
        bank, stats = self.bank, self.stats
        assoc = self.associator.associate(m_row, z, bank, self.cvts, prediction, station)
        target = assoc.target
        los_rows = np.flatnonzero(bank.row_mask(m_row[assoc.to_base_station]))
        with_meas = np.flatnonzero(bank.row_mask(m_row))
        bank.lost[with_meas] += 1
        bank.lost[los_rows] = 0
        seen_now: dict[int, set[int]] = {r: set() for r in with_meas.tolist()}
        cv = target >= 0
        for r, c in zip(m_row[cv].tolist(), self.cvts.ids[target[cv]].tolist()):
            seen_now[r].add(c)
        ok = assoc.associated
        stats["associated"] += int(assoc.to_cvt.sum())
        stats["to_bs"] += int(assoc.to_base_station.sum())
        fa = ~ok & (assoc.possible < self.config.association.delta_fa)
        stats["false_alarm"] += int(fa.sum())
        # only vehicles anchored by their LoS at this step recast VTs for new CVTs:
        # a vehicle that lost its LoS may hold a wrong state and would spawn ghosts
        anchored = bank.row_mask(los_rows)[m_row]
        cand = ~ok & ~fa & anchored
        if cand.any():
            stats["new"] += self.initiator.collect(
                self.buffer, prediction.mean[m_row[cand]], z[cand],
                [bank.ids[r] for r in m_row[cand]], inp.step, station[cand])
        return assoc.subset(ok), seen_now

    def step(self, inp: StepInput) -> StepEstimate:
        timer = self.timings
        t = timer.now()
        odo = inp.odometry
        bank, cvts = self.bank, self.cvts
        self._drop_departed(set(odo.vehicles.tolist()))
        self._initialise_with_gnss(inp)
        t = timer.lap("entry", t)
        woken: set[str] = set()
        for initiator in self.vehicle_initiators:
            woken |= initiator.initialise(inp, self)
        t = timer.lap("wakeup", t)
        odo_row_of = bank.rows_of(odo.vehicles.tolist())
        tracked = odo_row_of >= 0
        rows = odo_row_of[tracked]
        self.predictor.predict(bank, rows, odo.speed_mps[tracked], odo.heading_rad[tracked])
        # a GNSS fix after entry (mode every_step) is a likelihood on the position
        later = np.flatnonzero(tracked & np.all(np.isfinite(odo.gnss_xy), axis=1))
        later = later[bank.age[odo_row_of[later]] > 0]
        gnss_update(bank, odo_row_of[later], odo.gnss_xy[later], self.info.noise.sigma_gnss_m)
        if self._first_step is None and len(odo):
            self._first_step = inp.step
        elapsed = inp.step - (inp.step if self._first_step is None else self._first_step)
        prediction = Prediction(inp.step, odo_row_of, rows, *bank.moments(), elapsed=elapsed)
        t = timer.lap("prediction", t)
        assoc, seen_now = self._associate(inp, prediction)
        t = timer.lap("association", t)
        cvt_rows = np.unique(assoc.target[assoc.to_cvt])
        self.updater.update(bank, cvts, prediction, assoc, self.vt_view)
        if len(cvt_rows):
            cvts.n_obs += np.bincount(assoc.target[assoc.to_cvt], minlength=len(cvts))
            cvts.last_seen[cvt_rows] = inp.step
        t = timer.lap("update", t)
        self.resampler.resample(bank, rows, cvts, cvt_rows)
        t = timer.lap("resampling", t)
        for ext in self.extensions:
            ext.after_update(self, prediction, assoc)
        t = timer.lap("mapping", t)
        recovered = self.recovery.recover(bank, rows)
        if recovered:
            self.stats["recovered"] += recovered
        t = timer.lap("recovery", t)
        for r in rows:
            bank.seen[r] = seen_now.get(r, set())
        bank.age[rows] += 1
        t = timer.lap("bookkeeping", t)
        if prediction.every(self.config.initiation.every_steps):
            self.stats["cvts_created"] += self.initiator.establish(self.buffer, cvts, inp.step)
            t = timer.lap("establishment", t)
            merged, deleted = self.deleter.maintain(cvts, inp.step)
            self.stats["cvts_merged"] += merged
            self.stats["cvts_pruned"] += deleted
            # vehicle "seen" sets refer to CVT ids, which survive merges and deletion unchanged
            t = timer.lap("deletion", t)
        # estimates: the weighted mean of each tracked vehicle's particles
        est = np.full((len(odo.vehicles), 3), np.nan)
        if len(rows):
            est[tracked] = bank.estimate(rows)
        source = np.where(tracked, "slam", "unknown").astype(object)
        if woken:
            source[np.isin(odo.vehicles, list(woken))] = "wakeup"
        timer.lap("output", t)
        timer.steps += 1
        return StepEstimate(inp.step, inp.time_s, odo.vehicles, est[:, 0], est[:, 1], est[:, 2],
                            source)

    def mature_cvts(self) -> list[dict]:
        """``map.json`` CVT entries: every mature CVT (``[deletion] mature_observations``
        associated measurements) where the vehicles believe it is; tentative ones are left
        out."""
        mature = self.cvts.n_obs >= self.config.deletion.mature_observations
        mean, _ = self.vt_view(self.cvts)
        out = [{"id": f"cvt{int(i)}", "position": [float(v) for v in m]}
               for i, m in zip(self.cvts.ids[mature], mean[mature])]
        if len(self.info.base_stations) > 1:  # each CVT names the station it is an image of
            ids = self.info.station_ids
            for entry, s in zip(out, self.cvts.station[mature]):
                entry["base_station"] = ids[int(s)]
        return out


class CoopSlam(Estimator):
    """Cooperative SLAM with CVTs shared between vehicles (``--method coop-slam``)."""

    name = "coop-slam"
    config_class = CoopSlamConfig
    share = True

    def __init__(self, info: RunInfo, rng: np.random.Generator,
                 config: CoopSlamConfig | None = None) -> None:
        super().__init__(info, rng)
        config = config or CoopSlamConfig()
        if not self.share:  # one vehicle's VTs make a CVT: record the setting that is used
            config = dataclasses.replace(config, initiation=dataclasses.replace(
                config.initiation, min_cluster_vehicles=1))
        self.config = config
        self.filter = CoopSlamFilter(info, rng, config, share=self.share)

    def step(self, inp: StepInput) -> StepEstimate:
        return self.filter.step(inp)

    def current_map(self) -> MapEstimate:
        return MapEstimate(cvts=self.filter.mature_cvts(), surfaces=[])


class ChannelSlam(CoopSlam):
    """The no-sharing ablation (``--method channel-slam``): each vehicle keeps its own VTs."""

    name = "channel-slam"
    share = False
