"""Seeded synthetic irregular cities for the tracer's tests and scaling benchmark.

A city is a square grid of blocks separated by streets; each block holds one building: a box
or a random convex polygon footprint (rotated, shrunk into its lot) extruded to a height drawn
in ``height_range_m``. Receivers are drawn uniformly on the streets at antenna height.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely
from shapely.geometry import MultiPoint, Polygon

from ..scene import Building, extrude_footprint

__all__ = ["SyntheticCity", "synthetic_city"]


@dataclass(frozen=True)
class SyntheticCity:
    """A generated city.

    Attributes
    ----------
    buildings : tuple of Building, world frame [m]
    pitch_m : float [m], block pitch (lot + street)
    street_m : float [m], street width
    n_side : int, blocks per side (the city spans [0, n_side * pitch_m] in x and y)
    origin : (3,) float [m], offset added to every coordinate
    """

    buildings: tuple[Building, ...]
    pitch_m: float
    street_m: float
    n_side: int
    origin: np.ndarray

    def street_points(self, n: int, rng: np.random.Generator, height_m: float = 1.5) -> np.ndarray:
        """(n, 3) float [m]: uniform points on the streets (along a random grid line) at
        ``height_m`` above the ground, world frame."""
        extent = self.n_side * self.pitch_m
        line = rng.integers(0, self.n_side + 1, n) * self.pitch_m  # street centre lines
        across = line + rng.uniform(-0.35, 0.35, n) * self.street_m
        along = rng.uniform(0.0, extent, n)
        horizontal = rng.random(n) < 0.5
        x = np.where(horizontal, along, across)
        y = np.where(horizontal, across, along)
        return np.c_[x, y, np.full(n, height_m)] + self.origin


def synthetic_city(
    n_buildings: int,
    seed: int = 0,
    pitch_m: float = 40.0,
    street_m: float = 14.0,
    height_range_m: tuple[float, float] = (6.0, 40.0),
    origin=(0.0, 0.0, 0.0),
) -> SyntheticCity:
    """A seeded irregular city of about ``n_buildings`` buildings (rounded up to a square grid).

    Parameters
    ----------
    n_buildings : int, > 0
    seed : int, numpy Generator seed
    pitch_m, street_m : float [m], block pitch and street width (lots are pitch - street wide)
    height_range_m : (2,) float [m], uniform building heights
    origin : (3,) float [m], translation of the whole city (e.g. UTM coordinates)

    Returns
    -------
    SyntheticCity (exactly ``n_buildings`` buildings, the grid filled row by row)
    """
    rng = np.random.default_rng(seed)
    n_side = int(np.ceil(np.sqrt(n_buildings)))
    lot = pitch_m - street_m
    origin = np.asarray(origin, dtype=float)
    buildings = []
    for k in range(n_buildings):
        i, j = divmod(k, n_side)
        cx = (i + 0.5) * pitch_m
        cy = (j + 0.5) * pitch_m
        if rng.random() < 0.5:  # box of random size and rotation
            w, h = rng.uniform(0.4, 0.95, 2) * lot
            poly = Polygon([(-w / 2, -h / 2), (w / 2, -h / 2), (w / 2, h / 2), (-w / 2, h / 2)])
            poly = shapely.affinity.rotate(poly, rng.uniform(-20, 20), origin=(0, 0))
        else:  # convex hull of random points: an irregular footprint
            pts = rng.uniform(-0.5, 0.5, (int(rng.integers(5, 12)), 2)) * lot
            poly = MultiPoint([tuple(p) for p in pts]).convex_hull
            if not isinstance(poly, Polygon) or poly.area < 20.0:
                poly = Polygon([(-8, -8), (8, -8), (8, 8), (-8, 8)])
        # keep it inside its lot (streets stay free)
        x0, y0, x1, y1 = poly.bounds
        scale = min(1.0, 0.95 * lot / max(x1 - x0, y1 - y0))
        poly = shapely.affinity.scale(poly, scale, scale, origin=(0, 0))
        poly = shapely.affinity.translate(poly, cx + origin[0], cy + origin[1])
        mesh = extrude_footprint([poly], float(rng.uniform(*height_range_m)))
        mesh.apply_translation([0.0, 0.0, origin[2]])
        buildings.append(Building(id=f"b{k}", mesh=mesh, source="synthetic"))
    return SyntheticCity(tuple(buildings), pitch_m, street_m, n_side, origin)
