"""Synthetic OpenStreetMap maps: an irregular street network with tagged buildings along it.

:func:`generate_city` draws a city from a :class:`CityMapConfig` and a seed and
:func:`write_osm` writes it as plain OSM XML (``<osm version="0.6">``: ``<node id lat lon>``,
``<way>`` s with ``<nd ref>`` and ``<tag k v>``), the format ``netconvert --osm-files`` and
``polyconvert --osm-files`` read, so the importer (:mod:`tcse_sumo.osm`) is tested on the same
kind of file a user downloads from openstreetmap.org.

The streets are the edges of a Delaunay triangulation of jittered lattice points with the long
edges, the edges meeting another one at a sharp angle and the longest edges of junctions with
more than ``max_degree`` streets removed (an irregular, planar, connected street graph;
junctions of 3 or 4 streets), some of them bent at a displaced midpoint. Every street is one
``<way>`` tagged ``highway=primary|secondary|tertiary|residential`` and ``name``. Buildings are
rectangles along both sides of every street, set back behind the sidewalk, oriented with the
street, not overlapping each other or any road; each is a closed way tagged ``building=yes`` and
either ``height`` (metres) or ``building:levels``. A few closed ``landuse=grass`` ways test that
the importer keeps buildings only.

Coordinates are drawn in a local metric frame (x east, y north) [m] and converted to WGS84 with
an equirectangular projection around ``origin_lat`` / ``origin_lon`` (exact enough over a few
kilometres).
"""

from __future__ import annotations

import math
from collections import defaultdict
from dataclasses import dataclass
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np

from .errors import ConfigError

__all__ = ["CityMapConfig", "CityMap", "generate_city", "write_osm", "osm_xml"]

EARTH_RADIUS_M = 6_371_000.0

#: (highway tag, lanes per direction, share of streets); widths follow from the lanes
STREET_CLASSES = (("secondary", 2, 0.25), ("tertiary", 1, 0.25), ("residential", 1, 0.5))
LANE_WIDTH_M = 3.2
NAMES = ("Ahorn", "Birken", "Linden", "Eichen", "Kastanien", "Ulmen", "Pappel", "Erlen",
         "Weiden", "Buchen", "Tannen", "Fichten", "Eschen", "Kiefern", "Rosen", "Nelken")
SUFFIXES = ("strasse", "weg", "gasse", "allee", "ring")


