"""A seeded family of straight two-way streets lined with box buildings.

``paper_road`` is one street whose facades were picked out of 1500 random layouts so that the
wake-up works there. Methods are judged here on streets nobody picked: :func:`sample_street`
draws a layout from a :class:`numpy.random.Generator` (road length, facades per side, their
setbacks, tilts, widths, depths, heights and gaps, 1-3 base stations at the kerb, the ground
reflection on or off, reflection order 1 or 2, clutter, per-vehicle speeds), and
:func:`write_street` writes it as a ready scenario (SUMO net through netconvert, routes,
``.sumocfg``, buildings GeoJSON, scenario TOML). The street may be rotated and placed
anywhere (e.g. UTM-sized coordinates) with ``rotation_deg`` and ``origin_xy``.

    from tcse_sumo.layouts import sample_street, write_street
    layout = sample_street(np.random.default_rng(3))
    toml_path = write_street(layout, "streets/s3")
"""

from __future__ import annotations

import dataclasses
import json
import math
import subprocess
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import tomli_w
from shapely import affinity
from shapely.geometry import Polygon
from shapely.geometry import box as shapely_box

from ..configtools import check_nonnegative, check_positive, check_probability
from ..errors import ConfigError, SumoError

__all__ = ["StreetBuilding", "StreetLayout", "StreetRanges", "sample_street", "write_street"]

#: lane width [m]; the eastbound lane centre is at y = -LANE_WIDTH_M / 2 (right-hand traffic)
LANE_WIDTH_M = 3.2
#: the lanes' speed limit [m/s] (a vehicle's desired speed is its speedFactor times this)
LANE_SPEED_MPS = 13.89
#: no building footprint comes closer to the centre line than this [m]
MIN_SETBACK_M = 6.0


@dataclass(frozen=True)
class StreetRanges:
    """The ranges :func:`sample_street` draws from (uniform unless stated).

    Attributes
    ----------
    road_length_m : (lo, hi) [m]
    facades_per_side : (lo, hi) int, inclusive
    setback_m : (lo, hi) [m], distance of a facade from the centre line
    tilt_deg : half-range [deg] of a building's rotation about its facade's centre
    width_m, depth_m, height_m : (lo, hi) [m] of a box building
    gap_probability : probability that a slot along the road stays empty
    base_stations : (lo, hi) int, inclusive
    bs_height_m : (lo, hi) [m]
    speed_mps : (lo, hi) [m/s], each vehicle's desired speed
    flow_veh_per_h : vehicles per hour and direction
    ground_probability, order2_probability : probabilities of the ground reflection and of
        ``max_order = 2``
    false_alarm_mean : (lo, hi) Poisson mean of false alarms; detection_probability : (lo, hi)
    """

    road_length_m: tuple[float, float] = (80.0, 250.0)
    facades_per_side: tuple[int, int] = (3, 8)
    setback_m: tuple[float, float] = (9.0, 25.0)
    tilt_deg: float = 25.0
    width_m: tuple[float, float] = (10.0, 28.0)
    depth_m: tuple[float, float] = (6.0, 12.0)
    height_m: tuple[float, float] = (8.0, 30.0)
    gap_probability: float = 0.15
    base_stations: tuple[int, int] = (1, 1)
    bs_height_m: tuple[float, float] = (6.0, 12.0)
    speed_mps: tuple[float, float] = (8.0, 13.0)
    flow_veh_per_h: float = 1413.0
    ground_probability: float = 0.5
    order2_probability: float = 0.0
    false_alarm_mean: tuple[float, float] = (0.0, 0.0)
    detection_probability: tuple[float, float] = (1.0, 1.0)

    def __post_init__(self) -> None:
        for name in ("facades_per_side", "base_stations"):
            if not all(isinstance(v, int) and not isinstance(v, bool) for v in getattr(self, name)):
                raise ConfigError(f"{name} must be two integers (lo, hi), got {getattr(self, name)}")
        for name in ("road_length_m", "setback_m", "width_m", "depth_m", "height_m",
                     "bs_height_m", "speed_mps", "false_alarm_mean", "detection_probability",
                     "facades_per_side", "base_stations"):
            lo, hi = getattr(self, name)
            if not (math.isfinite(lo) and math.isfinite(hi) and 0 <= lo <= hi):
                raise ConfigError(f"{name} must be (lo, hi) with 0 <= lo <= hi, got {(lo, hi)}")
        if self.setback_m[0] < MIN_SETBACK_M + 1.0:
            raise ConfigError(f"setback_m must start at >= {MIN_SETBACK_M + 1.0} m, got "
                              f"{self.setback_m}")
        if self.base_stations[0] < 1:
            raise ConfigError(f"base_stations must be at least 1, got {self.base_stations}")
        check_positive(self, "flow_veh_per_h")
        check_nonnegative(self, "tilt_deg")
        check_probability(self, "gap_probability", "ground_probability", "order2_probability")
        if self.detection_probability[1] > 1.0:
            raise ConfigError(f"detection_probability must be within [0, 1], got "
                              f"{self.detection_probability}")


