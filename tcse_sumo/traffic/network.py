"""Road network geometry read from a SUMO ``.net.xml`` with sumolib (for plots and building placement)."""

from __future__ import annotations

import logging
import xml.sax
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import InputFileError

__all__ = ["RoadNetwork", "load_network", "sumocfg_xml"]

log = logging.getLogger(__name__)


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


def sumocfg_xml(net_file: str, route_files: list[str], additional_files: list[str] = ()) -> str:
    """Text of a minimal ``.sumocfg`` naming a net, route files and additional files.

    The step length, seed and end time are not in the file: the simulator passes them on the
    command line (``--step-length``, ``--seed``), so one configuration serves every run.
    """
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        '<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
        'xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/sumoConfiguration.xsd">',
        "    <input>",
        f'        <net-file value="{net_file}"/>',
        f'        <route-files value="{",".join(route_files)}"/>',
    ]
    if additional_files:
        lines.append(f'        <additional-files value="{",".join(additional_files)}"/>')
    lines += ["    </input>", "    <time>", '        <begin value="0"/>', "    </time>",
              "</configuration>", ""]
    return "\n".join(lines)

