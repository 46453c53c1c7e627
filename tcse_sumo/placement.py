"""Base-station placement over a SUMO network and the coverage it reaches.

Candidate sites are the junction centres of the network and points every
``candidate_step_m`` along the kerb side of every edge (its rightmost lane's centre line shifted
right by half the lane width plus ``kerb_offset_m``: the sidewalk). A candidate inside a building
or closer than ``clearance_m`` (horizontally) to a facade is dropped. From the remaining sites:

- ``spacing_m`` alone: a Poisson-disk selection, the candidates in a random order (from
  ``seed``) each kept when it is at least ``spacing_m`` from every site kept before (a maximal
  set of sites pairwise at least ``spacing_m`` apart);
- ``count``: ``count`` sites spread over the network by k-means (k-means++ start from ``seed``)
  over the candidates (which sample the roads uniformly), each centre moved to the nearest free
  candidate at least ``spacing_m`` (0 when not given) from the sites taken before.

Requested sites (``fixed``) come first and are checked like the candidates (a site inside a
building is an error naming it). Every antenna is ``height_m`` above the ground.

:func:`coverage` samples the lane centre lines every ``sample_step_m`` at the vehicles'
antenna height, traces them from every station with :class:`~tcse_sumo.raytrace.StationTracers`
(the scenario's ``[radio]`` and buildings) and counts the sample points with 0, 1, 2, 3 and 4+
paths, and per station the share of points that receive at least one path from it.
"""

from __future__ import annotations

import logging
import math
import os
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from .errors import ConfigError, GeometryError
from .raytrace import COVERAGE_BINS, StationTracers, coverage_shares, receiver_counts
from .sumofiles import RoadNetwork

__all__ = [
    "PlacementConfig",
    "Coverage",
    "Placement",
    "candidate_sites",
    "facade_distance",
    "check_sites",
    "select_sites",
    "place_stations",
    "lane_samples",
    "coverage",
    "place_for_scenario",
    "station_tables",
    "stations_toml",
    "scenario_with_stations",
    "COVERAGE_BINS",
]

log = logging.getLogger(__name__)



@dataclass(frozen=True)
class PlacementConfig:
    """How base stations are placed (``tcse-sumo place-bs`` options).

    Attributes
    ----------
    spacing_m : minimum distance between two stations [m] (horizontal); None: 150 m without
        ``count``, no minimum with it
    count : number of stations (k-means placement); None: as many as ``spacing_m`` allows
    height_m : antenna height above the ground [m]
    clearance_m : minimum horizontal distance from every building footprint [m]
    kerb_offset_m : distance of edge candidates beyond the outer lane edge [m]
    candidate_step_m : spacing of the candidates along an edge [m]
    sample_step_m : spacing of the coverage sample points along the lanes [m]
    seed : seed of the random order / k-means start
    """

    spacing_m: float | None = None
    count: int | None = None
    height_m: float = 10.0
    clearance_m: float = 2.0
    kerb_offset_m: float = 1.5
    candidate_step_m: float = 10.0
    sample_step_m: float = 5.0
    seed: int = 1

    def __post_init__(self) -> None:
        for name in ("height_m", "candidate_step_m", "sample_step_m"):
            value = getattr(self, name)
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
                raise ConfigError(f"placement {name} must be a number > 0, got {value!r}")
        for name in ("clearance_m", "kerb_offset_m"):
            value = getattr(self, name)
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value >= 0):
                raise ConfigError(f"placement {name} must be a number >= 0, got {value!r}")
        if self.spacing_m is not None and not (
                math.isfinite(self.spacing_m) and self.spacing_m > 0):
            raise ConfigError(f"placement spacing_m must be > 0, got {self.spacing_m!r}")
        if self.count is not None and (isinstance(self.count, bool) or self.count < 1):
            raise ConfigError(f"placement count must be an integer >= 1, got {self.count!r}")
        if self.seed < 0:
            raise ConfigError(f"placement seed must be >= 0, got {self.seed}")

    @property
    def min_spacing_m(self) -> float:
        """The spacing in force [m]: ``spacing_m``, else 150 without ``count``, else 0."""
        if self.spacing_m is not None:
            return float(self.spacing_m)
        return 0.0 if self.count is not None else 150.0


