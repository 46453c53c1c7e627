"""Estimators behind one interface; :func:`make_estimator` builds one by its ``--method`` name."""

from __future__ import annotations

import numpy as np

from ..errors import ConfigError
from ..rundir import RunInfo
from .base import SOURCES, Estimator, MapEstimate, StepEstimate
from .coop_slam import ChannelSlam, CoopSlam, CoopSlamConfig
from .dead_reckoning import DeadReckoning

__all__ = ["CoopSlam", "ChannelSlam", "CoopSlamConfig", "ESTIMATORS", "make_estimator", "Estimator", "StepEstimate", "MapEstimate", "SOURCES"]

#: method name -> estimator class
ESTIMATORS: dict[str, type[Estimator]] = {
    cls.name: cls for cls in (DeadReckoning, CoopSlam, ChannelSlam)
}


def make_estimator(method: str, info: RunInfo, rng: np.random.Generator) -> Estimator:
    """Instantiate the estimator registered as ``method``."""
    try:
        cls = ESTIMATORS[method]
    except KeyError:
        raise ConfigError(
            f"unknown estimation method {method!r}; available: {', '.join(sorted(ESTIMATORS))}"
        ) from None
    return cls(info, rng)
