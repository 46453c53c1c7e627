"""State containers of the cooperative filter: the vehicle bank, the CVT map and the VT buffer.

Each owns its arrays and keeps them in step (``add`` / ``keep`` / ``reset``); the roles
(:mod:`.predictor`, :mod:`.associator`, ...) read and write them but never resize them by
hand. Rows are positions in these arrays; ids (vehicle strings, CVT integers) survive
``keep``.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ..particles import mean_cov_rows, weighted_mean, weighted_mean_cov

__all__ = ["VehicleBank", "CvtMap", "VtBuffer"]


class VehicleBank:
    """The tracked vehicles: N_V particles over (x, y, b) each, and their bookkeeping.

    Attributes
    ----------
    ids : list of str, M vehicle ids (row order)
    x : (M, N_V, 3) float, particles [x m, y m, clock bias m], world frame
    logw : (M, N_V) float, log-weights
    age : (M,) int, steps since the vehicle's state was initialised
    seen : list of M sets of CVT ids associated at the previous step
    lost : (M,) int, consecutive steps with measurements but no LoS association
    """

    def __init__(self, n_particles: int) -> None:
        self.n_particles = n_particles
        self.ids: list[str] = []
        self.x = np.zeros((0, n_particles, 3))
        self.logw = np.zeros((0, n_particles))
        self.age = np.zeros(0, dtype=np.int64)
        self.seen: list[set[int]] = []
        self.lost = np.zeros(0, dtype=np.int64)

    def __len__(self) -> int:
        return len(self.ids)

    def add(self, ids: Sequence[str], particles: np.ndarray) -> None:
        """Start tracking vehicles ``ids`` (k,) from equally weighted particles (k, N_V, 3)."""
        k, nv = len(ids), self.n_particles
        self.ids += list(ids)
        self.x = np.concatenate([self.x, particles])
        self.logw = np.concatenate([self.logw, np.full((k, nv), -np.log(nv))])
        self.age = np.concatenate([self.age, np.zeros(k, dtype=np.int64)])
        self.seen += [set() for _ in ids]
        self.lost = np.concatenate([self.lost, np.zeros(k, dtype=np.int64)])

    def keep(self, mask: np.ndarray) -> None:
        """Keep the rows where ``mask`` (M,) bool is True."""
        self.ids = [v for v, k in zip(self.ids, mask) if k]
        self.x, self.logw, self.age, self.lost = (self.x[mask], self.logw[mask], self.age[mask],
                                                  self.lost[mask])
        self.seen = [s for s, k in zip(self.seen, mask) if k]

    def reset(self, rows: np.ndarray | int, particles: np.ndarray) -> None:
        """Restart vehicles at ``rows`` from equally weighted ``particles`` (..., N_V, 3); they
        are no longer lost."""
        self.x[rows] = particles
        self.logw[rows] = -np.log(self.n_particles)
        self.lost[rows] = 0

    def rows_of(self, vehicles: Sequence[str]) -> np.ndarray:
        """(N,) int: the row of each vehicle id, -1 where it is not tracked."""
        row_of = {v: i for i, v in enumerate(self.ids)}
        return np.array([row_of.get(v, -1) for v in vehicles], dtype=np.int64)

    def row_mask(self, rows: np.ndarray) -> np.ndarray:
        """(M,) bool, True at ``rows`` (np.isin without the sorting)."""
        mask = np.zeros(len(self), dtype=bool)
        mask[rows] = True
        return mask

    def moments(self) -> tuple[np.ndarray, np.ndarray]:
        """Gaussian marginals of every row: (M, 3) means and (M, 3, 3) covariances (+1e-6 I)."""
        mean, cov = weighted_mean_cov(self.x, self.logw)
        return mean, cov + 1e-6 * np.eye(3)

    def estimate(self, rows: np.ndarray) -> np.ndarray:
        """(R, 3) weighted means (x, y, b) of ``rows``."""
        return weighted_mean(self.x[rows], self.logw[rows])


class CvtMap:
    """Common virtual transmitters: N_C particles over the 3-D position each, and bookkeeping.

    Attributes
    ----------
    ids : (C,) int, CVT ids (never reused)
    x : (C, N_C, 3) float, particles [m], world frame
    logw : (C, N_C) float
    n_obs : (C,) int, associated measurements so far
    last_seen : (C,) int, step of the last associated measurement
    owner : (C,) object, None for a shared CVT, else the id of the one vehicle that owns it
    station : (C,) int, index (into ``RunInfo.base_stations``) of the base station whose
        image the CVT is (a virtual transmitter belongs to exactly one transmitter)
    mean, cov : (C, 3), (C, 3, 3) the particles' moments (``refresh`` keeps them current)
    version : int, bumped whenever the rows or their moments change (a key for caches of
        views of the map; ``n_obs`` and ``last_seen`` changes do not bump it)
    """

    _FIELDS = ("ids", "x", "logw", "n_obs", "last_seen", "owner", "station", "mean", "cov")

    def __init__(self, n_particles: int) -> None:
        self.n_particles = n_particles
        self.ids = np.zeros(0, dtype=np.int64)
        self.x = np.zeros((0, n_particles, 3))
        self.logw = np.zeros((0, n_particles))
        self.n_obs = np.zeros(0, dtype=np.int64)
        self.last_seen = np.zeros(0, dtype=np.int64)
        self.owner = np.zeros(0, dtype=object)
        self.station = np.zeros(0, dtype=np.int64)
        self.mean = np.zeros((0, 3))
        self.cov = np.zeros((0, 3, 3))
        self._next_id = 0
        self.version = 0

    def __len__(self) -> int:
        return int(self.ids.size)

    def refresh(self, which: np.ndarray | None = None) -> None:
        """Recompute the moments of ``which`` rows (default all)."""
        if len(self) == 0:
            return
        if which is None:
            which = np.arange(len(self))
        if len(which) == 0:
            return
        # in place, the particles not copied (as weighted_mean_cov of the rows, + 1e-8 I)
        mean_cov_rows(self.x, self.logw, np.asarray(which, dtype=np.int64), self.mean, self.cov,
                      1e-8)
        self.version += 1

    def add(self, particles: np.ndarray, step: int, owner: str | None, n_obs: int,
            station: int = 0) -> None:
        """A new CVT of base station ``station`` from equally weighted ``particles`` (N_C, 3)
        with ``n_obs`` observations."""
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
        self.station = np.append(self.station, np.int64(station))
        self.mean = np.concatenate([self.mean, np.zeros((1, 3))])
        self.cov = np.concatenate([self.cov, np.zeros((1, 3, 3))])
        self.refresh(np.array([len(self) - 1]))

    def keep(self, mask: np.ndarray) -> None:
        """Keep the rows where ``mask`` (C,) bool is True."""
        for name in self._FIELDS:
            setattr(self, name, getattr(self, name)[mask])
        self.version += 1

    def reset(self, row: int, particles: np.ndarray) -> None:
        """Replace row ``row``'s particles by equally weighted ``particles`` (N_C, 3)."""
        self.x[row] = particles
        self.logw[row] = -np.log(self.n_particles)
        self.refresh(np.array([row]))



