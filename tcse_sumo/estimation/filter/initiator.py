"""CVT initiation (Sec. II-C): unassociated measurements recast as VTs (eq. 2) are buffered and
clustered by affinity propagation (Frey & Dueck; the paper's [30], [49]); a cluster holding
VTs of at least ``min_cluster_vehicles`` vehicles and ``min_cluster_size`` VTs becomes a CVT.

With no sharing (``channel-slam``) each vehicle's VTs are clustered on their own and its CVTs
belong to it alone. With several base stations the VTs of each station are clustered apart (a
VT is the image of one transmitter) and a cluster's CVT belongs to that station.
"""

from __future__ import annotations

import numpy as np

from ..affinity import affinity_propagation
from ..likelihood import recast_vt
from .config import InitiationConfig
from .kernels import RadioGeometry
from .state import CvtMap, VtBuffer

__all__ = ["CvtInitiator"]


class CvtInitiator:
    """Buffers new VTs and establishes CVTs from their clusters."""

    def __init__(self, config: InitiationConfig, geometry: RadioGeometry, slot_s: float,
                 rng: np.random.Generator, share: bool = True) -> None:
        self.config, self.geometry, self.rng, self.share = config, geometry, rng, share
        self.buffer_steps = int(round(config.buffer_s / slot_s))
        # one vehicle's VTs suffice when CVTs are not shared
        self.min_vehicles = config.min_cluster_vehicles if share else 1

    def collect(self, buffer: VtBuffer, mean: np.ndarray, z: np.ndarray, vehicles: list[str],
                step: int, station: np.ndarray | None = None) -> int:
        """Recast measurements ``z`` (K, 3) of base stations ``station`` (K,) int (default:
        the first) of vehicles with moments ``mean`` (K, 3) (x, y, b) as VTs (eq. 2) into the
        buffer; returns K."""
        vt = recast_vt(self.geometry.antenna(mean), mean[:, 2], z[:, 0], z[:, 1], z[:, 2])
        buffer.add(vt, vehicles, step, station)
        return len(vt)

    def establish(self, buffer: VtBuffer, cvts: CvtMap, step: int) -> int:
        """Affinity propagation over the buffered VTs; qualifying clusters become CVTs (their
        VTs leave the buffer). Returns the number of CVTs created."""
        cfg = self.config
        old = buffer.step < step - self.buffer_steps
        if old.any():
            buffer.keep(~old)
        if len(buffer) < cfg.min_cluster_size:
            return 0
        groups = [None] if self.share else sorted(set(buffer.vehicle.tolist()))
        stations = self.geometry.stations
        multi = len(stations) > 1
        used = np.zeros(len(buffer), dtype=bool)
        created = 0
        for s, g in ((s, g) for s in range(len(stations)) for g in groups):
            members = np.arange(len(buffer)) if g is None else np.flatnonzero(buffer.vehicle == g)
            if multi:  # never cluster VTs of different base stations together
                members = members[buffer.station[members] == s]
            if len(members) < cfg.min_cluster_size:
                continue
            labels = affinity_propagation(buffer.vt[members], preference=-cfg.ap_preference_m**2)
            for ex in np.unique(labels):
                cl = members[labels == ex]
                if len(cl) < cfg.min_cluster_size:
                    continue
                if len(set(buffer.vehicle[cl].tolist())) < self.min_vehicles:
                    continue
                near = np.linalg.norm(buffer.vt[cl].mean(axis=0) - stations[s])
                if near < cfg.anchor_exclusion_m:
                    used[cl] = True  # LoS measurements that missed the base station: no CVT
                    continue
                self._new_cvt(cvts, buffer.vt[cl], step, g, len(cl), s)
                used[cl] = True
                created += 1
        if used.any():
            buffer.keep(~used)
        return created

    def _new_cvt(self, cvts: CvtMap, vts: np.ndarray, step: int, owner, n_obs: int,
                 station: int = 0) -> None:
        """A CVT whose particles are drawn around the clustered VTs (bootstrap + spread)."""
        nc = cvts.n_particles
        spread = np.maximum(vts.std(axis=0), 0.5)
        pick = self.rng.integers(0, len(vts), nc)
        particles = vts[pick] + self.rng.standard_normal((nc, 3)) * spread
        cvts.add(particles, step, owner, n_obs, station)
