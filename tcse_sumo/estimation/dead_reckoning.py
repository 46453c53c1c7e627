"""Dead reckoning: the GNSS fix at entry, then odometry integration (the honest baseline)."""

from __future__ import annotations

import numpy as np

from ..contract import StepInput
from .base import Estimator, StepEstimate

__all__ = ["DeadReckoning"]


class DeadReckoning(Estimator):
    """GNSS at entry plus integration of the noisy odometry; the clock bias is left at 0.

    A vehicle with no GNSS fix at its first step cannot be positioned by this method: it is
    reported with source ``unknown`` (NaN) until a fix arrives. A fix at any later step resets
    the vehicle to the fix (source ``gnss``).
    """

    name = "dead-reckoning"

    def __init__(self, info, rng, config=None) -> None:
        super().__init__(info, rng)
        self._xy: dict[str, np.ndarray] = {}

    def step(self, inp: StepInput) -> StepEstimate:
        odo = inp.odometry
        n = len(odo.vehicles)
        xy = np.full((n, 2), np.nan)
        source = np.full(n, "unknown", dtype=object)
        # r_k = r_{k-1} + v_k t_delta (cos h_k, sin h_k): the prediction of eq. (26) without noise
        step_xy = (odo.speed_mps * self.info.slot_s)[:, None] * np.stack(
            [np.cos(odo.heading_rad), np.sin(odo.heading_rad)], axis=1
        )
        has_fix = np.all(np.isfinite(odo.gnss_xy), axis=1)
        present = set()
        for i, vid in enumerate(odo.vehicles):
            present.add(vid)
            if has_fix[i]:
                self._xy[vid] = odo.gnss_xy[i].copy()
                source[i] = "gnss"
            elif vid in self._xy:
                self._xy[vid] = self._xy[vid] + step_xy[i]
                source[i] = "dead_reckoning"
            else:
                continue
            xy[i] = self._xy[vid]
        # vehicles gone from the scenario are forgotten
        for vid in set(self._xy) - present:
            del self._xy[vid]
        bias = np.where(source == "unknown", np.nan, 0.0)
        return StepEstimate(inp.step, inp.time_s, odo.vehicles, xy[:, 0], xy[:, 1], bias, source)
