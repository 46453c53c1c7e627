"""OpenStreetMap import: one ``.osm`` file -> a ready scenario (network, buildings, traffic,
base stations, scenario TOML).

:func:`import_osm` runs, with the SUMO binaries of the ``eclipse-sumo`` package
(:mod:`tcse_sumo.traffic.binaries`):

1. ``netconvert`` for the road network: passenger roads only (``--keep-edges.by-vclass
   passenger``, isolated edges removed), ``--geometry.remove``, ``--ramps.guess``,
   ``--junctions.join``, ``--tls.guess-signals``, ``--tls.discard-simple``, ``--tls.join``,
   ``--roundabouts.guess``, ``--output.street-names``, no U-turns except at dead ends
   (``--no-turnarounds.except-deadend``), projected to UTM (``--proj.utm``): the
   world frame is the UTM zone of the map shifted by the net's ``netOffset`` (SUMO's Cartesian
   frame, x east, y north, metres);
2. ``polyconvert`` for the buildings, with ``--net-file`` (footprints in the same frame), a type
   map keeping only ``building`` (``--discard`` drops everything else) and ``--all-attributes``
   (the OSM tags as ``<param>`` s: ``height`` and ``building:levels`` reach the scene loader,
   which reads them as ``[buildings]`` ``height_property`` / ``levels_property``);
3. ``randomTrips.py`` (``--seed``, ``--fringe-factor``, ``--validate``: routed by duarouter, so
   every trip is routable) for a steady stream at the period that keeps about ``vehicles`` cars
   in the network (the mean expected travel time over the count), plus the cars that stream
   would have in the network at t = 0 (a second stream over the three travel times before,
   each car cut to the rest of its route, departing in the first ``fill_s`` seconds at a free
   random position; see :func:`_warm_start`), so the network is full from the start (the
   simulator begins at t = 0; there is no warm-up option yet); merged into one route file;
4. the base-station placement of :mod:`tcse_sumo.placement` over the new network and
   buildings, and the scenario TOML naming all of it with relative paths and city radio settings
   (first-order reflections, ground on, paths longer than ``max_length_m`` not traced).
"""

from __future__ import annotations

import logging
import math
import subprocess
import sys
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .errors import ConfigError, InputFileError, SumoError
from .placement import Placement, PlacementConfig

__all__ = ["OsmImportConfig", "OsmStats", "ImportResult", "check_osm", "import_osm",
           "scenario_toml", "NETCONVERT_OPTIONS", "BUILDING_TYPEMAP"]

log = logging.getLogger(__name__)

#: netconvert options of the import (besides input, output and the projection)
NETCONVERT_OPTIONS = (
    "--geometry.remove", "--ramps.guess", "--junctions.join", "--tls.guess-signals",
    "--tls.discard-simple", "--tls.join", "--roundabouts.guess", "--output.street-names",
    "--keep-edges.by-vclass", "passenger", "--remove-edges.isolated",
    "--no-turnarounds.except-deadend", "--proj.utm",
)

#: polyconvert type map: buildings only (with --discard every other OSM object is dropped)
BUILDING_TYPEMAP = """<?xml version="1.0" encoding="UTF-8"?>
<polygonTypes>
    <polygonType id="building" name="building" color="255,230,230" layer="-1" discard="false"/>
</polygonTypes>
"""

VTYPES = """<?xml version="1.0" encoding="UTF-8"?>
<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">
    <vType id="car" vClass="passenger" length="4.5" minGap="2.5" accel="2.6" decel="4.5" sigma="0.5" speedFactor="1.0" speedDev="0.1"/>
</additional>
"""

#: mean speed of a car over a route as a share of the speed limits (junctions, queues)
SPEED_SHARE = 0.55