@dataclass(frozen=True)
class Coverage:
    """Paths received at lane sample points.

    Attributes
    ----------
    samples : number of sample points N
    counts : (5,) int, sample points with 0, 1, 2, 3, 4+ paths (:data:`COVERAGE_BINS`)
    by_station : {station id: sample points with at least one path from it}
    """

    samples: int
    counts: tuple[int, ...]
    by_station: dict[str, int]

    @property
    def shares(self) -> dict[str, float]:
        """{bin label: share of sample points}."""
        return coverage_shares(dict(enumerate(self.counts)))

    def at_least(self, paths: int) -> float:
        """Share of sample points with at least ``paths`` (1-4) paths."""
        return sum(self.counts[paths:]) / max(self.samples, 1)

    def to_dict(self) -> dict[str, Any]:
        n = max(self.samples, 1)
        return {"samples": self.samples, "counts": dict(zip(COVERAGE_BINS, self.counts)),
                "shares": self.shares, "at_least_1": self.at_least(1),
                "at_least_3": self.at_least(3),
                "by_station": {k: v / n for k, v in self.by_station.items()}}

    def text(self) -> str:
        """Two lines: the share per path count and per station."""
        shares = ", ".join(f"{k}: {100 * v:.1f}%" for k, v in self.shares.items())
        n = max(self.samples, 1)
        per = ", ".join(f"{k} {100 * v / n:.1f}%" for k, v in self.by_station.items())
        return (f"paths per sample point ({self.samples} points): {shares}; >= 1: "
                f"{100 * self.at_least(1):.1f}%, >= 3: {100 * self.at_least(3):.1f}%\n"
                f"heard from: {per}")


@dataclass(frozen=True)
class Placement:
    """Placed stations and their coverage.

    Attributes
    ----------
    ids : B str, ``bs0``, ``bs1``, ...
    positions : (B, 3) float [m], antenna positions, world frame
    coverage : Coverage of the lane sample points (None when not computed)
    """

    ids: tuple[str, ...]
    positions: np.ndarray
    coverage: Coverage | None

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"base_stations": station_tables(self.ids, self.positions)}
        if self.coverage is not None:
            out["coverage"] = self.coverage.to_dict()
        return out


# -- geometry --------------------------------------------------------------------------------


def _walk(shape: np.ndarray, step_m: float) -> tuple[np.ndarray, np.ndarray]:
    """Points every ``step_m`` along a polyline (from step/2) and the unit direction there.

    Parameters
    ----------
    shape : (K, 2) float [m]
    step_m : float [m]

    Returns
    -------
    points (M, 2) float [m], directions (M, 2) float (unit)
    """
    seg = np.diff(shape, axis=0)
    length = np.hypot(seg[:, 0], seg[:, 1])
    keep = length > 1e-9
    if not keep.any():
        return np.zeros((0, 2)), np.zeros((0, 2))
    seg, length, start = seg[keep], length[keep], shape[:-1][keep]
    cum = np.concatenate([[0.0], np.cumsum(length)])
    s = (np.arange(0.5 * step_m, cum[-1], step_m) if cum[-1] > 0.5 * step_m
         else np.array([cum[-1] / 2]))
    k = np.clip(np.searchsorted(cum, s, side="right") - 1, 0, len(seg) - 1)
    unit = seg[k] / length[k, None]
    return start[k] + (s - cum[k])[:, None] * unit, unit


def _lane_index(lane_id: str) -> int:
    try:
        return int(lane_id.rsplit("_", 1)[1])
    except (IndexError, ValueError):
        return 0


def _raw_candidates(network: RoadNetwork, config: PlacementConfig) -> np.ndarray:
    """(C, 2) float [m]: junction centres and kerb-side points along every edge."""
    parts = [np.asarray(network.junction_positions, dtype=float).reshape(-1, 2)]
    for lane_id, shape, width in zip(network.lane_ids, network.lane_shapes, network.lane_widths_m):
        if _lane_index(lane_id) != 0 or len(shape) < 2:
            continue  # the rightmost lane is index 0: its right side is the kerb
        pts, unit = _walk(shape, config.candidate_step_m)
        right = np.stack([unit[:, 1], -unit[:, 0]], axis=1)
        parts.append(pts + (0.5 * width + config.kerb_offset_m) * right)
    return np.concatenate(parts)


