"""Build the urban grid scenario's SUMO files and buildings (``python networks/urban_grid/build.py``).

Network (``networks/urban_grid/urban_grid.net.xml``), made with netgenerate::

    netgenerate --grid --grid.number=5 --grid.length=100 --default.lanenumber=2
                --grid.attach-length=100 --tls.set A0,...,E4

5 x 5 junctions 100 m apart (x, y in {100, ..., 500} m, junction ``C2`` at (300, 300) in the
centre) enclosing 4 x 4 blocks of 100 m, two 3.2 m lanes per direction (the road is 12.8 m wide
between its edges). Every grid junction is traffic-light controlled (static programs from
netconvert's defaults); the attached 100 m stubs end in priority dead ends at the border
(x or y = 0 or 600 m) and make the fringe where traffic enters and leaves.

Traffic (``urban_grid.rou.xml``): ``randomTrips.py --seed 42 --period 1.2 --fringe-factor 10
--min-distance 300 --end 3600 --validate`` routed with duarouter, vType ``car`` from
``urban_grid.vtypes.xml`` (speedDev 0.1, sigma 0.5, so the SUMO seed changes the traffic).
About 90 vehicles are in the network at a time after the first ~2 minutes.

Buildings (``buildings/urban_grid/urban_grid.poly.xml``): 1-4 axis-aligned boxes per block, set
back 8-12 m from the road centrelines (at least 1.6 m off the road edge), 10-40 m high, plus two
``type="park"`` polygons, all drawn from ``numpy.random.default_rng(BUILDINGS_SEED)``.

Base station: :data:`BASE_STATION_M` = (308, 308, 9) m, on the sidewalk at the north-east
corner of the central junction C2 = (300, 300): 8 m off both road centrelines, 0.85 m behind the
rounded kerb corner (307.4, 307.4) and 1.6 m / 2.8 m from the nearest building (309.6, 310.8).
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
try:
    from tcse_sumo.traffic.binaries import binary, sumo_env, tool
    from tcse_sumo.traffic.network import sumocfg_xml
except ImportError:  # running from a checkout without an installed package
    sys.path.insert(0, str(ROOT))
    from tcse_sumo.traffic.binaries import binary, sumo_env, tool
    from tcse_sumo.traffic.network import sumocfg_xml

NAME = "urban_grid"
BUILDINGS_DIR = ROOT / "buildings" / NAME

GRID_NUMBER = 5
GRID_LENGTH_M = 100.0
ATTACH_LENGTH_M = 100.0
LANES_PER_DIRECTION = 2
LANE_WIDTH_M = 3.2

TRIPS_SEED = 42
TRIPS_PERIOD_S = 1.2
TRIPS_FRINGE_FACTOR = 10.0
TRIPS_MIN_DISTANCE_M = 300.0
TRIPS_END_S = 3600.0

BUILDINGS_SEED = 20240611
SETBACK_RANGE_M = (8.0, 12.0)
HEIGHT_RANGE_M = (10.0, 40.0)
ALLEY_RANGE_M = (4.0, 10.0)
#: blocks (column i, row j) where part of the block is a park instead of a building
PARK_BLOCKS = ((0, 3), (3, 0))

#: base station [m]: sidewalk corner of the central junction C2 = (300, 300), 8 m off both
#: centrelines (the kerb is rounded out to (307.4, 307.4))
BASE_STATION_M = (308.0, 308.0, 9.0)
#: minimum horizontal distance [m] of the base station from every building
BASE_STATION_CLEARANCE_M = 1.0

VTYPES = """<?xml version="1.0" encoding="UTF-8"?>
<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">
    <!-- speedDev > 0 and sigma > 0: the SUMO seed draws each vehicle's speed factor and dawdling -->
    <vType id="car" vClass="passenger" length="4.5" minGap="2.5" accel="2.6" decel="4.5" sigma="0.5" maxSpeed="13.89" speedFactor="1.0" speedDev="0.1"/>
