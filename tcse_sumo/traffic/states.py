"""Vehicle states at one step, in tcse_sumo's conventions (converted once, at the SUMO boundary)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["VehicleStates"]


@dataclass(frozen=True)
class VehicleStates:
    """The vehicles present after SUMO step ``step``.

    Attributes
    ----------
    step : int, step index k (``time_s = k * slot_s``)
    time_s : float [s]
    ids : (N,) tuple of str, vehicle ids
    positions : (N, 3) float [m], antenna position in the world frame: the vehicle centre
        (SUMO reports the front bumper), z = antenna height
    speed_mps : (N,) float [m/s]
    heading_rad : (N,) float [rad], counter-clockwise from +x, wrapped to [-pi, pi)
    departed : tuple of str, ids that entered at this step
    arrived : tuple of str, ids that left at this step (no longer in ``ids``)
    """

    step: int
    time_s: float
    ids: tuple[str, ...]
    positions: np.ndarray
    speed_mps: np.ndarray
    heading_rad: np.ndarray
    departed: tuple[str, ...] = ()
    arrived: tuple[str, ...] = ()

    def __len__(self) -> int:
        return len(self.ids)
