"""Cooperative SLAM over common virtual transmitters (paper Secs. II and III) — ``coop-slam``.

Per vehicle, N_V particles over (x, y, b) (2-D position and the constant clock bias; the
antenna height is known). Per common virtual transmitter (CVT), N_C particles over its 3-D
position. Every step:

1. **predict** the vehicle particles with the noisy odometry (eq. 26); CVTs are static (eq. 25);
2. **associate** each vehicle's measurements with the base station (the known anchor of LoS
   paths) and the CVTs by loopy belief propagation (Sec. III-A, eqs. 5-16;
   :mod:`.association`); implausible unassociated measurements are discarded as false alarms
   (delta_FA), the rest are recast as VTs (eq. 2) into a buffer of tentative VTs;
3. **joint update** (Sec. III-D, eqs. 27-28) with stochastic batches: each vehicle particle
   integrates the likelihood over a random batch of particles of the associated CVT and each
   CVT particle over a random batch of particles of the observing vehicle; weights are kept in
   the log domain;
4. **resample** any particle set whose effective sample size fell below ``resample_ess`` x N
   (systematic resampling plus a Gaussian kernel jitter: a regularised particle filter);
5. every ``cluster_every_steps``, **establish CVTs** from the buffered VTs by affinity
   propagation (Sec. II-C, [30], [49]): a cluster holding VTs of at least
   ``min_cluster_vehicles`` vehicles and ``min_cluster_size`` VTs becomes a CVT; CVTs closer
   than ``merge_distance_m`` are merged;
6. **persistence** (``persistence = "timeout"``, the default): a CVT no vehicle currently
   sees is kept — its surface is still there — unless it never matured (fewer than
   ``mature_observations`` associated measurements) and has not been seen for
   ``tentative_timeout_s`` (a ghost, e.g. from clutter), or no vehicle has seen it for
   ``cvt_timeout_s``. ``persistence = "paper"`` discards a CVT as soon as no observation is
   associated with it (Sec. III-A2, "discarding of empty CVT") — for comparison.

The ablation ``channel-slam`` (:class:`ChannelSlam`) runs the same filter with no sharing:
every VT cluster and CVT belongs to the one vehicle that observed it and is dropped when that
vehicle leaves; only the base station (known) is common.

Normalisation of the association (eqs. 6-12): with lambda(z) = mu_FA f_FA(z) + mu_new f_new(z)
the intensity of measurements that belong to no legacy CVT (f_FA, f_new uniform over the
measurement space), beta = p_d p_R f(z | CVT) / lambda(z) and the "no legacy CVT" weight of a
measurement is 1; without a map (this estimator) the reflective probability p_R of eq. (34)
is ``p_visible_seen`` for a CVT the vehicle associated at the previous step and f0 =
``p_visible_unseen`` for any other. lambda stays positive for mu_FA = 0 through mu_new.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Literal

import numpy as np
from scipy.special import ndtr

from ..configtools import check_positive, check_probability
from ..errors import ConfigError
from ..geometry import wrap_angle
from ..rundir import RunInfo, StepInput
from .affinity import affinity_propagation
from .association import bp_association, most_probable_association
from .base import Estimator, MapEstimate, StepEstimate
from .gaussian import (
    chol3, inv3, predict_measurement, quad_form_sym, vehicle_jacobian, wrap_residual,
    wrap_small,
)
from .likelihood import NoiseModel, log_likelihood, recast_vt
from .particles import (
    logsumexp,
    normalize_log_weights,
    regularized_resample,
    systematic_resample,
    weighted_mean,
    weighted_mean_cov,
)

__all__ = ["CoopSlamConfig", "CoopSlam", "ChannelSlam"]

_LOG_2PI = float(np.log(2.0 * np.pi))


@dataclass(frozen=True)
class CoopSlamConfig:
    """Settings of the cooperative SLAM filter (defaults: the paper's Table I where it has them).

    Attributes
    ----------
    n_vehicle_particles : N_V
    n_cvt_particles : N_C
    integration : how a particle's weight integrates over the other party (eqs. 27-28):
        "gaussian" (its Gaussian marginal, linearised: exact for a Gaussian cloud, no Monte
        Carlo noise) or "batch" (stochastic batches of ``batch_size`` of its particles)
    batch_size : particles of the other party each particle integrates over ("batch")
    new_vt_intensity : mu_new, expected measurements of new VTs per vehicle and step
    p_visible_seen, p_visible_unseen : reflective probability of a CVT the vehicle associated
        at the previous step / of any other CVT (f0 of eq. 34 without a map)
    delta_fa : false-alarm threshold delta_FA on the probability that an unassociated
        measurement is physically possible (its range d - b not shorter than the LoS range)
    resample_ess : resample when ESS < resample_ess x N
    vehicle_bandwidth, cvt_bandwidth : kernel bandwidth of the regularised resampling
    vehicle_jitter_m, cvt_jitter_m : minimum jitter std at resampling [m]
    proposal_inflation : std inflation of the extended-Kalman proposal over the linearised
        posterior
    gauss_newton_iterations : iterations of the linearised (iterated EKF) proposal
    cvt_process_std_m : random-walk std of a CVT per step [m] (forgetting of old evidence)
    cvt_evidence_weight : exponent on each measurement's likelihood in the CVT update: a
        vehicle's position error persists over many steps, so its consecutive measurements of
        a CVT are far from independent; counting each fully makes CVTs overconfident
    cluster_every_steps : period of CVT establishment
    ap_preference_m : affinity propagation preference -(ap_preference_m)^2 (cluster scale)
    min_cluster_size, min_cluster_vehicles : a VT cluster becomes a CVT when it is this large
    buffer_s : tentative VTs older than this are dropped
    merge_distance_m : CVTs whose means are closer are merged
    reassociate_std_m : vehicles less certain than this (2-D position std) associate twice,
        the second time conditioned on their LoS
    anchor_exclusion_m : no CVT is established this close to the base station (such VTs are
        LoS measurements of vehicles with a wrong state)
    lost_after_steps, recover_std_m : a vehicle whose LoS has not been associated with the base
        station for this many steps is re-spread around its estimate with this std (position
        and clock bias) — recovery from a wrong lock
    persistence : "timeout" (documented above) or "paper"
    cvt_timeout_s, tentative_timeout_s, mature_observations : see persistence
    """

    n_vehicle_particles: int = 120
    n_cvt_particles: int = 120
    integration: Literal["gaussian", "batch"] = "gaussian"
    batch_size: int = 16
    new_vt_intensity: float = 0.05
    p_visible_seen: float = 0.95
    p_visible_unseen: float = 0.5
    delta_fa: float = 1e-4
    resample_ess: float = 0.5
    vehicle_bandwidth: float = 0.3
    cvt_bandwidth: float = 0.2
    vehicle_jitter_m: float = 0.01
    cvt_jitter_m: float = 0.005
    proposal_inflation: float = 1.3
    cvt_evidence_weight: float = 0.3
    cvt_process_std_m: float = 0.005
    gauss_newton_iterations: int = 2
    cluster_every_steps: int = 10
    ap_preference_m: float = 3.0
    min_cluster_size: int = 5
    min_cluster_vehicles: int = 2
    buffer_s: float = 3.0
    merge_distance_m: float = 2.0
    reassociate_std_m: float = 0.5
    lost_after_steps: int = 5
    anchor_exclusion_m: float = 5.0
    recover_std_m: float = 3.0
    persistence: Literal["timeout", "paper"] = "timeout"
    cvt_timeout_s: float = 300.0
    tentative_timeout_s: float = 5.0
    mature_observations: int = 50

    def __post_init__(self) -> None:
        for name in ("n_vehicle_particles", "n_cvt_particles", "batch_size",
                     "gauss_newton_iterations", "cluster_every_steps",
                     "min_cluster_size", "min_cluster_vehicles"):
            if getattr(self, name) < 1:
                raise ConfigError(f"{name} must be >= 1, got {getattr(self, name)}")
        check_positive(self, "new_vt_intensity", "ap_preference_m", "buffer_s", "proposal_inflation",
                       "merge_distance_m", "cvt_timeout_s", "tentative_timeout_s")
        check_probability(self, "cvt_evidence_weight", "p_visible_seen", "p_visible_unseen", "delta_fa",
                          "resample_ess")
        if self.integration not in ("gaussian", "batch"):
            raise ConfigError(f"integration must be 'gaussian' or 'batch', got {self.integration!r}")
        if self.persistence not in ("timeout", "paper"):
            raise ConfigError(f"persistence must be 'timeout' or 'paper', got {self.persistence!r}")


class _Cvts:
    """The CVT map: particles, weights and bookkeeping (arrays over C CVTs)."""

    def __init__(self, n_particles: int) -> None:
        self.n_particles = n_particles
        self.ids = np.zeros(0, dtype=np.int64)
        self.x = np.zeros((0, n_particles, 3))
        self.logw = np.zeros((0, n_particles))
        self.n_obs = np.zeros(0, dtype=np.int64)
        self.last_seen = np.zeros(0, dtype=np.int64)
        self.owner = np.zeros(0, dtype=object)  # None: shared; else the owning vehicle id
        self.mean = np.zeros((0, 3))
        self.cov = np.zeros((0, 3, 3))
        self._next_id = 0

    def __len__(self) -> int:
        return int(self.ids.size)

    def refresh(self, which: np.ndarray | None = None) -> None:
        """Recompute means and variances (of ``which`` CVTs, default all)."""
        if len(self) == 0:
            return
        if which is None:
            which = np.arange(len(self))
        if len(which) == 0:
            return
        mean, cov = weighted_mean_cov(self.x[which], self.logw[which])
        self.mean[which] = mean
        self.cov[which] = cov + 1e-8 * np.eye(3)

    def add(self, particles: np.ndarray, step: int, owner, n_obs: int) -> None:
        self.ids = np.append(self.ids, self._next_id)
        self._next_id += 1
        self.x = np.concatenate([self.x, particles[None]], axis=0)
        self.logw = np.concatenate([self.logw, np.full((1, self.n_particles),
                                                       -np.log(self.n_particles))], axis=0)
        self.n_obs = np.append(self.n_obs, n_obs)
        self.last_seen = np.append(self.last_seen, step)
        owner_arr = np.empty(1, dtype=object)
        owner_arr[0] = owner
        self.owner = np.concatenate([self.owner, owner_arr])
        self.mean = np.concatenate([self.mean, np.zeros((1, 3))])
        self.cov = np.concatenate([self.cov, np.zeros((1, 3, 3))])
        self.refresh(np.array([len(self) - 1]))

    def keep(self, mask: np.ndarray) -> None:
        for name in ("ids", "x", "logw", "n_obs", "last_seen", "owner", "mean", "cov"):
            setattr(self, name, getattr(self, name)[mask])


class CoopSlam(Estimator):
    """Cooperative SLAM with CVTs shared between vehicles (``--method coop-slam``)."""

    name = "coop-slam"
    config_class = CoopSlamConfig
    share = True  # CVTs are common to all vehicles

    def __init__(self, info: RunInfo, rng: np.random.Generator,
                 config: CoopSlamConfig | None = None) -> None:
        super().__init__(info, rng)
        self.config = config or CoopSlamConfig()
        if not self.share:
            self.config = dataclasses.replace(self.config, min_cluster_vehicles=1)
        self.noise = NoiseModel.from_noise(info.noise)
        self.R = np.diag([self.noise.sigma_toa_m, self.noise.sigma_azimuth_rad,
                          self.noise.sigma_polar_rad]) ** 2  # measurement covariance, eq. (8)
        self.bs = np.asarray(info.base_station, dtype=float)
        self.h = float(info.antenna_height_m)
        clutter = info.clutter
        volume = clutter.toa_max_m * 2.0 * np.pi * np.pi  # f_FA = f_new = 1 / volume
        self.log_lambda = float(np.log(
            (clutter.false_alarm_mean + self.config.new_vt_intensity) / volume))
        self.p_d = float(clutter.detection_probability)
        nv = self.config.n_vehicle_particles
        # vehicle state: id -> row of the particle arrays
        self.vid: list[str] = []
        self.vx = np.zeros((0, nv, 3))  # (M, N_V, [x, y, b])
        self.vlogw = np.zeros((0, nv))
        self.vage = np.zeros(0, dtype=np.int64)
        self.vseen: list[set[int]] = []  # CVT ids associated at the previous step
        self.vlost = np.zeros(0, dtype=np.int64)  # consecutive steps without a LoS association
        self.cvts = _Cvts(self.config.n_cvt_particles)
        # tentative VT buffer: position (3,), vehicle, step
        self.buf_vt = np.zeros((0, 3))
        self.buf_vehicle = np.zeros(0, dtype=object)
        self.buf_step = np.zeros(0, dtype=np.int64)
        self._woken: set[str] = set()  # vehicles initialised by wake-up at this step
        self.stats = {"associated": 0, "to_bs": 0, "new": 0, "false_alarm": 0,
                      "cvts_created": 0, "cvts_merged": 0, "cvts_pruned": 0}

    # -- vehicles ------------------------------------------------------------------------------

    def _sync_vehicles(self, inp: StepInput) -> None:
        """Drop vehicles that left; initialise newcomers with a GNSS fix (eq. 26 prior)."""
        odo = inp.odometry
        present = set(odo.vehicles.tolist())
        keep = [i for i, v in enumerate(self.vid) if v in present]
        if len(keep) != len(self.vid):
            gone = {v for v in self.vid if v not in present}
            self.vid = [self.vid[i] for i in keep]
            self.vx, self.vlogw, self.vage = self.vx[keep], self.vlogw[keep], self.vage[keep]
            self.vseen = [self.vseen[i] for i in keep]
            self.vlost = self.vlost[keep]
            if not self.share and len(self.cvts):
                self.cvts.keep(~np.isin(self.cvts.owner, list(gone)))
                mask = ~np.isin(self.buf_vehicle, list(gone))
                self.buf_vt, self.buf_vehicle, self.buf_step = (
                    self.buf_vt[mask], self.buf_vehicle[mask], self.buf_step[mask])
        known = set(self.vid)
        has_fix = np.all(np.isfinite(odo.gnss_xy), axis=1)
        new_rows = [i for i, v in enumerate(odo.vehicles) if v not in known and has_fix[i]]
        if new_rows:
            nv = self.config.n_vehicle_particles
            noise = self.info.noise
            k = len(new_rows)
            parts = np.empty((k, nv, 3))
            parts[:, :, :2] = odo.gnss_xy[new_rows][:, None, :] + self.rng.standard_normal(
                (k, nv, 2)) * noise.sigma_gnss_m
            parts[:, :, 2] = self.rng.standard_normal((k, nv)) * noise.sigma_clock_m
            self._add_vehicles([odo.vehicles[i] for i in new_rows], parts)
        self._initialise_without_fix(inp)

    def _add_vehicles(self, ids: list[str], parts: np.ndarray) -> None:
        """Start tracking vehicles from equally weighted particles (k, N_V, 3)."""
        k, nv = len(ids), self.config.n_vehicle_particles
        self.vid += list(ids)
        self.vx = np.concatenate([self.vx, parts])
        self.vlogw = np.concatenate([self.vlogw, np.full((k, nv), -np.log(nv))])
        self.vage = np.concatenate([self.vage, np.zeros(k, dtype=np.int64)])
        self.vseen += [set() for _ in ids]
        self.vlost = np.concatenate([self.vlost, np.zeros(k, dtype=np.int64)])

    def _initialise_without_fix(self, inp: StepInput) -> None:
        """Hook for vehicles with no GNSS fix (coop-slam leaves them unknown; tcse wakes them)."""

    def _row_mask(self, rows: np.ndarray) -> np.ndarray:
        """(M,) bool over the vehicle rows, True at ``rows`` (np.isin without the sorting)."""
        mask = np.zeros(len(self.vid), dtype=bool)
        mask[rows] = True
        return mask

    def _predict(self, rows: np.ndarray, speed: np.ndarray, heading: np.ndarray) -> None:
        """Eq. (26): r_k = r_{k-1} + (v + n_v) t_slot (cos, sin)(alpha + n_alpha) per particle."""
        m, nv = len(rows), self.config.n_vehicle_particles
        if m == 0:
            return
        noise = self.info.noise
        v = speed[:, None] + self.rng.standard_normal((m, nv)) * noise.sigma_speed_mps
        h = heading[:, None] + self.rng.standard_normal((m, nv)) * np.deg2rad(
            noise.sigma_heading_deg)
        dt = self.info.slot_s
        self.vx[rows, :, 0] += dt * v * np.cos(h)
        self.vx[rows, :, 1] += dt * v * np.sin(h)

    def _antenna(self, xyb: np.ndarray) -> np.ndarray:
        """(..., 3) antenna positions from (..., 3) [x, y, b] particles."""
        out = xyb.copy()
        out[..., 2] = self.h
        return out

    # -- association -----------------------------------------------------------------------

    def _vt_moments(self) -> tuple[np.ndarray, np.ndarray]:
        """Where vehicles believe each CVT is: (C, 3) means and (C, 3, 3) covariances.

        coop-slam: the CVT particles' moments; tcse: a mapped reflector's image point instead.
        """
        return self.cvts.mean, self.cvts.cov

    def _reflective_probability(self, antenna: np.ndarray, p_vis: np.ndarray) -> None:
        """Hook: replace p_R (V, 1 + C) where a mapped reflector knows better (tcse, eq. 34)."""

    def _after_update(self, assoc_row: np.ndarray, assoc_target: np.ndarray) -> None:
        """Hook called after the joint update with this step's associations (tcse mapping)."""

    def _candidate_mask(self, rows: np.ndarray) -> np.ndarray:
        """(V, 1 + C) bool: which targets (base station, then CVTs) each vehicle may observe."""
        mask = np.ones((len(rows), 1 + len(self.cvts)), dtype=bool)
        if not self.share and len(self.cvts):
            owners = np.array([self.vid[r] for r in rows], dtype=object)
            mask[:, 1:] = self.cvts.owner[None, :] == owners[:, None]
        return mask

    def _associate(self, meas_row: np.ndarray, z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """BP association of every vehicle's measurements at once (batched over vehicles).

        The likelihoods of eqs. (7) and (12) are integrated over the vehicle's and the CVT's
        uncertainty (eqs. (6), (11)) with Gaussian marginals and a linearised measurement
        model: f(z | n) = N(z; h(mu_m, mu_n), R + H_m P_m H_m^T + J_n P_n J_n^T).

        Parameters
        ----------
        meas_row : (P,) int, vehicle row of each measurement
        z : (P, 3) float, [toa_m, azimuth_world_rad, polar_rad]

        Returns
        -------
        target : (P,) int, -1 none, -2 the base station (LoS), else CVT index
        p_possible : (P,) float, probability that the measurement is physically possible
            (its range d - b not shorter than the LoS range)
        """
        cfg = self.config
        rows, (zp,), mmask, inverse, slot = self._pad(meas_row, [z])  # (V, K, 3)
        mu, cov = self.vmean[rows], self.vcov[rows]
        vt_mean, vt_cov = self._vt_moments()
        targets = np.concatenate([self.bs[None], vt_mean])  # (N, 3), BS first
        tcov = np.concatenate([np.zeros((1, 3, 3)), vt_cov])
        ant = np.concatenate([mu[:, :2], np.full((len(rows), 1), self.h)], axis=1)
        hz, jac = predict_measurement(targets[None] - ant[:, None])  # (V, N, 3), (V, N, 3, 3)
        hz[..., 0] += mu[:, None, 2]
        hv = vehicle_jacobian(jac)
        s_cov = (self.R + hv @ cov[:, None] @ np.swapaxes(hv, -1, -2)
                 + jac @ tcov[None] @ np.swapaxes(jac, -1, -2))  # (V, N, 3, 3)
        resid = wrap_residual(zp[:, None, :, :] - hz[:, :, None, :])  # (V, N, K, 3)
        s_inv, s_det = inv3(s_cov)  # (V, N, 3, 3)
        log_f = -0.5 * (quad_form_sym(resid[..., 0], resid[..., 1], resid[..., 2],
                                      s_inv[:, :, None])
                        + np.log(s_det)[..., None] + 3 * _LOG_2PI)  # (V, N, K)
        p_vis = np.full(targets.shape[0], cfg.p_visible_unseen)[None].repeat(len(rows), 0)
        p_vis[:, 0] = cfg.p_visible_seen  # the base station: LoS expected
        if len(self.cvts):
            col_of = {int(c): j for j, c in enumerate(self.cvts.ids)}
            for i, r in enumerate(rows):
                cols = [col_of[c] for c in self.vseen[r] if c in col_of]
                if cols:
                    p_vis[i, 1 + np.asarray(cols)] = cfg.p_visible_seen
        self._reflective_probability(ant, p_vis)
        cand = self._candidate_mask(rows)
        p_obs = np.where(cand, self.p_d * p_vis, 0.0)
        log_beta = np.log(np.maximum(p_obs, 1e-300))[..., None] + log_f - self.log_lambda
        beta = np.exp(np.minimum(log_beta, 700.0))  # eq. (12)
        beta = beta * (cand[..., None] & mmask[:, None, :])
        beta0 = np.maximum(1.0 - p_obs, 1e-6)  # eq. (10)
        prob, _ = bp_association(beta, beta0)  # eq. (14), (V, K, N + 1)
        best = most_probable_association(prob)[inverse, slot]  # eq. (15)
        target = np.full(len(meas_row), -1, dtype=np.int64)
        target[best == 1] = -2
        has_cvt = best >= 2
        target[has_cvt] = best[has_cvt] - 2
        # any path is at least as long as the LoS: P(toa - b - |bs - r| > -3 sigma_d)
        margin = resid[:, 0, :, 0] + 3.0 * self.noise.sigma_toa_m
        possible = ndtr(margin / np.sqrt(s_cov[:, 0, 0, 0])[:, None])[inverse, slot]
        return target, possible

    # -- joint update ------------------------------------------------------------------------

    def _gauss_newton(self, mean, cov, z, mask, lin, evidence_weight=1.0, iterations=None):
        """Iterated extended-Kalman update of B Gaussian states with padded measurements.

        Parameters
        ----------
        mean : (B, 3), cov : (B, 3, 3), prior moments
        z : (B, K, 3) measurements, mask : (B, K) bool (padding False)
        lin : callable x (B, L, 3) -> (h (B, L, K, 3), H (B, L, K, 3, 3), S (B, L, K, 3, 3))
        evidence_weight : exponent on the likelihood (tempering; 1 = plain Bayes)
        iterations : Gauss-Newton iterations (default ``gauss_newton_iterations``)

        Returns
        -------
        post_mean : (B, 3), post_cov : (B, 3, 3), s_inv : (B, K, 3, 3) the (weighted)
        inverse innovation covariances at the last linearisation point, prior_inv : (B, 3, 3)
        """
        m = mask[:, :, None].astype(float)  # (B, K, 1)
        eye = np.eye(3)
        x_lin = mean[:, None, :]
        post_mean, post_cov = mean, cov
        prior_inv, _ = inv3(cov + 1e-9 * eye)
        s_inv = np.broadcast_to(eye, z.shape[:2] + (3, 3))
        for _ in range(iterations or self.config.gauss_newton_iterations):
            h, H, S = lin(x_lin)  # (B, 1, K, ...)
            h, H, S = h[:, 0], H[:, 0], S[:, 0]
            dx = x_lin[:, 0] - mean
            resid = wrap_residual(z - h) + (H @ dx[:, None, :, None])[..., 0]
            H = H * m[..., None]
            S = np.where(mask[:, :, None, None], S, eye)
            s_inv, _ = inv3(S)
            s_inv = evidence_weight * s_inv
            hts = np.swapaxes(H, -1, -2) @ s_inv  # (B, K, 3, 3): H^T S^-1
            info = prior_inv + (hts @ H).sum(axis=1)
            post_cov, _ = inv3(info)
            post_cov = 0.5 * (post_cov + np.swapaxes(post_cov, -1, -2))
            grad = (hts @ (resid * m)[..., None])[..., 0].sum(axis=1)  # (B, 3)
            post_mean = mean + (post_cov @ grad[..., None])[..., 0]
            x_lin = post_mean[:, None, :]
        return post_mean, post_cov, s_inv, prior_inv

    def _proposal_update(self, mean, cov, z, mask, lin, n_particles, evidence_weight=1.0,
                         iterations=None, particle_loglik=None):
        """Particle update with an extended-Kalman proposal, for B states at once.

        The prior is the Gaussian of the (predicted) particles, the proposal q the iterated
        linearised posterior (:meth:`_gauss_newton`, inflated by ``proposal_inflation``); new
        particles are drawn from q and weighted by prior x likelihood / q (importance
        sampling), so the non-Gaussian likelihood of eqs. (27)-(28) is kept in the weights.

        Parameters
        ----------
        as :meth:`_gauss_newton`, and n_particles : N; particle_loglik : optional callable
        x (B, N, 3) -> (B, N, K) per-measurement log-likelihoods of the particles (the
        stochastic-batch integrals); default: Gaussian in the linearised innovation

        Returns
        -------
        x : (B, N, 3), logw : (B, N)
        """
        cfg = self.config
        eye = np.eye(3)
        post_mean, post_cov, s_inv, prior_inv = self._gauss_newton(mean, cov, z, mask, lin,
                                                                   evidence_weight, iterations)
        b = mean.shape[0]
        chol = chol3(cfg.proposal_inflation**2 * post_cov + 1e-10 * eye)
        eps = self.rng.standard_normal((b, n_particles, 3))
        x = post_mean[:, None, :] + eps @ np.swapaxes(chol, -1, -2)
        logq = -0.5 * np.sum(eps * eps, axis=-1) - np.sum(
            np.log(np.diagonal(chol, axis1=-2, axis2=-1)), axis=-1)[:, None]
        dev = x - mean[:, None, :]
        prior = -0.5 * np.sum((dev @ prior_inv) * dev, axis=-1)
        # likelihood of every particle (eqs. (27)-(28)); the innovation covariance of the
        # linearisation point serves all particles of a state
        if particle_loglik is None:
            h, _, _ = lin(x, jacobian=False)  # (B, N, K, 3)
            zz = z[:, None]
            ll = -0.5 * quad_form_sym(zz[..., 0] - h[..., 0], wrap_small(zz[..., 1] - h[..., 1]),
                                      zz[..., 2] - h[..., 2], s_inv[:, None])
        else:
            ll = evidence_weight * particle_loglik(x)
        ll = np.sum(np.where(mask[:, None, :], ll, 0.0), axis=-1)
        return x, normalize_log_weights(prior + ll - logq)

    def _linearisation(self, state: str, other_mean: np.ndarray, other_cov: np.ndarray):
        """Linearised measurement model for a batch of B states and K measurements each.

        Parameters
        ----------
        state : "vehicle" (the state is (x, y, b), the other party a VT) or "cvt" (the state
            is a VT position, the other party a vehicle (x, y, b))
        other_mean : (B, K, 3), other_cov : (B, K, 3, 3), the other party's Gaussian

        Returns
        -------
        lin : x (B, L, 3) -> h (B, L, K, 3), H (B, L, K, 3, 3) wrt the state, and the innovation
            covariance S = R + J_other P_other J_other^T (B, L, K, 3, 3)
        """

        def antenna(xyb):
            return np.concatenate([xyb[..., :2], np.full(xyb.shape[:-1] + (1,), self.h)], axis=-1)

        def lin(x, jacobian=True):
            if state == "vehicle":
                d, bias = other_mean[:, None] - antenna(x)[:, :, None, :], x[:, :, None, 2]
            else:
                d, bias = x[:, :, None, :] - antenna(other_mean)[:, None], other_mean[:, None, :, 2]
            h, jac = predict_measurement(d, jacobian)
            h[..., 0] += bias
            if not jacobian:
                return h, None, None
            hv = vehicle_jacobian(jac)
            h_state, h_other = (hv, jac) if state == "vehicle" else (jac, hv)
            S = self.R + h_other @ other_cov[:, None] @ np.swapaxes(h_other, -1, -2)
            return h, h_state, S

        return lin

    def _vehicle_lin(self, targets, tcov):
        """Linearised measurements of vehicles (x, y, b) towards VTs with covariance."""
        return self._linearisation("vehicle", targets, tcov)

    def _cvt_lin(self, vmean, vcov):
        """Linearised measurements of CVT positions from vehicles with Gaussian uncertainty."""
        return self._linearisation("cvt", vmean, vcov)

    @staticmethod
    def _pad(groups: np.ndarray, values: list[np.ndarray]):
        """Group rows by key: unique keys (B,), padded arrays (B, K, ...), mask (B, K), and
        the (inverse, slot) position of every input row in the padded arrays."""
        n = len(groups)
        order = np.argsort(groups, kind="stable")
        g = groups[order]
        first = np.empty(n, dtype=bool)
        first[:1] = True
        np.not_equal(g[1:], g[:-1], out=first[1:])
        keys = g[first]  # as np.unique(groups)
        group = np.cumsum(first) - 1  # group of each sorted row
        starts = np.flatnonzero(first)
        k = int(np.max(np.diff(np.append(starts, n))))
        inverse = np.empty(n, dtype=np.int64)
        inverse[order] = group
        slot = np.empty(n, dtype=np.int64)
        slot[order] = np.arange(n) - starts[group]  # rank within the group, input order
        mask = np.zeros((len(keys), k), dtype=bool)
        mask[inverse, slot] = True
        out = []
        for v in values:
            pad = np.zeros((len(keys), k) + v.shape[1:])
            if v.ndim == 3 and v.shape[1:] == (3, 3):
                pad[...] = np.eye(3)  # harmless covariance padding
            pad[inverse, slot] = v
            out.append(pad)
        return keys, out, mask, inverse, slot

    def _batch_loglik(self, z, other, other_logw, vehicle_side: bool):
        """Stochastic-batch integral over the other party's particles (eqs. (27)-(28)).

        Each particle integrates the likelihood of eq. (8) over ``batch_size`` particles drawn
        at random from the other party, self-normalised by their weights:
        log sum_j w_j p(z | x, y_j) / sum_j w_j.

        Parameters
        ----------
        z : (B, K, 3); other : (B, K, M, 3) particles of the other party (vehicles: VT
        positions; CVTs: vehicle [x, y, b]); other_logw : (B, K, M)
        vehicle_side : the updated states are vehicles (else CVT positions)
        """
        cfg = self.config

        def loglik(x):  # x (B, N, 3) -> (B, N, K)
            b, n = x.shape[:2]
            k, m = other.shape[1], other.shape[2]
            sel = self.rng.integers(0, m, size=(b, n, k, cfg.batch_size))
            bi = np.arange(b)[:, None, None, None]
            ki = np.arange(k)[None, None, :, None]
            y, lw = other[bi, ki, sel], other_logw[bi, ki, sel]  # (B, N, K, S, ...)
            zz = z[:, None, :, None, :]
            if vehicle_side:
                ant, bias, vt = self._antenna(x)[:, :, None, None, :], x[:, :, None, None, 2], y
            else:
                ant, bias, vt = self._antenna(y), y[..., 2], x[:, :, None, None, :]
            ll = log_likelihood(zz[..., 0], zz[..., 1], zz[..., 2], ant, bias, vt, self.noise)
            return logsumexp(lw + ll, axis=-1) - logsumexp(lw, axis=-1)

        return loglik

    def _joint_update(self, assoc_row, assoc_z, assoc_target) -> None:
        """Joint update of vehicles (eq. 28) and CVTs (eq. 27) from this step's associations.

        Both use the *predicted* moments of the other party (the integrals over its particles
        in eqs. (27)-(28) with its Gaussian marginal).
        """
        cfg = self.config
        if len(assoc_row) == 0:
            return
        is_bs = assoc_target == -2
        t_mean = np.broadcast_to(self.bs, (len(assoc_row), 3)).copy()
        t_cov = np.zeros((len(assoc_row), 3, 3))
        vt_mean, vt_cov = self._vt_moments()
        t_mean[~is_bs] = vt_mean[assoc_target[~is_bs]]
        t_cov[~is_bs] = vt_cov[assoc_target[~is_bs]]
        v_mean = self.vmean[assoc_row].copy()
        v_cov = self.vcov[assoc_row].copy()
        batch = cfg.integration == "batch"
        if batch:  # the particles of the other party, as predicted (before this update)
            v_parts, v_logw = self.vx[assoc_row].copy(), self.vlogw[assoc_row].copy()
            nc = cfg.n_cvt_particles
            t_parts = np.broadcast_to(self.bs, (len(assoc_row), nc, 3)).copy()
            t_logw = np.full((len(assoc_row), nc), -np.log(nc))
            t_parts[~is_bs] = self.cvts.x[assoc_target[~is_bs]]
            t_logw[~is_bs] = self.cvts.logw[assoc_target[~is_bs]]
        # eq. (28): vehicles
        extra = [t_parts, t_logw] if batch else []
        rows, padded, mask, _, _ = self._pad(assoc_row, [assoc_z, t_mean, t_cov] + extra)
        z, tm, tc = padded[:3]
        loglik = self._batch_loglik(z, padded[3], padded[4], True) if batch else None
        x, lw = self._proposal_update(self.vmean[rows], self.vcov[rows], z, mask,
                                      self._vehicle_lin(tm, tc), cfg.n_vehicle_particles,
                                      particle_loglik=loglik)
        self.vx[rows], self.vlogw[rows] = x, lw
        # eq. (27): CVTs
        # CVTs learn only from vehicles anchored by their LoS at this step
        cv = (assoc_target >= 0) & self._row_mask(assoc_row[is_bs])[assoc_row]
        if cv.any():
            extra = [v_parts[cv], v_logw[cv]] if batch else []
            keys, padded, mask, _, _ = self._pad(assoc_target[cv], [assoc_z[cv], v_mean[cv],
                                                                    v_cov[cv]] + extra)
            z, vm, vc = padded[:3]
            loglik = self._batch_loglik(z, padded[3], padded[4], False) if batch else None
            # a small random walk keeps CVTs adaptable (their early estimates come from poorly
            # localised vehicles; without it the first, biased information never fades)
            steps_since = np.maximum(self._step - self.cvts.last_seen[keys], 1)
            prior_cov = self.cvts.cov[keys] + (cfg.cvt_process_std_m**2 * steps_since)[:, None,
                                                                                       None] * np.eye(3)
            x, lw = self._proposal_update(self.cvts.mean[keys], prior_cov, z, mask,
                                          self._cvt_lin(vm, vc), cfg.n_cvt_particles,
                                          cfg.cvt_evidence_weight, iterations=1,
                                          particle_loglik=loglik)
            self.cvts.x[keys], self.cvts.logw[keys] = x, lw

    def _resample(self, rows: np.ndarray, cvt_rows: np.ndarray) -> None:
        cfg = self.config
        lw = normalize_log_weights(self.vlogw[rows])
        self.vlogw[rows] = lw
        ess = 1.0 / np.sum(np.exp(2.0 * lw), axis=-1)  # 1 / sum w^2
        jitter = np.array([cfg.vehicle_jitter_m, cfg.vehicle_jitter_m, cfg.vehicle_jitter_m])
        for r in rows[ess < cfg.resample_ess * cfg.n_vehicle_particles]:
            self.vx[r] = regularized_resample(self.vx[r], self.vlogw[r], self.rng,
                                              cfg.vehicle_bandwidth, jitter)
            self.vlogw[r] = -np.log(cfg.n_vehicle_particles)
        if len(cvt_rows):
            lw = normalize_log_weights(self.cvts.logw[cvt_rows])
            self.cvts.logw[cvt_rows] = lw
            ess = 1.0 / np.sum(np.exp(2.0 * lw), axis=-1)
            for c in cvt_rows[ess < cfg.resample_ess * cfg.n_cvt_particles]:
                self.cvts.x[c] = regularized_resample(self.cvts.x[c], self.cvts.logw[c],
                                                      self.rng, cfg.cvt_bandwidth, cfg.cvt_jitter_m)
                self.cvts.logw[c] = -np.log(cfg.n_cvt_particles)
            self.cvts.refresh(cvt_rows)

    def _reassociate_uncertain(self, m_row, z, target, possible):
        """Second association pass for uncertain vehicles (e.g. newcomers with a 5 m GNSS prior).

        Their LoS (the known base station) is unambiguous; conditioning their Gaussian on it
        (:meth:`_gauss_newton`, moments only) collapses the position along the line of sight,
        and associating again with those moments resolves which CVT each reflection belongs
        to. The particle update itself (eq. 28) then starts from the predicted prior with the
        final association, so nothing is counted twice.
        """
        cfg = self.config
        std = np.sqrt(np.trace(self.vcov[:, :2, :2], axis1=1, axis2=2))
        unsure = (std[m_row] > cfg.reassociate_std_m) & (target == -2)
        if not unsure.any():
            return target, possible
        rows, (zp,), mask, _, _ = self._pad(m_row[unsure], [z[unsure]])
        lin = self._vehicle_lin(np.broadcast_to(self.bs, zp.shape).copy(),
                                np.zeros(zp.shape[:2] + (3, 3)))
        mean, cov, _, _ = self._gauss_newton(self.vmean[rows], self.vcov[rows], zp, mask, lin)
        saved = self.vmean[rows].copy(), self.vcov[rows].copy()
        self.vmean[rows], self.vcov[rows] = mean, cov + 1e-6 * np.eye(3)
        redo = self._row_mask(rows)[m_row]
        t2, p2 = self._associate(m_row[redo], z[redo])
        self.vmean[rows], self.vcov[rows] = saved
        target, possible = target.copy(), possible.copy()
        target[redo], possible[redo] = t2, p2
        return target, possible

    def _recover_lost(self, rows: np.ndarray) -> None:
        """A vehicle whose LoS (the known base station) has not been associated for
        ``lost_after_steps`` steps has locked onto a wrong solution: widen it again."""
        cfg = self.config
        lost = rows[self.vlost[rows] >= cfg.lost_after_steps]
        if lost.size == 0:
            return
        mean = weighted_mean(self.vx[lost], self.vlogw[lost])
        nv = cfg.n_vehicle_particles
        spread = np.array([cfg.recover_std_m, cfg.recover_std_m, cfg.recover_std_m])
        self.vx[lost] = mean[:, None, :] + self.rng.standard_normal((len(lost), nv, 3)) * spread
        self.vlogw[lost] = -np.log(nv)
        self.vlost[lost] = 0
        self.stats["recovered"] = self.stats.get("recovered", 0) + len(lost)

    # -- CVT establishment and maintenance -----------------------------------------------------

    def _establish(self, step: int) -> None:
        """Affinity propagation over the buffered VTs; qualifying clusters become CVTs."""
        cfg = self.config
        old = self.buf_step < step - int(round(cfg.buffer_s / self.info.slot_s))
        if old.any():
            keep = ~old
            self.buf_vt, self.buf_vehicle, self.buf_step = (
                self.buf_vt[keep], self.buf_vehicle[keep], self.buf_step[keep])
        if len(self.buf_vt) < cfg.min_cluster_size:
            return
        groups = [None] if self.share else sorted(set(self.buf_vehicle.tolist()))
        used = np.zeros(len(self.buf_vt), dtype=bool)
        for g in groups:
            members = np.arange(len(self.buf_vt)) if g is None else np.flatnonzero(
                self.buf_vehicle == g)
            if len(members) < cfg.min_cluster_size:
                continue
            pts = self.buf_vt[members]
            labels = affinity_propagation(pts, preference=-cfg.ap_preference_m**2)
            for ex in np.unique(labels):
                cl = members[labels == ex]
                if len(cl) < cfg.min_cluster_size:
                    continue
                if len(set(self.buf_vehicle[cl].tolist())) < cfg.min_cluster_vehicles:
                    continue
                if np.linalg.norm(self.buf_vt[cl].mean(axis=0) - self.bs) < cfg.anchor_exclusion_m:
                    used[cl] = True  # LoS measurements that missed the base station: no CVT
                    continue
                self._new_cvt(self.buf_vt[cl], step, g, len(cl))
                used[cl] = True
        if used.any():
            keep = ~used
            self.buf_vt, self.buf_vehicle, self.buf_step = (
                self.buf_vt[keep], self.buf_vehicle[keep], self.buf_step[keep])

    def _new_cvt(self, vts: np.ndarray, step: int, owner, n_obs: int) -> None:
        """A CVT whose particles are drawn around the clustered VTs (bootstrap + spread)."""
        nc = self.config.n_cvt_particles
        spread = np.maximum(vts.std(axis=0), 0.5)
        pick = self.rng.integers(0, len(vts), nc)
        particles = vts[pick] + self.rng.standard_normal((nc, 3)) * spread
        self.cvts.add(particles, step, owner, n_obs)
        self.stats["cvts_created"] += 1

    def _merge_and_prune(self, step: int) -> None:
        cfg, cvts = self.config, self.cvts
        if len(cvts) == 0:
            return
        # merge CVTs that converged onto the same point (pool particles by observation count)
        i = 0
        while i < len(cvts):
            d = np.linalg.norm(cvts.mean - cvts.mean[i], axis=1)
            same = (d < cfg.merge_distance_m) & (np.arange(len(cvts)) > i)
            if not self.share:
                same &= cvts.owner == cvts.owner[i]
            for j in np.flatnonzero(same)[::-1]:
                wi, wj = max(cvts.n_obs[i], 1), max(cvts.n_obs[j], 1)
                pool = np.concatenate([cvts.x[i], cvts.x[j]])
                lw = np.concatenate([cvts.logw[i] + np.log(wi), cvts.logw[j] + np.log(wj)])
                pick = systematic_resample(lw, self.rng)[:: 2][: cfg.n_cvt_particles]
                cvts.x[i] = pool[pick]
                cvts.logw[i] = -np.log(cfg.n_cvt_particles)
                cvts.n_obs[i] += cvts.n_obs[j]
                cvts.last_seen[i] = max(cvts.last_seen[i], cvts.last_seen[j])
                keep = np.ones(len(cvts), dtype=bool)
                keep[j] = False
                cvts.keep(keep)
                cvts.refresh(np.array([i]))
                self.stats["cvts_merged"] += 1
            i += 1
        # persistence
        age_steps = step - cvts.last_seen
        if cfg.persistence == "paper":
            drop = age_steps > 0
        else:
            tentative = (cvts.n_obs < cfg.mature_observations) & (
                age_steps * self.info.slot_s > cfg.tentative_timeout_s)
            drop = tentative | (age_steps * self.info.slot_s > cfg.cvt_timeout_s)
        if drop.any():
            self.stats["cvts_pruned"] += int(drop.sum())
            cvts.keep(~drop)

    # -- the step ----------------------------------------------------------------------------

    def step(self, inp: StepInput) -> StepEstimate:
        cfg = self.config
        odo, meas = inp.odometry, inp.measurements
        self._step = inp.step
        self._sync_vehicles(inp)
        row_of = {v: i for i, v in enumerate(self.vid)}
        odo_rows = np.array([row_of.get(v, -1) for v in odo.vehicles], dtype=np.int64)
        tracked = odo_rows >= 0
        rows = odo_rows[tracked]
        is_new = self.vage[rows] == 0
        # predict all but the vehicles initialised at this step
        self._predict(rows[~is_new], odo.speed_mps[tracked][~is_new],
                      odo.heading_rad[tracked][~is_new])
        # a GNSS fix after entry (mode every_step) is a likelihood on the position
        fix_later = tracked & np.all(np.isfinite(odo.gnss_xy), axis=1)
        for i in np.flatnonzero(fix_later):
            r = odo_rows[i]
            if self.vage[r] > 0:
                d2 = np.sum((self.vx[r, :, :2] - odo.gnss_xy[i]) ** 2, axis=1)
                self.vlogw[r] += -0.5 * d2 / self.info.noise.sigma_gnss_m**2

        # predicted Gaussian moments of every vehicle (the marginals used by eqs. (11), (27))
        self.vmean, self.vcov = weighted_mean_cov(self.vx, self.vlogw)
        self.vcov = self.vcov + 1e-6 * np.eye(3)
        assoc_row = np.zeros(0, dtype=np.int64)
        assoc_z, assoc_target = np.zeros((0, 3)), np.zeros(0, dtype=np.int64)
        seen_now: dict[int, set[int]] = {}
        if len(meas):
            # measurements of positioned vehicles, azimuth rotated to the world frame (eq. 2)
            odo_index = {v: i for i, v in enumerate(odo.vehicles.tolist())}
            m_odo = np.array([odo_index[v] for v in meas.vehicles.tolist()], dtype=np.int64)
            m_row = odo_rows[m_odo]
            use = m_row >= 0  # vehicles with no GNSS fix are not positioned yet
            m_row, m_odo = m_row[use], m_odo[use]
            z = np.stack([meas.toa_m[use],
                          wrap_angle(meas.azimuth_rad[use] + odo.heading_rad[m_odo]),
                          meas.polar_rad[use]], axis=1)
            if len(m_row):
                target, possible = self._associate(m_row, z)
                target, possible = self._reassociate_uncertain(m_row, z, target, possible)
                los_rows = np.unique(m_row[target == -2])
                with_meas = np.unique(m_row)
                self.vlost[with_meas] += 1
                self.vlost[los_rows] = 0
                ok = target != -1
                for r in with_meas:
                    t = target[(m_row == r) & (target >= 0)]
                    seen_now[r] = set(self.cvts.ids[t].tolist())
                assoc_row, assoc_z, assoc_target = m_row[ok], z[ok], target[ok]
                self.stats["associated"] += int((target >= 0).sum())
                self.stats["to_bs"] += int((target == -2).sum())
                fa = ~ok & (possible < cfg.delta_fa)
                self.stats["false_alarm"] += int(fa.sum())
                # only vehicles anchored by their LoS at this step recast VTs for new CVTs:
                # a vehicle that lost its LoS may hold a wrong state and would spawn ghosts
                anchored = self._row_mask(los_rows)[m_row]
                cand = ~ok & ~fa & anchored
                if cand.any():
                    mean = self.vmean[m_row[cand]]
                    vt = recast_vt(self._antenna(mean), mean[:, 2], z[cand, 0], z[cand, 1],
                                   z[cand, 2])  # eq. (2)
                    veh = np.empty(len(vt), dtype=object)
                    veh[:] = [self.vid[r] for r in m_row[cand]]
                    self.buf_vt = np.concatenate([self.buf_vt, vt])
                    self.buf_vehicle = np.concatenate([self.buf_vehicle, veh])
                    self.buf_step = np.concatenate([self.buf_step,
                                                    np.full(len(vt), inp.step, dtype=np.int64)])
                    self.stats["new"] += len(vt)
        cvt_rows = np.unique(assoc_target[assoc_target >= 0])
        self._joint_update(assoc_row, assoc_z, assoc_target)
        if len(cvt_rows):
            counts = np.bincount(assoc_target[assoc_target >= 0], minlength=len(self.cvts))
            self.cvts.n_obs += counts
            self.cvts.last_seen[cvt_rows] = inp.step
        self._resample(rows, cvt_rows)
        self._after_update(assoc_row, assoc_target)
        self._recover_lost(rows)
        for r in rows:
            self.vseen[r] = seen_now.get(r, set())
        self.vage[rows] += 1
        if inp.step % cfg.cluster_every_steps == 0:
            self._establish(inp.step)
            self._merge_and_prune(inp.step)
            # vehicle "seen" sets refer to CVT ids, which survive merges and pruning unchanged

        # estimates: the weighted mean of each tracked vehicle's particles
        n = len(odo.vehicles)
        est = np.full((n, 3), np.nan)
        if len(rows):
            est[tracked] = weighted_mean(self.vx[rows], self.vlogw[rows])
        source = np.where(tracked, "slam", "unknown").astype(object)
        for i, v in enumerate(odo.vehicles.tolist()):
            if v in self._woken:
                source[i] = "wakeup"
        self._woken = set()
        return StepEstimate(inp.step, inp.time_s, odo.vehicles, est[:, 0], est[:, 1], est[:, 2],
                            source)

    def current_map(self) -> MapEstimate:
        """The CVT map: every mature CVT (``mature_observations`` associated measurements);
        tentative ones are left out."""
        mature = self.cvts.n_obs >= self.config.mature_observations
        mean, _ = self._vt_moments()
        cvts = [
            {"id": f"cvt{int(i)}", "position": [float(v) for v in m]}
            for i, m in zip(self.cvts.ids[mature], mean[mature])
        ]
        return MapEstimate(cvts=cvts, surfaces=[])


class ChannelSlam(CoopSlam):
    """The no-sharing ablation (``--method channel-slam``): each vehicle keeps its own VTs."""

    name = "channel-slam"
    share = False