@dataclass(frozen=True)
class OsmImportConfig:
    """What :func:`import_osm` makes.

    Attributes
    ----------
    name : scenario name (file stem of everything written); default the OSM file's stem
    vehicles : cars in the network the traffic aims at (steady state)
    end_s : departures are generated over [0, end_s] [s]
    duration_s : the scenario's default run length [s]
    fill_s : the cars already in the network at t = 0 depart within [0, fill_s) [s]
    fringe_factor : randomTrips ``--fringe-factor`` of the steady stream (cars enter and leave
        mostly at the border)
    min_distance_m : randomTrips ``--min-distance`` [m]; None: 30 % of the network diagonal
    seed : randomTrips ``--seed`` and the scenario's master seed
    placement : PlacementConfig of the base stations (its ``seed`` is used as given)
    max_length_m : ``[radio] max_length_m`` and ``[clutter] toa_max_m`` of the scenario [m]
    antenna_height_m : ``[vehicles] antenna_height_m`` [m]
    coverage : trace the lane samples to report the coverage of the stations
    """

    name: str | None = None
    vehicles: int = 100
    end_s: float = 3600.0
    duration_s: float = 120.0
    fill_s: float = 3.0
    fringe_factor: float = 5.0
    min_distance_m: float | None = None
    seed: int = 1
    placement: PlacementConfig = field(default_factory=PlacementConfig)
    max_length_m: float = 300.0
    antenna_height_m: float = 1.5
    coverage: bool = True

    def __post_init__(self) -> None:
        if (isinstance(self.vehicles, bool) or not isinstance(self.vehicles, int)
                or self.vehicles < 1):
            raise ConfigError(f"import vehicles must be an integer >= 1, got {self.vehicles!r}")
        for name in ("end_s", "duration_s", "fill_s", "fringe_factor", "max_length_m",
                     "antenna_height_m"):
            value = getattr(self, name)
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
                raise ConfigError(f"import {name} must be a number > 0, got {value!r}")
        if self.min_distance_m is not None and not self.min_distance_m >= 0:
            raise ConfigError(f"import min_distance_m must be >= 0, got {self.min_distance_m!r}")
        if self.seed < 0:
            raise ConfigError(f"import seed must be >= 0, got {self.seed}")
        if self.name is not None and (not self.name or any(c in self.name for c in "/\\ ")):
            raise ConfigError(f"import name must be a non-empty file stem, got {self.name!r}")


@dataclass(frozen=True)
class OsmStats:
    """What an OSM file holds: nodes, ways tagged ``highway``, closed ways tagged ``building``."""

    nodes: int
    highways: int
    buildings: int


@dataclass(frozen=True)
class ImportResult:
    """What :func:`import_osm` wrote.

    Attributes
    ----------
    scenario : the scenario TOML
    files : {"net", "buildings", "routes", "sumocfg", "vtypes", "typemap": path}
    stats : OsmStats of the input
    placement : the base stations and their coverage
    trip_period_s : the steady stream's randomTrips period [s]
    departures : cars in the route file
    """

    scenario: Path
    files: dict[str, Path]
    stats: OsmStats
    placement: Placement
    trip_period_s: float
    departures: int


def check_osm(path: str | Path) -> OsmStats:
    """Check that ``path`` is an OSM XML file with roads and buildings.

    Raises
    ------
    InputFileError
        missing or unreadable file, malformed XML, root not ``<osm>``, no way tagged
        ``highway``, no closed way tagged ``building``
    """
    path = Path(path)
    if not path.is_file():
        raise InputFileError(f"{path}: OpenStreetMap file not found")
    nodes = highways = buildings = 0
    root_tag = None
    try:
        for event, el in ET.iterparse(path, events=("start", "end")):
            if event == "start":
                if root_tag is None:
                    root_tag = el.tag
                    if root_tag != "osm":
                        raise InputFileError(
                            f"{path}: not an OpenStreetMap XML file (root element <{root_tag}>, "
                            "expected <osm>)")
                continue
            if el.tag == "node":
                nodes += 1
            elif el.tag == "way":
                tags = {t.get("k"): t.get("v") for t in el.iter("tag")}
                refs = [nd.get("ref") for nd in el.iter("nd")]
                if "highway" in tags:
                    highways += 1
                if "building" in tags and tags["building"] != "no" and len(refs) >= 4 \
                        and refs[0] == refs[-1]:
                    buildings += 1
                el.clear()
    except ET.ParseError as exc:
        raise InputFileError(f"{path}: malformed OpenStreetMap XML: {exc}") from None
    except OSError as exc:
        raise InputFileError(f"{path}: cannot read: {exc}") from None
    if highways == 0:
        raise InputFileError(f"{path}: no way tagged highway=*: there is no road network to import")
    if buildings == 0:
        raise InputFileError(
            f"{path}: no building (no closed way tagged building=*): the scene would have no "
            "reflecting facades; download an area with buildings")
    return OsmStats(nodes=nodes, highways=highways, buildings=buildings)


