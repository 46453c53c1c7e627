"""Radio geometrization of vehicles against the map (Sec. V): the wake-up and the relock check.

:class:`RadioPositioner` positions and synchronises one vehicle from its paths alone: the first
snapshot by Viterbi reflector decoding (eqs. 35-43) and constrained WLS (eqs. 44-51), later
snapshots by gating against the first one's solution carried by the odometry; the snapshots
are combined by maximum likelihood (Gauss-Newton on eq. 8).

- :class:`WakeupInitiator` (a vehicle initiator of the filter): newcomers without a GNSS fix,
  once the map is reliable (``[wakeup] min_points`` mapped points: the base station and CVTs
  with ``min_observations`` associated measurements), start from the combined solution of
  ``snapshots`` decoded snapshots of at least ``min_paths`` paths (source ``wakeup``); until
  then they are reported as ``unknown`` rather than guessed.
- :class:`RelockCheck`: newcomers that do have a GNSS fix are checked by the same radio
  geometrization during their first ``[relock] window_steps``: a fix 2-3 sigma_G off can make
  the first association take a reflection for the LoS and lock the filter onto a
  self-consistent wrong solution 20-30 m away; when the map-based solution disagrees with the
  filter by more than ``gate_m`` (and 3 of the filter's own std) the particles restart around
  it.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from itertools import permutations

import numpy as np
from scipy.optimize import linear_sum_assignment

from ...contract import OdometryStep, StepInput
from ...errors import GeometryError
from ..gaussian import inv3, predict_measurement, wrap_residual
from ..particles import weighted_mean_cov
from .config import RelockConfig, WakeupConfig
from .geometrization import (
    WakeupResult, cwls_position, horizontal_std, recast_states, reflection_side, viterbi_decode,
)
from .shared_errors import shared_error_fit
from .wakeup_kernels import follow_window, gn_fit, path_chi2

__all__ = ["Snapshot", "RadioFix", "MappedPoints", "Hypothesis", "RadioPositioner", "WakeupInitiator", "RelockCheck"]

#: std of the relative-geometry mismatch of the Viterbi emission (eq. 37) [m]: it scales
#: every log-emission alike, so the decoded assignment does not depend on it (it was an option,
#: and the option test showed that no value changed a run)
VITERBI_SIGMA_M = 1.0
#: chi^2 (3 degrees of freedom) at which a path's term in a hypothesis' log-likelihood is cut:
#: a path the hypothesis cannot explain costs at most this much (a robust, outlier-tolerant
#: score), so one unmapped reflection does not decide between two hypotheses on its own
OUTLIER_CHI2 = 25.0
#: a newcomer whose wake-up is refused (``margin``, ``max_std_m``) keeps collecting snapshots,
#: up to this many times ``snapshots`` (then the oldest is dropped)
WINDOW_FACTOR = 4
#: window decoding: chi^2 (3 degrees of freedom, 99.9%) within which a path of a later or
#: earlier snapshot is associated with a point (innovation covariance with the hypothesis'
#: own position covariance)
GATE_CHI2 = 16.3
#: window decoding: association / Gauss-Newton rounds per hypothesis
ROUNDS = 2
#: window decoding: hypotheses of a reference snapshot of one or two paths kept after
#: their own fit (the best by chi^2)
MAX_HYPOTHESES = 12
#: window decoding: a reference snapshot's paths decoded (Viterbi and CWLS) at most, the
#: shortest ones (the rest are associated by gating like the other snapshots' paths): the
#: decoding costs O(L^3) per layer and candidate
REF_PATHS = 4
#: window decoding: most steps a vague newcomer waits before its next attempt
SKIP_MAX_STEPS = 10
#: slack of the reflection-side test [m] (the point's and the position's uncertainty)
SIDE_TOL_M = 1.0


@dataclass
class Snapshot:
    """One step's decoded paths of a vehicle, kept to be combined with later ones.

    Attributes
    ----------
    z : (P, 3) float, [toa_m, azimuth_world_rad, polar_rad]
    station : (P,) int, the base station of each path
    points : (P, 3) float [m], the mapped point (base station or CVT) each path decoded to
    point_cov : (P, 3, 3) float [m^2], their covariances
    start : (3,) float, the snapshot's own solution (x m, y m, b m) at its time
    offset_m : (2,) float [m], the odometry displacement from the snapshot's time to now
        (moved every step by :func:`carry_snapshots`)
    """

    z: np.ndarray
    station: np.ndarray
    points: np.ndarray
    point_cov: np.ndarray
    start: np.ndarray
    offset_m: np.ndarray
    #: window decoding: (points key, [(assignment, start at the snapshot's time)]) of its
    #: hypotheses as a reference, kept while the mapped points are the same
    hypotheses: tuple | None = None

    @classmethod
    def raw(cls, z: np.ndarray, station: np.ndarray) -> "Snapshot":
        """An undecoded snapshot (window decoding: the points are chosen per hypothesis)."""
        p = len(z)
        return cls(z, station, np.zeros((p, 3)), np.zeros((p, 3, 3)), np.zeros(3), np.zeros(2))

    def guess_now(self) -> np.ndarray:
        """(3,) the snapshot's solution carried to now by the odometry."""
        return self.start + np.r_[self.offset_m, 0.0]

    def shifted_points(self) -> np.ndarray:
        """(P, 3) the points shifted by the displacement: the vehicle was at (x, y) - offset,
        which is the same as the points shifted by + offset."""
        return self.points + np.r_[self.offset_m, 0.0]


@dataclass(frozen=True)
class RadioFix:
    """A decoded snapshot: its solution and the points its paths decoded to."""

    solution: WakeupResult
    points: np.ndarray
    point_cov: np.ndarray

    def snapshot(self, z: np.ndarray, station: np.ndarray | None = None) -> Snapshot:
        sol = self.solution
        return Snapshot(z, _stations(z, station), self.points, self.point_cov,
                        np.array([sol.position[0], sol.position[1], sol.bias_m]), np.zeros(2))


def _stations(z: np.ndarray, station: np.ndarray | None) -> np.ndarray:
    """(P,) int, the base station of each path of ``z`` (P, 3) (None: all the first)."""
    return (np.zeros(len(z), dtype=np.int64) if station is None
            else np.asarray(station, dtype=np.int64).reshape(len(z)))


