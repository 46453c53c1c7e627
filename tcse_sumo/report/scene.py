"""What the map figure draws: the scene of a run and one estimator's map over it.

:func:`load_scene` gathers the truth of a run directory in 2-D (roads from the SUMO network
named in ``scenario.toml``, building footprints and facades from ``truth/surfaces.json``, the
base station, the true virtual transmitters and the facades that reflected detected paths);
:func:`load_overlay` gathers an estimator output (CVTs, reflectors, a few trajectories and the
radio paths of woken-up newcomers). :func:`radio_paths` reconstructs the specular paths from a
position over estimated reflectors (paper Fig. 5).
"""

from __future__ import annotations

import logging
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import shapely
from shapely.geometry import MultiPoint, Polygon

from ..configtools import load_toml
from ..errors import ConfigError, TcseError
from ..evaluation import ERRORS, path_coverage, plane_of_polygon
from ..geometry import reflect_points, segment_plane_intersection
from ..rundir import (
    BASE_STATION_COLUMN,
    ESTIMATES,
    ESTIMATES_STEM,
    MAP_FILE,
    SCENARIO_FILE,
    SURFACES_FILE,
    TRUTH_PATHS,
    TRUTH_PATHS_STEM,
    TRUTH_VEHICLES,
    TRUTH_VEHICLES_STEM,
    read_map_json,
    read_run_info,
    read_surfaces_json,
    read_table,
    table_columns,
)
from ..sumofiles import load_network, sumocfg_net_file
from .load import RunRecord

__all__ = ["MapScene", "Trajectory", "WakeupExample", "MapOverlay", "load_scene",
           "load_overlay", "radio_paths", "inside_edge", "network_path"]

log = logging.getLogger(__name__)

_VERTICAL_NZ = 0.2  # |n_z| below this: a facade; above 0.9: a roof or floor


@dataclass(frozen=True)
class MapScene:
    """The truth of a run in 2-D (world frame, metres).

    Attributes
    ----------
    base_stations : (B, 3) float [m], every base station
    station_ids : B str, their ids (the ``base_station`` column of ``truth/paths``)
    antenna_height_m : float [m]
    lanes : list of (K, 2) float [m], lane centre lines (empty without a network)
    road : shapely geometry or None, the paved area
    buildings : list of (K, 2) float [m], building footprints
    facades : dict surface id -> (2, 2) float [m], the vertical surfaces seen from above
    reflecting : frozenset of str, facades that reflected at least one detected path (from
        ``truth/paths``) or were matched by an estimated reflector
    true_vts : (T, 3) float [m], distinct virtual transmitters of detected non-LoS paths
    planes : dict surface id -> ((3,) normal, offset), the true planes n.x + d = 0
    paths : dict of column arrays or None, detected LoS and first-order reflections of
        ``truth/paths`` (step, vehicle, kind, surface, vt_x, vt_y, vt_z, and base_station when
        the run has several)
    vehicles : dict of column arrays, ``truth/vehicles`` (step, vehicle, x, y, z, heading_rad)
    covered : (R,) bool per row of ``vehicles``, the vehicle-step received a detected path
        (all False without ``truth/paths``)
    notes : list of str, what could not be drawn and why
    """

    base_stations: np.ndarray
    station_ids: tuple[str, ...]
    antenna_height_m: float
    lanes: list[np.ndarray]
    road: Any
    buildings: list[np.ndarray]
    facades: dict[str, np.ndarray]
    reflecting: frozenset[str]
    true_vts: np.ndarray
    planes: dict[str, tuple[np.ndarray, float]]
    paths: dict[str, np.ndarray] | None = field(repr=False)
    vehicles: dict[str, np.ndarray] = field(repr=False, default_factory=dict)
    covered: np.ndarray = field(repr=False, default_factory=lambda: np.zeros(0, dtype=bool))
    notes: list[str] = field(default_factory=list)

    @property
    def base_station(self) -> np.ndarray:
        """(3,) float [m], the first base station (the one of single-station estimators)."""
        return self.base_stations[0]

    @property
    def coverage_xy(self) -> np.ndarray:
        """(K, 2) float [m], the vehicle positions that received a detected path."""
        if not self.covered.any():
            return np.zeros((0, 2))
        return np.c_[self.vehicles["x"][self.covered], self.vehicles["y"][self.covered]]

    @property
    def serving_stations(self) -> np.ndarray:
        """(S, 3) float [m], the base stations with at least one detected path (all of them
        without ``truth/paths``)."""
        if self.paths is None:
            return self.base_stations
        if "base_station" in self.paths:
            used = set(np.unique(self.paths["base_station"].astype(str)).tolist())
        else:  # a single station: it served when any path was detected
            used = set(self.station_ids[:1]) if len(self.paths["step"]) else set()
        return self.base_stations[np.array([i in used for i in self.station_ids], dtype=bool)]

    def station_of(self, ident: str) -> np.ndarray:
        """(3,) float [m], the base station of id ``ident`` (the first when unknown)."""
        try:
            return self.base_stations[self.station_ids.index(str(ident))]
        except ValueError:
            return self.base_stations[0]


