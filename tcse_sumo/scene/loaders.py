"""Load buildings from mesh files, SUMO polygon files and GeoJSON into world-frame meshes.

Every building ends up as a :class:`Building`: a triangle mesh in the world frame of the SUMO
network (x east, y north, z up, metres).

Supported inputs (dispatch on the file name, case-insensitive):

* meshes ``.obj .ply .stl .off .glb .gltf`` read with trimesh. A file holding several
  geometries (a glTF / multi-object scene) gives one building per geometry instance, id = the
  geometry name; a file holding a single mesh is split into its edge-connected components, one
  building each, id = ``f"{stem}_{i}"``. glTF is y-up by specification: glTF files are rotated
  by +90 deg about x (glTF ``(x, y, z)`` -> world ``(x, -z, y)``) so that glTF's up becomes
  world z. The other formats carry no convention and are taken as z-up.
* SUMO polygon files ``.poly.xml`` (polyconvert output): every ``<poly>`` whose ``type`` is
  ``building`` or starts with ``building`` (``building.yes``, ...) is extruded from z = 0. A
  ``<poly geo="1">`` has lon/lat shape points, projected with the network's projection.
* GeoJSON ``.geojson`` / ``.json``: Polygon / MultiPolygon features (holes supported),
  extruded from z = 0, in the network's Cartesian frame or in lon/lat (WGS84), see
  :func:`geojson_frame`; lon/lat is projected with the network's projection.

Geo-referenced (lon/lat) inputs need a :class:`~tcse_sumo.scene.projection.NetProjection` (the
``projection`` argument of :func:`load_buildings`); without one, or with a network that has
no projection (``projParameter="!"``), they are an :class:`InputFileError` naming the file.
Every coordinate stays float64 (projected UTM coordinates of 1e5 - 1e7 m are exact to the
metre's 1e-9).

Building heights of extruded footprints: the ``height_property`` attribute / param / property
(a number, optionally followed by ``m``), else ``levels_property`` x ``level_height_m``, else
``default_height_m``.
"""

from __future__ import annotations

import json
import logging
import math
import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Literal

import numpy as np
import shapely
import shapely.affinity
import trimesh
from shapely.geometry import Polygon
from shapely.geometry.polygon import orient

from ..configtools import check_positive, load_xml
from ..errors import ConfigError, InputFileError
from .projection import NetProjection

__all__ = [
    "MESH_SUFFIXES",
    "SUPPORTED_SUFFIXES",
    "BuildingsConfig",
    "Building",
    "load_buildings",
    "load_buildings_all",
    "extrude_footprint",
    "geojson_frame",
    "GEOJSON_FRAMES",
]

log = logging.getLogger(__name__)

#: Mesh file suffixes read with trimesh.
MESH_SUFFIXES: tuple[str, ...] = (".obj", ".ply", ".glb", ".gltf", ".stl", ".off")
#: Every suffix :func:`load_buildings` understands.
SUPPORTED_SUFFIXES: tuple[str, ...] = MESH_SUFFIXES + (".poly.xml", ".geojson", ".json")

# glTF (y up) -> world (z up): +90 deg about x, (x, y, z) -> (x, -z, y)
_GLTF_TO_Z_UP = trimesh.transformations.rotation_matrix(np.pi / 2.0, [1.0, 0.0, 0.0])

#: values of ``BuildingsConfig.geojson_coordinates``
GEOJSON_FRAMES: tuple[str, ...] = ("auto", "lonlat", "network")
#: GeoJSON ``crs`` names meaning WGS84 longitude / latitude (compared case-insensitively)
_LONLAT_CRS_NAMES = frozenset({
    "urn:ogc:def:crs:ogc:1.3:crs84", "urn:ogc:def:crs:ogc::crs84", "crs84", "ogc:crs84",
    "epsg:4326", "urn:ogc:def:crs:epsg::4326", "urn:ogc:def:crs:epsg:6.6:4326",
    "http://www.opengis.net/def/crs/ogc/1.3/crs84", "http://www.opengis.net/def/crs/epsg/0/4326",
})
#: largest footprint extent [coordinate units] of a GeoJSON without crs read as lon/lat
LONLAT_MAX_EXTENT = 1.0

