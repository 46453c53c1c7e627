"""Estimators behind one interface; :func:`make_estimator` builds one by its ``--method`` name."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from ..configtools import from_mapping
from ..errors import ConfigError
from ..contract import SOURCES, RunInfo
from .base import Estimator, MapEstimate, StepEstimate
from .dead_reckoning import DeadReckoning
from .frame import LocalFrame, LocalFrameEstimator, local_origin
from .filter import ChannelSlam, CoopSlam, CoopSlamConfig
from .tcse import Tcse, TcseConfig

__all__ = ["CoopSlam", "ChannelSlam", "CoopSlamConfig", "Tcse", "TcseConfig", "ESTIMATORS",
           "make_estimator", "method_options", "check_method", "Estimator", "StepEstimate", "MapEstimate",
           "SOURCES"]

#: method name -> estimator class
ESTIMATORS: dict[str, type[Estimator]] = {
    cls.name: cls for cls in (DeadReckoning, CoopSlam, ChannelSlam, Tcse)
}


def check_method(method: str, where: str) -> type[Estimator]:
    """The estimator class registered as ``method``; an unknown name is a ConfigError at
    ``where``."""
    try:
        return ESTIMATORS[method]
    except KeyError:
        raise ConfigError(
            f"{where}: unknown estimation method {method!r}; available: "
            f"{', '.join(sorted(ESTIMATORS))}"
        ) from None


def method_options(tables: Mapping[str, Any], method: str, where: str = "[estimator]"
                   ) -> dict[str, Any]:
    """The options of ``method`` from an ``[estimator]`` table of per-method tables.

    Every key must name a known method, and the method running: a table for another method
    would be silently ignored (a sweep over it would run identical duplicates), so it is an
    error naming it.

    Parameters
    ----------
    tables : {method name: its options table}
    method : the method that runs
    where : location for error messages
    """
    check_method(method, "--method")
    for name in tables:
        check_method(name, f"{where[:-1]}.{name}]")
        if name != method:
            raise ConfigError(f"{where[:-1]}.{name}] sets options of method {name!r}, but the "
                              f"method running is {method!r}")
    options = tables.get(method, {})
    if not isinstance(options, Mapping):
        raise ConfigError(f"{where[:-1]}.{method}] must be a table, got {options!r}")
    return dict(options)


def make_estimator(method: str, info: RunInfo, rng: np.random.Generator,
                   options: Mapping[str, Any] | None = None) -> Estimator:
    """Instantiate the estimator registered as ``method``, in the run's local frame
    (:mod:`~tcse_sumo.estimation.frame`: inputs and outputs stay in the world frame).

    Parameters
    ----------
    method : a key of :data:`ESTIMATORS`
    info : the run's contract settings
    rng : the estimator's only source of randomness
    options : the method's settings (``[estimator.<method>]`` with its nested per-component
        tables), validated against its config dataclass (unknown keys are errors)
    """
    cls = check_method(method, "--method")
    options = dict(options or {})
    frame = LocalFrame(local_origin(info))
    local = frame.info(info)
    if cls.config_class is None:
        if options:
            raise ConfigError(f"[estimator.{method}]: method {method!r} takes no options, "
                              f"got {', '.join(sorted(options))}")
        inner = cls(local, rng)
    else:
        inner = cls(local, rng, from_mapping(cls.config_class, options, f"[estimator.{method}]"))
    # every estimator runs in the local frame (frame.py); at origin 0 it is the estimator itself
    return inner if frame.is_identity else LocalFrameEstimator(inner, info, frame)