def _env() -> dict[str, str]:
    """SUMO's environment, with PROJ pointed at the package's proj.db (silences netconvert)."""
    from .traffic.binaries import sumo_env, sumo_home

    env = sumo_env()
    proj = sumo_home() / "data" / "proj"
    if proj.is_dir():
        env.setdefault("PROJ_DATA", str(proj))
        env.setdefault("PROJ_LIB", str(proj))
    return env


def _run(cmd: list[str], cwd: Path, what: str, source: Path) -> None:
    """Run a SUMO program; a failure is a SumoError naming the input file and SUMO's message."""
    log.info("running %s", " ".join(cmd))
    proc = subprocess.run(cmd, cwd=cwd, env=_env(), capture_output=True, text=True)
    if proc.returncode != 0:
        lines = [ln for ln in (proc.stderr + proc.stdout).splitlines() if ln.strip()]
        errors = [ln for ln in lines if "rror" in ln] or lines
        raise SumoError(f"{source}: {what} failed (exit {proc.returncode}): "
                        f"{errors[-1] if errors else 'no message'}")


def _netconvert(osm: Path, net: Path) -> None:
    from .traffic.binaries import binary

    _run([str(binary("netconvert")), "--osm-files", str(osm), "--output-file", net.name,
          *NETCONVERT_OPTIONS], net.parent, "netconvert", osm)


def _polyconvert(osm: Path, net: Path, typemap: Path, poly: Path) -> None:
    from .traffic.binaries import binary

    typemap.write_text(BUILDING_TYPEMAP)
    _run([str(binary("polyconvert")), "--osm-files", str(osm), "--net-file", net.name,
          "--type-file", typemap.name, "--discard", "true", "--all-attributes",
          "--output-file", poly.name], poly.parent, "polyconvert", osm)


def _random_trips(net: Path, vtypes: Path, routes: Path, period: float, begin: float,
                  end: float, seed: int, prefix: str, attributes: str, extra: list[str]) -> None:
    """randomTrips.py routed and validated by duarouter into ``routes``."""
    from .traffic.binaries import tool

    trips = routes.with_suffix("").with_suffix(".trips.xml")
    _run([sys.executable, str(tool("randomTrips.py")), "--net-file", net.name,
          "--additional-files", vtypes.name, "--output-trip-file", trips.name,
          "--route-file", routes.name, "--seed", str(seed), "--period", f"{period:.6g}",
          "--begin", f"{begin:g}", "--end", f"{end:g}", "--prefix", prefix,
          "--trip-attributes", attributes, "--validate", *extra],
         net.parent, "randomTrips.py", net)
    trips.unlink(missing_ok=True)
    for leftover in net.parent.glob(routes.name.replace(".rou.xml", ".rou.alt.xml")):
        leftover.unlink()


def _edge_times(net_path: Path) -> dict[str, float]:
    """{edge id: expected time to drive it [s]}: length over the speed limit, divided by
    :data:`SPEED_SHARE`."""
    import sumolib

    net = sumolib.net.readNet(str(net_path))
    return {e.getID(): e.getLength() / max(e.getSpeed(), 1.0) / SPEED_SHARE
            for e in net.getEdges()}


def _route_edges(veh: ET.Element) -> list[str]:
    route = veh.find("route")
    return [] if route is None else route.get("edges", "").split()


def _mean_travel_s(routes: Path, edge_times: dict[str, float]) -> float:
    """Mean expected travel time [s] of the cars of a route file (0 without cars)."""
    times = [sum(edge_times[e] for e in _route_edges(v))
             for v in ET.parse(routes).getroot().iter("vehicle")]
    return float(np.mean(times)) if times else 0.0


