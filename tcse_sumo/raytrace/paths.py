"""The ray tracer's output: a flat, vectorised table of propagation paths."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from ..contract import TRACED_PATH_KINDS

__all__ = ["KIND_NAMES", "KIND_CODES", "PathTable"]

#: Path kinds, index = code stored in :attr:`PathTable.kind`: the run format's traced kinds
#: (``truth/paths.kind``; ``clutter`` is measurement-only).
KIND_NAMES: tuple[str, ...] = TRACED_PATH_KINDS
KIND_CODES: dict[str, int] = {name: i for i, name in enumerate(KIND_NAMES)}


@dataclass(frozen=True)
class PathTable:
    """Every valid path from one transmitter to a batch of receivers.

    Attributes
    ----------
    rx_index : (P,) int, index of the receiver (row of the ``rx`` array given to the tracer)
    kind : (P,) int, code into :data:`KIND_NAMES`
    surfaces : (P,) object (str), reflecting surface ids joined by ``+`` in bounce order;
        ``"ground"`` for the ground reflection, ``""`` for LoS
    length_m : (P,) float [m], unfolded path length (= |vt - rx|, ToA x c without clock bias)
    vt : (P, 3) float [m], virtual transmitter (the transmitter mirrored through every bounce)
    points : (P, 2, 3) float [m], interaction points in propagation order, NaN-padded
    arrival_azimuth_rad, arrival_polar_rad : (P,) float, world-frame direction from the
        receiver towards where the wave comes from
    departure_azimuth_rad, departure_polar_rad : (P,) float, world-frame direction in which
        the wave leaves the transmitter
    gain_db : (P,) float [dB], free-space loss plus reflection losses (negative)
    tx_index : (P,) int, index of the transmitter (base station) of each path; all 0 for the
        table of one tracer (see :func:`~tcse_sumo.raytrace.trace_stations`)
    """

    rx_index: np.ndarray
    kind: np.ndarray
    surfaces: np.ndarray
    length_m: np.ndarray
    vt: np.ndarray
    points: np.ndarray
    arrival_azimuth_rad: np.ndarray
    arrival_polar_rad: np.ndarray
    departure_azimuth_rad: np.ndarray
    departure_polar_rad: np.ndarray
    gain_db: np.ndarray
    tx_index: np.ndarray | None = None

    def __post_init__(self) -> None:
        if self.tx_index is None:
            object.__setattr__(self, "tx_index", np.zeros(len(self.rx_index), dtype=np.int64))

    def __len__(self) -> int:
        return int(self.rx_index.shape[0])

    @classmethod
    def empty(cls) -> "PathTable":
        """A table with no paths."""
        f = np.zeros(0)
        return cls(
            rx_index=np.zeros(0, dtype=np.int64),
            kind=np.zeros(0, dtype=np.int64),
            surfaces=np.zeros(0, dtype=object),
            length_m=f,
            vt=np.zeros((0, 3)),
            points=np.zeros((0, 2, 3)),
            arrival_azimuth_rad=f,
            arrival_polar_rad=f,
            departure_azimuth_rad=f,
            departure_polar_rad=f,
            gain_db=f,
        )

    @classmethod
    def concatenate(cls, tables: "list[PathTable]") -> "PathTable":
        """Stack tables (same receiver numbering), then sort by receiver, transmitter, kind and
        length."""
        tables = [t for t in tables if len(t)]
        if not tables:
            return cls.empty()
        merged = {
            name: np.concatenate([getattr(t, name) for t in tables])
            for name in cls.__dataclass_fields__
        }
        order = np.lexsort((merged["length_m"], merged["kind"], merged["tx_index"],
                            merged["rx_index"]))
        return cls(**{name: value[order] for name, value in merged.items()})

    def with_tx_index(self, tx: int) -> "PathTable":
        """The same paths, all from transmitter ``tx``."""
        return dataclasses.replace(self, tx_index=np.full(len(self), int(tx), dtype=np.int64))

    def select(self, mask: np.ndarray) -> "PathTable":
        """Rows where ``mask`` (bool (P,) or index array) holds."""
        return PathTable(**{name: getattr(self, name)[mask] for name in self.__dataclass_fields__})

    def to_records(self) -> list[dict]:
        """JSON-ready list of dicts (the ``tcse-sumo paths --json`` format)."""
        out = []
        for p in range(len(self)):
            pts = self.points[p]
            pts = pts[~np.isnan(pts[:, 0])]
            surf = self.surfaces[p]
            out.append(
                {
                    "kind": KIND_NAMES[int(self.kind[p])],
                    "surfaces": surf.split("+") if surf else [],
                    "toa_m": float(self.length_m[p]),
                    "azimuth_rad": float(self.arrival_azimuth_rad[p]),
                    "polar_rad": float(self.arrival_polar_rad[p]),
                    "departure_azimuth_rad": float(self.departure_azimuth_rad[p]),
                    "departure_polar_rad": float(self.departure_polar_rad[p]),
                    "vt": [float(v) for v in self.vt[p]],
                    "points": [[float(v) for v in q] for q in pts],
                    "gain_db": float(self.gain_db[p]),
                }
            )
        return out