@dataclass(frozen=True)
class MappedPoints:
    """The points a vehicle's paths may decode to: the base stations it hears and the mature
    CVTs of those base stations.

    Attributes
    ----------
    points : (L, 3) float [m], the base stations first, then the CVTs
    cov : (L, 3, 3) float [m^2], their covariances (0 for the base stations)
    station : (L,) int, the base station of each point (a CVT is the image of one)
    key : the stations and CVT ids of the points (equal keys: the same points, in order)
    """

    points: np.ndarray
    cov: np.ndarray
    station: np.ndarray
    key: tuple = ()

    def __len__(self) -> int:
        return len(self.points)

    def station_point(self, idx: np.ndarray) -> np.ndarray:
        """(...,) bool, whether points ``idx`` are base stations (they come first)."""
        return np.asarray(idx) < (len(self.key[0]) if self.key else 0)

    def allowed(self, station: np.ndarray) -> np.ndarray | None:
        """(P, L) bool, the points each path of base stations ``station`` (P,) may decode to
        (those of its own base station), or None when every path may take every point."""
        ok = np.asarray(station)[:, None] == self.station[None, :]
        return None if ok.all() else ok


def carry_snapshots(stored: dict[str, list[Snapshot]], odo: OdometryStep, slot_s: float
                    ) -> dict[str, list[Snapshot]]:
    """The stored snapshots of the vehicles still present, carried forward by one slot of each
    vehicle's odometry (those of vehicles that left are forgotten)."""
    if not stored:
        return stored
    index = {v: i for i, v in enumerate(odo.vehicles.tolist())}
    stored = {v: snaps for v, snaps in stored.items() if v in index}
    for v, snaps in stored.items():
        i = index[v]
        move = slot_s * odo.speed_mps[i] * np.array(
            [np.cos(odo.heading_rad[i]), np.sin(odo.heading_rad[i])])
        for snap in snaps:
            snap.offset_m += move
    return stored


def _fit_rows(geo, est: np.ndarray, z: np.ndarray, pts: np.ndarray, cov: np.ndarray,
              keep: np.ndarray, iterations: int) -> tuple[np.ndarray, np.ndarray]:
    """Gauss-Newton on eq. (8) of (x, y, b) from ``est`` (3,) over the paths ``keep`` (K,)
    bool of ``z`` (K, 3) to points ``pts`` (K, 3) [m] (covariances ``cov`` (K, 3, 3)) with a
    vague prior (variance 1e4 m^2): mean (3,) and covariance (3, 3) (compiled,
    :func:`~.wakeup_kernels.gn_fit`; the numpy form is :func:`~..filter.kernels.gauss_newton`)."""
    mean, post = gn_fit(np.asarray(est, dtype=float).reshape(1, 3),
                        np.ascontiguousarray(z, dtype=float)[None],
                        np.ascontiguousarray(pts, dtype=float)[None],
                        np.ascontiguousarray(cov, dtype=float)[None],
                        np.asarray(keep, dtype=np.bool_)[None], geo.R, geo.antenna_height_m,
                        1e4, iterations)
    return mean[0], post[0]


@dataclass(frozen=True)
class Hypothesis:
    """A reflector assignment scored on all the stored snapshots (:meth:`RadioPositioner.score`).

    Attributes
    ----------
    loglik : float, the truncated log-likelihood of all the snapshots' paths at ``est``
    est : (3,) float, the (x, y, b) now
    key : the points of every path of every snapshot (hypotheses with equal keys are one)
    cwls_rms : float, the first snapshot's CWLS residual RMS (in measurement stds); with
        the window decoding the residual RMS of all the associated paths at ``est``
    std_m : float [m], the largest position std of the maximum-likelihood solution and of
        the solutions without each of its mapped points (with ``max_std_m`` set); with the
        window decoding that of the solution alone (the rest: :meth:`RadioPositioner._loo_std`)
    fit : window decoding: the associated paths, their shifted points, covariances, point
        indices (-1: a base station) and snapshot indices (for the leave-one-point-out std and
        the prior of the filter, :meth:`RadioPositioner.prior`)
    cov : window decoding: (3, 3) float [m^2], the covariance of ``est`` (the inverse Fisher
        information of the associated paths)
    """

    loglik: float
    est: np.ndarray
    key: tuple
    cwls_rms: float
    std_m: float
    fit: tuple = ()
    cov: np.ndarray | None = None


#: cost of an impossible (path, point) pair in the optimal one-to-one assignments (a path
#: of one base station and a point of another)
IMPOSSIBLE = 1e12


def _clear_winner(scored: dict, config: WakeupConfig) -> Hypothesis | None:
    """The best of the scored hypotheses if it is right or None (wait): it beats the best
    *different* one by at least ``margin`` in log-likelihood, explains its paths within
    ``max_rms`` and has a position std of at most ``max_std_m``."""
    if not scored:
        return None
    ranked = sorted(scored.values(), key=lambda h: -h.loglik)
    best = ranked[0]
    if len(ranked) > 1 and best.loglik - ranked[1].loglik < config.margin:
        return None
    if best.cwls_rms > config.max_rms or best.std_m > config.max_std_m:
        return None
    return best