_NUMBER_RE = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(?:m)?\s*$")


@dataclass(frozen=True)
class BuildingsConfig:
    """Where the buildings come from and how footprints are extruded.

    Attributes
    ----------
    sources : tuple of Path, the building files (see :data:`SUPPORTED_SUFFIXES`)
    default_height_m : float [m], height of a footprint without height or levels
    level_height_m : float [m], height of one storey (``building:levels`` x this)
    height_property : str, name of the height attribute / param / GeoJSON property
    levels_property : str, name of the storey-count attribute / param / property
    min_triangle_area_m2 : float [m^2], triangles smaller than this are dropped (with a warning)
    coplanar_tolerance_deg : float [deg], max normal angle between triangles merged into one
        reflecting surface
    geojson_coordinates : "auto", "lonlat" or "network", the frame of GeoJSON coordinates
        (:func:`geojson_frame`; "auto" decides per file)
    """

    sources: tuple[Path, ...] = ()
    default_height_m: float = 10.0
    level_height_m: float = 3.0
    height_property: str = "height"
    levels_property: str = "building:levels"
    min_triangle_area_m2: float = 1e-6
    coplanar_tolerance_deg: float = 0.5
    geojson_coordinates: Literal["auto", "lonlat", "network"] = "auto"

    def __post_init__(self) -> None:
        object.__setattr__(self, "sources", tuple(Path(s) for s in self.sources))
        check_positive(
            self, "default_height_m", "level_height_m", "min_triangle_area_m2",
            "coplanar_tolerance_deg",
        )
        if self.coplanar_tolerance_deg >= 90.0:
            raise ConfigError(
                f"coplanar_tolerance_deg must be < 90, got {self.coplanar_tolerance_deg!r}"
            )
        for name in ("height_property", "levels_property"):
            if not getattr(self, name):
                raise ConfigError(f"{name} must be a non-empty string")
        if self.geojson_coordinates not in GEOJSON_FRAMES:
            raise ConfigError(f"geojson_coordinates must be one of {', '.join(GEOJSON_FRAMES)}, "
                              f"got {self.geojson_coordinates!r}")


@dataclass(frozen=True)
class Building:
    """One building.

    Attributes
    ----------
    id : str, unique within a scene
    mesh : trimesh.Trimesh, world frame [m], z up
    source : str, the file it came from
    """

    id: str
    mesh: trimesh.Trimesh
    source: str


# -- helpers ---------------------------------------------------------------------------------


def _suffix_kind(path: Path) -> str:
    name = path.name.lower()
    if name.endswith(".poly.xml"):
        return "poly"
    if name.endswith((".geojson", ".json")):
        return "geojson"
    if name.endswith(MESH_SUFFIXES):
        return "mesh"
    raise InputFileError(
        f"{path}: unsupported building file type; supported: {', '.join(SUPPORTED_SUFFIXES)}"
    )


def _unique_ids(ids: Iterable[str], taken: set[str] | None = None) -> list[str]:
    """Make ids unique by appending ``_1``, ``_2``, ... to repeats (``taken`` is updated)."""
    taken = set() if taken is None else taken
    out = []
    for base in ids:
        new, k = base, 0
        while new in taken:
            k += 1
            new = f"{base}_{k}"
        taken.add(new)
        out.append(new)
    return out


def _parse_number(text: Any) -> float | None:
    """A finite number from a float / int / ``"12.5"`` / ``"12.5 m"``; None if not numeric."""
    if isinstance(text, bool):
        return None
    if isinstance(text, (int, float)):
        value = float(text)
    else:
        match = _NUMBER_RE.match(str(text))
        if match is None:
            return None
        value = float(match.group(1))
    return value if math.isfinite(value) else None