def _warm_start(routes: Path, edge_times: dict[str, float], horizon_s: float,
                fill_s: float) -> None:
    """Turn cars departing in [0, horizon_s) into the cars in the network at t = 0.

    A car departing at d has driven ``horizon_s - d`` seconds of its route by the end of the
    horizon: it keeps the rest of its route (from the edge it would be on, at a free random
    position there) and departs in [0, fill_s) instead; cars that would have arrived are
    dropped. So the network starts with the age distribution of the steady stream.
    """
    tree = ET.parse(routes)
    root = tree.getroot()
    kept = []
    for veh in list(root.iter("vehicle")):
        elapsed = horizon_s - float(veh.get("depart", "0"))
        edges = _route_edges(veh)
        ends = np.cumsum([edge_times[e] for e in edges])
        k = int(np.searchsorted(ends, elapsed, side="right"))
        root.remove(veh)
        if k >= len(edges):
            continue  # arrived before t = 0
        veh.find("route").set("edges", " ".join(edges[k:]))
        veh.set("departPos", "random_free")
        kept.append(veh)
    for i, veh in enumerate(kept):
        veh.set("depart", f"{fill_s * i / max(len(kept), 1):.2f}")
    root.extend(kept)
    tree.write(routes, encoding="unicode")


def _merge_routes(parts: list[Path], out: Path) -> int:
    """Merge duarouter route files into ``out`` (vTypes once, cars sorted by departure)."""
    vtypes: dict[str, ET.Element] = {}
    vehicles = []
    for part in parts:
        root = ET.parse(part).getroot()
        for el in root:
            if el.tag == "vType":
                vtypes.setdefault(el.get("id"), el)
            elif el.tag == "vehicle":
                vehicles.append(el)
        part.unlink()
    vehicles.sort(key=lambda v: float(v.get("depart", "0")))
    root = ET.Element("routes")
    root.extend(vtypes.values())
    root.extend(vehicles)
    ET.indent(root, space="    ")
    out.write_text('<?xml version="1.0" encoding="UTF-8"?>\n<!-- generated by tcse_sumo.osm '
                   '(randomTrips.py + duarouter) -->\n' + ET.tostring(root, encoding="unicode")
                   + "\n", encoding="utf-8")
    return len(vehicles)


def _traffic(net: Path, name: str, config: OsmImportConfig) -> tuple[Path, Path, float, int]:
    """Write vTypes and routes; returns (vtypes, routes, stream period [s], cars)."""
    from .sumofiles import load_network

    out = net.parent
    vtypes = out / f"{name}.vtypes.xml"
    vtypes.write_text(VTYPES)
    bounds = load_network(net).bounds
    diag = float(np.hypot(bounds[2] - bounds[0], bounds[3] - bounds[1]))
    min_dist = 0.3 * diag if config.min_distance_m is None else config.min_distance_m
    extra = ["--fringe-factor", f"{config.fringe_factor:g}", "--min-distance", f"{min_dist:.1f}"]
    attrs = 'type="car" departLane="best" departSpeed="max"'
    edge_times = _edge_times(net)
    stream = out / f"{name}.stream.rou.xml"
    # probe: the mean travel time of this network's trips sets the period for `vehicles` cars
    _random_trips(net, vtypes, stream, max(config.end_s / 400.0, 1.0), 0.0, config.end_s,
                  config.seed, "", attrs, extra)
    travel_s = _mean_travel_s(stream, edge_times)
    if travel_s <= 0:
        raise SumoError(f"{net}: randomTrips.py found no routable trip in the network")
    period = travel_s / config.vehicles
    _random_trips(net, vtypes, stream, period, 0.0, config.end_s, config.seed, "", attrs, extra)
    # the cars already in the network at t = 0: the stream of the 3 travel times before
    warm = out / f"{name}.warm.rou.xml"
    horizon = 3.0 * travel_s
    _random_trips(net, vtypes, warm, period, 0.0, horizon, config.seed + 1, "warm", attrs, extra)
    _warm_start(warm, edge_times, horizon, config.fill_s)
    routes = out / f"{name}.rou.xml"
    cars = _merge_routes([warm, stream], routes)
    log.info("traffic: %d cars, stream period %.3f s (mean travel time %.1f s)", cars, period,
             travel_s)
    return vtypes, routes, period, cars