class RadioPositioner:
    """Positions one vehicle against the mapped points of a filter (see the module doc).

    With several base stations each path decodes to its own base station or to one of that
    station's CVTs; the clock bias is one for all (the network is synchronised), so the ToA
    differences between the base stations' LoS paths are TDoA equations like any other
    (eqs. 44-45).
    """

    def __init__(self, config: WakeupConfig, sigma_clock_m: float) -> None:
        self.config = config
        self.bias_grid = np.arange(-4 * sigma_clock_m, 4 * sigma_clock_m + 1e-9,
                                   config.bias_step_m)
        self.last_std = np.inf  # the best hypothesis' std of the last window decision [m]
        self.last_prior = None  # (mean (3,), cov (3, 3)) of the last window wake-up

    def _mapped(self, filt) -> np.ndarray:
        return np.flatnonzero(filt.cvts.n_obs >= self.config.min_observations)

    def mapped(self, filt, stations=None) -> MappedPoints:
        """The base stations ``stations`` (indices; None: all) and their CVTs mature enough
        to decode against."""
        geo = filt.geometry
        heard = (np.arange(len(geo.stations)) if stations is None
                 else np.unique(np.asarray(stations, dtype=np.int64)))
        rows = self._mapped(filt)
        if len(heard) < len(geo.stations):
            rows = rows[np.isin(filt.cvts.station[rows], heard)]
        mean, cvt_cov = ((filt.cvts.mean, filt.cvts.cov) if self.config.points == "cvt"
                         else filt.vt_view(filt.cvts))
        cov = np.zeros((len(heard) + len(rows), 3, 3))
        cov[len(heard):] = cvt_cov[rows]
        ids = getattr(filt.cvts, "ids", None)
        return MappedPoints(np.concatenate([geo.stations[heard], mean[rows]]), cov,
                            np.concatenate([heard, filt.cvts.station[rows]]),
                            (tuple(heard.tolist()), tuple(rows.tolist())
                             if ids is None else tuple(ids[rows].tolist())))

    def mapped_points(self, filt) -> np.ndarray:
        """(L, 3): the base stations and the CVTs mature enough to decode against."""
        return self.mapped(filt).points

    def map_ready(self, filt) -> bool:
        """Whether the map holds ``min_points`` mapped points (base stations included)."""
        return int(self.capacity(filt).sum()) >= self.config.min_points

    def capacity(self, filt) -> np.ndarray:
        """(S,) int, the mapped points of each base station: the station itself and its CVTs
        mature enough to decode against (:meth:`mapped` of all stations has their sum)."""
        n_stations = len(filt.geometry.stations)
        return 1 + np.bincount(filt.cvts.station[self._mapped(filt)], minlength=n_stations)

    def decodable(self, world, rows: np.ndarray, capacity: np.ndarray) -> np.ndarray:
        """(R,) bool, whether the paths of the vehicles at odometry rows ``rows`` (R,) can
        decode (:meth:`decode`) or follow (:meth:`follow`) at all: at least ``min_paths``
        paths, and no more paths of a base station than it has mapped points ``capacity``
        (S,), since each path takes its own point of its own station (one to one), so
        otherwise both return None whatever the paths (pigeonhole) -- without their cost."""
        n_stations = len(capacity)
        size = 1 + max(int(rows.max(initial=-1)), int(world.odometry_row.max(initial=-1)))
        counts = np.bincount(world.odometry_row * n_stations + world.base_station,
                             minlength=size * n_stations).reshape(size, n_stations)[rows]
        return ((counts.sum(axis=1) >= self.config.min_paths)
                & np.all(counts <= capacity[None], axis=1))

    def mapped_cached(self, filt, station: np.ndarray, cache: dict) -> MappedPoints:
        """:meth:`mapped` of the stations ``station`` (P,), kept in ``cache`` (one per step:
        the map does not change while the wake-up or the relock check runs)."""
        key = tuple(np.unique(station).tolist())
        if key not in cache:
            cache[key] = self.mapped(filt, station)
        return cache[key]

    def decode(self, filt, z: np.ndarray, cwls: bool = True, station: np.ndarray | None = None,
               mp: MappedPoints | None = None) -> RadioFix | None:
        """Viterbi decoding and CWLS for one snapshot (P, 3) (world azimuth) of paths from
        base stations ``station`` (P,) (None: all from the first), against ``mp`` (by default
        the points of those stations, :meth:`mapped`).

        With ``cwls=False`` the position is the mean of the paths recast (eq. 2) from their
        decoded points with the decoded grid bias, a start for :meth:`refine` only (no CWLS,
        no residual test: the caller tests the refined solution, :meth:`residual_rms`).
        None when the decoding is inconsistent.
        """
        cfg, geo = self.config, filt.geometry
        station = _stations(z, station)
        mp = mp if mp is not None else self.mapped(filt, station)
        if len(mp) < 3:
            return None
        decoded = viterbi_decode(z, mp.points, VITERBI_SIGMA_M, self.bias_grid,
                                 allowed=mp.allowed(station))
        if not np.isfinite(decoded.log_prob) or len(set(decoded.assignment.tolist())) < len(z):
            return None  # two paths decoded to one point: not a consistent geometry
        if cwls:
            order = np.argsort(z[:, 0], kind="stable")  # the shortest path is the reference
            try:
                sol = cwls_position(z[order], mp.points[decoded.assignment[order]], geo.noise,
                                    antenna_height_m=geo.antenna_height_m)
            except GeometryError:
                return None
            if not np.isfinite(sol.residual_rms) or sol.residual_rms > cfg.max_rms:
                return None
        else:  # r = VT_p - kappa(d_p - b, theta_p, phi_p) for each path (eq. 2 inverted)
            u = np.stack([np.cos(z[:, 1]) * np.sin(z[:, 2]), np.sin(z[:, 1]) * np.sin(z[:, 2]),
                          np.cos(z[:, 2])], axis=1)
            pos = np.mean(mp.points[decoded.assignment] - (z[:, :1] - decoded.bias_m) * u,
                          axis=0)
            sol = WakeupResult(np.array([pos[0], pos[1], geo.antenna_height_m]), decoded.bias_m,
                               0.0, 0, 0.0)
        idx = decoded.assignment
        return RadioFix(sol, mp.points[idx], mp.cov[idx])

    def _gate_cost(self, filt, mp: MappedPoints, z: np.ndarray, station: np.ndarray,
                   guess: np.ndarray) -> np.ndarray:
        """(P, L) squared normalised distances of paths ``z`` to the mapped points' predicted
        (ToA, azimuth, polar) from ``guess`` (x, y, b), with a spread for a guess ~1 m off;
        :data:`IMPOSSIBLE` for a point of another base station."""
        geo = filt.geometry
        ant = np.array([guess[0], guess[1], geo.antenna_height_m])
        hz, _ = predict_measurement(mp.points - ant, jacobian=False)
        hz[:, 0] += guess[2]
        noise = geo.noise
        spread = np.array([1.0 + noise.sigma_toa_m, noise.sigma_azimuth_rad + 0.05,
                           noise.sigma_polar_rad + 0.05])  # the guess is ~1 m off
        r = wrap_residual(z[:, None, :] - hz[None, :, :]) / spread
        cost = np.sum(r * r, axis=-1)
        allowed = mp.allowed(station)
        if allowed is not None:
            cost[~allowed] = IMPOSSIBLE
        return cost

    def candidates(self, filt, z: np.ndarray, station: np.ndarray | None = None,
                   mp: MappedPoints | None = None) -> list[np.ndarray]:
        """Assignments (P,) of snapshot ``z`` (indices into ``mp``, by default the points of
        the snapshot's base stations) worth scoring: the Viterbi decoding and, for every path,
        the best decoding that assigns that path another point (the best assignments
        *different* from the first one, over the assignments and the bias grid); assignments
        that use a point twice are left out."""
        station = _stations(z, station)
        mp = mp if mp is not None else self.mapped(filt, station)
        base = mp.allowed(station)
        base = np.ones((len(z), len(mp)), dtype=bool) if base is None else base
        best = viterbi_decode(z, mp.points, VITERBI_SIGMA_M, self.bias_grid,
                              allowed=None if base.all() else base)
        out = [best.assignment] if np.isfinite(best.log_prob) else []
        for p in range(len(z)):
            allowed = base.copy()
            allowed[p, best.assignment[p]] = False
            alt = viterbi_decode(z, mp.points, VITERBI_SIGMA_M, self.bias_grid, allowed=allowed)
            if np.isfinite(alt.log_prob):
                out.append(alt.assignment)
        seen, unique = set(), []
        for a in out:
            key = tuple(a.tolist())
            if key not in seen and len(set(key)) == len(key):
                seen.add(key)
                unique.append(a)
        return unique

    def score(self, filt, snaps: list[Snapshot], assignment: np.ndarray,
              mp: MappedPoints | None = None) -> Hypothesis | None:
        """One hypothesis scored on all the stored snapshots: the first snapshot's paths
        assigned by ``assignment`` (indices into ``mp``, by default the points of the
        snapshots' base stations) (CWLS), every later one associated from that solution
        carried by the odometry, (x, y, b) now refined over all of them; each path's
        log-likelihood term is -chi^2 / 2 with the innovation covariance R + J P J^T (ToA
        with the bias, absolute world AoA, polar angle at the known antenna height),
        truncated at ``OUTLIER_CHI2`` (a path the hypothesis cannot explain). None when the
        first snapshot's CWLS fails."""
        mp = mp if mp is not None else self.mapped(filt, np.concatenate([s.station for s in snaps]))
        first = snaps[0]
        z0 = first.z
        order = np.argsort(z0[:, 0], kind="stable")
        try:
            sol = cwls_position(z0[order], mp.points[assignment[order]], filt.geometry.noise,
                                antenna_height_m=filt.geometry.antenna_height_m)
        except GeometryError:
            return None
        if not np.isfinite(sol.residual_rms):
            return None
        start = np.array([sol.position[0], sol.position[1], sol.bias_m])
        chain = [Snapshot(z0, first.station, mp.points[assignment], mp.cov[assignment], start,
                          first.offset_m.copy())]
        key = [tuple(assignment.tolist())]
        usable = [np.ones(len(z0), dtype=bool)]
        for snap in snaps[1:]:
            guess = start + np.r_[first.offset_m - snap.offset_m, 0.0]
            cost = self._gate_cost(filt, mp, snap.z, snap.station, guess)
            rows, cols = linear_sum_assignment(cost)
            if len(rows) < len(snap.z):
                return None
            idx = np.empty(len(snap.z), dtype=np.int64)
            idx[rows] = cols
            chain.append(Snapshot(snap.z, snap.station, mp.points[idx], mp.cov[idx], guess,
                                  snap.offset_m.copy()))
            key.append(tuple(idx.tolist()))
            usable.append(cost[np.arange(len(idx)), idx] < IMPOSSIBLE)
        z = np.concatenate([s.z for s in chain])[None]
        pts = np.concatenate([s.shifted_points() for s in chain])[None]
        cov = np.concatenate([s.point_cov for s in chain])[None]
        lin = filt.geometry.vehicle_lin(pts, cov)
        mask = np.concatenate(usable)[None]  # paths left without a point of their station
        mean, post = _fit_rows(filt.geometry, chain[0].guess_now(), z[0], pts[0], cov[0],
                               mask[0], 5)
        est = mean if self.config.refine else chain[0].guess_now()
        h, _, S = lin(est[None, None])
        r = wrap_residual(z - h[:, 0])[0]  # (K, 3)
        chi2 = np.einsum("ki,kij,kj->k", r, np.linalg.inv(S[0, 0]), r)
        chi2 = np.where(mask[0], chi2, OUTLIER_CHI2)
        std = float(horizontal_std(post))
        # the solution must not hinge on one mapped point: the std without each one's paths
        used = np.concatenate([np.asarray(k) for k in key])
        if np.isfinite(self.config.max_std_m):
            for point in np.unique(used):
                keep = (used != point) & mask[0]
                if keep.any():
                    _, post_l = _fit_rows(filt.geometry, est, z[0], pts[0], cov[0], keep, 1)
                    std = max(std, float(horizontal_std(post_l)))
        return Hypothesis(-0.5 * float(np.sum(np.minimum(chi2, OUTLIER_CHI2))), est,
                          tuple(key), float(sol.residual_rms), std)

    def decide(self, filt, snaps: list[Snapshot]) -> np.ndarray | None:
        """The wake-up estimate (x, y, b) now from the stored snapshots, or None (wait): the
        best hypothesis (over :meth:`candidates` of the first snapshot) must beat the best
        *different* one by a log-likelihood ratio of at least ``margin``, its first CWLS must
        pass ``max_rms`` and its position std must be at most ``max_std_m``."""
        mp = self.mapped(filt, np.concatenate([s.station for s in snaps]))
        scored: dict[tuple, Hypothesis] = {}
        for a in self.candidates(filt, snaps[0].z, snaps[0].station, mp):
            hyp = self.score(filt, snaps, a, mp)
            if hyp is not None and (hyp.key not in scored or hyp.loglik > scored[hyp.key].loglik):
                scored[hyp.key] = hyp
        best = _clear_winner(scored, self.config)
        return None if best is None else best.est

    # -- window decoding (``decoding = "window"``) -------------------------------------------

    def _window(self, snaps: list[Snapshot]):
        """The window's paths stacked: z (K, 3), station (K,), offset (K, 2) (odometry from
        each path's time to now), snapshot index (K,)."""
        sizes = [len(s.z) for s in snaps]
        z = np.ascontiguousarray(np.concatenate([s.z for s in snaps]), dtype=float)
        station = np.concatenate([s.station for s in snaps]).astype(np.int64)
        offset = np.repeat(np.array([s.offset_m for s in snaps], dtype=float), sizes, axis=0)
        sid = np.repeat(np.arange(len(snaps), dtype=np.int64), sizes)
        return z, station, offset, sid

    def _reference_hypotheses(self, filt, mp: MappedPoints, z: np.ndarray, station: np.ndarray,
                              offset: np.ndarray) -> list[tuple[np.ndarray, np.ndarray]]:
        """(assignment (P,), start (x, y, b) now) hypotheses of the reference snapshot: the
        Viterbi candidates with their CWLS (eqs. 35-51) for three paths or more (of the
        :data:`REF_PATHS` shortest; the others' assignment -1, to be gated); for one or
        two, every one-to-one assignment to points of the paths' stations, started from the
        paths recast with the known antenna height (:func:`~.geometrization.recast_states`),
        fitted alone, the :data:`MAX_HYPOTHESES` best by chi^2 that the reflection geometry
        allows."""
        geo = filt.geometry
        shift = np.r_[offset, 0.0]
        out = []
        if len(z) > REF_PATHS:  # the shortest paths decode; the rest follow by gating
            sub = np.sort(np.argsort(z[:, 0], kind="stable")[:REF_PATHS])
            out = []
            for a, start in self._reference_hypotheses(filt, mp, z[sub], station[sub], offset):
                full = np.full(len(z), -1, dtype=np.int64)
                full[sub] = a
                out.append((full, start))
            return out
        if len(z) >= 3:
            order = np.argsort(z[:, 0], kind="stable")
            for a in self.candidates(filt, z, station, mp):
                try:
                    sol = cwls_position(z[order], mp.points[a[order]], geo.noise,
                                        antenna_height_m=geo.antenna_height_m)
                except GeometryError:
                    continue
                if np.isfinite(sol.residual_rms):
                    out.append((a, np.array([sol.position[0], sol.position[1], sol.bias_m])
                                + shift))
            return out
        allowed = mp.allowed(station)
        allowed = np.ones((len(z), len(mp)), dtype=bool) if allowed is None else allowed
        hyps = np.array([a for a in permutations(range(len(mp)), len(z))
                         if allowed[np.arange(len(z)), list(a)].all()], dtype=np.int64)
        if hyps.size == 0:
            return out
        rec = recast_states(z[None], mp.points[hyps], geo.antenna_height_m)  # (H, P, 3)
        good = np.isfinite(rec[..., 0])
        starts = np.where(good.all(axis=1)[:, None],
                          np.sum(np.where(good[..., None], rec, 0.0), axis=1)
                          / np.maximum(good.sum(axis=1), 1)[:, None], np.nan)  # (H, 3)
        keep = np.all(np.isfinite(starts), axis=1)
        hyps, starts = hyps[keep], starts[keep] + shift
        if len(hyps) == 0:
            return out
        pts, cov = mp.points[hyps] + shift, mp.cov[hyps]
        lin = geo.vehicle_lin(pts, cov)
        n = len(hyps)
        zz = np.ascontiguousarray(np.broadcast_to(z, (n,) + z.shape))
        mean, _ = gn_fit(starts, zz, np.ascontiguousarray(pts), np.ascontiguousarray(cov),
                         np.ones((n, len(z)), dtype=bool), geo.R, geo.antenna_height_m, 1e4, 5)
        h, _, S = lin(mean[:, None])
        r = wrap_residual(zz - h[:, 0])
        s_inv, _ = inv3(S[:, 0])
        chi2 = np.einsum("hki,hkij,hkj->h", r, s_inv, r)
        ant = np.concatenate([mean[:, :2], np.full((n, 1), geo.antenna_height_m)], axis=1)
        side = reflection_side(pts, geo.stations[mp.station[hyps]] + shift, ant[:, None],
                               SIDE_TOL_M).all(axis=1)
        chi2 = np.where(side & np.isfinite(chi2), chi2, np.inf)
        for j in np.argsort(chi2, kind="stable")[:MAX_HYPOTHESES]:
            if np.isfinite(chi2[j]):
                out.append((hyps[j], mean[j]))
        return out

    def score_window(self, filt, snaps: list[Snapshot], mp: MappedPoints, ref: int,
                     assignment: np.ndarray, start: np.ndarray, window: tuple | None = None
                     ) -> Hypothesis | None:
        """One hypothesis of the window: the reference snapshot ``ref``'s paths on the points
        ``assignment``, (x, y, b) now fitted to them from ``start``, then :data:`ROUNDS` times
        every other path of the window associated from that solution (its covariance in the
        gate) and the fit repeated over all associated paths; scored like :meth:`score` (the
        truncated log-likelihood of every path of the window at the solution). ``window``:
        :meth:`_window` of ``snaps`` (computed once for all the hypotheses of a decision).
        Compiled: :func:`~.wakeup_kernels.follow_window` (its numpy form, the test oracle, is
        in ``tests/test_wakeup_kernels.py``)."""
        geo = filt.geometry
        z, station, offset, sid = self._window(snaps) if window is None else window
        rows = np.flatnonzero(sid == ref)
        rows, assignment = rows[assignment >= 0], assignment[assignment >= 0]  # the decoded ones
        ok, est, P, idx = follow_window(
            np.asarray(start, dtype=float), z, station, offset, sid, rows,
            np.ascontiguousarray(assignment, dtype=np.int64), mp.points, mp.cov, mp.station,
            geo.stations, geo.R, geo.antenna_height_m, SIDE_TOL_M, IMPOSSIBLE, GATE_CHI2, ROUNDS)
        if not ok:
            return None  # the reference's own reflections cannot reach the solution
        if not np.all(np.isfinite(est)):
            return None
        use = np.flatnonzero(idx >= 0)
        pts = mp.points[idx[use]] + np.concatenate([offset[use], np.zeros((len(use), 1))], axis=1)
        chi2, r = path_chi2(est, z[use], pts, mp.cov[idx[use]], geo.R, geo.antenna_height_m)
        rms = float(np.sqrt(np.mean((r / np.sqrt(np.diag(geo.R))) ** 2)))
        loglik = -0.5 * float(np.sum(np.minimum(chi2, OUTLIER_CHI2))
                              + OUTLIER_CHI2 * (len(z) - len(use)))
        cvt = np.where(mp.station_point(idx[use]), -1, idx[use])  # -1: a station (exact)
        return Hypothesis(loglik, est, tuple(idx.tolist()), rms, float(horizontal_std(P)),
                          (z[use], pts, mp.cov[idx[use]], cvt, sid[use]), P)

    def _loo_std(self, filt, hyp: Hypothesis) -> float:
        """The largest horizontal std of ``hyp``'s solution and of its solutions without each
        one of its mapped CVTs' paths (the solution must not hinge on one learned point; the
        base stations are known exactly)."""
        z, pts, cov, used, _ = hyp.fit
        std = hyp.std_m
        cvts = np.unique(used[used >= 0])
        if len(cvts) == 0 or len(np.unique(used)) < 2:
            return std
        if self.config.errors != "independent":
            for point in cvts:
                _, post = self._solve(filt, hyp.est, hyp.fit, used != point, 1)
                std = max(std, float(horizontal_std(post)))
            return std
        for point in cvts:
            _, post = _fit_rows(filt.geometry, hyp.est, z, pts, cov, used != point, 1)
            std = max(std, float(horizontal_std(post)))
        return std

    def decide_window(self, filt, snaps: list[Snapshot]) -> np.ndarray | None:
        """The wake-up estimate (x, y, b) now from the window of undecoded snapshots, or None
        (wait). The reference is the snapshot with the most paths (the earliest of those, whose
        hypotheses are kept while the mapped points are the same); its
        hypotheses (:meth:`_reference_hypotheses`) are each scored on the whole window
        (:meth:`score_window`); the best wakes the vehicle up only if it beats the best
        *different* one by ``margin``, explains its associated paths within ``max_rms``
        (normalised residual RMS) and its position std, also without any one mapped CVT,
        is at most ``max_std_m``."""
        cfg = self.config
        mp = self.mapped(filt, np.concatenate([s.station for s in snaps]))
        sizes = np.array([len(s.z) for s in snaps])
        ref = int(np.argmax(sizes))  # the earliest of the largest: stable while it is kept
        snap = snaps[ref]
        shift = np.r_[snap.offset_m, 0.0]
        if snap.hypotheses is None or snap.hypotheses[0] != mp.key:
            hyps = self._reference_hypotheses(filt, mp, snap.z, snap.station, snap.offset_m)
            snap.hypotheses = (mp.key, [(a, start - shift) for a, start in hyps])
        scored: dict[tuple, Hypothesis] = {}
        self.last_std = np.inf
        window = self._window(snaps)
        for a, start in snap.hypotheses[1]:
            hyp = self.score_window(filt, snaps, mp, ref, a, start + shift, window)
            if hyp is not None and (hyp.key not in scored or hyp.loglik > scored[hyp.key].loglik):
                scored[hyp.key] = hyp
        if scored:
            top = max(scored, key=lambda k: scored[k].loglik)
            if cfg.errors != "independent":
                scored[top] = self._with_shared_errors(filt, scored[top])
            self.last_std = scored[top].std_m
        best = _clear_winner(scored, cfg)
        if best is None:
            return None
        if np.isfinite(cfg.max_std_m) and self._loo_std(filt, best) > cfg.max_std_m:
            return None
        self.last_prior = (self.prior(filt, best, len(snaps) - 1)
                           if cfg.particles == "posterior" else None)
        return best.est

    def prior(self, filt, hyp: Hypothesis, now: int) -> tuple[np.ndarray, np.ndarray]:
        """(3,), (3, 3): the Gaussian of (x, y, b) now from ``hyp``'s associated paths of every
        snapshot but the current one ``now`` (the filter's prior: the filter's update of this
        step adds the current paths once), or the hypothesis' own solution when the earlier
        paths are too few to fix (x, y, b)."""
        keep = hyp.fit[4] != now
        if keep.sum() < 3 or keep.all():
            return hyp.est, hyp.cov
        mean, post = self._solve(filt, hyp.est, hyp.fit, keep, 3)
        if not (np.all(np.isfinite(mean)) and np.all(np.isfinite(post))):
            return hyp.est, hyp.cov
        return mean, post

    def _solve(self, filt, start: np.ndarray, fit: tuple, keep: np.ndarray, iterations: int
               ) -> tuple[np.ndarray, np.ndarray]:
        """(3,), (3, 3): (x, y, b) now and its covariance from the paths ``keep`` (K,) bool of
        a hypothesis' ``fit``, from ``start``, under the ``errors`` model (independent:
        :func:`_fit_rows`; shared: :func:`~.shared_errors.shared_error_fit`)."""
        z, pts, cov, pid, sid = fit
        if self.config.errors != "independent":
            return shared_error_fit(filt.geometry, start, z[keep], pts[keep], cov[keep],
                                    sid[keep], pid[keep], iterations,
                                    points=self.config.errors == "shared")
        return _fit_rows(filt.geometry, start, z[keep], pts[keep], cov[keep],
                         np.ones(int(np.count_nonzero(keep)), dtype=bool), iterations)

    def _with_shared_errors(self, filt, hyp: Hypothesis) -> Hypothesis:
        """``hyp`` with its solution and covariance refitted under the ``errors`` model (the
        heading error of each step, with ``"shared"`` the offset of each CVT too;
        :mod:`.shared_errors`)."""
        mean, post = self._solve(filt, hyp.est, hyp.fit, np.ones(len(hyp.fit[0]), bool), 3)
        if not (np.all(np.isfinite(mean)) and np.all(np.isfinite(post))):
            return hyp
        return replace(hyp, est=mean, cov=post, std_m=float(horizontal_std(post)))

    def explain(self, filt, snaps: list[Snapshot], est: np.ndarray) -> float:
        """The truncated log-likelihood (as :meth:`score`) of all the stored snapshots' paths
        at (x, y, b) ``est`` now, with no decoding and no refinement: each snapshot's paths
        associated one to one with the mapped points from ``est`` carried back by the
        odometry (how well a given estimate, e.g. the filter's, explains the paths)."""
        mp = self.mapped(filt, np.concatenate([s.station for s in snaps]))
        chain, usable = [], []
        for snap in snaps:
            then = est - np.r_[snap.offset_m, 0.0]
            cost = self._gate_cost(filt, mp, snap.z, snap.station, then)
            rows, cols = linear_sum_assignment(cost)
            idx = np.zeros(len(snap.z), dtype=np.int64)
            ok = np.zeros(len(snap.z), dtype=bool)
            idx[rows], ok[rows] = cols, cost[rows, cols] < IMPOSSIBLE
            chain.append(Snapshot(snap.z, snap.station, mp.points[idx], mp.cov[idx], then,
                                  snap.offset_m.copy()))
            usable.append(ok)
        z = np.concatenate([s.z for s in chain])[None]
        lin = filt.geometry.vehicle_lin(np.concatenate([s.shifted_points() for s in chain])[None],
                                        np.concatenate([s.point_cov for s in chain])[None])
        h, _, S = lin(np.asarray(est, dtype=float)[None, None])
        r = wrap_residual(z - h[:, 0])[0]
        chi2 = np.einsum("ki,kij,kj->k", r, np.linalg.inv(S[0, 0]), r)
        chi2 = np.where(np.concatenate(usable), chi2, OUTLIER_CHI2)
        return -0.5 * float(np.sum(np.minimum(chi2, OUTLIER_CHI2)))

    def follow(self, filt, z: np.ndarray, guess: np.ndarray,
               station: np.ndarray | None = None, mp: MappedPoints | None = None
               ) -> RadioFix | None:
        """Associate a later snapshot by gating against the first one's solution (no decoding).

        ``guess`` is (x, y, b) now (the first solution moved by the odometry); each path takes
        the mapped point of its base station whose predicted (ToA, azimuth, polar) is closest
        in Mahalanobis distance (an optimal one-to-one assignment). None if a path is farther
        than 5 sigma from every point.
        """
        geo = filt.geometry
        station = _stations(z, station)
        mp = mp if mp is not None else self.mapped(filt, station)
        cost = self._gate_cost(filt, mp, z, station, guess)  # (P, L)
        rows, cols = linear_sum_assignment(cost)
        if len(rows) < len(z) or np.any(cost[rows, cols] > 25.0 * 3):
            return None
        idx = np.empty(len(z), dtype=np.int64)
        idx[rows] = cols
        sol = WakeupResult(np.array([guess[0], guess[1], geo.antenna_height_m]), float(guess[2]),
                           0.0, 0, 0.0)
        return RadioFix(sol, mp.points[idx], mp.cov[idx])

    def add_snapshot(self, filt, snaps: list[Snapshot], z: np.ndarray, cwls: bool,
                     station: np.ndarray | None = None, mp: MappedPoints | None = None) -> bool:
        """Decode (the first) or follow (later ones) snapshot ``z`` of paths from base stations
        ``station`` into ``snaps`` (against ``mp``, by default the points of those stations);
        False when it does not decode."""
        fix = (self.follow(filt, z, snaps[0].guess_now(), station, mp) if snaps
               else self.decode(filt, z, cwls=cwls, station=station, mp=mp))
        if fix is None:
            return False
        snaps.append(fix.snapshot(z, station))
        return True

    def refine(self, filt, start: np.ndarray, snapshots: list[Snapshot]) -> np.ndarray:
        """Maximum-likelihood (x, y, b) now from one or more snapshots: iterated Gauss-Newton
        on eq. (8) from ``start`` (3,) with a vague prior."""
        z = np.concatenate([s.z for s in snapshots])
        pts = np.concatenate([s.shifted_points() for s in snapshots])
        cov = np.concatenate([s.point_cov for s in snapshots])
        return _fit_rows(filt.geometry, start, z, pts, cov, np.ones(len(z), dtype=bool), 5)[0]

    def residual_rms(self, filt, est: np.ndarray, snapshots: list[Snapshot]) -> float:
        """RMS of the snapshots' measurement residuals at (x, y, b) ``est``, in units of the
        measurement std (ToA, azimuth, polar; eq. 8)."""
        z = np.concatenate([s.z for s in snapshots])[None]
        pts = np.concatenate([s.shifted_points() for s in snapshots])[None]
        cov = np.zeros(pts.shape + (3,))
        h, _, _ = filt.geometry.vehicle_lin(pts, cov)(est[None, None], jacobian=False)
        r = wrap_residual(z - h[:, 0]) / np.sqrt(np.diag(filt.geometry.R))
        return float(np.sqrt(np.mean(r * r)))

    def particles_around(self, est: np.ndarray, n: int, rng: np.random.Generator) -> np.ndarray:
        """(n, 3) vehicle particles (x, y, b) [m] drawn around a radio solution ``est`` (3,)
        with std ``std_m``."""
        std = self.config.std_m
        parts = np.empty((n, 3))
        parts[:, :2] = est[:2] + rng.standard_normal((n, 2)) * std
        parts[:, 2] = est[2] + rng.standard_normal(n) * std
        return parts