def _height(path: Path, bid: str, props: Mapping[str, Any], config: BuildingsConfig) -> float:
    """Height [m] from properties: height, else levels x level height, else the default."""
    for key, unit, scale in ((config.height_property, " [m]", 1.0),
                             (config.levels_property, "", config.level_height_m)):
        raw = props.get(key)
        if raw is None or str(raw).strip() == "":
            continue
        value = _parse_number(raw)
        if value is None or value <= 0:
            raise InputFileError(
                f"{path}: building {bid!r}: {key} must be a positive number{unit}, got {raw!r}"
            )
        return value * scale
    return config.default_height_m


def _polygons_of(geom: Any) -> list[Polygon]:
    """Every Polygon inside a (Multi)Polygon / GeometryCollection, flattened."""
    if isinstance(geom, Polygon):
        return [geom]
    return [p for g in getattr(geom, "geoms", []) for p in _polygons_of(g)]


def _clean_polygon(path: Path, bid: str, poly: Polygon) -> list[Polygon]:
    """Valid, counter-clockwise polygons of non-zero area (empty list and a warning if none)."""
    parts = [poly]
    if not poly.is_valid:
        parts = _polygons_of(shapely.make_valid(poly))
        log.warning("%s: building %r has an invalid footprint, repaired with make_valid", path, bid)
    parts = [orient(p, sign=1.0) for p in parts if p.area > 1e-9]
    if not parts:
        log.warning("%s: building %r skipped: footprint has zero area", path, bid)
    return parts


def extrude_footprint(polygons: Sequence[Polygon], height_m: float) -> trimesh.Trimesh:
    """Extrude 2-D footprints from z = 0 to z = ``height_m`` into one watertight mesh.

    The triangulation is shapely's constrained Delaunay triangulation (GEOS), so no extra
    triangulation engine (triangle, mapbox_earcut) is needed; holes are respected.

    Parameters
    ----------
    polygons : sequence of valid shapely Polygons [m], world x/y
    height_m : float [m], > 0

    Returns
    -------
    trimesh.Trimesh, outward normals
    """
    meshes = []
    for poly in polygons:
        # triangulate in local coordinates: network coordinates can be large
        cx, cy = poly.exterior.coords[0][:2]
        local = shapely.affinity.translate(poly, -cx, -cy)
        local = shapely.force_2d(local)
        tris = shapely.get_parts(shapely.constrained_delaunay_triangles(local))
        if len(tris) == 0:
            continue
        coords = shapely.get_coordinates(shapely.get_exterior_ring(tris)).reshape(len(tris), 4, 2)
        corners = coords[:, :3, :].reshape(-1, 2)
        vertices, inverse = np.unique(corners, axis=0, return_inverse=True)
        faces = inverse.reshape(-1, 3)
        # counter-clockwise triangles (seen from +z)
        a, b, c = (vertices[faces[:, i]] for i in range(3))
        ab, ac = b - a, c - a
        cross = ab[:, 0] * ac[:, 1] - ab[:, 1] * ac[:, 0]
        faces = np.where((cross < 0)[:, None], faces[:, ::-1], faces)
        faces = faces[np.abs(cross) > 0]
        mesh = trimesh.creation.extrude_triangulation(vertices, faces, float(height_m))
        mesh.apply_translation([cx, cy, 0.0])
        meshes.append(mesh)
    if not meshes:
        return trimesh.Trimesh()
    return meshes[0] if len(meshes) == 1 else trimesh.util.concatenate(meshes)


def _drop_degenerate(mesh: trimesh.Trimesh, min_area: float) -> int:
    """Remove faces with area < ``min_area`` in place; return how many were removed."""
    if len(mesh.faces) == 0:
        return 0
    keep = mesh.area_faces >= min_area
    dropped = int((~keep).sum())
    if dropped:
        mesh.update_faces(keep)
        mesh.remove_unreferenced_vertices()
    return dropped


XY = Callable[[np.ndarray], np.ndarray]


