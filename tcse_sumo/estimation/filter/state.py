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

    Storage: every attribute above is the view of the first C rows of a buffer with room for
    ``capacity`` rows, doubled when full, so that a new CVT copies one row, not the whole map
    (amortised O(1) per ``add`` instead of O(C)); ``keep`` compacts the kept rows into fresh
    buffers of the same capacity. Rows are written in place (as ``refresh`` always did); a
    view taken before ``add`` or ``keep`` keeps its rows.
    """

    _FIELDS = ("ids", "x", "logw", "n_obs", "last_seen", "owner", "station", "mean", "cov")

    def __init__(self, n_particles: int) -> None:
        self.n_particles = n_particles
        self._rows = 0
        nc = n_particles
        # (row shape, dtype) of each field's buffer
        self._layout = {"ids": ((), np.int64), "x": ((nc, 3), float), "logw": ((nc,), float),
                        "n_obs": ((), np.int64), "last_seen": ((), np.int64),
                        "owner": ((), object), "station": ((), np.int64),
                        "mean": ((3,), float), "cov": ((3, 3), float)}
        self._buffers = self._allocate(0)
        self._expose()
        self._next_id = 0
        self.version = 0

    def __len__(self) -> int:
        return self._rows

    @property
    def capacity(self) -> int:
        """Rows the buffers hold before the next ``add`` doubles them."""
        return len(self._buffers["ids"])

    def _allocate(self, capacity: int) -> dict[str, np.ndarray]:
        return {name: (np.full(capacity, None, dtype=object) if dtype is object
                       else np.empty((capacity, *shape), dtype=dtype))
                for name, (shape, dtype) in self._layout.items()}

    def _expose(self) -> None:
        """The public attributes: views of the buffers' first ``len(self)`` rows."""
        for name, buf in self._buffers.items():
            setattr(self, name, buf[:self._rows])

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
        row = self._rows
        if row == self.capacity:  # full: double (the rows so far copied once)
            grown = self._allocate(max(2 * row, 8))
            for name, buf in self._buffers.items():
                grown[name][:row] = buf[:row]
            self._buffers = grown
        buf = self._buffers
        buf["ids"][row] = self._next_id
        self._next_id += 1
        buf["x"][row] = particles
        buf["logw"][row] = -np.log(self.n_particles)
        buf["n_obs"][row] = n_obs
        buf["last_seen"][row] = step
        buf["owner"][row] = owner
        buf["station"][row] = station
        buf["mean"][row] = 0.0
        buf["cov"][row] = 0.0
        self._rows = row + 1
        self._expose()
        self.refresh(np.array([row]))

    def keep(self, mask: np.ndarray) -> None:
        """Keep the rows where ``mask`` (C,) bool is True."""
        kept = self._allocate(self.capacity)
        rows = len(self.ids[mask])
        for name in self._FIELDS:
            kept[name][:rows] = getattr(self, name)[mask]
        self._buffers, self._rows = kept, rows
        self._expose()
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