def _footprint_segments(scene) -> np.ndarray:
    """(S, 2, 2) float [m]: every mesh edge of the scene projected to the ground plane."""
    if not len(scene.mesh.faces):
        return np.zeros((0, 2, 2))
    edges = scene.mesh.edges_unique
    return np.asarray(scene.mesh.vertices)[edges][:, :, :2]


def facade_distance(scene, points: np.ndarray, chunk: int = 512) -> np.ndarray:
    """Horizontal distance from points to the nearest building.

    The minimum over the distances to every projected mesh edge: for a point outside every
    footprint that is the distance to the nearest footprint (its boundary is made of projected
    edges and every projected edge lies in it).

    Parameters
    ----------
    scene : Scene
    points : (N, 2) or (N, 3) float [m] (z ignored)

    Returns
    -------
    (N,) float [m]; inf for an empty scene
    """
    pts = np.asarray(points, dtype=float).reshape(len(points), -1)[:, :2]
    seg = _footprint_segments(scene)
    out = np.full(len(pts), np.inf)
    if not len(seg):
        return out
    a, d = seg[:, 0], seg[:, 1] - seg[:, 0]
    dd = np.maximum(np.einsum("ij,ij->i", d, d), 1e-18)
    for lo in range(0, len(pts), chunk):
        p = pts[lo:lo + chunk, None, :] - a[None]
        t = np.clip(np.einsum("nsj,sj->ns", p, d) / dd, 0.0, 1.0)
        r = p - t[..., None] * d[None]
        out[lo:lo + chunk] = np.sqrt(np.einsum("nsj,nsj->ns", r, r).min(axis=1))
    return out


def _inside(scene, points_xy: np.ndarray, height_m: float) -> np.ndarray:
    """(N,) int, the building containing each site in plan (-1: none), tested just above the
    ground and at the antenna height."""
    out = np.full(len(points_xy), -1, dtype=np.int64)
    for z in (0.5, height_m):
        pts = np.column_stack([points_xy, np.full(len(points_xy), z)])
        hit = scene.building_at(pts)
        out = np.where(out >= 0, out, hit)
    return out


def candidate_sites(network: RoadNetwork, scene, config: PlacementConfig) -> np.ndarray:
    """(C, 2) float [m]: candidate sites outside buildings, at least ``clearance_m`` from them."""
    raw = _raw_candidates(network, config)
    free = (_inside(scene, raw, config.height_m) < 0) & (
        facade_distance(scene, raw) >= config.clearance_m)
    log.info("placement: %d of %d candidate sites are free of buildings", int(free.sum()), len(raw))
    return raw[free]


def check_sites(scene, positions: np.ndarray, clearance_m: float,
                ids: Sequence[str] | None = None) -> None:
    """Raise GeometryError naming the first site inside a building or too close to one.

    Parameters
    ----------
    scene : Scene
    positions : (B, 3) float [m]
    clearance_m : float [m]
    ids : B str (default ``bs0``, ``bs1``, ...)
    """
    positions = np.asarray(positions, dtype=float).reshape(-1, 3)
    ids = list(ids) if ids is not None else [f"bs{i}" for i in range(len(positions))]
    inside = np.full(len(positions), -1, dtype=np.int64)
    for k, p in enumerate(positions):
        inside[k] = _inside(scene, p[None, :2], float(p[2]))[0]
    dist = facade_distance(scene, positions)
    for k, p in enumerate(positions):
        where = f"base station {ids[k]!r} at {[round(float(v), 2) for v in p]}"
        if inside[k] >= 0:
            b = scene.buildings[inside[k]]
            raise GeometryError(f"{where} is inside building {b.id!r} ({b.source})")
        if dist[k] < clearance_m:
            raise GeometryError(f"{where} is {dist[k]:.2f} m from a building, closer than the "
                                f"clearance of {clearance_m:g} m")


def _poisson_disk(sites: np.ndarray, spacing: float, taken: np.ndarray,
                  rng: np.random.Generator) -> list[int]:
    """Indices of sites kept in a random order, each >= spacing from all kept (and ``taken``)."""
    chosen: list[int] = []
    kept = [tuple(p) for p in taken]
    for i in rng.permutation(len(sites)):
        if all(math.dist(sites[i], q) >= spacing for q in kept):
            chosen.append(int(i))
            kept.append(tuple(sites[i]))
    return chosen


