"""Resampling: systematic, when the effective sample size falls below ``ess_threshold`` x N,
followed by a Gaussian kernel jitter (a regularised particle filter)."""

from __future__ import annotations

import numpy as np

from ..particles import normalize_rows, regularized_resample
from .config import ResamplingConfig
from .state import CvtMap, VehicleBank

__all__ = ["Resampler"]


class Resampler:
    """Normalises the weights of the updated particle sets and resamples the degenerate ones."""

    def __init__(self, config: ResamplingConfig, rng: np.random.Generator) -> None:
        self.config, self.rng = config, rng

    def _degenerate(self, logw: np.ndarray, rows: np.ndarray) -> np.ndarray:
        """Normalises the log-weights of ``rows`` of ``logw`` (M, N) in place; the rows whose
        effective sample size 1 / sum w^2 is below ``ess_threshold`` x N."""
        ess = normalize_rows(logw, np.asarray(rows, dtype=np.int64))
        return rows[ess < self.config.ess_threshold * logw.shape[1]]

    def resample(self, bank: VehicleBank, rows: np.ndarray, cvts: CvtMap,
                 cvt_rows: np.ndarray) -> None:
        """Vehicles at bank ``rows``, then CVTs at ``cvt_rows`` (whose moments are refreshed)."""
        cfg = self.config
        nv = bank.n_particles
        for r in self._degenerate(bank.logw, rows):
            bank.x[r] = regularized_resample(bank.x[r], bank.logw[r], self.rng,
                                             cfg.vehicle_bandwidth, cfg.vehicle_jitter_m)
            bank.logw[r] = -np.log(nv)
        if len(cvt_rows) == 0:
            return
        nc = cvts.n_particles
        for c in self._degenerate(cvts.logw, cvt_rows):
            cvts.x[c] = regularized_resample(cvts.x[c], cvts.logw[c], self.rng,
                                             cfg.cvt_bandwidth, cfg.cvt_jitter_m)
            cvts.logw[c] = -np.log(nc)
        cvts.refresh(cvt_rows)