@dataclass(frozen=True)
class StreetBuilding:
    """A box building of a street.

    Attributes
    ----------
    id : str
    footprint : (K, 2) float [m], closed exterior ring in the street frame (road along +x
        from x = 0, centre line y = 0)
    height_m : float [m]
    """

    id: str
    footprint: np.ndarray
    height_m: float


@dataclass(frozen=True)
class StreetLayout:
    """One street: everything :func:`write_street` needs, in the street frame.

    Attributes
    ----------
    seed : int, the seed it was drawn with (names the scenario; SUMO's seed too)
    road_length_m : float [m]
    buildings : tuple of StreetBuilding
    base_stations : (B, 3) float [m], street frame
    speeds_mps : (V, 2) float [m/s], each vehicle's speed (per direction column)
    departs_s : (V, 2) float [s], each vehicle's departure time per direction (NaN: no vehicle)
    ground, max_order : the ray tracer's ground reflection and order
    false_alarm_mean, detection_probability : clutter
    rotation_deg : float [deg], the street frame rotated about its origin (counter-clockwise)
    origin_xy : (2,) float [m], world position of the street frame's origin
    """

    seed: int
    road_length_m: float
    buildings: tuple[StreetBuilding, ...]
    base_stations: np.ndarray
    speeds_mps: np.ndarray
    departs_s: np.ndarray
    ground: bool = True
    max_order: int = 1
    false_alarm_mean: float = 0.0
    detection_probability: float = 1.0
    rotation_deg: float = 0.0
    origin_xy: tuple[float, float] = (0.0, 0.0)
    extra: dict = field(default_factory=dict)

    def to_world(self, xy: np.ndarray) -> np.ndarray:
        """(..., 2) street-frame points [m] -> world frame."""
        a = math.radians(self.rotation_deg)
        rot = np.array([[math.cos(a), -math.sin(a)], [math.sin(a), math.cos(a)]])
        return np.asarray(xy, dtype=float) @ rot.T + np.asarray(self.origin_xy, dtype=float)

    def moved(self, rotation_deg: float | None = None,
              origin_xy: tuple[float, float] | None = None) -> "StreetLayout":
        """The same street rotated and / or placed elsewhere."""
        return dataclasses.replace(
            self, rotation_deg=self.rotation_deg if rotation_deg is None else float(rotation_deg),
            origin_xy=self.origin_xy if origin_xy is None else tuple(map(float, origin_xy)))


def _pair(rng: np.random.Generator, lo_hi: tuple[float, float]) -> float:
    return float(rng.uniform(*lo_hi)) if lo_hi[1] > lo_hi[0] else float(lo_hi[0])


def _side_buildings(rng: np.random.Generator, r: StreetRanges, length: float, side: float,
                    name: str) -> list[StreetBuilding]:
    """The buildings of one side (side = +1 north, -1 south) in slots along the road."""
    n = int(rng.integers(r.facades_per_side[0], r.facades_per_side[1] + 1))
    slots = np.linspace(-0.1 * length, 1.1 * length, n + 1)
    out: list[StreetBuilding] = []
    placed: list[Polygon] = []
    for k in range(n):
        if rng.random() < r.gap_probability:
            continue
        for _ in range(30):  # a few tries to fit the slot without overlapping a neighbour
            cx = rng.uniform(slots[k], slots[k + 1])
            width, depth = _pair(rng, r.width_m), _pair(rng, r.depth_m)
            setback = _pair(rng, r.setback_m)
            tilt = rng.uniform(-r.tilt_deg, r.tilt_deg)
            height = _pair(rng, r.height_m)
            y0, y1 = sorted((side * setback, side * (setback + depth)))
            fp = affinity.rotate(shapely_box(cx - width / 2, y0, cx + width / 2, y1), tilt,
                                 origin=(cx, side * setback))
            if min(abs(y) for _, y in fp.exterior.coords) < MIN_SETBACK_M:
                continue
            if any(fp.buffer(1.0).intersects(o) for o in placed):
                continue
            placed.append(fp)
            out.append(StreetBuilding(f"{name}{k + 1}", np.asarray(fp.exterior.coords, float),
                                      height))
            break
    return out