def scenario_toml(name: str, description: str, rel: dict[str, str], config: OsmImportConfig,
                  stations: str) -> str:
    """Text of an imported scenario: ``rel`` maps ``sumocfg`` and ``buildings`` to paths relative
    to the TOML, ``stations`` is its ``[[base_stations]]`` block."""
    return f"""# Imported from OpenStreetMap by `tcse-sumo import-osm` (tcse_sumo/osm.py).
# World frame: SUMO's Cartesian frame of the net (UTM, shifted by the net's netOffset).
[scenario]
name = "{name}"
description = "{description}"
seed = {config.seed}
duration_s = {config.duration_s:g}

[sumo]
config = "{rel['sumocfg']}"

[buildings]
sources = ["{rel['buildings']}"]
level_height_m = 3.0

{stations}
[time]
slot_s = 0.1

[vehicles]
antenna_height_m = {config.antenna_height_m:g}

[radio]
max_order = 1
ground = true
carrier_hz = 28e9
reflection_loss_db = 6.0
ground_loss_db = 6.0
max_length_m = {config.max_length_m:g}

[clutter]
false_alarm_mean = 0.0
detection_probability = 1.0
toa_max_m = {config.max_length_m:g}

[gnss]
mode = "entry"

[cosim]
# a city traces hundreds of vehicles from many stations: larger batches cost less per step
chunk_steps = 100
"""


def import_osm(osm_path: str | Path, out_dir: str | Path,
               config: OsmImportConfig | None = None) -> ImportResult:
    """Import an OpenStreetMap file into a scenario folder.

    Writes into ``out_dir``: ``<name>.net.xml``, ``<name>.poly.xml``, ``<name>.rou.xml``,
    ``<name>.vtypes.xml``, ``<name>.sumocfg``, ``osm_buildings.typ.xml`` and ``<name>.toml``
    (the scenario, paths relative to it).

    Raises
    ------
    InputFileError
        a missing or malformed OSM file, or one without roads or buildings (names the file)
    SumoError
        netconvert, polyconvert or randomTrips.py failed (names the file)
    GeometryError
        no site for a base station
    """
    from .placement import place_for_scenario, stations_toml
    from .scenario import load_scenario
    from .traffic.network import sumocfg_xml

    config = config or OsmImportConfig()
    osm = Path(osm_path).resolve()
    stats = check_osm(osm)
    name = config.name or osm.name.split(".")[0]
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    out = out.resolve()
    net = out / f"{name}.net.xml"
    _netconvert(osm, net)
    from .sumofiles import load_network

    load_network(net)  # a net without passenger lanes is an error naming it
    poly = out / f"{name}.poly.xml"
    typemap = out / "osm_buildings.typ.xml"
    _polyconvert(osm, net, typemap, poly)
    vtypes, routes, period, cars = _traffic(net, name, config)
    sumocfg = out / f"{name}.sumocfg"
    sumocfg.write_text(sumocfg_xml(net.name, [routes.name]))
    rel = {"sumocfg": sumocfg.name, "buildings": poly.name}
    description = (f"imported from {osm.name}: {stats.buildings} buildings, ~{config.vehicles} "
                   f"cars in the network")
    scenario = out / f"{name}.toml"
    # a provisional station (placement ignores it) so the scenario loads; replaced below
    provisional = '[base_station]\nposition = [0.0, 0.0, 1000.0]\n'
    scenario.write_text(scenario_toml(name, description, rel, config, provisional))
    placement = place_for_scenario(load_scenario(scenario), config.placement,
                                   with_coverage=config.coverage)
    block = stations_toml(placement.ids, placement.positions)
    scenario.write_text(scenario_toml(name, description, rel, config, block))
    load_scenario(scenario)  # the written scenario must load
    files = {"net": net, "buildings": poly, "routes": routes, "sumocfg": sumocfg,
             "vtypes": vtypes, "typemap": typemap}
    return ImportResult(scenario=scenario, files=files, stats=stats, placement=placement,
                        trip_period_s=period, departures=cars)

