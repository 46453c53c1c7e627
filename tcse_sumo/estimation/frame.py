"""The estimators' local frame: world coordinates in, world coordinates out, small numbers inside.

SUMO networks imported from OpenStreetMap keep UTM coordinates (x ~ 6.5e5 m, y ~ 5.5e6 m).
Geometry done at that size loses digits (a plane n.x + d = 0 stored with d ~ 5e6 m), and a
learning step whose gradient is taken at world-frame points scales with the distance to the
origin. Every estimator therefore runs in a local frame whose origin is the first base
station's horizontal position rounded to whole kilometres (:func:`local_origin`): inside,
coordinates stay within about a kilometre of the network; a scenario whose base station is
within 500 m of the world origin keeps its frame exactly (origin 0, results unchanged).

:class:`LocalFrame` moves the run's contract (base stations, GNSS fixes) into the frame and
the estimates and maps back out; :class:`LocalFrameEstimator` wraps an estimator with it
(:func:`~tcse_sumo.estimation.make_estimator` does that for every method).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from ..contract import BaseStation, OdometryStep, RunInfo, StepInput
from .base import Estimator, MapEstimate, StepEstimate

__all__ = ["ORIGIN_GRID_M", "local_origin", "LocalFrame", "LocalFrameEstimator"]

#: the local origin is snapped to this grid [m]
ORIGIN_GRID_M = 1000.0


def local_origin(info: RunInfo) -> np.ndarray:
    """(3,) float [m], the local frame's origin: the first base station's (x, y) rounded to
    :data:`ORIGIN_GRID_M`, z = 0 (heights stay above the ground)."""
    xy = np.asarray(info.base_stations[0].position[:2], dtype=float)
    return np.r_[np.round(xy / ORIGIN_GRID_M) * ORIGIN_GRID_M, 0.0]


@dataclass(frozen=True)
class LocalFrame:
    """A translation of the horizontal plane: ``local = world - origin``.

    Attributes
    ----------
    origin : (3,) float [m], world coordinates of the local origin (z = 0)
    """

    origin: np.ndarray

    @property
    def is_identity(self) -> bool:
        return not np.any(self.origin)

    def info(self, info: RunInfo) -> RunInfo:
        """The run's contract with the base stations in the local frame."""
        if self.is_identity:
            return info
        stations = tuple(BaseStation(b.id, tuple(np.asarray(b.position) - self.origin))
                         for b in info.base_stations)
        position = None if info.base_station is None else stations[0].position
        return dataclasses.replace(info, base_station=position, base_stations=stations)

    def step_input(self, inp: StepInput) -> StepInput:
        """The step with its GNSS fixes in the local frame (NaN stays NaN)."""
        if self.is_identity:
            return inp
        odo = inp.odometry
        local = OdometryStep(odo.vehicles, odo.speed_mps, odo.heading_rad,
                             odo.gnss_xy - self.origin[:2])
        out = dataclasses.replace(inp, odometry=local)
        if inp.world is not None:  # the world-frame view depends on the headings alone
            object.__setattr__(out, "world", inp.world)
        return out

    def estimate(self, est: StepEstimate) -> StepEstimate:
        """A step's estimates back in the world frame."""
        if self.is_identity:
            return est
        return dataclasses.replace(est, x=est.x + self.origin[0], y=est.y + self.origin[1])

    def map(self, m: MapEstimate) -> MapEstimate:
        """A map back in the world frame: CVT positions and edges moved, plane offsets
        d_world = d_local - n . origin (the plane n.x + d = 0)."""
        if self.is_identity:
            return m
        o = self.origin
        cvts = [{**c, "position": [float(v) for v in np.asarray(c["position"], float) + o]}
                for c in m.cvts]
        surfaces = []
        for s in m.surfaces:
            n = np.asarray(s["normal"], dtype=float)
            edge = np.asarray(s.get("edge", []), dtype=float).reshape(-1, 3)
            moved = {**s, "offset": float(s["offset"] - n @ o), "edge": (edge + o).tolist()}
            if "image_point" in s:  # tcse's R_l of eq. (4)
                moved["image_point"] = (np.asarray(s["image_point"], dtype=float) + o).tolist()
            surfaces.append(moved)
        return MapEstimate(cvts, surfaces)


class LocalFrameEstimator(Estimator):
    """An estimator run in a :class:`LocalFrame`: it sees local inputs, the caller sees world
    estimates and maps. Attributes not defined here are the wrapped estimator's.

    Parameters
    ----------
    inner : the estimator, built with ``frame.info(info)``
    info : the run's contract in the world frame
    frame : LocalFrame
    """

    def __init__(self, inner: Estimator, info: RunInfo, frame: LocalFrame) -> None:
        self.inner = inner
        self.info = info
        self.rng = inner.rng
        self.frame = frame
        self.name = inner.name
        self.config_class = inner.config_class

    def __getattr__(self, name: str):
        if name == "inner":  # not yet set (e.g. while unpickling)
            raise AttributeError(name)
        return getattr(self.inner, name)

    @property
    def has_map(self) -> bool:
        return self.inner.has_map

    def step(self, inp: StepInput) -> StepEstimate:
        return self.frame.estimate(self.inner.step(self.frame.step_input(inp)))

    def current_map(self) -> MapEstimate:
        return self.frame.map(self.inner.current_map())

    def finish(self) -> MapEstimate:
        return self.frame.map(self.inner.finish())
