"""TCSE (work in progress): cooperative SLAM plus radio-geometrization wake-up (paper Sec. V-VI).

``--method tcse`` runs :class:`~tcse_sumo.estimation.coop_slam.CoopSlam` and wakes up
newcomers that have no GNSS fix: once the map is reliable (at least ``wakeup_min_points``
mapped points: the base station and CVTs with ``wakeup_min_observations`` associated
measurements), a newcomer with at least ``wakeup_min_paths`` paths is positioned and
synchronised by Viterbi reflector decoding and constrained WLS
(:mod:`.geometrization`); its particles start around that estimate (source ``wakeup``). Until
then it is reported as ``unknown`` rather than guessed.

Not yet implemented (issue 4): reflective sensing and mapping (FTRL plane learning, edges,
reflective probability, reflector-CVT association, crossover/mutation sampling); the wake-up
decodes against CVT positions instead of reflector image points.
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
from .gaussian import predict_measurement, wrap_residual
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
