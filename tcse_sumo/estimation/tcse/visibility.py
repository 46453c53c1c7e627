"""tcse's visibility model for the association: the reflective probability p_R of eq. (34)
from each CVT's mapped reflector, where it has one (eqs. 9-13); coop-slam's memory elsewhere."""

from __future__ import annotations

import numpy as np

from ..filter.associator import MemoryVisibility
from ..filter.state import CvtMap, VehicleBank
from .reflector_map import ReflectorMap

__all__ = ["ReflectiveVisibility"]


class ReflectiveVisibility:
    """p_R (V, 1 + C) of coop-slam's memory, replaced by eq. (34) for CVTs with a live
    reflector."""

    def __init__(self, memory: MemoryVisibility, reflector_map: ReflectorMap) -> None:
        self.memory, self.map = memory, reflector_map

    def __call__(self, rows: np.ndarray, antenna: np.ndarray, bank: VehicleBank,
                 cvts: CvtMap) -> np.ndarray:
        p_vis = self.memory(rows, antenna, bank, cvts)
        self.map.reflective_probability(cvts, antenna, p_vis)
        return p_vis