def _lonlat_projector(path: Path, projection: NetProjection | None, what: str) -> XY:
    """A function (N, 2) lon/lat [deg] -> (N, 2) network x/y [m] for the lon/lat ``what`` of
    ``path``; raises InputFileError naming ``path`` when there is no usable projection."""
    if projection is None:
        raise InputFileError(
            f"{path}: {what} in lon/lat need the SUMO network's projection, and no network is "
            "given: name it in the scenario's [sumo] (net, or a config with a net-file), or "
            "pass --net to tcse-sumo paths"
        )
    if projection.problem:
        raise InputFileError(f"{path}: {what} in lon/lat cannot be projected: "
                             f"{projection.problem}")
    if not projection.usable:
        raise InputFileError(
            f"{path}: {what} in lon/lat cannot be projected: network {projection.net} has no "
            f"geo projection (projParameter={projection.proj_parameter!r})"
        )

    def to_xy(lonlat: np.ndarray) -> np.ndarray:
        bad = (np.abs(lonlat[:, 0]) > 180.0) | (np.abs(lonlat[:, 1]) > 90.0)
        if bad.any():
            raise InputFileError(f"{path}: {what}: ({lonlat[bad][0, 0]!r}, {lonlat[bad][0, 1]!r}) "
                                 "is not a longitude, latitude in degrees")
        try:
            return projection.lonlat_to_xy(lonlat)
        except InputFileError as exc:
            raise InputFileError(f"{path}: {what}: {exc}") from None

    return to_xy


# -- per-format readers ----------------------------------------------------------------------


def _components(mesh: trimesh.Trimesh) -> list[trimesh.Trimesh]:
    """Edge-connected components, ordered by their lowest face index (deterministic)."""
    if len(mesh.faces) == 0:
        return []
    groups = trimesh.graph.connected_components(
        mesh.face_adjacency, nodes=np.arange(len(mesh.faces)), min_len=1
    )
    groups = sorted((np.sort(np.asarray(g, dtype=np.int64)) for g in groups), key=lambda g: g[0])
    if len(groups) == 1:
        return [mesh]
    return list(mesh.submesh(groups, append=False, only_watertight=False))


def _read_mesh(path: Path, min_area: float) -> tuple[list[tuple[str, trimesh.Trimesh]], int]:
    """(id, mesh) pairs and the number of degenerate triangles dropped before splitting."""
    try:
        loaded = trimesh.load(str(path), force=None)
    except Exception as exc:  # trimesh raises anything from ValueError to KeyError
        raise InputFileError(f"{path}: cannot read mesh: {type(exc).__name__}: {exc}") from None
    gltf = path.name.lower().endswith((".glb", ".gltf"))
    stem = path.stem

    if isinstance(loaded, trimesh.Scene):
        named = []
        for node in sorted(loaded.graph.nodes_geometry):
            transform, geom_name = loaded.graph[node]
            geom = loaded.geometry.get(geom_name)
            if not isinstance(geom, trimesh.Trimesh) or len(geom.faces) == 0:
                continue
            mesh = geom.copy()
            mesh.apply_transform(transform)
            named.append((str(geom_name), mesh))
        if len(named) == 1:
            single = named[0][1]
        elif named:
            out = []
            for bid, mesh in zip(_unique_ids(n for n, _ in named), (m for _, m in named)):
                if gltf:
                    mesh.apply_transform(_GLTF_TO_Z_UP)
                out.append((bid, mesh))
            return out, 0
        else:
            single = None
    elif isinstance(loaded, trimesh.Trimesh):
        single = loaded
    else:
        single = None
    if single is None or len(single.faces) == 0:
        raise InputFileError(f"{path}: no triangle mesh in the file (no building)")
    if gltf:
        single.apply_transform(_GLTF_TO_Z_UP)
    # drop slivers before splitting so that they do not become (or connect) components
    dropped = _drop_degenerate(single, min_area)
    return [(f"{stem}_{i}", m) for i, m in enumerate(_components(single))], dropped


