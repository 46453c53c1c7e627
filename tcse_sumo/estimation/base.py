"""The estimator interface: what every positioning method (dead reckoning, coop-SLAM, TCSE) implements.

An estimator sees exactly what ``run-format.md`` gives it: the contract part of
``scenario.toml`` (:class:`~tcse_sumo.contract.RunInfo`) and, step by step, the odometry and
measurements of the vehicles present (:class:`~tcse_sumo.contract.StepInput`). The same object
runs in lockstep inside ``tcse-sumo run`` and offline over a run directory.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass, field

import numpy as np

from ..contract import SOURCES, RunInfo, StepInput

__all__ = ["SOURCES", "StepEstimate", "MapEstimate", "Estimator"]


@dataclass(frozen=True)
class StepEstimate:
    """Estimates for the vehicles present at one step.

    Attributes
    ----------
    step : int
    time_s : float [s]
    vehicles : (N,) object (str), same order as the step's odometry
    x, y : (N,) float [m], world frame; NaN for source ``unknown``
    clock_bias_m : (N,) float [m]; NaN for source ``unknown``
    source : (N,) object (str), one of :data:`SOURCES`
    """

    step: int
    time_s: float
    vehicles: np.ndarray
    x: np.ndarray
    y: np.ndarray
    clock_bias_m: np.ndarray
    source: np.ndarray

    def columns(self) -> dict[str, np.ndarray]:
        """Column dict for the ``estimates`` table."""
        n = len(self.vehicles)
        return {
            "step": np.full(n, self.step, dtype=np.int64),
            "time_s": np.full(n, self.time_s),
            "vehicle": self.vehicles,
            "x": self.x,
            "y": self.y,
            "clock_bias_m": self.clock_bias_m,
            "source": self.source,
        }


@dataclass(frozen=True)
class MapEstimate:
    """The estimated map at the end of a run (``map.json``).

    Attributes
    ----------
    cvts : list of {"id": str, "position": [x, y, z]}
    surfaces : list of {"id": str, "normal": [nx, ny, nz], "offset": d, "edge": [[x, y, z], ...]}
    """

    cvts: list[dict] = field(default_factory=list)
    surfaces: list[dict] = field(default_factory=list)


class Estimator(ABC):
    """Base class of positioning methods.

    Parameters
    ----------
    info : RunInfo, the contract part of the run's ``scenario.toml``
    rng : numpy.random.Generator, the only source of randomness of the estimator
    """

    #: name used on the command line (``--method``)
    name: str = ""
    #: frozen dataclass of the method's options (``[estimator.<name>]``), None if it has none
    config_class: type | None = None

    def __init__(self, info: RunInfo, rng: np.random.Generator, config=None) -> None:
        self.info = info
        self.rng = rng

    @abstractmethod
    def step(self, inp: StepInput) -> StepEstimate:
        """Consume one step of odometry and measurements; return the estimates of that step."""

    @property
    def has_map(self) -> bool:
        """Whether the method estimates a map (it overrides :meth:`current_map`)."""
        return type(self).current_map is not Estimator.current_map

    def current_map(self) -> MapEstimate:
        """The map estimated so far (a snapshot; the run goes on). Methods without a map return
        an empty one."""
        return MapEstimate()

    def role_seconds(self) -> dict[str, float]:
        """Wall-clock seconds spent per role so far, ``{role: seconds}``
        (:mod:`~.filter.timing`); empty for a method that is not composed of roles."""
        timer = getattr(getattr(self, "filter", None), "timings", None)
        return dict(timer.seconds) if timer is not None else {}

    def finish(self) -> MapEstimate:
        """Called once after the last step; returns the estimated map."""
        return self.current_map()