def sample_street(rng: np.random.Generator, ranges: StreetRanges | None = None,
                  duration_s: float = 900.0) -> StreetLayout:
    """Draw one street layout.

    Parameters
    ----------
    rng : numpy.random.Generator, the only source of randomness (the layout's ``seed`` is
        drawn from it too)
    ranges : StreetRanges, what to draw from
    duration_s : float [s], vehicles depart until this time

    Returns
    -------
    StreetLayout in the street frame (rotation 0, origin 0)
    """
    if not isinstance(rng, np.random.Generator):
        raise ConfigError(f"rng must be a numpy.random.Generator, got {type(rng).__name__}")
    r = ranges or StreetRanges()
    if not (math.isfinite(duration_s) and duration_s > 0):
        raise ConfigError(f"duration_s must be a finite number > 0, got {duration_s!r}")
    seed = int(rng.integers(0, 2**31 - 1))
    length = _pair(rng, r.road_length_m)
    buildings = tuple(_side_buildings(rng, r, length, 1.0, "N")
                      + _side_buildings(rng, r, length, -1.0, "S"))
    n_bs = int(rng.integers(r.base_stations[0], r.base_stations[1] + 1))
    # base stations at the kerb (3.5-6 m off the centre line), spread along the road
    along = (np.arange(n_bs) + rng.uniform(0.2, 0.8, n_bs)) / n_bs * length
    across = rng.choice([-1.0, 1.0], n_bs) * rng.uniform(3.5, 6.0, n_bs)
    heights = rng.uniform(*r.bs_height_m, n_bs) if r.bs_height_m[1] > r.bs_height_m[0] \
        else np.full(n_bs, r.bs_height_m[0])
    stations = np.stack([along, across, heights], axis=1)
    # per-vehicle speeds and exponential headways (at least 1.5 s), per direction
    mean_headway = 3600.0 / r.flow_veh_per_h
    n_max = int(duration_s / 1.5) + 1
    gaps = np.maximum(rng.exponential(mean_headway, (n_max, 2)), 1.5)
    departs = np.cumsum(gaps, axis=0) - gaps[0]
    speeds = rng.uniform(*r.speed_mps, (n_max, 2)) if r.speed_mps[1] > r.speed_mps[0] \
        else np.full((n_max, 2), r.speed_mps[0])
    departs = np.where(departs < duration_s, departs, np.nan)  # per direction (NaN: none)
    keep = int(np.count_nonzero(np.any(np.isfinite(departs), axis=1)))
    return StreetLayout(
        seed=seed, road_length_m=length, buildings=buildings, base_stations=stations,
        speeds_mps=speeds[:keep], departs_s=departs[:keep],
        ground=bool(rng.random() < r.ground_probability),
        max_order=2 if rng.random() < r.order2_probability else 1,
        false_alarm_mean=_pair(rng, r.false_alarm_mean),
        detection_probability=_pair(rng, r.detection_probability),
    )