def _read_poly_xml(
    path: Path, config: BuildingsConfig, projection: NetProjection | None
) -> list[tuple[str, trimesh.Trimesh]]:
    root = load_xml(path)
    out = []
    n_poly = 0
    to_xy: XY | None = None
    for el in root.iter("poly"):
        n_poly += 1
        ptype = el.get("type", "")
        if not (ptype == "building" or ptype.startswith("building")):
            continue
        bid = el.get("id")
        if not bid:
            raise InputFileError(f"{path}: a <poly> of type {ptype!r} has no id")
        geo = el.get("geo", "false").lower() in ("1", "true", "yes", "on", "x")
        if geo and to_xy is None:
            to_xy = _lonlat_projector(path, projection, f'polygons with geo="1" ({bid!r}, ...)')
        props: dict[str, Any] = {p.get("key"): p.get("value") for p in el.iter("param")}
        for key in (config.height_property, config.levels_property):
            if el.get(key) is not None:
                props[key] = el.get(key)
        try:
            points = [tuple(float(c) for c in pt.split(",")) for pt in el.get("shape", "").split()]
            if any(len(p) not in (2, 3) for p in points):
                raise ValueError("each point needs 2 or 3 coordinates")
        except ValueError as exc:
            raise InputFileError(
                f"{path}: polygon {bid!r}: cannot parse shape {el.get('shape')!r}: {exc}"
            ) from None
        mesh = _footprint_mesh(path, bid, [points], props, config, to_xy if geo else None)
        if mesh is not None:
            out.append((bid, mesh))
    if not out:
        what = f"{n_poly} <poly>, none" if n_poly else "no <poly>"
        raise InputFileError(
            f"{path}: no polygon of type building ({what} of type 'building*' with a usable "
            "footprint)"
        )
    return out


def _footprint_mesh(
    path: Path,
    bid: str,
    rings: Sequence[Sequence[Sequence[float]]],
    props: Mapping[str, Any],
    config: BuildingsConfig,
    to_xy: XY | None = None,
) -> trimesh.Trimesh | None:
    """Extruded mesh of one footprint (exterior ring + holes); None (warned) if degenerate.

    ``to_xy`` maps the rings' (N, 2) points to network x/y [m] (lon/lat inputs); None: the
    points already are network coordinates.
    """
    height = _height(path, bid, props, config)
    cleaned = []
    for ring in rings:
        pts = np.asarray([p[:2] for p in ring], dtype=np.float64).reshape(-1, 2)
        if to_xy is not None and len(pts):
            pts = to_xy(pts)
        if len(pts) and np.array_equal(pts[0], pts[-1]):
            pts = pts[:-1]  # closed rings repeat the first point
        if len(pts):
            keep = np.r_[True, np.any(np.diff(pts, axis=0) != 0, axis=1)]
            pts = pts[keep]
        cleaned.append(pts)
    ext = cleaned[0]
    if len(np.unique(ext, axis=0)) < 3:
        log.warning("%s: building %r skipped: footprint has < 3 distinct points", path, bid)
        return None
    holes = [h for h in cleaned[1:] if len(np.unique(h, axis=0)) >= 3]
    parts = _clean_polygon(path, bid, Polygon(ext, holes))
    if not parts:
        return None
    mesh = extrude_footprint(parts, height)
    return mesh if len(mesh.faces) else None


def _footprint_extents(features: Sequence[Any]) -> tuple[np.ndarray, float] | None:
    """(all exterior-ring points (N, 2), largest footprint extent) of the Polygon /
    MultiPolygon features; None when there is none or the coordinates are malformed (the
    reader reports those)."""
    rings, extent = [], 0.0
    try:
        for feat in features:
            geom = feat.get("geometry") if isinstance(feat, Mapping) else None
            gtype = geom.get("type") if isinstance(geom, Mapping) else None
            if gtype not in ("Polygon", "MultiPolygon"):
                continue
            polys = [geom["coordinates"]] if gtype == "Polygon" else geom["coordinates"]
            for poly in polys:
                pts = np.asarray([p[:2] for p in poly[0]], dtype=np.float64).reshape(-1, 2)
                if len(pts):
                    rings.append(pts)
                    extent = max(extent, float(np.max(pts.max(axis=0) - pts.min(axis=0))))
    except (TypeError, ValueError, IndexError, KeyError):
        return None
    if not rings:
        return None
    return np.concatenate(rings), extent


