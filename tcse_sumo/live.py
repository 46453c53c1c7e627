"""The live view of a lockstep run in sumo-gui (``tcse-sumo run SCENARIO --gui``).

:class:`LiveView` takes the TraCI connection of a running ``sumo-gui`` and, called once per step
with the step's truth and the estimator's output, draws through TraCI's poi / polygon API:

- every vehicle's **estimated position** as a POI of type ``estimate:<source>`` (``gnss``,
  ``wakeup``, ``slam``, ``dead_reckoning``, ``unknown``: the ``estimates.source`` values),
  coloured by its current error, the distance from the estimate to the vehicle's true centre
  (:data:`ERROR_SCALE`: green below 0.5 m, yellow below 2 m, red beyond; grey when the source is
  ``unknown`` and there is no estimate, drawn then at the true position);
- the **base stations** (POIs of type ``base_station``);
- the estimator's current map: the **CVTs** (POIs of type ``cvt``) and the **learned reflector
  planes**, each the ground projection of its edge drawn as an outlined polygon (type
  ``reflector``; a vertical facade shows as a thick line along its footprint).

Everything is updated every step; the POIs of vehicles that left, and the CVTs and reflectors
that the estimator dropped, are removed. Positions are in the world frame, which is SUMO's
network frame: the estimators return estimates and maps in the world frame even when they run
in a local one (:mod:`tcse_sumo.estimation.frame`).

SUMO draws the state after each simulation step, and the estimates of a step are known only
once SUMO has made that step: what is drawn lags the vehicles by one step (one slot).

This module is wired by :mod:`tcse_sumo.pipeline` only; no stage imports it.
"""

from __future__ import annotations

import contextlib
import logging
import math
from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from traci.exceptions import FatalTraCIError, TraCIException

from .contract import RunInfo
from .errors import SumoError

__all__ = [
    "ERROR_SCALE",
    "UNKNOWN_COLOUR",
    "BASE_STATION_COLOUR",
    "CVT_COLOUR",
    "REFLECTOR_COLOUR",
    "error_colour",
    "LiveView",
]

log = logging.getLogger(__name__)

RGBA = tuple[int, int, int, int]

#: (upper error bound [m], colour) of the estimate POIs, in increasing order
ERROR_SCALE: tuple[tuple[float, RGBA], ...] = (
    (0.5, (0, 200, 70, 255)),       # green: error < 0.5 m
    (2.0, (255, 190, 0, 255)),      # yellow: 0.5 m <= error < 2 m
    (math.inf, (230, 30, 40, 255)),  # red: error >= 2 m
)
#: colour of a vehicle without an estimate (source ``unknown``)
UNKNOWN_COLOUR: RGBA = (150, 150, 160, 255)
BASE_STATION_COLOUR: RGBA = (20, 40, 220, 255)
CVT_COLOUR: RGBA = (0, 170, 230, 255)
#: colour of the learned reflector planes (distinct from SUMO's own drawing)
REFLECTOR_COLOUR: RGBA = (200, 0, 200, 255)

#: drawing layers: above the road network and the vehicles
_LAYER = {"reflector": 1000.0, "cvt": 1010.0, "base_station": 1020.0, "estimate": 1030.0}
#: POI diameters [m]
_SIZE = {"estimate": 1.6, "cvt": 1.2, "base_station": 3.0}
REFLECTOR_LINE_M = 0.6
#: the view first frames the base stations with this margin [m]
_FRAME_MARGIN_M = 60.0
#: and a screenshot frames what is drawn with this margin [m]
_SHOT_MARGIN_M = 8.0


def error_colour(error_m: float) -> RGBA:
    """The colour of an estimate with this error [m] (:data:`ERROR_SCALE`); NaN: unknown."""
    if not math.isfinite(error_m):
        return UNKNOWN_COLOUR
    return next(colour for bound, colour in ERROR_SCALE if error_m < bound)


class _Layer:
    """The shapes of one kind drawn by us: adds new ids, updates changed ones, removes the rest.

    ``add(id, geometry, colour, type)``, ``move(id, geometry)``, ``recolour(id, colour)``,
    ``retype(id, type)`` and ``remove(id)`` are the TraCI calls of the shape domain.
    """

    def __init__(self, add: Callable, move: Callable, recolour: Callable, retype: Callable,
                 remove: Callable) -> None:
        self._add, self._move, self._recolour, self._retype, self._remove = (
            add, move, recolour, retype, remove)
        self.drawn: dict[str, tuple[Any, RGBA, str]] = {}

    def sync(self, shapes: Mapping[str, tuple[Any, RGBA, str]]) -> None:
        for sid in [s for s in self.drawn if s not in shapes]:
            self._remove(sid)
            del self.drawn[sid]
        for sid, (geometry, colour, kind) in shapes.items():
            old = self.drawn.get(sid)
            if old is None:
                self._add(sid, geometry, colour, kind)
            else:
                if old[0] != geometry:
                    self._move(sid, geometry)
                if old[1] != colour:
                    self._recolour(sid, colour)
                if old[2] != kind:
                    self._retype(sid, kind)
            self.drawn[sid] = (geometry, colour, kind)