@dataclass(frozen=True)
class Trajectory:
    """A vehicle's true and estimated 2-D track: (K, 2) and (K', 2) float [m]."""

    vehicle: str
    true_xy: np.ndarray
    est_xy: np.ndarray


@dataclass(frozen=True)
class WakeupExample:
    """A newcomer woken up without GNSS, at its wake-up step.

    Attributes
    ----------
    vehicle : str; step : int
    true_pos, est_pos : (3,) float [m], true antenna position and wake-up estimate
    true_paths : list of (P, 3) float [m], the detected LoS / first-order paths (truth)
    est_paths : list of (P, 3) float [m], the paths reconstructed from the estimate and the
        estimated reflectors (:func:`radio_paths`)
    """

    vehicle: str
    step: int
    true_pos: np.ndarray
    est_pos: np.ndarray
    true_paths: list[np.ndarray]
    est_paths: list[np.ndarray]


@dataclass(frozen=True)
class MapOverlay:
    """One estimator output over a scene.

    Attributes
    ----------
    method, run_id : str
    cvts : (C, 3) float [m], cooperative virtual transmitters of ``map.json``
    reflectors : list of dict ``normal`` (3,), ``offset`` float, ``edge`` (K, 3) [m]
    trajectories : list of Trajectory
    wakeups : list of WakeupExample
    """

    method: str
    run_id: str
    cvts: np.ndarray
    reflectors: list[dict[str, Any]]
    trajectories: list[Trajectory]
    wakeups: list[WakeupExample]

    @property
    def has_map(self) -> bool:
        return bool(len(self.cvts) or self.reflectors)


# ---------------------------------------------------------------------------------------------
# geometry (pure)
# ---------------------------------------------------------------------------------------------