def geojson_frame(path: Path, data: Mapping[str, Any], features: Sequence[Any],
                  config: BuildingsConfig) -> str:
    """The frame of a GeoJSON's coordinates: ``"lonlat"`` (WGS84 longitude, latitude [deg]) or
    ``"network"`` (the SUMO network's x, y [m]).

    Rule, in order:

    1. ``config.geojson_coordinates`` other than ``"auto"`` decides;
    2. a ``crs`` member naming CRS84 / EPSG:4326 (``urn:ogc:def:crs:OGC:1.3:CRS84``,
       ``EPSG:4326``, ...) means lon/lat (in GeoJSON's lon, lat order); a ``crs`` naming
       anything else is an error (give network coordinates without ``crs``, or lon/lat);
    3. no ``crs`` (RFC 7946: WGS84): lon/lat when every footprint point lies in
       [-180, 180] x [-90, 90] and every footprint is smaller than :data:`LONLAT_MAX_EXTENT`
       (1 unit) across (a building 1 degree across is ~100 km; one 1 m across is no
       building), the network's frame otherwise.

    Raises
    ------
    InputFileError
        an unsupported ``crs``
    """
    if config.geojson_coordinates != "auto":
        return config.geojson_coordinates
    crs = data.get("crs")
    if crs is not None:
        props = crs.get("properties") if isinstance(crs, Mapping) else None
        name = props.get("name") if isinstance(props, Mapping) else None
        if isinstance(name, str) and name.strip().lower() in _LONLAT_CRS_NAMES:
            return "lonlat"
        raise InputFileError(
            f"{path}: unsupported crs {name if isinstance(name, str) else crs!r}: give lon/lat "
            "(CRS84 / EPSG:4326, or no crs), or the network's x/y with [buildings] "
            'geojson_coordinates = "network"'
        )
    found = _footprint_extents(features)
    if found is None:
        return "network"
    points, extent = found
    in_range = bool(np.all(np.isfinite(points)) and np.all(np.abs(points[:, 0]) <= 180.0)
                    and np.all(np.abs(points[:, 1]) <= 90.0))
    if in_range and extent < LONLAT_MAX_EXTENT:
        log.info("%s: no crs, footprints at most %.3g across within lon/lat ranges: read as "
                 "lon/lat (WGS84)", path, extent)
        return "lonlat"
    return "network"


