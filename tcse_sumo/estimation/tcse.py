"""TCSE (work in progress): cooperative SLAM with reflective mapping and wake-up (Secs. IV-VI).

``--method tcse`` runs :class:`~tcse_sumo.estimation.coop_slam.CoopSlam` and wakes up
newcomers that have no GNSS fix: once the map is reliable (at least ``wakeup_min_points``
mapped points: the base station and CVTs with ``wakeup_min_observations`` associated
measurements), a newcomer with at least ``wakeup_min_paths`` paths is positioned and
synchronised by Viterbi reflector decoding and constrained WLS
(:mod:`.geometrization`); its particles start around that estimate (source ``wakeup``). Until
then it is reported as ``unknown`` rather than guessed.

Reflective sensing and mapping (:mod:`.mapping`): mature CVTs found reflectors, associated to
CVTs by BP (eqs. 17-22); reflecting elements train each reflector's plane by FTRL (eqs. 29-30);
edges and the reflective probability (eqs. 31-34) replace coop-slam's visibility constants in
the association; reliable reflectors steer their CVTs' particles (eqs. 23-24). The wake-up
decodes against the mapped CVT positions (with their reflectors' image points they coincide
once the map has converged).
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
from .gaussian import predict_measurement, wrap_residual
from .mapping import (
    MappingConfig, Reflector, learn_many, reflecting_elements, reflective_probabilities,
)
from .particles import normalize_log_weights, weighted_mean_cov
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
    reflective_feedback : use their reflective probability in the association (eqs. 9-13);
        off by default: measured on paper_road (600 s, after 300 vehicles) it raises the median
        error from 0.092 m to 0.130 m (0.111 m with the edges grown by 3 m): the 8-point edges
        of the reflective regions cut off legitimate reflections near their borders
    sampling_strategy : steer mapped CVTs' particles by their reflectors (eqs. 23-24)
    sampling_every_steps : the sampling strategy runs on the CVTs observed since its last run
        this often (every 5 steps saves ~0.5 ms per step but raised the median from 0.084 to
        0.091 m on paper_road)
    use_image_points, image_point_std_m : vehicles use a reliable reflector's image point (with
        this std) in place of its CVT's particle moments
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

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.wakeup_snapshots < 1:
            raise ConfigError(f"wakeup_snapshots must be >= 1, got {self.wakeup_snapshots}")
        if self.wakeup_min_paths < 3 or self.wakeup_min_points < 3:
            raise ConfigError("wakeup_min_paths and wakeup_min_points must be >= 3")
        check_positive(self, "wakeup_sigma_m", "wakeup_bias_step_m", "wakeup_max_rms",
                       "wakeup_std_m")


class Tcse(CoopSlam):
    """coop-slam with wake-up positioning of GNSS-less newcomers (``--method tcse``)."""

    name = "tcse"
    config_class = TcseConfig

    def __init__(self, info: RunInfo, rng: np.random.Generator,
                 config: TcseConfig | None = None) -> None:
        super().__init__(info, rng, config or TcseConfig())
        sigma = info.noise.sigma_clock_m
        self._bias_grid = np.arange(-4 * sigma, 4 * sigma + 1e-9, self.config.wakeup_bias_step_m)
        self.stats.update({"wakeup_attempts": 0, "wakeups": 0})
        self._pending: dict[str, list] = {}  # decoded snapshots of vehicles waiting to wake
        self.mapping_config = MappingConfig()
        ratio = info.noise.sigma_toa_m / max(np.deg2rad(info.noise.sigma_aoa_deg), 1e-6)
        self.lambda_ref = self.mapping_config.lambda_ref_factor * ratio**2  # Table I
        self.reflectors: list[Reflector] = []
        self.rho: dict[int, int] = {}  # CVT id -> reflector index (the rho_n of eq. 22)
        self._sampled: set[int] = set()  # CVT ids observed since the last sampling step
        self.stats.update({"reflectors": 0, "elements": 0})

    def mapped_points(self) -> np.ndarray:
        """(L, 3): the base station and the CVTs mature enough to decode against."""
        mature = self.cvts.n_obs >= self.config.wakeup_min_observations
        return np.concatenate([self.bs[None], self.cvts.mean[mature]])

    def decode(self, z: np.ndarray):
        """Viterbi decoding and CWLS for one snapshot of a newcomer (P, 3) (world azimuth).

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
        order = np.argsort(z[:, 0], kind="stable")  # the shortest path is the reference
        try:
            sol = cwls_position(z[order], points[decoded.assignment[order]], self.noise,
                                antenna_height_m=self.h)
        except GeometryError:
            return None
        if not np.isfinite(sol.residual_rms) or sol.residual_rms > cfg.wakeup_max_rms:
            return None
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
            self.vx[r, :, :2] = est[:2] + self.rng.standard_normal((nv, 2)) * cfg.wakeup_std_m
            self.vx[r, :, 2] = est[2] + self.rng.standard_normal(nv) * cfg.wakeup_std_m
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
        for i in waiting:
            snaps = self._pending.get(odo.vehicles[i])
            if snaps:
                step = self.info.slot_s * odo.speed_mps[i] * np.array(
                    [np.cos(odo.heading_rad[i]), np.sin(odo.heading_rad[i])])
                for snap in snaps:
                    snap[3] += step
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
            nv = cfg.n_vehicle_particles
            parts = np.empty((1, nv, 3))
            parts[0, :, :2] = est[:2] + self.rng.standard_normal((nv, 2)) * cfg.wakeup_std_m
            parts[0, :, 2] = est[2] + self.rng.standard_normal(nv) * cfg.wakeup_std_m
            self._add_vehicles([vid], parts)
            self._woken.add(vid)
            self.stats["wakeups"] += 1

    # -- reflective sensing and mapping (Sec. IV) and its feedback (Sec. VI) -----------------

    def _vt_moments(self) -> tuple[np.ndarray, np.ndarray]:
        """Vehicles use a reliable reflector's image point R_l (eq. 4) for its CVT (Sec. VI):
        a plane learned from thousands of reflecting elements locates the VT better than the
        CVT's particle cloud."""
        mean, cov = self.cvts.mean, self.cvts.cov
        if not (self.config.mapping and self.config.use_image_points) or not self.rho:
            return mean, cov
        mean, cov = mean.copy(), cov.copy()
        var = self.config.image_point_std_m**2 * np.eye(3)
        for j, cid in enumerate(self.cvts.ids.tolist()):
            l = self.rho.get(int(cid))
            if l is not None and self.reflectors[l].density_factor() >= 0.5:
                mean[j] = self.reflectors[l].image_point(self.bs)
                cov[j] = var
        return mean, cov

    def _reflective_probability(self, antenna: np.ndarray, p_vis: np.ndarray) -> None:
        """p_R of eq. (34) from the mapped reflector of each CVT (eqs. 9-13, 20)."""
        if not (self.config.mapping and self.config.reflective_feedback) or not self.rho:
            return
        cols = [(j, self.rho[int(c)]) for j, c in enumerate(self.cvts.ids.tolist())
                if int(c) in self.rho]
        if not cols:
            return
        j, l = map(np.asarray, zip(*cols))
        p_r = reflective_probabilities([self.reflectors[i] for i in l], antenna, self.bs)
        live = np.array([self.reflectors[i].density_factor() > 0 for i in l])
        p_vis[:, 1 + j[live]] = p_r[:, live]

    def _after_update(self, assoc_row: np.ndarray, assoc_target: np.ndarray) -> None:
        cfg = self.config
        if not cfg.mapping or len(self.cvts) == 0:
            return
        step = self._step
        if step % cfg.cluster_every_steps == 0:
            self._associate_reflectors()
        # reflecting elements of this step's paths (Sec. IV-A), per reflector
        cv = assoc_target >= 0
        if cv.any():
            ids = self.cvts.ids[assoc_target[cv]]
            refl = np.array([self.rho.get(int(c), -1) for c in ids])
            use = refl >= 0
            if use.any():
                mean, _ = weighted_mean_cov(self.vx[assoc_row[cv][use]],
                                            self.vlogw[assoc_row[cv][use]])
                ant = self._antenna(mean)
                pts, th, ph = reflecting_elements(self.cvts.mean[assoc_target[cv][use]], ant,
                                                  self.bs)
                learn_many(self.reflectors, refl[use], pts, th, ph)  # eqs. (29)-(30)
                self.stats["elements"] += int(use.sum())
        if step % self.mapping_config.edge_every_steps == 0:
            for r in self.reflectors:
                r.estimate_edge()  # eqs. (31)-(32)
        if cfg.sampling_strategy:
            self._sampled.update(self.cvts.ids[assoc_target[cv]].tolist())  # ids survive merges
            if step % cfg.sampling_every_steps == 0:
                rows = np.flatnonzero(np.isin(self.cvts.ids, list(self._sampled)))
                self._sampling_strategy(rows)
                self._sampled = set()

    def _associate_reflectors(self) -> None:
        """Reflector-CVT association by BP (Sec. III-B, eqs. 17-22); new reflectors."""
        cfg = self.config
        mature = np.flatnonzero((self.cvts.n_obs >= cfg.reflector_min_observations)
                                & (self.cvts.mean[:, 2] > 0.0))  # below ground: ground-type, rho=0
        if mature.size == 0:
            return
        if self.reflectors:
            images = np.array([r.image_point(self.bs) for r in self.reflectors])  # R_l (eq. 4)
            d2 = np.sum((self.cvts.mean[mature][:, None] - images[None]) ** 2, axis=-1)
            var = cfg.reflector_sigma_m**2 + np.trace(
                self.cvts.cov[mature], axis1=1, axis2=2)[:, None] / 3
            # xi(gamma_l = n) of eqs. (18)-(19): Gaussian similarity of the CVT and the image
            # point, against a new-reflector density of 1e-3 per m^3; eta(rho_n = 0) = 1
            beta = np.exp(-0.5 * d2 / var) / (2 * np.pi * var) ** 1.5 * 1e3  # (C, L)
            prob, _ = bp_association(beta, np.ones(len(mature)))  # (L, C + 1), eq. (21)
            best = most_probable_association(prob)  # eq. (22), one CVT per reflector
            self.rho = {}
            for l, n in enumerate(best):
                if n > 0:
                    self.rho[int(self.cvts.ids[mature[n - 1]])] = l
        self._merge_reflectors()
        images = np.array([r.image_point(self.bs) for r in self.reflectors]).reshape(-1, 3)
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
        rows, images = [], []
        for c in cvt_rows:
            l = self.rho.get(int(self.cvts.ids[c]))
            if l is not None and self.reflectors[l].density_factor() >= 0.5:
                rows.append(c)
                images.append(self.reflectors[l].image_point(self.bs))
        if not rows:
            return
        rows, images = np.asarray(rows), np.asarray(images)
        x = self.cvts.x[rows]  # (B, N, 3)
        d2 = np.sum((x - images[:, None]) ** 2, axis=-1)
        lw = normalize_log_weights(self.cvts.logw[rows] - 0.5 * d2 / cfg.reflector_sigma_m**2)
        w = np.exp(lw)
        n_eff = np.clip(np.floor(1.0 / np.sum(w**2, axis=1)), 1, nc - 1).astype(int)  # step 1
        order = np.argsort(-lw, axis=1)  # step 2: by descending weight
        rank = np.empty_like(order)
        np.put_along_axis(rank, order, np.arange(nc)[None].repeat(len(rows), 0), axis=1)
        low = rank >= n_eff[:, None]  # lower-weighted particles
        partner_rank = (self.rng.random(low.shape) * n_eff[:, None]).astype(int)
        partner = np.take_along_axis(order, partner_rank, axis=1)  # a higher-weighted one
        xh = np.take_along_axis(x, partner[..., None], axis=1)
        mutate = self.rng.random(low.shape) <= cfg.mutation_probability
        a = cfg.crossover_alpha
        crossed = np.where(mutate[..., None], a * (2 * xh - x) + (1 - a) * xh,
                           a * x + (1 - a) * xh)  # step 3, eq. (24)
        self.cvts.x[rows] = np.where(low[..., None], crossed, x)
        high_mean = np.log(np.sum(np.where(low, 0.0, w), axis=1) / n_eff)
        self.cvts.logw[rows] = normalize_log_weights(np.where(low, high_mean[:, None], lw))
        self.cvts.refresh(rows)

    def current_map(self):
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

