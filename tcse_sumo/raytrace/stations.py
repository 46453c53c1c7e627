"""Several transmitters (a network of base stations) over one scene.

One :class:`~tcse_sumo.raytrace.ImageSourceTracer` per base station, all sharing the same
:class:`~tcse_sumo.scene.Scene` (its mesh and Embree index are built once); a call traces every
receiver from every base station and returns one :class:`PathTable` whose ``tx_index`` names
the base station of each path.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ..errors import ConfigError, GeometryError
from ..scene import Scene
from .image_source import ImageSourceTracer, RadioConfig
from .paths import PathTable

__all__ = ["StationTracers", "trace_stations"]


def trace_stations(tracers: Sequence[ImageSourceTracer], rx: np.ndarray) -> PathTable:
    """Every path from every transmitter to every receiver.

    Parameters
    ----------
    tracers : B tracers, one per transmitter (index = ``tx_index`` of the result)
    rx : (N, 3) float [m], receiver positions, world frame

    Returns
    -------
    PathTable sorted by receiver, transmitter, kind and length
    """
    tables = [t.trace(rx) for t in tracers]
    if len(tables) == 1:
        return tables[0]
    return PathTable.concatenate([tab.with_tx_index(b) for b, tab in enumerate(tables)])


class StationTracers:
    """The tracers of a network of base stations.

    Parameters
    ----------
    scene : Scene, shared by every tracer
    positions : (B, 3) float [m], antenna positions, world frame (B >= 1)
    config : RadioConfig
    ids : B str, the base stations' ids (for messages); default ``bs0``, ``bs1``, ...

    Raises
    ------
    GeometryError
        a base station inside a building or below the ground, naming its id
    """

    def __init__(self, scene: Scene, positions: np.ndarray, config: RadioConfig | None = None,
                 ids: Sequence[str] | None = None) -> None:
        positions = np.asarray(positions, dtype=float).reshape(-1, 3)
        if not len(positions):
            raise ConfigError("at least one base station is needed")
        self.ids = tuple(ids) if ids is not None else tuple(f"bs{i}" for i in range(len(positions)))
        if len(self.ids) != len(positions):
            raise ConfigError(f"{len(self.ids)} ids for {len(positions)} base stations")
        self.tracers: list[ImageSourceTracer] = []
        for ident, pos in zip(self.ids, positions):
            try:
                self.tracers.append(ImageSourceTracer(scene, pos, config))
            except GeometryError as exc:
                raise GeometryError(f"base station {ident!r} at {pos.tolist()}: {exc}") from None

    def __len__(self) -> int:
        return len(self.tracers)

    def trace(self, rx: np.ndarray) -> PathTable:
        """:func:`trace_stations` over this network's tracers."""
        return trace_stations(self.tracers, rx)
