"""TCSE: cooperative SLAM with reflective mapping, its feedback and wake-up (Secs. III-B-VI).

``--method tcse`` runs :class:`~tcse_sumo.estimation.coop_slam.CoopSlam` and wakes up
newcomers that have no GNSS fix: once the map is reliable (at least ``wakeup_min_points``
mapped points: the base station and CVTs with ``wakeup_min_observations`` associated
measurements), a newcomer with at least ``wakeup_min_paths`` paths is positioned and
synchronised by Viterbi reflector decoding and constrained WLS
(:mod:`.geometrization`); its particles start around that estimate (source ``wakeup``). Until
then it is reported as ``unknown`` rather than guessed.

Reflective sensing and mapping (:mod:`.mapping`): mature CVTs found reflectors, associated to
CVTs by BP (eqs. 17-22); reflecting elements train each reflector's plane by FTRL (eqs. 29-30);
edges and the reflective probability (eqs. 31-34) can replace coop-slam's visibility constants
in the associations (``reflective_feedback``); reliable reflectors steer their CVTs' particles
(eqs. 23-24) and lend the vehicles their image points (Sec. VI), weighted by how well each
image point agrees with its CVT (``image_point_fusion``). The wake-up decodes against the
mapped CVT positions (with their reflectors' image points they coincide once the map has
converged).

Newcomers that do have a GNSS fix are checked by the same radio geometrization during their
first seconds (``relock_check``): a fix 2-3 sigma_G off can make the first association take a
reflection for the LoS and lock the filter onto a self-consistent wrong solution 20-30 m away;
when the map-based solution disagrees with the filter by more than ``relock_gate_m`` the
particles restart around it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import linear_sum_assignment

from ..configtools import check_positive
from ..errors import ConfigError, GeometryError
from ..geometry import wrap_angle
from ..rundir import RunInfo, StepInput
from .coop_slam import CoopSlam, CoopSlamConfig
from .association import bp_association, most_probable_association
from .gaussian import fuse_isotropic, predict_measurement, wrap_residual
from .mapping import (
    MappingConfig, Reflector, image_points, learn_many, reflecting_elements,
    reflective_probabilities,
)
from .particles import normalize_log_weights, weighted_mean, weighted_mean_cov
from .geometrization import WakeupResult, cwls_position, viterbi_decode

__all__ = ["TcseConfig", "Tcse"]


@dataclass(frozen=True)
class TcseConfig(CoopSlamConfig):
    """coop-slam settings plus the wake-up ones.

    Attributes
    ----------
    wakeup_min_paths : a newcomer needs this many paths (the paper: more than three)
    wakeup_min_points : mapped points (base station included) for the map to count as reliable
    wakeup_min_observations : associated measurements that make a CVT a mapped point
    wakeup_sigma_m : std of the relative-geometry mismatch in the Viterbi emission (eq. 37)
    wakeup_bias_step_m : grid step of the clock-bias search during decoding
    wakeup_max_rms : accept a solution whose normalised measurement residual RMS is below this
    wakeup_std_m : std of the particles drawn around an accepted solution (position and bias)
    wakeup_refine : refine the CWLS solution by maximum likelihood (Gauss-Newton on eq. 8)
    mapping : learn reflectors (Sec. IV) and feed them back (Sec. VI)
    reflective_feedback : use their reflective probability p_R (eq. 34) in the association of
        measurements to CVTs (eqs. 9-13) and in eta(rho_n = 0) of the reflector-CVT
        association (eq. 20); off by default because every form measured so far costs accuracy
        on paper_road (paired runs, ``benchmarks/bench_paired.py``): the learned reflective
        regions are the thin bands where past reflection points fell, and a legitimate
        reflection just outside them is suppressed. Hard 0/1 edges: median 0.118 vs 0.084 m
        (600 s); soft edges (``edge_softness_m = 1``): +0.018 m over 12 pairs of 300 s (worse
        in all 12), 0.090 vs 0.086 m and p90 0.49 vs 0.36 m over 4 pairs of 900 s; soft edges
        with ``reflective_floor = 0.5`` (p_R never below f0): +0.003 m at 300 s, equal at 900 s,
        and lower medians in 8 of the 9 mu_FA x p_d cells once converged (by <= 0.002 m)
    sampling_strategy : steer mapped CVTs' particles by their reflectors (eqs. 23-24)
    sampling_every_steps : the sampling strategy runs on the CVTs observed since its last run
        this often (every 5 steps saves ~0.5 ms per step but raised the median from 0.084 to
        0.091 m on paper_road)
    use_image_points : vehicles use a reliable reflector's image point R_l (eq. 4) for its CVT
    image_point_fusion : how: ``"adaptive"`` fuses R_l with the CVT's particle moments as two
        independent estimates (product of Gaussians), R_l with the per-axis variance
        max(image_point_std_m^2, m_l / 3), m_l the reflector's running mean squared distance
        between R_l and its CVT's mean (rate ``image_point_misfit_rate`` per associated step):
        a young plane learned from early, poor CVT estimates lags by 0.2-0.4 m and is then
        discounted; ``"replace"`` (the paper's Sec. VI) substitutes R_l with std
        image_point_std_m for the CVT. Measured on paper_road over 12 (traffic seed, estimator
        seed) pairs of 300 s: median 0.103 m (adaptive) vs 0.144 m (replace) vs 0.119 m
        (coop-slam); equal (0.085-0.086 m) at 900 s after 300 vehicles
    image_point_std_m : std of R_l [m] (the floor of the adaptive one)
    image_point_misfit_rate : EWMA rate of m_l, per step in which the CVT is associated
    reflector_min_observations : a CVT this mature without a reflector founds one
    reflector_sigma_m : spread of p(r_n | R_l) in the reflector-CVT association (eqs. 18-19)
        and the CVT weight update (eq. 23) [m]
    crossover_alpha, mutation_probability : alpha_C and p_M of eq. (24) (Table I)
    wakeup_with_gnss : also position newcomers that have a GNSS fix by radio geometrization
        (single snapshot) and start them from it when it agrees with the fix; off by default:
        on paper_road (600 s, after 300 vehicles) it gave a median of 0.090 m vs 0.084 m and a
        mean clock-bias error of 0.172 m vs 0.129 m, the single-shot errors outweighing the gain
        over the 5 m prior that the LoS-conditioned association already collapses
    wakeup_snapshots : decoded snapshots (steps with enough paths) combined, through the
        odometry, before waking a vehicle up: 1 is the paper's single-shot wake-up
    relock_check : newcomers that do have a GNSS fix are also positioned by radio
        geometrization (``wakeup_snapshots`` snapshots) during their first
        ``relock_window_steps``; if the filter's estimate is farther than ``relock_gate_m``
        (and 3 of its own std) from that map-based solution, the filter locked onto a wrong
        solution from a bad fix and its particles restart around the radio solution
    relock_gate_m, relock_window_steps : see relock_check
    relock_lost : also check a vehicle again when it is declared lost (its LoS unassociated
        for ``lost_after_steps``)
    edge_softness_m, reflective_floor : soft edges and a floor for p_R (``MappingConfig``;
        only with reflective_feedback)
    ftrl_offset_alpha : FTRL l_alpha of the plane offset d (``MappingConfig.l_alpha_offset``);
        None: Table I's l_alpha scaled by sigma_d / sigma_theta (per-coordinate units)
    reflector_min_elements : a reliable reflector (f_D >= 0.5) steers the filter (image
        points, CVT sampling) only once it has this many reflecting elements (0: the paper's
        f_D rule alone); early reflectors' image points are 0.2-0.4 m off
    """

    wakeup_min_paths: int = 4
    wakeup_min_points: int = 4
    wakeup_min_observations: int = 200
    wakeup_sigma_m: float = 1.0
    wakeup_bias_step_m: float = 0.5
    wakeup_max_rms: float = 3.0
    wakeup_std_m: float = 0.5
    wakeup_refine: bool = True
    wakeup_snapshots: int = 5
    wakeup_with_gnss: bool = False
    mapping: bool = True
    reflective_feedback: bool = False
    sampling_every_steps: int = 1
    use_image_points: bool = True
    image_point_std_m: float = 0.1
    sampling_strategy: bool = True
    reflector_min_observations: int = 200
    reflector_sigma_m: float = 0.3
    crossover_alpha: float = 0.95
    mutation_probability: float = 0.05
    ftrl_offset_alpha: float | None = 0.05
    edge_softness_m: float = 0.0
    reflective_floor: float = 0.0
    relock_check: bool = True
    relock_gate_m: float = 3.0
    relock_window_steps: int = 30
    relock_lost: bool = False
    reflector_min_elements: int = 0
    image_point_fusion: str = "adaptive"
    image_point_misfit_rate: float = 0.01

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.wakeup_snapshots < 1:
            raise ConfigError(f"wakeup_snapshots must be >= 1, got {self.wakeup_snapshots}")
        if self.relock_window_steps < 0:
            raise ConfigError(f"relock_window_steps must be >= 0, got {self.relock_window_steps}")
        if self.wakeup_min_paths < 3 or self.wakeup_min_points < 3:
            raise ConfigError("wakeup_min_paths and wakeup_min_points must be >= 3")
        check_positive(self, "wakeup_sigma_m", "wakeup_bias_step_m", "wakeup_max_rms",
                       "wakeup_std_m", "relock_gate_m", "image_point_std_m")
        if self.image_point_fusion not in ("adaptive", "replace"):
            raise ConfigError("image_point_fusion must be 'adaptive' or 'replace', got "
                              f"{self.image_point_fusion!r}")
        if not 0.0 < self.image_point_misfit_rate <= 1.0:
            raise ConfigError("image_point_misfit_rate must be in (0, 1], got "
                              f"{self.image_point_misfit_rate}")


class Tcse(CoopSlam):
    """coop-slam plus reflective mapping, its feedback and wake-up positioning (``--method tcse``)."""

    name = "tcse"
    config_class = TcseConfig

    def __init__(self, info: RunInfo, rng: np.random.Generator,
                 config: TcseConfig | None = None) -> None:
        super().__init__(info, rng, config or TcseConfig())
        sigma = info.noise.sigma_clock_m
        self._bias_grid = np.arange(-4 * sigma, 4 * sigma + 1e-9, self.config.wakeup_bias_step_m)
        self.stats.update({"wakeup_attempts": 0, "wakeups": 0})
        self._pending: dict[str, list] = {}  # decoded snapshots of vehicles waiting to wake
        ratio = info.noise.sigma_toa_m / max(np.deg2rad(info.noise.sigma_aoa_deg), 1e-6)
        self.mapping_config = MappingConfig(l_alpha_offset=self.config.ftrl_offset_alpha,
                                            offset_scale=ratio,
                                            edge_softness_m=self.config.edge_softness_m,
                                            reflective_floor=self.config.reflective_floor)
        self.lambda_ref = self.mapping_config.lambda_ref_factor * ratio**2  # Table I
        self.reflectors: list[Reflector] = []
        self.rho: dict[int, int] = {}  # CVT id -> reflector index (the rho_n of eq. 22)
        self._sampled: set[int] = set()  # CVT ids observed since the last sampling step
        self._cache: dict = {}  # per-step views of the map (:meth:`_reliable`)
        self._rho_version = 0  # bumped whenever rho changes
        self._checks: dict[str, list] = {}  # radio snapshots of GNSS newcomers (relock_check)
        self._checked: set[str] = set()  # vehicles whose check is done (or not needed)
        self._check_from: dict[str, int] = {}  # age at which a vehicle's check (re)started
        self.stats.update({"relock_checks": 0, "relocks": 0})
        self._rho_rows = None  # (key, reflector index per CVT row)
        self.stats.update({"reflectors": 0, "elements": 0})

    def mapped_points(self) -> np.ndarray:
        """(L, 3): the base station and the CVTs mature enough to decode against."""
        mature = self.cvts.n_obs >= self.config.wakeup_min_observations
        return np.concatenate([self.bs[None], self.cvts.mean[mature]])

    def decode(self, z: np.ndarray, cwls: bool = True):
        """Viterbi decoding and CWLS for one snapshot of a newcomer (P, 3) (world azimuth).

        With ``cwls=False`` the position is the mean of the paths recast (eq. 2) from their
        decoded points with the decoded grid bias, a start for :meth:`refine` only (no CWLS,
        no residual test: the caller tests the refined solution, :meth:`residual_rms`).

        Returns
        -------
        (WakeupResult, decoded points (P, 3), their covariances (P, 3, 3)) or None when the
        decoding is inconsistent
        """
        cfg = self.config
        points = self.mapped_points()
        decoded = viterbi_decode(z, points, cfg.wakeup_sigma_m, self._bias_grid)
        if len(set(decoded.assignment.tolist())) < len(z):
            return None  # two paths decoded to one point: not a consistent geometry
        if cwls:
            order = np.argsort(z[:, 0], kind="stable")  # the shortest path is the reference
            try:
                sol = cwls_position(z[order], points[decoded.assignment[order]], self.noise,
                                    antenna_height_m=self.h)
            except GeometryError:
                return None
            if not np.isfinite(sol.residual_rms) or sol.residual_rms > cfg.wakeup_max_rms:
                return None
        else:  # r = VT_p - kappa(d_p - b, theta_p, phi_p) for each path (eq. 2 inverted)
            u = np.stack([np.cos(z[:, 1]) * np.sin(z[:, 2]), np.sin(z[:, 1]) * np.sin(z[:, 2]),
                          np.cos(z[:, 2])], axis=1)
            pos = np.mean(points[decoded.assignment] - (z[:, :1] - decoded.bias_m) * u, axis=0)
            sol = WakeupResult(np.array([pos[0], pos[1], self.h]), decoded.bias_m, 0.0, 0, 0.0)
        idx = decoded.assignment
        tcov = np.zeros((len(idx), 3, 3))
        mapped = np.flatnonzero(self.cvts.n_obs >= cfg.wakeup_min_observations)
        cvt_of = idx > 0
        tcov[cvt_of] = self.cvts.cov[mapped[idx[cvt_of] - 1]]
        return sol, points[idx], tcov

    def follow(self, z: np.ndarray, guess: np.ndarray):
        """Associate a later snapshot by gating against the first one's solution (no decoding).

        ``guess`` is (x, y, b) now (the first solution moved by the odometry); each path takes
        the mapped point whose predicted (ToA, azimuth, polar) is closest in Mahalanobis
        distance (an optimal one-to-one assignment). Returns as :meth:`decode`, or None if a
        path is farther than 5 sigma from every point.
        """
        cfg = self.config
        points = self.mapped_points()
        ant = np.array([guess[0], guess[1], self.h])
        hz, _ = predict_measurement(points - ant, jacobian=False)
        hz[:, 0] += guess[2]
        spread = np.array([1.0 + self.noise.sigma_toa_m, self.noise.sigma_azimuth_rad + 0.05,
                           self.noise.sigma_polar_rad + 0.05])  # the guess is ~1 m off
        r = wrap_residual(z[:, None, :] - hz[None, :, :]) / spread
        cost = np.sum(r * r, axis=-1)  # (P, L)
        rows, cols = linear_sum_assignment(cost)
        if len(rows) < len(z) or np.any(cost[rows, cols] > 25.0 * 3):
            return None
        idx = np.empty(len(z), dtype=np.int64)
        idx[rows] = cols
        tcov = np.zeros((len(idx), 3, 3))
        mapped = np.flatnonzero(self.cvts.n_obs >= cfg.wakeup_min_observations)
        tcov[idx > 0] = self.cvts.cov[mapped[idx[idx > 0] - 1]]
        sol = WakeupResult(np.array([guess[0], guess[1], self.h]), float(guess[2]), 0.0, 0, 0.0)
        return sol, points[idx], tcov

    def refine(self, start: np.ndarray, snapshots: list) -> np.ndarray:
        """Maximum-likelihood (x, y, b) now from one or more decoded snapshots.

        Iterated Gauss-Newton on eq. (8) from the CWLS solution ``start`` (x, y, b) with a vague
        prior; each snapshot is (z (P, 3), points (P, 3), covariances (P, 3, 3), offset (2,))
        where offset is the odometry displacement from that snapshot to now: the vehicle was at
        (x, y) - offset, which is the same as the points shifted by + offset.
        """
        z = np.concatenate([snap[0] for snap in snapshots])[None]
        pts = np.concatenate([snap[1] + np.r_[snap[3], 0.0] for snap in snapshots])[None]
        cov = np.concatenate([snap[2] for snap in snapshots])[None]
        lin = self._vehicle_lin(pts, cov)
        mean, _, _, _ = self._gauss_newton(start[None], np.eye(3)[None] * 100.0**2, z,
                                           np.ones(z.shape[:2], dtype=bool), lin, iterations=5)
        return mean[0]

    def _particles_around(self, est: np.ndarray) -> np.ndarray:
        """(N_V, 3) vehicle particles (x, y, b) [m] drawn around a radio solution ``est`` (3,)
        with std ``wakeup_std_m`` (wake-up, and a relock of a GNSS newcomer)."""
        nv, std = self.config.n_vehicle_particles, self.config.wakeup_std_m
        parts = np.empty((nv, 3))
        parts[:, :2] = est[:2] + self.rng.standard_normal((nv, 2)) * std
        parts[:, 2] = est[2] + self.rng.standard_normal(nv) * std
        return parts

    def _move_snapshots(self, stored: dict[str, list], odo) -> None:
        """Carry stored snapshots (``snap[3]``: the (2,) displacement [m] since the snapshot)
        forward by one slot of each vehicle's odometry, so they refer to its position now."""
        if not stored:
            return
        index = {v: i for i, v in enumerate(odo.vehicles.tolist())}
        for v, snaps in stored.items():
            i = index.get(v)
            if i is None or not snaps:
                continue
            move = self.info.slot_s * odo.speed_mps[i] * np.array(
                [np.cos(odo.heading_rad[i]), np.sin(odo.heading_rad[i])])
            for snap in snaps:
                snap[3] += move

    def residual_rms(self, est: np.ndarray, snapshots: list) -> float:
        """RMS of the snapshots' measurement residuals at (x, y, b) ``est``, in units of the
        measurement std (ToA, azimuth, polar; eq. 8)."""
        z = np.concatenate([snap[0] for snap in snapshots])[None]
        pts = np.concatenate([snap[1] + np.r_[snap[3], 0.0] for snap in snapshots])[None]
        cov = np.zeros(pts.shape + (3,))
        h, _, _ = self._vehicle_lin(pts, cov)(est[None, None], jacobian=False)
        r = wrap_residual(z - h[:, 0]) / np.sqrt(np.diag(self.R))
        return float(np.sqrt(np.mean(r * r)))

    def _sync_vehicles(self, inp: StepInput) -> None:
        """As coop-slam; with ``wakeup_with_gnss``, a newcomer that has a GNSS fix is also
        positioned by radio geometrization when the map is reliable, and starts from that
        (sub-metre) solution instead of the 5 m GNSS prior if the two agree within 3 sigma_G."""
        known = set(self.vid)
        super()._sync_vehicles(inp)
        cfg = self.config
        if not cfg.wakeup_with_gnss or len(inp.measurements) == 0:
            return
        new = [i for i, v in enumerate(self.vid) if v not in known and v not in self._woken]
        if not new or len(self.mapped_points()) < cfg.wakeup_min_points:
            return
        odo, meas = inp.odometry, inp.measurements
        heading = dict(zip(odo.vehicles.tolist(), odo.heading_rad.tolist()))
        fix = dict(zip(odo.vehicles.tolist(), odo.gnss_xy.tolist()))
        vehicles = meas.vehicles.tolist()
        nv = cfg.n_vehicle_particles
        for r in new:
            vid = self.vid[r]
            mine = np.array([j for j, v in enumerate(vehicles) if v == vid], dtype=np.int64)
            if len(mine) < cfg.wakeup_min_paths:
                continue
            z = np.stack([meas.toa_m[mine], wrap_angle(meas.azimuth_rad[mine] + heading[vid]),
                          meas.polar_rad[mine]], axis=1)
            out = self.decode(z)
            if out is None:
                continue
            sol, points, tcov = out
            est = np.array([sol.position[0], sol.position[1], sol.bias_m])
            if cfg.wakeup_refine:
                est = self.refine(est, [[z, points, tcov, np.zeros(2)]])
            if np.hypot(*(est[:2] - np.asarray(fix[vid]))) > 3 * self.info.noise.sigma_gnss_m:
                continue  # the radio solution contradicts the fix: keep the GNSS prior
            self.vx[r] = self._particles_around(est)
            self.vlogw[r] = -np.log(nv)
            self.stats["gnss_wakeups"] = self.stats.get("gnss_wakeups", 0) + 1

    def _initialise_without_fix(self, inp: StepInput) -> None:
        cfg = self.config
        odo, meas = inp.odometry, inp.measurements
        known = set(self.vid)
        waiting = [i for i, v in enumerate(odo.vehicles.tolist()) if v not in known]
        # forget vehicles that left while waiting; move the stored snapshots with the odometry
        present = set(odo.vehicles.tolist())
        self._pending = {v: snaps for v, snaps in self._pending.items() if v in present}
        self._move_snapshots(self._pending, odo)
        if not waiting or len(meas) == 0:
            return
        if len(self.mapped_points()) < cfg.wakeup_min_points:
            return
        vehicles = meas.vehicles.tolist()
        for i in waiting:
            vid = odo.vehicles[i]
            mine = np.array([j for j, v in enumerate(vehicles) if v == vid], dtype=np.int64)
            if len(mine) < cfg.wakeup_min_paths:
                continue  # fewer than 4 usable paths: wait
            self.stats["wakeup_attempts"] += 1
            z = np.stack([meas.toa_m[mine], wrap_angle(meas.azimuth_rad[mine] + odo.heading_rad[i]),
                          meas.polar_rad[mine]], axis=1)
            snaps = self._pending.setdefault(vid, [])
            if snaps:  # the first snapshot fixed the geometry: track it instead of decoding
                out = self.follow(z, snaps[0][4] + np.r_[snaps[0][3], 0.0])
            else:
                out = self.decode(z)
            if out is None:
                continue
            sol, points, tcov = out
            start_now = np.array([sol.position[0], sol.position[1], sol.bias_m])
            snaps.append([z, points, tcov, np.zeros(2), start_now])
            if len(snaps) < cfg.wakeup_snapshots:
                continue
            start = snaps[0][4] + np.r_[snaps[0][3], 0.0]
            est = self.refine(start, snaps) if cfg.wakeup_refine else start
            del self._pending[vid]
            self._add_vehicles([vid], self._particles_around(est)[None])
            self._woken.add(vid)
            self._checked.add(vid)  # radio-positioned already: no relock check
            self.stats["wakeups"] += 1

    # -- reflective sensing and mapping (Sec. IV) and its feedback (Sec. VI) -----------------

    def step(self, inp: StepInput):
        self._cache = {}  # per-step views of the map (:meth:`_reliable`), cleared on change
        out = super().step(inp)
        if self.config.relock_check:
            self._check_newcomers(inp)
        return out

    def _recover_lost(self, rows: np.ndarray) -> None:
        """As coop-slam (a 3 m re-spread); with ``relock_lost`` a lost vehicle is also checked
        again by radio geometrization, as a newcomer (:meth:`_check_newcomers`)."""
        cfg = self.config
        if cfg.relock_check and cfg.relock_lost:
            for r in rows[self.vlost[rows] >= cfg.lost_after_steps]:
                vid = self.vid[r]
                if vid in self._checked and vid not in self._checks:
                    self._checked.discard(vid)
                    self._check_from[vid] = int(self.vage[r])
        super()._recover_lost(rows)

    def _check_newcomers(self, inp: StepInput) -> None:
        """Radio-geometrization check of newcomers that started from a GNSS fix.

        A fix 2-3 sigma_G off can make the first association pick a reflection as the LoS; the
        filter then locks onto a self-consistent wrong solution 20-30 m away that the
        lost-LoS recovery (a 3 m re-spread around it) cannot leave. During a newcomer's first
        ``relock_window_steps`` the wake-up pipeline (Viterbi decoding against the map,
        eqs. 35-43, then the ML refinement over ``wakeup_snapshots`` snapshots in place of
        CWLS, with a residual test) runs
        alongside the filter; when it disagrees with the filter's estimate by more than
        ``relock_gate_m`` and 3 of the filter's own std, the particles restart around the
        radio solution, as for a wake-up. Otherwise the filter is left alone.
        """
        cfg = self.config
        odo, meas = inp.odometry, inp.measurements
        present = set(odo.vehicles.tolist())
        self._checks = {v: s for v, s in self._checks.items() if v in present}
        self._checked &= present
        self._check_from = {v: a for v, a in self._check_from.items() if v in present}
        self._move_snapshots(self._checks, odo)
        if len(meas) == 0 or len(self.mapped_points()) < cfg.wakeup_min_points:
            return
        todo = [(r, v) for r, v in enumerate(self.vid) if v not in self._checked]
        if not todo:
            return
        heading = dict(zip(odo.vehicles.tolist(), odo.heading_rad.tolist()))
        vehicles = np.asarray(meas.vehicles)
        for r, vid in todo:
            if self.vage[r] - self._check_from.get(vid, 0) > cfg.relock_window_steps:
                self._checked.add(vid)
                self._checks.pop(vid, None)
                continue
            mine = np.flatnonzero(vehicles == vid)
            if len(mine) < cfg.wakeup_min_paths:
                continue
            z = np.stack([meas.toa_m[mine], wrap_angle(meas.azimuth_rad[mine] + heading[vid]),
                          meas.polar_rad[mine]], axis=1)
            snaps = self._checks.setdefault(vid, [])
            if snaps:
                out = self.follow(z, snaps[0][4] + np.r_[snaps[0][3], 0.0])
            else:  # Viterbi only; the ML refinement below replaces CWLS
                out = self.decode(z, cwls=False)
            if out is None:
                continue
            sol, points, tcov = out
            snaps.append([z, points, tcov, np.zeros(2),
                          np.array([sol.position[0], sol.position[1], sol.bias_m])])
            if len(snaps) < cfg.wakeup_snapshots:
                continue
            start = snaps[0][4] + np.r_[snaps[0][3], 0.0]
            est = self.refine(start, snaps)
            del self._checks[vid]
            self._checked.add(vid)
            self.stats["relock_checks"] += 1
            if self.residual_rms(est, snaps) > cfg.wakeup_max_rms:
                continue  # the radio solution does not explain its own paths: no verdict
            mean, cov = weighted_mean_cov(self.vx[r], self.vlogw[r])
            std = np.sqrt(max(np.linalg.eigvalsh(cov[:2, :2])[-1], 0.0))
            if np.hypot(*(est[:2] - mean[:2])) <= max(cfg.relock_gate_m, 3.0 * std):
                continue
            nv = cfg.n_vehicle_particles
            self.vx[r] = self._particles_around(est)
            self.vlogw[r] = -np.log(nv)
            self.vlost[r] = 0
            self.stats["relocks"] += 1

    def _reliable(self):
        """The map as the vehicles see it, per CVT row: its reflector index (-1: none), whether
        that reflector is reliable (f_D >= 0.5) and its image point R_l (eq. 4) where it is.

        Cached until the map changes (the cache is cleared at each step, and by the mapping
        steps of :meth:`_after_update`).
        """
        out = self._cache.get("reliable")
        if out is not None:
            return out
        key = (self.cvts.ids.tobytes(), self._rho_version)
        if self._rho_rows is None or self._rho_rows[0] != key:  # rho or the CVT rows changed
            self._rho_rows = (key, np.array([self.rho.get(c, -1) for c in self.cvts.ids.tolist()],
                                            dtype=np.int64))
        refl = self._rho_rows[1]
        reliable = np.zeros(len(refl), dtype=bool)
        images = np.zeros((len(refl), 3))
        has = refl >= 0
        if self.reflectors and has.any():
            dens = np.array([r.density_factor() for r in self.reflectors])
            count = np.array([r.count for r in self.reflectors])
            pts = image_points(self.reflectors, self.bs)
            reliable[has] = (dens[refl[has]] >= 0.5) & (
                count[refl[has]] >= self.config.reflector_min_elements)
            images[reliable] = pts[refl[reliable]]
        out = self._cache["reliable"] = (refl, reliable, images)
        return out

    def _vt_moments(self) -> tuple[np.ndarray, np.ndarray]:
        """Vehicles use a reliable reflector's image point R_l (eq. 4) for its CVT (Sec. VI):
        a plane learned from thousands of reflecting elements locates the VT better than the
        CVT's particle cloud, once it has forgotten the CVT's early estimates
        (``image_point_fusion``)."""
        mean, cov = self.cvts.mean, self.cvts.cov
        if not (self.config.mapping and self.config.use_image_points) or not self.rho:
            return mean, cov
        out = self._cache.get("vt_moments")
        if out is not None:
            return out
        refl, reliable, images = self._reliable()
        if reliable.any():
            mean, cov = mean.copy(), cov.copy()
            j = np.flatnonzero(reliable)
            var = np.full(j.size, self.config.image_point_std_m**2)
            if self.config.image_point_fusion == "replace":
                mean[j], cov[j] = images[j], var[:, None, None] * np.eye(3)
            else:  # R_l and the CVT as two estimates of the VT, R_l discounted by its misfit
                misfit = np.array([self.reflectors[l].misfit_m2 for l in refl[j]])
                var = np.maximum(var, np.nan_to_num(misfit / 3, nan=np.inf))
                mean[j], cov[j] = fuse_isotropic(mean[j], cov[j], images[j], var)
        self._cache["vt_moments"] = (mean, cov)
        return mean, cov

    def _track_misfit(self, rows: np.ndarray) -> None:
        """m_l <- (1 - a) m_l + a |R_l - mean of CVT row|^2 for the CVT rows (K,) associated
        at this step that have a reflector (``image_point_fusion = "adaptive"``)."""
        refl = self._reliable()[0][rows]
        rows, refl = rows[refl >= 0], refl[refl >= 0]
        if rows.size == 0:
            return
        d2 = np.sum((image_points(self.reflectors, self.bs)[refl] - self.cvts.mean[rows]) ** 2,
                    axis=1)
        a = self.config.image_point_misfit_rate
        for l, v in zip(refl.tolist(), d2.tolist()):
            r = self.reflectors[l]
            r.misfit_m2 = v if np.isnan(r.misfit_m2) else (1 - a) * r.misfit_m2 + a * v

    def _reflective_probability(self, antenna: np.ndarray, p_vis: np.ndarray) -> None:
        """p_R of eq. (34) from the mapped reflector of each CVT (eqs. 9-13, 20)."""
        if not (self.config.mapping and self.config.reflective_feedback) or not self.rho:
            return
        refl = self._reliable()[0]
        j = np.flatnonzero(refl >= 0)
        if j.size == 0:
            return
        l = refl[j]
        p_r = reflective_probabilities([self.reflectors[i] for i in l], antenna, self.bs)
        live = np.array([self.reflectors[i].density_factor() > 0 for i in l])
        p_vis[:, 1 + j[live]] = p_r[:, live]

    def _after_update(self, assoc_row: np.ndarray, assoc_target: np.ndarray) -> None:
        cfg = self.config
        self._cache = {}  # the CVTs were updated
        if not cfg.mapping or len(self.cvts) == 0:
            return
        step = self._step
        if step % cfg.cluster_every_steps == 0:
            self._associate_reflectors(assoc_row, assoc_target)
            self._cache = {}
        # reflecting elements of this step's paths (Sec. IV-A), per reflector
        cv = assoc_target >= 0
        if cv.any():
            refl = self._reliable()[0][assoc_target[cv]]
            use = refl >= 0
            if use.any():
                mean = weighted_mean(self.vx[assoc_row[cv][use]], self.vlogw[assoc_row[cv][use]])
                ant = self._antenna(mean)
                pts, th, ph = reflecting_elements(self.cvts.mean[assoc_target[cv][use]], ant,
                                                  self.bs)
                learn_many(self.reflectors, refl[use], pts, th, ph)  # eqs. (29)-(30)
                self.stats["elements"] += int(use.sum())
                if cfg.image_point_fusion == "adaptive":
                    self._track_misfit(np.unique(assoc_target[cv][use]))
        if step % self.mapping_config.edge_every_steps == 0:
            for r in self.reflectors:
                r.estimate_edge()  # eqs. (31)-(32)
        self._cache = {}  # planes and edges moved
        if cfg.sampling_strategy:
            if cfg.sampling_every_steps == 1:
                self._sampling_strategy(np.unique(assoc_target[cv]))
            else:
                self._sampled.update(self.cvts.ids[assoc_target[cv]].tolist())  # ids survive merges
                if step % cfg.sampling_every_steps == 0:
                    rows = np.flatnonzero(np.isin(self.cvts.ids, list(self._sampled)))
                    self._sampling_strategy(rows)
                    self._sampled = set()
        self._cache = {}

    def _associate_reflectors(self, assoc_row: np.ndarray, assoc_target: np.ndarray) -> None:
        """Reflector-CVT association by BP (Sec. III-B, eqs. 17-22); new reflectors.

        ``assoc_row``, ``assoc_target`` (K,): this step's associations (vehicle row, CVT row;
        -2 the base station), the observers of eq. (20).
        """
        cfg = self.config
        mature = np.flatnonzero((self.cvts.n_obs >= cfg.reflector_min_observations)
                                & (self.cvts.mean[:, 2] > 0.0))  # below ground: ground-type, rho=0
        if mature.size == 0:
            return
        self._rho_version += 1
        if self.reflectors:
            images = image_points(self.reflectors, self.bs)  # R_l (eq. 4)
            d2 = np.sum((self.cvts.mean[mature][:, None] - images[None]) ** 2, axis=-1)
            var = cfg.reflector_sigma_m**2 + np.trace(
                self.cvts.cov[mature], axis1=1, axis2=2)[:, None] / 3
            # xi(gamma_l = n) of eqs. (18)-(19): Gaussian similarity of the CVT and the image
            # point, against a new-reflector density of 1e-3 per m^3
            beta = np.exp(-0.5 * d2 / var) / (2 * np.pi * var) ** 1.5 * 1e3  # (C, L)
            eta0 = np.ones(len(mature))  # eta(rho_n = 0): no reflective evidence
            if cfg.reflective_feedback:
                eta0 = self._no_reflector_belief(mature, np.argmax(beta, axis=1), assoc_row,
                                                 assoc_target)
            prob, _ = bp_association(beta, eta0)  # (L, C + 1), eq. (21)
            best = most_probable_association(prob)  # eq. (22), one CVT per reflector
            self.rho = {}
            for l, n in enumerate(best):
                if n > 0:
                    self.rho[int(self.cvts.ids[mature[n - 1]])] = l
        self._merge_reflectors()
        images = image_points(self.reflectors, self.bs)
        for n in mature:
            cid = int(self.cvts.ids[n])
            if cid in self.rho:
                continue
            near = np.linalg.norm(images - self.cvts.mean[n], axis=1) if len(images) else []
            if len(near) and near.min() < cfg.merge_distance_m:
                continue  # its reflector exists (taken by a closer CVT): no duplicate
            # a mature CVT that no reflector explains: a new reflector
            self.reflectors.append(Reflector.from_cvt(self.cvts.mean[n], self.bs,
                                                      self.mapping_config, self.lambda_ref))
            self.rho[cid] = len(self.reflectors) - 1
            self.stats["reflectors"] += 1

    def _no_reflector_belief(self, mature: np.ndarray, candidate: np.ndarray,
                             assoc_row: np.ndarray, assoc_target: np.ndarray) -> np.ndarray:
        """eta(rho_n = 0) of eq. (20) for the mature CVT rows (C,).

        The probability that CVT n's observations are not a reflection off its candidate
        reflector l (``candidate`` (C,), the one whose image point is closest in eq. 18):
        p_O = 1 - p_d p_R(x_m; R_l) (eq. 34) averaged over the vehicles m that observed n at
        this step (the integral over z of eq. 20 is 1), floored at 0.01 so that a reflective
        region alone cannot link a CVT far from the image point. 1 for CVTs not observed now.
        """
        out = np.ones(len(mature))
        where = np.full(len(self.cvts), -1)
        where[mature] = np.arange(len(mature))
        obs = assoc_target >= 0
        k = where[assoc_target[obs]]
        seen = k >= 0
        if not seen.any():
            return out
        k, rows = k[seen], assoc_row[obs][seen]
        p_r = reflective_probabilities(self.reflectors, self._antenna(self.vmean[rows]),
                                       self.bs)[np.arange(len(k)), candidate[k]]  # eq. (34)
        p_o = np.bincount(k, weights=1.0 - self.p_d * p_r, minlength=len(mature))
        count = np.bincount(k, minlength=len(mature))
        has = count > 0
        out[has] = np.maximum(p_o[has] / count[has], 0.01)
        return out

    def _merge_reflectors(self) -> None:
        """Reflectors whose image points converged within ``merge_distance_m`` are one surface:
        keep the one with more elements (CVT links to the other move to it)."""
        i = 0
        while i < len(self.reflectors):
            img = self.reflectors[i].image_point(self.bs)
            j = i + 1
            while j < len(self.reflectors):
                if np.linalg.norm(self.reflectors[j].image_point(self.bs) - img) < self.config.merge_distance_m:
                    keep, drop = (i, j) if self.reflectors[i].count >= self.reflectors[j].count else (j, i)
                    self.reflectors[keep].count += self.reflectors[drop].count
                    self.reflectors[i] = self.reflectors[keep]
                    del self.reflectors[j]
                    self.rho = {c: (i if l in (i, j) else (l - 1 if l > j else l))
                                for c, l in self.rho.items()}
                    img = self.reflectors[i].image_point(self.bs)
                else:
                    j += 1
            i += 1

    def _sampling_strategy(self, cvt_rows: np.ndarray) -> None:
        """Weight update (eq. 23) and crossover / mutation (eq. 24) of mapped CVTs' particles."""
        cfg = self.config
        nc = cfg.n_cvt_particles
        _, reliable, images = self._reliable()
        rows = cvt_rows[reliable[cvt_rows]]
        if rows.size == 0:
            return
        b = len(rows)
        x = self.cvts.x[rows]  # (B, N, 3)
        dev = x - images[rows][:, None]
        d2 = dev[..., 0] ** 2 + dev[..., 1] ** 2 + dev[..., 2] ** 2
        lw = normalize_log_weights(self.cvts.logw[rows] - 0.5 * d2 / cfg.reflector_sigma_m**2)
        w = np.exp(lw)
        n_eff = np.clip(np.floor(1.0 / np.sum(w**2, axis=1)), 1, nc - 1).astype(int)  # step 1
        order = np.argsort(-lw, axis=1)  # step 2: by descending weight
        rank = np.empty_like(order)
        bi = np.arange(b)[:, None]
        rank[bi, order] = np.arange(nc)[None]
        low = rank >= n_eff[:, None]  # lower-weighted particles
        partner_rank = (self.rng.random(low.shape) * n_eff[:, None]).astype(int)
        partner = order[bi, partner_rank]  # a higher-weighted one
        xh = x[bi, partner]
        mutate = self.rng.random(low.shape) <= cfg.mutation_probability
        a = cfg.crossover_alpha
        crossed = np.where(mutate[..., None], a * (2 * xh - x) + (1 - a) * xh,
                           a * x + (1 - a) * xh)  # step 3, eq. (24)
        self.cvts.x[rows] = np.where(low[..., None], crossed, x)
        high_mean = np.log(np.sum(np.where(low, 0.0, w), axis=1) / n_eff)
        self.cvts.logw[rows] = normalize_log_weights(np.where(low, high_mean[:, None], lw))
        self.cvts.refresh(rows)

    def current_map(self):
        self._cache = {}
        out = super().current_map()
        surfaces = []
        for l, r in enumerate(self.reflectors):
            if r.count == 0:
                continue
            surfaces.append({"id": f"reflector{l}", "normal": [float(v) for v in r.normal],
                             "offset": r.offset, "edge": [[float(v) for v in p] for p in r.edge],
                             "image_point": [float(v) for v in r.image_point(self.bs)],
                             "elements": int(r.count)})
        return type(out)(cvts=out.cvts, surfaces=surfaces)