class VtBuffer:
    """Tentative virtual transmitters (eq. 2) waiting to be clustered into CVTs.

    Attributes
    ----------
    vt : (B, 3) float [m], world frame
    vehicle : (B,) object, the id of the vehicle that recast each
    step : (B,) int, when
    station : (B,) int, the base station (index into ``RunInfo.base_stations``) of the
        measurement each was recast from
    """

    def __init__(self) -> None:
        self.vt = np.zeros((0, 3))
        self.vehicle = np.zeros(0, dtype=object)
        self.step = np.zeros(0, dtype=np.int64)
        self.station = np.zeros(0, dtype=np.int64)

    def __len__(self) -> int:
        return len(self.vt)

    def add(self, vt: np.ndarray, vehicles: Sequence[str], step: int,
            station: np.ndarray | None = None) -> None:
        """Append VTs (k, 3) recast by ``vehicles`` (k,) at ``step`` from measurements of base
        stations ``station`` (k,) int (default: all the first)."""
        veh = np.empty(len(vt), dtype=object)
        veh[:] = list(vehicles)
        self.vt = np.concatenate([self.vt, vt])
        self.vehicle = np.concatenate([self.vehicle, veh])
        self.step = np.concatenate([self.step, np.full(len(vt), step, dtype=np.int64)])
        station = (np.zeros(len(vt), dtype=np.int64) if station is None
                   else np.asarray(station, dtype=np.int64).reshape(len(vt)))
        self.station = np.concatenate([self.station, station])

    def keep(self, mask: np.ndarray) -> None:
        """Keep the entries where ``mask`` (B,) bool is True."""
        self.vt, self.vehicle, self.step = self.vt[mask], self.vehicle[mask], self.step[mask]
        self.station = self.station[mask]