def _plane_basis(normal: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Two unit vectors spanning a plane: u horizontal (when the plane is not), v = n x u."""
    helper = np.array([0.0, 0.0, 1.0]) if abs(normal[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    u = np.cross(helper, normal)
    u /= np.linalg.norm(u)
    return u, np.cross(normal, u)


def inside_edge(points: np.ndarray, normal: np.ndarray, edge: np.ndarray) -> np.ndarray:
    """Whether points of a plane lie inside its edge polygon (ordered around its centroid).

    Parameters
    ----------
    points : (Q, 3) float [m], points on the plane
    normal : (3,) unit normal of the plane
    edge : (K, 3) float [m], edge points; fewer than 3 means "no edge": everything is inside

    Returns
    -------
    (Q,) bool
    """
    points = np.asarray(points, dtype=float).reshape(-1, 3)
    edge = np.asarray(edge, dtype=float).reshape(-1, 3)
    if len(edge) < 3:
        return np.ones(len(points), dtype=bool)
    u, v = _plane_basis(np.asarray(normal, dtype=float))
    e2 = np.c_[edge @ u, edge @ v]
    c = e2.mean(axis=0)
    e2 = e2[np.argsort(np.arctan2(e2[:, 1] - c[1], e2[:, 0] - c[0]))]
    poly = Polygon(e2)
    if not poly.is_valid:
        poly = poly.buffer(0)
    if poly.is_empty:
        return np.zeros(len(points), dtype=bool)
    return shapely.contains_xy(poly.buffer(1e-6), points @ u, points @ v)


def radio_paths(position: np.ndarray, base_station: np.ndarray,
                reflectors: Sequence[Mapping[str, Any]]) -> list[np.ndarray]:
    """The LoS and the specular first-order paths from ``position`` to the base station.

    For each reflector (plane n.x + d = 0) the image point R of the base station (eq. 4); the
    reflection point is where the segment position -> R crosses the plane. A path is kept when
    the crossing lies within the segment and inside the reflector's edge polygon. Reflectors
    without an edge polygon (not yet estimated) are used only when no reflector has one: an
    unbounded plane would otherwise give paths off every facade.

    Parameters
    ----------
    position, base_station : (3,) float [m]
    reflectors : each with ``normal`` (3,), ``offset`` [m] and ``edge`` (K, 3) [m]

    Returns
    -------
    list of (P, 3) float [m] polylines from the vehicle to the base station, LoS first
    """
    position = np.asarray(position, dtype=float)
    bs = np.asarray(base_station, dtype=float)
    out = [np.stack([position, bs])]
    edged = [len(np.asarray(r.get("edge", ())).reshape(-1, 3)) >= 3 for r in reflectors]
    for refl, has_edge in zip(reflectors, edged):
        if any(edged) and not has_edge:
            continue
        n = np.asarray(refl["normal"], dtype=float)
        d = float(refl["offset"])
        image = reflect_points(bs, n, d)
        point, t = segment_plane_intersection(position, image, n, np.float64(d))
        if not (np.isfinite(t) and 0.0 < t < 1.0):
            continue
        if not inside_edge(point[None], n, refl.get("edge", np.zeros((0, 3))))[0]:
            continue
        out.append(np.stack([position, point, bs]))
    return out


def _facade_segment(poly: np.ndarray, normal: np.ndarray) -> np.ndarray:
    """The top view of a vertical polygon: the segment between its extreme points (2, 2)."""
    u, _ = _plane_basis(normal)
    s = poly @ u
    return poly[[int(np.argmin(s)), int(np.argmax(s))], :2]


# ---------------------------------------------------------------------------------------------
# loading
# ---------------------------------------------------------------------------------------------


def network_path(run_dir: str | Path) -> Path | None:
    """The SUMO ``.net.xml`` of a run: ``[sumo] net``, or the ``net-file`` of ``[sumo] config``.

    Relative paths are taken relative to the run directory (the simulator writes absolute
    ones). Returns None when neither is given or the file does not exist.
    """
    run_dir = Path(run_dir)
    sumo = load_toml(run_dir / SCENARIO_FILE).get("sumo") or {}
    given = [key for key in ("net", "config") if sumo.get(key)]
    if not given:
        return None
    try:
        if len(given) > 1:
            raise ConfigError("[sumo]: net and config are mutually exclusive")
        path = (run_dir / str(sumo[given[0]])).resolve()
        net = path if given == ["net"] else sumocfg_net_file(path)
    except TcseError as exc:
        log.warning("%s: cannot find the SUMO network: %s", run_dir, exc)
        return None
    return net if net.is_file() else None


def _load_roads(run_dir: Path, notes: list[str]) -> tuple[list[np.ndarray], Any]:
    net = network_path(run_dir)
    if net is None:
        notes.append("roads not drawn: scenario.toml names no readable SUMO network")
        return [], None
    try:
        network = load_network(net)
    except (TcseError, ImportError) as exc:
        notes.append(f"roads not drawn: {exc}")
        return [], None
    return network.lane_shapes, network.road_area()


def _load_buildings(surfaces: list[dict]) -> tuple[list[np.ndarray], dict, dict]:
    """Footprints (roofs, else the hull of a building's surfaces), facades and planes."""
    by_building: dict[str, list[tuple[str, np.ndarray, np.ndarray]]] = {}
    planes, facades = {}, {}
    for s in surfaces:
        poly = np.asarray(s["polygon"], dtype=float)
        try:
            n, d = plane_of_polygon(poly)
        except (FloatingPointError, ValueError):
            continue
        if not np.all(np.isfinite(n)):
            continue
        planes[s["id"]] = (n, d)
        by_building.setdefault(s["id"].split("/")[0], []).append((s["id"], poly, n))
        if abs(n[2]) < _VERTICAL_NZ:
            facades[s["id"]] = _facade_segment(poly, n)
    footprints = []
    for parts in by_building.values():
        roofs = [p for _, p, n in parts if abs(n[2]) > 0.9]
        if roofs:
            footprints.extend(r[:, :2] for r in roofs)
        else:
            hull = MultiPoint(np.concatenate([p[:, :2] for _, p, _ in parts])).convex_hull
            if isinstance(hull, Polygon):
                footprints.append(np.asarray(hull.exterior.coords))
    return footprints, facades, planes


def load_scene(run_dir: str | Path, matched_surfaces: Sequence[str] = ()) -> MapScene:
    """The truth of a run directory for the map figure.

    Parameters
    ----------
    run_dir : a run directory (``truth/paths`` and the SUMO network are optional)
    matched_surfaces : surface ids matched by estimated reflectors (``metrics.json``), marked
        as reflecting also when ``truth/paths`` is absent

    Returns
    -------
    MapScene
    """
    run_dir = Path(run_dir)
    info = read_run_info(run_dir)
    notes: list[str] = []
    lanes, road = _load_roads(run_dir, notes)
    if (run_dir / SURFACES_FILE).is_file():
        footprints, facades, planes = _load_buildings(read_surfaces_json(run_dir))
    else:
        notes.append("buildings not drawn: no truth/surfaces.json")
        footprints, facades, planes = [], {}, {}
    reflecting = set(matched_surfaces)
    paths, vts = None, np.zeros((0, 3))
    vehicles = read_table(run_dir / TRUTH_VEHICLES_STEM, {k: TRUTH_VEHICLES[k] for k in (
        "step", "vehicle", "x", "y", "z", "heading_rad")})
    covered = np.zeros(len(vehicles["step"]), dtype=bool)
    try:
        columns = table_columns(run_dir / TRUTH_PATHS_STEM)
    except TcseError:
        columns = []
    if columns:
        cols = ("step", "vehicle", "kind", "surface", "vt_x", "vt_y", "vt_z", "detected")
        extra = [BASE_STATION_COLUMN] if BASE_STATION_COLUMN in columns else []
        table = read_table(run_dir / TRUTH_PATHS_STEM, {k: TRUTH_PATHS[k] for k in cols}, extra)
        covered = path_coverage(vehicles, table, info.station_ids)[0]
        kind = table["kind"].astype(str)
        det = table["detected"] == 1
        nonlos = det & (kind != "los") & (kind != "clutter")
        vts = np.unique(np.round(np.c_[table["vt_x"], table["vt_y"], table["vt_z"]][nonlos], 6),
                        axis=0)
        vts = vts[np.all(np.isfinite(vts), axis=1)]
        refl = det & (kind == "reflection")
        reflecting |= set(np.unique(table["surface"][refl].astype(str)).tolist())
        keep = det & ((kind == "los") | (kind == "reflection"))
        paths = {k: v[keep] for k, v in table.items() if k != "detected"}
    else:
        notes.append("true virtual transmitters and radio paths not drawn: no truth/paths "
                     "table (the batch may have dropped it)")
    return MapScene(
        base_stations=info.station_positions, station_ids=info.station_ids,
        antenna_height_m=info.antenna_height_m,
        lanes=list(lanes), road=road, buildings=footprints, facades=facades,
        reflecting=frozenset(r for r in reflecting if r in facades), true_vts=vts,
        planes=planes, paths=paths, vehicles=vehicles, covered=covered, notes=notes,
    )


def _true_paths(scene: MapScene, vehicle: str, step: int, pos: np.ndarray) -> list[np.ndarray]:
    """Detected LoS and first-order paths of ``vehicle`` at ``step`` from ``truth/paths``."""
    if scene.paths is None:
        return []
    p = scene.paths
    rows = np.flatnonzero((p["step"] == step) & (p["vehicle"] == vehicle))
    out = []
    for i in rows:
        bs = scene.station_of(p["base_station"][i]) if "base_station" in p else scene.base_station
        if p["kind"][i] == "los":
            out.append(np.stack([pos, bs]))
            continue
        plane = scene.planes.get(str(p["surface"][i]))
        vt = np.array([p["vt_x"][i], p["vt_y"][i], p["vt_z"][i]])
        if plane is None or not np.all(np.isfinite(vt)):
            continue
        point, t = segment_plane_intersection(pos, vt, plane[0], np.float64(plane[1]))
        if np.isfinite(t):
            out.append(np.stack([pos, point, bs]))
    return out


def _pick_wakeups(heading: np.ndarray, n: int) -> list[int]:
    """Up to ``n`` of the woken vehicles (by their heading [rad] at wake-up, in wake-up order),
    preferring opposite driving directions; returns their indices."""
    picked: list[int] = []
    for i in range(len(heading)):
        if len(picked) < n and all(np.cos(heading[i] - heading[j]) < 0 for j in picked):
            picked.append(i)
    picked += [i for i in range(len(heading)) if i not in picked][:max(0, n - len(picked))]
    return picked


def _find_rows(table: Mapping[str, np.ndarray], steps: np.ndarray,
               vehicles: np.ndarray) -> np.ndarray:
    """Row of ``table`` (columns ``step``, ``vehicle``) for each (step, vehicle) asked.

    Returns
    -------
    (K,) int, -1 where the table has no such row
    """
    steps = np.asarray(steps, dtype=np.int64)
    vehicles = np.asarray(vehicles).astype(str)
    if steps.size == 0 or len(table["step"]) == 0:
        return np.full(steps.size, -1, dtype=np.int64)
    names, codes = np.unique(np.concatenate([table["vehicle"].astype(str), vehicles]),
                             return_inverse=True)
    n_rows = len(table["step"])
    key = table["step"].astype(np.int64) * len(names) + codes[:n_rows]
    want = steps * len(names) + codes[n_rows:]
    order = np.argsort(key, kind="stable")
    pos = np.minimum(np.searchsorted(key[order], want), n_rows - 1)
    return np.where(key[order][pos] == want, order[pos], -1)


def _spread(candidates: Sequence[str], n: int) -> list[str]:
    """``n`` items spread evenly over ``candidates`` (first and last excluded when possible)."""
    if n <= 0 or not candidates:
        return []
    if len(candidates) <= n:
        return list(candidates)
    picks = np.linspace(0, len(candidates) - 1, n + 2)[1:-1].round().astype(int)
    return [candidates[k] for k in np.unique(picks)]


def _track(table: Mapping[str, np.ndarray], vehicle: str) -> np.ndarray:
    """(K, 2) x, y of one vehicle in step order, rows with NaN dropped."""
    sel = (table["vehicle"].astype(str) == vehicle) & np.isfinite(table["x"]) \
        & np.isfinite(table["y"])
    order = np.argsort(table["step"][sel], kind="stable")
    return np.c_[table["x"][sel], table["y"][sel]][order]


def _well_covered(vehicles: np.ndarray, covered: np.ndarray) -> set[str]:
    """The vehicles with at least the median number of covered steps among those with any
    (in a city most vehicles cross coverage only briefly)."""
    names, counts = np.unique(vehicles[covered].astype(str), return_counts=True)
    if names.size == 0:
        return set()
    return set(names[counts >= np.median(counts)].tolist())


def load_overlay(scene: MapScene, record: RunRecord, n_trajectories: int = 4,
                 n_wakeups: int = 2) -> MapOverlay:
    """An estimator output over its scene: map, a few trajectories, wake-up examples.

    Vehicles are taken among those counted in the metrics (``vehicle_index >=
    skip_vehicles``): woken-up newcomers first (in opposite driving directions when possible),
    then vehicles spread over the run among those that received paths for at least the median
    number of steps (:func:`_well_covered`; any vehicle when the run has no ``truth/paths``).
    Reads ``errors`` (which vehicles, when woken) and ``estimates`` once each.
    """
    est_dir = record.est_dir
    cvts, reflectors = np.zeros((0, 3)), []
    if (est_dir / MAP_FILE).is_file():
        doc = read_map_json(est_dir)
        cvts = np.array([c["position"] for c in doc["cvts"]], dtype=float).reshape(-1, 3)
        reflectors = doc["surfaces"]
    errors = read_table(est_dir / "errors", {k: ERRORS[k] for k in
                                              ("step", "vehicle", "vehicle_index", "source")})
    truth = scene.vehicles
    est = read_table(est_dir / ESTIMATES_STEM, {k: ESTIMATES[k] for k in
                                                ("step", "vehicle", "x", "y")})
    counted = errors["vehicle_index"] >= record.skip_vehicles
    # the first wake-up row of each woken vehicle, in time order
    wake = np.flatnonzero(counted & (errors["source"] == "wakeup"))
    wake = wake[np.lexsort((errors["step"][wake],))]
    wake = wake[np.sort(np.unique(errors["vehicle"][wake].astype(str), return_index=True)[1])]
    w_steps, w_vehicles = errors["step"][wake], errors["vehicle"][wake].astype(str)
    t_rows = _find_rows(truth, w_steps, w_vehicles)
    e_rows = _find_rows(est, w_steps, w_vehicles)
    ok = np.flatnonzero((t_rows >= 0) & (e_rows >= 0))
    wakeups = []
    for k in (ok[i] for i in _pick_wakeups(truth["heading_rad"][t_rows[ok]], n_wakeups)):
        tr, er = t_rows[k], e_rows[k]
        true_pos = np.array([truth["x"][tr], truth["y"][tr], truth["z"][tr]])
        est_pos = np.array([est["x"][er], est["y"][er], scene.antenna_height_m])
        wakeups.append(WakeupExample(
            w_vehicles[k], int(w_steps[k]), true_pos, est_pos,
            _true_paths(scene, w_vehicles[k], int(w_steps[k]), true_pos),
            radio_paths(est_pos, scene.base_station, reflectors)))
    names = [w.vehicle for w in wakeups]
    entry = np.unique(errors["vehicle_index"][counted], return_index=True)[1]
    in_order = [v for v in errors["vehicle"][counted][entry].astype(str) if v not in names]
    if scene.covered.any():  # vehicles that passed through coverage (well covered ones first)
        good = _well_covered(truth["vehicle"], scene.covered)
        seen = set(np.unique(truth["vehicle"][scene.covered].astype(str)).tolist())
        in_order = [v for v in in_order if v in good] or [v for v in in_order if v in seen]
    names += _spread(in_order, n_trajectories - len(names))
    trajectories = [Trajectory(v, _track(truth, v), _track(est, v)) for v in names]
    return MapOverlay(record.method, record.run_id, cvts, reflectors, trajectories, wakeups)