class WakeupInitiator:
    """Starts newcomers without a GNSS fix from radio geometrization (a vehicle initiator)."""

    def __init__(self, positioner: RadioPositioner) -> None:
        self.positioner = positioner
        self.pending: dict[str, list[Snapshot]] = {}  # snapshots of vehicles waiting to wake
        self.skip: dict[str, int] = {}  # window decoding: steps before the next attempt

    def initialise(self, inp: StepInput, filt) -> set[str]:
        pos, cfg = self.positioner, self.positioner.config
        odo, meas = inp.odometry, inp.measurements
        # the bank holds only vehicles present: as many rows as vehicles, none is waiting
        known = set(filt.bank.ids) if len(filt.bank) < len(odo) else None
        waiting = ([] if known is None
                   else [i for i, v in enumerate(odo.vehicles.tolist()) if v not in known])
        # forget vehicles that left while waiting; carry the stored snapshots with the odometry
        self.pending = carry_snapshots(self.pending, odo, filt.info.slot_s)
        self.skip = {v: k for v, k in self.skip.items() if v in self.pending}
        woken: set[str] = set()
        if not waiting or len(meas) == 0 or not pos.map_ready(filt):
            return woken
        world = inp.world_measurements()
        if cfg.decoding == "window":
            return self._initialise_window(inp, filt, waiting, world)
        rows = np.asarray(waiting, dtype=np.int64)
        n_paths = np.bincount(world.odometry_row, minlength=len(odo))[rows]
        rows = rows[n_paths >= cfg.min_paths]  # too few usable paths: wait
        decodable = pos.decodable(world, rows, pos.capacity(filt))
        cache: dict = {}  # the mapped points of each set of stations, this step
        for i, ok in zip(rows.tolist(), decodable.tolist()):
            filt.stats["wakeup_attempts"] += 1
            if not ok:
                continue  # the paths cannot take points one to one: no decoding
            vid = odo.vehicles[i]
            snaps = self.pending.setdefault(vid, [])
            z, station = world.of_vehicle(i), world.stations_of(i)
            mp = pos.mapped_cached(filt, station, cache)
            if (not pos.add_snapshot(filt, snaps, z, cwls=True, station=station, mp=mp)
                    or len(snaps) < cfg.snapshots):
                continue
            if cfg.margin > 0:
                est = pos.decide(filt, snaps)
                if est is None:  # ambiguous or vague: wait for the next snapshot
                    if len(snaps) >= WINDOW_FACTOR * cfg.snapshots:
                        snaps.pop(0)  # keep the newest ones
                    filt.stats["wakeup_refusals"] += 1
                    continue
            else:
                start = snaps[0].guess_now()
                est = pos.refine(filt, start, snaps) if cfg.refine else start
            del self.pending[vid]
            filt.bank.add([vid], pos.particles_around(est, filt.bank.n_particles, filt.rng)[None])
            woken.add(vid)
            filt.stats["wakeups"] += 1
        return woken


    def _initialise_window(self, inp: StepInput, filt, waiting: list[int], world) -> set[str]:
        """Window decoding: every step's paths are kept (the last ``window`` steps with any),
        and from ``snapshots`` of them and ``min_paths`` paths in all the vehicle wakes up
        when :meth:`RadioPositioner.decide_window` finds a solution that is right (else it
        waits)."""
        pos, cfg = self.positioner, self.positioner.config
        odo = inp.odometry
        woken: set[str] = set()
        for i in waiting:
            z, station = world.of_vehicle(i), world.stations_of(i)
            if len(z) == 0:
                continue
            vid = odo.vehicles[i]
            snaps = self.pending.setdefault(vid, [])
            snaps.append(Snapshot.raw(z, _stations(z, station)))
            if len(snaps) > cfg.window:
                snaps.pop(0)
            if len(snaps) < cfg.snapshots or sum(len(s.z) for s in snaps) < cfg.min_paths:
                continue
            if self.skip.get(vid, 0) > 0:
                self.skip[vid] -= 1
                continue
            filt.stats["wakeup_attempts"] += 1
            est = pos.decide_window(filt, snaps)
            if est is None:
                filt.stats["wakeup_refusals"] += 1
                # too vague: the information grows about linearly with the steps, so the std
                # needs ~n ((std / max_std)^2 - 1) more; try again after half of them (<= 1 s)
                ratio = pos.last_std / cfg.max_std_m
                if np.isfinite(ratio) and ratio > 1:
                    self.skip[vid] = int(min(len(snaps) * (ratio**2 - 1) / 2, SKIP_MAX_STEPS))
                continue
            self.skip.pop(vid, None)
            del self.pending[vid]
            parts = (posterior_particles(*pos.last_prior, filt.bank.n_particles, filt.rng)
                     if cfg.particles == "posterior"
                     else pos.particles_around(est, filt.bank.n_particles, filt.rng))
            filt.bank.add([vid], parts[None])
            woken.add(vid)
            filt.stats["wakeups"] += 1
        return woken