def _read_geojson(
    path: Path, config: BuildingsConfig, projection: NetProjection | None
) -> list[tuple[str, trimesh.Trimesh]]:
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except json.JSONDecodeError as exc:
        raise InputFileError(f"{path}: invalid JSON: {exc}") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputFileError(f"{path}: cannot read: {exc}") from None
    if isinstance(data, Mapping) and data.get("type") == "Feature":
        features = [data]
    elif isinstance(data, Mapping) and data.get("type") == "FeatureCollection":
        features = data.get("features")
        if not isinstance(features, list):
            raise InputFileError(f"{path}: FeatureCollection has no 'features' list")
    else:
        raise InputFileError(f"{path}: not a GeoJSON FeatureCollection")
    to_xy = None
    if geojson_frame(path, data, features, config) == "lonlat":
        to_xy = _lonlat_projector(path, projection, "coordinates")
    stem = path.stem
    out = []
    for index, feat in enumerate(features):
        if not isinstance(feat, Mapping):
            continue
        geom = feat.get("geometry") or {}
        gtype = geom.get("type") if isinstance(geom, Mapping) else None
        if gtype not in ("Polygon", "MultiPolygon"):
            continue
        props = feat.get("properties") or {}
        if not isinstance(props, Mapping):
            props = {}
        bid = feat.get("id")
        if bid is None:
            bid = props.get("id", props.get("name"))
        bid = f"{stem}_{index}" if bid is None or str(bid) == "" else str(bid)
        coords = geom.get("coordinates")
        polys = [coords] if gtype == "Polygon" else coords
        try:
            meshes = [_footprint_mesh(path, bid, rings, props, config, to_xy) for rings in polys]
        except (TypeError, ValueError, IndexError) as exc:
            if isinstance(exc, InputFileError):
                raise
            raise InputFileError(
                f"{path}: feature {bid!r}: malformed {gtype} coordinates: {exc}"
            ) from None
        meshes = [m for m in meshes if m is not None]
        if meshes:
            out.append((bid, meshes[0] if len(meshes) == 1 else trimesh.util.concatenate(meshes)))
    if not out:
        raise InputFileError(f"{path}: no building: no usable Polygon or MultiPolygon feature")
    return out


# -- public API ------------------------------------------------------------------------------


def load_buildings(
    path: str | Path,
    config: BuildingsConfig | None = None,
    projection: NetProjection | None = None,
) -> list[Building]:
    """Load every building of one file.

    Parameters
    ----------
    path : str or Path, a file with one of :data:`SUPPORTED_SUFFIXES`
    config : BuildingsConfig, heights and cleaning options (default: ``BuildingsConfig()``)
    projection : NetProjection, the network's projection for lon/lat inputs (GeoJSON in
        lon/lat, ``<poly geo="1">``); None: such inputs are an error

    Returns
    -------
    list of Building, in file order; ids unique within the file

    Raises
    ------
    InputFileError
        The message starts with the file path: missing / unreadable / unparsable file,
        unsupported extension, no building in the file, non-numeric height, lon/lat input
        without a usable projection.
    """
    config = BuildingsConfig() if config is None else config
    path = Path(path)
    kind = _suffix_kind(path)
    if not path.is_file():
        raise InputFileError(f"{path}: file not found")
    dropped = 0
    if kind == "mesh":
        named, dropped = _read_mesh(path, config.min_triangle_area_m2)
    elif kind == "poly":
        named = _read_poly_xml(path, config, projection)
    else:
        named = _read_geojson(path, config, projection)

    buildings = []
    for bid, mesh in zip(_unique_ids(n for n, _ in named), (m for _, m in named)):
        dropped += _drop_degenerate(mesh, config.min_triangle_area_m2)
        if len(mesh.faces) == 0:
            log.warning("%s: building %r skipped: only degenerate triangles", path, bid)
            continue
        buildings.append(Building(id=bid, mesh=mesh, source=str(path)))
    if dropped:
        log.warning(
            "%s: dropped %d degenerate triangle(s) with area < %g m^2",
            path, dropped, config.min_triangle_area_m2,
        )
    if not buildings:
        raise InputFileError(f"{path}: no building left after dropping degenerate triangles")
    return buildings


def load_buildings_all(
    config: BuildingsConfig, projection: NetProjection | None = None
) -> list[Building]:
    """Load the buildings of every file in ``config.sources``.

    ``projection`` projects lon/lat inputs (see :func:`load_buildings`).

    Building ids repeated across files get a ``_1``, ``_2``, ... suffix so they stay unique
    (the first occurrence keeps its id).

    Returns
    -------
    list of Building, files in ``config.sources`` order
    """
    taken: set[str] = set()
    out: list[Building] = []
    for source in config.sources:
        batch = load_buildings(source, config, projection)
        new_ids = _unique_ids((b.id for b in batch), taken)
        out.extend(
            b if b.id == nid else Building(id=nid, mesh=b.mesh, source=b.source)
            for b, nid in zip(batch, new_ids)
        )
    return out