def _routes_xml(layout: StreetLayout) -> str:
    vmax = float(layout.speeds_mps.max(initial=10.0))
    rows = []
    for d, name in enumerate(("eastbound", "westbound")):
        for i, (t, v) in enumerate(zip(layout.departs_s[:, d], layout.speeds_mps[:, d])):
            if not np.isfinite(t):
                continue
            # SUMO's desired speed is speedFactor x the lane's limit (LANE_SPEED_MPS)
            rows.append((float(t), f'    <vehicle id="{name[0]}{i}" type="car" route="r_{name}" '
                                   f'depart="{t:.2f}" departLane="0" departPos="0" '
                                   f'departSpeed="{v:.3f}" speedFactor="{v / LANE_SPEED_MPS:.6f}" '
                                   f'arrivalPos="max"/>'))
    rows.sort(key=lambda row: row[0])  # SUMO wants departures in order
    body = "\n".join(text for _, text in rows)
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<!-- street layout {layout.seed}: generated by tcse_sumo.layouts.streets -->
<routes>
    <vType id="car" vClass="passenger" length="5" maxSpeed="{vmax:.3f}" speedDev="0" sigma="0" accel="2.6" decel="4.5"/>
    <route id="r_eastbound" edges="eastbound"/>
    <route id="r_westbound" edges="westbound"/>
{body}
</routes>
"""


def write_street(layout: StreetLayout, out_dir: str | Path, name: str | None = None,
                 duration_s: float = 600.0, gnss_until_s: float | None = 400.0) -> Path:
    """Write a street as a scenario: SUMO files, buildings and the scenario TOML.

    Parameters
    ----------
    layout : StreetLayout
    out_dir : folder (created)
    name : scenario name (default ``street_<seed>``)
    duration_s : the scenario's default run length [s]
    gnss_until_s : newcomers get a GNSS fix at entry until this time [s] (None: always)

    Returns
    -------
    Path of the scenario TOML
    """
    from ..traffic.binaries import binary, sumo_env
    from ..traffic.network import sumocfg_xml

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    name = name or f"street_{layout.seed}"
    ends = layout.to_world(np.array([[0.0, 0.0], [layout.road_length_m, 0.0]]))
    (out / "street.nod.xml").write_text(
        "<nodes>\n" + "".join(f'    <node id="{n}" x="{x!r}" y="{y!r}" type="dead_end"/>\n'
                              for n, (x, y) in zip(("west", "east"), ends.tolist()))
        + "</nodes>\n")
    (out / "street.edg.xml").write_text(
        "<edges>\n"
        f'    <edge id="eastbound" from="west" to="east" numLanes="1" speed="{LANE_SPEED_MPS}" '
        f'width="{LANE_WIDTH_M}"/>\n'
        f'    <edge id="westbound" from="east" to="west" numLanes="1" speed="{LANE_SPEED_MPS}" '
        f'width="{LANE_WIDTH_M}"/>\n'
        "</edges>\n")
    cmd = [str(binary("netconvert")), "--node-files", "street.nod.xml", "--edge-files",
           "street.edg.xml", "--no-turnarounds", "true", "--no-internal-links", "true",
           "--offset.disable-normalization", "true", "--output-file", "street.net.xml"]
    done = subprocess.run(cmd, cwd=out, env=sumo_env(), capture_output=True, text=True)
    if done.returncode:
        raise SumoError(f"netconvert failed for {out}: {done.stderr.strip()[-500:]}")
    (out / "street.rou.xml").write_text(_routes_xml(layout))
    (out / "street.sumocfg").write_text(sumocfg_xml("street.net.xml", ["street.rou.xml"]))
    features = [{"type": "Feature", "properties": {"id": b.id, "height": b.height_m},
                 "geometry": {"type": "Polygon",
                              "coordinates": [layout.to_world(b.footprint).tolist()]}}
                for b in layout.buildings]
    (out / "buildings.geojson").write_text(json.dumps(
        {"type": "FeatureCollection", "features": features}, indent=1) + "\n")
    xy = layout.to_world(layout.base_stations[:, :2])
    stations = [{"id": f"bs{i}", "position": [float(x), float(y), float(z)]}
                for i, ((x, y), z) in enumerate(zip(xy, layout.base_stations[:, 2]))]
    doc = {
        "scenario": {"name": name, "seed": int(layout.seed % 100_000),
                     "duration_s": float(duration_s),
                     "description": (f"generated street {layout.seed}: "
                                     f"{layout.road_length_m:.0f} m, {len(layout.buildings)} "
                                     f"buildings, {len(stations)} base station(s), ground "
                                     f"{'on' if layout.ground else 'off'}, order "
                                     f"{layout.max_order}")},
        "sumo": {"config": "street.sumocfg"},
        "buildings": {"sources": ["buildings.geojson"]},
        **({"base_station": {"position": stations[0]["position"]}} if len(stations) == 1
           else {"base_stations": stations}),
        "radio": {"max_order": layout.max_order, "ground": layout.ground},
        "clutter": {"false_alarm_mean": layout.false_alarm_mean,
                    "detection_probability": layout.detection_probability},
        "gnss": {"mode": "entry", **({"until_s": float(gnss_until_s)}
                                     if gnss_until_s is not None else {})},
    }
    path = out / f"{name}.toml"
    path.write_text(tomli_w.dumps(doc))
    return path
