"""CVT merging and deletion: CVTs that converged onto one point merge; stale CVTs go.

Two deletion policies (``[deletion] policy``): ``"timeout"`` keeps a CVT no vehicle currently
sees (its surface is still there) unless it never matured and has not been seen for
``tentative_timeout_s`` (a ghost, e.g. from clutter), or nobody has seen it for
``cvt_timeout_s``; ``"paper"`` discards a CVT as soon as no observation is associated with it
(Sec. III-A2, "discarding of empty CVT").
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from ..particles import systematic_resample
from .config import DeletionConfig
from .state import CvtMap

__all__ = ["merge_cvts", "stale_cvts", "CvtDeleter"]


def _receivers(mean: np.ndarray, ids: np.ndarray, distance_m: float) -> set[int]:
    """Ids of the CVTs that may receive a merge: those with a later row within ``distance_m``.

    In :func:`merge_cvts` a row's mean changes only at its own turn (as the receiver) and rows
    are visited in order, so a row with no later row in reach of the means at the start never
    receives one; the pairs come from a k-d tree (O(C log C) instead of a distance pass per
    row), with a small tolerance, and the loop applies the exact test.

    Parameters
    ----------
    mean : (C, 3) float [m], ids : (C,) int
    """
    if len(mean) < 2:
        return set()
    pairs = cKDTree(mean).query_pairs(distance_m * (1.0 + 1e-9) + 1e-12, output_type="ndarray")
    return set(ids[np.minimum(pairs[:, 0], pairs[:, 1])].tolist()) if len(pairs) else set()


def merge_cvts(cvts: CvtMap, distance_m: float, share: bool, rng: np.random.Generator) -> int:
    """Merge CVTs whose means are closer than ``distance_m`` (pooling their particles by
    observation count); without sharing only CVTs of one owner merge, and CVTs of different
    base stations never merge. Returns the merges."""
    merged = 0
    receivers = _receivers(cvts.mean, cvts.ids, distance_m)
    i = 0
    while i < len(cvts):
        if cvts.ids[i] not in receivers:  # no CVT ahead of it was ever within reach
            i += 1
            continue
        d = np.linalg.norm(cvts.mean - cvts.mean[i], axis=1)
        same = (d < distance_m) & (np.arange(len(cvts)) > i)
        if not share:
            same &= cvts.owner == cvts.owner[i]
        same &= cvts.station == cvts.station[i]
        for j in np.flatnonzero(same)[::-1]:
            wi, wj = max(cvts.n_obs[i], 1), max(cvts.n_obs[j], 1)
            pool = np.concatenate([cvts.x[i], cvts.x[j]])
            lw = np.concatenate([cvts.logw[i] + np.log(wi), cvts.logw[j] + np.log(wj)])
            pick = systematic_resample(lw, rng)[:: 2][: cvts.n_particles]
            cvts.x[i] = pool[pick]
            cvts.logw[i] = -np.log(cvts.n_particles)
            cvts.n_obs[i] += cvts.n_obs[j]
            cvts.last_seen[i] = max(cvts.last_seen[i], cvts.last_seen[j])
            keep = np.ones(len(cvts), dtype=bool)
            keep[j] = False
            cvts.keep(keep)
            cvts.refresh(np.array([i]))
            merged += 1
        i += 1
    return merged


def stale_cvts(cvts: CvtMap, config: DeletionConfig, step: int, slot_s: float) -> np.ndarray:
    """(C,) bool: the CVTs the deletion policy discards at ``step``."""
    age_steps = step - cvts.last_seen
    if config.policy == "paper":
        return age_steps > 0
    tentative = (cvts.n_obs < config.mature_observations) & (
        age_steps * slot_s > config.tentative_timeout_s)
    return tentative | (age_steps * slot_s > config.cvt_timeout_s)


class CvtDeleter:
    """Merges converged CVTs, then discards the stale ones."""

    def __init__(self, config: DeletionConfig, slot_s: float, rng: np.random.Generator,
                 share: bool = True) -> None:
        self.config, self.slot_s, self.rng, self.share = config, slot_s, rng, share

    def maintain(self, cvts: CvtMap, step: int) -> tuple[int, int]:
        """Returns (merged, deleted)."""
        if len(cvts) == 0:
            return 0, 0
        merged = merge_cvts(cvts, self.config.merge_distance_m, self.share, self.rng)
        drop = stale_cvts(cvts, self.config, step, self.slot_s)
        if drop.any():
            cvts.keep(~drop)
        return merged, int(drop.sum())
