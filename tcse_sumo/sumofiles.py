"""SUMO's input files read without running SUMO: a ``.sumocfg``'s file lists and a network's geometry.

A base module (no tcse_sumo stage imported): the traffic stage reads its inputs with it, and
the report draws the road network of a run with it. sumolib is imported only when a network
is read.
"""

from __future__ import annotations

import logging
import xml.parsers.expat
import xml.sax
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .errors import InputFileError

__all__ = ["read_sumocfg", "sumocfg_net_file", "RoadNetwork", "load_network"]

log = logging.getLogger(__name__)


def _split_list(value: str) -> list[str]:
    """SUMO's list option syntax: comma and/or space separated."""
    return [v for v in value.replace(",", " ").split() if v]


def read_sumocfg(path: Path) -> dict[str, list[str]]:
    """The ``net-file``, ``route-files`` and ``additional-files`` values of a .sumocfg.

    Returns
    -------
    dict ``{"net": [...], "routes": [...], "additional": [...]}`` of the file names as
    written (relative to the file's folder unless absolute)

    Raises
    ------
    InputFileError
        the file cannot be read, is malformed XML or is not a SUMO configuration
    """
    wanted = {"net-file": "net", "n": "net", "route-files": "routes", "r": "routes",
              "additional-files": "additional", "a": "additional"}
    found: dict[str, list[str]] = {"net": [], "routes": [], "additional": []}
    depth = 0

    def start(name: str, attrs: dict[str, str]) -> None:
        nonlocal depth
        depth += 1
        if depth == 1 and name != "configuration" and not name.endswith("Configuration"):
            raise InputFileError(f"{path}: not a SUMO configuration (root element <{name}>)")
        key = wanted.get(name)
        if key is not None:
            value = attrs.get("value", attrs.get("v", ""))
            found[key] = _split_list(value)

    def end(name: str) -> None:
        nonlocal depth
        depth -= 1

    parser = xml.parsers.expat.ParserCreate()
    parser.StartElementHandler = start
    parser.EndElementHandler = end
    try:
        with path.open("rb") as fh:
            parser.ParseFile(fh)
    except xml.parsers.expat.ExpatError as exc:
        raise InputFileError(f"{path}: malformed SUMO configuration XML: {exc}") from None
    except OSError as exc:
        raise InputFileError(f"{path}: cannot read: {exc}") from None
    return found


def sumocfg_net_file(path: Path) -> Path:
    """The network a ``.sumocfg`` loads: its first ``net-file``, relative to its folder.

    Raises
    ------
    InputFileError
        the file is missing, malformed or names no net-file
    """
    if not path.is_file():
        raise InputFileError(f"{path}: SUMO configuration (config) not found")
    nets = read_sumocfg(path)["net"]
    if not nets:
        raise InputFileError(f"{path}: SUMO configuration names no net-file")
    return path.parent / nets[0]


@dataclass(frozen=True)
class RoadNetwork:
    """Lanes and junctions of a SUMO network in the world frame (x east, y north) [m].

    Attributes
    ----------
    path : Path, the ``.net.xml`` read
    lane_ids : (L,) tuple of str, normal (non-internal) lanes
    lane_edge_ids : (L,) tuple of str, the edge of each lane
    lane_shapes : list of L (K_l, 2) float arrays [m], lane centre lines in driving direction
    lane_widths_m : (L,) float [m]
    junction_ids : (J,) tuple of str
    junction_positions : (J, 2) float [m], junction centres
    junction_shapes : list of J (M_j, 2) float arrays [m], junction outlines (may be empty)
    bounds : (4,) float [m], (xmin, ymin, xmax, ymax) of all lane shapes and junctions
    """

    path: Path
    lane_ids: tuple[str, ...]
    lane_edge_ids: tuple[str, ...]
    lane_shapes: list[np.ndarray]
    lane_widths_m: np.ndarray
    junction_ids: tuple[str, ...]
    junction_positions: np.ndarray
    junction_shapes: list[np.ndarray]
    bounds: np.ndarray

    def road_area(self):
        """The paved area: lanes buffered by half their width (flat caps) and junction outlines.

        Returns
        -------
        shapely geometry (Polygon or MultiPolygon) [m]
        """
        from shapely.geometry import LineString, Polygon
        from shapely.ops import unary_union

        parts = []
        for shape, width in zip(self.lane_shapes, self.lane_widths_m):
            if len(shape) >= 2:
                parts.append(LineString(shape).buffer(width / 2.0, cap_style="flat"))
        for shape in self.junction_shapes:
            if len(shape) >= 3:
                poly = Polygon(shape)
                parts.append(poly if poly.is_valid else poly.buffer(0))
        return unary_union(parts)


def _xy(points) -> np.ndarray:
    """(K, 2) float array of the x, y of a sumolib shape (2D or 3D tuples, possibly empty)."""
    if not points:
        return np.zeros((0, 2))
    return np.asarray([p[:2] for p in points], dtype=float).reshape(-1, 2)


def load_network(net_path: str | Path) -> RoadNetwork:
    """Read lane and junction geometry of a SUMO network.

    Parameters
    ----------
    net_path : path of a ``.net.xml`` (or ``.net.xml.gz``)

    Returns
    -------
    RoadNetwork

    Raises
    ------
    InputFileError
        If the file is missing, not a SUMO network or has no lanes.
    """
    import sumolib

    path = Path(net_path)
    if not path.is_file():
        raise InputFileError(f"{path}: network file not found")
    try:
        net = sumolib.net.readNet(str(path), withInternal=False)
    except xml.sax.SAXParseException as exc:
        raise InputFileError(f"{path}: not a valid SUMO network (XML error: {exc})") from None
    except Exception as exc:  # sumolib raises KeyError / ValueError / ... on malformed nets
        raise InputFileError(
            f"{path}: not a valid SUMO network ({type(exc).__name__}: {exc})"
        ) from None
    lane_ids, edge_ids, shapes, widths = [], [], [], []
    for edge in net.getEdges(withInternal=False):
        for lane in edge.getLanes():
            lane_ids.append(lane.getID())
            edge_ids.append(edge.getID())
            shapes.append(_xy(lane.getShape()))
            widths.append(float(lane.getWidth()))
    if not lane_ids:
        raise InputFileError(f"{path}: SUMO network has no lanes (is it a .net.xml?)")
    junction_ids, junction_pos, junction_shapes = [], [], []
    for node in net.getNodes():
        junction_ids.append(node.getID())
        junction_pos.append(node.getCoord()[:2])
        junction_shapes.append(_xy(node.getShape()))
    pts = np.concatenate(shapes + [s for s in junction_shapes if len(s)]
                         + [np.asarray(junction_pos, dtype=float).reshape(-1, 2)])
    bounds = np.array([pts[:, 0].min(), pts[:, 1].min(), pts[:, 0].max(), pts[:, 1].max()])
    log.debug("loaded %s: %d lanes, %d junctions", path, len(lane_ids), len(junction_ids))
    return RoadNetwork(
        path=path,
        lane_ids=tuple(lane_ids),
        lane_edge_ids=tuple(edge_ids),
        lane_shapes=shapes,
        lane_widths_m=np.asarray(widths, dtype=float),
        junction_ids=tuple(junction_ids),
        junction_positions=np.asarray(junction_pos, dtype=float).reshape(-1, 2),
        junction_shapes=junction_shapes,
        bounds=bounds,
    )
