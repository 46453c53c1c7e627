"""Estimators behind one interface; :func:`make_estimator` builds one by its ``--method`` name."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from ..configtools import from_mapping
from ..errors import ConfigError
from ..rundir import RunInfo
from .base import SOURCES, Estimator, MapEstimate, StepEstimate
from .coop_slam import ChannelSlam, CoopSlam, CoopSlamConfig
from .dead_reckoning import DeadReckoning
from .tcse import Tcse, TcseConfig

__all__ = ["CoopSlam", "ChannelSlam", "CoopSlamConfig", "Tcse", "TcseConfig", "ESTIMATORS", "make_estimator", "Estimator", "StepEstimate", "MapEstimate", "SOURCES"]

#: method name -> estimator class
ESTIMATORS: dict[str, type[Estimator]] = {
    cls.name: cls for cls in (DeadReckoning, CoopSlam, ChannelSlam, Tcse)
}


def make_estimator(method: str, info: RunInfo, rng: np.random.Generator,
                   options: Mapping[str, Any] | None = None) -> Estimator:
    """Instantiate the estimator registered as ``method``.

    Parameters
    ----------
    method : a key of :data:`ESTIMATORS`
    info : the run's contract settings
    rng : the estimator's only source of randomness
    options : the method's settings (``[estimator.<method>]``), validated against its config
        dataclass (unknown keys are errors)
    """
    try:
        cls = ESTIMATORS[method]
    except KeyError:
        raise ConfigError(
            f"unknown estimation method {method!r}; available: {', '.join(sorted(ESTIMATORS))}"
        ) from None
    options = dict(options or {})
    if cls.config_class is None:
        if options:
            raise ConfigError(f"[estimator.{method}]: method {method!r} takes no options, "
                              f"got {', '.join(sorted(options))}")
        return cls(info, rng)
    return cls(info, rng, from_mapping(cls.config_class, options, f"[estimator.{method}]"))