def posterior_particles(est: np.ndarray, cov: np.ndarray, n: int, rng: np.random.Generator
                        ) -> np.ndarray:
    """(n, 3) vehicle particles (x, y, b) [m] drawn from the wake-up's Gaussian N(est, cov)
    ((3,), (3, 3) [m^2]; :meth:`RadioPositioner.prior`): the filter starts from what the
    window determined, the position along the road and the clock bias correlated as the
    range / clock-bias trade-off leaves them (an isotropic spread forgets the correlation)."""
    chol = np.linalg.cholesky(0.5 * (cov + cov.T) + 1e-9 * np.eye(3))
    return est + rng.standard_normal((n, 3)) @ chol.T


class RelockCheck:
    """Checks GNSS newcomers against radio geometrization and restarts wrong locks."""

    def __init__(self, config: RelockConfig, positioner: RadioPositioner) -> None:
        self.config, self.positioner = config, positioner
        self.checks: dict[str, list[Snapshot]] = {}  # radio snapshots of vehicles under check
        self.checked: set[str] = set()  # vehicles whose check is done (or not needed)

    def exempt(self, vehicles: set[str]) -> None:
        """Vehicles positioned by radio already (woken up) need no check."""
        self.checked |= vehicles

    def check(self, inp: StepInput, filt) -> None:
        """One step of the check for every tracked vehicle not checked yet (after the step).

        Only the vehicles still in their first ``window_steps`` (an array test of the bank's
        ages) whose paths can take mapped points one to one (:meth:`RadioPositioner.decodable`,
        one array pass over the step's measurements) are decoded or followed; for the others
        the decoding would fail whatever the paths."""
        pos, cfg = self.positioner, self.config
        odo, meas, bank = inp.odometry, inp.measurements, filt.bank
        self.checks = carry_snapshots(self.checks, odo, filt.info.slot_s)
        # ages only grow: a vehicle past its first window_steps is done for good, so only the
        # young ones are looked at (and kept in ``checked``: the others left or are done)
        young = np.flatnonzero(bank.age <= cfg.window_steps).tolist()
        self.checked &= {bank.ids[r] for r in young}
        todo = [(r, bank.ids[r]) for r in young if bank.ids[r] not in self.checked]
        for vid in set(self.checks) - {v for _, v in todo}:  # past their window
            del self.checks[vid]
        if not todo or len(meas) == 0:
            return
        capacity = pos.capacity(filt)
        if capacity.sum() < pos.config.min_points:  # the map is not ready (map_ready)
            return
        world = inp.world_measurements()
        odo_row = {v: i for i, v in enumerate(odo.vehicles.tolist())}
        rows = np.array([odo_row[v] for _, v in todo], dtype=np.int64)
        decodable = pos.decodable(world, rows, capacity)
        cache: dict = {}  # the mapped points of each set of stations, this step
        for (r, vid), i, ok in zip(todo, rows.tolist(), decodable.tolist()):
            if not ok:  # too few paths (wait), or paths that cannot take points one to one
                continue
            z, station = world.of_vehicle(i), world.stations_of(i)
            snaps = self.checks.setdefault(vid, [])
            # the first snapshot: Viterbi only; the ML refinement below replaces CWLS
            if (not pos.add_snapshot(filt, snaps, z, cwls=False, station=station,
                                     mp=pos.mapped_cached(filt, station, cache))
                    or len(snaps) < pos.config.snapshots):
                continue
            est = pos.refine(filt, snaps[0].guess_now(), snaps)
            del self.checks[vid]
            self.checked.add(vid)
            filt.stats["relock_checks"] += 1
            if pos.residual_rms(filt, est, snaps) > pos.config.max_rms:
                continue  # the radio solution does not explain its own paths: no verdict
            mean, cov = weighted_mean_cov(bank.x[r], bank.logw[r])
            std = np.sqrt(max(np.linalg.eigvalsh(cov[:2, :2])[-1], 0.0))
            if np.hypot(*(est[:2] - mean[:2])) <= max(cfg.gate_m, 3.0 * std):
                continue
            if (cfg.margin > 0 and pos.explain(filt, snaps, est)
                    - pos.explain(filt, snaps, mean) < cfg.margin):
                filt.stats["relock_refusals"] += 1
                continue  # the filter's estimate explains the paths as well: keep it
            bank.reset(r, pos.particles_around(est, bank.n_particles, filt.rng))
            filt.stats["relocks"] += 1