@dataclass(frozen=True)
class CityMapConfig:
    """What :func:`generate_city` draws.

    Attributes
    ----------
    size_m : side of the square area of the junction lattice [m]
    block_m : lattice spacing of the junction seeds [m] (the typical block size)
    jitter : junction displacement, a share of ``block_m`` (uniform in +-jitter)
    bend_share : share of streets bent at a displaced midpoint
    min_angle_deg : streets meeting at a junction at a smaller angle are thinned out
    max_degree : at most this many streets meet at a junction (3 or more)
    setback_m : (min, max) gap between the road edge and a facade [m] (the sidewalk)
    frontage_m, depth_m : (min, max) facade length along the street and building depth [m]
    gap_m : (min, max) gap between neighbouring buildings along a street [m]
    height_m : (min, max) building height [m] (tagged ``height`` or ``building:levels``)
    levels_share : share of buildings tagged with ``building:levels`` instead of ``height``
    level_height_m : storey height used to turn a height into a level count [m]
    junction_clearance_m : no building within this distance of a junction [m]
    parks : number of ``landuse=grass`` areas (not buildings)
    maxspeed_kmh : ``maxspeed`` tag of every street [km/h] (30: a Tempo-30 zone)
    origin_lat, origin_lon : WGS84 degrees of the local origin (0, 0)
    """

    size_m: float = 600.0
    block_m: float = 110.0
    jitter: float = 0.3
    bend_share: float = 0.35
    min_angle_deg: float = 30.0
    max_degree: int = 4
    setback_m: tuple[float, float] = (2.5, 5.0)
    frontage_m: tuple[float, float] = (12.0, 28.0)
    depth_m: tuple[float, float] = (10.0, 18.0)
    gap_m: tuple[float, float] = (1.0, 4.0)
    height_m: tuple[float, float] = (8.0, 40.0)
    levels_share: float = 0.4
    level_height_m: float = 3.0
    junction_clearance_m: float = 10.0
    parks: int = 2
    maxspeed_kmh: int = 50
    origin_lat: float = 48.137
    origin_lon: float = 11.575

    def __post_init__(self) -> None:
        for name in ("size_m", "block_m", "level_height_m", "junction_clearance_m"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise ConfigError(f"CityMapConfig.{name} must be > 0, got {value}")
        if self.size_m < 2 * self.block_m:
            raise ConfigError(f"CityMapConfig.size_m ({self.size_m}) must be at least two "
                              f"blocks ({2 * self.block_m})")
        for name in ("jitter", "bend_share", "levels_share"):
            value = getattr(self, name)
            if not 0 <= value <= (0.45 if name == "jitter" else 1):
                raise ConfigError(f"CityMapConfig.{name} out of range, got {value}")
        for name in ("setback_m", "frontage_m", "depth_m", "gap_m", "height_m"):
            lo, hi = getattr(self, name)
            if not (0 <= lo <= hi and math.isfinite(hi)):
                raise ConfigError(f"CityMapConfig.{name} must be (min, max) with "
                                  f"0 <= min <= max, got {getattr(self, name)}")
        if not 0 < self.min_angle_deg < 90:
            raise ConfigError(f"CityMapConfig.min_angle_deg must be in (0, 90), "
                              f"got {self.min_angle_deg}")
        if self.max_degree < 3:
            raise ConfigError(f"CityMapConfig.max_degree must be >= 3, got {self.max_degree}")
        if not 5 <= self.maxspeed_kmh <= 130:
            raise ConfigError(f"CityMapConfig.maxspeed_kmh must be in [5, 130], "
                              f"got {self.maxspeed_kmh}")
        if self.parks < 0:
            raise ConfigError(f"CityMapConfig.parks must be >= 0, got {self.parks}")


@dataclass(frozen=True)
class CityMap:
    """A generated city in the local frame.

    Attributes
    ----------
    streets : list of dicts with ``points`` ((K, 2) float [m]), ``highway``, ``lanes`` (per
        direction), ``name``
    buildings : list of dicts with ``ring`` ((4, 2) float [m], counter-clockwise, not closed)
        and ``tags`` (dict of str)
    parks : list of (K, 2) float [m] rings (``landuse=grass``)
    config : the CityMapConfig drawn from
    seed : the seed drawn with
    """

    streets: list[dict]
    buildings: list[dict]
    parks: list[np.ndarray]
    config: CityMapConfig
    seed: int


def _street_graph(cfg: CityMapConfig, rng: np.random.Generator) -> tuple[np.ndarray, list]:
    """Junction positions (J, 2) [m] and street edges (i, j) of an irregular planar graph."""
    from scipy.spatial import Delaunay

    n = int(round(cfg.size_m / cfg.block_m)) + 1
    grid = np.stack(np.meshgrid(np.arange(n), np.arange(n), indexing="ij"), -1).reshape(-1, 2)
    pts = grid * cfg.block_m + rng.uniform(-cfg.jitter, cfg.jitter, grid.shape) * cfg.block_m
    # odd rows shifted by half a block: no lattice lines running straight through the city
    pts[:, 0] += 0.5 * cfg.block_m * (grid[:, 1] % 2)
    tri = Delaunay(pts)
    edges = {tuple(sorted((int(s[a]), int(s[b])))) for s in tri.simplices
             for a, b in ((0, 1), (1, 2), (0, 2))}
    length = {e: float(np.linalg.norm(pts[e[0]] - pts[e[1]])) for e in edges}
    edges = {e for e in edges if length[e] <= 1.5 * cfg.block_m}
    # thin out sharp angles: drop the longer of two streets meeting at less than min_angle_deg
    changed = True
    while changed:
        changed = False
        incident = defaultdict(list)
        for e in edges:
            incident[e[0]].append(e)
            incident[e[1]].append(e)
        for node, es in incident.items():
            dirs = []
            for e in es:
                other = e[1] if e[0] == node else e[0]
                d = pts[other] - pts[node]
                dirs.append(math.atan2(d[1], d[0]))
            worst = None
            for a in range(len(es)):
                for b in range(a + 1, len(es)):
                    ang = abs((dirs[a] - dirs[b] + math.pi) % (2 * math.pi) - math.pi)
                    if ang < math.radians(cfg.min_angle_deg):
                        pair = max(es[a], es[b], key=lambda e: length[e])
                        worst = pair if worst is None or length[pair] > length[worst] else worst
            if worst is not None and len(es) > 2:
                edges.discard(worst)
                changed = True
                break
    # at most max_degree streets per junction (SUMO's priority junctions with more approaches
    # deadlock): drop the longest street of a crowded junction unless that disconnects the graph
    import networkx as nx

    graph = nx.Graph(list(edges))
    for node in sorted(graph.nodes):
        for e in sorted(graph.edges(node), key=lambda e: -length[tuple(sorted(e))]):
            if graph.degree(node) <= cfg.max_degree:
                break
            graph.remove_edge(*e)
            if not nx.is_connected(graph):
                graph.add_edge(*e)
    return pts, sorted(tuple(sorted(e)) for e in graph.edges)


def _street_points(p0: np.ndarray, p1: np.ndarray, bend: float) -> np.ndarray:
    """(K, 2) polyline from p0 to p1 [m], with a midpoint displaced sideways by ``bend`` [m]."""
    if bend == 0.0:
        return np.array([p0, p1])
    d = p1 - p0
    normal = np.array([-d[1], d[0]]) / np.linalg.norm(d)
    return np.array([p0, 0.5 * (p0 + p1) + bend * normal, p1])


class _Grid:
    """A coarse spatial hash of shapely geometries for overlap tests."""

    def __init__(self, cell_m: float = 40.0) -> None:
        self.cell = cell_m
        self.cells: dict[tuple[int, int], list] = defaultdict(list)

    def _keys(self, geom):
        x0, y0, x1, y1 = geom.bounds
        for i in range(int(x0 // self.cell), int(x1 // self.cell) + 1):
            for j in range(int(y0 // self.cell), int(y1 // self.cell) + 1):
                yield i, j

    def add(self, geom) -> None:
        for k in self._keys(geom):
            self.cells[k].append(geom)

    def hits(self, geom) -> bool:
        return any(g.intersects(geom) for k in self._keys(geom) for g in self.cells.get(k, ()))


def _tags_for_height(rng: np.random.Generator, cfg: CityMapConfig) -> dict[str, str]:
    height = float(rng.uniform(*cfg.height_m))
    if rng.random() < cfg.levels_share:
        levels = max(1, round(height / cfg.level_height_m))
        return {"building": "yes", "building:levels": str(levels)}
    return {"building": "yes", "height": f"{height:.1f}"}


def generate_city(config: CityMapConfig | None = None, seed: int = 1) -> CityMap:
    """Draw a city: streets, buildings along them, parks; deterministic from ``seed``."""
    from shapely.geometry import LineString, Point, Polygon

    cfg = config or CityMapConfig()
    rng = np.random.default_rng(seed)
    pts, edges = _street_graph(cfg, rng)
    streets, roads = [], _Grid()
    classes = [c for c, _, _ in STREET_CLASSES]
    shares = np.array([s for _, _, s in STREET_CLASSES])
    lanes_of = {c: k for c, k, _ in STREET_CLASSES}
    for i, j in edges:
        bend = (float(rng.uniform(-0.12, 0.12)) * np.linalg.norm(pts[j] - pts[i])
                if rng.random() < cfg.bend_share else 0.0)
        highway = classes[int(rng.choice(len(classes), p=shares / shares.sum()))]
        name = f"{NAMES[int(rng.integers(len(NAMES)))]}{SUFFIXES[int(rng.integers(len(SUFFIXES)))]}"
        points = _street_points(pts[i], pts[j], bend)
        streets.append({"points": points, "highway": highway, "lanes": lanes_of[highway],
                        "name": name, "nodes": (i, j)})
        half = lanes_of[highway] * LANE_WIDTH_M  # half the road width (lanes both ways)
        roads.add(LineString(points).buffer(half + cfg.setback_m[0]))
    junction_zone = _Grid()
    for p in pts:
        junction_zone.add(Point(p).buffer(cfg.junction_clearance_m))
    built = _Grid()
    buildings = []
    for street in streets:
        points, half = street["points"], street["lanes"] * LANE_WIDTH_M
        for a, b in zip(points[:-1], points[1:]):
            d = b - a
            seg_len = float(np.linalg.norm(d))
            u = d / seg_len
            normal = np.array([-u[1], u[0]])
            for side in (1.0, -1.0):
                s = float(rng.uniform(*cfg.gap_m))
                while True:
                    front = float(rng.uniform(*cfg.frontage_m))
                    if s + front > seg_len:
                        break
                    depth = float(rng.uniform(*cfg.depth_m))
                    setback = half + float(rng.uniform(*cfg.setback_m))
                    n = side * normal
                    p0 = a + s * u + setback * n
                    ring = np.array([p0, p0 + front * u, p0 + front * u + depth * n,
                                     p0 + depth * n])
                    poly = Polygon(ring)
                    if not poly.exterior.is_ccw:
                        ring = ring[::-1]
                        poly = Polygon(ring)
                    if not (roads.hits(poly) or built.hits(poly.buffer(0.5))
                            or junction_zone.hits(poly)):
                        built.add(poly)
                        buildings.append({"ring": ring, "tags": _tags_for_height(rng, cfg)})
                    s += front + float(rng.uniform(*cfg.gap_m))
    parks = []
    for _ in range(cfg.parks):  # a grass square somewhere free
        for _attempt in range(50):
            c = rng.uniform(0, cfg.size_m, 2)
            r = float(rng.uniform(8.0, 15.0))
            ring = np.array([c + [-r, -r], c + [r, -r], c + [r, r], c + [-r, r]])
            poly = Polygon(ring)
            if not (roads.hits(poly) or built.hits(poly)):
                built.add(poly)
                parks.append(ring)
                break
    return CityMap(streets=streets, buildings=buildings, parks=parks, config=cfg, seed=seed)


def _latlon(cfg: CityMapConfig, xy: np.ndarray) -> np.ndarray:
    """(N, 2) local [m] -> (N, 2) (lat, lon) [deg] (equirectangular around the origin)."""
    lat = cfg.origin_lat + np.degrees(xy[:, 1] / EARTH_RADIUS_M)
    metres_per_rad_lon = EARTH_RADIUS_M * math.cos(math.radians(cfg.origin_lat))
    lon = cfg.origin_lon + np.degrees(xy[:, 0] / metres_per_rad_lon)
    return np.stack([lat, lon], axis=1)


def osm_xml(city: CityMap) -> str:
    """The city as OSM XML text (version 0.6)."""
    cfg = city.config
    nodes: list[str] = []
    ways: list[str] = []
    next_id = [1]

    def node(xy: np.ndarray) -> int:
        (lat, lon), = _latlon(cfg, np.asarray(xy, dtype=float).reshape(1, 2))
        ident = next_id[0]
        next_id[0] += 1
        nodes.append(f'  <node id="{ident}" version="1" visible="true" lat="{lat:.7f}" lon="{lon:.7f}"/>')
        return ident

    def way(refs: list[int], tags: dict[str, str]) -> None:
        ident = next_id[0]
        next_id[0] += 1
        body = "".join(f'\n    <nd ref="{r}"/>' for r in refs)
        body += "".join(f"\n    <tag k={quoteattr(k)} v={quoteattr(v)}/>" for k, v in tags.items())
        ways.append(f'  <way id="{ident}" version="1" visible="true">{body}\n  </way>')

    junction_ids: dict[int, int] = {}
    for street in city.streets:
        i, j = street["nodes"]
        for k in (i, j):
            if k not in junction_ids:
                junction_ids[k] = node(street["points"][0 if k == i else -1])
        inner = [node(p) for p in street["points"][1:-1]]
        tags = {"highway": street["highway"], "name": street["name"],
                "lanes": str(2 * street["lanes"]), "maxspeed": str(cfg.maxspeed_kmh)}
        way([junction_ids[i], *inner, junction_ids[j]], tags)
    for b in city.buildings:
        refs = [node(p) for p in b["ring"]]
        way(refs + refs[:1], b["tags"])
    for ring in city.parks:
        refs = [node(p) for p in ring]
        way(refs + refs[:1], {"landuse": "grass"})
    (lat0, lon0), (lat1, lon1) = _latlon(cfg, np.array([[-cfg.block_m, -cfg.block_m],
                                                         [cfg.size_m + 2 * cfg.block_m] * 2]))
    head = ['<?xml version="1.0" encoding="UTF-8"?>',
            f'<osm version="0.6" generator="tcse_sumo.osmgen seed={city.seed}">',
            f'  <bounds minlat="{lat0:.7f}" minlon="{lon0:.7f}" maxlat="{lat1:.7f}" maxlon="{lon1:.7f}"/>']
    return "\n".join(head + nodes + ways + ["</osm>", ""])


def write_osm(city: CityMap, path: str | Path) -> Path:
    """Write :func:`osm_xml` of ``city`` to ``path`` (parents created); returns the path."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(osm_xml(city), encoding="utf-8")
    return path


def main(argv: list[str] | None = None) -> int:
    """``python -m tcse_sumo.osmgen OUT.osm [--size M] [--block M] [--seed S]``."""
    import argparse

    p = argparse.ArgumentParser(prog="python -m tcse_sumo.osmgen", description=__doc__.split("\n")[0])
    p.add_argument("out", type=Path)
    p.add_argument("--size", type=float, default=CityMapConfig.size_m, help="area side [m]")
    p.add_argument("--block", type=float, default=CityMapConfig.block_m, help="block size [m]")
    p.add_argument("--maxspeed", type=int, default=CityMapConfig.maxspeed_kmh,
                   help="speed limit of every street [km/h]")
    p.add_argument("--seed", type=int, default=1)
    args = p.parse_args(argv)
    city = generate_city(CityMapConfig(size_m=args.size, block_m=args.block,
                                       maxspeed_kmh=args.maxspeed), seed=args.seed)
    write_osm(city, args.out)
    print(f"{args.out}: {len(city.streets)} streets, {len(city.buildings)} buildings")
    return 0


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