</additional>
"""

SUMOCFG = sumocfg_xml(f"{NAME}.net.xml", [f"{NAME}.rou.xml"])


def grid_coordinates() -> np.ndarray:
    """(GRID_NUMBER,) float [m], x (= y) coordinates of the grid junctions."""
    return ATTACH_LENGTH_M + GRID_LENGTH_M * np.arange(GRID_NUMBER)


def build_network(out_dir: Path = HERE) -> Path:
    """Run netgenerate; returns the written ``urban_grid.net.xml``."""
    out_dir.mkdir(parents=True, exist_ok=True)
    net = out_dir / f"{NAME}.net.xml"
    tls = ",".join(f"{chr(ord('A') + i)}{j}" for i in range(GRID_NUMBER) for j in range(GRID_NUMBER))
    subprocess.run(
        [
            str(binary("netgenerate")),
            "--grid",
            f"--grid.number={GRID_NUMBER}",
            f"--grid.length={GRID_LENGTH_M:g}",
            f"--grid.attach-length={ATTACH_LENGTH_M:g}",
            f"--default.lanenumber={LANES_PER_DIRECTION}",
            f"--default.lanewidth={LANE_WIDTH_M:g}",
            "--tls.set", tls,
            "--output-file", net.name,
        ],
        cwd=out_dir,
        env=sumo_env(),
        check=True,
    )
    return net


def build_routes(net: Path, out_dir: Path = HERE) -> Path:
    """Run randomTrips.py (routed and validated by duarouter); returns ``urban_grid.rou.xml``."""
    vtypes = out_dir / f"{NAME}.vtypes.xml"
    vtypes.write_text(VTYPES)
    trips = out_dir / f"{NAME}.trips.xml"
    routes = out_dir / f"{NAME}.rou.xml"
    subprocess.run(
        [
            sys.executable, str(tool("randomTrips.py")),
            "--net-file", net.name,
            "--additional-files", vtypes.name,
            "--output-trip-file", trips.name,
            "--route-file", routes.name,
            "--seed", str(TRIPS_SEED),
            "--period", f"{TRIPS_PERIOD_S:g}",
            "--fringe-factor", f"{TRIPS_FRINGE_FACTOR:g}",
            "--min-distance", f"{TRIPS_MIN_DISTANCE_M:g}",
            "--begin", "0",
            "--end", f"{TRIPS_END_S:g}",
            "--trip-attributes", 'type="car" departLane="best" departSpeed="max"',
            "--validate",
        ],
        cwd=out_dir,
        env=sumo_env(),
        check=True,
        stdout=subprocess.DEVNULL,
    )
    trips.unlink(missing_ok=True)  # the routes hold everything; keep the checkout small
    for leftover in out_dir.glob(f"{NAME}.rou.alt.xml"):
        leftover.unlink()
    return routes


def _split(rng: np.random.Generator, lo: float, hi: float) -> tuple[tuple[float, float], ...]:
    """Split [lo, hi] in two parts separated by a random alley."""
    alley = rng.uniform(*ALLEY_RANGE_M)
    cut = rng.uniform(lo + 0.35 * (hi - lo), lo + 0.65 * (hi - lo))
    return (lo, cut - alley / 2), (cut + alley / 2, hi)


def block_layout(rng: np.random.Generator, x0: float, y0: float, x1: float, y1: float,
                 n: int) -> list[tuple[float, float, float, float]]:
    """``n`` (1-4) disjoint axis-aligned rectangles (xmin, ymin, xmax, ymax) [m] filling a block."""
    if n == 1:
        return [(x0, y0, x1, y1)]
    along_x = bool(rng.integers(2))
    if n == 2 or n == 3:
        if along_x:
            (a0, a1), (b0, b1) = _split(rng, x0, x1)
            parts = [(a0, y0, a1, y1), (b0, y0, b1, y1)]
        else:
            (a0, a1), (b0, b1) = _split(rng, y0, y1)
            parts = [(x0, a0, x1, a1), (x0, b0, x1, b1)]
        if n == 3:  # split the second part the other way
            px0, py0, px1, py1 = parts.pop()
            if along_x:
                (a0, a1), (b0, b1) = _split(rng, py0, py1)
                parts += [(px0, a0, px1, a1), (px0, b0, px1, b1)]
            else:
                (a0, a1), (b0, b1) = _split(rng, px0, px1)
                parts += [(a0, py0, a1, py1), (b0, py0, b1, py1)]
        return parts
    (xa0, xa1), (xb0, xb1) = _split(rng, x0, x1)
    (ya0, ya1), (yb0, yb1) = _split(rng, y0, y1)
    return [(xa0, ya0, xa1, ya1), (xb0, ya0, xb1, ya1), (xa0, yb0, xa1, yb1),
            (xb0, yb0, xb1, yb1)]


def generate_polygons(seed: int = BUILDINGS_SEED) -> list[dict]:
    """Building and park polygons of every block, deterministic from ``seed``.

    Returns
    -------
    list of dict with ``id``, ``type`` (``"building"`` or ``"park"``), ``box`` (xmin, ymin, xmax,
    ymax) [m] and ``height`` [m] (None for parks)
    """
    rng = np.random.default_rng(seed)
    xs = grid_coordinates()
    polys: list[dict] = []
    for i in range(GRID_NUMBER - 1):
        for j in range(GRID_NUMBER - 1):
            s = rng.uniform(*SETBACK_RANGE_M, size=4)  # west, south, east, north
            x0, y0 = xs[i] + s[0], xs[j] + s[1]
            x1, y1 = xs[i + 1] - s[2], xs[j + 1] - s[3]
            park = (i, j) in PARK_BLOCKS
            n = int(rng.integers(2, 4)) if park else int(rng.integers(1, 5))
            parts = block_layout(rng, x0, y0, x1, y1, n)
            for k, box in enumerate(parts):
                is_park = park and k == len(parts) - 1
                height = None if is_park else float(np.round(rng.uniform(*HEIGHT_RANGE_M), 1))
                kind = "park" if is_park else "building"
                polys.append({"id": f"{kind}_{i}{j}_{k}", "type": kind,
                              "box": tuple(float(np.round(v, 2)) for v in box),
                              "height": height})
    return polys


def polygons_xml(polys: list[dict], net_location: str = "") -> str:
    """polyconvert-style additional file with closed counter-clockwise rings."""
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        f"<!-- generated by networks/{NAME}/build.py, seed {BUILDINGS_SEED} -->",
        '<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
        'xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">',
    ]
    if net_location:
        lines.append(f"    {net_location}")
    for p in polys:
        x0, y0, x1, y1 = p["box"]
        ring = [(x0, y0), (x1, y0), (x1, y1), (x0, y1), (x0, y0)]
        shape = " ".join(f"{x:.2f},{y:.2f}" for x, y in ring)
        if p["type"] == "building":
            grey = 110 + int(3 * (p["height"] - HEIGHT_RANGE_M[0]))
            lines.append(
                f'    <poly id="{p["id"]}" type="building" color="{grey},{grey},{grey + 20}" '
                f'fill="1" layer="0" shape="{shape}">\n'
                f'        <param key="height" value="{p["height"]:.1f}"/>\n'
                "    </poly>"
            )
        else:
            lines.append(
                f'    <poly id="{p["id"]}" type="{p["type"]}" color="34,139,34" fill="1" '
                f'layer="-1" shape="{shape}"/>'
            )
    lines.append("</additional>")
    return "\n".join(lines) + "\n"


def _net_location(net: Path) -> str:
    """The ``<location .../>`` element of a net file (copied into the polygon file)."""
    for line in net.read_text().splitlines():
        if line.strip().startswith("<location"):
            return line.strip()
    return ""


def build_buildings(net: Path, out_dir: Path = BUILDINGS_DIR) -> Path:
    """Write ``buildings/urban_grid/urban_grid.poly.xml`` and check that SUMO loads it."""
    out_dir.mkdir(parents=True, exist_ok=True)
    polys = generate_polygons()
    bx, by = BASE_STATION_M[:2]
    for p in polys:
        x0, y0, x1, y1 = p["box"]
        gap = np.hypot(max(x0 - bx, 0.0, bx - x1), max(y0 - by, 0.0, by - y1))
        if p["type"] == "building" and gap < BASE_STATION_CLEARANCE_M:
            raise RuntimeError(f"base station {BASE_STATION_M} is {gap:.2f} m from {p['id']}")
    poly = out_dir / f"{NAME}.poly.xml"
    poly.write_text(polygons_xml(polys, _net_location(net)))
    subprocess.run(  # SUMO must accept the polygons together with the net
        [str(binary("sumo")), "-n", str(net), "-a", str(poly), "--end", "1", "--no-step-log"],
        env=sumo_env(), check=True,
    )
    return poly


def build() -> dict[str, Path]:
    """Rebuild net, routes, sumocfg and buildings; returns their paths."""
    net = build_network(HERE)
    routes = build_routes(net, HERE)
    cfg = HERE / f"{NAME}.sumocfg"
    cfg.write_text(SUMOCFG)
    poly = build_buildings(net)
    return {"net": net, "routes": routes, "sumocfg": cfg, "buildings": poly}


def main() -> None:
    """Rebuild everything and print the base station position."""
    for kind, path in build().items():
        print(f"{kind}: {path}")
    print(f"base station [m]: {BASE_STATION_M}")


if __name__ == "__main__":
    main()
