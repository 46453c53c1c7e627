"""Several transmitters (a network of base stations) over one scene.

One :class:`~tcse_sumo.raytrace.ImageSourceTracer` per base station, all sharing the same
:class:`~tcse_sumo.scene.Scene` (its mesh and Embree index are built once); a call traces every
receiver from every base station and returns one :class:`PathTable` whose ``tx_index`` names
the base station of each path. The stations are validated together
(:func:`~tcse_sumo.raytrace.image_source.trace_transmitters`: one Embree pass for the legs of
all of them, one sort), with exactly the paths of tracing them one by one.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from ..errors import ConfigError, GeometryError
from ..scene import Scene
from .image_source import ImageSourceTracer, RadioConfig, trace_transmitters
from .paths import PathTable

__all__ = ["StationTracers", "trace_stations", "COVERAGE_BINS", "receiver_counts",
           "coverage_shares"]

#: labels of coverage shares: receivers with 0, 1, 2, 3 and 4 or more paths
COVERAGE_BINS = ("0", "1", "2", "3", "4+")


def receiver_counts(paths: PathTable, n_rx: int, n_tx: int) -> tuple[np.ndarray, np.ndarray]:
    """How many paths each receiver got, and from which transmitters.

    Parameters
    ----------
    paths : PathTable of ``n_rx`` receivers and ``n_tx`` transmitters

    Returns
    -------
    per_rx : (n_rx,) int, paths per receiver (all transmitters)
    heard : (n_rx, n_tx) bool, at least one path from that transmitter
    """
    per_rx = np.bincount(paths.rx_index, minlength=n_rx)
    heard = np.zeros((n_rx, n_tx), dtype=bool)
    heard[paths.rx_index, paths.tx_index] = True
    return per_rx, heard


def coverage_shares(hist: Mapping[int, int]) -> dict[str, float]:
    """Share of receivers with 0, 1, 2, 3 and 4+ paths (:data:`COVERAGE_BINS`).

    Parameters
    ----------
    hist : {number of paths: receivers with that many}

    Returns
    -------
    {label: share in [0, 1]}, all 0 without receivers
    """
    total = sum(int(c) for c in hist.values())
    out = dict.fromkeys(COVERAGE_BINS, 0.0)
    for k, c in hist.items():
        out[COVERAGE_BINS[min(int(k), 4)]] += int(c) / total if total else 0.0
    return out


def trace_stations(tracers: Sequence[ImageSourceTracer], rx: np.ndarray) -> PathTable:
    """Every path from every transmitter to every receiver.

    Parameters
    ----------
    tracers : B tracers, one per transmitter (index = ``tx_index`` of the result)
    rx : (N, 3) float [m], receiver positions, world frame

    Returns
    -------
    PathTable sorted by receiver, transmitter, kind and length (the same as each tracer's
    table with its ``tx_index``, stacked and sorted)
    """
    return trace_transmitters(tracers, rx)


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
