"""Recovery of lost vehicles: a vehicle whose LoS (the known base station) has not been
associated for ``lost_after_steps`` steps has locked onto a wrong solution; its particles are
re-spread around its estimate with ``recover_std_m`` (position and clock bias)."""

from __future__ import annotations

import numpy as np

from .config import RecoveryConfig
from .state import VehicleBank

__all__ = ["LostVehicleRecovery"]


class LostVehicleRecovery:
    def __init__(self, config: RecoveryConfig, rng: np.random.Generator) -> None:
        self.config, self.rng = config, rng

    def recover(self, bank: VehicleBank, rows: np.ndarray) -> int:
        """Re-spread the lost vehicles among bank ``rows``; returns how many."""
        lost = rows[bank.lost[rows] >= self.config.lost_after_steps]
        if lost.size == 0:
            return 0
        mean = bank.estimate(lost)
        std = self.config.recover_std_m
        spread = np.array([std, std, std])
        bank.reset(lost, mean[:, None, :]
                   + self.rng.standard_normal((len(lost), bank.n_particles, 3)) * spread)
        return int(lost.size)