def _kmeans(points: np.ndarray, k: int, rng: np.random.Generator,
            iterations: int = 30) -> np.ndarray:
    """(k, 2) k-means centres of points (N, 2) [m], k-means++ start."""
    centres = [points[rng.integers(len(points))]]
    for _ in range(1, k):
        d2 = np.min([np.sum((points - c) ** 2, axis=1) for c in centres], axis=0)
        total = d2.sum()
        centres.append(points[rng.choice(len(points), p=d2 / total)] if total > 0
                       else points[rng.integers(len(points))])
    c = np.array(centres)
    for _ in range(iterations):
        label = np.argmin(((points[:, None, :] - c[None]) ** 2).sum(axis=2), axis=1)
        new = np.array([points[label == j].mean(axis=0) if np.any(label == j) else c[j]
                        for j in range(k)])
        if np.allclose(new, c):
            break
        c = new
    return c


def select_sites(sites: np.ndarray, config: PlacementConfig,
                 fixed: np.ndarray | None = None) -> np.ndarray:
    """(B, 2) float [m]: the chosen sites (``fixed`` first), deterministic from ``config.seed``.

    Raises
    ------
    GeometryError
        no candidate site, or fewer than ``count`` sites at the requested spacing
    """
    fixed = np.zeros((0, 2)) if fixed is None else np.asarray(fixed, dtype=float).reshape(-1, 2)
    rng = np.random.default_rng(config.seed)
    spacing = config.min_spacing_m
    if not len(sites):
        if len(fixed) and config.count is None:
            return fixed
        raise GeometryError("no candidate site for a base station: every junction and kerb "
                            "point is inside or too close to a building")
    if config.count is None:
        return np.concatenate([fixed, sites[_poisson_disk(sites, spacing, fixed, rng)]])
    need = config.count - len(fixed)
    chosen = [tuple(p) for p in fixed]
    if need > 0:
        for centre in _kmeans(sites, min(need, len(sites)), rng):
            order = np.argsort(np.sum((sites - centre) ** 2, axis=1))
            for i in order:
                if all(math.dist(sites[i], q) >= max(spacing, 1e-6) for q in chosen):
                    chosen.append(tuple(sites[i]))
                    break
    if len(chosen) < config.count:
        raise GeometryError(f"only {len(chosen)} base stations fit at a spacing of {spacing:g} m "
                            f"(asked for {config.count})")
    return np.asarray(chosen, dtype=float).reshape(-1, 2)


def place_stations(network: RoadNetwork, scene, config: PlacementConfig,
                   fixed: np.ndarray | None = None) -> np.ndarray:
    """(B, 3) float [m]: base-station antennas at ``height_m`` (see the module docstring).

    Parameters
    ----------
    network : RoadNetwork
    scene : Scene
    config : PlacementConfig
    fixed : (F, 2) or (F, 3) float [m], requested sites kept first (z replaced by the given
        z when 3 columns, else ``height_m``)
    """
    fixed_xyz = None
    if fixed is not None and len(fixed):
        f = np.asarray(fixed, dtype=float)
        fixed_xyz = (f if f.shape[1] == 3 else
                     np.column_stack([f, np.full(len(f), config.height_m)]))
        check_sites(scene, fixed_xyz, config.clearance_m)
    sites = candidate_sites(network, scene, config)
    xy = select_sites(sites, config, None if fixed_xyz is None else fixed_xyz[:, :2])
    z = np.full(len(xy), float(config.height_m))
    if fixed_xyz is not None:
        z[:len(fixed_xyz)] = fixed_xyz[:, 2]
    return np.column_stack([xy, z])


def lane_samples(network: RoadNetwork, step_m: float, z_m: float) -> np.ndarray:
    """(N, 3) float [m]: points every ``step_m`` along every lane centre line at height ``z_m``."""
    parts = [_walk(shape, step_m)[0] for shape in network.lane_shapes if len(shape) >= 2]
    xy = np.concatenate(parts) if parts else np.zeros((0, 2))
    return np.column_stack([xy, np.full(len(xy), float(z_m))])