class LiveView:
    """Draws the estimates and the map of a lockstep run into a running sumo-gui.

    Parameters
    ----------
    conn : the ``traci`` connection of the sumo-gui run (``TrafficSimulation.connection``)
    info : RunInfo, for the base stations
    screenshots : {step: PNG path}, screenshots of the view taken at these steps, framed on
        everything drawn (``traci.gui.screenshot``: SUMO writes the file while it makes the
        next step, so the last step of a run cannot have one)
    view : sumo-gui view id
    """

    def __init__(self, conn: Any, info: RunInfo,
                 screenshots: Mapping[int, str | Path] | None = None,
                 view: str = "View #0") -> None:
        self.conn = conn
        self.view = view
        self.screenshots = {int(k): Path(v) for k, v in (screenshots or {}).items()}
        self.stations = np.array([b.position[:2] for b in info.base_stations], dtype=float)
        poi, poly = conn.poi, conn.polygon
        self.points = _Layer(
            lambda i, xy, c, t: poi.add(i, xy[0], xy[1], c, poiType=t, layer=_LAYER[_kind(t)],
                                        width=_SIZE[_kind(t)], height=_SIZE[_kind(t)]),
            lambda i, xy: poi.setPosition(i, xy[0], xy[1]),
            poi.setColor, poi.setType, poi.remove)
        self.polygons = _Layer(
            lambda i, shape, c, t: poly.add(i, shape, c, fill=False, polygonType=t,
                                            layer=_LAYER[t], lineWidth=REFLECTOR_LINE_M),
            poly.setShape, poly.setColor, poly.setType, poly.remove)
        self.stations_drawn = {f"bs:{b.id}": (_xy(b.position), BASE_STATION_COLOUR, "base_station")
                               for b in info.base_stations}
        with _one_line("cannot draw the base stations"):
            self.points.sync(self.stations_drawn)
            self._frame(self.stations)
        log.info("live view: %d base station(s) drawn in sumo-gui", len(self.stations))

    def update(self, truth, estimate=None, current_map=None) -> None:
        """Draw one step.

        Parameters
        ----------
        truth : VehicleStates of the step (true vehicle centres)
        estimate : StepEstimate of the same step, or None (no estimator: only the stations)
        current_map : MapEstimate of the estimator after the step, or None
        """
        with _one_line(f"cannot draw step {truth.step}"):
            self._draw(truth, estimate, current_map)

    def _draw(self, truth, estimate, current_map) -> None:
        points = dict(self.stations_drawn)
        if estimate is not None:
            points.update(_estimate_points(truth, estimate))
        if current_map is not None:
            points.update({f"cvt:{c['id']}": (_xy(c["position"]), CVT_COLOUR, "cvt")
                           for c in current_map.cvts})
            self.polygons.sync({f"reflector:{s['id']}": (_footprint(s["edge"]),
                                                          REFLECTOR_COLOUR, "reflector")
                                for s in current_map.surfaces if len(s.get("edge", ())) >= 2})
        self.points.sync(points)
        path = self.screenshots.get(int(truth.step))
        if path is not None:  # framed on everything drawn
            drawn = [p[0] for p in self.points.drawn.values()]
            drawn += [xy for s in self.polygons.drawn.values() for xy in s[0]]
            self.screenshot(path, np.array(drawn, dtype=float), margin=_SHOT_MARGIN_M)

    def screenshot(self, path: str | Path, frame: np.ndarray | None = None,
                   margin: float = _SHOT_MARGIN_M) -> None:
        """Ask sumo-gui for a PNG of the view (written during the next simulation step),
        framed on the points ``frame`` (M, 2) with ``margin`` [m] when given."""
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        if frame is not None and len(frame):
            self._frame(frame, margin)
        self.conn.gui.screenshot(self.view, str(path))
        log.info("live view: screenshot -> %s", path)

    def _frame(self, xy: np.ndarray, margin: float = _FRAME_MARGIN_M) -> None:
        lo, hi = xy.min(axis=0) - margin, xy.max(axis=0) + margin
        self.conn.gui.setBoundary(self.view, float(lo[0]), float(lo[1]), float(hi[0]),
                                  float(hi[1]))


@contextlib.contextmanager
def _one_line(what: str) -> Iterator[None]:
    """TraCI's errors (e.g. the sumo-gui window was closed) as one-line SumoErrors."""
    try:
        yield
    except (TraCIException, FatalTraCIError) as exc:
        raise SumoError(f"sumo-gui live view: {what}: {exc}") from None


def _kind(poi_type: str) -> str:
    return poi_type.split(":", 1)[0]


def _xy(position: Sequence[float]) -> tuple[float, float]:
    return (round(float(position[0]), 3), round(float(position[1]), 3))


def _footprint(edge: Iterable[Sequence[float]]) -> tuple[tuple[float, float], ...]:
    """The ground projection of a reflector's edge polygon (closed)."""
    shape = tuple(_xy(p) for p in edge)
    return shape + shape[:1]


def _estimate_points(truth, estimate) -> dict[str, tuple[tuple[float, float], RGBA, str]]:
    """{POI id: (xy, colour, type)} of the step's estimates; a vehicle without an estimate is
    drawn grey at its true position."""
    where = {v: p for v, p in zip(truth.ids, np.asarray(truth.positions)[:, :2])}
    out = {}
    for v, x, y, source in zip(estimate.vehicles, estimate.x, estimate.y, estimate.source):
        true_xy = where.get(v)
        if math.isfinite(x) and math.isfinite(y):
            error = math.hypot(x - true_xy[0], y - true_xy[1]) if true_xy is not None else math.nan
            xy = (x, y)
        elif true_xy is not None:
            error, xy = math.nan, true_xy
        else:
            continue
        out[f"est:{v}"] = (_xy(xy), error_colour(error), f"estimate:{source}")
    return out
