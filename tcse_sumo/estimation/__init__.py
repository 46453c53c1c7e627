"""Estimators behind one interface; :func:`make_estimator` builds one by its ``--method`` name."""

from __future__ import annotations

import numpy as np

from ..errors import ConfigError
from ..rundir import RunInfo
from .base import SOURCES, Estimator, MapEstimate, StepEstimate
from .dead_reckoning import DeadReckoning

__all__ = ["ESTIMATORS", "make_estimator", "Estimator", "StepEstimate", "MapEstimate", "SOURCES"]

#: method name -> estimator class
ESTIMATORS: dict[str, type[Estimator]] = {DeadReckoning.name: DeadReckoning}


def make_estimator(method: str, info: RunInfo, rng: np.random.Generator) -> Estimator:
    """Instantiate the estimator registered as ``method``."""
    try:
        cls = ESTIMATORS[method]
    except KeyError:
        raise ConfigError(
            f"unknown estimation method {method!r}; available: {', '.join(sorted(ESTIMATORS))}"
        ) from None
    return cls(info, rng)