def coverage(scene, positions: np.ndarray, radio, rx: np.ndarray,
             ids: Sequence[str] | None = None) -> Coverage:
    """Trace ``rx`` from every station and count the paths per point.

    Parameters
    ----------
    scene : Scene
    positions : (B, 3) float [m], the stations
    radio : RadioConfig
    rx : (N, 3) float [m], receiver sample points
    ids : B str (default ``bs0``, ``bs1``, ...)
    """

    tracers = StationTracers(scene, positions, radio, ids)
    paths = tracers.trace(rx)
    per_point, heard = receiver_counts(paths, len(rx), len(tracers))
    counts = [int(np.sum(per_point == k)) for k in range(4)] + [int(np.sum(per_point >= 4))]
    return Coverage(samples=len(rx), counts=tuple(counts),
                    by_station={i: int(c) for i, c in zip(tracers.ids, heard.sum(axis=0))})


def scenario_network(config) -> RoadNetwork:
    """The road network a ScenarioConfig drives on (its ``net`` or the ``.sumocfg``'s)."""
    from .sumofiles import load_network, sumocfg_net_file

    net = config.sumo.net if config.sumo.net is not None else sumocfg_net_file(config.sumo.config)
    return load_network(net)


def place_for_scenario(config, placement: PlacementConfig,
                       fixed: np.ndarray | None = None, with_coverage: bool = True) -> Placement:
    """Place stations over a scenario's network and buildings and measure their coverage.

    Parameters
    ----------
    config : ScenarioConfig (its network, buildings, ``[radio]`` and antenna height are used;
        its own base stations are ignored)
    placement : PlacementConfig
    fixed : requested sites, see :func:`place_stations`
    with_coverage : trace the lane samples (the slow part)
    """
    from .pipeline import build_scene

    network = scenario_network(config)
    scene = build_scene(config)
    positions = place_stations(network, scene, placement, fixed)
    ids = tuple(f"bs{i}" for i in range(len(positions)))
    cov = None
    if with_coverage:
        rx = lane_samples(network, placement.sample_step_m, config.vehicles.antenna_height_m)
        cov = coverage(scene, positions, config.radio, rx, ids)
    return Placement(ids=ids, positions=positions, coverage=cov)


# -- TOML ------------------------------------------------------------------------------------


def station_tables(ids: Sequence[str], positions: np.ndarray) -> list[dict[str, Any]]:
    """``[[base_stations]]`` entries ``{"id", "position"}`` (positions [m] rounded to cm)."""
    return [{"id": i, "position": [round(float(v), 2) for v in p]}
            for i, p in zip(ids, np.asarray(positions, dtype=float).reshape(-1, 3))]


def stations_toml(ids: Sequence[str], positions: np.ndarray) -> str:
    """The ``[[base_stations]]`` tables of the stations (positions rounded to cm)."""
    blocks = []
    for ident, p in zip(ids, np.asarray(positions, dtype=float).reshape(-1, 3)):
        xyz = ", ".join(f"{v:.2f}" for v in p)
        blocks.append(f'[[base_stations]]\nid = "{ident}"\nposition = [{xyz}]\n')
    return "\n".join(blocks)


_PATH_KEYS = {"sumo": ("config", "net", "routes", "additional"), "buildings": ("sources",)}


def _rebase(value: str, src: Path, dst: Path) -> str:
    path = Path(value).expanduser()
    if path.is_absolute():
        return value
    return Path(os.path.relpath((src / path).resolve(), dst.resolve())).as_posix()


def scenario_with_stations(scenario_path: str | Path, out_path: str | Path,
                           ids: Sequence[str], positions: np.ndarray) -> Path:
    """Write a copy of a scenario TOML with its base stations replaced by the given ones.

    Relative paths are rewritten to stay valid from the folder of ``out_path``. Returns the
    written path.
    """
    import tomli_w

    from .configtools import load_toml

    src, out = Path(scenario_path), Path(out_path)
    data = load_toml(src)
    data.pop("base_station", None)
    data.pop("base_stations", None)
    for table, keys in _PATH_KEYS.items():
        section = data.get(table)
        if not isinstance(section, dict):
            continue
        for key in keys:
            value = section.get(key)
            if isinstance(value, str):
                section[key] = _rebase(value, src.parent, out.parent)
            elif isinstance(value, list):
                section[key] = [_rebase(v, src.parent, out.parent) if isinstance(v, str) else v
                                for v in value]
    data["base_stations"] = station_tables(ids, positions)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(tomli_w.dumps(data), encoding="utf-8")
    return out

